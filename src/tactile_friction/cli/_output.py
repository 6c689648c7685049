"""What every ``tactile`` command writes: JSON with provenance, tables, files written whole.

One place for the output rules of the conventions page: JSON is standard JSON in SI (a missing
or non-finite value is ``null``, never ``NaN``) and records the package version and the
shell-quoted command; files are written to a temporary path beside the target and moved into
place; plots are drawn with matplotlib's non-interactive Agg backend.
"""

from __future__ import annotations

import json
import math
import shlex
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from .. import __version__
from ..fileio import write_atomic

__all__ = ["emit_json", "format_quantity", "jsonable", "provenance", "provenance_comment",
           "table", "use_agg_backend", "write_file", "write_json_file"]


def provenance(argv: Sequence[str]) -> dict[str, str]:
    """The version and command that made an output, recorded the same way in every output
    (JSON on stdout, ``analysis.json``, ``validation.json``, netCDF attributes, finger files).

    Parameters
    ----------
    argv : sequence of str
        The command-line arguments after ``tactile``.
    """
    return {"version": __version__,
            "command": "tactile " + " ".join(shlex.quote(str(a)) for a in argv)}


def jsonable(value):
    """``value`` as plain JSON types: numpy arrays and scalars to lists and numbers, tuples to
    lists, paths to text, and NaN or infinite floats to None.

    Parameters
    ----------
    value : object
        A result payload (dicts, lists, numpy arrays, dataclass ``as_json`` output).
    """
    if isinstance(value, dict):
        return {str(k): jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return jsonable(value.tolist())
    if isinstance(value, (np.bool_, bool)):
        return bool(value)
    if isinstance(value, (np.integer, int)):
        return int(value)
    if isinstance(value, (np.floating, float)):
        return float(value) if math.isfinite(value) else None
    if isinstance(value, Path):
        return str(value)
    return value


def _json_text(payload: dict, argv: Sequence[str]) -> str:
    return json.dumps(jsonable({**payload, **provenance(argv)}), indent=2, allow_nan=False) + "\n"


def provenance_comment(argv: Sequence[str]) -> str:
    """The provenance as the ``#`` lines that head every CSV output (readers skip them).

    Parameters
    ----------
    argv : sequence of str
        The command-line arguments after ``tactile``.
    """
    p = provenance(argv)
    return f"# tactile-friction {p['version']}\n# command: {p['command']}\n"


def emit_json(payload: dict, argv: Sequence[str]) -> None:
    """Print ``payload`` with its provenance as standard JSON on stdout.

    Parameters
    ----------
    payload : dict
        The command's result, SI values.
    argv : sequence of str
        The command-line arguments after ``tactile``.
    """
    sys.stdout.write(_json_text(payload, argv))


def write_json_file(path, payload: dict, argv: Sequence[str]) -> Path:
    """Write ``payload`` with its provenance as a JSON file, whole or not at all.

    Parameters
    ----------
    path : str or Path
        Destination.
    payload : dict
        The content.
    argv : sequence of str
        The command-line arguments after ``tactile``.
    """
    return write_atomic(path, _json_text(payload, argv))


def write_file(path, data: str | bytes) -> Path:
    """Write a text or binary output whole or not at all (temporary file, then rename).

    Parameters
    ----------
    path : str or Path
        Destination.
    data : str or bytes
        The content.
    """
    return write_atomic(path, data)


_SCALES = {"m": [(1.0, "m"), (1e-3, "mm"), (1e-6, "um"), (1e-9, "nm")],
           "m^2": [(1.0, "m^2"), (1e-6, "mm^2"), (1e-12, "um^2")],
           "N": [(1.0, "N"), (1e-3, "mN"), (1e-6, "uN")],
           "Pa": [(1e9, "GPa"), (1e6, "MPa"), (1e3, "kPa"), (1.0, "Pa")],
           "N/m": [(1.0, "N/m"), (1e-3, "mN/m")]}


def format_quantity(value, unit: str = "") -> str:
    """A value with a readable SI prefix (``5 um``, ``1.86 MPa``); ``nan`` when not finite.

    Parameters
    ----------
    value : float
        The value in SI.
    unit : str
        Its SI unit (``m``, ``m^2``, ``N``, ``Pa``, ``N/m``; others are printed as given).
    """
    v = float(value)
    if not np.isfinite(v):
        return "nan"
    scales = _SCALES.get(unit)
    if not scales:
        return f"{v:.4g}" + (f" {unit}" if unit and unit != "1" else "")
    for scale, name in scales:
        if abs(v) >= scale * 0.99995:
            return f"{v / scale:.4g} {name}"
    scale, name = scales[-1]
    return f"{v / scale:.4g} {name}"


def table(rows: list[tuple[str, str]], title: str = "") -> str:
    """Two aligned columns (name, value) under an optional title line.

    Parameters
    ----------
    rows : list of (str, str)
        Names and formatted values.
    title : str
        First line.
    """
    width = max(len(k) for k, _ in rows)
    lines = [title] if title else []
    lines += [f"  {k:<{width}}  {v}" for k, v in rows]
    return "\n".join(lines)


def use_agg_backend() -> None:
    """Draw with matplotlib's file-only Agg backend (no display is needed or opened)."""
    import matplotlib

    matplotlib.use("Agg")
