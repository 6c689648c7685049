r"""Model system: a polypropylene ball on a regular texture (Paper C Sec 2, Eq 7-16, Table 1).

Constant modulus (the PP ball against steel), Hertz macro contact of the ball, N = A0/lambda^2
asperities (Eq 7), F_i = F/N (Eq 8), JKR per asperity (Eq 9-13), A_real = pi a_i^2 N (Eq 14),
contact ratio and relative indentation in closed form (Eq 15-16) with F_app = N F_app,i.

The chain computes each step with the function holding its equation: ``contact.hertz``
(``reduced_modulus`` Eq 6, ``hertz_contact_radius`` for the ball, Eq 4, and for an asperity
under its apparent load, Eq 12), ``contact.jkr`` (``pull_off_force`` Eq 9, ``apparent_load``
Eq 11, ``jkr_indentation_from_contact_radius`` Eq 13), ``friction`` (``adhesion_friction_force``,
``deformation_friction_force``, ``friction_coefficient``) and ``validity.evaluate_limits``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..bodies.texture import asperities_in_contact
from ..contact.hertz import hertz_contact_radius
from ..contact.hertz import reduced_modulus as combined_reduced_modulus
from ..contact.jkr import apparent_load, jkr_indentation_from_contact_radius, pull_off_force
from ..data import read_table
from ..friction import adhesion_friction_force, deformation_friction_force, friction_coefficient
from ..results import ResultMixin, quantity_field
from ..units import check_array
from ..validity import check_chain_input, evaluate_limits

__all__ = ["BALL_ON_DISK", "BallTextureResult", "ball_contact_ratio_closed_form",
           "ball_on_texture", "ball_relative_indentation_closed_form"]

#: Paper C Table 1 (``data/ball_on_disk.csv``): steel 210 GPa / 0.3, PP 1.5 GPa / 0.45, ball
#: radius 3 mm, 0.1 N, W12 = 60 mN/m.
BALL_ON_DISK = {row["parameter"]: float(row["value"]) for row in read_table("ball_on_disk")}


def ball_contact_ratio_closed_form(tip_radius, spacing, apparent_load_total,
                                   apparent_contact_area, reduced_modulus):
    r"""Paper C Eq 15: :math:`A_{real}/A_0 = \pi(3/(4E^*))^{2/3}(R/\lambda)^{2/3}(F_{app}/A_0)^{2/3}`.

    Parameters
    ----------
    tip_radius : array_like
        Asperity tip radius R [m], > 0.
    spacing : array_like
        Asperity spacing lambda [m], > 0.
    apparent_load_total : array_like
        Total apparent load F_app = N F_app,i [N], >= 0.
    apparent_contact_area : array_like
        Apparent contact area A0 of the ball [m^2], > 0.
    reduced_modulus : array_like
        E* of the ball on the texture [Pa], > 0.
    """
    r = check_array(tip_radius, "tip_radius", "m")
    lam = check_array(spacing, "spacing", "m")
    e = check_array(reduced_modulus, "reduced_modulus", "Pa")
    return (np.pi * (0.75 / e) ** (2 / 3) * (r / lam) ** (2 / 3)
            * (np.asarray(apparent_load_total) / np.asarray(apparent_contact_area)) ** (2 / 3))


def ball_relative_indentation_closed_form(tip_radius, spacing, apparent_load_total,
                                          apparent_contact_area, reduced_modulus):
    r"""Paper C Eq 16: :math:`a_i/R = (3/(4E^*))^{1/3}(\lambda/R)^{2/3}(F_{app}/A_0)^{1/3}`.

    Follows from Eq 7, 8 and 12 with :math:`F_{app,i} = F_{app}\lambda^2/A_0`; Eq 15 is
    :math:`N\pi a_i^2/A_0`. Both are checked against the step-by-step chain in the tests.

    Parameters
    ----------
    tip_radius : array_like
        Asperity tip radius R [m], > 0.
    spacing : array_like
        Asperity spacing lambda [m], > 0.
    apparent_load_total : array_like
        Total apparent load F_app = N F_app,i [N], >= 0.
    apparent_contact_area : array_like
        Apparent contact area A0 of the ball [m^2], > 0.
    reduced_modulus : array_like
        E* of the ball on the texture [Pa], > 0.
    """
    r = check_array(tip_radius, "tip_radius", "m")
    lam = check_array(spacing, "spacing", "m")
    e = check_array(reduced_modulus, "reduced_modulus", "Pa")
    return ((0.75 / e) ** (1 / 3) * (lam / r) ** (2 / 3)
            * (np.asarray(apparent_load_total) / np.asarray(apparent_contact_area)) ** (1 / 3))


@dataclass(frozen=True)
class BallTextureResult(ResultMixin):
    """Result of :func:`ball_on_texture`."""

    reduced_modulus: np.ndarray = quantity_field("Pa", "E*, Eq 6 (Table 1)")
    apparent_contact_area: np.ndarray = quantity_field("m^2", "A0 = pi a0^2, Eq 4")
    asperities_in_contact: np.ndarray = quantity_field("1", "N = A0/lambda^2, Eq 7")
    asperity_load: np.ndarray = quantity_field("N", "F_i = F/N, Eq 8")
    asperity_contact_radius: np.ndarray = quantity_field("m", "a_i, Eq 12")
    asperity_indentation: np.ndarray = quantity_field("m", "delta_i, Eq 13")
    real_contact_area: np.ndarray = quantity_field("m^2", "A_real = pi a_i^2 N, Eq 14")
    contact_ratio: np.ndarray = quantity_field("1", "A_real/A0, Eq 15")
    relative_indentation: np.ndarray = quantity_field("1", "a_i/R, Eq 16")
    apparent_load: np.ndarray = quantity_field("N", "N F_app,i")
    adhesion_friction_coefficient: np.ndarray = quantity_field("1", "tau A_real / F")
    deformation_friction_coefficient: np.ndarray = quantity_field("1", "3/16 beta a_i/R")
    friction_coefficient: np.ndarray = quantity_field("1", "two-term mu")
    validity_flags: np.ndarray = quantity_field("1", "bit mask of validity.LIMITS")
    inputs: dict = None  # type: ignore[assignment]


def ball_on_texture(tip_radius, spacing, normal_load=None, *, ball_radius=None,
                    work_of_adhesion=None, shear_strength=0.0, loss_fraction=0.0,
                    reduced_modulus=None) -> BallTextureResult:
    """PP ball on a texture, Paper C Eq 7-16 (defaults: Table 1).

    Inputs broadcast together. A NaN or infinite element of an input gives NaN results in that
    element only, marked invalid with the warning ``"<parameter> is not finite"``
    (:func:`tactile_friction.validity.check_chain_input` and
    :func:`~tactile_friction.validity.evaluate_limits`); the other elements are unaffected.

    Parameters
    ----------
    tip_radius, spacing : array_like
        R and lambda [m], > 0.
    normal_load : array_like
        F [N], > 0; 0.1 N (Table 1) when None.
    ball_radius : float
        R0 [m]; 3 mm (Table 1) when None.
    work_of_adhesion : array_like
        W12 [N/m]; 60 mN/m (Table 1) when None.
    shear_strength : array_like
        tau [Pa] for the adhesion term (Paper C quotes 250-300 MPa); 0 by default.
    loss_fraction : array_like
        beta [-] for the deformation term; 0 by default.
    reduced_modulus : float, optional
        E* [Pa]; from Table 1 (steel on PP) by default.
    """
    normal_load = BALL_ON_DISK["normal_load"] if normal_load is None else normal_load
    ball_radius = BALL_ON_DISK["ball_radius"] if ball_radius is None else ball_radius
    if work_of_adhesion is None:
        work_of_adhesion = BALL_ON_DISK["work_of_adhesion"]
    # the boundary: ranges checked once, non-finite elements made NaN (flagged below)
    r = check_chain_input(tip_radius, "tip_radius", "m")
    lam = check_chain_input(spacing, "spacing", "m")
    f = check_chain_input(normal_load, "normal_load", "N")
    r0 = check_chain_input(ball_radius, "ball_radius", "m")
    w = check_chain_input(work_of_adhesion, "work_of_adhesion", "N/m", min_inclusive=True)
    tau = check_chain_input(shear_strength, "shear_strength", "Pa", min_inclusive=True)
    beta = check_chain_input(loss_fraction, "loss_fraction", "", minimum=0.0, maximum=1.0,
                             min_inclusive=True)
    if reduced_modulus is None:
        e = combined_reduced_modulus(BALL_ON_DISK["steel_modulus"], BALL_ON_DISK["steel_poisson"],
                                     BALL_ON_DISK["ball_modulus"], BALL_ON_DISK["ball_poisson"])
    else:
        e = check_chain_input(reduced_modulus, "reduced_modulus", "Pa")
    a0 = hertz_contact_radius(r0, f, e)                          # Eq 4 (Eq 2.5)
    area0 = np.pi * a0**2
    n = asperities_in_contact(area0, lam)                        # Eq 7
    f_i = f / n                                                  # Eq 8
    f_app_i = apparent_load(f_i, pull_off_force(r, w))           # Eq 9, 11
    a_i = hertz_contact_radius(r, f_app_i, e)                    # Eq 12: Hertz under F_app
    delta_i = jkr_indentation_from_contact_radius(r, a_i, f_i, f_app_i)   # Eq 13
    real = np.pi * a_i**2 * n                                    # Eq 14
    ratio = real / area0                                         # Eq 15
    rel = a_i / r                                                # Eq 16
    mu_adh = friction_coefficient(adhesion_friction_force(tau, real), f)          # Eq 2.3
    mu_def = friction_coefficient(deformation_friction_force(beta, rel, f), f)    # Eq 2.4
    flags = evaluate_limits(
        inputs={"tip_radius": r, "spacing": lam, "normal_load": f, "work_of_adhesion": w,
                "ball_radius": r0, "reduced_modulus": e, "shear_strength": tau,
                "loss_fraction": beta},
        contact_ratio=ratio, relative_indentation=rel, indentation_over_radius=delta_i / r,
        spacing=lam, tip_radius=r)
    shape = np.shape(flags)         # the broadcast shape of every input

    def full(x):
        return x if np.shape(x) == shape else np.broadcast_to(x, shape)

    return BallTextureResult(
        reduced_modulus=full(e), apparent_contact_area=full(area0),
        asperities_in_contact=full(n), asperity_load=full(f_i),
        asperity_contact_radius=full(a_i), asperity_indentation=full(delta_i),
        real_contact_area=full(real), contact_ratio=full(ratio),
        relative_indentation=full(rel), apparent_load=full(n * f_app_i),
        adhesion_friction_coefficient=full(mu_adh), deformation_friction_coefficient=full(mu_def),
        friction_coefficient=full(mu_adh + mu_def), validity_flags=flags,
        inputs={"tip_radius": tip_radius, "spacing": spacing, "normal_load": normal_load,
                "ball_radius": ball_radius, "work_of_adhesion": work_of_adhesion,
                "shear_strength": shear_strength, "loss_fraction": loss_fraction})
