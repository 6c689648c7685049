"""Paper C model system (PP ball) and Paper D scaling law and elastic criterion."""

import numpy as np
import pytest

from tactile_friction.models.ball_on_texture import (
    ball_contact_ratio_closed_form,
    ball_on_texture,
    ball_relative_indentation_closed_form,
)
from tactile_friction.models.scaling import (
    asperity_contact_radius,
    minimum_modulus_for_elastic_contact,
    scaling_coefficients,
    texture_friction_scaling,
)


def test_ball_closed_forms_eq_15_16():
    r = np.array([2e-6, 5e-6, 10e-6, 20e-6])[:, None]
    lam = np.geomspace(10e-6, 200e-6, 6)[None, :]
    res = ball_on_texture(r, lam)
    e = res.reduced_modulus
    args = (r, lam, res.apparent_load, res.apparent_contact_area, e)
    np.testing.assert_allclose(ball_contact_ratio_closed_form(*args), res.contact_ratio,
                               rtol=1e-12)
    np.testing.assert_allclose(ball_relative_indentation_closed_form(*args),
                               res.relative_indentation, rtol=1e-12)


def test_ball_converges_to_hertz_with_spacing():
    """Paper C Fig 3: with growing spacing the load per asperity grows and the curves
    converge to the Hertz solution (W12 = 0)."""
    lam_over_r = np.array([10.0, 100.0, 1000.0])
    r = 5e-6
    adh = ball_on_texture(r, lam_over_r * r)
    hertz = ball_on_texture(r, lam_over_r * r, work_of_adhesion=0.0)
    gap = adh.contact_ratio / hertz.contact_ratio - 1
    assert np.all(gap > 0) and np.all(np.diff(gap) < 0)


def test_paper_d_coefficients():
    """C_adh ~ 1.4 and C_def ~ 0.02 with tau 10 MPa, E 100 MPa, beta 0.31, 60 mm^2, 2 N."""
    c_adh, c_def = scaling_coefficients(10e6, 0.31, 100e6, 60e-6, 2.0)
    assert round(float(c_adh), 1) == 1.4
    assert round(float(c_def), 2) == 0.02
    full_adh, full_def = scaling_coefficients(10e6, 0.31, 100e6, 60e-6, 2.0,
                                              with_prefactors=True)
    assert full_adh == pytest.approx(c_adh * np.pi * 0.75 ** (2 / 3))


def test_paper_d_eq_8_minimum_modulus():
    """E* > 86 MPa for R/lambda = 0.017 at 2 N on 60 mm^2."""
    e_min = minimum_modulus_for_elastic_contact(0.017, 2.0, 60e-6)
    assert int(e_min / 1e6) == 86
    # Eq 8 is Eq 7 with a = R
    a = asperity_contact_radius(1e-6, 1e-6 / 0.017, 2.0, 60e-6, e_min)
    assert a == pytest.approx(1e-6, rel=1e-12)


def test_paper_d_eq_6_equals_two_term_constant_modulus():
    """With the prefactors, Eq 6 equals the two-term chain at constant modulus (no adhesion)."""
    tau, beta, e, a0, f = 10e6, 0.31, 100e6, 60e-6, 2.0
    r, lam = 5e-6, np.array([30e-6, 60e-6])
    c_adh, c_def = scaling_coefficients(tau, beta, e, a0, f, with_prefactors=True)
    mu, mu_def, mu_adh = texture_friction_scaling(r / lam, c_def, c_adh)
    a = asperity_contact_radius(r, lam, f, a0, e)
    n = a0 / lam**2
    np.testing.assert_allclose(mu_adh, tau * n * np.pi * a**2 / f, rtol=1e-12)
    np.testing.assert_allclose(mu_def, 3 / 16 * beta * a / r, rtol=1e-12)
