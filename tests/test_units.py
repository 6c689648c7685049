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
    r = parse_range("0.01N:2N::log", "load", "N", default_count=5)
    assert r[0] == pytest.approx(0.01) and r[-1] == pytest.approx(2.0)
    np.testing.assert_allclose(np.diff(np.log(r)), np.log(200) / 4)     # log spaced
    r = parse_range("0.01N:2N", "load", "N", default_count=5)           # linear by default
    np.testing.assert_allclose(np.diff(r), 1.99 / 4)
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


# --- lists of texts in the Python API ------------------------------------------------------------

def test_a_list_of_texts_is_read_element_by_element():
    assert as_si("20 um", "tip_radius", "m") == 2e-5                  # a scalar stays a float
    r = as_si(["20 um", "50um"], "tip_radius", "m")
    assert isinstance(r, np.ndarray) and r.dtype == float and r.tolist() == [2e-5, 5e-5]
    assert as_si(("20 um", "1 mm"), "tip_radius", "m").tolist() == [2e-5, 1e-3]
    assert as_si(["20 um"], "tip_radius", "m").shape == (1,)
    assert as_si(np.array(["20 um", "50um"]), "tip_radius", "m").tolist() == [2e-5, 5e-5]
    assert as_si(np.array(["20 um", 5e-5], dtype=object), "tip_radius", "m").tolist() \
        == [2e-5, 5e-5]
    assert as_si(np.array("20 um"), "tip_radius", "m") == 2e-5        # 0-d: one text
    assert as_si(["0.5", "−0.7"], "--x", "", minimum=None).tolist() == [0.5, -0.7]


def test_a_nested_list_of_texts_is_a_2d_array():
    r = as_si([["1 um", "2 mm"], ["3 nm", "4 m"]], "spacing", "m")
    assert r.shape == (2, 2)
    np.testing.assert_array_equal(r, [[1e-6, 2e-3], [3e-9, 4.0]])
    with pytest.raises(InputError, match=r"^spacing = \[\['1 um', '2 um'\], \['3 um'\]\]: its "
                                         r"first element \['1 um', '2 um'\] is not one value"):
        as_si([["1 um", "2 um"], ["3 um"]], "spacing", "m")


def test_a_list_may_mix_texts_quantities_and_numbers():
    q = ureg().Quantity
    r = as_si(["20 um", q(50, "um"), 1e-6, q(2.0, "mm")], "tip_radius", "m")
    np.testing.assert_allclose(r, [2e-5, 5e-5, 1e-6, 2e-3], rtol=1e-15)
    np.testing.assert_allclose(as_si([q(1, "mN"), q(2, "mN")], "normal_load", "N"), [1e-3, 2e-3])
    with pytest.raises(InputError, match=r"its second element 50 second has the wrong dimension: "
                                         r"expected a length"):
        as_si(["20 um", q(50, "s")], "tip_radius", "m")


def test_a_list_of_plain_numbers_works_as_before():
    np.testing.assert_array_equal(as_si([1.0, 2.0], "normal_load", "N"), [1.0, 2.0])
    np.testing.assert_array_equal(as_si([[1, 2], [3, 4]], "normal_load", "N"), [[1, 2], [3, 4]])
    np.testing.assert_array_equal(as_si((1.0, np.float64(2.0)), "normal_load", "N"), [1.0, 2.0])
    with pytest.raises(InputError, match=r"^normal_load = -2 N is out of range"):
        as_si([1.0, -2.0], "normal_load", "N")


def test_nan_in_a_list_of_texts_where_allowed():
    r = as_si(["1 um", "nan um", float("nan")], "tip_radius", "m", allow_nan=True)
    assert r[0] == 1e-6 and np.isnan(r[1:]).all()
    with pytest.raises(InputError, match=r"its second element 'nan um' is not a number"):
        as_si(["1 um", "nan um"], "tip_radius", "m")
    with pytest.raises(InputError, match=r"its third element nan is not a number"):
        as_si(["1 um", "2 um", float("nan")], "tip_radius", "m")


@pytest.mark.parametrize("value, fragments", [
    (["20 um", "x"], ("tip_radius = ['20 um', 'x']: its second element 'x' is not a quantity "
                      "with a unit", "e.g. '5 um'")),
    (["20 um", "5"], ("its second element '5' has no unit", "'5 um'")),
    (["5,5um"], ("its first element '5,5um' has a decimal comma",)),
    (["1 N"], ("its first element '1 N' has the wrong dimension", "length")),
    (["1 um", "-2 um"], ("its second element '-2 um' is out of range: expected > 0 m",)),
    (["1 um", 0.0], ("its second element 0.0 is out of range",)),
    (["1 um", None], ("its second element None is not a number",)),
    ([["1 um", "2 um"], ["3 um", "0.1 foo"]], ("its element [1][1] '0.1 foo'",
                                               "'foo' is not a known unit")),
    (["1 um"] * 20 + ["x"], ("its 21st element 'x'", "... (21 elements)")),
    (np.array(["1 um", "2 N"]), ("tip_radius = ['1 um', '2 N']: its second element '2 N'",)),
])
def test_an_error_in_a_list_names_the_parameter_the_position_and_the_text(value, fragments):
    with pytest.raises(InputError) as err:
        as_si(value, "tip_radius", "m", allow_nan=False)
    msg = str(err.value)
    assert msg.startswith("tip_radius = ") and "\n" not in msg
    for fragment in fragments:
        assert fragment in msg, msg


def test_predict_takes_a_list_of_texts():
    from tactile_friction import predict

    texts = predict(tip_radius=["20 um", "50um"], spacing="100 um", normal_load="1N")
    numbers = predict(tip_radius=np.array([20e-6, 50e-6]), spacing=100e-6, normal_load=1.0)
    np.testing.assert_array_equal(texts.friction_coefficient, numbers.friction_coefficient)
