"""Skin-agnostic contact mechanics: Hertz, JKR, sliding-contact stresses (pure, vectorised, SI)."""

from .hertz import (
    hertz_contact_radius,
    hertz_indentation,
    hertz_load_from_contact_radius,
    hertz_load_from_indentation,
    hertz_max_pressure,
    hertz_mean_pressure,
    hertz_pressure,
    reduced_modulus,
)
from .jkr import (
    apparent_load,
    fixed_grip_pull_off_force,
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
from .stresses import (
    MaxStresses,
    StressField,
    contact_stiffness,
    finger_displacement,
    loading_rate,
    max_stresses,
    max_surface_tensile_stress,
    max_von_mises_stress,
    stress_field,
    trailing_edge_von_mises_shear_stress,
)

__all__ = [
    "MaxStresses", "StressField", "apparent_load", "contact_stiffness", "finger_displacement",
    "fixed_grip_pull_off_force", "hertz_contact_radius",
    "hertz_indentation", "hertz_load_from_contact_radius", "hertz_load_from_indentation",
    "hertz_max_pressure", "hertz_mean_pressure", "hertz_pressure", "jkr_contact_radius",
    "jkr_contact_radius_from_indentation", "jkr_critical_contact_radius", "jkr_indentation",
    "jkr_load_from_contact_radius", "jkr_load_from_indentation", "jkr_zero_load_contact_radius",
    "loading_rate", "max_stresses", "max_surface_tensile_stress", "max_von_mises_stress",
    "pull_off_force", "reduced_modulus", "stress_field", "trailing_edge_von_mises_shear_stress",
    "work_of_adhesion_from_surface_energies",
]
