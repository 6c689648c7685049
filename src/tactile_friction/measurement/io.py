"""Reading load-cell recordings (Thesis Ch 4.1.2, Paper E Sec 2.1.1).

The canonical recording is a CSV file with a header row naming ``time``, ``Fx``, ``Fy`` and
``Fz`` with their units in brackets (``time [s],Fx [N],Fy [N],Fz [N]``; ``[mN]`` and ``[ms]``
are honoured), optionally a ``position`` column (``position [mm]``) and a ``hydration`` column
(Corneometer readings in arbitrary units, ``hydration [AU]``, Ch 4.1.2). Lines starting with ``#``
and blank lines are ignored (and still counted, so that errors give the line number as an
editor shows it). Other layouts are read through :class:`ReaderOptions` (column names,
delimiter, units for columns whose header carries none).

A malformed file raises :class:`MeasurementFileError` naming the file, the line and the problem:
a missing column, a non-numeric or empty cell, a time that does not increase, a gap in the
sampling, a saturated sensor, an unknown unit. The file is only read, never modified.
"""

from __future__ import annotations

import io as _io
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..units import InputError, ureg

__all__ = ["ATI_GAMMA_SI_65_5", "MeasurementFileError", "ReaderOptions", "Recording",
           "parse_header_cell", "read_columns", "read_recording", "write_recording"]

#: Sensing ranges of the ATI Gamma SI-65-5 calibration [N] (Fx, Fy, Fz): its resolution,
#: 1/80 N tangential and 1/40 N normal, is the 12.5 mN / 25 mN the thesis reports (Ch 4.1.2).
ATI_GAMMA_SI_65_5 = {"Fx": 65.0, "Fy": 65.0, "Fz": 200.0}

_HEADER = re.compile(r"^\s*(?P<name>[^\[\(]+?)\s*(?:[\[\(]\s*(?P<unit>[^\]\)]*)\s*[\]\)])?\s*$")


class MeasurementFileError(InputError):
    """A recording that cannot be read: the message says file, line and problem."""

    def __init__(self, path, line: int | None, problem: str):
        self.path, self.line, self.problem = str(path), line, problem
        where = f"{path}:{line}" if line is not None else f"{path}"
        super().__init__(f"{where}: {problem}")


@dataclass(frozen=True)
class ReaderOptions:
    """How to read a delimited recording.

    Attributes
    ----------
    delimiter : str or None
        Column separator; None detects one of ``,``, ``;``, tab or whitespace from the header.
    time_column, fx_column, fy_column, fz_column : str
        Header names of the columns (matched case-insensitively, without the unit).
    position_column : str or None
        Name of an optional sliding-position column; ``"auto"`` uses ``position`` if present.
    hydration_column : str or None
        Name of an optional Corneometer column (arbitrary units, no unit needed);
        ``"auto"`` uses ``hydration`` if present.
    units : dict
        Units for columns whose header has none, e.g. ``{"Fz": "mN", "time": "ms"}``
        (keys: time, Fx, Fy, Fz, position).
    gap_factor : float
        A time step larger than this multiple of the median step is a gap.
    allow_gaps : bool
        Report gaps as warnings instead of errors.
    saturation : dict
        Sensing range per force axis [N]; a sample at or beyond 99.9% of it is saturated.
    allow_saturation : bool
        Report saturation as a warning instead of an error.
    """

    delimiter: str | None = None
    time_column: str = "time"
    fx_column: str = "Fx"
    fy_column: str = "Fy"
    fz_column: str = "Fz"
    position_column: str | None = "auto"
    hydration_column: str | None = "auto"
    units: dict = field(default_factory=dict)
    gap_factor: float = 1.5
    allow_gaps: bool = False
    saturation: dict = field(default_factory=lambda: dict(ATI_GAMMA_SI_65_5))
    allow_saturation: bool = False


@dataclass(frozen=True)
class Recording:
    """A load-cell recording in SI: time [s], forces [N], optional position [m]."""

    path: str
    time: np.ndarray
    fx: np.ndarray
    fy: np.ndarray
    fz: np.ndarray
    position: np.ndarray | None = None
    warnings: tuple[str, ...] = ()
    hydration: np.ndarray | None = None       # Corneometer units (AU), Ch 4.1.2

    @property
    def sample_interval(self) -> float:
        """Median time step [s]."""
        return float(np.median(np.diff(self.time))) if self.time.size > 1 else float("nan")

    @property
    def duration(self) -> float:
        """Length of the recording [s]."""
        return float(self.time[-1] - self.time[0]) if self.time.size else 0.0


_COUNT = {2: "two", 3: "three"}
_EXAMPLE_UNIT = {"N": "mN", "s": "ms", "m": "mm", "m^2": "mm^2"}


def _scale(unit_text: str, target: str, path, line: int, column: str) -> float:
    text = unit_text.strip().replace("µ", "u").replace("μ", "u")
    try:
        return float(ureg().Quantity(1.0, text).to(target).magnitude)
    except Exception:
        raise MeasurementFileError(path, line, f"column {column!r}: unknown unit "
                                   f"{unit_text!r} (expected a unit of {target}, e.g. "
                                   f"{_EXAMPLE_UNIT.get(target, target)})") from None


def _detect_delimiter(header: str) -> str | None:
    for d in (",", ";", "\t"):
        if d in header:
            return d
    return None  # whitespace


def parse_header_cell(cell: str) -> tuple[str, str]:
    """Split a header cell ``"name [unit]"`` (or ``"name (unit)"``) into name and unit text.

    Parameters
    ----------
    cell : str
        One cell of a header row; the unit part may be absent (then ``""``).
    """
    m = _HEADER.match(cell)
    if not m:
        return cell.strip(), ""
    return m.group("name").strip(), (m.group("unit") or "").strip()


def read_columns(path, columns: dict[str, tuple[str, str]], *, delimiter: str | None = None,
                 units: dict | None = None, optional: tuple[str, ...] = (),
                 text: tuple[str, ...] = (), allow_empty: tuple[str, ...] = (),
                 min_rows: int = 2):
    """Read named columns of a delimited file with units in its header: the one reader that
    recordings, fitting data, inkpad prints, replica widths and indentation curves use.

    Parameters
    ----------
    path : str or Path
        The file (opened read-only).
    columns : dict
        key -> (header name, SI unit) of each column wanted, e.g.
        ``{"load": ("load", "N"), "area": ("area", "m^2")}``; the unit of a text column is
        ignored.
    delimiter : str or None
        Column separator; detected from the header when None.
    units : dict, optional
        Units for columns whose header has none, by key.
    optional : tuple of str
        Keys that may be absent (returned as None).
    text : tuple of str
        Keys of text columns (a texture name, a skin state): returned as arrays of stripped
        strings, empty cells as ``""``.
    allow_empty : tuple of str
        Numeric keys whose empty cells are read as NaN instead of refused.
    min_rows : int
        Fewest data rows accepted (2 by default: a curve or a signal).

    Returns
    -------
    values : dict
        key -> numpy array in SI (None for an absent optional column).
    line_numbers : numpy.ndarray
        The file line number (1-based) of each data row.
    """
    import pandas as pd

    path = Path(path)
    units = units or {}
    try:
        raw = path.read_text(encoding="utf-8-sig")
    except FileNotFoundError:
        raise MeasurementFileError(path, None, "no such file") from None
    except IsADirectoryError:
        raise MeasurementFileError(path, None, "is a directory, not a file") from None
    except UnicodeDecodeError:
        raise MeasurementFileError(path, None, "not a text file (UTF-8 expected)") from None
    lines = raw.splitlines()
    content = [i for i, line in enumerate(lines)
               if line.strip() and not line.lstrip().startswith("#")]
    if not content:
        raise MeasurementFileError(path, None, "empty file: no header row")
    header_index = content[0]
    header_line = header_index + 1
    delim = delimiter if delimiter is not None else _detect_delimiter(lines[header_index])
    cells = lines[header_index].split(delim) if delim else lines[header_index].split()
    parsed = [parse_header_cell(c) for c in cells]
    lookup = {name.lower(): (i, unit) for i, (name, unit) in enumerate(parsed)}
    where, scales = {}, {}
    for key, (name, target) in columns.items():
        if name.lower() not in lookup:
            if key in optional:
                continue
            raise MeasurementFileError(path, header_line, f"missing column {name!r} (the header "
                                       f"has {', '.join(n for n, _ in parsed)})")
        idx, unit = lookup[name.lower()]
        where[key] = idx
        if key in text:
            continue
        unit = unit or units.get(key, "")
        if not unit and target not in ("", "1"):
            raise MeasurementFileError(path, header_line, f"column {name!r} has no unit: write "
                                       f"it in brackets, e.g. '{name} [{target}]', or give its "
                                       f"unit as an option")
        if target in ("", "1"):
            scales[key] = 1.0       # arbitrary units (Corneometer AU): any label accepted
        else:
            scales[key] = _scale(unit, target, path, header_line, name) if unit else 1.0
    data_index = np.array(content[1:], dtype=np.int64)
    if data_index.size < max(min_rows, 1):
        raise MeasurementFileError(path, header_line + 1, "no data rows" if not data_index.size
                                   else f"fewer than {_COUNT.get(min_rows, min_rows)} data rows")
    body = "\n".join(lines[i] for i in data_index)
    text_cols = {where[k] for k in text if k in where}
    usecols = sorted(set(where.values()))
    try:
        frame = pd.read_csv(_io.StringIO(body), sep=delim if delim else r"\s+", header=None,
                            usecols=usecols, engine="c" if delim else "python",
                            dtype={c: (str if c in text_cols else float) for c in usecols},
                            skip_blank_lines=False, na_filter=True)
    except (ValueError, pd.errors.ParserError):
        frame = None
    if frame is None or frame.shape[0] != data_index.size:
        _locate_bad_cell(path, lines, data_index, delim, where, parsed, text_cols)
    out = {}
    for key, idx in where.items():
        column = frame[idx]
        if idx in text_cols:
            out[key] = column.fillna("").str.strip().to_numpy(dtype=str)
            continue
        values = column.to_numpy(dtype=float)
        bad = np.flatnonzero(np.isnan(values))
        if bad.size and key not in allow_empty:
            raise MeasurementFileError(path, int(data_index[bad[0]]) + 1, "empty or non-numeric "
                                       f"cell in column {parsed[idx][0]!r}")
        out[key] = values * scales[key]
    for key in optional:
        out.setdefault(key, None)
    return out, data_index + 1


def read_recording(path, options: ReaderOptions | None = None) -> Recording:
    """Read a recording; see the module docstring for the layout and the errors.

    Parameters
    ----------
    path : str or Path
        The file (opened read-only).
    options : ReaderOptions, optional
        Layout options; the canonical CSV by default.
    """
    opts = options or ReaderOptions()
    wanted = {"time": (opts.time_column, "s"), "Fx": (opts.fx_column, "N"),
              "Fy": (opts.fy_column, "N"), "Fz": (opts.fz_column, "N")}
    optional: tuple[str, ...] = ()
    if opts.position_column == "auto":
        wanted["position"] = ("position", "m")
        optional = ("position",)
    elif opts.position_column is not None:
        wanted["position"] = (opts.position_column, "m")
    if opts.hydration_column == "auto":
        wanted["hydration"] = ("hydration", "")
        optional = optional + ("hydration",)
    elif opts.hydration_column is not None:
        wanted["hydration"] = (opts.hydration_column, "")
    get, line_of = read_columns(path, wanted, delimiter=opts.delimiter, units=opts.units,
                                optional=optional)
    t = get["time"]
    dt = np.diff(t)
    nonmono = np.flatnonzero(dt <= 0)
    if nonmono.size:
        k = int(nonmono[0]) + 1
        raise MeasurementFileError(path, int(line_of[k]),
                                   f"time does not increase ({t[k]:g} s after {t[k - 1]:g} s)")
    warnings = []
    step = float(np.median(dt))
    gaps = np.flatnonzero(dt > opts.gap_factor * step)
    if gaps.size:
        k = int(gaps[0]) + 1
        msg = (f"gap in the sampling: {dt[k - 1]:.4g} s between {t[k - 1]:g} s and {t[k]:g} s "
               f"(median step {step:.4g} s; {gaps.size} gap(s) in all)")
        if not opts.allow_gaps:
            raise MeasurementFileError(path, int(line_of[k]), msg)
        warnings.append(f"line {int(line_of[k])}: {msg}")
    for key in ("Fx", "Fy", "Fz"):
        limit = opts.saturation.get(key)
        if limit is None:
            continue
        sat = np.flatnonzero(np.abs(get[key]) >= 0.999 * float(limit))
        if sat.size:
            k = int(sat[0])
            msg = (f"saturated sensor: {wanted[key][0]} = {get[key][k]:g} N reaches the "
                   f"{float(limit):g} N range ({sat.size} sample(s))")
            if not opts.allow_saturation:
                raise MeasurementFileError(path, int(line_of[k]), msg)
            warnings.append(f"line {int(line_of[k])}: {msg}")
    return Recording(str(path), t, get["Fx"], get["Fy"], get["Fz"], get.get("position"),
                     tuple(warnings), get.get("hydration"))


def _locate_bad_cell(path, lines, data_index, delim, columns, parsed, text_cols=frozenset()):
    """Slow path: find the first row that does not parse, and say why."""
    width = len(parsed)
    for i in data_index:
        cells = lines[i].split(delim) if delim else lines[i].split()
        if len(cells) < width:
            raise MeasurementFileError(path, int(i) + 1, f"{len(cells)} cells where the header "
                                       f"has {width}")
        for idx in columns.values():
            if idx in text_cols:
                continue
            cell = cells[idx].strip()
            if not cell:
                continue        # an empty cell is judged by the caller (allow_empty)
            try:
                v = float(cell)
            except ValueError:
                raise MeasurementFileError(path, int(i) + 1, f"non-numeric cell {cell!r} in "
                                           f"column {parsed[idx][0]!r}") from None
            if np.isnan(v) or not cell:
                raise MeasurementFileError(path, int(i) + 1, f"empty or non-numeric cell in "
                                           f"column {parsed[idx][0]!r}")
    raise MeasurementFileError(path, None, "could not be parsed as a delimited table")


def write_recording(path, time, fx, fy, fz, *, position=None, force_unit: str = "N",
                    comment: str = "") -> Path:
    """Write a canonical recording CSV, whole or not at all (temporary file, then rename).

    Parameters
    ----------
    path : str or Path
        Destination file.
    time : array_like
        Time [s].
    fx, fy, fz : array_like
        Forces [N]; written in ``force_unit`` (``N`` or ``mN``).
    position : array_like, optional
        Sliding position [m], written in mm.
    force_unit : str
        ``N`` or ``mN``.
    comment : str
        Text written as ``#`` comment lines above the header.
    """
    from ..fileio import write_atomic

    scales = {"N": 1.0, "mN": 1e3}
    if force_unit not in scales:
        raise InputError(f"force_unit = {force_unit!r} is unknown: expected N or mN")
    scale = scales[force_unit]
    cols = [np.asarray(time, float), np.asarray(fx, float) * scale,
            np.asarray(fy, float) * scale, np.asarray(fz, float) * scale]
    header = f"time [s],Fx [{force_unit}],Fy [{force_unit}],Fz [{force_unit}]"
    if position is not None:
        cols.append(np.asarray(position, float) * 1e3)
        header += ",position [mm]"
    buf = _io.StringIO()
    for line in comment.splitlines():
        buf.write(f"# {line}\n")
    np.savetxt(buf, np.column_stack(cols), delimiter=",", header=header, comments="",
               fmt=["%.6f"] + ["%.9g"] * (len(cols) - 1))
    return write_atomic(path, buf.getvalue())
