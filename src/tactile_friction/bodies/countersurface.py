r"""The countersurface: the elastic body the skin touches (rigid in the thesis).

The thesis takes the counterbody as much stiffer than the skin, :math:`E_{counterbody} \gg
E_{skin}`, so that the reduced modulus of Eq 2.7 depends on the skin alone (Thesis Ch 2.1,
Paper B Eq 6, Paper C Eq 6). A :class:`Countersurface` keeps the Young's modulus and Poisson
ratio of a softer one; its :attr:`~Countersurface.reduced_modulus` :math:`E/(1-\nu^2)` is the
countersurface's term of Eq 2.7 (combined with the skin's by
:func:`tactile_friction.contact.compliant.series_reduced_modulus`).

Presets (``data/countersurfaces.csv``, each row with its source): ``rigid`` (the thesis's
assumption), ``stainless steel`` (alias ``steel``), ``glass``, ``PP``, ``TPU`` and
``silicone``. Names are matched case-insensitively; ``steel`` is the only alias.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..data import read_table
from ..units import InputError, as_si, format_range, lookup, ureg

__all__ = ["COUNTERSURFACE_PRESETS", "Countersurface", "countersurface_moduli",
           "countersurface_preset",
           "resolve_countersurface"]

#: Valid range of the Poisson ratio [-] (0 to 0.5; auxetic materials are not covered).
POISSON_MIN, POISSON_MAX = 0.0, 0.5

_MODULUS_RANGE = f"{format_range(0.0, None, 'Pa')}, or inf for a rigid countersurface"


def _young_modulus(value) -> float:
    """``value`` as a Young's modulus in Pa: > 0 and finite, or +inf (rigid)."""
    original = value
    if isinstance(value, str):
        if value.strip().lower() in ("inf", "+inf", "infinity"):
            return math.inf
        try:                                # "inf Pa", "inf GPa": an infinite quantity
            parsed = ureg().Quantity(value.strip())
        except Exception:  # pint raises several exception types; as_si reports bad text
            parsed = None
        if hasattr(parsed, "units") and np.isposinf(np.asarray(parsed.magnitude, float)).all():
            value = parsed
    magnitude = getattr(value, "magnitude", value)
    if not isinstance(value, str):
        try:
            arr = np.asarray(magnitude, dtype=float)
        except (TypeError, ValueError):
            arr = None
        if arr is not None and arr.ndim == 0 and np.isposinf(arr):
            if hasattr(value, "units"):     # an infinite pint quantity: check its dimension
                try:
                    as_si(1.0 * value.units, "young_modulus", "Pa")
                except InputError:
                    raise InputError(f"young_modulus = {original!s} has the wrong dimension: "
                                     f"expected a modulus in units convertible to Pa "
                                     f"(e.g. '20 MPa')") from None
            return math.inf
    try:
        e = as_si(value, "young_modulus", "Pa")
    except InputError as exc:
        if "out of range" in str(exc) or "is not a number" in str(exc):
            raise InputError(f"{str(exc).split(': expected', 1)[0]}: expected "
                             f"{_MODULUS_RANGE}") from None
        raise
    if np.ndim(e) != 0:
        raise InputError(f"young_modulus = {original!r} is not a single value: expected one "
                         f"number {_MODULUS_RANGE}")
    return float(e)


def _poisson_ratio(value) -> float:
    nu = as_si(value, "poisson_ratio", "", minimum=POISSON_MIN, maximum=POISSON_MAX,
               min_inclusive=True)
    if np.ndim(nu) != 0:
        raise InputError(f"poisson_ratio = {value!r} is not a single value: expected one number "
                         f"{format_range(POISSON_MIN, POISSON_MAX, '', True)}")
    return float(nu)


def countersurface_moduli(young_modulus, poisson_ratio) -> tuple[np.ndarray, np.ndarray]:
    """Arrays of custom countersurfaces (a list or a range of moduli or Poisson ratios), each
    element checked as :class:`Countersurface` checks one value; the reduced modulus of Eq 2.7
    is ``E / (1 - nu^2)`` element by element.

    Parameters
    ----------
    young_modulus : array_like
        Young's modulus E [Pa] of each countersurface, > 0 and finite (a rigid one is a single
        ``inf``, :class:`Countersurface`).
    poisson_ratio : array_like
        Poisson's ratio nu [-] of each, in [0, 0.5].

    Returns
    -------
    tuple of numpy.ndarray
        (E, nu), broadcast together.
    """
    e = np.asarray(as_si(young_modulus, "countersurface_young_modulus", "Pa"), dtype=float)
    nu = np.asarray(as_si(poisson_ratio, "countersurface_poisson_ratio", "", minimum=POISSON_MIN,
                          maximum=POISSON_MAX, min_inclusive=True), dtype=float)
    try:
        return tuple(np.broadcast_arrays(e, nu))
    except ValueError:
        raise InputError(f"countersurface_young_modulus {e.shape} and countersurface_poisson_ratio "
                         f"{nu.shape} do not broadcast together: give arrays of one length (or "
                         "one value)") from None


@dataclass(frozen=True)
class Countersurface:
    """An isotropic elastic countersurface, treated as a homogeneous half-space (Eq 2.7).

    Attributes
    ----------
    young_modulus : float
        Young's modulus E [Pa], > 0; ``inf`` for a rigid countersurface. Text with a unit
        (``"20 MPa"``), a pint quantity or a number in Pa.
    poisson_ratio : float
        Poisson's ratio nu [-], in [0, 0.5].
    name : str
        Preset name, or ``custom``.
    source : str
        Where the values come from.
    assumed : bool
        True when a value is assumed rather than measured or tabulated for the material.
    """

    young_modulus: float
    poisson_ratio: float
    name: str = "custom"
    source: str = ""
    assumed: bool = False

    def __post_init__(self):
        object.__setattr__(self, "young_modulus", _young_modulus(self.young_modulus))
        object.__setattr__(self, "poisson_ratio", _poisson_ratio(self.poisson_ratio))
        object.__setattr__(self, "assumed", bool(self.assumed))

    @property
    def is_rigid(self) -> bool:
        """True for an infinite Young's modulus (the thesis's rigid counterbody)."""
        return math.isinf(self.young_modulus)

    @property
    def reduced_modulus(self) -> float:
        """The countersurface's reduced modulus E/(1-nu^2) [Pa], its term of Eq 2.7; inf if rigid."""
        return self.young_modulus / (1.0 - self.poisson_ratio**2)


def _yes(text: str) -> bool:
    t = text.strip().lower()
    if t not in ("yes", "no"):
        raise ValueError(f"countersurfaces.csv: assumed must be yes or no, not {text!r}")
    return t == "yes"


COUNTERSURFACE_PRESETS: dict[str, Countersurface] = {
    row["name"]: Countersurface(float(row["young_modulus"]), float(row["poisson_ratio"]),
                                row["name"], row["source"], _yes(row["assumed"]))
    for row in read_table("countersurfaces")
}

#: Alternative names (lower case) of presets; matching is case-insensitive.
COUNTERSURFACE_ALIASES: dict[str, str] = {"steel": "stainless steel"}


def countersurface_preset(name: str) -> Countersurface:
    """A bundled countersurface by name (``rigid``: Thesis Ch 2.1 Eq 2.7; ``PP``: Paper C Table 1).

    Parameters
    ----------
    name : str
        Preset name, a key of :data:`COUNTERSURFACE_PRESETS` (``rigid``, ``stainless steel``,
        ``glass``, ``PP``, ``TPU``, ``silicone``), in any case; ``steel`` is an alias of
        ``stainless steel``.
    """
    if not isinstance(name, str):
        raise InputError(f"countersurface = {name!r} is not a preset name: expected one of "
                         f"{', '.join(COUNTERSURFACE_PRESETS)}")
    key = " ".join(name.strip().lower().split())
    key = COUNTERSURFACE_ALIASES.get(key, key)
    by_lower = {k.lower(): k for k in COUNTERSURFACE_PRESETS}
    try:
        return lookup(COUNTERSURFACE_PRESETS, by_lower.get(key, name), "countersurface")
    except InputError as exc:
        raise InputError(f"{exc} (any case; 'steel' = 'stainless steel')") from None


def resolve_countersurface(countersurface=None, young_modulus=None,
                           poisson_ratio=None, *, default: str | None = None) -> Countersurface:
    """The countersurface from a preset, an object or a modulus with Poisson ratio (Eq 2.7).

    With nothing given it is the thesis's rigid countersurface (Thesis Ch 2.1: E_counterbody
    >> E_skin). Give either ``countersurface`` or ``young_modulus`` together with
    ``poisson_ratio``, not both.

    Parameters
    ----------
    countersurface : str or Countersurface, optional
        A preset name (see :func:`countersurface_preset`) or a :class:`Countersurface`.
    young_modulus : float, str or pint.Quantity, optional
        Young's modulus E of a custom countersurface (``"20 MPa"``; a number is in Pa),
        > 0 or inf; requires ``poisson_ratio``.
    poisson_ratio : float, optional
        Poisson's ratio nu of a custom countersurface [-], in [0, 0.5]; requires
        ``young_modulus``.
    default : str, optional
        The preset used when nothing is given (a texture preset's material); rigid when None
        or empty.

    Returns
    -------
    Countersurface
    """
    custom = young_modulus is not None or poisson_ratio is not None
    if countersurface is not None and custom:
        given = [n for n, v in (("young_modulus", young_modulus),
                                ("poisson_ratio", poisson_ratio)) if v is not None]
        raise InputError(f"countersurface = {countersurface!r} was given together with "
                         f"{' and '.join(given)}: give either a countersurface (a preset or a "
                         f"Countersurface) or young_modulus with poisson_ratio, not both")
    if countersurface is not None:
        if isinstance(countersurface, Countersurface):
            return countersurface
        if isinstance(countersurface, str):
            return countersurface_preset(countersurface)
        raise InputError(f"countersurface = {countersurface!r} is neither a preset name nor a "
                         f"Countersurface: expected one of {', '.join(COUNTERSURFACE_PRESETS)}")
    if young_modulus is not None and poisson_ratio is None:
        raise InputError("poisson_ratio is missing: a custom countersurface needs it with "
                         f"young_modulus (expected "
                         f"{format_range(POISSON_MIN, POISSON_MAX, '', True)})")
    if poisson_ratio is not None and young_modulus is None:
        raise InputError("young_modulus is missing: a custom countersurface needs it with "
                         f"poisson_ratio (expected {_MODULUS_RANGE})")
    if custom:
        return Countersurface(young_modulus, poisson_ratio)
    return countersurface_preset(default) if default else COUNTERSURFACE_PRESETS["rigid"]
