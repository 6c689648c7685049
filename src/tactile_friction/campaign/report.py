"""Campaign reports: friction per group of conditions (Paper E Sec 3.1-3.7, Eq 3), and the
model beside the measurement.

Per group of the factors asked for: the recordings and strokes in it, the mean mu over
strokes, the SD over strokes and the SD over the recordings' means (the spread between
repeated measurements, Paper E Sec 3.7), the coefficient of variation and the share of strokes
with stick-slip. SDs are sample SDs (n - 1) by default; ``population=True`` gives Paper E Eq 3,
:math:`\\sigma = \\sqrt{\\sum (\\mu_i - \\bar\\mu)^2 / n}`.

Hydration is continuous: as a factor it is grouped in bins of :data:`HYDRATION_BIN` AU (the
group's key is the bin's lower edge). Orientation is grouped to 0.1 deg.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from ..units import InputError

__all__ = ["FACTORS", "HYDRATION_BIN", "group_statistics", "parse_factors", "predictions"]

#: Factors a report can group by (``direction`` is per stroke, the others per recording).
FACTORS = ("subject", "digit", "sample", "skin", "hydration", "orientation", "load", "repeat",
           "day", "direction")

#: Width of the hydration bins of a report [AU].
HYDRATION_BIN = 10.0

#: Statistic columns of a group, in order.
STATISTICS = ("recordings", "strokes", "mean", "sd", "sd_of_recording_means", "cv",
              "stick_slip_share")


def parse_factors(text: str | Sequence[str]) -> list[str]:
    """``subject,digit`` -> ``["subject", "digit"]``; unknown or repeated factors are refused.

    Parameters
    ----------
    text : str or sequence of str
        Comma-separated factor names (see :data:`FACTORS`).
    """
    items = text.split(",") if isinstance(text, str) else list(text)
    names = [t.strip() for t in items if t.strip()]
    if not names:
        raise InputError(f"--by = {text!r} names no factor: expected some of "
                         f"{', '.join(FACTORS)}")
    for n in names:
        if n not in FACTORS:
            raise InputError(f"--by: factor {n!r} is unknown: expected one of "
                             f"{', '.join(FACTORS)}")
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise InputError(f"--by names {', '.join(dup)} twice")
    return names


def _keyed(strokes, by):
    """The strokes with finite mu, and the grouping keys (hydration binned, orientation
    rounded)."""
    frame = strokes[np.isfinite(strokes["friction_coefficient"].to_numpy(dtype=float))].copy()
    keys = []
    for f in by:
        if f == "hydration":
            frame["_hydration"] = np.floor(frame["hydration"].astype(float) / HYDRATION_BIN) \
                * HYDRATION_BIN
            keys.append("_hydration")
        elif f == "orientation":
            frame["_orientation"] = np.round(frame["orientation"].astype(float),
                                             int(-math.log10(math.radians(0.1))) + 1)
            keys.append("_orientation")
        else:
            keys.append(f)
    return frame, keys


def group_statistics(strokes, by: Sequence[str], *, population: bool = False):
    """Friction statistics per group of ``by`` (Paper E Sec 3, Eq 3).

    Parameters
    ----------
    strokes : pandas.DataFrame
        One row per stroke (:meth:`CampaignStore.strokes_frame`): ``recording``,
        ``friction_coefficient``, ``stick_slip`` and the factor columns.
    by : sequence of str
        Factors (see :data:`FACTORS`); a missing condition forms a group of its own (None).
    population : bool
        Population SDs (Paper E Eq 3, divide by n) instead of sample SDs (n - 1).

    Returns
    -------
    pandas.DataFrame
        One row per group: the factors, then :data:`STATISTICS` (``mean``, ``sd``,
        ``sd_of_recording_means`` in mu; ``cv`` = sd / mean; ``stick_slip_share`` in [0, 1]).
    """
    import pandas as pd

    by = parse_factors(by)
    ddof = 0 if population else 1
    frame, keys = _keyed(strokes, by)
    if frame.empty:
        return pd.DataFrame(columns=list(by) + list(STATISTICS))
    frame["_ss"] = frame["stick_slip"].astype(float)
    g = frame.groupby(keys, dropna=False, sort=True)
    out = g.agg(recordings=("recording", "nunique"), strokes=("friction_coefficient", "size"),
                mean=("friction_coefficient", "mean"), stick_slip_share=("_ss", "mean"))
    out["sd"] = g["friction_coefficient"].std(ddof=ddof)
    per_rec = frame.groupby(keys + ["recording"], dropna=False)["friction_coefficient"].mean()
    out["sd_of_recording_means"] = per_rec.groupby(level=list(range(len(keys))),
                                                   dropna=False).std(ddof=ddof)
    out["cv"] = out["sd"] / out["mean"]
    out = out.reset_index().rename(columns={k: f for k, f in zip(keys, by, strict=True)})
    return out[list(by) + list(STATISTICS)]


def predictions(strokes, by: Sequence[str] = ()) -> list[dict]:
    """The shipped default model beside the measurement, per sample and skin state (and load
    when ``load`` is among ``by``).

    For each group whose sample is a texture preset, :func:`tactile_friction.api.predict` at
    the group's mean measured normal load, its skin state (``normal`` when none was recorded)
    and, when every recording of the group has a hydration condition, their mean reading. The
    residual is (measured mean - predicted) in units of the measured SD: the SD over
    recordings' means when the group has two or more recordings (the spread of repeated
    measurements, Paper E Sec 3.7), else the SD over strokes. No point of a campaign is in the
    default model's calibration (the thesis's Ch 4.2 dry textures), so every row is held out.

    Parameters
    ----------
    strokes : pandas.DataFrame
        One row per stroke, as for :func:`group_statistics`.
    by : sequence of str
        The report's factors; only ``load`` changes the grouping here.

    Returns
    -------
    list of dict
        Per group: ``sample``, ``skin`` (and ``load``), ``normal_load`` [N], ``hydration`` [AU]
        or None, ``measured`` (mean), ``measured_sd``, ``sd_basis``, ``predicted``,
        ``adhesion_friction_coefficient``, ``deformation_friction_coefficient``,
        ``residual_sd``, ``valid``, ``warnings``, ``held_out`` (True), ``note``.
    """
    from ..api import predict

    keys = ["sample", "skin"] + (["load"] if "load" in by else [])
    frame = strokes[np.isfinite(strokes["friction_coefficient"].to_numpy(dtype=float))].copy()
    frame = frame[frame["sample"].notna()]
    rows = []
    if frame.empty:
        return rows
    frame["skin"] = frame["skin"].astype(object).where(frame["skin"].notna(), None)
    for key, grp in frame.groupby(keys, dropna=False, sort=True):
        key = dict(zip(keys, key if isinstance(key, tuple) else (key,), strict=True))
        row = {k: (None if _missing(v) else v) for k, v in key.items()}
        texture = grp["texture"].dropna()
        rec_means = grp.groupby("recording")["friction_coefficient"].mean()
        n_rec = rec_means.size
        measured = float(grp["friction_coefficient"].mean())
        if n_rec >= 2:
            sd, basis = float(rec_means.std(ddof=1)), "recording means"
        else:
            sd, basis = float(grp["friction_coefficient"].std(ddof=1)), "strokes"
        load = float(grp["normal_load"].mean())
        hyd = grp.groupby("recording")["hydration"].first()
        hydration = float(hyd.mean()) if hyd.notna().all() else None
        row.update(normal_load=load, hydration=hydration, recordings=int(n_rec),
                   strokes=int(len(grp)), measured=measured, measured_sd=sd, sd_basis=basis,
                   held_out=True)
        if texture.empty:
            row.update(predicted=None, adhesion_friction_coefficient=None,
                       deformation_friction_coefficient=None, residual_sd=None, valid=None,
                       warnings=[], note=f"sample {row['sample']!r} is not a texture preset: "
                                         "no prediction")
            rows.append(row)
            continue
        skin = row["skin"] or "normal"
        res = predict(texture=texture.iloc[0], normal_load=load, skin=skin, hydration=hydration)
        mu = float(res.friction_coefficient)
        row.update(predicted=mu,
                   adhesion_friction_coefficient=float(res.adhesion_friction_coefficient),
                   deformation_friction_coefficient=float(res.deformation_friction_coefficient),
                   residual_sd=(measured - mu) / sd if sd > 0 and np.isfinite(sd) else None,
                   valid=bool(np.all(res.valid)), warnings=list(res.warnings),
                   note="" if row["skin"] else "no skin state recorded: predicted for 'normal'")
        rows.append(row)
    return rows


def _missing(v) -> bool:
    return v is None or (isinstance(v, float) and math.isnan(v))
