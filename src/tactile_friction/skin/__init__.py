"""Skin elasticity: layered effective modulus E*_eff(a), local power laws, presets."""

from .indentation import length_scale_from_indentation
from .layered import layered_contact, layered_effective_modulus, layered_local_exponent
from .powerlaw import PowerLaw, fit_power_law, power_law_area_constant, power_law_contact_radius
from .skin import SKIN_PRESETS, LayeredSkin, SkinContact, skin_preset

__all__ = [
    "LayeredSkin", "PowerLaw", "SKIN_PRESETS", "SkinContact", "fit_power_law",
    "layered_contact", "layered_effective_modulus", "layered_local_exponent",
    "length_scale_from_indentation", "power_law_area_constant", "power_law_contact_radius",
    "skin_preset",
]
