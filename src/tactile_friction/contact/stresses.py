"""Surface stresses of a sliding sphere and contact stiffness (Paper A).

Hamilton's maximum surface tensile stress and von Mises stress under a sliding Hertz contact
(Paper A Eq 7-8), the reduced contact stiffness and finger displacement (Paper A Eq 2-4) and
the loading rate of a sliding sphere (Paper A Eq 14). Vectorised, SI, NaN passes through.
The flash temperature of Paper A Eq 5-6 is not implemented: Eq 6 is dimensionally
inconsistent as printed (see docs/errata.md).
"""

from __future__ import annotations

import numpy as np

from ..units import check_array

__all__ = ["contact_stiffness", "finger_displacement", "loading_rate",
           "max_surface_tensile_stress", "max_von_mises_stress"]


def _p0(normal_load, contact_radius):
    f = check_array(normal_load, "normal_load", "N", min_inclusive=True)
    a = check_array(contact_radius, "contact_radius", "m")
    return 1.5 * f / (np.pi * a**2)


def max_surface_tensile_stress(normal_load, contact_radius, friction_coefficient, poisson=0.49):
    r"""Maximum tensile surface stress behind a sliding sphere, Paper A Eq 7 (Hamilton) [Pa].

    .. math:: \sigma_x = \frac{3}{2}\frac{F}{\pi a^2}\left(\frac{1-2\nu}{3}
              + \frac{4+\nu}{8}\pi\mu\right)

    With nu = 0.49 this is :math:`\sigma_x/p_0 \approx 1.76\mu` (Paper A).

    Parameters
    ----------
    normal_load : array_like
        Normal load F [N], >= 0.
    contact_radius : array_like
        Contact radius a [m], > 0.
    friction_coefficient : array_like
        Coefficient of friction mu [-], >= 0.
    poisson : array_like, optional
        Poisson's ratio of the skin [-]; 0.49 as in Paper A.
    """
    mu = check_array(friction_coefficient, "friction_coefficient", "", min_inclusive=True)
    nu = check_array(poisson, "poisson", "", minimum=-1.0, maximum=0.5)
    return _p0(normal_load, contact_radius) * ((1 - 2 * nu) / 3 + (4 + nu) / 8 * np.pi * mu)


def max_von_mises_stress(normal_load, contact_radius, friction_coefficient, poisson=0.49):
    r"""Maximum von Mises stress at the surface of a sliding sphere, Paper A Eq 8 [Pa].

    .. math:: \tau_{vM} = \frac{3}{2}\frac{F}{\pi a^2}\left(\frac{(1-2\nu)^2}{9}
              + \frac{(1-2\nu)(2-\nu)}{12}\pi\mu + \frac{16-4\nu+7\nu^2}{192}\pi^2\mu^2\right)^{1/2}

    With nu = 0.49, :math:`\tau_{vM}/p_0 \approx 0.9\mu` (Paper A).

    Parameters
    ----------
    normal_load : array_like
        Normal load F [N], >= 0.
    contact_radius : array_like
        Contact radius a [m], > 0.
    friction_coefficient : array_like
        Coefficient of friction mu [-], >= 0.
    poisson : array_like, optional
        Poisson's ratio [-]; 0.49 as in Paper A.
    """
    mu = check_array(friction_coefficient, "friction_coefficient", "", min_inclusive=True)
    nu = check_array(poisson, "poisson", "", minimum=-1.0, maximum=0.5)
    inner = ((1 - 2 * nu) ** 2 / 9 + (1 - 2 * nu) * (2 - nu) / 12 * np.pi * mu
             + (16 - 4 * nu + 7 * nu**2) / 192 * np.pi**2 * mu**2)
    return _p0(normal_load, contact_radius) * np.sqrt(inner)


def contact_stiffness(contact_radius, reduced_modulus):
    r"""Reduced contact stiffness, Paper A Eq 3: :math:`k^* = 2aE^*` [N/m].

    Parameters
    ----------
    contact_radius : array_like
        Contact radius a [m], > 0.
    reduced_modulus : array_like
        Reduced modulus E* [Pa], > 0.
    """
    a = check_array(contact_radius, "contact_radius", "m")
    e = check_array(reduced_modulus, "reduced_modulus", "Pa")
    return 2.0 * a * e


def finger_displacement(normal_load, contact_radius, reduced_modulus):
    r"""Finger displacement under load, Paper A Eq 2: :math:`d_{finger} = F/k^*` [m].

    By Paper A Eq 4 this displacement is the sum of the surface and skin deformations,
    :math:`d_{finger} = \delta_{surf} + \delta_{skin}`, with ``reduced_modulus`` combining both
    bodies (Eq 2.7).

    Parameters
    ----------
    normal_load : array_like
        Normal load F [N], >= 0.
    contact_radius : array_like
        Contact radius a [m], > 0.
    reduced_modulus : array_like
        Reduced modulus E* [Pa], > 0.
    """
    f = check_array(normal_load, "normal_load", "N", min_inclusive=True)
    return f / contact_stiffness(contact_radius, reduced_modulus)


def loading_rate(contact_radius, radius, sliding_velocity):
    r"""Loading-unloading rate of a sliding sphere, Paper A Eq 14: :math:`v_z = v\,a/R` [m/s].

    Parameters
    ----------
    contact_radius : array_like
        Contact radius a [m], > 0.
    radius : array_like
        Sphere radius R [m], > 0.
    sliding_velocity : array_like
        Sliding velocity v [m/s], >= 0.
    """
    a = check_array(contact_radius, "contact_radius", "m")
    r = check_array(radius, "radius", "m")
    v = check_array(sliding_velocity, "sliding_velocity", "m/s", min_inclusive=True)
    return v * a / r
