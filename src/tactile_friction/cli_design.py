"""Calibration and design commands of ``tactile``: fit, sweep, design, variability."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from .units import InputError, as_si, parse_range

__all__ = ["add_design_parsers"]

_AXIS_UNITS = {"tip_radius": "m", "spacing": "m", "normal_load": "N", "work_of_adhesion": "N/m",
               "shear_strength": "Pa", "loss_fraction": ""}


def _axis(text: str, flag: str, unit: str, log: bool):
    """A range START:STOP:COUNT, a comma list, or a single value."""
    if ":" in text:
        return parse_range(text, flag, unit, log=True if log else None)
    vals = [as_si(v.strip(), flag, unit, min_inclusive=unit in ("", "N/m"))
            for v in text.split(",") if v.strip()]
    if not vals:
        raise InputError(f"{flag} = {text!r} has no values")
    return np.array(vals, dtype=float)


def _cmd_fit(args, argv, emit_json, version):
    from .fileio import write_atomic
    from .fitting import LAWS, compare_laws, load_fit_data, thesis_fit_data

    if args.data:
        data = load_fit_data(args.data, texture=args.texture, skin=args.skin)
        source = f"user data {args.data}"
    else:
        data = thesis_fit_data(tuple(s.strip() for s in args.thesis_skins.split(",")))
        source = "bundled thesis measurements (Ch 4.2)"
    laws = tuple(s.strip() for s in args.laws.split(",")) if args.laws else tuple(LAWS)
    res = compare_laws(data, laws=laws, finger=args.finger,
                       fit_loss_fraction="loss_fraction" in args.also,
                       fit_work_of_adhesion="work_of_adhesion" in args.also)
    payload = {"laws": [lf.as_json() for lf in res.laws], "best": res.best,
               "data": {"source": source, "points": data.describe()},
               "options": {**res.options, "finger": res.finger}}
    if args.plot:
        write_atomic(args.plot, _parity_png(res))
        payload["plot"] = str(args.plot)
    if args.format == "json":
        emit_json(payload, argv)
        return 0
    print(f"tactile fit: {len(data)} points from the {source}; finger {res.finger}")
    for lf in res.laws:
        params = ", ".join(f"{k} = {v:.4g} +- {se:.2g}" for k, (v, se) in lf.parameters.items())
        print(f"  {lf.name:<9} {params}")
        print(f"  {'':<9} RMSE {lf.rmse:.3f}; leave-one-out mean |error| "
              f"{lf.loo_mean_abs_relative_error:.1%}" + ("  <- best" if lf.name == res.best
                                                        else ""))
    print("  points (measured -> fitted, best law):")
    best = res.law(res.best)
    for lab, m, p, lo in zip(data.labels, data.friction_coefficient, best.predicted,
                             best.loo_predicted, strict=True):
        print(f"    {lab:<28} {m:.3f} -> {p:.3f} (left out: {lo:.3f})")
    if args.plot:
        print(f"  plot: {args.plot}")
    return 0


def _parity_png(res) -> bytes:
    import io

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5.5, 5))
    m = res.data.friction_coefficient
    for i, lf in enumerate(res.laws):
        ax.plot(m, lf.predicted, "o", color=f"C{i}", label=f"{lf.name} (RMSE {lf.rmse:.3f})")
        ax.plot(m, lf.loo_predicted, "x", color=f"C{i}",
                label=f"{lf.name} left out ({lf.loo_mean_abs_relative_error:.0%})")
    lim = [0, 1.15 * max(m.max(), max(np.nanmax(lf.predicted) for lf in res.laws))]
    ax.plot(lim, lim, "k:", lw=1)
    ax.set_xlim(lim)
    ax.set_ylim(lim)
    ax.set_xlabel("measured coefficient of friction [-]")
    ax.set_ylabel("model [-]")
    ax.set_title(f"tactile fit: best law '{res.best}' (leave-one-out)")
    ax.legend(fontsize=7)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110, bbox_inches="tight")
    plt.close(fig)
    return buf.getvalue()


def _cmd_sweep(args, argv, emit_json, version):
    from .fileio import write_atomic
    from .sweep import plot_sweep, sweep

    axes, fixed = {}, {}
    for name, unit in _AXIS_UNITS.items():
        text = getattr(args, name)
        if text is None:
            continue
        vals = _axis(text, "--" + name.replace("_", "-"), unit, args.log)
        (axes if vals.size > 1 or ":" in text else fixed)[name] = vals if vals.size > 1 or \
            ":" in text else float(vals[0])
    if args.skin:
        skins = [s.strip() for s in args.skin.split(",") if s.strip()]
        if len(skins) > 1:
            axes["skin"] = skins
        else:
            from .bodies import skin_condition

            if "work_of_adhesion" not in fixed and "work_of_adhesion" not in axes:
                fixed["work_of_adhesion"] = skin_condition(skins[0]).work_of_adhesion
    for need in ("tip_radius", "spacing"):
        if need not in axes and need not in fixed:
            raise InputError(f"--{need.replace('_', '-')} is required (a value, a list or "
                             "START:STOP:COUNT)")
    fixed.setdefault("normal_load", 1.0)
    ds = sweep(axes, fixed, chunk_points=args.chunk_points, progress=args.progress or None,
               scheduler=args.scheduler, samples=args.samples, seed=args.seed,
               finger=args.finger)
    ds.attrs["command"] = "tactile " + " ".join(argv)
    out = Path(args.output)
    enc = {k: {"dtype": "int8"} for k in ("valid",)}
    tmp = out.with_name(f".{out.name}.tmp")
    try:
        ds.to_netcdf(tmp, engine="scipy", encoding=enc)
        tmp.replace(out)
    finally:
        if tmp.exists():
            tmp.unlink()
    written = [str(out)]
    if args.csv:
        write_atomic(args.csv, ds.to_dataframe().reset_index().to_csv(index=False))
        written.append(str(args.csv))
    dims = [d for d in ds.dims if ds.sizes[d] > 1]
    if args.plot and len(dims) >= 2:
        x, y = (args.plot_axes.split(",") if args.plot_axes else (dims[1], dims[0]))
        write_atomic(args.plot, plot_sweep(ds, x.strip(), y.strip()))
        written.append(str(args.plot))
    elif args.plot:
        print("tactile: note: a heatmap needs two swept axes; no plot written", file=sys.stderr)
    points = int(np.prod([ds.sizes[d] for d in ds.dims]))
    valid = int(ds["valid"].sum())
    payload = {"output": str(out), "points": points, "valid_points": valid,
               "dimensions": {d: int(ds.sizes[d]) for d in ds.dims}, "written": written,
               "calibration": ds.attrs.get("calibration")}
    if args.format == "json":
        emit_json(payload, argv)
    else:
        print(f"tactile sweep: {points} points ({valid} valid) over "
              f"{', '.join(f'{d} ({ds.sizes[d]})' for d in ds.dims)} -> {', '.join(written)}")
        mu = ds["friction_coefficient"].where(ds["valid"] == 1)
        if valid:
            print(f"  mu over the valid points: {float(mu.min()):.3f} to {float(mu.max()):.3f}")
    return 0


def _cmd_design(args, argv, emit_json, version):
    from .design import design_textures

    if args.target_range:
        lo, hi = (float(v) for v in args.target_range.split(":"))
        target = (lo, hi)
    elif args.target is not None:
        target = float(args.target)
    else:
        raise InputError("give --target MU (with --tolerance) or --target-range LOW:HIGH")

    def bounds(text, flag):
        parts = text.split(":")
        if len(parts) != 2:
            raise InputError(f"{flag} = {text!r}: expected MIN:MAX, e.g. 1um:20um")
        return tuple(float(as_si(p, flag, "m")) for p in parts)

    designs = design_textures(
        target, tolerance=args.tolerance, normal_load=float(as_si(args.load, "--load", "N")),
        skin=args.skin, tip_radius_range=bounds(args.tip_radius, "--tip-radius"),
        spacing_range=bounds(args.spacing, "--spacing"),
        asperity_height_range=bounds(args.asperity_height, "--asperity-height"),
        grid=args.grid, samples=args.samples, seed=args.seed, top=args.top, finger=args.finger)
    payload = {"designs": [vars(d) for d in designs], "target": target,
               "inputs": {"load": args.load, "skin": args.skin, "samples": args.samples,
                          "seed": args.seed}}
    if args.format == "json":
        emit_json(payload, argv)
        return 0 if designs else 1
    if not designs:
        print("tactile design: no valid texture within the bounds reaches the target; widen the "
              "bounds or the tolerance")
        return 1
    lo, hi = target if isinstance(target, tuple) else (target - args.tolerance,
                                                       target + args.tolerance)
    print(f"tactile design: {len(designs)} textures for mu in {lo:.3f}-{hi:.3f} at "
          f"{args.load}, {args.skin} skin (most robust first)")
    print(f"  {'R [um]':>7} {'spacing [um]':>12} {'h/saddle [um]':>13} {'mu':>6} "
          f"{'P(in target)':>12} {'5-95% band':>13} {'cleaned/normal/hydrated':>24} {'adh':>5}")
    for d in designs:
        s = d.by_skin
        print(f"  {d.tip_radius * 1e6:>7.2f} {d.spacing * 1e6:>12.1f} "
              f"{d.asperity_height * 1e6:>6.0f}/{d.saddle_height * 1e6:<6.0f} "
              f"{d.friction_coefficient:>6.3f} {d.probability_in_target:>12.0%} "
              f"{d.band[0]:>6.3f}-{d.band[1]:<6.3f} "
              f"{s['cleaned']:>7.3f}/{s['normal']:.3f}/{s['hydrated']:.3f} "
              f"{d.adhesion_share:>5.0%}")
    return 0


def _cmd_variability(args, argv, emit_json, version):
    from .bodies import skin_condition, texture_preset
    from .variability import prediction_band, sensitivity

    r = s = None
    if args.texture:
        t = texture_preset(args.texture)
        r, s = t.tip_radius, t.spacing
    r = float(as_si(args.tip_radius, "--tip-radius", "m")) if args.tip_radius else r
    s = float(as_si(args.spacing, "--spacing", "m")) if args.spacing else s
    if r is None or s is None:
        raise InputError("give --texture NAME or --tip-radius and --spacing")
    f = float(as_si(args.load, "--load", "N"))
    w = skin_condition(args.skin).work_of_adhesion
    band = prediction_band(r, s, f, samples=args.samples, seed=args.seed, work_of_adhesion=w,
                           finger=args.finger)
    payload = {"friction_coefficient_median": float(band.median),
               "friction_coefficient_p05": float(band.p05),
               "friction_coefficient_p95": float(band.p95), "samples": args.samples,
               "seed": args.seed, "varied": list(band.parameters),
               "inputs": {"tip_radius": r, "spacing": s, "normal_load": f, "skin": args.skin}}
    if args.sensitivity:
        payload["sensitivity"] = sensitivity(r, s, f, base_samples=args.base_samples,
                                             seed=args.seed, work_of_adhesion=w,
                                             finger=args.finger)
    if args.format == "json":
        emit_json(payload, argv)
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


def add_design_parsers(sub, add_format):
    """Add fit, sweep, design and variability to the ``tactile`` parser."""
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
    fi.add_argument("--laws", help="comma list (default: constant,pressure,viscous)")
    fi.add_argument("--also", nargs="*", default=[],
                    choices=("loss_fraction", "work_of_adhesion"),
                    help="also fit these (a work of adhesion per skin state)")
    fi.add_argument("--finger", default="thesis-index")
    fi.add_argument("--plot", metavar="FILE.png", help="measured against fitted, per law")
    add_format(fi)
    fi.set_defaults(func=_cmd_fit, needs_emit=True)

    sw = sub.add_parser(
        "sweep", help="evaluate the model over a grid -> netCDF (xarray)",
        description="Sweep model inputs over ranges (START:STOP:COUNT), lists (a,b,c) or values; "
                    "write every result field with its validity as a netCDF dataset (xarray), "
                    "optionally CSV and a heatmap of mu and its adhesion / deformation split "
                    "with the invalid region hatched.")
    for name in _AXIS_UNITS:
        sw.add_argument("--" + name.replace("_", "-"), metavar="RANGE|LIST|VALUE")
    sw.add_argument("--load", dest="normal_load", metavar="RANGE|LIST|VALUE",
                    help="alias of --normal-load")
    sw.add_argument("--skin", help="one state, or a list as a dimension: cleaned,normal,hydrated")
    sw.add_argument("--log", action="store_true", help="log-space every range")
    sw.add_argument("--output", default="sweep.nc", metavar="FILE.nc")
    sw.add_argument("--csv", metavar="FILE.csv", help="also write the grid as a CSV table")
    sw.add_argument("--plot", metavar="FILE.png", help="heatmaps over the first two swept axes")
    sw.add_argument("--plot-axes", metavar="X,Y", help="the two axes of the heatmap")
    sw.add_argument("--chunk-points", type=int, default=200_000,
                    help="grid points evaluated at once (bounds the memory; default 200000)")
    sw.add_argument("--scheduler", help="dask: threads, processes, synchronous, or the address "
                                        "of a distributed scheduler (tcp://host:8786)")
    sw.add_argument("--samples", type=int, default=0,
                    help="Monte Carlo draws per point for a 5-95%% band of mu (default 0)")
    sw.add_argument("--seed", type=int, default=None)
    sw.add_argument("--finger", default="thesis-index")
    sw.add_argument("--progress", action="store_true")
    add_format(sw)
    sw.set_defaults(func=_cmd_sweep, needs_emit=True)

    de = sub.add_parser(
        "design", help="textures that give a target coefficient of friction",
        description="Search the (tip radius, spacing) plane within manufacturing bounds for valid "
                    "textures whose mu is on target, ranked by the probability of staying on "
                    "target over the population and by their spread over skin states.")
    de.add_argument("--target", type=float, help="wanted coefficient of friction")
    de.add_argument("--tolerance", type=float, default=0.05, help="+- around --target")
    de.add_argument("--target-range", metavar="LOW:HIGH")
    de.add_argument("--load", default="1N")
    de.add_argument("--skin", default="normal")
    de.add_argument("--tip-radius", default="1um:20um", metavar="MIN:MAX")
    de.add_argument("--spacing", default="10um:300um", metavar="MIN:MAX")
    de.add_argument("--asperity-height", default="10um:30um", metavar="MIN:MAX")
    de.add_argument("--grid", type=int, default=60)
    de.add_argument("--samples", type=int, default=200)
    de.add_argument("--seed", type=int, default=0)
    de.add_argument("--top", type=int, default=10)
    de.add_argument("--finger", default="thesis-index")
    add_format(de)
    de.set_defaults(func=_cmd_design, needs_emit=True)

    va = sub.add_parser("variability", help="population band and Sobol sensitivity of mu",
                        description="Monte Carlo over the spread of skin and finger inputs "
                                    "(data/variability.csv, with sources): median and 5-95%% "
                                    "band of mu; with --sensitivity the Sobol indices (SALib).")
    va.add_argument("--texture")
    va.add_argument("--tip-radius")
    va.add_argument("--spacing")
    va.add_argument("--load", default="1N")
    va.add_argument("--skin", default="normal")
    va.add_argument("--samples", type=int, default=2000)
    va.add_argument("--seed", type=int, default=0)
    va.add_argument("--sensitivity", action="store_true")
    va.add_argument("--base-samples", type=int, default=256)
    va.add_argument("--finger", default="thesis-index")
    add_format(va)
    va.set_defaults(func=_cmd_variability, needs_emit=True)
