"""Skin-agnostic contact mechanics: Hertz, JKR, surface stresses (pure, vectorised, SI)."""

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
    contact_stiffness,
    finger_displacement,
    loading_rate,
    max_surface_tensile_stress,
    max_von_mises_stress,
)

__all__ = [
    "apparent_load", "contact_stiffness", "finger_displacement", "fixed_grip_pull_off_force",
    "hertz_contact_radius",
    "hertz_indentation", "hertz_load_from_contact_radius", "hertz_load_from_indentation",
    "hertz_max_pressure", "hertz_mean_pressure", "hertz_pressure", "jkr_contact_radius",
    "jkr_contact_radius_from_indentation", "jkr_critical_contact_radius", "jkr_indentation",
    "jkr_load_from_contact_radius", "jkr_load_from_indentation", "jkr_zero_load_contact_radius",
    "loading_rate", "max_surface_tensile_stress", "max_von_mises_stress", "pull_off_force",
    "reduced_modulus", "work_of_adhesion_from_surface_energies",
]
