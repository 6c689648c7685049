import numpy as np
import pytest
from scipy import integrate

from tactile_friction.contact import (
    hertz_contact_radius,
    hertz_indentation,
    hertz_load_from_contact_radius,
    hertz_load_from_indentation,
    hertz_max_pressure,
    hertz_mean_pressure,
    hertz_pressure,
    reduced_modulus,
)
from tactile_friction.units import InputError


def test_reduced_modulus_eq_2_7():
    # Paper C Table 1: steel 210 GPa / 0.3 against PP 1.5 GPa / 0.45
    e = reduced_modulus(210e9, 0.3, 1.5e9, 0.45)
    expected = 1.0 / ((1 - 0.3**2) / 210e9 + (1 - 0.45**2) / 1.5e9)
    assert e == pytest.approx(expected, rel=1e-14)
    # rigid counterbody: E* = E/(1 - nu^2)
    assert reduced_modulus(100e3, 0.5) == pytest.approx(100e3 / 0.75)
    # symmetric in the two bodies
    assert reduced_modulus(1e6, 0.4, 2e6, 0.3) == pytest.approx(reduced_modulus(2e6, 0.3, 1e6, 0.4))


def test_hertz_closed_forms():
    r, f, e = 8e-3, 1.0, 50e3
    a = hertz_contact_radius(r, f, e)
    d = hertz_indentation(r, f, e)
    assert a == pytest.approx((3 * r * f / (4 * e)) ** (1 / 3))
    assert d == pytest.approx(a**2 / r, rel=1e-12)          # delta = a^2 / R
    assert hertz_max_pressure(f, a) == pytest.approx(1.5 * hertz_mean_pressure(f, a))


def test_hertz_round_trips():
    r = np.array([2e-6, 5e-6, 8e-3])
    f = np.array([1e-5, 1e-3, 2.0])
    e = np.array([80e6, 1e6, 30e3])
    np.testing.assert_allclose(hertz_load_from_contact_radius(r, hertz_contact_radius(r, f, e), e),
                               f, rtol=1e-12)
    np.testing.assert_allclose(hertz_load_from_indentation(r, hertz_indentation(r, f, e), e), f,
                               rtol=1e-12)


def test_pressure_profile_integrates_to_load():
    """Eq 2.16: the load on the annuli of Eq 2.15 sums to F (numerical integral)."""
    f, a = 0.7, 3e-3
    total, _ = integrate.quad(lambda r: 2 * np.pi * r * hertz_pressure(r, f, a), 0, a,
                              epsabs=0, epsrel=1e-12)
    assert total == pytest.approx(f, rel=1e-9)
    assert hertz_pressure(a * 1.1, f, a) == 0.0
    assert hertz_pressure(0.0, f, a) == pytest.approx(hertz_max_pressure(f, a))


def test_scalar_array_and_nan():
    assert np.ndim(hertz_contact_radius(1e-3, 1.0, 1e5)) == 0
    out = hertz_contact_radius([1e-3, np.nan, 2e-3], 1.0, 1e5)
    assert out.shape == (3,) and np.isnan(out[1]) and np.all(np.isfinite(out[[0, 2]]))
    grid = hertz_contact_radius(np.array([1e-3, 2e-3])[:, None], np.array([0.5, 1, 2]), 1e5)
    assert grid.shape == (2, 3)


@pytest.mark.parametrize("args, name", [((-1e-3, 1.0, 1e5), "radius"),
                                        ((1e-3, -1.0, 1e5), "normal_load"),
                                        ((1e-3, 1.0, 0.0), "reduced_modulus"),
                                        ((1e-3, np.inf, 1e5), "normal_load")])
def test_bad_inputs_raise_with_name(args, name):
    with pytest.raises(InputError, match=f"^{name} = "):
        hertz_contact_radius(*args)
