"""Fingerpad on regular textures, Thesis Ch 3 and Paper C Sec 3."""

import numpy as np
import pytest

from tactile_friction.bodies import TEXTURE_PRESETS, finger_preset, texture_preset
from tactile_friction.calibration import default_calibration, per_sample_shear_strength
from tactile_friction.contact import apparent_load, pull_off_force
from tactile_friction.friction import PressureDependentShear
from tactile_friction.models.finger_on_texture import (
    contact_ratio_closed_form,
    finger_on_texture,
    relative_indentation_closed_form,
)
from tactile_friction.units import InputError

FINGER = finger_preset("thesis-index")


def test_finger_preset_ch_3_2_1():
    """alpha = 2.56 from n = 0.36; E(1 N) ~ 47 kPa; A0(1 N) ~ 98.5 mm^2; A1/A0 ~ 0.59."""
    assert round(FINGER.modulus_exponent, 2) == 2.56
    assert FINGER.modulus_at_load(1.0) == pytest.approx(47e3, rel=1e-12)
    assert round(FINGER.apparent_contact_area(1.0) * 1e6, 1) == 98.5
    assert round(FINGER.ridge_area_ratio, 2) == 0.59
    # the area grows as F^n with the measured exponent
    f = np.array([0.5, 1.0, 2.0])
    slope = np.polyfit(np.log(f), np.log(FINGER.apparent_contact_area(f)), 1)[0]
    assert slope == pytest.approx(0.36, rel=1e-12)
    # Paper C Table 3 micro law is consistent in SI: E ~ 80 MPa at a = 1 um
    assert FINGER.micro_law.modulus(1e-6) == pytest.approx(79e6, rel=0.01)


def step_by_step(r, lam, f, w):
    a0 = FINGER.apparent_contact_area(f)
    n = FINGER.ridge_area_ratio * a0 / lam**2
    f_app_i = apparent_load(f / n, pull_off_force(r, w))
    a_i = (3 * r * f_app_i / (4 * FINGER.micro_coefficient)) ** (1 / (3 + FINGER.micro_exponent))
    return n * np.pi * a_i**2 / a0, a_i / r, n * f_app_i, a0


@pytest.mark.parametrize("w", [0.0, 0.02, 0.1])
def test_closed_forms_eq_3_7_3_8_equal_step_by_step(w):
    r = np.array([2e-6, 5e-6, 10e-6, 20e-6])[:, None]
    lam = np.array([20e-6, 50e-6, 100e-6, 200e-6])[None, :]
    f = 1.3
    ratio, rel, f_app, a0 = step_by_step(r, lam, f, w)
    args = (r, lam, f_app, a0, FINGER.ridge_half_width, FINGER.ridge_density,
            FINGER.micro_coefficient, FINGER.micro_exponent)
    np.testing.assert_allclose(contact_ratio_closed_form(*args), ratio, rtol=1e-12)
    np.testing.assert_allclose(relative_indentation_closed_form(*args), rel, rtol=1e-12)
    res = finger_on_texture(r, lam, f, work_of_adhesion=w, shear_strength=2e6)
    np.testing.assert_allclose(res.contact_ratio, ratio, rtol=1e-12)
    np.testing.assert_allclose(res.relative_indentation, rel, rtol=1e-12)


def test_two_term_split_eq_3_9():
    res = finger_on_texture(5e-6, 50e-6, 1.0, shear_strength=2e6, loss_fraction=0.55)
    assert res.friction_coefficient == pytest.approx(
        res.adhesion_friction_coefficient + res.deformation_friction_coefficient, rel=1e-14)
    assert res.adhesion_friction_coefficient == pytest.approx(2e6 * res.real_contact_area)
    assert res.deformation_friction_coefficient == pytest.approx(
        3 / 16 * 0.55 * res.relative_indentation)
    app = finger_on_texture(5e-6, 50e-6, 1.0, shear_strength=2e6, deformation_load="apparent")
    assert app.deformation_friction_coefficient == pytest.approx(
        res.deformation_friction_coefficient * float(res.apparent_load))
    assert app.adhesion_friction_coefficient == pytest.approx(res.adhesion_friction_coefficient)


def test_shear_strength_range_ch_4_2():
    """Ch 4.2 / Paper C: with beta = 0.55 the measurements imply tau between ~1.4 and 4.5 MPa."""
    taus = np.array([tau for _, _, tau in per_sample_shear_strength(0.55)]) / 1e6
    assert round(taus.min(), 1) == 1.4
    assert np.all((taus >= 1.35) & (taus <= 4.55))
    cal = default_calibration()
    assert 1.4e6 <= cal.shear_strength <= 4.5e6
    assert cal.points == 5


def test_total_adhesion_force_ch_4_2():
    """Ch 4.2: R = 5 um, lambda = 20 um, 1 N: F_adh between 0 and 0.3 N by skin condition."""
    tex = texture_preset("R5-L20")
    f = [float(finger_on_texture(tex.tip_radius, tex.spacing, 1.0, work_of_adhesion=w,
                                 shear_strength=2e6).adhesion_force) for w in (0.0, 0.1)]
    assert f[0] == 0.0
    assert round(f[1], 1) == 0.3


def test_trends_ch_3_3():
    """Friction rises with tip radius (normal adhesion) and falls with asperity spacing at
    small spacing; the real area shrinks and the indentation grows with spacing."""
    r = np.array([2e-6, 5e-6, 10e-6])
    res = finger_on_texture(r, 20e-6, 1.0, shear_strength=2e6)
    assert np.all(np.diff(res.friction_coefficient) > 0)
    lam = np.array([20e-6, 50e-6, 100e-6])
    res = finger_on_texture(5e-6, lam, 1.0, shear_strength=2e6)
    assert np.all(np.diff(res.contact_ratio) < 0)
    assert np.all(np.diff(res.relative_indentation) > 0)
    assert res.friction_coefficient[0] > res.friction_coefficient[1]


def test_validity_flags():
    res = finger_on_texture(np.array([5e-6, 50e-6, 5e-6]), np.array([50e-6, 40e-6, 400e-6]),
                            1.0, shear_strength=2e6)
    assert list(res.valid) == [True, False, False]
    assert any("spacing below the tip radius" in w for w in res.warnings[1])
    assert any("ridge width" in w for w in res.warnings[2])
    deep = finger_on_texture(5e-6, 100e-6, 1.0, shear_strength=2e6, asperity_height=24e-6,
                             saddle_height=23.9e-6)
    assert not deep.valid and any("saddle" in w for w in deep.warnings)
    big = finger_on_texture(1e-6, 300e-6, 5.0, shear_strength=2e6, work_of_adhesion=0.1)
    assert any("relative indentation" in w for w in big.warnings)


def test_presets_table_4_1_and_paper_d():
    assert len(TEXTURE_PRESETS) == 14
    t = texture_preset("R5-L50")
    assert (t.tip_radius, t.spacing, t.asperity_height, t.saddle_height) == \
        (5e-6, 50e-6, 22e-6, 12e-6)
    assert texture_preset("m2").radius_over_spacing == pytest.approx(0.017, abs=0.0005)
    with pytest.raises(InputError, match="texture"):
        texture_preset("R7-L70")


def test_pressure_dependent_shear_law():
    law = PressureDependentShear(1e3, 0.8)
    res = finger_on_texture(5e-6, 50e-6, 1.0, shear_law=law)
    assert res.shear_strength == pytest.approx(1e3 + 0.8 * 1.0 / res.real_contact_area)
    assert res.adhesion_friction_coefficient == pytest.approx(
        1e3 * res.real_contact_area + 0.8, rel=1e-12)


def test_scalar_array_nan_and_errors():
    assert np.ndim(finger_on_texture(5e-6, 50e-6, 1.0, shear_strength=2e6).friction_coefficient) == 0
    res = finger_on_texture(np.array([5e-6, np.nan]), 50e-6, 1.0, shear_strength=2e6)
    assert np.isfinite(res.friction_coefficient[0]) and np.isnan(res.friction_coefficient[1])
    with pytest.raises(InputError, match="^spacing = "):
        finger_on_texture(5e-6, -1.0, 1.0, shear_strength=2e6)
    with pytest.raises(InputError, match="exactly one"):
        finger_on_texture(5e-6, 50e-6, 1.0)
