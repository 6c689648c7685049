r"""Scaling law of friction on regular textures and the elastic criterion (Paper D Eq 2-8).

With a constant skin modulus E*, N = A0/lambda^2 asperities (Eq 2) sharing F_n (Eq 3):

* deformation, Eq 4: :math:`\mu_{def} = \tfrac{3}{16}(\tfrac34)^{1/3}\,\beta E^{*-1/3}
  (R/\lambda)^{-2/3}(A_0/F_n)^{-1/3}`;
* adhesion, Eq 5: :math:`\mu_{adh} = \pi(\tfrac34)^{2/3}\,\tau E^{*-2/3}(R/\lambda)^{2/3}
  (A_0/F_n)^{1/3}`;
* Eq 6: :math:`\mu = C_{def}(R/\lambda)^{-2/3} + C_{adh}(R/\lambda)^{2/3}`.

Paper D prints Eq 4-5 as proportionalities. Its quoted :math:`C_{adh} \approx 1.4` and
:math:`C_{def} \approx 0.02` (tau = 10 MPa, E = 100 MPa, beta = 0.31, A0 = 60 mm^2, F = 2 N)
are the constants *without* the numeric prefactors :math:`\pi(3/4)^{2/3}` and
:math:`\tfrac{3}{16}(3/4)^{1/3}`; :func:`scaling_coefficients` returns both readings.

Elastic criterion, Eq 7-8: the asperity contact radius stays below the tip radius when
:math:`E^* > \tfrac34 (R/\lambda)^{-2} F_n/A_0`.
"""

from __future__ import annotations

import numpy as np

from ..units import check_array

__all__ = ["ADHESION_PREFACTOR", "DEFORMATION_PREFACTOR", "asperity_contact_radius",
           "minimum_modulus_for_elastic_contact", "scaling_coefficients",
           "texture_friction_scaling"]

ADHESION_PREFACTOR = np.pi * 0.75 ** (2 / 3)
DEFORMATION_PREFACTOR = 3 / 16 * 0.75 ** (1 / 3)


def scaling_coefficients(shear_strength, loss_fraction, reduced_modulus, apparent_contact_area,
                         normal_load, *, with_prefactors: bool = False):
    r"""C_adh and C_def of Paper D Eq 6 [-].

    :math:`C_{adh} = \tau E^{*-2/3}(A_0/F_n)^{1/3}`,
    :math:`C_{def} = \beta E^{*-1/3}(A_0/F_n)^{-1/3}`, each multiplied by its prefactor
    (:data:`ADHESION_PREFACTOR`, :data:`DEFORMATION_PREFACTOR`) when ``with_prefactors``.

    Parameters
    ----------
    shear_strength : array_like
        tau [Pa], >= 0.
    loss_fraction : array_like
        beta [-], in [0, 1].
    reduced_modulus : array_like
        E* [Pa], > 0.
    apparent_contact_area : array_like
        A0 [m^2], > 0.
    normal_load : array_like
        F_n [N], > 0.
    with_prefactors : bool, optional
        Multiply by the numeric prefactors of Eq 4-5 (False: the constants as Paper D quotes
        them).

    Returns
    -------
    tuple of numpy.ndarray
        ``(c_adh, c_def)``.
    """
    tau = check_array(shear_strength, "shear_strength", "Pa", min_inclusive=True)
    beta = check_array(loss_fraction, "loss_fraction", "", minimum=0.0, maximum=1.0,
                       min_inclusive=True)
    e = check_array(reduced_modulus, "reduced_modulus", "Pa")
    a0 = check_array(apparent_contact_area, "apparent_contact_area", "m^2")
    f = check_array(normal_load, "normal_load", "N")
    c_adh = tau * e ** (-2 / 3) * (a0 / f) ** (1 / 3)
    c_def = beta * e ** (-1 / 3) * (a0 / f) ** (-1 / 3)
    if with_prefactors:
        return c_adh * ADHESION_PREFACTOR, c_def * DEFORMATION_PREFACTOR
    return c_adh, c_def


def texture_friction_scaling(radius_over_spacing, deformation_coefficient,
                             adhesion_coefficient):
    r"""Paper D Eq 6: :math:`\mu = C_{def}(R/\lambda)^{-2/3} + C_{adh}(R/\lambda)^{2/3}`.

    Gives the full two-term coefficient when the coefficients carry their prefactors.

    Parameters
    ----------
    radius_over_spacing : array_like
        R/lambda [-], > 0.
    deformation_coefficient, adhesion_coefficient : array_like
        C_def and C_adh [-], >= 0 (:func:`scaling_coefficients`).

    Returns
    -------
    tuple of numpy.ndarray
        ``(mu, mu_def, mu_adh)``.
    """
    x = check_array(radius_over_spacing, "radius_over_spacing", "")
    c_def = check_array(deformation_coefficient, "deformation_coefficient", "",
                        min_inclusive=True)
    c_adh = check_array(adhesion_coefficient, "adhesion_coefficient", "", min_inclusive=True)
    mu_def = c_def * x ** (-2 / 3)
    mu_adh = c_adh * x ** (2 / 3)
    return mu_def + mu_adh, mu_def, mu_adh


def asperity_contact_radius(tip_radius, spacing, normal_load, apparent_contact_area,
                            reduced_modulus):
    r"""Hertz contact radius of one asperity, Paper D Eq 7 with Eq 2-3 [m].

    :math:`a = (3F_{n,i}R/(4E^*))^{1/3}` with :math:`F_{n,i} = F_n\lambda^2/A_0`.

    Parameters
    ----------
    tip_radius : array_like
        R [m], > 0.
    spacing : array_like
        lambda [m], > 0.
    normal_load : array_like
        F_n [N], >= 0.
    apparent_contact_area : array_like
        A0 [m^2], > 0.
    reduced_modulus : array_like
        E* [Pa], > 0.
    """
    r = check_array(tip_radius, "tip_radius", "m")
    lam = check_array(spacing, "spacing", "m")
    f = check_array(normal_load, "normal_load", "N", min_inclusive=True)
    a0 = check_array(apparent_contact_area, "apparent_contact_area", "m^2")
    e = check_array(reduced_modulus, "reduced_modulus", "Pa")
    return np.cbrt(0.75 * f * lam**2 / a0 * r / e)


def minimum_modulus_for_elastic_contact(radius_over_spacing, normal_load,
                                        apparent_contact_area):
    r"""Paper D Eq 8: :math:`E^*_{min} = \tfrac34 (R/\lambda)^{-2} F_n/A_0` [Pa].

    86 MPa for R/lambda = 0.017, F_n = 2 N and A0 = 60 mm^2 (Paper D Sec 3.1.2).

    Parameters
    ----------
    radius_over_spacing : array_like
        R/lambda [-], > 0.
    normal_load : array_like
        F_n [N], >= 0.
    apparent_contact_area : array_like
        A0 [m^2], > 0.
    """
    x = check_array(radius_over_spacing, "radius_over_spacing", "")
    f = check_array(normal_load, "normal_load", "N", min_inclusive=True)
    a0 = check_array(apparent_contact_area, "apparent_contact_area", "m^2")
    return 0.75 * x**-2.0 * f / a0
