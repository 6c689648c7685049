"""The validation report: the thesis's published numbers recomputed, with figures."""

from __future__ import annotations

import datetime as _dt
import json
import os
import tempfile
from pathlib import Path

from .checks import CHECKS, CheckResult, CheckSpec, run_checks

__all__ = ["CHECKS", "CheckResult", "CheckSpec", "run_checks", "write_report"]


def _write_atomic(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` whole or not at all (temporary file, then rename)."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def write_report(output: str | os.PathLike, results: list[CheckResult], *, command: str,
                 version: str, figures_progress=None) -> tuple[Path, Path]:
    """Render the figures and write ``report.html`` and ``validation.json`` into ``output``."""
    from .figures import render_all
    from .html import build_html

    out = Path(output)
    out.mkdir(parents=True, exist_ok=True)
    figures = render_all(progress=figures_progress)
    date = _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%d %H:%M UTC")
    html_path = out / "report.html"
    json_path = out / "validation.json"
    payload = {"version": version, "date": date, "command": command,
               "agrees": all(r.agrees for r in results),
               "checks": [r.as_json() for r in results],
               "figures": [name for name, _, _ in figures]}
    _write_atomic(json_path, json.dumps(payload, indent=2))
    _write_atomic(html_path, build_html(results, figures, version=version, date=date,
                                        command=command))
    return html_path, json_path
