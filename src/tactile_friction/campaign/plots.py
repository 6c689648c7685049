"""Plots of a campaign report: mu per group with its spreads, and the model against the
measurement (Paper E Sec 3). Drawn on standalone matplotlib Figures, returned as PNG bytes."""

from __future__ import annotations

import io
import math
from typing import TYPE_CHECKING

import numpy as np

from .variation import (
    HydrationCorrelation,
    RepeatTrendFit,
    VarianceDecomposition,
    check_frame,
    recording_means,
)

if TYPE_CHECKING:
    import pandas as pd

__all__ = ["plot_group_means", "plot_hydration", "plot_parity", "plot_repeat_trend",
           "plot_variance_shares", "png_bytes"]


def png_bytes(fig) -> bytes:
    """A standalone matplotlib Figure as PNG bytes (no pyplot state, no backend chosen).

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.
    """
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110, bbox_inches="tight",
                metadata={"Software": "tactile-friction"})
    return buf.getvalue()


def _label(group: dict, by) -> str:
    parts = []
    for k in by:
        v = group.get(k)
        if v is None or (isinstance(v, float) and math.isnan(v)):
            parts.append("-")
        elif k == "orientation":
            parts.append(f"{math.degrees(v):.0f} deg")
        elif k == "hydration":
            parts.append(f"{v:.0f} AU")
        elif k == "load":
            parts.append(f"{v:g} N")
        else:
            parts.append(str(v))
    return " / ".join(parts)


def plot_group_means(groups: list[dict], by) -> bytes:
    """PNG of the mean mu of each group with two error bars: the SD over strokes (thin) and
    the SD over the recordings' means (thick; Paper E Sec 3.7).

    Parameters
    ----------
    groups : list of dict
        Rows of :func:`tactile_friction.campaign.report.group_statistics` as dicts.
    by : sequence of str
        The grouping factors (the labels).
    """
    from matplotlib.figure import Figure

    n = len(groups)
    fig = Figure(figsize=(max(6.0, 0.45 * n + 2.5), 4.5), layout="constrained")
    ax = fig.subplots()
    x = np.arange(n)
    mean = np.array([g["mean"] for g in groups], dtype=float)
    sd = np.array([np.nan if g["sd"] is None else g["sd"] for g in groups], dtype=float)
    sdr = np.array([np.nan if g["sd_of_recording_means"] is None else g["sd_of_recording_means"]
                    for g in groups], dtype=float)
    ax.bar(x, mean, color="C0", alpha=0.6, label="mean over strokes")
    ax.errorbar(x - 0.12, mean, yerr=np.nan_to_num(sd), fmt="none", ecolor="0.3", lw=1,
                capsize=3, label="SD over strokes")
    ax.errorbar(x + 0.12, mean, yerr=np.nan_to_num(sdr), fmt="none", ecolor="C3", lw=2.2,
                capsize=4, label="SD over recording means")
    ax.set_xticks(x, [_label(g, by) for g in groups], rotation=45 if n > 6 else 0,
                  ha="right" if n > 6 else "center")
    ax.set_ylabel("coefficient of friction mu [-]")
    ax.set_xlabel(" / ".join(by))
    ax.legend(fontsize=8)
    ax.set_title("Friction per group (Paper E Sec 3)")
    return png_bytes(fig)


def plot_parity(predictions: list[dict]) -> bytes:
    """PNG of the measured mean mu (with its SD) against the shipped model's prediction per
    sample and skin state; every point is held out (the model was not fitted to it).

    Parameters
    ----------
    predictions : list of dict
        From :func:`tactile_friction.campaign.report.predictions`.
    """
    from matplotlib.figure import Figure

    rows = [p for p in predictions if p["predicted"] is not None]
    fig = Figure(figsize=(5.5, 5), layout="constrained")
    ax = fig.subplots()
    pred = np.array([p["predicted"] for p in rows], dtype=float)
    meas = np.array([p["measured"] for p in rows], dtype=float)
    sd = np.array([p["measured_sd"] if p["measured_sd"] is not None else np.nan for p in rows],
                  dtype=float)
    colors = {"normal": "C0", "cleaned": "C1", "damp": "C2", "hydrated": "C3"}
    for p, x, y, e in zip(rows, pred, meas, sd, strict=True):
        skin = p["skin"] or "normal"
        ax.errorbar(x, y, yerr=0 if not np.isfinite(e) else e, fmt="o",
                    color=colors.get(skin, "0.4"), capsize=3)
        ax.annotate(str(p["sample"]), (x, y), fontsize=7, xytext=(4, 4),
                    textcoords="offset points")
    hi = float(np.nanmax(np.r_[pred, meas + np.nan_to_num(sd), 0.1])) * 1.1
    ax.plot([0, hi], [0, hi], color="0.5", lw=1, ls="--")
    for skin, c in colors.items():
        if any((p["skin"] or "normal") == skin for p in rows):
            ax.plot([], [], "o", color=c, label=skin)
    ax.set_xlim(0, hi)
    ax.set_ylim(0, hi)
    ax.set_xlabel("predicted mu (shipped default model) [-]")
    ax.set_ylabel("measured mean mu [-]")
    ax.set_title("Model beside measurement (held out)")
    ax.legend(fontsize=8, title="skin")
    return png_bytes(fig)


# -- plots -----------------------------------------------------------------------------------------

def plot_variance_shares(decomposition: VarianceDecomposition) -> bytes:
    """PNG of the share of each variance component with its standard error (Paper E Sec 3.7).

    Parameters
    ----------
    decomposition : VarianceDecomposition
        The result of :func:`variance_components`.

    Returns
    -------
    bytes
        The PNG image.
    """
    from matplotlib.figure import Figure

    d = decomposition
    names = list(d.components)
    share = np.array([d.shares[k] for k in names], float)
    err = np.array([d.share_standard_errors[k] for k in names], float)
    x = np.arange(len(names))
    shown = np.nan_to_num(share)
    lower = np.minimum(np.nan_to_num(err), shown)          # bars do not go below 0
    fig = Figure(figsize=(max(5.0, 1.1 * len(names) + 2), 4.2))
    ax = fig.subplots()
    colors = ["C0"] * (len(names) - 2) + ["C1", "C2"]
    ax.bar(x, 100 * shown, color=colors, alpha=0.8)
    ax.errorbar(x, 100 * shown, yerr=100 * np.vstack([lower, np.nan_to_num(err)]), fmt="none",
                ecolor="k", capsize=4, lw=1)
    for xi, k in zip(x, names, strict=True):
        sd = d.standard_deviations[k]
        txt = "n/a" if not np.isfinite(d.shares[k]) else f"SD {sd:.3g}"
        ax.annotate(txt, (xi, 0), xytext=(0, 3), textcoords="offset points", ha="center",
                    fontsize=7, rotation=90, va="bottom")
    ticks = [f"{k}\n({d.levels[k]} levels)" if k in d.levels else k for k in names]
    ax.set_xticks(x, ticks, fontsize=8)
    ax.set_ylabel("share of the variance [%]")
    ax.set_ylim(0, max(5.0, float(np.nanmax(100 * (shown + np.nan_to_num(err)))) * 1.1))
    what = "ln mu" if d.response == "log" else "mu"
    ax.set_title(f"Sources of variation of {what} (Paper E 3.7): total SD "
                 f"{math.sqrt(max(d.total_variance, 0.0)):.3g}; {d.n_units} units, {d.n_strokes} strokes",
                 fontsize=9)
    return png_bytes(fig)


def plot_repeat_trend(strokes: pd.DataFrame, fit: RepeatTrendFit) -> bytes:
    """PNG of the recordings' mean mu against the repeat with the fitted approach to a plateau
    (Paper E Sec 3.6, Fig 10).

    Parameters
    ----------
    strokes : pandas.DataFrame
        The strokes the fit was made on (``recording``, ``friction_coefficient``, ``repeat``).
    fit : RepeatTrendFit
        The result of :func:`repeat_trend_by_repeat`.

    Returns
    -------
    bytes
        The PNG image.
    """
    import pandas as pd
    from matplotlib.figure import Figure

    frame = check_frame(strokes, name="plot_repeat_trend")
    tab = (recording_means(frame, by_repeat=True) if "repeat" in frame.columns
           else pd.DataFrame({"repeat": [], "mu": []}))
    fig = Figure(figsize=(7, 4.5))
    ax = fig.subplots()
    ax.plot(tab["repeat"], tab["mu"], "o", color="0.6", ms=3, alpha=0.6, label="recording mean")
    if len(tab):
        g = tab.groupby("repeat")["mu"]
        mean, sd, n = g.mean(), g.std(), g.size()
        se = (sd / np.sqrt(n)).fillna(0.0)
        ax.errorbar(mean.index, mean, yerr=se, fmt="s", color="C0", ms=4, capsize=2,
                    label="mean per repeat (+- SE)")
    if fit.model != "none" and len(tab):
        k = np.linspace(float(tab["repeat"].min()), float(tab["repeat"].max()), 300)
        if fit.model == "exponential":
            curve = fit.plateau + fit.amplitude * np.exp(-(k - 1) / fit.decay_repeats)
            lab = (f"mu = {fit.plateau:.3f} + {fit.amplitude:.3f} exp(-(k-1)/{fit.decay_repeats:.1f})")
        else:
            coef = np.polyfit(tab["repeat"].to_numpy(float), tab["mu"].to_numpy(float), 1)
            curve = np.polyval(coef, k)
            lab = f"linear: {fit.slope:.3g} per repeat"
        ax.plot(k, curve, "-", color="C3", lw=1.5, label=lab)
        if np.isfinite(fit.plateau) and fit.model == "exponential":
            se = fit.plateau_se if np.isfinite(fit.plateau_se) else 0.0
            ax.axhspan(fit.plateau - se, fit.plateau + se, color="C3", alpha=0.12, lw=0)
            ax.axhline(fit.plateau, color="C3", ls=":", lw=1, label="plateau (+- SE)")
        if fit.levels_off and fit.levels_off_at is not None:
            ax.axvline(fit.levels_off_at, color="k", ls="--", lw=0.8,
                       label=f"levels off at k = {fit.levels_off_at:.1f}")
    ax.set_xlabel("repeat k [-]")
    ax.set_ylabel("coefficient of friction [-]")
    ax.set_title("mu against the number of repeats (Paper E 3.6, Fig 10)"
                 + (f": {fit.reason}" if fit.reason else ""), fontsize=9)
    ax.legend(fontsize=7, loc="upper right")
    return png_bytes(fig)


def plot_hydration(strokes: pd.DataFrame, correlation: HydrationCorrelation) -> bytes:
    """PNG of the recordings' mean mu against the hydration reading, coloured by skin state,
    with the least-squares lines (Paper E Sec 3.1, 3.7).

    Parameters
    ----------
    strokes : pandas.DataFrame
        The strokes the correlation was computed on.
    correlation : HydrationCorrelation
        The result of :func:`hydration_correlation`.

    Returns
    -------
    bytes
        The PNG image.
    """
    from matplotlib.figure import Figure

    frame = check_frame(strokes, name="plot_hydration")
    tab = recording_means(frame)
    tab = tab[np.isfinite(tab["hydration"].to_numpy(float))]
    fig = Figure(figsize=(7, 4.5))
    ax = fig.subplots()
    skins = tab["skin"].fillna("(no skin state)")
    for i, s in enumerate(sorted(skins.unique())):
        sel = (skins == s).to_numpy(bool)
        color = f"C{i % 10}"
        ax.plot(tab["hydration"][sel], tab["mu"][sel], "o", ms=4, color=color, alpha=0.7,
                label=str(s))
        st = correlation.by_skin.get(s)
        if st is not None and st.reason is None:
            hh = np.array([st.hydration_min, st.hydration_max])
            ax.plot(hh, st.intercept + st.slope * hh, "--", color=color, lw=1,
                    label=f"{s}: r = {st.pearson_r:.2f} (p = {st.pearson_p:.2g})")
    o = correlation.overall
    if o.reason is None:
        hh = np.array([o.hydration_min, o.hydration_max])
        ax.plot(hh, o.intercept + o.slope * hh, "-", color="k", lw=1.2,
                label=f"all: slope {o.slope:.3g} +- {o.slope_se:.2g} /AU, r = {o.pearson_r:.2f}")
    ax.set_xlabel("hydration [AU]")
    ax.set_ylabel("coefficient of friction [-]")
    ax.set_title("mu against the hydration reading (Paper E 3.1, 3.7)"
                 + (f": {o.reason}" if o.reason else ""), fontsize=9)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=7, loc="best")
    return png_bytes(fig)
