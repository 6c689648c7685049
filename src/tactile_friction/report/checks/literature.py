"""Paper B literature moduli against E*_eff(a) and its band (one check per table row).

An in vivo modulus is a measurement the skin model predicts: a prediction check, held out (no
parameter of Eq 2.9 or Table 2.1 is fitted to it), agreeing when the measured value lies in the
band the Paper B Table 2 ranges span. An isolated stratum-corneum or epidermis modulus is not a
measurement of the in vivo layered skin; the thesis states how its model relates to it (the in
vivo E*_eff is far below, the softer layers dominating a layered response), so it is a context
check of that statement: the measured value lies above the band.
"""

from __future__ import annotations

from ...skin import skin_preset
from ..literature import LiteraturePoint, literature_points
from ..published import Published
from .registry import CheckSpec, Computed

__all__ = ["SKIN_CALIBRATION", "checks"]

#: The "calibration" of the skin predictions, as each in vivo check reports it.
SKIN_CALIBRATION = ("none fitted: E*_eff(a) of Eq 2.9-2.10 with the Table 2.1 layers "
                    "(forearm-dry, or forearm-wet for wet tissue) and the Paper B Table 2 ranges "
                    "for the band; no parameter is fitted to the literature moduli")


def _below_or_above(point: LiteraturePoint, low: float) -> str:
    """Why a measured in vivo modulus outside the band may differ (Paper B's explanations)."""
    if point.modulus < low:
        return (" Below the band: Paper B attributes lower moduli to age and gender (older, female "
                "subjects) through the dermis.")
    return " Above the band: male subjects and muscle tension raise the modulus (Paper B)."


def _band(point: LiteraturePoint):
    skin = skin_preset("forearm-wet" if "wet" in point.tissue else "forearm-dry")
    lo, hi = (float(v) for v in skin.modulus_band(point.length_scale))
    return skin, lo, hi, float(skin.effective_modulus(point.length_scale))


def _in_vivo(point: LiteraturePoint) -> Computed:
    skin, lo, hi, e = _band(point)
    inside = bool(lo <= point.modulus <= hi)
    return Computed(e / 1e3, (
        f"{point.how}: a = {point.length_scale * 1e3:.4g} mm. Predicted is E*_eff({skin.name})"
        f"(a); its band from the Paper B Table 2 ranges is {lo / 1e3:.4g}-{hi / 1e3:.4g} kPa. "
        "Agrees when the measured value lies in the band "
        f"(measured / predicted = {point.modulus / e:.2g}).{'' if inside else _below_or_above(point, lo)}"),
        agrees=inside, measured=point.modulus / 1e3, held_out=True, calibration=SKIN_CALIBRATION)


def _isolated(point: LiteraturePoint) -> Computed:
    skin, lo, hi, e = _band(point)
    above = bool(point.modulus > hi)
    return Computed(e / 1e3, (
        f"{point.how}: a = {point.length_scale * 1e3:.4g} mm. Computed is the in vivo "
        f"E*_eff({skin.name})(a), band {lo / 1e3:.4g}-{hi / 1e3:.4g} kPa. Isolated stratum corneum "
        "or epidermis on a rigid substrate: Paper B notes that the layered skin in vivo is "
        "dominated by its softer layers, so its E*_eff lies far below isolated values. Checked "
        f"as that statement: the measured value lies above the band (measured / E*_eff = "
        f"{point.modulus / e:.3g})."), agrees=above)


def _check(point: LiteraturePoint) -> CheckSpec:
    subject = f", {point.subject}" if point.subject else ""
    text = f"{point.modulus / 1e3:g} kPa ({point.tissue}{subject})"
    source = f"{point.source}; {point.study}"
    if point.in_vivo:
        return CheckSpec(f"literature.{point.id}",
                         f"Literature modulus {point.study} against the E*_eff(a) band", "kPa",
                         Published(text, source, "band", value=point.modulus / 1e3),
                         lambda: _in_vivo(point), "literature moduli", "prediction")
    return CheckSpec(f"literature.{point.id}",
                     f"Isolated-tissue modulus {point.study} above the in vivo E*_eff(a) band",
                     "kPa", Published(text, source, "above", value=point.modulus / 1e3),
                     lambda: _isolated(point), "literature moduli", "context")


def checks() -> list[CheckSpec]:
    """One check per literature modulus, in table order."""
    return [_check(p) for p in literature_points()]
