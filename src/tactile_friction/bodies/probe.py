"""Spherical probes on the forearm: the literature cases of Thesis Table 2.2."""

from __future__ import annotations

from dataclasses import dataclass

from ..data import read_table

__all__ = ["PROBE_CASES", "ProbeCase"]


@dataclass(frozen=True)
class ProbeCase:
    """One literature case of Table 2.2: a probe, a load range and a skin condition."""

    case: int
    study: str
    material: str
    probe_radius: float
    load_min: float
    load_max: float
    skin: str
    age: str = ""
    gender: str = ""
    source: str = ""


PROBE_CASES: tuple[ProbeCase, ...] = tuple(
    ProbeCase(int(r["case"]), r["study"], r["material"], float(r["probe_radius"]),
              float(r["load_min"]), float(r["load_max"]), r["skin"], r["age"], r["gender"],
              r["source"])
    for r in read_table("probe_cases"))
