r"""Two-term friction and interfacial shear-strength laws.

Thesis Ch 2.1 Eq 2.1-2.4 (Paper A Eq 9-13): friction force as an adhesion term (shear
strength times real contact area) plus a viscoelastic deformation term; Paper A Eq 11-12 for
the shear strength; Ch 4.2 Eq 4.2-4.3 (Paper D Eq 13-15, Paper E Eq 9-10) for the measured
(apparent) against the real coefficient of friction. Pure functions are vectorised, SI, NaN
passes through.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from .units import InputError, as_si, check_array, validated

__all__ = [
    "AdhesivePressureShear", "ConstantShear", "EffectiveLoadFriction", "LawParameter",
    "PressureDependentShear", "SHEAR_LAWS", "ShearLaw", "ViscousFilmShear",
    "adhesion_friction_force", "apparent_friction_coefficient", "deformation_friction_force",
    "friction_coefficient", "lipid_film_thickness", "pressure_dependent_shear_strength",
    "real_friction_coefficient", "shear_law", "two_term_friction_force",
    "viscous_shear_strength",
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
    return 3.0 / 16.0 * beta * f * rel      # the scalars first: one array operation for them


def two_term_friction_force(shear_strength, real_contact_area, loss_fraction,
                            relative_indentation, normal_load):
    r"""Two-term friction force, Eq 2.2 with 2.3-2.4 (Eq 2.28, 3.9) [N].

    .. math:: F_\mu = \tau A_{real} + \tfrac{3}{16}\beta\,\frac{a}{R}\,F

    Parameters
    ----------
    shear_strength : array_like
        Interfacial shear strength tau [Pa], >= 0.
    real_contact_area : array_like
        Real contact area A_real [m^2], >= 0.
    loss_fraction : array_like
        Viscoelastic loss fraction beta [-], 0 to 1.
    relative_indentation : array_like
        Contact radius over asperity radius a/R [-], >= 0.
    normal_load : array_like
        Normal load F [N], >= 0.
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


# -- shear-strength laws as small objects: the one registry of law names and parameters ------


@dataclass(frozen=True)
class LawParameter:
    """One parameter of a shear-strength law: its unit, valid range and fitting bounds.

    ``fitted`` parameters are those ``tactile fit`` adjusts (from ``initial`` within
    ``lower``-``upper``); the others keep their default (the value the source gives) during a fit.
    """

    name: str
    unit: str                  # SI unit, "" for a number
    description: str
    initial: float             # start of a fit [SI]
    lower: float               # fit bounds [SI]
    upper: float
    min_inclusive: bool = True  # whether zero is a valid value
    fitted: bool = True


class ShearLaw:
    """A shear-strength law tau(real_contact_area, normal_load) [Pa].

    Subclasses are frozen dataclasses whose fields are exactly their :attr:`PARAMETERS`, so that
    ``shear_law(law.name, **law.parameters())`` rebuilds the same law.
    """

    name = "abstract"
    PARAMETERS: ClassVar[tuple[LawParameter, ...]] = ()

    def __post_init__(self):
        for p in self.PARAMETERS:
            object.__setattr__(self, p.name, float(as_si(getattr(self, p.name), p.name, p.unit,
                                                         min_inclusive=p.min_inclusive)))

    #: Whether :meth:`evaluate` needs the load carried with adhesion (``adhesive_load``).
    NEEDS_ADHESIVE_LOAD: ClassVar[bool] = False

    def evaluate(self, real_contact_area, normal_load,
                 adhesive_load=None):  # pragma: no cover - interface
        """Shear strength tau [Pa] of the adhesion term F = tau A_real (Eq 2.3, Paper A Eq 10).

        Subclasses give tau as constant (Ch 4.2), pressure dependent (Paper A Eq 12, at the
        pressure of the external load or of the load carried with adhesion), from a sheared
        lipid film (Paper A Eq 11), or as Paper D's coefficient of the effective normal load
        (Paper D Eq 13-15).

        Parameters
        ----------
        real_contact_area : array_like
            Real contact area A_real [m^2], >= 0.
        normal_load : array_like
            Normal load F [N] over that area, >= 0.
        adhesive_load : array_like, optional
            The load the contact spots carry with adhesion [N] (the JKR apparent load
            N F_app,i of Eq 2.25); used only by the laws that need it.

        Returns
        -------
        numpy.ndarray
            tau [Pa], broadcast over ``real_contact_area`` and ``normal_load``.
        """
        raise NotImplementedError

    def parameters(self) -> dict[str, float]:
        """The law's parameters by name, in SI."""
        return {p.name: getattr(self, p.name) for p in self.PARAMETERS}

    @classmethod
    def fitted_parameters(cls) -> tuple[LawParameter, ...]:
        """The parameters ``tactile fit`` adjusts."""
        return tuple(p for p in cls.PARAMETERS if p.fitted)

    def describe(self) -> str:
        """The law and its parameter values as a line of text."""
        units = {p.name: p.unit for p in self.PARAMETERS}
        return f"{self.name} (" + ", ".join(
            f"{k} = {v:.4g}" + (f" {units[k]}" if units[k] else "")
            for k, v in self.parameters().items()) + ")"


def _full(value, real_contact_area, normal_load):
    shape = np.broadcast_shapes(np.shape(real_contact_area), np.shape(normal_load))
    return np.full(shape, float(value))


@dataclass(frozen=True)
class ConstantShear(ShearLaw):
    """Constant interfacial shear strength tau [Pa] (the thesis's reading, Ch 4.2 Eq 3.9)."""

    shear_strength: float
    name = "constant"
    PARAMETERS = (LawParameter("shear_strength", "Pa", "interfacial shear strength tau",
                               2e6, 0.0, 1e9),)

    def evaluate(self, real_contact_area, normal_load, adhesive_load=None):
        """The constant tau of Eq 2.3 / 3.9 [Pa], as fitted in Ch 4.2, whatever the area and load.

        Parameters
        ----------
        real_contact_area : array_like
            Real contact area [m^2]; sets only the shape of the result.
        normal_load : array_like
            Normal load [N]; sets only the shape of the result.
        adhesive_load : array_like, optional
            Not used.
        """
        return _full(self.shear_strength, real_contact_area, normal_load)


@dataclass(frozen=True)
class PressureDependentShear(ShearLaw):
    """tau = tau_0 + alpha p with p = applied load / real contact area (Paper A Eq 12)."""

    intrinsic_shear_strength: float
    pressure_coefficient: float
    name = "pressure"
    PARAMETERS = (LawParameter("intrinsic_shear_strength", "Pa", "intrinsic shear strength tau0",
                               1e6, 0.0, 1e9),
                  LawParameter("pressure_coefficient", "", "pressure coefficient alpha",
                               0.1, 0.0, 10.0))

    def evaluate(self, real_contact_area, normal_load, adhesive_load=None):
        """tau = tau_0 + alpha p [Pa] with p = F / A_real (Paper A Eq 12).

        Parameters
        ----------
        real_contact_area : array_like
            Real contact area A_real [m^2], > 0 where the load is positive (a zero area under
            load gives an infinite pressure, rejected with :class:`InputError`; 0/0 gives NaN).
        normal_load : array_like
            Normal load F [N] carried by that area, >= 0.
        adhesive_load : array_like, optional
            Not used (see ``pressure-adhesive``).
        """
        with np.errstate(divide="ignore", invalid="ignore"):
            p = np.asarray(normal_load, dtype=float) / np.asarray(real_contact_area, dtype=float)
        return pressure_dependent_shear_strength(self.intrinsic_shear_strength,
                                                 self.pressure_coefficient, p)


@dataclass(frozen=True)
class ViscousFilmShear(ShearLaw):
    """tau = eta v / t of a sheared lipid film (Paper A Eq 11).

    Defaults: eta = 0.17 Pa s (Paper A), v = 10 mm/s (Thesis Ch 4.1.2), t = 1.5 ug/cm^2 of
    sebum over 900 kg/m^3 = 16.7 nm (Paper A). Over data at one sliding speed the film
    thickness fits exactly as a constant shear strength does; only it is fitted.
    """

    viscosity: float = 0.17
    sliding_velocity: float = 0.01
    film_thickness: float = 1.5e-5 / 900.0
    name = "viscous"
    PARAMETERS = (LawParameter("viscosity", "Pa*s", "lipid viscosity eta", 0.17, 0.0, np.inf,
                               min_inclusive=False, fitted=False),
                  LawParameter("sliding_velocity", "m/s", "sliding velocity v", 0.01, 0.0,
                               np.inf, fitted=False),
                  LawParameter("film_thickness", "m", "lipid film thickness t", 1e-9, 1e-13,
                               1e-3, min_inclusive=False))

    def evaluate(self, real_contact_area, normal_load, adhesive_load=None):
        """tau = eta v / t [Pa] of the lipid film (Paper A Eq 11), whatever the area and load.

        Parameters
        ----------
        real_contact_area : array_like
            Real contact area [m^2]; sets only the shape of the result.
        normal_load : array_like
            Normal load [N]; sets only the shape of the result.
        adhesive_load : array_like, optional
            Not used.
        """
        tau = viscous_shear_strength(self.viscosity, self.sliding_velocity, self.film_thickness)
        return _full(tau, real_contact_area, normal_load)


def _needs_adhesive_load(law: ShearLaw, adhesive_load):
    if adhesive_load is None:
        raise InputError(f"shear law {law.name!r} needs adhesive_load, the load the contact "
                         "spots carry with adhesion (the JKR apparent load, Eq 2.25)")
    return np.asarray(adhesive_load, dtype=float)


@dataclass(frozen=True)
class AdhesivePressureShear(PressureDependentShear):
    """tau = tau_0 + alpha p_adh with p_adh = F_app / A_real: Paper A Eq 12 at the mean pressure
    of the load the contacts carry with adhesion (the JKR apparent load, Eq 2.25), not of the
    external load alone."""

    name = "pressure-adhesive"
    NEEDS_ADHESIVE_LOAD = True

    def evaluate(self, real_contact_area, normal_load, adhesive_load=None):
        """tau = tau_0 + alpha F_app / A_real [Pa] (Paper A Eq 12 with the JKR load, Eq 2.25).

        Parameters
        ----------
        real_contact_area : array_like
            Real contact area A_real [m^2], > 0 where loaded.
        normal_load : array_like
            External normal load [N]; sets only the shape of the result.
        adhesive_load : array_like
            The load the contact spots carry with adhesion, N F_app,i [N], >= 0 (required).
        """
        f_app = _needs_adhesive_load(self, adhesive_load)
        return super().evaluate(real_contact_area, np.broadcast_to(
            f_app, np.broadcast_shapes(np.shape(f_app), np.shape(normal_load))))


@dataclass(frozen=True)
class EffectiveLoadFriction(ShearLaw):
    """Paper D's effective normal load (Paper D Eq 13-15): the adhesion term is a coefficient
    times the load the contact spots carry, the applied load plus normal adhesion,
    F_mu,adh = mu_adh (F_N + F_adh). At the asperity level that load is the JKR apparent load
    N F_app,i (Eq 2.25), so tau A_real = mu_adh N F_app,i, i.e. tau = mu_adh F_app / A_real; the
    deformation term (Eq 2.4) stays as it is.
    """

    adhesion_coefficient: float
    name = "effective-load"
    NEEDS_ADHESIVE_LOAD = True
    PARAMETERS = (LawParameter("adhesion_coefficient", "", "coefficient mu_adh of the load "
                               "carried with adhesion", 0.3, 0.0, 10.0),)

    def evaluate(self, real_contact_area, normal_load, adhesive_load=None):
        """tau = mu_adh F_app / A_real [Pa], so that tau A_real = mu_adh F_app (Paper D Eq 14).

        Parameters
        ----------
        real_contact_area : array_like
            Real contact area A_real [m^2], > 0 where loaded.
        normal_load : array_like
            External normal load [N]; sets only the shape of the result.
        adhesive_load : array_like
            The load the contact spots carry with adhesion, N F_app,i [N], >= 0 (required).
        """
        if (type(real_contact_area) is float and type(adhesive_load) is float
                and type(normal_load) is float and real_contact_area != 0.0
                and validated.active()):                   # plain floats in a chain
            return self.adhesion_coefficient * adhesive_load / real_contact_area
        f_app = _needs_adhesive_load(self, adhesive_load)
        area = np.asarray(real_contact_area, dtype=float)
        shape = np.broadcast_shapes(area.shape, np.shape(normal_load), f_app.shape)
        with np.errstate(divide="ignore", invalid="ignore"):
            tau = self.adhesion_coefficient * f_app / area
        if area.size and np.fmin.reduce(area, axis=None) > 0.0:    # no empty spot: a quotient
            return np.broadcast_to(tau, shape)
        return np.broadcast_to(np.where((area == 0) & (f_app == 0), 0.0, tau), shape)


#: The shear-strength laws by name: the one registry the chains, calibration, API and CLI use.
SHEAR_LAWS: dict[str, type[ShearLaw]] = {
    cls.name: cls for cls in (ConstantShear, PressureDependentShear, AdhesivePressureShear,
                              ViscousFilmShear, EffectiveLoadFriction)}


def shear_law(name: str, **parameters) -> ShearLaw:
    """Build a shear-strength law by name (Paper A Eq 11-12; the constant of Ch 4.2).

    Parameters
    ----------
    name : str
        A key of :data:`SHEAR_LAWS`: ``constant``, ``pressure`` or ``viscous``.
    **parameters
        The law's parameters (see its ``PARAMETERS``): floats in SI, texts with units
        (``"1 kPa"``) or pint quantities. A parameter without a default must be given.
    """
    try:
        cls = SHEAR_LAWS[name]
    except KeyError:
        raise InputError(f"shear_law = {name!r} is unknown: expected one of "
                         f"{', '.join(SHEAR_LAWS)}") from None
    known = [p.name for p in cls.PARAMETERS]
    unknown = sorted(set(parameters) - set(known))
    if unknown:
        raise InputError(f"shear law {name!r} takes {', '.join(known)}; unknown: "
                         f"{', '.join(unknown)}")
    missing = [k for k in known if k not in parameters
               and cls.__dataclass_fields__[k].default is dataclasses.MISSING]
    if missing:
        raise InputError(f"shear law {name!r} needs {', '.join(missing)} (it takes "
                         f"{', '.join(known)})")
    return cls(**parameters)
