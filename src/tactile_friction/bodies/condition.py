"""Skin condition: the work of adhesion implied by the state of the skin surface."""

from __future__ import annotations

from dataclasses import dataclass

from ..units import InputError, as_si

__all__ = ["SKIN_CONDITIONS", "SkinCondition", "skin_condition"]


@dataclass(frozen=True)
class SkinCondition:
    """State of the skin surface.

    Attributes
    ----------
    name : str
        ``cleaned``, ``normal`` or ``hydrated``.
    work_of_adhesion : float
        W12 [N/m].
    source : str
        Where the value comes from.
    """

    name: str
    work_of_adhesion: float
    source: str = ""

    def __post_init__(self):
        object.__setattr__(self, "work_of_adhesion", float(as_si(
            self.work_of_adhesion, "work_of_adhesion", "N/m", min_inclusive=True)))


SKIN_CONDITIONS = {
    "cleaned": SkinCondition("cleaned", 0.0, "Thesis Ch 2.3: W12 = 0 for 'cleaned' skin"),
    "normal": SkinCondition("normal", 0.020, "Thesis Ch 2.3 and Paper C Table 3: W12 = "
                            "20 mN/m for 'normal' (untreated) skin"),
    "hydrated": SkinCondition("hydrated", 0.100, "Thesis Ch 2.3: W12 = 100 mN/m for "
                              "'hydrated' skin (107 mN/m measured after water, Ch 2.2.3)"),
}
_ALIASES = {"dry": "normal", "untreated": "normal", "wet": "hydrated", "damp": "hydrated"}


def skin_condition(name: str) -> SkinCondition:
    """A skin condition by name, with W12 = 0 / 20 / 100 mN/m (Thesis Ch 2.3, Paper C Table 3).

    Parameters
    ----------
    name : str
        ``cleaned``, ``normal`` or ``hydrated``; aliases ``dry``, ``untreated`` (normal),
        ``wet``, ``damp`` (hydrated).
    """
    key = _ALIASES.get(name, name)
    try:
        return SKIN_CONDITIONS[key]
    except KeyError:
        raise InputError(f"skin = {name!r} is unknown: expected one of "
                         f"{', '.join(SKIN_CONDITIONS)} (or {', '.join(_ALIASES)})") from None
