"""The pint-free fast path of the unit conversion (issue 14).

Units made of SI symbols with SI prefixes are converted by a table of powers of ten, without
importing pint; every value must be the one the pint path gives, bit for bit, and every refusal
the same message. Anything else still goes to pint.
"""

from __future__ import annotations

import math
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from tactile_friction import units
from tactile_friction.units import InputError, as_si, parse_list, parse_range

PREFIXES = ["", "P", "T", "G", "M", "k", "h", "d", "c", "m", "u", "n", "p", "f", "µ", "μ"]
#: Symbol -> (its SI unit as a target, another spelling of that target, a target of another
#: dimension).
SYMBOLS = {
    "m": ("m", "m", "N"), "g": ("kg", "kg", "m"), "s": ("s", "s", "Hz"),
    "N": ("N", "kg*m/s^2", "Pa"), "Pa": ("Pa", "N/m^2", "N"), "J": ("J", "N*m", "W"),
    "W": ("W", "J/s", "J"), "Hz": ("Hz", "1/s", "s"), "K": ("K", "K", "m"),
}
#: Powers as the grammar writes them, and as a target writes them.
POWERS = [("", ""), ("^2", "^2"), ("**2", "^2"), ("^3", "^3"), ("^-1", "^-1"), ("^-2", "^-2"),
          ("^(1/2)", "^(1/2)"), ("^(-1/2)", "^(-1/2)"), ("^(−1/2)", "^(-1/2)"), ("^0.5", "^0.5"),
          ("^(3/2)", "^(3/2)"), ("^4", "^4")]
COMPOUNDS = [
    ("mN/m", "N/m"), ("20mN / m", None), ("J/m^2", "J/m^2"), ("mJ/m^2", "N/m"),
    ("kg*m/s^2", "N"), ("g*mm/ms^2", "N"), ("um^2", "m^2"), ("mm^2", "m^2"), ("mm²", "m^2"),
    ("mm/s", "m/s"), ("N/(m*s)", "N/m/s"), ("N/m/s", "Pa*m/s"), ("Pa*s", "Pa*s"),
    ("Pa s", "Pa*s"), ("Pa·s", "Pa*s"), ("/s", "Hz"), ("/mm", "1/m"), ("/mm^2", "1/m^2"),
    ("mm^-1", "1/m"), ("kHz", "Hz"), ("MHz", "1/s"), ("uN", "N"), ("µN", "N"), ("nN", "N"),
    ("kPa", "Pa"), ("GPa", "N/m^2"), ("kg/m^3", "kg/m^3"), ("g/cm^3", "kg/m^3"),
    ("kg/m^2", "kg/m^2"), ("N/m^(1/2)", "N/m^(1/2)"), ("N m^(−1/2)", "N/m^(1/2)"),
    ("N/um^(1/2)", "N/m^(1/2)"), ("(m/s)^2", "m^2/s^2"), ("(mm/ms)**2", "m^2/s^2"),
    ("J / m s", "N*s"), ("m^-1 s", "s/m"), ("m m", "m^2"), ("m*m*m/m", "m^2"),
    ("kPa*um", "N/m"), ("W/(m*K)", "W/m/K"), ("mW/m/K", "W/(m*K)"), ("J/(kg K)", "J/kg/K"),
    ("mK", "K"), ("uJ/um^2", "J/m^2"), ("cm^3", "m^3"), ("ms^-2", "1/s^2"), ("Hz s", "1"),
    ("kN*mm", "J"), ("hPa", "Pa"), ("dm", "m"), ("fm", "m"), ("Ps", "s"), ("PPa", "Pa"),
]
VALUES = ["5", "1", "0.1", "-7.25", "2.5e3", "123.456", "3e-7", "1e20", "0.005", "−0.7"]


@pytest.fixture
def pint_path(monkeypatch):
    """The conversion by pint alone: the fast path switched off, the caches emptied before and
    after (so that neither run sees the other's factors)."""
    units._factor.cache_clear()
    monkeypatch.setattr(units, "_fast_factor", lambda spelling, target: None)
    yield
    monkeypatch.undo()
    units._factor.cache_clear()


def _read_all(cases):
    """``(text, target) -> float.hex() of the SI value or the InputError message``."""
    out = {}
    for text, target in cases:
        try:
            out[text, target] = as_si(text, "--x", target, minimum=None).hex()
        except InputError as exc:
            out[text, target] = f"error: {exc}"
    return out


def _spelling(unit_text: str) -> str:
    spelling, kind, _ = units._syntax(unit_text)
    assert not kind, unit_text
    return spelling


def _generated_units():
    """Every prefix x every symbol x every power, with its target, another spelling of the
    target and a target of another dimension."""
    for prefix in PREFIXES:
        for symbol, (target, alias, wrong) in SYMBOLS.items():
            for power, target_power in POWERS:
                unit = f"{prefix}{symbol}{power}"
                yield unit, [target + target_power, f"({alias}){target_power}",
                             wrong + target_power]


def _all_cases():
    cases = []
    for unit, targets in _generated_units():
        for target in targets:
            cases += [(f"{v} {unit}", target) for v in VALUES[:4]]
        cases.append((f"{VALUES[4]}{unit}", targets[0]))          # no space
    for unit, target in COMPOUNDS:
        text = unit if unit[:1].isdigit() else f"1 {unit}"
        for t in ([target] if target else ["N/m"]) + ["m", "Pa"]:
            cases += [(text, t)] + [(f"{v} {unit}", t) for v in VALUES if text == f"1 {unit}"]
    for p1 in PREFIXES[:14]:                                     # cross-prefixed compounds
        for p2 in PREFIXES[:14]:
            cases += [(f"2.5 {p1}N/{p2}m", "N/m"), (f"7 {p1}J/{p2}m^2", "N/m"),
                      (f"3 {p1}g*{p2}m/s^2", "N"), (f"0.4 {p1}m/{p2}s", "m/s")]
    return cases


CASES = _all_cases()


def _unit_of(text: str) -> str:
    return text[units._NUMBER.match(text).end():].strip()


def test_the_generated_set_is_large_and_mostly_fast():
    fast = sum(units._fast_factor(_spelling(_unit_of(text)), target) is not None
               for text, target in CASES)
    assert len(CASES) > 8000
    assert fast > 0.8 * len(CASES)          # the rest: mm^(1/2), mm², ... go to pint


def test_the_fast_path_gives_the_value_and_the_message_of_pint(request):
    fast = _read_all(CASES)
    request.getfixturevalue("pint_path")
    slow = _read_all(CASES)
    differ = [(k, fast[k], slow[k]) for k in CASES if fast[k] != slow[k]]
    assert not differ, differ[:10]
    # the set holds values, wrong dimensions and both kinds of conversion
    assert sum(v.startswith("error:") and "wrong dimension" in v for v in fast.values()) > 1000
    assert sum(not v.startswith("error:") for v in fast.values()) > 5000


@pytest.mark.parametrize("symbol", list(SYMBOLS))
def test_every_prefixed_symbol_is_read_without_pint(symbol):
    target, _, wrong = SYMBOLS[symbol]
    for prefix in PREFIXES:
        for power, target_power in POWERS:
            spelling = _spelling(f"{prefix}{symbol}{power}")
            how, data = units._fast_factor(spelling, target + target_power) or (None, None)
            k = (units._FAST_PREFIXES.get(prefix.replace("µ", "u").replace("μ", "u"), 0)
                 - (3 if symbol == "g" else 0)) * units._fast_exponent(
                     {"": "1", "^(1/2)": "0.5", "^(-1/2)": "-0.5", "^(−1/2)": "-0.5",
                      "^(3/2)": "1.5"}.get(power, power.lstrip("^*")))
            if not k.is_integer():              # mm^(1/2): not a power of ten, pint's job
                assert how is None
                continue
            k = int(k)
            assert (how, data) == (("divisor", float(f"1e{-k}")) if k < 0
                                   else ("factor", float(f"1e{k}"))), (prefix, symbol, power)
            assert units._fast_factor(spelling, wrong + target_power) == ("dimension", None)


def test_a_prefix_divides_exactly():
    assert as_si("5 um", "x", "m") == 5e-6
    assert as_si("3 nN", "x", "N") == 3e-9
    assert as_si("60 mm^2", "x", "m^2") == 6e-5
    assert as_si("20 mN/m", "x", "N/m") == 0.02
    assert as_si("47kPa", "x", "Pa") == 47e3
    assert as_si("1 fg", "x", "kg") == 1e-18           # pint alone: 1 / 9.999999999999999e+17
    assert units._factor(_spelling("um"), "m") == ("divisor", 1e6)
    assert units._factor(_spelling("km"), "m") == ("factor", 1e3)
    assert units._factor(_spelling("Pm^2"), "m^2") == ("factor", 1e30)


@pytest.mark.parametrize("unit, target", [
    ("meter", "m"), ("micrometer", "m"), ("newton", "N"), ("inch", "m"), ("lbf", "N"),
    ("min", "s"), ("h", "s"), ("degC", "K"), ("degF", "K"), ("cd", "cd"),
    ("Gy", "Gy"), ("T", "T"), ("dam", "m"), ("Em", "m"), ("am", "m"), ("mm^(1/3)", "m^(1/3)"),
    ("m^(1/3)", "m^(1/3)"), ("mm^(1/2)", "m^(1/2)"), ("mm²", "m^2"), ("deg", "rad"),
    ("Å", "m"), ("u", "kg"), ("um", "AU"), ("N", "rad"), ("m_e", "kg"), ("Nm", "J"),
])
def test_other_units_go_to_pint(unit, target):
    assert units._fast_factor(_spelling(unit), target) is None


def test_a_corneometer_reading_is_read_without_pint_as_pint_reads_it(request):
    """``--hydration 70AU`` (the conventions page's unit) takes the fast path: AU to AU is
    the reading itself, the same float as pint's conversion."""
    assert units._fast_factor("AU", "AU") == ("factor", 1.0)
    texts = [("70 AU", "AU"), ("42AU", "AU"), ("97.5 AU", "AU")]
    fast = _read_all(texts)
    request.getfixturevalue("pint_path")
    assert _read_all(texts) == fast


@pytest.mark.parametrize("word, meaning", [
    ("m", (0, "m")), ("mm", (-3, "m")), ("ms", (-3, "s")), ("Pa", (0, "Pa")), ("PPa", (15, "Pa")),
    ("kg", (0, "kg")), ("g", (-3, "kg")), ("Ps", (15, "s")), ("hPa", (2, "Pa")), ("K", (0, "K")),
    ("kK", (3, "K")), ("fm", (-15, "m")), ("Hz", (0, "Hz")), ("mHz", (-3, "Hz")),
])
def test_words_that_look_alike_are_read_as_pint_reads_them(word, meaning):
    k, target = meaning
    assert units._fast_unit(word) == (k, units._fast_unit(target)[1])


def test_the_targets_of_the_code_are_read_fast():
    for target in ("m", "N", "Pa", "N/m", "J/m^2", "m^2", "s", "Hz", "m/s", "Pa*s", "kg/m^3",
                   "kg/m^2", "1/m", "1/m^2", "N/m^(1/2)", "m^2/s^2", "", "1", "K"):
        assert units._fast_unit(target) is not None, target
    for target in ("AU", "rad", "byte", "degC"):
        assert units._fast_unit(target) is None, target


def test_dimension_and_unknown_messages_are_pint_s(request):
    texts = [("5 N", "m"), ("5 um", "N/m"), ("1 kg", "N"), ("2 Hz", "s"), ("5 um um", "m"),
             ("5 um**2 um", "m"), ("3 K", "m"), ("5 foo", "m"), ("5 meter", "N"),
             ("20 degC", "K"), ("1 N/mm^(1/2)", "N/m^(1/2)"), ("70 AU", "AU"), ("5 um", "AU")]
    fast = _read_all(texts)
    request.getfixturevalue("pint_path")
    assert _read_all(texts) == fast
    assert "wrong dimension" in fast["5 N", "m"] and "not a known unit" in fast["5 foo", "m"]
    assert float.fromhex(fast["20 degC", "K"]) == 293.15
    assert math.isclose(float.fromhex(fast["1 N/mm^(1/2)", "N/m^(1/2)"]), 10 ** 1.5)


# --- no pint for SI texts ------------------------------------------------------------------------

def _run(code: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True,
                          text=True, timeout=120)


def test_si_texts_leave_pint_unimported():
    done = _run("""
        import sys
        import tactile_friction.units as u
        assert u.as_si("5 um", "x", "m") == 5e-06
        assert u.as_si("20 mN/m", "x", "N/m") == 0.02
        assert u.as_si("1N", "x", "N") == 1.0
        assert u.as_si("47kPa", "x", "Pa") == 47e3
        assert list(u.parse_values("0.2N,0.5N", "x", "N")) == [0.2, 0.5]
        r = u.parse_values("1um:10mm:13:log", "x", "m")
        assert len(r) == 13 and r[0] == 1e-06 and abs(r[-1] - 0.01) < 1e-15
        assert list(u.as_si(["20 um", "50um"], "x", "m")) == [2e-05, 5e-05]
        assert "pint" not in sys.modules, "pint was imported"
        assert u.as_si("5 micrometer", "x", "m") == 5e-06
        assert "pint" in sys.modules
        assert u.as_si("20 degC", "x", "K") == 293.15
        print("ok")
        """)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "ok"


def test_tactile_predict_leaves_pint_unimported(tmp_path):
    """The goal of issue 14: ``tactile predict --texture R5-L20 --load 1N``."""
    done = subprocess.run(
        [sys.executable, "-c", "import sys, atexit\n"
         "atexit.register(lambda: print('pint' in sys.modules, file=sys.stderr))\n"
         "from tactile_friction.cli import main\n"
         "sys.argv = ['tactile', 'predict', '--texture', 'R5-L20', '--load', '1N']\n"
         "main()\n"], capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert done.stderr.strip().splitlines()[-1] == "False", done.stderr


# --- scalar, array and NaN behaviour unchanged ---------------------------------------------------

def _behaviour():
    out = []
    out.append(type(as_si("5 um", "x", "m")).__name__)
    out.append(as_si("5 um", "x", "m"))
    out.append(as_si(5e-6, "x", "m"))
    out.append(as_si(np.array([1e-6, 2e-6]), "x", "m").tolist())
    out.append(repr(as_si("nan um", "x", "m", allow_nan=True)))
    out.append(repr(as_si(float("nan"), "x", "m", allow_nan=True)))
    out.append(parse_list("1 mN, nan mN", "x", "N", allow_nan=True).tolist().__repr__())
    out.append(parse_range("1um:10mm:13:log", "x", "m").tolist())
    out.append(parse_range("1um:10mm:13", "x", "m").tolist())
    for bad in (("nan um", {}), ("inf um", {}), ("-5 um", {}), ("0 mm", {})):
        try:
            as_si(bad[0], "x", "m", **bad[1])
        except InputError as exc:
            out.append(str(exc))
    try:
        parse_list("1 mN,nan mN", "x", "N")
    except InputError as exc:
        out.append(str(exc))
    return out


def test_scalar_array_and_nan_behaviour_is_unchanged(request):
    fast = _behaviour()
    assert fast[0] == "float" and fast[1] == 5e-6 and fast[4] == "nan" == fast[5]
    assert "not a number" in fast[-1] and "its second element 'nan mN'" in fast[-1]
    request.getfixturevalue("pint_path")
    assert _behaviour() == fast


def test_a_fast_factor_is_computed_once():
    as_si("7 kN/mm", "x", "N/m")
    before = units._factor.cache_info().misses, units._fast_unit.cache_info().misses
    for _ in range(100):
        as_si("7 kN/mm", "x", "N/m")
        parse_list("1 kN/mm,2 kN/mm", "x", "N/m")
    assert (units._factor.cache_info().misses, units._fast_unit.cache_info().misses) == before
