"""JKR adhesive contact of a sphere (Johnson, Kendall and Roberts 1971).

Thesis Ch 2.2.3, Eq 2.23-2.27; Paper C Eq 9-13. A sphere of radius R pressed with load F on an
elastic half-space of reduced modulus E*, with work of adhesion W12, behaves as a Hertz
contact under the *apparent* load F_app (Eq 2.25). All functions are vectorised, in SI, and
let NaN through.
"""

from __future__ import annotations

import math

import numpy as np

from ..units import InputError, check_array, validated
from .hertz import hertz_contact_radius

__all__ = [
    "apparent_load", "fixed_grip_pull_off_force", "jkr_contact_radius",
    "jkr_contact_radius_from_indentation", "jkr_critical_contact_radius", "jkr_indentation",
    "jkr_indentation_from_contact_radius", "jkr_load_from_contact_radius",
    "jkr_load_from_indentation", "jkr_zero_load_contact_radius", "pull_off_force",
    "work_of_adhesion_from_surface_energies",
]

#: Relative tolerance, in units of machine epsilon, at the edges of the JKR branches.
_ULPS = 8.0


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
    return 1.5 * np.pi * w * r      # the constants first: one array operation for a scalar W12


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
    if validated.active():      # checked by the caller: loads finite and above pull-off
        f, fa = normal_load, adhesion_force
        if type(f) is float and type(fa) is float:      # a scalar chain: plain floats
            margin = f + fa
            return f + 2.0 * (fa + math.sqrt(fa * (margin if margin > 0.0 or
                                                   margin != margin else 0.0)))
        f, fa = np.asarray(f, dtype=float), np.asarray(fa, dtype=float)
        return f + 2.0 * (fa + np.sqrt(fa * np.maximum(f + fa, 0.0)))
    f = np.asarray(normal_load, dtype=float)
    fa = check_array(adhesion_force, "adhesion_force", "N", min_inclusive=True)
    if np.any(np.isinf(f)):
        raise InputError("normal_load = inf is out of range: expected a finite load >= "
                         "-adhesion_force N")
    margin = f + fa
    # the exact pull-off load is accepted even when computed another way (a few ulps below)
    below = margin < -_ULPS * np.finfo(float).eps * np.abs(fa)
    if np.any(below):
        value = np.broadcast_to(f, below.shape)[below].flat[0]
        raise InputError(f"normal_load = {value:g} N is out of range: expected >= "
                         f"-adhesion_force (the JKR pull-off load)")
    return f + 2.0 * (fa + np.sqrt(fa * np.maximum(margin, 0.0)))     # F + 2(F_adh + sqrt(..))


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
    return hertz_contact_radius(radius, fapp, e)      # Eq 2.26: Hertz under F_app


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
    return jkr_indentation_from_contact_radius(r, hertz_contact_radius(r, fapp, e), f, fapp)


def jkr_indentation_from_contact_radius(radius, contact_radius, normal_load, apparent_load):
    r"""JKR indentation depth from the contact radius and the loads, Paper C Eq 13 [m].

    .. math:: \delta = \frac{a^2}{3R}\left(1 + 2\frac{F}{F_{app}}\right)

    The step of :func:`jkr_indentation` after the contact radius, for a contact radius found
    another way: on a constant modulus (Eq 2.26) or on a power-law modulus under the apparent
    load (Eq 2.27, Paper C Eq 23). F/F_app is taken as 1 where F_app = 0 (no load, no adhesion:
    a = 0 and delta = 0).

    Parameters
    ----------
    radius : array_like
        Radius of curvature R [m], > 0.
    contact_radius : array_like
        Contact radius a [m], >= 0.
    normal_load : array_like
        Applied normal load F [N], >= -pull-off force.
    apparent_load : array_like
        JKR apparent load F_app at that load (Eq 2.25) [N], >= 0.
    """
    r = check_array(radius, "radius", "m")
    a = check_array(contact_radius, "contact_radius", "m", min_inclusive=True)
    fapp = check_array(apparent_load, "apparent_load", "N", min_inclusive=True)
    if type(fapp) is float and type(normal_load) is float:   # plain floats (validated)
        ratio = 1.0 if fapp == 0.0 else normal_load / fapp
        return a * a / r * (1.0 / 3.0 + 2.0 / 3.0 * ratio)
    f = np.asarray(normal_load, dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        ratio = f / fapp
    if np.ndim(fapp) == 0 or (np.size(fapp) and np.fmin.reduce(fapp, axis=None) == 0):
        unloaded = fapp == 0
        if unloaded.any():
            ratio = np.where(unloaded, 1.0, ratio)
    # a^2/(3R) (1 + 2 F/F_app), the constants folded: five array operations, not six
    return a * a / r * (1.0 / 3.0 + 2.0 / 3.0 * ratio)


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


def jkr_critical_contact_radius(radius, reduced_modulus, work_of_adhesion):
    r"""Contact radius at the load-controlled pull-off, where dF/da = 0 (Johnson, Kendall and
    Roberts 1971; the minimum of the inverse of Eq 2.26) [m].

    .. math:: a_c = \left(\frac{9\pi W_{12} R^2}{8E^*}\right)^{1/3} = (1/4)^{1/3}\,a_0,
        \qquad F(a_c) = -\tfrac{3}{2}\pi R W_{12}

    Radii below it lie on the branch that is unstable under load control (stable only under
    displacement control, down to :func:`fixed_grip_pull_off_force`).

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
    return np.cbrt(9.0 * np.pi * w * r**2 / (8.0 * e))


def jkr_load_from_contact_radius(radius, contact_radius, reduced_modulus, work_of_adhesion,
                                 *, branch: str = "load-controlled"):
    r"""Applied load that gives a JKR contact radius (inverse of Eq 2.26) [N].

    .. math:: F = \frac{4E^*a^3}{3R} - \sqrt{8\pi W_{12} E^* a^3}

    Under load control only radii at or above :func:`jkr_critical_contact_radius` are stable
    (every load above the pull-off load -3/2 pi R W12 has one); a smaller radius is refused
    with ``branch="load-controlled"`` (the default) instead of being mapped to a load it would
    jump away from. ``branch="displacement-controlled"`` accepts the whole curve (a radius down
    to the fixed-grip pull-off and below).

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
    branch : {"load-controlled", "displacement-controlled"}
        Which equilibria are accepted (see above).
    """
    r = check_array(radius, "radius", "m")
    a = check_array(contact_radius, "contact_radius", "m", min_inclusive=True)
    e = check_array(reduced_modulus, "reduced_modulus", "Pa")
    w = check_array(work_of_adhesion, "work_of_adhesion", "N/m", min_inclusive=True)
    if branch not in ("load-controlled", "displacement-controlled"):
        raise InputError(f"branch = {branch!r} is unknown: expected 'load-controlled' or "
                         "'displacement-controlled'")
    if branch == "load-controlled":
        a_c = jkr_critical_contact_radius(r, e, w)
        unstable = a < a_c * (1.0 - _ULPS * np.finfo(float).eps)
        if np.any(unstable):
            value = np.broadcast_to(a, unstable.shape)[unstable].flat[0]
            limit = np.broadcast_to(a_c, unstable.shape)[unstable].flat[0]
            raise InputError(f"contact_radius = {value:g} m is on the JKR branch that is "
                             f"unstable under load control: expected >= {limit:g} m "
                             "(9 pi W12 R^2 / (8 E*))^(1/3); use branch='displacement-"
                             "controlled' for the fixed-grip curve")
    return 4.0 * e * a**3 / (3.0 * r) - np.sqrt(8.0 * np.pi * w * e * a**3)


def fixed_grip_pull_off_force(radius, work_of_adhesion):
    r"""Pull-off force under displacement control (fixed grips), :math:`\tfrac{5}{6}\pi R W_{12}`
    (Johnson, Kendall and Roberts 1971; Paper C Eq 13 at its minimum indentation) [N].

    The contact separates where d(delta)/da = 0, at :math:`a = (\pi W_{12} R^2/(8E^*))^{1/3}`,
    under the tensile load -5/6 pi R W12, after passing stably through the load-controlled
    pull-off load -3/2 pi R W12 of Eq 2.23.

    Parameters
    ----------
    radius : array_like
        Radius of curvature [m], > 0.
    work_of_adhesion : array_like
        W12 [N/m], >= 0.
    """
    r = check_array(radius, "radius", "m")
    w = check_array(work_of_adhesion, "work_of_adhesion", "N/m", min_inclusive=True)
    return 5.0 / 6.0 * np.pi * r * w


def jkr_contact_radius_from_indentation(radius, indentation, reduced_modulus,
                                        work_of_adhesion):
    r"""JKR contact radius at a given indentation (displacement control), from Paper C Eq 13
    with Eq 2.26 [m].

    .. math:: \delta = \frac{a^2}{R} - \sqrt{\frac{2\pi W_{12} a}{E^*}}

    With :math:`s = \sqrt a` and :math:`c = \sqrt{2\pi W_{12}/E^*}` this is the quartic
    :math:`s^4/R - c s - \delta = 0`, convex in s; the root on the branch stable under fixed
    grips (s at or above the minimum of delta, :math:`s_m = (cR/4)^{1/3}`) is found by Newton's
    method from a start above the root, which converges monotonically. Indentations below the
    minimum, :math:`\delta_m = -\tfrac{3}{4} c\, s_m`, have no contact and raise. With
    W12 = 0 it is Hertz, :math:`a = \sqrt{\delta R}`.

    Parameters
    ----------
    radius : array_like
        Radius of curvature [m], > 0.
    indentation : array_like
        Indentation delta [m]; negative (tensile) values down to the fixed-grip pull-off.
    reduced_modulus : array_like
        Reduced modulus E* [Pa], > 0.
    work_of_adhesion : array_like
        W12 [N/m], >= 0.
    """
    r = check_array(radius, "radius", "m")
    d = np.asarray(indentation, dtype=float)
    e = check_array(reduced_modulus, "reduced_modulus", "Pa")
    w = check_array(work_of_adhesion, "work_of_adhesion", "N/m", min_inclusive=True)
    if np.any(np.isinf(d)):
        raise InputError("indentation = inf is out of range: expected a finite indentation")
    c = np.sqrt(2.0 * np.pi * w / e)
    s_min = np.cbrt(c * r / 4.0)
    d_min = -0.75 * c * s_min
    below = d < d_min * (1.0 + _ULPS * np.finfo(float).eps)
    if np.any(below):
        value = np.broadcast_to(d, below.shape)[below].flat[0]
        limit = np.broadcast_to(d_min, below.shape)[below].flat[0]
        raise InputError(f"indentation = {value:g} m is out of range: expected >= {limit:g} m "
                         "(the fixed-grip JKR pull-off, -3/4 c (cR/4)^(1/3), c = "
                         "sqrt(2 pi W12/E*))")
    # start above the root: (R d+)^(1/4) + (cR)^(1/3) makes s^4/R - c s - d >= 0
    s = np.sqrt(np.sqrt(r * np.maximum(d, 0.0))) + np.cbrt(c * r)
    s = np.broadcast_to(s, np.broadcast_shapes(s.shape, d.shape, c.shape)).copy()
    for _ in range(100):
        f = s**4 / r - c * s - d
        slope = 4.0 * s**3 / r - c
        step = np.where(slope > 0, f / np.where(slope > 0, slope, 1.0), 0.0)
        s = np.maximum(s - step, s_min)
        if not np.any(np.abs(step) > 1e-15 * s):
            break
    return s**2


def jkr_load_from_indentation(radius, indentation, reduced_modulus, work_of_adhesion):
    r"""Applied load at a given indentation under displacement control (Paper C Eq 13 and the
    inverse of Eq 2.26) [N]. At the smallest indentation with contact it is the fixed-grip
    pull-off -5/6 pi R W12; on the way there it passes the most tensile load, -3/2 pi R W12.

    Parameters
    ----------
    radius : array_like
        Radius of curvature [m], > 0.
    indentation : array_like
        Indentation delta [m], >= the fixed-grip pull-off indentation.
    reduced_modulus : array_like
        Reduced modulus E* [Pa], > 0.
    work_of_adhesion : array_like
        W12 [N/m], >= 0.
    """
    a = jkr_contact_radius_from_indentation(radius, indentation, reduced_modulus,
                                            work_of_adhesion)
    return jkr_load_from_contact_radius(radius, a, reduced_modulus, work_of_adhesion,
                                        branch="displacement-controlled")
