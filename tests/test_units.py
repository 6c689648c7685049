import numpy as np
import pytest

from tactile_friction.units import InputError, as_si, parse_range, ureg


@pytest.mark.parametrize("text, unit, expected", [
    ("5um", "m", 5e-6), ("5 um", "m", 5e-6), ("0.005mm", "m", 5e-6), ("5 µm", "m", 5e-6),
    ("20mN/m", "N/m", 0.02), ("1N", "N", 1.0), ("47kPa", "Pa", 47e3), ("2 MPa", "Pa", 2e6),
    ("0.55", "", 0.55), ("10 mm/s", "m/s", 0.01),
])
def test_text_with_units(text, unit, expected):
    assert as_si(text, "x", unit) == pytest.approx(expected, rel=1e-12)


def test_pint_quantity_and_arrays():
    q = ureg().Quantity(np.array([1.0, 2.0]), "mN")
    np.testing.assert_allclose(as_si(q, "normal_load", "N"), [1e-3, 2e-3])
    np.testing.assert_allclose(as_si([1.0, 2.0], "normal_load", "N"), [1.0, 2.0])
    assert isinstance(as_si(1.0, "normal_load", "N"), float)


@pytest.mark.parametrize("value, fragment", [
    ("5", "has no unit"),
    ("5 N", "wrong dimension"),
    ("-5 um", "out of range"),
    ("0 um", "out of range"),
    ("nan um", "not a number"),
    ("inf um", "out of range"),
    ("five um", "not a quantity"),
    (-1.0, "out of range"),
    (float("nan"), "not a number"),
    (np.array([1.0, -2.0]), "out of range"),
])
def test_bad_input_names_parameter_value_and_range(value, fragment):
    with pytest.raises(InputError) as err:
        as_si(value, "tip_radius", "m")
    msg = str(err.value)
    assert msg.startswith("tip_radius = ")
    assert fragment in msg
    if fragment in ("out of range", "not a number"):
        assert "> 0 m" in msg
    assert "\n" not in msg


def test_ranges():
    np.testing.assert_allclose(parse_range("1N:3N:3", "load", "N"), [1, 2, 3])
    r = parse_range("0.01N:2N", "load", "N", default_count=5)
    assert r[0] == pytest.approx(0.01) and r[-1] == pytest.approx(2.0)
    np.testing.assert_allclose(np.diff(np.log(r)), np.log(200) / 4)     # log spaced
    np.testing.assert_allclose(parse_range("1um:3um:3:lin", "x", "m"), [1e-6, 2e-6, 3e-6])
    for bad in ("1N", "2N:1N", "1N:2N:x", "1N:2N:1", "1N:2N:3:cubic"):
        with pytest.raises(InputError):
            parse_range(bad, "load", "N")


def test_a_range_may_start_at_zero_only_where_zero_is_valid():
    np.testing.assert_allclose(parse_range("0mm:2mm:5", "--depth", "m", min_inclusive=True),
                               [0, 5e-4, 1e-3, 1.5e-3, 2e-3])
    with pytest.raises(InputError, match="^--depth start = '0mm' is out of range"):
        parse_range("0mm:2mm:5", "--depth", "m")
    with pytest.raises(InputError, match="log-spaced range needs START > 0"):
        parse_range("0mm:2mm:5:log", "--depth", "m", min_inclusive=True)
