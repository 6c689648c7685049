"""Sweep throughput (issue #5 and the scale-out issue), reported as points per second and as
ratios to baselines timed in the same run (never asserted as a timing):

- a 10^6-point in-memory sweep against a loop of single-point ``predict`` calls (target: under
  10 s, peak memory under 1 GiB);
- ``tactile sweep`` of 10^7 points written to netCDF4, with the cores available (worker
  processes forked from the command's) against ``--workers 1`` (target on 2 cores: at least
  1.6x, the write included; peak memory under 1.5 GiB, the workers' included), each in a fresh
  process whose CPU time and peak resident memory, and its workers', are read from their
  resource usage;
- ``variability``'s Monte Carlo sample set in one vectorised chain call against one call per
  drawn finger (the former evaluation).
"""

import json
import shutil
import subprocess
import sys
import tempfile
import time
import tracemalloc
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

import tactile_friction as tf
from tactile_friction.models.finger_on_texture import finger_on_texture
from tactile_friction.sweep import available_workers, sweep

AXES = {"tip_radius": np.geomspace(1e-6, 20e-6, 100),
        "spacing": np.geomspace(10e-6, 300e-6, 100), "normal_load": np.linspace(0.5, 2.0, 100)}
#: the 10^7-point grid of ``tactile sweep`` (100 x 100 x 1000)
BIG = ("--tip-radius", "1um:20um:100", "--spacing", "10um:300um:100", "--load", "0.5N:2N:1000")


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


#: runs ``tactile sweep`` twice in one fresh process: a tiny grid first (the start-up of every
#: command: imports, the unit registry, the default calibration), then the timed 10^7-point
#: command; prints the timed command's wall and CPU seconds and the peak resident memory of the
#: process (VmHWM: its own, whatever the memory of the process that started it)
_CHILD = """
import contextlib, io, json, resource, sys, time
from tactile_friction.cli import main
tiny, big = json.loads(sys.argv[1])
with contextlib.redirect_stdout(io.StringIO()):
    assert main(tiny, own_process=True) == 0      # as the tactile executable runs it (cli.run)
out = io.StringIO()
t0, c0 = time.perf_counter(), time.process_time()
with contextlib.redirect_stdout(out):
    assert main(big, own_process=True) == 0
wall, cpu = time.perf_counter() - t0, time.process_time() - c0
workers = resource.getrusage(resource.RUSAGE_CHILDREN)     # the forked workers, reaped
hwm = next(int(line.split()[1]) * 1024 for line in open("/proc/self/status")
           if line.startswith("VmHWM"))
print(json.dumps({"wall": wall, "cpu": cpu + workers.ru_utime + workers.ru_stime,
                  "peak_rss": hwm, "worker_peak_rss": workers.ru_maxrss * 1024,
                  "on": json.loads(out.getvalue())["workers"]}))
"""


def _cli_sweep(tmp_path, workers: int, *extra) -> dict:
    """``tactile sweep`` of 10^7 points (after a tiny one) in a fresh process: the command's
    wall and CPU seconds, those of the whole process (its start-up included), and peak RSS."""
    out = tmp_path / f"big-{workers}.nc"
    common = ["--workers", str(workers), "--format", "json", *extra]
    tiny = ["sweep", "--tip-radius", "1um,2um", "--spacing", "50um", "--output",
            str(tmp_path / "tiny.nc"), *common]
    big = ["sweep", *BIG, "--output", str(out), *common]
    t0 = time.perf_counter()
    proc = subprocess.Popen([sys.executable, "-c", _CHILD, json.dumps([tiny, big])],
                            stdout=subprocess.PIPE, text=True)
    stdout, _ = proc.communicate()
    total = time.perf_counter() - t0
    assert proc.returncode == 0
    res = json.loads(stdout.strip().splitlines()[-1])
    size = out.stat().st_size
    out.unlink()                        # 0.7 GiB each: not kept in the temporary folder
    return {**res, "process_wall": total, "size": size}


def _memory(run) -> int:
    """Peak resident memory of the command: the process's, plus each forked worker's at the
    largest worker's peak (an upper bound: the pages a worker shares with the process that
    forked it are counted in each)."""
    on = run["on"]
    workers = on["count"] * run["worker_peak_rss"] if on["on"] == "forked processes" else 0
    return run["peak_rss"] + workers


def _record(benchmark, runs):
    best = min(runs, key=lambda r: r["wall"])
    if benchmark is not None:
        benchmark.extra_info.update(
            wall_seconds=[r["wall"] for r in runs],
            process_seconds=[r["process_wall"] for r in runs],
            cpu_over_wall=best["cpu"] / best["wall"],
            peak_rss_bytes=max(_memory(r) for r in runs), file_bytes=best["size"])
    return {**best, "process_wall": min(r["process_wall"] for r in runs),
            "peak_rss": max(r["peak_rss"] for r in runs),
            "memory": max(_memory(r) for r in runs)}


def _describe(best):
    on = best["on"]
    workers = ""
    if on["on"] == "forked processes":
        workers = (f" (this process {best['peak_rss'] / 2**30:.2f}, each worker at most "
                   f"{best['worker_peak_rss'] / 2**30:.2f})")
    where = on["on"] if on["on"] == "this thread" else f"{on['count']} {on['on']}"
    return (f"{best['wall']:.2f} s with the write, on {where}, CPU/wall "
            f"{best['cpu'] / best['wall']:.2f} (the workers' included); "
            f"{best['process_wall']:.2f} s for the whole process (start-up included); peak "
            f"RSS {best['memory'] / 2**30:.2f} GiB{workers}; file {best['size'] / 2**30:.2f} GiB")


def _numpy_threads_reference(workers: int) -> float:
    """How much faster ``workers`` threads run a numpy kernel than one, now: the parallel
    capacity the machine leaves this run (other jobs may share its cores)."""
    import threading

    x = np.random.default_rng(0).random(200_000) + 1.0

    def kernel(n=60):
        for _ in range(n):
            np.sqrt(np.power(x, 1.3) * x)

    t0 = time.perf_counter()
    for _ in range(workers):
        kernel()
    serial = time.perf_counter() - t0
    threads = [threading.Thread(target=kernel) for _ in range(workers)]
    t0 = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return serial / (time.perf_counter() - t0)


def test_cli_sweep_ten_million_points(benchmark, throughput, tmp_path):
    """``--workers 1`` and the cores available, run in turn (3 rounds; the best of each)."""
    workers = max(2, available_workers())
    one, many, reference = [], [], []

    def one_round():
        one.append(_cli_sweep(tmp_path, 1))
        reference.append(_numpy_threads_reference(workers))
        many.append(_cli_sweep(tmp_path, workers))

    benchmark.pedantic(one_round, rounds=3, iterations=1)
    base, best = _record(None, one), _record(benchmark, many)
    assert best["memory"] < 1.5 * 2**30             # a bound on memory, not a timing
    throughput["tactile sweep of 10^7 points, --workers 1 (baseline)"] = {
        "points_per_second": 1e7 / base["wall"], "target": _describe(base)}
    throughput[f"tactile sweep of 10^7 points, --workers {workers}"] = {
        "points_per_second": 1e7 / best["wall"], "ratio": base["wall"] / best["wall"],
        "baseline": f"--workers 1 (the command; the whole process, start-up included: "
                    f"{base['process_wall'] / best['process_wall']:.2f}x)",
        "target": f">= 1.6x on 2 cores ({available_workers()} available; {workers} threads of "
                  f"a numpy kernel ran {max(reference):.2f}x faster than one in this run), "
                  f"peak RSS < 1.5 GiB: {_describe(best)}"}
    f32 = _record(None, [_cli_sweep(tmp_path, workers, "--encoding", "float32")])
    throughput[f"tactile sweep of 10^7 points, --workers {workers} --encoding float32"] = {
        "points_per_second": 1e7 / f32["wall"], "target": _describe(f32)}


def test_cli_sweep_ten_million_points_to_memory(benchmark, throughput):
    """The same two commands writing to a memory-backed folder (``/dev/shm``): the command's
    own scaling, the HDF5 writes included, without the disk device (on a shared machine the
    0.74 GiB float64 file can stall on writeback, a CPU/wall of 0.8 with one worker)."""
    shm = Path("/dev/shm")
    if not shm.is_dir() or shutil.disk_usage(shm).free < 4 * 2**30:
        pytest.skip("no memory-backed /dev/shm with 4 GiB free")
    workers = max(2, available_workers())
    folder = Path(tempfile.mkdtemp(prefix="tactile-bench-", dir=shm))
    one, many = [], []
    try:
        def one_round():
            one.append(_cli_sweep(folder, 1))
            many.append(_cli_sweep(folder, workers))

        benchmark.pedantic(one_round, rounds=2, iterations=1)
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    base, best = _record(None, one), _record(None, many)
    throughput[f"tactile sweep of 10^7 points to /dev/shm, --workers {workers}"] = {
        "points_per_second": 1e7 / best["wall"], "ratio": base["wall"] / best["wall"],
        "baseline": f"--workers 1 to /dev/shm ({_describe(base)})",
        "target": f">= 1.6x (the write to memory, no disk): {_describe(best)}"}


def _loop_over_fingers(draws, r, lam, f, m, fp):
    """The former evaluation of a sample set: one chain call per drawn finger."""
    n = len(draws["radius"])
    out = np.empty(n)
    for i in range(n):
        g = {k: float(draws[k][i]) for k in ("radius", "area_exponent", "modulus_at_1N",
                                              "micro_coefficient")}
        g["ridge_half_width"] = float(draws["ridge_area_ratio"][i]) / (2 * fp.ridge_density)
        out[i] = finger_on_texture(
            r, lam, f, work_of_adhesion=draws["work_of_adhesion"][i],
            loss_fraction=draws["loss_fraction"][i], shear_law=m.shear_law,
            shear_strength=m.shear_strength, finger=replace(fp, **g)).friction_coefficient
    return out


def test_variability_sample_set(benchmark, throughput):
    from tactile_friction.bodies.finger_file import resolve_finger
    from tactile_friction.calibration import resolve_model_inputs
    from tactile_friction.variability import friction_coefficient_draws, sample_inputs

    fp = resolve_finger("thesis-index")
    m = resolve_model_inputs(None, None)
    draws = sample_inputs(2000, seed=0, finger=fp)      # tactile variability's default set
    t0 = time.perf_counter()
    loop = _loop_over_fingers(draws, 5e-6, 20e-6, 1.0, m, fp)
    loop_seconds = time.perf_counter() - t0
    mu = benchmark.pedantic(lambda: friction_coefficient_draws(
        draws, 5e-6, 20e-6, 1.0, shear_law=m.shear_law, shear_strength=m.shear_strength,
        finger=fp, work_of_adhesion=m.work_of_adhesion, loss_fraction=m.loss_fraction),
        rounds=5, iterations=1)
    np.testing.assert_allclose(mu, loop, rtol=1e-13)
    rate = 2000 / benchmark.stats.stats.median
    throughput["variability: 2000 draws in one vectorised call"] = {
        "points_per_second": rate, "ratio": rate / (2000 / loop_seconds),
        "baseline": "one chain call per drawn finger (the former evaluation)"}
