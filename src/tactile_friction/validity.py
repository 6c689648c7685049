"""Validity domain of the models, kept as data next to them.

Each :class:`Limit` names a model assumption, the quantity it bounds, the bound, its source
and its severity, and how it is tested: the keyword (``argument``) that carries the quantity,
the ``comparison`` that marks a violation and, for a bound relative to another quantity, the
keyword of that ``reference``. :func:`evaluate_limits` reads the table and evaluates every limit
whose quantities it is given, plus the non-finite inputs; each model chain calls it once and
stores the bit mask (``validity_flags``); :func:`describe` turns a mask into readable reasons.

Severity ``"invalid"`` makes ``valid`` False: the model's assumptions do not hold and the
number should not be used. Severity ``"caution"`` keeps ``valid`` True but is always listed in
``warnings``: the result is computed within the model but outside the accuracy a cited source
established (the Hertz large-indentation error). Thresholds are module data so that users and
tests can read them; they are not tuned.

Non-finite inputs: a model chain given an array with NaN or infinite elements computes the
other elements as usual and marks the non-finite ones invalid. At the chain boundary
:func:`check_chain_input` checks the range of an array input and turns its non-finite elements
(NaN, +inf, -inf) into NaN, which the pure functions let through; :func:`flag_non_finite`
(called by :func:`evaluate_limits`, the one place that does it) flags them. Each such element
carries the bit of ``non_finite_input`` (bit 256, which survives a narrow integer store) and one
bit per parameter (``non_finite_<name>``, from bit 2^16 on, one per name in
:data:`CHAIN_INPUTS`) whose warning names the parameter: ``"normal_load is not finite"``.
A chain that checks its inputs with a :class:`ChainInputs` checks each once: the object
records where each is not finite, and :func:`evaluate_limits` reads those masks instead of
testing the inputs again.

Results: a model chain's key results (:data:`RESULT_FIELDS`: the friction coefficient, the
contact ratio, ...) are checked where the result is built, by :func:`evaluate_results`, which
``results.ResultMixin`` calls when any result object is constructed (so every chain gets it in
one place). A result field that is NaN or infinite where the inputs were finite carries
``non_finite_result`` (bit 2^14) and ``non_finite_result_<field>`` (from bit 2^40 on, one per
name of :data:`RESULT_FIELDS`), severity invalid, whose warning names the field; a finite
friction coefficient above 5 carries ``friction_above_measured`` (bit 2^15, invalid: beyond any
skin friction measured); a contact ratio at or beyond 1 carries ``contact_ratio`` (bit 1), as
the chains' :func:`evaluate_limits` already does.

The flags are an int64 bit mask (``validity_flags``, the dtype of every result; the bits are
stored, so they never move). They are built compactly: each limit gives a boolean mask, the
masks are combined in the narrowest unsigned integer type that holds the bits set (uint8 for
bits 1-128, uint16 up to 2^15, uint32 with the named non-finite inputs, uint64 with the named
non-finite results) and widened to int64 once.
"""

from __future__ import annotations

import functools
import math
import operator
from dataclasses import dataclass

import numpy as np

from .units import _in_range, check_array

__all__ = ["CHAIN_INPUTS", "COMPARISONS", "ChainInputs", "LIMITS", "LIMIT_QUANTITIES", "Limit",
           "MEASURED_FRICTION_LIMIT", "RESULT_FIELDS", "add_limits", "broadcast_shape",
           "check_chain_input", "describe", "evaluate_limits", "evaluate_results", "flag",
           "flag_non_finite", "is_valid"]

#: How a :class:`Limit` recognises a violation of its quantity q against its bound b
#: (b = ``value``, or ``value`` times the ``reference`` quantity): ``q >= b`` ... ; ``outside``:
#: q below the first or above the second element of the ``reference`` pair (low, high);
#: ``not finite``: q is NaN or infinite (the chain inputs, and the results of
#: :func:`evaluate_results`).
COMPARISONS = {">=": np.greater_equal, ">": np.greater, "<=": np.less_equal, "<": np.less,
               "outside": None, "not finite": None}
#: The same relations on plain numbers (a comparison with NaN is False, as in numpy).
_SCALAR_COMPARISONS = {">=": operator.ge, ">": operator.gt, "<=": operator.le, "<": operator.lt}


@dataclass(frozen=True)
class Limit:
    """One validity limit of a model.

    ``quantity`` and ``bound`` say in words what is required; ``argument``, ``comparison``,
    ``value`` and ``reference`` say how :func:`evaluate_limits` tests it: the limit is violated
    where ``quantities[argument] <comparison> value * quantities[reference]`` (``value`` alone
    when ``reference`` is empty), e.g. ``spacing <= 1.0 * tip_radius``.
    """

    bit: int
    key: str
    quantity: str
    bound: str
    value: float
    severity: str   # "invalid" or "caution"
    source: str
    message: str
    argument: str = ""      # keyword of evaluate_limits carrying the tested quantity
    comparison: str = ""    # a key of COMPARISONS: the relation that marks a violation
    reference: str = ""     # keyword of the quantity the bound is relative to ("" for a number)

    def __post_init__(self):
        if self.comparison not in COMPARISONS:
            raise ValueError(f"limit {self.key!r}: comparison {self.comparison!r} is not one "
                             f"of {', '.join(COMPARISONS)}")


LIMITS: dict[str, Limit] = {limit.key: limit for limit in (
    Limit(1, "contact_ratio", "A_real / A0", "< 1", 1.0, "invalid",
          "Paper C Sec 4: 'The validity of the contact model is limited by the contact ratio "
          "A_real/A0 < 1'", "contact ratio A_real/A0 >= 1: more real than apparent contact",
          "contact_ratio", ">="),
    Limit(2, "relative_indentation", "a / R", "< 1", 1.0, "invalid",
          "Paper D Eq 7: the asperity contact radius must stay below the tip radius "
          "(a/R << 1, Paper C Sec 4)",
          "relative indentation a/R >= 1: the contact is wider than the spherical tip",
          "relative_indentation", ">="),
    Limit(4, "hertz_accuracy", "delta / R", "<= 0.025", 0.025, "caution",
          "Paper B and Paper C Sec 2.2 (Dintwa et al.): Hertz misestimates the load by 9.2% "
          "at delta/R = 0.025, more beyond",
          "delta/R > 0.025: beyond the indentation where Hertz theory errs by 9% (Paper B)",
          "indentation_over_radius", ">"),
    Limit(8, "spacing_below_tip_radius", "spacing / tip radius", "> 1", 1.0, "invalid",
          "Paper C Sec 4: with spacing below the tip radius the texture approaches a flat, "
          "smooth surface",
          "spacing below the tip radius: the texture behaves as a flat surface",
          "spacing", "<=", "tip_radius"),
    Limit(16, "spacing_above_ridge_width", "spacing / ridge width 2 a1", "< 1", 1.0, "invalid",
          "Paper C Sec 3.2 and Conclusions: asperities must be closer than the ridge width; "
          "above it the contact is not determined by the texture only",
          "spacing above the fingerprint ridge width: several ridges per asperity row",
          "spacing", ">=", "ridge_width"),
    Limit(32, "saddle_contact", "asperity indentation / (h_asp - h_saddle)", "< 1", 1.0,
          "invalid", "Thesis Table 4.1 and Paper C Sec 4: skin reaching the saddle points "
          "(as on the 200 um sample) leaves the single-asperity model",
          "asperity indentation reaches the saddle points (h_asp - h_saddle)",
          "asperity_indentation", ">=", "saddle_depth"),
    Limit(64, "power_law_range", "length scale", "inside the power-law fit range", 1.0,
          "caution", "Thesis Ch 2.2.1: a local power law E = C a^x holds only near the scale "
          "it was fitted at (Fig 2.3)",
          "a contact length scale lies outside the range the power law was fitted over",
          "length_scale", "outside", "power_law_range"),
    Limit(128, "negative_contact", "load", "> pull-off", -1.0, "invalid",
          "Eq 2.25: JKR needs an applied load above the pull-off load",
          "load below the JKR pull-off load", "normal_load", "<", "pull_off_force"),
    Limit(512, "hydration_outside_data", "hydration (Corneometer)", "34-116 AU", 1.0,
          "invalid", "skin.hydration: the readings behind the hydration mapping span 34 AU "
          "(Ch 4.2) to 110 + 6 AU (Paper D Sec 3.3); beyond them its properties are held at "
          "the end values, an extrapolation",
          "hydration outside the 34-116 AU the stratum-corneum mapping was built on",
          "hydration", "outside", "hydration_range"),
    Limit(1024, "countersurface_not_calibrated", "countersurface material",
          "that of the calibration", 0.5, "caution",
          "The calibration's shear strength is that of skin on its own countersurface (the "
          "stainless-steel textures of Ch 4.2); on another material the interface is assumed "
          "the same and only the contact mechanics change (Eq 2.7)",
          "countersurface other than the calibration's: its interfacial shear strength is "
          "assumed to be that of the calibration's material",
          "countersurface_mismatch", ">"),
    Limit(2048, "few_summits_in_scan", "summits in contact within the scan", ">= 10", 10.0,
          "caution", "models.finger_on_surface: the scan stands for the whole ridge contact "
          "(a statistically homogeneous patch); with fewer than 10 summits in contact its "
          "real area is a small-sample estimate",
          "fewer than 10 summits of the scan in contact: the scan is too small to stand for "
          "the contact at this load", "summits_in_scan", "<"),
    Limit(4096, "skin_below_mean_plane", "ridge plane above the scan's mean plane", "> 0", 0.0,
          "invalid", "Greenwood and Williamson (1966): contact at the summits only; with the "
          "skin pressed down to the mean plane the flanks and valleys touch as well",
          "the skin reaches the mean plane of the surface: contact is no longer at the "
          "summits only", "separation", "<="),
    Limit(8192, "scan_larger_than_contact", "scan area / ridge contact area A1", "<= 1", 1.0,
          "caution", "models.finger_on_surface: the ridges are taken as one plane over the "
          "scan; a scan larger than the whole ridge contact holds waviness longer than the "
          "contact, which the fingerpad would not reach all of",
          "the scan is larger than the fingerpad's ridge contact: its long waviness is treated "
          "as reachable by one ridge plane", "scan_over_ridge_area", ">"),
    Limit(1 << 56, "load_above_grip", "normal load on the fingerpad", "<= 50 N", 50.0,
          "invalid", "Thesis Ch 1.2: tactile loads are 'in the order of several Newtons', as "
          "opposed to grip, where loads up to 50 N may be applied; above that no fingerpad "
          "bears the load and the fingerpad's contact law (Eq 3.2, inkpad areas near 1 N) is "
          "far outside its data",
          "normal load above 50 N: more than the grip loads a fingerpad bears (tactile loads "
          "are a few newtons, Thesis Ch 1.2)", "fingerpad_load", ">"),
    Limit(256, "non_finite_input", "inputs", "finite", 0.0, "invalid",
          "Input check: a NaN or infinite input has no result (the pure functions give NaN)",
          "an input is not finite", "", "not finite"),
    Limit(16384, "non_finite_result", "key results (RESULT_FIELDS)",
          "finite where the inputs are", 0.0, "invalid",
          "Result check: a NaN or infinite result from finite inputs means the computation left "
          "the floating-point range (inputs far outside the scales the model describes)",
          "a result is not finite although the inputs are", "results", "not finite"),
    Limit(32768, "friction_above_measured", "friction coefficient mu", "<= 5", 5.0, "invalid",
          "Result check: beyond any skin friction measured; the fingerpad on the textures of "
          "Thesis Ch 4 and Paper E gave mu = 0.3-1.6, damp skin up to about 1.6, so a "
          "coefficient above 5 is outside every measurement the model was built on",
          "friction coefficient above 5: beyond any measured skin friction (0.3-1.6 on the "
          "textures of Ch 4 and Paper E, damp skin up to about 1.6)",
          "friction_coefficient", ">"),
)}
#: The friction coefficient above which a result is invalid (``friction_above_measured``).
MEASURED_FRICTION_LIMIT = LIMITS["friction_above_measured"].value

#: Array inputs of the model chains checked element by element by :func:`flag_non_finite`;
#: each has its own bit (from 2^16 on, in this order) so that the warning names it. Append
#: new names at the end: the bits of the existing ones must not move.
CHAIN_INPUTS = ("tip_radius", "spacing", "normal_load", "work_of_adhesion", "shear_strength",
                "loss_fraction", "ball_radius", "reduced_modulus", "hydration",
                "countersurface_modulus")
_FIRST_INPUT_BIT = 16
LIMITS.update({f"non_finite_{name}": Limit(
    1 << (_FIRST_INPUT_BIT + i), f"non_finite_{name}", name, "finite", 0.0, "invalid",
    "Input check: a NaN or infinite input has no result (the pure functions give NaN)",
    f"{name} is not finite", name, "not finite") for i, name in enumerate(CHAIN_INPUTS)})

#: Key result fields checked by :func:`evaluate_results` (``results.ResultMixin`` passes each
#: one a result has): NaN or infinite where the inputs were finite is invalid, with a bit per
#: field (from 2^40 on, in this order) so that the warning names it. Append new names at the
#: end: the bits of the existing ones must not move.
RESULT_FIELDS = ("friction_coefficient", "friction_force", "contact_ratio", "real_contact_area",
                 "contact_radius", "indentation", "effective_modulus")
_FIRST_RESULT_BIT = 40
LIMITS.update({f"non_finite_result_{name}": Limit(
    1 << (_FIRST_RESULT_BIT + i), f"non_finite_result_{name}", name,
    "finite where the inputs are", 0.0, "invalid",
    "Result check: a NaN or infinite result from finite inputs means the computation left "
    "the floating-point range (inputs far outside the scales the model describes)",
    f"{name} is not finite although the inputs are: the inputs are far outside the scales "
    f"the model describes", name, "not finite") for i, name in enumerate(RESULT_FIELDS)})

# every limit its own bit (the named input flags grow from 2^16, the result flags from 2^40;
# limits added later take bits from 2^56 on)
if len({lim.bit for lim in LIMITS.values()}) != len(LIMITS) or any(
        lim.bit >= 1 << 63 for lim in LIMITS.values()):
    raise RuntimeError("validity.LIMITS: every limit needs its own bit below 2^63")
INVALID_MASK = sum(lim.bit for lim in LIMITS.values() if lim.severity == "invalid")
#: The limits :func:`evaluate_limits` tests on its quantities, in table order.
_TESTED = tuple(lim for lim in LIMITS.values() if lim.comparison != "not finite")
#: Bits of a non-finite element of each chain input: the generic bit and the named one.
_NON_FINITE_BITS = {name: LIMITS["non_finite_input"].bit | LIMITS[f"non_finite_{name}"].bit
                    for name in CHAIN_INPUTS}
#: Bits of a non-finite element of each result field: the generic bit and the named one.
_NON_FINITE_RESULT_BITS = {
    name: LIMITS["non_finite_result"].bit | LIMITS[f"non_finite_result_{name}"].bit
    for name in RESULT_FIELDS}
#: The limits of the table that :func:`evaluate_results` tests on each result field (those
#: whose quantity is a result field: the contact ratio, the friction coefficient).
_RESULT_LIMITS = {name: tuple(lim for lim in _TESTED if lim.argument == name
                              and not lim.reference) for name in RESULT_FIELDS}


def _inside(name: str):
    """(high, inclusive) of the values of result field ``name`` that violate no result check
    (above -inf, below ``high``), or None when a limit of the field is not an upper bound."""
    high, inclusive = math.inf, False
    for lim in _RESULT_LIMITS[name]:
        if lim.comparison not in (">", ">="):
            return None
        if lim.value < high or (lim.value == high and lim.comparison == ">="):
            high, inclusive = lim.value, lim.comparison == ">"
    return high, inclusive


#: For the plain-number fast path of :func:`evaluate_results`: per result field, the values
#: that pass every check.
_INSIDE = {name: _inside(name) for name in RESULT_FIELDS}
#: A generic bit left out of the warnings when a named one of its family says it.
_GENERIC = {"non_finite_input": "non_finite_", "non_finite_result": "non_finite_result_"}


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


def _non_finite_bits(name: str) -> int:
    try:
        return _NON_FINITE_BITS[name]
    except KeyError:
        raise KeyError(f"non_finite_{name}") from None


def flag_non_finite(**inputs) -> np.ndarray:
    """Bits of ``non_finite_input`` and ``non_finite_<name>`` where an input is not finite.

    The inputs broadcast together; the result has their common shape (an int64 array).

    Parameters
    ----------
    **inputs : array_like
        Chain inputs by parameter name (each a name of :data:`CHAIN_INPUTS`), in SI.
    """
    shape = np.broadcast_shapes(*(np.shape(v) for v in inputs.values()))
    return _combine(shape, list(_non_finite_hits(inputs)))


def _non_finite_hits(inputs):
    """(bits, mask) of every input with a non-finite element (masks from a ChainInputs)."""
    if isinstance(inputs, ChainInputs):
        for name, bad in inputs.non_finite.items():
            yield _non_finite_bits(name), bad
        return
    for name, value in inputs.items():
        if isinstance(value, float):
            if not math.isfinite(value):
                yield _non_finite_bits(name), True
            continue
        bad = ~np.isfinite(np.asarray(value, dtype=float))
        if bad.any():
            yield _non_finite_bits(name), bad


def _shape(value) -> tuple:
    if type(value) is float:
        return ()
    return value.shape if isinstance(value, (np.ndarray, np.generic)) else np.shape(value)


def broadcast_shape(shapes) -> tuple:
    """``numpy.broadcast_shapes`` of ``shapes``, without its cost when they are all equal.

    Parameters
    ----------
    shapes : iterable of tuple
        Array shapes.
    """
    distinct = set(shapes)
    if len(distinct) == 1:
        return distinct.pop()
    if not distinct:
        return ()
    return np.broadcast_shapes(*distinct)


def _combine(shape: tuple, hits: list, widen: bool = True) -> np.ndarray:
    """The int64 bit mask of ``shape`` with each (bits, where) of ``hits`` set.

    Built compactly: the violations are boolean masks; they are combined in the narrowest
    unsigned type that holds the bits set (uint8 for the limits of bits 1-128, uint16 up to
    bit 2^15, uint32 for the named non-finite inputs, uint64 from bit 2^32: the named
    non-finite results and the fingerpad load) and widened to int64 once (``widen=False``:
    returned in that narrow type, for a caller that ORs it into int64 flags).
    """
    if not shape:       # OR, not a sum: several results may carry the same bit
        return np.array(functools.reduce(operator.or_, (bits for bits, where in hits
                                                        if where is True or where), 0),
                        dtype=np.int64)
    if not hits:
        return np.zeros(shape, np.int64)
    high = max(bits for bits, _ in hits)
    acc = np.zeros(shape, np.uint8 if high < 1 << 8 else np.uint16 if high < 1 << 16
                   else np.uint32 if high < 1 << 32 else np.uint64)
    one = acc.dtype.type
    for bits, where in hits:
        if where is True:
            acc |= one(bits)
        else:           # a bool mask as 0/1 bytes, times the bits (no int64 temporaries)
            acc |= np.asarray(where, dtype=bool).view(np.uint8) * one(bits)
    return acc.astype(np.int64) if widen else acc


#: The keywords :func:`evaluate_limits` accepts: every ``argument`` and ``reference`` of the
#: table but those of the non-finite inputs (given as ``inputs``).
LIMIT_QUANTITIES = frozenset(
    name for lim in LIMITS.values() if lim.comparison != "not finite"
    for name in (lim.argument, lim.reference) if name)


def _violated(lim: Limit, quantities: dict):
    """Where limit ``lim`` is violated: a bool for plain numbers, None for arrays no element
    of which violates it (one reduction finds that), else a bool array."""
    q = quantities[lim.argument]
    if lim.comparison == "outside":
        low, high = quantities[lim.reference]
        if isinstance(q, float):
            return bool(q < low or q > high)
        q = np.asarray(q, dtype=float)
        return (q < low) | (q > high)
    ref = quantities[lim.reference] if lim.reference else None
    if isinstance(q, float) and (ref is None or isinstance(ref, float)):
        bound = lim.value if ref is None else ref if lim.value == 1.0 else lim.value * ref
        return bool(_SCALAR_COMPARISONS[lim.comparison](q, bound))
    q = np.asarray(q, dtype=float)
    bound = lim.value
    if ref is not None:
        if np.ndim(ref) == 0 and math.isnan(ref):
            return False                # a comparison with NaN is False (unknown: no flag)
        ref = np.asarray(ref, dtype=float)
        bound = ref if lim.value == 1.0 else lim.value * ref
    if q.ndim and q.size and (type(bound) is float or np.ndim(bound) == 0):
        # the extreme element (NaN ignored) tells whether any violates: one reduction, its
        # comparison with the bound in Python floats
        extreme = (np.fmax if lim.comparison in (">", ">=") else np.fmin).reduce(q, axis=None)
        if not _SCALAR_COMPARISONS[lim.comparison](extreme, bound):    # numpy scalars
            return None
    return COMPARISONS[lim.comparison](q, bound)


def evaluate_limits(inputs=None, **quantities) -> np.ndarray:
    """Validity bit mask of every limit of :data:`LIMITS` that applies to the quantities given.

    The one function that evaluates the validity domain (Paper C Sec 4 and the other sources of
    :data:`LIMITS`): a limit applies when its ``argument`` (and its ``reference``, if it has
    one) is among ``quantities``; it is violated where ``argument <comparison> value *
    reference`` (see :class:`Limit`). The non-finite elements of the chain ``inputs`` get the
    bits of :func:`flag_non_finite` (from the masks a :class:`ChainInputs` recorded when it
    checked them, without looking at the inputs again). A comparison with NaN is False: a NaN
    quantity (e.g. an unknown saddle depth) flags nothing by itself; the NaN input behind it is
    flagged. Each limit gives a boolean mask; the masks are combined in a narrow integer type
    and widened once (``_combine``).

    Parameters
    ----------
    inputs : dict or ChainInputs, optional
        Chain inputs by parameter name (names of :data:`CHAIN_INPUTS`), checked for non-finite
        elements.
    **quantities : array_like
        Computed quantities by keyword (the ``argument`` and ``reference`` names of the table:
        ``contact_ratio``, ``relative_indentation``, ``indentation_over_radius``, ``spacing``,
        ``tip_radius``, ``ridge_width``, ``asperity_indentation``, ``saddle_depth``,
        ``length_scale`` with ``power_law_range`` as a (low, high) pair, ``normal_load`` with
        ``pull_off_force``, ``hydration`` [AU] with ``hydration_range``,
        ``summits_in_scan``, ``separation``, ``scan_over_ridge_area``,
        ``friction_coefficient``), in SI. The chains leave the result checks (the friction
        coefficient, the non-finite results) to :func:`evaluate_results`.

    Returns
    -------
    numpy.ndarray
        int64 bit mask broadcast over the inputs and quantities (0-d for scalars).
    """
    plan, compiled = _plans(frozenset(quantities))
    bits = _scalar_limits(compiled, inputs, quantities)
    if bits is not None:        # plain numbers: one float comparison per limit
        return np.array(bits, dtype=np.int64)
    return _combine(*_limit_hits(plan, inputs, quantities))


def add_limits(flags: np.ndarray, inputs=None, **quantities) -> np.ndarray:
    """``flags |= evaluate_limits(inputs, **quantities)``, in place: the bits of the limits
    violated are OR-ed into ``flags`` (nothing is written where none is, and no mask of zeros
    is made: a model chain adds the limits of each block of its points to its flags so).

    Parameters
    ----------
    flags : numpy.ndarray
        A writable int64 bit mask of the broadcast shape of the inputs and quantities
        (TypeError for another type, ValueError when read-only).
    inputs, **quantities
        As for :func:`evaluate_limits`.

    Returns
    -------
    numpy.ndarray
        ``flags``.
    """
    if not (isinstance(flags, np.ndarray) and flags.dtype == np.int64):
        raise TypeError(f"add_limits: flags must be an int64 numpy array, got "
                        f"{type(flags).__name__}")
    if not flags.flags.writeable:
        raise ValueError("add_limits: flags is read-only (the bits are OR-ed into it)")
    plan, compiled = _plans(frozenset(quantities))
    hits = None if inputs else _block_hits(compiled, quantities, flags.shape)
    if hits is not None:        # arrays of the flags' shape (a chain's block) and numbers
        shape = flags.shape
    else:
        shape, hits = _limit_hits(plan, inputs, quantities)
    if hits:            # OR-ed in from the narrow mask (no int64 temporary)
        mask = _combine(shape, hits, widen=False)
        np.bitwise_or(flags, mask.view(np.int64) if mask.dtype == np.uint64 else mask,
                      out=flags)
    elif shape != flags.shape and np.broadcast_shapes(shape, flags.shape) != flags.shape:
        raise ValueError(f"add_limits: flags of shape {flags.shape} cannot hold the limits "
                         f"of shape {shape}")
    return flags


@functools.lru_cache(maxsize=64)
def _plans(names: frozenset) -> tuple[tuple, tuple]:
    """The limits that apply to quantities of these names (:func:`_applicable`) and their
    :func:`_compiled_plan`, found once per set of names (a set of strings hashes faster than
    the limits themselves: a scalar call looks them up once)."""
    plan = _applicable(names)
    return plan, _compiled_plan(plan)


def _compiled_plan(plan: tuple) -> tuple:
    """``plan`` (limits of :data:`LIMITS`) as (bit, argument, reference or None, value,
    comparison on numbers, the same as a ufunc, the reduction whose extreme decides) tuples
    (the comparison None for ``outside``), made once per set of names (:func:`_plans`), for
    :func:`_scalar_limits` and :func:`_block_hits`."""
    return tuple((lim.bit, lim.argument, lim.reference or None, lim.value,
                  _SCALAR_COMPARISONS.get(lim.comparison), COMPARISONS[lim.comparison],
                  np.fmax if lim.comparison in (">", ">=") else np.fmin)
                 for lim in plan)


def _block_hits(plan: tuple, quantities: dict, shape: tuple) -> list | None:
    """The (bits, where) of :func:`_limit_hits` for quantities that are float64 arrays of
    ``shape`` (or numbers where a limit compares with one), as :func:`_violated` finds them:
    against a number, the extreme element (NaN ignored) says in one reduction whether any
    element violates the limit; against an array, one comparison; a comparison with NaN is
    False. None when a quantity is anything else (the general path then takes it)."""
    hits = []
    for bit, argument, reference, value, compare, ufunc, extreme_of in plan:
        q = quantities[argument]
        if type(q) is not np.ndarray or q.dtype != np.float64 or q.shape != shape \
                or not q.size:
            return None
        if compare is None:                     # outside a (low, high) range
            low, high = quantities[reference]
            where = (q < low) | (q > high)
        else:
            bound = value
            if reference is not None:
                ref = quantities[reference]
                if isinstance(ref, float):
                    if ref != ref:
                        continue                # NaN: unknown, no flag (the input is flagged)
                    bound = ref if value == 1.0 else value * ref
                elif type(ref) is np.ndarray and ref.shape == shape:
                    where = ufunc(q, ref if value == 1.0 else value * ref)
                    if where.any():
                        hits.append((bit, where))
                    continue
                else:
                    return None
            if not compare(extreme_of.reduce(q, axis=None), bound):
                continue                        # the extreme is inside: none violates
            where = ufunc(q, bound)
        if where.any():
            hits.append((bit, where))
    return hits


def _limit_hits(plan: tuple, inputs, quantities: dict) -> tuple:
    """(broadcast shape, [(bits, where), ...]) of the limits of ``plan`` that ``quantities``
    violate and of the non-finite ``inputs`` (arrays; ``where`` a bool mask or True)."""
    shapes = [_shape(v) for v in inputs.values()] if inputs else []
    hits = list(_non_finite_hits(inputs)) if inputs else []
    for lim in plan:
        violated = _violated(lim, quantities)
        if violated is None:    # arrays, nowhere violated: they still set the flags' shape
            shapes.append(_shape(quantities[lim.argument]))
            if lim.reference and lim.comparison != "outside":
                shapes.append(_shape(quantities[lim.reference]))
            continue
        if isinstance(violated, bool):
            if violated:
                hits.append((lim.bit, True))
            continue
        shapes.append(violated.shape)
        if violated.any():
            hits.append((lim.bit, violated))
    return broadcast_shape(shapes), hits


def _applicable(names: frozenset) -> tuple:
    """The limits of :data:`LIMITS` that apply to quantities of these names (their argument,
    and their reference if they have one, among them), in table order (:func:`_plans` keeps
    them per set of names)."""
    unknown = [name for name in names if name not in LIMIT_QUANTITIES]
    if unknown:
        raise TypeError(f"evaluate_limits got quantities no limit tests: "
                        f"{', '.join(sorted(unknown))} "
                        f"(known: {', '.join(sorted(LIMIT_QUANTITIES))})")
    return tuple(lim for lim in _TESTED if lim.argument in names
                 and (not lim.reference or lim.reference in names))


def _scalar_limits(plan: tuple, inputs, quantities: dict) -> int | None:
    """The bits of :func:`evaluate_limits` on plain numbers, as a Python int: each limit of
    ``plan`` (a :func:`_compiled_plan`) one float comparison, as :func:`_violated` makes it on
    plain numbers (a comparison with NaN is False); None as soon as a quantity or an input
    the limits read is not a plain number (the caller then takes the array path)."""
    if inputs:
        for value in inputs.values():
            if not isinstance(value, float):
                return None
    bits = 0
    for bit, argument, reference, value, compare, _ufunc, _extreme_of in plan:
        q = quantities[argument]
        if not isinstance(q, float):
            return None
        if compare is None:                 # outside a (low, high) range
            low, high = quantities[reference]
            hit = q < low or q > high
        elif reference is None:
            hit = compare(q, value)
        else:
            ref = quantities[reference]
            if not isinstance(ref, float):
                return None
            hit = compare(q, ref if value == 1.0 else value * ref)
        if hit:
            bits |= bit
    if inputs:
        for bit, where in _non_finite_hits(inputs):
            if where is True or where:
                bits |= bit
    return bits


def _result_hits(name: str, value, input_not_finite):
    """(bits, where) of every result check that ``value`` (result field ``name``) violates."""
    if isinstance(value, (float, np.floating)) or np.ndim(value) == 0:
        v = float(value)
        if not math.isfinite(v):
            inputs_bad = input_not_finite()
            if inputs_bad is None:
                yield _NON_FINITE_RESULT_BITS[name], True
            elif not inputs_bad.all():
                yield _NON_FINITE_RESULT_BITS[name], ~inputs_bad
            return
        for lim in _RESULT_LIMITS[name]:
            if _SCALAR_COMPARISONS[lim.comparison](v, lim.value):
                yield lim.bit, True
        return
    arr = value if isinstance(value, np.ndarray) and value.dtype.kind == "f" else \
        np.asarray(value, dtype=float)
    if not arr.size:
        return
    # the largest and smallest elements: both finite means every element is (a NaN makes
    # them NaN), and they tell whether any element violates a limit
    high = np.maximum.reduce(arr, axis=None)    # numpy scalars of the field's precision
    low = np.minimum.reduce(arr, axis=None)
    finite = None           # None: every element finite
    if not (-math.inf < low and high < math.inf):
        finite = np.isfinite(arr)
        bad = ~finite
        inputs_bad = input_not_finite()
        if inputs_bad is not None:
            bad = bad & ~inputs_bad             # those are flagged as non-finite inputs
        if bad.any():
            yield _NON_FINITE_RESULT_BITS[name], bad
    for lim in _RESULT_LIMITS[name]:
        compare = COMPARISONS[lim.comparison]
        if finite is None:
            extreme = high if lim.comparison in (">", ">=") else low
            if not _SCALAR_COMPARISONS[lim.comparison](extreme, lim.value):
                continue                        # the extreme is inside: no element violates
            violated = compare(arr, lim.value)
        else:
            with np.errstate(invalid="ignore"):
                violated = compare(arr, lim.value) & finite
        if violated.any():
            yield lim.bit, violated


def evaluate_results(flags, **fields) -> np.ndarray:
    """``flags`` with the result checks of :data:`LIMITS` added (an int64 bit mask).

    The checks on a model chain's results, where the result is built (``results.ResultMixin``
    calls this for every result object, so that each chain gets them in one place):

    * a field of :data:`RESULT_FIELDS` that is NaN or infinite where the inputs were finite
      (no ``non_finite_input`` bit in ``flags``): ``non_finite_result`` and
      ``non_finite_result_<field>``, invalid, with the warning ``"<field> is not finite
      although the inputs are ..."``;
    * the table's limits on a result field, on its finite elements: a friction coefficient
      above 5 (``friction_above_measured``: beyond any measured skin friction), a contact
      ratio at or beyond 1 (``contact_ratio``).

    Vectorised: one reduction per field when every element is finite and inside its limits,
    element masks only where one is not.

    Parameters
    ----------
    flags : array_like of int
        The validity bit masks the chain computed (:func:`evaluate_limits`).
    **fields : array_like
        Result fields by name (names of :data:`RESULT_FIELDS`), each broadcastable with
        ``flags``.

    Returns
    -------
    numpy.ndarray
        ``flags`` itself when no check is violated, else a new int64 array of the broadcast
        shape of ``flags`` and the fields.
    """
    for name, value in fields.items():       # plain numbers inside every check: nothing to add
        if name not in _INSIDE:
            unknown = sorted(k for k in fields if k not in _INSIDE)
            raise TypeError(f"evaluate_results got fields it does not check: "
                            f"{', '.join(unknown)} (known: {', '.join(RESULT_FIELDS)})")
        if value is None:
            continue
        inside = _INSIDE[name]
        if inside is None or not (isinstance(value, float) or (
                value.__class__ is np.ndarray and value.ndim == 0)):
            break
        x, (high, inclusive) = float(value), inside
        if not (-math.inf < x <= high if inclusive else -math.inf < x < high):
            break
    else:
        return flags
    flags_arr = np.asarray(flags)
    if flags_arr.dtype != np.int64:
        flags_arr = flags_arr.astype(np.int64)
    cache = []

    def input_not_finite():
        """Where ``flags`` marks a non-finite input (None: nowhere); looked at once, and only
        when a result is not finite."""
        if not cache:
            bad = (flags_arr & LIMITS["non_finite_input"].bit) != 0
            cache.append(bad if bad.any() else None)
        return cache[0]

    hits = []
    for name, value in fields.items():
        if value is not None:
            hits.extend(_result_hits(name, value, input_not_finite))
    if not hits:
        return flags
    shape = broadcast_shape([flags_arr.shape] + [np.shape(w) for _, w in hits
                                                 if w is not True])
    return np.asarray(flags_arr | _combine(shape, hits))


class ChainInputs(dict):
    """The inputs of one model chain call, each checked once (a dict of name -> SI value).

    :meth:`check` is :func:`check_chain_input` that also records where the input is not
    finite, so that :func:`evaluate_limits` (given this object as ``inputs``) flags those
    elements without looking at the input again. A scalar input is kept as a
    ``numpy.float64``.
    """

    def __init__(self):
        super().__init__()
        #: name -> bool mask of the non-finite elements (True for a scalar); absent if none
        self.non_finite: dict = {}

    def check(self, x, name: str, unit: str = "", *, minimum: float | None = 0.0,
              maximum: float | None = None, min_inclusive: bool = False,
              max_inclusive: bool = True, record: bool = True):
        """``x`` checked as :func:`check_chain_input` does, recorded under ``name``.

        Parameters
        ----------
        x : array_like
            The input, in SI.
        name : str
            Parameter name (a name of :data:`CHAIN_INPUTS`).
        unit : str
            SI unit, for messages.
        minimum, maximum : float or None
            Valid range of the finite elements (exclusive minimum by default).
        min_inclusive, max_inclusive : bool
            Whether each bound is allowed.
        record : bool
            Keep it for :func:`evaluate_limits` (False: checked, not flagged by name).

        Returns
        -------
        numpy.ndarray or numpy.float64
            The input as floats, its non-finite elements NaN.
        """
        if type(x) is float and _in_range(x, x, minimum, maximum, min_inclusive,
                                          max_inclusive):
            value = np.float64(x)           # a plain number in range: nothing else to do
            if record:
                self[name] = value
            return value
        arr = np.asarray(x, dtype=float)
        if arr.ndim == 0:
            v = float(arr)
            if not _in_range(v, v, minimum, maximum, min_inclusive, max_inclusive):
                if math.isfinite(v):      # out of range: the error of check_array
                    check_array(arr, name, unit, minimum=minimum, maximum=maximum,
                                min_inclusive=min_inclusive, max_inclusive=max_inclusive)
                else:
                    v = math.nan
                    if record:
                        self.non_finite[name] = True
            value = np.float64(v)
        elif arr.size and _in_range(float(arr.min()), float(arr.max()), minimum, maximum,
                                    min_inclusive, max_inclusive):
            value = arr
        else:
            finite = np.isfinite(arr)
            if not finite.all():
                arr = np.where(finite, arr, np.nan)
                if record:
                    self.non_finite[name] = ~finite
            value = check_array(arr, name, unit, minimum=minimum, maximum=maximum,
                                min_inclusive=min_inclusive, max_inclusive=max_inclusive)
        if record:
            self[name] = value
        return value


def check_chain_input(x, name: str, unit: str = "", *, minimum: float | None = 0.0,
                      maximum: float | None = None, min_inclusive: bool = False,
                      max_inclusive: bool = True) -> np.ndarray:
    """An array input of a model chain as a float array, its non-finite elements made NaN.

    The chain boundary's check (the input policy of docs/validity.md): finite elements outside
    the range raise :class:`~tactile_friction.units.InputError` as
    :func:`~tactile_friction.units.check_array` does, while NaN, +inf and -inf elements become
    NaN, which the pure functions let through; :func:`evaluate_limits` then marks them invalid
    with the warning ``"<name> is not finite"``. The other elements are unaffected.

    Parameters
    ----------
    x : array_like
        The input, in SI.
    name : str
        Parameter name (a name of :data:`CHAIN_INPUTS`), for error messages.
    unit : str
        SI unit, for messages.
    minimum, maximum : float or None
        Valid range of the finite elements (exclusive minimum by default).
    min_inclusive, max_inclusive : bool
        Whether each bound is allowed.
    """
    arr = np.asarray(x, dtype=float)
    if arr.ndim and arr.size and _in_range(float(arr.min()), float(arr.max()), minimum,
                                           maximum, min_inclusive, max_inclusive):
        return arr                      # finite and in range: two reductions, no temporaries
    finite = np.isfinite(arr)
    if not finite.all():
        arr = np.where(finite, arr, np.nan)
    return check_array(arr, name, unit, minimum=minimum, maximum=maximum,
                       min_inclusive=min_inclusive, max_inclusive=max_inclusive)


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
    keys = {lim.key for lim in hits}
    # a generic bit is left out when a named one of its family says it
    dropped = {generic for generic, prefix in _GENERIC.items() if generic in keys and any(
        k.startswith(prefix) and k not in _GENERIC
        and (generic != "non_finite_input" or not k.startswith("non_finite_result"))
        for k in keys)}
    hits = [lim for lim in hits if lim.key not in dropped]
    hits.sort(key=lambda lim: lim.severity != "invalid")
    return [f"{'invalid' if lim.severity == 'invalid' else 'caution'}: {lim.message}"
            for lim in hits]
