import numpy as np
import pytest

from tactile_friction.contact import (
    apparent_load,
    fixed_grip_pull_off_force,
    hertz_contact_radius,
    hertz_indentation,
    jkr_contact_radius,
    jkr_contact_radius_from_indentation,
    jkr_critical_contact_radius,
    jkr_indentation,
    jkr_load_from_contact_radius,
    jkr_load_from_indentation,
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


# -- the JKR curve completed: displacement control, branches, exact pull-off (issue 9 item 7) --

W = 0.05


def test_displacement_controlled_radius_solves_paper_c_eq_13():
    a = np.geomspace(1e-9, 1e-4, 200)
    delta = a**2 / R - np.sqrt(2 * np.pi * W * a / E)
    a_min = np.cbrt(np.pi * W * R**2 / (8 * E))          # d(delta)/da = 0
    stable = a >= a_min
    back = jkr_contact_radius_from_indentation(R, delta[stable], E, W)
    np.testing.assert_allclose(back, a[stable], rtol=1e-10)


def test_fixed_grip_pull_off_is_five_sixths_pi_r_w():
    """Under fixed grips the contact separates at the smallest indentation with contact, where
    the load is -5/6 pi R W (JKR 1971); on the way it passes the most tensile load, the
    load-controlled pull-off -3/2 pi R W, stably."""
    c = np.sqrt(2 * np.pi * W / E)
    d_min = -0.75 * c * np.cbrt(c * R / 4)
    d = np.linspace(d_min, 0.0, 4001)
    f = jkr_load_from_indentation(R, d, E, W)
    assert f[0] == pytest.approx(-fixed_grip_pull_off_force(R, W), rel=1e-9)
    assert f.min() == pytest.approx(-pull_off_force(R, W), rel=1e-6)
    assert fixed_grip_pull_off_force(R, W) == pytest.approx(5 / 6 * np.pi * R * W)
    assert fixed_grip_pull_off_force(R, W) < pull_off_force(R, W)
    with pytest.raises(InputError, match="^indentation = .* fixed-grip"):
        jkr_contact_radius_from_indentation(R, 1.01 * d_min, E, W)


def test_displacement_control_tends_to_hertz():
    d = np.array([1e-9, 1e-7, 1e-6])
    np.testing.assert_allclose(jkr_contact_radius_from_indentation(R, d, E, 0.0),
                               np.sqrt(d * R), rtol=1e-12)
    np.testing.assert_allclose(jkr_load_from_indentation(R, d, E, 0.0),
                               4 / 3 * E * np.sqrt(R) * d**1.5, rtol=1e-10)


def test_load_control_keeps_the_stable_branch_and_says_when_a_radius_is_not_on_it():
    fa = pull_off_force(R, W)
    f = np.concatenate([[-fa], np.linspace(-fa, 10 * fa, 50)[1:]])
    a = jkr_contact_radius(R, f, E, W)
    a_c = jkr_critical_contact_radius(R, E, W)
    assert a[0] == pytest.approx(a_c, rel=1e-12)             # pull-off at the critical radius
    assert np.all(a >= a_c * (1 - 1e-12))
    np.testing.assert_allclose(jkr_load_from_contact_radius(R, a, E, W), f, rtol=1e-9,
                               atol=1e-12 * fa)
    with pytest.raises(InputError, match="^contact_radius = .* unstable under load control"):
        jkr_load_from_contact_radius(R, 0.9 * a_c, E, W)
    f_low = jkr_load_from_contact_radius(R, 0.9 * a_c, E, W, branch="displacement-controlled")
    assert -fa < f_low < 0          # on the curve between the two pull-off loads


def test_exact_pull_off_load_is_accepted():
    fa = pull_off_force(R, W)
    for f in (-fa, -(3 * np.pi * R * W) / 2, np.nextafter(-fa, -np.inf)):
        assert apparent_load(f, fa) == pytest.approx(fa, rel=1e-12)
        assert np.isfinite(jkr_contact_radius(R, f, E, W))
    with pytest.raises(InputError, match="^normal_load = "):
        apparent_load(-fa * (1 + 1e-9), fa)
