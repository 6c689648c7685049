"""Hertz contact of a sphere on an elastic half-space.

Thesis (van Kuilenburg, *A mechanistic approach to tactile friction*) Ch 2.1, Eq 2.5-2.7 and
Eq 2.15; the same relations are Paper B Eq 4-6 and Paper C Eq 4-6. All inputs and outputs in
SI; every function broadcasts over numpy arrays and lets NaN through.
"""

from __future__ import annotations

import numpy as np

from ..units import check_array

__all__ = [
    "hertz_contact_radius", "hertz_indentation", "hertz_indentation_from_contact_radius",
    "hertz_load_from_contact_radius",
    "hertz_load_from_indentation", "hertz_max_pressure", "hertz_mean_pressure",
    "hertz_pressure", "reduced_modulus",
]


def reduced_modulus(modulus_1, poisson_1, modulus_2=np.inf, poisson_2=0.0):
    r"""Reduced (contact) modulus of two elastic bodies, Eq 2.7 (Paper B Eq 6, Paper C Eq 6).

    .. math:: \frac{1}{E^*} = \frac{1-\nu_1^2}{E_1} + \frac{1-\nu_2^2}{E_2}

    Parameters
    ----------
    modulus_1 : array_like
        Young's modulus of body 1 [Pa], > 0.
    poisson_1 : array_like
        Poisson's ratio of body 1 [-], in (-1, 0.5].
    modulus_2 : array_like, optional
        Young's modulus of body 2 [Pa]; ``inf`` (default) for a rigid counterbody, which gives
        the thesis's :math:`E^* \approx E_{skin}/(1-\nu_{skin}^2)`.
    poisson_2 : array_like, optional
        Poisson's ratio of body 2 [-].

    Returns
    -------
    numpy.ndarray
        Reduced modulus E* [Pa].
    """
    e1 = check_array(modulus_1, "modulus_1", "Pa")
    e2 = np.asarray(modulus_2, dtype=float)
    check_array(np.where(np.isposinf(e2), 1.0, e2), "modulus_2", "Pa")
    n1 = check_array(poisson_1, "poisson_1", "", minimum=-1.0, maximum=0.5)
    n2 = check_array(poisson_2, "poisson_2", "", minimum=-1.0, maximum=0.5)
    with np.errstate(divide="ignore"):
        compliance = (1.0 - n1**2) / e1 + np.where(np.isinf(e2), 0.0, (1.0 - n2**2) / e2)
    return 1.0 / compliance


def hertz_contact_radius(radius, normal_load, reduced_modulus):
    r"""Hertz contact radius, Eq 2.5: :math:`a_H = (3RF/(4E^*))^{1/3}` [m].

    Parameters
    ----------
    radius : array_like
        Radius of curvature of the sphere [m], > 0.
    normal_load : array_like
        Normal load [N], >= 0.
    reduced_modulus : array_like
        Reduced modulus E* [Pa], > 0.
    """
    r = check_array(radius, "radius", "m")
    f = check_array(normal_load, "normal_load", "N", min_inclusive=True)
    e = check_array(reduced_modulus, "reduced_modulus", "Pa")
    return np.cbrt(0.75 * r * f / e)


def hertz_indentation(radius, normal_load, reduced_modulus):
    r"""Hertz indentation depth, Eq 2.6: :math:`\delta_H = (9F^2/(16 R E^{*2}))^{1/3}` [m].

    Parameters
    ----------
    radius : array_like
        Radius of curvature [m], > 0.
    normal_load : array_like
        Normal load [N], >= 0.
    reduced_modulus : array_like
        Reduced modulus E* [Pa], > 0.
    """
    r = check_array(radius, "radius", "m")
    f = check_array(normal_load, "normal_load", "N", min_inclusive=True)
    e = check_array(reduced_modulus, "reduced_modulus", "Pa")
    return np.cbrt(9.0 * f**2 / (16.0 * r * e**2))


def hertz_indentation_from_contact_radius(radius, contact_radius):
    r"""Hertz indentation depth from the contact radius, :math:`\delta_H = a^2/R` [m].

    Eq 2.5 and 2.6 combined; it holds whatever the modulus, so also for a power-law modulus
    (Eq 2.12), where the Hertz relation holds at the contact radius reached.

    Parameters
    ----------
    radius : array_like
        Radius of curvature R [m], > 0.
    contact_radius : array_like
        Contact radius a [m], >= 0.
    """
    r = check_array(radius, "radius", "m")
    a = check_array(contact_radius, "contact_radius", "m", min_inclusive=True)
    return a**2 / r


def hertz_load_from_contact_radius(radius, contact_radius, reduced_modulus):
    r"""Inverse of Eq 2.5: :math:`F = 4E^* a^3/(3R)` [N].

    Parameters
    ----------
    radius : array_like
        Radius of curvature [m], > 0.
    contact_radius : array_like
        Contact radius a [m], >= 0.
    reduced_modulus : array_like
        Reduced modulus E* [Pa], > 0.
    """
    r = check_array(radius, "radius", "m")
    a = check_array(contact_radius, "contact_radius", "m", min_inclusive=True)
    e = check_array(reduced_modulus, "reduced_modulus", "Pa")
    return 4.0 * e * a**3 / (3.0 * r)


def hertz_load_from_indentation(radius, indentation, reduced_modulus):
    r"""Inverse of Eq 2.6: :math:`F = \tfrac{4}{3} E^* R^{1/2} \delta^{3/2}` [N].

    Parameters
    ----------
    radius : array_like
        Radius of curvature [m], > 0.
    indentation : array_like
        Indentation depth [m], >= 0.
    reduced_modulus : array_like
        Reduced modulus E* [Pa], > 0.
    """
    r = check_array(radius, "radius", "m")
    d = check_array(indentation, "indentation", "m", min_inclusive=True)
    e = check_array(reduced_modulus, "reduced_modulus", "Pa")
    return 4.0 / 3.0 * e * np.sqrt(r) * d**1.5


def hertz_mean_pressure(normal_load, contact_radius):
    r"""Mean contact pressure :math:`p_m = F/(\pi a^2)` [Pa] (Eq 2.15 with :math:`A_0=\pi a^2`).

    Parameters
    ----------
    normal_load : array_like
        Normal load [N], >= 0.
    contact_radius : array_like
        Contact radius [m], > 0.
    """
    f = check_array(normal_load, "normal_load", "N", min_inclusive=True)
    a = check_array(contact_radius, "contact_radius", "m")
    return f / (np.pi * a**2)


def hertz_max_pressure(normal_load, contact_radius):
    r"""Maximum (central) Hertz pressure :math:`p_0 = \tfrac{3}{2} F/(\pi a^2)` [Pa], Eq 2.15 at r=0.

    Parameters
    ----------
    normal_load : array_like
        Normal load [N], >= 0.
    contact_radius : array_like
        Contact radius [m], > 0.
    """
    return 1.5 * hertz_mean_pressure(normal_load, contact_radius)


def hertz_pressure(r, normal_load, contact_radius):
    r"""Hertz pressure profile, Eq 2.15: :math:`p(r) = \tfrac{3}{2}\tfrac{F}{A_0}\sqrt{1-r^2/a_0^2}` [Pa].

    Zero outside the contact (``r > contact_radius``).

    Parameters
    ----------
    r : array_like
        Radial position [m], >= 0.
    normal_load : array_like
        Normal load F [N], >= 0.
    contact_radius : array_like
        Contact radius a_0 [m], > 0.
    """
    rr = check_array(r, "r", "m", min_inclusive=True)
    p0 = hertz_max_pressure(normal_load, contact_radius)
    a = np.asarray(contact_radius, dtype=float)
    s = 1.0 - (rr / a) ** 2
    return p0 * np.sqrt(np.clip(s, 0.0, None))
