"""The ``tactile`` command line.

Every quantity flag takes a number with its unit (``5um``, ``20mN/m``, ``1N``); JSON output is
SI and carries ``version`` and ``command``. Errors in the input print one line naming the
parameter, the value and the valid range, and exit with status 2.
"""

from __future__ import annotations

import argparse
import json
import shlex
import sys
from collections.abc import Sequence

import numpy as np

from . import __version__
from .units import InputError, as_si, parse_range

__all__ = ["main"]


def _q(text, flag, unit, **kw):
    return as_si(text, flag, unit, **kw)


def _qty_or_range(text, flag, unit):
    if ":" in text:
        return parse_range(text, flag, unit)
    return as_si(text, flag, unit)


def _json_value(v):
    arr = np.asarray(v)
    if arr.dtype.kind in "fc":
        if arr.ndim == 0:
            return float(arr) if np.isfinite(arr) else None
        return [float(x) if np.isfinite(x) else None for x in arr.ravel().tolist()]
    if arr.dtype.kind == "b":
        return bool(arr) if arr.ndim == 0 else arr.ravel().tolist()
    return v


def _emit_json(payload: dict, argv: Sequence[str]) -> None:
    payload = {**payload, "version": __version__,
               "command": "tactile " + " ".join(shlex.quote(a) for a in argv)}
    json.dump(payload, sys.stdout, indent=2, default=_json_value)
    sys.stdout.write("\n")


_SCALES = {"m": [(1.0, "m"), (1e-3, "mm"), (1e-6, "um"), (1e-9, "nm")],
           "m^2": [(1.0, "m^2"), (1e-6, "mm^2"), (1e-12, "um^2")],
           "N": [(1.0, "N"), (1e-3, "mN"), (1e-6, "uN")],
           "Pa": [(1e9, "GPa"), (1e6, "MPa"), (1e3, "kPa"), (1.0, "Pa")],
           "N/m": [(1.0, "N/m"), (1e-3, "mN/m")]}


def _fmt(value: float, unit: str = "") -> str:
    """A value with a readable SI prefix (``5 um``, ``1.86 MPa``)."""
    v = float(value)
    if not np.isfinite(v):
        return "nan"
    scales = _SCALES.get(unit)
    if not scales:
        return f"{v:.4g}" + (f" {unit}" if unit and unit != "1" else "")
    for scale, name in scales:
        if abs(v) >= scale * 0.99995:
            return f"{v / scale:.4g} {name}"
    scale, name = scales[-1]
    return f"{v / scale:.4g} {name}"


def _table(rows: list[tuple[str, str]], title: str = "") -> str:
    width = max(len(k) for k, _ in rows)
    lines = [title] if title else []
    lines += [f"  {k:<{width}}  {v}" for k, v in rows]
    return "\n".join(lines)


# -- commands -----------------------------------------------------------------------------------


def _cmd_predict(args, argv):
    from .api import predict

    kwargs = {}
    if args.tip_radius is not None:
        kwargs["tip_radius"] = _q(args.tip_radius, "--tip-radius", "m")
    if args.spacing is not None:
        kwargs["spacing"] = _q(args.spacing, "--spacing", "m")
    if args.tip_radius is None and args.spacing is None and args.texture is None:
        raise InputError("give --tip-radius and --spacing, or --texture NAME "
                         "(see 'tactile presets')")
    law_params = {}
    if args.shear_law:
        for key, unit in (("intrinsic_shear_strength", "Pa"), ("pressure_coefficient", ""),
                          ("viscosity", "Pa*s"), ("sliding_velocity", "m/s"),
                          ("film_thickness", "m")):
            val = getattr(args, key)
            if val is not None:
                law_params[key] = _q(val, "--" + key.replace("_", "-"), unit,
                                     min_inclusive=True)
    result = predict(
        normal_load=_q(args.load, "--load", "N"), texture=args.texture, skin=args.skin,
        work_of_adhesion=None if args.work_of_adhesion is None else _q(
            args.work_of_adhesion, "--work-of-adhesion", "N/m", min_inclusive=True),
        shear_strength=None if args.shear_strength is None else _q(
            args.shear_strength, "--shear-strength", "Pa", min_inclusive=True),
        shear_law=args.shear_law,
        loss_fraction=None if args.loss_fraction is None else _q(
            args.loss_fraction, "--loss-fraction", "", minimum=0.0, maximum=1.0,
            min_inclusive=True),
        finger=args.finger, deformation_load=args.deformation_load, **kwargs, **law_params)
    d = result.to_dict()
    if args.samples:
        from .api import _resolve_finger
        from .variability import prediction_band

        inp = d["inputs"]
        band = prediction_band(inp["tip_radius"], inp["spacing"], inp["normal_load"],
                               samples=args.samples, seed=args.seed,
                               shear_strength=inp.get("shear_strength") if inp["shear_law"]
                               == "constant" else None,
                               work_of_adhesion=inp["work_of_adhesion"],
                               loss_fraction=inp["loss_fraction"],
                               finger=_resolve_finger(args.finger))
        d["friction_coefficient_band"] = {"median": float(band.median), "p05": float(band.p05),
                                          "p95": float(band.p95), "samples": args.samples,
                                          "seed": args.seed, "varied": list(band.parameters)}
    if args.format == "json":
        _emit_json(d, argv)
        return 0
    units = result.units()
    mu = d["friction_coefficient"]
    share = d["adhesion_friction_coefficient"] / mu if mu else float("nan")
    rows = [
        ("friction coefficient", f"{mu:.3f}"),
        ("  adhesion part", f"{d['adhesion_friction_coefficient']:.3f}  ({share:.0%})"),
        ("  deformation part", f"{d['deformation_friction_coefficient']:.3f}  ({1 - share:.0%})"),
    ]
    for key in ("friction_force", "apparent_contact_area", "ridge_contact_area",
                "real_contact_area", "contact_ratio", "relative_indentation",
                "asperity_contact_radius", "asperity_indentation", "asperity_modulus",
                "asperities_in_contact", "adhesion_force", "apparent_load", "shear_strength"):
        rows.append((key.replace("_", " "), _fmt(d[key], units.get(key, ""))))
    inp = d["inputs"]
    title = (f"tactile predict: R = {_fmt(inp['tip_radius'], 'm')}, spacing = "
             f"{_fmt(inp['spacing'], 'm')}, F = {_fmt(inp['normal_load'], 'N')}, skin "
             f"{inp['skin']} (W12 = {_fmt(inp['work_of_adhesion'], 'N/m')}), beta = "
             f"{inp['loss_fraction']:g}, finger {inp['finger']}")
    print(_table(rows, title))
    if "calibration" in inp:
        print(f"  shear strength from the default calibration: {inp['calibration']}")
    if "friction_coefficient_band" in d:
        b = d["friction_coefficient_band"]
        print(f"  population band ({b['samples']} draws, seed {b['seed']}): median "
              f"{b['median']:.3f}, 5-95% {b['p05']:.3f}-{b['p95']:.3f}")
    print(f"  valid: {'yes' if d['valid'] else 'NO'}")
    for w in d["warnings"]:
        print(f"  - {w}")
    return 0


def _cmd_skin_modulus(args, argv):
    from .skin import skin_preset

    skin = skin_preset(args.skin_preset)
    a = _qty_or_range(args.length_scale, "--length-scale", "m")
    e = skin.effective_modulus(a)
    x = skin.local_exponent(a)
    payload = {"length_scale": a, "effective_modulus": e, "local_exponent": x,
               "inputs": {"skin_preset": skin.name, "source": skin.source}}
    if args.band:
        lo, hi = skin.modulus_band(a)
        payload["effective_modulus_min"] = lo
        payload["effective_modulus_max"] = hi
    if args.format == "json":
        _emit_json(payload, argv)
        return 0
    print(f"tactile skin modulus: {skin.name} (Eq 2.9-2.10; {skin.source})")
    head = f"  {'length scale':>14}  {'E*_eff':>12}  {'d lnE/d lna':>11}"
    if args.band:
        head += f"  {'band min':>12}  {'band max':>12}"
    print(head)
    for i, (ai, ei, xi) in enumerate(zip(np.atleast_1d(a), np.atleast_1d(e),
                                         np.atleast_1d(x), strict=True)):
        line = f"  {_fmt(ai, 'm'):>14}  {_fmt(ei, 'Pa'):>12}  {xi:>11.3f}"
        if args.band:
            line += (f"  {_fmt(np.atleast_1d(lo)[i], 'Pa'):>12}  "
                     f"{_fmt(np.atleast_1d(hi)[i], 'Pa'):>12}")
        print(line)
    return 0


def _cmd_skin_contact(args, argv):
    from .skin import skin_preset

    skin = skin_preset(args.skin_preset)
    r = _qty_or_range(args.probe_radius, "--probe-radius", "m")
    f = _qty_or_range(args.load, "--load", "N")
    res = skin.contact(r, f)
    payload = {"contact_radius": res.contact_radius, "indentation": res.indentation,
               "effective_modulus": res.effective_modulus, "valid": res.valid,
               "warnings": res.warnings,
               "inputs": {"probe_radius": r, "normal_load": f, "skin_preset": skin.name}}
    if args.format == "json":
        _emit_json(payload, argv)
        return 0
    print(f"tactile skin contact: sphere on {skin.name} with E*_eff(a) (Paper B Fig 8)")
    rr, ff = np.broadcast_arrays(np.atleast_1d(r), np.atleast_1d(f))
    warns = res.warnings if np.ndim(res.contact_radius) else [res.warnings]
    print(f"  {'radius':>10}  {'load':>10}  {'a':>10}  {'delta':>10}  {'E*_eff':>10}  valid")
    for i in range(rr.size):
        a = np.atleast_1d(res.contact_radius)[i]
        d = np.atleast_1d(res.indentation)[i]
        e = np.atleast_1d(res.effective_modulus)[i]
        ok = "yes" if not any(w.startswith("invalid") for w in warns[i]) else "NO"
        print(f"  {_fmt(rr[i], 'm'):>10}  {_fmt(ff[i], 'N'):>10}  {_fmt(a, 'm'):>10}  "
              f"{_fmt(d, 'm'):>10}  {_fmt(e, 'Pa'):>10}  {ok}")
        for w in warns[i]:
            print(f"      - {w}")
    return 0


def _cmd_probe(args, argv):
    from .bodies import PROBE_CASES, skin_condition
    from .models.probe_on_skin import probe_on_forearm

    if args.case is not None:
        cases = {c.case: c for c in PROBE_CASES}
        if args.case not in cases:
            raise InputError(f"--case = {args.case} is unknown: expected 1 to {len(cases)} "
                             f"(Thesis Table 2.2)")
        case = cases[args.case]
        radius = case.probe_radius
        loads = np.geomspace(case.load_min, case.load_max, args.points)
        skin_name = case.skin
    else:
        if args.probe_radius is None or args.load_range is None:
            raise InputError("give --probe-radius and --load-range, or --case N (Table 2.2)")
        radius = _q(args.probe_radius, "--probe-radius", "m")
        loads = parse_range(args.load_range, "--load-range", "N", default_count=args.points,
                            log=True)
        skin_name = args.skin
    cond = skin_condition(skin_name)
    w = cond.work_of_adhesion if args.work_of_adhesion is None else _q(
        args.work_of_adhesion, "--work-of-adhesion", "N/m", min_inclusive=True)
    res = probe_on_forearm(
        radius, loads, shear_strength=_q(args.shear_strength, "--shear-strength", "Pa",
                                         min_inclusive=True),
        loss_fraction=_q(args.loss_fraction, "--loss-fraction", "", minimum=0.0, maximum=1.0,
                         min_inclusive=True),
        work_of_adhesion=w, skin=args.skin_preset, laws=args.laws, adhesion=args.adhesion)
    payload = {"loads": res.normal_load, "apparent_contact_area": res.apparent_contact_area,
               "real_contact_area": res.real_contact_area, "friction_force": res.friction_force,
               "friction_coefficient": res.friction_coefficient, "exponent_n": res.exponent_n,
               "coefficient_k": res.coefficient_k, "macro_coefficient": res.macro_coefficient,
               "macro_exponent": res.macro_exponent, "meso_coefficient": res.meso_coefficient,
               "meso_exponent": res.meso_exponent, "plateau_radius": res.plateau_radius,
               "valid": res.valid, "warnings": res.warnings,
               "inputs": {**res.inputs, "skin_condition": cond.name, "case": args.case}}
    if args.format == "json":
        _emit_json(payload, argv)
        return 0
    print(f"tactile probe: R0 = {_fmt(radius, 'm')} on the forearm ({args.skin_preset}), skin "
          f"{cond.name} (W12 = {_fmt(w, 'N/m')}), tau = {_fmt(res.inputs['shear_strength'], 'Pa')}"
          f", beta = {res.inputs['loss_fraction']:g}")
    print(f"  power laws ({args.laws}): E0 = {res.macro_coefficient:.4g} a^{res.macro_exponent:.3f},"
          f" Ei = {res.meso_coefficient:.4g} a^{res.meso_exponent:.3f} (SI), R_i = "
          f"{_fmt(res.plateau_radius, 'm')}")
    print(f"  F_mu = k F^n over {_fmt(loads[0], 'N')} - {_fmt(loads[-1], 'N')}: "
          f"k = {res.coefficient_k:.4g}, n = {res.exponent_n:.3f}")
    print(f"  {'load':>10}  {'A0':>11}  {'A_real':>11}  {'F_mu':>10}  {'mu':>6}")
    step = max(1, len(loads) // 10)
    for i in list(range(0, len(loads), step)) + ([len(loads) - 1] if (len(loads) - 1) % step
                                                  else []):
        print(f"  {_fmt(loads[i], 'N'):>10}  {_fmt(res.apparent_contact_area[i], 'm^2'):>11}  "
              f"{_fmt(res.real_contact_area[i], 'm^2'):>11}  "
              f"{_fmt(res.friction_force[i], 'N'):>10}  {res.friction_coefficient[i]:>6.3f}")
    warns = sorted({w for ws in res.warnings for w in ws})
    print(f"  valid at every load: {'yes' if np.all(res.valid) else 'NO'}")
    for w in warns:
        print(f"  - {w} (at some loads)")
    return 0


def _cmd_validate(args, argv):
    from .report import CHECKS, run_checks, write_report

    specs = CHECKS
    if args.only:
        wanted = [w.strip() for w in args.only.split(",") if w.strip()]
        known = {c.id for c in CHECKS}
        unknown = [w for w in wanted if w not in known and not any(
            c.id.startswith(w) for c in CHECKS)]
        if unknown:
            raise InputError(f"--only = {', '.join(unknown)} matches no check id (see the ids in "
                             f"validation.json; a prefix such as 'skin.' selects a group)")
        specs = [c for c in CHECKS if any(c.id == w or c.id.startswith(w) for w in wanted)]
    command = "tactile " + " ".join(shlex.quote(a) for a in argv)
    try:
        from tqdm import tqdm
        bar = tqdm(total=len(specs) + 8, desc="tactile validate", unit="step", file=sys.stderr,
                   disable=None if not args.progress else False)
    except ImportError:  # pragma: no cover - tqdm is a dependency
        bar = None

    def tick(name):
        if bar is not None:
            bar.set_postfix_str(name[:40])
            bar.update(1)

    results = run_checks(specs, progress=tick)
    html_path, json_path = write_report(args.output, results, command=command,
                                        version=__version__, figures_progress=tick)
    if bar is not None:
        bar.close()
    failing = [r for r in results if not r.agrees]
    if args.format == "json":
        _emit_json({"checks": [r.as_json() for r in results], "agrees": not failing,
                    "report": str(html_path), "validation_json": str(json_path)}, argv)
    else:
        print(f"tactile validate: {len(results) - len(failing)} of {len(results)} checks agree "
              f"with the thesis")
        print(f"  report: {html_path}")
        print(f"  checks: {json_path}")
        if failing:
            print(f"  {len(failing)} checks do not agree (the notes in the report say why):")
            for r in failing:
                unit = f" {r.unit}" if r.unit != "1" else ""
                print(f"  - {r.id}: computed {r.computed:.4g}{unit}; published "
                      f"{r.published.text} ({r.published.source})")
    return 1 if failing else 0


def _cmd_presets(args, argv):
    from .bodies import FINGER_PRESETS, SKIN_CONDITIONS, TEXTURE_PRESETS
    from .skin import SKIN_PRESETS

    payload = {
        "textures": {k: {"tip_radius": t.tip_radius, "spacing": t.spacing,
                         "asperity_height": t.asperity_height, "saddle_height": t.saddle_height,
                         "material": t.material, "source": t.source}
                     for k, t in TEXTURE_PRESETS.items()},
        "fingers": {k: {"radius": f.radius, "area_exponent": f.area_exponent,
                        "modulus_at_1N": f.modulus_at_1N, "ridge_density": f.ridge_density,
                        "ridge_half_width": f.ridge_half_width,
                        "micro_coefficient": f.micro_coefficient,
                        "micro_exponent": f.micro_exponent, "source": f.source}
                    for k, f in FINGER_PRESETS.items()},
        "skin_conditions": {k: {"work_of_adhesion": c.work_of_adhesion, "source": c.source}
                            for k, c in SKIN_CONDITIONS.items()},
        "skin_presets": {k: {"thicknesses": s.thicknesses, "moduli": s.moduli,
                             "substrate_modulus": s.substrate_modulus,
                             "layers": s.layer_names, "source": s.source}
                         for k, s in SKIN_PRESETS.items()},
    }
    if args.format == "json":
        _emit_json(payload, argv)
        return 0
    print("textures (tip radius, spacing, asperity / saddle height):")
    for k, t in TEXTURE_PRESETS.items():
        print(f"  {k:<9} R = {_fmt(t.tip_radius, 'm'):>7}  spacing = {_fmt(t.spacing, 'm'):>7}"
              f"  h = {_fmt(t.asperity_height, 'm'):>6} / {_fmt(t.saddle_height, 'm'):>6}"
              f"  {t.material}; {t.source}")
    print("fingers:")
    for k, f in FINGER_PRESETS.items():
        print(f"  {k}: R0 = {_fmt(f.radius, 'm')}, n = {f.area_exponent}, E(1 N) = "
              f"{_fmt(f.modulus_at_1N, 'Pa')}, ridges {f.ridge_density / 1e3:g}/mm x "
              f"{_fmt(f.ridge_half_width, 'm')}; {f.source}")
    print("skin conditions (--skin):")
    for k, c in SKIN_CONDITIONS.items():
        print(f"  {k:<9} W12 = {_fmt(c.work_of_adhesion, 'N/m')}; {c.source}")
    print("skin presets (--skin-preset): " + ", ".join(SKIN_PRESETS))
    return 0


# -- parser -------------------------------------------------------------------------------------


def _add_format(p):
    p.add_argument("--format", choices=("table", "json"), default="table",
                   help="output format (default: table); JSON is SI and carries 'version'")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="tactile",
        description="Predict and explain the friction a finger feels on a surface "
                    "(mechanistic model after van Kuilenburg's thesis). Quantities take "
                    "units: 5um, 20mN/m, 1N, 47kPa.",
        epilog="Examples:\n  tactile validate\n  tactile predict --texture R5-L50\n"
               "  tactile predict --tip-radius 5um --spacing 50um --load 1N --format json\n"
               "  tactile skin modulus --length-scale 1um:10mm:13\n"
               "  tactile probe --case 6",
        formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--version", action="version", version=f"tactile {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")

    p = sub.add_parser("predict", help="fingerpad on a regular texture (Ch 3, Paper C)",
                       description="Coefficient of friction of the fingerpad on a texture of "
                                   "spherically-tipped asperities, split into adhesion and "
                                   "deformation (Eq 3.2-3.9).")
    p.add_argument("--tip-radius", metavar="LENGTH", help="asperity tip radius, e.g. 5um")
    p.add_argument("--spacing", metavar="LENGTH", help="asperity spacing, e.g. 50um")
    p.add_argument("--load", default="1N", metavar="FORCE", help="normal load (default 1N)")
    p.add_argument("--texture", metavar="NAME",
                   help="texture preset (R2-L20, R5-L20, R5-L50, R5-L100, R10-L100, R20-L200, "
                        "m1-m4, TPU1-TPU4); explicit flags override it")
    p.add_argument("--skin", default="normal", metavar="STATE",
                   help="cleaned | normal | hydrated (sets W12 = 0 / 20 / 100 mN/m)")
    p.add_argument("--work-of-adhesion", metavar="ENERGY", help="W12, overrides --skin")
    p.add_argument("--shear-strength", metavar="PRESSURE",
                   help="constant interfacial shear strength (default: the calibration on "
                        "the thesis measurements)")
    p.add_argument("--shear-law", choices=("pressure", "viscous"),
                   help="pressure: tau0 + alpha p (Paper A Eq 12); viscous: eta v / t "
                        "(Paper A Eq 11)")
    p.add_argument("--intrinsic-shear-strength", metavar="PRESSURE", help="tau0 (pressure law)")
    p.add_argument("--pressure-coefficient", metavar="NUMBER", help="alpha (pressure law)")
    p.add_argument("--viscosity", metavar="VISCOSITY", help="lipid viscosity (viscous law)")
    p.add_argument("--sliding-velocity", metavar="VELOCITY", help="sliding velocity (viscous)")
    p.add_argument("--film-thickness", metavar="LENGTH", help="lipid film thickness (viscous)")
    p.add_argument("--loss-fraction", metavar="NUMBER", help="viscoelastic loss fraction beta "
                                                            "(default 0.55)")
    p.add_argument("--finger", default="thesis-index",
                   help="fingerpad preset, or a finger file (.toml) from tactile finger-profile")
    p.add_argument("--samples", type=int, default=0,
                   help="Monte Carlo draws for a population band (median, 5-95%%) of mu")
    p.add_argument("--seed", type=int, default=None, help="seed of the Monte Carlo draws")
    p.add_argument("--deformation-load", choices=("applied", "apparent"), default="applied",
                   help="load in the deformation term: F as printed in Eq 3.9 (default) or "
                        "the total apparent load")
    _add_format(p)
    p.set_defaults(func=_cmd_predict)

    skin = sub.add_parser("skin", help="layered-skin modulus and contact (Ch 2.2, Paper B)")
    skin.set_defaults(help_parser=skin)
    skin_sub = skin.add_subparsers(dest="skin_command", metavar="SUBCOMMAND")
    sm = skin_sub.add_parser("modulus", help="E*_eff(a) and its local exponent (Eq 2.9-2.10)")
    sm.add_argument("--length-scale", required=True, metavar="LENGTH[:STOP:COUNT]",
                    help="contact length scale, or a range, e.g. 1um or 1um:10mm:13")
    sm.add_argument("--skin-preset", default="forearm-dry", help="forearm-dry | forearm-wet")
    sm.add_argument("--band", action="store_true",
                    help="also the envelope over the Paper B Table 2 ranges")
    _add_format(sm)
    sm.set_defaults(func=_cmd_skin_modulus)
    sc = skin_sub.add_parser("contact", help="sphere on layered skin (Paper B Fig 8)")
    sc.add_argument("--probe-radius", required=True, metavar="LENGTH[:STOP:COUNT]")
    sc.add_argument("--load", required=True, metavar="FORCE[:STOP:COUNT]")
    sc.add_argument("--skin-preset", default="forearm-dry", help="forearm-dry | forearm-wet")
    _add_format(sc)
    sc.set_defaults(func=_cmd_skin_contact)

    pr = sub.add_parser("probe", help="smooth sphere on the forearm (Ch 2.2-2.3)",
                        description="Friction force against load for a smooth spherical probe "
                                    "on the volar forearm and the exponent n of F_mu = k F^n.")
    pr.add_argument("--probe-radius", metavar="LENGTH")
    pr.add_argument("--load-range", metavar="START:STOP[:COUNT]", help="e.g. 0.01N:2N")
    pr.add_argument("--case", type=int, help="a literature case of Table 2.2 (1-9)")
    pr.add_argument("--skin", default="normal", help="cleaned | normal | hydrated")
    pr.add_argument("--work-of-adhesion", metavar="ENERGY", help="W12, overrides --skin")
    pr.add_argument("--shear-strength", default="10kPa", metavar="PRESSURE",
                    help="interfacial shear strength (default 10kPa, within the 5-25 kPa of "
                         "Adams et al., Paper A)")
    pr.add_argument("--loss-fraction", default="0.3", help="beta (default 0.3; 0.24-0.43, Ch 2.3)")
    pr.add_argument("--skin-preset", default="forearm-dry")
    pr.add_argument("--laws", choices=("fitted", "thesis"), default="fitted",
                    help="power laws fitted to E*_eff over the scales in use (default) or the "
                         "Ch 2.3 constants read in SI")
    pr.add_argument("--adhesion", choices=("macro", "none"), default="macro",
                    help="JKR on the whole probe (default) or none")
    pr.add_argument("--points", type=int, default=50, help="loads in the range (default 50)")
    _add_format(pr)
    pr.set_defaults(func=_cmd_probe)

    va = sub.add_parser("validate", help="reproduce the thesis: checks, figures, HTML report",
                        description="Recompute every published number the model computes, "
                                    "compare it with the thesis at its printed precision, "
                                    "regenerate the figures and write a self-contained HTML "
                                    "report and validation.json. Exit status 0 when every check "
                                    "agrees, 1 when any does not.")
    va.add_argument("--output", default="tactile-validation", metavar="DIR",
                    help="directory for report.html and validation.json "
                         "(default ./tactile-validation)")
    va.add_argument("--only", metavar="IDS", help="comma-separated check ids or id prefixes")
    va.add_argument("--progress", action="store_true",
                    help="show the progress bar even when stderr is not a terminal")
    _add_format(va)
    va.set_defaults(func=_cmd_validate)

    from .cli_measurement import add_measurement_parsers

    add_measurement_parsers(sub, _add_format)

    from .cli_design import add_design_parsers

    add_design_parsers(sub, _add_format)

    ps = sub.add_parser("presets", help="list the bundled textures, fingers and skin presets")
    _add_format(ps)
    ps.set_defaults(func=_cmd_presets)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``tactile`` command."""
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        getattr(args, "help_parser", parser).print_help(sys.stderr)
        return 2
    try:
        if getattr(args, "needs_emit", False):
            return int(args.func(args, argv, _emit_json, __version__) or 0)
        return int(args.func(args, argv) or 0)
    except InputError as exc:
        print(f"tactile: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
