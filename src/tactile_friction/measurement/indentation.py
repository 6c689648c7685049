r"""Indentation curves -> reduced modulus at a contact length scale (Paper B Eq 7-9).

* Oliver and Pharr, Paper B Eq 7: :math:`E^* = \frac{\sqrt\pi}{2\sqrt A}\frac{dF}{d\delta}` with the
  initial unloading slope (a quadratic fitted to the top ``unload_fraction`` of the unloading
  curve, differentiated at the maximum depth) and the projected area A at the maximum depth:
  sphere :math:`A = \pi\delta R` (Eq 8), cone :math:`a = 2\delta/(\pi\tan\alpha)` (Eq 9),
  Berkovich :math:`A = 24.5\delta^2`.
* Hertz fit of the loading curve (Paper B, "fit the load-displacement data to the Hertz
  equation"): sphere :math:`F = \tfrac43 E^*\sqrt R\,\delta^{3/2}` (Eq 5 inverted); cone
  (Sneddon) :math:`F = \tfrac{2}{\pi}E^*\tan\alpha\,\delta^2`, Berkovich as the equivalent cone of
  70.3 deg. Linear least squares in E*, with its standard error.
* The length scale a at the maximum depth places the measurement on E*_eff(a).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..skin.indentation import BERKOVICH_AREA_COEFFICIENT, length_scale_from_indentation
from ..units import InputError, check_array

__all__ = ["BERKOVICH_EQUIVALENT_HALF_ANGLE", "IndentationResult", "analyze_indentation"]

#: Half-angle of the cone with the Berkovich area function (24.5 delta^2) [rad].
BERKOVICH_EQUIVALENT_HALF_ANGLE = np.radians(70.3)


@dataclass(frozen=True)
class IndentationResult:
    """Moduli from one load-displacement curve (SI)."""

    tip: str
    max_depth: float
    max_load: float
    length_scale: float                 # contact radius at the maximum depth [m]
    contact_area: float                 # projected area at the maximum depth [m^2]
    unloading_stiffness: float          # dF/ddelta at the maximum depth [N/m]
    oliver_pharr_modulus: float         # Pa
    hertz_modulus: float                # Pa
    hertz_modulus_se: float             # Pa
    hertz_r_squared: float


def _area(depth, tip, tip_radius, half_angle):
    a = length_scale_from_indentation(depth, tip, tip_radius=tip_radius, half_angle=half_angle)
    if tip == "berkovich":
        return float(a), float(BERKOVICH_AREA_COEFFICIENT * depth**2)
    return float(a), float(np.pi * a**2)


def analyze_indentation(depth, load, *, tip: str = "sphere", tip_radius=None, half_angle=None,
                        unload_fraction: float = 0.25) -> IndentationResult:
    """Reduced modulus by Oliver-Pharr and by a Hertz fit (see the module docstring).

    Parameters
    ----------
    depth : array_like
        Indentation depth delta [m], in recording order (loading then unloading).
    load : array_like
        Normal load F [N].
    tip : {"sphere", "cone", "berkovich"}
        Indenter geometry.
    tip_radius : float, optional
        Sphere radius R [m].
    half_angle : float, optional
        Cone half-angle alpha [rad].
    unload_fraction : float
        Top fraction of the unloading load range used for the unloading slope, in (0, 1].
    """
    d = check_array(depth, "depth", "m", minimum=None, allow_nan=False).ravel()
    f = check_array(load, "load", "N", minimum=None, allow_nan=False).ravel()
    if d.size != f.size or d.size < 6:
        raise InputError("an indentation curve needs matching depth and load columns with at "
                         "least 6 points")
    if not 0 < unload_fraction <= 1:
        raise InputError(f"unload_fraction = {unload_fraction:g} is out of range: expected > 0 "
                         f"and <= 1")
    kind = tip.lower()
    imax = int(np.argmax(f))
    dmax, fmax = float(d[imax]), float(f[imax])
    if dmax <= 0 or fmax <= 0:
        raise InputError("the curve never reaches a positive depth and load")
    a, area = _area(dmax, kind, tip_radius, half_angle)
    # Oliver-Pharr: unloading slope at the maximum depth
    unload_d, unload_f = d[imax:], f[imax:]
    top = unload_f >= (1.0 - unload_fraction) * fmax
    stiffness = float("nan")
    if top.sum() >= 3:
        coef = np.polyfit(unload_d[top] - dmax, unload_f[top], 2 if top.sum() >= 4 else 1)
        stiffness = float(coef[-2])
    else:
        raise InputError("fewer than 3 unloading points in the top "
                         f"{unload_fraction:.0%} of the load: record the unloading or raise "
                         "unload_fraction")
    e_op = float(np.sqrt(np.pi) / (2.0 * np.sqrt(area)) * stiffness)        # Paper B Eq 7
    # Hertz / Sneddon fit of the loading part
    ld, lf = d[: imax + 1], f[: imax + 1]
    keep = ld > 0
    ld, lf = ld[keep], lf[keep]
    if kind == "sphere":
        r = float(check_array(tip_radius, "tip_radius", "m"))
        g = 4.0 / 3.0 * np.sqrt(r) * ld**1.5
    else:
        alpha = BERKOVICH_EQUIVALENT_HALF_ANGLE if kind == "berkovich" else float(
            check_array(half_angle, "half_angle", "rad", maximum=np.pi / 2))
        g = 2.0 / np.pi * np.tan(alpha) * ld**2
    e_h = float(g @ lf / (g @ g))
    resid = lf - e_h * g
    dof = max(lf.size - 1, 1)
    se = float(np.sqrt(resid @ resid / dof / (g @ g)))
    ss = float(((lf - lf.mean()) ** 2).sum())
    r2 = 1.0 - float(resid @ resid) / ss if ss > 0 else float("nan")
    return IndentationResult(kind, dmax, fmax, a, area, stiffness, e_op, e_h, se, r2)
