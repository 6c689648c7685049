r"""Fingerpad on a regular texture of spherically-tipped asperities (Thesis Ch 3, Paper C Sec 3).

The chain, level by level (all vectorised; inputs broadcast together), each step computed by
the function that holds its equation:

1. macro: apparent contact area :math:`A_0 = \pi K_0^2 F^{2/(3+\alpha)}` (Eq 3.2-3.3,
   ``bodies.finger.Fingerpad.apparent_contact_area``);
2. meso: fingerprint-ridge area :math:`A_1 = 2 a_1 \eta A_0` (Eq 3.5,
   ``Fingerpad.ridge_contact_area``);
3. number of asperities in contact :math:`N = A_1/\lambda^2` (Eq 3.6, Paper C Eq 22);
4. per asperity: applied load :math:`F_i = F/N`, JKR adhesion force
   :math:`F_{adh,i} = \tfrac32\pi R W_{12}` (Eq 2.23, ``contact.jkr.pull_off_force``), apparent
   load :math:`F_{app,i}` (Eq 2.25, ``contact.jkr.apparent_load``);
5. micro: stratum corneum :math:`E = C_i a^\gamma` (``Fingerpad.micro_law``, a
   ``skin.powerlaw.PowerLaw``), so :math:`a_i = (3RF_{app,i}/(4C_i))^{1/(3+\gamma)}` (Paper C
   Eq 23, ``PowerLaw.contact_radius`` at the apparent load), :math:`A_{real} = N\pi a_i^2`,
   contact ratio :math:`A_{real}/A_0` (Eq 3.7, Paper C Eq 24), relative indentation
   :math:`a_i/R` (Eq 3.8, Paper C Eq 25), indentation :math:`\delta_i` (Paper C Eq 13,
   ``contact.jkr.jkr_indentation_from_contact_radius``);
6. friction :math:`F_\mu = \tau A_{real} + \tfrac{3}{16}\beta (a_i/R) F` (Eq 3.9:
   ``friction.adhesion_friction_force`` and ``friction.deformation_friction_force``);
7. validity: ``validity.evaluate_limits``, once.

Each input is checked once, at the boundary (``validity.ChainInputs``: its range, and where
it is not finite, which the flags then read without looking at the input again); the level
functions are called inside ``units.validated``, so that they do not check the inputs, or the
values derived from them, again. Large inputs go through the levels in blocks of ``_BLOCK``
points (each level function once per block, its intermediate arrays in the processor's
cache), each block's validity limits and result checks made there; only the friction
coefficient (and tau of a law; a_i and A1 against a compliant countersurface, where the series
contact radius iterates: ``_kept``) is written out, with copies of the caller's input arrays in
another allocation, and the other fields are derived from them when first read
(:data:`RULES`; ``fields=`` computes them with the levels instead). Closed forms give each
element the same bits in a block as over the whole array, so a field derived later has the
bits the checks saw. Scalar inputs compute in Python floats.

Hydration and soft countersurfaces (docs/hydration.md): a Corneometer reading ``hydration``
scales the stratum-corneum coefficient C_i by :func:`tactile_friction.skin.hydration.
micro_modulus_factor` (Yuan and Verma's wet/dry ratio at the finger's gamma); the work of
adhesion and loss fraction of that state are inputs as before (the API maps them,
``bodies.condition``). A countersurface of reduced modulus :math:`E_{cs}^*` enters the reduced
modulus of Eq 2.7 at the two levels that carry a modulus: the fingerpad
(:math:`E^*(a_0) = (1/(C_0 a_0^\alpha) + 1/E_{cs}^*)^{-1}`, so A0 follows from the series
contact radius, ``contact.compliant``) and the asperities (:math:`E^*(a_i) = (1/(C_i a_i^\gamma)
+ 1/E_{cs}^*)^{-1}`). The ridge level, A1 = 2 a1 eta A0 (Eq 3.5), carries no modulus. Without
either input the chain is the printed one, computed by the same closed forms.

A shear-strength law calibrated on the dry metal textures is evaluated, by default, on the
contact it was calibrated on (the finger's own stratum corneum, a rigid surface, at the same
geometry, load and adhesion): the interface keeps its shear strength and the softened or
compliant contact adds real area, as the thesis explains the hydration effect ("softening of
the stratum corneum leads to an increased contact area and increased indentation depth. The
adhesive component of the friction force increases", Ch 4.3 / Paper E Sec 4.5). Evaluated on the
softened contact instead (``shear_strength_at="contact"``), a law whose tau follows the contact
pressure (Paper D Eq 14, Paper A Eq 12) leaves the adhesion term unchanged by softening.

Reading of :math:`F_{app}` (docs/errata.md): in Eq 3.7-3.8 :math:`F_{app}` is the total apparent
load :math:`N F_{app,i}`. Eq 3.9 multiplies the relative indentation by the applied load F; the
option ``deformation_load="apparent"`` multiplies by the total apparent load instead
(closer to Paper C's quoted deformation-friction range). Default: as printed.
"""

from __future__ import annotations

import dataclasses
import math
import operator
import sys
import types
from dataclasses import dataclass, field

import numpy as np

from ..bodies.finger import Fingerpad
from ..bodies.finger_file import resolve_finger
from ..bodies.texture import asperities_in_contact
from ..contact.compliant import power_law_series_contact_radius, power_law_series_modulus
from ..contact.jkr import apparent_load, jkr_indentation_from_contact_radius, pull_off_force
from ..friction import ShearLaw, adhesion_friction_force, deformation_friction_force
from ..results import ResultMixin, derived_field, quantity_field, resolve_derived
from ..skin.hydration import HYDRATION_DATA_RANGE, micro_modulus_factor
from ..units import InputError, check_array, validated
from ..validity import ChainInputs, add_limits, broadcast_shape, evaluate_limits, evaluate_results

__all__ = ["DEFAULT_LOSS_FRACTION", "DEFAULT_WORK_OF_ADHESION", "FingerTextureResult",
           "INPUT_RANGES", "check_input", "contact_ratio_closed_form",
           "finger_on_texture", "fingerpad_inputs", "relative_indentation_closed_form"]

#: Viscoelastic loss fraction of the (slightly hydrated) fingerpad, Thesis Ch 4.2 / Paper C Sec 4.
DEFAULT_LOSS_FRACTION = 0.55
#: Work of adhesion of normal fingerpad skin [N/m], Paper C Table 3.
DEFAULT_WORK_OF_ADHESION = 0.020


def contact_ratio_closed_form(tip_radius, spacing, apparent_load_total, apparent_contact_area,
                              ridge_half_width, ridge_density, micro_coefficient,
                              micro_exponent):
    r"""Contact ratio of the fingerpad on a texture, Eq 3.7 (Paper C Eq 24) [-].

    .. math:: \frac{A_{real}}{A_0} = \pi(2a_1\eta)^{\frac{1+\gamma}{3+\gamma}}
        \left(\frac{3}{4C_i}\right)^{\frac{2}{3+\gamma}} R^{\frac{2}{3+\gamma}}
        \lambda^{\frac{-2(1+\gamma)}{3+\gamma}}\left(\frac{F_{app}}{A_0}\right)^{\frac{2}{3+\gamma}}

    Parameters
    ----------
    tip_radius : array_like
        R [m], > 0.
    spacing : array_like
        lambda [m], > 0.
    apparent_load_total : array_like
        Total apparent load F_app = N F_app,i [N], >= 0.
    apparent_contact_area : array_like
        A0 [m^2], > 0.
    ridge_half_width, ridge_density : array_like
        a1 [m] and eta [1/m].
    micro_coefficient, micro_exponent : array_like
        C_i [Pa m^-gamma] and gamma [-] of the stratum-corneum power law.
    """
    r = check_array(tip_radius, "tip_radius", "m")
    lam = check_array(spacing, "spacing", "m")
    g = np.asarray(micro_exponent, dtype=float)
    k = 3.0 + g
    return (np.pi * (2 * np.asarray(ridge_half_width) * np.asarray(ridge_density))
            ** ((1 + g) / k)
            * (3.0 / (4.0 * np.asarray(micro_coefficient))) ** (2 / k) * r ** (2 / k)
            * lam ** (-2 * (1 + g) / k)
            * (np.asarray(apparent_load_total) / np.asarray(apparent_contact_area)) ** (2 / k))


def relative_indentation_closed_form(tip_radius, spacing, apparent_load_total,
                                     apparent_contact_area, ridge_half_width, ridge_density,
                                     micro_coefficient, micro_exponent):
    r"""Relative indentation a_i/R of the asperities, Eq 3.8 (Paper C Eq 25) [-].

    .. math:: \frac{a}{R} = (2a_1\eta)^{\frac{-1}{3+\gamma}}
        \left(\frac{3}{4C_i}\right)^{\frac{1}{3+\gamma}} R^{\frac{-(2+\gamma)}{3+\gamma}}
        \lambda^{\frac{2}{3+\gamma}}\left(\frac{F_{app}}{A_0}\right)^{\frac{1}{3+\gamma}}

    Parameters
    ----------
    tip_radius : array_like
        R [m], > 0.
    spacing : array_like
        lambda [m], > 0.
    apparent_load_total : array_like
        Total apparent load F_app = N F_app,i [N], >= 0.
    apparent_contact_area : array_like
        A0 [m^2], > 0.
    ridge_half_width, ridge_density : array_like
        a1 [m] and eta [1/m].
    micro_coefficient, micro_exponent : array_like
        C_i [Pa m^-gamma] and gamma [-] of the stratum-corneum power law.
    """
    r = check_array(tip_radius, "tip_radius", "m")
    lam = check_array(spacing, "spacing", "m")
    g = np.asarray(micro_exponent, dtype=float)
    k = 3.0 + g
    return ((2 * np.asarray(ridge_half_width) * np.asarray(ridge_density)) ** (-1 / k)
            * (3.0 / (4.0 * np.asarray(micro_coefficient))) ** (1 / k)
            * r ** (-(2 + g) / k) * lam ** (2 / k)
            * (np.asarray(apparent_load_total) / np.asarray(apparent_contact_area)) ** (1 / k))


def _spots_area(asperities, contact_radius):
    """A_real = N pi a_i^2: N circular contact spots (Paper C Sec 3.4) [m^2]."""
    return asperities * np.pi * contact_radius**2


def _micro_coefficient(finger: Fingerpad, hydration):
    """C_i of the stratum corneum at a Corneometer reading (``micro_modulus_factor``; the
    finger's own C_i without one) [Pa m^-gamma]."""
    if hydration is None:
        return finger.micro_coefficient
    return finger.micro_coefficient * micro_modulus_factor(hydration, finger.micro_exponent)


def _asperity_modulus(contact_radius, finger: Fingerpad, hydration, countersurface_modulus):
    """E* at a_i: C_i a_i^gamma, in series with the countersurface (Eq 2.7) [Pa]."""
    if hydration is None and countersurface_modulus is None:
        return finger.micro_law.modulus(contact_radius)
    e_ser = np.inf if countersurface_modulus is None else countersurface_modulus
    return power_law_series_modulus(contact_radius, _micro_coefficient(finger, hydration),
                                    finger.micro_exponent, e_ser)


def _ridge_contact_area(finger: Fingerpad, normal_load, countersurface_modulus):
    """A1 of the fingerpad at F, Eq 3.5 with A0 of Eq 3.2-3.3 (in series with a compliant
    countersurface, ``Fingerpad.ridge_contact_area``) [m^2]."""
    return finger.ridge_contact_area(normal_load, countersurface_modulus)


def _asperity_apparent_load(normal_load, asperities, asperity_adhesion_force):
    """F_app,i: the JKR apparent load of one asperity, Eq 2.25 at F_i = F / N [N]."""
    return apparent_load(normal_load / asperities, asperity_adhesion_force)


def _asperity_contact_radius(tip_radius, asperity_apparent_load, finger: Fingerpad, hydration,
                             countersurface_modulus):
    """a_i under F_app,i: Paper C Eq 23 (Eq 2.27) on the finger's own stratum corneum, or the
    series contact radius on the softened one and a compliant countersurface (Eq 2.7,
    ``contact.compliant``) [m]."""
    if hydration is None and countersurface_modulus is None:
        return finger.micro_law.contact_radius(tip_radius, asperity_apparent_load)
    e_ser = np.inf if countersurface_modulus is None else countersurface_modulus
    return power_law_series_contact_radius(tip_radius, asperity_apparent_load,
                                           _micro_coefficient(finger, hydration),
                                           finger.micro_exponent, e_ser)


def _adhesion_coefficient(shear_strength, real_contact_area, normal_load):
    """tau A_real / F: Eq 2.3 over the applied load [-]."""
    return adhesion_friction_force(shear_strength, real_contact_area) / normal_load


#: How the quantities of :class:`FingerTextureResult` follow from the checked inputs (and the
#: friction coefficient, and tau for a law): name -> (arguments, function)
#: (``results.resolve_derived``), the functions called inside ``units.validated``. The chain's
#: levels call the same functions on the same arguments (in each block, for the friction
#: coefficient and the validity checks), so a field read later has the bits the checks saw.
#: Paper C Eq 13 takes F_i / F_app,i, which is F / (N F_app,i): the totals serve.
RULES = {
    "ridge_contact_area": (("finger", "normal_load", "countersurface_modulus"),
                           _ridge_contact_area),                               # Eq 3.5
    "asperities_in_contact": (("ridge_contact_area", "spacing"),
                              asperities_in_contact),                           # Eq 3.6
    "apparent_contact_area": (("ridge_contact_area", "ridge_area_ratio"),
                              operator.truediv),                                # A0 = A1/(2 a1 eta)
    "asperity_adhesion_force": (("tip_radius", "work_of_adhesion"), pull_off_force),  # Eq 2.23
    "adhesion_force": (("asperities_in_contact", "asperity_adhesion_force"), operator.mul),
    "asperity_apparent_load": (("normal_load", "asperities_in_contact",
                                "asperity_adhesion_force"), _asperity_apparent_load),  # Eq 2.25
    "apparent_load": (("asperities_in_contact", "asperity_apparent_load"), operator.mul),
    "asperity_contact_radius": (("tip_radius", "asperity_apparent_load", "finger",
                                 "hydration", "countersurface_modulus"),
                                _asperity_contact_radius),                     # Paper C Eq 23
    "real_contact_area": (("asperities_in_contact", "asperity_contact_radius"), _spots_area),
    "contact_ratio": (("real_contact_area", "apparent_contact_area"), operator.truediv),  # Eq 3.7
    "relative_indentation": (("asperity_contact_radius", "tip_radius"),
                             operator.truediv),                                 # Eq 3.8
    "asperity_indentation": (("tip_radius", "asperity_contact_radius", "normal_load",
                              "apparent_load"),
                             jkr_indentation_from_contact_radius),              # Paper C Eq 13
    "indentation_over_radius": (("asperity_indentation", "tip_radius"), operator.truediv),
    "asperity_modulus": (("asperity_contact_radius", "finger", "hydration",
                          "countersurface_modulus"), _asperity_modulus),
    "adhesion_friction_coefficient": (("shear_strength", "real_contact_area", "normal_load"),
                                      _adhesion_coefficient),                   # Eq 2.3
    "deformation_load_ratio": (("apparent_load", "normal_load"), operator.truediv),
    "deformation_friction_coefficient": (("loss_fraction", "relative_indentation",
                                          "deformation_load_ratio"),
                                         deformation_friction_force),           # Eq 2.4 / F
    "friction_coefficient": (("adhesion_friction_coefficient",
                              "deformation_friction_coefficient"), operator.add),  # Eq 2.1-2.2
    "friction_force": (("friction_coefficient", "normal_load"), operator.mul),  # Eq 3.9
}


@dataclass(frozen=True)
class FingerTextureResult(ResultMixin):
    """Result of :func:`finger_on_texture`; every field is an array broadcast over the inputs.

    Field units are in ``FingerTextureResult.units()``; names match the JSON keys of
    ``tactile predict``. A large result stores the friction coefficient (and tau of a law;
    a_i and A1 against a compliant countersurface, where the series contact radius
    iterates); the others follow from it and the inputs (:data:`RULES`) and are
    computed when first read (``results.derived_field``). A small one keeps every field its
    levels computed; a scalar one as the floats its levels computed, made numpy scalars at the
    first read.
    """

    DERIVED = RULES

    friction_coefficient: np.ndarray = quantity_field(
        "1", "mu = F_mu / F (Eq 2.1, 3.9): adhesion + deformation term")
    adhesion_friction_coefficient: np.ndarray = derived_field("1", "tau A_real / F")
    deformation_friction_coefficient: np.ndarray = derived_field(
        "1", "3/16 beta (a_i/R) F_def / F")
    friction_force: np.ndarray = derived_field("N", "F_mu = mu F, Eq 3.9")
    apparent_contact_area: np.ndarray = derived_field("m^2", "A0, Eq 3.2")
    ridge_contact_area: np.ndarray = derived_field("m^2", "A1, Eq 3.5")
    real_contact_area: np.ndarray = derived_field("m^2", "A_real = N pi a_i^2")
    contact_ratio: np.ndarray = derived_field("1", "A_real / A0, Eq 3.7")
    relative_indentation: np.ndarray = derived_field("1", "a_i / R, Eq 3.8")
    asperity_contact_radius: np.ndarray = derived_field("m", "a_i, Paper C Eq 23")
    asperity_indentation: np.ndarray = derived_field("m", "delta_i, Paper C Eq 13")
    asperity_modulus: np.ndarray = derived_field(
        "Pa", "E* at a_i: C_i a_i^gamma, in series with the countersurface (Eq 2.7)")
    asperities_in_contact: np.ndarray = derived_field("1", "N = A1 / lambda^2, Eq 3.6")
    adhesion_force: np.ndarray = derived_field("N", "N F_adh,i, total (Eq 2.23)")
    apparent_load: np.ndarray = derived_field("N", "N F_app,i, total (Eq 2.25)")
    shear_strength: np.ndarray = quantity_field("Pa", "tau used in the adhesion term")
    validity_flags: np.ndarray = quantity_field("1", "bit mask of validity.LIMITS")
    inputs: dict = None  # type: ignore[assignment]
    #: the checked inputs (copies of the caller's arrays) and quantities computed on the way
    #: that the derived fields follow from; never written after the chain
    _sources: dict = field(default=None, repr=False, compare=False)


#: The fields of :class:`FingerTextureResult` derived by :data:`RULES` when read.
_DERIVED_FIELDS = tuple(f.name for f in dataclasses.fields(FingerTextureResult)
                        if f.metadata.get("derived"))


#: The ranges of the fingerpad chains' numeric inputs (Paper C Table 3: R, lambda, F > 0,
#: W12 >= 0, 0 <= beta <= 1, tau >= 0; a Corneometer reading >= 0; Eq 2.7's countersurface
#: modulus > 0): name -> (unit, minimum, maximum, minimum allowed). Both chains check their
#: inputs with these (``ChainInputs.check`` given them by :func:`check_input`), and so does
#: the plain-number path of :func:`finger_on_texture`. Read-only.
INPUT_RANGES = types.MappingProxyType({
    "tip_radius": ("m", 0.0, None, False),
    "spacing": ("m", 0.0, None, False),
    "normal_load": ("N", 0.0, None, False),
    "work_of_adhesion": ("N/m", 0.0, None, True),
    "loss_fraction": ("", 0.0, 1.0, True),
    "shear_strength": ("Pa", 0.0, None, True),
    "hydration": ("AU", 0.0, None, True),
    "countersurface_modulus": ("Pa", 0.0, None, False),
})


def check_input(checked: ChainInputs, value, name: str):
    """``value`` checked into ``checked`` (``ChainInputs.check``) with its range of
    :data:`INPUT_RANGES` (Paper C Table 3; Eq 2.7 for the countersurface modulus).

    Parameters
    ----------
    checked : ChainInputs
        The chain's checked inputs.
    value : array_like
        The input, in SI.
    name : str
        Its name, a key of :data:`INPUT_RANGES`.
    """
    unit, minimum, maximum, min_inclusive = INPUT_RANGES[name]
    return checked.check(value, name, unit, minimum=minimum, maximum=maximum,
                         min_inclusive=min_inclusive)


def _check_options(shear_strength, shear_law, shear_strength_at: str, deformation_load: str):
    """The options both fingerpad chains take: one of tau and a law, and the two names."""
    if (shear_strength is None) == (shear_law is None):
        raise InputError("give exactly one of shear_strength [Pa] and shear_law")
    if shear_strength_at not in ("reference", "contact"):
        raise InputError(f"shear_strength_at = {shear_strength_at!r} is unknown: expected "
                         f"'reference' or 'contact'")
    if deformation_load not in ("applied", "apparent"):
        raise InputError(f"deformation_load = {deformation_load!r} is unknown: expected "
                         f"'applied' or 'apparent'")


def fingerpad_inputs(checked: ChainInputs, work_of_adhesion, loss_fraction, shear_strength,
                     shear_law, hydration, countersurface_modulus, shear_strength_at: str,
                     deformation_load: str):
    """The inputs and options both fingerpad chains take (this one and
    ``models.finger_on_surface``), checked once into ``checked`` (Paper C Table 3 ranges:
    W12 >= 0, 0 <= beta <= 1, tau >= 0; a Corneometer reading >= 0; Eq 2.7's countersurface
    modulus > 0, ``inf`` for a rigid element).

    Parameters
    ----------
    checked : ChainInputs
        The chain's checked inputs; these are added to it.
    work_of_adhesion, loss_fraction : array_like
        W12 [N/m] and beta [-].
    shear_strength : array_like or None
        A constant tau [Pa], or None with ``shear_law``.
    shear_law : ShearLaw or None
        The law, or None with ``shear_strength``.
    hydration : array_like or None
        Corneometer reading [AU].
    countersurface_modulus : array_like or None
        Reduced modulus [Pa].
    shear_strength_at : {"reference", "contact"}
        Where a law is evaluated.
    deformation_load : {"applied", "apparent"}
        The load of the deformation term.

    Returns
    -------
    tuple
        (W12, beta, tau or None, reading or None, countersurface modulus or None), in SI.
    """
    w = check_input(checked, work_of_adhesion, "work_of_adhesion")
    beta = check_input(checked, loss_fraction, "loss_fraction")
    _check_options(shear_strength, shear_law, shear_strength_at, deformation_load)
    h = None if hydration is None else check_input(checked, hydration, "hydration")
    e_cs = None
    if countersurface_modulus is not None:      # +inf marks a rigid element (Eq 2.7's limit)
        cs = np.asarray(countersurface_modulus, dtype=float)
        rigid = np.isposinf(cs)
        e_cs = np.where(rigid, np.inf, check_input(checked, np.where(rigid, 1.0, cs),
                                              "countersurface_modulus"))
    tau = None if shear_law is not None else check_input(
        checked, shear_strength, "shear_strength")      # a law's tau follows F
    return w, beta, tau, h, e_cs


def finger_on_texture(tip_radius, spacing, normal_load, *,
                      work_of_adhesion=DEFAULT_WORK_OF_ADHESION, shear_strength=None,
                      shear_law: ShearLaw | None = None, loss_fraction=DEFAULT_LOSS_FRACTION,
                      finger: Fingerpad | str = "thesis-index",
                      deformation_load: str = "applied", asperity_height=np.nan,
                      saddle_height=np.nan, hydration=None,
                      countersurface_modulus=None,
                      shear_strength_at: str = "reference",
                      fields=None) -> FingerTextureResult:
    r"""Coefficient of friction of a fingerpad on a regular texture (Eq 3.2-3.9, Paper C).

    Inputs broadcast together. A NaN or infinite element of an array input gives NaN results
    in that element only, marked invalid with the warning ``"<parameter> is not finite"``
    (:class:`tactile_friction.validity.ChainInputs` and
    :func:`~tactile_friction.validity.evaluate_limits`); the other elements are unaffected.
    For inputs of at least ``2 * _BLOCK`` points the stored fields are rows of one array
    (C-contiguous, each of the broadcast shape); a derived field is computed when read, in the
    broadcast shape (a read-only broadcast view where it follows from inputs that vary along
    fewer axes, such as A1 at one load).

    Parameters
    ----------
    tip_radius : array_like
        Asperity tip radius R [m], > 0.
    spacing : array_like
        Asperity spacing lambda [m], > 0.
    normal_load : array_like
        Applied normal load F [N], > 0.
    work_of_adhesion : array_like, optional
        W12 [N/m], >= 0; 20 mN/m (Paper C Table 3, normal skin).
    shear_strength : array_like, optional
        Constant interfacial shear strength tau [Pa]; mutually exclusive with ``shear_law``.
    shear_law : ShearLaw, optional
        A shear-strength law (``tactile_friction.friction``). One of the two is required.
    loss_fraction : array_like, optional
        Viscoelastic loss fraction beta [-]; 0.55 (Thesis Ch 4.2).
    finger : Fingerpad or str, optional
        The fingerpad or a preset name; ``thesis-index`` by default.
    deformation_load : {"applied", "apparent"}
        Load multiplying the deformation term: F as printed in Eq 3.9 (default), or the total
        apparent load N F_app,i.
    asperity_height, saddle_height : array_like, optional
        Heights of tips and saddle points [m], for the saddle-contact validity check.
    hydration : array_like, optional
        Corneometer reading [AU], >= 0: scales the stratum-corneum coefficient C_i
        (``skin.hydration.micro_modulus_factor``; 1 at and below 50 AU); readings outside
        34-116 AU are flagged. The finger's own law (normal skin) when omitted.
    countersurface_modulus : array_like, optional
        Reduced modulus E/(1 - nu^2) of the countersurface [Pa], > 0, in series with the skin
        at the fingerpad and asperity levels (Eq 2.7); rigid when omitted, and ``inf`` marks a
        rigid element of an array (NaN and -inf are flagged as not finite).
    shear_strength_at : {"reference", "contact"}
        Where a shear-strength law is evaluated when the contact differs from the calibrated
        one (a hydration or a countersurface given): ``"reference"`` (default) on the contact
        of the finger's own stratum corneum against a rigid surface, so that the interface
        keeps the shear strength of its calibration and softening acts through the larger real
        area (the thesis's mechanism: Ch 4.3, Paper D Sec 3.3, Paper E Sec 4.5); ``"contact"``
        on the softened contact itself, so that a law in which tau follows the contact pressure
        (``effective-load``, ``pressure``) cancels the larger area. The same without either
        input.

    fields : iterable of str or "all", optional
        For a large input (at least ``2 * _BLOCK`` points): the derived fields to compute
        with the levels, in the processor's cache (``"all"``: every field), for a caller
        that reads them all (``sweep``). By default only the friction coefficient and the
        quantities the levels must compute are stored; the other fields are computed when
        read (:data:`RULES`), each in one pass over memory. Smaller inputs keep every field
        their levels computed.

    Returns
    -------
    FingerTextureResult
    """
    fp = resolve_finger(finger)
    law = shear_law
    options = (fp, law, deformation_load == "applied", shear_strength_at == "contact")
    recorded = (fp, law, deformation_load, shear_strength_at,
                (tip_radius, spacing, normal_load, work_of_adhesion, loss_fraction), hydration,
                countersurface_modulus, shear_strength)
    plain = _plain_point(tip_radius, spacing, normal_load, work_of_adhesion, loss_fraction,
                         shear_strength, hydration, countersurface_modulus)
    if plain is not None and fields is None and type(asperity_height) is float \
            and type(saddle_height) is float:
        # plain numbers in range: checked here, computed in floats (no numpy at the boundary)
        _check_options(shear_strength, law, shear_strength_at, deformation_load)
        return _scalar_result(options, plain, asperity_height - saddle_height, None,
                              _limit_values(fp, plain["h"]), _recorded_inputs(*recorded))
    # the boundary: each input checked once (range; non-finite elements made NaN and recorded
    # for the flags); the level functions below trust them (units.validated)
    checked = ChainInputs()
    r = check_input(checked, tip_radius, "tip_radius")
    lam = check_input(checked, spacing, "spacing")
    f = check_input(checked, normal_load, "normal_load")
    w, beta, tau_given, h, e_cs = fingerpad_inputs(
        checked, work_of_adhesion, loss_fraction, shear_strength, shear_law, hydration,
        countersurface_modulus, shear_strength_at, deformation_load)
    if isinstance(asperity_height, float) and isinstance(saddle_height, float):
        depth = asperity_height - saddle_height
    else:
        with np.errstate(invalid="ignore"):  # unknown heights (NaN) give an unknown depth
            depth = (np.asarray(asperity_height, dtype=float)
                     - np.asarray(saddle_height, dtype=float))

    per_point = {"r": r, "lam": lam, "f": f, "w": w, "beta": beta, "tau": tau_given, "h": h,
                 "e_cs": e_cs}
    shape = broadcast_shape([() if isinstance(depth, float) else np.shape(depth)]
                            + [v.shape for v in per_point.values() if v is not None])
    limits = _limit_values(fp, h)
    wanted = _wanted_fields(fields)
    inputs = _recorded_inputs(*recorded)
    if not shape:
        return _scalar_result(options, per_point, depth, checked, limits, inputs)
    size = math.prod(shape)
    given = {"tip_radius": tip_radius, "spacing": spacing, "normal_load": normal_load,
             "work_of_adhesion": work_of_adhesion, "loss_fraction": loss_fraction,
             "hydration": hydration, "countersurface_modulus": countersurface_modulus}
    copies = {}
    if size < 2 * _BLOCK:
        values = _levels(options, **per_point)
        out = {k: values[k] for k in _STORED}
        flags = evaluate_limits(inputs=checked, **_limit_quantities(values, depth, h), **limits)
        checked_results = False
    else:
        out, known, flags, copies = _blocks(options, per_point, shape, size, depth, checked,
                                            limits, wanted, given)
        checked_results = True      # in each block, on its fields (evaluate_results)
    if "shear_strength" not in out:                 # a constant tau: not stored per point
        out["shear_strength"] = tau_given
    if law is None:     # the caller's tau array: the field keeps the values of the call
        out["shear_strength"] = _own(out["shear_strength"], shear_strength)
    shape = flags.shape             # the broadcast shape of every input
    # a small result keeps the derived fields its levels computed (nothing to derive again)
    if not checked_results:
        known = {k: values[k] for k in _DERIVED_FIELDS if k in values}
    known = {k: v if np.shape(v) == shape else np.broadcast_to(v, shape)
             for k, v in known.items()}
    out = {k: v if np.shape(v) == shape else np.broadcast_to(v, shape) for k, v in out.items()}
    known["_results_checked"] = checked_results
    sources = _derivation_sources(options, per_point, given, copies)
    if checked_results:     # the values stored where a rule would iterate: a copy keeps them
        sources.update((k, known[k]) for k in _kept(per_point))
    return FingerTextureResult.with_known(known, **out, validity_flags=flags, inputs=inputs,
                                          _sources=sources)


def _recorded_inputs(fp: Fingerpad, law, deformation_load: str, shear_strength_at: str,
                     point: tuple, hydration, countersurface_modulus, shear_strength) -> dict:
    """The inputs a result records (``result.inputs``): the caller's values as given (``point``:
    R, lambda, F, W12, beta), the finger's name, the options, and the law's name and
    parameters (or the constant tau)."""
    r, lam, f, w, beta = point
    inputs = {"tip_radius": r, "spacing": lam, "normal_load": f, "work_of_adhesion": w,
              "loss_fraction": beta, "finger": fp.name, "deformation_load": deformation_load,
              "shear_strength_at": shear_strength_at,
              "shear_law": "constant" if law is None else law.name}
    if hydration is not None:
        inputs["hydration"] = hydration
    if countersurface_modulus is not None:
        inputs["countersurface_modulus"] = countersurface_modulus
    if law is None:
        inputs["shear_strength"] = shear_strength
    else:
        inputs.update(law.parameters())
    return inputs


def _plain_point(tip_radius, spacing, normal_load, work_of_adhesion, loss_fraction,
                 shear_strength, hydration, countersurface_modulus) -> dict | None:
    """The inputs as the levels take them (:func:`_levels`) when every one given is a Python
    float inside its range (:data:`INPUT_RANGES`; tau, the reading and the countersurface may
    be None), else None: the general path then checks them, and says what is wrong."""
    point = {"r": tip_radius, "lam": spacing, "f": normal_load, "w": work_of_adhesion,
             "beta": loss_fraction, "tau": shear_strength, "h": hydration,
             "e_cs": countersurface_modulus}
    for key, value in point.items():
        if type(value) is not float:
            if value is None and key in _OPTIONAL:
                continue
            return None
        minimum, maximum, min_inclusive = _POINT_RANGES[key]
        if not (value >= minimum if min_inclusive else value > minimum) or value > maximum:
            return None
    return point


def _limit_values(fp: Fingerpad, hydration) -> dict:
    """The constants the validity limits compare with: the ridge width 2 a1, and the range of
    the hydration data when a reading is given."""
    limits = {"ridge_width": 2.0 * fp.ridge_half_width}
    if hydration is not None:
        limits["hydration_range"] = HYDRATION_DATA_RANGE
    return limits


def _scalar_result(options, per_point: dict, depth: float, checked: ChainInputs | None,
                   limits: dict, inputs: dict) -> FingerTextureResult:
    """The result of scalar inputs: the levels in Python floats (:func:`_scalar_levels`), the
    validity limits and the result checks on those floats, here. The friction coefficient and
    tau are stored as numpy scalars (as the fields of arrays are arrays); every other value
    the levels computed is kept, as the float the checks saw, in the result's scratch, and a
    field is made a numpy scalar from it when first read (``results.ResultMixin``). A copy by
    ``dataclasses.replace`` has no scratch: its fields follow from its own stored fields.
    ``checked`` is None for plain numbers in range (they have no non-finite element)."""
    values = _scalar_levels(options, per_point, plain=checked is None)
    flags = evaluate_limits(inputs=checked, **_limit_quantities(values, depth, per_point["h"]),
                            **limits)
    flags = evaluate_results(flags, friction_coefficient=values["friction_coefficient"],
                             friction_force=values["friction_force"],
                             contact_ratio=values["contact_ratio"],
                             real_contact_area=values["real_contact_area"])
    numbers = {k: np.float64(v) if type(v) is float else v   # a copy derives as numpy does
               for k, v in per_point.items()}
    return FingerTextureResult.with_known(
        {"_scratch": values, "_results_checked": True},
        friction_coefficient=np.float64(values["friction_coefficient"]),
        shear_strength=np.float64(values["shear_strength"]), validity_flags=flags,
        inputs=inputs, _sources=_derivation_sources(options, numbers))


#: The per-point inputs of :func:`_levels` by the names of :data:`RULES`.
_INPUT_NAMES = {"r": "tip_radius", "lam": "spacing", "f": "normal_load",
                "w": "work_of_adhesion", "beta": "loss_fraction", "h": "hydration",
                "e_cs": "countersurface_modulus"}
#: :data:`INPUT_RANGES` by those keys (and tau's), for :func:`_plain_point`: (minimum,
#: maximum, minimum allowed), the maximum finite (an infinite input takes the general path).
_POINT_RANGES = {key: (minimum, sys.float_info.max if maximum is None else maximum,
                       min_inclusive)
                 for key in (*_INPUT_NAMES, "tau")
                 for _unit, minimum, maximum, min_inclusive
                 in [INPUT_RANGES[_INPUT_NAMES.get(key, "shear_strength")]]}
#: The per-point inputs that may be absent (None).
_OPTIONAL = frozenset({"tau", "h", "e_cs"})


def _derivation_sources(options, per_point: dict, given: dict | None = None,
                        copies: dict | None = None) -> dict:
    """What the derived fields of a result follow from besides its stored fields (the
    arguments of :data:`RULES` that are inputs or constants), under the names of ``RULES``.

    An input that is the caller's array is copied (``copies``: those :func:`_blocks` copied
    block by block; the others here): a caller changing its array later does not change a
    field derived later.
    """
    fp, _law, applied, _at_contact = options
    sources = {"ridge_area_ratio": fp.ridge_area_ratio, "finger": fp}
    if applied:
        sources["deformation_load_ratio"] = 1.0             # Eq 3.9 as printed: F_def = F
    for key, name in _INPUT_NAMES.items():
        if given is None:               # numbers: nothing of the caller's to copy
            sources[name] = per_point[key]
        else:
            sources[name] = copies[name] if name in copies else _own(per_point[key], given[name])
    return sources


def _shares(value, original) -> bool:
    """True if ``value`` (a checked input) is an array that shares memory with the
    caller's ``original`` (an array, or a buffer numpy reads in place)."""
    return (isinstance(value, np.ndarray) and value.ndim > 0 and original is not None
            and not isinstance(original, (str, float, int))
            and np.may_share_memory(value, np.asarray(original)))


def _own(value, original):
    """``value`` (a checked input), copied if it shares memory with the caller's ``original``
    (:func:`_shares`)."""
    return value.copy() if _shares(value, original) else value


def _scalar_levels(options, per_point: dict, plain: bool = False) -> dict:
    """:func:`_levels` for scalar inputs, in Python floats: the same level functions, which
    compute plain floats with Python's arithmetic (and ``math``) where numpy's functions on
    0-d values would cost a microsecond each (``units.check_array`` inside ``validated``
    passes a float through). The results agree with numpy's to an ulp per power (numpy's
    vectorised ``power`` and libm's ``pow`` round differently in about 5% of cases).

    Where a float operation fails (an overflow that numpy would give as inf, a division by
    zero) the levels run again on numpy scalars, whose inf and NaN the flags then mark.
    ``plain``: the inputs are Python floats already (:func:`_plain_point`)."""
    floats = per_point if plain else {k: v if v is None or type(v) is float else float(v)
                                      for k, v in per_point.items()}
    try:
        values = _levels(options, **floats)
    except (OverflowError, ZeroDivisionError, ValueError):
        values = None
    if values is None or type(values["friction_coefficient"]) is complex:   # not in range
        numeric = {k: np.float64(v) if type(v) is float else v for k, v in per_point.items()}
        return _levels(options, **numeric)
    return values


def _wanted_fields(fields) -> tuple:
    """The names of ``fields`` (``finger_on_texture(fields=)``), checked."""
    if fields is None:
        return ()
    if isinstance(fields, str):
        return _DERIVED_FIELDS if fields == "all" else _wanted_fields([fields])
    wanted = tuple(fields)
    known = FingerTextureResult.units()
    unknown = [k for k in wanted if k not in known or k == "validity_flags"]
    if unknown:
        raise InputError(f"fields = {', '.join(map(repr, unknown))}: not a result field "
                         f"(expected 'all' or names among {', '.join(known)})")
    return wanted


def _limit_quantities(values: dict, depth, hydration) -> dict:
    """The quantities of ``values`` (the levels' results, or a block of them) that the
    validity limits test (``validity.evaluate_limits``)."""
    q = {k: values[k] for k in ("contact_ratio", "relative_indentation",
                                "indentation_over_radius", "spacing", "tip_radius",
                                "asperity_indentation")}
    q.update(saddle_depth=depth, fingerpad_load=values["normal_load"])
    if hydration is not None:
        q["hydration"] = hydration
    return q


def _blocks(options, per_point: dict, shape: tuple, size: int, depth, checked: ChainInputs,
            limits: dict, wanted: tuple, given: dict):
    """The levels over a large input in blocks small enough for the processor's cache, each
    block's validity limits and result checks made on it there.

    The stored fields (:data:`_STORED`), the derived ones in ``wanted`` and those of
    :func:`_kept` are written out, as rows of one allocation; the other derived ones are
    computed when read (:data:`RULES`). The inputs that are the caller's arrays (of the whole shape)
    are copied into rows of another allocation, each block while it is in the cache: the
    derived fields follow from the copies (:func:`_derivation_sources`).

    Returns
    -------
    tuple
        (stored fields by name, each of ``shape``; the derived fields written; the int64
        validity flags of ``shape``; the copies of the caller's input arrays, by the names of
        :data:`RULES`).
    """
    law = options[1]
    flat = {k: v if v is None or np.ndim(v) == 0 else
            np.ascontiguousarray(np.broadcast_to(v, shape)).reshape(-1)
            for k, v in per_point.items()}
    if not isinstance(depth, float) and np.ndim(depth):
        depth = np.ascontiguousarray(np.broadcast_to(depth, shape)).reshape(-1)
    fields = [k for k in _STORED if not (k == "shear_strength" and law is None
                                         and np.ndim(per_point["tau"]) == 0)]
    for k in wanted + _kept(per_point):
        if k in _DERIVED_FIELDS and k not in fields:
            fields.append(k)
    copied = [k for k in _INPUT_NAMES if np.shape(per_point[k]) == shape
              and _shares(per_point[k], given[_INPUT_NAMES[k]])]
    rows = dict(zip(fields, np.empty((len(fields), size)), strict=True))
    if copied:      # an allocation of their own: a field kept alone does not keep them
        rows.update(zip([_INPUT_NAMES[k] for k in copied], np.empty((len(copied), size)),
                        strict=True))
    flags = np.zeros(size, np.int64)
    if checked.non_finite:      # the non-finite inputs, once (none: no mask of zeros made)
        flags[:] = np.broadcast_to(evaluate_limits(inputs=checked), shape).reshape(-1)
    for start in range(0, size, _BLOCK):
        block = slice(start, start + _BLOCK)
        part = {k: v if v is None or np.ndim(v) == 0 else v[block] for k, v in flat.items()}
        values = _levels(options, **part)
        with validated():       # a wanted field the levels do not compute, by its rule
            for k, row in rows.items():     # (and the inputs copied, under their names)
                row[block] = values[k] if k in values else resolve_derived(k, values, RULES)
        q = _limit_quantities(values, depth if np.ndim(depth) == 0 else depth[block],
                              part["h"])
        here = add_limits(flags[block], **q, **limits)      # in place, where violated
        with_results = evaluate_results(
            here, friction_coefficient=values["friction_coefficient"],
            friction_force=values["friction_force"], contact_ratio=values["contact_ratio"],
            real_contact_area=values["real_contact_area"])
        if with_results is not here:
            flags[block] = with_results
    rows = {k: v.reshape(shape) for k, v in rows.items()}
    stored = {k: rows.pop(k) for k in fields if k in _STORED}
    copies = {_INPUT_NAMES[k]: rows.pop(_INPUT_NAMES[k]) for k in copied}
    return stored, rows, flags.reshape(shape), copies


def _kept(per_point: dict) -> tuple:
    """The derived fields a large result stores although :data:`RULES` could derive them:
    those whose function iterates over the whole array (the series contact radius against a
    compliant countersurface stops when its largest step over the array is small,
    ``contact.compliant``), so that computed again over the whole shape they could differ in
    the last bits from what the blocks' checks saw. Closed forms (powers, square roots, the
    four operations) give each element the same bits in a block as in the whole array; so
    does the series radius on a rigid countersurface (a softened stratum corneum alone),
    which is the closed form of Paper C Eq 23 with the softened C_i."""
    if per_point["e_cs"] is not None:
        return "ridge_contact_area", "asperity_contact_radius"
    return ()


#: Points computed together when the inputs are large: a block's intermediate arrays stay in
#: the processor's cache (each level function is called once per block).
_BLOCK = 16384
#: The fields a large result stores (the others follow by :data:`RULES` when read).
_STORED = ("friction_coefficient", "shear_strength")


def _levels(options, r, lam, f, w, beta, tau, h, e_cs) -> dict:
    """The chain's levels 1-6 on checked inputs (or a block of them): the stored fields
    (:data:`_STORED`), the derived ones the validity checks read, and the inputs, under the
    names of :data:`RULES`.

    Each step is computed by the function that holds its equation, inside
    :class:`~tactile_friction.units.validated` (the inputs were checked at the boundary; the
    levels do not check them again), and each derived quantity as its rule in :data:`RULES`
    computes it (the same function of the same arguments: a test holds them equal).
    """
    fp, law, applied, at_contact = options
    with validated():
        a1 = _ridge_contact_area(fp, f, e_cs)                 # Eq 3.5 (A0: Eq 3.2-3.3)
        n = asperities_in_contact(a1, lam)                    # Eq 3.6 (square texture)
        f_adh_i = pull_off_force(r, w)                        # Eq 2.23
        f_app_i = _asperity_apparent_load(f, n, f_adh_i)      # Eq 2.25 at F_i = F / N
        a_ref = _asperity_contact_radius(r, f_app_i, fp, None, None)  # Paper C Eq 23
        if h is None and e_cs is None:
            a_i = a_ref
        else:                                                 # softened SC, compliant surface
            a_i = _asperity_contact_radius(r, f_app_i, fp, h, e_cs)
        f_app = n * f_app_i
        real_area = _spots_area(n, a_i)                       # N circular spots
        # a constant tau stays as given (a number or an array): the products broadcast it
        if law is not None:     # a law on the contact, or on the calibrated one (the finger's
            area = real_area if at_contact or a_i is a_ref else _spots_area(n, a_ref)  # own SC)
            tau = law.evaluate(area, f, adhesive_load=f_app)
        rel = a_i / r                                         # Eq 3.8 step by step
        delta_i = jkr_indentation_from_contact_radius(r, a_i, f, f_app)   # Paper C Eq 13
        load_ratio = 1.0 if applied else f_app / f            # Eq 3.9 as printed: F_def = F
        mu_adh = _adhesion_coefficient(tau, real_area, f)     # Eq 2.3 / F
        mu_def = deformation_friction_force(beta, rel, load_ratio)    # Eq 2.4 / F
        mu = mu_adh + mu_def                                  # Eq 2.1-2.2, 3.9
        a0 = a1 / fp.ridge_area_ratio                         # A0 = A1 / (2 a1 eta)
    return {"tip_radius": r, "spacing": lam, "normal_load": f, "work_of_adhesion": w,
            "loss_fraction": beta, "ridge_area_ratio": fp.ridge_area_ratio, "finger": fp,
            "hydration": h, "countersurface_modulus": e_cs,
            "ridge_contact_area": a1, "asperities_in_contact": n,
            "asperity_adhesion_force": f_adh_i, "asperity_apparent_load": f_app_i,
            "asperity_contact_radius": a_i,
            "apparent_load": f_app, "real_contact_area": real_area, "shear_strength": tau,
            "relative_indentation": rel, "asperity_indentation": delta_i,
            "indentation_over_radius": delta_i / r, "deformation_load_ratio": load_ratio,
            "adhesion_friction_coefficient": mu_adh,
            "deformation_friction_coefficient": mu_def, "friction_coefficient": mu,
            "friction_force": mu * f, "apparent_contact_area": a0,
            "contact_ratio": real_area / a0}                # Eq 3.7 step by step
