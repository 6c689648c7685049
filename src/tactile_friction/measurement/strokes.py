r"""From a recording to coefficients of friction per stroke (Thesis Ch 4.1-4.2, Paper E Sec 2).

Per sample, Eq 4.1 and 2.1 (Paper E Eq 1-2): :math:`F_\mu = \sqrt{F_x^2 + F_y^2}`,
:math:`\mu = F_\mu/F_z`; samples with a normal load below ``min_normal_load`` are excluded.

Segmentation (rule, all thresholds in :class:`AnalysisOptions`):

1. the tangential force is projected on the principal axis of (Fx, Fy) over the loaded samples,
   which follows an oblique path; the projection is smoothed by a moving mean of ``smoothing``;
2. a sample slides when it is loaded and the smoothed projection exceeds
   ``tangential_threshold`` x its 90th percentile (and 3x the 12.5 mN resolution); a stroke is
   a run of sliding samples of one sign lasting at least ``min_stroke_duration``; runs of the
   same sign separated by less than ``smoothing`` are merged;
3. direction: the stroke's mean tangential force points along the motion of the finger; with
   ``towards`` (``-x``, ``+y`` ...) naming the sensor axis of motion towards the body, a stroke is
   ``towards`` or ``away``, else ``unknown``. With a position column the direction comes from
   the position change instead.

Steady state: the first and last ``steady_trim`` of each stroke's duration are left out
(start transient with its static peak, and the deceleration; 25% by default).

Per stroke over the steady window: mean mu, mean and SD of Fz, the local peak mu (maximum of mu
smoothed over 50 ms; Childs et al. in Paper A), the rate of change of mu (RMS of dmu/dt of the
smoothed signal, Smith et al. in Paper A) and its linear trend, and stick-slip: slips are sudden
drops of mu (local maxima of the sample-to-sample drop), at least ``stick_slip_min_drop``
and ``stick_slip_noise_factor`` x the robust noise of the first differences (RMS of the central
75%, truncation-corrected) in the steady window; a stroke has stick-slip with at least
``stick_slip_min_events`` slips at a regular interval (coefficient of variation of the intervals at most
``stick_slip_max_interval_cv``; isolated drops are not counted); amplitude = median drop,
frequency = 1 / median interval. In a stick-slip stroke the mean mu is the time-mean over whole
cycles (first to last slip) of straight lines fitted to the stick phases, since a window that
cuts a sawtooth part-way, or a sampling at 5-20 samples per cycle, biases a plain sample mean.

Per recording: mean over strokes and population SD (Paper E Eq 3).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, replace

import numpy as np

from ..units import InputError
from .io import Recording
from .stats import population_sd

__all__ = ["AnalysisOptions", "RecordingAnalysis", "StrokeResult", "analyze_recording",
           "friction_signal", "strokes_in_direction"]

TANGENTIAL_RESOLUTION = 0.0125   # N, ATI Gamma (Ch 4.1.2)


@dataclass(frozen=True)
class AnalysisOptions:
    """Thresholds of the stroke analysis (see the module docstring for the rule)."""

    min_normal_load: float = 0.1          # N: 4x the 25 mN normal resolution
    steady_trim: float = 0.25             # fraction of a stroke left out at each end
    min_stroke_duration: float = 0.3      # s
    tangential_threshold: float = 0.25    # x the 90th percentile of |F_t|
    smoothing: float = 0.05               # s
    stick_slip_min_drop: float = 0.03     # in mu
    stick_slip_noise_factor: float = 4.5
    stick_slip_min_events: int = 3
    stick_slip_max_interval_cv: float = 0.5
    towards: str | None = None            # "+x", "-x", "+y", "-y"
    adhesion_force: float | None = None   # N: real mu by Eq 4.3

    def __post_init__(self):
        if not 0 <= self.steady_trim < 0.5:
            raise InputError(f"steady_trim = {self.steady_trim:g} is out of range: expected "
                             f">= 0 and < 0.5")
        if self.towards not in (None, "+x", "-x", "+y", "-y"):
            raise InputError(f"towards = {self.towards!r} is unknown: expected +x, -x, +y or -y")
        for key in ("min_normal_load", "min_stroke_duration", "tangential_threshold",
                    "smoothing", "stick_slip_min_drop", "stick_slip_noise_factor"):
            if not getattr(self, key) > 0:
                raise InputError(f"{key} = {getattr(self, key)!r} is out of range: expected > 0")


@dataclass(frozen=True)
class StrokeResult:
    index: int
    direction: str
    start_time: float
    end_time: float
    steady_start: float
    steady_end: float
    friction_coefficient: float
    friction_coefficient_sd: float
    normal_load: float
    normal_load_sd: float
    peak_friction_coefficient: float
    friction_rate: float
    friction_trend: float
    stick_slip: bool
    stick_slip_events: int
    stick_slip_amplitude: float
    stick_slip_frequency: float
    slip_times: tuple[float, ...] = field(default=(), repr=False)
    real_friction_coefficient: float | None = None

    def as_json(self) -> dict:
        d = asdict(self)
        d["slip_times"] = list(self.slip_times)
        return d


@dataclass(frozen=True)
class RecordingAnalysis:
    path: str
    strokes: tuple[StrokeResult, ...]
    friction_coefficient: float
    friction_coefficient_sd: float
    duration: float
    samples: int
    excluded_samples: int
    warnings: tuple[str, ...]
    hydration: float | None = None      # mean Corneometer reading [AU] over loaded samples

    def as_json(self) -> dict:
        return {"path": self.path, "strokes": [s.as_json() for s in self.strokes],
                "friction_coefficient": _none(self.friction_coefficient),
                "friction_coefficient_sd": _none(self.friction_coefficient_sd),
                "duration": self.duration, "samples": self.samples,
                "excluded_samples": self.excluded_samples, "warnings": list(self.warnings),
                "hydration": self.hydration}


def _none(v):
    return None if v is None or not np.isfinite(v) else float(v)


def strokes_in_direction(analysis: RecordingAnalysis, direction: str) -> RecordingAnalysis:
    """The analysis restricted to strokes of one direction (Paper E uses 'towards' only), with
    the per-recording mean and population SD (Paper E Eq 3) recomputed over them.

    Parameters
    ----------
    analysis : RecordingAnalysis
        The output of :func:`analyze_recording`.
    direction : {"all", "towards", "away", "unknown"}
        The strokes to keep; ``all`` returns ``analysis`` unchanged.
    """
    if direction == "all":
        return analysis
    if direction not in ("towards", "away", "unknown"):
        raise InputError(f"direction = {direction!r} is unknown: expected all, towards, away or "
                         "unknown")
    kept = tuple(s for s in analysis.strokes if s.direction == direction)
    mus = np.array([s.friction_coefficient for s in kept])
    return replace(analysis, strokes=kept,
                   friction_coefficient=float(mus.mean()) if mus.size else float("nan"),
                   friction_coefficient_sd=population_sd(mus),
                   warnings=analysis.warnings + (f"only '{direction}' strokes kept",))


def friction_signal(fx, fy, fz, min_normal_load: float = 0.1):
    r"""Friction force and coefficient per sample, Eq 4.1 and 2.1 (Paper E Eq 1-2).

    :math:`F_\mu = \sqrt{F_x^2+F_y^2}`, :math:`\mu = F_\mu/F_z`; NaN where
    :math:`F_z <` ``min_normal_load``.

    Parameters
    ----------
    fx, fy, fz : array_like
        Forces [N].
    min_normal_load : float
        Loads below this are negligible [N].
    """
    fx, fy, fz = (np.asarray(v, dtype=float) for v in (fx, fy, fz))
    f_mu = np.hypot(fx, fy)
    with np.errstate(divide="ignore", invalid="ignore"):
        mu = np.where(fz >= min_normal_load, f_mu / fz, np.nan)
    return f_mu, mu


def _moving_mean(x, n):
    if n <= 1:
        return x.copy()
    kernel = np.ones(n) / n
    pad = n // 2
    xp = np.pad(x, (pad, n - 1 - pad), mode="edge")
    return np.convolve(xp, kernel, mode="valid")


def _runs(mask):
    """Start and stop (exclusive) indices of the True runs of ``mask``."""
    d = np.diff(np.concatenate([[0], mask.astype(np.int8), [0]]))
    return np.flatnonzero(d == 1), np.flatnonzero(d == -1)


def analyze_recording(rec: Recording, options: AnalysisOptions | None = None) -> RecordingAnalysis:
    """Segment a recording into strokes and measure each (see the module docstring; Eq 4.1,
    2.1 and Paper E Eq 1-3).

    Parameters
    ----------
    rec : Recording
        The recording, as read by :func:`tactile_friction.measurement.io.read_recording`.
    options : AnalysisOptions, optional
        Thresholds of the segmentation and the stick-slip detection; the defaults otherwise.
    """
    opt = options or AnalysisOptions()
    t, fx, fy, fz = rec.time, rec.fx, rec.fy, rec.fz
    dt = rec.sample_interval
    warnings = list(rec.warnings)
    loaded = fz >= opt.min_normal_load
    f_mu, mu = friction_signal(fx, fy, fz, opt.min_normal_load)
    if loaded.sum() < 3:
        return RecordingAnalysis(rec.path, (), float("nan"), float("nan"), rec.duration, t.size,
                                 int((~loaded).sum()), tuple(warnings + [
                                     "no samples above the minimum normal load "
                                     f"{opt.min_normal_load:g} N"]))
    # principal tangential axis over the loaded samples (follows an oblique path)
    xy = np.column_stack([fx[loaded], fy[loaded]])
    _, _, vt = np.linalg.svd(xy - 0.0, full_matrices=False)
    axis = vt[0] if (vt[0][0] > 0 or (vt[0][0] == 0 and vt[0][1] > 0)) else -vt[0]
    proj = fx * axis[0] + fy * axis[1]
    n_smooth = max(1, int(round(opt.smoothing / dt)))
    smooth = _moving_mean(np.where(loaded, proj, 0.0), n_smooth)
    level = np.percentile(np.abs(smooth[loaded]), 90)
    threshold = max(opt.tangential_threshold * level, 3 * TANGENTIAL_RESOLUTION)
    strokes_raw = []
    for sgn in (1, -1):
        starts, stops = _runs(loaded & (sgn * smooth > threshold))
        # merge runs separated by less than the smoothing window
        merged = []
        for a, b in zip(starts, stops, strict=True):
            if merged and a - merged[-1][1] <= n_smooth:
                merged[-1][1] = b
            else:
                merged.append([a, b])
        strokes_raw += [(a, b, sgn) for a, b in merged]
    strokes_raw.sort()
    min_len = opt.min_stroke_duration / dt
    short = [s for s in strokes_raw if s[1] - s[0] < min_len]
    strokes_raw = [s for s in strokes_raw if s[1] - s[0] >= min_len]
    if short:
        warnings.append(f"{len(short)} sliding episode(s) shorter than "
                        f"{opt.min_stroke_duration:g} s ignored")
    results = _measure_strokes(rec, opt, strokes_raw, loaded, mu, axis, dt, warnings)
    if not results:
        warnings.append("no strokes found: is the finger sliding? (check --min-normal-load "
                        "and the force columns)")
    mus = np.array([s.friction_coefficient for s in results])
    hydration = None
    if rec.hydration is not None and np.isfinite(rec.hydration[loaded]).any():
        hydration = float(np.nanmean(rec.hydration[loaded]))
    return RecordingAnalysis(rec.path, tuple(results),
                             float(mus.mean()) if mus.size else float("nan"),
                             population_sd(mus), rec.duration, int(t.size),
                             int((~loaded).sum()), tuple(warnings), hydration)


def _segment_sum(x, i0, i1):
    """Sums of ``x`` over the index ranges [i0, i1) (vectorised with a cumulative sum)."""
    cs = np.concatenate([[0.0], np.cumsum(x, dtype=float)])
    return cs[i1] - cs[i0]


def _segment_reduce(ufunc, x, i0, i1, empty):
    """``ufunc.reduce`` of ``x`` over each range [i0, i1) (non-overlapping, increasing)."""
    xs = np.concatenate([x, [empty]])
    idx = np.empty(2 * i0.size, dtype=np.int64)
    idx[0::2], idx[1::2] = i0, i1
    out = ufunc.reduceat(xs, idx)[0::2]
    return np.where(i1 > i0, out, empty)


def _measure_strokes(rec, opt, strokes_raw, loaded, mu, axis, dt, warnings):
    """Steady-window statistics of every stroke, vectorised over the strokes."""
    t, fz = rec.time, rec.fz
    if not strokes_raw:
        return []
    a = np.array([s[0] for s in strokes_raw])
    b = np.array([s[1] for s in strokes_raw])
    t0, t1 = t[a], t[b - 1]
    dur = t1 - t0
    s0, s1 = t0 + opt.steady_trim * dur, t1 - opt.steady_trim * dur
    i0 = np.searchsorted(t, s0, "left")
    i1 = np.searchsorted(t, s1, "right")
    ok = loaded.astype(float)
    mu0 = np.where(loaded, mu, 0.0)
    fz0 = np.where(loaded, fz, 0.0)
    count = _segment_sum(ok, i0, i1)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean_mu = _segment_sum(mu0, i0, i1) / count
        sd_mu = np.sqrt(np.maximum(_segment_sum(mu0**2, i0, i1) / count - mean_mu**2, 0.0))
        mean_fz = _segment_sum(fz0, i0, i1) / count
        sd_fz = np.sqrt(np.maximum(_segment_sum(fz0**2, i0, i1) / count - mean_fz**2, 0.0))
        # linear trend of mu: least-squares slope from segment sums (time relative to t0)
        tr = t - t[0]
        st, stt = _segment_sum(ok * tr, i0, i1), _segment_sum(ok * tr**2, i0, i1)
        smt = _segment_sum(mu0 * tr, i0, i1)
        trend = (smt - st * mean_mu) / (stt - st**2 / count)
    n_smooth = max(1, int(round(0.05 / dt)))
    mu_smooth = _moving_mean(mu0, n_smooth)
    peak = _segment_reduce(np.maximum, np.where(loaded, mu_smooth, -np.inf), i0, i1, -np.inf)
    grad = np.gradient(mu_smooth, t)
    with np.errstate(invalid="ignore", divide="ignore"):
        rate = np.sqrt(_segment_sum(ok * grad**2, i0, i1) / count)
    # stick-slip: sudden drops of mu, above a per-stroke robust noise threshold
    drop = -np.diff(np.where(loaded, mu, np.nan))
    threshold = np.empty(i0.size)
    for k in range(i0.size):
        d = drop[i0[k]:max(i0[k], i1[k] - 1)]
        threshold[k] = max(opt.stick_slip_min_drop,
                           opt.stick_slip_noise_factor * _robust_noise(d[np.isfinite(d)]))
    j = np.arange(1, drop.size - 1)
    local_max = (drop[j] > drop[j - 1]) & (drop[j] >= drop[j + 1])
    owner = np.searchsorted(i0, j, "right") - 1
    inside = (owner >= 0) & (j < i1[np.clip(owner, 0, None)] - 1)
    cand = j[local_max & inside]
    cand = cand[drop[cand] >= threshold[owner[local_max & inside]]]
    cand_owner = np.searchsorted(i0, cand, "right") - 1
    events = np.bincount(cand_owner, minlength=i0.size)
    results = []
    for k in range(i0.size):
        if count[k] < 3:
            warnings.append(f"stroke at {t0[k]:.2f} s: fewer than 3 loaded samples in its "
                            f"steady window")
            continue
        slips = cand[cand_owner == k] if events[k] else cand[:0]
        stick = _is_stick_slip(t[slips + 1], opt)
        if not stick:
            slips = slips[:0]               # isolated drops are not stick-slip
        n_ev = int(slips.size)
        mean_k = mean_mu[k]
        if stick:
            mean_k = _stick_slip_mean(t, np.where(loaded, mu, np.nan), slips)
        real = None
        if opt.adhesion_force is not None:
            real = float(mean_k / (1.0 + opt.adhesion_force / mean_fz[k]))       # Eq 4.3
        results.append(StrokeResult(
            index=len(results), direction=_direction(rec, opt, a[k], b[k], strokes_raw[k][2],
                                                     axis),
            start_time=float(t0[k]), end_time=float(t1[k]), steady_start=float(s0[k]),
            steady_end=float(s1[k]), friction_coefficient=float(mean_k),
            friction_coefficient_sd=float(sd_mu[k]), normal_load=float(mean_fz[k]),
            normal_load_sd=float(sd_fz[k]), peak_friction_coefficient=float(peak[k]),
            friction_rate=float(rate[k]), friction_trend=float(trend[k]),
            stick_slip=stick, stick_slip_events=n_ev,
            stick_slip_amplitude=float(np.median(drop[slips])) if n_ev else 0.0,
            stick_slip_frequency=_slip_frequency(t[slips + 1]),
            slip_times=tuple(float(x) for x in t[slips + 1]), real_friction_coefficient=real))
    return results


#: RMS of a standard normal variable truncated to its central 75%: 1 - 2 a phi(a)/0.75 with
#: a = 1.1503 (the 75% point of |z|), square-rooted.
_TRUNCATED_RMS_75 = 0.6072


def _robust_noise(d) -> float:
    """Noise SD of first differences, robust to slips and to quantisation.

    The root-mean-square deviation from the median of the central 75% of the differences,
    corrected for the truncation. Unlike the MAD it does not collapse to zero when a quantised
    signal repeats the same value in most samples, and slips (at most a quarter of the
    differences) are left out.
    """
    if d.size < 4:
        return 0.0
    dev = np.abs(d - np.median(d))
    kept = np.sort(dev)[: max(2, int(0.75 * dev.size))]
    return float(np.sqrt(np.mean(kept**2)) / _TRUNCATED_RMS_75)


def _stick_slip_mean(t, mu, slips) -> float:
    """Time-mean of a stick-slip sawtooth over whole cycles, first to last slip.

    Each stick phase (the samples between two slips) is fitted with a straight line and the
    line is integrated between the slip instants, taken midway between the samples before and
    after each drop. A plain sample mean of a sawtooth sampled at only 5-20 samples per cycle is
    biased by up to half a sample's rise; integrating the fitted ramps leaves only the
    uncertainty of the slip instants, which averages out over the cycles.
    """
    edges = 0.5 * (t[slips] + t[slips + 1])
    total, span = 0.0, 0.0
    for c in range(slips.size - 1):
        sel = slice(slips[c] + 1, slips[c + 1] + 1)
        tc, mc = t[sel], mu[sel]
        ok = np.isfinite(mc)
        if ok.sum() < 2:
            continue
        slope, icpt = np.polyfit(tc[ok], mc[ok], 1)
        a, b = edges[c], edges[c + 1]
        total += icpt * (b - a) + 0.5 * slope * (b * b - a * a)
        span += b - a
    return float(total / span) if span > 0 else float("nan")


def _is_stick_slip(times, opt) -> bool:
    """Stick-slip: at least ``stick_slip_min_events`` slips at a regular interval."""
    if times.size < max(opt.stick_slip_min_events, 2):
        return False
    gaps = np.diff(times)
    return bool(np.std(gaps) <= opt.stick_slip_max_interval_cv * np.mean(gaps))


def _slip_frequency(times) -> float:
    """Slips per second between the first and the last slip (0 with fewer than two)."""
    if times.size < 2:
        return 0.0
    return float(1.0 / np.median(np.diff(times)))


def _direction(rec, opt, a, b, sgn, axis) -> str:
    if opt.towards is None:
        return "unknown"
    along = {"+x": (1, 0), "-x": (-1, 0), "+y": (0, 1), "-y": (0, -1)}[opt.towards]
    if rec.position is not None:
        moved = rec.position[b - 1] - rec.position[a]
        # the position column is measured along the path, positive along +x or +y
        sense = np.sign(moved) * (1 if opt.towards in ("+x", "+y") else -1)
        return "towards" if sense > 0 else "away"
    force_dir = sgn * np.asarray(axis)
    return "towards" if float(np.dot(force_dir, along)) > 0 else "away"
