r"""Two-term friction and interfacial shear-strength laws.

Thesis Ch 2.1 Eq 2.1-2.4 (Paper A Eq 9-13): friction force as an adhesion term (shear
strength times real contact area) plus a viscoelastic deformation term; Paper A Eq 11-12 for
the shear strength; Ch 4.2 Eq 4.2-4.3 (Paper D Eq 13-15, Paper E Eq 9-10) for the measured
(apparent) against the real coefficient of friction. Pure functions are vectorised, SI, NaN
passes through.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .units import InputError, as_si, check_array

__all__ = [
    "ConstantShear", "PressureDependentShear", "SHEAR_LAWS", "ShearLaw", "ViscousFilmShear",
    "adhesion_friction_force", "apparent_friction_coefficient", "deformation_friction_force",
    "friction_coefficient", "lipid_film_thickness", "pressure_dependent_shear_strength",
    "real_friction_coefficient", "two_term_friction_force", "viscous_shear_strength",
]


def adhesion_friction_force(shear_strength, real_contact_area):
    r"""Adhesion term, Eq 2.3 (Paper A Eq 10): :math:`F_{\mu,adh} = \tau A_{real}` [N].

    Parameters
    ----------
    shear_strength : array_like
        Interfacial shear strength tau [Pa], >= 0.
    real_contact_area : array_like
        Real contact area [m^2], >= 0.
    """
    tau = check_array(shear_strength, "shear_strength", "Pa", min_inclusive=True)
    area = check_array(real_contact_area, "real_contact_area", "m^2", min_inclusive=True)
    return tau * area


def deformation_friction_force(loss_fraction, relative_indentation, normal_load):
    r"""Deformation term, Eq 2.4: :math:`F_{\mu,def} = \tfrac{3}{16}\beta\,(a/R)\,F` [N].

    Paper A Eq 13 writes :math:`\delta/a`; for a Hertz contact :math:`\delta = a^2/R`, so
    :math:`\delta/a = a/R` and the two are the same.

    Parameters
    ----------
    loss_fraction : array_like
        Viscoelastic loss fraction beta [-], in [0, 1].
    relative_indentation : array_like
        a/R [-], >= 0.
    normal_load : array_like
        Load F the term multiplies [N], >= 0.
    """
    beta = check_array(loss_fraction, "loss_fraction", "", minimum=0.0, maximum=1.0,
                       min_inclusive=True)
    rel = check_array(relative_indentation, "relative_indentation", "", min_inclusive=True)
    f = check_array(normal_load, "normal_load", "N", min_inclusive=True)
    return 3.0 / 16.0 * beta * rel * f


def two_term_friction_force(shear_strength, real_contact_area, loss_fraction,
                            relative_indentation, normal_load):
    r"""Two-term friction force, Eq 2.2 with 2.3-2.4 (Eq 2.28, 3.9) [N].

    .. math:: F_\mu = \tau A_{real} + \tfrac{3}{16}\beta\,\frac{a}{R}\,F
    """
    return (adhesion_friction_force(shear_strength, real_contact_area)
            + deformation_friction_force(loss_fraction, relative_indentation, normal_load))


def friction_coefficient(friction_force, normal_load):
    r"""Coefficient of friction, Eq 2.1 (Eq 4.1 context): :math:`\mu = F_\mu/F` [-].

    Parameters
    ----------
    friction_force : array_like
        Friction force F_mu [N], >= 0.
    normal_load : array_like
        Normal load F [N], > 0.
    """
    fm = check_array(friction_force, "friction_force", "N", min_inclusive=True)
    f = check_array(normal_load, "normal_load", "N")
    return fm / f


def apparent_friction_coefficient(real_coefficient, adhesion_force, normal_load):
    r"""Measured (apparent) coefficient from the real one, Eq 4.3: :math:`\mu = \mu_{real}(1 + F_{adh}/F_n)`.

    Parameters
    ----------
    real_coefficient : array_like
        mu_real [-], >= 0.
    adhesion_force : array_like
        Total normal adhesion force F_adh [N], >= 0.
    normal_load : array_like
        Applied normal load F_n [N], > 0.
    """
    mu = check_array(real_coefficient, "real_coefficient", "", min_inclusive=True)
    fa = check_array(adhesion_force, "adhesion_force", "N", min_inclusive=True)
    f = check_array(normal_load, "normal_load", "N")
    return mu * (1.0 + fa / f)


def real_friction_coefficient(measured_coefficient, adhesion_force, normal_load):
    r"""Real coefficient from the measured one, Eq 4.3 inverted: :math:`\mu_{real} = \mu/(1 + F_{adh}/F_n)`.

    Parameters
    ----------
    measured_coefficient : array_like
        mu = F_mu/F_n as measured [-], >= 0.
    adhesion_force : array_like
        Predicted total adhesion force F_adh [N], >= 0.
    normal_load : array_like
        Applied normal load F_n [N], > 0.
    """
    mu = check_array(measured_coefficient, "measured_coefficient", "", min_inclusive=True)
    fa = check_array(adhesion_force, "adhesion_force", "N", min_inclusive=True)
    f = check_array(normal_load, "normal_load", "N")
    return mu / (1.0 + fa / f)


def pressure_dependent_shear_strength(intrinsic_shear_strength, pressure_coefficient, pressure):
    r"""Pressure-dependent shear strength, Paper A Eq 12: :math:`\tau = \tau_0 + \alpha p` [Pa].

    Parameters
    ----------
    intrinsic_shear_strength : array_like
        tau_0 [Pa], >= 0.
    pressure_coefficient : array_like
        alpha [-], >= 0.
    pressure : array_like
        Mean contact pressure p [Pa], >= 0 (Paper A: applied load over real contact area).
    """
    t0 = check_array(intrinsic_shear_strength, "intrinsic_shear_strength", "Pa",
                     min_inclusive=True)
    al = check_array(pressure_coefficient, "pressure_coefficient", "", min_inclusive=True)
    p = check_array(pressure, "pressure", "Pa", min_inclusive=True)
    return t0 + al * p


def viscous_shear_strength(viscosity, sliding_velocity, film_thickness):
    r"""Shear of a viscous lipid film, Paper A Eq 11: :math:`\tau = \eta\,v/t` [Pa].

    Parameters
    ----------
    viscosity : array_like
        Dynamic viscosity of the lipid film [Pa s], > 0 (Paper A: about 0.17 Pa s).
    sliding_velocity : array_like
        Sliding velocity v [m/s], >= 0.
    film_thickness : array_like
        Film thickness t [m], > 0 (see :func:`lipid_film_thickness`).
    """
    eta = check_array(viscosity, "viscosity", "Pa*s")
    v = check_array(sliding_velocity, "sliding_velocity", "m/s", min_inclusive=True)
    t = check_array(film_thickness, "film_thickness", "m")
    return eta * v / t


def lipid_film_thickness(surface_lipid_content, density=900.0):
    r"""Lipid film thickness from the skin surface lipid content, Paper A (text at Eq 11) [m].

    :math:`t = SSL/\rho`: Paper A quotes SSL = 1.5-4 ug/cm^2 (1.5e-5 to 4e-5 kg/m^2, the text
    prints "um/cm^2", read as a mass per area since a density is given) and
    rho = 0.9 g/cm^3.

    Parameters
    ----------
    surface_lipid_content : array_like
        Lipid mass per skin area [kg/m^2], > 0.
    density : array_like, optional
        Lipid density [kg/m^3], > 0; 900 kg/m^3 (Paper A).
    """
    ssl = check_array(surface_lipid_content, "surface_lipid_content", "kg/m^2")
    rho = check_array(density, "density", "kg/m^3")
    return ssl / rho


# -- shear-strength laws as small objects (used by the model chains and calibration) ----------


class ShearLaw:
    """A shear-strength law tau(real_contact_area, normal_load) [Pa]."""

    name = "abstract"

    def shear_strength(self, real_contact_area, normal_load):  # pragma: no cover - interface
        raise NotImplementedError

    def parameters(self) -> dict[str, float]:  # pragma: no cover - interface
        raise NotImplementedError


@dataclass(frozen=True)
class ConstantShear(ShearLaw):
    """Constant interfacial shear strength tau [Pa] (the thesis's reading, Ch 4.2)."""

    shear_strength_value: float
    name = "constant"

    def __post_init__(self):
        object.__setattr__(self, "shear_strength_value",
                           float(as_si(self.shear_strength_value, "shear_strength", "Pa",
                                       min_inclusive=True)))

    def shear_strength(self, real_contact_area, normal_load):
        shape = np.broadcast_shapes(np.shape(real_contact_area), np.shape(normal_load))
        return np.full(shape, self.shear_strength_value)

    def parameters(self):
        return {"shear_strength": self.shear_strength_value}


@dataclass(frozen=True)
class PressureDependentShear(ShearLaw):
    """tau = tau_0 + alpha p with p = applied load / real contact area (Paper A Eq 12)."""

    intrinsic_shear_strength: float
    pressure_coefficient: float
    name = "pressure"

    def __post_init__(self):
        object.__setattr__(self, "intrinsic_shear_strength", float(as_si(
            self.intrinsic_shear_strength, "intrinsic_shear_strength", "Pa",
            min_inclusive=True)))
        object.__setattr__(self, "pressure_coefficient", float(as_si(
            self.pressure_coefficient, "pressure_coefficient", "", min_inclusive=True)))

    def shear_strength(self, real_contact_area, normal_load):
        with np.errstate(divide="ignore", invalid="ignore"):
            p = np.asarray(normal_load, dtype=float) / np.asarray(real_contact_area, dtype=float)
        return pressure_dependent_shear_strength(self.intrinsic_shear_strength,
                                                 self.pressure_coefficient, p)

    def parameters(self):
        return {"intrinsic_shear_strength": self.intrinsic_shear_strength,
                "pressure_coefficient": self.pressure_coefficient}


@dataclass(frozen=True)
class ViscousFilmShear(ShearLaw):
    """tau = eta v / t of a sheared lipid film (Paper A Eq 11)."""

    viscosity: float = 0.17
    sliding_velocity: float = 0.01
    film_thickness: float = 1.5e-5 / 900.0
    name = "viscous"

    def __post_init__(self):
        object.__setattr__(self, "viscosity", float(as_si(self.viscosity, "viscosity",
                                                          "Pa*s")))
        object.__setattr__(self, "sliding_velocity", float(as_si(
            self.sliding_velocity, "sliding_velocity", "m/s", min_inclusive=True)))
        object.__setattr__(self, "film_thickness", float(as_si(self.film_thickness,
                                                               "film_thickness", "m")))

    def shear_strength(self, real_contact_area, normal_load):
        shape = np.broadcast_shapes(np.shape(real_contact_area), np.shape(normal_load))
        tau = viscous_shear_strength(self.viscosity, self.sliding_velocity, self.film_thickness)
        return np.full(shape, float(tau))

    def parameters(self):
        return {"viscosity": self.viscosity, "sliding_velocity": self.sliding_velocity,
                "film_thickness": self.film_thickness}


SHEAR_LAWS = {"constant": ConstantShear, "pressure": PressureDependentShear,
              "viscous": ViscousFilmShear}


def shear_law(name: str, **parameters) -> ShearLaw:
    """Build a shear law by name (``constant``, ``pressure``, ``viscous``)."""
    try:
        cls = SHEAR_LAWS[name]
    except KeyError:
        raise InputError(f"shear_law = {name!r} is unknown: expected one of "
                         f"{', '.join(SHEAR_LAWS)}") from None
    return cls(**parameters)
