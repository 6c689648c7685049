r"""Contact length scale of an indentation measurement (Paper B Eq 8-9).

Used to place a modulus measured at an indentation depth on the curve E*_eff(a).
"""

from __future__ import annotations

import numpy as np

from ..units import InputError, check_array

__all__ = ["BERKOVICH_AREA_COEFFICIENT", "length_scale_from_indentation"]

#: Berkovich area function A = 24.5 delta^2 (Paper B, after Oliver and Pharr).
BERKOVICH_AREA_COEFFICIENT = 24.5


def length_scale_from_indentation(indentation, tip: str = "sphere", *, tip_radius=None,
                                  half_angle=None):
    r"""Contact radius a of an indenter at depth delta [m].

    * sphere, Paper B Eq 8: :math:`a = \sqrt{\delta R}`;
    * cone, Paper B Eq 9: :math:`a = \tfrac{2}{\pi}\,\delta/\tan\alpha` (alpha the half-angle);
    * Berkovich: :math:`A = 24.5\delta^2 = \pi a^2`, so :math:`a = \sqrt{24.5/\pi}\,\delta
      \approx 2.79\delta` (Paper B: "a ~ 2.8 delta").

    Parameters
    ----------
    indentation : array_like
        Indentation depth delta [m], > 0.
    tip : {"sphere", "cone", "berkovich"}
        Indenter geometry.
    tip_radius : array_like, optional
        Sphere radius R [m], > 0 (sphere only).
    half_angle : array_like, optional
        Cone half-angle alpha [rad], in (0, pi/2) (cone only).
    """
    d = check_array(indentation, "indentation", "m")
    kind = tip.lower()
    if kind == "sphere":
        if tip_radius is None:
            raise InputError("tip_radius is required for a spherical indenter [m]")
        return np.sqrt(d * check_array(tip_radius, "tip_radius", "m"))
    if kind == "cone":
        if half_angle is None:
            raise InputError("half_angle is required for a conical indenter [rad]")
        alpha = check_array(half_angle, "half_angle", "rad", maximum=np.pi / 2,
                            max_inclusive=False)
        return 2.0 / np.pi * d / np.tan(alpha)
    if kind == "berkovich":
        return np.sqrt(BERKOVICH_AREA_COEFFICIENT / np.pi) * d
    raise InputError(f"tip = {tip!r} is unknown: expected 'sphere', 'cone' or 'berkovich'")
