r"""Stresses of a sliding sphere: the exact subsurface field, its maxima, and Paper A's formulas.

The subsurface stress field of a Hertz contact that slides with friction (Hamilton 1983:
pressure :math:`p_0(1 - r^2/a^2)^{1/2}` plus the traction :math:`\mu p` in the sliding
direction) in closed form, with its von Mises, Tresca and principal stresses and their maxima
over the body; Hamilton's surface stresses at the trailing edge as Paper A prints them (Eq 7-8);
the reduced contact stiffness and finger displacement (Paper A Eq 2-4) and the loading rate of a
sliding sphere (Paper A Eq 14). Vectorised, SI, NaN passes through. The flash temperature of
Paper A Eq 5-6 is not implemented: Eq 6 is dimensionally inconsistent as printed (see
docs/errata.md).

Conventions of the field: x is the sliding direction of the counterface over the body, so the
friction on the body points along +x, the leading edge is at x = +a and the trailing edge at
x = -a; z is the depth below the surface (z >= 0); tension is positive (the pressure gives
sigma_zz = -p at the surface, the friction tau_xz = -mu p).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..units import InputError, check_array

__all__ = ["MaxStresses", "StressField", "contact_stiffness", "finger_displacement",
           "loading_rate", "max_stresses", "max_surface_tensile_stress", "max_von_mises_stress",
           "stress_field", "trailing_edge_von_mises_shear_stress"]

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


def trailing_edge_von_mises_shear_stress(normal_load, contact_radius, friction_coefficient,
                                          poisson=0.49):
    r"""Paper A Eq 8 (Hamilton): :math:`\sqrt{J_2}` at the trailing edge of a sliding sphere [Pa].

    .. math:: \tau_{vM} = \frac{3}{2}\frac{F}{\pi a^2}\left(\frac{(1-2\nu)^2}{9}
              + \frac{(1-2\nu)(2-\nu)}{12}\pi\mu + \frac{16-4\nu+7\nu^2}{192}\pi^2\mu^2\right)^{1/2}

    Paper A calls :math:`\tau_{vM}` the maximum (subsurface) shear stress; it is the von Mises
    *shear* stress :math:`\sqrt{J_2}` (the von Mises stress divided by :math:`\sqrt 3`) of
    Hamilton's surface stresses at the trailing edge x = -a, where
    :math:`\sigma_x = p_0((1-2\nu)/3 + (4+\nu)\pi\mu/8)` (Eq 7),
    :math:`\sigma_y = p_0(-(1-2\nu)/3 + 3\nu\pi\mu/8)` and the other components vanish
    (tests/test_stresses.py checks this against :func:`stress_field`). It is not the maximum
    of the field: :func:`max_stresses` gives that. With nu = 0.49,
    :math:`\tau_{vM}/p_0 \approx 0.9\mu` (Paper A).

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


def max_von_mises_stress(normal_load, contact_radius, friction_coefficient, poisson=0.49):
    r"""Deprecated alias of :func:`trailing_edge_von_mises_shear_stress` (Paper A Eq 8).

    Kept for existing callers (0.1.0). The name was wrong twice: the quantity is
    :math:`\sqrt{J_2}` (not the von Mises stress) at the trailing edge (not the maximum over
    the body). Use :func:`trailing_edge_von_mises_shear_stress`, or :func:`max_stresses` for
    the maximum von Mises stress of the field.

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
    return trailing_edge_von_mises_shear_stress(normal_load, contact_radius,
                                                friction_coefficient, poisson)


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


# -- the subsurface field of a sliding Hertz contact ---------------------------------------------

def _hertz_sliding_field(x, y, z, mu, nu):
    """The six stresses / p0 at (x, y, z) / a of a Hertz contact sliding with friction ``mu``.

    Every quantity below is the imaginary part of a complex function of ``R`` and ``W``: with
    lengths in units of a, ``Z = z + i``, ``R = sqrt(x^2 + y^2 + Z^2)`` (the branch with
    ``Im R >= 0``), ``W = R + Z`` and ``s = (x^2 + y^2)/2``, the potentials of the Hertz
    pressure p/p0 = (1 - r^2)^(1/2),

        V = int p / rho dA,   L = int p ln(rho + z) dA,   F = int p (z ln(rho + z) - rho) dA,

    are ``2 pi Im[E_{k+3} - i E_{k+2}]`` for k = 0, 1, 2, where E_0 = 1/R, E_1 = ln W,
    E_2 = Z ln W - R and E_3, E_4, E_5 are their harmonic z-antiderivatives (the point-source
    potentials moved to the complex depth z = -i). Derivatives along x and y come from the
    s-derivatives ``e{n}_{k}`` of E_n (d/dx = x d/ds for these axisymmetric functions); the
    2 pi cancels against the 1/(2 pi) of the Boussinesq-Cerruti formulas.
    """
    with np.errstate(divide="ignore", invalid="ignore"):
        z = z + 0.0                                      # no negative zero: the branch of R
        R = np.sqrt((x * x + y * y + z * z - 1.0) + 2j * z)
        Z = z + 1j
        W = R + Z
        lnW = np.log(W)
        # 1/R is infinite only on the contact edge of the surface, where it multiplies z = 0
        inv_r = 1.0 / np.where(R == 0, 1.0, R)
        e0 = inv_r
        e1, e1_1 = lnW, inv_r / W
        e2, e2_1, e2_2 = Z * lnW - R, -1.0 / W, inv_r / W**2
        e3_1 = -lnW / 2 + (R - Z) / (4 * W)
        e3_2, e3_3 = -1.0 / (2 * W**2), inv_r / W**3
        e4_1 = (6 * lnW * W * (R - W) - 2 * R**2 + 5 * R * W + W**2) / (12 * W)
        e4_2, e4_3 = (R + W) / (6 * W**2), -1.0 / (3 * W**3)
        e5_2 = (12 * lnW * W**2 - 4 * R**2 - 12 * R * W + 7 * W**2) / (96 * W**2)
        e5_3 = (2 * R + W) / (24 * W**3)
        # V, L and F (over 2 pi) and their derivatives: value = Im(...)
        v_s, v_ss = e3_1 - 1j * e2_1, e3_2 - 1j * e2_2
        v_z, v_zs = e2 - 1j * e1, e2_1 - 1j * e1_1
        v_zz = e1 - 1j * e0
        l_s, l_ss, l_sss = e4_1 - 1j * e3_1, e4_2 - 1j * e3_2, e4_3 - 1j * e3_3
        f_ss, f_sss = e5_2 - 1j * e4_2, e5_3 - 1j * e4_3
        im = np.imag
        V_x, V_y, V_z, V_zz = im(x * v_s), im(y * v_s), im(v_z), im(v_zz)
        V_xx, V_yy, V_xy = im(v_s + x * x * v_ss), im(v_s + y * y * v_ss), im(x * y * v_ss)
        V_xz, V_yz = im(x * v_zs), im(y * v_zs)
        L_xx, L_yy, L_xy = im(l_s + x * x * l_ss), im(l_s + y * y * l_ss), im(x * y * l_ss)
        L_xxx = im(3 * x * l_ss + x**3 * l_sss)
        L_xyy = im(x * l_ss + x * y * y * l_sss)
        L_xxy = im(y * l_ss + x * x * y * l_sss)
        F_xxx = im(3 * x * f_ss + x**3 * f_sss)
        F_xxy = im(y * f_ss + x * x * y * f_sss)
        # Boussinesq (normal) and Cerruti (tangential, along +x) potential formulas
        sxx = (2 * nu * V_z - z * V_xx - (1 - 2 * nu) * L_xx
               + mu * (2 * nu * F_xxx + 2 * (1 + nu) * V_x - z * L_xxx))
        syy = 2 * nu * V_z - z * V_yy - (1 - 2 * nu) * L_yy - mu * (2 * nu * F_xxx + z * L_xyy)
        szz = V_z - z * V_zz - mu * z * V_xz
        sxy = -(1 - 2 * nu) * L_xy - z * V_xy + mu * (2 * nu * F_xxy - z * L_xxy + V_y)
        sxz = -z * V_xz + mu * (V_z - z * V_xx)
        syz = -z * V_yz - mu * z * V_xy
    return sxx, syy, szz, sxy, sxz, syz


def _scalar_or_array(arr):
    arr = np.asarray(arr, dtype=float)
    return arr[()] if arr.ndim == 0 else arr


@dataclass(frozen=True, eq=False)
class StressField:
    """The stress tensor at a set of points [Pa], tension positive, with its invariants.

    Made by :func:`stress_field`. Axes: x the sliding direction, y across it, z the depth
    below the surface. The derived stresses follow from the six components as in Johnson (1985,
    Ch 3): the von Mises stress :math:`\\sqrt{3J_2}`, the principal stresses (eigenvalues of the
    tensor) and the maximum (Tresca) shear stress, half the principal difference.
    """

    sigma_xx: np.ndarray
    sigma_yy: np.ndarray
    sigma_zz: np.ndarray
    tau_xy: np.ndarray
    tau_xz: np.ndarray
    tau_yz: np.ndarray

    @property
    def tensor(self) -> np.ndarray:
        """The stress tensors stacked along two new last axes, shape (..., 3, 3) [Pa]."""
        xx, yy, zz, xy, xz, yz = np.broadcast_arrays(
            self.sigma_xx, self.sigma_yy, self.sigma_zz, self.tau_xy, self.tau_xz, self.tau_yz)
        return np.stack([np.stack([xx, xy, xz], -1), np.stack([xy, yy, yz], -1),
                         np.stack([xz, yz, zz], -1)], -2)

    @property
    def von_mises(self):
        """Von Mises stress :math:`\\sqrt{3 J_2}` [Pa]."""
        return _scalar_or_array(np.sqrt(
            0.5 * ((self.sigma_xx - self.sigma_yy) ** 2 + (self.sigma_yy - self.sigma_zz) ** 2
                   + (self.sigma_zz - self.sigma_xx) ** 2)
            + 3.0 * (self.tau_xy**2 + self.tau_xz**2 + self.tau_yz**2)))

    @property
    def principal_stresses(self) -> np.ndarray:
        """Principal stresses, largest first, along a new last axis of length 3 [Pa].

        NaN where a component is NaN.
        """
        t = self.tensor
        out = np.full(t.shape[:-1], np.nan)
        ok = np.isfinite(t).all(axis=(-2, -1))
        out[ok] = np.linalg.eigvalsh(t[ok])[..., ::-1]
        return out

    @property
    def max_principal_stress(self):
        """The largest principal stress (the most tensile) [Pa]."""
        return _scalar_or_array(self.principal_stresses[..., 0])

    @property
    def max_shear(self):
        """Maximum (Tresca) shear stress, half the difference of the extreme principal stresses [Pa]."""
        p = self.principal_stresses
        return _scalar_or_array(0.5 * (p[..., 0] - p[..., 2]))


def stress_field(x, y, z, contact_radius, max_pressure, friction_coefficient=0.0, poisson=0.49):
    r"""Stresses inside a body under a sliding Hertz contact with friction (Hamilton 1983) [Pa].

    The surface tractions are the Hertz pressure and the friction along the sliding direction,

    .. math:: p = p_0 (1 - r^2/a^2)^{1/2}, \qquad q_x = \mu p \qquad (r \le a),

    (Thesis Eq 2.15; the traction of Hamilton 1983), and the field is the exact elastic
    half-space solution for them: the Boussinesq (normal) and Cerruti (tangential) point-force
    solutions summed over the contact (Johnson 1985, Ch 3). It is evaluated in closed form:
    written through the potentials V, L, F of the pressure (see :func:`_hertz_sliding_field`),

    .. math:: \sigma_{xx} = 2\nu V_z - zV_{xx} - (1-2\nu)L_{xx}
                  + \mu\,(2\nu F_{xxx} + 2(1+\nu)V_x - zL_{xxx}),

    .. math:: \sigma_{yy} = 2\nu V_z - zV_{yy} - (1-2\nu)L_{yy} - \mu\,(2\nu F_{xxx} + zL_{xyy}),

    .. math:: \sigma_{zz} = V_z - zV_{zz} - \mu zV_{xz}, \quad
              \tau_{xz} = -zV_{xz} + \mu(V_z - zV_{xx}), \quad
              \tau_{yz} = -zV_{yz} - \mu zV_{xy},

    .. math:: \tau_{xy} = -(1-2\nu)L_{xy} - zV_{xy} + \mu\,(2\nu F_{xxy} - zL_{xxy} + V_y),

    where, for the Hertz pressure, each potential is the imaginary part of an elementary function
    of :math:`R = (x^2 + y^2 + (z + ia)^2)^{1/2}` and :math:`W = R + z + ia`. These are
    Hamilton's (1983) explicit equations in complex form (his M + iN is R/a and G + iH is
    RW/a^2); they were derived here from the point-force solutions, not transcribed from his
    paper, and tests/test_stresses.py checks them against direct numerical integration of the
    Boussinesq-Cerruti solutions over the contact (agreement to 1e-9 p0, the accuracy of the
    quadrature), against Johnson's on-axis closed forms and against the surface tractions.
    Relative precision falls as
    1e-16 (d/a)^3 with the distance d from the contact (1e-10 at d = 100 a).

    Conventions: x is the direction in which the counterface slides over the body (the
    friction on the body points along +x; the trailing edge is at x = -a), z >= 0 is the depth
    below the surface, tension is positive; at the surface sigma_zz = -p and tau_xz = -mu p.

    Parameters
    ----------
    x, y : array_like
        Position along and across the sliding direction, from the contact centre [m].
    z : array_like
        Depth below the surface [m], >= 0.
    contact_radius : array_like
        Contact radius a [m], > 0 (Eq 2.5 for a Hertz contact).
    max_pressure : array_like
        Maximum contact pressure p0 [Pa], >= 0 (Eq 2.15).
    friction_coefficient : array_like, optional
        Coefficient of friction mu [-], >= 0 (0: frictionless indentation).
    poisson : array_like, optional
        Poisson's ratio of the body [-], in (-1, 0.5]; 0.49 for skin as in Paper A.

    Returns
    -------
    StressField
        The six components (broadcast over all inputs) with von Mises, principal and maximum
        shear stresses.
    """
    xs = check_array(x, "x", "m", minimum=None)
    ys = check_array(y, "y", "m", minimum=None)
    zs = check_array(z, "z", "m", min_inclusive=True)
    a = check_array(contact_radius, "contact_radius", "m")
    p0 = check_array(max_pressure, "max_pressure", "Pa", min_inclusive=True)
    mu = check_array(friction_coefficient, "friction_coefficient", "", min_inclusive=True)
    nu = check_array(poisson, "poisson", "", minimum=-1.0, maximum=0.5)
    parts = _hertz_sliding_field(xs / a, ys / a, zs / a, mu, nu)
    return StressField(*(_scalar_or_array(p0 * s) for s in parts))


@dataclass(frozen=True)
class MaxStresses:
    """Maxima over the body of the stresses of a sliding Hertz contact and where they sit.

    Made by :func:`max_stresses`. Stresses in Pa; each ``*_depth`` is below the surface, each
    ``*_x`` from the contact centre along the sliding direction (positive towards the leading
    edge) and each ``*_y`` across it (>= 0; the field is symmetric in y), all in m.
    """

    max_von_mises_stress: float
    max_von_mises_depth: float
    max_von_mises_x: float
    max_von_mises_y: float
    max_shear_stress: float
    max_shear_depth: float
    max_shear_x: float
    max_shear_y: float
    max_principal_stress: float
    max_principal_depth: float
    max_principal_x: float
    max_principal_y: float


#: Search box of :func:`max_stresses` in units of the contact radius: x, y (>= 0), depth.
_SEARCH_BOX = ((-1.5, 1.5, 61), (0.0, 1.2, 13), (0.0, 2.0, 41))
_REFINEMENTS, _REFINE_POINTS = 4, 11


def _invariants(x, y, z, mu, nu):
    """Von Mises, Tresca and largest principal stress / p0 at (x, y, z) / a."""
    f = StressField(*_hertz_sliding_field(x, y, z, mu, nu))
    p = f.principal_stresses
    return np.asarray(f.von_mises), 0.5 * (p[..., 0] - p[..., 2]), p[..., 0]


def _first_max(values):
    """Index of the maximum; of near-ties (1e-9 relative), the first (smallest x, then y, z)."""
    top = np.max(values)
    flat = np.flatnonzero(values >= top - 1e-9 * max(abs(top), 1e-300))[0]
    return np.unravel_index(flat, values.shape)


def _grid(center, steps):
    axes = []
    for c, h, low in zip(center, steps, (None, 0.0, 0.0), strict=True):
        g = np.linspace(c - h, c + h, _REFINE_POINTS)
        axes.append(g if low is None else np.unique(np.clip(g, low, None)))
    return np.meshgrid(*axes, indexing="ij")


def max_stresses(contact_radius, max_pressure, friction_coefficient=0.0, poisson=0.49):
    r"""Maximum von Mises, shear and tensile stress in a body under a sliding Hertz contact.

    The maxima over the body of the :func:`stress_field` of Hamilton (1983): the von Mises
    stress :math:`\sqrt{3J_2}`, the Tresca shear stress :math:`(\sigma_1 - \sigma_3)/2` and
    the largest principal stress :math:`\sigma_1`, each with its location. Found on a grid over
    -1.5a <= x <= 1.5a, 0 <= y <= 1.2a, 0 <= depth <= 2a (61 x 13 x 41 points), refined four
    times around each maximum (to 1e-4 a). Checks (tests/test_stresses.py): without friction,
    nu = 0.3, the maximum shear stress is 0.31 p0 at 0.48 a on the axis (Johnson 1985, Ch 3);
    at mu = 1, nu = 0.49 the von Mises maximum is sqrt(3) p0 at the surface centre. Friction
    moves the subsurface maximum towards the surface and towards the leading edge; for
    mu >~ 0.3 (nu = 0.3) the maximum is at the surface (Hamilton 1983). Without friction the
    largest tensile stress, (1 - 2 nu) p0/3, is reached all round the contact edge; the point
    returned is the trailing edge x = -a.

    Parameters
    ----------
    contact_radius : float
        Contact radius a [m], > 0 (Eq 2.5 for a Hertz contact).
    max_pressure : float
        Maximum contact pressure p0 [Pa], >= 0 (Eq 2.15).
    friction_coefficient : float, optional
        Coefficient of friction mu [-], >= 0.
    poisson : float, optional
        Poisson's ratio [-], in (-1, 0.5]; 0.49 for skin as in Paper A.

    Returns
    -------
    MaxStresses
        The three maxima [Pa] and their depth, x and y [m]; NaN throughout if an input is NaN.
    """
    a = check_array(contact_radius, "contact_radius", "m")
    p0 = check_array(max_pressure, "max_pressure", "Pa", min_inclusive=True)
    mu = check_array(friction_coefficient, "friction_coefficient", "", min_inclusive=True)
    nu = check_array(poisson, "poisson", "", minimum=-1.0, maximum=0.5)
    for name, v in (("contact_radius", a), ("max_pressure", p0),
                    ("friction_coefficient", mu), ("poisson", nu)):
        if v.ndim:
            raise InputError(f"{name} must be one number: max_stresses searches one contact "
                             f"at a time (got shape {v.shape})")
    if np.isnan([a, p0, mu, nu]).any():
        return MaxStresses(*([np.nan] * 12))
    axes = [np.linspace(lo, hi, n) for lo, hi, n in _SEARCH_BOX]
    steps = [ax[1] - ax[0] for ax in axes]
    grid = np.meshgrid(*axes, indexing="ij")
    coarse = _invariants(*grid, mu, nu)
    found = []
    for k in range(3):
        i = _first_max(coarse[k])
        best, point, h = coarse[k][i], [g[i] for g in grid], list(steps)
        for _ in range(_REFINEMENTS):
            fine = _grid(point, h)
            vals = _invariants(*fine, mu, nu)[k]
            j = _first_max(vals)
            if vals[j] > best:
                best, point = vals[j], [g[j] for g in fine]
            h = [2 * s / (_REFINE_POINTS - 1) for s in h]
        found += [float(p0 * best), float(a * point[2]), float(a * point[0]), float(a * point[1])]
    return MaxStresses(*found)
