"""Paper B literature moduli against E*_eff(a) and its band (one check per table row)."""

from __future__ import annotations

from ...skin import skin_preset
from ..literature import LiteraturePoint, literature_points
from ..published import Published
from .registry import CheckSpec, Computed

__all__ = ["checks"]


def _outside_why(point: LiteraturePoint, low: float) -> str:
    """Why a measured modulus outside the band may differ (Paper B's own explanations)."""
    if not point.in_vivo:
        return (" Isolated stratum corneum on a rigid substrate: Paper B notes the layered skin is "
                "dominated by its softer layers, so E*_eff is far below isolated-SC values.")
    if point.modulus < low:
        return (" Below the band: Paper B attributes lower moduli to age and gender (older, female "
                "subjects) through the dermis.")
    return " Above the band: male subjects and muscle tension raise the modulus (Paper B)."


def _against_band(point: LiteraturePoint) -> Computed:
    skin = skin_preset("forearm-wet" if "wet" in point.tissue else "forearm-dry")
    lo, hi = (float(v) for v in skin.modulus_band(point.length_scale))
    e = float(skin.effective_modulus(point.length_scale))
    inside = bool(lo <= point.modulus <= hi)
    return Computed(e / 1e3, (
        f"{point.how}: a = {point.length_scale * 1e3:.4g} mm. Computed is E*_eff({skin.name})"
        f"(a); its band from the Paper B Table 2 ranges is {lo / 1e3:.4g}-{hi / 1e3:.4g} kPa. "
        "Agrees when the measured value lies in the band "
        f"(measured / computed = {point.modulus / e:.2g}).{'' if inside else _outside_why(point, lo)}"),
        agrees=inside)


def _check(point: LiteraturePoint) -> CheckSpec:
    subject = f", {point.subject}" if point.subject else ""
    published = Published(f"{point.modulus / 1e3:g} kPa ({point.tissue}{subject})",
                          f"{point.source}; {point.study}", "band", value=point.modulus / 1e3)
    return CheckSpec(f"literature.{point.id}",
                     f"Literature modulus {point.study} against the E*_eff(a) band", "kPa",
                     published, lambda: _against_band(point), "literature moduli")


def checks() -> list[CheckSpec]:
    """One check per literature modulus, in table order."""
    return [_check(p) for p in literature_points()]
