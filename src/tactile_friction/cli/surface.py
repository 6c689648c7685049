"""Rough-surface commands of ``tactile``: ``topography``, and the surface flags of predict and
sweep (``--topography FILE``, ``--sandpaper GRADE``)."""

from __future__ import annotations

import numpy as np

from ..units import InputError
from ._args import add_format, add_skin_state, hydration_of, quantity
from ._output import emit_json, format_quantity, table, write_file

__all__ = ["add_parsers", "add_surface_source", "run_topography", "summit_payload",
           "summits_from_args", "surface_from_args"]

_DETRENDS = ("none", "height", "slope", "curvature")


def add_surface_source(parser, *, positional: bool = False) -> None:
    """The flags that name a rough surface: a topography file or a sandpaper grade.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The subcommand's parser.
    positional : bool
        Take the file as a positional argument (``tactile topography FILE``).
    """
    if positional:
        parser.add_argument("file", nargs="?", metavar="FILE",
                            help="a topography file: any format SurfaceTopography reads (x3p, "
                                 "sur, datx, opd, plu, gwy, nc, npy, plain-text matrix ...); "
                                 "or give --sandpaper")
    else:
        parser.add_argument("--topography", metavar="FILE",
                            help="a measured topography (x3p, sur, datx, opd, plu, gwy, nc, "
                                 "npy, text matrix ...) instead of a regular texture")
    parser.add_argument("--sandpaper", metavar="GRADE",
                        help="a generated sandpaper topography by FEPA grade, P80 to P2500, "
                             "e.g. P400 (closed-coat silicon carbide, as in Thesis Ch 4.3)")
    parser.add_argument("--unit", metavar="UNIT",
                        help="height (and size) unit of a file that does not state it, e.g. um "
                             "(default: the file's own)")
    parser.add_argument("--size", metavar="LENGTH[,LENGTH]",
                        help="scan size x,y of a file that does not state it, e.g. 1mm,0.8mm "
                             "(one length: a square; default: the file's own)")
    parser.add_argument("--detrend", choices=_DETRENDS, default="slope",
                        help="detrending of the file read, a choice: none, height (the mean), "
                             "slope (a plane: a measured scan's tilt is not a surface feature "
                             "the ridge could touch) or curvature (a quadric) (default: "
                             "%(default)s)")


def surface_from_args(args, *, required: bool = False):
    """The SurfacePatch the flags name, or None (no surface flag given).

    Parameters
    ----------
    args : argparse.Namespace
        Parsed flags of :func:`add_surface_source`.
    required : bool
        Refuse a command line without a surface.
    """
    path = getattr(args, "file", None) or getattr(args, "topography", None)
    if path is not None and args.sandpaper is not None:
        raise InputError("give a topography file or --sandpaper GRADE, not both")
    if path is None and args.sandpaper is None:
        if required:
            raise InputError("give a topography FILE or --sandpaper GRADE (e.g. P400)")
        return None
    if args.sandpaper is not None:
        if args.unit or args.size:
            raise InputError("--unit and --size describe a file; a --sandpaper topography is "
                             "generated in SI")
        from ..surface.sandpaper import sandpaper_topography

        return sandpaper_topography(args.sandpaper)
    from ..surface.topography import read_topography

    sizes = None
    if args.size:
        parts = [p for p in args.size.split(",")]
        if len(parts) not in (1, 2):
            raise InputError(f"--size = {args.size!r}: expected one length (a square) or two, "
                             "x,y, e.g. 1mm,0.8mm")
        sizes = tuple(float(quantity(p, "--size", "m")) for p in parts * (3 - len(parts)))
    return read_topography(path, unit=args.unit, physical_sizes=sizes, detrend=args.detrend)


def summits_from_args(args, *, required: bool = False):
    """The SummitLadder of the surface the flags name (a sandpaper grade's is generated once
    per process, ``api.sandpaper_summits``), or None (no surface flag given).

    Parameters
    ----------
    args : argparse.Namespace
        Parsed flags of :func:`add_surface_source`.
    required : bool
        Refuse a command line without a surface.
    """
    from ..api import sandpaper_summits
    from ..models.finger_on_surface import SummitLadder

    path = getattr(args, "file", None) or getattr(args, "topography", None)
    if args.sandpaper is not None and path is None and not (args.unit or args.size):
        return sandpaper_summits(args.sandpaper)
    patch = surface_from_args(args, required=required)     # the checks of the flags
    return None if patch is None else SummitLadder(patch)


def summit_payload(result, ladder) -> dict:
    """The summit statistics of the rung a (scalar) rough-surface result used.

    Parameters
    ----------
    result : FingerSurfaceResult
        A one-load result of ``finger_on_surface``.
    ladder : SummitLadder
        The ladder it was computed on.
    """
    j = int(ladder.rung_for(float(np.ravel(result.summit_scale)[0])))
    stats = ladder.rung(j).statistics(j)
    stats["in_contact"] = float(np.ravel(result.summits_in_contact_scan)[0])
    return stats


def _predict_surface_rows(d: dict, units: dict) -> list[tuple[str, str]]:
    keys = ("friction_force", "apparent_contact_area", "ridge_contact_area", "real_contact_area",
            "contact_ratio", "relative_indentation", "mean_contact_radius",
            "summits_in_contact", "summits_in_contact_scan", "summit_density", "summit_scale",
            "separation", "adhesion_force", "apparent_load", "shear_strength")
    return [(k.replace("_", " "), format_quantity(d[k], units.get(k, ""))) for k in keys]


def print_surface_prediction(d: dict, units: dict, heading: str) -> None:
    """The table of a one-load rough-surface prediction.

    Parameters
    ----------
    d : dict
        ``FingerSurfaceResult.to_dict()`` with ``summits``.
    units : dict
        ``FingerSurfaceResult.units()``.
    heading : str
        The first line.
    """
    mu = d["friction_coefficient"]
    share = d["adhesion_friction_coefficient"] / mu if mu else float("nan")
    rows = [("friction coefficient", f"{mu:.3f}"),
            ("  adhesion part", f"{d['adhesion_friction_coefficient']:.3f}  ({share:.0%})"),
            ("  deformation part",
             f"{d['deformation_friction_coefficient']:.3f}  ({1 - share:.0%})")]
    rows += _predict_surface_rows(d, units)
    print(table(rows, heading))
    inp = d["inputs"]
    print(f"  note: {inp['scan_representation']}")
    if "calibration" in inp:
        print(f"  shear strength from the calibration: {inp['calibration']}")
    print(f"  valid: {'yes' if d['valid'] else 'NO'}")
    for w in d["warnings"]:
        print(f"  - {w}")


def run_topography(args) -> int:
    """``tactile topography``: statistics, power spectrum, summits and the contact at a load.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments, with ``argv`` (the command line after ``tactile``).
    """
    from ..api import predict_surface
    from ..surface.plots import hurst_exponent_estimate, plot_surface
    from ..surface.topography import power_spectrum, surface_statistics

    ladder = summits_from_args(args, required=True)
    patch = ladder.patch
    stats = surface_statistics(patch)
    q, c = power_spectrum(patch)
    hurst = hurst_exponent_estimate(q, c)
    load = quantity(args.load, "--load", "N")
    result, spots = predict_surface(ladder, load, skin=args.skin, hydration=hydration_of(args),
                                    return_contacts=True)
    payload = {"surface": {"name": patch.name, "source": patch.source,
                           "nb_grid_pts": list(patch.heights.shape),
                           "physical_sizes": list(patch.physical_sizes),
                           "periodic": bool(patch.periodic), "detrend": patch.detrend},
               "statistics": stats,
               "power_spectrum": {"wavevector": q, "psd": c, "hurst_exponent": hurst}}
    d = result.to_dict()
    d["summits"] = summit_payload(result, ladder)
    payload["prediction"] = d
    if args.plot:
        write_file(args.plot, plot_surface(patch, contacts=spots, spectrum=(q, c),
                                           title=f"{patch.name}: {spots['x'].size} contact "
                                                 f"spots in the scan at {load:g} N"))
        payload["plot"] = str(args.plot)
    if args.format == "json":
        emit_json(payload, args.argv)
        return 0
    rows = [("grid points", f"{patch.heights.shape[0]} x {patch.heights.shape[1]}"),
            ("scan size", f"{format_quantity(patch.physical_sizes[0], 'm')} x "
                          f"{format_quantity(patch.physical_sizes[1], 'm')}")]
    for key, unit in (("rms_height", "m"), ("mean_absolute_height", "m"),
                      ("peak_to_valley", "m"), ("rms_slope", ""), ("rms_curvature", "1/m"),
                      ("skewness", ""), ("kurtosis", "")):
        if key in stats:
            rows.append((key.replace("_", " "), format_quantity(stats[key], unit)))
    rows.append(("Hurst exponent (PSD slope)", f"{hurst:.2f}"))
    sm = d["summits"]
    rows += [("summits (at the contact scale)", f"{sm['count']} in the scan, density "
                                                f"{format_quantity(sm['density'], '1/m^2')}"),
             ("summit radius (median)", format_quantity(sm.get("radius_median", np.nan), "m")),
             ("summit heights (mean, sd)",
              f"{format_quantity(sm.get('height_mean', np.nan), 'm')}, "
              f"{format_quantity(sm.get('height_std', np.nan), 'm')}")]
    print(table(rows, f"tactile topography: {patch.name} ({patch.source})"))
    print_surface_prediction(d, result.units(), f"at {load:g} N, skin {d['inputs']['skin']}")
    if args.plot:
        print(f"  plot: {args.plot}")
    return 0


def add_parsers(sub) -> None:
    """Register ``topography``.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommand registry of the ``tactile`` parser.
    """
    import argparse

    tp = sub.add_parser(
        "topography", help="a measured surface: statistics, spectrum, summits, contact",
        description="Read a topography (or generate a sandpaper), print its statistics, power "
                    "spectrum and summits, and the fingerpad's contact and friction on it at "
                    "a load; --plot draws the surface and the contact spots.",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="Examples:\n  tactile topography --sandpaper P400 --skin damp --format json\n"
               "  tactile topography scan.x3p --load 0.5N --plot spots.png\n"
               "  tactile topography heights.txt --unit um --size 1mm,1mm --detrend curvature")
    add_surface_source(tp, positional=True)
    tp.add_argument("--load", "--normal-load", dest="load", default="1N", metavar="FORCE",
                    help="normal load on the fingerpad, e.g. 0.5N (default: %(default)s)")
    add_skin_state(tp)
    tp.add_argument("--plot", metavar="FILE.png",
                    help="write a picture of the heights, the contact spots and the power "
                         "spectrum")
    add_format(tp)
    tp.set_defaults(run=run_topography)
