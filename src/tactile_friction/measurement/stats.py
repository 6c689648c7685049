"""Statistics of repeated friction measurements (Paper E Eq 3, Thesis Ch 4.1.3)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import optimize

from ..units import InputError

__all__ = ["RepeatTrend", "population_sd", "repeat_trend"]


def population_sd(values) -> float:
    r"""Population standard deviation, Paper E Eq 3: :math:`\sigma = \sqrt{\sum(\mu_i - \bar\mu)^2/n}`.

    Parameters
    ----------
    values : array_like
        Coefficients of friction of the single measurements.
    """
    v = np.asarray(values, dtype=float).ravel()
    if v.size == 0:
        return float("nan")
    return float(np.sqrt(np.mean((v - v.mean()) ** 2)))


@dataclass(frozen=True)
class RepeatTrend:
    """How mu evolves over repeated sliding cycles (Ch 4.1.3: it decreases, then levels off)."""

    slope: float            # linear trend [mu per repeat]
    initial: float          # fitted mu at the first repeat
    plateau: float          # fitted mu_inf of mu = mu_inf + A exp(-(k-1)/k0)
    decay_repeats: float    # k0 [repeats] (inf when no decay is resolved)
    levels_off_at: int | None   # first repeat from which every value stays within tolerance
    tolerance: float        # of the plateau, relative
    model: str              # "exponential" or "linear"


def repeat_trend(values, *, tolerance: float = 0.05) -> RepeatTrend:
    r"""Trend of mu over repeats and where it levels off.

    Fits :math:`\mu_k = \mu_\infty + A e^{-(k-1)/k_0}` (k = 1, 2, ...) by least squares, with a
    linear fit as fallback when the exponential is not resolved. ``levels_off_at`` is the first
    repeat k from which every later value lies within ``tolerance`` (relative) of the plateau
    (the thesis: constant after about 20 repeats).

    Parameters
    ----------
    values : array_like
        mu of each repeat, in order (at least 3).
    tolerance : float
        Relative band around the plateau.
    """
    y = np.asarray(values, dtype=float).ravel()
    if y.size < 3 or not np.all(np.isfinite(y)):
        raise InputError(f"repeat_trend needs at least 3 finite values (got {y.size})")
    k = np.arange(1, y.size + 1, dtype=float)
    slope, intercept = np.polyfit(k, y, 1)
    model = "linear"
    plateau, amp, k0 = float(y[-max(1, y.size // 4):].mean()), float(y[0] - y[-1]), np.inf
    try:
        popt, _ = optimize.curve_fit(lambda x, p, a, c: p + a * np.exp(-(x - 1) / c), k, y,
                                     p0=(plateau, amp if amp else 1e-3, max(y.size / 4, 1.0)),
                                     maxfev=5000)
        if np.all(np.isfinite(popt)) and 0 < popt[2] < 10 * y.size:
            plateau, amp, k0 = float(popt[0]), float(popt[1]), float(popt[2])
            model = "exponential"
    except (RuntimeError, ValueError):
        pass
    inside = np.abs(y - plateau) <= tolerance * abs(plateau)
    levels = None
    if inside[-1]:
        outside = np.flatnonzero(~inside)
        levels = int(outside[-1] + 2) if outside.size else 1
    return RepeatTrend(float(slope), float(plateau + amp), plateau, k0, levels, tolerance, model)
