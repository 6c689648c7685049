"""Published values and the rule by which a computed value agrees with each.

A :class:`Published` holds a number (or range) as the text prints it, where it is printed, and
the agreement rule that matches the printed precision:

* ``decimals``: the computed value rounds to the printed one at the printed number of decimals
  (|computed - value| <= half a unit of the last printed digit);
* ``range``: within [low, high], widened by half a unit of the last printed digit;
* ``relative``: within a stated relative tolerance (used where the text gives a value read off a
  figure; the tolerance and why are stated in the check's note);
* ``order``: the same power of ten (for "in the order of" statements);
* ``greater``: larger than the value (for "n > 1" statements);
* ``band``: a measured value (``value``) that must lie inside a band the model computes; the
  check decides agreement itself (Paper B literature moduli against the E*_eff(a) band).
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class Published:
    """A number as printed, its source and its agreement rule."""

    text: str
    source: str
    rule: str
    value: float | None = None
    low: float | None = None
    high: float | None = None
    decimals: int = 0
    tolerance: float = 0.0

    def agrees(self, computed: float) -> bool:
        if computed is None or not math.isfinite(computed):
            return False
        half = 0.5 * 10.0 ** (-self.decimals) * (1 + 1e-9)
        if self.rule == "decimals":
            return abs(computed - self.value) <= half
        if self.rule == "range":
            return self.low - half <= computed <= self.high + half
        if self.rule == "relative":
            return abs(computed / self.value - 1.0) <= self.tolerance
        if self.rule == "order":
            return computed > 0 and round(math.log10(computed)) == round(math.log10(self.value))
        if self.rule == "greater":
            return computed > self.value
        if self.rule == "band":
            raise ValueError("a 'band' check decides agreement itself")
        raise ValueError(f"unknown agreement rule {self.rule!r}")

    def as_json(self) -> dict:
        out = {"text": self.text, "source": self.source, "rule": self.rule}
        if self.value is not None:
            out["value"] = self.value
        if self.low is not None:
            out["range"] = [self.low, self.high]
        if self.rule in ("decimals", "range"):
            out["decimals"] = self.decimals
        if self.rule == "relative":
            out["tolerance"] = self.tolerance
        return out
