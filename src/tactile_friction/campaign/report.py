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

__all__ = ["FACTORS", "HYDRATION_BIN", "group_statistics", "is_missing", "parse_factors",
           "predictions", "select"]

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
        elif f == "orientation":          # to 0.1 deg, kept in rad
            frame["_orientation"] = np.radians(np.round(np.degrees(
                frame["orientation"].astype(float)), 1))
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
    out["warnings"] = _null_reasons(out, ddof)
    return out[list(by) + list(STATISTICS) + ["warnings"]]


def _null_reasons(out, ddof: int) -> list[list[str]]:
    """Why a group's SD or CV is missing (JSON null needs its reason, conventions page)."""
    reasons = []
    for strokes, recordings in zip(out["strokes"], out["recordings"], strict=True):
        r = []
        if strokes <= ddof:
            r.append(f"sd and cv: {strokes} stroke(s), too few for an SD")
        if recordings <= ddof:
            r.append(f"sd_of_recording_means: {recordings} recording(s), too few for an SD")
        reasons.append(r)
    return reasons


def predictions(strokes, by: Sequence[str] = (), *, population: bool = False) -> list[dict]:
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
    population : bool
        Population SDs (Paper E Eq 3) instead of sample SDs, as in the report.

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
        row = {k: (None if is_missing(v) else v) for k, v in key.items()}
        texture = grp["texture"].dropna()
        rec_means = grp.groupby("recording")["friction_coefficient"].mean()
        n_rec = rec_means.size
        measured = float(grp["friction_coefficient"].mean())
        ddof = 0 if population else 1
        if n_rec >= 2:
            sd, basis = float(rec_means.std(ddof=ddof)), "recording means"
        else:
            sd, basis = float(grp["friction_coefficient"].std(ddof=ddof)), "strokes"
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
                   valid=bool(np.all(res.valid)), warnings=list(res.warnings)
                   + ([] if sd > 0 and np.isfinite(sd) else
                      ["residual_sd: no measured spread (one stroke, or all equal)"]),
                   note="" if row["skin"] else "no skin state recorded: predicted for 'normal'")
        rows.append(row)
    return rows


def is_missing(v) -> bool:
    """Whether a value is missing: None or NaN.

    Parameters
    ----------
    v : object
        The value.
    """
    return v is None or (isinstance(v, float) and math.isnan(v))


def select(strokes, text: str | None):
    """The strokes of the recordings that match ``FACTOR=VALUE[,FACTOR=VALUE...]`` (values
    as the report shows them: names, a repeat number, ``42AU``, ``30deg``, ``1N``).

    Parameters
    ----------
    strokes : pandas.DataFrame
        One row per stroke.
    text : str or None
        The selection (``--select``); None or empty selects every stroke.
    """
    if not text:
        return strokes
    mask = np.ones(len(strokes), dtype=bool)
    for item in (t.strip() for t in text.split(",") if t.strip()):
        name, sep, value = item.partition("=")
        name, value = name.strip(), value.strip()
        if not sep or name not in FACTORS or not value:
            raise InputError(f"--select {item!r}: expected FACTOR=VALUE with a factor of "
                             f"{', '.join(FACTORS)} (e.g. subject=S1,sample=R5-L50)")
        column = strokes[name]
        if name in ("hydration", "orientation", "load"):
            from .conditions import parse_conditions

            want = parse_conditions({name: value})[name]
            mask &= np.isclose(column.astype(float).to_numpy(), want, rtol=1e-9, atol=1e-12)
        elif name == "repeat":
            from .conditions import parse_conditions

            want = parse_conditions({"repeat": value})["repeat"]
            mask &= (column.astype(float) == want).to_numpy()
        else:
            mask &= (column.astype(object) == value).to_numpy()
    return strokes[mask]
