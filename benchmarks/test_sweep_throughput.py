"""Sweep throughput (issue #5): a 10^6-point sweep in under 10 s with peak memory under 1 GiB,
reported as points per second and as the ratio to a loop of single-point ``predict`` calls
timed in the same run (never asserted as a timing)."""

import time
import tracemalloc

import numpy as np

import tactile_friction as tf
from tactile_friction.sweep import sweep

AXES = {"tip_radius": np.geomspace(1e-6, 20e-6, 100),
        "spacing": np.geomspace(10e-6, 300e-6, 100), "normal_load": np.linspace(0.5, 2.0, 100)}


def test_predict_loop_baseline(benchmark, throughput):
    tf.predict(5e-6, 50e-6, 1.0)            # calibration cached before timing
    rng = np.random.default_rng(0)
    pts = list(zip(rng.uniform(1e-6, 20e-6, 300), rng.uniform(20e-6, 300e-6, 300),
                   rng.uniform(0.5, 2, 300), strict=True))
    benchmark.pedantic(lambda: [tf.predict(r, s, f) for r, s, f in pts], rounds=3, iterations=1)
    throughput["single-point predict loop (baseline)"] = {
        "points_per_second": len(pts) / benchmark.stats.stats.median}


def test_sweep_million_points(benchmark, throughput):
    sweep({k: v[:2] for k, v in AXES.items()})          # warm the calibration cache
    tracemalloc.start()
    t0 = time.perf_counter()
    ds = sweep(AXES)
    once = time.perf_counter() - t0
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    del ds
    ds = benchmark.pedantic(sweep, args=(AXES,), rounds=3, iterations=1)
    assert ds["friction_coefficient"].size == 1_000_000
    rate = 1e6 / benchmark.stats.stats.median
    benchmark.extra_info.update(points_per_second=rate, peak_memory_bytes=peak,
                                first_run_seconds=once)
    info = {"points_per_second": rate,
            "target": f"1e6 points < 10 s: {1e6 / rate:.2f} s; peak memory "
                      f"{peak / 2**30:.2f} GiB (< 1 GiB)"}
    base = throughput.get("single-point predict loop (baseline)")
    if base:
        info["ratio"] = rate / base["points_per_second"]
        info["baseline"] = "a loop of single-point predict calls"
    throughput["sweep of 10^6 points"] = info
