import numpy as np
import pytest

from tactile_friction.friction import (
    SHEAR_LAWS,
    ConstantShear,
    PressureDependentShear,
    ViscousFilmShear,
    adhesion_friction_force,
    apparent_friction_coefficient,
    deformation_friction_force,
    friction_coefficient,
    lipid_film_thickness,
    pressure_dependent_shear_strength,
    real_friction_coefficient,
    shear_law,
    two_term_friction_force,
    viscous_shear_strength,
)
from tactile_friction.units import InputError


def test_two_term_model_eq_2_2_to_2_4():
    f = two_term_friction_force(2e6, 1e-7, 0.5, 0.2, 1.0)
    assert f == pytest.approx(2e6 * 1e-7 + 3 / 16 * 0.5 * 0.2 * 1.0)
    assert adhesion_friction_force(2e6, 1e-7) + deformation_friction_force(0.5, 0.2, 1.0) == \
        pytest.approx(f)
    assert friction_coefficient(0.4, 2.0) == pytest.approx(0.2)


def test_apparent_and_real_coefficient_eq_4_3_round_trip():
    mu_real = np.array([0.2, 0.4])
    mu = apparent_friction_coefficient(mu_real, 0.3, 1.0)
    np.testing.assert_allclose(mu, mu_real * 1.3)
    np.testing.assert_allclose(real_friction_coefficient(mu, 0.3, 1.0), mu_real)
    # adhesion matters when it is of the order of the load, not when it is negligible
    assert real_friction_coefficient(0.5, 1e-6, 1.0) == pytest.approx(0.5, rel=1e-5)


def test_viscous_film_paper_a_eq_11_order_10_to_100_kPa():
    """Paper A: SSL 1.5-4 ug/cm^2, rho 0.9 g/cm^3, eta 0.17 Pa s, v 1-10 mm/s -> tau of order
    10 to 100 kPa."""
    t = lipid_film_thickness(np.array([1.5e-5, 4e-5]), 900.0)
    np.testing.assert_allclose(t, [16.7e-9, 44.4e-9], rtol=0.01)
    tau = viscous_shear_strength(0.17, np.array([[1e-3], [10e-3]]), t)
    assert tau.max() == pytest.approx(100e3, rel=0.05)      # 10 mm/s, thinnest film
    assert 1e3 < tau.min() < 10e3
    assert ViscousFilmShear().evaluate(1e-7, 1.0) == pytest.approx(tau.max())


def test_pressure_dependent_paper_a_eq_12():
    """Adams et al. (Paper A): wet skin on glass tau0 4.8 kPa, alpha 0.8; at 1-17 kPa this
    gives 5.6-18.4 kPa, inside the quoted 5-25 kPa."""
    tau = pressure_dependent_shear_strength(4.8e3, 0.8, np.array([1e3, 17e3]))
    np.testing.assert_allclose(tau, [5.6e3, 18.4e3])
    assert np.all((tau >= 5e3) & (tau <= 25e3))
    law = PressureDependentShear(4.8e3, 0.8)
    assert law.evaluate(1e-4, 1.7) == pytest.approx(4.8e3 + 0.8 * 17e3)


def test_shear_law_registry_and_errors():
    assert isinstance(shear_law("constant", shear_strength=1e6), ConstantShear)
    with pytest.raises(InputError, match="shear_law"):
        shear_law("coulomb")
    with pytest.raises(InputError, match="^loss_fraction = 1.5"):
        deformation_friction_force(1.5, 0.1, 1.0)
    with pytest.raises(InputError, match="^shear_strength = "):
        ConstantShear(-1.0)
    with pytest.raises(InputError, match="needs pressure_coefficient"):
        shear_law("pressure", intrinsic_shear_strength="1 kPa")
    with pytest.raises(InputError, match="unknown: shear_strength_value"):
        shear_law("constant", shear_strength_value=1e6)


@pytest.mark.parametrize("law", [ConstantShear(2e6), PressureDependentShear(1e3, 0.8),
                                 ViscousFilmShear(film_thickness=20e-9)])
def test_shear_law_round_trips_through_its_parameters(law):
    """shear_law(name, **law.parameters()) rebuilds the same law: fields equal the keys."""
    again = shear_law(law.name, **law.parameters())
    assert again == law
    assert set(law.parameters()) == {p.name for p in law.PARAMETERS}
    assert SHEAR_LAWS[law.name] is type(law)


def test_shear_law_parameters_take_units():
    law = shear_law("pressure", intrinsic_shear_strength="1 kPa", pressure_coefficient=0.8)
    assert law.intrinsic_shear_strength == pytest.approx(1e3)
    assert [p.name for p in ViscousFilmShear.fitted_parameters()] == ["film_thickness"]
