"""Model commands of ``tactile``: predict, skin modulus, skin contact, probe, presets."""

from __future__ import annotations

import numpy as np

from ..units import InputError, parse_range
from ._args import (
    add_calibration,
    add_finger,
    add_format,
    add_law_parameters,
    add_skin_state,
    hydration_of,
    integer,
    law_parameters,
    quantity,
    quantity_or_none,
    quantity_or_range,
)
from ._output import emit_json, format_quantity, number, table

__all__ = ["add_parsers", "run_predict", "run_presets", "run_probe", "run_skin_contact",
           "run_skin_modulus"]

_PREDICT_ROWS = ("friction_force", "apparent_contact_area", "ridge_contact_area",
                 "real_contact_area", "contact_ratio", "relative_indentation",
                 "asperity_contact_radius", "asperity_indentation", "asperity_modulus",
                 "asperities_in_contact", "adhesion_force", "apparent_load", "shear_strength")


def _predict_inputs(args, surface: bool = False) -> dict:
    """Keyword arguments of :func:`tactile_friction.predict` from the flags."""
    if surface:
        if args.tip_radius or args.spacing or args.texture:
            raise InputError("give a texture (--texture, or --tip-radius and --spacing) or a "
                             "surface (--topography FILE or --sandpaper GRADE), not both")
    elif args.tip_radius is None and args.spacing is None and args.texture is None:
        raise InputError("give --tip-radius and --spacing, or --texture NAME "
                         "(see 'tactile presets'), or --topography FILE or --sandpaper GRADE")
    kwargs = {"tip_radius": quantity_or_none(args.tip_radius, "--tip-radius", "m"),
              "spacing": quantity_or_none(args.spacing, "--spacing", "m")}
    kwargs = {k: v for k, v in kwargs.items() if v is not None}
    if args.shear_law == "constant" and args.shear_strength is None:
        raise InputError("--shear-law constant needs --shear-strength, e.g. 2MPa")
    if args.shear_law not in (None, "constant") and args.shear_strength is not None:
        raise InputError(f"--shear-strength is the constant law; give it or --shear-law "
                         f"{args.shear_law}, not both")
    return dict(kwargs, normal_load=quantity(args.load, "--load", "N"), texture=args.texture,
                skin=args.skin, shear_law=args.shear_law,
                work_of_adhesion=quantity_or_none(args.work_of_adhesion, "--work-of-adhesion",
                                                  "N/m", min_inclusive=True),
                shear_strength=quantity_or_none(args.shear_strength, "--shear-strength", "Pa",
                                                min_inclusive=True),
                loss_fraction=quantity_or_none(args.loss_fraction, "--loss-fraction", "",
                                               minimum=0.0, maximum=1.0, min_inclusive=True),
                finger=args.finger, deformation_load=args.deformation_load,
                calibration=args.calibration,
                hydration=hydration_of(args),
                countersurface=args.countersurface, shear_strength_at=args.shear_strength_at,
                countersurface_young_modulus=quantity_or_none(
                    args.countersurface_young_modulus, "--countersurface-young-modulus", "Pa"),
                countersurface_poisson_ratio=quantity_or_none(
                    args.countersurface_poisson, "--countersurface-poisson", "", minimum=0.0,
                    maximum=0.5, min_inclusive=True),
                **law_parameters(args))


def _countersurface_modulus(inp: dict):
    """Reduced modulus of the countersurface a prediction used (None: rigid)."""
    if "countersurface_young_modulus" not in inp:
        return None
    e, nu = inp["countersurface_young_modulus"], inp["countersurface_poisson_ratio"]
    return e / (1.0 - nu**2)


def _population_band(d: dict, args) -> dict:
    from ..variability import prediction_band

    inp = d["inputs"]
    band = prediction_band(inp["tip_radius"], inp["spacing"], inp["normal_load"],
                           samples=args.samples, seed=args.seed,
                           shear_strength=inp.get("shear_strength")
                           if inp["shear_law"] == "constant" else None,
                           work_of_adhesion=inp["work_of_adhesion"],
                           loss_fraction=inp["loss_fraction"], finger=args.finger,
                           calibration=args.calibration, skin=inp["skin"],
                           hydration=inp["hydration"],
                           countersurface_modulus=_countersurface_modulus(inp))
    return {"median": float(band.median), "p05": float(band.p05), "p95": float(band.p95),
            "samples": args.samples, "seed": args.seed, "varied": list(band.parameters)}


def run_predict(args) -> int:
    """``tactile predict``: fingerpad on a regular texture (Ch 3, Paper C).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments, with ``argv`` (the command line after ``tactile``).
    """
    from ..api import predict, predict_surface
    from .surface import print_surface_prediction, summit_payload, summits_from_args

    if args.topography or args.sandpaper:
        kwargs = _predict_inputs(args, surface=True)
        for key in ("tip_radius", "spacing", "texture"):
            kwargs.pop(key, None)
        if args.samples:
            raise InputError("--samples (a population band) is for regular textures; it is "
                             "not available with --topography or --sandpaper")
        ladder = summits_from_args(args)
        result = predict_surface(ladder, **kwargs)
        d = result.to_dict()
        d["summits"] = summit_payload(result, ladder)
        if args.format == "json":
            emit_json(d, args.argv)
            return 0
        inp = d["inputs"]
        print_surface_prediction(d, result.units(), (
            f"tactile predict: surface {inp['surface']}, F = "
            f"{format_quantity(inp['normal_load'], 'N')}, skin {inp['skin']} at "
            f"{inp['hydration']:g} AU (W12 = {format_quantity(inp['work_of_adhesion'], 'N/m')})"
            f", beta = {inp['loss_fraction']:.3g}, countersurface {inp['countersurface']}, "
            f"finger {inp['finger']}"))
        sm = d["summits"]
        print(f"  summits at the contact scale ({format_quantity(sm['curvature_scale'], 'm')}):"
              f" {sm['count']} in the scan, median radius "
              f"{format_quantity(sm['radius_median'], 'm')}, heights sd "
              f"{format_quantity(sm['height_std'], 'm')}")
        return 0
    result = predict(**_predict_inputs(args))
    d = result.to_dict()
    if args.samples:
        d["friction_coefficient_band"] = _population_band(d, args)
    if args.format == "json":
        emit_json(d, args.argv)
        return 0
    units = result.units()
    mu = d["friction_coefficient"]
    adh, dfm = d["adhesion_friction_coefficient"], d["deformation_friction_coefficient"]
    share = adh / mu if mu and adh is not None else None
    rows = [("friction coefficient", number(mu, ".3f")),
            ("  adhesion part", f"{number(adh, '.3f')}  ({number(share, '.0%')})"),
            ("  deformation part",
             f"{number(dfm, '.3f')}  ({number(None if share is None else 1 - share, '.0%')})")]
    rows += [(key.replace("_", " "), format_quantity(d[key], units.get(key, "")))
             for key in _PREDICT_ROWS]
    inp = d["inputs"]
    title = (f"tactile predict: R = {format_quantity(inp['tip_radius'], 'm')}, spacing = "
             f"{format_quantity(inp['spacing'], 'm')}, F = "
             f"{format_quantity(inp['normal_load'], 'N')}, skin {inp['skin']} at "
             f"{inp['hydration']:g} AU (W12 = "
             f"{format_quantity(inp['work_of_adhesion'], 'N/m')}), beta = "
             f"{inp['loss_fraction']:.3g}, countersurface {inp['countersurface']}, finger "
             f"{inp['finger']}")
    print(table(rows, title))
    if "calibration" in inp:
        print(f"  shear strength from the calibration: {inp['calibration']}")
    if "friction_coefficient_band" in d:
        b = d["friction_coefficient_band"]
        print(f"  population band ({b['samples']} draws, seed {b['seed']}): median "
              f"{b['median']:.3f}, 5-95% {b['p05']:.3f}-{b['p95']:.3f}")
    print(f"  valid: {'yes' if d['valid'] else 'NO'}")
    for w in d["warnings"]:
        print(f"  - {w}")
    return 0


def _layer(text: str, flag: str, with_thickness: bool) -> tuple:
    """``THICKNESS:MODULUS[:POISSON]`` (``--layer``) or ``MODULUS[:POISSON]`` (``--substrate``)
    as SI values; MODULUS is the reduced modulus E*, POISSON 0.49 when omitted."""
    from ..skin.skin import DEFAULT_POISSON

    parts = [p.strip() for p in text.split(":")]
    need = 2 if with_thickness else 1
    form = "THICKNESS:MODULUS[:POISSON], e.g. 25um:500MPa" if with_thickness else \
        "MODULUS[:POISSON], e.g. 0.25MPa:0.49"
    if len(parts) not in (need, need + 1) or not all(parts):
        raise InputError(f"{flag} = {text!r} is not {form}")
    values = []
    if with_thickness:
        values.append(quantity(parts[0], f"{flag} thickness", "m"))
    values.append(quantity(parts[need - 1], f"{flag} modulus", "Pa"))
    values.append(quantity(parts[need], f"{flag} Poisson ratio", "", minimum=0.0, maximum=0.5,
                           min_inclusive=True) if len(parts) > need else DEFAULT_POISSON)
    return tuple(float(v) for v in values)


def _layered_skin(args):
    """The layered skin of ``skin modulus`` / ``skin contact``: a preset, the forearm with its
    stratum corneum at ``--hydration`` (Table 2.1 dry to wet, docs/hydration.md), or the stack
    of ``--layer`` flags on ``--substrate``."""
    from ..skin import LayeredSkin, skin_preset
    from ..skin.skin import forearm_skin_at

    layers = getattr(args, "layer", None) or []
    substrate = getattr(args, "substrate", None)
    given = [name for name, v in (("--skin-preset", args.skin_preset),
                                  ("--hydration", args.hydration),
                                  ("--layer", layers or None)) if v is not None]
    if len(given) > 1:
        raise InputError(f"give one of --skin-preset, --hydration or --layer/--substrate "
                         f"(got {', '.join(given)})")
    if layers or substrate is not None:
        if not layers or substrate is None:
            raise InputError("a custom skin needs --layer THICKNESS:MODULUS[:POISSON] (one per "
                             "layer, top first) and --substrate MODULUS[:POISSON]")
        parsed = [_layer(t, "--layer", True) for t in layers]
        sub = _layer(substrate, "--substrate", False)
        return LayeredSkin(thicknesses=tuple(p[0] for p in parsed),
                           moduli=tuple(p[1] for p in parsed), substrate_modulus=sub[0],
                           poisson_ratios=tuple(p[2] for p in parsed), substrate_poisson=sub[1],
                           name=f"{len(parsed)} layer(s) from --layer",
                           source="given on the command line")
    if args.hydration is not None:
        return forearm_skin_at(quantity(args.hydration, "--hydration", "AU", min_inclusive=True))
    return skin_preset(args.skin_preset or "forearm-dry")


def _log_slope(fn, a):
    """d ln fn / d ln a by a central difference (ratio 1.01) [-]."""
    a = np.asarray(a, dtype=float)
    return (np.log(fn(a * 1.01)) - np.log(fn(a / 1.01))) / (2.0 * np.log(1.01))


def run_skin_modulus(args) -> int:
    """``tactile skin modulus``: E*_eff(a) and its local exponent (Eq 2.9-2.10).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments, with ``argv`` (the command line after ``tactile``).
    """
    skin = _layered_skin(args)
    a = quantity_or_range(args.length_scale, "--length-scale", "m")
    e = skin.modulus(a, args.method)
    # the local exponent d ln E / d ln a of the chosen curve
    x = skin.local_exponent(a) if args.method == "thesis" else _log_slope(
        lambda v: skin.exact_modulus(v), a)
    payload = {"length_scale": a, "effective_modulus": e, "local_exponent": x,
               "method": args.method,
               "quantity": ("E*_eff(a) of Eq 2.9-2.10" if args.method == "thesis" else
                            "punch modulus S(a)/(2a) of the exact solution (not the "
                            "Hertz-equivalent 3RF/(4a^3) of a sphere, see skin contact)"),
               "inputs": {"skin_preset": skin.name, "source": skin.source}}
    if args.band and args.method != "thesis":
        raise InputError("--band is the envelope of Eq 2.9 over the Paper B ranges: use it "
                         "with --method thesis")
    if args.band:
        payload["effective_modulus_min"], payload["effective_modulus_max"] = \
            skin.modulus_band(a)
    if args.format == "json":
        emit_json(payload, args.argv)
        return 0
    how = ("Eq 2.9-2.10" if args.method == "thesis" else
           "exact bonded multilayer, flat-punch modulus S(a)/(2a)")
    print(f"tactile skin modulus: {skin.name} ({how}; {skin.source})")
    label = "E*_eff" if args.method == "thesis" else "S/(2a)"
    columns = [("length scale", np.atleast_1d(a), "m", 14), (label, np.atleast_1d(e), "Pa", 12)]
    if args.band:
        columns += [("band min", np.atleast_1d(payload["effective_modulus_min"]), "Pa", 12),
                    ("band max", np.atleast_1d(payload["effective_modulus_max"]), "Pa", 12)]
    print("  " + "  ".join(f"{name:>{w}}" for name, _, _, w in columns[:2])
          + f"  {'d lnE/d lna':>11}" + "".join(f"  {name:>{w}}" for name, _, _, w in columns[2:]))
    for i, xi in enumerate(np.atleast_1d(x)):
        cells = [f"{format_quantity(v[i], u):>{w}}" for _, v, u, w in columns]
        print("  " + "  ".join(cells[:2]) + f"  {xi:>11.3f}" + "".join(f"  {c}" for c in cells[2:]))
    return 0


def run_skin_contact(args) -> int:
    """``tactile skin contact``: a sphere on layered skin (Paper B Fig 8).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments, with ``argv`` (the command line after ``tactile``).
    """
    skin = _layered_skin(args)
    r = quantity_or_range(args.probe_radius, "--probe-radius", "m")
    if (args.load is None) == (args.indentation is None):
        raise InputError("give --load or --indentation (one of them)")
    f = None if args.load is None else quantity_or_range(args.load, "--load", "N")
    d = None if args.indentation is None else quantity_or_range(args.indentation,
                                                                "--indentation", "m")
    w = quantity(args.work_of_adhesion, "--work-of-adhesion", "N/m", min_inclusive=True)
    res = skin.contact(r, f, indentation=d, method=args.method, work_of_adhesion=w,
                       indenter=args.indenter)
    f = res.normal_load
    payload = {"contact_radius": res.contact_radius, "indentation": res.indentation,
               "normal_load": res.normal_load, "effective_modulus": res.effective_modulus,
               "method": res.method, "valid": res.valid, "warnings": res.warnings,
               "inputs": {"probe_radius": r, "normal_load": f, "skin_preset": skin.name,
                          "work_of_adhesion": w}}
    if args.format == "json":
        emit_json(payload, args.argv)
        return 0
    how = ("Hertz with E*_eff(a), Paper B Fig 8" if res.method == "thesis" else
           "exact bonded multilayer solution")
    what = ("flat punch on", "E* = S/(2a)") if args.indenter == "flat" else \
        ("sphere on", "E* = 3RF/(4a^3), the Hertz-equivalent modulus")
    print(f"tactile skin contact: {what[0]} {skin.name} ({how}); {what[1]}")
    rr, ff = np.broadcast_arrays(np.atleast_1d(r), np.atleast_1d(f))
    warns = res.warnings if np.ndim(res.contact_radius) else [res.warnings]
    print(f"  {'radius':>10}  {'load':>10}  {'a':>10}  {'delta':>10}  {'E*_eff':>10}  valid")
    for i in range(rr.size):
        values = [(rr[i], "m"), (ff[i], "N"), (np.atleast_1d(res.contact_radius)[i], "m"),
                  (np.atleast_1d(res.indentation)[i], "m"),
                  (np.atleast_1d(res.effective_modulus)[i], "Pa")]
        ok = "yes" if not any(w.startswith("invalid") for w in warns[i]) else "NO"
        print("  " + "  ".join(f"{format_quantity(v, u):>10}" for v, u in values) + f"  {ok}")
        for w in warns[i]:
            print(f"      - {w}")
    return 0


def _probe_case_inputs(args):
    """Probe radius, loads and skin state of ``--case N`` or of the explicit flags."""
    from ..bodies import PROBE_CASES

    if args.case is not None:
        cases = {c.case: c for c in PROBE_CASES}
        if args.case not in cases:
            raise InputError(f"--case = {args.case} is unknown: expected 1 to {len(cases)} "
                             f"(Thesis Table 2.2)")
        case = cases[args.case]
        if args.skin is not None and args.skin != case.skin:
            raise InputError(f"--case {args.case} sets the skin state ({case.skin}, Table 2.2): "
                             f"give --skin {args.skin} with --probe-radius and --load-range "
                             "instead of --case")
        return case.probe_radius, np.geomspace(case.load_min, case.load_max, args.points), \
            case.skin
    if args.probe_radius is None or args.load_range is None:
        raise InputError("give --probe-radius and --load-range, or --case N (Table 2.2)")
    return (quantity(args.probe_radius, "--probe-radius", "m"),
            parse_range(args.load_range, "--load-range", "N", default_count=args.points,
                        log=True), args.skin or "normal")


def run_probe(args) -> int:
    """``tactile probe``: a smooth sphere on the forearm (Ch 2.2-2.3), F_mu = k F^n.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments, with ``argv`` (the command line after ``tactile``).
    """
    from ..bodies import skin_condition
    from ..models.probe_on_skin import probe_on_forearm
    from ..skin.skin import forearm_skin_at

    radius, loads, skin_name = _probe_case_inputs(args)
    cond = skin_condition(skin_name, hydration_of(args))
    layered = args.skin_preset if args.skin_preset is not None else forearm_skin_at(
        cond.hydration)
    if args.method == "exact" and args.laws == "thesis":
        raise InputError("--method exact describes the fitted power laws: use it with --laws "
                         "fitted (the Ch 2.3 constants are the thesis's)")
    w = cond.work_of_adhesion if args.work_of_adhesion is None else quantity(
        args.work_of_adhesion, "--work-of-adhesion", "N/m", min_inclusive=True)
    res = probe_on_forearm(
        radius, loads, shear_strength=quantity(args.shear_strength, "--shear-strength", "Pa",
                                               min_inclusive=True),
        loss_fraction=quantity(args.loss_fraction, "--loss-fraction", "", minimum=0.0,
                               maximum=1.0, min_inclusive=True),
        work_of_adhesion=w, skin=layered, laws=args.laws, adhesion=args.adhesion,
        hydration=cond.hydration, skin_method=args.method)
    payload = {k: getattr(res, k) for k in (
        "normal_load", "apparent_contact_area", "real_contact_area", "friction_force",
        "friction_coefficient", "exponent_n", "coefficient_k", "macro_coefficient",
        "macro_exponent", "meso_coefficient", "meso_exponent", "plateau_radius", "valid",
        "warnings")}
    payload["loads"] = res.normal_load      # deprecated alias of normal_load (0.1.0)
    payload["inputs"] = {**res.inputs, "skin_condition": cond.name, "hydration": cond.hydration,
                         "case": args.case}
    if args.format == "json":
        emit_json(payload, args.argv)
        return 0
    print(f"tactile probe: R0 = {format_quantity(radius, 'm')} on the forearm "
          f"({res.inputs['skin']}), skin {cond.name} at {cond.hydration:g} AU (W12 = "
          f"{format_quantity(w, 'N/m')}), tau = "
          f"{format_quantity(res.inputs['shear_strength'], 'Pa')}, beta = "
          f"{res.inputs['loss_fraction']:g}")
    print(f"  power laws ({args.laws}): E0 = {res.macro_coefficient:.4g} "
          f"a^{res.macro_exponent:.3f}, Ei = {res.meso_coefficient:.4g} "
          f"a^{res.meso_exponent:.3f} (SI), R_i = {format_quantity(res.plateau_radius, 'm')}")
    print(f"  F_mu = k F^n over {format_quantity(loads[0], 'N')} - "
          f"{format_quantity(loads[-1], 'N')}: k = {res.coefficient_k:.4g}, "
          f"n = {res.exponent_n:.3f}")
    print(f"  {'load':>10}  {'A0':>11}  {'A_real':>11}  {'F_mu':>10}  {'mu':>6}")
    shown = sorted(set(range(0, len(loads), max(1, len(loads) // 10))) | {len(loads) - 1})
    for i in shown:
        print(f"  {format_quantity(loads[i], 'N'):>10}  "
              f"{format_quantity(res.apparent_contact_area[i], 'm^2'):>11}  "
              f"{format_quantity(res.real_contact_area[i], 'm^2'):>11}  "
              f"{format_quantity(res.friction_force[i], 'N'):>10}  "
              f"{res.friction_coefficient[i]:>6.3f}")
    print(f"  valid at every load: {'yes' if np.all(res.valid) else 'NO'}")
    for w in sorted({w for ws in res.warnings for w in ws}):
        print(f"  - {w} (at some loads)")
    return 0


def _presets_payload() -> dict:
    from ..bodies import FINGER_PRESETS, SKIN_CONDITIONS, TEXTURE_PRESETS
    from ..bodies.countersurface import COUNTERSURFACE_PRESETS
    from ..bodies.finger_file import FINGER_FIELDS
    from ..skin import SKIN_PRESETS

    return {
        "textures": {k: {"tip_radius": t.tip_radius, "spacing": t.spacing,
                         "asperity_height": t.asperity_height, "saddle_height": t.saddle_height,
                         "material": t.material, "source": t.source}
                     for k, t in TEXTURE_PRESETS.items()},
        "fingers": {k: {**{key: getattr(f, key) for key in FINGER_FIELDS}, "source": f.source}
                    for k, f in FINGER_PRESETS.items()},
        "skin_conditions": {k: {"work_of_adhesion": c.work_of_adhesion, "hydration": c.hydration,
                                "loss_fraction": c.loss_fraction_from(0.55),
                                "micro_modulus_factor": c.micro_modulus_factor,
                                "source": c.source}
                            for k, c in SKIN_CONDITIONS.items()},
        "countersurfaces": {k: {"young_modulus": cs.young_modulus,
                                "poisson_ratio": cs.poisson_ratio,
                                "reduced_modulus": cs.reduced_modulus, "assumed": cs.assumed,
                                "source": cs.source}
                            for k, cs in COUNTERSURFACE_PRESETS.items()},
        "skin_presets": {k: {"thicknesses": s.thicknesses, "moduli": s.moduli,
                             "substrate_modulus": s.substrate_modulus,
                             "layers": s.layer_names, "source": s.source}
                         for k, s in SKIN_PRESETS.items()},
    }


def run_presets(args) -> int:
    """``tactile presets``: the bundled textures, fingers, skin conditions and skin presets.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments, with ``argv`` (the command line after ``tactile``).
    """
    from ..bodies import FINGER_PRESETS, SKIN_CONDITIONS, TEXTURE_PRESETS
    from ..bodies.countersurface import COUNTERSURFACE_PRESETS
    from ..skin import SKIN_PRESETS

    if args.format == "json":
        emit_json(_presets_payload(), args.argv)
        return 0
    print("textures (tip radius, spacing, asperity / saddle height):")
    for k, t in TEXTURE_PRESETS.items():
        print(f"  {k:<9} R = {format_quantity(t.tip_radius, 'm'):>7}  spacing = "
              f"{format_quantity(t.spacing, 'm'):>7}  h = "
              f"{format_quantity(t.asperity_height, 'm'):>6} / "
              f"{format_quantity(t.saddle_height, 'm'):>6}  {t.material}; {t.source}")
    print("fingers:")
    for k, f in FINGER_PRESETS.items():
        print(f"  {k}: R0 = {format_quantity(f.radius, 'm')}, n = {f.area_exponent}, E(1 N) = "
              f"{format_quantity(f.modulus_at_1N, 'Pa')}, ridges {f.ridge_density / 1e3:g}/mm x "
              f"{format_quantity(f.ridge_half_width, 'm')}; {f.source}")
    print("skin conditions (--skin):")
    for k, c in SKIN_CONDITIONS.items():
        print(f"  {k:<9} {c.hydration:g} AU, W12 = {format_quantity(c.work_of_adhesion, 'N/m')}"
              f", beta = {c.loss_fraction_from(0.55):.3g}, SC modulus x "
              f"{c.micro_modulus_factor:.3g}; {c.source}")
    print("countersurfaces (--countersurface):")
    for k, cs in COUNTERSURFACE_PRESETS.items():
        print(f"  {k:<16} E = {format_quantity(cs.young_modulus, 'Pa')}, nu = "
              f"{cs.poisson_ratio:g}{' (assumed)' if cs.assumed else ''}; {cs.source}")
    print("skin presets (--skin-preset): " + ", ".join(SKIN_PRESETS))
    return 0


def _add_predict(sub) -> None:
    from .surface import add_surface_source

    p = sub.add_parser("predict", help="fingerpad on a texture or a measured surface (Ch 3)",
                       description="Coefficient of friction of the fingerpad on a texture of "
                                   "spherically-tipped asperities, split into adhesion and "
                                   "deformation (Eq 3.2-3.9); or on a measured or generated "
                                   "rough surface (--topography, --sandpaper: its summits in "
                                   "JKR contact, docs/real-surfaces.md).")
    p.add_argument("--tip-radius", metavar="LENGTH", help="asperity tip radius, e.g. 5um")
    p.add_argument("--spacing", metavar="LENGTH", help="asperity spacing, e.g. 50um")
    p.add_argument("--load", "--normal-load", dest="load", default="1N", metavar="FORCE",
                   help="normal load (default 1N)")
    p.add_argument("--texture", metavar="NAME",
                   help="texture preset (R2-L20, R5-L20, R5-L50, R5-L100, R10-L100, R20-L200, "
                        "m1-m4, TPU1-TPU4); explicit flags override it")
    add_surface_source(p)
    add_skin_state(p)
    p.add_argument("--work-of-adhesion", metavar="ENERGY", help="W12, overrides --skin")
    p.add_argument("--countersurface", metavar="MATERIAL",
                   help="countersurface material: rigid, 'stainless steel', glass, PP, TPU, "
                        "silicone (default: the texture preset's material, else rigid)")
    p.add_argument("--countersurface-young-modulus", metavar="PRESSURE",
                   help="countersurface Young's modulus, e.g. 20MPa (with "
                        "--countersurface-poisson)")
    p.add_argument("--countersurface-poisson", "--countersurface-poisson-ratio",
                   dest="countersurface_poisson", metavar="NUMBER",
                   help="countersurface Poisson ratio, 0 to 0.5, e.g. 0.45")
    p.add_argument("--shear-strength", metavar="PRESSURE",
                   help="constant interfacial shear strength (default: the calibration on "
                        "the thesis measurements)")
    add_law_parameters(p)
    p.add_argument("--loss-fraction", metavar="NUMBER", help="viscoelastic loss fraction beta "
                                                            "(default 0.55)")
    add_finger(p)
    add_calibration(p)
    p.add_argument("--samples", type=integer("--samples", 0, 10**6), default=0,
                   help="Monte Carlo draws for a population band (median, 5-95%%) of mu")
    p.add_argument("--seed", type=integer("--seed", 0, 2**32 - 1), default=None,
                   help="seed of the Monte Carlo draws (default: a new one each run)")
    p.add_argument("--shear-strength-at", choices=("reference", "contact"), default="reference",
                   help="on damp skin or a soft countersurface, evaluate the shear-strength law "
                        "on the calibrated contact (default: the interface keeps its shear "
                        "strength, softening adds real area) or on the softened contact")
    p.add_argument("--deformation-load", choices=("applied", "apparent"), default="applied",
                   help="load in the deformation term: F as printed in Eq 3.9 (default) or "
                        "the total apparent load")
    add_format(p)
    p.set_defaults(run=run_predict)


def _add_skin(sub) -> None:
    skin = sub.add_parser("skin", help="layered-skin modulus and contact (Ch 2.2, Paper B)")
    skin.set_defaults(help_parser=skin)
    skin_sub = skin.add_subparsers(dest="skin_command", metavar="SUBCOMMAND")
    sm = skin_sub.add_parser("modulus", help="E*_eff(a) and its local exponent (Eq 2.9-2.10)")
    sm.add_argument("--length-scale", required=True, metavar="LENGTH[:STOP:COUNT]",
                    help="contact length scale, or a range, e.g. 1um or 1um:10mm:13")
    sm.add_argument("--band", action="store_true",
                    help="also the envelope over the Paper B Table 2 ranges")
    sc = skin_sub.add_parser("contact", help="sphere on layered skin (Paper B Fig 8)")
    sc.add_argument("--probe-radius", required=True, metavar="LENGTH[:STOP:COUNT]")
    sc.add_argument("--load", "--normal-load", dest="load", metavar="FORCE[:STOP:COUNT]",
                    help="normal load (or give --indentation)")
    sc.add_argument("--indentation", metavar="LENGTH[:STOP:COUNT]",
                    help="indentation depth instead of a load, e.g. 10um")
    sc.add_argument("--indenter", choices=("sphere", "flat"), default="sphere",
                    help="a sphere of --probe-radius (default) or a flat punch of that radius "
                         "(--method exact)")
    sc.add_argument("--work-of-adhesion", default="0N/m", metavar="ENERGY",
                    help="W12 for JKR adhesion on the exact model's compliance (default 0)")
    for parser, run in ((sm, run_skin_modulus), (sc, run_skin_contact)):
        parser.add_argument("--method", choices=("thesis", "exact"), default="thesis",
                            help="thesis: the effective-modulus formula Eq 2.9-2.10 (default); "
                                 "exact: the bonded multilayer elastic solution")
        parser.add_argument("--skin-preset", default=None,
                            help="forearm-dry (default) | forearm-wet")
        parser.add_argument("--hydration", metavar="READING",
                            help="the forearm with its stratum corneum at a Corneometer "
                                 "reading, e.g. 97AU (Table 2.1 dry to wet)")
        parser.add_argument("--layer", action="append", metavar="THICKNESS:MODULUS[:POISSON]",
                            help="a layer of a custom skin, top first (repeat the flag); "
                                 "MODULUS is the reduced modulus E* as in Table 2.1, POISSON "
                                 "0.49 by default, e.g. --layer 25um:500MPa")
        parser.add_argument("--substrate", metavar="MODULUS[:POISSON]",
                            help="the half-space under the --layer stack, e.g. 0.25MPa")
        add_format(parser)
        parser.set_defaults(run=run)


def _add_probe(sub) -> None:
    pr = sub.add_parser("probe", help="smooth sphere on the forearm (Ch 2.2-2.3)",
                        description="Friction force against load for a smooth spherical probe "
                                    "on the volar forearm and the exponent n of F_mu = k F^n.")
    pr.add_argument("--probe-radius", metavar="LENGTH")
    pr.add_argument("--load-range", metavar="START:STOP[:COUNT]", help="e.g. 0.01N:2N")
    pr.add_argument("--case", type=int, help="a literature case of Table 2.2 (1-9)")
    add_skin_state(pr, default=None)     # normal, or the state of --case
    pr.add_argument("--work-of-adhesion", metavar="ENERGY", help="W12, overrides --skin")
    pr.add_argument("--shear-strength", default="10kPa", metavar="PRESSURE",
                    help="interfacial shear strength (default 10kPa, within the 5-25 kPa of "
                         "Adams et al., Paper A)")
    pr.add_argument("--loss-fraction", default="0.3", help="beta (default 0.3; 0.24-0.43, Ch 2.3)")
    pr.add_argument("--skin-preset", default=None,
                    help="forearm-dry | forearm-wet (default: the forearm with its stratum "
                         "corneum at the skin state's reading, Table 2.1 dry to wet)")
    pr.add_argument("--method", choices=("thesis", "exact"), default="thesis",
                    help="the skin model the fitted power laws describe: Eq 2.9-2.10 "
                         "(default) or the exact bonded multilayer solution")
    pr.add_argument("--laws", choices=("fitted", "thesis"), default="fitted",
                    help="power laws fitted to E*_eff over the scales in use (default) or the "
                         "Ch 2.3 constants read in SI")
    pr.add_argument("--adhesion", choices=("macro", "none"), default="macro",
                    help="JKR on the whole probe (default) or none")
    pr.add_argument("--points", type=integer("--points", 2, 10**6), default=50,
                    help="loads in the range (default 50)")
    add_format(pr)
    pr.set_defaults(run=run_probe)


def add_parsers(sub) -> None:
    """Add predict, skin, probe and presets to the ``tactile`` parser.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of the ``tactile`` parser.
    """
    _add_predict(sub)
    _add_skin(sub)
    _add_probe(sub)
    ps = sub.add_parser("presets", help="list the bundled textures, fingers and skin presets")
    add_format(ps)
    ps.set_defaults(run=run_presets)
