"""Results that are not finite, or absurd, are never valid (issue 16 item 4).

The result checks of ``validity.evaluate_results``, which every result object runs on
construction (``results.ResultMixin``): a key result that is NaN or infinite where the inputs
were finite, a friction coefficient above 5 (beyond any measured skin friction) and a contact
ratio at or beyond 1 are flagged invalid with the reason; JSON output stays standard.
"""

from __future__ import annotations

import contextlib
import dataclasses
import io
import json
import math

import numpy as np
import pytest

import tactile_friction as tf
from tactile_friction.cli import main
from tactile_friction.models.ball_on_texture import ball_on_texture
from tactile_friction.models.finger_on_texture import FingerTextureResult, finger_on_texture
from tactile_friction.models.probe_on_skin import probe_on_forearm
from tactile_friction.validity import (
    CHAIN_INPUTS,
    INVALID_MASK,
    LIMITS,
    MEASURED_FRICTION_LIMIT,
    RESULT_FIELDS,
    describe,
    evaluate_limits,
    evaluate_results,
    is_valid,
)

NOT_FINITE = LIMITS["non_finite_result"].bit
MU_HIGH = LIMITS["friction_above_measured"].bit
RATIO = LIMITS["contact_ratio"].bit
INPUT = LIMITS["non_finite_input"].bit


def _named(field: str) -> int:
    return LIMITS[f"non_finite_result_{field}"].bit


def _no_constant(text: str):
    raise ValueError(f"not standard JSON: {text}")


def _cli_json(argv):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err), \
            np.errstate(all="ignore"):
        status = main(argv)
    assert status == 0, err.getvalue()
    return json.loads(out.getvalue(), parse_constant=_no_constant)


# -- the table --------------------------------------------------------------------------------

def test_new_bits_are_data_and_leave_the_old_ones_alone():
    assert NOT_FINITE == 1 << 14 and MU_HIGH == 1 << 15
    assert RATIO == 1 and INPUT == 256 and LIMITS["hydration_outside_data"].bit == 512
    assert [LIMITS[f"non_finite_{n}"].bit for n in CHAIN_INPUTS] == [
        1 << (16 + i) for i in range(len(CHAIN_INPUTS))]
    assert [_named(n) for n in RESULT_FIELDS] == [1 << (40 + i) for i in range(len(RESULT_FIELDS))]
    bits = [lim.bit for lim in LIMITS.values()]
    assert len(set(bits)) == len(bits) and max(bits) < 1 << 63
    for key in ["non_finite_result", "friction_above_measured"] + [
            f"non_finite_result_{n}" for n in RESULT_FIELDS]:
        assert LIMITS[key].severity == "invalid" and LIMITS[key].bit & INVALID_MASK
        assert LIMITS[key].source
    assert MEASURED_FRICTION_LIMIT == 5.0
    lim = LIMITS["friction_above_measured"]
    assert "0.3-1.6" in lim.message and "Paper E" in lim.message and "5" in lim.message


def test_the_friction_limit_is_a_table_row_evaluate_limits_knows():
    flags = evaluate_limits(friction_coefficient=np.array([1.6, 5.0, 5.1, np.nan]))
    assert list(flags) == [0, 0, MU_HIGH, 0]


# -- evaluate_results ---------------------------------------------------------------------------

def test_mu_above_five_is_flagged_and_1_6_is_not():
    assert evaluate_results(np.int64(0), friction_coefficient=1.6) == 0
    assert evaluate_results(np.int64(0), friction_coefficient=5.0) == 0
    assert evaluate_results(np.int64(0), friction_coefficient=5.1) == MU_HIGH
    flags = evaluate_results(np.zeros(3, np.int64), friction_coefficient=[1.6, 5.1, 0.3])
    assert flags.dtype == np.int64 and list(flags) == [0, MU_HIGH, 0]
    assert describe(MU_HIGH) == [
        "invalid: " + LIMITS["friction_above_measured"].message]
    assert "beyond any measured skin friction" in describe(MU_HIGH)[0]


def test_contact_ratio_at_or_beyond_one_is_flagged():
    flags = evaluate_results(np.zeros(4, np.int64), contact_ratio=[0.5, 0.999, 1.0, 3.0])
    assert list(flags) == [0, 0, RATIO, RATIO]
    assert evaluate_results(np.int64(0), contact_ratio=1.0) == RATIO
    assert "contact ratio" in describe(RATIO)[0]


def test_nan_and_inf_result_elements_are_flagged_per_element_with_the_field_named():
    mu = np.array([0.4, np.nan, np.inf, -np.inf, 0.5])
    flags = evaluate_results(np.zeros(5, np.int64), friction_coefficient=mu)
    bits = NOT_FINITE | _named("friction_coefficient")
    assert list(flags) == [0, bits, bits, bits, 0]
    assert list(is_valid(flags)) == [True, False, False, False, True]
    assert describe(flags[1]) == [
        "invalid: " + LIMITS["non_finite_result_friction_coefficient"].message]
    assert describe(flags[1])[0].startswith("invalid: friction_coefficient is not finite")


def test_non_finite_results_of_non_finite_inputs_keep_the_input_reason_only():
    flags = np.array([0, INPUT | LIMITS["non_finite_normal_load"].bit, 0], np.int64)
    out = evaluate_results(flags, friction_coefficient=[np.nan, np.nan, 0.4])
    assert out[0] == NOT_FINITE | _named("friction_coefficient")
    assert out[1] == flags[1] and out[2] == 0
    assert describe(out[1]) == ["invalid: normal_load is not finite"]


def test_evaluate_results_scalars_2d_and_no_copy_when_clean():
    clean = np.zeros((2, 3), np.int64)
    assert evaluate_results(clean, friction_coefficient=np.full((2, 3), 0.4)) is clean
    assert evaluate_results(np.int64(0), friction_coefficient=np.nan) == (
        NOT_FINITE | _named("friction_coefficient"))
    mu = np.full((2, 3), 0.4)
    mu[1, 2] = 7.0
    mu[0, 0] = np.nan
    out = evaluate_results(clean, friction_coefficient=mu, contact_ratio=np.full((2, 3), 0.1))
    assert out.shape == (2, 3) and out[1, 2] == MU_HIGH
    assert out[0, 0] == NOT_FINITE | _named("friction_coefficient")
    assert np.count_nonzero(out) == 2
    huge = np.full(4, 1e308)            # its sum overflows; every element is finite
    assert not np.any(evaluate_results(np.zeros(4, np.int64), friction_force=huge))
    empty = np.zeros(0, np.int64)
    assert evaluate_results(empty, friction_coefficient=np.zeros(0)) is empty
    with pytest.raises(TypeError, match="friction"):
        evaluate_results(0, friction=1.0)


def test_describe_names_several_fields_and_drops_the_generic_bit():
    flags = NOT_FINITE | _named("friction_coefficient") | _named("contact_ratio")
    reasons = describe(flags)
    assert len(reasons) == 2 and all(r.startswith("invalid:") for r in reasons)
    assert any("friction_coefficient" in r for r in reasons)
    assert any("contact_ratio" in r for r in reasons)
    assert describe(NOT_FINITE) == ["invalid: " + LIMITS["non_finite_result"].message]


# -- every result gets them where it is built ----------------------------------------------------

def test_predict_at_1e_310_newton_is_invalid_with_the_reason():
    res = tf.predict(texture="R5-L50", normal_load=1e-310)
    assert res.friction_coefficient > 5 and not res.valid
    assert any("friction coefficient above 5" in w for w in res.warnings)


def test_cli_predict_at_1e_310_newton_is_invalid_in_json():
    d = _cli_json(["predict", "--texture", "R5-L50", "--load=1e-310N", "--format", "json"])
    assert d["valid"] is False
    assert any("beyond any measured skin friction" in w for w in d["warnings"])


def test_probe_at_1e_320_newton_is_invalid_and_json_has_null_not_infinity():
    with np.errstate(all="ignore"):
        res = probe_on_forearm(5e-3, [1e-320, 1e-315, 0.5], shear_strength=1e4, laws="thesis")
    assert not np.any(res.valid[:2])
    d = _cli_json(["probe", "--probe-radius", "5mm", "--load-range", "1e-320N:1e-310N:3",
                   "--laws", "thesis", "--format", "json"])
    assert d["valid"] == [False, False, False]
    mu = d["friction_coefficient"]
    assert mu[0] is None and mu[1] is None           # inf: null with the reason
    assert any("friction_coefficient is not finite" in w for w in d["warnings"][0])
    assert any("above 5" in w for w in d["warnings"][2])


def test_array_inputs_flag_elements_not_the_others():
    f = np.array([1.0, 1e-310, np.nan, 0.5])
    with np.errstate(all="ignore"):
        res = finger_on_texture(5e-6, 50e-6, f, shear_strength=1e6)
    valid = np.asarray(res.valid)
    assert list(valid) == [True, False, False, True]
    assert res.validity_flags[1] & MU_HIGH
    assert res.validity_flags[2] & INPUT and not res.validity_flags[2] & NOT_FINITE
    assert not res.validity_flags[0] & (MU_HIGH | NOT_FINITE)
    assert res.validity_flags.dtype == np.int64


def test_a_normal_case_is_still_valid_and_unchanged():
    res = tf.predict(texture="R5-L50", normal_load=1.0)
    assert res.valid and 0.3 < res.friction_coefficient < 1.6
    assert not res.validity_flags & (NOT_FINITE | MU_HIGH | RATIO)
    with np.errstate(all="ignore"):
        ball = ball_on_texture(5e-6, 50e-6)
        probe = probe_on_forearm(5e-3, [0.1, 0.5], shear_strength=1e4)
    assert ball.valid and not np.any(np.asarray(probe.validity_flags) & (NOT_FINITE | MU_HIGH))


def test_constructing_a_result_adds_the_checks_and_replace_keeps_them():
    res = tf.predict(texture="R5-L50", normal_load=np.array([1.0, 0.5]))
    bad = dataclasses.replace(res, friction_coefficient=np.array([np.inf, 6.0]))
    assert isinstance(bad, FingerTextureResult)
    assert bad.validity_flags[0] & NOT_FINITE and bad.validity_flags[1] & MU_HIGH
    assert list(np.asarray(bad.valid)) == [False, False]
    again = dataclasses.replace(bad)
    np.testing.assert_array_equal(again.validity_flags, bad.validity_flags)
    d = bad.to_dict()
    text = json.dumps(d, allow_nan=False)         # standard JSON: inf is null
    assert json.loads(text)["friction_coefficient"] == [None, 6.0]


def test_skin_contact_results_are_checked_too():
    from tactile_friction.skin import skin_preset

    res = skin_preset("forearm-dry").contact(10e-3, np.array([0.01, 0.02]))
    assert np.all(res.valid) and not np.any(res.validity_flags & NOT_FINITE)
    bad = dataclasses.replace(res, effective_modulus=np.array([np.nan, 1e5]))
    assert bad.validity_flags[0] == res.validity_flags[0] | NOT_FINITE | _named(
        "effective_modulus")
    assert bad.validity_flags[1] == res.validity_flags[1]
    assert not is_valid(bad.validity_flags[0]) and is_valid(bad.validity_flags[1])


@pytest.mark.parametrize("load", [1e-310, 1e-320, 5e-324, 1e-300, 1e-30, 1e3, 1e30, 1e300])
def test_no_valid_prediction_is_absurd_at_any_load(load):
    with np.errstate(all="ignore"):
        try:
            res = tf.predict(texture="R5-L50", normal_load=load)
        except tf.InputError:
            return
    if res.valid:
        assert math.isfinite(res.friction_coefficient) and res.friction_coefficient <= 5
        assert res.contact_ratio < 1


# -- the extremes tell: one maximum and one minimum per field (issue 13) ----------------------
@pytest.mark.parametrize("seed", range(6))
def test_result_checks_match_their_element_wise_definition(seed):
    """The checks find violations from each field's largest and smallest elements; the flags
    equal the definition computed element by element on random fields with NaN, +-inf and
    values beyond the limits."""
    rng = np.random.default_rng(seed)
    n = 300
    mu = rng.uniform(0.0, 6.0, n)
    ratio = rng.uniform(0.0, 1.2, n)
    for field in (mu, ratio):
        picks = rng.choice(n, 12, replace=False)
        field[picks[:4]] = np.nan
        field[picks[4:8]] = np.inf
        field[picks[8:]] = -np.inf
    if seed % 2:                        # a clean field: only the limits
        mu = np.clip(np.nan_to_num(mu, nan=1.0, posinf=1.0, neginf=1.0), 0.0, 4.0)
    flags = evaluate_results(np.zeros(n, np.int64), friction_coefficient=mu,
                             contact_ratio=ratio)
    expected = np.zeros(n, np.int64)
    for name, field in (("friction_coefficient", mu), ("contact_ratio", ratio)):
        bad = ~np.isfinite(field)
        expected[bad] |= NOT_FINITE | _named(name)
    with np.errstate(invalid="ignore"):
        expected[np.isfinite(mu) & (mu > MEASURED_FRICTION_LIMIT)] |= MU_HIGH
        expected[np.isfinite(ratio) & (ratio >= 1.0)] |= RATIO
    assert np.array_equal(flags, expected)


def test_add_limits_ors_the_bits_in_place_as_evaluate_limits_gives_them():
    from tactile_friction.validity import add_limits

    rng = np.random.default_rng(3)
    q = {"relative_indentation": rng.uniform(0.0, 1.3, 50),
         "indentation_over_radius": rng.uniform(0.0, 0.03, 50),
         "spacing": rng.uniform(1e-6, 1e-4, 50), "tip_radius": rng.uniform(1e-6, 5e-5, 50)}
    start = rng.integers(0, 4, 50).astype(np.int64) << 20     # bits already set stay
    flags = start.copy()
    assert add_limits(flags, **q) is flags
    assert np.array_equal(flags, start | evaluate_limits(**q))
    assert np.count_nonzero(flags != start) > 10            # the random values violate some
    clean = np.zeros(50, np.int64)
    add_limits(clean, relative_indentation=np.full(50, 0.1))
    assert not clean.any()
    with pytest.raises(TypeError, match="int64"):
        add_limits(np.zeros(50), **q)
    with pytest.raises(ValueError, match="shape"):
        add_limits(np.zeros(3, np.int64), relative_indentation=np.full(50, 0.1))


def test_add_limits_on_a_block_finds_what_evaluate_limits_finds():
    """A chain's block (float64 arrays of the flags' shape, numbers for the references) takes
    add_limits' plan of one reduction per limit; evaluate_limits the general path: the same
    bits, with NaN elements, NaN and float references, an array reference and a range."""
    from tactile_friction.validity import add_limits

    rng = np.random.default_rng(8)
    n = 400
    q = {"contact_ratio": rng.uniform(0.0, 1.2, n),
         "relative_indentation": rng.uniform(0.0, 1.1, n),
         "indentation_over_radius": rng.uniform(0.0, 0.03, n),
         "spacing": rng.uniform(1e-6, 1e-4, n), "tip_radius": rng.uniform(1e-6, 5e-5, n),
         "ridge_width": 9e-5, "asperity_indentation": rng.uniform(0.0, 4e-6, n),
         "fingerpad_load": rng.uniform(0.1, 60.0, n),
         "hydration": rng.uniform(20.0, 130.0, n), "hydration_range": (34.0, 116.0)}
    for key in ("contact_ratio", "spacing", "hydration"):
        q[key][rng.integers(0, n, 20)] = np.nan
    for depth in (np.nan, 2e-6):            # an unknown saddle depth flags nothing
        flags = np.zeros(n, np.int64)
        add_limits(flags, **q, saddle_depth=depth)
        want = evaluate_limits(**q, saddle_depth=depth)
        np.testing.assert_array_equal(flags, want)
        assert len(np.unique(want)) > 8                 # many combinations of bits
    quiet = {"contact_ratio": np.full(n, 0.1), "relative_indentation": np.full(n, 0.1)}
    flags = np.zeros(n, np.int64)
    add_limits(flags, **quiet)
    assert not flags.any()


def test_add_limits_ors_high_bits_and_non_finite_inputs_as_evaluate_limits_gives_them():
    """The narrow masks OR-ed in keep every bit: the fingerpad-load limit (bit 2^56, a uint64
    mask) and the named non-finite inputs (uint32), with a flag array of a wider shape."""
    from tactile_friction.validity import ChainInputs, add_limits

    load = np.array([1.0, 80.0, 2.0, 60.0])             # 80 N and 60 N beyond 50 N
    ratio = np.array([[0.1, 0.2, 1.5, 0.1]])            # a row, broadcast against 3 rows
    checked = ChainInputs()
    checked.check(np.array([5e-6, np.nan, 5e-6, np.inf]), "tip_radius", "m")
    want = evaluate_limits(inputs=checked, fingerpad_load=load, relative_indentation=ratio)
    assert want.shape == (1, 4) and int(want[0, 1]) >= 1 << 56     # the high bit is there
    start = np.arange(12, dtype=np.int64).reshape(3, 4) << 30
    flags = start.copy()
    assert add_limits(flags, inputs=checked, fingerpad_load=load,
                      relative_indentation=ratio) is flags
    np.testing.assert_array_equal(flags, start | want)


def test_result_checks_keep_the_precision_of_the_field():
    """The extremes are compared as numpy scalars: a long-double friction coefficient one ulp
    above 5 is flagged."""
    mu = np.array([1.0, 5.0], dtype=np.longdouble)
    mu[1] = np.nextafter(np.longdouble(5.0), np.longdouble(6.0))
    assert list(evaluate_results(np.zeros(2, np.int64), friction_coefficient=mu)) == [0, MU_HIGH]


def test_add_limits_refuses_a_read_only_flag_array_whether_or_not_a_limit_is_violated():
    from tactile_friction.validity import add_limits

    flags = np.zeros(3, np.int64)
    flags.flags.writeable = False
    for ratio in (0.1, 2.0):
        with pytest.raises(ValueError, match="read-only"):
            add_limits(flags, relative_indentation=np.full(3, ratio))
