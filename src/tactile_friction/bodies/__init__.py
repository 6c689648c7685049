"""Small frozen objects with validated fields and presets that cite their source."""

from .condition import SKIN_CONDITIONS, SkinCondition, skin_condition
from .finger import FINGER_PRESETS, Fingerpad, finger_preset
from .probe import PROBE_CASES, ProbeCase
from .texture import TEXTURE_PRESETS, Texture, texture_preset

__all__ = [
    "FINGER_PRESETS", "Fingerpad", "PROBE_CASES", "ProbeCase", "SKIN_CONDITIONS",
    "SkinCondition", "TEXTURE_PRESETS", "Texture", "finger_preset", "skin_condition",
    "texture_preset",
]
