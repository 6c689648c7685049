"""Reading load-cell recordings (Thesis Ch 4.1.2, Paper E Sec 2.1.1).

The canonical recording is a CSV file with a header row naming ``time``, ``Fx``, ``Fy`` and
``Fz`` with their units in brackets (``time [s],Fx [N],Fy [N],Fz [N]``; ``[mN]`` and ``[ms]``
are honoured), optionally a ``position`` column (``position [mm]``) and a ``hydration`` column
(Corneometer readings in arbitrary units, ``hydration [AU]``, Ch 4.1.2). Lines starting with ``#``
and blank lines are ignored (and still counted, so that errors give the line number as an
editor shows it). Other layouts are read through :class:`ReaderOptions` (column names,
delimiter, units, decimal comma).

What is read as well: UTF-8 with or without a byte-order mark, UTF-16 with one, and Latin-1
(a file that is not UTF-8, with a warning); LF, CRLF or CR line ends; quoted header cells
(``"time [s]","Fx [N]"``); columns aligned by several spaces or tabs; decimal commas when the
separator is ``;`` or a tab (``0,01;0,5`` as European spreadsheets export them; never with ``,``
as the separator).

A malformed file raises :class:`MeasurementFileError` naming the file, the line and the problem,
and (for a recording) the option that reads it: a missing or duplicated column, a column
without a unit (``--time-unit``, ``--force-unit``), a non-numeric or empty cell, or a row with
cells beyond the header (``--skip-bad-rows``), a time that does not increase, a gap longer than
``fill_gaps`` sampling periods (``--allow-gaps``; shorter gaps are dropped samples, filled by
linear interpolation with a warning), a saturated sensor (``--allow-saturation``), an unknown
unit, a normal force that is zero throughout. Warned about: a normal force that is negative
while loaded (flipped, ``--normal-force-sign``) or never reaches a load, a sensor that was not
tared (the reading where the finger is off the sensor; ``--tare`` subtracts it), a sampling rate
outside 10 Hz-100 kHz (a time column in another unit than its header says: ``--time-unit``).
The file is only read, never modified.
"""

from __future__ import annotations

import codecs
import csv
import functools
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

#: Normal load [N] below which a sample is unloaded: the default ``min_normal_load`` of the
#: stroke analysis (4x the 25 mN normal resolution).
_LOADED = 0.1
#: Smallest unloaded reading reported as an untared offset [N]: two resolution steps of the
#: ATI Gamma (25 mN normal, 12.5 mN tangential, Ch 4.1.2); one step is within what the
#: estimate from a short unloaded phase can tell.
_OFFSET_SHOWN = {"Fz": 0.05, "Fx": 0.025, "Fy": 0.025}
#: Plausible sampling rates of a load cell [Hz].
_RATES = (10.0, 1e5)
#: A longer recording [s] (one day) has a time column in another unit than its header says.
_LONGEST = 86400.0
#: Samples (evenly strided) from which percentiles, noise and ranges of the forces are taken.
_SUBSAMPLE = 1 << 14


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
        Column separator; None detects one of ``,``, ``;``, tab or whitespace (several spaces
        or tabs align the columns) from the header.
    time_column, fx_column, fy_column, fz_column : str
        Header names of the columns (matched case-insensitively, without the unit).
    position_column : str or None
        Name of an optional sliding-position column; ``"auto"`` uses ``position`` if present.
    hydration_column : str or None
        Name of an optional Corneometer column (arbitrary units, no unit needed);
        ``"auto"`` uses ``hydration`` if present.
    units : dict
        Units of columns, e.g. ``{"Fz": "mN", "time": "ms"}`` (keys: time, Fx, Fy, Fz,
        position): needed for a column whose header has none, and taking precedence over
        the header's (with a warning when they differ).
    gap_factor : float
        A time step larger than this multiple of the median step is a gap.
    fill_gaps : float
        Gaps of at most this many sampling periods are dropped samples, filled by linear
        interpolation in every column (with a warning counting them); 0 fills none.
    allow_gaps : bool
        Report longer gaps as warnings instead of errors (they are not filled).
    saturation : dict
        Sensing range per force axis [N]; a sample at or beyond 99.9% of it is saturated.
    allow_saturation : bool
        Report saturation as a warning instead of an error.
    normal_force_sign : {"auto", "positive", "negative"}
        The sign of Fz under load: ``negative`` flips Fz (a compression-negative sensor);
        ``auto`` flips it, with a warning, when the loaded part is negative (the samples of
        largest ``|Fz|``, the 0.1th percentile against the 99.9th, are negative).
    tare : bool
        Subtract the unloaded reading of each axis (the median over the samples where the
        finger is off the sensor, at the start or end of the recording) and say so; without
        it an unloaded reading beyond the sensor resolution is reported as a warning.
    skip_bad_rows : bool
        Leave out rows with an empty or non-numeric cell or with cells beyond the header
        (with a warning counting them) instead of refusing the file.
    decimal : str or None
        Decimal mark: ``"."`` or ``","``; None detects a decimal comma when the separator is
        ``;`` or a tab and the numbers of the first rows have commas and no points.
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
    normal_force_sign: str = "auto"
    tare: bool = False
    skip_bad_rows: bool = False
    fill_gaps: float = 5.0
    decimal: str | None = None

    def __post_init__(self):
        if self.normal_force_sign not in ("auto", "positive", "negative"):
            raise InputError(f"normal_force_sign = {self.normal_force_sign!r} is unknown: "
                             "expected auto, positive or negative")
        if not (isinstance(self.fill_gaps, (int, float)) and self.fill_gaps >= 0):
            raise InputError(f"fill_gaps = {self.fill_gaps!r} is out of range: expected a "
                             "number of sampling periods >= 0")
        if self.decimal not in (None, ".", ","):
            raise InputError(f"decimal = {self.decimal!r} is unknown: expected '.' or ','")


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
        """Median time step [s] (kept from the check of the sampling when read from a file)."""
        known = self.__dict__.get("_sample_interval")
        if known is not None:
            return known
        if self.time.size < 2:
            return float("nan")
        return _median(np.diff(self.time))

    @property
    def duration(self) -> float:
        """Length of the recording [s]."""
        return float(self.time[-1] - self.time[0]) if self.time.size else 0.0


def _median(x) -> float:
    """``numpy.median`` of a 1-D array, which it may reorder. A regularly sampled recording has
    only a few distinct time steps: a middle value guessed from a subsample is checked by
    counting (two passes) and only otherwise is the array partitioned."""
    n = x.size
    if n < 4096 or not np.isfinite(x.sum()):
        return float(np.median(x, overwrite_input=True))
    sub = x[:: n // 1001]
    guess = np.partition(sub, sub.size // 2)[sub.size // 2]      # an element of x
    below, upto = int(np.count_nonzero(x < guess)), int(np.count_nonzero(x <= guess))
    middle = [(n - 1) // 2, n // 2]                 # one order statistic, or two to average
    if all(below <= k < upto for k in middle):
        return float(guess)
    return float(np.median(x, overwrite_input=True))


@dataclass(frozen=True)
class _Hints:
    """The options that fix a problem, named in the messages of :func:`read_recording`
    (:func:`read_columns` serves other commands, whose messages name none)."""

    columns: dict           # key -> option naming the column
    units: dict             # key -> option giving the column's unit
    skip: str               # option leaving out bad rows
    decimal: str            # option giving the decimal mark


_RECORDING_HINTS = _Hints(
    columns={"time": "--time-column", "Fx": "--fx-column", "Fy": "--fy-column",
             "Fz": "--fz-column", "position": "--position-column"},
    units={"time": "--time-unit", "Fx": "--force-unit", "Fy": "--force-unit",
           "Fz": "--force-unit", "position": "--position-unit"},
    skip="--skip-bad-rows", decimal="--decimal")


def _row_hint(hints) -> str:
    return (f"; correct the row, or give {hints.skip} to leave out such rows" if hints
            else "")


_COUNT = {2: "two", 3: "three"}
_EXAMPLE_UNIT = {"N": "mN", "s": "ms", "m": "mm", "m^2": "mm^2"}


def _scale(unit_text: str, target: str, path, line: int, column: str, flag=None) -> float:
    factor = _unit_factor(_unit_text(unit_text), target)
    if factor is None:
        raise MeasurementFileError(path, line, f"column {column!r}: unknown unit "
                                   f"{unit_text!r} (expected a unit of {target}, e.g. "
                                   f"{_EXAMPLE_UNIT.get(target, target)})"
                                   + (f"; give its unit with {flag}" if flag else ""))
    return factor


def _unit_text(text: str) -> str:
    return text.strip().replace("µ", "u").replace("μ", "u")


@functools.lru_cache(maxsize=256)
def _unit_factor(text: str, target: str) -> float | None:
    """SI factor of a unit, None for an unknown one (remembered: the same few units recur)."""
    try:
        return float(ureg().Quantity(1.0, text).to(target).magnitude)
    except Exception:
        return None


#: Blanks around a tab, or a tab after another blank, between two cells: columns aligned by
#: whitespace rather than separated by single tabs.
_ALIGNED_TABS = re.compile(r"\S(?:\t[ \t]+| +\t)")


def _detect_delimiter(header: str) -> str | None:
    for d in (",", ";"):
        if d in header:
            return d
    if "\t" in header and not _ALIGNED_TABS.search(header):
        return "\t"
    return None  # whitespace


#: A header cell of a whitespace-separated file: a name without blanks, and its unit.
_TOKEN = re.compile(r"[^\s\[\(]+(?:\s*[\[\(][^\]\)]*[\]\)])?")
_UNIT_GROUP = re.compile(r"[\[\(][^\]\)]*[\]\)]")


def _whitespace_cells(header: str) -> list[str]:
    """Cells of a header whose columns are separated by whitespace. Columns aligned by several
    spaces or tabs may have names with single spaces (``time [s]    Fx [N]``); otherwise each
    cell is a name without blanks with its unit (``time [s] Fx [N]``, ``time(s) Fx(N)``)."""
    text = header.strip()
    if "\t" in text or "  " in text:
        out = []
        for piece in re.split(r"\s*\t\s*| {2,}", text):
            out.extend(_TOKEN.findall(piece) if len(_UNIT_GROUP.findall(piece)) > 1
                       else [piece])
        return out
    return _TOKEN.findall(text) or [text]


def _header_cells(header: str, delim: str | None) -> list[str]:
    if delim is None:
        cells = _whitespace_cells(header)
    elif '"' in header and len(delim) == 1:
        cells = next(csv.reader([header], delimiter=delim, skipinitialspace=True))
    else:
        cells = header.split(delim)
    return [_unquote(c) for c in cells]


def _unquote(cell: str) -> str:
    s = cell.strip()
    if len(s) >= 2 and s[0] == s[-1] == '"':
        return s[1:-1]
    return cell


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

    The data rows are parsed in one pass of the pandas C parser straight from the file; the
    lines are not split in Python. File line numbers are worked out only when they are needed
    (an error, a warning, or the ``line_numbers`` returned here). A file the fast parse cannot
    take exactly as the rules above say (non-ASCII or quoted data rows, ``#`` after the start
    of a line, unusual line breaks, UTF-16 or Latin-1) is read line by line instead, with the
    same result. A data row with a non-blank cell beyond the header's is refused (an empty
    one, a separator at the end of the line, is not).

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
        Units of columns by key: for a header without one, and before the header's.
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
    table = _read_table(path, columns, delimiter=delimiter, units=units, optional=optional,
                        text=text, allow_empty=allow_empty, min_rows=min_rows)
    return table.values, table.line_numbers()


class _Table:
    """Columns read from a file, and the file line of each row (found only when asked)."""

    def __init__(self, values: dict, rows: int, lines=None, body=None, path=None, notes=()):
        self.values, self.rows = values, rows
        self._lines, self._body, self._path = lines, body, path
        self.notes = list(notes)           # warnings about how the file was read

    def line_numbers(self) -> np.ndarray:
        if self._lines is None:
            self._lines = _content_lines(self._path, self._body)
        return self._lines

    def line(self, row: int) -> int:
        """The file line (1-based) of data row ``row``."""
        lines = self.line_numbers()
        if lines.size != self.rows:         # cannot happen: the fast parse keeps every row
            raise MeasurementFileError(self._path, None, "could not be parsed as a delimited "
                                       "table")
        return int(lines[row])


@dataclass(frozen=True)
class _Body:
    """Where the data rows of a file start, as found by :func:`_prescan`."""

    header: str             # the header line
    header_index: int       # its 0-based line index
    offset: int             # byte offset of the line after the header
    comments: bool          # '#' comment lines among the data rows
    delimiters: int | None = None       # separators counted in the data rows (when asked)
    sample: str = ""        # the first data rows (to recognise a decimal comma)


#: Bytes read at a time when scanning a file (small enough to stay in the CPU cache).
_SCAN_BYTES = 1 << 18
#: Bytes of the first data rows kept to recognise a decimal comma.
_SAMPLE_BYTES = 1 << 16
#: Bytes that make the line-by-line reader necessary: a quote (pandas would join lines), and
#: characters that Python's ``str.splitlines``/``str.strip`` treat as line breaks or blanks
#: while the C parser does not.
_EXOTIC = (b'"', b"\x0b", b"\x0c", b"\x1c", b"\x1d", b"\x1e", b"\x1f")


def _has_exotic(block: bytes) -> bool:
    """Whether ``block`` holds one of :data:`_EXOTIC` (each a memchr-speed search)."""
    return (b'"' in block or b"\x0b" in block or b"\x0c" in block or b"\x1c" in block
            or b"\x1d" in block or b"\x1e" in block or b"\x1f" in block)


def _prescan(path: Path, count=None) -> _Body | None:
    """Find the header and check that the data rows can go straight to the C parser.

    Returns None when the file needs the line-by-line reader (see :func:`read_columns`).
    Reads the file once, a cache-sized block at a time, keeping nothing of it but the first
    data rows. ``count(header)`` may name a separator byte to count in the data rows (a row
    with cells beyond the header shows as a surplus); it must not raise.
    """
    with open(path, "rb") as fh:
        index = 0
        while True:
            raw = fh.readline()
            if not raw:
                return None                  # no header row: the exact reader says so
            if index == 0 and raw.startswith((codecs.BOM_UTF16_LE, codecs.BOM_UTF16_BE)):
                return None                  # UTF-16
            try:
                line = raw.decode("utf-8-sig" if index == 0 else "utf-8")
            except UnicodeDecodeError:
                return None
            parts = line.splitlines()
            if len(parts) > 1:
                return None                  # a line break other than \n or \r\n
            line = parts[0] if parts else ""
            if line.strip() and not line.lstrip().startswith("#"):
                break
            index += 1
        offset = fh.tell()
        byte = count(line) if count is not None else None
        delimiters = 0 if byte is not None else None
        sample = b""
        prev = raw[-1:]
        comments = False
        pending_cr = False
        while True:
            block = fh.read(_SCAN_BYTES)
            if not block:
                break
            a = np.frombuffer(block, dtype=np.uint8)
            if pending_cr and a[0] != 10:
                return None
            if a.max() >= 0x80 or _has_exotic(block):
                return None
            if b"\r" in block:
                cr = a[:-1] == 13
                if (cr & (a[1:] != 10)).any():
                    return None              # a lone carriage return
            pending_cr = a[-1] == 13
            if b"#" in block:
                at = np.flatnonzero(a == 35)
                before = a[np.maximum(at - 1, 0)]
                if at[0] == 0:
                    before[0] = prev[0] if prev else 10
                if (before != 10).any():
                    return None              # '#' inside a line
                comments = True
            if byte is not None:
                delimiters += int(np.count_nonzero(a == byte))
            if len(sample) < _SAMPLE_BYTES:
                sample += block[:_SAMPLE_BYTES - len(sample)]
            prev = block[-1:]
        if pending_cr:
            return None
    return _Body(line, index, offset, comments, delimiters, sample.decode("ascii"))


def _blocks_of_lines(path, body: _Body):
    """The data part of a file as uint8 arrays of whole lines, a scan block at a time, with
    the number of lines before each."""
    base = body.header_index + 1          # lines before the current block
    with open(path, "rb") as fh:
        fh.seek(body.offset)
        rest = b""
        while True:
            block = fh.read(_SCAN_BYTES)
            data = rest + block
            if not data:
                break
            if block:
                cut = data.rfind(b"\n") + 1
                data, rest = data[:cut], data[cut:]
                if not data:
                    continue
            else:
                rest = b""
            a = np.frombuffer(data, dtype=np.uint8)
            ends = np.flatnonzero(a == 10)
            if ends.size == 0 or ends[-1] != a.size - 1:
                ends = np.append(ends, a.size)          # the last line has no line break
            starts = np.concatenate([[0], ends[:-1] + 1])
            yield base, a, starts, ends
            base += ends.size
            if not block:
                break


def _content_lines(path, body: _Body) -> np.ndarray:
    """File line numbers (1-based) of the data rows after the header: the lines that are
    neither blank nor ``#`` comments. For files that passed :func:`_prescan` (ASCII, ``#`` only
    at the start of a line), vectorised over blocks of whole lines."""
    out = []
    for base, a, starts, ends in _blocks_of_lines(path, body):
        blank = (a == 32) | (a == 9) | (a == 10) | (a == 13)
        filled = np.concatenate([[0], np.cumsum(~blank, dtype=np.int64)])
        content = filled[ends] > filled[starts]
        first = a[np.minimum(starts, a.size - 1)]
        content &= first != 35
        out.append(base + 1 + np.flatnonzero(content))
    return np.concatenate(out) if out else np.zeros(0, dtype=np.int64)


def _excess_row(path, body: _Body, delim, width: int) -> tuple[int, int] | None:
    """The first data row (file line, cells) with a non-blank cell beyond the ``width`` of the
    header, vectorised over blocks of whole lines (files that passed :func:`_prescan`)."""
    for base, a, starts, ends in _blocks_of_lines(path, body):
        blank = (a == 32) | (a == 9) | (a == 10) | (a == 13)
        comment = a[np.minimum(starts, a.size - 1)] == 35
        if delim is None:
            # a token starts at a non-blank after a blank (a line break counts as one)
            begins = ~blank
            begins[1:] &= blank[:-1]
            total = np.concatenate([[0], np.cumsum(begins, dtype=np.int64)])
            cells = total[ends] - total[starts]
            bad = np.flatnonzero((cells > width) & ~comment)
        else:
            sep = a == ord(delim)
            total = np.concatenate([[0], np.cumsum(sep, dtype=np.int64)])
            cells = total[ends] - total[starts] + 1
            long = np.flatnonzero((cells > width) & ~comment)
            if not long.size:
                continue
            # the separator that opens the first surplus cell, and what follows it
            opening = np.flatnonzero(sep)[total[starts[long]] + width - 1]
            filled = np.concatenate([[0], np.cumsum(~blank & ~sep, dtype=np.int64)])
            bad = long[filled[ends[long]] > filled[opening + 1]]
        if bad.size:
            k = int(bad[0])
            return base + 1 + k, int(cells[k])
    return None


def _cells(line: str, delim) -> list[str]:
    return line.split(delim) if delim else line.split()


def _surplus(cells: list[str], width: int) -> bool:
    """Whether a row's cells go beyond the header's with a non-blank one."""
    return len(cells) > width and any(c.strip() for c in cells[width:])


def _excess_message(cells: int, width: int, hints) -> str:
    return f"{cells} cells where the header has {width}{_row_hint(hints)}"


def _header_columns(path, header: str, header_line: int, columns, delimiter, units, optional,
                    text, *, hints=None, notes=None):
    """Delimiter, header cells, column index and SI scale of every wanted key."""
    delim = delimiter if delimiter is not None else _detect_delimiter(header)
    parsed = [parse_header_cell(c) for c in _header_cells(header, delim)]
    lookup: dict[str, list] = {}
    for i, (name, unit) in enumerate(parsed):
        lookup.setdefault(name.lower(), []).append((i, unit))
    where, scales = {}, {}
    for key, (name, target) in columns.items():
        found = lookup.get(name.lower())
        flag = hints.columns.get(key) if hints else None
        if not found:
            if key in optional:
                continue
            raise MeasurementFileError(path, header_line, f"missing column {name!r} (the header "
                                       f"has {', '.join(n for n, _ in parsed)})"
                                       + (f"; name the column with {flag}" if flag else ""))
        if len(found) > 1:
            raise MeasurementFileError(path, header_line, f"duplicate column {name!r}: columns "
                                       f"{', '.join(str(i + 1) for i, _ in found)} of the header "
                                       "have that name, so which one to read is ambiguous"
                                       + (f"; rename all but one, or read another column with "
                                          f"{flag}" if flag else ""))
        idx, header_unit = found[0]
        where[key] = idx
        if key in text:
            continue
        given = units.get(key, "")
        unit = given or header_unit
        unit_flag = hints.units.get(key) if hints else None
        if not unit and target not in ("", "1"):
            raise MeasurementFileError(path, header_line, f"column {name!r} has no unit: write "
                                       f"it in brackets, e.g. '{name} [{target}]', or give its "
                                       + (f"unit with {unit_flag}" if unit_flag
                                          else "unit as an option"))
        if target in ("", "1"):
            scales[key] = 1.0       # arbitrary units (Corneometer AU): any label accepted
            continue
        scales[key] = _scale(unit, target, path, header_line, name, unit_flag)
        if (given and header_unit and notes is not None
                and _unit_text(given) != _unit_text(header_unit)
                and _unit_factor(_unit_text(header_unit), target) != scales[key]):
            notes.append(f"column {name!r} read in {given} as "
                         f"{unit_flag + ' says' if unit_flag else 'the options say'}, not in "
                         f"the [{header_unit}] of its header")
    return delim, parsed, where, scales


_NUMBER = r"[ ]*[-+]?(?:\d+{0}\d*|{0}\d+)(?:[eE][-+]?\d+)?[ ]*(?=[;\t\r]|$)"
_DECIMAL_COMMA = re.compile(r"(?:^|[;\t])" + _NUMBER.format(","), re.M)
_DECIMAL_POINT = re.compile(r"(?:^|[;\t])" + _NUMBER.format(r"\."), re.M)


def _detect_decimal(sample: str, delim) -> str:
    """``","`` when the separator is ``;`` or a tab and the numbers of the first data rows
    have decimal commas and no decimal points; ``"."`` otherwise."""
    if delim not in (";", "\t") or "," not in sample:
        return "."
    if _DECIMAL_COMMA.search(sample) and not _DECIMAL_POINT.search(sample):
        return ","
    return "."


def _to_float(cell: str, decimal: str) -> float:
    """A cell as the C parser reads it (ValueError for a non-numeric one)."""
    if decimal == ",":
        if "." in cell:
            raise ValueError(cell)
        cell = cell.replace(",", ".")
    return float(cell)


def _parse_options(delim, where, text_cols, decimal=".", width=None):
    """Keyword arguments of ``pandas.read_csv``. With every column of the header wanted
    (``width`` given), no ``usecols``: the parser itself then refuses a row longer than the
    first."""
    usecols = sorted(set(where.values()))
    if width is not None and usecols == list(range(width)):
        usecols = None
    return dict(sep=delim if delim else r"\s+", header=None, usecols=usecols,
                engine="c" if delim else "python", decimal=decimal,
                dtype={c: (str if c in text_cols else float)
                       for c in (usecols if usecols is not None else range(width))},
                na_filter=True)


def _too_few_rows(path, header_line: int, rows: int, min_rows: int):
    if rows < max(min_rows, 1):
        raise MeasurementFileError(path, header_line + 1, "no data rows" if not rows
                                   else f"fewer than {_COUNT.get(min_rows, min_rows)} data rows")


def _read_table(path, columns, *, delimiter=None, units=None, optional=(), text=(),
                allow_empty=(), min_rows=2, skip_bad_rows=False, decimal=None,
                hints=None) -> _Table:
    """:func:`read_columns`, with the file line numbers left to be found when asked (and, for
    :func:`read_recording`, rows to leave out, a decimal mark and the options to name)."""
    import pandas as pd

    path = Path(path)
    units = units or {}
    kw = dict(delimiter=delimiter, units=units, optional=optional, text=text,
              allow_empty=allow_empty, min_rows=min_rows, skip_bad_rows=skip_bad_rows,
              decimal=decimal, hints=hints)

    def count(header):
        """The separator byte to count: when only some columns are parsed (the parser then
        ignores cells beyond the header's)."""
        try:
            delim, parsed, where, _ = _header_columns(path, header, 0, columns, delimiter,
                                                      units, optional, text)
        except MeasurementFileError:
            return None                     # said after the scan, as the rules order it
        if delim is None or len(delim) != 1 or ord(delim) >= 0x80:
            return None
        return None if sorted(set(where.values())) == list(range(len(parsed))) else ord(delim)

    try:
        body = _prescan(path, count)
    except FileNotFoundError:
        raise MeasurementFileError(path, None, "no such file") from None
    except IsADirectoryError:
        raise MeasurementFileError(path, None, "is a directory, not a file") from None
    if body is None:
        return _read_table_by_lines(path, columns, **kw)
    header_line = body.header_index + 1
    notes: list[str] = []
    delim, parsed, where, scales = _header_columns(path, body.header, header_line, columns,
                                                   delimiter, units, optional, text,
                                                   hints=hints, notes=notes)
    width = len(parsed)
    text_cols = {where[k] for k in text if k in where}
    mark = decimal or _detect_decimal(body.sample, delim)
    try:
        with open(path, "rb") as fh:
            fh.seek(body.offset)
            frame = pd.read_csv(fh, encoding="utf-8", skip_blank_lines=True,
                                comment="#" if body.comments else None,
                                **_parse_options(delim, where, text_cols, mark, width))
    except (ValueError, IndexError, pd.errors.ParserError):   # IndexError: pandas on odd rows
        frame = None
    if frame is not None and not set(where.values()) <= set(frame.columns):
        frame = None                    # the first rows are shorter than the header
    if frame is None:
        if not skip_bad_rows and not (delim and not delim.strip()):
            # (a line of tabs may be what failed)
            _locate_in_file(path, body, delim, where, parsed, text_cols, min_rows, mark,
                            hints)
        # nothing found line by line, or rows to leave out: the line-by-line reader decides
        return _read_table_by_lines(path, columns, **kw)
    table = _Table({}, int(frame.shape[0]), body=body, path=path, notes=notes)
    if delim and not delim.strip() and table.line_numbers().size != table.rows:
        # a whitespace delimiter: a line of tabs is a row to the C parser, blank to the rules
        del frame
        return _read_table_by_lines(path, columns, **kw)
    _too_few_rows(path, header_line, table.rows, min_rows)
    if (frame.shape[1] > width or (delim is None and frame.shape[1] != width)
            or (body.delimiters is not None and body.delimiters != table.rows * (width - 1))):
        excess = _excess_row(path, body, delim, width)
        if excess is not None:
            if skip_bad_rows:
                del frame
                return _read_table_by_lines(path, columns, **kw)
            raise MeasurementFileError(path, excess[0], _excess_message(excess[1], width,
                                                                        hints))
    if skip_bad_rows and any(np.isnan(np.add.reduce(frame[idx].to_numpy(dtype=float)))
                             for key, idx in where.items()
                             if idx not in text_cols and key not in allow_empty):
        del frame
        return _read_table_by_lines(path, columns, **kw)
    _collect(path, frame, where, parsed, text_cols, scales, allow_empty, table.line,
             table.values, hints)
    for key in optional:
        table.values.setdefault(key, None)
    return table


def _collect(path, frame, where, parsed, text_cols, scales, allow_empty, line_of, out,
             hints=None):
    """The parsed columns in SI, scaled in place (the frame is dropped afterwards)."""
    indices = list(where.values())
    for key, idx in where.items():
        column = frame[idx]
        if idx in text_cols:
            out[key] = column.fillna("").str.strip().to_numpy(dtype=str)
            continue
        values = column.to_numpy(dtype=float)
        if key not in allow_empty and np.isnan(np.add.reduce(values)):      # NaN, or inf - inf
            bad = np.isnan(values)
            if bad.any():
                raise MeasurementFileError(path, line_of(int(bad.argmax())), "empty or "
                                           f"non-numeric cell in column {parsed[idx][0]!r}"
                                           + _row_hint(hints))
        if indices.count(idx) > 1:
            values = values.copy()                # one column read under two keys
        elif not values.flags.writeable:
            try:
                values.flags.writeable = True     # a view of the frame's own block
            except ValueError:
                values = values.copy()
        if scales[key] != 1.0:
            values *= scales[key]
        out[key] = values


def _decode_text(data: bytes, path) -> tuple[str, str | None]:
    """The text of a file and a note on its encoding: UTF-8 (a byte-order mark dropped),
    UTF-16 with a byte-order mark, else Latin-1 (noted: every byte is a Latin-1 character, so
    a file holding NUL bytes is refused as not text)."""
    if data.startswith((codecs.BOM_UTF16_LE, codecs.BOM_UTF16_BE)):
        try:
            return data.decode("utf-16"), None
        except UnicodeDecodeError:
            raise MeasurementFileError(path, None, "not a text file: it starts with a UTF-16 "
                                       "byte-order mark but is not UTF-16") from None
    try:
        return data.decode("utf-8-sig"), None
    except UnicodeDecodeError as exc:
        at = exc.start
    if b"\x00" in data:
        raise MeasurementFileError(path, None, "not a text file (UTF-8, UTF-16 with a "
                                   "byte-order mark, or Latin-1 expected)")
    line = data.count(b"\n", 0, at) + 1 if b"\n" in data else data.count(b"\r", 0, at) + 1
    if data.startswith(codecs.BOM_UTF8):
        data = data[len(codecs.BOM_UTF8):]
    return data.decode("latin-1"), (f"not UTF-8 (the first byte that is not, on line {line}): "
                                    "read as Latin-1")


def _classify_rows(lines, data_index, delim, width, where, parsed, text_cols,
                   allow_empty, decimal):
    """For rows to leave out (``skip_bad_rows``): which data rows are kept, and (line,
    problem) of those left out: an empty or non-numeric cell, or cells beyond the header."""
    keep = np.ones(data_index.size, dtype=bool)
    left_out = []
    numeric = [(idx, key in allow_empty) for key, idx in where.items() if idx not in text_cols]
    for row, i in enumerate(data_index):
        cells = _cells(lines[i], delim)
        problem = None
        if _surplus(cells, width) or any(idx >= len(cells) and not empty_ok
                                         for idx, empty_ok in numeric):
            problem = f"{len(cells)} cells where the header has {width}"
        else:
            for idx, empty_ok in numeric:
                cell = cells[idx].strip() if idx < len(cells) else ""
                if not cell:
                    if not empty_ok:
                        problem = f"empty cell in column {parsed[idx][0]!r}"
                        break
                    continue
                try:
                    v = _to_float(cell, decimal)
                except ValueError:
                    v = None
                if v is None or "_" in cell or (np.isnan(v) and not empty_ok):
                    problem = f"non-numeric cell {cell!r} in column {parsed[idx][0]!r}"
                    break
        if problem is not None:
            keep[row] = False
            left_out.append((int(i) + 1, problem))
    return keep, left_out


def _read_table_by_lines(path, columns, *, delimiter, units, optional, text, allow_empty,
                         min_rows, skip_bad_rows=False, decimal=None, hints=None) -> _Table:
    """The line-by-line reader: for files the fast path cannot take exactly (non-ASCII or
    quoted data, '#' inside lines, unusual line breaks, other encodings), for rows to leave
    out, and to decide the rare errors."""
    import pandas as pd

    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise MeasurementFileError(path, None, "no such file") from None
    except IsADirectoryError:
        raise MeasurementFileError(path, None, "is a directory, not a file") from None
    raw, note = _decode_text(data, path)
    del data
    notes = [note] if note else []
    lines = raw.splitlines()
    del raw
    content = [i for i, line in enumerate(lines)
               if line.strip() and not line.lstrip().startswith("#")]
    if not content:
        raise MeasurementFileError(path, None, "empty file: no header row")
    header_index = content[0]
    header_line = header_index + 1
    delim, parsed, where, scales = _header_columns(path, lines[header_index], header_line,
                                                   columns, delimiter, units, optional, text,
                                                   hints=hints, notes=notes)
    width = len(parsed)
    data_index = np.array(content[1:], dtype=np.int64)
    del content
    _too_few_rows(path, header_line, data_index.size, min_rows)
    text_cols = {where[k] for k in text if k in where}
    mark = decimal or _detect_decimal("\n".join(lines[i] for i in data_index[:400]), delim)
    if skip_bad_rows:
        keep, left_out = _classify_rows(lines, data_index, delim, width, where, parsed,
                                        text_cols, allow_empty, mark)
        if left_out:
            data_index = data_index[keep]
            first, problem = left_out[0]
            notes.append(f"{len(left_out)} bad row(s) left out "
                         f"({hints.skip if hints else 'skip_bad_rows'}); the first, line "
                         f"{first}: {problem}")
            _too_few_rows(path, header_line, data_index.size, min_rows)
    else:
        for i in data_index:
            line = lines[i]
            if (line.count(delim) >= width if delim else True) and _surplus(
                    _cells(line, delim), width):
                raise MeasurementFileError(path, int(i) + 1, _excess_message(
                    len(_cells(line, delim)), width, hints))
    body = "\n".join(lines[i] for i in data_index)
    try:
        frame = pd.read_csv(_io.StringIO(body), skip_blank_lines=False,
                            **_parse_options(delim, where, text_cols, mark))
    except (ValueError, IndexError, pd.errors.ParserError):   # IndexError: pandas on odd rows
        frame = None
    del body
    if frame is not None and not set(where.values()) <= set(frame.columns):
        frame = None                    # the first rows are shorter than the header
    if frame is None or frame.shape[0] != data_index.size:
        _locate_bad_cell(path, ((int(i) + 1, lines[i]) for i in data_index), delim, where,
                         parsed, text_cols, mark, hints)
        raise MeasurementFileError(path, None, "could not be parsed as a delimited table")
    del lines
    table = _Table({}, int(frame.shape[0]), lines=data_index + 1, notes=notes)
    _collect(path, frame, where, parsed, text_cols, scales, allow_empty, table.line,
             table.values, hints)
    for key in optional:
        table.values.setdefault(key, None)
    return table


def _locate_in_file(path, body: _Body, delim, where, parsed, text_cols, min_rows,
                    decimal=".", hints=None):
    """After a failed fast parse: the first problem, read line by line without keeping the
    file (too few rows first, as the line-by-line reader would say, then a row with cells
    beyond the header, then the first bad row)."""

    def rows():
        with open(path, "rb") as fh:
            fh.seek(body.offset)
            for number, raw in enumerate(fh, start=body.header_index + 2):
                line = raw.decode("ascii").rstrip("\n").removesuffix("\r")
                if line.strip() and not line.lstrip().startswith("#"):
                    yield number, line

    count = 0
    for _ in rows():
        count += 1
        if count >= max(min_rows, 1):
            break
    _too_few_rows(path, body.header_index + 1, count, min_rows)
    excess = _excess_row(path, body, delim, len(parsed))
    if excess is not None:
        raise MeasurementFileError(path, excess[0], _excess_message(excess[1], len(parsed),
                                                                    hints))
    _locate_bad_cell(path, rows(), delim, where, parsed, text_cols, decimal, hints)


def _locate_bad_cell(path, rows, delim, columns, parsed, text_cols=frozenset(), decimal=".",
                     hints=None):
    """Slow path: find the first of ``rows`` (line number, text) that does not parse, and say
    why; returns quietly when every row looks fine."""
    width = len(parsed)
    tail = _row_hint(hints)
    for number, line in rows:
        cells = _cells(line, delim)
        if len(cells) < width:
            raise MeasurementFileError(path, number, f"{len(cells)} cells where the header "
                                       f"has {width}{tail}")
        for idx in columns.values():
            if idx in text_cols:
                continue
            cell = cells[idx].strip()
            if not cell:
                continue        # an empty cell is judged by the caller (allow_empty)
            try:
                v = _to_float(cell, decimal)
            except ValueError:
                comma = (hints and decimal == "." and delim in (";", "\t") and "," in cell
                         and f" (a decimal comma? give {hints.decimal} ,)" or "")
                raise MeasurementFileError(path, number, f"non-numeric cell {cell!r} in "
                                           f"column {parsed[idx][0]!r}{comma}{tail}") from None
            if np.isnan(v) or not cell:
                raise MeasurementFileError(path, number, f"empty or non-numeric cell in "
                                           f"column {parsed[idx][0]!r}{tail}")


def read_recording(path, options: ReaderOptions | None = None) -> Recording:
    """Read a recording; see the module docstring for the layout, the errors and warnings.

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
    table = _read_table(path, wanted, delimiter=opts.delimiter, units=opts.units,
                        optional=optional, skip_bad_rows=opts.skip_bad_rows,
                        decimal=opts.decimal, hints=_RECORDING_HINTS)
    get, line_of = table.values, table.line      # line numbers only for a message
    t = get["time"]
    dt = np.diff(t)
    nonmono = np.flatnonzero(dt <= 0) if not dt.min() > 0 else ()   # (reductions first)
    if len(nonmono):
        k = int(nonmono[0]) + 1
        raise MeasurementFileError(path, line_of(k),
                                   f"time does not increase ({t[k]:g} s after {t[k - 1]:g} s)")
    warnings = list(table.notes)
    widest = dt.max()
    step = _median(dt)
    del dt
    fill = None
    if not widest <= opts.gap_factor * step:
        fill = _gaps(path, t, step, opts, line_of, warnings)
    _check_time_scale(t, step, warnings)
    for key in ("Fx", "Fy", "Fz"):
        limit = opts.saturation.get(key)
        if limit is None:
            continue
        reach = 0.999 * float(limit)
        x = get[key]
        if not (x.size and (x.max() >= reach or x.min() <= -reach)):
            continue
        sat = np.flatnonzero((x >= reach) | (x <= -reach))      # |x| >= reach
        k = int(sat[0])
        msg = (f"saturated sensor: {wanted[key][0]} = {x[k]:g} N reaches the "
               f"{float(limit):g} N range ({sat.size} sample(s))")
        if not opts.allow_saturation:
            raise MeasurementFileError(path, line_of(k), msg + "; --allow-saturation reads "
                                       "the recording with a warning")
        warnings.append(f"line {line_of(k)}: {msg}")
    fx, fy, fz = get["Fx"], get["Fy"], get["Fz"]
    _normal_force(path, fx, fy, fz, opts, warnings, wanted["Fz"][0])
    columns = [t, fx, fy, fz, get.get("position"), get.get("hydration")]
    if fill is not None:
        columns = _filled(columns, *fill)
    t, fx, fy, fz, position, hydration = columns
    rec = Recording(str(path), t, fx, fy, fz, position, tuple(warnings), hydration)
    object.__setattr__(rec, "_sample_interval", step)    # worked out above: not again
    return rec


def _gaps(path, t, step, opts: ReaderOptions, line_of, warnings):
    """Check the steps over ``gap_factor`` x the median: those of at most ``fill_gaps``
    periods are dropped samples, to be filled (returned: the steps and their missing
    samples); longer ones are an error, or with ``allow_gaps`` a warning."""
    dt = np.diff(t)
    ratio = dt / step
    gaps = np.flatnonzero(ratio > opts.gap_factor)
    if not gaps.size:
        return None
    longer = gaps[ratio[gaps] > opts.fill_gaps]
    if longer.size:
        k = int(longer[0]) + 1
        msg = (f"gap in the sampling: {dt[k - 1]:.4g} s between {t[k - 1]:g} s and "
               f"{t[k]:g} s (median step {step:.4g} s; {longer.size} gap(s) of more than "
               f"{opts.fill_gaps:g} sampling periods in all)")
        if not opts.allow_gaps:
            raise MeasurementFileError(path, line_of(k), msg + "; --allow-gaps reads the "
                                       "recording with its gaps")
        warnings.append(f"line {line_of(k)}: {msg}, read as they are (--allow-gaps)")
    shorter = gaps[ratio[gaps] <= opts.fill_gaps]
    missing = np.rint(ratio[shorter]).astype(np.int64) - 1
    shorter, missing = shorter[missing > 0], missing[missing > 0]
    if not shorter.size:
        return None
    k = int(shorter[0]) + 1
    warnings.append(f"line {line_of(k)}: {int(missing.sum())} dropped sample(s) in "
                    f"{shorter.size} gap(s) of at most {opts.fill_gaps:g} sampling periods "
                    f"filled by linear interpolation in every column (the first gap between "
                    f"{t[k - 1]:g} s and {t[k]:g} s)")
    return shorter, missing


def _filled(columns, after, missing):
    """The columns with ``missing[j]`` samples inserted, linearly interpolated, after sample
    ``after[j]`` (evenly spaced in the step)."""
    n = columns[0].size
    per = np.ones(n - 1, dtype=np.int64)
    per[after] += missing
    first = np.cumsum(per) - per
    index = np.repeat(np.arange(n - 1), per)
    within = np.arange(index.size) - np.repeat(first, per)
    at = np.empty(index.size + 1)
    at[:-1] = index + within / np.repeat(per, per)
    at[-1] = n - 1
    grid = np.arange(n, dtype=float)
    return [None if c is None else np.interp(at, grid, c) for c in columns]


def _check_time_scale(t, step, warnings):
    """Warn about a sampling rate outside what a load cell records, or a recording lasting
    days: a time column in another unit than its header says (ms under ``[s]``)."""
    rate = 1.0 / step if step > 0 else float("inf")
    duration = float(t[-1] - t[0])
    if not _RATES[0] <= rate <= _RATES[1]:
        what = (f"a sampling rate of {rate:.4g} Hz (median time step {step:.4g} s), outside "
                f"the {_RATES[0]:g} Hz-{_RATES[1] / 1e3:g} kHz of a load cell")
    elif duration > _LONGEST:
        what = f"a recording of {duration:.4g} s, over a day"
    else:
        return
    warnings.append(f"the time column gives {what}: is it in another unit than its header "
                    "says (ms under [s])? give the unit with --time-unit (e.g. --time-unit "
                    "ms), which takes precedence over the header")


def _normal_force(path, fx, fy, fz, opts: ReaderOptions, warnings, name: str):
    """Sign and tare of the forces, in place, with their warnings (vectorised: the extremes,
    a partition of a subsample of Fz, and masks over the first and last samples).

    The loaded part of Fz is negative when its 0.1th percentile is further from 0 than its
    99.9th (and at least a load); the unloaded reading is the median of the samples of the
    lowest Fz (within a tenth of the way to the 95th percentile) at the start and the end,
    taken as the finger off the sensor when the recording starts or ends with them, the
    tangential forces are quiet there and the load exceeds the reading.
    """
    top, bottom = float(fz.max()), float(fz.min())
    if top == bottom == 0.0:
        raise MeasurementFileError(path, None, f"{name} is 0 N in every sample: no normal load "
                                   "was recorded (is the normal force in another column? name "
                                   "it with --fz-column; --normal-force-sign and "
                                   "--min-normal-load cannot make a load of zeros)")
    sub = fz[:: max(1, fz.size // _SUBSAMPLE)]
    m = sub.size
    k01, k5 = m // 1000, (m - 1) // 20
    part = np.partition(sub, sorted({k01, k5, m - 1 - k5, m - 1 - k01}))
    p01, p5, p95, p999 = (float(part[k]) for k in (k01, k5, m - 1 - k5, m - 1 - k01))
    del part
    sign = opts.normal_force_sign
    if sign == "negative" or (sign == "auto" and -p01 > p999 and -p01 >= _LOADED):
        np.negative(fz, out=fz)
        p01, p5, p95, p999 = -p999, -p95, -p5, -p01
        top, bottom = -bottom, -top                 # (negation is exact)
        if sign == "auto":
            warnings.append(f"{name} is negative under load (down to {-p999:.4g} N): read as "
                            "from a compression-negative sensor and its sign flipped; "
                            "--normal-force-sign positive keeps the sign as recorded")
    unloaded = _unloaded_reading(fx, fy, fz, p95)
    if unloaded is not None:
        z, x, y, count = unloaded
        shown = (abs(z) >= _OFFSET_SHOWN["Fz"] or abs(x) >= _OFFSET_SHOWN["Fx"]
                 or abs(y) >= _OFFSET_SHOWN["Fy"])
        readings = f"{name} {z:.4g} N, Fx {x:.4g} N, Fy {y:.4g} N"
        if opts.tare:
            fz -= z
            fx -= x
            fy -= y
            top, bottom = top - z, bottom - z       # (rounding is monotone: the extremes)
            warnings.append(f"tared: subtracted the unloaded reading ({readings}; the median "
                            f"of the {count} samples with the finger off the sensor)")
        elif shown:
            change = -100.0 * z / p95 if p95 > 0 else 0.0
            warnings.append(f"the sensor was not tared: it reads {readings} with the finger "
                            f"off the sensor (the median of {count} unloaded samples), which "
                            f"changes mu by about {change:+.0f}% at the load; --tare "
                            "subtracts it")
    elif opts.tare:
        warnings.append("--tare: no unloaded part found (the recording neither starts nor "
                        "ends with the finger off the sensor): nothing subtracted")
    if top < _LOADED:
        warnings.append(f"{name} never reaches {_LOADED:g} N (largest {top:.4g} N, "
                        f"smallest {bottom:.4g} N): no sample is loaded at "
                        f"the default --min-normal-load {_LOADED:g} N; check "
                        "--normal-force-sign, the force unit (--force-unit) and "
                        "--min-normal-load")


def _unloaded_reading(fx, fy, fz, p95):
    """(Fz, Fx, Fy, samples) read where the finger is off the sensor, or None (see
    :func:`_normal_force`): from the first and last 5% of the samples (at most
    :data:`_SUBSAMPLE` each)."""
    n = fz.size
    if n < 6:
        return None
    m = min(max(3, n // 20), _SUBSAMPLE)
    if 2 * m >= n:
        ez, ex, ey = fz, fx, fy
    else:
        ez, ex, ey = (np.concatenate([c[:m], c[-m:]]) for c in (fz, fx, fy))
    lo = float(np.partition(ez, 1)[1])
    if not p95 - lo >= _LOADED:
        return None
    cut = lo + 0.1 * (p95 - lo)
    if not ((fz[:3] <= cut).all() or (fz[-3:] <= cut).all()):
        return None
    at = np.flatnonzero(ez <= cut)
    tx, ty = ex[at], ey[at]
    quiet = max(_spread(tx), _spread(ty))
    stride = max(1, (n - 1) // _SUBSAMPLE)
    overall = max(float(np.ptp(fx[::stride])), float(np.ptp(fy[::stride])))
    if not quiet <= 0.2 * overall:
        return None                     # sliding: the finger is on the sensor
    # the level: the samples near the lowest reading (the finger being placed or lifted reads
    # more), within the noise (the MAD of sample-to-sample differences, a subsample of them)
    noise = 1.4826 * float(np.median(np.abs(fz[1::stride] - fz[:-1:stride]))) / np.sqrt(2.0)
    near = ez[at] <= lo + max(0.02 * (p95 - lo), 6.0 * noise)
    values = ez[at][near]
    z = float(np.median(values))
    if not abs(z) < p95 - z:
        return None                     # no load beyond the reading: not an unloaded part
    return z, float(np.median(tx[near])), float(np.median(ty[near])), int(values.size)


def _spread(x) -> float:
    """The 10th to 90th percentile range."""
    lo, hi = np.percentile(x, [10, 90])
    return float(hi - lo)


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
    from ..fileio import atomic_path

    scales = {"N": 1.0, "mN": 1e3}
    if force_unit not in scales:
        raise InputError(f"force_unit = {force_unit!r} is unknown: expected N or mN")
    scale = scales[force_unit]
    cols = [np.asarray(time, float), np.asarray(fx, float), np.asarray(fy, float),
            np.asarray(fz, float)]
    factors = [1.0, scale, scale, scale]
    header = f"time [s],Fx [{force_unit}],Fy [{force_unit}],Fz [{force_unit}]"
    if position is not None:
        cols.append(np.asarray(position, float))
        factors.append(1e3)
        header += ",position [mm]"
    row = ",".join(["%.6f"] + ["%.9g"] * (len(cols) - 1)) + "\n"
    n = cols[0].size
    with atomic_path(path) as tmp, open(tmp, "w", encoding="utf-8", newline="") as fh:
        fh.writelines(f"# {line}\n" for line in comment.splitlines())
        fh.write(header + "\n")
        for lo in range(0, n, _WRITE_ROWS):          # streamed, a block of rows at a time
            block = np.column_stack([c[lo:lo + _WRITE_ROWS] * f if f != 1.0 else
                                     c[lo:lo + _WRITE_ROWS] for c, f in zip(cols, factors,
                                                                             strict=True)])
            fh.write((row * block.shape[0]) % tuple(block.ravel().tolist()))
    return Path(path)


#: Rows formatted at a time by :func:`write_recording`.
_WRITE_ROWS = 1 << 16
