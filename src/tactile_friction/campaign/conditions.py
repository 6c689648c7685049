"""The conditions of a recording in a campaign (Paper E Sec 3.1-3.6), read from options or a
sidecar table.

Each condition is read from text with its unit into SI (hydration in Corneometer AU,
orientation in rad, load in N, speed in m/s) and checked:

============  ======================================================  =====================
condition     valid values                                            source
============  ======================================================  =====================
subject       any name                                                 Paper E Sec 2.2.1
digit         index, middle, ring, little, thumb                      Paper E Sec 3.2
sample        any name; a texture preset name links the texture       Table 4.1
skin          cleaned, normal, damp, hydrated (``dry`` = normal)       conventions page
hydration     0-200 AU (Corneometer CM 825 reads 0-120 AU)             Paper E Sec 2.1.2
orientation   0-90 deg (0 the pad, 80 deg the tip)                     Paper E Sec 3.3
load          a force, at most 100 N                                   Paper E Sec 3.4
repeat        a positive integer                                       Paper E Sec 3.6
day           an ISO date, YYYY-MM-DD                                  Paper E Sec 2.1.1
speed         a speed, at most 1 m/s (about 10 mm/s in the thesis)     Paper E Sec 2.1.1
============  ======================================================  =====================
"""

from __future__ import annotations

import csv
import datetime as _dt
import math
from pathlib import Path

from ..units import InputError, as_si

__all__ = ["CONDITION_OPTIONS", "DIGITS", "match_metadata", "merge_conditions",
           "parse_conditions", "read_metadata"]

#: Digits a recording may be made with (conventions page: ``--digit``).
DIGITS = ("index", "middle", "ring", "little", "thumb")

#: The condition options of ``tactile campaign add`` / ``set``, in order.
CONDITION_OPTIONS = ("subject", "digit", "sample", "skin", "hydration", "orientation", "load",
                     "repeat", "day", "speed")


def _text(value, name: str) -> str:
    text = str(value).strip()
    if not text:
        raise InputError(f"--{name} is empty: give a name")
    return text


def _one(name: str, value):
    """One condition from its text (or number in SI) to its stored value."""
    if name in ("subject", "sample"):
        return _text(value, name)
    if name == "digit":
        text = _text(value, name).lower()
        if text not in DIGITS:
            raise InputError(f"--digit = {value!r} is unknown: expected one of "
                             f"{', '.join(DIGITS)}")
        return text
    if name == "skin":
        from ..bodies.condition import skin_condition

        return skin_condition(_text(value, name).lower()).name
    if name == "hydration":
        return float(as_si(value, "--hydration", "AU", minimum=0.0, maximum=200.0,
                           min_inclusive=True))
    if name == "orientation":
        try:
            return float(as_si(value, "--orientation", "rad", minimum=0.0,
                               maximum=math.pi / 2, min_inclusive=True))
        except InputError:
            raise InputError(f"--orientation = {value!r}: expected an angle with its unit from "
                             "0deg (the pad) to 90deg, e.g. 30deg") from None
    if name == "load":
        return float(as_si(value, "--load", "N", maximum=100.0))
    if name == "speed":
        return float(as_si(value, "--speed", "m/s", maximum=1.0))
    if name == "repeat":
        text = str(value).strip()
        if not text.isdigit() or int(text) < 1:
            raise InputError(f"--repeat = {value!r} is not a positive integer (e.g. 3)")
        return int(text)
    if name == "day":
        text = str(value).strip()
        try:
            if len(text) != 10:
                raise ValueError
            return _dt.date.fromisoformat(text).isoformat()
        except ValueError:
            raise InputError(f"--day = {value!r} is not a date YYYY-MM-DD (e.g. "
                             "2026-03-14)") from None
    raise InputError(f"unknown condition {name!r}: expected one of "
                     f"{', '.join(CONDITION_OPTIONS)}")


def parse_conditions(values: dict) -> dict:
    """Conditions from texts with units (``{"load": "1N", "digit": "ring"}``) to SI values;
    absent (None) entries are left out, and a ``sample`` that names a texture preset adds
    ``texture``.

    Parameters
    ----------
    values : dict
        Condition name (see :data:`CONDITION_OPTIONS`) to its text, or None.

    Returns
    -------
    dict
        The given conditions in SI (hydration [AU], orientation [rad], load [N], speed [m/s]).
    """
    out = {}
    for name, value in values.items():
        if value is None:
            continue
        out[name] = _one(name, value)
    if "sample" in out:
        from ..bodies.texture import TEXTURE_PRESETS

        out["texture"] = out["sample"] if out["sample"] in TEXTURE_PRESETS else None
    return out


def _column_name(cell: str) -> tuple[str, str]:
    from ..measurement.io import parse_header_cell

    name, unit = parse_header_cell(cell)
    return name.strip().lstrip("-").replace("-", "_").lower(), unit


def read_metadata(path) -> dict[str, dict]:
    """A sidecar table of conditions: a ``file`` column and condition columns (``subject``,
    ``digit``, ``load [N]`` ...); a unit in the header applies to the plain numbers below it,
    a cell may also carry its own (``1N``). Empty cells set nothing.

    Parameters
    ----------
    path : str or os.PathLike
        The CSV file (comma, semicolon or tab separated; ``#`` lines are comments).

    Returns
    -------
    dict
        The ``file`` cell of each row to its conditions in SI.
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError as exc:
        raise InputError(f"{path}: not UTF-8 text ({exc.reason})") from None
    lines = [(i, ln) for i, ln in enumerate(text.splitlines(), start=1)
             if ln.strip() and not ln.lstrip().startswith("#")]
    if not lines:
        raise InputError(f"{path}: the metadata table is empty (expected a header with a "
                         "'file' column)")
    head_no, head = lines[0]
    delimiter = max(",;\t", key=head.count)
    header = [_column_name(c) for c in next(csv.reader([head], delimiter=delimiter))]
    names = [n for n, _ in header]
    if "file" not in names:
        raise InputError(f"{path}:{head_no}: the metadata table has no 'file' column "
                         f"(columns: {', '.join(names)})")
    unknown = [n for n in names if n != "file" and n not in CONDITION_OPTIONS]
    if unknown:
        raise InputError(f"{path}:{head_no}: unknown column(s) {', '.join(unknown)}: expected "
                         f"file and {', '.join(CONDITION_OPTIONS)}")
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise InputError(f"{path}:{head_no}: column(s) {', '.join(dup)} given twice")
    out: dict[str, dict] = {}
    for number, line in lines[1:]:
        cells = next(csv.reader([line], delimiter=delimiter))
        if len(cells) != len(header):
            raise InputError(f"{path}:{number}: {len(cells)} cells where the header has "
                             f"{len(header)}")
        row = dict(zip(names, (c.strip() for c in cells), strict=True))
        key = row.pop("file")
        if not key:
            raise InputError(f"{path}:{number}: the 'file' cell is empty")
        if key in out:
            raise InputError(f"{path}:{number}: file {key!r} has a second row")
        given = {}
        for (name, unit), cell in zip(header, cells, strict=True):
            cell = cell.strip()
            if name == "file" or not cell:
                continue
            if unit and _plain_number(cell):
                cell = f"{cell} {unit}"
            given[name] = cell
        try:
            out[key] = parse_conditions(given)
        except InputError as exc:
            raise InputError(f"{path}:{number}: {exc}") from None
    return out


def _plain_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def match_metadata(paths, metadata: dict[str, dict]) -> dict[str, dict | None]:
    """The sidecar row of each of ``paths``: by the path as given, its resolved path, or its
    base name. A base name in two rows, or one base-name row that would label two of the files
    given, is an error (nothing is guessed). Linear in files plus rows.

    Parameters
    ----------
    paths : sequence of str
        The recordings as given.
    metadata : dict
        From :func:`read_metadata`.

    Returns
    -------
    dict
        Each path to its row, or None.
    """
    resolved: dict[Path, str] = {}
    by_name: dict[str, list[str]] = {}
    for key in metadata:
        resolved.setdefault(Path(key).resolve(), key)
        by_name.setdefault(Path(key).name, []).append(key)
    out: dict[str, dict | None] = {}
    by_base: dict[str, list[str]] = {}
    for path in paths:
        if path in metadata:
            out[path] = metadata[path]
            continue
        key = resolved.get(Path(path).resolve())
        if key is not None:
            out[path] = metadata[key]
            continue
        name = Path(path).name
        hits = by_name.get(name, [])
        if len(hits) > 1:
            raise InputError(f"{path}: base name {name!r} matches {len(hits)} rows of "
                             f"--metadata ({', '.join(hits)}); give paths in its 'file' column")
        out[path] = metadata[hits[0]] if hits else None
        if hits:
            by_base.setdefault(hits[0], []).append(path)
    for key, files in by_base.items():
        if len(files) > 1:
            raise InputError(f"--metadata row {key!r} matches {len(files)} of the files given "
                             f"by base name ({', '.join(files)}); give their paths in its "
                             "'file' column")
    return out


def merge_conditions(path: str, options: dict, row: dict | None) -> dict:
    """The conditions of one recording: the options given for every file, and its row of the
    sidecar table (:func:`match_metadata`). A condition given both ways with different values
    is refused (nothing is guessed).

    Parameters
    ----------
    path : str
        The recording as given on the command line.
    options : dict
        Conditions in SI from the command-line options.
    row : dict or None
        Its conditions from the sidecar table.
    """
    merged = dict(options)
    for name, value in (row or {}).items():
        if name in merged and merged[name] != value:
            raise InputError(f"{path}: --{name} = {merged[name]!r} on the command line but "
                             f"{value!r} in --metadata; give it one way")
        merged[name] = value
    return merged
