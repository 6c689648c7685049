"""Every pure physics function, object method and model chain on scalar, array and NaN input.

Pure functions and the objects' array methods (pvlib style): a scalar gives a scalar, an array
broadcasts, NaN gives NaN in its element, infinity raises. Model chains: the same, and a NaN or
infinite element (+inf, -inf) gives NaN results in that element, marked invalid with a warning
naming the parameter, while the finite elements keep their values and validity; a finite value
out of range still raises. Objects reject NaN in their fields with an error naming the field.
"""

import dataclasses

import numpy as np
import pytest

from tactile_friction import contact, friction
from tactile_friction.bodies import Fingerpad, SkinCondition, Texture, finger_preset
from tactile_friction.contact.hertz import hertz_indentation_from_contact_radius
from tactile_friction.contact.jkr import jkr_indentation_from_contact_radius
from tactile_friction.friction import PressureDependentShear
from tactile_friction.models import scaling
from tactile_friction.models.ball_on_texture import (
    ball_contact_ratio_closed_form,
    ball_on_texture,
    ball_relative_indentation_closed_form,
)
from tactile_friction.models.finger_on_texture import (
    contact_ratio_closed_form,
    finger_on_texture,
    relative_indentation_closed_form,
)
from tactile_friction.models.probe_on_skin import (
    plateau_radius,
    probe_on_forearm,
    real_contact_area_closed_form,
    real_contact_area_coefficient,
    real_contact_area_integral,
)
from tactile_friction.skin import (
    LayeredSkin,
    PowerLaw,
    layered_effective_modulus,
    layered_local_exponent,
    length_scale_from_indentation,
    power_law_area_constant,
    power_law_contact_radius,
    skin_preset,
)
from tactile_friction.units import InputError

from .reference import TABLE_2_1, THESIS_FINGER

LAYERS = TABLE_2_1["dry"]
#: a1, eta, C_i, gamma of the thesis finger (Paper C Table 3), the closed forms' last arguments
RIDGE_AND_MICRO = tuple(THESIS_FINGER[k] for k in (
    "ridge_half_width", "ridge_density", "micro_coefficient", "micro_exponent"))
FINGER = finger_preset("thesis-index")
SKIN = skin_preset("forearm-dry")
MACRO, MESO = PowerLaw(3e5, 0.48), PowerLaw(54.0, -0.67)


def _named(name, func):
    """``func`` (a lambda varying another argument than the first) under a readable id."""
    func.__name__ = name
    return func


# (function, positional arguments with the first one varied, keyword arguments)
CASES = [
    (contact.reduced_modulus, (1e5, 0.49), {}),
    (contact.hertz_contact_radius, (1e-3, 1.0, 1e5), {}),
    (contact.hertz_indentation, (1e-3, 1.0, 1e5), {}),
    (contact.hertz_load_from_contact_radius, (1e-3, 1e-4, 1e5), {}),
    (contact.hertz_load_from_indentation, (1e-3, 1e-4, 1e5), {}),
    (contact.hertz_mean_pressure, (1.0, 1e-3), {}),
    (contact.hertz_max_pressure, (1.0, 1e-3), {}),
    (contact.hertz_pressure, (1e-4, 1.0, 1e-3), {}),
    (contact.pull_off_force, (5e-6, 0.02), {}),
    (contact.work_of_adhesion_from_surface_energies, (0.04, 0.03), {}),
    (contact.apparent_load, (1e-4, 1e-5), {}),
    (contact.jkr_contact_radius, (5e-6, 1e-4, 1e8, 0.02), {}),
    (contact.jkr_indentation, (5e-6, 1e-4, 1e8, 0.02), {}),
    (jkr_indentation_from_contact_radius, (5e-6, 1e-6, 1e-4, 2e-3), {}),
    (_named("jkr_indentation_from_contact_radius-load",
            lambda f: jkr_indentation_from_contact_radius(5e-6, 1e-6, f, 2e-3)), (1e-4,), {}),
    (hertz_indentation_from_contact_radius, (5e-6, 1e-6), {}),
    (contact.jkr_zero_load_contact_radius, (5e-6, 1e8, 0.02), {}),
    (contact.jkr_load_from_contact_radius, (5e-6, 1e-6, 1e8, 0.02), {}),
    (contact.jkr_critical_contact_radius, (5e-6, 1e8, 0.02), {}),
    (contact.fixed_grip_pull_off_force, (5e-6, 0.02), {}),
    (contact.max_surface_tensile_stress, (1.0, 1e-3, 0.5), {}),
    (contact.max_von_mises_stress, (1.0, 1e-3, 0.5), {}),
    (contact.contact_stiffness, (1e-3, 1e5), {}),
    (contact.finger_displacement, (1.0, 1e-3, 1e5), {}),
    (contact.loading_rate, (1e-3, 8e-3, 0.01), {}),
    (layered_effective_modulus, (1e-5, *LAYERS), {}),
    (layered_local_exponent, (1e-5, *LAYERS), {}),
    (length_scale_from_indentation, (1e-6, "berkovich"), {}),
    (power_law_area_constant, (1e-3, 1e5, 0.47), {}),
    (power_law_contact_radius, (1e-3, 1.0, 1e5, 0.47), {}),
    (plateau_radius, (11.7e6, 194e-6), {}),
    (friction.adhesion_friction_force, (2e6, 1e-7), {}),
    (friction.deformation_friction_force, (0.5, 0.1, 1.0), {}),
    (friction.two_term_friction_force, (2e6, 1e-7, 0.5, 0.1, 1.0), {}),
    (friction.friction_coefficient, (0.4, 1.0), {}),
    (friction.apparent_friction_coefficient, (0.4, 0.1, 1.0), {}),
    (friction.real_friction_coefficient, (0.4, 0.1, 1.0), {}),
    (friction.pressure_dependent_shear_strength, (1e3, 0.8, 1e4), {}),
    (friction.viscous_shear_strength, (0.17, 0.01, 2e-8), {}),
    (friction.lipid_film_thickness, (1.5e-5,), {}),
    (scaling.minimum_modulus_for_elastic_contact, (0.017, 2.0, 60e-6), {}),
    (scaling.asperity_contact_radius, (1e-6, 60e-6, 2.0, 60e-6, 1e8), {}),
    (contact_ratio_closed_form, (5e-6, 50e-6, 1.2, 1e-4, *RIDGE_AND_MICRO), {}),
    (relative_indentation_closed_form, (5e-6, 50e-6, 1.2, 1e-4, *RIDGE_AND_MICRO), {}),
    (_named("scaling_coefficients-modulus",
            lambda e: scaling.scaling_coefficients(10e6, 0.31, e, 60e-6, 2.0)), (100e6,), {}),
    (scaling.texture_friction_scaling, (0.1, 0.02, 1.4), {}),
    (ball_contact_ratio_closed_form, (5e-6, 50e-6, 0.1, 1e-6, 1.6e9), {}),
    (ball_relative_indentation_closed_form, (5e-6, 50e-6, 0.1, 1e-6, 1.6e9), {}),
    (real_contact_area_closed_form, (8e-3, 1.0, MACRO, MESO, 11.7e6, 1e-4), {}),
    (real_contact_area_coefficient, (8e-3, MACRO, MESO, 11.7e6, 1e-4), {}),
    (_named("real_contact_area_integral-load",
            lambda f: real_contact_area_integral(8e-3, f, MACRO, MESO, 11.7e6, 1e-4)), (1.0,),
     {}),
    # the objects' methods that evaluate arrays
    (FINGER.apparent_contact_area, (1.0,), {}),
    (FINGER.apparent_contact_radius, (1.0,), {}),
    (FINGER.ridge_contact_area, (1.0,), {}),
    (FINGER.modulus_at_load, (1.0,), {}),
    (MACRO.modulus, (1e-3,), {}),
    (MACRO.area_constant, (8e-3,), {}),
    (MACRO.contact_radius, (8e-3, 1.0), {}),
    (MACRO.contact_area, (8e-3, 1.0), {}),
    (_named("PowerLaw.contact_radius-load", lambda f: MACRO.contact_radius(8e-3, f)), (1.0,),
     {}),
    (SKIN.effective_modulus, (1e-5,), {}),
    (SKIN.local_exponent, (1e-5,), {}),
    (SKIN.modulus_band, (1e-5,), {}),
]


def _case_id(case):
    func = case[0]
    owner = getattr(func, "__self__", None)
    return f"{type(owner).__name__}.{func.__name__}" if owner is not None else func.__name__


@pytest.mark.parametrize("func, args, kwargs", CASES, ids=[_case_id(c) for c in CASES])
def test_scalar_array_nan(func, args, kwargs):
    scalar = func(*args, **kwargs)
    first = args[0]
    arr = func(np.array([first, first * 1.01, np.nan]), *args[1:], **kwargs)
    # functions returning several quantities (a tuple) are checked output by output
    scalars, arrays = (scalar, arr) if isinstance(scalar, tuple) else ((scalar,), (arr,))
    for s, a in zip(scalars, arrays, strict=True):
        assert np.ndim(s) == 0 and np.isfinite(s)
        assert np.shape(a) == (3,)
        assert np.isclose(a[0], s, rtol=1e-12)
        assert np.isfinite(a[1]) and np.isnan(a[2])


# -- model chains ----------------------------------------------------------------------------

def _finger(**kw):
    base = {"tip_radius": 5e-6, "spacing": 50e-6, "normal_load": 1.0,
            "work_of_adhesion": 0.02, "shear_strength": 2e6, "loss_fraction": 0.55}
    base.update(kw)
    return finger_on_texture(base.pop("tip_radius"), base.pop("spacing"),
                             base.pop("normal_load"), **base)


def _ball(**kw):
    base = {"tip_radius": 5e-6, "spacing": 50e-6, "normal_load": 0.1, "ball_radius": 3e-3,
            "work_of_adhesion": 0.06, "shear_strength": 2.5e8, "loss_fraction": 0.3,
            "reduced_modulus": 1.6e9}
    base.update(kw)
    return ball_on_texture(base.pop("tip_radius"), base.pop("spacing"),
                           base.pop("normal_load"), **base)


def _probe(**kw):
    return probe_on_forearm(7.8e-3, kw.pop("normal_load", 0.5), shear_strength=1e4,
                            work_of_adhesion=0.02, **kw)


# (chain, parameter varied, its base value, whether one element's result is independent of the
# others: the probe chain fits its power laws and F_mu = k F^n over all finite loads)
CHAINS = [
    *[(_finger, name, value, True) for name, value in (
        ("tip_radius", 5e-6), ("spacing", 50e-6), ("normal_load", 1.0),
        ("work_of_adhesion", 0.02), ("shear_strength", 2e6), ("loss_fraction", 0.55))],
    *[(_ball, name, value, True) for name, value in (
        ("tip_radius", 5e-6), ("spacing", 50e-6), ("normal_load", 0.1), ("ball_radius", 3e-3),
        ("work_of_adhesion", 0.06), ("shear_strength", 2.5e8), ("loss_fraction", 0.3),
        ("reduced_modulus", 1.6e9))],
    (_probe, "normal_load", 0.5, False),
    (_named("probe_thesis_laws", lambda **kw: _probe(laws="thesis", **kw)), "normal_load", 0.5,
     True),
]
CHAIN_IDS = [f"{c[0].__name__.strip('_')}-{c[1]}" for c in CHAINS]


def _fields(res):
    return {f.name: getattr(res, f.name) for f in dataclasses.fields(res)
            if f.name != "inputs" and not f.name.startswith("_")}


NON_FINITE = [np.nan, np.inf, -np.inf]


@pytest.mark.parametrize("bad", NON_FINITE, ids=["nan", "inf", "-inf"])
@pytest.mark.parametrize("chain, name, value, elementwise", CHAINS, ids=CHAIN_IDS)
def test_chain_scalar_array_non_finite(chain, name, value, elementwise, bad):
    scalar = chain(**{name: value})
    for key, v in _fields(scalar).items():
        assert np.ndim(v) == 0, key
    assert isinstance(scalar.valid, bool) and np.isfinite(scalar.friction_coefficient)
    assert all(isinstance(w, str) for w in scalar.warnings)

    finite = chain(**{name: np.array([value, value * 1.01])})
    res = chain(**{name: np.array([value, value * 1.01, bad])})
    assert np.shape(res.friction_coefficient) == (3,) and np.shape(res.valid) == (3,)
    # the non-finite element: NaN result, invalid, a warning naming the parameter
    assert np.isnan(res.friction_coefficient[2])
    assert not res.valid[2]
    assert f"invalid: {name} is not finite" in res.warnings[2]
    # the finite elements: the values and validity they have without the non-finite element
    for key, v in _fields(res).items():
        if np.ndim(v) == 1:
            np.testing.assert_allclose(v[:2], _fields(finite)[key], rtol=1e-12, err_msg=key)
        else:
            np.testing.assert_allclose(v, _fields(finite)[key], rtol=1e-12, err_msg=key)
    assert list(res.valid[:2]) == list(finite.valid)
    assert res.warnings[:2] == finite.warnings
    if elementwise:
        np.testing.assert_allclose(res.friction_coefficient[0], scalar.friction_coefficient,
                                   rtol=1e-12)
        assert res.valid[0] == scalar.valid and res.warnings[0] == scalar.warnings


@pytest.mark.parametrize("bad", [np.inf, -np.inf], ids=["inf", "-inf"])
@pytest.mark.parametrize("chain, name, value, elementwise", CHAINS, ids=CHAIN_IDS)
def test_a_scalar_infinite_chain_input_is_flagged_not_raised(chain, name, value, elementwise,
                                                             bad):
    res = chain(**{name: bad})
    assert np.isnan(res.friction_coefficient) and res.valid is False
    assert f"invalid: {name} is not finite" in res.warnings


@pytest.mark.parametrize("chain, name, value", [
    (_finger, "normal_load", -1.0), (_finger, "loss_fraction", 1.5), (_ball, "spacing", 0.0),
    (_ball, "shear_strength", -1.0), (_probe, "normal_load", -0.5)],
    ids=["finger-normal_load", "finger-loss_fraction", "ball-spacing", "ball-shear_strength",
         "probe-normal_load"])
def test_a_finite_chain_input_out_of_range_still_raises(chain, name, value):
    with pytest.raises(InputError, match=rf"^{name} = {value:g}"):
        chain(**{name: np.array([np.inf, value, np.nan])})


def test_the_pure_functions_still_refuse_infinity():
    with pytest.raises(InputError, match="^normal_load = inf"):
        contact.hertz_contact_radius(1e-3, np.array([1.0, np.inf]), 1e5)
    with pytest.raises(InputError, match="^real_contact_area = inf"):
        friction.adhesion_friction_force(2e6, np.array([1e-7, np.inf]))


def test_each_non_finite_parameter_is_named_once():
    res = _finger(normal_load=np.array([1.0, np.nan]), spacing=np.array([np.nan, np.inf]))
    assert res.warnings == [["invalid: spacing is not finite"],
                            ["invalid: spacing is not finite",
                             "invalid: normal_load is not finite"]]
    assert not any(res.valid)


def test_an_infinite_probe_load_is_kept_in_the_normal_load_field():
    res = _probe(normal_load=np.array([0.2, np.inf, 1.0, 2.0]))
    assert res.normal_load[1] == np.inf and np.isnan(res.friction_force[1])
    assert res.warnings[1] == ["invalid: normal_load is not finite"]
    assert np.isfinite(res.exponent_n)       # fitted over the three finite loads


def test_a_shear_law_is_not_blamed_for_a_nan_load():
    res = finger_on_texture(5e-6, 50e-6, np.array([1.0, np.nan]),
                            shear_law=PressureDependentShear(1e3, 0.8))
    assert res.warnings[1] == ["invalid: normal_load is not finite"]


def test_saddle_heights_broadcast_with_the_other_inputs():
    res = _finger(spacing=100e-6)
    deep = finger_on_texture(5e-6, 100e-6, 1.0, shear_strength=2e6,
                             asperity_height=np.array([24e-6, 40e-6, np.nan]),
                             saddle_height=23.9e-6)
    assert list(deep.valid) == [False, True, True]      # NaN height: unknown, not flagged
    np.testing.assert_allclose(deep.friction_coefficient, res.friction_coefficient)


def test_a_probe_without_any_finite_load_is_all_nan_and_invalid():
    res = _probe(normal_load=np.array([np.nan, np.nan]))
    assert np.all(np.isnan(res.friction_coefficient)) and not any(res.valid)
    assert np.isnan(res.exponent_n) and np.isnan(res.macro_coefficient)
    assert res.warnings == [["invalid: normal_load is not finite"]] * 2


# -- objects reject NaN in their fields --------------------------------------------------------

@pytest.mark.parametrize("build, field", [
    (lambda: Fingerpad(**{**THESIS_FINGER, "radius": np.nan}), "radius"),
    (lambda: Fingerpad(**{**THESIS_FINGER, "micro_exponent": np.nan}), "micro_exponent"),
    (lambda: Texture(np.nan, 50e-6), "tip_radius"),
    (lambda: Texture(5e-6, np.nan), "spacing"),
    (lambda: SkinCondition("custom", np.nan), "work_of_adhesion"),
    (lambda: PowerLaw(np.nan, 0.5), "coefficient"),
    (lambda: LayeredSkin((25e-6, np.nan), (500e6, 1.5e6), 0.25e6), "thicknesses"),
], ids=["Fingerpad.radius", "Fingerpad.micro_exponent", "Texture.tip_radius",
        "Texture.spacing", "SkinCondition.work_of_adhesion", "PowerLaw.coefficient",
        "LayeredSkin.thicknesses"])
def test_objects_reject_nan_fields(build, field):
    with pytest.raises(InputError, match=rf"^{field}\b"):
        build()
