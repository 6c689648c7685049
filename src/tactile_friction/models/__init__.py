"""Model chains that combine the levels into a prediction."""

from .ball_on_texture import BALL_ON_DISK, BallTextureResult, ball_on_texture
from .finger_on_texture import FingerTextureResult, finger_on_texture
from .probe_on_skin import ProbeResult, probe_on_forearm
from .scaling import minimum_modulus_for_elastic_contact, scaling_coefficients

__all__ = [
    "BALL_ON_DISK", "BallTextureResult", "FingerTextureResult", "ProbeResult",
    "ball_on_texture", "finger_on_texture", "minimum_modulus_for_elastic_contact",
    "probe_on_forearm", "scaling_coefficients",
]
