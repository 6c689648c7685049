r"""Signal features for perception: the rate of variation of friction and its spectrum.

Paper E Sec 3.7 and the literature reviewed in Paper A relate what a person feels to how the
friction varies while sliding, not only to its mean: Smith et al. (in Paper A) to the rate of
variation of friction, the RMS of :math:`d\mu/dt`, and Fagiani et al. (in Paper A) to the
vibration spectrum of the contact. Per stroke, over its steady window (see
:mod:`tactile_friction.measurement.strokes`), this module gives

* the RMS rate of change of mu, taken from :attr:`StrokeResult.friction_rate` (one definition
  in the package: the RMS of :math:`d\mu/dt` of the 50 ms smoothed signal);
* the one-sided amplitude spectrum of mu (:func:`friction_spectrum`) and its dominant
  frequency and amplitude (:func:`dominant_frequency`);
* the sliding speed, from the position column when there is one
  (:func:`measured_sliding_speed`), and the fundamental :math:`f = v/\lambda` a texture of tip
  spacing :math:`\lambda` excites (:func:`expected_fundamental`), flagged when it reaches the
  Nyquist frequency of the recording.

Stick-slip frequency and amplitude are already in :class:`StrokeResult` and are not repeated.

Sampling limit. At the thesis's 100 Hz sampling and about 10 mm/s (Ch 4.1.2), every texture
spacing of Table 4.1 (20, 50 and 100 um) gives :math:`v/\lambda` = 500, 200 and 100 Hz, at or
above the 50 Hz Nyquist frequency: the texture fundamental cannot be resolved in such a
recording (it is aliased, or removed by the sensor's filter), and it is flagged
(:attr:`StrokeFeatures.fundamental_above_nyquist`). What such a recording resolves is
stick-slip and the slower variation of friction.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
import scipy.fft
import scipy.signal

from ..units import InputError, as_si, check_array
from .io import Recording
from .strokes import RecordingAnalysis, friction_signal

__all__ = ["MAX_NAN_FRACTION", "MIN_SPECTRUM_SAMPLES", "StrokeFeatures", "dominant_frequency",
           "expected_fundamental", "friction_spectrum", "measured_sliding_speed", "reaches_nyquist",
           "stroke_features"]

#: Largest fraction of unloaded (NaN) samples in a window that is interpolated over; with more
#: the spectrum is NaN.
MAX_NAN_FRACTION = 0.1
#: Fewest samples (finite ones, after the NaN rule) of which a spectrum is taken.
MIN_SPECTRUM_SAMPLES = 4


# -- spectrum ------------------------------------------------------------------------------------

@functools.lru_cache(maxsize=128)
def _window(window, n: int):
    """The periodic (DFT-even) window of ``n`` samples and its sum (the coherent gain x n);
    remembered, since strokes of one recording have a few lengths only."""
    try:
        w = scipy.signal.get_window(window, n)
    except (ValueError, TypeError) as exc:
        raise InputError(f"window = {window!r} is not a window scipy.signal.get_window knows "
                         f"({exc})") from None
    w.flags.writeable = False
    return w, float(w.sum())


def _fill_nan(mu, max_nan_fraction: float):
    """``mu`` with NaN samples linearly interpolated (over the sample index: uniform sampling;
    the ends take the nearest finite value), or None when too many are NaN."""
    bad = ~np.isfinite(mu)
    nbad = int(np.count_nonzero(bad))
    if not nbad:
        return mu
    if nbad > max_nan_fraction * mu.size or mu.size - nbad < MIN_SPECTRUM_SAMPLES:
        return None
    idx = np.arange(mu.size)
    good = ~bad
    out = mu.copy()
    out[bad] = np.interp(idx[bad], idx[good], mu[good])
    return out


def _spectrum(mu, dt: float, window, max_nan_fraction: float = MAX_NAN_FRACTION):
    """One-sided amplitude spectrum of uniformly sampled ``mu`` (see :func:`friction_spectrum`);
    no checks of the arguments."""
    n = mu.size
    freq = scipy.fft.rfftfreq(n, dt)
    y = _fill_nan(mu, max_nan_fraction) if n >= MIN_SPECTRUM_SAMPLES else None
    if y is None:
        return freq, np.full(freq.size, np.nan)
    # least-squares line over the sample index (mean and trend), removed in closed form
    x = np.arange(n, dtype=float)
    x -= 0.5 * (n - 1)
    slope = float(x @ y) / (n * (n * n - 1) / 12.0)
    y = y - y.mean()
    y -= slope * x
    w, total = _window(window, n)
    y *= w
    amp = np.abs(scipy.fft.rfft(y))
    amp *= 2.0 / total                  # coherent-gain correction; one-sided: x 2 ...
    amp[0] *= 0.5                       # ... except at DC
    if n % 2 == 0:
        amp[-1] *= 0.5                  # ... and at the Nyquist frequency
    return freq, amp


def friction_spectrum(time, mu, *, window="hann", max_nan_fraction: float = MAX_NAN_FRACTION):
    r"""One-sided amplitude spectrum of the friction coefficient over one steady window.

    The vibration spectrum of the contact is what Fagiani et al. (reviewed in Paper A) relate
    to the perception of a texture; Paper E Sec 3.7 discusses the variation of friction within
    a stroke. The signal is made zero-mean and linearly detrended (least-squares line), then
    multiplied by ``window`` (the periodic Hann window by default) and transformed with
    :func:`scipy.fft.rfft`. The amplitudes are corrected for the window's coherent gain,

    .. math:: A_k = \frac{2\,|X_k|}{\sum_n w_n}\quad (A_0, A_{N/2}\text{ without the 2}),

    so that a sine of amplitude :math:`A` whose frequency falls on a bin (a whole number of
    cycles in the window) gives a peak of :math:`A`; between bins the Hann peak is up to 15%
    lower (the scalloping loss that :func:`dominant_frequency` corrects). By Parseval,
    :math:`A_0^2 + A_{N/2}^2 + \tfrac12\sum_{0<k<N/2} A_k^2 = N\sum_n y_n^2/(\sum_n w_n)^2`
    for the windowed, detrended signal :math:`y`.

    Parameters
    ----------
    time : array_like
        Sample times [s], increasing; the sampling is taken as uniform, at the mean step
        :math:`(t_{N-1} - t_0)/(N-1)` (not checked further: the recording's).
    mu : array_like
        Friction coefficient [-] of the same samples (Eq 2.1), NaN where the finger was
        unloaded (:func:`~tactile_friction.measurement.strokes.friction_signal`).
    window : str or tuple
        Window passed to :func:`scipy.signal.get_window` (periodic form).
    max_nan_fraction : float
        NaN samples are linearly interpolated (in time; the ends take the nearest finite
        value) when they are at most this fraction of the window, and at least
        :data:`MIN_SPECTRUM_SAMPLES` samples are finite; otherwise every amplitude is NaN.

    Returns
    -------
    frequency : numpy.ndarray
        Bin frequencies [Hz], 0 to the Nyquist frequency, spaced by the resolution
        :math:`1/(N\,\Delta t)`.
    amplitude : numpy.ndarray
        Amplitude of mu at each frequency [-].
    """
    t = np.asarray(time, dtype=float)
    m = np.asarray(mu, dtype=float)
    if t.ndim != 1 or m.shape != t.shape:
        raise InputError(f"time and mu must be 1-D arrays of the same length (got shapes "
                         f"{t.shape} and {m.shape})")
    if t.size < MIN_SPECTRUM_SAMPLES:
        raise InputError(f"time has {t.size} samples: expected at least {MIN_SPECTRUM_SAMPLES}")
    step = np.diff(t)
    if not (np.isfinite(t[0]) and np.isfinite(t[-1]) and step.min() > 0):
        raise InputError("time must be finite and strictly increasing")
    max_nan_fraction = float(check_array(max_nan_fraction, "max_nan_fraction", "",
                                         minimum=0.0, maximum=1.0, min_inclusive=True,
                                         allow_nan=False))
    dt = (t[-1] - t[0]) / (t.size - 1)
    return _spectrum(m, dt, window, max_nan_fraction)


# -- the dominant peak ---------------------------------------------------------------------------

def _peak(f, a, k_lo: int, window, interpolate: bool):
    """(frequency, amplitude) of the largest of ``a[k_lo:]``; see :func:`dominant_frequency`."""
    seg = a[k_lo:]
    if seg.size == 0 or not np.isfinite(seg).all():
        return float("nan"), float("nan")
    k = k_lo + int(np.argmax(seg))
    top = float(a[k])
    if not top > 0:
        return float("nan"), 0.0                    # a flat signal: no peak
    fk = float(f[k])
    # neighbours on both sides, neither DC nor the (possibly half-weighted) last bin
    if not interpolate or k < 2 or k > f.size - 3:
        return fk, top
    df = float(f[k + 1] - f[k])
    left, right = float(a[k - 1]), float(a[k + 1])
    if window == "hann":
        # Grandke (1983): for the Hann window the ratio of the larger neighbour to the peak,
        # alpha, gives the offset d = (2 alpha - 1)/(alpha + 1) in bins exactly for one sine
        side = 1.0 if right >= left else -1.0
        alpha = max(left, right) / top
        d = min(max((2.0 * alpha - 1.0) / (alpha + 1.0), 0.0), 0.5)
        # the Hann main lobe at offset d, relative to its centre: sinc(d) / (1 - d^2)
        gain = float(np.sinc(d)) / (1.0 - d * d)
        return fk + side * d * df, top / gain
    if not (left > 0 and right > 0):
        return fk, top
    la, lb, lc = np.log(left), np.log(top), np.log(right)
    curvature = la - 2.0 * lb + lc
    if not curvature < 0:
        return fk, top
    p = min(max(0.5 * (la - lc) / curvature, -0.5), 0.5)
    return fk + p * df, float(np.exp(lb - 0.25 * (la - lc) * p))


def dominant_frequency(frequency, amplitude, *, min_frequency=None, window="hann",
                       interpolate: bool = True):
    r"""Frequency and amplitude of the largest peak of an amplitude spectrum.

    The peak of the vibration spectrum (Fagiani et al., reviewed in Paper A; Paper E Sec 3.7)
    among the bins at or above ``min_frequency`` and never below the frequency resolution
    :math:`\Delta f` (the first bin above DC): DC, which the detrending of
    :func:`friction_spectrum` empties, is never the answer.

    Interpolation between bins (``interpolate``): for the Hann window, the two-bin formula of
    Grandke (1983), exact for a single sine: with :math:`\alpha` the ratio of the larger
    neighbour to the peak bin, the offset is :math:`\delta = (2\alpha - 1)/(\alpha + 1)` bins
    towards that neighbour, and the amplitude the peak bin divided by the main lobe at
    :math:`\delta`, :math:`\mathrm{sinc}(\delta)/(1-\delta^2)` (which undoes the scalloping
    loss, up to 15%). A parabola through the three bins would leave errors of up to 0.05 bin
    and 7% on the amplitude (0.017 bin and 4% on log amplitudes) for a Hann window; for other
    windows the parabola through the log amplitudes (Gaussian interpolation) is used. A peak
    in the first bin above DC or in the last two bins is not interpolated.

    Parameters
    ----------
    frequency : array_like
        Bin frequencies [Hz], uniformly spaced from 0 (as :func:`friction_spectrum` returns).
    amplitude : array_like
        Amplitudes [-] at those frequencies.
    min_frequency : float, optional
        Lowest frequency considered [Hz], >= 0; the resolution when None (or lower).
    window : str or tuple
        The window the spectrum was taken with: ``"hann"`` selects Grandke's interpolation.
    interpolate : bool
        Interpolate between bins (True) or return the largest bin as it is.

    Returns
    -------
    f_peak : float
        Frequency of the peak [Hz]; NaN for a spectrum with NaN or with no peak (all zero).
    amplitude_peak : float
        Amplitude at the peak [-]; NaN for a NaN spectrum, 0 for an all-zero one.
    """
    f = np.asarray(frequency, dtype=float)
    a = np.asarray(amplitude, dtype=float)
    if f.ndim != 1 or a.shape != f.shape:
        raise InputError(f"frequency and amplitude must be 1-D arrays of the same length (got "
                         f"shapes {f.shape} and {a.shape})")
    if f.size < 2:
        return float("nan"), float("nan")
    df = float(f[1] - f[0])
    if not (df > 0 and f[0] == 0):
        raise InputError("frequency must start at 0 Hz and increase (the bins of an rfft)")
    lowest = df
    if min_frequency is not None:
        lowest = max(lowest, float(check_array(min_frequency, "min_frequency", "Hz",
                                               min_inclusive=True, allow_nan=False)))
    k_lo = int(np.ceil(lowest / df - 1e-9))
    return _peak(f, a, k_lo, window, interpolate)


# -- speed and texture fundamental ---------------------------------------------------------------

def expected_fundamental(sliding_speed, spacing):
    r"""Fundamental frequency a periodic texture excites while sliding, :math:`f = v/\lambda` [Hz].

    A finger sliding at speed :math:`v` over tips spaced :math:`\lambda` (the Table 4.1
    textures) is excited at :math:`v/\lambda` (Fagiani et al., reviewed in Paper A; Paper E
    Sec 3.7). At the thesis's 10 mm/s, the 20, 50 and 100 um spacings give 500, 200 and
    100 Hz: at or above the 50 Hz Nyquist frequency of its 100 Hz sampling (Ch 4.1.2), so not
    resolved in those recordings.

    Broadcasts over arrays. As in the package's pure functions (:mod:`tactile_friction.units`),
    NaN passes through and gives NaN (an unknown speed, e.g. a recording without position);
    negative, infinite or (for ``spacing``) zero values raise :class:`InputError` naming the
    parameter, the value and the valid range.

    Parameters
    ----------
    sliding_speed : array_like
        Sliding speed [m/s], >= 0 (0, a finger at rest, gives 0 Hz).
    spacing : array_like
        Tip spacing of the texture :math:`\lambda` [m], > 0.

    Returns
    -------
    numpy.ndarray or numpy.float64
        :math:`v/\lambda` [Hz], a scalar for scalar inputs.
    """
    v = check_array(sliding_speed, "sliding_speed", "m/s", minimum=0.0, min_inclusive=True)
    lam = check_array(spacing, "spacing", "m")
    return v / lam


def reaches_nyquist(frequency, nyquist_frequency):
    """Whether a frequency reaches the Nyquist frequency of a recording (so it cannot be
    resolved in it; Paper E Sec 3.7): ``f >= f_N`` up to the rounding of the sample interval
    (relative 1e-9), False where ``f`` is NaN.

    Parameters
    ----------
    frequency : array_like
        The frequencies [Hz] (NaN where unknown).
    nyquist_frequency : float
        Half the sampling rate [Hz].
    """
    with np.errstate(invalid="ignore"):
        return np.asarray(frequency, dtype=float) >= float(nyquist_frequency) * (1.0 - 1e-9)


def _slope(t, x) -> float:
    """|least-squares slope| of x over t; NaN for fewer than 2 distinct times."""
    if t.size < 2:
        return float("nan")
    dt = t - t.mean()
    den = float(dt @ dt)
    if not den > 0:
        return float("nan")
    return abs(float(dt @ (x - x[0])) / den)


def measured_sliding_speed(time, position, t0, t1) -> float:
    """Sliding speed over [t0, t1] from the position column [m/s] (Ch 4.1.2, Paper E Sec 3.7).

    The absolute slope of the least-squares line of position over time through the samples
    with ``t0 <= time <= t1`` (the steady window of a stroke, where the speed is constant):
    the speed :math:`v` of :func:`expected_fundamental`, whichever direction the stroke goes.

    Parameters
    ----------
    time : array_like
        Sample times [s], increasing.
    position : array_like or None
        Sliding position [m] at those times; None (no position column) gives NaN.
    t0, t1 : float
        Start and end of the interval [s], ``t0 <= t1``.

    Returns
    -------
    float
        Speed [m/s]; NaN without position or with fewer than two samples in the interval.
    """
    if position is None:
        return float("nan")
    t = np.asarray(time, dtype=float)
    x = np.asarray(position, dtype=float)
    if t.ndim != 1 or x.shape != t.shape:
        raise InputError(f"time and position must be 1-D arrays of the same length (got "
                         f"shapes {t.shape} and {x.shape})")
    if not float(t1) >= float(t0):
        raise InputError(f"t1 = {float(t1):g} s is out of range: expected >= t0 = "
                         f"{float(t0):g} s")
    i0 = int(np.searchsorted(t, t0, "left"))
    i1 = int(np.searchsorted(t, t1, "right"))
    return _slope(t[i0:i1], x[i0:i1])


# -- per stroke ----------------------------------------------------------------------------------

_UNITS = {"index": "", "friction_rms_rate": "1/s", "dominant_frequency": "Hz",
          "dominant_amplitude": "-", "sliding_speed": "m/s", "speed_source": "",
          "expected_fundamental": "Hz", "nyquist_frequency": "Hz",
          "fundamental_above_nyquist": "", "spacing": "m", "spectra": "Hz, -"}


def _json(v):
    """A JSON-friendly scalar: float, None for NaN, bool, int or str."""
    if isinstance(v, (bool, np.bool_)):
        return bool(v)
    if isinstance(v, (int, np.integer)):
        return int(v)
    if isinstance(v, str):
        return v
    v = float(v)
    return v if np.isfinite(v) else None


@dataclass(frozen=True, eq=False)
class StrokeFeatures:
    r"""Perception-related features of the strokes of one recording (Paper E Sec 3.7, Paper A).

    One element per stroke of the analysis, in its order (arrays are read-only).

    Attributes
    ----------
    index : numpy.ndarray of int
        :attr:`StrokeResult.index` of each stroke.
    friction_rms_rate : numpy.ndarray
        RMS rate of change of mu over the steady window [1/s] (Smith et al., in Paper A):
        :attr:`StrokeResult.friction_rate`, copied.
    dominant_frequency : numpy.ndarray
        Frequency of the largest peak of the spectrum of mu [Hz] (:func:`dominant_frequency`).
    dominant_amplitude : numpy.ndarray
        Its amplitude [-].
    sliding_speed : numpy.ndarray
        Sliding speed [m/s]; NaN when unknown.
    speed_source : str
        ``"position"`` (measured from the position column), ``"given"`` (the ``speed`` passed
        to :func:`stroke_features`) or ``"none"``; the same for every stroke of a recording.
    expected_fundamental : numpy.ndarray
        Texture fundamental :math:`v/\lambda` [Hz]; NaN without speed or spacing.
    nyquist_frequency : float
        Half the sampling rate of the recording [Hz].
    fundamental_above_nyquist : numpy.ndarray of bool
        Whether the texture fundamental reaches or exceeds the Nyquist frequency (cannot be
        resolved); False where it is unknown.
    spacing : float or None
        Texture tip spacing used [m].
    spectra : tuple of (numpy.ndarray, numpy.ndarray)
        (frequency [Hz], amplitude [-]) of each stroke (:func:`friction_spectrum`).
    """

    index: np.ndarray
    friction_rms_rate: np.ndarray
    dominant_frequency: np.ndarray
    dominant_amplitude: np.ndarray
    sliding_speed: np.ndarray
    speed_source: str
    expected_fundamental: np.ndarray
    nyquist_frequency: float
    fundamental_above_nyquist: np.ndarray
    spacing: float | None
    spectra: tuple[tuple[np.ndarray, np.ndarray], ...]

    def __len__(self) -> int:
        return int(self.index.size)

    @classmethod
    def units(cls) -> dict:
        """Unit of each field: SI text, ``"-"`` for a dimensionless quantity, ``""`` for an
        index, a label or a flag; ``"Hz, -"`` for the (frequency, amplitude) spectra."""
        return dict(_UNITS)

    def rows(self) -> list[dict]:
        """One dict per stroke with the per-stroke fields and the recording's scalars, as
        JSON-friendly values (float, int, bool, str; None for NaN or no spacing); the spectra
        are left out."""
        per_stroke = ("index", "friction_rms_rate", "dominant_frequency", "dominant_amplitude",
                      "sliding_speed", "expected_fundamental", "fundamental_above_nyquist")
        columns = {key: getattr(self, key).tolist() for key in per_stroke}
        nyquist = _json(self.nyquist_frequency)
        spacing = None if self.spacing is None else _json(self.spacing)
        out = []
        for i in range(len(self)):
            row = {key: _json(columns[key][i]) for key in per_stroke}
            row["speed_source"] = self.speed_source
            row["nyquist_frequency"] = nyquist
            row["spacing"] = spacing
            out.append(row)
        return out


def _frozen(a, dtype=float):
    a = np.asarray(a, dtype=dtype)
    a.flags.writeable = False
    return a


def stroke_features(recording: Recording, analysis: RecordingAnalysis, *, spacing=None,
                    speed=None, min_normal_load: float = 0.1, window="hann") -> StrokeFeatures:
    r"""Rate of variation of friction, spectrum and texture fundamental of every stroke.

    The features Paper E Sec 3.7 and Paper A relate to perception (Smith et al.: the rate of
    variation of friction; Fagiani et al.: the vibration spectrum), each over the steady
    window [steady_start, steady_end] of a stroke of ``analysis``: the RMS rate is
    :attr:`StrokeResult.friction_rate`; mu (Eq 2.1) of the window's samples gives the spectrum
    (:func:`friction_spectrum`, NaN samples interpolated when few) and its peak
    (:func:`dominant_frequency`). The speed comes from the position column when the recording
    has one (:func:`measured_sliding_speed`; ``speed`` is then not used), else from ``speed``,
    else it is NaN; with ``spacing`` it gives :math:`v/\lambda` (:func:`expected_fundamental`),
    flagged when at or above the Nyquist frequency. At the thesis's 100 Hz and 10 mm/s every
    Table 4.1 spacing (20, 50, 100 um: 500, 200, 100 Hz) is flagged against 50 Hz.

    The work per stroke is a few array operations on its own samples and one FFT.

    Parameters
    ----------
    recording : Recording
        The recording that was analysed.
    analysis : RecordingAnalysis
        Its analysis (:func:`~tactile_friction.measurement.strokes.analyze_recording`).
    spacing : float, str or pint.Quantity, optional
        Tip spacing :math:`\lambda` of the texture [m] (``"50 um"`` accepted), > 0; None when
        the surface has no periodic texture.
    speed : float, str or pint.Quantity, optional
        Sliding speed [m/s] (``"10 mm/s"`` accepted), > 0, for a recording without position.
    min_normal_load : float
        Samples with a lower normal load are unloaded (NaN mu) [N]; as in the analysis.
    window : str or tuple
        Window of the spectra (:func:`friction_spectrum`).

    Returns
    -------
    StrokeFeatures
        One element per stroke of ``analysis``.
    """
    if analysis.samples != recording.time.size:
        raise InputError(f"analysis has {analysis.samples} samples, the recording "
                         f"{recording.time.size}: the analysis is not of this recording")
    min_normal_load = float(check_array(min_normal_load, "min_normal_load", "N",
                                        allow_nan=False))
    lam = None if spacing is None else float(as_si(spacing, "spacing", "m"))
    given = None if speed is None else float(as_si(speed, "speed", "m/s"))
    _window(window, MIN_SPECTRUM_SAMPLES)           # an unknown window fails here, once
    t, fx, fy, fz, pos = recording.time, recording.fx, recording.fy, recording.fz, \
        recording.position
    dt = recording.sample_interval
    nyquist = 0.5 / dt
    strokes = analysis.strokes
    k = len(strokes)
    ss = np.array([s.steady_start for s in strokes], dtype=float)
    se = np.array([s.steady_end for s in strokes], dtype=float)
    i0 = np.searchsorted(t, ss, "left").tolist()
    i1 = np.searchsorted(t, se, "right").tolist()
    f_peak = np.full(k, np.nan)
    a_peak = np.full(k, np.nan)
    v = np.full(k, np.nan)
    spectra = []
    for j, (a, b) in enumerate(zip(i0, i1, strict=True)):
        _, mu = friction_signal(fx[a:b], fy[a:b], fz[a:b], min_normal_load)
        f, amp = _spectrum(mu, dt, window)
        f.flags.writeable = amp.flags.writeable = False
        spectra.append((f, amp))
        if f.size >= 2:
            f_peak[j], a_peak[j] = _peak(f, amp, 1, window, True)
        if pos is not None:
            v[j] = _slope(t[a:b], pos[a:b])
    if pos is not None:
        source = "position"
    elif given is not None:
        source = "given"
        v[:] = given
    else:
        source = "none"
    if lam is None:
        expected = np.full(k, np.nan)
    else:
        expected = np.asarray(expected_fundamental(v, lam), dtype=float)
    flag = reaches_nyquist(expected, nyquist)
    return StrokeFeatures(
        index=_frozen([s.index for s in strokes], int),
        friction_rms_rate=_frozen([s.friction_rate for s in strokes]),
        dominant_frequency=_frozen(f_peak), dominant_amplitude=_frozen(a_peak),
        sliding_speed=_frozen(v), speed_source=source, expected_fundamental=_frozen(expected),
        nyquist_frequency=float(nyquist), fundamental_above_nyquist=_frozen(flag, bool),
        spacing=lam, spectra=tuple(spectra))
