"""Skin moduli of the literature (Paper B) with the contact length scale each was measured at.

The moduli, probe geometries and loads are ``data/literature_moduli.csv``; the length scale is
computed from them (Paper B Eq 8-9 for an indentation depth, Hertz for a load).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..data import read_table
from ..skin import length_scale_from_indentation

__all__ = ["LiteraturePoint", "literature_points"]


@dataclass(frozen=True)
class LiteraturePoint:
    """A published skin modulus at the contact length scale of its measurement."""

    id: str
    study: str
    tissue: str
    in_vivo: bool
    length_scale: float      # m
    modulus: float           # Pa
    how: str
    source: str
    subject: str


def _length_scale(r: dict[str, str], e: float) -> tuple[float, str]:
    """Contact length scale [m] of one table row and how it was obtained."""
    if not r["indentation"]:
        r0, f = float(r["tip_radius"]), float(r["normal_load"])
        return (float(np.cbrt(0.75 * r0 * f / e)),
                f"Hertz a = (3RF/4E)^(1/3) with the stated modulus, F = {f * 1e3:g} mN")
    d = float(r["indentation"])
    if r["tip"] == "sphere":
        radius = float(r["tip_radius"])
        return (float(length_scale_from_indentation(d, "sphere", tip_radius=radius)),
                f"a = sqrt(delta R), delta = {d * 1e6:g} um, R = {radius * 1e3:g} mm")
    if r["tip"] == "cone":
        angle = np.radians(float(r["half_angle_deg"]))
        return (float(length_scale_from_indentation(d, "cone", half_angle=angle)),
                f"a = 2 delta/(pi tan alpha), delta = {d * 1e3:g} mm, alpha = {r['half_angle_deg']} deg")
    return (float(length_scale_from_indentation(d, "berkovich")),
            f"Berkovich a = 2.79 delta, delta = {d * 1e6:g} um")


def literature_points() -> list[LiteraturePoint]:
    """The Paper B moduli with their contact length scale (Paper B Eq 8-9, or Hertz)."""
    out = []
    for r in read_table("literature_moduli"):
        e = float(r["modulus"])
        a, how = _length_scale(r, e)
        out.append(LiteraturePoint(r["id"], f"{r['study']} {r['reference']}", r["tissue"],
                                   r["in_vivo"] == "yes", a, e, how, r["source"], r["subject"]))
    return out
