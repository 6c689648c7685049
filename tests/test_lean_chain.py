"""The lean fingerpad chain: each input validated once, compact validity flags, blocks, and the
scalar fast paths of ``api.predict`` (issue: lean chain). No timings here; see benchmarks/."""

import dataclasses
import importlib
import threading

import numpy as np
import pytest

from tactile_friction import units, validity
from tactile_friction.api import predict
from tactile_friction.friction import EffectiveLoadFriction
from tactile_friction.models import finger_on_texture
from tactile_friction.units import InputError, as_si, check_array, validated
from tactile_friction.validity import LIMITS, ChainInputs, evaluate_limits, flag_non_finite

chain_module = importlib.import_module("tactile_friction.models.finger_on_texture")
BLOCK = chain_module._BLOCK


def _points(n, seed=3):
    rng = np.random.default_rng(seed)
    return (rng.uniform(1e-6, 20e-6, n), rng.uniform(20e-6, 300e-6, n),
            rng.uniform(0.2, 3.0, n))


def _fields(res):
    return {k: np.asarray(getattr(res, k)) for k in res.units()}   # every numeric field


# -- each input validated once ----------------------------------------------------------------

def test_each_input_is_checked_once_and_the_levels_do_not_check_again(monkeypatch):
    checked, validations = [], []
    law = EffectiveLoadFriction(0.3)
    original_check = ChainInputs.check
    original_in_range = units._in_range

    def check(self, x, name, *args, **kwargs):
        checked.append(name)
        return original_check(self, x, name, *args, **kwargs)

    def in_range(*args):             # every check_array that validates passes through here
        validations.append(args)
        return original_in_range(*args)

    monkeypatch.setattr(ChainInputs, "check", check)
    monkeypatch.setattr(units, "_in_range", in_range)
    r, lam, f = _points(50)
    finger_on_texture(r, lam, f, shear_strength=2e6)
    assert sorted(checked) == sorted(["tip_radius", "spacing", "normal_load", "work_of_adhesion",
                                      "loss_fraction", "shear_strength"])
    assert validations == []          # no level function re-checked an input or a derived value
    checked.clear()
    finger_on_texture(5e-6, 50e-6, 1.0, shear_law=law, hydration=np.array([42.0, 97.0]),
                      countersurface_modulus=2e7)
    assert sorted(checked) == sorted(["tip_radius", "spacing", "normal_load", "work_of_adhesion",
                                      "loss_fraction", "hydration", "countersurface_modulus"])
    assert validations == []


def test_validated_skips_checks_only_inside_and_only_in_its_thread():
    with pytest.raises(InputError):
        check_array(-1.0, "radius", "m")
    seen = {}

    def other_thread():
        try:
            check_array(-1.0, "radius", "m")
        except InputError:
            seen["raised"] = True

    with validated():
        assert check_array(-1.0, "radius", "m") == -1.0
        assert type(check_array(2.0, "radius", "m")) is float       # a plain float stays one
        assert isinstance(check_array(np.array(2.0), "radius", "m"), np.float64)
        arr = np.array([1.0, -2.0])
        assert check_array(arr, "radius", "m") is arr
        t = threading.Thread(target=other_thread)
        t.start()
        t.join()
    assert seen == {"raised": True}
    with pytest.raises(InputError):
        check_array(-1.0, "radius", "m")
    with pytest.raises(RuntimeError), validated():   # the state is restored after an error
        raise RuntimeError
    with pytest.raises(InputError):
        check_array(np.array([1.0, -1.0]), "radius", "m")


@pytest.mark.parametrize("value, kwargs, ok", [
    (np.array([1.0, 2.0]), {}, True),
    (np.array([0.0, 2.0]), {}, False),
    (np.array([0.0, 2.0]), {"min_inclusive": True}, True),
    (np.array([np.nan, 2.0]), {}, True),
    (np.array([np.nan, -2.0]), {}, False),
    (np.array([np.inf, 2.0]), {}, False),
    (np.array([0.5, 1.0]), {"minimum": 0.0, "maximum": 1.0}, True),
    (np.array([0.5, 1.0]), {"minimum": 0.0, "maximum": 1.0, "max_inclusive": False}, False),
    (np.array([]), {}, True),
    (3.0, {}, True),
    (-3.0, {}, False),
    (np.nan, {}, True),
])
def test_check_array_fast_path_agrees_with_the_element_wise_check(value, kwargs, ok):
    if ok:
        out = check_array(value, "x", "m", **kwargs)
        np.testing.assert_array_equal(out, np.asarray(value, dtype=float))
    else:
        with pytest.raises(InputError, match="x = "):
            check_array(value, "x", "m", **kwargs)


def test_as_si_takes_plain_numbers_without_pint():
    assert as_si(5e-6, "tip_radius", "m") == 5e-6 and type(as_si(5e-6, "r", "m")) is float
    assert as_si(2, "n", "") == 2.0 and type(as_si(2, "n", "")) is float
    with pytest.raises(InputError, match="tip_radius = -1"):
        as_si(-1.0, "tip_radius", "m")
    with pytest.raises(InputError, match="nan"):
        as_si(float("nan"), "tip_radius", "m")
    assert as_si("5 um", "tip_radius", "m") == pytest.approx(5e-6)


# -- validity flags built compactly -----------------------------------------------------------

def _int64_reference(shape, hits):
    out = np.zeros(shape, np.int64)
    for bits, where in hits:
        out |= np.where(np.broadcast_to(where, shape), bits, 0).astype(np.int64)
    return out


@pytest.mark.parametrize("bits", [(1, 2, 4, 128), (1, 256, 4096), (8, 1 << 16, 1 << 25)])
def test_compact_flags_equal_the_int64_construction(bits):
    rng = np.random.default_rng(1)
    hits = [(b, rng.random((7, 5)) < 0.3) for b in bits] + [(bits[0], rng.random(5) < 0.5)]
    got = validity._combine((7, 5), hits)
    assert got.dtype == np.int64
    np.testing.assert_array_equal(got, _int64_reference((7, 5), hits))
    assert validity._combine((), [(4, True), (2, False), (1 << 20, np.True_)]) == 4 + (1 << 20)
    assert validity._combine((3,), []).dtype == np.int64


def test_flags_of_the_chain_keep_their_bits_and_dtype():
    r = np.array([5e-6, np.nan, 5e-6, 60e-6, 5e-6])
    f = np.array([1.0, 1.0, np.inf, 1.0, -np.inf])
    res = finger_on_texture(r, 50e-6, f, shear_strength=np.array([2e6, 2e6, 2e6, 2e6, np.nan]))
    flags = res.validity_flags
    assert flags.dtype == np.int64
    nf = LIMITS["non_finite_input"].bit
    assert flags[1] & nf and flags[1] & LIMITS["non_finite_tip_radius"].bit
    assert flags[2] & LIMITS["non_finite_normal_load"].bit
    assert flags[4] & LIMITS["non_finite_normal_load"].bit
    assert flags[4] & LIMITS["non_finite_shear_strength"].bit
    assert flags[3] & LIMITS["spacing_below_tip_radius"].bit
    assert not flags[0] & nf and not flags[3] & nf
    assert list(res.valid) == [True, False, False, False, False]
    # the same bits as from the inputs themselves (flag_non_finite, the dict form)
    assert np.all((flags & ~np.int64(0xFFFF)) == (flag_non_finite(
        tip_radius=r, normal_load=f, shear_strength=[2e6, 2e6, 2e6, 2e6, np.nan]) & ~0xFFFF))


def test_evaluate_limits_takes_a_dict_or_the_recorded_inputs():
    x = np.array([1.0, np.nan, np.inf, 2.0])
    c = ChainInputs()
    c.check(x, "normal_load", "N")
    c.check(3.0, "spacing", "m")
    c.check(np.inf, "tip_radius", "m")
    assert np.isnan(c["tip_radius"]) and c.non_finite["tip_radius"] is True
    by_mask = evaluate_limits(inputs=c, contact_ratio=np.array([0.5, 0.5, 0.5, 2.0]))
    by_value = evaluate_limits(inputs={"normal_load": x, "spacing": 3.0, "tip_radius": np.inf},
                               contact_ratio=np.array([0.5, 0.5, 0.5, 2.0]))
    np.testing.assert_array_equal(by_mask, by_value)
    assert by_mask[3] & LIMITS["contact_ratio"].bit
    with pytest.raises(InputError, match="spacing = -3"):
        ChainInputs().check(-3.0, "spacing", "m")
    with pytest.raises(InputError, match="loss_fraction = 2"):
        ChainInputs().check(np.array([0.5, 2.0, np.nan]), "loss_fraction", "", maximum=1.0)


def test_scalar_limits_give_the_same_bits_as_arrays():
    q = {"contact_ratio": 1.0, "relative_indentation": 0.5, "indentation_over_radius": 0.03,
         "spacing": 4e-6, "tip_radius": 5e-6, "ridge_width": 2e-4, "asperity_indentation": 1e-6,
         "saddle_depth": np.nan, "hydration": 120.0, "hydration_range": (34.0, 116.0)}
    scalar = evaluate_limits(**{k: v if k == "hydration_range" else np.float64(v)
                                for k, v in q.items()})
    array = evaluate_limits(**{k: v if k == "hydration_range" else np.array([v])
                               for k, v in q.items()})
    assert scalar.shape == () and scalar.dtype == np.int64
    assert int(scalar) == int(array[0]) == (LIMITS["contact_ratio"].bit
                                            | LIMITS["hertz_accuracy"].bit
                                            | LIMITS["spacing_below_tip_radius"].bit
                                            | LIMITS["hydration_outside_data"].bit)


def test_scalar_limits_equal_the_array_path_on_random_quantities():
    rng = np.random.default_rng(17)
    names = ("contact_ratio", "relative_indentation", "indentation_over_radius", "spacing",
             "tip_radius", "asperity_indentation", "saddle_depth", "fingerpad_load",
             "hydration")
    for _ in range(400):
        q = {k: float(rng.choice([rng.uniform(0, 2), rng.uniform(0, 1e-4), np.nan]))
             for k in names if rng.random() < 0.8}
        q["ridge_width"] = 2e-4
        q["hydration_range"] = (34.0, 116.0)
        if "hydration" in q:
            q["hydration"] *= 100.0
        inputs = {"tip_radius": float(rng.choice([5e-6, np.nan, np.inf]))}
        fast = evaluate_limits(inputs=inputs, **q)                     # plain floats
        arrays = evaluate_limits(inputs={k: np.array([v]) for k, v in inputs.items()},
                                 **{k: v if type(v) is tuple else np.array([v])
                                    for k, v in q.items()})
        assert fast.shape == () and fast.dtype == np.int64
        assert int(fast) == int(arrays[0]), q


# -- blocks: the same results as one pass ------------------------------------------------------

def _compare(big, parts, axis=0):
    for key, value in _fields(big).items():
        want = np.concatenate([np.broadcast_to(_fields(p)[key], np.shape(_fields(p)[
            "friction_coefficient"])) for p in parts], axis=axis)
        if key == "validity_flags":
            np.testing.assert_array_equal(value, want, err_msg=key)
        else:
            np.testing.assert_allclose(value, want, rtol=1e-15, atol=0, err_msg=key)


def test_blocks_give_the_results_of_one_pass():
    n = 2 * BLOCK + 123                               # blocked, with a partial last block
    r, lam, f = _points(n)
    r[5], f[BLOCK + 7], lam[n - 1] = np.nan, np.inf, -np.inf
    big = finger_on_texture(r, lam, f, shear_strength=2e6)
    step = BLOCK // 2                                 # each part below the block threshold
    parts = [finger_on_texture(r[i:i + step], lam[i:i + step], f[i:i + step],
                               shear_strength=2e6) for i in range(0, n, step)]
    _compare(big, parts)
    assert big.friction_coefficient.flags.c_contiguous
    assert not big.valid[5] and not big.valid[BLOCK + 7] and not big.valid[n - 1]


def test_blocks_with_broadcast_inputs_law_hydration_and_countersurface():
    rows, cols = 41, BLOCK // 20 + 1                  # 2-D broadcast above the threshold
    r = np.linspace(1e-6, 20e-6, rows)[:, None]
    f = np.linspace(0.2, 3.0, cols)[None, :]
    h = np.where(np.arange(cols) % 3 == 0, 97.0, 42.0)[None, :]
    cs = np.where(np.arange(rows) % 4 == 0, np.inf, 2e7)[:, None]
    kw = {"shear_law": EffectiveLoadFriction(0.3), "hydration": h, "countersurface_modulus": cs,
          "asperity_height": 24e-6, "saddle_height": 23.9e-6}
    big = finger_on_texture(r, 50e-6, f, **kw)
    assert big.friction_coefficient.shape == (rows, cols)
    parts = [finger_on_texture(r[i:i + 1], 50e-6, f, **{**kw, "countersurface_modulus":
                                                        cs[i:i + 1]}) for i in range(rows)]
    _compare(big, parts)


def test_blocks_with_the_apparent_deformation_load_and_a_law_evaluated_on_the_contact():
    n = 2 * BLOCK + 77
    r, lam, f = _points(n, seed=11)
    kw = {"shear_law": EffectiveLoadFriction(0.3), "deformation_load": "apparent",
          "shear_strength_at": "contact", "hydration": 97.0}
    big = finger_on_texture(r, lam, f, **kw)
    step = BLOCK // 2
    parts = [finger_on_texture(r[i:i + step], lam[i:i + step], f[i:i + step], **kw)
             for i in range(0, n, step)]
    _compare(big, parts)


def test_a_large_result_stores_the_friction_coefficient_and_derives_the_others_when_read():
    n = 2 * BLOCK + 1
    r, lam, f = _points(n, seed=5)
    big = finger_on_texture(r, lam, f, shear_strength=2e6)
    rows = {k for k, v in vars(big).items() if isinstance(v, np.ndarray) and v.size == n
            and v.strides != (0,) and k != "validity_flags"}
    assert rows == {"friction_coefficient"}     # A1, a_i, N F_app,i follow from the inputs
    derived = [fld.name for fld in dataclasses.fields(big) if fld.metadata.get("derived")]
    assert {"ridge_contact_area", "asperity_contact_radius", "apparent_load"} <= set(derived)
    assert not any(k in vars(big) for k in derived)
    ratio = big.contact_ratio                            # computed once, then kept
    assert big.contact_ratio is ratio and ratio.shape == (n,)
    # each by its rule (Eq 3.5, 2.25, Paper C Eq 23, 3.6, 3.7, 2.1-2.4), from the inputs
    finger = chain_module.resolve_finger("thesis-index")
    with validated():
        a1 = finger.ridge_contact_area(f)
        n_asp = a1 / lam**2
        f_app_i = chain_module.apparent_load(f / n_asp, chain_module.pull_off_force(r, 0.02))
        a_i = finger.micro_law.contact_radius(r, f_app_i)
    for key, want in (("ridge_contact_area", a1), ("asperities_in_contact", n_asp),
                      ("apparent_load", n_asp * f_app_i), ("asperity_contact_radius", a_i),
                      ("real_contact_area", n_asp * np.pi * a_i**2)):
        np.testing.assert_array_equal(getattr(big, key), want, err_msg=key)
    np.testing.assert_array_equal(ratio, big.real_contact_area / big.apparent_contact_area)
    np.testing.assert_array_equal(big.friction_coefficient,
                                  big.adhesion_friction_coefficient
                                  + big.deformation_friction_coefficient)
    np.testing.assert_array_equal(big.friction_force, big.friction_coefficient * f)


@pytest.mark.parametrize("kw", [
    {"shear_strength": 2e6},
    {"shear_law": EffectiveLoadFriction(0.3), "deformation_load": "apparent"},
    {"shear_strength": 2e6, "hydration": 97.0},
    {"shear_law": EffectiveLoadFriction(0.3), "countersurface_modulus": 2e7,
     "shear_strength_at": "contact"}])
def test_fields_derived_over_the_whole_array_have_the_bits_the_blocks_computed(kw):
    """A large result derives A1, a_i and N F_app,i (powers and square roots) over the whole
    array when read, where its blocks computed them for the checks: each element must come out
    with the same bits (numpy's loops give an element's result independent of where it lies in
    the array; the series contact radius, which iterates on the whole array, is stored)."""
    n = 2 * BLOCK + 4099                    # blocks, and a last block of another length
    r, lam, f = _points(n, seed=21)
    lazy = finger_on_texture(r, lam, f, **kw)
    stored = {k for k, v in vars(lazy).items() if isinstance(v, np.ndarray) and v.size == n
              and v.strides != (0,) and k != "validity_flags"}
    # the series contact radius against a countersurface is stored (and A1); closed forms not
    want = {"friction_coefficient"} | ({"shear_strength"} if "shear_law" in kw else set())
    if "countersurface_modulus" in kw:
        want |= {"ridge_contact_area", "asperity_contact_radius"}
    assert stored == want
    eager = finger_on_texture(r, lam, f, **kw, fields="all")    # every field from the blocks
    for key in lazy.units():
        np.testing.assert_array_equal(getattr(lazy, key), getattr(eager, key), err_msg=key)


def test_fields_derived_later_follow_the_inputs_as_they_were_at_the_call():
    n = 2 * BLOCK + 3                       # large: fields derived when read
    r, lam, f = _points(n, seed=8)
    h = np.full(50, 97.0)                   # small: asperity_modulus derived when read
    big = finger_on_texture(r, lam, f, shear_strength=2e6)
    small = finger_on_texture(r[:50], lam[:50], f[:50], shear_strength=2e6, hydration=h)
    want_big = finger_on_texture(r.copy(), lam.copy(), f.copy(), shear_strength=2e6)
    want_small = finger_on_texture(r[:50].copy(), lam[:50].copy(), f[:50].copy(),
                                   shear_strength=2e6, hydration=h.copy())
    r[:], lam[:], f[:], h[:] = 1e-6, 200e-6, 3.0, 42.0      # the caller reuses its arrays
    for key, value in _fields(want_big).items():
        np.testing.assert_array_equal(getattr(big, key), value, err_msg=key)
    for key, value in _fields(want_small).items():
        np.testing.assert_array_equal(getattr(small, key), value, err_msg=key)


def test_buffers_and_tau_arrays_of_the_caller_are_not_followed_either():
    import array

    n = 2 * BLOCK + 3
    values = np.linspace(2e-6, 2e-5, n)
    buf = array.array("d", values.tolist())          # numpy reads it in place
    res = finger_on_texture(buf, 50e-6, 1.0, shear_strength=2e6)
    want = finger_on_texture(values, 50e-6, 1.0, shear_strength=2e6)
    tau = np.full(30, 2e6)
    small = finger_on_texture(np.full(30, 5e-6), 50e-6, 1.0, shear_strength=tau)
    for i in range(n):
        buf[i] = 1e-6
    tau[:] = 1.0
    np.testing.assert_array_equal(res.relative_indentation, want.relative_indentation)
    np.testing.assert_array_equal(res.adhesion_force, want.adhesion_force)
    np.testing.assert_array_equal(small.shear_strength, np.full(30, 2e6))


def test_level_functions_called_on_their_own_keep_numpy_semantics():
    from tactile_friction.bodies.finger import FINGER_PRESETS

    finger = FINGER_PRESETS["thesis-index"]
    assert isinstance(finger.apparent_contact_area(1.0), np.floating)
    with np.errstate(invalid="ignore"):
        assert np.isnan(finger.apparent_contact_area(-1.0))      # not a complex number
    law = EffectiveLoadFriction(0.0)
    assert np.isnan(law.evaluate(0.0, 1.0, adhesive_load=1.0))   # 0 / 0, as numpy gives


def test_a_copy_by_replace_derives_on_its_own_and_is_checked_again():
    n = 2 * BLOCK + 3
    r, lam, f = np.full(n, 5e-6), np.full(n, 50e-6), np.linspace(0.5, 2.0, n)
    res = finger_on_texture(r, lam, f, shear_strength=2e6)
    assert bool(res.valid.all())
    twice = dataclasses.replace(res, friction_coefficient=np.full(n, 100.0))
    np.testing.assert_array_equal(twice.friction_force, 100.0 * f)     # F_mu = mu F, its own
    np.testing.assert_array_equal(res.friction_force, res.friction_coefficient * f)
    with pytest.raises(ValueError, match="ridge_contact_area"):        # derived: not an argument
        dataclasses.replace(res, ridge_contact_area=2.0 * res.ridge_contact_area)
    assert not twice.valid.any()            # mu = 100 is beyond any measured friction
    assert "_results_checked" not in {fld.name for fld in dataclasses.fields(res)}


def test_empty_inputs_give_empty_results():
    res = finger_on_texture(np.array([]), 50e-6, 1.0, shear_strength=2e6)
    assert res.friction_coefficient.shape == (0,) and res.contact_ratio.shape == (0,)


def test_fields_all_computes_every_field_with_the_levels_with_the_bits_read_later():
    n = 2 * BLOCK + 9
    r, lam, f = _points(n, seed=6)
    kw = {"shear_law": EffectiveLoadFriction(0.3), "hydration": 97.0}
    lazy = finger_on_texture(r, lam, f, **kw)
    eager = finger_on_texture(r, lam, f, **kw, fields="all")
    assert all(k in vars(eager) for k in eager.units())
    for key, value in _fields(eager).items():
        np.testing.assert_array_equal(value, _fields(lazy)[key], err_msg=key)
    some = finger_on_texture(r, lam, f, **kw, fields=["contact_ratio"])
    assert "contact_ratio" in vars(some) and "real_contact_area" not in vars(some)
    with pytest.raises(InputError, match="'mu': not a result field"):
        finger_on_texture(r[:3], lam[:3], f[:3], **kw, fields=["mu"])
    with pytest.raises(InputError, match="'validity_flags'"):
        finger_on_texture(r, lam, f, **kw, fields="validity_flags")


def test_a_small_result_keeps_what_its_levels_computed_and_agrees_with_the_rules():
    from tactile_friction.models.finger_on_texture import RULES
    from tactile_friction.results import resolve_derived

    r, lam, f = _points(300, seed=9)
    kw = {"shear_law": EffectiveLoadFriction(0.3), "hydration": 97.0,
          "countersurface_modulus": 2e7, "deformation_load": "apparent"}
    res = finger_on_texture(r, lam, f, **kw)
    stored = {k: getattr(res, k) for k in ("friction_coefficient", "ridge_contact_area",
                                           "asperity_contact_radius", "apparent_load",
                                           "shear_strength")}
    finger = chain_module.resolve_finger("thesis-index")
    sources = {"tip_radius": r, "spacing": lam, "normal_load": f, "work_of_adhesion": 0.02,
               "loss_fraction": 0.55, "hydration": 97.0, "countersurface_modulus": 2e7,
               "finger": finger, "ridge_area_ratio": finger.ridge_area_ratio}
    values = {**stored, **sources}
    kept = vars(res)                        # the fields its levels computed, kept
    assert {"contact_ratio", "real_contact_area", "asperity_indentation",
            "deformation_friction_coefficient", "friction_force"} <= set(kept)
    options = (finger, kw["shear_law"], False, False)
    levels = chain_module._levels(options, r, lam, f, 0.02, 0.55, None, 97.0, 2e7)
    compared = 0
    for name in RULES:
        want = resolve_derived(name, values, RULES)
        for got in (kept, levels):          # the same function, the same arguments, bits
            if name in got:
                np.testing.assert_array_equal(got[name], want, err_msg=name)
                compared += 1
    assert compared >= 22
    np.testing.assert_array_equal(res.friction_coefficient,
                                  values["adhesion_friction_coefficient"]
                                  + values["deformation_friction_coefficient"])


def test_scalar_chain_gives_the_one_element_results():
    law = EffectiveLoadFriction(0.3)
    one = finger_on_texture(5e-6, 50e-6, 1.0, shear_law=law)
    arr = finger_on_texture(np.array([5e-6]), 50e-6, 1.0, shear_law=law)
    for key, value in _fields(one).items():
        assert np.ndim(value) == 0, key
        np.testing.assert_array_equal(value, _fields(arr)[key][0], err_msg=key)


def test_a_scalar_result_makes_its_fields_numpy_scalars_when_read_and_a_copy_its_own():
    law = EffectiveLoadFriction(0.3)
    one = finger_on_texture(5e-6, 50e-6, 1.0, shear_law=law)
    derived = [fld.name for fld in dataclasses.fields(one) if fld.metadata.get("derived")]
    assert not any(k in vars(one) for k in derived)      # kept as the floats the checks saw
    assert type(one.friction_coefficient) is np.float64 and type(one.shear_strength) is np.float64
    ratio = one.contact_ratio
    assert type(ratio) is np.float64 and one.contact_ratio is ratio     # made once, then kept
    np.testing.assert_array_equal(one.friction_force, one.friction_coefficient * 1.0)
    twice = dataclasses.replace(one, friction_coefficient=np.float64(2.0))
    assert twice.friction_force == 2.0                   # F_mu = mu F from its own mu
    assert twice.contact_ratio == ratio                  # the levels' values follow the inputs


@pytest.mark.parametrize("kw", [
    {"shear_strength": 2e6},
    {"shear_law": EffectiveLoadFriction(0.3), "deformation_load": "apparent"},
    {"shear_strength": 2e6, "hydration": 97.0, "asperity_height": 3e-6, "saddle_height": 0.0},
    {"shear_law": EffectiveLoadFriction(0.3), "countersurface_modulus": 2e7,
     "shear_strength_at": "contact", "work_of_adhesion": 0.0}])
def test_plain_numbers_give_the_bits_of_the_checked_path(kw, monkeypatch):
    """Python floats in range skip ChainInputs (checked by INPUT_RANGES in place); 0-d arrays
    take the checked path: every field, the flags and the recorded inputs agree, bit for bit."""
    as_arrays = {k: np.array(v) if type(v) is float else v for k, v in kw.items()}
    calls = []
    original = ChainInputs.check
    monkeypatch.setattr(ChainInputs, "check", lambda self, *a, **k: calls.append(a[1]) or
                        original(self, *a, **k))
    for point in ((5e-6, 50e-6, 1.0), (20e-6, 15e-6, 0.3)):    # the second: lambda <= R
        plain = finger_on_texture(*point, **kw)
        assert calls == []                                  # the plain path
        checked = finger_on_texture(*map(np.array, point), **as_arrays)
        assert "tip_radius" in calls                        # the checked path
        calls.clear()
        for key, value in _fields(checked).items():
            np.testing.assert_array_equal(_fields(plain)[key], value, err_msg=key)
        assert plain.inputs.keys() == checked.inputs.keys()
    assert int(finger_on_texture(20e-6, 15e-6, 0.3, **kw).validity_flags) & 8     # lambda <= R


def test_plain_numbers_out_of_range_get_the_errors_and_flags_of_the_checked_path():
    for bad, match in (({"tip_radius": -1e-6}, "tip_radius"), ({"spacing": 0.0}, "spacing"),
                       ({"loss_fraction": 1.5}, "loss_fraction"),
                       ({"work_of_adhesion": -0.01}, "work_of_adhesion"),
                       ({"shear_strength": -1.0}, "shear_strength"),
                       ({"hydration": -3.0}, "hydration")):
        args = {"tip_radius": 5e-6, "spacing": 50e-6, "normal_load": 1.0,
                "shear_strength": 2e6, **bad}
        with pytest.raises(InputError, match=match):
            finger_on_texture(**args)
    with pytest.raises(InputError, match="exactly one"):
        finger_on_texture(5e-6, 50e-6, 1.0)
    with pytest.raises(InputError, match="deformation_load"):
        finger_on_texture(5e-6, 50e-6, 1.0, shear_strength=2e6, deformation_load="total")
    for value in (np.nan, np.inf):          # not finite: flagged by name, as for an array
        res = finger_on_texture(5e-6, 50e-6, value, shear_strength=2e6)
        assert not res.valid and any("normal_load is not finite" in w for w in res.warnings)


def test_a_copy_keeps_the_stored_series_contact_radius_and_a_scalar_copy_derives_as_numpy():
    """Found in review: a copy by replace derived the series contact radius again over the
    whole array (other bits than the blocks' checks saw), and a scalar copy derived in floats
    where the levels had fallen back on numpy (an OverflowError)."""
    rng = np.random.default_rng(3)
    n = 2 * BLOCK
    f = rng.uniform(0.05, 5.0, n)           # data where the whole-array solve moves some bits
    kw = {"shear_strength": 1e5, "hydration": 80.0,
          "countersurface_modulus": rng.uniform(1e5, 1e9, n)}
    res = finger_on_texture(5e-6, 3e-5, f, **kw)
    copy = dataclasses.replace(res, friction_coefficient=res.friction_coefficient.copy())
    for key in ("ridge_contact_area", "asperity_contact_radius", "contact_ratio"):
        np.testing.assert_array_equal(getattr(copy, key), getattr(res, key), err_msg=key)
    np.testing.assert_array_equal(copy.validity_flags, res.validity_flags)
    with np.errstate(all="ignore"):
        huge = finger_on_texture(5e-6, 1e200, 0.7, shear_strength=1e5)     # overflows in floats
        twin = dataclasses.replace(huge, friction_coefficient=huge.friction_coefficient)
        assert not twin.valid and np.isnan(twin.contact_ratio) == np.isnan(huge.contact_ratio)


def test_range_errors_come_before_the_options_errors_and_fields_are_not_doubled():
    with pytest.raises(InputError, match="tip_radius"):         # not "exactly one"
        finger_on_texture(-1.0, 3e-5, 1.0)
    with pytest.raises(InputError, match="work_of_adhesion"):
        finger_on_texture(5e-6, 3e-5, 1.0, work_of_adhesion=-1.0, shear_strength=1e5,
                          shear_strength_at="bad")
    n = 2 * BLOCK + 1
    r, lam, f = _points(n, seed=2)
    every = finger_on_texture(r, lam, f, shear_strength=1e5, hydration=80.0, fields="all")
    rows = every.friction_coefficient.base
    assert rows.shape[0] == 1 + len(chain_module._DERIVED_FIELDS)   # mu and each field once


def test_a_derived_field_at_one_load_is_a_view_whichever_is_read_first():
    n = 2 * BLOCK + 1
    r = np.linspace(2e-6, 2e-5, n)
    views = []
    for order in (("ridge_contact_area", "apparent_contact_area"),
                  ("apparent_contact_area", "ridge_contact_area")):
        res = finger_on_texture(r, 3e-5, 0.7, shear_strength=1e5)
        got = {k: getattr(res, k) for k in order}
        views.append({k: (v.strides, v.flags.writeable) for k, v in got.items()})
        assert got["ridge_contact_area"].shape == (n,)
    assert views[0] == views[1] == {"ridge_contact_area": ((0,), False),
                                    "apparent_contact_area": ((0,), False)}


# -- the scalar predict's fast paths -----------------------------------------------------------

def test_predict_with_floats_equals_predict_through_arrays_and_quantities():
    fast = predict(tip_radius=5e-6, spacing=50e-6, normal_load=1.0)
    arrays = predict(tip_radius=np.array(5e-6), spacing=np.array(50e-6),
                     normal_load=np.array(1.0))          # 0-d arrays: the general path
    texts = predict(tip_radius="5 um", spacing="50 um", normal_load="1 N")   # pint
    for key, value in _fields(fast).items():
        np.testing.assert_array_equal(value, _fields(arrays)[key], err_msg=key)
        np.testing.assert_allclose(value, _fields(texts)[key], rtol=1e-14, err_msg=key)
    assert fast.inputs.keys() == arrays.inputs.keys()


def test_settled_inputs_are_remembered_only_for_plain_arguments(tmp_path):
    from tactile_friction.bodies import finger_preset, write_finger_file

    finger_file = write_finger_file(tmp_path / "mine.toml", finger_preset("thesis-index"))
    api = importlib.import_module("tactile_friction.api")
    api._settle_cached.cache_clear()
    predict(tip_radius=5e-6, spacing=50e-6, normal_load=1.0)
    predict(tip_radius=5e-6, spacing=50e-6, normal_load=2.0, skin="damp")
    predict(tip_radius=5e-6, spacing=50e-6, normal_load=2.0, skin="damp")
    info = api._settle_cached.cache_info()
    assert info.misses == 2 and info.hits == 1
    predict(tip_radius=5e-6, spacing=50e-6, normal_load=1.0, hydration=np.array([40.0, 90.0]))
    predict(tip_radius=5e-6, spacing=50e-6, normal_load=1.0, work_of_adhesion=np.float64(0.02))
    predict(tip_radius=5e-6, spacing=50e-6, normal_load=1.0, finger=str(finger_file))
    assert api._settle_cached.cache_info().misses == 2       # arrays, files: settled anew
    damp = predict(tip_radius=5e-6, spacing=50e-6, normal_load=1.0, skin="damp")
    normal = predict(tip_radius=5e-6, spacing=50e-6, normal_load=1.0)
    assert damp.inputs["skin"] == "damp" and normal.inputs["skin"] == "normal"
    assert damp.friction_coefficient != normal.friction_coefficient
    with pytest.raises(InputError, match="wet"):
        predict(tip_radius=5e-6, spacing=50e-6, skin="wet")


def test_the_levels_write_no_equation_inline():
    """``_levels`` is the body of the chain (test_chains_call_levels checks the chain's own
    source): it too computes every equation through the function that holds it."""
    import inspect

    body = inspect.getsource(chain_module._levels)
    for fragment in ("0.1875", "3.0 / 16", "0.75 *", "np.cbrt", "1.5 * np.pi", "flag(",
                     "flag_non_finite(", "LIMITS[", "** (1.0 / (3.0", "check_array(",
                     "np.sqrt", "2.0 / (3.0"):
        assert fragment not in body, f"_levels writes {fragment!r} itself"


def test_as_si_checks_even_inside_validated():
    """as_si is a boundary: a user's own validated() context does not switch its check off."""
    import tactile_friction as tf
    from tactile_friction.units import InputError, as_si, validated

    with validated():
        with pytest.raises(InputError, match="tip_radius"):
            as_si(-5e-6, "tip_radius", "m")
        with pytest.raises(InputError, match="tip_radius"):
            tf.predict(-5e-6, 50e-6, 1.0)


def test_a_law_by_name_is_resolved_or_refused():
    from tactile_friction.units import InputError
    from tactile_friction.variability import prediction_band

    with pytest.raises(InputError, match="intrinsic_shear_strength"):
        prediction_band(5e-6, 50e-6, 1.0, samples=20, seed=1, shear_law="pressure")


def test_a_fingerpad_computes_its_constants_once_and_a_replaced_one_anew():
    """Fingerpad's derived constants (K0 of Eq 3.3, C0, alpha, 2 a1 eta, its power laws) are
    computed once per object; a changed copy computes its own."""
    from tactile_friction.bodies.finger import Fingerpad, finger_preset

    fp = finger_preset("thesis-index")
    first = (fp.area_constant, fp.macro_coefficient, fp.ridge_area_ratio)
    assert fp.micro_law is fp.micro_law
    alpha = 2.0 / fp.area_exponent - 3.0
    c0 = fp.modulus_at_1N / np.cbrt(0.75 * fp.radius / fp.modulus_at_1N) ** alpha
    assert first[1] == pytest.approx(c0, rel=1e-14)
    assert first[0] == pytest.approx((0.75 * fp.radius / c0) ** (1 / (3 + alpha)), rel=1e-14)
    bigger = dataclasses.replace(fp, radius=2 * fp.radius)
    fresh = Fingerpad(**{f.name: getattr(bigger, f.name) for f in dataclasses.fields(Fingerpad)})
    assert bigger.area_constant == fresh.area_constant != first[0]
    assert (fp.area_constant, fp.macro_coefficient, fp.ridge_area_ratio) == first


def test_inputs_copied_block_by_block_and_broadcast_ones_are_not_followed():
    """Full-shape inputs of a large call are copied into the result's allocation block by
    block; broadcast ones (a column against a row) are copied whole; neither is followed."""
    n = 2 * BLOCK + 5
    r, lam, f = _points(n, seed=9)
    w = np.linspace(0.0, 0.05, n)
    h = np.linspace(40.0, 110.0, n)
    column = np.linspace(2e-6, 2e-5, 300)[:, None]      # 300 x 200 points: broadcast
    row = np.linspace(40e-6, 250e-6, 200)[None, :]
    big = finger_on_texture(r, lam, f, work_of_adhesion=w, hydration=h, shear_strength=2e6)
    grid = finger_on_texture(column, row, 1.0, shear_strength=2e6)
    want_big = finger_on_texture(r.copy(), lam.copy(), f.copy(), work_of_adhesion=w.copy(),
                                 hydration=h.copy(), shear_strength=2e6)
    want_grid = finger_on_texture(column.copy(), row.copy(), 1.0, shear_strength=2e6)
    for a in (r, lam, f, w, h, column, row):
        a[...] = a[..., :1]                              # the caller overwrites them
    for res, want in ((big, want_big), (grid, want_grid)):
        for key, value in _fields(want).items():
            np.testing.assert_array_equal(getattr(res, key), value, err_msg=key)
    # the copies have an allocation of their own: a field kept alone does not keep them
    assert not np.shares_memory(big._sources["tip_radius"], big.friction_coefficient)
    assert big._sources["tip_radius"].base is big._sources["normal_load"].base


def test_an_infinite_contact_ratio_keeps_its_limit_bit_in_both_paths():
    """A contact ratio of +inf (finite inputs far outside the model's scales) is flagged both
    as not finite and as at or beyond 1, in the scalar and in the block path."""
    bits = validity.LIMITS["contact_ratio"].bit | validity.LIMITS[
        "non_finite_result_contact_ratio"].bit
    lam = np.full(2 * BLOCK + 7, 50e-6)
    lam[7] = 1e-300
    with np.errstate(all="ignore"):     # lambda^2 underflows: N = A1 / 0 (the point)
        scalar = finger_on_texture(5e-6, 1e-300, 1.0, shear_strength=2e6)
        big = finger_on_texture(5e-6, lam, 1.0, shear_strength=2e6)
    assert np.isinf(scalar.contact_ratio) and int(scalar.validity_flags) & bits == bits
    assert int(big.validity_flags[7]) & bits == bits
    assert not big.validity_flags[8] & bits
