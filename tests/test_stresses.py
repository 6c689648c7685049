"""Stresses of a sliding sphere: Paper A Eq 7-8, the exact field (Hamilton 1983), its maxima, CLI.

The field is checked against what is known independently of its closed form: Johnson's
(Contact Mechanics, 1985, Ch 3) on-axis stresses without friction, the surface tractions,
Paper A's trailing-edge formulas, and a direct numerical integration of the Boussinesq and
Cerruti point-force solutions over the contact, transcribed here.
"""

import json

import numpy as np
import pytest

from tactile_friction.contact import (
    contact_stiffness,
    finger_displacement,
    hertz_contact_radius,
    hertz_max_pressure,
    loading_rate,
    max_stresses,
    max_surface_tensile_stress,
    max_von_mises_stress,
    stress_field,
    trailing_edge_von_mises_shear_stress,
)
from tactile_friction.units import InputError

from .reference import run_cli as run

A, P0 = 2e-3, 1e4          # contact radius [m], maximum pressure [Pa] of the field tests


def _components(f):
    return np.array([f.sigma_xx, f.sigma_yy, f.sigma_zz, f.tau_xy, f.tau_xz, f.tau_yz])


# -- Paper A Eq 7 and 8 ---------------------------------------------------------------------------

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
        assert trailing_edge_von_mises_shear_stress(f, a, mu) / p0 / mu == pytest.approx(
            0.9, abs=0.05)
    assert trailing_edge_von_mises_shear_stress(f, a, 1e3) / p0 / 1e3 == pytest.approx(
        0.9, abs=0.005)


def test_deprecated_alias_keeps_the_value():
    mu = np.array([0.0, 0.3, 1.0])
    np.testing.assert_array_equal(max_von_mises_stress(1.0, 5e-3, mu, 0.4),
                                  trailing_edge_von_mises_shear_stress(1.0, 5e-3, mu, 0.4))


def test_frictionless_limit():
    f, a, nu = 1.0, 5e-3, 0.3
    p0 = hertz_max_pressure(f, a)
    assert max_surface_tensile_stress(f, a, 0.0, nu) == pytest.approx(p0 * (1 - 2 * nu) / 3)
    assert trailing_edge_von_mises_shear_stress(f, a, 0.0, nu) == pytest.approx(
        p0 * (1 - 2 * nu) / 3)


@pytest.mark.parametrize("nu", [0.0, 0.3, 0.49, 0.5])
@pytest.mark.parametrize("mu", [0.0, 0.2, 1.0])
def test_paper_a_eq_7_and_8_are_the_field_at_the_trailing_edge(mu, nu):
    """Eq 7 is sigma_x and Eq 8 is sqrt(J2) of the exact field at x = -a on the surface."""
    load = 1.0
    p0 = float(hertz_max_pressure(load, A))
    f = stress_field(-A, 0.0, 0.0, A, p0, mu, nu)
    s = _components(f)
    assert s[0] == pytest.approx(float(max_surface_tensile_stress(load, A, mu, nu)), rel=1e-10)
    assert s[1] / p0 == pytest.approx(-(1 - 2 * nu) / 3 + 3 * nu * np.pi * mu / 8, abs=1e-10)
    np.testing.assert_allclose(s[2:] / p0, 0.0, atol=1e-10)
    assert f.von_mises / np.sqrt(3) == pytest.approx(
        float(trailing_edge_von_mises_shear_stress(load, A, mu, nu)), rel=1e-10)


# -- the field against independent results --------------------------------------------------------

def test_johnson_on_axis_without_friction():
    """Johnson (1985) Eq 3.45 on the axis: sigma_z = -p0/(1 + z^2/a^2),
    sigma_r = p0 (-(1 + nu)(1 - (z/a) atan(a/z)) + 1/(2(1 + z^2/a^2)))."""
    nu = 0.3
    z = np.linspace(0.01, 3.0, 60) * A
    f = stress_field(0.0, 0.0, z, A, P0, 0.0, nu)
    zeta = z / A
    sigma_r = P0 * (-(1 + nu) * (1 - zeta * np.arctan(1 / zeta)) + 0.5 / (1 + zeta**2))
    np.testing.assert_allclose(f.sigma_zz, -P0 / (1 + zeta**2), rtol=1e-10)
    np.testing.assert_allclose(f.sigma_xx, sigma_r, rtol=1e-9, atol=1e-9 * P0)
    np.testing.assert_allclose(f.sigma_yy, sigma_r, rtol=1e-9, atol=1e-9 * P0)
    np.testing.assert_allclose(_components(f)[3:], 0.0, atol=1e-12 * P0)


def test_johnson_max_shear_0_31_p0_at_0_48_a():
    """Johnson (1985): without friction, nu = 0.3, tau_1 = 0.31 p0 at z = 0.48 a on the axis,
    the maximum of the field."""
    z = np.linspace(0.0, 1.5, 1501) * A
    tau1 = stress_field(0.0, 0.0, z, A, P0, 0.0, 0.3).max_shear
    assert tau1.max() / P0 == pytest.approx(0.31, abs=0.005)
    assert z[tau1.argmax()] / A == pytest.approx(0.48, abs=0.005)
    m = max_stresses(A, P0, 0.0, 0.3)
    assert m.max_shear_stress / P0 == pytest.approx(0.31, abs=0.005)
    assert m.max_shear_depth / A == pytest.approx(0.48, abs=0.005)
    assert abs(m.max_shear_x) < 1e-3 * A and m.max_shear_y == 0.0
    assert m.max_shear_stress == pytest.approx(tau1.max(), rel=1e-6)


def test_surface_centre_mu_1_nu_049_is_sqrt3_p0_and_the_maximum():
    """mu = 1, nu = 0.49: at the surface centre sigma_x = sigma_y = -(1 + 2 nu)/2 p0 ~ sigma_z
    = -p0, so the traction mu p0 alone gives sqrt(3) p0 = 1.73 p0, the maximum of the field."""
    nu = 0.49
    f = stress_field(0.0, 0.0, 0.0, A, P0, 1.0, nu)
    np.testing.assert_allclose(_components(f) / P0,
                               [-(1 + 2 * nu) / 2, -(1 + 2 * nu) / 2, -1, 0, -1, 0], atol=1e-12)
    assert f.von_mises / P0 == pytest.approx(1.73, abs=0.005)
    m = max_stresses(A, P0, 1.0, nu)
    assert m.max_von_mises_stress / P0 == pytest.approx(1.73, abs=0.005)
    assert m.max_von_mises_stress >= f.von_mises
    assert m.max_von_mises_depth == 0.0 and abs(m.max_von_mises_x) < 0.05 * A
    # the largest tensile stress is Hamilton's trailing-edge sigma_x (Paper A Eq 7)
    assert m.max_principal_stress / P0 == pytest.approx(
        (1 - 2 * nu) / 3 + (4 + nu) * np.pi / 8, rel=1e-9)
    assert m.max_principal_x == pytest.approx(-A) and m.max_principal_depth == 0.0


def test_surface_tractions():
    """At z = 0 the field carries the Hertz pressure and the friction, and nothing outside
    (to 1e-8 p0: on the edge the square root magnifies the rounding of 1 - r^2/a^2)."""
    mu = 0.4
    x, y = np.meshgrid(np.linspace(-2, 2, 41) * A, np.linspace(-1.5, 1.5, 31) * A)
    f = stress_field(x, y, 0.0, A, P0, mu, 0.35)
    p = P0 * np.sqrt(np.clip(1 - (x**2 + y**2) / A**2, 0, None))
    np.testing.assert_allclose(f.sigma_zz, -p, atol=1e-8 * P0)
    np.testing.assert_allclose(f.tau_xz, -mu * p, atol=1e-8 * P0)
    np.testing.assert_allclose(f.tau_yz, 0.0, atol=1e-10 * P0)


def test_contact_edge_is_finite_and_continuous():
    """On the contact edge (R = 0 in the closed form) sigma_r = (1 - 2 nu)/3 p0 (Johnson)."""
    nu = 0.3
    f = stress_field(A, 0.0, 0.0, A, P0, 0.0, nu)
    assert f.sigma_xx / P0 == pytest.approx((1 - 2 * nu) / 3, rel=1e-12)
    near = stress_field(A * (1 + np.array([-1e-7, 1e-7])), 0.0, np.array([0.0, 1e-9 * A]), A,
                        P0, 0.5, nu)
    edge = stress_field(A, 0.0, 0.0, A, P0, 0.5, nu)
    np.testing.assert_allclose(_components(near).T, np.tile(_components(edge), (2, 1)),
                               atol=2e-3 * P0)


def test_frictionless_field_is_symmetric_in_x():
    rng = np.random.default_rng(3)
    x, y, z = rng.uniform(-2, 2, 50) * A, rng.uniform(-2, 2, 50) * A, rng.uniform(0, 2, 50) * A
    f, g = stress_field(x, y, z, A, P0, 0.0, 0.3), stress_field(-x, y, z, A, P0, 0.0, 0.3)
    sign = np.array([1, 1, 1, -1, -1, 1])[:, None]
    np.testing.assert_allclose(_components(g), sign * _components(f), atol=1e-12 * P0)
    np.testing.assert_allclose(g.von_mises, f.von_mises, rtol=1e-10)


def test_field_is_symmetric_in_y_with_friction():
    rng = np.random.default_rng(4)
    x, y, z = rng.uniform(-2, 2, 50) * A, rng.uniform(-2, 2, 50) * A, rng.uniform(0, 2, 50) * A
    f, g = stress_field(x, y, z, A, P0, 0.6, 0.3), stress_field(x, -y, z, A, P0, 0.6, 0.3)
    sign = np.array([1, 1, 1, -1, 1, -1])[:, None]
    np.testing.assert_allclose(_components(g), sign * _components(f), atol=1e-12 * P0)


def test_friction_moves_the_von_mises_maximum_up_then_to_the_trailing_edge():
    """nu = 0.3: without friction the maximum is on the axis at 0.48 a; a little friction moves
    it towards the surface and towards the leading edge (the shear of the traction adds to the
    Hertz shear ahead of the centre); from mu ~ 0.3 on it is at the surface, at the trailing
    edge x = -a (Hamilton 1983)."""
    none, some, much = (max_stresses(A, P0, mu, 0.3) for mu in (0.0, 0.2, 0.5))
    assert none.max_von_mises_depth / A == pytest.approx(0.48, abs=0.01)
    assert abs(none.max_von_mises_x) < 1e-3 * A
    assert 0.3 * A < some.max_von_mises_depth < none.max_von_mises_depth
    assert some.max_von_mises_x > 0.1 * A
    assert much.max_von_mises_depth == 0.0
    assert much.max_von_mises_x == pytest.approx(-A, abs=0.01 * A)
    assert none.max_von_mises_stress < some.max_von_mises_stress < much.max_von_mises_stress


def test_maxima_agree_with_a_dense_grid():
    """The refined search is not beaten by any point of an independent dense grid."""
    for mu, nu in ((0.0, 0.49), (0.25, 0.4), (1.0, 0.3)):
        m = max_stresses(A, P0, mu, nu)
        x, y, z = np.meshgrid(np.linspace(-1.5, 1.5, 121) * A, np.linspace(0, 1, 21) * A,
                              np.linspace(0, 1.5, 91) * A, indexing="ij")
        f = stress_field(x, y, z, A, P0, mu, nu)
        assert m.max_von_mises_stress >= f.von_mises.max() * (1 - 1e-9)
        assert m.max_von_mises_stress <= f.von_mises.max() * 1.01
        assert m.max_shear_stress >= f.max_shear.max() * (1 - 1e-9)
        assert m.max_principal_stress >= f.max_principal_stress.max() * (1 - 1e-9)
        at = stress_field(m.max_von_mises_x, m.max_von_mises_y, m.max_von_mises_depth, A, P0,
                          mu, nu)
        assert at.von_mises == pytest.approx(m.max_von_mises_stress, rel=1e-12)


# -- against direct integration of the point-force solutions --------------------------------------

def _boussinesq(X, Y, z, nu):
    """Stresses of a unit normal force at the origin (Johnson 1985, Ch 3), tension positive."""
    r2 = X * X + Y * Y
    rho = np.sqrt(r2 + z * z)
    c, k, q = 1 / (2 * np.pi), 1 - 2 * nu, 1 - z / rho
    return c * np.array([
        k / r2 * (q * (X * X - Y * Y) / r2 + z * Y * Y / rho**3) - 3 * z * X * X / rho**5,
        k / r2 * (q * (Y * Y - X * X) / r2 + z * X * X / rho**3) - 3 * z * Y * Y / rho**5,
        -3 * z**3 / rho**5,
        k * X * Y * (2 * rho + z) / (rho**3 * (rho + z) ** 2) - 3 * X * Y * z / rho**5,
        -3 * X * z * z / rho**5,
        -3 * Y * z * z / rho**5])


def _cerruti(X, Y, z, nu):
    """Stresses of a unit tangential force along +x at the origin (Johnson 1985, Ch 3)."""
    rho = np.sqrt(X * X + Y * Y + z * z)
    w, c, k = rho + z, 1 / (2 * np.pi), 1 - 2 * nu
    return c * np.array([
        -3 * X**3 / rho**5 + k * (X / rho**3 - 3 * X / (rho * w**2) + X**3 / (rho**3 * w**2)
                                  + 2 * X**3 / (rho**2 * w**3)),
        -3 * X * Y * Y / rho**5 + k * (X / rho**3 - X / (rho * w**2)
                                       + X * Y * Y / (rho**3 * w**2)
                                       + 2 * X * Y * Y / (rho**2 * w**3)),
        -3 * X * z * z / rho**5,
        -3 * X * X * Y / rho**5 + k * (-Y / (rho * w**2) + X * X * Y / (rho**3 * w**2)
                                       + 2 * X * X * Y / (rho**2 * w**3)),
        -3 * X * X * z / rho**5,
        -3 * X * Y * z / rho**5])


def _integrated(x, y, z, mu, nu, n_r=160, n_t=256):
    """The point-force solutions summed over the contact (a = 1, p0 = 1): Gauss-Legendre in
    t with r = sin t (which absorbs the square root of the pressure), trapezoid in angle."""
    t, wt = np.polynomial.legendre.leggauss(n_r)
    t, wt = (t + 1) * np.pi / 4, wt * np.pi / 4
    r, p, jac = np.sin(t), np.cos(t), np.cos(t)
    th = np.arange(n_t) * 2 * np.pi / n_t
    rr, tt = np.meshgrid(r, th, indexing="ij")
    weight = (wt * r * p * jac)[:, None] * (2 * np.pi / n_t)
    X, Y = x - rr * np.cos(tt), y - rr * np.sin(tt)
    kernel = _boussinesq(X, Y, z, nu) + mu * _cerruti(X, Y, z, nu)
    return (kernel * weight).sum(axis=(1, 2))


@pytest.mark.parametrize("point", [(0.3, 0.2, 0.5), (-0.8, 0.4, 0.3), (1.5, -0.3, 0.6),
                                   (0.0, 0.0, 1.0), (-1.2, 0.0, 0.4), (0.6, 0.9, 2.0)])
def test_closed_form_equals_integrated_point_forces(point):
    mu, nu = 0.4, 0.3
    f = stress_field(point[0] * A, point[1] * A, point[2] * A, A, P0, mu, nu)
    np.testing.assert_allclose(_components(f) / P0, _integrated(*point, mu, nu), atol=1e-9)


# -- scalars, arrays, NaN, bad input --------------------------------------------------------------

def test_scalar_in_scalar_out():
    f = stress_field(0.1 * A, 0.0, 0.2 * A, A, P0, 0.3, 0.49)
    for v in (*_components(f), f.von_mises, f.max_shear, f.max_principal_stress):
        assert np.ndim(v) == 0 and np.isfinite(v)
    assert f.principal_stresses.shape == (3,)
    assert f.tensor.shape == (3, 3)


def test_arrays_broadcast_and_nan_passes_through():
    x = np.array([[0.0], [0.5 * A]])
    z = np.array([0.1, np.nan, 0.5]) * A
    f = stress_field(x, 0.0, z, A, P0, np.array([0.0, 0.5, 1.0]), 0.49)
    assert f.sigma_xx.shape == (2, 3) and f.principal_stresses.shape == (2, 3, 3)
    assert np.isnan(f.von_mises[:, 1]).all() and np.isnan(f.principal_stresses[:, 1]).all()
    assert np.isfinite(f.von_mises[:, [0, 2]]).all()
    one = stress_field(0.5 * A, 0.0, 0.5 * A, A, P0, 1.0, 0.49)
    assert f.von_mises[1, 2] == pytest.approx(one.von_mises, rel=1e-14)
    assert np.isnan(stress_field(0.0, 0.0, A, A, np.nan).von_mises)
    m = max_stresses(A, P0, np.nan)
    assert np.isnan(m.max_von_mises_stress) and np.isnan(m.max_principal_x)


def test_stresses_scale_with_pressure_and_radius():
    f = stress_field(0.3 * A, 0.1 * A, 0.4 * A, A, P0, 0.5, 0.4)
    g = stress_field(0.3 * 3 * A, 0.1 * 3 * A, 0.4 * 3 * A, 3 * A, 2 * P0, 0.5, 0.4)
    np.testing.assert_allclose(_components(g), 2 * _components(f), rtol=1e-12, atol=1e-12 * P0)


@pytest.mark.parametrize("kwargs, name", [
    ({"z": -1e-4}, "z"), ({"x": np.inf}, "x"), ({"contact_radius": 0.0}, "contact_radius"),
    ({"max_pressure": -1.0}, "max_pressure"), ({"friction_coefficient": -0.1},
                                               "friction_coefficient"),
    ({"poisson": 0.6}, "poisson")])
def test_bad_input_names_the_parameter(kwargs, name):
    args = {"x": 0.0, "y": 0.0, "z": 1e-4, "contact_radius": A, "max_pressure": P0,
            "friction_coefficient": 0.3, "poisson": 0.49, **kwargs}
    with pytest.raises(InputError, match=name):
        stress_field(**args)


def test_max_stresses_takes_one_contact():
    with pytest.raises(InputError, match="friction_coefficient"):
        max_stresses(A, P0, np.array([0.1, 0.2]))
    with pytest.raises(InputError, match="poisson"):
        max_stresses(A, P0, 0.1, 0.7)


def test_stiffness_and_displacement_paper_a_eq_2_4():
    assert contact_stiffness(2e-3, 50e3) == pytest.approx(200.0)
    assert finger_displacement(1.0, 2e-3, 50e3) == pytest.approx(1 / 200.0)
    assert loading_rate(1e-3, 8e-3, 0.01) == pytest.approx(0.01 / 8)


# -- the command line -----------------------------------------------------------------------------

_FLAGS = ("stresses", "--probe-radius", "11mm", "--modulus", "47kPa", "--load", "1N",
          "--friction-coefficient", "0.5")


def test_cli_json_keys_and_values():
    res = run(*_FLAGS, "--depth", "0.1mm:2mm:20", "--format", "json")
    assert res.returncode == 0, res.stderr
    d = json.loads(res.stdout)
    for key in ("max_pressure", "contact_radius", "max_von_mises_stress", "max_von_mises_depth",
                "max_von_mises_x", "max_shear_stress", "max_shear_depth", "max_shear_x",
                "max_principal_stress", "max_principal_depth", "max_principal_x", "profile",
                "inputs", "version", "command", "trailing_edge_von_mises_shear_stress"):
        assert key in d, key
    a = float(hertz_contact_radius(11e-3, 1.0, 47e3))
    p0 = float(hertz_max_pressure(1.0, a))
    assert d["contact_radius"] == pytest.approx(a) and d["max_pressure"] == pytest.approx(p0)
    m = max_stresses(a, p0, 0.5, 0.49)
    assert d["max_von_mises_stress"] == pytest.approx(m.max_von_mises_stress)
    assert d["max_von_mises_x"] == pytest.approx(m.max_von_mises_x)
    assert d["inputs"]["poisson"] == 0.49 and d["inputs"]["normal_load"] == 1.0
    prof = d["profile"]
    assert len(prof["depth"]) == 20 and len(prof["principal_stresses"]) == 20
    assert prof["depth"][0] == pytest.approx(1e-4) and prof["depth"][-1] == pytest.approx(2e-3)
    f = stress_field(prof["x"], prof["y"], np.array(prof["depth"]), a, p0, 0.5, 0.49)
    np.testing.assert_allclose(prof["von_mises_stress"], f.von_mises)


def test_cli_table_and_plot(tmp_path):
    png = tmp_path / "vm.png"
    res = run("stresses", "--probe-radius", "11mm", "--modulus", "47kPa", "--normal-load",
              "0.5N", "--friction-coefficient", "0", "--poisson", "0.3", "--plot", str(png))
    assert res.returncode == 0, res.stderr
    assert "von Mises" in res.stdout and "max shear" in res.stdout
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("extra, flag", [(("--poisson", "0.7"), "--poisson"),
                                         (("--depth", "2mm:1mm:5"), "--depth"),
                                         (("--modulus", "47"), "--modulus")])
def test_cli_bad_input_exit_2(extra, flag):
    res = run(*_FLAGS, *extra)
    assert res.returncode == 2
    assert flag in res.stderr and "Traceback" not in res.stderr
