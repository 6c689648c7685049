"""Validity domain of the models, kept as data next to them.

Each :class:`Limit` names a model assumption, the quantity it bounds, the bound, its source
and its severity. Model chains evaluate every applicable limit per result and store a bit
mask (``validity_flags``); :func:`describe` turns a mask into readable reasons.

Severity ``"invalid"`` makes ``valid`` False: the model's assumptions do not hold and the
number should not be used. Severity ``"caution"`` keeps ``valid`` True but is always listed in
``warnings``: the result is computed within the model but outside the accuracy a cited source
established (the Hertz large-indentation error). Thresholds are module data so that users and
tests can read them; they are not tuned.

Non-finite inputs: a model chain given an array with NaN elements computes the other elements
as usual and marks the NaN ones invalid, through :func:`flag_non_finite` (the one place that
does it). Each such element carries the bit of ``non_finite_input`` (bit 256, which survives a
narrow integer store) and one bit per parameter (``non_finite_<name>``, from bit 2^16 on, one
per name in :data:`CHAIN_INPUTS`) whose warning names the parameter: ``"normal_load is not
finite"``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["CHAIN_INPUTS", "LIMITS", "Limit", "describe", "flag", "flag_non_finite",
           "is_valid"]


@dataclass(frozen=True)
class Limit:
    """One validity limit of a model."""

    bit: int
    key: str
    quantity: str
    bound: str
    value: float
    severity: str   # "invalid" or "caution"
    source: str
    message: str


LIMITS: dict[str, Limit] = {limit.key: limit for limit in (
    Limit(1, "contact_ratio", "A_real / A0", "< 1", 1.0, "invalid",
          "Paper C Sec 4: 'The validity of the contact model is limited by the contact ratio "
          "A_real/A0 < 1'", "contact ratio A_real/A0 >= 1: more real than apparent contact"),
    Limit(2, "relative_indentation", "a / R", "< 1", 1.0, "invalid",
          "Paper D Eq 7: the asperity contact radius must stay below the tip radius "
          "(a/R << 1, Paper C Sec 4)",
          "relative indentation a/R >= 1: the contact is wider than the spherical tip"),
    Limit(4, "hertz_accuracy", "delta / R", "<= 0.025", 0.025, "caution",
          "Paper B and Paper C Sec 2.2 (Dintwa et al.): Hertz misestimates the load by 9.2% "
          "at delta/R = 0.025, more beyond",
          "delta/R > 0.025: beyond the indentation where Hertz theory errs by 9% (Paper B)"),
    Limit(8, "spacing_below_tip_radius", "spacing / tip radius", "> 1", 1.0, "invalid",
          "Paper C Sec 4: with spacing below the tip radius the texture approaches a flat, "
          "smooth surface",
          "spacing below the tip radius: the texture behaves as a flat surface"),
    Limit(16, "spacing_above_ridge_width", "spacing / ridge width 2 a1", "< 1", 1.0, "invalid",
          "Paper C Sec 3.2 and Conclusions: asperities must be closer than the ridge width; "
          "above it the contact is not determined by the texture only",
          "spacing above the fingerprint ridge width: several ridges per asperity row"),
    Limit(32, "saddle_contact", "asperity indentation / (h_asp - h_saddle)", "< 1", 1.0,
          "invalid", "Thesis Table 4.1 and Paper C Sec 4: skin reaching the saddle points "
          "(as on the 200 um sample) leaves the single-asperity model",
          "asperity indentation reaches the saddle points (h_asp - h_saddle)"),
    Limit(64, "power_law_range", "length scale", "inside the power-law fit range", 1.0,
          "caution", "Thesis Ch 2.2.1: a local power law E = C a^x holds only near the scale "
          "it was fitted at (Fig 2.3)",
          "a contact length scale lies outside the range the power law was fitted over"),
    Limit(128, "negative_contact", "load", "> pull-off", 0.0, "invalid",
          "Eq 2.25: JKR needs an applied load above the pull-off load",
          "load below the JKR pull-off load"),
    Limit(256, "non_finite_input", "inputs", "finite", 0.0, "invalid",
          "Input check: a NaN input has no result (the pure functions give NaN)",
          "an input is not finite"),
)}

#: Array inputs of the model chains checked element by element by :func:`flag_non_finite`;
#: each has its own bit (from 2^16 on, in this order) so that the warning names it. Append
#: new names at the end: the bits of the existing ones must not move.
CHAIN_INPUTS = ("tip_radius", "spacing", "normal_load", "work_of_adhesion", "shear_strength",
                "loss_fraction", "ball_radius", "reduced_modulus")
_FIRST_INPUT_BIT = 16
LIMITS.update({f"non_finite_{name}": Limit(
    1 << (_FIRST_INPUT_BIT + i), f"non_finite_{name}", name, "finite", 0.0, "invalid",
    "Input check: a NaN input has no result (the pure functions give NaN)",
    f"{name} is not finite") for i, name in enumerate(CHAIN_INPUTS)})

INVALID_MASK = sum(lim.bit for lim in LIMITS.values() if lim.severity == "invalid")


def flag(key: str, condition) -> np.ndarray:
    """Bit of limit ``key`` where ``condition`` is True, else 0 (an int array).

    Parameters
    ----------
    key : str
        A key of :data:`LIMITS`.
    condition : array_like of bool
        Where the limit is violated.
    """
    return np.where(np.asarray(condition, dtype=bool), LIMITS[key].bit, 0).astype(np.int64)


def flag_non_finite(**inputs) -> np.ndarray:
    """Bits of ``non_finite_input`` and ``non_finite_<name>`` where an input is not finite.

    The inputs broadcast together; the result has their common shape (an int array).

    Parameters
    ----------
    **inputs : array_like
        Chain inputs by parameter name (each a name of :data:`CHAIN_INPUTS`), in SI.
    """
    generic = LIMITS["non_finite_input"].bit
    out = np.zeros(np.broadcast_shapes(*(np.shape(v) for v in inputs.values())), np.int64)
    for name, value in inputs.items():
        bad = ~np.isfinite(np.asarray(value, dtype=float))
        out |= np.where(bad, generic | LIMITS[f"non_finite_{name}"].bit, 0).astype(np.int64)
    return out


def is_valid(flags) -> np.ndarray | bool:
    """True where no limit of severity ``invalid`` is violated.

    Parameters
    ----------
    flags : array_like of int
        Validity bit masks.
    """
    out = (np.asarray(flags, dtype=np.int64) & INVALID_MASK) == 0
    return bool(out) if out.ndim == 0 else out


def describe(flags: int) -> list[str]:
    """Readable reasons for one validity mask (invalid ones first, then cautions).

    Parameters
    ----------
    flags : int
        One validity bit mask.
    """
    flags = int(flags)
    hits = [lim for lim in LIMITS.values() if flags & lim.bit]
    if any(lim.key.startswith("non_finite_") for lim in hits if lim.key != "non_finite_input"):
        hits = [lim for lim in hits if lim.key != "non_finite_input"]   # the named one says it
    hits.sort(key=lambda lim: lim.severity != "invalid")
    return [f"{'invalid' if lim.severity == 'invalid' else 'caution'}: {lim.message}"
            for lim in hits]
