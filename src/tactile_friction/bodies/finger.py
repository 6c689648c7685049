r"""The fingerpad: macro area law, fingerprint ridges and stratum-corneum power law (Ch 3).

The thesis index finger (Paper C Table 3, Thesis Ch 3.2.1): R0 = 11 mm, inkpad area exponent
n = 0.36 (so alpha = 2/n - 3 = 2.56, Eq 3.2), E_eff(1 N) ~ 47 kPa, ridge density 1.680/mm,
ridge half-width 175 um, stratum-corneum law E = C_i a^gamma with C_i = 5000 and
gamma = -0.7 (SI: E ~ 79 MPa at a = 1 um).

C0 is not printed. It follows from Eq 3.1-3.3: at F = 1 N the Hertz radius with
E = E(1 N) is :math:`a_0 = (3R_0/(4E_{1N}))^{1/3}` (5.60 mm, A0 = 98.5 mm^2) and
:math:`C_0 = E_{1N}/a_0^{\alpha}`.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ..data import read_table
from ..skin.powerlaw import PowerLaw
from ..units import InputError, as_si, lookup, validated

__all__ = ["FINGER_PRESETS", "Fingerpad", "finger_preset"]


@dataclass(frozen=True)
class Fingerpad:
    """A fingerpad as a deformable sphere with fingerprint ridges.

    Parameters
    ----------
    radius : float
        Radius of curvature R0 of the undeformed fingerpad [m].
    area_exponent : float
        Exponent n of the measured law A0 ~ F^n [-] (inkpad method), in (0, 2/3 * 3/2).
    modulus_at_1N : float
        Effective modulus E*_0 at 1 N normal load [Pa].
    ridge_density : float
        Fingerprint ridge density eta [1/m].
    ridge_half_width : float
        Half-width a1 of a fingerprint ridge [m].
    micro_coefficient : float
        C_i of the stratum-corneum power law E = C_i a^gamma [Pa m^-gamma].
    micro_exponent : float
        gamma [-].
    name, source : str
    """

    radius: float
    area_exponent: float
    modulus_at_1N: float
    ridge_density: float
    ridge_half_width: float
    micro_coefficient: float
    micro_exponent: float
    name: str = "custom"
    source: str = ""

    def __post_init__(self):
        checks = {"radius": "m", "modulus_at_1N": "Pa", "ridge_density": "1/m",
                  "ridge_half_width": "m", "micro_coefficient": ""}
        for key, unit in checks.items():
            object.__setattr__(self, key, float(as_si(getattr(self, key), key, unit)))
        object.__setattr__(self, "area_exponent", float(as_si(
            self.area_exponent, "area_exponent", "", minimum=0.0, maximum=2.0)))
        object.__setattr__(self, "micro_exponent", float(as_si(
            self.micro_exponent, "micro_exponent", "", minimum=-3.0, maximum=3.0)))
        if 2.0 * self.ridge_half_width * self.ridge_density > 1.0:
            raise InputError(f"ridge_half_width = {self.ridge_half_width:g} m with ridge_density"
                             f" = {self.ridge_density:g} 1/m gives a ridge area ratio 2 a1 eta ="
                             f" {2 * self.ridge_half_width * self.ridge_density:g}: expected <= 1")

    # -- macro scale, Eq 3.1-3.3 -------------------------------------------------------------
    @cached_property
    def modulus_exponent(self) -> float:
        """alpha = 2/n - 3 from the area exponent (Eq 3.2) [-]."""
        return 2.0 / self.area_exponent - 3.0

    @cached_property
    def contact_radius_at_1N(self) -> float:
        """Hertz radius at 1 N with E = E(1 N): (3 R0 / (4 E_1N))^(1/3) [m]."""
        return float(np.cbrt(0.75 * self.radius * 1.0 / self.modulus_at_1N))

    @cached_property
    def macro_coefficient(self) -> float:
        """C0 of E*_0 = C0 a0^alpha (Eq 3.1), derived from E(1 N) [Pa m^-alpha]."""
        return self.modulus_at_1N / self.contact_radius_at_1N ** self.modulus_exponent

    @cached_property
    def macro_law(self) -> PowerLaw:
        """The macro power law of Eq 3.1 (made once; C0 is derived, so the law checks it)."""
        return PowerLaw(self.macro_coefficient, self.modulus_exponent, source=self.source)

    @cached_property
    def area_constant(self) -> float:
        """K0 of Eq 3.3 [m N^(-1/(3+alpha))]."""
        return float((0.75 * self.radius / self.macro_coefficient)
                     ** (1.0 / (3.0 + self.modulus_exponent)))

    @cached_property
    def ridge_area_ratio(self) -> float:
        """A1/A0 = 2 a1 eta (Eq 3.5 over Eq 3.2) [-]; 0.59 for the thesis finger."""
        return 2.0 * self.ridge_half_width * self.ridge_density

    @cached_property
    def micro_law(self) -> PowerLaw:
        """Stratum-corneum power law E = C_i a^gamma (Paper C Sec 3.4)."""
        with validated():       # made once, from the checked fields (C_i > 0, -3 < gamma <= 3)
            return PowerLaw(self.micro_coefficient, self.micro_exponent, source=self.source)

    def apparent_contact_area(self, normal_load, countersurface_modulus=None):
        r"""A0 = pi K0^2 F^(2/(3+alpha)), Eq 3.2 (K0 of Eq 3.3) [m^2].

        With a compliant countersurface of reduced modulus :math:`E_{cs}^*` the fingerpad's
        modulus :math:`C_0 a_0^\alpha` is combined with it by Eq 2.7 and A0 is the area of the
        series contact radius (``contact.compliant.power_law_series_contact_radius``).

        Parameters
        ----------
        normal_load : array_like
            Normal load F [N], >= 0.
        countersurface_modulus : array_like, optional
            E/(1 - nu^2) of the countersurface [Pa], > 0; rigid when omitted.
        """
        # a plain float stays one in a chain (units.validated: F > 0 checked); else an array
        f = (normal_load if type(normal_load) is float and validated.active()
             else np.asarray(normal_load, dtype=float))
        if countersurface_modulus is None:
            return np.pi * self.area_constant**2 * f ** (2.0 / (3.0 + self.modulus_exponent))
        from ..contact.compliant import power_law_series_contact_radius

        return np.pi * power_law_series_contact_radius(
            self.radius, f, self.macro_coefficient, self.modulus_exponent,
            countersurface_modulus) ** 2

    def apparent_contact_radius(self, normal_load):
        """a0 = K0 F^(1/(3+alpha)) [m], the radius of the circle of area A0 of Eq 3.2.

        Parameters
        ----------
        normal_load : array_like
            Normal load F [N], >= 0.
        """
        return np.sqrt(self.apparent_contact_area(normal_load) / np.pi)

    def ridge_contact_area(self, normal_load, countersurface_modulus=None):
        r"""A1 = 2 pi eta a1 K0^2 F^(2/(3+alpha)), Eq 3.5 [m^2].

        Parameters
        ----------
        normal_load : array_like
            Normal load F [N], >= 0.
        countersurface_modulus : array_like, optional
            E/(1 - nu^2) of the countersurface [Pa] (see :meth:`apparent_contact_area`).
        """
        return self.ridge_area_ratio * self.apparent_contact_area(normal_load,
                                                                  countersurface_modulus)

    def modulus_at_load(self, normal_load):
        """E*_0 = C0 a0^alpha (Eq 3.1) at the apparent contact radius a0 (Eq 3.2) [Pa].

        Parameters
        ----------
        normal_load : array_like
            Normal load F [N], >= 0.
        """
        return self.macro_coefficient * self.apparent_contact_radius(normal_load) ** \
            self.modulus_exponent


FINGER_PRESETS: dict[str, Fingerpad] = {
    row["name"]: Fingerpad(
        radius=float(row["radius"]), area_exponent=float(row["area_exponent"]),
        modulus_at_1N=float(row["modulus_at_1N"]), ridge_density=float(row["ridge_density"]),
        ridge_half_width=float(row["ridge_half_width"]),
        micro_coefficient=float(row["micro_coefficient"]),
        micro_exponent=float(row["micro_exponent"]), name=row["name"], source=row["source"])
    for row in read_table("fingers")
}


def finger_preset(name: str) -> Fingerpad:
    """A bundled fingerpad by name (``thesis-index``: Paper C Table 3, Thesis Ch 3.2.1).

    Parameters
    ----------
    name : str
        Preset name, a key of :data:`FINGER_PRESETS`.
    """
    return lookup(FINGER_PRESETS, name, "finger")
