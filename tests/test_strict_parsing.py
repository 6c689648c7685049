"""The strict grammar of quantities, lists and ranges (conventions page, "Values").

Every misreading a fuzz found in the old pint-based parsing (``5,5um`` -> 55 um, ``5.5.5um`` ->
2.75 um, ``5 − 3`` -> 15, ``−0.7`` -> 0.7 ...) is refused with a message naming the parameter
and the text; every form a person writes is read as the number they read times the prefix.
"""

from __future__ import annotations

import math
import re
import time

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tactile_friction.units import InputError, as_si, length_pair, parse_list, parse_range, parse_values

PROPERTY = settings(max_examples=300, deadline=None)

#: One value of the grammar, as a person writes it (the module docstring of units).
STRICT = re.compile(r"\s*([+\-\u2212]?(?:[0-9]+(?:\.[0-9]+)?|\.[0-9]+)(?:[eE][+\-\u2212]?[0-9]+)?)"
                    r"\s*(.*?)\s*")


def refused(text, name="--tip-radius", unit="m", reader=as_si, **limits) -> str:
    """The message of the InputError that reading ``text`` raises (it names the parameter and
    quotes the text)."""
    with pytest.raises(InputError) as err:
        reader(text, name, unit, **limits)
    msg = str(err.value)
    shown = repr(text) if len(text) <= 100 else f"{text[:60]!r}... ({len(text)} characters)"
    assert msg.startswith(f"{name} = {shown}"), msg
    assert "\n" not in msg
    return msg


def close(a: float, b: float) -> bool:
    return math.isclose(a, b, rel_tol=1e-12, abs_tol=0.0)


# --- the misreadings of the fuzz -------------------------------------------------------------

@pytest.mark.parametrize("text, unit, fragments", [
    ("5,5um", "m", ("decimal comma", "use a decimal point: '5.5um'")),
    ("2,5 um", "m", ("decimal comma", "use a decimal point: '2.5 um'")),
    ("0,5 N", "N", ("decimal comma", "use a decimal point: '0.5 N'")),
    ("0,5", "", ("decimal comma", "use a decimal point: '0.5'")),
    ("5.5.5um", "m", ("two decimal points", "e.g. '5 um'")),
    ("5 − 3", "", ("expression", "e.g. '0.5'")),
    ("5 − 3", "m", ("expression", "e.g. '5 um'")),
    ("5 - 3 um", "m", ("expression",)),
    ("0.2N,0.5N", "N", ("list", "give one value, e.g. '0.2N'")),
])
def test_every_misreading_of_the_fuzz_is_refused(text, unit, fragments):
    msg = refused(text, unit=unit, minimum=None)
    for f in fragments:
        assert f in msg


def test_unicode_minus_is_a_minus():
    assert as_si("−0.7", "--micro-exponent", "", minimum=None) == -0.7
    assert as_si("-0.7", "--micro-exponent", "", minimum=None) == -0.7
    assert as_si("1e−3", "--x", "", minimum=None) == 1e-3
    assert as_si("−5 um", "--x", "m", minimum=None) == -5e-6
    # never read as 0.7: a positive parameter refuses it
    assert "out of range" in refused("−0.7", "--steady-trim", "")
    np.testing.assert_array_equal(parse_list("−1,0.5,−2", "--x", "", minimum=None),
                                  [-1.0, 0.5, -2.0])
    np.testing.assert_array_equal(parse_range("−1:1:3", "--x", "", minimum=None), [-1, 0, 1])


def test_a_list_in_a_quantity_option_carries_every_unit():
    msg = refused("5,5um", "--spacing", "m", reader=parse_list)
    assert "its first element '5' has no unit" in msg
    assert "'5um,5um'" in msg and "use a decimal point: '5.5um'" in msg
    msg = refused("5,5um", "--spacing", "m", reader=parse_values)
    assert "its first element '5' has no unit" in msg
    msg = refused("0.2,0.5,1N", "--load", "N", reader=parse_list)
    assert "e.g. '0.2N,0.5N,1N'" in msg
    np.testing.assert_allclose(parse_list("0.2N,0.5N,1N", "--load", "N"), [0.2, 0.5, 1.0],
                               rtol=1e-12)


# --- accepted and refused forms ----------------------------------------------------------------

ACCEPTED = [
    ("5um", "m", 5e-6), ("5 um", "m", 5e-6), ("5 µm", "m", 5e-6), ("5 μm", "m", 5e-6),
    ("5e-6 m", "m", 5e-6), ("5E-6m", "m", 5e-6), ("1e-3 m", "m", 1e-3), (".5mm", "m", 5e-4),
    ("0.005mm", "m", 5e-6), ("  5 um  ", "m", 5e-6), ("5\u00a0um", "m", 5e-6),
    ("20 mN/m", "N/m", 0.02), ("20mN/m", "N/m", 0.02), ("20 mN / m", "N/m", 0.02),
    ("47kPa", "Pa", 47e3), ("2 MPa", "Pa", 2e6), ("97AU", "AU", 97.0), ("97 AU", "AU", 97.0),
    ("30deg", "rad", math.pi / 6), ("30 °", "rad", math.pi / 6), ("0.5 rad", "rad", 0.5),
    ("1.5 N", "N", 1.5), ("1N", "N", 1.0), ("+1 N", "N", 1.0), ("10 mm/s", "m/s", 0.01),
    ("0.17 Pa*s", "Pa*s", 0.17), ("0.17 Pa s", "Pa*s", 0.17), ("0.17 Pa·s", "Pa*s", 0.17),
    ("1.68 /mm", "1/m", 1680.0), ("1.68/mm", "1/m", 1680.0), ("1.68 mm^-1", "1/m", 1680.0),
    ("11.7 /mm^2", "1/m^2", 11.7e6), ("1 N/m^(1/2)", "N/m^(1/2)", 1.0),
    ("1 N/mm^(1/2)", "N/m^(1/2)", 10 ** 1.5), ("1 N m^(−1/2)", "N/m^(1/2)", 1.0),
    ("60 mm^2", "m^2", 60e-6), ("60 mm**2", "m^2", 60e-6), ("60 mm²", "m^2", 60e-6),
    ("900 kg/m^3", "kg/m^3", 900.0), ("1 g/cm^3", "kg/m^3", 1000.0), ("1 s", "s", 1.0),
    ("20 ms", "s", 0.02), ("1 kHz", "Hz", 1e3), ("10 MB", "byte", 1e7), ("1 Å", "m", 1e-10),
    ("1 (m/s)^2", "m^2/s^2", 1.0), ("10 meter per second", "m/s", 10.0),
    ("20 degC", "K", 293.15),                     # an offset unit: pint converts it
    ("-0.7", "", -0.7), ("−0.7", "", -0.7), ("+3", "", 3.0), ("0.55", "", 0.55),
    ("1e-3", "", 1e-3), (".5", "", 0.5), ("3", "1", 3.0),
]


@pytest.mark.parametrize("text, unit, expected", ACCEPTED)
def test_accepted_texts_and_their_si_values(text, unit, expected):
    value = as_si(text, "--x", unit, minimum=None)
    assert isinstance(value, float)
    assert close(value, expected), (value, expected)


def test_a_prefix_gives_the_number_a_person_reads():
    assert as_si("5um", "x", "m") == 5e-6          # not 5 * 1e-06 = 4.9999999999999996e-06
    assert as_si("60 mm^2", "x", "m^2") == 6e-5
    assert as_si("3 nN", "x", "N") == 3e-9


REFUSED = [
    ("5.um", "m", "decimal point with no digit after it: write '5.0um' or '5um'"),
    ("5.", "", "decimal point with no digit after it"),
    ("1,000 m", "m", "decimal comma"),
    (",5 um", "m", "use a decimal point: '.5 um'"),
    ("5..5 m", "m", "two decimal points"),
    ("1.2.3", "", "two decimal points"),
    ("5*2 um", "m", "expression"), ("2 um + 3 um", "m", "expression"),
    ("5 um/2", "m", "expression"), ("5 um 3", "m", "second number"), ("5 3 um", "m", "expression"),
    ("5e-6-1 m", "m", "expression"), ("5 ^ 3 um", "m", "expression"), ("5 um**2 um", "m", "dimension"),
    ("1N:2N", "N", "range where one value is expected"),
    ("5 um)", "m", "left over (')')"), ("5 um;", "m", "left over (';')"),
    ("5 (um", "m", "incomplete unit"), ("5 m^", "m", "incomplete unit"), ("5 m/", "m", "incomplete unit"),
    ("1_000 m", "m", "left over"), ("5m2", "m", "second number"), ("50 %", "", "left over"),
    ("5 N", "m", "wrong dimension"), ("5", "m", "has no unit: give a quantity such as '5 um'"),
    ("five um", "m", "not a quantity with a unit"), ("5 foo", "m", "'foo' is not a known unit"),
    ("0.5 um", "", "takes a plain number, without a unit"),
    ("abc", "", "is not a number"), ("", "m", "is empty"), ("   ", "N", "is empty"),
    ("0x10 m", "m", "second number"), ("1e5.5 m", "m", "left over"), ("5 um um", "m", "dimension"),
    ("１０ um", "m", "not a quantity"),                        # full-width digits
]


@pytest.mark.parametrize("text, unit, fragment", REFUSED)
def test_refused_texts_say_what_is_wrong_and_give_an_example(text, unit, fragment):
    msg = refused(text, unit=unit)
    assert fragment in msg, msg
    assert "e.g." in msg or "give a quantity such as" in msg or "write" in msg \
        or "use a decimal point" in msg or "takes a plain number" in msg


def test_nan_and_inf_are_numbers_the_range_check_refuses():
    assert "not a number" in refused("nan um")
    assert "out of range" in refused("inf um")
    assert "out of range" in refused("-inf um", minimum=None)
    assert math.isnan(as_si("nan", "x", "", allow_nan=True))


def test_a_long_text_is_shortened_in_the_message():
    text = "1" * 500 + " um"
    with pytest.raises(InputError) as err:
        as_si(text, "--x", "m")
    msg = str(err.value)
    assert msg.startswith("--x = '111") and "(503 characters)" in msg and len(msg) < 400


def test_a_unit_is_parsed_once():
    from tactile_friction import units

    as_si("7 mN/m", "x", "N/m")
    before = units._pint_unit.cache_info().misses, units._factor.cache_info().misses
    for _ in range(100):
        as_si("7 mN/m", "x", "N/m")
        parse_list("1 mN/m,2 mN/m", "x", "N/m")
    assert (units._pint_unit.cache_info().misses, units._factor.cache_info().misses) == before


# --- lists, ranges, parse_values -------------------------------------------------------------

def test_lists():
    np.testing.assert_allclose(parse_list("1N, 2 mN ,3kN", "--load", "N"), [1, 2e-3, 3e3],
                               rtol=1e-12)
    np.testing.assert_array_equal(parse_list("0.1,0.2,0.3", "--x", ""), [0.1, 0.2, 0.3])
    np.testing.assert_array_equal(parse_list("0,5", "--x", "", min_inclusive=True), [0, 5])
    np.testing.assert_array_equal(parse_list("1N", "--load", "N"), [1.0])
    assert "its second element is empty" in refused("1N,,2N", "--load", "N", reader=parse_list)
    assert "its second element is empty" in refused("1N,", "--load", "N", reader=parse_list)
    msg = refused("1N,-2N", "--load", "N", reader=parse_list)
    assert "its second element '-2N' is out of range: expected > 0 N" in msg
    msg = refused("1N,2N,3 m", "--load", "N", reader=parse_list)
    assert "its third element '3 m' has the wrong dimension" in msg
    msg = refused("1N,2N:3N", "--load", "N", reader=parse_list)
    assert "its second element '2N:3N' is a range" in msg
    assert "not a number" in refused("1N,nan N", "--load", "N", reader=parse_list)


def test_ranges_follow_the_conventions():
    np.testing.assert_allclose(parse_range("1N:3N:3", "--load", "N"), [1, 2, 3])
    np.testing.assert_allclose(parse_range("1N:100N:3:log", "--load", "N"), [1, 10, 100])
    np.testing.assert_allclose(parse_range("1N:100N:3:lin", "--load", "N"), [1, 50.5, 100])
    # linear by default, over two decades too (START:STOP:COUNT, conventions page); log=None
    # (the old automatic choice) is linear as well
    np.testing.assert_allclose(parse_range("1N:100N:3", "--load", "N"), [1, 50.5, 100])
    np.testing.assert_allclose(parse_range("1N:100N:3", "--load", "N", log=None), [1, 50.5, 100])
    np.testing.assert_allclose(parse_range("1N:100N:3", "--load", "N", log=False), [1, 50.5, 100])
    np.testing.assert_allclose(parse_range("1N:10N:2", "--load", "N", log=True), [1, 10])
    # the fourth field decides over the caller's flag
    np.testing.assert_allclose(parse_range("1N:100N:3:lin", "--load", "N", log=True),
                               [1, 50.5, 100])
    np.testing.assert_allclose(parse_range("1N:100N:3:log", "--load", "N", log=False),
                               [1, 10, 100])
    assert len(parse_range("1N:2N", "--load", "N", default_count=7)) == 7
    assert len(parse_range("1N:2N::log", "--load", "N", default_count=7)) == 7
    for count in ("1", "0", "100000001", "9" * 5000):
        assert "out of range" in refused(f"1N:2N:{count}", "--load", "N", reader=parse_range)
    for count in ("-3", "+5", "2.0", "1e3", "x", "１０"):
        assert "not a whole number" in refused(f"1N:2N:{count}", "--load", "N",
                                               reader=parse_range)
    assert "'lin' or 'log'" in refused("1N:2N:3:cubic", "--load", "N", reader=parse_range)
    assert "not a range" in refused("1N:2N:3:log:5", "--load", "N", reader=parse_range)
    assert "STOP must be larger" in refused("2N:1N:3", "--load", "N", reader=parse_range)
    assert "START is empty" in refused(":1N:3", "--load", "N", reader=parse_range)
    assert "STOP is empty" in refused("1N:", "--load", "N", reader=parse_range)
    with pytest.raises(InputError, match=r"^--load start = '1,5N' has a decimal comma"):
        parse_range("1,5N:2N:3", "--load", "N")
    with pytest.raises(InputError, match=r"^--load stop = '2' has no unit"):
        parse_range("1N:2:3", "--load", "N")


def test_parse_values_dispatches():
    v = parse_values("5um", "--r", "m")
    assert isinstance(v, float) and v == 5e-6
    np.testing.assert_allclose(parse_values("1um,2um", "--r", "m"), [1e-6, 2e-6])
    np.testing.assert_allclose(parse_values("1um:3um:3", "--r", "m"), [1e-6, 2e-6, 3e-6])
    np.testing.assert_allclose(parse_values("1um:100um:3", "--r", "m", log=False),
                               [1e-6, 50.5e-6, 100e-6])
    np.testing.assert_allclose(parse_values("1um:100um:3", "--r", "m"), [1e-6, 50.5e-6, 100e-6])
    np.testing.assert_allclose(parse_values("1um:100um:3:log", "--r", "m"), [1e-6, 1e-5, 1e-4])
    np.testing.assert_allclose(parse_values("0mm:2mm:3", "--depth", "m", min_inclusive=True),
                               [0, 1e-3, 2e-3])
    assert "out of range" in refused("0.5,2", "--f", "", reader=parse_values, maximum=1.0)


def test_length_pair_reads_a_list():
    assert length_pair("1 mm,0.8 mm") == (1e-3, 8e-4)
    assert length_pair("1mm") == (1e-3, 1e-3)
    assert "first element '5' has no unit" in refused("5,5um", "physical_sizes",
                                                      reader=lambda t, n, u: length_pair(t, n))
    assert "two lengths" in refused("1mm,2mm,3mm", "physical_sizes",
                                    reader=lambda t, n, u: length_pair(t, n))


# --- properties --------------------------------------------------------------------------------

PREFIXES = [("", 1.0), ("k", 1e3), ("M", 1e6), ("G", 1e9), ("m", 1e-3), ("u", 1e-6), ("µ", 1e-6),
            ("μ", 1e-6), ("n", 1e-9), ("p", 1e-12)]
UNITS = ["m", "N", "Pa"]
FORMATS = [repr, "{:g}".format, "{:e}".format, "{:.17g}".format, "{:.3f}".format, "{:E}".format]

finite = st.floats(min_value=-1e100, max_value=1e100, allow_nan=False, allow_infinity=False) \
    .filter(lambda x: x == 0 or abs(x) >= 1e-100)
prefixes = st.sampled_from(PREFIXES)
units = st.sampled_from(UNITS)
spaces = st.sampled_from(["", " ", "  ", "\t"])


@PROPERTY
@given(x=finite, fmt=st.sampled_from(FORMATS), prefix=prefixes, unit=units, space=spaces,
       unicode_minus=st.booleans())
def test_a_formatted_number_reads_as_the_number_times_the_prefix(x, fmt, prefix, unit, space,
                                                                 unicode_minus):
    number = fmt(x)
    if unicode_minus:
        number = number.replace("-", "−")
    text = f"{number}{space}{prefix[0]}{unit}"
    expected = float(number.replace("−", "-")) * prefix[1]
    assert close(as_si(text, "--x", unit, minimum=None), expected), text
    assert close(as_si(number, "--x", "", minimum=None), float(number.replace("−", "-")))


@PROPERTY
@given(a=st.integers(0, 10**6), b=st.from_regex(r"[0-9]{1,6}", fullmatch=True),
       space=spaces, unit=st.sampled_from(["um", "mm", "N", "mN", ""]))
def test_a_decimal_comma_is_always_refused(a, b, space, unit):
    text = f"{a},{b}{space}{unit}"
    target = {"um": "m", "mm": "m", "N": "N", "mN": "N", "": ""}[unit]
    msg = refused(text, unit=target, minimum=None)
    assert "decimal comma" in msg
    if unit:            # a quantity option: the list reading refuses it too
        refused(text, unit=target, reader=parse_values, minimum=None)


@PROPERTY
@given(parts=st.lists(st.from_regex(r"[0-9]{1,4}", fullmatch=True), min_size=3, max_size=5),
       exponent=st.sampled_from(["", "e3", "e-2"]), space=spaces,
       unit=st.sampled_from(["um", "N", ""]))
def test_two_decimal_points_are_always_refused(parts, exponent, space, unit):
    text = ".".join(parts) + exponent + space + unit
    target = {"um": "m", "N": "N", "": ""}[unit]
    assert "two decimal points" in refused(text, unit=target, minimum=None)
    refused(text, unit=target, reader=parse_values, minimum=None)


@PROPERTY
@given(x=st.floats(0.001, 1000), y=st.floats(0.001, 1000),
       op=st.sampled_from(["+", "-", "−", "*", "/", "^", "**", "×"]), s1=spaces, s2=spaces,
       unit=st.sampled_from(["um", "mm", ""]), both=st.booleans())
def test_an_expression_is_always_refused(x, y, op, s1, s2, unit, both):
    target = "m" if unit else ""
    if both and unit and op not in ("^", "**"):
        text = f"{x:g}{s1}{unit}{s2}{op}{s1}{y:g}{s2}{unit}"
    else:
        text = f"{x:g}{s1}{op}{s2}{y:g}{s1}{unit}"
    refused(text, unit=target, minimum=None)
    refused(text, unit=target, reader=parse_values, minimum=None)


@PROPERTY
@given(text=st.text(alphabet="0123456789.,+-−*/^ eE", max_size=14),
       unit=st.sampled_from(["um", " um", ""]))
def test_whatever_is_accepted_is_one_number_and_reads_as_it(text, unit):
    """Random texts of digits, points, commas, signs and operators: a text is either refused
    or it is exactly ``NUMBER [spaces] UNIT`` and reads as that number (never a silently
    different number)."""
    full = text + unit
    target = "m" if unit else ""
    try:
        value = as_si(full, "--x", target, minimum=None)
    except InputError as exc:
        assert str(exc).startswith(f"--x = {full!r}")
        return
    m = STRICT.fullmatch(full)
    assert m is not None and m.group(2) == unit.strip(), full
    expected = float(m.group(1).replace("−", "-")) / (1e6 if unit else 1.0)
    assert close(value, expected), full


@PROPERTY
@given(values=st.lists(st.floats(1e-6, 1e6), min_size=1, max_size=20), prefix=prefixes,
       sep=st.sampled_from([",", ", ", " ,"]), fmt=st.sampled_from(FORMATS[:4]))
def test_lists_round_trip(values, prefix, sep, fmt):
    text = sep.join(f"{fmt(v)}{prefix[0]}N" for v in values)
    expected = [float(fmt(v)) * prefix[1] for v in values]
    got = parse_list(text, "--load", "N")
    assert got.shape == (len(values),)
    assert all(close(g, e) for g, e in zip(got, expected, strict=True)), text
    v = parse_values(text, "--load", "N")
    if len(values) == 1:
        assert isinstance(v, float) and close(v, expected[0])
    else:
        np.testing.assert_array_equal(v, got)
    plain = sep.join(fmt(v) for v in values)
    assert all(close(g, float(fmt(v))) for g, v in zip(parse_list(plain, "--f", ""), values,
                                                       strict=True))


@PROPERTY
@given(text=st.text(max_size=40), unit=st.sampled_from(["m", "", "N/m", "rad", "AU"]))
def test_any_text_is_read_or_refused_with_an_input_error(text, unit):
    for reader in (as_si, parse_values, parse_list):
        try:
            reader(text, "--x", unit, minimum=None)
        except InputError as exc:
            assert "\n" not in str(exc)
            assert str(exc).startswith(("--x = ", "--x start = ", "--x stop = "))


@pytest.mark.parametrize("text", [",:\n0", ",0\n0", "0\n0:", "0,\n0", "0.\n0", "5\r\num"])
def test_a_line_break_in_the_input_stays_out_of_the_one_line_message(text):
    for reader in (as_si, parse_values, parse_list):
        try:
            reader(text, "--x", "m", minimum=None)
        except InputError as exc:
            assert "\n" not in str(exc) and "\r" not in str(exc), str(exc)


# --- a long text is refused quickly (guards against a quadratic blow-up) -----------------------

LONG = [
    "1" * 10_000 + " um", "5 " + "m*" * 4_999 + "m", "5 " + "m" * 10_000, "(" * 10_000,
    "5" + "." * 9_999, "5," * 5_000, "−" * 10_000, "5 " + "m^2 " * 2_500, "5" + " " * 9_990 + "x",
    "1e" + "9" * 9_998, "1um:" * 2_500, "5 " + "(m)" * 3_333, "5 " + "/m" * 5_000,
]


@pytest.mark.parametrize("text", LONG, ids=lambda t: f"{t[:12]!r}x{len(t)}")
def test_a_10000_character_text_is_refused_quickly(text):
    for reader in (as_si, parse_values):
        t0 = time.perf_counter()
        with pytest.raises(InputError):
            reader(text, "--x", "m")
        assert time.perf_counter() - t0 < 1.0


def test_a_10000_character_list_is_read_quickly():
    text = ",".join(f"{i + 1}um" for i in range(1_800))
    assert len(text) > 10_000
    t0 = time.perf_counter()
    values = parse_list(text, "--x", "m")
    assert time.perf_counter() - t0 < 1.0
    assert values[-1] == 1800e-6 and len(values) == 1_800
    t0 = time.perf_counter()
    with pytest.raises(InputError, match="its 1801st element 'x'"):
        parse_list(text + ",x", "--x", "m")
    assert time.perf_counter() - t0 < 1.0
