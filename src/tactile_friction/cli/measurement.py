"""Measurement commands of ``tactile``: analyze, finger-profile, indentation, simulate."""

from __future__ import annotations

import csv
import io
import sys
from pathlib import Path

import numpy as np

from ..units import InputError, as_si, parse_list
from ._args import add_format, integer
from ._output import (
    check_output,
    emit_json,
    provenance,
    provenance_comment,
    stderr,
    stdout,
    write_json_file,
)

__all__ = ["add_analysis_options", "add_parsers", "add_reader_options", "analysis_options",
           "reader_options", "run_analyze", "run_finger_profile", "run_indentation",
           "run_simulate"]

STROKE_COLUMNS = ["file", "index", "direction", "start_time", "end_time", "steady_start",
                  "steady_end", "friction_coefficient", "friction_coefficient_sd",
                  "normal_load", "normal_load_sd", "peak_friction_coefficient", "friction_rate",
                  "friction_trend", "stick_slip", "stick_slip_events", "stick_slip_amplitude",
                  "stick_slip_frequency", "real_friction_coefficient"]


def reader_options(args):
    """The :class:`ReaderOptions` of the reader flags (``analyze``, ``campaign add``).

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments with the flags of :func:`add_reader_options`.
    """
    from ..measurement import ReaderOptions

    units = {}
    if args.force_unit:
        units.update({"Fx": args.force_unit, "Fy": args.force_unit, "Fz": args.force_unit})
    if args.time_unit:
        units["time"] = args.time_unit
    if args.position_unit:
        units["position"] = args.position_unit
    if args.delimiter is not None and not args.delimiter:
        raise InputError("--delimiter is empty: give the column separator (, ; or a tab), or "
                         "leave it out to detect it")
    fill = float(as_si(args.fill_gaps, "--fill-gaps", "", minimum=0.0, maximum=1000.0,
                       min_inclusive=True))
    return ReaderOptions(delimiter=args.delimiter, time_column=args.time_column,
                         fx_column=args.fx_column, fy_column=args.fy_column,
                         fz_column=args.fz_column,
                         position_column=args.position_column or "auto", units=units,
                         allow_gaps=args.allow_gaps, allow_saturation=args.allow_saturation,
                         normal_force_sign=args.normal_force_sign, tare=args.tare,
                         skip_bad_rows=args.skip_bad_rows, fill_gaps=fill,
                         decimal=args.decimal)


def analysis_options(args):
    """The :class:`AnalysisOptions` of the analysis flags (``analyze``, ``campaign add``).

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments with the flags of :func:`add_analysis_options`.
    """
    from ..measurement import AnalysisOptions

    return AnalysisOptions(
        min_normal_load=float(as_si(args.min_normal_load, "--min-normal-load", "N")),
        steady_trim=float(as_si(args.steady_trim, "--steady-trim", "", minimum=0.0,
                                maximum=0.5, min_inclusive=True, max_inclusive=False)),
        min_stroke_duration=float(as_si(args.min_stroke_duration, "--min-stroke-duration",
                                        "s")),
        stick_slip_min_drop=float(as_si(args.stick_slip_min_drop, "--stick-slip-min-drop", "")),
        stick_slip_min_events=args.stick_slip_min_events, towards=args.towards,
        adhesion_force=None if args.adhesion_force is None else float(
            as_si(args.adhesion_force, "--adhesion-force", "N", min_inclusive=True)))


def _stroke_rows(analyses):
    for an in analyses:
        for s in an.strokes:
            d = s.as_json()
            d["file"] = an.path
            yield {k: d.get(k) for k in STROKE_COLUMNS}


def _csv_text(analyses) -> str:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=STROKE_COLUMNS, lineterminator="\n")
    w.writeheader()
    for row in _stroke_rows(analyses):
        w.writerow({k: ("" if v is None else v) for k, v in row.items()})
    return buf.getvalue()


def _plot_names(files) -> list[str]:
    """One plot name per recording: its stem, prefixed by its folders where two stems meet
    (``day1/rec.csv`` and ``day2/rec.csv`` -> ``day1_rec.png``, ``day2_rec.png``)."""
    stems = [Path(f).stem for f in files]
    names = []
    for f, stem in zip(files, stems, strict=True):
        if stems.count(stem) == 1:
            names.append(stem + ".png")
            continue
        parts = Path(f).with_suffix("").parts
        names.append("_".join(p for p in parts[-2:] if p not in ("/", "..", ".")) + ".png")
    seen: dict[str, int] = {}
    out = []
    for n in names:                        # still equal (same path twice): number them
        k = seen.get(n, 0)
        seen[n] = k + 1
        out.append(n if k == 0 else n.replace(".png", f"-{k + 1}.png"))
    return out


def run_analyze(args) -> int:
    """``tactile analyze``: recordings to coefficients of friction per stroke (Paper E).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments, with ``argv`` (the command line after ``tactile``).
    """
    from tqdm import tqdm

    from ..measurement import (
        MeasurementFileError,
        analyze_recording,
        read_recording,
        repeat_trend,
        strokes_in_direction,
    )

    ropts, aopts = reader_options(args), analysis_options(args)
    analyses, recordings, errors = [], [], []
    for path in tqdm(args.files, desc="tactile analyze", unit="file", file=sys.stderr,
                     disable=None if not args.progress else False):
        try:
            rec = read_recording(path, ropts)
        except MeasurementFileError as exc:
            errors.append(str(exc))
            continue
        recordings.append(rec)
        an = strokes_in_direction(analyze_recording(rec, aopts), args.direction)
        analyses.append(an)
    if errors:                            # one line (conventions page), every file named
        more = f"; {len(errors) - 1} more: " + "; ".join(errors[1:]) if len(errors) > 1 else ""
        print(f"tactile: error: {errors[0]}{more} ({len(errors)} of {len(args.files)} file(s) "
              "could not be read; nothing was written)", file=stderr())
        return 2
    repeats = None
    per_file = [a.friction_coefficient for a in analyses if np.isfinite(a.friction_coefficient)]
    if len(per_file) >= 3:
        tr = repeat_trend(per_file)
        repeats = {"friction_coefficient": per_file, "slope": tr.slope, "initial": tr.initial,
                   "plateau": tr.plateau, "decay_repeats": tr.decay_repeats if np.isfinite(
                       tr.decay_repeats) else None, "levels_off_at": tr.levels_off_at,
                   "tolerance": tr.tolerance, "model": tr.model}
    payload = {"files": [a.as_json() for a in analyses], "repeats": repeats,
               "options": {k: v for k, v in vars(aopts).items()}}
    if args.output:
        from ..fileio import atomic_directory
        from ..measurement.plots import plot_recording

        with atomic_directory(args.output, overwrite=args.overwrite, inputs=args.files,
                              provenance=provenance(args.argv)) as out:
            for rec, an, name in zip(recordings, analyses, _plot_names(args.files),
                                     strict=True):
                (out / name).write_bytes(plot_recording(rec, an, aopts.min_normal_load))
            (out / "strokes.csv").write_text(provenance_comment(args.argv)
                                             + _csv_text(analyses), encoding="utf-8")
            write_json_file(out / "analysis.json", payload, args.argv)
    if args.format == "json":
        emit_json(payload, args.argv)
    elif args.format == "csv":
        stdout().write(_csv_text(analyses))
    else:
        for an in analyses:
            print(f"{an.path}: mu = {an.friction_coefficient:.3f} (population SD "
                  f"{an.friction_coefficient_sd:.3f}, Paper E Eq 3) over {len(an.strokes)} "
                  f"strokes; {an.duration:.1f} s, {an.excluded_samples} samples below "
                  f"{aopts.min_normal_load:g} N excluded"
                  + (f"; hydration {an.hydration:.0f} AU" if an.hydration is not None else ""))
            print(f"  {'#':>3} {'dir':>7} {'steady window [s]':>19} {'mu':>6} {'peak':>6} "
                  f"{'Fz [N]':>13} {'dmu/dt':>7} {'stick-slip':>16}")
            for s in an.strokes:
                ss = (f"{s.stick_slip_events} @ {s.stick_slip_frequency:.1f} Hz" if s.stick_slip
                      else "-")
                print(f"  {s.index:>3} {s.direction:>7} {s.steady_start:>8.2f}-{s.steady_end:<8.2f}"
                      f"  {s.friction_coefficient:>6.3f} {s.peak_friction_coefficient:>6.3f} "
                      f"{s.normal_load:>6.3f}+-{s.normal_load_sd:<5.3f} "
                      f"{s.friction_rate:>7.3f} {ss:>16}")
            for w in an.warnings:
                print(f"  - {w}")
        if repeats:
            lv = repeats["levels_off_at"]
            print(f"repeats: mu from {repeats['initial']:.3f} to a plateau of "
                  f"{repeats['plateau']:.3f} ({repeats['model']} fit); "
                  + (f"levels off from file {lv}" if lv else "not levelled off yet"))
        if args.output:
            print(f"written: {Path(args.output) / 'strokes.csv'}, analysis.json and one plot "
                  f"per file")
    return 0


def _list_or_file(text, name, unit, column):
    """A comma-separated list of quantities, or a CSV file with a column ``column``."""
    p = Path(text)
    if p.is_file():
        from ..measurement.io import read_columns

        values, _ = read_columns(p, {column: (column, unit)})
        return values[column]
    return np.atleast_1d(parse_list(text, name, unit))


def run_finger_profile(args) -> int:
    """``tactile finger-profile``: inkpad prints and replica widths to a finger file (Ch 3.2.1).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments, with ``argv`` (the command line after ``tactile``).
    """
    from ..bodies import Fingerpad, finger_preset, write_finger_file
    from ..measurement import fit_inkpad, ridge_geometry
    from ..measurement.io import read_columns

    base = finger_preset("thesis-index")
    radius = float(as_si(args.finger_radius, "--finger-radius", "m"))
    payload: dict = {"inputs": {"finger_radius": radius}}
    fields = {"radius": radius, "area_exponent": base.area_exponent,
              "modulus_at_1N": base.modulus_at_1N, "ridge_density": base.ridge_density,
              "ridge_half_width": base.ridge_half_width,
              "micro_coefficient": float(as_si(args.micro_coefficient, "--micro-coefficient",
                                               "")),
              "micro_exponent": float(as_si(args.micro_exponent, "--micro-exponent", "",
                                            minimum=-3.0, maximum=3.0))}
    se = {}
    sources = []
    if args.inkpad:
        values, _ = read_columns(args.inkpad, {"load": ("load", "N"), "area": ("area", "m^2")})
        fit = fit_inkpad(values["load"], values["area"], radius)
        fields.update(area_exponent=fit.area_exponent, modulus_at_1N=fit.modulus_at_1N)
        se.update(area_exponent=fit.area_exponent_se, modulus_at_1N=fit.modulus_at_1N_se)
        payload["inkpad"] = vars(fit)
        sources.append(f"inkpad fit of {fit.points} prints in {args.inkpad}")
    if args.ridge_widths or args.furrow_widths:
        if not (args.ridge_widths and args.furrow_widths):
            raise InputError("give both --ridge-widths and --furrow-widths")
        geo = ridge_geometry(_list_or_file(args.ridge_widths, "--ridge-widths", "m", "ridge"),
                             _list_or_file(args.furrow_widths, "--furrow-widths", "m", "furrow"))
        fields.update(ridge_density=geo.ridge_density, ridge_half_width=geo.ridge_half_width)
        se.update(ridge_density=geo.ridge_density_se, ridge_half_width=geo.ridge_half_width_se)
        payload["replica"] = vars(geo)
        sources.append("ridge and furrow widths of a replica")
    if not sources:
        raise InputError("give --inkpad FILE and/or --ridge-widths and --furrow-widths")
    finger = Fingerpad(**fields, name=args.name, source="; ".join(sources))
    payload["finger"] = {**fields, "modulus_exponent": finger.modulus_exponent,
                         "macro_coefficient": finger.macro_coefficient,
                         "ridge_area_ratio": finger.ridge_area_ratio}
    payload["standard_error"] = se
    if args.output:
        check_output(args.output)
        write_finger_file(args.output, finger, uncertainties=se,
                          provenance=provenance(args.argv))
        payload["output"] = str(args.output)
    if args.format == "json":
        emit_json(payload, args.argv)
        return 0
    print(f"tactile finger-profile: {args.name} (R0 = {radius * 1e3:g} mm)")
    if "inkpad" in payload:
        f = payload["inkpad"]
        print(f"  inkpad: A0 = {f['area_at_1N'] * 1e6:.1f} mm^2 F^{f['area_exponent']:.3f} "
              f"(+- {f['area_exponent_se']:.3f}; R^2 = {f['r_squared']:.3f}, {f['points']} prints)")
        print(f"  alpha = 2/n - 3 = {f['modulus_exponent']:.2f} +- {f['modulus_exponent_se']:.2f};"
              f" E*(1 N) = {f['modulus_at_1N'] / 1e3:.1f} +- {f['modulus_at_1N_se'] / 1e3:.1f} "
              f"kPa; C0 = {f['macro_coefficient']:.4g}")
    if "replica" in payload:
        g = payload["replica"]
        print(f"  ridges: density {g['ridge_density'] / 1e3:.3f} +- "
              f"{g['ridge_density_se'] / 1e3:.3f} /mm, half-width "
              f"{g['ridge_half_width'] * 1e6:.0f} +- {g['ridge_half_width_se'] * 1e6:.0f} um, "
              f"A1/A0 = {g['ridge_area_ratio']:.2f}")
    if args.output:
        print(f"  finger file: {args.output} (use: tactile predict --finger {args.output})")
    return 0


def run_indentation(args) -> int:
    """``tactile indentation``: a curve to a reduced modulus at its scale (Paper B Eq 7-9).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments, with ``argv`` (the command line after ``tactile``).
    """
    from ..measurement import analyze_indentation
    from ..measurement.io import read_columns
    from ..skin import skin_preset

    values, _ = read_columns(args.file, {"depth": (args.depth_column, "m"),
                                         "load": (args.load_column, "N")})
    kw = {}
    if args.tip == "sphere":
        if args.tip_radius is None:
            raise InputError("--tip-radius is required for --tip sphere")
        kw["tip_radius"] = float(as_si(args.tip_radius, "--tip-radius", "m"))
    if args.tip == "cone":
        if args.half_angle is None:
            raise InputError("--half-angle is required for --tip cone (e.g. 45deg)")
        kw["half_angle"] = float(as_si(args.half_angle, "--half-angle", "rad",
                                       maximum=np.pi / 2, max_inclusive=False))
    res = analyze_indentation(values["depth"], values["load"], tip=args.tip,
                              unload_fraction=args.unload_fraction, **kw)
    skin = skin_preset(args.skin_preset)
    e_model = float(skin.effective_modulus(res.length_scale))
    lo, hi = (float(v) for v in skin.modulus_band(res.length_scale))
    payload = {**vars(res), "model_effective_modulus": e_model, "model_band": [lo, hi],
               "inputs": {"file": str(args.file), "tip": args.tip, **kw,
                          "skin_preset": skin.name}}
    if args.format == "json":
        emit_json(payload, args.argv)
        return 0
    print(f"tactile indentation: {args.file} ({args.tip} tip)")
    print(f"  max depth {res.max_depth * 1e6:.4g} um at {res.max_load * 1e3:.4g} mN; length "
          f"scale a = {res.length_scale * 1e6:.4g} um (Paper B Eq 8-9)")
    print(f"  Oliver-Pharr (Paper B Eq 7): E* = {res.oliver_pharr_modulus / 1e3:.4g} kPa "
          f"(unloading stiffness {res.unloading_stiffness:.4g} N/m)")
    print(f"  Hertz fit of loading: E* = {res.hertz_modulus / 1e3:.4g} +- "
          f"{res.hertz_modulus_se / 1e3:.2g} kPa (R^2 = {res.hertz_r_squared:.4f})")
    print(f"  {skin.name}: E*_eff(a) = {e_model / 1e3:.4g} kPa, band {lo / 1e3:.4g}-"
          f"{hi / 1e3:.4g} kPa")
    return 0


def run_simulate(args) -> int:
    """``tactile simulate``: a simulated recording with its ground truth.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments, with ``argv`` (the command line after ``tactile``).
    """
    from ..measurement import simulate_recording

    stick = [int(v) for v in args.stick_slip.split(",") if v.strip()] if args.stick_slip else []
    if args.duration is not None and args.strokes is not None:
        raise InputError("give either --strokes or --duration, not both: with --duration the "
                         "strokes repeat to fill it")
    duration = None
    if args.duration is not None:
        duration = float(as_si(args.duration, "--duration", "s"))
    rate = float(as_si(args.sampling_rate, "--sampling-rate", "Hz"))
    sim = simulate_recording(strokes=(10 if args.strokes is None else args.strokes)
                             if duration is None else None,
                             duration=duration,
                             friction_coefficient=float(as_si(args.friction, "--friction", "")),
                             normal_load=float(as_si(args.load, "--load", "N")),
                             stick_slip_strokes=stick, seed=args.seed, sample_rate=rate)
    p = provenance(args.argv)
    truth = Path(args.output).with_suffix(".truth.json")
    check_output(args.output)
    check_output(truth)
    sim.write_csv(args.output, force_unit=args.force_unit,
                  comment=f"tactile-friction {p['version']}\ncommand: {p['command']}")
    write_json_file(truth, {"towards": sim.towards, "strokes": [vars(s) for s in sim.strokes]},
                    args.argv)
    payload = {"output": str(args.output), "truth": str(truth), "samples": int(sim.time.size),
               "strokes": len(sim.strokes), "sample_rate": sim.sample_rate,
               "duration": float(sim.time.size / sim.sample_rate)}
    if args.format == "json":
        emit_json(payload, args.argv)
    else:
        print(f"simulated {len(sim.strokes)} strokes ({sim.time[-1]:.1f} s at "
              f"{sim.sample_rate:g} Hz) -> {args.output}; "
              f"ground truth -> {truth}; analyse with: tactile analyze {args.output} "
              f"--towards={sim.towards}")
    return 0


def add_analysis_options(parser) -> None:
    """The stroke-analysis flags of ``analyze`` and ``campaign add`` (:class:`AnalysisOptions`).

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The command's parser.
    """
    parser.add_argument("--towards", choices=("+x", "-x", "+y", "-y"),
                        help="sensor axis the finger moves along towards the body, a choice "
                             "written with '=': --towards=-x (default: the direction is "
                             "'unknown')")
    parser.add_argument("--min-normal-load", default="0.1N", metavar="FORCE",
                        help="samples with Fz below this force are left out, e.g. 50mN "
                             "(default: %(default)s)")
    parser.add_argument("--steady-trim", default="0.25", metavar="FRACTION",
                        help="fraction of each stroke's duration left out at each end as "
                             "transient, a plain number from 0 to 0.5 (default: %(default)s)")
    parser.add_argument("--min-stroke-duration", default="0.3s", metavar="TIME",
                        help="shorter runs of sliding are not strokes, e.g. 500ms "
                             "(default: %(default)s)")
    parser.add_argument("--stick-slip-min-drop", default="0.03", metavar="MU",
                        help="smallest drop of mu counted as a slip, a plain number "
                             "(default: %(default)s)")
    parser.add_argument("--stick-slip-min-events", default=3, metavar="N",
                        type=integer("--stick-slip-min-events", 2, 10**6),
                        help="fewest regular slips that make a stroke stick-slip, a whole "
                             "number of at least 2 (default: %(default)s)")
    parser.add_argument("--adhesion-force", metavar="FORCE",
                        help="predicted adhesion force, e.g. 0.1N: also report mu_real = "
                             "mu / (1 + F_adh / Fz) (Eq 4.3)")


def add_reader_options(parser) -> None:
    """The recording-reader flags of ``analyze`` and ``campaign add`` (:class:`ReaderOptions`).

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The command's parser.
    """
    parser.add_argument("--delimiter", metavar="CHAR",
                        help="column separator, e.g. ';' (default: detected from the header)")
    parser.add_argument("--time-column", default="time", metavar="NAME",
                        help="header name of the time column (default: %(default)s)")
    parser.add_argument("--fx-column", default="Fx", metavar="NAME",
                        help="header name of the tangential force along x (default: "
                             "%(default)s)")
    parser.add_argument("--fy-column", default="Fy", metavar="NAME",
                        help="header name of the tangential force along y (default: "
                             "%(default)s)")
    parser.add_argument("--fz-column", default="Fz", metavar="NAME",
                        help="header name of the normal force (default: %(default)s)")
    parser.add_argument("--position-column", metavar="NAME",
                        help="header name of an optional position column (default: 'position' "
                             "if present)")
    parser.add_argument("--force-unit", metavar="UNIT",
                        help="unit of the force columns, e.g. mN (default: the header's; given, "
                             "it takes precedence, with a warning where they differ)")
    parser.add_argument("--time-unit", metavar="UNIT",
                        help="unit of the time column, e.g. ms (default: the header's; given, "
                             "it takes precedence)")
    parser.add_argument("--position-unit", metavar="UNIT",
                        help="unit of the position column, e.g. mm (default: the header's)")
    parser.add_argument("--allow-gaps", action="store_true",
                        help="read gaps longer than --fill-gaps as they are, with a warning, "
                             "instead of failing")
    parser.add_argument("--fill-gaps", default="5", metavar="N",
                        help="fill gaps of up to N sampling periods (dropped samples) by linear "
                             "interpolation, with a warning; a plain number from 0 to 1000 "
                             "(default: %(default)s; 0 fills none)")
    parser.add_argument("--normal-force-sign", choices=("auto", "positive", "negative"),
                        default="auto",
                        help="sign of Fz under load, a choice: negative flips it (a "
                             "compression-negative sensor); auto flips it, with a warning, when "
                             "the loaded part is negative (default: %(default)s)")
    parser.add_argument("--tare", action="store_true",
                        help="subtract the unloaded reading of Fx, Fy, Fz (the finger off the "
                             "sensor at the start or end of the recording)")
    parser.add_argument("--skip-bad-rows", action="store_true",
                        help="leave out rows with an empty or non-numeric cell or cells beyond "
                             "the header, with a warning counting them")
    parser.add_argument("--decimal", choices=(".", ","),
                        help="decimal mark, a choice (default: a decimal comma is detected with "
                             "';' or tab separators)")
    parser.add_argument("--allow-saturation", action="store_true",
                        help="warn about saturated samples instead of failing")


def add_parsers(sub) -> None:
    """Add analyze, finger-profile, indentation and simulate to the ``tactile`` parser.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of the ``tactile`` parser.
    """
    import argparse

    fmt = argparse.RawDescriptionHelpFormatter
    an = sub.add_parser(
        "analyze", help="load-cell recordings -> coefficients of friction per stroke",
        description="Read recordings (CSV: time, Fx, Fy, Fz with units in the header), split "
                    "them into strokes, leave out start and end transients and report per stroke "
                    "mu (Eq 4.1, 2.1), Fz, the peak mu, dmu/dt and stick-slip; per file the mean "
                    "and population SD (Paper E Eq 3); over three or more files the trend over "
                    "repeats. Inputs are only read; outputs are written whole or not at all.",
        formatter_class=fmt,
        epilog="Examples:\n"
               "  tactile simulate --output rec.csv --seed 1\n"
               "  tactile analyze rec.csv --towards=-x\n"
               "  tactile analyze rec.csv --towards=-x --direction towards --output analysis")
    an.add_argument("files", nargs="+", metavar="FILE",
                    help="recordings: CSV files with time, Fx, Fy, Fz columns and their units "
                         "in the header, e.g. 'Fz [N]'")
    an.add_argument("--output", metavar="DIR",
                    help="folder to write strokes.csv, analysis.json and a plot of mu(t) per "
                         "file into")
    an.add_argument("--format", choices=("table", "json", "csv"), default="table",
                    help="output format, a choice: json is SI with 'version' and 'command', "
                         "csv one row per stroke (default: %(default)s)")
    an.add_argument("--direction", choices=("all", "towards", "away"), default="all",
                    help="keep only strokes of one direction, a choice (Paper E uses "
                         "'towards'; default: %(default)s)")
    add_analysis_options(an)
    add_reader_options(an)
    an.add_argument("--progress", action="store_true",
                    help="show the progress bar even when stderr is not a terminal")
    an.set_defaults(run=run_analyze)

    fp = sub.add_parser(
        "finger-profile", help="inkpad prints and replica widths -> a finger file",
        description="Fit the inkpad law A0 = c F^n (Ch 3.2.1: n -> alpha = 2/n - 3, E*(1 N), C0, "
                    "with standard errors) and the ridge density and half-width from replica "
                    "ridge and furrow widths; write a finger file for tactile predict --finger.",
        formatter_class=fmt,
        epilog="Examples:\n"
               "  tactile finger-profile --ridge-widths 300um,350um,400um --furrow-widths "
               "210um,245um,280um --output me.toml\n"
               "  tactile finger-profile --inkpad prints.csv --finger-radius 10mm --name S1-index "
               "--output s1.toml\n"
               "  tactile predict --texture R5-L50 --finger me.toml")
    fp.add_argument("--inkpad", metavar="FILE",
                    help="CSV of inkpad prints with columns 'load [N]' and 'area [mm^2]' (any "
                         "force and area units)")
    fp.add_argument("--finger-radius", default="11mm", metavar="LENGTH",
                    help="radius of curvature of the fingerpad, e.g. 9mm (default: "
                         "%(default)s)")
    fp.add_argument("--ridge-widths", metavar="LIST|FILE",
                    help="ridge widths of a replica: a list with units, '300um,350um,400um', "
                         "or a CSV with a 'ridge [um]' column")
    fp.add_argument("--furrow-widths", metavar="LIST|FILE",
                    help="furrow widths of a replica: a list with units, '210um,245um,280um', "
                         "or a CSV with a 'furrow [um]' column")
    fp.add_argument("--micro-coefficient", default="5000", metavar="NUMBER",
                    help="stratum-corneum C_i of E* = C_i a^gamma, a plain number in SI "
                         "(Pa m^-gamma; default: %(default)s, Paper C Table 3)")
    fp.add_argument("--micro-exponent", default="-0.7", metavar="NUMBER",
                    help="stratum-corneum exponent gamma, a plain number from -3 to 3 "
                         "(default: %(default)s)")
    fp.add_argument("--name", default="my-finger", metavar="NAME",
                    help="name recorded in the finger file (default: %(default)s)")
    fp.add_argument("--output", metavar="FILE.toml",
                    help="write the finger file (for --finger of predict, sweep, design ...)")
    add_format(fp)
    fp.set_defaults(run=run_finger_profile)

    ind = sub.add_parser(
        "indentation", help="load-displacement curve -> reduced modulus at a length scale",
        description="Oliver-Pharr modulus from the unloading slope (Paper B Eq 7) and a Hertz "
                    "fit of the loading curve, at the length scale of the tip (Eq 8-9), placed "
                    "against E*_eff(a).",
        formatter_class=fmt,
        epilog="Examples:\n"
               "  tactile indentation curve.csv --tip sphere --tip-radius 500um\n"
               "  tactile indentation curve.csv --tip cone --half-angle 70.3deg --format json\n"
               "  tactile indentation curve.csv --tip berkovich --skin-preset forearm-wet")
    ind.add_argument("file", metavar="FILE",
                     help="the curve: a CSV with depth and load columns and their units in the "
                          "header, e.g. 'depth [um]' and 'load [mN]'")
    ind.add_argument("--tip", choices=("sphere", "cone", "berkovich"), default="sphere",
                     help="indenter shape, a choice: sphere needs --tip-radius, cone "
                          "--half-angle (default: %(default)s)")
    ind.add_argument("--tip-radius", metavar="LENGTH",
                     help="radius of a spherical tip, e.g. 500um (required with --tip sphere)")
    ind.add_argument("--half-angle", metavar="ANGLE",
                     help="cone half-angle, e.g. 45deg (required with --tip cone)")
    ind.add_argument("--depth-column", default="depth", metavar="NAME",
                     help="header name of the depth column (default: %(default)s)")
    ind.add_argument("--load-column", default="load", metavar="NAME",
                     help="header name of the load column (default: %(default)s)")
    ind.add_argument("--unload-fraction", type=float, default=0.25, metavar="FRACTION",
                     help="top fraction of the unloading curve fitted for the slope, a plain "
                          "number (default: %(default)s)")
    ind.add_argument("--skin-preset", default="forearm-dry", metavar="PRESET",
                     help="layered skin the result is set against: forearm-dry or forearm-wet "
                          "(default: %(default)s)")
    add_format(ind)
    ind.set_defaults(run=run_indentation)

    si = sub.add_parser(
        "simulate", help="write a simulated recording with its ground truth",
        description="Write a load-cell recording (CSV: time, Fx, Fy, Fz, position) of a finger "
                    "stroking back and forth, with noise, static peaks and chosen stick-slip "
                    "strokes, and its ground truth beside it (FILE.truth.json): input for "
                    "tactile analyze and tactile campaign add.",
        formatter_class=fmt,
        epilog="Examples:\n"
               "  tactile simulate --output rec.csv\n"
               "  tactile simulate --output slow.csv --duration 90s --sampling-rate 1kHz "
               "--stick-slip 2,5 --seed 7\n"
               "  tactile simulate --output rec-mN.csv --friction 0.8 --load 0.5N --force-unit mN")
    si.add_argument("--output", required=True, metavar="FILE.csv",
                    help="the recording to write (required); the ground truth goes beside it "
                         "as FILE.truth.json")
    si.add_argument("--strokes", type=integer("--strokes", 1, 10**6), default=None, metavar="N",
                    help="number of strokes, a whole number (default: 10; not with --duration)")
    si.add_argument("--duration", metavar="TIME",
                    help="length of the recording, e.g. 1h or 90s: the strokes repeat to fill it "
                         "(not with --strokes)")
    si.add_argument("--sampling-rate", default="100Hz", metavar="FREQUENCY",
                    help="samples per second, e.g. 1kHz (default: %(default)s, as in the thesis)")
    si.add_argument("--friction", default="0.4", metavar="NUMBER",
                    help="kinetic coefficient of friction, a plain number (default: "
                         "%(default)s)")
    si.add_argument("--load", "--normal-load", dest="load", default="1N", metavar="FORCE",
                    help="normal load, e.g. 0.5N (default: %(default)s)")
    si.add_argument("--stick-slip", default="", metavar="INDICES",
                    help="strokes with stick-slip, counted from 0, e.g. 2,5 (default: none)")
    si.add_argument("--force-unit", choices=("N", "mN"), default="N",
                    help="unit of the force columns written, a choice (default: %(default)s)")
    si.add_argument("--seed", type=integer("--seed", 0, 2**32 - 1), default=None, metavar="N",
                    help="seed of the noise and stroke spread, a whole number from 0 to 2^32 - 1, "
                         "for a reproducible recording (default: a new one each run)")
    add_format(si)
    si.set_defaults(run=run_simulate)
