"""``tactile stresses``: the stress field under a probe sliding on skin (Hamilton 1983)."""

from __future__ import annotations

import dataclasses
import io

import numpy as np

from ._args import add_format, quantity, quantity_or_range
from ._output import emit_json, format_quantity, table, write_file

__all__ = ["add_parsers", "run_stresses"]

#: Names of the three maxima in the table, with their result-key prefixes.
_MAXIMA = (("von Mises", "max_von_mises"), ("max shear (Tresca)", "max_shear"),
           ("max principal (tensile)", "max_principal"))


def _q(value: float, unit: str) -> str:
    """A quantity for the table; an exact zero (a point on the surface or the axis) as 0."""
    return "0" if value == 0 else format_quantity(value, unit)


def _profile(x: float, y: float, depth, a: float, p0: float, mu: float, nu: float) -> dict:
    """Von Mises, Tresca and principal stresses along ``depth`` under (x, y)."""
    from ..contact import stress_field

    d = np.atleast_1d(np.asarray(depth, dtype=float))
    f = stress_field(x, y, d, a, p0, mu, nu)
    return {"x": x, "y": y, "depth": d, "von_mises_stress": np.atleast_1d(f.von_mises),
            "max_shear_stress": np.atleast_1d(f.max_shear),
            "principal_stresses": np.atleast_2d(f.principal_stresses)}


def _contour_png(a: float, p0: float, mu: float, nu: float, best) -> bytes:
    """PNG of the von Mises stress / p0 in the x-z plane (y = 0), depth downwards."""
    from matplotlib.figure import Figure

    from ..contact import stress_field

    x = np.linspace(-2.0, 2.0, 241)
    z = np.linspace(0.0, 2.0, 121)
    xx, zz = np.meshgrid(x, z)
    vm = np.asarray(stress_field(xx * a, 0.0, zz * a, a, p0, mu, nu).von_mises) / p0
    fig = Figure(figsize=(8, 4.6))
    ax = fig.subplots()
    filled = ax.contourf(xx, zz, vm, levels=24, cmap="viridis")
    ax.contour(xx, zz, vm, levels=12, colors="white", linewidths=0.4, alpha=0.6)
    fig.colorbar(filled, ax=ax, label="von Mises stress / p0")
    ax.plot([-1, 1], [0, 0], color="C3", lw=4, solid_capstyle="butt", label="contact")
    ax.plot(best.max_von_mises_x / a, best.max_von_mises_depth / a, "x", color="C3", ms=9,
            mew=2, label=f"maximum {best.max_von_mises_stress / p0:.3f} p0")
    ax.set_xlim(x[0], x[-1])
    ax.set_ylim(z[-1], z[0])
    ax.set_xlabel("x / a (sliding direction ->)")
    ax.set_ylabel("depth / a")
    ax.set_title(f"Sliding Hertz contact (Hamilton 1983): mu = {mu:g}, nu = {nu:g}, "
                 f"a = {format_quantity(a, 'm')}, p0 = {format_quantity(p0, 'Pa')}")
    ax.legend(loc="lower right", fontsize=8)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110, bbox_inches="tight",
                metadata={"Software": "tactile-friction"})
    return buf.getvalue()


def run_stresses(args) -> int:
    """``tactile stresses``: maxima of the stress field of a sliding Hertz contact, a depth
    profile under the von Mises maximum and a contour map.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments, with ``argv`` (the command line after ``tactile``).
    """
    from ..contact import (
        hertz_contact_radius,
        hertz_max_pressure,
        max_stresses,
        max_surface_tensile_stress,
        trailing_edge_von_mises_shear_stress,
    )

    radius = float(quantity(args.probe_radius, "--probe-radius", "m"))
    modulus = float(quantity(args.modulus, "--modulus", "Pa"))
    load = float(quantity(args.load, "--load", "N"))
    mu = float(quantity(args.friction_coefficient, "--friction-coefficient", "",
                        min_inclusive=True))
    nu = float(quantity(args.poisson, "--poisson", "", minimum=-1.0, maximum=0.5))
    depth = None if args.depth is None else quantity_or_range(args.depth, "--depth", "m", min_inclusive=True)
    a = float(hertz_contact_radius(radius, load, modulus))
    p0 = float(hertz_max_pressure(load, a))
    best = max_stresses(a, p0, mu, nu)
    payload = {"max_pressure": p0, "contact_radius": a, **dataclasses.asdict(best),
               "max_surface_tensile_stress": float(max_surface_tensile_stress(load, a, mu, nu)),
               "trailing_edge_von_mises_shear_stress": float(
                   trailing_edge_von_mises_shear_stress(load, a, mu, nu))}
    if depth is not None:
        payload["profile"] = _profile(best.max_von_mises_x, best.max_von_mises_y, depth, a, p0,
                                      mu, nu)
    if args.plot:
        write_file(args.plot, _contour_png(a, p0, mu, nu, best))
        payload["plot"] = str(args.plot)
    payload["inputs"] = {"probe_radius": radius, "reduced_modulus": modulus,
                         "normal_load": load, "friction_coefficient": mu, "poisson": nu}
    if args.format == "json":
        emit_json(payload, args.argv)
        return 0
    rows = [("contact radius a", format_quantity(a, "m")),
            ("max pressure p0", format_quantity(p0, "Pa"))]
    for name, key in _MAXIMA:
        rows.append((name, f"{format_quantity(payload[key + '_stress'], 'Pa')}  "
                           f"({payload[key + '_stress'] / p0:.3f} p0) at depth "
                           f"{_q(payload[key + '_depth'], 'm')}, x = "
                           f"{_q(payload[key + '_x'], 'm')}, y = {_q(payload[key + '_y'], 'm')}"))
    rows += [("Paper A Eq 7 (trailing edge sigma_x)",
              format_quantity(payload["max_surface_tensile_stress"], "Pa")),
             ("Paper A Eq 8 (trailing edge sqrt(J2))",
              format_quantity(payload["trailing_edge_von_mises_shear_stress"], "Pa"))]
    print(table(rows, f"tactile stresses: sphere R = {format_quantity(radius, 'm')}, E* = "
                      f"{format_quantity(modulus, 'Pa')}, F = {format_quantity(load, 'N')}, "
                      f"mu = {mu:g}, nu = {nu:g} (Hamilton 1983; x along the sliding "
                      f"direction, trailing edge at x = -a)"))
    if "profile" in payload:
        prof = payload["profile"]
        print(f"  profile under the von Mises maximum (x = {_q(prof['x'], 'm')}, "
              f"y = {_q(prof['y'], 'm')}):")
        print(f"  {'depth':>10}  {'von Mises':>10}  {'max shear':>10}  {'sigma_1':>10}  "
              f"{'sigma_2':>10}  {'sigma_3':>10}")
        for i, d in enumerate(prof["depth"]):
            cells = [d, prof["von_mises_stress"][i], prof["max_shear_stress"][i],
                     *prof["principal_stresses"][i]]
            units = ["m"] + ["Pa"] * 5
            print("  " + "  ".join(f"{format_quantity(v, u):>10}"
                                   for v, u in zip(cells, units, strict=True)))
    if args.plot:
        print(f"  plot: {args.plot}")
    return 0


def add_parsers(sub) -> None:
    """Add ``stresses`` to the ``tactile`` parser.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of the ``tactile`` parser.
    """
    import argparse

    st = sub.add_parser(
        "stresses", help="stress field under a sliding sphere (Hamilton 1983)",
        description="Exact stresses inside the skin under a sphere sliding with friction (Hertz "
                    "pressure plus mu times it along the sliding direction): the maxima of the "
                    "von Mises, Tresca shear and largest principal stress and where they sit "
                    "(depth below the surface; x from the contact centre, positive in the "
                    "sliding direction), a depth profile and a contour map.",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="Examples:\n"
               "  tactile stresses --probe-radius 11mm --modulus 47kPa --friction-coefficient 0.5\n"
               "  tactile stresses --probe-radius 8mm --modulus 100kPa --load 0.5N "
               "--friction-coefficient 1 --depth 0.1mm:2mm:20\n"
               "  tactile stresses --probe-radius 11mm --modulus 47kPa --friction-coefficient 0 "
               "--plot stresses.png --format json")
    st.add_argument("--probe-radius", required=True, metavar="LENGTH",
                    help="sphere radius, e.g. 11mm (required)")
    st.add_argument("--modulus", required=True, metavar="PRESSURE",
                    help="reduced modulus E* = E/(1 - nu^2) of the contact, e.g. 47kPa "
                         "(required)")
    st.add_argument("--load", "--normal-load", dest="load", default="1N", metavar="FORCE",
                    help="normal load, e.g. 0.5N (default: %(default)s)")
    st.add_argument("--friction-coefficient", required=True, metavar="NUMBER",
                    help="coefficient of friction mu, a plain number (required; 0 for "
                         "frictionless indentation)")
    st.add_argument("--poisson", default="0.49", metavar="NUMBER",
                    help="Poisson's ratio of the skin, a plain number from -1 to 0.5 "
                         "(default: %(default)s, Paper A)")
    st.add_argument("--depth", metavar="LENGTH[:STOP:COUNT]",
                    help="depths of a profile under the von Mises maximum: one length, a list "
                         "(0.1mm,0.5mm) or a range START:STOP:COUNT[:log], e.g. 0.1mm:2mm:20")
    st.add_argument("--plot", metavar="FILE.png",
                    help="write a contour map of the von Mises stress in the x-z plane")
    add_format(st)
    st.set_defaults(run=run_stresses)
