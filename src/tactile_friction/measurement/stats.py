"""Statistics of repeated friction measurements (Paper E Eq 3, Thesis Ch 4.1.3)."""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np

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
    """How mu evolves over repeated sliding cycles (Ch 4.1.3: it decreases, then levels off).

    The standard errors come from the covariance of the least-squares fit (``curve_fit``,
    scaled by the residual variance); they are NaN when the linear fallback is used or the
    covariance cannot be estimated (as many values as parameters).
    """

    slope: float            # linear trend [mu per repeat]
    initial: float          # fitted mu at the first repeat (k = 1)
    plateau: float          # fitted mu_inf of mu = mu_inf + A exp(-(k-1)/k0) [-]
    decay_repeats: float    # k0 [repeats] (inf when no decay is resolved)
    levels_off_at: int | None   # first repeat from which every (mean) value stays within tolerance
    tolerance: float        # of the plateau, relative
    model: str              # "exponential" or "linear"
    amplitude: float = math.nan         # A [-] (initial - plateau)
    plateau_se: float = math.nan        # standard error of mu_inf [-]
    amplitude_se: float = math.nan      # standard error of A [-]
    decay_repeats_se: float = math.nan  # standard error of k0 [repeats]
    n_values: int = 0                   # values fitted
    n_repeats: int = 0                  # distinct repeat numbers among them


def _exp_model(x, p, a, c):
    with np.errstate(over="ignore"):        # trial decay constants near 0 or negative
        return p + a * np.exp(-(x - 1.0) / c)


def repeat_trend(values, *, tolerance: float = 0.05, repeats=None) -> RepeatTrend:
    r"""Trend of mu over repeats and where it levels off (Paper E Sec 3.6, Fig 10; Ch 4.1.3).

    Fits :math:`\mu_k = \mu_\infty + A e^{-(k-1)/k_0}` (k = 1, 2, ...) by least squares, with a
    linear fit as fallback when the exponential is not resolved. ``levels_off_at`` is the first
    repeat k from which every later value lies within ``tolerance`` (relative) of the plateau
    (the thesis: constant after about 20 repeats). With several values per repeat the rule is
    applied to the mean of each repeat. The standard errors of the plateau, the amplitude and
    the decay constant are the square roots of the diagonal of the ``curve_fit`` covariance
    (scaled by the residual variance); NaN for the linear fallback.

    Parameters
    ----------
    values : array_like
        mu of each value [-]; in repeat order when ``repeats`` is not given (at least 3).
    tolerance : float
        Relative band around the plateau.
    repeats : array_like, optional
        Repeat number k of each value [repeats] (several values per repeat allowed, any
        order); default 1, 2, ..., n. At least 3 distinct repeats.
    """
    from scipy import optimize

    y = np.asarray(values, dtype=float).ravel()
    if y.size < 3 or not np.all(np.isfinite(y)):
        raise InputError(f"repeat_trend needs at least 3 finite values (got {y.size})")
    if repeats is None:
        k = np.arange(1, y.size + 1, dtype=float)
    else:
        k = np.asarray(repeats, dtype=float).ravel()
        if k.size != y.size:
            raise InputError(f"repeat_trend: {k.size} repeat numbers for {y.size} values")
        if not np.all(np.isfinite(k)):
            raise InputError("repeat_trend: the repeat numbers must be finite")
        order = np.argsort(k, kind="stable")
        k, y = k[order], y[order]
    ks, inverse = np.unique(k, return_inverse=True)
    if ks.size < 3:
        raise InputError(f"repeat_trend needs at least 3 distinct repeats (got {ks.size})")
    ym = np.bincount(inverse, weights=y) / np.bincount(inverse)   # mean per repeat
    span = float(ks[-1] - ks[0] + 1.0)
    slope, _ = np.polyfit(k, y, 1)
    model = "linear"
    plateau, amp, k0 = float(ym[-max(1, ym.size // 4):].mean()), float(ym[0] - ym[-1]), np.inf
    ses = (math.nan, math.nan, math.nan)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", optimize.OptimizeWarning)
            popt, pcov = optimize.curve_fit(_exp_model, k, y,
                                            p0=(plateau, amp if amp else 1e-3, max(span / 4, 1.0)),
                                            maxfev=5000)
        if np.all(np.isfinite(popt)) and 0 < popt[2] < 10 * span:
            plateau, amp, k0 = float(popt[0]), float(popt[1]), float(popt[2])
            model = "exponential"
            d = np.diag(np.asarray(pcov, dtype=float))
            ses = tuple(float(np.sqrt(v)) if np.isfinite(v) and v >= 0 else math.nan for v in d)
    except (RuntimeError, ValueError):
        pass
    inside = np.abs(ym - plateau) <= tolerance * abs(plateau)
    levels = None
    if inside[-1]:
        outside = np.flatnonzero(~inside)
        levels = int(round(ks[outside[-1] + 1])) if outside.size else int(round(ks[0]))
    return RepeatTrend(float(slope), float(plateau + amp), plateau, k0, levels, tolerance, model,
                       amplitude=amp, plateau_se=ses[0], amplitude_se=ses[1],
                       decay_repeats_se=ses[2], n_values=int(y.size), n_repeats=int(ks.size))
