r"""Inverse design: textures that give a wanted coefficient of friction (``tactile design``).

Given a target mu (a value with a tolerance, or a range) at a load and skin state, and
manufacturing bounds on tip radius, spacing and asperity height, the (R, lambda) plane within
the bounds is evaluated on a log grid; textures whose nominal mu lies in the target range and
that are valid (every limit of :mod:`tactile_friction.validity`, including the saddle check
with the saddle points at half the asperity height, as on the thesis's samples: Table 4.1) are
kept, and ranked by robustness:

1. the probability that mu stays in the target range over the population (Monte Carlo over
   :mod:`tactile_friction.variability`, reproducible with a seed), then
2. the largest departure of mu from the target's centre over the other skin states
   (cleaned, normal, hydrated).

The search is bounded, and :func:`search_designs` says where the bounds shape the answer
(:class:`DesignSearch`): which candidates sit at a search bound (``Design.at_bounds``) or next
to one (``Design.near_bounds``, within :data:`NEAR_FRACTION` of the logarithmic span), which
bounds the textures on target reach, and the lowest and highest mu of a valid texture within
the bounds (a target outside them cannot be met, and where they lie says which bound to widen).
The asperity height is not searched: mu does not depend on it, and the tallest allowed
asperities keep the skin farthest from the saddle points.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field

import numpy as np

from .bodies.condition import SKIN_CONDITIONS
from .bodies.finger import Fingerpad
from .bodies.finger_file import resolve_finger
from .calibration import resolve_model_inputs
from .models.finger_on_texture import finger_on_texture
from .units import InputError
from .validity import describe
from .variability import VARIABLE_INPUTS, friction_coefficient_draws, sample_inputs

__all__ = ["DESIGN_VARIABLES", "Design", "DesignSearch", "NEAR_FRACTION", "SADDLE_FRACTION",
           "design_textures", "search_designs"]

#: saddle-point height as a fraction of the asperity height (Table 4.1: 9/18 to 12/24)
SADDLE_FRACTION = 0.5

#: the design variables with their SI units; the first two are searched (the log grid)
DESIGN_VARIABLES = {"tip_radius": "m", "spacing": "m", "asperity_height": "m"}
_SEARCHED = ("tip_radius", "spacing")

#: a candidate is next to a bound within this fraction of the logarithmic search span
NEAR_FRACTION = 0.2


@dataclass(frozen=True)
class Design:
    """One candidate texture.

    ``at_bounds`` names the searched variables (``tip_radius``, ``spacing``) whose value is a
    search bound (``"lower"`` or ``"upper"``): the search could not look past it.
    ``near_bounds`` also holds those within :data:`NEAR_FRACTION` of a bound (log span).
    """

    tip_radius: float
    spacing: float
    asperity_height: float
    saddle_height: float
    friction_coefficient: float          # nominal, at the target skin state
    probability_in_target: float          # over the population
    band: tuple[float, float]             # 5-95% over the population
    by_skin: dict                         # skin state -> mu
    worst_skin_departure: float           # max |mu_state - target centre|
    adhesion_share: float                 # adhesion part / mu, nominal
    valid: bool
    at_bounds: dict = field(default_factory=dict)      # variable -> "lower" | "upper"
    near_bounds: dict = field(default_factory=dict)    # variable -> "lower" | "upper"


@dataclass(frozen=True)
class DesignSearch:
    """The answer of :func:`search_designs`: the candidates and how the bounds shaped them."""

    designs: list                         # Design, most robust first
    target: tuple[float, float]           # the target range of mu
    bounds: dict                          # variable -> (min, max) [m]
    grid: int                             # points per searched axis (log grid)
    #: lowest and highest mu of a valid texture on the grid (None: no valid texture), each
    #: with its texture: {"friction_coefficient", "tip_radius", "spacing", "at_bounds"}
    lowest: dict | None
    highest: dict | None
    #: searched variable -> the bounds ("lower", "upper") that textures on target reach
    region_at_bounds: dict
    #: grid points whose mu is on target but that are invalid, and their commonest reasons
    on_target_invalid: int = 0
    invalid_reasons: tuple[str, ...] = ()

    @property
    def searched(self) -> tuple[str, ...]:
        """The searched variables (the axes of the grid)."""
        return _SEARCHED

    @property
    def all_at_bound(self) -> bool:
        """Whether every candidate sits at a search bound (there is at least one)."""
        return bool(self.designs) and all(d.at_bounds for d in self.designs)

    @property
    def crowded_bounds(self) -> dict:
        """Searched variable -> the bound every candidate is next to (``near_bounds``)."""
        out = {}
        if not self.designs:
            return out
        for name in _SEARCHED:
            sides = {d.near_bounds.get(name) for d in self.designs}
            if len(sides) == 1 and None not in sides:
                out[name] = sides.pop()
        return out

    @property
    def outside_reach(self) -> str | None:
        """``"above"`` or ``"below"`` when the whole target range lies beyond the mu of every
        valid texture within the bounds (``"none valid"`` without one); None otherwise."""
        lo, hi = self.target
        if self.lowest is None:
            return "none valid"
        if lo > self.highest["friction_coefficient"]:
            return "above"
        if hi < self.lowest["friction_coefficient"]:
            return "below"
        return None

    def as_json(self) -> dict:
        """The search as data (SI): bounds, reach and where the bounds shaped the answer."""
        bounds = {name: {"min": float(a), "max": float(b), "unit": DESIGN_VARIABLES[name],
                         "searched": name in _SEARCHED}
                  for name, (a, b) in self.bounds.items()}
        bounds["asperity_height"]["chosen"] = "upper"
        return {"bounds": bounds, "grid": self.grid, "target_range": list(self.target),
                "lowest": self.lowest, "highest": self.highest,
                "region_at_bounds": {k: list(v) for k, v in self.region_at_bounds.items()},
                "all_candidates_at_bound": self.all_at_bound,
                "candidates_near_bound": self.crowded_bounds,
                "target_outside_reach": self.outside_reach,
                "on_target_invalid": self.on_target_invalid,
                "invalid_reasons": list(self.invalid_reasons)}


def _side(index: int, last: int) -> str | None:
    return "lower" if index == 0 else "upper" if index == last else None


def _near(value: float, lo: float, hi: float) -> str | None:
    p = np.log(value / lo) / np.log(hi / lo)
    return "lower" if p <= NEAR_FRACTION else "upper" if p >= 1 - NEAR_FRACTION else None


def search_designs(target, *, tolerance: float = 0.05, normal_load: float = 1.0,
                   skin: str = "normal", tip_radius_range=(1e-6, 20e-6),
                   spacing_range=(10e-6, 300e-6), asperity_height_range=(10e-6, 30e-6),
                   grid: int = 60, samples: int = 200, seed=0, top: int = 10,
                   finger: Fingerpad | str = "thesis-index", shear_law=None,
                   shear_strength=None, calibration=None) -> DesignSearch:
    """Feasible textures for a target coefficient of friction, most robust first, with where
    the search bounds shaped the answer.

    Parameters
    ----------
    target : float or (float, float)
        Wanted mu, or a range (low, high).
    tolerance : float
        Half-width of the target range around a single value [-].
    normal_load : float
        Load [N].
    skin : str
        Skin state of the target (``cleaned``, ``normal``, ``damp``, ``hydrated``).
    tip_radius_range, spacing_range, asperity_height_range : (float, float)
        Manufacturing bounds [m].
    grid : int
        Points per axis of the (R, lambda) log grid.
    samples : int
        Monte Carlo draws for the robustness ranking.
    seed : int
        Seed of the draws.
    top : int
        Number of designs returned.
    finger : Fingerpad or str
        The fingerpad.
    shear_law, shear_strength : optional
        The shear law (the best calibration by default).
    calibration : ModelCalibration, str or os.PathLike, optional
        Calibration applied when no shear strength or law is given (a file from
        ``tactile fit --output``; the default calibration otherwise).

    Returns
    -------
    DesignSearch
    """
    lo, hi = (target - tolerance, target + tolerance) if np.ndim(target) == 0 else target
    lo, hi = float(lo), float(hi)
    if not (np.isfinite(lo) and np.isfinite(hi) and 0 < lo < hi):
        raise InputError(f"target = {target!r} is out of range: expected mu > 0 (a value with a "
                         "positive tolerance, or low < high)")
    bounds = {}
    for name, (a, b) in (("tip_radius", tip_radius_range), ("spacing", spacing_range),
                         ("asperity_height", asperity_height_range)):
        if not (a > 0 and b > a and np.isfinite(b)):
            raise InputError(f"{name}_range = ({a:g}, {b:g}) m is out of range: expected "
                             "0 < min < max")
        bounds[name] = (float(a), float(b))
    if grid < 2 or top < 1:
        raise InputError("grid must be >= 2 and top >= 1")
    fp = resolve_finger(finger)
    settled = resolve_model_inputs(shear_strength, shear_law, calibration=calibration,
                                   skin=skin)
    shear_strength, shear_law = settled.shear_strength, settled.shear_law
    w_target, beta = settled.work_of_adhesion, settled.loss_fraction
    r = np.geomspace(*bounds["tip_radius"], grid)[:, None]
    lam = np.geomspace(*bounds["spacing"], grid)[None, :]
    # the tallest allowed asperities leave the most room above the saddle points
    h = bounds["asperity_height"][1]
    common = dict(shear_law=shear_law, shear_strength=shear_strength, finger=fp,
                  asperity_height=h, saddle_height=SADDLE_FRACTION * h)
    nominal = finger_on_texture(r, lam, normal_load, work_of_adhesion=w_target,
                                loss_fraction=beta, hydration=settled.hydration, **common)
    mu = np.broadcast_to(np.asarray(nominal.friction_coefficient, dtype=float), (grid, grid))
    valid = np.broadcast_to(np.asarray(nominal.valid, dtype=bool), (grid, grid))
    in_range = (mu >= lo) & (mu <= hi)
    ok = in_range & valid

    def texture_at(i, j) -> dict:
        return {"friction_coefficient": float(mu[i, j]), "tip_radius": float(r[i, 0]),
                "spacing": float(lam[0, j]),
                "at_bounds": {k: s for k, s in (("tip_radius", _side(i, grid - 1)),
                                                ("spacing", _side(j, grid - 1))) if s}}

    shown = np.where(valid & np.isfinite(mu), mu, np.nan)
    lowest = highest = None
    if np.isfinite(shown).any():
        lowest = texture_at(*np.unravel_index(np.nanargmin(shown), shown.shape))
        highest = texture_at(*np.unravel_index(np.nanargmax(shown), shown.shape))
    region = {}
    for name, edges in (("tip_radius", (ok[0, :], ok[-1, :])),
                        ("spacing", (ok[:, 0], ok[:, -1]))):
        sides = tuple(s for s, e in zip(("lower", "upper"), edges, strict=True) if e.any())
        if sides:
            region[name] = sides
    bad = in_range & ~valid
    reasons = ()
    if bad.any():
        flags = np.broadcast_to(np.asarray(nominal.validity_flags), (grid, grid))[bad]
        counted = Counter()
        for f, n in zip(*np.unique(flags, return_counts=True), strict=True):
            for message in describe(int(f)):
                if message.startswith("invalid"):
                    counted[message] += int(n)
        reasons = tuple(m for m, _ in counted.most_common(2))
    search = dict(target=(lo, hi), bounds=bounds, grid=int(grid), lowest=lowest,
                  highest=highest, region_at_bounds=region, on_target_invalid=int(bad.sum()),
                  invalid_reasons=reasons)
    ii, jj = np.nonzero(ok)
    if ii.size == 0:
        return DesignSearch([], **search)
    # every skin state with its reading, W12 and beta (docs/hydration.md)
    states = {name: finger_on_texture(r, lam, normal_load, **settled.state_inputs(name),
                                      **common) for name in SKIN_CONDITIONS}
    centre = 0.5 * (lo + hi)

    # the work-of-adhesion spread of Ch 2.2.3 is that of untreated skin
    params = tuple(p for p in VARIABLE_INPUTS if p != "work_of_adhesion" or skin == "normal")
    cand_r, cand_l = r[ii, 0], lam[0, jj]
    draws = sample_inputs(samples, seed=seed, parameters=params, finger=fp)
    mc = friction_coefficient_draws(draws, cand_r, cand_l, normal_load, shear_law=shear_law,
                                    shear_strength=shear_strength, finger=fp,
                                    work_of_adhesion=w_target, loss_fraction=beta,
                                    hydration=settled.hydration)
    prob = np.mean((mc >= lo) & (mc <= hi), axis=0)
    p05, p95 = np.nanpercentile(mc, [5, 95], axis=0)
    by_state = {s: np.broadcast_to(np.asarray(st.friction_coefficient, dtype=float),
                                   (grid, grid)) for s, st in states.items()}
    dep = np.max([np.abs(m[ii, jj] - centre) for m in by_state.values()], axis=0)
    order = np.lexsort((dep, -prob))[:top]
    adh = np.broadcast_to(np.asarray(nominal.adhesion_friction_coefficient, dtype=float),
                          (grid, grid))
    designs = []
    for k in order:
        i, j = ii[k], jj[k]
        values = {"tip_radius": float(cand_r[k]), "spacing": float(cand_l[k])}
        at = {n: s for n, s in (("tip_radius", _side(i, grid - 1)),
                                ("spacing", _side(j, grid - 1))) if s}
        near = {**{n: s for n in _SEARCHED if (s := _near(values[n], *bounds[n]))}, **at}
        designs.append(Design(values["tip_radius"], values["spacing"], float(h),
                              float(SADDLE_FRACTION * h), float(mu[i, j]), float(prob[k]),
                              (float(p05[k]), float(p95[k])),
                              {s: float(m[i, j]) for s, m in by_state.items()}, float(dep[k]),
                              float(adh[i, j] / mu[i, j]), True, at, near))
    return DesignSearch(designs, **search)


def design_textures(target, **options) -> list[Design]:
    """Feasible textures for a target coefficient of friction, most robust first: the
    candidates of :func:`search_designs` (which also says where the bounds shaped them).

    Parameters
    ----------
    target : float or (float, float)
        Wanted mu, or a range (low, high).
    **options
        ``tolerance``, ``normal_load``, ``skin``, ``tip_radius_range``, ``spacing_range``,
        ``asperity_height_range``, ``grid``, ``samples``, ``seed``, ``top``, ``finger``,
        ``shear_law``, ``shear_strength``, ``calibration``: as for :func:`search_designs`.
    """
    return search_designs(target, **options).designs
