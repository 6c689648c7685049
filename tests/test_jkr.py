import numpy as np
import pytest

from tactile_friction.contact import (
    apparent_load,
    hertz_contact_radius,
    hertz_indentation,
    jkr_contact_radius,
    jkr_indentation,
    jkr_load_from_contact_radius,
    jkr_zero_load_contact_radius,
    pull_off_force,
    work_of_adhesion_from_surface_energies,
)
from tactile_friction.units import InputError

R, E = 5e-6, 80e6


def test_pull_off_and_surface_energies():
    assert pull_off_force(R, 0.02) == pytest.approx(1.5 * np.pi * R * 0.02)
    assert work_of_adhesion_from_surface_energies(0.04, 0.01) == pytest.approx(0.04)


def test_apparent_load_eq_2_25():
    f, fa = 1e-4, 3e-5
    assert apparent_load(f, fa) == pytest.approx(f + 2 * fa + 2 * np.sqrt(fa * (f + fa)))
    assert apparent_load(f, 0.0) == f                 # no adhesion: F_app = F
    assert apparent_load(0.0, fa) == pytest.approx(4 * fa)
    assert apparent_load(-fa, fa) == pytest.approx(fa)   # at pull-off
    with pytest.raises(InputError, match="^normal_load = "):
        apparent_load(-2 * fa, fa)


def test_jkr_tends_to_hertz_as_work_of_adhesion_vanishes():
    f = np.array([1e-6, 1e-4, 1e-2])
    hertz_a = hertz_contact_radius(R, f, E)
    hertz_d = hertz_indentation(R, f, E)
    previous = np.inf
    for w in (1e-1, 1e-3, 1e-5, 1e-7, 1e-9, 1e-11, 1e-13):
        err = np.max(np.abs(jkr_contact_radius(R, f, E, w) / hertz_a - 1))
        assert err < previous
        previous = err
    assert previous < 1e-5
    np.testing.assert_allclose(jkr_contact_radius(R, f, E, 0.0), hertz_a, rtol=1e-14)
    np.testing.assert_allclose(jkr_indentation(R, f, E, 0.0), hertz_d, rtol=1e-12)


def test_jkr_ratio_eq_2_27():
    f, w = 1e-5, 0.02
    ratio = jkr_contact_radius(R, f, E, w) / hertz_contact_radius(R, f, E)
    assert ratio == pytest.approx((apparent_load(f, pull_off_force(R, w)) / f) ** (1 / 3))


def test_jkr_round_trip_and_classical_indentation():
    f = np.array([-1e-7, 0.0, 1e-6, 1e-4])
    w = 0.05
    a = jkr_contact_radius(R, f, E, w)
    np.testing.assert_allclose(jkr_load_from_contact_radius(R, a, E, w), f, atol=1e-18,
                               rtol=1e-9)
    # Paper C Eq 13 equals delta = a^2/R - sqrt(2 pi W a / E*)
    np.testing.assert_allclose(jkr_indentation(R, f, E, w),
                               a**2 / R - np.sqrt(2 * np.pi * w * a / E), rtol=1e-9)
    assert jkr_zero_load_contact_radius(R, E, w) == pytest.approx(float(a[1]), rel=1e-12)


def test_nan_passes_through():
    out = jkr_contact_radius(R, np.array([1e-5, np.nan]), E, 0.02)
    assert np.isfinite(out[0]) and np.isnan(out[1])
