"""Stroke analysis recovers the simulator's ground truth (issue #4 acceptance)."""

import numpy as np
import pytest

from tactile_friction.measurement import (
    AnalysisOptions,
    Recording,
    analyze_recording,
    friction_signal,
    population_sd,
    repeat_trend,
    simulate_recording,
)
from tactile_friction.units import InputError

SEEDS = range(40)


def scenario(seed):
    rng = np.random.default_rng(1000 + seed)
    n = int(rng.integers(4, 11))
    stick = tuple(int(k) for k in np.flatnonzero(rng.random(n) < 0.3))
    return dict(strokes=n, friction_coefficient=float(rng.uniform(0.25, 1.2)),
                normal_load=float(rng.uniform(0.8, 2.2)), path_angle_deg=float(
                    rng.uniform(-25, 25)), stick_slip_strokes=stick,
                stick_slip_frequency=float(rng.uniform(6, 15)),
                stick_slip_amplitude=float(rng.uniform(0.1, 0.2)),
                first_direction=["towards", "away"][int(rng.integers(2))],
                load_drift=float(rng.uniform(-0.2, 0.2)), seed=seed)


def run(sim, **kw):
    rec = Recording("sim", sim.time, sim.fx, sim.fy, sim.fz, None)
    return analyze_recording(rec, AnalysisOptions(towards=sim.towards, **kw))


@pytest.mark.parametrize("seed", SEEDS)
def test_recovers_truth(seed):
    """Exact stroke count and directions, every stick-slip stroke found and no false alarm,
    per-stroke mean mu within 1% (clean strokes) of the simulator's truth."""
    sim = simulate_recording(**scenario(seed))
    res = run(sim)
    assert len(res.strokes) == len(sim.strokes)                 # exact stroke count
    for got, truth in zip(res.strokes, sim.strokes, strict=True):
        assert got.direction == truth.direction
        # 1%; a sawtooth sampled at fs is defined only to within half a sample's rise,
        # A f / (2 fs), which is added for stick-slip strokes (0 for clean ones)
        limit = truth.stick_slip_amplitude * truth.stick_slip_frequency / (2 * sim.sample_rate)
        tol = 0.01 + limit / truth.friction_coefficient
        assert got.friction_coefficient == pytest.approx(truth.friction_coefficient, rel=tol)
        assert got.stick_slip == truth.stick_slip             # found, and no false alarms
        if truth.stick_slip:
            assert got.stick_slip_frequency == pytest.approx(truth.stick_slip_frequency, rel=0.1)
        else:
            assert got.stick_slip_events == 0
        # the steady window lies inside the stroke
        assert truth.start_time <= got.steady_start < got.steady_end <= truth.end_time
        assert got.normal_load_sd < 0.2 * got.normal_load
    mus = [s.friction_coefficient for s in res.strokes]
    assert res.friction_coefficient == pytest.approx(np.mean(mus))
    assert res.friction_coefficient_sd == pytest.approx(np.std(mus))   # population SD, Eq 3


def test_clean_strokes_many_seeds_no_false_alarms():
    total = 0
    for seed in range(100, 130):
        sim = simulate_recording(strokes=10, seed=seed, noise=0.006)
        res = run(sim)
        assert len(res.strokes) == 10
        assert not any(s.stick_slip for s in res.strokes)
        total += sum(s.stick_slip_events for s in res.strokes)
    assert total == 0


def test_position_column_gives_direction():
    sim = simulate_recording(strokes=4, seed=3)
    rec = Recording("sim", sim.time, sim.fx, sim.fy, sim.fz, sim.position)
    res = analyze_recording(rec, AnalysisOptions(towards="-x"))
    assert [s.direction for s in res.strokes] == [t.direction for t in sim.strokes]


def test_direction_unknown_without_convention():
    sim = simulate_recording(strokes=3, seed=5)
    res = analyze_recording(Recording("s", sim.time, sim.fx, sim.fy, sim.fz))
    assert {s.direction for s in res.strokes} == {"unknown"}


def test_friction_signal_eq_4_1_and_load_threshold():
    f_mu, mu = friction_signal([3.0, 0.3], [4.0, 0.4], [10.0, 0.05], min_normal_load=0.1)
    assert f_mu[0] == pytest.approx(5.0) and mu[0] == pytest.approx(0.5)
    assert np.isnan(mu[1])


def test_real_coefficient_option_eq_4_3():
    sim = simulate_recording(strokes=2, seed=1)
    rec = Recording("s", sim.time, sim.fx, sim.fy, sim.fz)
    res = analyze_recording(rec, AnalysisOptions(towards="-x", adhesion_force=0.3))
    s = res.strokes[0]
    assert s.real_friction_coefficient == pytest.approx(
        s.friction_coefficient / (1 + 0.3 / s.normal_load))


def test_no_strokes_and_unloaded():
    t = np.arange(0, 5, 0.01)
    z = np.zeros_like(t)
    res = analyze_recording(Recording("flat", t, z, z, z))
    assert res.strokes == () and "no samples above" in res.warnings[0]
    res = analyze_recording(Recording("rest", t, z, z, np.ones_like(t)))
    assert res.strokes == () and any("no strokes" in w for w in res.warnings)


def test_population_sd_eq_3():
    assert population_sd([1.0, 3.0]) == pytest.approx(1.0)        # not the sample SD (1.41)
    assert population_sd([0.4]) == 0.0


def test_repeat_trend_levels_off():
    k = np.arange(1, 31)
    mu = 0.35 + 0.2 * np.exp(-(k - 1) / 5.0)
    tr = repeat_trend(mu)
    assert tr.model == "exponential"
    assert tr.plateau == pytest.approx(0.35, rel=1e-6)
    assert tr.decay_repeats == pytest.approx(5.0, rel=1e-4)
    # within 5% of the plateau once 0.2 exp(-(k-1)/5) <= 0.0175: k >= 13.2
    assert tr.levels_off_at == 14
    assert tr.slope < 0
    flat = repeat_trend([0.4, 0.41, 0.39, 0.4, 0.405])
    assert flat.levels_off_at == 1
    with pytest.raises(InputError):
        repeat_trend([0.4, 0.5])


def test_bad_options():
    for kw in ({"steady_trim": 0.6}, {"towards": "up"}, {"min_normal_load": 0.0}):
        with pytest.raises(InputError):
            AnalysisOptions(**kw)
