"""Smooth sphere on the forearm, Thesis Ch 2.2-2.3."""

import numpy as np
import pytest

from tactile_friction.bodies import PROBE_CASES
from tactile_friction.models.probe_on_skin import (
    THESIS_CH23_LAWS,
    fit_load_power_law,
    plateau_radius,
    probe_on_forearm,
    real_contact_area_closed_form,
    real_contact_area_integral,
)
from tactile_friction.skin import PowerLaw
from tactile_friction.units import InputError

ETA, RZ = 11.7e6, 194e-6


def test_plateau_radius_eq_2_14():
    assert plateau_radius(ETA, RZ) == pytest.approx(1 / (np.pi**2 * ETA * RZ))


@pytest.mark.parametrize("laws", [THESIS_CH23_LAWS,
                                  (PowerLaw(3e5, 0.48), PowerLaw(54.0, -0.67)),
                                  (PowerLaw(1e4, 0.0), PowerLaw(1e5, -0.3))])
def test_closed_form_equals_integral_eq_2_20_to_2_22(laws):
    macro, meso = laws
    f = np.geomspace(0.005, 5, 12)
    r_i = plateau_radius(ETA, RZ)
    closed = real_contact_area_closed_form(7.8e-3, f, macro, meso, ETA, r_i)
    integral = real_contact_area_integral(7.8e-3, f, macro, meso, ETA, r_i)
    np.testing.assert_allclose(closed, integral, rtol=1e-9)


def test_published_area_exponents_ch_2_2():
    """A0 ~ F^0.58 and A_real ~ F^0.94 with alpha = 0.47, beta = -0.64 (Ch 2.2)."""
    macro, meso = THESIS_CH23_LAWS
    f = np.geomspace(0.01, 2, 20)
    a0 = macro.contact_area(7.8e-3, f)
    real = real_contact_area_closed_form(7.8e-3, f, macro, meso, ETA, plateau_radius(ETA, RZ))
    assert round(np.polyfit(np.log(f), np.log(a0), 1)[0], 2) == 0.58
    assert round(np.polyfit(np.log(f), np.log(real), 1)[0], 2) == 0.94


def test_fitted_laws_close_to_fig_2_3_exponents():
    res = probe_on_forearm(7.8e-3, np.geomspace(0.01, 2, 20), shear_strength=10e3)
    assert res.macro_exponent == pytest.approx(0.47, abs=0.05)
    assert res.meso_exponent == pytest.approx(-0.64, abs=0.05)


def test_friction_eq_2_28_and_power_law_fit():
    f = np.geomspace(0.01, 2, 30)
    res = probe_on_forearm(7.8e-3, f, shear_strength=10e3, loss_fraction=0.3,
                           work_of_adhesion=0.0)
    expected = 10e3 * res.real_contact_area + 3 / 16 * 0.3 * res.apparent_contact_radius / 7.8e-3 * f
    np.testing.assert_allclose(res.friction_force, expected, rtol=1e-12)
    k, n = fit_load_power_law(f, 2.0 * f**0.8)
    assert k == pytest.approx(2.0) and n == pytest.approx(0.8)


def test_adhesion_lowers_exponent_n():
    """Ch 2.3: normal adhesion makes n < 1 and hydrated skin smaller still (cases 5, 7)."""
    f = np.geomspace(0.01, 2, 30)
    n = [probe_on_forearm(7.8e-3, f, shear_strength=10e3, work_of_adhesion=w).exponent_n
         for w in (0.0, 0.020, 0.100)]
    assert n[0] > n[1] > n[2]
    assert n[2] == pytest.approx(0.8, abs=0.05)


def test_no_adhesion_is_jkr_with_zero_work():
    f = np.geomspace(0.01, 2, 5)
    a = probe_on_forearm(7.8e-3, f, shear_strength=1e4, work_of_adhesion=0.0)
    b = probe_on_forearm(7.8e-3, f, shear_strength=1e4, work_of_adhesion=0.05, adhesion="none")
    np.testing.assert_allclose(a.real_contact_area, b.real_contact_area, rtol=1e-12)


def test_nine_cases_of_table_2_2():
    assert [c.case for c in PROBE_CASES] == list(range(1, 10))
    assert PROBE_CASES[5].probe_radius == 7.8e-3 and PROBE_CASES[5].load_max == 2.0
    assert all(c.source.startswith("Thesis Table 2.2") for c in PROBE_CASES)
    for c in PROBE_CASES:
        res = probe_on_forearm(c.probe_radius, np.geomspace(c.load_min, c.load_max, 10),
                               shear_strength=10e3)
        assert 0.5 < res.exponent_n < 1.5


def test_bad_inputs():
    with pytest.raises(InputError, match="^probe_radius = "):
        probe_on_forearm(-1.0, [0.1, 1.0], shear_strength=1e4)
    res = probe_on_forearm(8e-3, [0.1, np.nan], shear_strength=1e4)     # flagged, not raised
    assert list(res.valid) == [True, False] and np.isnan(res.friction_coefficient[1])
    assert any("normal_load is not finite" in w for w in res.warnings[1])
    with pytest.raises(InputError, match="laws"):
        probe_on_forearm(8e-3, [0.1, 1.0], shear_strength=1e4, laws="mine")
