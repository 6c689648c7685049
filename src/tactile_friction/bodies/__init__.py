"""Small frozen objects with validated fields and presets that cite their source."""

from .condition import SKIN_CONDITIONS, SkinCondition, skin_condition
from .finger import FINGER_PRESETS, Fingerpad, finger_preset
from .finger_file import read_finger_file, resolve_finger, write_finger_file
from .probe import PROBE_CASES, ProbeCase
from .texture import TEXTURE_PRESETS, Texture, texture_preset

__all__ = [
    "FINGER_PRESETS", "Fingerpad", "PROBE_CASES", "ProbeCase", "SKIN_CONDITIONS",
    "SkinCondition", "TEXTURE_PRESETS", "Texture", "finger_preset", "read_finger_file",
    "resolve_finger", "skin_condition", "texture_preset", "write_finger_file",
]
