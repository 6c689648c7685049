"""Throughput benchmarks (pytest-benchmark). Run: ``pytest benchmarks --benchmark-only``.

Targets, reported as numbers and as ratios to baselines timed in the same run, never asserted
as timings:

* fingerpad-on-texture chain (issue: lean chain): >= 1e7 (tip radius, spacing, load) points per
  second at 1e6 points, and at most 15 np.power-equivalents per point. How they are counted
  (the number printed): the chain's median time over the 1e6 points divided by the median
  time of one ``np.power(x, 0.4)`` over 1e6 float64 points, timed in the same run
  (``test_power_baseline``). Every cost of the call counts: per point the levels do 2 powers
  (Eq 3.2's F^(2/(3+alpha)), Paper C Eq 23's contact radius), 1 square root (Eq 2.25) and
  about 40 cheap float operations, the validity limits and result checks on each block
  (about 14 reductions and comparisons), and the result writes 1 row (mu) to fresh memory,
  and 3 more with the copies of the caller's input arrays that the derived fields follow
  from; its other fields are derived when read (``results.derived_field``). The same run
  also reports the chain with every field read (what ``to_dict`` of a large result costs),
  apart from the target;
* a scalar ``api.predict`` with plain floats (tip_radius=5e-6, spacing=50e-6,
  normal_load=1.0): under 50 us, with its ratio to a plain-Python Hertz contact radius
  timed in the same run; the result's fields other than mu and tau become numpy scalars when
  read, so the call with every field read is reported too, apart from the target;
* layered contact solve (Paper B Fig 8), vectorised: >= 2e6 points per second at 1e6 points
  and >= 500x a per-point :func:`scipy.optimize.brentq` solve of the same equation, timed
  here, with the same results (largest relative difference of the contact radius, <= 1e-10);
* exact multilayer model (issue 12): one sphere contact solve (256-radius pressure profile)
  under 1 s, with its ratio to one Eq 2.9 contact; the tabulated exact modulus at >= 1e6
  points per second, with its ratio to Eq 2.9's E*_eff(a) on the same points.
"""

import time

import numpy as np
import pytest
from scipy import optimize

from tactile_friction.api import predict
from tactile_friction.models import finger_on_texture
from tactile_friction.skin import skin_preset

RNG = np.random.default_rng(20261214)
N_FINGER = 1_000_000
N_LAYERED = 1_000_000
N_BRENTQ = 400


@pytest.fixture(scope="module")
def finger_points():
    return (RNG.uniform(1e-6, 20e-6, N_FINGER), RNG.uniform(20e-6, 300e-6, N_FINGER),
            RNG.uniform(0.2, 3.0, N_FINGER))


@pytest.fixture(scope="module")
def layered_points():
    return RNG.uniform(1e-6, 10e-3, N_LAYERED), RNG.uniform(1e-4, 2.0, N_LAYERED)


def test_power_baseline(benchmark, finger_points, throughput):
    """One np.power over the chain's points: the unit of the chain's cost per point."""
    x = finger_points[2]
    benchmark(np.power, x, 0.4)
    throughput["one np.power over 1e6 points (baseline)"] = {
        "points_per_second": N_FINGER / benchmark.stats.stats.median}


def test_finger_on_texture_chain(benchmark, finger_points, throughput):
    r, lam, f = finger_points
    res = benchmark(finger_on_texture, r, lam, f, shear_strength=2e6)
    assert res.friction_coefficient.shape == (N_FINGER,)
    rate = N_FINGER / benchmark.stats.stats.median
    benchmark.extra_info["points_per_second"] = rate
    info = {"points_per_second": rate,
            "target": ">= 1e7 points/s and <= 15 np.power-equivalents per point"}
    base = throughput.get("one np.power over 1e6 points (baseline)")
    if base:    # the chain's time per point in units of one np.power's time per point
        info["ratio"] = base["points_per_second"] / rate
        info["baseline"] = "np.power-equivalents per point (chain time / np.power time)"
        benchmark.extra_info["power_equivalents"] = info["ratio"]
    throughput["fingerpad-on-texture chain"] = info
    # the fields derived when read (results.derived_field) cost their time then: the chain
    # with every field read, as a caller that wants them all (to_dict) pays
    names = list(res.units())

    def every_field():
        out = finger_on_texture(r, lam, f, shear_strength=2e6)
        return [getattr(out, k) for k in names]

    seconds = _per_call(every_field, 1)      # median of 7 calls
    whole = {"points_per_second": N_FINGER / seconds,
             "target": "(reported: the derived fields computed too)"}
    if base:
        whole["ratio"] = base["points_per_second"] * seconds / N_FINGER
        whole["baseline"] = "np.power-equivalents per point"
    throughput["fingerpad-on-texture chain, every field read"] = whole


def _plain_hertz(radius=5e-6, load=1.0, modulus=1e6):
    """Hertz contact radius in plain Python (Eq 2.5): the scalar baseline."""
    return (0.75 * radius * load / modulus) ** (1.0 / 3.0)


def _per_call(fn, calls: int) -> float:
    """Median seconds per call over 7 repeats of ``calls`` calls."""
    fn()
    times = []
    for _ in range(7):
        t0 = time.perf_counter()
        for _ in range(calls):
            fn()
        times.append((time.perf_counter() - t0) / calls)
    return float(np.median(times))


def test_scalar_predict(benchmark, throughput):
    def call():
        return predict(tip_radius=5e-6, spacing=50e-6, normal_load=1.0)

    res = benchmark(call)
    assert np.ndim(res.friction_coefficient) == 0 and np.isfinite(res.friction_coefficient)
    seconds = benchmark.stats.stats.median
    hertz = _per_call(_plain_hertz, 20000)
    throughput["scalar api.predict"] = {
        "points_per_second": 1.0 / seconds, "ratio": seconds / hertz,
        "baseline": f"a plain-Python Hertz radius ({hertz * 1e6:.2g} us): the cost of one "
                    f"predict in Hertz calls",
        "target": f"< 50 us: {seconds * 1e6:.1f} us"}
    # a scalar result makes its other fields numpy scalars when they are read: the call with
    # every field read, as a caller that wants them all (to_dict) pays, reported apart
    names = list(res.units())

    def every_field():
        out = call()
        return [getattr(out, k) for k in names]

    whole = _per_call(every_field, 2000)
    throughput["scalar api.predict, every field read"] = {
        "points_per_second": 1.0 / whole, "ratio": whole / hertz,
        "baseline": "plain-Python Hertz radii", "target": f"(reported: {whole * 1e6:.1f} us)"}


def _brentq_one(skin, radius, load):
    target = np.log(0.75 * radius * load)

    def g(u):
        return 3.0 * u + np.log(skin.effective_modulus(np.exp(u))) - target

    return np.exp(optimize.brentq(g, np.log(1e-12), np.log(10.0), xtol=1e-14))


def test_layered_contact_brentq_baseline(benchmark, layered_points, throughput):
    skin = skin_preset("forearm-dry")
    r, f = layered_points
    r, f = r[:N_BRENTQ], f[:N_BRENTQ]
    out = benchmark.pedantic(lambda: [_brentq_one(skin, ri, fi) for ri, fi in zip(r, f, strict=True)],
                             rounds=3, iterations=1)
    np.testing.assert_allclose(out, skin.contact(r, f).contact_radius, rtol=1e-9)
    rate = N_BRENTQ / benchmark.stats.stats.median
    benchmark.extra_info["points_per_second"] = rate
    throughput["layered contact, per-point brentq (baseline)"] = {
        "points_per_second": rate, "contact_radius": np.asarray(out)}


def test_layered_contact_vectorised(benchmark, layered_points, throughput):
    skin = skin_preset("forearm-dry")
    r, f = layered_points
    res = benchmark(skin.contact, r, f)
    assert res.contact_radius.shape == (N_LAYERED,)
    rate = N_LAYERED / benchmark.stats.stats.median
    benchmark.extra_info["points_per_second"] = rate
    info = {"points_per_second": rate,
            "target": ">= 2e6 points/s and >= 500x brentq, same results to 1e-10"}
    base = throughput.get("layered contact, per-point brentq (baseline)")
    if base:
        info["ratio"] = rate / base["points_per_second"]
        brentq = base["contact_radius"]
        diff = float(np.max(np.abs(res.contact_radius[:N_BRENTQ] / brentq - 1.0)))
        assert diff <= 1e-10
        info["baseline"] = (f"the per-point brentq solve; largest relative difference of a "
                            f"on its {N_BRENTQ} points {diff:.1e}")
        benchmark.extra_info["ratio_vs_brentq"] = info["ratio"]
        benchmark.extra_info["max_relative_difference"] = diff
    throughput["layered contact, vectorised"] = info


N_MAP = 1_000_000


def test_thesis_single_contact_baseline(benchmark, throughput):
    skin = skin_preset("forearm-dry")
    res = benchmark(skin.contact, 1e-3, 67e-6)
    assert np.isfinite(res.contact_radius)
    throughput["one Eq 2.9 contact (baseline)"] = {
        "points_per_second": 1.0 / benchmark.stats.stats.median}


def test_exact_single_contact(benchmark, throughput):
    skin = skin_preset("forearm-dry")
    res = benchmark.pedantic(skin.contact, args=(1e-3, 67e-6), kwargs={"method": "exact"},
                             rounds=3, iterations=1)
    assert np.isfinite(res.contact_radius)
    seconds = benchmark.stats.stats.median
    info = {"points_per_second": 1.0 / seconds, "target": "one solve < 1 s: "
            f"{seconds:.3f} s"}
    base = throughput.get("one Eq 2.9 contact (baseline)")
    if base:
        info["ratio"] = info["points_per_second"] / base["points_per_second"]
        info["baseline"] = "one Eq 2.9 contact (a ratio below 1 is the cost of the exact model)"
    throughput["one exact multilayer contact"] = info


def test_exact_modulus_table(benchmark, throughput):
    skin = skin_preset("forearm-dry")
    a = np.geomspace(1e-6, 1e-2, N_MAP)
    thesis = benchmark.pedantic(skin.effective_modulus, args=(a,), rounds=3, iterations=1)
    thesis_rate = N_MAP / benchmark.stats.stats.median
    table = skin.exact_modulus_table(1e-6, 1e-2)
    times = []
    for _ in range(5):
        t0 = time.perf_counter()
        exact = table(a)
        times.append(time.perf_counter() - t0)
    rate = N_MAP / float(np.median(times))
    assert exact.shape == thesis.shape
    throughput["exact modulus, tabulated"] = {
        "points_per_second": rate, "target": ">= 1e6", "ratio": rate / thesis_rate,
        "baseline": "Eq 2.9's E*_eff(a) on the same points"}
