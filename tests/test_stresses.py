import numpy as np
import pytest

from tactile_friction.contact import (
    contact_stiffness,
    finger_displacement,
    hertz_max_pressure,
    loading_rate,
    max_surface_tensile_stress,
    max_von_mises_stress,
)


def test_paper_a_eq_7_ratio_1_76():
    """Paper A: with nu = 0.49, sigma_x / p0 ~ 1.76 mu (the friction-proportional part)."""
    f, a = 1.0, 5e-3
    p0 = hertz_max_pressure(f, a)
    mu = np.array([0.5, 1.0, 2.0])
    slope = (max_surface_tensile_stress(f, a, mu) - max_surface_tensile_stress(f, a, 0.0)) / p0
    np.testing.assert_allclose(slope / mu, 1.76, atol=0.005)


def test_paper_a_eq_8_ratio_0_9():
    """Paper A: tau_vM / p0 ~ 0.9 mu for nu = 0.49 (dominated by the mu^2 term)."""
    f, a = 1.0, 5e-3
    p0 = hertz_max_pressure(f, a)
    for mu in (0.5, 1.0, 2.0):
        assert max_von_mises_stress(f, a, mu) / p0 / mu == pytest.approx(0.9, abs=0.05)
    assert max_von_mises_stress(f, a, 1e3) / p0 / 1e3 == pytest.approx(0.9, abs=0.005)


def test_frictionless_limit():
    f, a, nu = 1.0, 5e-3, 0.3
    p0 = hertz_max_pressure(f, a)
    assert max_surface_tensile_stress(f, a, 0.0, nu) == pytest.approx(p0 * (1 - 2 * nu) / 3)
    assert max_von_mises_stress(f, a, 0.0, nu) == pytest.approx(p0 * (1 - 2 * nu) / 3)


def test_stiffness_and_displacement_paper_a_eq_2_4():
    assert contact_stiffness(2e-3, 50e3) == pytest.approx(200.0)
    assert finger_displacement(1.0, 2e-3, 50e3) == pytest.approx(1 / 200.0)
    assert loading_rate(1e-3, 8e-3, 0.01) == pytest.approx(0.01 / 8)
