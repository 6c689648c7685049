r"""Finger measurements -> fingerpad parameters (Thesis Ch 3.2.1, Paper C Sec 4, Paper A).

* Inkpad method: the apparent contact area A0 of the inked fingerprint against the load F
  follows :math:`A_0 = c F^n` (Eq 3.2 with :math:`n = 2/(3+\alpha)`); a log-log least-squares fit
  gives n with its standard error, :math:`\alpha = 2/n - 3`, A0(1 N) = c, the Hertz radius
  :math:`a_0 = \sqrt{c/\pi}` and :math:`E^*(1\,N) = 3R_0/(4a_0^3)` (Eq 2.5 at 1 N), and
  :math:`C_0 = E^*(1\,N)/a_0^\alpha` (Eq 3.1). Standard errors by first-order propagation.
* Replica: ridge and furrow widths give the ridge density :math:`\eta = 1/(\bar w_r + \bar w_f)`
  and the ridge half-width :math:`a_1 = \bar w_r/2` (Ch 3.2.1: 300-400 um ridges, 210-280 um
  furrows -> 1.68/mm and 175 um).
* A finger file (TOML, :mod:`tactile_friction.bodies.finger_file`) stores the result for
  ``tactile predict --finger FILE``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..units import InputError, check_array

__all__ = ["InkpadFit", "RidgeGeometry", "fit_inkpad", "ridge_geometry"]


@dataclass(frozen=True)
class InkpadFit:
    """Result of :func:`fit_inkpad` (SI)."""

    area_exponent: float
    area_exponent_se: float
    modulus_exponent: float
    modulus_exponent_se: float
    area_at_1N: float              # m^2
    area_at_1N_se: float
    modulus_at_1N: float           # Pa
    modulus_at_1N_se: float
    macro_coefficient: float       # Pa m^-alpha
    r_squared: float
    points: int


def fit_inkpad(normal_load, area, finger_radius) -> InkpadFit:
    """Fit A0 = c F^n to inkpad measurements (see the module docstring).

    Parameters
    ----------
    normal_load : array_like
        Loads F [N], > 0, at least three distinct values.
    area : array_like
        Apparent contact areas A0 [m^2], > 0.
    finger_radius : float
        Radius of curvature R0 of the undeformed fingerpad [m].
    """
    f = check_array(normal_load, "normal_load", "N", allow_nan=False).ravel()
    a = check_array(area, "area", "m^2", allow_nan=False).ravel()
    r0 = float(check_array(finger_radius, "finger_radius", "m", allow_nan=False))
    if f.size != a.size:
        raise InputError(f"normal_load and area need one value each per print "
                         f"(got {f.size} and {a.size})")
    if f.size < 3 or np.unique(f).size < 2:
        raise InputError("the inkpad fit needs at least three prints at two or more loads")
    x, y = np.log(f), np.log(a)
    (n, lnc), cov = np.polyfit(x, y, 1, cov="unscaled")
    resid = y - (n * x + lnc)
    dof = max(f.size - 2, 1)
    s2 = float(resid @ resid) / dof
    se_n, se_lnc = np.sqrt(np.diag(cov) * s2)
    alpha = 2.0 / n - 3.0
    c = float(np.exp(lnc))
    a0 = np.sqrt(c / np.pi)
    e1 = 0.75 * r0 / a0**3
    r2 = 1.0 - float(resid @ resid) / float(((y - y.mean()) ** 2).sum())
    return InkpadFit(float(n), float(se_n), float(alpha), float(2.0 / n**2 * se_n), c,
                     float(c * se_lnc), float(e1), float(1.5 * e1 * se_lnc),
                     float(e1 / a0**alpha), r2, int(f.size))


@dataclass(frozen=True)
class RidgeGeometry:
    """Fingerprint ridges from a replica."""

    ridge_density: float           # 1/m
    ridge_density_se: float
    ridge_half_width: float        # m
    ridge_half_width_se: float
    ridge_area_ratio: float        # 2 a1 eta


def ridge_geometry(ridge_widths, furrow_widths) -> RidgeGeometry:
    """Ridge density and half-width from measured ridge and furrow widths.

    Parameters
    ----------
    ridge_widths : array_like
        Widths of fingerprint ridges [m], > 0.
    furrow_widths : array_like
        Widths of the furrows between them [m], > 0.
    """
    wr = check_array(ridge_widths, "ridge_widths", "m", allow_nan=False).ravel()
    wf = check_array(furrow_widths, "furrow_widths", "m", allow_nan=False).ravel()
    if wr.size < 1 or wf.size < 1:
        raise InputError("ridge_geometry needs at least one ridge and one furrow width")

    def sem(v):
        return float(v.std(ddof=1) / np.sqrt(v.size)) if v.size > 1 else 0.0

    period = wr.mean() + wf.mean()
    se_period = np.hypot(sem(wr), sem(wf))
    eta = 1.0 / period
    return RidgeGeometry(float(eta), float(se_period / period**2), float(wr.mean() / 2),
                         sem(wr) / 2, float(wr.mean() / period))
