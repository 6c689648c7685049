"""Fuzz tests of the command line, the Python API and the recording reader (hypothesis).

What every run must keep, whatever the input (docs/CONVENTIONS, issue 16):

* exit status 0 or 2 (1 only for ``validate``, which is not fuzzed here), never a traceback and
  never the "unexpected" bug report (status 70);
* a refusal (status 2) is one line on stderr;
* ``--format json`` output is standard JSON (no ``NaN`` / ``Infinity``);
* no result marked valid is absurd: where ``valid`` is true the friction coefficient, contact
  ratio and the other key results are finite numbers, mu <= 5 and the contact ratio < 1;
* a quantity text is read as a person reads it (a decimal comma, a unitless list element, an
  expression are refused, never read as another number);
* an input file is never changed.

The commands run in process (``tactile_friction.cli.main``) with stdout and stderr captured.
Each test is bounded (``max_examples``, small grids and samples) so that the module runs in
well under a minute on 2 cores. ``python tests/test_fuzz.py`` runs a larger fuzz with a fixed
seed (>= 1000 command lines and 500 mutated recordings) and prints the counts.
"""

from __future__ import annotations

import atexit
import contextlib
import functools
import hashlib
import io
import json
import math
import re
import shutil
import sys
import tempfile
import traceback
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

import tactile_friction as tf
from tactile_friction.cli import main

#: Key results that must be finite (and sane) wherever ``valid`` is true.
KEY_FIELDS = ("friction_coefficient", "friction_force", "contact_ratio", "real_contact_area",
              "contact_radius", "indentation", "effective_modulus")
MU_MAX = 5.0

#: Bounded for CI: a fixed number of examples, no deadline (a command takes 10-100 ms), and no
#: shrinking (it would rerun a failing command hundreds of times; the failing example printed
#: is the command line as run, which reproduces it).
FUZZ = settings(max_examples=150, deadline=None, print_blob=True,
                phases=[Phase.explicit, Phase.reuse, Phase.generate],
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                       HealthCheck.filter_too_much])


# -- running the command line in process ----------------------------------------------------------

@dataclass
class Run:
    argv: list
    status: int
    out: str
    err: str
    warnings: list = field(default_factory=list)

    def __str__(self):
        return (f"tactile {' '.join(_shell(a) for a in self.argv)} -> status {self.status}; "
                f"stderr {self.err[-600:]!r}")


def _shell(arg: str) -> str:
    if len(arg) > 120:
        return f"{arg[:40]!r}...{arg[-20:]!r} ({len(arg)} characters)"
    return arg if re.fullmatch(r"[\w@%+=:,./-]+", arg) else repr(arg)


def run_cli(argv) -> Run:
    """``tactile ARGV`` in process: its status, stdout, stderr (Python warnings included, as
    the real command would print them) and whether an exception escaped ``main``."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err), \
            warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            status = main(list(argv))
        except SystemExit as exc:           # argparse refusals
            code = exc.code
            status = code if isinstance(code, int) else (0 if code is None else 2)
        except BaseException:               # noqa: BLE001 - what a user would see
            err.write(traceback.format_exc())
            status = -1                     # escaped main: counted as a traceback
    shown = [f"{w.filename}:{w.lineno}: {w.category.__name__}: {w.message}" for w in caught]
    return Run(list(argv), status, out.getvalue(), err.getvalue(), shown)


def _no_constant(name: str):
    raise ValueError(f"{name} in JSON output: not standard JSON")


def _flat(x):
    if isinstance(x, list):
        return [v for item in x for v in _flat(item)]
    return [x]


def _finite_number(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def absurd_valid(obj, path: str = "$") -> list[str]:
    """Where a JSON document marks a result valid that is not finite or is absurd."""
    problems = []
    if isinstance(obj, dict):
        if "valid" in obj:
            valid = _flat(obj["valid"])
            for key in KEY_FIELDS:
                if key not in obj or isinstance(obj[key], dict):
                    continue
                values = _flat(obj[key])
                if len(values) == 1 and len(valid) > 1:
                    values = values * len(valid)
                if len(values) != len(valid):
                    continue
                for i, (ok, x) in enumerate(zip(valid, values, strict=True)):
                    if ok is not True and ok != 1:
                        continue
                    if not _finite_number(x):
                        problems.append(f"{path}.{key}[{i}] = {x!r} marked valid")
                    elif key == "friction_coefficient" and x > MU_MAX:
                        problems.append(f"{path}.{key}[{i}] = {x!r} > {MU_MAX} marked valid")
                    elif key == "contact_ratio" and x >= 1:
                        problems.append(f"{path}.{key}[{i}] = {x!r} >= 1 marked valid")
        for k, v in obj.items():
            problems += absurd_valid(v, f"{path}.{k}")
    elif isinstance(obj, list) and obj and isinstance(obj[0], (dict, list)):
        for i, v in enumerate(obj):
            problems += absurd_valid(v, f"{path}[{i}]")
    return problems


def contract_problems(run: Run, allow_status_1: bool = False) -> list[str]:
    """Every way ``run`` breaks the conventions (an empty list when it keeps them)."""
    problems = []
    allowed = {0, 1, 2} if allow_status_1 else {0, 2}
    if run.status == -1 or "Traceback" in run.err:
        problems.append("traceback")
    if run.status == 70 or "unexpected" in run.err:
        problems.append("unexpected error (status 70)")
    if run.status not in allowed and run.status not in (-1, 70):
        problems.append(f"exit status {run.status}")
    if run.status == 2:
        lines = run.err.strip().splitlines() + run.warnings
        if len(lines) != 1:
            problems.append(f"stderr of a refusal is {len(lines)} lines")
    if run.status == 0 and "json" in run.argv and run.out.strip():
        try:
            doc = json.loads(run.out, parse_constant=_no_constant)
        except ValueError as exc:
            problems.append(f"not standard JSON: {exc}")
        else:
            problems += [f"absurd valid result: {p}" for p in absurd_valid(doc)[:3]]
    return problems


# -- the grammar of option texts ----------------------------------------------------------------

#: SI factor of the units a person reads, by the option's SI unit ("" dimensionless).
UNITS = {
    "N": {"N": 1.0, "mN": 1e-3, "kN": 1e3, "uN": 1e-6, "\u00b5N": 1e-6},
    "m": {"m": 1.0, "mm": 1e-3, "um": 1e-6, "\u00b5m": 1e-6, "\u03bcm": 1e-6, "nm": 1e-9,
          "cm": 1e-2},
    "Pa": {"Pa": 1.0, "kPa": 1e3, "MPa": 1e6, "GPa": 1e9},
    "N/m": {"N/m": 1.0, "mN/m": 1e-3},
    "AU": {"AU": 1.0},
    "s": {"s": 1.0, "ms": 1e-3},
    "": {"": 1.0},
}
WRONG_UNITS = ["kg", "m", "N", "Pa", "s", "AU", "mN/m", "deg", "Hz", "mol", "K", "%"]

MAGNITUDES = ["1e-320", "5e-324", "1e-310", "1e-300", "1e-30", "1e-12", "1e-9", "1e-6", "0.001",
              "0.02", "0.1", "0.5", "1", "2.5", "10", "97", "1e3", "1e6", "1e9", "1e12", "1e30",
              "1e300", "1e308", "1.7976931348623157e308", "1e309", "0", "0.0", "-0", "-1",
              "-1e-6", "-1e308", "+1", "1.", ".5", "1E3", "1e+2", "1e-2"]
SPECIALS = ["nan", "NaN", "-nan", "inf", "-inf", "+inf", "Infinity", "infinity"]
GARBAGE = ["", " ", "N", "um", "e5", "1e", "1e+", "1..5", "1.5.5", "0x10", "1_000", "1+1",
           "2*3", "1/2", "2^2", "(1)", "--1", "+-1", "1 e5", "1e5e5", "\uff11", "\u0661",
           "1\n", "1\t", "\u22121", "1\u00a0", "one", "None", "true", "[1]", "{1}", "1;2",
           "1|2", "\u221e", "\ufeff1", "1\u200b", "$1", "1%"]


def _number():
    floats = st.floats(allow_nan=True, allow_infinity=True).map(repr)
    formatted = st.floats(min_value=-1e308, max_value=1e308, allow_nan=False).flatmap(
        lambda v: st.sampled_from([f"{v:g}", f"{v:.3e}", f"{v:f}"[:40], repr(v)]))
    return st.one_of(st.sampled_from(MAGNITUDES), st.sampled_from(SPECIALS), floats, formatted,
                     st.integers(-10**6, 10**30).map(str))


def _unit(unit: str):
    return st.sampled_from(sorted(UNITS[unit]))


@st.composite
def quantity_text(draw, unit: str, ranges: bool = True, lists: bool = True) -> str:
    """A text for an option of SI unit ``unit``: valid, invalid or garbage."""
    kind = draw(st.sampled_from(
        ["valid"] * 12 + ["no unit", "wrong unit", "decimal comma", "unicode minus", "garbage",
                         "long", "text"] + (["list"] * 2 if lists else [])
        + (["range"] * 2 if ranges else [])))
    num = draw(_number())
    sep = draw(st.sampled_from(["", "", " "]))
    u = draw(_unit(unit))
    if kind == "valid":
        return f"{num}{sep}{u}"
    if kind == "no unit":
        return num
    if kind == "wrong unit":
        return f"{num}{sep}{draw(st.sampled_from(WRONG_UNITS))}"
    if kind == "decimal comma":
        a, b = draw(st.integers(0, 999)), draw(st.integers(0, 999))
        return f"{a},{b}{sep}{u}"
    if kind == "unicode minus":
        return f"\u2212{num.lstrip('+-')}{sep}{u}"
    if kind == "garbage":
        return draw(st.sampled_from(GARBAGE)) + draw(st.sampled_from(["", u]))
    if kind == "long":
        return draw(st.sampled_from(["1" * 5000 + u, "9" * 400 + u, "0." + "0" * 400 + "1" + u,
                                     u * 3000 or "x" * 3000, "1" + "0" * 330 + u,
                                     "1e" + "9" * 30 + u, "1e-" + "9" * 30 + u]))
    if kind == "text":
        return draw(st.text(st.characters(blacklist_categories=("Cs",),
                                          blacklist_characters="\x00"), max_size=24))
    if kind == "list":
        items = draw(st.lists(st.one_of(st.builds(lambda n, x: f"{n}{x}", _number(), _unit(unit)),
                                        _number()), min_size=1, max_size=3))
        return ",".join(items)
    start = f"{draw(_number())}{u}"
    stop = f"{draw(_number())}{draw(_unit(unit))}"
    count = draw(st.sampled_from(["", "0", "1", "2", "3", "5", "-1", "1.5", "x", "1e2",
                                  str(10**8 + 1), str(10**9), "99999999999999999999"]))
    spacing = draw(st.sampled_from(["", "", ":log", ":lin", ":LOG", ":"]))
    return ":".join(p for p in (start, stop, count) if p) + spacing


def _option(draw, flag: str, text: str) -> list[str]:
    """``--flag TEXT``, or ``--flag=TEXT`` (always for a text that starts with '-')."""
    if text.startswith("-") or draw(st.booleans()):
        return [f"{flag}={text}"]
    return [flag, text]


def _options(draw, table: dict, at_least: int = 1, at_most: int = 3) -> list[str]:
    flags = draw(st.lists(st.sampled_from(sorted(table)), min_size=at_least, max_size=at_most,
                          unique=True))
    argv = []
    for flag in flags:
        unit, ranges = table[flag]
        argv += _option(draw, flag, draw(quantity_text(unit, ranges=ranges)))
    return argv


PREDICT_OPTIONS = {"--load": ("N", True), "--tip-radius": ("m", True), "--spacing": ("m", True),
                   "--work-of-adhesion": ("N/m", True), "--shear-strength": ("Pa", True),
                   "--loss-fraction": ("", True), "--hydration": ("AU", True),
                   "--countersurface-young-modulus": ("Pa", False),
                   "--countersurface-poisson": ("", False)}
SKIN_MODULUS_OPTIONS = {"--length-scale": ("m", True), "--hydration": ("AU", False)}
SKIN_CONTACT_OPTIONS = {"--probe-radius": ("m", True), "--load": ("N", True),
                        "--work-of-adhesion": ("N/m", False), "--hydration": ("AU", False)}
PROBE_OPTIONS = {"--probe-radius": ("m", False), "--load-range": ("N", True),
                 "--shear-strength": ("Pa", False), "--loss-fraction": ("", False),
                 "--work-of-adhesion": ("N/m", False), "--hydration": ("AU", False)}
SWEEP_OPTIONS = {"--load": ("N", True), "--tip-radius": ("m", True), "--spacing": ("m", True),
                 "--work-of-adhesion": ("N/m", True), "--shear-strength": ("Pa", True),
                 "--loss-fraction": ("", True), "--hydration": ("AU", True)}
VARIABILITY_OPTIONS = {"--load": ("N", False), "--tip-radius": ("m", False),
                       "--spacing": ("m", False), "--hydration": ("AU", False)}
DESIGN_OPTIONS = {"--load": ("N", False), "--tip-radius": ("m", True), "--spacing": ("m", True),
                  "--asperity-height": ("m", True), "--target": ("", False),
                  "--tolerance": ("", False), "--target-range": ("", True)}
ANALYZE_OPTIONS = {"--min-normal-load": ("N", False), "--steady-trim": ("", False),
                   "--min-stroke-duration": ("s", False), "--stick-slip-min-drop": ("", False),
                   "--adhesion-force": ("N", False)}
SMALL_INT = ["0", "1", "2", "3", "-1", "1.5", "x", "", "1e3", "99999999999999999999"]


@st.composite
def predict_case(draw):
    base = ["predict", "--format", "json"] + draw(st.sampled_from(
        [["--texture", "R5-L50"], ["--texture", "R2-L20"], ["--tip-radius", "5um",
                                                             "--spacing", "50um"], []]))
    skin = draw(st.sampled_from([[], [], ["--skin", "damp"], ["--skin", "cleaned"],
                                 ["--skin", "wet"]]))
    return base + skin + _options(draw, PREDICT_OPTIONS)


@st.composite
def skin_modulus_case(draw):
    return ["skin", "modulus", "--format", "json"] + _options(draw, SKIN_MODULUS_OPTIONS)


@st.composite
def skin_contact_case(draw):
    argv = ["skin", "contact", "--format", "json"]
    argv += _options(draw, SKIN_CONTACT_OPTIONS)
    if "--probe-radius" not in " ".join(argv) and draw(st.booleans()):
        argv += ["--probe-radius", "1mm"]
    if "--load" not in " ".join(argv) and draw(st.booleans()):
        argv += ["--load", "0.1N"]
    return argv


@st.composite
def probe_case(draw):
    argv = ["probe", "--format", "json", "--points", draw(st.sampled_from(["5"] * 5 + SMALL_INT))]
    if draw(st.booleans()):
        argv += ["--case", draw(st.sampled_from(["1", "3", "9", "0", "10", "-1"]))]
    else:
        argv += ["--probe-radius", "5mm", "--load-range", "0.01N:1N"]
    return argv + _options(draw, PROBE_OPTIONS)


@st.composite
def sweep_case(draw):
    argv = ["sweep", "--texture", "R5-L50", "--format", "json"]
    if draw(st.booleans()):
        argv.append("--log")
    return argv + _options(draw, SWEEP_OPTIONS, at_most=2)


@st.composite
def variability_case(draw):
    argv = ["variability", "--texture", "R5-L50", "--format", "json", "--samples",
            draw(st.sampled_from(["20"] * 5 + SMALL_INT))]
    return argv + _options(draw, VARIABILITY_OPTIONS, at_most=2)


@st.composite
def design_case(draw):
    argv = ["design", "--format", "json", "--grid", draw(st.sampled_from(["3"] * 4 + SMALL_INT)),
            "--samples", draw(st.sampled_from(["5"] * 4 + SMALL_INT))]
    opts = _options(draw, DESIGN_OPTIONS, at_most=2)
    if "--target" not in " ".join(opts):
        argv += ["--target", "0.5"]
    return argv + opts


@st.composite
def analyze_case(draw):
    argv = ["analyze", str(recording_path()), "--format", "json"]
    argv += _options(draw, ANALYZE_OPTIONS, at_most=2)
    for flag, choices in (("--force-unit", ["N", "mN", "kg", "", "m", "\u00b5N", "xx"]),
                          ("--time-unit", ["s", "ms", "N", "", "h", "min"]),
                          ("--delimiter", [",", ";", "\t", "", "ab", " ", "\\t", "|"])):
        if draw(st.integers(0, 5)) == 0:
            argv += [f"{flag}={draw(st.sampled_from(choices))}"]
    return argv


def cli_case():
    return st.one_of(predict_case(), skin_modulus_case(), skin_contact_case(), probe_case(),
                     sweep_case(), variability_case(), design_case(), analyze_case())


# -- how a person reads a quantity text -----------------------------------------------------------

_NUM = r"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?"


def person_reading(text: str, unit: str):
    """(kind, value) a person reads from ``text`` for an option in ``unit``.

    kind: ``quantity`` (a number and a unit as the conventions accept it), ``list``,
    ``decimal comma`` (to be refused; a person reads the comma as a decimal point),
    ``unreadable`` (no one number a person would read: to be refused). Value in SI.
    """
    units = UNITS[unit]
    alternatives = "|".join(re.escape(u) for u in sorted(units, key=len, reverse=True) if u)
    unit_re = f"(?:{alternatives})" if alternatives else ""
    t = text.strip().replace("\u2212", "-")

    def one(piece):
        m = re.fullmatch(rf"({_NUM})\s*({unit_re})" if unit_re else rf"({_NUM})", piece.strip())
        if not m:
            return None
        return float(m.group(1)) * units[m.group(2) if unit_re else ""]

    v = one(t)
    if v is not None:
        return "quantity", v
    m = re.fullmatch(rf"([+-]?[0-9]+),([0-9]+)\s*({unit_re})" if unit_re else
                     r"([+-]?[0-9]+),([0-9]+)", t)
    if m:
        return "decimal comma", float(f"{m.group(1)}.{m.group(2)}") * units[
            m.group(3) if unit_re else ""]
    parts = t.split(",")
    if len(parts) > 1:
        values = [one(p) for p in parts]
        if all(v is not None for v in values):
            return "list", values
    return "unreadable", None


#: Where ``predict`` echoes the value it read from each quantity option.
PREDICT_ECHO = {"--load": ("normal_load", "N"), "--tip-radius": ("tip_radius", "m"),
                "--spacing": ("spacing", "m"), "--work-of-adhesion": ("work_of_adhesion", "N/m"),
                "--shear-strength": ("shear_strength", "Pa"),
                "--loss-fraction": ("loss_fraction", ""), "--hydration": ("hydration", "AU")}


def _options_given(argv) -> dict[str, str]:
    out, i = {}, 0
    while i < len(argv):
        a = argv[i]
        if a.startswith("--") and "=" in a:
            k, v = a.split("=", 1)
            out[k] = v
        elif a.startswith("--") and i + 1 < len(argv) and not argv[i + 1].startswith("--"):
            out[a] = argv[i + 1]
            i += 1
        i += 1
    return out


def _same(a, b) -> bool:
    a, b = np.atleast_1d(np.asarray(a, dtype=float)), np.atleast_1d(np.asarray(b, dtype=float))
    if a.shape != b.shape:
        return False
    return bool(np.all(np.isclose(a, b, rtol=1e-9, atol=0.0) | ((a == 0) & (b == 0))))


def misreadings(run: Run) -> list[str]:
    """Quantity texts ``predict`` accepted with a value other than a person reads (status 0,
    from the values it echoes in its JSON ``inputs``)."""
    if run.status != 0 or run.argv[:1] != ["predict"] or not run.out.strip():
        return []
    try:
        inputs = json.loads(run.out)["inputs"]
    except (ValueError, KeyError):
        return []
    found = []
    for flag, text in _options_given(run.argv).items():
        if flag not in PREDICT_ECHO:
            continue
        key, unit = PREDICT_ECHO[flag]
        if key not in inputs:
            continue
        kind, value = person_reading(text, unit)
        got = inputs[key]
        if kind == "decimal comma":
            found.append(f"{flag} {text!r} (a decimal comma) accepted as {got!r}")
        elif kind == "unreadable":
            found.append(f"{flag} {text!r} (no number as written) accepted as {got!r}")
        elif got is not None and not _same(got, value):
            found.append(f"{flag} {text!r} reads {value!r} but was taken as {got!r}")
    return found


# -- a recording to analyse ---------------------------------------------------------------------

@functools.lru_cache(maxsize=1)
def recording_path() -> Path:
    """A valid simulated recording (2 strokes at 100 Hz), written once per session."""
    folder = Path(tempfile.mkdtemp(prefix="tactile-fuzz-"))
    atexit.register(shutil.rmtree, folder, ignore_errors=True)
    path = folder / "recording.csv"
    run = run_cli(["simulate", "--output", str(path), "--strokes", "2", "--seed", "3"])
    assert run.status == 0, str(run)
    return path


@functools.lru_cache(maxsize=1)
def recording_bytes() -> bytes:
    return recording_path().read_bytes()


def _lines(data: bytes) -> list[bytes]:
    return data.split(b"\n")


CELL_TEXTS = [b"", b"nan", b"NaN", b"inf", b"-inf", b"1e309", b"1e-320", b"abc", b"\xe2\x88\x921",
              b"1,5", b"1.5.5", b"0x1", b"  ", b'"1"', b"1e5e5", b"-0", b"9" * 400, b"\x00",
              b"\xff\xfe", b"1;2", b"NULL", b"N/A", b"1_0"]
HEADER_EDITS = [(b"Fz [N]", b"Fz [mN]"), (b"Fz [N]", b"Fz [kg]"), (b"Fz [N]", b"Fz"),
                (b"Fx [N]", b"Fz [N]"), (b"time [s]", b"time [ms]"), (b"time [s]", b"t"),
                (b"time [s]", b"time [N]"), (b"Fy [N],", b""), (b"Fx", b"fx"),
                (b"[N]", b"[\xc2\xb5N]"), (b",", b",,"), (b"time", b"time,time")]


class Mutated(tuple):
    """(bytes, mutations) of a mutated recording, shown by its mutations (the recording they
    apply to is the same every session: ``recording_path``)."""

    def __repr__(self):
        data, done = self
        return f"Mutated({len(data)} bytes, sha256 {hashlib.sha256(data).hexdigest()[:12]}: " \
               f"{done!r})"


@st.composite
def mutated_recording(draw) -> Mutated:
    """The valid recording with 1-4 random mutations, and what they were."""
    data = recording_bytes()
    done = []
    for _ in range(draw(st.integers(1, 4))):
        op = draw(st.sampled_from(["delete", "duplicate", "swap", "cell", "header", "truncate",
                                   "insert", "delimiter", "crlf", "comments", "reverse",
                                   "empty", "header only", "constant column", "time back"]))
        lines = _lines(data)
        n = len(lines)
        i, j = draw(st.integers(0, max(n - 1, 0))), draw(st.integers(0, max(n - 1, 0)))
        if op == "delete" and n:
            k = draw(st.integers(1, 50))
            del lines[i:i + k]
            op = f"delete {k} line(s) at {i}"
        elif op == "duplicate" and n:
            lines.insert(i, lines[i])
            op = f"duplicate line {i}"
        elif op == "swap" and n:
            lines[i], lines[j] = lines[j], lines[i]
            op = f"swap lines {i} and {j}"
        elif op == "cell" and n:
            cells = lines[i].split(b",")
            c = draw(st.integers(0, len(cells) - 1))
            cells[c] = draw(st.sampled_from(CELL_TEXTS))
            lines[i] = b",".join(cells)
            op = f"cell {c} of line {i} -> {cells[c]!r}"
        elif op == "header":
            old, new = draw(st.sampled_from(HEADER_EDITS))
            for k, line in enumerate(lines):
                if line.startswith(b"time"):
                    lines[k] = line.replace(old, new, 1)
                    break
            op = f"header {old!r} -> {new!r}"
        elif op == "truncate":
            cut = draw(st.integers(0, len(data)))
            data = data[:cut]
            done.append(f"truncate at byte {cut}")
            continue
        elif op == "insert":
            at = draw(st.integers(0, len(data)))
            junk = draw(st.one_of(st.binary(min_size=1, max_size=16), st.sampled_from(
                [b"\x00", b"\xef\xbb\xbf", b"\r", b"\n\n\n", b"\xff", b",", b"#", b'"'])))
            data = data[:at] + junk + data[at:]
            done.append(f"insert {junk!r} at byte {at}")
            continue
        elif op == "delimiter":
            new = draw(st.sampled_from([b";", b"\t", b" ", b"|", b", "]))
            every = draw(st.booleans())
            lines = [line.replace(b",", new) if every or k == i else line
                     for k, line in enumerate(lines)]
            op = f"delimiter -> {new!r} ({'every line' if every else f'line {i}'})"
        elif op == "crlf":
            lines = [line + b"\r" for line in lines]
        elif op == "comments":
            lines = [line for line in lines if not line.startswith(b"#")]
        elif op == "reverse":
            head = [k for k, line in enumerate(lines) if line.startswith(b"time")]
            h = head[0] + 1 if head else 0
            lines = lines[:h] + lines[h:][::-1]
        elif op == "empty":
            lines = []
        elif op == "header only":
            lines = [line for line in lines if line.startswith((b"#", b"time"))]
        elif op == "constant column":
            c = draw(st.integers(1, 3))
            for k, line in enumerate(lines):
                cells = line.split(b",")
                if cells[0][:1].isdigit() and len(cells) > c:
                    cells[c] = b"0"
                    lines[k] = b",".join(cells)
            op = f"column {c} all 0"
        elif op == "time back":
            rows = [k for k, line in enumerate(lines) if line[:1].isdigit()]
            if rows:
                k = rows[min(i, len(rows) - 1)]
                cells = lines[k].split(b",")
                cells[0] = b"0.000000"
                lines[k] = b",".join(cells)
            op = f"time of a row set back to 0 ({i})"
        data = b"\n".join(lines)
        done.append(op)
    return Mutated((data, done))


def analyze_mutated(data: bytes) -> tuple[Run, list[str]]:
    """``tactile analyze FILE --format json`` on ``data``: the run and the file problems (the
    input changed or removed, files left beside it)."""
    folder = Path(tempfile.mkdtemp(prefix="tactile-fuzz-rec-"))
    path = folder / "recording.csv"
    path.write_bytes(data)
    before = hashlib.sha256(data).hexdigest()
    run = run_cli(["analyze", str(path), "--format", "json"])
    problems = []
    if not path.exists():
        problems.append("input file removed")
    elif hashlib.sha256(path.read_bytes()).hexdigest() != before:
        problems.append("input file changed")
    left = sorted(p.name for p in folder.iterdir() if p.name != "recording.csv")
    if left:
        problems.append(f"files left beside the input: {left}")
    shutil.rmtree(folder, ignore_errors=True)
    return run, problems


# -- the Python API -------------------------------------------------------------------------------

def _api_value(unit: str):
    arrays = st.lists(st.one_of(st.floats(allow_nan=True, allow_infinity=True),
                                st.sampled_from([1e-320, 1e-310, 1e308, 0.5, 1e-6, 50e-6])),
                      min_size=1, max_size=5).map(np.array)
    return st.one_of(st.floats(allow_nan=True, allow_infinity=True),
                     st.sampled_from([1e-320, 1e-310, 5e-324, 1e-300, 1e308, 1e-6, 5e-6, 50e-6,
                                      0.5, 1.0, 20.0, 97.0, 1e6]),
                     st.integers(-5, 10**6), arrays, arrays.map(list),
                     quantity_text(unit, ranges=False), st.none())


@st.composite
def api_kwargs(draw) -> dict:
    kw = {}
    texture = draw(st.sampled_from([None, "R5-L50", "R2-L20", "R20-L200", "bogus", ""]))
    if texture is not None:
        kw["texture"] = texture
    for name, unit in (("tip_radius", "m"), ("spacing", "m"), ("normal_load", "N"),
                       ("work_of_adhesion", "N/m"), ("shear_strength", "Pa"),
                       ("loss_fraction", ""), ("hydration", "AU")):
        if draw(st.integers(0, 2)) == 0 or (name in ("tip_radius", "spacing")
                                            and texture is None):
            kw[name] = draw(_api_value(unit))
    if draw(st.integers(0, 3)) == 0:
        kw["skin"] = draw(st.sampled_from(["normal", "damp", "cleaned", "hydrated", "wet", ""]))
    return kw


def api_problems(kwargs: dict) -> list[str]:
    """How ``tactile_friction.predict(**kwargs)`` breaks its contract: an InputError, or a
    result whose valid elements are finite and sane (and whose JSON is standard)."""
    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore")
        try:
            res = tf.predict(**kwargs)
        except tf.InputError:
            return []
        except Exception as exc:  # noqa: BLE001 - the finding
            return [f"{type(exc).__name__}: {exc}"[:300]]
        valid = np.asarray(res.valid)
        problems = []
        for key in ("friction_coefficient", "contact_ratio", "friction_force"):
            x = np.broadcast_to(np.asarray(getattr(res, key), dtype=float), valid.shape)
            bad = valid & ~np.isfinite(x)
            if key == "friction_coefficient":
                bad |= valid & np.isfinite(x) & (x > MU_MAX)
            if key == "contact_ratio":
                bad |= valid & np.isfinite(x) & (x >= 1)
            if np.any(bad):
                problems.append(f"valid {key} = {x[bad][:3]}")
        try:
            json.dumps(res.to_dict(), allow_nan=False, default=str)
        except ValueError as exc:
            problems.append(f"to_dict is not standard JSON: {exc}")
        return problems


# -- the tests -----------------------------------------------------------------------------------

@FUZZ
@given(cli_case())
def test_cli_quantity_options_keep_the_conventions(argv):
    run = run_cli(argv)
    problems = contract_problems(run)
    assert not problems, f"{run}: {problems}"


@settings(FUZZ, max_examples=100)
@given(st.data())
def test_predict_reads_quantity_texts_as_written(data):
    flag = data.draw(st.sampled_from(["--load", "--tip-radius", "--spacing", "--shear-strength",
                                      "--hydration"]))
    unit = PREDICT_ECHO[flag][1]
    text = data.draw(quantity_text(unit, ranges=False))
    argv = ["predict", "--texture", "R5-L50", "--format", "json"] + _option(data.draw, flag, text)
    run = run_cli(argv)
    found = misreadings(run)
    assert not found, f"{run}: {found}"


#: Texts the conventions refuse that a parser might read as another number.
MISREAD_TEXTS = ["5,5N", "0,5N", "1,5 N", "\u22121N", "2*3N", "1..5N", "1/2N", "N", "2^2 N",
                 "(1)N", "1_000N"]


@pytest.mark.parametrize("text", MISREAD_TEXTS)
def test_predict_refuses_texts_a_person_reads_otherwise(text):
    run = run_cli(["predict", "--texture", "R5-L50", f"--load={text}", "--format", "json"])
    assert run.status == 2 and "--load" in run.err, str(run)
    assert not contract_problems(run), f"{run}: {contract_problems(run)}"


@pytest.mark.parametrize("text", ["9" * 400 + "N", "1" + "0" * 330 + "N", "1" * 5000 + "N"])
def test_predict_refuses_overlong_numbers_with_one_line(text):
    run = run_cli(["predict", "--texture", "R5-L50", f"--load={text}", "--format", "json"])
    assert run.status == 2 and not contract_problems(run), f"{run}: {contract_problems(run)}"


@pytest.mark.parametrize("argv", [
    ["predict", "--texture", "R5-L50", "--load=1e-310N", "--format", "json"],
    ["predict", "--texture", "R5-L50", "--load=5e-324N", "--format", "json"],
    ["probe", "--probe-radius", "5mm", "--load-range", "1e-320N:1e-310N:3", "--laws", "thesis",
     "--format", "json"],
    ["sweep", "--texture", "R5-L50", "--load", "1e-320N:1e-300N:3", "--format", "json"],
])
def test_tiny_loads_are_never_valid_absurd_results(argv):
    run = run_cli(argv)
    assert not contract_problems(run), f"{run}: {contract_problems(run)}"


@settings(FUZZ, max_examples=150)
@given(api_kwargs())
def test_api_predict_refuses_or_returns_finite_valid_results(kwargs):
    problems = api_problems(kwargs)
    assert not problems, f"predict(**{kwargs!r}): {problems}"


@settings(FUZZ, max_examples=100)
@given(mutated_recording())
def test_mutated_recordings_are_read_or_refused_and_never_changed(case):
    data, mutations = case
    run, file_problems = analyze_mutated(data)
    problems = contract_problems(run) + file_problems
    assert not problems, f"mutations {mutations}: {run}: {problems}"


def _without_comments(data: bytes) -> bytes:
    return b"\n".join(line for line in data.split(b"\n") if not line.startswith(b"#"))


#: Recordings the fuzz found mishandled (each must be read or refused in one line).
FOUND_RECORDINGS = {
    # the header separated by spaces, the rows by commas: pandas IndexError (status 70)
    "space-separated header": lambda d: _without_comments(d).replace(
        b"time [s],Fx [N],Fy [N],Fz [N]", b"time [s] Fx [N] Fy [N] Fz [N]"),
    # rows in reverse order: refused, but in two lines
    "time decreasing": lambda d: b"\n".join(
        d.split(b"\n")[:4] + d.split(b"\n")[4:][::-1]),
}


@pytest.mark.parametrize("name", sorted(FOUND_RECORDINGS))
def test_recordings_the_fuzz_found_are_refused_in_one_line(name):
    run, file_problems = analyze_mutated(FOUND_RECORDINGS[name](recording_bytes()))
    problems = contract_problems(run) + file_problems
    assert not problems, f"{name}: {run}: {problems}"


@pytest.mark.parametrize("options", [["--delimiter="], ["--force-unit=kg"], ["--time-unit=N"],
                                     ["--delimiter=;"]])
def test_analyze_options_the_fuzz_found_are_refused_in_one_line(options):
    run = run_cli(["analyze", str(recording_path()), "--format", "json"] + options)
    assert run.status == 2 and not contract_problems(run), f"{run}: {contract_problems(run)}"


def test_the_pristine_recording_is_analysed():
    run, file_problems = analyze_mutated(recording_bytes())
    assert run.status == 0 and not file_problems and not contract_problems(run), str(run)


# -- the larger fuzz: python tests/test_fuzz.py -----------------------------------------------------

def _big_fuzz(cli_cases: int = 1200, recordings: int = 500, api_cases: int = 300,
              seed: int = 20261215) -> dict:
    """Run the larger fuzz with a fixed seed; returns the counts and the first examples."""
    from collections import Counter

    from hypothesis import seed as fixed_seed

    counts: Counter = Counter()
    examples: dict[str, list[str]] = {}

    def note(kind: str, text: str, command: str = ""):
        counts[kind] += 1
        if command:
            counts[f"{kind}, {command}"] += 1
        if len(examples.setdefault(kind, [])) < 8:
            examples[kind].append(text)

    def classify(problems, text, command=""):
        for p in problems:
            if p == "traceback":
                note("tracebacks", text, command)
            elif p.startswith("unexpected"):
                note("unexpected errors (status 70)", text, command)
            elif p.startswith("exit status"):
                note("other exit statuses", text + f" [{p}]", command)
            elif p.startswith("stderr"):
                note("refusals not on one line", text + f" [{p}]", command)
            elif p.startswith("not standard JSON"):
                note("non-standard JSON", text, command)
            elif p.startswith("absurd"):
                note("absurd results returned valid", text + f" [{p}]", command)
            elif p.startswith("input file"):
                note("inputs destroyed", text + f" [{p}]", command)
            elif p.startswith("files left"):
                note("files left beside the input", text + f" [{p}]", command)
            else:
                note("other", text + f" [{p}]", command)

    def command_of(argv):
        return " ".join(argv[:2]) if argv[0] == "skin" else argv[0]

    runs = settings(max_examples=cli_cases, deadline=None, database=None,
                    phases=[Phase.generate], suppress_health_check=list(HealthCheck))

    @fixed_seed(seed)
    @runs
    @given(cli_case())
    def cli(argv):
        run = run_cli(argv)
        command = command_of(argv)
        counts["command lines"] += 1
        counts[f"command lines, status {run.status}"] += 1
        counts[f"status {run.status}, {command}"] += 1
        classify(contract_problems(run), str(run), command)
        if run.status == 0 and run.warnings:
            note("warnings printed on success", f"{run} {run.warnings[:1]}", command)

    @fixed_seed(seed + 1)
    @settings(runs, max_examples=cli_cases // 2)
    @given(st.data())
    def reading(data):
        flag = data.draw(st.sampled_from(sorted(PREDICT_ECHO)))
        text = data.draw(quantity_text(PREDICT_ECHO[flag][1], ranges=False))
        run = run_cli(["predict", "--texture", "R5-L50", "--format", "json"]
                      + _option(data.draw, flag, text))
        counts["quantity texts read by predict"] += 1
        for m in misreadings(run):
            note("silently misread values", m)
        classify(contract_problems(run), str(run), "predict")

    @fixed_seed(seed + 2)
    @settings(runs, max_examples=recordings)
    @given(mutated_recording())
    def mutated(case):
        data, mutations = case
        run, file_problems = analyze_mutated(data)
        counts["mutated recordings"] += 1
        counts[f"mutated recordings, status {run.status}"] += 1
        classify(contract_problems(run) + file_problems, f"mutations {mutations}: {run}",
                 "analyze (mutated recording)")

    @fixed_seed(seed + 3)
    @settings(runs, max_examples=api_cases)
    @given(api_kwargs())
    def api(kwargs):
        counts["API calls"] += 1
        for p in api_problems(kwargs):
            kind = "absurd results returned valid" if p.startswith("valid") else \
                "API errors other than InputError"
            note(kind, f"predict(**{kwargs!r}): {p}")

    for part in (cli, reading, mutated, api):
        part()
    return {"counts": dict(counts), "examples": examples}


if __name__ == "__main__":
    import time

    t0 = time.perf_counter()
    report = _big_fuzz(*(int(a) for a in sys.argv[1:4]))
    print(f"fuzz finished in {time.perf_counter() - t0:.0f} s (seed 20261215)")
    counts = report["counts"]
    for key in ("command lines", "quantity texts read by predict", "mutated recordings",
                "API calls", "tracebacks", "unexpected errors (status 70)",
                "other exit statuses", "refusals not on one line", "non-standard JSON",
                "silently misread values", "inputs destroyed", "files left beside the input",
                "absurd results returned valid", "API errors other than InputError",
                "warnings printed on success", "other"):
        print(f"  {key:<34} {counts.get(key, 0)}")
    print("by command:")
    for key in sorted(k for k in counts if ", " in k):
        print(f"  {key:<60} {counts[key]}")
    for kind, texts in report["examples"].items():
        print(f"\n{kind}:")
        for t in texts:
            print(f"  - {t[:400]}")
    sys.stdout.flush()
