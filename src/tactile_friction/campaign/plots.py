"""Plots of a campaign report: mu per group with its spreads, and the model against the
measurement (Paper E Sec 3). Drawn on standalone matplotlib Figures, returned as PNG bytes."""

from __future__ import annotations

import io
import math

import numpy as np

__all__ = ["plot_group_means", "plot_parity"]


def _png(fig) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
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
    return _png(fig)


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
    return _png(fig)
