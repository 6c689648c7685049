"""Calibration and design commands of ``tactile``: fit, sweep, design, variability."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..friction import SHEAR_LAWS
from ..units import InputError
from ._args import (
    add_calibration,
    add_finger,
    add_format,
    add_skin_state,
    axis_values,
    hydration_of,
    integer,
    quantity,
)
from ._output import (
    check_output,
    emit_json,
    format_quantity,
    provenance,
    provenance_comment,
    stderr,
    write_file,
)

__all__ = ["add_parsers", "run_design", "run_fit", "run_sweep", "run_variability"]

_AXIS_UNITS = {"tip_radius": "m", "spacing": "m", "normal_load": "N", "work_of_adhesion": "N/m",
               "shear_strength": "Pa", "loss_fraction": "", "hydration": "AU"}


def run_fit(args) -> int:
    """``tactile fit``: shear-strength laws fitted and compared by leave-one-out.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments, with ``argv`` (the command line after ``tactile``).
    """
    from ..calibration import (
        calibration_from_fit,
        compare_laws,
        load_fit_data,
        parity_plot,
        thesis_fit_data,
        write_calibration_file,
    )
    if args.data:
        data = load_fit_data(args.data, texture=args.texture, skin=args.skin)
        source = f"user data {args.data}"
    else:
        data = thesis_fit_data(tuple(s.strip() for s in args.thesis_skins.split(",")))
        source = "bundled thesis measurements (Ch 4.2)"
    laws = tuple(s.strip() for s in args.laws.split(",")) if args.laws else tuple(SHEAR_LAWS)
    beta = float(quantity(args.loss_fraction, "--loss-fraction", "", minimum=0.0, maximum=1.0,
                          min_inclusive=True))
    res = compare_laws(data, laws=laws, finger=args.finger,
                       fit_loss_fraction="loss_fraction" in args.also,
                       fit_work_of_adhesion="work_of_adhesion" in args.also, loss_fraction=beta)
    payload = {"laws": [lf.as_json() for lf in res.laws], "best": res.best,
               "data": {"source": source, "points": data.describe()},
               "options": {**res.options, "finger": res.finger}}
    if args.plot:
        write_file(args.plot, parity_plot(res))
        payload["plot"] = str(args.plot)
    if args.output:
        cal = calibration_from_fit(res, law=args.output_law, source=source)
        check_output(args.output)
        write_calibration_file(args.output, cal, provenance=provenance(args.argv))
        payload["output"] = {"path": str(args.output), **cal.as_json()}
    if args.format == "json":
        emit_json(payload, args.argv)
        return 0
    print(f"tactile fit: {len(data)} points from the {source}; finger {res.finger}")
    for lf in res.laws:
        params = ", ".join(f"{k} = {v:.4g} +- {se:.2g}" for k, (v, se) in lf.parameters.items())
        print(f"  {lf.name:<14} {params}")
        print(f"  {'':<14} RMSE {lf.rmse:.3f}; leave-one-out mean |error| "
              f"{lf.loo_mean_abs_relative_error:.1%}" + ("  <- best" if lf.name == res.best
                                                        else ""))
    print("  points (measured -> fitted, best law):")
    best = res.law(res.best)
    for lab, m, p, lo in zip(data.labels, data.friction_coefficient, best.predicted,
                             best.loo_predicted, strict=True):
        print(f"    {lab:<28} {m:.3f} -> {p:.3f} (left out: {lo:.3f})")
    if args.plot:
        print(f"  plot: {args.plot}")
    if args.output:
        print(f"  calibration ({payload['output']['shear_law']}): {args.output} (use: tactile "
              f"predict --calibration {args.output})")
    return 0


def _sweep_axes(args, surface: bool = False) -> tuple[dict, dict]:
    """Swept axes (arrays, skin names) and fixed values of ``tactile sweep``."""
    from ..bodies import skin_condition

    axes, fixed = {}, {}
    for name, unit in _AXIS_UNITS.items():
        text = getattr(args, name)
        if text is None:
            continue
        vals = axis_values(text, "--" + name.replace("_", "-"), unit, args.log)
        if vals.size > 1 or ":" in text:
            axes[name] = vals
        else:
            fixed[name] = float(vals[0])
    skins = [s.strip() for s in (args.skin or "").split(",") if s.strip()]
    if len(skins) > 1:
        axes["skin"] = skins
    for s in skins:
        skin_condition(s)           # an unknown state is refused here, with the flag's values
    if getattr(args, "texture", None):
        from ..bodies import texture_preset

        if surface:
            raise InputError("--texture is a regular texture; a --topography or --sandpaper "
                             "surface has its own summits")
        tex = texture_preset(args.texture)
        for name in ("tip_radius", "spacing"):
            if name not in axes and name not in fixed:
                fixed[name] = float(getattr(tex, name))
    if surface:
        for given in ("tip_radius", "spacing"):
            if given in axes or given in fixed:
                raise InputError(f"--{given.replace('_', '-')} describes a regular texture; "
                                 "a --topography or --sandpaper surface has its own summits")
    for need in (() if surface else ("tip_radius", "spacing")):
        if need not in axes and need not in fixed:
            raise InputError(f"--{need.replace('_', '-')} is required (a value, a list or "
                             "START:STOP:COUNT), or give --topography FILE / --sandpaper GRADE")
    fixed.setdefault("normal_load", 1.0)
    return axes, fixed


#: Largest grid ``tactile sweep`` prints (JSON arrays, a table) without ``--output``.
INLINE_POINTS = 100_000


def _sweep_extras(args, ds, dims) -> list[str]:
    """``--csv`` and ``--plot`` of a sweep (in memory or read back from its file): the files
    written."""
    from ..sweep import plot_sweep

    written = []
    if args.csv:
        write_file(args.csv, provenance_comment(args.argv)
                   + ds.to_dataframe().reset_index().to_csv(index=False))
        written.append(str(args.csv))
    if args.plot and len(dims) >= 2:
        x, y = (args.plot_axes.split(",") if args.plot_axes else (dims[1], dims[0]))
        write_file(args.plot, plot_sweep(ds, x.strip(), y.strip()))
        written.append(str(args.plot))
    elif args.plot:
        print("tactile: note: a heatmap needs two swept axes; no plot written", file=stderr())
    return written


def sweep_points(args) -> int:
    """The number of grid points of a parsed ``tactile sweep`` (before evaluating it).

    Parameters
    ----------
    args : argparse.Namespace
        Parsed ``tactile sweep`` arguments.
    """
    import math

    surface = bool(getattr(args, "topography", None) or getattr(args, "sandpaper", None))
    axes, _ = _sweep_axes(args, surface=surface)
    return math.prod(len(v) for v in axes.values()) if axes else 1


def _sweep_inline(args, axes: dict, fixed: dict, options: dict) -> int:
    """``tactile sweep`` without ``--output``: the grid in memory, printed as JSON arrays
    (``axes``, ``fields``) or as a table for one swept axis; ``--csv`` and ``--plot`` as with a
    file."""
    import math

    from ..sweep import sweep

    points = math.prod(len(v) for v in axes.values()) if axes else 1
    if points > INLINE_POINTS:
        raise InputError(f"the grid has {points} points, more than the {INLINE_POINTS} printed "
                         "without a file: give --output FILE.nc")
    ds = sweep(axes, fixed, **options)
    dims = [d for d in ds.sizes if ds.sizes[d] > 1]
    written = _sweep_extras(args, ds, dims)
    valid = ds["valid"].values.astype(bool)
    mu = ds["friction_coefficient"].values
    payload = {"points": int(ds["valid"].size), "valid_points": int(valid.sum()),
               "dimensions": {k: int(v) for k, v in ds.sizes.items()},
               "axes": {k: ds[k].values.tolist() for k in ds.dims},
               "fields": {k: ds[k].values for k in ds.data_vars},
               "units": {k: ds[k].attrs.get("units", "") for k in ds.variables},
               "fixed": fixed, "written": written,
               "calibration": ds.attrs.get("calibration")}
    if args.format == "json":
        emit_json(payload, args.argv)
        return 0
    print(f"tactile sweep: {payload['points']} points ({payload['valid_points']} valid) over "
          + ", ".join(f"{d} ({n})" for d, n in payload["dimensions"].items()))
    if len(dims) == 1:
        d = dims[0]
        unit = _AXIS_UNITS.get(d, "")
        print(f"  {d:>18}  {'mu':>6}  {'mu_adh':>6}  {'mu_def':>6}  valid")
        adh = ds["adhesion_friction_coefficient"].values.ravel()
        dfm = ds["deformation_friction_coefficient"].values.ravel()
        for v, m, a, f, ok in zip(ds[d].values, mu.ravel(), adh, dfm, valid.ravel(),
                                  strict=True):
            shown = format_quantity(v, unit) if unit not in ("", "1") else str(v)
            print(f"  {shown:>18}  {m:6.3f}  {a:6.3f}  {f:6.3f}  {'yes' if ok else 'no'}")
    elif valid.any():
        print(f"  mu over the valid points: {np.nanmin(mu[valid]):.3f} to "
              f"{np.nanmax(mu[valid]):.3f} (--format json for the grid, --plot for a heatmap)")
    return 0


def run_sweep(args) -> int:
    """``tactile sweep``: the model over a grid, written as netCDF4 (h5netcdf).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments, with ``argv`` (the command line after ``tactile``).
    """
    from ..fileio import atomic_path
    from ..sweep import write_sweep
    from .surface import summits_from_args

    if args.workers is not None and args.workers < 1:
        raise InputError(f"--workers = {args.workers}: expected an integer >= 1 (default: the "
                         "cores available)")
    surface = summits_from_args(args)
    axes, fixed = _sweep_axes(args, surface=surface is not None)
    skins = [s.strip() for s in (args.skin or "").split(",") if s.strip()]
    options = dict(chunk_points=args.chunk_points, progress=args.progress or None,
                   scheduler=args.scheduler, workers=args.workers, samples=args.samples,
                   seed=args.seed, finger=args.finger, calibration=args.calibration,
                   skin=skins[0] if len(skins) == 1 else "normal", surface=surface)
    if args.output is None:
        return _sweep_inline(args, axes, fixed, options)
    out = Path(args.output)
    if out.suffix.lower() == ".zarr":
        raise InputError(f"--output {out}: zarr stores are not written; give a netCDF4 file "
                         "(FILE.nc)")
    check_output(out)
    with atomic_path(out) as tmp:
        summary = write_sweep(tmp, axes, fixed, encoding=args.encoding,
                              attrs=provenance(args.argv), **options)
    written = [str(out)]
    sizes = summary["dimensions"]
    dims = [d for d in sizes if sizes[d] > 1]
    if args.csv or args.plot:
        import xarray as xr

        with xr.open_dataset(out, engine="h5netcdf") as ds:
            written += _sweep_extras(args, ds, dims)
    points, valid = summary["points"], summary["valid_points"]
    payload = {"output": str(out), "points": points, "valid_points": valid,
               "dimensions": sizes, "written": written,
               "calibration": summary["attrs"].get("calibration")}
    if args.format == "json":
        emit_json(payload, args.argv)
        return 0
    print(f"tactile sweep: {points} points ({valid} valid) over "
          f"{', '.join(f'{d} ({n})' for d, n in sizes.items())} -> {', '.join(written)}")
    if summary["friction_coefficient_min"] is not None:
        print(f"  mu over the valid points: {summary['friction_coefficient_min']:.3f} to "
              f"{summary['friction_coefficient_max']:.3f}")
    return 0


def _bounds(text: str, flag: str) -> tuple[float, float]:
    parts = text.split(":")
    if len(parts) != 2:
        raise InputError(f"{flag} = {text!r}: expected MIN:MAX, e.g. 1um:20um")
    return tuple(float(quantity(p, flag, "m")) for p in parts)


def _design_target(args):
    if args.target_range:
        parts = args.target_range.split(":")
        if len(parts) != 2:
            raise InputError(f"--target-range = {args.target_range!r}: expected LOW:HIGH, "
                             "e.g. 0.4:0.5")
        return tuple(float(quantity(p, "--target-range", "")) for p in parts)
    if args.target is not None:
        return float(args.target)
    raise InputError("give --target MU (with --tolerance) or --target-range LOW:HIGH")


def run_design(args) -> int:
    """``tactile design``: textures that give a target coefficient of friction.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments, with ``argv`` (the command line after ``tactile``).
    """
    from ..design import design_textures

    target = _design_target(args)
    normal_load = float(quantity(args.load, "--load", "N"))
    designs = design_textures(
        target, tolerance=args.tolerance, normal_load=normal_load,
        skin=args.skin, tip_radius_range=_bounds(args.tip_radius, "--tip-radius"),
        spacing_range=_bounds(args.spacing, "--spacing"),
        asperity_height_range=_bounds(args.asperity_height, "--asperity-height"),
        grid=args.grid, samples=args.samples, seed=args.seed, top=args.top, finger=args.finger,
        calibration=args.calibration)
    payload = {"designs": [vars(d) for d in designs], "target": target,
               "note": None if designs else "no valid texture within the bounds reaches the "
                                            "target; widen the bounds or the tolerance",
               "inputs": {"normal_load": normal_load, "skin": args.skin, "samples": args.samples,
                          "seed": args.seed}}
    if args.format == "json":
        emit_json(payload, args.argv)
        return 0
    if not designs:                # the job ran: an empty answer (exit 0, conventions page)
        print("tactile design: no valid texture within the bounds reaches the target; widen the "
              "bounds or the tolerance")
        return 0
    lo, hi = target if isinstance(target, tuple) else (target - args.tolerance,
                                                       target + args.tolerance)
    print(f"tactile design: {len(designs)} textures for mu in {lo:.3f}-{hi:.3f} at "
          f"{format_quantity(normal_load, 'N')}, {args.skin} skin (most robust first)")
    print(f"  {'R [um]':>7} {'spacing [um]':>12} {'h/saddle [um]':>13} {'mu':>6} "
          f"{'P(in target)':>12} {'5-95% band':>13} {'cleaned/normal/damp/hydrated':>29} {'adh':>5}")
    for d in designs:
        s = d.by_skin
        print(f"  {d.tip_radius * 1e6:>7.2f} {d.spacing * 1e6:>12.1f} "
              f"{d.asperity_height * 1e6:>6.0f}/{d.saddle_height * 1e6:<6.0f} "
              f"{d.friction_coefficient:>6.3f} {d.probability_in_target:>12.0%} "
              f"{d.band[0]:>6.3f}-{d.band[1]:<6.3f} "
              f"{s['cleaned']:>5.3f}/{s['normal']:.3f}/{s['damp']:.3f}/{s['hydrated']:.3f} "
              f"{d.adhesion_share:>5.0%}")
    return 0


def run_variability(args) -> int:
    """``tactile variability``: the population band and Sobol sensitivity of mu.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments, with ``argv`` (the command line after ``tactile``).
    """
    from ..bodies import skin_condition, texture_preset
    from ..bodies.countersurface import resolve_countersurface
    from ..variability import prediction_band, sensitivity

    r = s = None
    material = None
    if args.texture:
        t = texture_preset(args.texture)
        r, s, material = t.tip_radius, t.spacing, t.material or None
    r = float(quantity(args.tip_radius, "--tip-radius", "m")) if args.tip_radius else r
    s = float(quantity(args.spacing, "--spacing", "m")) if args.spacing else s
    if r is None or s is None:
        raise InputError("give --texture NAME or --tip-radius and --spacing")
    f = float(quantity(args.load, "--load", "N"))
    skin = skin_condition(args.skin).name
    hydration = hydration_of(args)
    cs = resolve_countersurface(args.countersurface, default=material)   # as predict has it
    e_cs = None if np.isinf(cs.reduced_modulus) else cs.reduced_modulus
    band = prediction_band(r, s, f, samples=args.samples, seed=args.seed, skin=skin,
                           finger=args.finger, calibration=args.calibration,
                           hydration=hydration, countersurface_modulus=e_cs)
    payload = {"friction_coefficient_median": band.median, "friction_coefficient_p05": band.p05,
               "friction_coefficient_p95": band.p95, "samples": args.samples,
               "seed": args.seed, "varied": list(band.parameters),
               "inputs": {"tip_radius": r, "spacing": s, "normal_load": f, "skin": args.skin,
                          "hydration": skin_condition(skin, hydration).hydration,
                          "countersurface": cs.name}}
    if args.sensitivity:
        payload["sensitivity"] = sensitivity(r, s, f, base_samples=args.base_samples,
                                             seed=args.seed, skin=skin, hydration=hydration,
                                             countersurface_modulus=e_cs,
                                             finger=args.finger, calibration=args.calibration)
    if args.format == "json":
        emit_json(payload, args.argv)
        return 0
    print(f"tactile variability: R = {r * 1e6:g} um, spacing = {s * 1e6:g} um, F = {f:g} N, "
          f"{args.skin} skin, {args.samples} draws (seed {args.seed})")
    print(f"  mu median {float(band.median):.3f}, 5-95% band {float(band.p05):.3f}-"
          f"{float(band.p95):.3f}")
    if args.sensitivity:
        print("  Sobol indices (SALib), by total effect:")
        for d in payload["sensitivity"]:
            print(f"    {d['parameter']:<18} ST {d['ST']:.3f} +- {d['ST_conf']:.3f}   "
                  f"S1 {d['S1']:.3f}   ({d['source']})")
    return 0


def _add_fit(sub) -> None:
    fi = sub.add_parser(
        "fit", help="calibrate shear-strength laws on measurements (leave-one-out)",
        description="Fit the shear-strength laws (constant, pressure tau0 + alpha p, viscous "
                    "eta v/t) and optionally the loss fraction and a work of adhesion per skin "
                    "state to measured coefficients of friction; compare them by leave-one-out "
                    "cross-validation. DATA defaults to the bundled thesis measurements.")
    fi.add_argument("data", nargs="?", metavar="DATA",
                    help="CSV (texture or tip_radius [um], spacing [um]; normal_load [N]; "
                         "friction_coefficient; skin) or tactile analyze JSON")
    fi.add_argument("--texture", help="texture of every file of analyze JSON")
    fi.add_argument("--skin", default="normal", help="skin state of points without one")
    fi.add_argument("--thesis-skins", default="normal",
                    help="bundled skin states to fit: normal (default) or normal,damp")
    fi.add_argument("--laws", help="comma list of laws (default: all, "
                                   f"{','.join(SHEAR_LAWS)})")
    fi.add_argument("--also", nargs="*", default=[],
                    choices=("loss_fraction", "work_of_adhesion"),
                    help="also fit these (a work of adhesion per skin state)")
    add_finger(fi)
    fi.add_argument("--plot", metavar="FILE.png", help="measured against fitted, per law")
    fi.add_argument("--output", metavar="FILE.json",
                    help="write the calibration (the best law, or --output-law) for "
                         "--calibration in predict, sweep, variability, design and validate")
    fi.add_argument("--output-law", metavar="NAME", help="the law written by --output")
    fi.add_argument("--loss-fraction", default="0.55", metavar="NUMBER",
                    help="beta held fixed in the fit (or its start with --also loss_fraction); "
                         "default 0.55 (Ch 4.2)")
    add_format(fi)
    fi.set_defaults(run=run_fit)


def _add_sweep(sub) -> None:
    sw = sub.add_parser(
        "sweep", help="evaluate the model over a grid -> netCDF4 (xarray, h5netcdf)",
        description="Sweep model inputs over ranges (START:STOP:COUNT), lists (a,b,c) or values; "
                    "write every result field with its validity as a netCDF4 dataset (xarray), "
                    "optionally CSV and a heatmap of mu and its adhesion / deformation split "
                    "with the invalid region hatched.")
    for name in _AXIS_UNITS:
        flags = ["--" + name.replace("_", "-")] + (["--load"] if name == "normal_load" else [])
        sw.add_argument(*flags, dest=name, metavar="RANGE|LIST|VALUE")
    sw.add_argument("--texture", metavar="PRESET",
                    help="a texture preset (R5-L20 ...) for the tip radius and spacing not "
                         "given or swept")
    from .surface import add_surface_source

    add_surface_source(sw)
    sw.add_argument("--skin", help="one state, or a list as a dimension: cleaned,normal,damp,"
                                   "hydrated (each with its reading, beta and W12)")
    sw.add_argument("--log", action="store_true", help="log-space every range")
    sw.add_argument("--output", default=None, metavar="FILE.nc",
                    help="netCDF4/HDF5 file (h5netcdf; chunked, shuffled and deflated); without "
                         "it the grid (at most 100000 points) is printed: a table for one "
                         "axis, JSON arrays with --format json")
    sw.add_argument("--csv", metavar="FILE.csv", help="also write the grid as a CSV table")
    sw.add_argument("--plot", metavar="FILE.png", help="heatmaps over the first two swept axes")
    sw.add_argument("--plot-axes", metavar="X,Y", help="the two axes of the heatmap")
    sw.add_argument("--chunk-points", type=integer("--chunk-points", 1, 10**8), default=200_000,
                    help="grid points evaluated at once (bounds the memory; default 200000)")
    sw.add_argument("--workers", type=integer("--workers", 1, 256), default=None, metavar="N",
                    help="blocks evaluated at once, on threads (processes with --scheduler "
                         "processes); default: the cores available. The results do not depend "
                         "on it")
    sw.add_argument("--scheduler", help="dask: threads, processes, synchronous, or the address "
                                        "of a distributed scheduler (tcp://host:8786)")
    sw.add_argument("--encoding", choices=("float64", "float32"), default="float64",
                    help="floating-point type of the result fields in the file (float32 "
                         "halves it; the model runs in float64 either way)")
    sw.add_argument("--samples", type=integer("--samples", 0, 10_000), default=0,
                    help="Monte Carlo draws per point for a 5-95%% band of mu (default 0)")
    sw.add_argument("--seed", type=integer("--seed", 0, 2**32 - 1), default=None)
    add_finger(sw)
    add_calibration(sw)
    sw.add_argument("--progress", action="store_true")
    add_format(sw)
    sw.set_defaults(run=run_sweep)


def _add_design(sub) -> None:
    de = sub.add_parser(
        "design", help="textures that give a target coefficient of friction",
        description="Search the (tip radius, spacing) plane within manufacturing bounds for valid "
                    "textures whose mu is on target, ranked by the probability of staying on "
                    "target over the population and by their spread over skin states.")
    de.add_argument("--target", type=float, help="wanted coefficient of friction")
    de.add_argument("--tolerance", type=float, default=0.05, help="+- around --target")
    de.add_argument("--target-range", metavar="LOW:HIGH")
    de.add_argument("--load", "--normal-load", dest="load", default="1N")
    de.add_argument("--skin", default="normal")
    de.add_argument("--tip-radius", default="1um:20um", metavar="MIN:MAX")
    de.add_argument("--spacing", default="10um:300um", metavar="MIN:MAX")
    de.add_argument("--asperity-height", default="10um:30um", metavar="MIN:MAX")
    de.add_argument("--grid", type=integer("--grid", 2, 1000), default=60)
    de.add_argument("--samples", type=integer("--samples", 1, 100_000), default=200)
    de.add_argument("--seed", type=integer("--seed", 0, 2**32 - 1), default=0)
    de.add_argument("--top", type=integer("--top", 1, 1000), default=10)
    add_finger(de)
    add_calibration(de)
    add_format(de)
    de.set_defaults(run=run_design)


def _add_variability(sub) -> None:
    va = sub.add_parser("variability", help="population band and Sobol sensitivity of mu",
                        description="Monte Carlo over the spread of skin and finger inputs "
                                    "(data/variability.csv, with sources): median and 5-95%% "
                                    "band of mu; with --sensitivity the Sobol indices (SALib).")
    va.add_argument("--texture")
    va.add_argument("--tip-radius")
    va.add_argument("--spacing")
    va.add_argument("--load", "--normal-load", dest="load", default="1N")
    add_skin_state(va)
    va.add_argument("--countersurface", metavar="MATERIAL",
                    help="countersurface preset (default: the texture's material, else rigid)")
    va.add_argument("--samples", type=integer("--samples", 1, 10**6), default=2000)
    va.add_argument("--seed", type=integer("--seed", 0, 2**32 - 1), default=0)
    va.add_argument("--sensitivity", action="store_true")
    va.add_argument("--base-samples", type=integer("--base-samples", 1, 100_000), default=256)
    add_finger(va)
    add_calibration(va)
    add_format(va)
    va.set_defaults(run=run_variability)


def add_parsers(sub) -> None:
    """Add fit, sweep, design and variability to the ``tactile`` parser.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of the ``tactile`` parser.
    """
    _add_fit(sub)
    _add_sweep(sub)
    _add_design(sub)
    _add_variability(sub)
