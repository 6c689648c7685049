"""What every ``tactile`` command writes: JSON with provenance, tables, files written whole.

One place for the output rules of the conventions page: JSON is standard JSON in SI (a missing
or non-finite value is ``null``, never ``NaN``) and records the package version and the
shell-quoted command; files are written to a temporary path beside the target and moved into
place; plots are drawn with matplotlib's non-interactive Agg backend.
"""

from __future__ import annotations

import contextvars
import errno
import json
import math
import os
import shlex
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .. import __version__
from ..fileio import MANIFEST, write_atomic
from ..units import InputError

__all__ = ["OutputPolicy", "captured_streams", "check_output", "columns", "current_policy", "emit_json",
           "format_quantity", "jsonable", "number", "output_policy", "provenance",
           "provenance_comment", "reset_output_policy", "stderr", "stdout", "table",
           "use_agg_backend", "write_file", "write_json_file", "written_by_tactile"]


#: Argument names that are outputs of a command (never taken as its inputs).
OUTPUT_DESTS = frozenset({"output", "plot", "csv"})


@dataclass(frozen=True)
class OutputPolicy:
    """The output rules of the running command (conventions page, Files): the inputs an
    output may not replace, and whether ``--overwrite`` was given."""

    inputs: tuple[Path, ...] = ()
    overwrite: bool = False


_POLICY: contextvars.ContextVar[OutputPolicy | None] = contextvars.ContextVar(
    "tactile_output_policy", default=None)
_NO_POLICY = OutputPolicy()


def output_policy(args) -> contextvars.Token:
    """Set the output rules for a parsed command: every argument that names an existing file
    (other than the outputs themselves) is an input. Returns the token to reset them.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line.
    """
    inputs = []
    for key, value in vars(args).items():
        if key in OUTPUT_DESTS or key in ("argv", "run", "help_parser"):
            continue
        for v in value if isinstance(value, (list, tuple)) else [value]:
            if isinstance(v, str) and v and len(v) < 4096:
                try:
                    p = Path(v)
                    if p.is_file():
                        inputs.append(p.resolve())
                except (OSError, ValueError):
                    pass
    return _POLICY.set(OutputPolicy(tuple(inputs), bool(getattr(args, "overwrite", False))))


def written_by_tactile(path) -> bool:
    """Whether an existing file records tactile as its maker (the provenance every output
    carries: a ``# tactile-friction`` CSV header, ``"command": "tactile ..."`` in JSON, the
    netCDF and TOML attributes, the PNG ``Software`` text), or is a folder of tactile outputs.

    Parameters
    ----------
    path : str or os.PathLike
        The existing file or folder.
    """
    p = Path(path)
    if p.is_dir():
        return (p / MANIFEST).is_file()
    try:
        with open(p, "rb") as fh:
            head = fh.read(1 << 16)
    except OSError:
        return False
    return (b"tactile-friction" in head or b'"command": "tactile ' in head
            or b"command = \"tactile " in head or b"tactile sweep" in head)


def check_output(path, *, inputs: Sequence = ()) -> Path:
    """Refuse an output path that is an input of the command, a folder where a file is meant,
    or an existing file tactile did not write (without ``--overwrite``).

    Parameters
    ----------
    path : str or os.PathLike
        The output file.
    inputs : sequence of path
        More inputs than the command's arguments (e.g. the recordings of a store).
    """
    p = Path(path)
    policy = _POLICY.get() or _NO_POLICY
    target = p.resolve()
    if any(target == Path(i).resolve() for i in (*policy.inputs, *inputs)):
        raise InputError(f"{path}: is an input of this command; an output never replaces an "
                         "input (choose another name)")
    if p.is_dir():
        raise IsADirectoryError(errno.EISDIR, "is a folder: give a file name", str(path))
    if p.exists() and not policy.overwrite and not written_by_tactile(p):
        raise InputError(f"{path} exists and was not written by tactile: give --overwrite to "
                         "replace it, or another name")
    return p


def reset_output_policy(token: contextvars.Token) -> None:
    """Restore the output rules from before :func:`output_policy`.

    Parameters
    ----------
    token : contextvars.Token
        What :func:`output_policy` returned.
    """
    _POLICY.reset(token)


def current_policy() -> OutputPolicy:
    """The output rules of the running command."""
    return _POLICY.get() or _NO_POLICY


_STDOUT: contextvars.ContextVar = contextvars.ContextVar("tactile_stdout", default=None)
_STDERR: contextvars.ContextVar = contextvars.ContextVar("tactile_stderr", default=None)


def stdout():
    """Where a command prints its result: ``sys.stdout``, or the stream of
    :func:`captured_streams` (the web API runs commands in threads of one process, where
    redirecting ``sys.stdout`` would mix their outputs)."""
    return _STDOUT.get() or sys.stdout


def stderr():
    """Where a command prints its errors and notes (see :func:`stdout`)."""
    return _STDERR.get() or sys.stderr


class captured_streams:  # noqa: N801 - used as a context manager, like contextlib's
    """Send this thread's command output to ``out`` and ``err`` (context manager).

    Parameters
    ----------
    out, err : io.TextIOBase
        The streams.
    """

    def __init__(self, out, err):
        self.out, self.err = out, err

    def __enter__(self):
        self.tokens = (_STDOUT.set(self.out), _STDERR.set(self.err))
        return self

    def __exit__(self, *exc):
        _STDOUT.reset(self.tokens[0])
        _STDERR.reset(self.tokens[1])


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
    stdout().write(_json_text(payload, argv))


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
    check_output(path)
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
    check_output(path)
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
    if value is None:
        return "n/a"
    v = float(value)
    if not np.isfinite(v):
        return "n/a"
    scales = _SCALES.get(unit)
    if not scales:
        return f"{v:.4g}" + (f" {unit}" if unit and unit != "1" else "")
    for scale, name in scales:
        if abs(v) >= scale * 0.99995:
            return f"{v / scale:.4g} {name}"
    scale, name = scales[-1]
    return f"{v / scale:.4g} {name}"


def number(value, spec: str = ".4g") -> str:
    """``value`` formatted with ``spec``, or ``n/a`` when it is missing or not finite (a
    table never fails on a result the validity flags mark).

    Parameters
    ----------
    value : float or None
        The value.
    spec : str
        A format specification (``.3f``).
    """
    if value is None:
        return "n/a"
    v = float(value)
    return format(v, spec) if math.isfinite(v) else "n/a"


def columns(cols: list[tuple[str, list[str]]], indent: str = "  ") -> str:
    """Aligned columns under their headers: ``cols`` is ``[(header, cells), ...]``, every
    column with one cell per row; numbers are right-aligned, so is every column.

    Parameters
    ----------
    cols : list of (str, list of str)
        The columns.
    indent : str
        What each line starts with.
    """
    widths = [max([len(h), *map(len, cells)]) for h, cells in cols]
    lines = [indent + "  ".join(f"{h:>{w}}" for (h, _), w in zip(cols, widths, strict=True))]
    n = len(cols[0][1]) if cols else 0
    for i in range(n):
        lines.append(indent + "  ".join(f"{cells[i]:>{w}}"
                                        for (_, cells), w in zip(cols, widths, strict=True)))
    return "\n".join(lines)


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
    """Draw with matplotlib's file-only Agg backend (no display is needed or opened).

    Matplotlib is not imported for this (a command that draws nothing never loads it): when it
    is not loaded yet, ``MPLBACKEND`` tells it the backend to take on import.
    """
    if "matplotlib" in sys.modules:
        sys.modules["matplotlib"].use("Agg")
    else:
        os.environ["MPLBACKEND"] = "Agg"
