"""The validation report: the thesis's published numbers recomputed, with figures."""

from __future__ import annotations

import datetime as _dt
import json
import os
from pathlib import Path

from ..fileio import write_atomic
from .checks import CheckResult, CheckSpec, Computed, all_checks, run_checks
from .literature import literature_points

__all__ = ["CheckResult", "CheckSpec", "Computed", "all_checks", "literature_points", "run_checks",
           "write_report"]


def write_report(output: str | os.PathLike, results: list[CheckResult], *, command: str,
                 version: str, figures_progress=None) -> tuple[Path, Path]:
    """Render the figures and write ``report.html`` and ``validation.json`` into ``output``.

    Parameters
    ----------
    output : str or path
        Directory to write into (created if missing).
    results : list of CheckResult
        The evaluated checks (:func:`run_checks`).
    command : str
        The command line, recorded in both files.
    version : str
        Package version, recorded in both files.
    figures_progress : callable, optional
        Called with each figure's name after it is rendered.
    """
    from .figures import render_all
    from .html import build_html

    out = Path(output)
    out.mkdir(exist_ok=True)
    figures = render_all(progress=figures_progress)
    date = _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%d %H:%M UTC")
    html_path = out / "report.html"
    json_path = out / "validation.json"
    payload = {"version": version, "date": date, "command": command,
               "agrees": all(r.agrees for r in results),
               "checks": [r.as_json() for r in results],
               "figures": [name for name, _, _ in figures]}
    write_atomic(json_path, json.dumps(payload, indent=2))
    write_atomic(html_path, build_html(results, figures, version=version, date=date,
                                        command=command))
    return html_path, json_path
