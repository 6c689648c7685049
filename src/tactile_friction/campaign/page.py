"""The HTML page of a campaign report (``tactile campaign report --output DIR``)."""

from __future__ import annotations

import html
import math

__all__ = ["campaign_page"]


def _cell(v) -> str:
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    if isinstance(v, float):
        return f"{v:.4g}"
    return html.escape(str(v))


def _table(rows: list[dict], columns: list[str]) -> str:
    head = "".join(f"<th>{html.escape(c)}</th>" for c in columns)
    body = "".join("<tr>" + "".join(f"<td>{_cell(r.get(c))}</td>" for c in columns) + "</tr>"
                   for r in rows)
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def campaign_page(payload: dict, figures: list[str], provenance: dict) -> str:
    """A self-contained HTML page: the groups table, the held-out predictions and the plots
    (files beside the page).

    Parameters
    ----------
    payload : dict
        The report's JSON payload (``groups``, optionally ``predictions``).
    figures : list of str
        PNG file names written beside the page.
    provenance : dict
        ``version`` and ``command``.
    """
    by = payload["by"]
    cols = [*by, "recordings", "strokes", "mean", "sd", "sd_of_recording_means", "cv",
            "stick_slip_share"]
    parts = [
        "<!DOCTYPE html><html><head><meta charset='utf-8'><title>Campaign report</title>",
        "<style>body{font-family:sans-serif;margin:2em;max-width:70em}table{border-collapse:"
        "collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:.25em .6em;text-align:right}"
        "th{background:#eee}img{max-width:100%}</style></head><body>",
        f"<h1>Campaign report: {html.escape(payload['store'])}</h1>",
        f"<p>mu by {html.escape(', '.join(by))}; {html.escape(payload['sd'])} SDs; "
        "orientation in rad, hydration in AU"
        + (f" (bins of {payload['hydration_bin']:g} AU)" if payload.get("hydration_bin") else "")
        + ", load in N (Paper E Sec 3).</p>",
        "<h2>Groups</h2>", _table(payload["groups"], cols)]
    if "predictions" in payload:
        pcols = ["sample", "skin", "normal_load", "hydration", "recordings", "measured",
                 "measured_sd", "sd_basis", "predicted", "adhesion_friction_coefficient",
                 "deformation_friction_coefficient", "residual_sd", "valid", "note"]
        parts += ["<h2>Model beside measurement (held out)</h2>",
                  f"<p>{html.escape(payload['predictions_note'])}.</p>",
                  _table(payload["predictions"], pcols)]
    for name in figures:
        parts.append(f"<figure><img src='{html.escape(name)}' alt='{html.escape(name)}'>"
                     "</figure>")
    parts.append(f"<p><small>tactile-friction {html.escape(provenance['version'])}: "
                 f"<code>{html.escape(provenance['command'])}</code></small></p></body></html>")
    return "\n".join(parts)
