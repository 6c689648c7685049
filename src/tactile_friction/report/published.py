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
  check decides agreement itself (Paper B in vivo moduli against the E*_eff(a) band);
* ``above``: a measured value that must lie above a band the model computes (isolated stratum
  corneum is stiffer than the in vivo E*_eff, as Paper B states); the check decides itself.

The printed values are data: ``data/published_values.csv`` holds one row per check id, read by
:func:`published_for`. A ``relative`` row without a value compares with a reference the check
computes from the model (:class:`~.checks.registry.Computed`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache

from ..data import read_table

__all__ = ["Published", "published_for"]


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
        """Whether ``computed`` agrees with the printed value under the rule.

        Parameters
        ----------
        computed : float
            The value the model computes, in the unit of the check.
        """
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
        if self.rule in ("band", "above"):
            raise ValueError(f"a {self.rule!r} check decides agreement itself")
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


def _number(text: str) -> float | None:
    return float(text) if text else None


@cache
def _printed() -> dict[str, Published]:
    out = {}
    for r in read_table("published_values"):
        if r["id"] in out:
            raise ValueError(f"published_values.csv: {r['id']!r} appears twice")
        out[r["id"]] = Published(r["text"], r["source"], r["rule"], value=_number(r["value"]),
                                 low=_number(r["low"]), high=_number(r["high"]),
                                 decimals=int(r["decimals"] or 0),
                                 tolerance=_number(r["tolerance"]) or 0.0)
    return out


def published_for(check_id: str) -> Published:
    """The printed value of check ``check_id``, from ``data/published_values.csv``.

    Parameters
    ----------
    check_id : str
        The check's identifier, the ``id`` column of the table.
    """
    try:
        return _printed()[check_id]
    except KeyError:
        raise KeyError(f"no row {check_id!r} in published_values.csv") from None
