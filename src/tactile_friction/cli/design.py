"""Calibration and design commands of ``tactile``: fit, sweep, design, variability."""

from __future__ import annotations

import argparse
import re
import textwrap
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
    stdout,
    write_file,
)

__all__ = ["add_parsers", "axis_display", "ill_determined", "run_design", "run_fit",
           "run_sweep", "run_variability", "sweep_plot_options", "sweep_points"]

_AXIS_UNITS = {"tip_radius": "m", "spacing": "m", "normal_load": "N", "work_of_adhesion": "N/m",
               "shear_strength": "Pa", "loss_fraction": "", "hydration": "AU"}

_SKIN_NAMES = "cleaned, normal, damp or hydrated"


def _say(text: str = "") -> None:
    """One line of a command's table output (this thread's stream, as JSON is)."""
    stdout().write(text + "\n")


def _described(text: str) -> str:
    """A description wrapped to 79 columns, paragraph by paragraph (the subcommands use
    ``RawDescriptionHelpFormatter`` so that the examples of their epilog keep their lines)."""
    return "\n\n".join(textwrap.fill(" ".join(p.split()), 79) for p in text.split("\n\n"))


def _examples(*lines: str) -> str:
    return "Examples:\n" + "\n".join(f"  {line}" for line in lines)


# -- fit -------------------------------------------------------------------------------------

_PREFIXES = {-12: "p", -9: "n", -6: "u", -3: "m", 0: "", 3: "k", 6: "M", 9: "G"}
#: units that take an SI prefix in the fit's table (others are printed as they are)
_PREFIXED = ("Pa", "m", "N", "N/m", "Pa*s", "m/s")


def _scale(value: float, unit: str) -> tuple[float, str]:
    """The SI prefix for ``value`` in ``unit``: (factor, prefixed unit)."""
    if unit not in _PREFIXED or not np.isfinite(value) or value == 0:
        return 1.0, unit
    lo, hi = {"m": (-9, 0), "Pa": (0, 9)}.get(unit, (-12, 9))
    exp = int(np.clip(3 * np.floor(np.log10(abs(value)) / 3), lo, hi))
    return 10.0 ** exp, _PREFIXES[exp] + unit


def _value_and_error(value: float, se: float | None, unit: str) -> tuple[str, str]:
    """A fitted value and its standard error in one prefixed unit (``1.854 MPa``,
    ``0.29 MPa``); a plain number for a dimensionless parameter."""
    plain = unit in ("", "1")
    size = max(abs(value), abs(se)) if se is not None and np.isfinite(se) else value
    factor, shown = _scale(size, "" if plain else unit)
    tail = "" if plain else f" {shown}"
    shown_value = value / factor
    v = f"{0.0 if abs(shown_value) < 1e-4 else shown_value:.4g}{tail}"   # 1e-22: at zero
    e = ("n/a" if se is None or not np.isfinite(se)
         else f"{float(f'{se / factor:.2g}'):g}{tail}")     # two digits, no exponent
    return v, e


def ill_determined(value: float, standard_error: float | None) -> str | None:
    """Why a fitted parameter is ill-determined, or None when the data determine it: its
    standard error is at least its magnitude, or the fit has none (a singular or infinite
    covariance).

    Parameters
    ----------
    value : float
        The fitted value.
    standard_error : float or None
        Its standard error (None or NaN: not available).
    """
    if standard_error is None or not np.isfinite(standard_error):
        return ("no standard error: the fit's covariance is singular or infinite, so the data "
                "do not determine it")
    if standard_error >= abs(value):
        return "its standard error is at least its magnitude (SE >= |value|)"
    return None


def _law_json(lf) -> dict:
    """A law's fit as JSON: every parameter with its value, standard error, unit and whether
    the data determine it."""
    out = lf.as_json()
    flagged = []
    for name, entry in out["parameters"].items():
        value, se = lf.parameters[name]
        reason = ill_determined(value, se)
        entry["unit"] = lf.units.get(name, "1")
        entry["ill_determined"] = reason is not None
        entry["ill_determined_reason"] = reason
        if reason is not None:
            flagged.append(name)
    out["ill_determined"] = flagged
    out["fitted_parameters"] = len(lf.parameters)
    return out


def _fit_notes(res, flagged: dict) -> list[str]:
    """What the ill-determined parameters mean for the choice of law, in words."""
    notes = []
    best = res.law(res.best)
    if flagged.get(best.name):
        names = ", ".join(flagged[best.name])
        many = len(flagged[best.name]) > 1
        text = (f"the best law, {best.name}, has {'' if many else 'an '}ill-determined "
                f"parameter{'s' if many else ''} ({names}): the data do not pin "
                f"{'them' if many else 'it'} down, so {'their values' if many else 'its value'}"
                ", and predictions that lean on " + ("them" if many else "it")
                + ", are not to be trusted")
        zero = [k for k in flagged[best.name] if np.isfinite(best.parameters[k][1])]
        if zero:
            text += (f"; {', '.join(zero)} {'are' if len(zero) > 1 else 'is'} consistent with "
                     "zero (|value| <= the standard error)")
        simpler = sorted((lf for lf in res.laws if len(lf.parameters) < len(best.parameters)
                          and not flagged.get(lf.name)
                          and np.isfinite(lf.loo_mean_abs_relative_error)),
                         key=lambda lf: lf.loo_mean_abs_relative_error)
        e_best = best.loo_mean_abs_relative_error
        if simpler and simpler[0].loo_mean_abs_relative_error <= 1.5 * e_best + 0.01:
            s = simpler[0]
            text += (f"; a simpler law, {s.name} ({len(s.parameters)} fitted parameter"
                     f"{'s' if len(s.parameters) > 1 else ''}, leave-one-out mean |error| "
                     f"{s.loo_mean_abs_relative_error:.1%} against {e_best:.1%}), describes the "
                     f"data nearly as well with every parameter determined: prefer it "
                     f"(--output-law {s.name}) unless the extra parameter is needed")
        elif simpler:
            s = simpler[0]
            text += (f"; no simpler law fitted here does as well ({s.name}: leave-one-out mean "
                     f"|error| {s.loo_mean_abs_relative_error:.1%} against {e_best:.1%}): add "
                     f"points that vary what {'they govern' if many else 'it governs'} "
                     "(loads, textures, skin states)")
        else:
            text += ("; fit a simpler law (--laws), fewer parameters (without --also), or add "
                     f"points that vary what {'they govern' if many else 'it governs'} "
                     "(loads, textures, skin states)")
        notes.append(text)
    others = [k for k in flagged if flagged[k] and k != best.name]
    if others:
        notes.append("ill-determined parameters (SE >= |value|, or no SE) in "
                     + ", ".join(f"{k} ({', '.join(flagged[k])})" for k in others)
                     + ": the data do not pin them down")
    return notes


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
        skins = tuple(s.strip() for s in args.thesis_skins.split(","))
        unknown = [s for s in skins if s not in ("normal", "damp")]
        if unknown:
            raise InputError(f"--thesis-skins = {args.thesis_skins!r}: {', '.join(map(repr, unknown))}"
                             " has no bundled measurements (expected normal, damp or "
                             "normal,damp)")
        data = thesis_fit_data(skins)
        source = "bundled thesis measurements (Ch 4.2)"
    laws = tuple(s.strip() for s in args.laws.split(",")) if args.laws else tuple(SHEAR_LAWS)
    if args.output_law is not None and (args.output is None or args.output_law not in laws):
        raise InputError(f"--output-law {args.output_law} " + (
            "needs --output FILE.json (it names the law written there)" if args.output is None
            else f"is not one of the laws fitted ({', '.join(laws)})"))
    beta = float(quantity(args.loss_fraction, "--loss-fraction", "", minimum=0.0, maximum=1.0,
                          min_inclusive=True))
    res = compare_laws(data, laws=laws, finger=args.finger,
                       fit_loss_fraction="loss_fraction" in args.also,
                       fit_work_of_adhesion="work_of_adhesion" in args.also, loss_fraction=beta)
    law_json = [_law_json(lf) for lf in res.laws]
    flagged = {d["name"]: d["ill_determined"] for d in law_json}
    notes = _fit_notes(res, flagged)
    warnings = [f"laws[{d['name']}].parameters.{k}.standard_error is null: "
                f"{p['ill_determined_reason']}"
                for d in law_json for k, p in d["parameters"].items()
                if p["standard_error"] is None or not np.isfinite(p["standard_error"])]
    payload = {"laws": law_json, "best": res.best,
               "best_ill_determined": flagged.get(res.best, []), "notes": notes,
               "warnings": warnings,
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
    _say(f"tactile fit: {len(data)} points from the {source}; finger {res.finger}")
    _say(f"  {'law / parameter':<30} {'value':>13} {'std. error':>12}")
    for lf in res.laws:
        _say(f"  {lf.name:<30} RMSE {lf.rmse:.3f}; leave-one-out mean |error| "
             f"{lf.loo_mean_abs_relative_error:.1%}" + ("  <- best" if lf.name == res.best
                                                        else ""))
        for k, (v, se) in lf.parameters.items():
            unit = lf.units.get(k, "1")
            shown, err = _value_and_error(v, se, unit)
            mark = "  ill-determined" if k in flagged[lf.name] else ""
            plain = "  (plain number)" if unit in ("", "1") else ""
            _say(f"    {k:<28} {shown:>13} {err:>12}{plain}{mark}")
    if any(flagged.values()):
        _say(textwrap.fill("ill-determined: standard error >= |value|, or none (a singular "
                           "covariance): the data do not pin the parameter down", 96,
                           initial_indent="  ", subsequent_indent="    "))
    for n in notes:
        _say(textwrap.fill(n, 96, initial_indent="  note: ", subsequent_indent="        "))
    _say("  points (measured -> fitted, best law):")
    best = res.law(res.best)
    for lab, m, p, lo in zip(data.labels, data.friction_coefficient, best.predicted,
                             best.loo_predicted, strict=True):
        _say(f"    {lab:<28} {m:.3f} -> {p:.3f} (left out: {lo:.3f})")
    if args.plot:
        _say(f"  plot: {args.plot}")
    if args.output:
        _say(f"  calibration ({payload['output']['shear_law']}): {args.output} (use: tactile "
             f"predict --calibration {args.output})")
    return 0


# -- sweep -----------------------------------------------------------------------------------

_NUMBER = re.compile(r"\s*[+\-\u2212]?(\d+\.?\d*|\.\d+)([eE][+\-\u2212]?\d+)?")


def _flag_of(name: str) -> str:
    return "--" + name.replace("_", "-")


def axis_display(text: str, flag: str, unit: str) -> tuple[str, float]:
    """The unit a sweep axis is shown in: the one the user typed on its first value (START of
    a range, the first element of a list), with its size in SI (``"1um:20um:40"`` ->
    ``("um", 1e-6)``, ``"100mN:2N:5"`` -> ``("mN", 1e-3)``); the SI unit for a plain number.

    Parameters
    ----------
    text : str
        The option's text.
    flag : str
        The option, for messages.
    unit : str
        The axis's SI unit (``""`` for a plain number).
    """
    first = re.split(r"[:,]", text, maxsplit=1)[0]
    m = _NUMBER.match(first)
    typed = first[m.end():].strip() if m else ""
    if not typed:
        return (unit or "-"), 1.0
    return typed, float(quantity("1 " + typed, flag, unit, min_inclusive=True))


def _is_log(text: str, log_flag: bool) -> bool:
    """Whether an axis's text is a log-spaced range (``:log``, or ``--log`` without ``:lin``)."""
    parts = [p.strip() for p in text.split(":")]
    if len(parts) < 2:
        return False
    if len(parts) == 4 and parts[3] in ("lin", "log"):
        return parts[3] == "log"
    return bool(log_flag)


def sweep_plot_options(args) -> dict:
    """The heatmap's axis units and scales for a parsed ``tactile sweep``: ``units`` (axis ->
    (unit typed, its size in SI)) and ``log`` (the axes that are log-spaced ranges).

    Parameters
    ----------
    args : argparse.Namespace
        Parsed ``tactile sweep`` arguments.
    """
    units, log = {}, set()
    for name, unit in _AXIS_UNITS.items():
        text = getattr(args, name, None)
        if text is None:
            continue
        units[name] = axis_display(text, _flag_of(name), unit)
        if _is_log(text, args.log):
            log.add(name)
    return {"units": units, "log": log}


def _sweep_axes(args, surface: bool = False) -> tuple[dict, dict]:
    """Swept axes (arrays, skin names) and fixed values of ``tactile sweep``."""
    from ..bodies import skin_condition

    axes, fixed = {}, {}
    for name, unit in _AXIS_UNITS.items():
        text = getattr(args, name)
        if text is None:
            continue
        vals = axis_values(text, _flag_of(name), unit, args.log)
        if name == "loss_fraction" and not np.all((vals >= 0) & (vals <= 1)):
            raise InputError(f"--loss-fraction = {text!r} is out of range: expected plain "
                             "numbers from 0 to 1")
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
                raise InputError(f"{_flag_of(given)} describes a regular texture; "
                                 "a --topography or --sandpaper surface has its own summits")
    for need in (() if surface else ("tip_radius", "spacing")):
        if need not in axes and need not in fixed:
            raise InputError(f"{_flag_of(need)} is required (a value, a list or "
                             "START:STOP:COUNT), or give --texture PRESET, --topography FILE "
                             "or --sandpaper GRADE")
    fixed.setdefault("normal_load", 1.0)
    return axes, fixed


#: Largest grid ``tactile sweep`` prints (JSON arrays) without ``--output``.
INLINE_POINTS = 100_000
#: Largest grid printed as a table, one row per point.
TABLE_POINTS = 400


def _plot_axes(args, dims) -> tuple[str, str]:
    """The heatmap's (x, y): ``--plot-axes``, else the second swept axis across and the first
    up; names are checked against the swept axes."""
    if not args.plot_axes:
        return dims[1], dims[0]
    names = [s.strip().replace("-", "_") for s in args.plot_axes.split(",")]
    if len(names) != 2 or names[0] == names[1] or any(n not in dims for n in names):
        raise InputError(f"--plot-axes = {args.plot_axes!r}: expected two different swept "
                         f"axes X,Y out of {', '.join(dims)}")
    return names[0], names[1]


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
        x, y = _plot_axes(args, dims)
        write_file(args.plot, plot_sweep(ds, x, y, **sweep_plot_options(args)))
        written.append(str(args.plot))
    elif args.plot:
        stderr().write("tactile: note: a heatmap needs two swept axes; no plot written\n")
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


def _shown(value, unit: str) -> str:
    if isinstance(value, str) or unit in ("", "1"):
        return f"{value:.4g}" if isinstance(value, float) else str(value)
    return format_quantity(value, unit)


def _sweep_table(ds, dims: list[str]) -> None:
    """The grid as a table, one row per point (C order: the last axis runs fastest)."""
    import itertools

    cols = [f"{d:>17}" for d in dims]
    _say("  " + " ".join(cols) + f"  {'mu':>6}  {'mu_adh':>6}  {'mu_def':>6}  valid")
    sub = ds.isel({d: 0 for d in ds.sizes if d not in dims}).transpose(*dims)
    fields = [sub[k].values for k in ("friction_coefficient", "adhesion_friction_coefficient",
                                      "deformation_friction_coefficient")]
    valid = sub["valid"].values.astype(bool)
    coords = [sub[d].values for d in dims]
    for idx in itertools.product(*(range(len(c)) for c in coords)):
        cells = " ".join(f"{_shown(c[i].item(), _AXIS_UNITS.get(d, '')):>17}"
                         for c, i, d in zip(coords, idx, dims, strict=True))
        m, a, f = (float(x[idx]) for x in fields)
        _say(f"  {cells}  {m:6.3f}  {a:6.3f}  {f:6.3f}  {'yes' if valid[idx] else 'no'}")


def _sweep_inline(args, axes: dict, fixed: dict, options: dict) -> int:
    """``tactile sweep`` without ``--output``: the grid in memory, printed as JSON arrays
    (``axes``, ``fields``) or as a table (one row per grid point, up to :data:`TABLE_POINTS`);
    ``--csv`` and ``--plot`` as with a file."""
    import math

    from ..sweep import sweep

    points = math.prod(len(v) for v in axes.values()) if axes else 1
    if points > INLINE_POINTS:
        raise InputError(f"the grid has {points} points, more than the {INLINE_POINTS} printed "
                         "without a file: give --output FILE.nc")
    ds = sweep(axes, fixed, **options)
    dims = [d for d in ds.sizes if ds.sizes[d] > 1]
    if args.plot and len(dims) >= 2:
        _plot_axes(args, dims)          # checked before any file is written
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
    _say(f"tactile sweep: {payload['points']} points ({payload['valid_points']} valid) over "
         + ", ".join(f"{d} ({n})" for d, n in payload["dimensions"].items()))
    if dims and payload["points"] <= TABLE_POINTS:
        _sweep_table(ds, dims)
    elif valid.any():
        _say(f"  mu over the valid points: {np.nanmin(mu[valid]):.3f} to "
             f"{np.nanmax(mu[valid]):.3f} (--format json for the grid, --csv FILE for a "
             "table, --plot FILE for a heatmap)")
    for path in written:
        _say(f"  written: {path}")
    return 0


def _sweep_countersurface(args):
    """The reduced modulus [Pa] of the sweep's countersurface (None: rigid): ``--countersurface``,
    else the ``--texture`` preset's material (as ``predict`` takes it), else rigid."""
    from ..bodies import texture_preset
    from ..bodies.countersurface import resolve_countersurface

    material = getattr(args, "texture", None) and texture_preset(args.texture).material
    cs = resolve_countersurface(args.countersurface, default=material or None)
    return None if cs.reduced_modulus == float("inf") else float(cs.reduced_modulus)


def run_sweep(args) -> int:
    """``tactile sweep``: the model over a grid, written as netCDF4 (h5netcdf).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments, with ``argv`` (the command line after ``tactile``).
    """
    from ..fileio import atomic_path
    from ..sweep import reuse_freed_memory, write_sweep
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
                   skin=skins[0] if len(skins) == 1 else "normal", surface=surface,
                   countersurface_modulus=_sweep_countersurface(args))
    dims = [k for k, v in axes.items() if len(v) > 1]
    if args.plot and len(dims) >= 2:
        _plot_axes(args, dims)          # a bad --plot-axes is refused before the sweep runs
    if getattr(args, "own_process", False):
        reuse_freed_memory()    # the process is the command's: its blocks reuse freed memory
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
               "calibration": summary["attrs"].get("calibration"),
               "workers": summary["workers"]}
    if args.format == "json":
        emit_json(payload, args.argv)
        return 0
    workers = summary["workers"]
    where = {"this thread": "this thread", "distributed": "a dask distributed cluster"}.get(
        workers["on"], f"{workers['count']} {workers['on']}")
    _say(f"tactile sweep: {points} points ({valid} valid) over "
         f"{', '.join(f'{d} ({n})' for d, n in sizes.items())} -> {', '.join(written)} "
         f"(on {where})")
    if summary["friction_coefficient_min"] is not None:
        _say(f"  mu over the valid points: {summary['friction_coefficient_min']:.3f} to "
             f"{summary['friction_coefficient_max']:.3f}")
    return 0


# -- design ----------------------------------------------------------------------------------

_DESIGN_LABELS = {"tip_radius": "tip radius", "spacing": "spacing",
                  "asperity_height": "asperity height"}
_DESIGN_OPTIONS = {"tip_radius": "--tip-radius", "spacing": "--spacing",
                   "asperity_height": "--asperity-height"}


def _bounds(text: str, flag: str) -> tuple[float, float]:
    parts = text.split(":")
    if len(parts) != 2:
        raise InputError(f"{flag} = {text!r}: expected MIN:MAX, e.g. 1um:20um")
    lo, hi = (float(quantity(p, flag, "m")) for p in parts)
    if not hi > lo:
        raise InputError(f"{flag} = {text!r}: MAX must be larger than MIN, e.g. 1um:20um")
    return lo, hi


def _design_target(args):
    if args.target_range:
        parts = args.target_range.split(":")
        if len(parts) != 2:
            raise InputError(f"--target-range = {args.target_range!r}: expected LOW:HIGH, "
                             "e.g. 0.4:0.5")
        lo, hi = (float(quantity(p, "--target-range", "")) for p in parts)
        if not hi > lo:
            raise InputError(f"--target-range = {args.target_range!r}: HIGH must be larger "
                             "than LOW, e.g. 0.4:0.5")
        return lo, hi
    if args.target is not None:
        return float(quantity(args.target, "--target", ""))
    raise InputError("give --target MU (with --tolerance) or --target-range LOW:HIGH")


def _mu_range(lo: float, hi: float) -> str:
    """``0.450-0.550``, with more decimals when three cannot tell the ends apart."""
    d = 3
    while f"{lo:.{d}f}" == f"{hi:.{d}f}" and d < 9:
        d += 1
    return f"{lo:.{d}f}-{hi:.{d}f}"


def _um(value: float) -> str:
    return f"{value * 1e6:.6g}um"


def _widened(name: str, side: str, bounds: tuple[float, float]) -> str:
    """The option widened past one bound, as the user would type it."""
    lo, hi = bounds
    lo, hi = (lo / 2, hi) if side == "lower" else (lo, hi * 2)
    return f"{_DESIGN_OPTIONS[name]} {_um(lo)}:{_um(hi)}"


def _bound_reason(name: str, side: str, bounds: tuple[float, float]) -> str:
    """Why a value at a search bound matters, in words, with the option to widen."""
    value = bounds[0] if side == "lower" else bounds[1]
    return (f"at the {side} search bound of {_DESIGN_LABELS[name]} "
            f"({format_quantity(value, 'm')}): widen {_DESIGN_OPTIONS[name]} to look further "
            f"(e.g. {_widened(name, side, bounds)})")


def _bounds_text(search) -> list[str]:
    """Each design variable's search bounds in words (``tip radius 1 um - 20 um``)."""
    out = []
    for name, (lo, hi) in search.bounds.items():
        text = (f"{_DESIGN_LABELS[name]} {format_quantity(lo, 'm')} - "
                f"{format_quantity(hi, 'm')}")
        if name == "asperity_height":
            from ..design import SADDLE_FRACTION

            text += (f" (not searched: mu does not depend on it; the tallest, "
                     f"{format_quantity(hi, 'm')}, with saddle points at "
                     f"{format_quantity(SADDLE_FRACTION * hi, 'm')}, keeps the skin farthest "
                     "from the saddle points)")
        out.append(text)
    return out


def _where(texture: dict) -> str:
    at = texture["at_bounds"]
    place = (f"tip radius {format_quantity(texture['tip_radius'], 'm')}, spacing "
             f"{format_quantity(texture['spacing'], 'm')}")
    if not at:
        return place + ", inside the search bounds"
    return place + ", " + " and ".join(f"the {s} search bound of {_DESIGN_LABELS[n]}"
                                       for n, s in at.items())


def _design_notes(search, tolerance: float | None) -> list[str]:
    """Where the search bounds shaped the answer, in words with the options to change."""
    notes = []
    lo, hi = search.target
    designs = search.designs
    if not designs:
        reach = search.outside_reach
        if reach == "none valid":
            notes.append("no texture within the search bounds is valid at this load and skin "
                         "state" + (f" ({search.invalid_reasons[0]})"
                                    if search.invalid_reasons else "")
                         + ": widen the bounds or change --load")
            return notes
        ext = search.highest if reach == "above" else search.lowest
        if reach in ("above", "below"):
            word = "highest" if reach == "above" else "lowest"
            text = (f"the target {_mu_range(lo, hi)} is {reach} what the search bounds reach: the "
                    f"{word} mu of a valid texture within them is "
                    f"{ext['friction_coefficient']:.3f} ({_where(ext)})")
            if ext["at_bounds"]:
                text += "; widen " + " or ".join(
                    f"{_DESIGN_OPTIONS[n]} (e.g. {_widened(n, s, search.bounds[n])})"
                    for n, s in ext["at_bounds"].items()) + " to look further"
            else:
                text += ("; that texture is inside the bounds, so wider bounds will not reach "
                         "the target at this load and skin state (try another --load or --skin)")
            notes.append(text)
        elif search.on_target_invalid:
            notes.append(f"{search.on_target_invalid} textures on the grid reach the target but "
                         "are outside the model's validity domain"
                         + (f" ({search.invalid_reasons[0]})" if search.invalid_reasons else "")
                         + ": change the bounds to move away from them")
        else:
            notes.append(f"mu of the valid textures within the bounds spans "
                         f"{search.lowest['friction_coefficient']:.3f}-"
                         f"{search.highest['friction_coefficient']:.3f}, but no grid point "
                         f"falls in {_mu_range(lo, hi)}: widen "
                         + ("--tolerance" if tolerance is not None else "--target-range")
                         + f" or refine --grid (now {search.grid})")
        return notes
    groups: dict[tuple[str, str], list[int]] = {}
    for k, d in enumerate(designs, start=1):
        for name, side in d.at_bounds.items():
            groups.setdefault((name, side), []).append(k)
    if search.all_at_bound:
        notes.append(("all " + f"{len(designs)} candidates sit" if len(designs) > 1 else
                      "the only candidate sits") + " at a search bound: the search stopped "
                     "there, and textures beyond it may do better")
    for (name, side), rows in groups.items():
        if len(rows) == len(designs):
            which = "every candidate sits" if len(rows) > 1 else "the candidate sits"
        else:
            which = (f"candidate{'s' if len(rows) > 1 else ''} {', '.join(map(str, rows))} "
                     f"sit{'' if len(rows) > 1 else 's'}")
        notes.append(f"{which} {_bound_reason(name, side, search.bounds[name])}")
    for name, side in search.crowded_bounds.items():
        if (name, side) in groups and len(groups[(name, side)]) == len(designs):
            continue
        values = [getattr(d, name) for d in designs]
        a, b = search.bounds[name]
        edge, far, where = (a, max(values), "lowest") if side == "lower" else \
            (b, min(values), "highest")
        share = abs(np.log(far / edge)) / np.log(b / a)
        notes.append(f"all {len(designs)} candidates lie next to the {side} search bound of "
                     f"{_DESIGN_LABELS[name]} ({format_quantity(edge, 'm')}): "
                     f"{format_quantity(min(values), 'm')} - {format_quantity(max(values), 'm')}"
                     f", in the {where} {share:.0%} of the search span (log scale); the most "
                     f"robust textures may lie beyond it: widen {_DESIGN_OPTIONS[name]} (e.g. "
                     f"{_widened(name, side, (a, b))}) to look further")
    touched = []
    for name, sides in search.region_at_bounds.items():
        values = " and ".join(format_quantity(search.bounds[name][0 if s == "lower" else 1], "m")
                              for s in sides)
        touched.append(f"the {' and '.join(sides)} search bound{'s' if len(sides) > 1 else ''}"
                       f" of {_DESIGN_LABELS[name]} ({values})")
    if touched:
        notes.append("textures on target reach " + " and ".join(touched)
                     + ": more lie beyond them")
    if search.lowest is not None:
        lo_r, hi_r = (search.lowest["friction_coefficient"],
                      search.highest["friction_coefficient"])
        if lo < lo_r or hi > hi_r:
            notes.append(f"the target {_mu_range(lo, hi)} extends past what the bounds reach "
                         f"(mu {lo_r:.3f}-{hi_r:.3f} on valid textures)")
    return notes


def _design_json(d, search) -> dict:
    out = vars(d).copy()
    out["at_search_bound"] = bool(d.at_bounds)
    out["bound_notes"] = [_bound_reason(n, s, search.bounds[n]) for n, s in d.at_bounds.items()]
    return out


def run_design(args) -> int:
    """``tactile design``: textures that give a target coefficient of friction.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments, with ``argv`` (the command line after ``tactile``).
    """
    from ..design import search_designs

    target = _design_target(args)
    tolerance = None if isinstance(target, tuple) else float(
        quantity(args.tolerance, "--tolerance", ""))
    if tolerance is not None and not tolerance < target:
        raise InputError(f"--tolerance = {args.tolerance} is out of range: expected less than "
                         f"--target = {args.target} (the target range stays above mu = 0)")
    normal_load = float(quantity(args.load, "--load", "N"))
    search = search_designs(
        target, tolerance=tolerance if tolerance is not None else 0.05,
        normal_load=normal_load, skin=args.skin,
        tip_radius_range=_bounds(args.tip_radius, "--tip-radius"),
        spacing_range=_bounds(args.spacing, "--spacing"),
        asperity_height_range=_bounds(args.asperity_height, "--asperity-height"),
        grid=args.grid, samples=args.samples, seed=args.seed, top=args.top, finger=args.finger,
        calibration=args.calibration)
    designs = search.designs
    notes = _design_notes(search, tolerance)
    search_json = search.as_json()
    for (name, entry), text in zip(search_json["bounds"].items(), _bounds_text(search),
                                   strict=True):
        entry["option"] = _DESIGN_OPTIONS[name]
        entry["text"] = text
    payload = {"designs": [_design_json(d, search) for d in designs], "target": target,
               "target_range": list(search.target), "search": search_json, "notes": notes,
               "note": None if designs else notes[0] if notes else
               "no valid texture within the bounds reaches the target",
               "inputs": {"normal_load": normal_load, "skin": args.skin, "samples": args.samples,
                          "seed": args.seed}}
    if args.format == "json":
        emit_json(payload, args.argv)
        return 0
    lo, hi = search.target
    head = (f"tactile design: {len(designs)} texture{'s' if len(designs) != 1 else ''} for mu "
            f"in {_mu_range(lo, hi)} at {format_quantity(normal_load, 'N')}, {args.skin} skin")
    _say(head + (" (most robust first)" if designs else ""))
    bounds = _bounds_text(search)
    _say(textwrap.fill(f"search bounds ({search.grid} x {search.grid} log grid): {bounds[0]}, "
                       f"{bounds[1]}; {bounds[2]}", 96, initial_indent="  ",
                       subsequent_indent="    "))
    if designs:
        _say(f"  {'#':>2} {'R [um]':>7} {'spacing [um]':>12} {'h/saddle [um]':>13} {'mu':>6} "
             f"{'P(in target)':>12} {'5-95% band':>13} {'cleaned/normal/damp/hydrated':>29} "
             f"{'adh':>5}  at bound")
    for k, d in enumerate(designs, start=1):
        s = d.by_skin
        at = ", ".join(f"{'R' if n == 'tip_radius' else n} {'min' if v == 'lower' else 'max'}"
                       for n, v in d.at_bounds.items()) or "-"
        _say(f"  {k:>2} {d.tip_radius * 1e6:>7.2f} {d.spacing * 1e6:>12.1f} "
             f"{d.asperity_height * 1e6:>6.0f}/{d.saddle_height * 1e6:<6.0f} "
             f"{d.friction_coefficient:>6.3f} {d.probability_in_target:>12.0%} "
             f"{d.band[0]:>6.3f}-{d.band[1]:<6.3f} "
             f"{s['cleaned']:>5.3f}/{s['normal']:.3f}/{s['damp']:.3f}/{s['hydrated']:.3f} "
             f"{d.adhesion_share:>5.0%}  {at}")
    for n in notes:
        _say(textwrap.fill(n, 96, initial_indent="  note: ", subsequent_indent="        "))
    return 0


# -- variability -----------------------------------------------------------------------------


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
    if args.sensitivity and args.base_samples & (args.base_samples - 1):
        raise InputError(f"--base-samples = {args.base_samples}: expected a power of 2 (the "
                         "balance of the Sobol sequence needs one), e.g. "
                         f"{1 << (args.base_samples.bit_length() - 1)} or "
                         f"{1 << args.base_samples.bit_length()}")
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
    _say(f"tactile variability: R = {format_quantity(r, 'm')}, spacing = "
         f"{format_quantity(s, 'm')}, F = {format_quantity(f, 'N')}, {args.skin} skin, "
         f"{cs.name} countersurface, {args.samples} draws (seed {args.seed})")
    _say(f"  mu median {float(band.median):.3f}, 5-95% band {float(band.p05):.3f}-"
         f"{float(band.p95):.3f}")
    if args.sensitivity:
        _say("  Sobol indices (SALib), by total effect:")
        for d in payload["sensitivity"]:
            _say(f"    {d['parameter']:<18} ST {d['ST']:.3f} +- {d['ST_conf']:.3f}   "
                 f"S1 {d['S1']:.3f}   ({d['source']})")
    return 0


# -- the parsers -----------------------------------------------------------------------------


def _subparser(sub, name: str, *, help: str, description: str, examples: tuple[str, ...]):
    return sub.add_parser(name, help=help, description=_described(description),
                          epilog=_examples(*examples),
                          formatter_class=argparse.RawDescriptionHelpFormatter)


def _add_fit(sub) -> None:
    laws = ", ".join(SHEAR_LAWS)
    fi = _subparser(
        sub, "fit", help="calibrate shear-strength laws on measurements (leave-one-out)",
        description="Fit the shear-strength laws (constant, pressure tau0 + alpha p, viscous "
                    "eta v/t, ...) and optionally the loss fraction and a work of adhesion per "
                    "skin state to measured coefficients of friction; compare them by "
                    "leave-one-out cross-validation. Every parameter is printed with its unit "
                    "and standard error; one the data do not pin down (standard error >= its "
                    "magnitude) is marked ill-determined. DATA defaults to the bundled thesis "
                    "measurements.",
        examples=("tactile fit",
                  "tactile fit --laws constant,effective-load --format json",
                  "tactile fit --thesis-skins normal,damp --also work_of_adhesion "
                  "--output cal.json"))
    fi.add_argument("data", nargs="?", metavar="DATA",
                    help="file of measurements: a CSV (texture, or tip_radius [um] and spacing "
                         "[um]; normal_load [N]; friction_coefficient; skin) or tactile analyze "
                         "JSON (default: the bundled thesis measurements of Ch 4.2)")
    fi.add_argument("--texture", metavar="PRESET",
                    help="texture preset of every file of analyze JSON, e.g. R5-L20 (default: "
                         "none; required with analyze JSON)")
    fi.add_argument("--skin", default="normal", metavar="STATE",
                    help=f"skin state of the points of DATA without one: {_SKIN_NAMES} "
                         "(default: normal)")
    fi.add_argument("--thesis-skins", default="normal", metavar="LIST",
                    help="bundled skin states to fit without DATA: normal, damp or normal,damp "
                         "(default: normal)")
    fi.add_argument("--laws", metavar="LIST",
                    help=f"comma list of the laws to fit, out of {laws} (default: all of them)")
    fi.add_argument("--also", nargs="*", default=[], metavar="NAME",
                    choices=("loss_fraction", "work_of_adhesion"),
                    help="also fit these: loss_fraction (beta, a plain number) and/or "
                         "work_of_adhesion (one W12 per skin state, N/m) (default: neither)")
    add_finger(fi)
    fi.add_argument("--plot", metavar="FILE.png",
                    help="PNG file of measured against fitted and left-out mu, per law "
                         "(default: none)")
    fi.add_argument("--output", metavar="FILE.json",
                    help="JSON file for the calibration (the best law, or --output-law) that "
                         "--calibration applies in predict, sweep, variability, design and "
                         "validate (default: none written)")
    fi.add_argument("--output-law", metavar="NAME",
                    help=f"the law --output writes, one of {laws} (default: the best law)")
    fi.add_argument("--loss-fraction", default="0.55", metavar="NUMBER",
                    help="beta, a plain number from 0 to 1, held fixed in the fit (or its start "
                         "with --also loss_fraction) (default: 0.55, Ch 4.2)")
    add_format(fi)
    fi.set_defaults(run=run_fit)


#: sweep axes: the quantity in words, an example, and the default when not given
_AXIS_HELP = {
    "tip_radius": ("tip radius of the asperities, a length", "1um:20um:40",
                   "the --texture's; required without --texture, --topography or --sandpaper"),
    "spacing": ("spacing of the asperities, a length", "10um:300um:40:log",
                "the --texture's; required without --texture, --topography or --sandpaper"),
    "normal_load": ("normal load, a force", "0.2N:5N:6", "1N"),
    "work_of_adhesion": ("work of adhesion W12, in N/m", "0mN/m,20mN/m,40mN/m",
                         "the calibration's for the skin state"),
    "shear_strength": ("interfacial shear strength tau, a pressure (a constant law)",
                       "1MPa:4MPa:4", "the calibrated shear-strength law"),
    "loss_fraction": ("loss fraction beta, plain numbers from 0 to 1", "0.3:0.8:6",
                      "the calibration's, mapped to the skin state"),
    "hydration": ("Corneometer reading of the skin, in AU", "20AU:110AU:10",
                  "the skin state's reading"),
}


def _add_sweep(sub) -> None:
    sw = _subparser(
        sub, "sweep", help="evaluate the model over a grid -> table, JSON or netCDF4",
        description="Sweep model inputs over ranges (START:STOP:COUNT, linear; "
                    "START:STOP:COUNT:log, logarithmic), lists (a,b,c, each with its unit) or "
                    "single values; the grid is every combination. Without --output a small "
                    "grid is printed as a table (one row per point) or as JSON arrays; with "
                    "--output FILE.nc every result field with its validity is written as a "
                    "netCDF4 dataset (xarray). --csv writes a table, --plot heatmaps of mu and "
                    "its adhesion / deformation parts over two swept axes, in the units typed, "
                    "with the invalid region hatched.",
        examples=("tactile sweep --texture R5-L20 --load 0.2N:5N:6",
                  "tactile sweep --tip-radius 1um:20um:40 --spacing 10um:300um:40:log --plot "
                  "map.png",
                  "tactile sweep --texture R5-L20 --load 100mN:2N:5 --skin normal,damp "
                  "--format json"))
    for name, (what, example, default) in _AXIS_HELP.items():
        flags = [_flag_of(name)] + (["--load"] if name == "normal_load" else [])
        sw.add_argument(*flags, dest=name, metavar="RANGE|LIST|VALUE",
                        help=f"{what}: a value, a list or a range, e.g. {example} "
                             f"(default: {default})")
    sw.add_argument("--texture", metavar="PRESET",
                    help="a texture preset (R5-L20, R2-L20, R10-L100, TPU1 ...) for the tip "
                         "radius and spacing not given or swept, and its material as the "
                         "countersurface (default: none)")
    sw.add_argument("--countersurface", metavar="MATERIAL",
                    help="countersurface material: rigid, 'stainless steel', glass, PP, TPU, "
                         "silicone (default: the --texture preset's material, else rigid)")
    from .surface import add_surface_source

    add_surface_source(sw)
    sw.add_argument("--skin", metavar="STATE|LIST",
                    help=f"skin state, {_SKIN_NAMES}, or a comma list of them as a dimension "
                         "(each with its reading, beta and W12) (default: normal)")
    sw.add_argument("--log", action="store_true",
                    help="log-space every range that does not end in :lin (default: off: a "
                         "range is linear unless it ends in :log)")
    sw.add_argument("--output", default=None, metavar="FILE.nc",
                    help="netCDF4/HDF5 file (h5netcdf; chunked, shuffled and deflated) "
                         "(default: none: the grid, at most 100000 points, is printed: a table "
                         "of up to 400 points, JSON arrays with --format json)")
    sw.add_argument("--csv", metavar="FILE.csv",
                    help="also write the grid as a CSV table (default: none)")
    sw.add_argument("--plot", metavar="FILE.png",
                    help="PNG heatmaps over two swept axes, each in the unit typed for it and "
                         "on a log scale only when it is a log-spaced range (default: none)")
    sw.add_argument("--plot-axes", metavar="X,Y",
                    help="the two swept axes of the heatmap, e.g. spacing,tip_radius (default: "
                         "the second swept axis across, the first up)")
    sw.add_argument("--chunk-points", type=integer("--chunk-points", 1, 10**8), default=200_000,
                    metavar="N",
                    help="grid points evaluated at once, a whole number (bounds the memory) "
                         "(default: 200000)")
    sw.add_argument("--workers", type=integer("--workers", 1, 256), default=None, metavar="N",
                    help="blocks evaluated at once, a whole number: worker processes forked "
                         "from this one when writing --output on Linux, threads otherwise "
                         "(processes with --scheduler processes); the results do not depend on "
                         "it (default: the cores available)")
    sw.add_argument("--scheduler", metavar="NAME|ADDRESS",
                    help="threads, processes, synchronous, or the address of a dask "
                         "distributed scheduler (tcp://host:8786) (default: forked worker "
                         "processes for --output on Linux, threads of this process otherwise)")
    sw.add_argument("--encoding", choices=("float64", "float32"), default="float64",
                    help="floating-point type of the result fields in the file: float64 or "
                         "float32 (halves it; the model runs in float64 either way) (default: "
                         "float64)")
    sw.add_argument("--samples", type=integer("--samples", 0, 10_000), default=0, metavar="N",
                    help="Monte Carlo draws per point for a 5-95%% band of mu, a whole number "
                         "(default: 0, no band)")
    sw.add_argument("--seed", type=integer("--seed", 0, 2**32 - 1), default=None, metavar="N",
                    help="seed of the Monte Carlo draws, a whole number (default: none: fresh "
                         "draws every run)")
    add_finger(sw)
    add_calibration(sw)
    sw.add_argument("--progress", action="store_true",
                    help="show a progress bar on stderr (default: off)")
    add_format(sw)
    sw.set_defaults(run=run_sweep)


def _add_design(sub) -> None:
    de = _subparser(
        sub, "design", help="textures that give a target coefficient of friction",
        description="Search the (tip radius, spacing) plane within manufacturing bounds (a "
                    "log grid) for valid textures whose mu is on target, ranked by the "
                    "probability of staying on target over the population and by their spread "
                    "over skin states. The search bounds of every design variable are printed, "
                    "and every candidate at a bound (or a target the bounds cannot reach) is "
                    "reported with the option to widen.",
        examples=("tactile design --target 0.5",
                  "tactile design --target 0.45 --tolerance 0.02 --spacing 5um:300um",
                  "tactile design --target-range 0.38:0.42 --load 0.5N --format json"))
    de.add_argument("--target", metavar="MU",
                    help="wanted coefficient of friction, a plain number (default: none; give "
                         "--target or --target-range)")
    de.add_argument("--tolerance", default="0.05", metavar="NUMBER",
                    help="half-width of the target range around --target, a plain number "
                         "(default: 0.05)")
    de.add_argument("--target-range", metavar="LOW:HIGH",
                    help="the target range of mu instead of --target, plain numbers, e.g. "
                         "0.4:0.5 (default: none)")
    de.add_argument("--load", "--normal-load", dest="load", default="1N", metavar="FORCE",
                    help="normal load, a force, e.g. 0.5N (default: 1N)")
    de.add_argument("--skin", default="normal", metavar="STATE",
                    help=f"skin state of the target: {_SKIN_NAMES} (default: normal)")
    de.add_argument("--tip-radius", default="1um:20um", metavar="MIN:MAX",
                    help="search bounds of the tip radius, two lengths (default: 1um:20um)")
    de.add_argument("--spacing", default="10um:300um", metavar="MIN:MAX",
                    help="search bounds of the spacing, two lengths (default: 10um:300um)")
    de.add_argument("--asperity-height", default="10um:30um", metavar="MIN:MAX",
                    help="bounds of the asperity height, two lengths; the tallest is used, "
                         "with saddle points at half of it (default: 10um:30um)")
    de.add_argument("--grid", type=integer("--grid", 2, 1000), default=60, metavar="N",
                    help="points per axis of the log grid, a whole number (default: 60)")
    de.add_argument("--samples", type=integer("--samples", 1, 100_000), default=200,
                    metavar="N",
                    help="Monte Carlo draws for the robustness ranking, a whole number "
                         "(default: 200)")
    de.add_argument("--seed", type=integer("--seed", 0, 2**32 - 1), default=0, metavar="N",
                    help="seed of the draws, a whole number (default: 0)")
    de.add_argument("--top", type=integer("--top", 1, 1000), default=10, metavar="N",
                    help="number of candidates listed, a whole number (default: 10)")
    add_finger(de)
    add_calibration(de)
    add_format(de)
    de.set_defaults(run=run_design)


def _add_variability(sub) -> None:
    va = _subparser(
        sub, "variability", help="population band and Sobol sensitivity of mu",
        description="Monte Carlo over the spread of skin and finger inputs "
                    "(data/variability.csv, with sources): median and 5-95% band of mu; with "
                    "--sensitivity the Sobol indices (SALib).",
        examples=("tactile variability --texture R5-L20",
                  "tactile variability --tip-radius 5um --spacing 50um --load 0.5N --skin damp",
                  "tactile variability --texture R5-L20 --sensitivity --base-samples 128"))
    va.add_argument("--texture", metavar="PRESET",
                    help="a texture preset (R5-L20, R2-L20, TPU1 ...) for the tip radius, "
                         "spacing and countersurface (default: none; or give --tip-radius and "
                         "--spacing)")
    va.add_argument("--tip-radius", metavar="LENGTH",
                    help="tip radius of the asperities, a length, e.g. 5um (default: the "
                         "--texture's)")
    va.add_argument("--spacing", metavar="LENGTH",
                    help="spacing of the asperities, a length, e.g. 50um (default: the "
                         "--texture's)")
    va.add_argument("--load", "--normal-load", dest="load", default="1N", metavar="FORCE",
                    help="normal load, a force, e.g. 0.5N (default: 1N)")
    add_skin_state(va)
    va.add_argument("--countersurface", metavar="MATERIAL",
                    help="countersurface preset, a material name (default: the texture's "
                         "material, else rigid)")
    va.add_argument("--samples", type=integer("--samples", 1, 10**6), default=2000, metavar="N",
                    help="Monte Carlo draws, a whole number (default: 2000)")
    va.add_argument("--seed", type=integer("--seed", 0, 2**32 - 1), default=0, metavar="N",
                    help="seed of the draws and of the Sobol sequence, a whole number "
                         "(default: 0)")
    va.add_argument("--sensitivity", action="store_true",
                    help="also compute the Sobol indices of every varied input (default: off)")
    va.add_argument("--base-samples", type=integer("--base-samples", 1, 100_000), default=256,
                    metavar="N",
                    help="N of the Saltelli design of --sensitivity, a whole number, a power of 2 "
                         "(N (2D + 2) evaluations) (default: 256)")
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
