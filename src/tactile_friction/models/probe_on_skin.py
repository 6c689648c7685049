r"""Smooth spherical probe sliding on the volar forearm (Thesis Ch 2.2-2.3).

Level by level:

1. macro: :math:`E_0^* = C_0 a_0^\alpha` (Eq 2.11), :math:`A_0 = \pi K_0^2 F^{2/(3+\alpha)}`
   with :math:`K_0 = (3R_0/(4C_0))^{1/(3+\alpha)}` (Eq 2.12-2.13);
2. microrelief: plateaus of radius :math:`R_i = 1/(\pi^2\eta R_z)` (Eq 2.14), modulus
   :math:`E_i^* = C_i a_i^\beta` (Eq 2.19), load per plateau from the Hertz pressure (Archard,
   Eq 2.15-2.17 with the 1/pi erratum: :math:`F_i = p(r)/\eta`), plateau area Eq 2.18;
3. real contact area: the integral Eq 2.20 (:func:`real_contact_area_integral`) or its closed
   form Eq 2.21-2.22 (:func:`real_contact_area_closed_form`), which agree exactly;
4. friction Eq 2.28: :math:`F_\mu = \tau A_{real} + \tfrac{3}{16}\beta (a_0/R_0) F`;
5. the power law :math:`F_\mu = kF^n` (Eq 2.8) fitted over the load range.

Adhesion (``adhesion="macro"``, our reading of "substitute Eq 2.27"): JKR acts on the probe as a
whole, :math:`F_{adh} = \tfrac32\pi R_0 W_{12}`, and the apparent load :math:`F_{app}` (Eq 2.25)
replaces F in the area laws (Eq 2.12 and 2.21, via Eq 2.27), while the deformation term keeps
the applied load F. ``adhesion="none"`` is the Hertz reading.

Each step is computed by the function holding its equation: ``contact.jkr`` (``pull_off_force``,
``apparent_load``), ``skin.powerlaw.PowerLaw`` (``contact_radius`` and ``contact_area`` at the
apparent load, Eq 2.12-2.13), :func:`real_contact_area_closed_form` (Eq 2.21-2.22),
``friction`` (``adhesion_friction_force``, ``deformation_friction_force``,
``friction_coefficient``), ``contact.hertz`` (``hertz_max_pressure`` for the plateau loads of
the fit, ``hertz_indentation_from_contact_radius`` for the Hertz-accuracy limit) and
``validity.evaluate_limits``.

Power laws: by default C0, alpha and Ci, beta are fitted to the layered curve E*_eff(a)
(Eq 2.9) over the length scales actually in use (docs/errata.md); the thesis's
printed constants are available as :data:`THESIS_CH23_LAWS` with their unit reading stated.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..contact.hertz import hertz_indentation_from_contact_radius, hertz_max_pressure
from ..contact.jkr import apparent_load, pull_off_force
from ..friction import adhesion_friction_force, deformation_friction_force, friction_coefficient
from ..results import ResultMixin, quantity_field
from ..skin.hydration import HYDRATION_DATA_RANGE
from ..skin.powerlaw import PowerLaw, fit_power_law
from ..skin.skin import LayeredSkin, skin_preset
from ..units import InputError, check_array
from ..validity import check_chain_input, evaluate_limits

__all__ = [
    "DEFAULT_FEATURE_DENSITY", "DEFAULT_ROUGHNESS_RZ", "ProbeResult", "THESIS_CH23_LAWS",
    "fit_load_power_law", "plateau_radius", "probe_on_forearm", "real_contact_area_closed_form",
    "real_contact_area_integral", "real_contact_area_coefficient",
]

#: Areal density of skin-microrelief features [1/m^2]: mid-range of 9.1-14.3 /mm^2 (Ch 2.2.2).
DEFAULT_FEATURE_DENSITY = 11.7e6
#: Rz roughness of the forearm [m]: 194 um at average age 42 (Jacobi et al., Ch 2.2.2).
DEFAULT_ROUGHNESS_RZ = 194e-6

#: The constants printed in Ch 2.3 (C0 = 1e5, alpha = 0.47, Ci = 6, beta = -0.64), read in SI
#: (Pa, m). The text gives no units; in SI, Ci = 6 gives E ~ 3.4 kPa at a = 50 um against
#: ~39 kPa from the layered curve (a in mm and E in kPa would match), and C0 = 1e5 gives
#: ~6.5 kPa at 3 mm against ~18 kPa. Kept as an option, not the default (docs/errata.md).
THESIS_CH23_LAWS = (
    PowerLaw(1e5, 0.47, source="Thesis Ch 2.3 C0 = 1e5, alpha = 0.47, read in SI"),
    PowerLaw(6.0, -0.64, source="Thesis Ch 2.3 Ci = 6, beta = -0.64, read in SI"),
)


def plateau_radius(feature_density, roughness_rz):
    r"""Radius of curvature of the skin-microrelief plateaus, Eq 2.14: :math:`R_i = 1/(\pi^2\eta R_z)` [m].

    Parameters
    ----------
    feature_density : array_like
        Areal density eta of the surface features [1/m^2], > 0.
    roughness_rz : array_like
        R_z roughness [m], > 0.
    """
    eta = check_array(feature_density, "feature_density", "1/m^2")
    rz = check_array(roughness_rz, "roughness_rz", "m")
    return 1.0 / (np.pi**2 * eta * rz)


def real_contact_area_coefficient(probe_radius, macro_law: PowerLaw, meso_law: PowerLaw,
                                  feature_density, plateau_radius):
    r"""K1 of Eq 2.22 [m^2 N^-m] with m the exponent of Eq 2.21.

    .. math:: K_1 = \pi^2\left(\frac{3}{2\pi}\right)^{\frac{2}{3+\beta}}\frac{3+\beta}{4+\beta}
        K_0^{\frac{2(1+\beta)}{3+\beta}}\eta^{\frac{1+\beta}{3+\beta}}K_i^2

    Parameters
    ----------
    probe_radius : array_like
        R0 [m], > 0.
    macro_law, meso_law : PowerLaw
        E0 = C0 a0^alpha (Eq 2.11) and Ei = Ci ai^beta (Eq 2.19).
    feature_density : array_like
        eta of the microrelief [1/m^2], > 0.
    plateau_radius : array_like
        R_i [m], > 0 (Eq 2.14).
    """
    beta = meso_law.exponent
    k0 = macro_law.area_constant(probe_radius)
    ki = meso_law.area_constant(plateau_radius)
    eta = np.asarray(feature_density, dtype=float)
    q = 2.0 / (3.0 + beta)
    return (np.pi**2 * (3.0 / (2.0 * np.pi)) ** q * (3.0 + beta) / (4.0 + beta)
            * k0 ** (2.0 * (1.0 + beta) / (3.0 + beta)) * eta ** ((1.0 + beta) / (3.0 + beta))
            * ki**2)


def real_contact_area_closed_form(probe_radius, normal_load, macro_law: PowerLaw,
                                  meso_law: PowerLaw, feature_density, plateau_radius):
    r"""Real contact area of a probe on the skin microrelief, Eq 2.21-2.22 [m^2].

    .. math:: A_{real} = K_1 F^{\frac{2}{3+\alpha}\left(\frac{1+\alpha}{3+\beta}+1\right)}

    Parameters
    ----------
    probe_radius : array_like
        R0 [m], > 0.
    normal_load : array_like
        Load F [N] (the apparent load when adhesion is included), >= 0.
    macro_law, meso_law : PowerLaw
        E0 = C0 a0^alpha and Ei = Ci ai^beta.
    feature_density : array_like
        eta [1/m^2], > 0.
    plateau_radius : array_like
        R_i [m], > 0 (Eq 2.14).
    """
    f = check_array(normal_load, "normal_load", "N", min_inclusive=True)
    alpha, beta = macro_law.exponent, meso_law.exponent
    m = 2.0 / (3.0 + alpha) * ((1.0 + alpha) / (3.0 + beta) + 1.0)
    return real_contact_area_coefficient(probe_radius, macro_law, meso_law, feature_density,
                                         plateau_radius) * f**m


def real_contact_area_integral(probe_radius, normal_load, macro_law: PowerLaw,
                               meso_law: PowerLaw, feature_density, plateau_radius,
                               *, epsrel: float = 1e-12):
    r"""Real contact area by numerical integration of Eq 2.20 over the Hertz pressure [m^2].

    .. math:: A_{real} = \int_0^{a_0} A_i\,\eta\,2\pi r\,dr,\quad
              A_i = \pi K_i^2 F_i^{2/(3+\beta)},\quad F_i = \frac{p(r)}{\eta}
              = \frac{3F}{2\eta A_0}\sqrt{1 - r^2/a_0^2}

    (Eq 2.15-2.18 with the 1/pi erratum of Eq 2.17). Integrated over all loads at once with
    :func:`scipy.integrate.quad_vec` after the substitution r = a0 sin(theta), which removes the
    square-root singularity at the contact edge. An independent check of the closed form.

    Parameters
    ----------
    probe_radius : float
        R0 [m], > 0.
    normal_load : array_like
        Load F [N] (the apparent load when adhesion is included), >= 0.
    macro_law, meso_law : PowerLaw
        E0 = C0 a0^alpha (Eq 2.11) and Ei = Ci ai^beta (Eq 2.19).
    feature_density : float
        eta of the microrelief [1/m^2], > 0.
    plateau_radius : array_like
        R_i [m], > 0 (Eq 2.14).
    epsrel : float, optional
        Relative tolerance of :func:`scipy.integrate.quad_vec`.
    """
    f = np.atleast_1d(check_array(normal_load, "normal_load", "N", min_inclusive=True))
    eta = float(feature_density)
    k0 = macro_law.area_constant(probe_radius)
    ki = meso_law.area_constant(plateau_radius)
    a0 = k0 * f ** (1.0 / (3.0 + macro_law.exponent))
    area0 = np.pi * a0**2
    q = 2.0 / (3.0 + meso_law.exponent)

    def integrand(theta):
        c = np.cos(theta)
        f_i = 1.5 * f / (eta * area0) * c                       # load per plateau, Eq 2.17
        a_i = np.pi * ki**2 * f_i**q                            # plateau area, Eq 2.18
        return a_i * eta * 2.0 * np.pi * (a0 * np.sin(theta)) * a0 * c   # Eq 2.20, dr = a0 c dθ

    from scipy import integrate  # here: importing the chains needs no scipy

    value, _ = integrate.quad_vec(integrand, 0.0, np.pi / 2, epsrel=epsrel, epsabs=0.0)
    return value if np.ndim(normal_load) else float(value[0])


def fit_load_power_law(normal_load, friction_force):
    """Fit F_mu = k F^n (Eq 2.8) in log-log axes; returns (k [N^(1-n)], n [-]).

    Parameters
    ----------
    normal_load : array_like
        Normal loads F [N], > 0, at least two.
    friction_force : array_like
        Friction forces F_mu [N] at those loads, > 0.
    """
    f = check_array(normal_load, "normal_load", "N", allow_nan=False).ravel()
    fm = check_array(friction_force, "friction_force", "N", allow_nan=False).ravel()
    if f.size < 2:
        raise InputError("fitting F_mu = k F^n needs at least two loads")
    n, lnk = np.polyfit(np.log(f), np.log(fm), 1)
    return float(np.exp(lnk)), float(n)


@dataclass(frozen=True)
class ProbeResult(ResultMixin):
    """Result of :func:`probe_on_forearm`: arrays over the loads."""

    normal_load: np.ndarray = quantity_field("N", "applied load F")
    apparent_load: np.ndarray = quantity_field("N", "F_app (Eq 2.25), = F without adhesion")
    apparent_contact_radius: np.ndarray = quantity_field("m", "a0, Eq 2.12")
    apparent_contact_area: np.ndarray = quantity_field("m^2", "A0, Eq 2.12")
    real_contact_area: np.ndarray = quantity_field("m^2", "A_real, Eq 2.21")
    adhesion_friction_force: np.ndarray = quantity_field("N", "tau A_real")
    deformation_friction_force: np.ndarray = quantity_field("N", "3/16 beta a0/R0 F")
    friction_force: np.ndarray = quantity_field("N", "F_mu, Eq 2.28")
    friction_coefficient: np.ndarray = quantity_field("1", "F_mu / F")
    coefficient_k: float = quantity_field("N^(1-n)", "k of F_mu = k F^n (Eq 2.8)")
    exponent_n: float = quantity_field("1", "n of F_mu = k F^n (Eq 2.8)")
    macro_coefficient: float = quantity_field("Pa m^-alpha", "C0 (Eq 2.11)")
    macro_exponent: float = quantity_field("1", "alpha (Eq 2.11)")
    meso_coefficient: float = quantity_field("Pa m^-beta", "Ci (Eq 2.19)")
    meso_exponent: float = quantity_field("1", "beta (Eq 2.19)")
    plateau_radius: float = quantity_field("m", "R_i, Eq 2.14")
    validity_flags: np.ndarray = quantity_field("1", "bit mask of validity.LIMITS")
    inputs: dict = None  # type: ignore[assignment]


def _fitted_laws(skin: LayeredSkin, probe_radius: float, loads: np.ndarray, eta: float,
                 r_i: float, method: str = "thesis") -> tuple[PowerLaw, PowerLaw]:
    """Power laws fitted to E*(a) (Eq 2.9, or the exact multilayer modulus) over the macro
    and plateau contact radii in use."""
    lo, hi = float(loads.min()), float(loads.max())
    if hi <= lo * 1.0001:
        lo, hi = lo / 1.5, hi * 1.5
    if method == "exact":
        # the exact sphere's Hertz-equivalent modulus 3RF/(4a^3) over the loads, so that the
        # power law's Hertz contact reproduces the exact a(F) (a punch modulus would not)
        macro = _exact_sphere_law(skin, probe_radius, lo, hi)
    else:
        macro_a = skin.contact(probe_radius, np.array([lo, hi])).contact_radius
        macro = skin.power_law(macro_a[0], macro_a[1])
    # Per-plateau loads F_i = p/eta from the centre load at the highest load down to a tenth
    # of the centre load at the lowest (the contact edge carries less).
    a0 = macro.contact_radius(probe_radius, np.array([lo, hi]))
    p0 = hertz_max_pressure(np.array([lo, hi]), a0)             # Eq 2.15 at r = 0
    f_i = np.array([0.1 * p0[0], p0[1]]) / eta                  # Eq 2.17 (1/pi erratum)
    if method == "exact":
        meso = _exact_sphere_law(skin, r_i, float(min(f_i)), float(max(f_i)))
    else:
        meso_a = skin.contact(r_i, f_i).contact_radius
        meso = skin.power_law(min(meso_a), max(meso_a))
    return macro, meso


def _exact_sphere_law(skin: LayeredSkin, radius: float, load_min: float, load_max: float,
                      points: int = 8) -> PowerLaw:
    """Power law (Eq 2.11) through the exact multilayer sphere's Hertz-equivalent modulus
    3RF/(4a^3) against its contact radius over the loads (``LayeredSkin.contact``)."""
    res = skin.contact(radius, np.geomspace(load_min, load_max, points), method="exact")
    return fit_power_law(np.asarray(res.contact_radius), np.asarray(res.effective_modulus),
                         source=f"fit of the exact sphere's 3RF/(4a^3) ({skin.name}), "
                                f"R = {radius:.3g} m")


def probe_on_forearm(probe_radius, normal_load, *, shear_strength, loss_fraction=0.3,
                     work_of_adhesion=0.0, skin: LayeredSkin | str = "forearm-dry",
                     feature_density=DEFAULT_FEATURE_DENSITY, roughness_rz=DEFAULT_ROUGHNESS_RZ,
                     laws: tuple[PowerLaw, PowerLaw] | str = "fitted",
                     adhesion: str = "macro", hydration=None,
                     skin_method: str = "thesis") -> ProbeResult:
    r"""Friction of a smooth sphere on the volar forearm over a set of loads (Eq 2.11-2.28).

    The per-load fields have the shape of ``normal_load`` (a scalar load gives scalars). A NaN
    or infinite load gives NaN results for that load only (the ``normal_load`` field keeps the
    value given), marked invalid with the warning ``"normal_load is not finite"``
    (:func:`tactile_friction.validity.check_chain_input` and
    :func:`~tactile_friction.validity.evaluate_limits`); the power laws and F_mu = k F^n are
    fitted over the finite loads. The other parameters are scalars and must be finite.

    Parameters
    ----------
    probe_radius : float
        R0 [m], > 0.
    normal_load : array_like
        Applied loads F [N], > 0 (at least two finite ones for the fit of k and n; NaN
        elements give NaN results).
    shear_strength : float
        Interfacial shear strength tau [Pa], >= 0 (the thesis's fitting parameter).
    loss_fraction : float, optional
        beta of Eq 2.4 [-]; 0.3, inside the 0.24-0.43 the thesis quotes (Ch 2.3).
    work_of_adhesion : float, optional
        W12 [N/m]; 0 / 0.020 / 0.100 for cleaned / normal / hydrated skin (Ch 2.3).
    skin : LayeredSkin or str
        Layered skin whose E*_eff(a) the power laws describe; ``forearm-dry`` by default.
    feature_density : float
        eta of the microrelief [1/m^2]; 11.7 /mm^2 by default (Ch 2.2.2 range 9.1-14.3).
    roughness_rz : float
        Rz [m]; 194 um by default (Ch 2.2.2, age 42).
    laws : "fitted", "thesis" or (PowerLaw, PowerLaw)
        Macro and meso power laws: fitted to the layered curve (default), the printed Ch 2.3
        constants read in SI, or given.
    adhesion : {"macro", "none"}
        JKR on the whole probe (default; W12 = 0 makes it Hertz) or no adhesion.
    hydration : float, optional
        The Corneometer reading [AU] ``skin`` stands for (``skin.skin.forearm_skin_at``): only
        checked against the 34-116 AU the hydration mapping rests on (flagged per load).
    skin_method : {"thesis", "exact"}
        The skin model the ``fitted`` power laws describe: Eq 2.9-2.10 (default) or the exact
        bonded multilayer solution (``LayeredSkin.exact_modulus``).
    """
    r0 = float(check_array(probe_radius, "probe_radius", "m", allow_nan=False))
    # the boundary: the loads' range checked once, non-finite loads made NaN (flagged below)
    load = check_chain_input(normal_load, "normal_load", "N")
    f = np.atleast_1d(load)
    finite = np.isfinite(f)
    tau = float(check_array(shear_strength, "shear_strength", "Pa", min_inclusive=True,
                            allow_nan=False))
    beta = float(check_array(loss_fraction, "loss_fraction", "", minimum=0.0, maximum=1.0,
                             min_inclusive=True, allow_nan=False))
    w = float(check_array(work_of_adhesion, "work_of_adhesion", "N/m", min_inclusive=True,
                          allow_nan=False))
    eta = float(check_array(feature_density, "feature_density", "1/m^2", allow_nan=False))
    rz = float(check_array(roughness_rz, "roughness_rz", "m", allow_nan=False))
    if adhesion not in ("macro", "none"):
        raise InputError(f"adhesion = {adhesion!r} is unknown: expected 'macro' or 'none'")
    sk = skin_preset(skin) if isinstance(skin, str) else skin
    r_i = float(plateau_radius(eta, rz))                                    # Eq 2.14
    if isinstance(laws, str):
        if laws == "fitted":
            macro, meso = (_fitted_laws(sk, r0, f[finite], eta, r_i, skin_method)
                           if finite.any() else (None, None))   # no finite load to fit over
        elif laws == "thesis":
            macro, meso = THESIS_CH23_LAWS
        else:
            raise InputError(f"laws = {laws!r} is unknown: expected 'fitted' or 'thesis'")
    else:
        macro, meso = laws

    f_eff = apparent_load(f, pull_off_force(r0, w)) if adhesion == "macro" else f  # Eq 2.23-25
    if macro is None:
        a0, area0, real = (np.full(f.shape, np.nan) for _ in range(3))
        law_values = (np.nan,) * 4
        covered = (-np.inf, np.inf)
    else:
        a0 = macro.contact_radius(r0, f_eff)                               # Eq 2.12-2.13
        area0 = macro.contact_area(r0, f_eff)                              # Eq 2.12
        real = real_contact_area_closed_form(r0, f_eff, macro, meso, eta, r_i)  # Eq 2.21-2.22
        law_values = (macro.coefficient, macro.exponent, meso.coefficient, meso.exponent)
        covered = macro.covered_range
    f_adh = adhesion_friction_force(tau, real)                              # Eq 2.3
    f_def = deformation_friction_force(beta, a0 / r0, f)                    # Eq 2.4
    f_mu = f_adh + f_def                                                    # Eq 2.28
    k, n = (fit_load_power_law(f[finite], f_mu[finite]) if np.count_nonzero(finite) >= 2
            else (float("nan"), float("nan")))

    state = {} if hydration is None else {
        "hydration": float(check_array(hydration, "hydration", "AU", min_inclusive=True,
                                       allow_nan=False)),
        "hydration_range": HYDRATION_DATA_RANGE}
    flags = evaluate_limits(
        inputs={"normal_load": f}, contact_ratio=real / area0,
        indentation_over_radius=hertz_indentation_from_contact_radius(r0, a0) / r0,
        length_scale=a0, power_law_range=covered, **state)

    def shaped(x):
        return np.reshape(x, load.shape)

    return ProbeResult(
        normal_load=np.asarray(normal_load, dtype=float),   # as given, also where not finite
        apparent_load=shaped(f_eff), apparent_contact_radius=shaped(a0),
        apparent_contact_area=shaped(area0), real_contact_area=shaped(real),
        adhesion_friction_force=shaped(f_adh), deformation_friction_force=shaped(f_def),
        friction_force=shaped(f_mu), friction_coefficient=shaped(friction_coefficient(f_mu, f)),
        coefficient_k=k, exponent_n=n, macro_coefficient=law_values[0],
        macro_exponent=law_values[1], meso_coefficient=law_values[2],
        meso_exponent=law_values[3], plateau_radius=r_i, validity_flags=shaped(flags),
        inputs={"probe_radius": r0, "shear_strength": tau, "loss_fraction": beta,
                "work_of_adhesion": w, "skin": sk.name, "skin_method": skin_method,
                "feature_density": eta,
                "roughness_rz": rz, "laws": laws if isinstance(laws, str) else "given",
                "adhesion": adhesion},
    )
