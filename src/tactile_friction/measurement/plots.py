"""Plot of a recording: mu(t) with the strokes' steady windows and the stick-slip events."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np

from .io import Recording
from .strokes import RecordingAnalysis, friction_signal

__all__ = ["plot_recording"]


def plot_recording(rec: Recording, analysis: RecordingAnalysis, min_normal_load: float) -> bytes:
    """PNG of mu(t) and Fz(t): steady windows shaded, slips marked, stroke means drawn.

    Parameters
    ----------
    rec : Recording
        The force recording (time, Fx, Fy, Fz).
    analysis : RecordingAnalysis
        Its strokes, steady windows and stick-slip events.
    min_normal_load : float
        Fz [N] below which mu is not drawn (as in the analysis).

    Returns
    -------
    bytes
        The PNG image.
    """
    from matplotlib.figure import Figure

    _, mu = friction_signal(rec.fx, rec.fy, rec.fz, min_normal_load)
    fig = Figure(figsize=(10, 5.5))
    ax, az = fig.subplots(2, 1, sharex=True, gridspec_kw={"height_ratios": [3, 1]})
    ax.plot(rec.time, mu, color="0.3", lw=0.8, label="mu = sqrt(Fx^2 + Fy^2) / Fz")
    for s in analysis.strokes:
        color = "C3" if s.stick_slip else ("C0" if s.direction != "away" else "C2")
        ax.axvspan(s.steady_start, s.steady_end, color=color, alpha=0.15, lw=0)
        ax.hlines(s.friction_coefficient, s.steady_start, s.steady_end, color=color, lw=2)
        if s.slip_times:
            idx = np.searchsorted(rec.time, s.slip_times)
            ax.plot(rec.time[idx], mu[idx], "v", color="C3", ms=4)
        ax.annotate(f"{s.index}: {s.direction[0]}", (s.start_time, 0.02), fontsize=7,
                    xycoords=("data", "axes fraction"))
    ax.plot([], [], "v", color="C3", label="slip (stick-slip event)")
    ax.axvspan(np.nan, np.nan, color="C0", alpha=0.15, label="steady window (mean drawn)")
    ax.set_ylabel("coefficient of friction [-]")
    finite = mu[np.isfinite(mu)]
    ax.set_ylim(0, max(0.1, float(np.percentile(finite, 99.5)) * 1.3) if finite.size else 1)
    ax.legend(fontsize=8, loc="upper right")
    ax.set_title(f"{Path(rec.path).name}: mu = {analysis.friction_coefficient:.3f} "
                 f"(SD {analysis.friction_coefficient_sd:.3f}, {len(analysis.strokes)} strokes)")
    az.plot(rec.time, rec.fz, color="C1", lw=0.8)
    az.axhline(min_normal_load, color="0.5", ls=":", lw=0.8)
    az.set_ylabel("Fz [N]")
    az.set_xlabel("time [s]")
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100, bbox_inches="tight",
                metadata={"Software": "tactile-friction"})
    return buf.getvalue()
