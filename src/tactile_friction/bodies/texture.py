"""Regular textures of spherically-tipped asperities (Thesis Table 4.1, Paper D Table 1)."""

from __future__ import annotations

from dataclasses import dataclass

from ..data import read_table
from ..units import as_si, check_array, lookup

__all__ = ["TEXTURE_PRESETS", "Texture", "asperities_in_contact", "texture_preset"]


def asperities_in_contact(contact_area, spacing):
    r"""Number of asperities of a square texture within a contact area,
    :math:`N = A/\lambda^2` [-]: Thesis Eq 3.6 / Paper C Eq 22 (the ridge area A1 of a
    fingerpad), Paper C Eq 7 (the Hertz area of a ball).

    Parameters
    ----------
    contact_area : array_like
        The apparent area over the texture [m^2], >= 0.
    spacing : array_like
        Asperity spacing lambda [m], > 0.
    """
    area = check_array(contact_area, "contact_area", "m^2", min_inclusive=True)
    lam = check_array(spacing, "spacing", "m")
    return area / lam**2


@dataclass(frozen=True)
class Texture:
    """Asperities with a spherical tip of radius R on a square grid of spacing lambda.

    Attributes
    ----------
    tip_radius : float
        R [m].
    spacing : float
        lambda [m].
    asperity_height, saddle_height : float
        Heights of the tips and of the saddle points between them [m]; NaN if unknown.
    name, material, source : str
    """

    tip_radius: float
    spacing: float
    asperity_height: float = float("nan")
    saddle_height: float = float("nan")
    name: str = "custom"
    material: str = ""
    source: str = ""

    def __post_init__(self):
        object.__setattr__(self, "tip_radius", float(as_si(self.tip_radius, "tip_radius", "m")))
        object.__setattr__(self, "spacing", float(as_si(self.spacing, "spacing", "m")))
        for key in ("asperity_height", "saddle_height"):
            object.__setattr__(self, key, float(as_si(getattr(self, key), key, "m",
                                                      min_inclusive=True, allow_nan=True)))

    @property
    def saddle_depth(self) -> float:
        """Asperity height above the saddle points, h_asp - h_saddle [m] (NaN if unknown)."""
        return self.asperity_height - self.saddle_height

    @property
    def radius_over_spacing(self) -> float:
        """Texture parameter R/lambda [-] (Paper D)."""
        return self.tip_radius / self.spacing


def _f(text: str) -> float:
    return float(text) if text.strip() else float("nan")


TEXTURE_PRESETS: dict[str, Texture] = {
    row["name"]: Texture(_f(row["tip_radius"]), _f(row["spacing"]), _f(row["asperity_height"]),
                         _f(row["saddle_height"]), row["name"], row["material"], row["source"])
    for row in read_table("textures")
}


def texture_preset(name: str) -> Texture:
    """A bundled texture by name (Thesis Table 4.1 / Paper C Table 2; Paper D Table 1).

    Parameters
    ----------
    name : str
        Preset name, a key of :data:`TEXTURE_PRESETS` (``R5-L50``, ``m3``, ``TPU2`` ...).
    """
    return lookup(TEXTURE_PRESETS, name, "texture")
