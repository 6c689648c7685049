"""Signal features for perception (Paper E Sec 3.7, Paper A): spectrum of mu, its dominant
peak, sliding speed and the texture fundamental v/lambda against the Nyquist frequency."""

import json

import numpy as np
import pytest
import scipy.fft
import scipy.signal

from tactile_friction.measurement import (
    AnalysisOptions,
    Recording,
    analyze_recording,
    simulate_recording,
)
from tactile_friction.measurement.features import (
    StrokeFeatures,
    dominant_frequency,
    expected_fundamental,
    friction_spectrum,
    measured_sliding_speed,
    stroke_features,
)
from tactile_friction.units import InputError

FS = 100.0          # the thesis's sampling rate [Hz]
V = 0.010           # and sliding speed [m/s]
TABLE_4_1_SPACINGS = (20e-6, 50e-6, 100e-6)     # m


def sine(n, cycles, amplitude=0.05, *, fs=FS, offset=0.45, trend=0.0, phase=0.3):
    """mu = offset + trend t + A sin(2 pi f t), f = cycles / (n / fs)."""
    t = np.arange(n) / fs
    f0 = cycles * fs / n
    return t, offset + trend * t + amplitude * np.sin(2 * np.pi * f0 * t + phase), f0


def analysed(sim, with_position=True):
    rec = Recording("sim", sim.time, sim.fx, sim.fy, sim.fz,
                    sim.position if with_position else None)
    return rec, analyze_recording(rec, AnalysisOptions(towards=sim.towards))


@pytest.fixture(scope="module")
def stick_slip_recording():
    sim = simulate_recording(strokes=6, stick_slip_strokes=(1, 4), stick_slip_frequency=12.0,
                             stick_slip_amplitude=0.12, velocity=V, sample_rate=FS, seed=7)
    rec, an = analysed(sim)
    return sim, rec, an


# -- the spectrum of a known signal ----------------------------------------------------------------

def test_a_sine_on_a_bin_gives_its_amplitude_at_its_frequency():
    # 12 whole cycles in 1 s at 100 Hz: 12 Hz is bin 12 of a 1 Hz resolution
    t, mu, f0 = sine(100, 12, 0.05)
    f, a = friction_spectrum(t, mu)
    assert f[1] - f[0] == pytest.approx(1.0)
    assert f[-1] == pytest.approx(FS / 2)
    k = int(np.argmax(a[1:])) + 1
    assert f[k] == pytest.approx(f0)
    assert a[k] == pytest.approx(0.05, rel=0.01)
    assert a[k - 1] == pytest.approx(0.025, rel=0.02)     # the Hann main lobe: half a bin away
    assert a[0] < 1e-3 * 0.05                             # mean removed
    fp, ap = dominant_frequency(f, a)
    assert fp == pytest.approx(12.0, abs=0.01)
    assert ap == pytest.approx(0.05, rel=0.01)


@pytest.mark.parametrize("fraction", [0.1, 0.25, 0.37, 0.5])
def test_a_sine_between_bins_is_recovered_by_the_hann_interpolation(fraction):
    # a drifting mu (offset and linear trend, as over a stroke) with a sine between bins
    n = 64
    t, mu, f0 = sine(n, 9 + fraction, 0.03, trend=-0.2)
    df = FS / n
    f, a = friction_spectrum(t, mu)
    fp, ap = dominant_frequency(f, a)
    assert fp == pytest.approx(f0, abs=0.02 * df)
    assert ap == pytest.approx(0.03, rel=0.02)
    # without interpolation: the nearest bin, and the scalloping loss it corrects
    raw_f, raw_a = dominant_frequency(f, a, interpolate=False)
    assert abs(raw_f - f0) <= 0.5 * df + 1e-9
    loss = np.sinc(fraction if fraction <= 0.5 else 1 - fraction) / (1 - min(
        fraction, 1 - fraction) ** 2)
    assert raw_a == pytest.approx(0.03 * loss, rel=0.03)
    if fraction >= 0.37:
        assert raw_a < 0.95 * 0.03          # the raw bin would miss the amplitude by > 5%


@pytest.mark.parametrize("window", ["blackman", ("kaiser", 8.0)])
def test_other_windows_are_normalised_and_interpolated_on_log_amplitudes(window):
    n = 64
    t, mu, f0 = sine(n, 10.25, 0.05)
    f, a = friction_spectrum(t, mu, window=window)
    fp, ap = dominant_frequency(f, a, window=window)
    assert fp == pytest.approx(f0, abs=0.02 * FS / n)
    assert ap == pytest.approx(0.05, rel=0.02)
    t, mu, f0 = sine(n, 10, 0.05)                    # on a bin: the coherent gain is undone
    f, a = friction_spectrum(t, mu, window=window)
    assert a[10] == pytest.approx(0.05, rel=0.01)


@pytest.mark.parametrize("n", [63, 64, 257])
def test_parseval_relation_of_the_windowed_detrended_signal(n):
    # independent: scipy's own detrend and window, and the plain sum of squares
    rng = np.random.default_rng(n)
    t = np.arange(n) / FS
    mu = 0.5 + 0.1 * t + 0.02 * rng.standard_normal(n) + 0.01 * np.sin(2 * np.pi * 7.3 * t)
    f, a = friction_spectrum(t, mu)
    w = scipy.signal.get_window("hann", n)
    y = scipy.signal.detrend(mu, type="linear") * w
    two_sided = a[0] ** 2 + 0.5 * np.sum(a[1:] ** 2)
    if n % 2 == 0:
        two_sided = a[0] ** 2 + a[-1] ** 2 + 0.5 * np.sum(a[1:-1] ** 2)
    assert two_sided == pytest.approx(n * np.sum(y**2) / w.sum() ** 2, rel=1e-10)
    # and each amplitude is the coherent-gain-corrected |rfft| of that signal
    ref = 2 * np.abs(scipy.fft.rfft(y)) / w.sum()
    assert a[1:n // 2] == pytest.approx(ref[1:n // 2], rel=1e-9, abs=1e-15)


def test_a_straight_line_has_no_spectrum():
    t = np.arange(80) / FS
    f, a = friction_spectrum(t, 0.6 - 0.3 * t)
    assert np.max(a) < 1e-12
    assert dominant_frequency(f, np.zeros_like(a)) == (pytest.approx(np.nan, nan_ok=True), 0.0)


def test_a_few_unloaded_samples_are_interpolated_and_many_give_nan():
    t, mu, f0 = sine(100, 12, 0.05)
    few = mu.copy()
    few[[10, 11, 50, 73]] = np.nan                      # 4%: interpolated
    f, a = friction_spectrum(t, few)
    fp, ap = dominant_frequency(f, a)
    assert fp == pytest.approx(f0, abs=0.1)
    assert ap == pytest.approx(0.05, rel=0.06)
    many = mu.copy()
    many[20:40] = np.nan                                # 20%: no spectrum
    f, a = friction_spectrum(t, many)
    assert f.size == 51 and np.isnan(a).all()
    fp, ap = dominant_frequency(f, a)
    assert np.isnan(fp) and np.isnan(ap)
    f, a = friction_spectrum(t, many, max_nan_fraction=0.25)    # a looser rule interpolates
    assert np.isfinite(a).all()


def test_dominant_frequency_ignores_dc_and_respects_min_frequency():
    f = np.arange(11.0)
    a = np.zeros(11)
    a[0], a[1], a[3], a[7] = 10.0, 0.2, 0.5, 0.4       # a large DC term, a peak at 3 Hz
    assert dominant_frequency(f, a, interpolate=False) == (3.0, 0.5)
    assert dominant_frequency(f, a, min_frequency=4.0, interpolate=False) == (7.0, 0.4)
    assert dominant_frequency(f, a, min_frequency=0.0, interpolate=False) == (3.0, 0.5)


def test_spectrum_input_errors():
    t = np.arange(10) / FS
    with pytest.raises(InputError, match="same length"):
        friction_spectrum(t, np.ones(9))
    with pytest.raises(InputError, match="at least"):
        friction_spectrum(t[:3], np.ones(3))
    with pytest.raises(InputError, match="increasing"):
        friction_spectrum(t[::-1], np.ones(10))
    with pytest.raises(InputError, match="window"):
        friction_spectrum(t, np.ones(10), window="no-such-window")
    with pytest.raises(InputError, match="min_frequency"):
        dominant_frequency(np.arange(5.0), np.ones(5), min_frequency=-1.0)


# -- a simulated recording -------------------------------------------------------------------------

def test_stick_slip_at_12_hz_dominates_the_spectrum(stick_slip_recording):
    sim, rec, an = stick_slip_recording
    feats = stroke_features(rec, an)
    assert len(feats) == len(an.strokes) == 6
    stick = [s.stick_slip for s in an.strokes]
    assert stick == [t.stick_slip for t in sim.strokes]
    for j, s in enumerate(an.strokes):
        f, _ = feats.spectra[j]
        df = f[1] - f[0]
        if s.stick_slip:
            assert feats.dominant_frequency[j] == pytest.approx(12.0, abs=df)
            assert feats.dominant_frequency[j] == pytest.approx(s.stick_slip_frequency, abs=df)
            # a sawtooth of peak-to-peak h has a fundamental of amplitude h / pi
            assert feats.dominant_amplitude[j] == pytest.approx(0.12 / np.pi, rel=0.2)
        else:
            assert feats.dominant_amplitude[j] < 0.25 * 0.12 / np.pi
    # the rate of variation of friction is the analysis's, not a second definition
    assert feats.friction_rms_rate == pytest.approx([s.friction_rate for s in an.strokes])
    assert min(feats.friction_rms_rate[stick]) > 3 * max(
        feats.friction_rms_rate[~np.array(stick)])


@pytest.mark.parametrize("velocity", [0.010, 0.020])
def test_speed_from_the_position_column_is_the_simulated_velocity(velocity):
    sim = simulate_recording(strokes=4, velocity=velocity, seed=2)
    rec, an = analysed(sim)
    feats = stroke_features(rec, an)
    assert feats.speed_source == "position"
    assert feats.sliding_speed == pytest.approx(np.full(4, velocity), rel=0.02)
    for truth in sim.strokes:       # the function itself, over the simulator's steady window
        v = measured_sliding_speed(sim.time, sim.position, truth.steady_start, truth.steady_end)
        assert v == pytest.approx(velocity, rel=0.02)
    assert np.isnan(measured_sliding_speed(sim.time, None, 1.0, 2.0))
    assert np.isnan(measured_sliding_speed(sim.time, sim.position, 1.0, 1.0 + 1e-4))
    with pytest.raises(InputError, match="t1"):
        measured_sliding_speed(sim.time, sim.position, 2.0, 1.0)


# -- texture fundamental and the Nyquist frequency -------------------------------------------------

def test_table_4_1_spacings_at_10_mm_per_s():
    f = expected_fundamental(V, np.array(TABLE_4_1_SPACINGS))
    assert f == pytest.approx([500.0, 200.0, 100.0])
    scalar = expected_fundamental(V, 50e-6)
    assert np.ndim(scalar) == 0 and float(scalar) == pytest.approx(200.0)
    grid = expected_fundamental(np.array([[0.005], [0.02]]), np.array(TABLE_4_1_SPACINGS))
    assert grid.shape == (2, 3)
    assert grid == pytest.approx(np.array([[250.0, 100.0, 50.0], [1000.0, 400.0, 200.0]]))
    assert expected_fundamental(0.0, 50e-6) == 0.0          # a finger at rest


def test_texture_fundamentals_are_flagged_above_the_nyquist_of_100_hz_sampling(
        stick_slip_recording):
    sim = simulate_recording(strokes=2, velocity=V, sample_rate=FS, seed=5)
    rec, an = analysed(sim)
    for spacing, expected in zip(TABLE_4_1_SPACINGS, (500.0, 200.0, 100.0), strict=True):
        feats = stroke_features(rec, an, spacing=spacing)
        assert feats.nyquist_frequency == pytest.approx(50.0)
        assert feats.expected_fundamental == pytest.approx(np.full(2, expected), rel=0.02)
        assert feats.fundamental_above_nyquist.all()
    # 200 um at exactly 10 mm/s gives 50 Hz: it reaches the Nyquist frequency and is not
    # resolved either, although the sample interval read from these times is a hair under
    # 0.01 s (a Nyquist frequency of 50 + 1e-12 Hz)
    long_sim, _, _ = stick_slip_recording
    bare, long_an = analysed(long_sim, with_position=False)
    assert bare.sample_interval < 0.01
    reach = stroke_features(bare, long_an, spacing=200e-6, speed=V)
    assert reach.expected_fundamental == pytest.approx(np.full(6, 50.0), rel=1e-12)
    assert reach.fundamental_above_nyquist.all()
    below = stroke_features(bare, long_an, spacing=201e-6, speed=V)
    assert not below.fundamental_above_nyquist.any()
    # a smooth surface: nothing to flag
    assert not stroke_features(rec, an).fundamental_above_nyquist.any()


def test_a_10_khz_recording_resolves_the_100_um_fundamental():
    sim = simulate_recording(strokes=2, velocity=V, sample_rate=10_000.0, seed=5)
    rec, an = analysed(sim)
    feats = stroke_features(rec, an, spacing=100e-6)
    assert feats.nyquist_frequency == pytest.approx(5000.0)
    assert feats.expected_fundamental == pytest.approx(np.full(2, 100.0), rel=0.02)
    assert not feats.fundamental_above_nyquist.any()
    assert stroke_features(rec, an, spacing=1e-6).fundamental_above_nyquist.all()   # 10 kHz


def test_bad_inputs_raise_naming_the_parameter(stick_slip_recording):
    with pytest.raises(InputError, match=r"sliding_speed = -0\.01 m/s is out of range: expected >= 0"):
        expected_fundamental(-0.01, 50e-6)
    with pytest.raises(InputError, match=r"spacing = 0 m is out of range: expected > 0"):
        expected_fundamental(V, 0.0)
    with pytest.raises(InputError, match="spacing"):
        expected_fundamental(V, np.array([50e-6, -1e-6]))
    with pytest.raises(InputError, match="sliding_speed = inf"):
        expected_fundamental(np.inf, 50e-6)
    # NaN passes through the pure function (an unknown speed) ...
    assert np.isnan(expected_fundamental(np.nan, 50e-6))
    assert np.isnan(expected_fundamental(V, np.array([np.nan, 50e-6]))[0])
    # ... and is refused where the user gives a value
    _, rec, an = stick_slip_recording
    with pytest.raises(InputError, match="spacing = nan"):
        stroke_features(rec, an, spacing=np.nan)
    with pytest.raises(InputError, match="spacing = 0 m"):
        stroke_features(rec, an, spacing=0.0)
    with pytest.raises(InputError, match="speed = nan"):
        stroke_features(rec, an, speed=float("nan"))
    with pytest.raises(InputError, match=r"speed = -0\.01 m/s"):
        stroke_features(rec, an, speed=-0.01)
    with pytest.raises(InputError, match="min_normal_load"):
        stroke_features(rec, an, min_normal_load=0.0)
    other = simulate_recording(strokes=1, seed=1)
    with pytest.raises(InputError, match="not of this recording"):
        stroke_features(Recording("x", other.time, other.fx, other.fy, other.fz), an)


def test_without_position_the_given_speed_or_none(stick_slip_recording):
    sim, _, _ = stick_slip_recording
    rec, an = analysed(sim, with_position=False)
    none = stroke_features(rec, an, spacing=50e-6)
    assert none.speed_source == "none"
    assert np.isnan(none.sliding_speed).all() and np.isnan(none.expected_fundamental).all()
    assert not none.fundamental_above_nyquist.any()
    given = stroke_features(rec, an, spacing="50 um", speed="10 mm/s")
    assert given.speed_source == "given"
    assert given.sliding_speed == pytest.approx(np.full(6, V))
    assert given.expected_fundamental == pytest.approx(np.full(6, 200.0))
    assert given.fundamental_above_nyquist.all()
    # the spectra do not depend on where the speed came from
    assert given.dominant_frequency == pytest.approx(none.dominant_frequency, nan_ok=True)


def test_rows_are_json_friendly_and_units_cover_every_field(stick_slip_recording):
    sim, _, _ = stick_slip_recording
    rec, an = analysed(sim, with_position=False)
    feats = stroke_features(rec, an, spacing=50e-6)
    rows = feats.rows()
    assert len(rows) == 6
    text = json.dumps(rows, allow_nan=False)            # no NaN, no numpy scalars
    back = json.loads(text)
    assert back[0]["sliding_speed"] is None and back[0]["expected_fundamental"] is None
    assert back[0]["speed_source"] == "none" and back[0]["fundamental_above_nyquist"] is False
    assert back[1]["dominant_frequency"] == pytest.approx(feats.dominant_frequency[1])
    assert back[0]["spacing"] == pytest.approx(50e-6)
    units = StrokeFeatures.units()
    assert set(units) == set(StrokeFeatures.__dataclass_fields__)
    assert units["friction_rms_rate"] == "1/s" and units["dominant_frequency"] == "Hz"
    assert units["sliding_speed"] == "m/s" and units["dominant_amplitude"] == "-"
    assert set(rows[0]) == set(units) - {"spectra"}
    with pytest.raises(ValueError):
        feats.dominant_frequency[0] = 1.0               # read-only arrays of a frozen result
