r"""Local power laws of the effective modulus, :math:`E^* = C a^x`, and their closed-form contact.

Thesis Eq 2.11-2.13 (macro scale, :math:`E_0^* = C_0 a_0^\alpha`), Eq 2.19 (meso scale,
:math:`E_i^* = C_i a_i^\beta`), Eq 3.1-3.3 (fingerpad) and Paper C Eq 17-19 and 23 (stratum
corneum, :math:`E = C_i a^\gamma`). With a power-law modulus the Hertz relation
:math:`a^3 E^*(a) = 3RF/4` has the closed form :math:`a^{3+x} = 3RF/(4C)` (Eq 2.12-2.13), so
:math:`a = K F^{1/(3+x)}` and :math:`A = \pi K^2 F^{2/(3+x)}` with
:math:`K = (3R/(4C))^{1/(3+x)}`.

Units: C is in SI, Pa m^-x. The thesis's Ch 2.3 constants (C0 = 1e5, Ci = 6) are not SI; see
:data:`THESIS_CH23_FOREARM` and docs/errata.md.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..units import InputError, check_array

__all__ = ["PowerLaw", "power_law_area_constant", "power_law_contact_radius", "fit_power_law"]


def power_law_area_constant(radius, coefficient, exponent):
    r"""The constant K of Eq 2.13 / 3.3 / Paper C Eq 19: :math:`K = (3R/(4C))^{1/(3+x)}`.

    Parameters
    ----------
    radius : array_like
        Sphere radius R [m], > 0.
    coefficient : array_like
        Power-law coefficient C [Pa m^-x], > 0.
    exponent : array_like
        Power-law exponent x [-], > -3.

    Returns
    -------
    numpy.ndarray
        K [m N^(-1/(3+x))].
    """
    r = check_array(radius, "radius", "m")
    c = check_array(coefficient, "coefficient", "Pa m^-x")
    x = check_array(exponent, "exponent", "", minimum=-3.0)
    return (0.75 * r / c) ** (1.0 / (3.0 + x))


def power_law_contact_radius(radius, normal_load, coefficient, exponent):
    r"""Contact radius with :math:`E^* = C a^x`, Eq 2.12-2.13: :math:`a = (3RF/(4C))^{1/(3+x)}` [m].

    Given the JKR apparent load :math:`F_{app}` (Eq 2.25) as ``normal_load`` it is the
    adhesive contact on a power-law modulus, :math:`a = (3RF_{app}/(4C))^{1/(3+x)}` (Eq 2.27;
    Paper C Eq 23 for an asperity on the stratum corneum, :math:`E = C_i a^\gamma`).

    Parameters
    ----------
    radius : array_like
        Sphere radius R [m], > 0.
    normal_load : array_like
        Normal load F [N], >= 0 (the apparent load F_app for a JKR contact).
    coefficient : array_like
        C [Pa m^-x], > 0.
    exponent : array_like
        x [-], > -3.
    """
    r = check_array(radius, "radius", "m")
    f = check_array(normal_load, "normal_load", "N", min_inclusive=True)
    c = check_array(coefficient, "coefficient", "Pa m^-x")
    x = check_array(exponent, "exponent", "", minimum=-3.0)
    # = K F^(1/(3+x)), one power; 3/(4C) first: two array operations for a scalar C
    return (0.75 / c * r * f) ** (1.0 / (3.0 + x))


@dataclass(frozen=True)
class PowerLaw:
    """A local power law :math:`E^* = C a^x` of the effective modulus.

    Attributes
    ----------
    coefficient : float
        C [Pa m^-x] (SI).
    exponent : float
        x [-].
    length_scale_min, length_scale_max : float
        Range of length scales [m] the law was fitted over or is meant for (NaN if unknown).
    source : str
        Where the law comes from (a fit of a layered curve, or a thesis table).
    """

    coefficient: float
    exponent: float
    length_scale_min: float = float("nan")
    length_scale_max: float = float("nan")
    source: str = ""

    def __post_init__(self):
        check_array(self.coefficient, "coefficient", "Pa m^-x", allow_nan=False)
        check_array(self.exponent, "exponent", "", minimum=-3.0, allow_nan=False)

    def modulus(self, length_scale):
        """E*(a) = C a^x [Pa] (Eq 2.11 / 2.19 / 3.1).

        Parameters
        ----------
        length_scale : array_like
            Contact length scale a [m], > 0.
        """
        a = check_array(length_scale, "length_scale", "m")
        return self.coefficient * a**self.exponent

    def area_constant(self, radius):
        """K of Eq 2.13 for a sphere of ``radius`` [m N^(-1/(3+x))].

        Parameters
        ----------
        radius : array_like
            Sphere radius R [m], > 0.
        """
        return power_law_area_constant(radius, self.coefficient, self.exponent)

    def contact_radius(self, radius, normal_load):
        """Closed-form contact radius a = K F^(1/(3+x)) [m] (Eq 2.12-2.13).

        With the JKR apparent load F_app (Eq 2.25) as ``normal_load``: the adhesive contact
        radius on the power-law modulus (Eq 2.27, Paper C Eq 23).

        Parameters
        ----------
        radius : array_like
            Sphere radius R [m], > 0.
        normal_load : array_like
            Normal load F [N], >= 0 (the apparent load F_app for a JKR contact).
        """
        return power_law_contact_radius(radius, normal_load, self.coefficient, self.exponent)

    def contact_area(self, radius, normal_load):
        """Contact area A = pi K^2 F^(2/(3+x)) [m^2] (Eq 2.12 / 3.2).

        Parameters
        ----------
        radius : array_like
            Sphere radius R [m], > 0.
        normal_load : array_like
            Normal load F [N], >= 0.
        """
        return np.pi * self.contact_radius(radius, normal_load) ** 2

    def covers(self, length_scale):
        """True where ``length_scale`` lies within the fitted range (always True if unknown).

        A power law describes E*_eff(a) only locally, at one scale (Ch 2.2.1, Fig 2.3); this
        tells whether a length scale is within the range the law was fitted over.

        Parameters
        ----------
        length_scale : array_like
            Contact length scale a [m].
        """
        a = np.asarray(length_scale, dtype=float)
        if np.isnan(self.length_scale_min):
            return np.ones(a.shape, dtype=bool)
        low, high = self.covered_range
        return (a >= low) & (a <= high)

    @property
    def covered_range(self) -> tuple[float, float]:
        """Length scales [m] the law covers, (low, high): the fitted range widened by a relative
        1e-9 for rounding; (-inf, inf) when the range is unknown (see :meth:`covers`)."""
        if np.isnan(self.length_scale_min):
            return -np.inf, np.inf
        tol = 1e-9
        return self.length_scale_min * (1 - tol), self.length_scale_max * (1 + tol)


def fit_power_law(length_scale, modulus, *, source: str = "") -> PowerLaw:
    """Local power law E* = C a^x (Eq 2.11 / 2.19, Fig 2.3) by least squares in log-log axes.

    Fits ln E = ln C + x ln a, as the thesis describes E*_eff(a) locally at each scale
    (Ch 2.2.1); the fitted range is stored in the result.

    Parameters
    ----------
    length_scale : array_like
        Length scales a [m], > 0, at least two distinct values.
    modulus : array_like
        Moduli E [Pa] at those scales, > 0.
    source : str
        Provenance text stored in the result.
    """
    a = check_array(length_scale, "length_scale", "m", allow_nan=False).ravel()
    e = check_array(modulus, "modulus", "Pa", allow_nan=False).ravel()
    if a.size < 2 or np.ptp(a) == 0:
        raise InputError("fit_power_law needs at least two distinct length scales")
    x, lnc = np.polyfit(np.log(a), np.log(e), 1)
    return PowerLaw(float(np.exp(lnc)), float(x), float(a.min()), float(a.max()), source)
