"""Parameter sweeps of the fingerpad-on-texture chain into an xarray Dataset or a netCDF4 file
(``tactile sweep``).

Every swept input is a dimension (its values the coordinate, SI); the grid is their outer
product. The grid is evaluated in blocks of at most ``chunk_points`` points (whole trailing
dimensions times a run of one dimension, so that each block is one contiguous run of the grid in
C order and one chunk of the netCDF4 file), so that the temporaries of one evaluation stay
bounded (about 0.5 kB per point in a block). Each block is one task. One worker evaluates the
tasks in turn; more run them on ``workers`` threads of this process (numpy releases the GIL in
its ufunc loops), on worker processes forked from it (a file's blocks, by default on Linux:
see :func:`_execution`), or on a scheduler (``"threads"``, ``"processes"``, ``"synchronous"``,
or the address of a ``dask.distributed`` scheduler). The results do not depend on the workers
or the scheduler: each block is evaluated by the same elementwise code, and the Monte Carlo
draws of a block are seeded by the seed and the block's start.

:func:`sweep` returns the grid as an in-memory Dataset (about 150 B per point).
:func:`write_sweep` writes it to a netCDF4/HDF5 file (h5netcdf) as the blocks come in: each
task also casts (``encoding="float32"`` halves the file), shuffles and deflates its block
(:mod:`tactile_friction.hdf5_chunks`), and this process only writes the compressed chunks
(HDF5 direct chunk writes), so that neither the result fields of the whole grid nor their
float64 copies are ever held in memory.

Every result field of :class:`~tactile_friction.models.finger_on_texture.FingerTextureResult`
becomes a variable, with ``valid`` and ``validity_flags``; with ``samples`` > 0 a Monte Carlo
band (median, 5% and 95%) of mu over the population (:mod:`tactile_friction.variability`) is
added per point.
"""

from __future__ import annotations

import contextlib
import dataclasses
import functools
import itertools
import math
import mmap
import os
import signal
import sys
import threading
import warnings
from collections import deque

import numpy as np

from . import __version__
from .bodies.finger import Fingerpad
from .bodies.finger_file import resolve_finger
from .calibration import resolve_model_inputs
from .hdf5_chunks import ChunkEncoder
from .models.finger_on_texture import (
    FingerTextureResult,
    finger_on_texture,
)
from .units import InputError
from .validity import is_valid

__all__ = ["AXIS_LABELS", "ENCODINGS", "SWEEPABLE", "available_workers", "plot_sweep",
           "reuse_freed_memory", "sweep", "sweep_figure", "write_sweep"]

#: inputs that can be swept, with their units ("skin" is categorical)
SWEEPABLE = {"tip_radius": "m", "spacing": "m", "normal_load": "N", "work_of_adhesion": "N/m",
             "shear_strength": "Pa", "loss_fraction": "1", "skin": "", "hydration": "AU"}
_FIELDS = [k for k in FingerTextureResult.units() if k != "validity_flags"]
_UNITS = FingerTextureResult.units()
#: inputs a sweep over a rough surface (``surface``) can vary: the surface replaces the texture
SURFACE_SWEEPABLE = {k: v for k, v in SWEEPABLE.items() if k not in ("tip_radius", "spacing")}
#: floating-point types of the result fields in a written file (``write_sweep(encoding=)``)
ENCODINGS = ("float64", "float32")
_BAND = ("friction_coefficient_p05", "friction_coefficient_median", "friction_coefficient_p95")
#: largest block (an HDF5 chunk stays below its 4 GiB limit)
_MAX_BLOCK = 1 << 27
#: blocks in flight per worker: a finished block waits for the writes of those before it (it
#: holds its encoded chunks, at most ``ChunkEncoder.bound``, about 80 B per point in use), so
#: that workers keep computing while this process writes
_WINDOW = 2
_SCHEDULERS = ("threads", "processes", "synchronous", "single-threaded")


def available_workers() -> int:
    """The cores this process may run on (its CPU affinity), the default number of workers."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:          # not on Linux
        return max(1, os.cpu_count() or 1)


#: glibc's mallopt parameters (malloc.h): the size from which an allocation is mapped on its
#: own, and the free memory at the top of the heap above which it is given back
_M_TRIM_THRESHOLD, _M_TOP_PAD, _M_MMAP_THRESHOLD = -1, -2, -3


def reuse_freed_memory() -> dict:
    """Keep the memory numpy frees in this process for its next arrays: a process-wide
    setting for long runs of large arrays on several threads (``tactile sweep`` makes it).

    By default glibc maps an allocation above its threshold (128 KiB, raised as large blocks
    are freed, up to 32 MiB) fresh from the system and unmaps it when freed, gives freed
    memory at the top of its heap back, and numpy advises huge pages for arrays of 4 MiB and more. A
    sweep's blocks (0.5 kB per point) are then new memory every time, each page faulted in
    and zeroed by the kernel, and Linux serialises the page faults and unmaps of one process
    on its memory-map lock. Two threads evaluating blocks of a 10^7-point sweep spent 1.9-3.0 s
    in the kernel, against 0.4-0.9 s for one, and ran 1.09-1.36x faster than one; with this
    setting 0.5-0.7 s and 1.60-1.66x (docs/performance.md, 2026-12-15).

    Sets glibc's ``M_MMAP_THRESHOLD`` to 64 MiB (32 MiB where glibc refuses more; larger
    blocks are still mapped on their own), ``M_TRIM_THRESHOLD`` to 1 GiB and ``M_TOP_PAD`` to
    64 MiB (``mallopt``), and turns numpy's huge-page advice off (``NUMPY_MADVISE_HUGEPAGE=0``,
    at run time). The settings last as long as the process: its freed memory stays with it,
    so its resident size stays near its peak. Only for a process that is the program's own
    (``tactile`` calls it for ``sweep`` in its own process, not in a caller's, see
    ``cli.main(own_process=)``). Where the C library is not glibc, only numpy's setting is
    made.

    Returns
    -------
    dict
        What was set: ``{"mallopt": bool, "numpy_hugepage": bool or None}`` (all three
        ``mallopt`` settings taken; numpy's huge-page advice before the call, None where
        numpy has no such switch).
    """
    import ctypes

    applied = {"mallopt": False, "numpy_hugepage": None}
    try:
        mallopt = ctypes.CDLL(None).mallopt     # the C library the interpreter runs on
    except (OSError, AttributeError):   # not glibc (musl, macOS, Windows): nothing to set
        mallopt = None
    if mallopt is not None:
        taken = [mallopt(_M_MMAP_THRESHOLD, 64 << 20) == 1
                 or mallopt(_M_MMAP_THRESHOLD, 32 << 20) == 1,
                 mallopt(_M_TRIM_THRESHOLD, 1 << 30) == 1, mallopt(_M_TOP_PAD, 64 << 20) == 1]
        applied["mallopt"] = all(taken)
    core = getattr(np, "_core", None) or getattr(np, "core", None)    # numpy 2, numpy 1
    switch = getattr(getattr(core, "multiarray", None), "_set_madvise_hugepage", None)
    if switch is not None:
        applied["numpy_hugepage"] = bool(switch(False))
    return applied


def _surface_fields():
    from .models.finger_on_surface import FingerSurfaceResult

    units = FingerSurfaceResult.units()
    return [k for k in units if k != "validity_flags"], units


def _inputs(axes, fixed, index_arrays, defaults):
    """Model inputs for flat grid indices, one array per input (others fixed).

    A skin axis gives each state's reading, and its work of adhesion and loss fraction mapped
    from normal skin's (``defaults["state_by_skin"]``, settled with the calibration, as
    ``predict`` does); a hydration axis maps W12 and beta of the skin state by the reading
    (``skin.hydration``). Inputs swept or fixed by the user are never replaced.
    """
    from .skin.hydration import state_properties

    vals = dict(fixed)
    for (name, coord), idx in zip(axes.items(), index_arrays, strict=True):
        vals[name] = idx if name == "skin" else np.asarray(coord)[idx]   # skin: its index
    given = set(axes) | set(fixed)
    w_ref, beta_ref, lipid = defaults["references"]
    h = None
    if "skin" in vals:
        which = vals.pop("skin")
        states = [defaults["state_by_skin"][str(n)] for n in axes["skin"]]

        def per_point(key):         # each state's value, indexed to the grid points
            return np.array([st[key] for st in states])[which]

        if "hydration" not in given:     # each state at its own reading, as predict has it
            for key in ("work_of_adhesion", "loss_fraction", "hydration"):
                if key not in given:
                    vals[key] = per_point(key)
            return vals
        lipid = per_point("lipid_film")
        h = np.asarray(vals["hydration"], dtype=float)
    elif "hydration" in given:
        h = np.asarray(vals["hydration"], dtype=float)
    if h is not None:                    # a swept reading maps the state (predict's rule)
        w, beta = state_properties(h, lipid_film=lipid, work_of_adhesion=w_ref,
                                   loss_fraction=beta_ref)
        if "work_of_adhesion" not in given:
            vals["work_of_adhesion"] = w
        if "loss_fraction" not in given:
            vals["loss_fraction"] = beta
    return vals


def _blocks(shape, chunk_points):
    """The blocks of the grid: (block shape, [(start, stop), ...] flat C-order bounds).

    A block spans the trailing dimensions that fit in ``chunk_points`` whole, a run of at most
    ``chunk_points // (their size)`` of the next dimension, and one index of each leading one:
    a contiguous run of the flattened grid, and one chunk (the block shape) of the file (the
    last run along the split dimension may be shorter, an edge chunk).
    """
    chunk_points = max(1, min(int(chunk_points), _MAX_BLOCK))
    block = [1] * len(shape)
    inner, split = 1, None
    for d in range(len(shape) - 1, -1, -1):
        if inner * shape[d] <= chunk_points:
            block[d] = shape[d]
            inner *= shape[d]
        else:
            block[d], split = max(1, chunk_points // inner), d
            break
    total = math.prod(shape)
    if split is None:
        return tuple(block), [(0, total)]
    outer, n, k = math.prod(shape[:split]), shape[split], block[split]
    bounds = [((o * n + j) * inner, (o * n + min(j + k, n)) * inner)
              for o in range(outer) for j in range(0, n, k)]
    return tuple(block), bounds


@dataclasses.dataclass
class _Task:
    """One block of the sweep: the chain evaluated on it (picklable, for dask and processes)."""

    axes: dict
    fixed: dict
    shape: tuple
    law: object
    finger: Fingerpad
    samples: int
    seed: object
    defaults: dict
    surface: object = None
    encoder: ChunkEncoder | None = None

    def __call__(self, start: int, stop: int, into=None):
        """(start, stop, the block's fields); with an encoder (start, stop, (chunks, layout,
        stats)): the block's HDF5 chunks in one buffer (``into`` where given), name ->
        (offset, length) in it, and (valid points, min and max of their mu)."""
        start, stop, out = _chunk(self.axes, self.fixed, self.shape, start, stop, self.law,
                                  self.finger, self.samples, self.seed, self.defaults,
                                  self.surface)
        valid = is_valid(out["validity_flags"]).astype(np.int8)
        out["valid"] = valid
        if self.encoder is None:
            return start, stop, out
        mu = np.asarray(out["friction_coefficient"])[valid == 1]
        mu = mu[~np.isnan(mu)]
        stats = (int(np.count_nonzero(valid)), float(mu.min()) if mu.size else math.inf,
                 float(mu.max()) if mu.size else -math.inf)
        chunks, layout = self.encoder(out, into)
        return start, stop, (chunks, layout, stats)


def _call(task, start, stop):
    return task(start, stop)


def _in_order(submit, bounds, window):
    """Results of ``submit(start, stop)`` futures in the order of ``bounds``, at most
    ``window`` in flight (bounds the memory held by finished blocks)."""
    pending = deque()
    it = iter(bounds)
    try:
        for s, e in it:
            pending.append(submit(s, e))
            if len(pending) >= window:
                break
        while pending:
            yield pending.popleft().result()
            for s, e in it:
                pending.append(submit(s, e))
                break
    finally:
        for f in pending:
            f.cancel()


def _execution(task, bounds, *, workers, scheduler) -> str:
    """Where the blocks of a sweep run: ``"this thread"``, ``"threads"``, ``"forked processes"``,
    ``"processes"`` (spawned) or ``"distributed"``.

    The blocks of a file (``write_sweep``) run by default on worker processes forked from this
    one (Linux; more than one worker and block): each has its own interpreter lock, which
    threads share. Two threads running the chain on 200,000-point blocks ran 0.55-1.17x as
    fast as one, on the same machine where two processes ran 1.9-2.4x (docs/performance.md,
    2026-12-25): a numpy call on the chain's blocks of 16384 points takes a few microseconds,
    and every one hands the lock over. A fork copies only the calling thread, and a thread
    holding a lock at that moment would leave it held in the copy: with another Python thread
    in this process (a caller's server, say) the blocks run on threads instead, as they do in
    a daemonic process (a ``multiprocessing`` or dask worker), which may not have children.
    """
    if scheduler in ("synchronous", "single-threaded") or (
            scheduler in (None, "threads") and (workers == 1 or len(bounds) == 1)):
        return "this thread"
    import multiprocessing

    if scheduler is None and task.encoder is not None and sys.platform.startswith("linux") \
            and "fork" in multiprocessing.get_all_start_methods() \
            and threading.active_count() == 1 and not multiprocessing.current_process().daemon:
        return "forked processes"
    if scheduler in (None, "threads"):
        return "threads"
    return "processes" if scheduler == "processes" else "distributed"


def _run(task, bounds, *, workers, scheduler, where):
    """Evaluate every block where :func:`_execution` said (``where``); yields (start, stop,
    result) in the order of ``bounds``."""
    import multiprocessing

    if where == "this thread":
        for s, e in bounds:
            yield task(s, e)
        return
    if where == "forked processes":
        yield from _run_forked(task, bounds, workers)
        return
    if where in ("threads", "processes"):
        import concurrent.futures as cf

        if where == "processes":
            pool = cf.ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn"))
        else:
            pool = cf.ThreadPoolExecutor(workers, thread_name_prefix="tactile-sweep")
        with pool:
            yield from _in_order(lambda s, e: pool.submit(task, s, e), bounds,
                                 _WINDOW * workers)
        return
    from dask.distributed import Client

    with Client(scheduler) as client:           # the address of a distributed scheduler
        remote = client.scatter(task, broadcast=True, hash=False)
        threads = max(1, sum(client.nthreads().values()))
        yield from _in_order(lambda s, e: client.submit(_call, remote, s, e, pure=False),
                             bounds, 2 * threads)


#: in a forked worker: its task and the shared slots its blocks' chunks are encoded into
_FORKED: tuple | None = None
#: Linux's prctl option that signals a process when its parent ends (linux/prctl.h)
_PR_SET_PDEATHSIG = 1


def _adopt(task, slots, parent):
    """Initializer of a forked worker: the task and slots (inherited with the fork, never
    pickled); Ctrl-C left to the parent, which stops the pool; and the worker killed when
    the parent ends, however it ends (SIGTERM, SIGKILL, the OOM killer), so that no worker
    outlives it holding its memory and its output streams (``PR_SET_PDEATHSIG``)."""
    import ctypes

    global _FORKED
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    except (OSError, AttributeError):    # pragma: no cover - not glibc: no parent-death signal
        pass
    if os.getppid() != parent:          # the parent ended before the signal was asked for
        os._exit(1)
    _FORKED = (task, slots)


def _forked_block(index, start, stop):
    """In a forked worker: the block [start, stop) evaluated, and its chunks encoded into
    shared slot ``index``; returns (start, stop, (layout, stats))."""
    task, slots = _FORKED
    start, stop, (_, layout, stats) = task(start, stop, into=slots[index])
    return start, stop, (layout, stats)


def _run_forked(task, bounds, workers):
    """The blocks of a file on ``workers`` processes forked from this one (:func:`_execution`).

    Each block in flight has a slot of shared memory (an anonymous shared mapping made before
    the fork): a worker encodes the block's chunks into it and returns their offsets, and
    this process hands them to HDF5 from there, so no chunk is copied or goes through a pipe.
    Block k uses slot k mod the window: :func:`_in_order` submits block k only once block
    k - window has been yielded and the caller has asked for the next one, and the view of
    the slot that was yielded is released then.
    """
    import concurrent.futures as cf
    import gc
    import multiprocessing

    workers = min(workers, len(bounds))
    window = _WINDOW * workers
    slots = [mmap.mmap(-1, task.encoder.bound()) for _ in range(window)]
    order = itertools.count()           # block k of bounds is the k-th submitted and yielded
    try:
        pool = cf.ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("fork"),
                                      initializer=_adopt, initargs=(task, slots, os.getpid()))
        with pool:
            with warnings.catch_warnings():
                # Python 3.12+ warns of a fork in a process with more than one OS thread,
                # native ones (OpenBLAS's pool) included; this process has no other Python
                # thread (_execution), and the workers run numpy ufuncs and deflate only
                warnings.filterwarnings("ignore", r".*multi-threaded.*fork", DeprecationWarning)
                # the objects of this process are out of the workers' garbage collection: a
                # caller's unreachable h5py object is never finalised (its file flushed) there
                gc.freeze()
                try:
                    pool.submit(int).result()       # the workers are forked now, all at once
                finally:
                    gc.unfreeze()
            results = _in_order(lambda s, e: pool.submit(_forked_block, next(order) % window,
                                                         s, e), bounds, window)
            with contextlib.closing(results):
                for k, (start, stop, (layout, stats)) in enumerate(results):
                    view = memoryview(slots[k % window])
                    try:
                        yield start, stop, (view, layout, stats)
                    finally:
                        view.release()
    finally:
        for slot in slots:
            with contextlib.suppress(BufferError):  # a view still held: freed with it
                slot.close()


def _chunk(axes, fixed, shape, start, stop, law, finger, samples, seed, defaults,
           surface=None):
    flat = np.arange(start, stop)
    idx = np.unravel_index(flat, shape)
    v = _inputs(axes, fixed, idx, defaults)
    v = {"loss_fraction": defaults["loss_fraction"],
         "work_of_adhesion": defaults["work_of_adhesion"],
         "hydration": defaults["hydration"], **v}
    tau = v.get("shear_strength")
    common = {"work_of_adhesion": v["work_of_adhesion"], "shear_strength": tau,
              "shear_law": None if tau is not None else law,
              "loss_fraction": v["loss_fraction"], "finger": finger,
              "hydration": v["hydration"],
              "countersurface_modulus": defaults.get("countersurface_modulus")}
    if surface is None:
        # every field is written: computed with the levels, in the cache (fields="all")
        res = finger_on_texture(v["tip_radius"], v["spacing"], v["normal_load"], **common,
                                fields="all")
        fields = _FIELDS
    else:
        from .models.finger_on_surface import finger_on_surface

        res = finger_on_surface(surface, v["normal_load"], **common)
        fields = _surface_fields()[0]
    n = stop - start
    # views: a block's arrays are copied once, where they are stored or encoded
    out = {f: np.broadcast_to(np.asarray(getattr(res, f), dtype=float), (n,))
           for f in fields}
    out["validity_flags"] = np.broadcast_to(res.validity_flags, (n,)).astype(np.int64)
    if samples:
        from .variability import VARIABLE_INPUTS, prediction_band

        # inputs that are swept (or set by the skin state) are not drawn
        swept = set(axes) | set(fixed)
        if "skin" in swept or "hydration" in swept:
            swept.add("work_of_adhesion")       # the W12 spread is that of untreated skin
        varying = tuple(p for p in VARIABLE_INPUTS if p not in swept)
        band = prediction_band(v["tip_radius"], v["spacing"], v["normal_load"], samples=samples,
                               seed=np.random.default_rng([seed, start]) if seed is not None
                               else None, parameters=varying, shear_strength=tau,
                               shear_law=None if tau is not None else law,
                               work_of_adhesion=v["work_of_adhesion"],
                               loss_fraction=v["loss_fraction"],
                               finger=finger, skin=defaults["skin"],
                               hydration=v["hydration"],
                               countersurface_modulus=defaults.get("countersurface_modulus"))
        out["friction_coefficient_p05"] = np.broadcast_to(band.p05, (n,))
        out["friction_coefficient_median"] = np.broadcast_to(band.median, (n,))
        out["friction_coefficient_p95"] = np.broadcast_to(band.p95, (n,))
    return start, stop, out


def _plan(axes, fixed, *, chunk_points, samples, seed, finger, shear_law, calibration, skin,
          surface, workers, scheduler, countersurface_modulus=None):
    """Checked inputs of a sweep: (task, shape, bounds, block shape, coordinates, units,
    attributes, workers)."""
    fixed = dict(fixed or {})
    allowed = SWEEPABLE if surface is None else SURFACE_SWEEPABLE
    unknown = (set(axes) | set(fixed)) - set(allowed)
    if unknown:
        raise InputError(f"cannot sweep {', '.join(sorted(unknown))}"
                         f"{' on a topography' if surface is not None else ''}: expected "
                         f"{', '.join(allowed)}")
    if surface is not None:
        from .models.finger_on_surface import SummitLadder

        if samples:
            raise InputError("samples (a population band) is not available with a topography: "
                             "the band's spreads are those of the regular-texture chain")
        if not isinstance(surface, SummitLadder):
            surface = SummitLadder(surface)
    for need in (("tip_radius", "spacing", "normal_load") if surface is None
                 else ("normal_load",)):
        if need not in axes and need not in fixed:
            raise InputError(f"{need} must be swept or fixed")
    if not axes:
        raise InputError("a sweep needs at least one swept axis (a range START:STOP:COUNT or a "
                         "list a,b); for a single point use predict")
    if chunk_points < 1:
        raise InputError(f"chunk_points = {chunk_points} is out of range: expected >= 1")
    workers = available_workers() if workers is None else workers
    if isinstance(workers, bool) or not isinstance(workers, int | np.integer) or workers < 1:
        raise InputError(f"workers = {workers!r} is out of range: expected an integer >= 1")
    if scheduler is not None and (not isinstance(scheduler, str) or (
            scheduler not in _SCHEDULERS and ":" not in scheduler)):
        raise InputError(f"scheduler = {scheduler!r}: expected {', '.join(_SCHEDULERS)} or "
                         "the address of a distributed scheduler (tcp://host:8786)")
    axes = {k: (np.asarray(v) if k == "skin" else np.asarray(v, dtype=float)) for k, v in
            axes.items()}
    for k, v in axes.items():
        if v.ndim != 1 or v.size == 0:
            raise InputError(f"{k}: a sweep axis needs a non-empty 1-D list of values")
    fp = resolve_finger(finger)
    swept_tau = "shear_strength" in axes or "shear_strength" in fixed
    # a swept or fixed shear strength stands for the constant law (the 1.0 only marks it given)
    settled = resolve_model_inputs(1.0 if swept_tau else None, None if swept_tau else shear_law,
                                   calibration=calibration, skin=skin)
    law = None if swept_tau else settled.shear_law
    provenance = None if settled.calibration is None else settled.calibration.provenance
    skins = [str(s) for s in axes.get("skin", [])]
    from .bodies.condition import skin_condition

    states = {}
    for s in skins:
        st = settled.state_inputs(s)
        states[s] = {**st, "hydration": skin_condition(s).hydration,
                     "lipid_film": skin_condition(s).lipid_film}
    defaults = {"loss_fraction": settled.loss_fraction,
                "work_of_adhesion": settled.work_of_adhesion,
                "hydration": settled.hydration, "state_by_skin": states,
                "references": (*settled.normal_reference(),
                               skin_condition(skin).lipid_film), "skin": skin,
                "countersurface_modulus": _countersurface(countersurface_modulus)}
    shape = tuple(v.size for v in axes.values())
    block, bounds = _blocks(shape, chunk_points)
    task = _Task(axes, fixed, shape, law, fp, samples, seed, defaults, surface)
    units = dict(_UNITS if surface is None else _surface_fields()[1])
    fields = list(_FIELDS if surface is None else _surface_fields()[0])
    # a result field that is a swept input (shear_strength, with a constant law) is the
    # coordinate itself: not written twice
    fields = [f for f in fields if f not in axes]
    names = fields + ["validity_flags"] + (list(_BAND) if samples else []) + ["valid"]
    if surface is None:
        title, model = ("tactile-friction sweep of the fingerpad on a regular texture",
                        "Thesis Ch 3 / Paper C: Eq 3.2-3.9")
        attrs = {}
    else:
        from .models.finger_on_surface import REPRESENTATIVE_PATCH

        title = f"tactile-friction sweep of the fingerpad on the surface {surface.patch.name}"
        model = ("Thesis Ch 3 / Paper C Eq 3.2-3.9 with a summit population (Greenwood and "
                 f"Williamson 1966); {REPRESENTATIVE_PATCH}")
        attrs = {"surface_source": surface.patch.source,
                 "scan_area": float(surface.patch.area)}
    attrs.update({"title": title, "model": model,
                  "version": __version__, "finger": fp.name,
                  "fixed": repr({k: v for k, v in fixed.items()}),
                  "calibration": provenance or "given", "samples": samples,
                  "countersurface_modulus": "rigid"
                  if defaults["countersurface_modulus"] is None
                  else defaults["countersurface_modulus"],
                  "seed": "none" if seed is None else str(seed)})
    return _Plan(task, shape, bounds, block, axes, names, units, attrs, int(workers), scheduler)


def _countersurface(modulus):
    """The countersurface's reduced modulus [Pa] checked once (None or inf: rigid)."""
    if modulus is None or (isinstance(modulus, float) and modulus == math.inf):
        return None
    from .units import as_si

    return float(as_si(modulus, "countersurface_modulus", "Pa"))


@functools.cache
def _progress_bar():
    """tqdm without its monitor thread (which never ends): forked workers need this process
    to have no thread but the calling one."""
    from tqdm import tqdm

    return type("SweepBar", (tqdm,), {"monitor_interval": 0})


@dataclasses.dataclass
class _Plan:
    task: _Task
    shape: tuple
    bounds: list
    block: tuple
    axes: dict
    names: list
    units: dict
    attrs: dict
    workers: int
    scheduler: str | None

    def variable_attrs(self, name):
        if name == "valid":
            return {"units": "1", "description": "1 where no model assumption is violated"}
        return {"units": self.units.get(name, "1")}

    def coordinate_attrs(self, name):
        return {"units": SWEEPABLE[name]} if SWEEPABLE[name] else {}

    def results(self, progress=False, where=None):
        """(start, stop, result) of every block, in order, with an optional progress bar; run
        where :meth:`execution` says (``where``, if it was asked already)."""
        results = _run(self.task, self.bounds, workers=self.workers, scheduler=self.scheduler,
                       where=self.execution() if where is None else where)
        with _progress_bar()(total=len(self.bounds), desc="tactile sweep", unit="chunk",
                             disable=not progress) as bar, contextlib.closing(results):
            for r in results:
                yield r
                bar.update()

    def execution(self) -> str:
        """Where the blocks run (:func:`_execution`)."""
        return _execution(self.task, self.bounds, workers=self.workers,
                          scheduler=self.scheduler)


def sweep(axes: dict, fixed: dict | None = None, *, chunk_points: int = 200_000,
          progress: bool = False, scheduler: str | None = None, workers: int | None = None,
          samples: int = 0, seed=None, finger: Fingerpad | str = "thesis-index",
          shear_law=None, calibration=None, skin: str = "normal", surface=None,
          countersurface_modulus: float | None = None):
    """Evaluate the chain on the outer product of ``axes`` (see the module docstring).

    With ``surface`` (a topography) the rough-surface chain (``models.finger_on_surface``)
    replaces the regular texture: ``tip_radius`` and ``spacing`` are then neither swept nor
    fixed, and the summits of the scan are found once for the whole sweep.

    Parameters
    ----------
    axes : dict
        name -> 1-D values (SI; ``skin`` takes names). Names from :data:`SWEEPABLE`;
        ``tip_radius``, ``spacing`` and ``normal_load`` must each be an axis or in ``fixed``.
    fixed : dict, optional
        name -> scalar for inputs that are not swept.
    chunk_points : int
        Largest number of grid points evaluated at once (a block).
    progress : bool
        Show a progress bar.
    scheduler : str, optional
        A dask scheduler name (``threads``, ``processes``, ``synchronous``) or a distributed
        scheduler address (``tcp://host:8786``); None evaluates in this process.
    workers : int, optional
        Blocks evaluated at once: on threads here (on processes with
        ``scheduler="processes"``; :func:`write_sweep` forks worker processes by default);
        the cores available by default (:func:`available_workers`). The results do not
        depend on it.
    samples : int
        Monte Carlo draws per point for the population band (0: none).
    seed : int, optional
        Seed of the Monte Carlo draws (reproducible sweeps).
    finger : Fingerpad or str
        The fingerpad.
    shear_law : ShearLaw, optional
        Used when ``shear_strength`` is neither swept nor fixed; the calibration otherwise.
    calibration : ModelCalibration, str or os.PathLike, optional
        Calibration applied when no shear strength or law is given (a file from
        ``tactile fit --output``; the default calibration otherwise).
    skin : str
        Skin state whose reading, work of adhesion and loss fraction apply when they are
        neither swept nor fixed (and no ``skin`` axis is given).
    surface : SurfacePatch or SummitLadder, optional
        A measured or generated rough surface instead of the regular texture.
    countersurface_modulus : float, optional
        Reduced modulus E/(1 - nu^2) of the countersurface [Pa], in series with the skin
        (Eq 2.7, as in :func:`tactile_friction.predict`); rigid when None.

    Returns
    -------
    xarray.Dataset
    """
    import xarray as xr

    plan = _plan(axes, fixed, chunk_points=chunk_points, samples=samples, seed=seed,
                 finger=finger, shear_law=shear_law, calibration=calibration, skin=skin,
                 surface=surface, workers=workers, scheduler=scheduler,
                 countersurface_modulus=countersurface_modulus)
    total = math.prod(plan.shape)
    arrays: dict[str, np.ndarray] = {}
    for start, stop, out in plan.results(progress):
        for k in plan.names:
            v = out[k]
            if k not in arrays:
                arrays[k] = np.empty(total, dtype=np.asarray(v).dtype)
            arrays[k][start:stop] = v
    dims = list(plan.axes)
    coords = {k: (k, v, plan.coordinate_attrs(k)) for k, v in plan.axes.items()}
    ds = xr.Dataset({k: (dims, arrays[k].reshape(plan.shape), plan.variable_attrs(k))
                     for k in plan.names}, coords=coords)
    ds.attrs.update(plan.attrs)
    return ds


def write_sweep(path, axes: dict, fixed: dict | None = None, *, encoding: str = "float64",
                attrs: dict | None = None, compression_level: int = 1,
                chunk_points: int = 200_000, progress: bool = False,
                scheduler: str | None = None, workers: int | None = None, samples: int = 0,
                seed=None, finger: Fingerpad | str = "thesis-index", shear_law=None,
                calibration=None, skin: str = "normal", surface=None,
                countersurface_modulus: float | None = None) -> dict:
    """Evaluate the chain on the outer product of ``axes`` into a netCDF4/HDF5 file at ``path``.

    The same grid, variables and attributes as :func:`sweep`, written block by block as the
    blocks are evaluated (see the module docstring): the memory held is that of the blocks in
    flight (two per worker), not of the grid. Each variable is chunked by the block, byte-
    shuffled and deflated (readable by netCDF-C, h5netcdf and h5py); ``validity_flags`` is
    stored as int64 and ``valid`` as int8.

    Parameters
    ----------
    path : str or os.PathLike
        The file written (h5netcdf); the caller moves it into place (``fileio.atomic_path``).
    axes, fixed, chunk_points, progress, scheduler, workers, samples, seed, finger, shear_law,
    calibration, skin, surface, countersurface_modulus
        As for :func:`sweep`.
    encoding : {"float64", "float32"}
        Floating-point type of the result fields in the file (float32 halves it; the model
        is evaluated in float64 either way).
    attrs : dict, optional
        More global attributes (the provenance of a command).
    compression_level : int
        Deflate level, 1 (fastest, the default) to 9.

    Returns
    -------
    dict
        ``points``, ``valid_points``, ``dimensions`` (name -> size), ``friction_coefficient_min``
        and ``friction_coefficient_max`` over the valid points (None without any), the
        global ``attrs`` written, and ``workers``: ``{"count": n, "on": where}``, where the
        blocks ran (``"this thread"``, ``"forked processes"``, ``"threads"``, ``"processes"``
        or ``"distributed"``).

    Notes
    -----
    With the default scheduler and more than one worker, on Linux, the blocks run on worker
    processes forked from this one (threads share one interpreter lock, which the chain's
    many short numpy calls hand over at every call); each worker encodes a block's chunks
    into shared memory and this process stores them from there. Where this process runs other
    Python threads, is itself a daemonic worker, or runs elsewhere than Linux, the blocks run
    on threads. The file's values do not depend on it, nor do its bytes.
    """
    import h5netcdf

    if encoding not in ENCODINGS:
        raise InputError(f"encoding = {encoding!r} is unknown: expected "
                         f"{' or '.join(ENCODINGS)}")
    if not isinstance(compression_level, int) or not 1 <= compression_level <= 9:
        raise InputError(f"compression_level = {compression_level!r} is out of range: expected "
                         "1 to 9")
    plan = _plan(axes, fixed, chunk_points=chunk_points, samples=samples, seed=seed,
                 finger=finger, shear_law=shear_law, calibration=calibration, skin=skin,
                 surface=surface, workers=workers, scheduler=scheduler,
                 countersurface_modulus=countersurface_modulus)
    dtypes = {k: encoding for k in plan.names}
    dtypes.update(validity_flags="int64", valid="int8")
    plan.task.encoder = ChunkEncoder(dtypes, math.prod(plan.block), compression_level)
    dims = tuple(plan.axes)
    valid_points, lo, hi = 0, math.inf, -math.inf
    # an empty placeholder (fileio.atomic_path's temporary) is created afresh, not truncated:
    # ext4 writes a truncated file back on close (auto_da_alloc), 0.3 s a GiB
    afresh = os.path.isfile(path) and os.path.getsize(path) == 0
    where = plan.execution()
    results = plan.results(progress, where)
    with contextlib.closing(results):
        # the workers start (and the first block comes) before the file is opened: a forked
        # worker inherits no open HDF5 file
        first = [next(results)]
        if afresh:
            os.unlink(path)
        with h5netcdf.File(path, "w-" if afresh else "w") as f:
            f.dimensions = dict(zip(dims, plan.shape, strict=True))
            for k, v in plan.axes.items():
                if k == "skin":
                    import h5py

                    var = f.create_variable(k, (k,), dtype=h5py.string_dtype(),
                                            data=np.array([str(x) for x in v], dtype=object))
                else:
                    var = f.create_variable(k, (k,), data=v)
                var.attrs.update(plan.coordinate_attrs(k))
            datasets = {}
            for k in plan.names:
                var = f.create_variable(k, dims, dtype=dtypes[k], chunks=plan.block,
                                        compression="gzip", compression_opts=compression_level,
                                        shuffle=True)
                var.attrs.update(plan.variable_attrs(k))
                datasets[k] = var._h5ds.id          # the h5py dataset: direct chunk writes
            written = {**plan.attrs, **(attrs or {})}
            f.attrs.update(written)
            for start, _, (chunks, layout, stats) in itertools.chain(first, results):
                offset = tuple(int(i) for i in np.unravel_index(start, plan.shape))
                _store(datasets, offset, chunks, layout)
                valid_points += stats[0]
                lo, hi = min(lo, stats[1]), max(hi, stats[2])
    return {"points": math.prod(plan.shape), "valid_points": valid_points,
            "dimensions": dict(zip(dims, plan.shape, strict=True)),
            "friction_coefficient_min": lo if valid_points and math.isfinite(lo) else None,
            "friction_coefficient_max": hi if valid_points and math.isfinite(hi) else None,
            "attrs": written,
            "workers": {"count": {"this thread": 1, "distributed": None}.get(
                where, min(plan.workers, len(plan.bounds))), "on": where}}


def _store(datasets: dict, offset: tuple, chunks, layout: dict) -> None:
    """Write a block's encoded chunks (``layout``: name -> (offset, length) in ``chunks``) at
    the chunk ``offset`` of each h5py dataset (HDF5 direct chunk writes)."""
    with memoryview(chunks) as view:
        for name, (at, length) in layout.items():
            datasets[name].write_direct_chunk(offset, view[at:at + length])


def _geometric(values) -> bool:
    """Whether 1-D values are log-spaced: positive, at least three, a constant ratio and not a
    constant step (the default of :func:`plot_sweep` when it is not told)."""
    v = np.asarray(values)
    if v.dtype.kind not in "fi" or v.size < 3 or not np.all(v > 0):
        return False
    steps = np.diff(v)
    ratios = v[1:] / v[:-1]
    return bool(np.allclose(ratios, ratios[0], rtol=1e-6)
                and not np.allclose(steps, steps[0], rtol=1e-6))


def _edges(centres: np.ndarray, log: bool) -> np.ndarray:
    """Cell edges around the grid values: geometric means on a log axis, arithmetic means
    otherwise, the end cells mirrored (not below zero for values that are not negative)."""
    c = np.log(centres) if log else np.asarray(centres, dtype=float)
    with np.errstate(over="ignore", invalid="ignore"):
        if c.size == 1:
            e = np.array([c[0] - 0.5, c[0] + 0.5])
        else:
            mid = c[:-1] + 0.5 * np.diff(c)
            e = np.concatenate([[c[0] - (mid[0] - c[0])], mid, [c[-1] + (c[-1] - mid[-1])]])
        if log:
            e = np.exp(e)
        elif np.all(c >= 0):        # a load or a length: the axis does not go below zero
            e[0] = max(e[0], 0.0)
    big = np.finfo(float).max       # the end cells of values near the float limit
    return np.clip(np.nan_to_num(e, nan=0.0, posinf=big, neginf=-big), -big, big)


#: how an axis of :func:`sweep_figure` is labelled, by sweep input
AXIS_LABELS = {"tip_radius": "tip radius", "spacing": "spacing", "normal_load": "normal load",
               "work_of_adhesion": "work of adhesion W12", "shear_strength": "shear strength",
               "loss_fraction": "loss fraction beta", "hydration": "hydration",
               "skin": "skin state"}


def sweep_figure(ds, x: str, y: str, *, select: dict | None = None, units: dict | None = None,
                 log=None):
    """The matplotlib Figure of :func:`plot_sweep`: heatmaps of mu and its adhesion /
    deformation split over (x, y), the invalid region hatched.

    Parameters
    ----------
    ds : xarray.Dataset
        The output of :func:`sweep`.
    x, y : str
        The two swept dimensions on the axes.
    select : dict, optional
        Index along every other dimension (the first by default).
    units : dict, optional
        Axis name -> (unit label, the unit's size in SI), e.g. ``{"tip_radius": ("um",
        1e-6)}``: the axis is drawn in that unit (the unit a user typed); SI otherwise.
    log : iterable of str, optional
        The axes drawn on a logarithmic scale (those swept as log-spaced ranges); by default
        the axes whose values have a constant ratio.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from matplotlib.figure import Figure

    for name in (x, y):
        if name not in ds.dims:
            raise InputError(f"{name!r} is not an axis of the sweep: expected one of "
                             f"{', '.join(ds.dims)}")
    if x == y:
        raise InputError(f"the heatmap needs two different axes (got {x!r} twice)")
    units = dict(units or {})
    sel = {d: 0 for d in ds.dims if d not in (x, y)}
    sel.update(select or {})
    sub = ds.isel({k: v for k, v in sel.items() if isinstance(v, int)})

    def axis(name):
        values = sub[name].values
        if values.dtype.kind not in "fi":           # categorical (skin): positions, labels
            pos = np.arange(values.size, dtype=float)
            return pos, _edges(pos, False), False, [str(v) for v in values], ""
        si = ds[name].attrs.get("units", "") or "-"
        label, size = units.get(name, (si, 1.0))
        with np.errstate(over="ignore"):
            shown = values / size
        if not np.all(np.isfinite(shown)):     # beyond floats in the unit typed: SI
            label, shown = si, values
        if not np.all(np.abs(shown) < 1e200):
            raise InputError(f"{name} reaches {np.max(np.abs(shown)):.3g} {label}: too large "
                             "for an axis of a heatmap")
        on_log = (name in log) if log is not None else _geometric(values)
        on_log = bool(on_log and np.all(shown > 0))
        return shown, _edges(shown, on_log), on_log, None, label

    xs, x_edges, x_log, x_ticks, x_unit = axis(x)
    ys, y_edges, y_log, y_ticks, y_unit = axis(y)
    fig = Figure(figsize=(14, 4.2))
    axes = fig.subplots(1, 3, sharey=True)
    for ax, (var, title) in zip(axes, (("friction_coefficient", "mu"),
                                       ("adhesion_friction_coefficient", "adhesion part"),
                                       ("deformation_friction_coefficient", "deformation part")),
                                strict=True):
        z = sub[var].transpose(y, x).values
        ok = sub["valid"].transpose(y, x).values.astype(bool)
        shown = np.where(ok, z, np.nan)
        mesh = ax.pcolormesh(x_edges, y_edges, shown, shading="flat", cmap="viridis")
        if (~ok).any():                 # every invalid cell hatched whole
            ax.pcolor(x_edges, y_edges, np.ma.masked_where(ok, np.ones(ok.shape)),
                      hatch="///", facecolor="none", edgecolor="0.35", linewidth=0.0)
        categorical = x_ticks is not None or y_ticks is not None
        if not categorical and np.isfinite(shown).sum() >= 4 and xs.size > 1 and \
                ys.size > 1 and np.nanmax(shown) > np.nanmin(shown):
            cs = ax.contour(xs, ys, shown, colors="w", linewidths=0.6)
            ax.clabel(cs, fontsize=7)
        fig.colorbar(mesh, ax=ax, label=f"{title} [-]")
        ax.set_title(f"{title} (hatched: outside the validity domain)", fontsize=9)
        if x_log:
            ax.set_xscale("log")
        if x_ticks is not None:
            ax.set_xticks(xs, x_ticks)
        ax.set_xlabel(f"{AXIS_LABELS.get(x, x)}" + (f" [{x_unit}]" if x_unit else ""))
    if y_log:
        axes[0].set_yscale("log")
    if y_ticks is not None:
        axes[0].set_yticks(ys, y_ticks)
    axes[0].set_ylabel(f"{AXIS_LABELS.get(y, y)}" + (f" [{y_unit}]" if y_unit else ""))

    def fixed_value(k):
        v = sub[k].values.item()
        if isinstance(v, str):
            return f"{k} = {v}"
        label, size = units.get(k, (ds[k].attrs.get("units", ""), 1.0))
        return f"{k} = {v / size:.4g}" + (f" {label}" if label and label != "1" else "")

    fixed = ", ".join(fixed_value(k) for k in sel if k in sub.coords)
    fig.suptitle(f"Fingerpad on texture sweep{' at ' + fixed if fixed else ''}", fontsize=10)
    return fig


def plot_sweep(ds, x: str, y: str, *, select: dict | None = None, units: dict | None = None,
               log=None) -> bytes:
    """PNG heatmaps of mu and its adhesion / deformation split over (x, y), invalid hatched
    (:func:`sweep_figure`).

    Parameters
    ----------
    ds : xarray.Dataset
        The output of :func:`sweep`.
    x, y : str
        The two swept dimensions on the axes.
    select : dict, optional
        Index along every other dimension (the first by default).
    units : dict, optional
        Axis name -> (unit label, its size in SI): the unit each axis is drawn in.
    log : iterable of str, optional
        The axes on a logarithmic scale (by default those with a constant ratio).
    """
    import io

    fig = sweep_figure(ds, x, y, select=select, units=units, log=log)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100, bbox_inches="tight",
                metadata={"Software": "tactile-friction"})
    return buf.getvalue()
