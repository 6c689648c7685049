"""Sweeps that scale out (workers, dask distributed) and are written block by block as netCDF4,
and Monte Carlo sample sets evaluated in one vectorised call (issue: sweep throughput)."""

import contextlib
import json
import math
import os
import subprocess
import sys
import tracemalloc
from dataclasses import replace

import numpy as np
import pytest

import tactile_friction.variability as variability
from tactile_friction.bodies.finger_file import resolve_finger
from tactile_friction.calibration import resolve_model_inputs
from tactile_friction.models.finger_on_texture import finger_on_texture
from tactile_friction.sweep import _blocks, available_workers, sweep, write_sweep
from tactile_friction.units import InputError

from .reference import run_cli as run

xr = pytest.importorskip("xarray")
h5py = pytest.importorskip("h5py")

AXES = {"tip_radius": np.geomspace(1e-6, 20e-6, 7), "spacing": np.geomspace(10e-6, 400e-6, 9),
        "normal_load": [0.5, 1.0, 2.0]}


def assert_same(a, b):
    assert list(a.data_vars) == list(b.data_vars)
    for k in a.data_vars:
        assert a[k].dtype == b[k].dtype, k
        np.testing.assert_array_equal(a[k].values, b[k].values, err_msg=k)
        assert a[k].attrs == b[k].attrs, k
    for k in a.coords:
        np.testing.assert_array_equal(a[k].values, b[k].values)
        assert a[k].attrs == b[k].attrs


@pytest.mark.parametrize("shape,chunk", [((7, 9, 3), 17), ((7, 9, 3), 27), ((5,), 2),
                                         ((4, 3), 100), ((3, 250), 100), ((2, 3, 4), 1)])
def test_blocks_partition_the_grid_into_file_chunks(shape, chunk):
    block, bounds = _blocks(shape, chunk)
    assert math.prod(block) <= max(chunk, 1)
    assert bounds[0][0] == 0 and bounds[-1][1] == math.prod(shape)
    assert all(a[1] == b[0] for a, b in zip(bounds, bounds[1:], strict=False))
    for s, e in bounds:             # each block starts on a chunk corner and fits in the chunk
        offset = np.unravel_index(s, shape)
        assert all(o % b == 0 for o, b in zip(offset, block, strict=True))
        last = np.unravel_index(e - 1, shape)
        assert all(hi - lo < b for lo, hi, b in zip(offset, last, block, strict=True))


def test_workers_and_schedulers_give_identical_results():
    axes = {**AXES, "skin": ["cleaned", "hydrated"]}
    one = sweep(axes, workers=1, chunk_points=17)
    for kw in ({"workers": 2}, {"workers": 3, "scheduler": "threads"},
               {"scheduler": "synchronous"}):
        assert_same(one, sweep(axes, chunk_points=17, **kw))
    assert one.attrs == sweep(axes, chunk_points=17, workers=2).attrs
    band1 = sweep({"tip_radius": [5e-6, 10e-6], "spacing": [20e-6, 50e-6]},
                  {"normal_load": 1.0}, samples=40, seed=3, workers=1, chunk_points=1)
    band2 = sweep({"tip_radius": [5e-6, 10e-6], "spacing": [20e-6, 50e-6]},
                  {"normal_load": 1.0}, samples=40, seed=3, workers=2, chunk_points=1)
    assert_same(band1, band2)
    assert available_workers() >= 1
    with pytest.raises(InputError, match="workers"):
        sweep(AXES, workers=0)
    with pytest.raises(InputError, match="scheduler"):
        sweep(AXES, scheduler="thread")


def test_processes_give_identical_results():
    axes = {"tip_radius": [2e-6, 5e-6], "spacing": [20e-6, 50e-6, 100e-6]}
    local = sweep(axes, {"normal_load": 1.0}, workers=1)
    other = sweep(axes, {"normal_load": 1.0}, scheduler="processes", workers=2, chunk_points=2)
    assert_same(local, other)


@pytest.mark.parametrize("chunk", [17, 200_000])
def test_written_file_is_the_in_memory_sweep(tmp_path, chunk):
    axes = {**AXES, "skin": ["cleaned", "normal", "hydrated"]}
    ds = sweep(axes, chunk_points=chunk, workers=1)
    path = tmp_path / "s.nc"
    summary = write_sweep(path, axes, chunk_points=chunk, workers=2,
                          attrs={"command": "tactile sweep x", "version": ds.attrs["version"]})
    with xr.open_dataset(path, engine="h5netcdf") as back:
        back = back.load()
    assert_same(ds, back)
    assert back.attrs == {**ds.attrs, "command": "tactile sweep x"}
    assert summary["points"] == ds["valid"].size
    assert summary["valid_points"] == int(ds["valid"].sum())
    mu = ds["friction_coefficient"].where(ds["valid"] == 1)
    assert summary["friction_coefficient_min"] == float(mu.min())
    assert summary["friction_coefficient_max"] == float(mu.max())
    assert summary["dimensions"] == dict(ds.sizes)
    with h5py.File(path, "r") as f:         # netCDF4/HDF5: chunked, shuffled, deflated
        d = f["friction_coefficient"]
        assert d.compression == "gzip" and d.shuffle
        assert d.chunks == _blocks(tuple(ds.sizes.values()), chunk)[0]
        assert f["validity_flags"].dtype == np.int64 and f["valid"].dtype == np.int8


def test_float32_encoding_and_band(tmp_path):
    axes = {"tip_radius": [5e-6, 10e-6], "spacing": [20e-6, 50e-6, 80e-6]}
    ds = sweep(axes, {"normal_load": 1.0}, samples=30, seed=5, chunk_points=4)
    write_sweep(tmp_path / "s.nc", axes, {"normal_load": 1.0}, samples=30, seed=5,
                chunk_points=4, encoding="float32")
    with xr.open_dataset(tmp_path / "s.nc", engine="h5netcdf") as back:
        for k in ds.data_vars:
            if ds[k].dtype == np.float64:
                assert back[k].dtype == np.float32, k
                np.testing.assert_array_equal(back[k].values, ds[k].values.astype(np.float32))
            else:
                np.testing.assert_array_equal(back[k].values, ds[k].values)
        assert "friction_coefficient_median" in back
    with pytest.raises(InputError, match="encoding"):
        write_sweep(tmp_path / "t.nc", axes, {"normal_load": 1.0}, encoding="float16")


def test_writing_holds_blocks_not_the_grid(tmp_path):
    axes = {"tip_radius": np.geomspace(1e-6, 20e-6, 100), "spacing": np.geomspace(
        10e-6, 300e-6, 100), "normal_load": np.linspace(0.5, 2, 20)}    # 200,000 points
    write_sweep(tmp_path / "warm.nc", {k: v[:2] for k, v in axes.items()})
    tracemalloc.start()
    write_sweep(tmp_path / "s.nc", axes, chunk_points=5_000, workers=2)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    grid = 200_000 * (16 * 8 + 8 + 1)           # the result fields of the whole grid
    assert peak < 0.25 * grid


def test_sweep_and_write_on_a_distributed_cluster(tmp_path):
    distributed = pytest.importorskip("distributed")
    axes = {"tip_radius": [2e-6, 5e-6, 9e-6], "spacing": [20e-6, 50e-6, 100e-6]}
    local = sweep(axes, {"normal_load": 1.0}, workers=1)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster:
        remote = sweep(axes, {"normal_load": 1.0}, scheduler=cluster.scheduler_address,
                       chunk_points=2)
        write_sweep(tmp_path / "s.nc", axes, {"normal_load": 1.0},
                    scheduler=cluster.scheduler_address, chunk_points=2)
    assert_same(local, remote)
    with xr.open_dataset(tmp_path / "s.nc", engine="h5netcdf") as back:
        assert_same(local, back.load())


def test_cli_sweep_workers_encoding_and_refusals(tmp_path):
    out = tmp_path / "s.nc"
    args = ("sweep", "--tip-radius", "1um:20um:5", "--spacing", "10um:200um:4", "--load",
            "1N,2N", "--output", str(out), "--format", "json")
    one = json.loads(run(*args, "--workers", "1").stdout)
    with xr.open_dataset(out, engine="h5netcdf") as ds:
        first = ds.load()
    two = json.loads(run(*args, "--workers", "2", "--encoding", "float32", "--csv",
                         str(tmp_path / "s.csv")).stdout)
    assert {k: v for k, v in one.items() if k not in ("command", "written")} == {
        k: v for k, v in two.items() if k not in ("command", "written")}
    with xr.open_dataset(out, engine="h5netcdf") as ds:
        assert ds["friction_coefficient"].dtype == np.float32
        np.testing.assert_array_equal(ds["friction_coefficient"].values,
                                      first["friction_coefficient"].values.astype(np.float32))
        assert ds.attrs["command"].startswith("tactile sweep") and "--encoding" in \
            ds.attrs["command"]
    assert (tmp_path / "s.csv").read_text().startswith("# tactile-friction")
    bad = run(*args, "--workers", "0")
    assert bad.returncode == 2 and "--workers" in bad.stderr
    bad = run(*args[:-4], "--output", str(tmp_path / "s.zarr"))
    assert bad.returncode == 2 and "zarr" in bad.stderr


# -- variability: one vectorised chain call per sample set -------------------------------------

def loop_over_draws(samples, r, lam, f, *, finger, **kw):
    """The former evaluation: one chain call per drawn finger."""
    n = len(next(iter(samples.values())))
    shape = np.broadcast(r, lam, f).shape
    out = np.empty((n,) + shape)
    w = np.broadcast_to(samples.get("work_of_adhesion", kw.pop("work_of_adhesion")), (n,))
    beta = np.broadcast_to(samples.get("loss_fraction", kw.pop("loss_fraction")), (n,))
    geometry = ("radius", "area_exponent", "modulus_at_1N", "micro_coefficient")
    for i in range(n):
        g = {k: float(samples[k][i]) for k in geometry if k in samples}
        if "ridge_area_ratio" in samples:
            g["ridge_half_width"] = float(samples["ridge_area_ratio"][i]) / (
                2 * finger.ridge_density)
        out[i] = finger_on_texture(r, lam, f, work_of_adhesion=w[i], loss_fraction=beta[i],
                                   finger=replace(finger, **g), **kw).friction_coefficient
    return out


@pytest.mark.parametrize("countersurface", [None, 3e6])
def test_draws_are_one_call_and_agree_with_a_loop_over_fingers(monkeypatch, countersurface):
    fp = resolve_finger("thesis-index")
    m = resolve_model_inputs(None, None)
    draws = variability.sample_inputs(400, seed=11, finger=fp)
    kw = dict(shear_law=m.shear_law, shear_strength=m.shear_strength,
              work_of_adhesion=m.work_of_adhesion, loss_fraction=m.loss_fraction,
              hydration=m.hydration, countersurface_modulus=countersurface)
    calls = []

    def counted(*a, **k):
        calls.append(1)
        return finger_on_texture(*a, **k)

    monkeypatch.setattr(variability, "finger_on_texture", counted)
    r, lam = np.array([3e-6, 5e-6, 12e-6])[:, None], np.array([20e-6, 80e-6])
    mu = variability.friction_coefficient_draws(draws, r, lam, 1.0, finger=fp, **kw)
    assert len(calls) == 1 and mu.shape == (400, 3, 2)
    ref = loop_over_draws(draws, r, lam, 1.0, finger=fp, **dict(kw))
    # the same draws; numpy's vectorised pow may differ from the scalar one in the last bit
    np.testing.assert_allclose(mu, ref, rtol=1e-13)
    calls.clear()
    band = variability.prediction_band(5e-6, 20e-6, 1.0, samples=2000, seed=0,
                                       countersurface_modulus=countersurface)
    assert len(calls) == 1 and band.p05 < band.median < band.p95
    calls.clear()
    variability.sensitivity(5e-6, 20e-6, 1.0, base_samples=64, seed=1)
    assert len(calls) == 1


def test_large_sample_sets_are_batched(monkeypatch):
    monkeypatch.setattr(variability, "MAX_ELEMENTS_PER_CALL", 1000)
    fp = resolve_finger("thesis-index")
    m = resolve_model_inputs(None, None)
    draws = variability.sample_inputs(300, seed=2, finger=fp)
    kw = dict(shear_law=m.shear_law, shear_strength=m.shear_strength, finger=fp,
              work_of_adhesion=m.work_of_adhesion, loss_fraction=m.loss_fraction)
    r = np.geomspace(2e-6, 15e-6, 10)
    batched = variability.friction_coefficient_draws(draws, r, 50e-6, 1.0, **kw)
    monkeypatch.setattr(variability, "MAX_ELEMENTS_PER_CALL", 1 << 20)
    whole = variability.friction_coefficient_draws(draws, r, 50e-6, 1.0, **kw)
    np.testing.assert_array_equal(batched, whole)


def test_draws_over_many_points_match_the_loop():
    """Past the chain's blocked evaluation (a sweep's block with a band) and in between."""
    fp = resolve_finger("thesis-index")
    m = resolve_model_inputs(None, None)
    kw = dict(shear_law=m.shear_law, shear_strength=m.shear_strength,
              work_of_adhesion=m.work_of_adhesion, loss_fraction=m.loss_fraction)
    for n, points in ((3, 40_000), (50, 2_000)):
        draws = variability.sample_inputs(n, seed=4, finger=fp)
        r = np.geomspace(1e-6, 20e-6, points)
        mu = variability.friction_coefficient_draws(draws, r, 50e-6, 1.0, finger=fp, **kw)
        ref = loop_over_draws(draws, r, 50e-6, 1.0, finger=fp, **dict(kw))
        np.testing.assert_allclose(mu, ref, rtol=1e-13)


def test_reuse_freed_memory_sets_glibc_and_numpy_in_its_process():
    """``reuse_freed_memory`` (which ``tactile sweep`` calls) sets glibc's mallopt thresholds
    and turns numpy's huge-page advice off, in the process that calls it; run in a child so
    that this test process keeps its settings."""
    import subprocess
    import sys

    code = ("import json, numpy as np; from tactile_friction.sweep import reuse_freed_memory;"
            "a = reuse_freed_memory(); "
            "print(json.dumps([a, bool(np._core.multiarray._set_madvise_hugepage(True))]))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, env={**os.environ, "NUMPY_MADVISE_HUGEPAGE": "1"})
    applied, after = json.loads(out.stdout)
    assert applied["numpy_hugepage"] is True        # the advice before: on (as set here)
    assert after is False                           # off once set
    try:
        glibc = bool(os.confstr("CS_GNU_LIBC_VERSION"))
    except (ValueError, OSError, AttributeError):       # not glibc (musl, macOS, Windows)
        glibc = False
    if glibc:
        assert applied["mallopt"] is True


def test_a_sweep_run_in_a_callers_process_leaves_its_allocator_settings_alone():
    """``tactile sweep`` makes the setting only in a process of its own (the ``tactile``
    executable, ``cli.run``): run in this process (as ``tactile serve`` and the tests run
    commands), numpy's huge-page advice is as it was."""
    switch = np._core.multiarray._set_madvise_hugepage
    before = switch(True)
    try:
        out = run("sweep", "--tip-radius", "1um,2um", "--spacing", "50um", "--format", "json")
        assert out.returncode == 0, out.stderr
        assert switch(True) is True         # still on: the sweep did not turn it off
    finally:
        switch(before)


#: run in a fresh interpreter (one thread, as the ``tactile`` executable): write the same grid
#: on one worker and on two (forked processes, with a progress bar), then in a daemonic worker,
#: with a store that fails here and with a block that fails in a worker; print what each
#: reports and whether the chunks' and files' bytes agree
_FORKED_RUN = """
import json, multiprocessing, sys, threading
import h5py, numpy as np
import tactile_friction.sweep as sw
from tactile_friction.units import InputError

folder = sys.argv[1]
axes = {"tip_radius": np.geomspace(1e-6, 20e-6, 7), "spacing": np.geomspace(10e-6, 400e-6, 9),
        "normal_load": np.linspace(0.5, 2.0, 40)}
one = sw.write_sweep(folder + "/one.nc", axes, workers=1, chunk_points=300)
two = sw.write_sweep(folder + "/two.nc", axes, workers=2, chunk_points=300, progress=True)
same, chunks = True, 0
with h5py.File(folder + "/one.nc") as a, h5py.File(folder + "/two.nc") as b:
    for name, d in a.items():
        if d.chunks is None:
            continue
        for i in range(d.id.get_num_chunks()):
            info = d.id.get_chunk_info(i)
            chunks += 1
            same &= a[name].id.read_direct_chunk(info.chunk_offset) == \\
                b[name].id.read_direct_chunk(info.chunk_offset)
threads = threading.active_count()
identical = open(folder + "/one.nc", "rb").read() == open(folder + "/two.nc", "rb").read()


def in_a_daemonic_worker(_):         # a multiprocessing (or dask) worker may not have children
    return sw.write_sweep(folder + "/daemon.nc", axes, workers=2, chunk_points=300)["workers"]


with multiprocessing.get_context("fork").Pool(1) as pool:
    daemonic = pool.map(in_a_daemonic_worker, [0])[0]

# an error while this process stores the chunks: raised as it is, the workers stopped
store, stored = sw._store, []


def refusing(*args):
    stored.append(1)
    if len(stored) > 3:
        raise OSError("the disk is full")
    return store(*args)


sw._store = refusing
try:
    sw.write_sweep(folder + "/full.nc", axes, workers=2, chunk_points=300)
    full = None
except OSError as exc:
    full = str(exc)
sw._store = store
left_after_full = len(multiprocessing.active_children())
original = sw._chunk

def failing(axes, fixed, shape, start, stop, *rest):
    if start >= 900:
        raise InputError(f"block at {start} refused")
    return original(axes, fixed, shape, start, stop, *rest)

sw._chunk = failing                  # inherited by the workers forked below
try:
    sw.write_sweep(folder + "/bad.nc", axes, workers=2, chunk_points=300)
    error = None
except InputError as exc:
    error = str(exc)
print(json.dumps({"one": one["workers"], "two": two["workers"], "same_bytes": bool(same),
                  "identical": identical, "chunks": chunks, "threads_after": threads,
                  "daemonic": daemonic, "full": full, "left_after_full": left_after_full,
                  "error": error, "children_left": len(multiprocessing.active_children())}))
"""


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="workers are forked on Linux")
def test_a_files_blocks_run_on_forked_workers_and_give_the_same_bytes(tmp_path):
    out = subprocess.run([sys.executable, "-c", _FORKED_RUN, str(tmp_path)],
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    got = json.loads(out.stdout.strip().splitlines()[-1])
    assert got["one"] == {"count": 1, "on": "this thread"}
    assert got["two"] == {"count": 2, "on": "forked processes"}     # a progress bar included
    # 7 x 9 x 40 points in blocks of 7 x 40 (the 9 spacings in runs of 7 and 2): 14 blocks,
    # each a chunk of the 16 result fields, validity_flags and valid
    assert got["chunks"] == 14 * 18 and got["same_bytes"] and got["identical"]
    assert got["threads_after"] == 1            # the bar started no monitor thread
    assert got["daemonic"] == {"count": 2, "on": "threads"}
    assert got["full"] == "the disk is full" and got["left_after_full"] == 0
    # the blocks start at 360 k and 360 k + 280: the first refused is raised here, in order
    assert got["error"] == "block at 1000 refused"
    assert got["children_left"] == 0


def test_with_another_thread_running_a_files_blocks_run_on_threads(tmp_path):
    """A fork copies only the calling thread: with another thread in the process, the blocks
    run on threads, and the file is the same."""
    import threading

    stop = threading.Event()
    other = threading.Thread(target=stop.wait, daemon=True)
    other.start()
    try:
        summary = write_sweep(tmp_path / "s.nc", AXES, workers=2, chunk_points=17)
    finally:
        stop.set()
        other.join()
    assert summary["workers"] == {"count": 2, "on": "threads"}
    with xr.open_dataset(tmp_path / "s.nc", engine="h5netcdf") as back:
        assert_same(sweep(AXES, workers=1, chunk_points=17), back.load())


@pytest.mark.parametrize("level", [3, 9])
def test_higher_deflate_levels_write_the_same_values(tmp_path, level):
    """Levels 1-3 deflate with ISA-L, 4-9 with the standard library (ISA-L has no higher
    level; level 9 used to be refused by it)."""
    axes = {"tip_radius": [2e-6, 5e-6, 9e-6], "spacing": [20e-6, 50e-6]}
    write_sweep(tmp_path / "s.nc", axes, {"normal_load": 1.0}, compression_level=level,
                chunk_points=4)
    with h5py.File(tmp_path / "s.nc", "r") as f:
        assert f["friction_coefficient"].compression_opts == level
    with xr.open_dataset(tmp_path / "s.nc", engine="h5netcdf") as back:
        assert_same(sweep(axes, {"normal_load": 1.0}, chunk_points=4), back.load())
    with pytest.raises(InputError, match="compression_level"):
        write_sweep(tmp_path / "t.nc", axes, {"normal_load": 1.0}, compression_level=10)


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="workers are forked on Linux")
def test_forked_workers_end_with_the_process_that_forked_them(tmp_path):
    """Killed with SIGKILL mid-sweep (as the OOM killer or ``kill -9`` would), the sweep's
    process leaves no worker behind holding its memory and its output streams."""
    import signal
    import time

    code = ("import numpy as np, sys; from tactile_friction.sweep import write_sweep; "
            "write_sweep(sys.argv[1], {'tip_radius': np.geomspace(1e-6, 2e-5, 100), "
            "'spacing': np.geomspace(1e-5, 3e-4, 100), 'normal_load': np.linspace(0.5, 2, "
            "2000)}, workers=2)")
    proc = subprocess.Popen([sys.executable, "-c", code, str(tmp_path / "s.nc")])
    children_file = f"/proc/{proc.pid}/task/{proc.pid}/children"
    workers = []
    try:
        deadline = time.monotonic() + 60
        while len(workers) < 2 and time.monotonic() < deadline and proc.poll() is None:
            time.sleep(0.02)
            try:
                with open(children_file) as f:
                    workers = [int(p) for p in f.read().split()]
            except FileNotFoundError:
                pytest.skip("this kernel does not list a process's children in /proc")
        assert len(workers) == 2, "the sweep never forked its two workers"
        time.sleep(0.3)                         # the workers are evaluating blocks
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(10)
        deadline = time.monotonic() + 10
        alive = workers
        while alive and time.monotonic() < deadline:
            time.sleep(0.05)
            alive = [p for p in workers if os.path.exists(f"/proc/{p}")
                     and open(f"/proc/{p}/stat").read().split()[2] != "Z"]
        assert alive == []
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        for p in workers:                       # never leave one behind, even on a failure
            with contextlib.suppress(ProcessLookupError):
                os.kill(p, signal.SIGKILL)
