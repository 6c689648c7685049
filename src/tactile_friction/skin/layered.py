r"""Effective elastic modulus of layered skin as a function of contact length scale.

Thesis Ch 2.2.1, Eq 2.9-2.10 (Paper B Eq 11-12): the extended Bec model,

.. math::
    \frac{1}{E^*_{eff}} = 2\sum_{i=1}^{n-1}\frac{t_i}{f_i(a)\pi a E_i^*} + \frac{1}{f_n(a)E_n^*}

with :math:`f_1 = 1 + 2t_1/(\pi a)`,
:math:`f_i = (1 + \tfrac{2}{\pi a}\sum_{j<i}t_j)(1 + \tfrac{2}{\pi a}\sum_{j\le i}t_j)` and
:math:`f_n = 1 + \tfrac{2}{\pi a}\sum_{j<n}t_j`.

Implementation note. Writing :math:`s_k = \tfrac{2}{\pi}\sum_{j\le k}t_j` and
:math:`w_k = a/(a+s_k)` (:math:`w_0 = 1`), each term of Eq 2.9 is exactly
:math:`(w_{i-1}-w_i)/E_i^*` and the substrate term is :math:`w_{n-1}/E_n^*`, so

.. math:: \frac{1}{E^*_{eff}} = \sum_{i=1}^{n-1}\frac{w_{i-1}-w_i}{E_i^*} + \frac{w_{n-1}}{E_n^*}

a weighted mean of the layer compliances with weights summing to one. This is algebraically
identical to the printed equation (the test suite checks it against a literal transcription)
and makes three properties evident: identical layers give the homogeneous modulus,
:math:`E_{eff}\to E_1` as :math:`a\to 0`, :math:`E_{eff}\to E_n` as :math:`a\to\infty`, and
:math:`\min E_i \le E_{eff} \le \max E_i`. The same weights give the local exponent
d ln E / d ln a analytically (:math:`a\,dw_k/da = w_k(1-w_k)`), which bounds it to [-1, 1]
and lets the contact solve (Paper B Fig 8) use a safeguarded Newton iteration.
"""

from __future__ import annotations

import numpy as np

from ..units import InputError, check_array

__all__ = ["layered_contact", "layered_effective_modulus", "layered_local_exponent"]


def _layers(thicknesses, moduli, substrate_modulus):
    t = np.atleast_1d(check_array(thicknesses, "thicknesses", "m", allow_nan=False))
    e = np.atleast_1d(check_array(moduli, "moduli", "Pa", allow_nan=False))
    en = check_array(substrate_modulus, "substrate_modulus", "Pa", allow_nan=False)
    if t.ndim != 1 or e.shape != t.shape:
        raise InputError(f"thicknesses and moduli must be 1-D and of equal length "
                         f"(got {t.shape} and {e.shape})")
    if en.ndim != 0:
        raise InputError("substrate_modulus must be a single value [Pa]")
    s = 2.0 / np.pi * np.cumsum(t)                       # s_k, k = 1 .. n-1
    c = np.concatenate([1.0 / e, [1.0 / float(en)]])     # compliances c_1 .. c_n
    return s, c[0], np.diff(c)                           # 1/E = c_1 + sum_k w_k (c_{k+1}-c_k)


def _compliance_and_slope(a, s, c1, dc):
    """Return 1/E_eff and d(1/E_eff)/d ln a for length scales ``a`` (any shape)."""
    a = a[..., None]
    w = a / (a + s)
    inv = c1 + np.sum(w * dc, axis=-1)
    slope = np.sum(w * (1.0 - w) * dc, axis=-1)
    return inv, slope


def layered_effective_modulus(length_scale, thicknesses, moduli, substrate_modulus):
    r"""Effective reduced modulus of a layered half-space, Eq 2.9-2.10 (Paper B Eq 11-12) [Pa].

    Parameters
    ----------
    length_scale : array_like
        Contact length scale a (contact radius) [m], > 0.
    thicknesses : array_like, shape (n-1,)
        Thickness t_i of each layer from the surface down [m], > 0.
    moduli : array_like, shape (n-1,)
        Reduced modulus E*_i of each layer [Pa], > 0.
    substrate_modulus : float
        Reduced modulus E*_n of the half-space below the layers [Pa], > 0.

    Returns
    -------
    numpy.ndarray
        E*_eff(a) [Pa], shaped like ``length_scale``.
    """
    a = check_array(length_scale, "length_scale", "m")
    s, c1, dc = _layers(thicknesses, moduli, substrate_modulus)
    inv, _ = _compliance_and_slope(a, s, c1, dc)
    return 1.0 / inv


def layered_local_exponent(length_scale, thicknesses, moduli, substrate_modulus):
    r"""Local power-law exponent :math:`x(a) = d\ln E^*_{eff}/d\ln a` of Eq 2.9 [-].

    The exponent of the local power law :math:`E^* = C a^x` that touches the layered curve at
    ``length_scale`` (Fig 2.3: about 0.47 at the macro scale, -0.64 at the meso scale and
    -0.96 at the micro scale). Computed analytically; always within [-1, 1].

    Parameters
    ----------
    length_scale : array_like
        Contact length scale a [m], > 0.
    thicknesses, moduli, substrate_modulus
        As for :func:`layered_effective_modulus`.
    """
    a = check_array(length_scale, "length_scale", "m")
    s, c1, dc = _layers(thicknesses, moduli, substrate_modulus)
    inv, slope = _compliance_and_slope(a, s, c1, dc)
    return -slope / inv


def layered_contact(radius, normal_load, thicknesses, moduli, substrate_modulus, *,
                    rtol: float = 1e-12, max_iter: int = 100):
    r"""Hertz contact of a sphere on layered skin with :math:`E^* = E^*_{eff}(a)` (Paper B Fig 8).

    Solves :math:`a^3 E^*_{eff}(a) = \tfrac{3}{4}RF` (Eq 2.5 with the scale-dependent modulus of
    Eq 2.9) for the contact radius, then :math:`\delta = a^2/R` (Eq 2.6 with the same modulus,
    equivalently Paper B Eq 8). Paper B describes a fixed-point iteration; here the same fixed
    point is found by Newton's method in ln a, safeguarded by the bracket
    :math:`a \in [(3RF/4E_{max})^{1/3}, (3RF/4E_{min})^{1/3}]` that follows from
    :math:`\min E_i \le E^*_{eff} \le \max E_i`. The root is unique because
    d ln(a^3 E)/d ln a = 3 + x(a) >= 2.

    Parameters
    ----------
    radius : array_like
        Sphere (probe, indenter or asperity) radius R [m], > 0.
    normal_load : array_like
        Normal load F [N], >= 0 (F = 0 gives a = 0).
    thicknesses, moduli, substrate_modulus
        As for :func:`layered_effective_modulus`.
    rtol : float
        Convergence tolerance on ln a.
    max_iter : int
        Iteration limit; points that do not converge raise :class:`InputError`.

    Returns
    -------
    contact_radius, indentation, effective_modulus : numpy.ndarray
        a [m], delta [m] and E*_eff(a) [Pa], broadcast over ``radius`` and ``normal_load``.
    """
    r = check_array(radius, "radius", "m")
    f = check_array(normal_load, "normal_load", "N", min_inclusive=True)
    s, c1, dc = _layers(thicknesses, moduli, substrate_modulus)
    shape = np.broadcast_shapes(r.shape, f.shape)
    r = np.broadcast_to(r, shape).ravel()
    f = np.broadcast_to(f, shape).ravel()
    compliances = np.concatenate([[c1], c1 + np.cumsum(dc)])
    target = np.log(0.75 * r * f, where=f > 0, out=np.full(r.shape, np.nan))
    lo = (target + np.log(compliances.min())) / 3.0     # ln a with E = E_max
    hi = (target + np.log(compliances.max())) / 3.0     # ln a with E = E_min
    u = 0.5 * (lo + hi)
    active = np.isfinite(u)
    for _ in range(max_iter):
        if not active.any():
            break
        ua = u[active]
        inv, slope = _compliance_and_slope(np.exp(ua), s, c1, dc)
        h = 3.0 * ua - np.log(inv) - target[active]
        dh = 3.0 - slope / inv
        lo_a, hi_a = lo[active], hi[active]
        lo_a = np.where(h < 0, ua, lo_a)
        hi_a = np.where(h > 0, ua, hi_a)
        step = ua - h / dh
        outside = (step <= lo_a) | (step >= hi_a)
        new = np.where(outside, 0.5 * (lo_a + hi_a), step)
        lo[active], hi[active], u[active] = lo_a, hi_a, new
        done = np.abs(new - ua) <= rtol * np.maximum(1.0, np.abs(ua))
        idx = np.flatnonzero(active)
        active[idx[done]] = False
    if active.any():
        raise InputError("layered contact solve did not converge for "
                         f"{int(active.sum())} point(s); check the layer parameters")
    a = np.where(f > 0, np.exp(u), np.where(np.isnan(f) | np.isnan(r), np.nan, 0.0))
    a_safe = np.where(a > 0, a, np.nan)
    inv, _ = _compliance_and_slope(a_safe, s, c1, dc)
    modulus = np.where(a > 0, 1.0 / inv, 1.0 / c1)
    modulus = np.where(np.isnan(a), np.nan, modulus)
    return a.reshape(shape), (a**2 / r).reshape(shape), modulus.reshape(shape)
