"""JKR adhesive contact of a sphere (Johnson, Kendall and Roberts 1971).

Thesis Ch 2.2.3, Eq 2.23-2.27; Paper C Eq 9-13. A sphere of radius R pressed with load F on an
elastic half-space of reduced modulus E*, with work of adhesion W12, behaves as a Hertz
contact under the *apparent* load F_app (Eq 2.25). All functions are vectorised, in SI, and
let NaN through.
"""

from __future__ import annotations

import numpy as np

from ..units import InputError, check_array

__all__ = [
    "apparent_load", "jkr_contact_radius", "jkr_indentation", "jkr_load_from_contact_radius",
    "jkr_zero_load_contact_radius", "pull_off_force", "work_of_adhesion_from_surface_energies",
]


def pull_off_force(radius, work_of_adhesion):
    r"""JKR pull-off (adhesion) force, Eq 2.23 / Paper C Eq 9: :math:`F_{adh} = \tfrac{3}{2}\pi R W_{12}` [N].

    Parameters
    ----------
    radius : array_like
        Radius of curvature of the sphere or asperity tip [m], > 0.
    work_of_adhesion : array_like
        Work of adhesion W12 [N/m], >= 0.
    """
    r = check_array(radius, "radius", "m")
    w = check_array(work_of_adhesion, "work_of_adhesion", "N/m", min_inclusive=True)
    return 1.5 * np.pi * r * w


def work_of_adhesion_from_surface_energies(surface_energy_1, surface_energy_2):
    r"""Work of adhesion from surface free energies, Eq 2.24 / Paper C Eq 10 [N/m].

    .. math:: W_{12} \approx 2\sqrt{\gamma_1\gamma_2}

    Parameters
    ----------
    surface_energy_1, surface_energy_2 : array_like
        Surface free energies gamma_1, gamma_2 [N/m], >= 0.
    """
    g1 = check_array(surface_energy_1, "surface_energy_1", "N/m", min_inclusive=True)
    g2 = check_array(surface_energy_2, "surface_energy_2", "N/m", min_inclusive=True)
    return 2.0 * np.sqrt(g1 * g2)


def apparent_load(normal_load, adhesion_force):
    r"""JKR apparent normal load, Eq 2.25 / Paper C Eq 11 [N].

    .. math:: F_{app} = F + 2F_{adh} + 2\sqrt{F_{adh}(F + F_{adh})}

    Parameters
    ----------
    normal_load : array_like
        Externally applied load F [N]; tensile loads down to the pull-off load
        ``-adhesion_force`` are allowed.
    adhesion_force : array_like
        Pull-off force F_adh from :func:`pull_off_force` [N], >= 0.
    """
    f = np.asarray(normal_load, dtype=float)
    fa = check_array(adhesion_force, "adhesion_force", "N", min_inclusive=True)
    if np.any(np.isinf(f)):
        raise InputError("normal_load = inf is out of range: expected a finite load >= "
                         "-adhesion_force N")
    below = f + fa < 0
    if np.any(below):
        value = np.broadcast_to(f, below.shape)[below].flat[0]
        raise InputError(f"normal_load = {value:g} N is out of range: expected >= "
                         f"-adhesion_force (the JKR pull-off load)")
    return f + 2.0 * fa + 2.0 * np.sqrt(fa * (f + fa))


def jkr_contact_radius(radius, normal_load, reduced_modulus, work_of_adhesion):
    r"""JKR contact radius, Eq 2.26 / Paper C Eq 12: :math:`a = (3RF_{app}/(4E^*))^{1/3}` [m].

    Reduces to Hertz (Eq 2.5) for ``work_of_adhesion = 0`` and gives Eq 2.27,
    :math:`a_{JKR}/a_H = (F_{app}/F)^{1/3}`.

    Parameters
    ----------
    radius : array_like
        Radius of curvature [m], > 0.
    normal_load : array_like
        Applied normal load [N], >= -pull-off force.
    reduced_modulus : array_like
        Reduced modulus E* [Pa], > 0.
    work_of_adhesion : array_like
        W12 [N/m], >= 0.
    """
    e = check_array(reduced_modulus, "reduced_modulus", "Pa")
    fapp = apparent_load(normal_load, pull_off_force(radius, work_of_adhesion))
    return np.cbrt(0.75 * np.asarray(radius, dtype=float) * fapp / e)


def jkr_indentation(radius, normal_load, reduced_modulus, work_of_adhesion):
    r"""JKR indentation depth, Paper C Eq 13 [m].

    .. math:: \delta = \frac{a^2}{3R}\left(1 + 2\frac{F}{F_{app}}\right)

    equal to the classical :math:`\delta = a^2/R - \sqrt{2\pi W_{12} a/E^*}`; Hertz
    (:math:`\delta = a^2/R`, Eq 2.6) when ``work_of_adhesion = 0``.

    Parameters
    ----------
    radius : array_like
        Radius of curvature [m], > 0.
    normal_load : array_like
        Applied normal load [N], >= -pull-off force.
    reduced_modulus : array_like
        Reduced modulus E* [Pa], > 0.
    work_of_adhesion : array_like
        W12 [N/m], >= 0.
    """
    r = check_array(radius, "radius", "m")
    e = check_array(reduced_modulus, "reduced_modulus", "Pa")
    f = np.asarray(normal_load, dtype=float)
    fapp = apparent_load(f, pull_off_force(r, work_of_adhesion))
    a = np.cbrt(0.75 * r * fapp / e)
    with np.errstate(invalid="ignore", divide="ignore"):
        ratio = np.where(fapp > 0, f / np.where(fapp > 0, fapp, 1.0), 1.0)
    return a**2 / (3.0 * r) * (1.0 + 2.0 * ratio)


def jkr_zero_load_contact_radius(radius, reduced_modulus, work_of_adhesion):
    r"""JKR contact radius at zero applied load [m].

    From Eq 2.25-2.26 with F = 0: :math:`F_{app} = 4F_{adh} = 6\pi R W_{12}`, so
    :math:`a_0 = (9\pi R^2 W_{12}/(2E^*))^{1/3}`.

    Parameters
    ----------
    radius : array_like
        Radius of curvature [m], > 0.
    reduced_modulus : array_like
        Reduced modulus E* [Pa], > 0.
    work_of_adhesion : array_like
        W12 [N/m], >= 0.
    """
    r = check_array(radius, "radius", "m")
    e = check_array(reduced_modulus, "reduced_modulus", "Pa")
    w = check_array(work_of_adhesion, "work_of_adhesion", "N/m", min_inclusive=True)
    return np.cbrt(4.5 * np.pi * r**2 * w / e)


def jkr_load_from_contact_radius(radius, contact_radius, reduced_modulus, work_of_adhesion):
    r"""Applied load that gives a JKR contact radius (inverse of Eq 2.26) [N].

    .. math:: F = \frac{4E^*a^3}{3R} - \sqrt{8\pi W_{12} E^* a^3}

    Parameters
    ----------
    radius : array_like
        Radius of curvature [m], > 0.
    contact_radius : array_like
        Contact radius a [m], >= 0.
    reduced_modulus : array_like
        Reduced modulus E* [Pa], > 0.
    work_of_adhesion : array_like
        W12 [N/m], >= 0.
    """
    r = check_array(radius, "radius", "m")
    a = check_array(contact_radius, "contact_radius", "m", min_inclusive=True)
    e = check_array(reduced_modulus, "reduced_modulus", "Pa")
    w = check_array(work_of_adhesion, "work_of_adhesion", "N/m", min_inclusive=True)
    return 4.0 * e * a**3 / (3.0 * r) - np.sqrt(8.0 * np.pi * w * e * a**3)
