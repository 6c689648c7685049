"""The self-contained HTML report of ``tactile validate``."""

from __future__ import annotations

import base64
import html

from .checks import CheckResult

_CSS = """
body{font-family:system-ui,-apple-system,Segoe UI,Roboto,sans-serif;margin:2em auto;
max-width:1100px;color:#222;line-height:1.4}
h1{font-size:1.6em}h2{margin-top:1.6em;border-bottom:1px solid #ddd}
table{border-collapse:collapse;width:100%;font-size:0.85em}
th,td{border:1px solid #ddd;padding:4px 6px;vertical-align:top;text-align:left}
th{background:#f3f3f3}tr.no td.verdict{background:#fde2e1;font-weight:bold}
tr.yes td.verdict{background:#e1f5e3}td.num{text-align:right;white-space:nowrap}
figure{margin:1.2em 0}figure img{max-width:100%;border:1px solid #eee}
figcaption{font-size:0.9em;color:#444}.meta{color:#555;font-size:0.9em}
code{background:#f5f5f5;padding:0 3px}
"""


def _fmt(v: float) -> str:
    return f"{v:.4g}"


def _published(c: CheckResult) -> str:
    p = c.published
    if p.rule == "range":
        target = f"[{_fmt(p.low)}, {_fmt(p.high)}]"
    elif p.rule == "relative":
        target = f"{_fmt(p.value)} &plusmn; {p.tolerance:.0%}"
    elif p.rule == "greater":
        target = f"&gt; {_fmt(p.value)}"
    elif p.rule == "band":
        target = "inside the model's E*_eff band (see note)"
    elif p.rule == "order":
        target = f"order of {_fmt(p.value)}"
    else:
        target = f"{_fmt(p.value)} ({p.decimals} decimals)"
    return (f"{html.escape(p.text)}<br><small>{html.escape(p.source)}; agreement: "
            f"{target}</small>")


def build_html(results: list[CheckResult], figures: list[tuple[str, str, bytes]], *,
               version: str, date: str, command: str) -> str:
    """The report as one HTML document with the figures embedded as PNG data URIs.

    Parameters
    ----------
    results : list of CheckResult
        The evaluated checks, in report order (grouped by ``group``).
    figures : list of (name, caption, png)
        Rendered figures (:func:`~.figures.render_all`).
    version, date, command : str
        Package version, date and command line shown in the header.
    """
    n_ok = sum(r.agrees for r in results)
    rows = []
    group = None
    for r in results:
        if r.group != group:
            group = r.group
            rows.append(f'<tr><th colspan="6">{html.escape(group)}</th></tr>')
        cls = "yes" if r.agrees else "no"
        rows.append(
            f'<tr class="{cls}"><td><code>{html.escape(r.id)}</code></td>'
            f"<td>{html.escape(r.description)}</td><td>{_published(r)}</td>"
            f'<td class="num">{_fmt(r.computed)} {html.escape(r.unit if r.unit != "1" else "")}'
            f'</td><td class="verdict">{"agrees" if r.agrees else "does not agree"}</td>'
            f"<td>{html.escape(r.note)}</td></tr>")
    figs = []
    for name, caption, png in figures:
        data = base64.b64encode(png).decode("ascii")
        figs.append(f'<figure id="fig-{html.escape(name)}"><img alt="{html.escape(caption)}" '
                    f'src="data:image/png;base64,{data}"><figcaption>{html.escape(caption)}'
                    f"</figcaption></figure>")
    disagree = [r for r in results if not r.agrees]
    summary = (f"<p><b>{n_ok} of {len(results)} checks agree</b> with the published values. "
               + (f"{len(disagree)} do not; each says why in its note (nothing was tuned to "
                  "agree)." if disagree else "") + "</p>")
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<title>tactile-friction validation report</title><style>{_CSS}</style></head>
<body>
<h1>tactile-friction: reproduction of the thesis</h1>
<p class="meta">tactile-friction {html.escape(version)} &middot; {html.escape(date)} &middot;
made by <code>{html.escape(command)}</code></p>
<p>Every number below is recomputed from the model and compared with the value printed in
J. van Kuilenburg, <i>A mechanistic approach to tactile friction</i> (thesis and Papers A-F),
at the precision the text prints it. The figures are regenerated from the model.</p>
{summary}
<h2>Checks</h2>
<table><thead><tr><th>id</th><th>what</th><th>published</th><th>computed</th><th>verdict</th>
<th>note</th></tr></thead><tbody>
{"".join(rows)}
</tbody></table>
<h2>Figures</h2>
{"".join(figs)}
</body></html>
"""
