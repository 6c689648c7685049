"""Every pure physics function on scalar, array and NaN input (pvlib style)."""

import numpy as np
import pytest

from tactile_friction import contact, friction
from tactile_friction.models import scaling
from tactile_friction.models.finger_on_texture import (
    contact_ratio_closed_form,
    relative_indentation_closed_form,
)
from tactile_friction.models.probe_on_skin import plateau_radius
from tactile_friction.skin import (
    layered_effective_modulus,
    layered_local_exponent,
    length_scale_from_indentation,
    power_law_area_constant,
    power_law_contact_radius,
)

LAYERS = ([25e-6, 95e-6, 1.4e-3, 0.8e-3], [500e6, 1.5e6, 0.02e6, 2e3], 0.25e6)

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
    (contact.jkr_zero_load_contact_radius, (5e-6, 1e8, 0.02), {}),
    (contact.jkr_load_from_contact_radius, (5e-6, 1e-6, 1e8, 0.02), {}),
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
    (contact_ratio_closed_form, (5e-6, 50e-6, 1.2, 1e-4, 175e-6, 1680.0, 5000.0, -0.7), {}),
    (relative_indentation_closed_form, (5e-6, 50e-6, 1.2, 1e-4, 175e-6, 1680.0, 5000.0, -0.7),
     {}),
]


@pytest.mark.parametrize("func, args, kwargs", CASES, ids=[c[0].__name__ for c in CASES])
def test_scalar_array_nan(func, args, kwargs):
    scalar = func(*args, **kwargs)
    assert np.ndim(scalar) == 0 and np.isfinite(scalar)
    first = args[0]
    arr = func(np.array([first, first * 1.01, np.nan]), *args[1:], **kwargs)
    assert np.shape(arr) == (3,)
    assert np.isclose(arr[0], scalar, rtol=1e-12)
    assert np.isfinite(arr[1]) and np.isnan(arr[2])
