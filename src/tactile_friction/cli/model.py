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
    quantity_or_range,
)
from ._output import columns, emit_json, format_quantity, number, table

__all__ = ["add_parsers", "run_predict", "run_presets", "run_probe", "run_skin_contact",
           "run_skin_modulus"]

_PREDICT_ROWS = ("friction_force", "apparent_contact_area", "ridge_contact_area",
                 "real_contact_area", "contact_ratio", "relative_indentation",
                 "asperity_contact_radius", "asperity_indentation", "asperity_modulus",
                 "asperities_in_contact", "adhesion_force", "apparent_load", "shear_strength")


#: The quantity options of ``predict`` that take a list or a range: flag -> (argparse dest,
#: keyword of :func:`tactile_friction.predict`, SI unit, limits).
_PREDICT_VECTORS = {
    "--tip-radius": ("tip_radius", "tip_radius", "m", {}),
    "--spacing": ("spacing", "spacing", "m", {}),
    "--load": ("load", "normal_load", "N", {}),
    "--work-of-adhesion": ("work_of_adhesion", "work_of_adhesion", "N/m", {"min_inclusive": True}),
    "--shear-strength": ("shear_strength", "shear_strength", "Pa", {"min_inclusive": True}),
    "--loss-fraction": ("loss_fraction", "loss_fraction", "", {
        "minimum": 0.0, "maximum": 1.0, "min_inclusive": True}),
    "--hydration": ("hydration", "hydration", "AU", {"min_inclusive": True}),
    "--countersurface-young-modulus": ("countersurface_young_modulus",
                                       "countersurface_young_modulus", "Pa", {}),
    "--countersurface-poisson": ("countersurface_poisson", "countersurface_poisson_ratio", "", {
        "minimum": 0.0, "maximum": 0.5, "min_inclusive": True}),
}


def _vector_inputs(args) -> tuple[dict, dict]:
    """The quantity options of ``predict`` in SI (a float, or an array for a list or a range,
    conventions page) and the flags of those that are lists or ranges, with their lengths."""
    values, lengths = {}, {}
    for flag, (dest, key, unit, limits) in _PREDICT_VECTORS.items():
        text = getattr(args, dest)
        if text is None:
            continue
        v = _values(text, flag, unit, **limits)
        values[key] = v
        if np.ndim(v):
            lengths[flag] = len(v)
    return values, lengths


#: The most values a list or range of ``predict``, ``skin`` or ``probe`` may hold (one table
#: row each); larger grids are ``tactile sweep --output``'s.
MAX_ROWS = 100_000
#: The most probe configurations (one fit over the load range each).
MAX_PROBE_ROWS = 1_000


#: Where a grid too large for rows goes.
_LARGER = "; for a larger grid use 'tactile sweep ... --output FILE.nc'"


def _values(text: str, flag: str, unit: str, *, limit: int = MAX_ROWS, **limits):
    """One value, a list or a range (:func:`quantity_or_range`), a range of at most ``limit``
    values (refused before its values are made)."""
    return quantity_or_range(text, flag, unit, max_count=limit, max_count_hint=_LARGER,
                             **limits)


def _check_lengths(lengths: dict, limit: int = MAX_ROWS) -> int:
    """The common length of the list and range options (conventions page: each of the same
    length or of length 1), else an error naming them; at most ``limit`` values."""
    for flag, n in lengths.items():
        if n > limit:
            raise InputError(f"{flag} has {n} values: at most {limit} are printed as "
                             f"rows{_LARGER}")
    sizes = set(lengths.values())
    if len(sizes) > 1:
        listed = ", ".join(f"{k} has {n} value{'s' if n > 1 else ''}" for k, n in lengths.items())
        raise InputError(f"lists and ranges are taken element by element and must have one "
                         f"length: {listed} (give one value, or lists of one length; "
                         f"'tactile sweep' forms the grid of all combinations)")
    return sizes.pop() if sizes else 0


def _predict_inputs(args, surface: bool = False) -> dict:
    """Keyword arguments of :func:`tactile_friction.predict` from the flags (lists and ranges
    as arrays), with ``"_rows"``: how many values the lists and ranges have (0: none)."""
    if surface:
        if args.tip_radius or args.spacing or args.texture:
            raise InputError("give a texture (--texture, or --tip-radius and --spacing) or a "
                             "surface (--topography FILE or --sandpaper GRADE), not both")
    elif args.tip_radius is None and args.spacing is None and args.texture is None:
        raise InputError("give --tip-radius and --spacing, or --texture NAME "
                         "(see 'tactile presets'), or --topography FILE or --sandpaper GRADE")
    if args.shear_law == "constant" and args.shear_strength is None:
        raise InputError("--shear-law constant needs --shear-strength, e.g. 2MPa")
    if args.shear_law not in (None, "constant") and args.shear_strength is not None:
        raise InputError(f"--shear-strength is the constant law; give it or --shear-law "
                         f"{args.shear_law}, not both")
    values, lengths = _vector_inputs(args)
    law = law_parameters(args)
    for key, v in law.items():
        if np.ndim(v):
            lengths["--" + key.replace("_", "-")] = len(v)
    rows = _check_lengths(lengths)
    # the constant law by name is --shear-strength itself (one value or a list)
    shear_law = None if args.shear_law == "constant" else args.shear_law
    kwargs = dict(normal_load=values.pop("normal_load"), texture=args.texture, skin=args.skin,
                  shear_law=shear_law, finger=args.finger,
                  deformation_load=args.deformation_load, calibration=args.calibration,
                  countersurface=args.countersurface,
                  shear_strength_at=args.shear_strength_at, **values, **law)
    for key in ("work_of_adhesion", "shear_strength", "loss_fraction", "hydration",
                "countersurface_young_modulus", "countersurface_poisson_ratio"):
        kwargs.setdefault(key, None)
    kwargs["_rows"] = rows
    kwargs["_one_per_call"] = tuple(law)       # a law's parameters: one value per chain call
    return kwargs


def _predict_rows(predict, kwargs: dict) -> dict:
    """``predict(**kwargs).to_dict()``: one call when the chain takes every list as an array,
    else one call per row when a keyword of ``kwargs["_one_per_call"]`` (a shear law's
    parameter, a float of the law object) is a list, the rows' results joined into lists."""
    rows = kwargs.pop("_rows")
    one_per_call = kwargs.pop("_one_per_call")
    if not any(np.ndim(kwargs.get(k)) for k in one_per_call):
        result = predict(**kwargs)
        return result.to_dict() | {"_units": result.units()}
    parts = []
    for i in range(rows):
        row = {k: (v[i] if isinstance(v, np.ndarray) and v.ndim else v)
               for k, v in kwargs.items()}
        result = predict(**row)
        parts.append(result.to_dict() | {"_units": result.units()})
    joined = {k: [p[k] for p in parts] for k in parts[0] if k not in ("inputs", "_units")}
    listed = {k for k, v in kwargs.items() if isinstance(v, np.ndarray) and v.ndim}
    joined["inputs"] = {k: ([p["inputs"].get(k) for p in parts]
                            if k in listed or any(p["inputs"].get(k) != parts[0]["inputs"].get(k)
                                                  for p in parts) else parts[0]["inputs"].get(k))
                        for k in parts[0]["inputs"]}
    joined["_units"] = parts[0]["_units"]
    return joined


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

    Any quantity option may be a list or a range (conventions page); they are taken element
    by element and printed as a table, one row per value (JSON: arrays).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments, with ``argv`` (the command line after ``tactile``).
    """
    from ..api import predict, predict_surface

    if args.topography or args.sandpaper:
        from .surface import print_surface_prediction, summit_payload, summits_from_args

        kwargs = _predict_inputs(args, surface=True)
        kwargs.pop("_one_per_call")
        if kwargs.pop("_rows"):
            raise InputError("lists and ranges are for regular textures; with --topography or "
                             "--sandpaper give one value per option")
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
    kwargs = _predict_inputs(args)
    rows = kwargs["_rows"]
    if rows and args.samples:
        raise InputError("--samples (a population band) takes one value per option: give "
                         "the lists or ranges to 'tactile variability' one value at a time")
    d = _predict_rows(predict, kwargs)
    units = d.pop("_units")
    if args.samples:
        d["friction_coefficient_band"] = _population_band(d, args)
    if args.format == "json":
        emit_json(d, args.argv)
        return 0
    if rows:
        _print_predict_rows(d, units, rows)
        return 0
    mu = d["friction_coefficient"]
    adh, dfm = d["adhesion_friction_coefficient"], d["deformation_friction_coefficient"]
    share = adh / mu if mu and adh is not None else None
    rows = [("friction coefficient", number(mu, ".3f")),
            ("  adhesion part", f"{number(adh, '.3f')}  ({number(share, '.0%')})"),
            ("  deformation part",
             f"{number(dfm, '.3f')}  ({number(None if share is None else 1 - share, '.0%')})")]
    rows += [(key.replace("_", " "), format_quantity(d[key], units.get(key, "")))
             for key in _PREDICT_ROWS]
    print(table(rows, _predict_title(d["inputs"])))
    _print_calibration(d["inputs"])
    if "friction_coefficient_band" in d:
        b = d["friction_coefficient_band"]
        print(f"  population band ({b['samples']} draws, seed {b['seed']}): median "
              f"{b['median']:.3f}, 5-95% {b['p05']:.3f}-{b['p95']:.3f}")
    print(f"  valid: {'yes' if d['valid'] else 'NO'}")
    for w in d["warnings"]:
        print(f"  - {w}")
    return 0


def _print_calibration(inp: dict) -> None:
    """Where the shear strength comes from, and whether the calibration was fitted on this
    texture (then mu at that point is fitted, not predicted)."""
    if "calibration" not in inp:
        return
    print(f"  shear strength from the calibration: {inp['calibration']}")
    points = inp.get("calibration_points") or []
    if points:
        print(f"  fitted, not held out: the calibration was fitted on {', '.join(points)}; at "
              f"that point mu reproduces the fit ('tactile validate' reports its leave-one-out "
              f"prediction)")


#: The inputs of a prediction as printed in its title and in the columns of a table of rows:
#: (key of ``inputs``, label, unit).
_INPUT_LABELS = (("tip_radius", "R", "m"), ("spacing", "spacing", "m"),
                 ("normal_load", "F", "N"), ("hydration", "hydration", "AU"),
                 ("work_of_adhesion", "W12", "N/m"), ("loss_fraction", "beta", ""),
                 ("shear_strength", "tau", "Pa"),
                 ("countersurface_young_modulus", "E_counter", "Pa"),
                 ("countersurface_poisson_ratio", "nu_counter", ""))


def _shown(value, unit: str) -> str:
    if isinstance(value, list):         # a list whose values are all equal: shown once
        value = value[0]
    if unit == "AU":
        return f"{float(value):g} AU"
    if unit == "":
        return f"{float(value):.3g}"
    return format_quantity(value, unit)


def _predict_title(inp: dict, varied: tuple = ()) -> str:
    """The first line of ``predict``'s table: the inputs that are one value."""
    parts = []
    for key, label, unit in _INPUT_LABELS[:3]:
        if key not in varied and inp.get(key) is not None:
            parts.append(f"{label} = {_shown(inp[key], unit)}")
    skin = f"skin {inp['skin']}"
    if "hydration" not in varied:
        skin += f" at {_shown(inp['hydration'], 'AU')}"
    if "work_of_adhesion" not in varied:
        skin += f" (W12 = {_shown(inp['work_of_adhesion'], 'N/m')})"
    parts.append(skin)
    if "loss_fraction" not in varied:
        parts.append(f"beta = {_shown(inp['loss_fraction'], '')}")
    cs = inp.get("countersurface")
    parts.append(f"countersurface {cs if isinstance(cs, str) else 'as listed'}")
    parts.append(f"finger {inp['finger']}")
    return "tactile predict: " + ", ".join(parts)


def _print_predict_rows(d: dict, units: dict, rows: int) -> None:
    """``predict`` with lists or ranges: one row per value (the inputs that vary, then mu, its
    adhesion share, the friction force, real contact area, contact ratio and validity)."""
    inp = d["inputs"]
    varied = tuple(key for key, _, _ in _INPUT_LABELS
                   if isinstance(inp.get(key), list) and len(inp[key]) == rows
                   and len(set(map(float, inp[key]))) > 1)
    cols = [(label, [_shown(v, unit) for v in inp[key]])
            for key, label, unit in _INPUT_LABELS if key in varied]
    mu, adh = np.asarray(d["friction_coefficient"], float), \
        np.asarray(d["adhesion_friction_coefficient"], float)
    with np.errstate(all="ignore"):
        share = adh / mu
    cols += [("mu", [number(v, ".3f") for v in mu]),
             ("adhesion", [number(v, ".0%") for v in share]),
             ("F_friction", [format_quantity(v, "N") for v in d["friction_force"]]),
             ("A_real", [format_quantity(v, units.get("real_contact_area", "m^2"))
                         for v in d["real_contact_area"]]),
             ("A_real/A0", [number(v, ".3g") for v in d["contact_ratio"]]),
             ("valid", ["yes" if v else "NO" for v in d["valid"]])]
    print(_predict_title(inp, varied))
    print(columns(cols))
    _print_calibration(inp)
    _print_row_notes(d["warnings"])


def _print_row_notes(warnings_per_row, where: str = "") -> None:
    """Each warning of a table of rows once, with the rows it applies to (``where``: more
    words before them)."""
    notes: dict[str, list[int]] = {}
    for i, ws in enumerate(warnings_per_row):
        for w in ws:
            notes.setdefault(w, []).append(i + 1)
    for w, rows in notes.items():
        at = "every row" if len(rows) == len(warnings_per_row) else \
            "row" + ("s " if len(rows) > 1 else " ") + ", ".join(map(str, rows))
        print(f"  - {w} ({where}{at})")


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
    a = _values(args.length_scale, "--length-scale", "m")
    _check_lengths({"--length-scale": len(a)} if np.ndim(a) else {})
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
    r = _values(args.probe_radius, "--probe-radius", "m")
    if (args.load is None) == (args.indentation is None):
        raise InputError("give --load or --indentation (one of them)")
    f = None if args.load is None else _values(args.load, "--load", "N")
    d = None if args.indentation is None else _values(args.indentation,
                                                                "--indentation", "m")
    _check_lengths({flag: len(v) for flag, v in (("--probe-radius", r), ("--load", f),
                                                  ("--indentation", d)) if np.ndim(v)})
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
    """Probe radius (a float, or an array for a list or a range), loads and skin state of
    ``--case N`` or of the explicit flags."""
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
        if args.probe_radius is not None:
            raise InputError(f"--case {args.case} sets the probe radius "
                             f"({format_quantity(case.probe_radius, 'm')}, Table 2.2): give "
                             "--probe-radius with --load-range instead of --case")
        return case.probe_radius, np.geomspace(case.load_min, case.load_max, args.points), \
            case.skin
    if args.probe_radius is None or args.load_range is None:
        raise InputError("give --probe-radius and --load-range, or --case N (Table 2.2)")
    return (_values(args.probe_radius, "--probe-radius", "m", limit=MAX_PROBE_ROWS),
            parse_range(args.load_range, "--load-range", "N", default_count=args.points,
                        log=False), args.skin or "normal")


#: The options of ``probe`` that may be lists or ranges, one probe configuration per value:
#: flag -> (keyword of :func:`probe_on_forearm`, SI unit, limits).
_PROBE_VECTORS = {
    "--shear-strength": ("shear_strength", "Pa", {"min_inclusive": True}),
    "--loss-fraction": ("loss_fraction", "", {"minimum": 0.0, "maximum": 1.0,
                                              "min_inclusive": True}),
    "--work-of-adhesion": ("work_of_adhesion", "N/m", {"min_inclusive": True}),
}

_PROBE_FIELDS = ("normal_load", "apparent_contact_area", "real_contact_area", "friction_force",
                 "friction_coefficient", "exponent_n", "coefficient_k", "macro_coefficient",
                 "macro_exponent", "meso_coefficient", "meso_exponent", "plateau_radius",
                 "valid", "warnings")


def run_probe(args) -> int:
    """``tactile probe``: a smooth sphere on the forearm (Ch 2.2-2.3), F_mu = k F^n.

    ``--probe-radius``, ``--shear-strength``, ``--loss-fraction`` and ``--work-of-adhesion``
    may be lists or ranges (conventions page, element by element): each value is one probe
    configuration, fitted over the whole ``--load-range``; the table then has one row per
    configuration and the JSON arrays a leading axis over them.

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
    given = {"probe_radius": radius}
    for flag, (key, unit, limits) in _PROBE_VECTORS.items():
        text = getattr(args, key)
        given[key] = cond.work_of_adhesion if text is None else _values(
            text, flag, unit, limit=MAX_PROBE_ROWS, **limits)
    lengths = {"--" + k.replace("_", "-"): len(v) for k, v in given.items() if np.ndim(v)}
    rows = _check_lengths(lengths, MAX_PROBE_ROWS)

    def one(i=None):
        pick = {k: (v[i] if i is not None and np.ndim(v) else v) for k, v in given.items()}
        res = probe_on_forearm(
            float(pick["probe_radius"]), loads, shear_strength=float(pick["shear_strength"]),
            loss_fraction=float(pick["loss_fraction"]),
            work_of_adhesion=float(pick["work_of_adhesion"]), skin=layered, laws=args.laws,
            adhesion=args.adhesion, hydration=cond.hydration, skin_method=args.method)
        return res, pick

    if rows:
        _print_probe_rows([one(i) for i in range(rows)], loads, cond, args)
        return 0
    res, pick = one()
    w = pick["work_of_adhesion"]
    payload = {k: getattr(res, k) for k in _PROBE_FIELDS}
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


def _print_probe_rows(results: list, loads, cond, args) -> None:
    """``probe`` with lists or ranges: a table with one row per configuration (its inputs, k,
    n, mu at the ends of the load range, validity), or the JSON arrays with a leading axis."""
    first = results[0][0]
    if args.format == "json":
        payload = {k: [getattr(r, k) for r, _ in results] for k in _PROBE_FIELDS}
        payload["loads"] = payload["normal_load"]     # deprecated alias, as in one fit's JSON
        payload["inputs"] = {**{k: v for k, v in first.inputs.items()
                                if k not in ("shear_strength", "loss_fraction",
                                             "work_of_adhesion", "probe_radius")},
                             **{k: [float(p[k]) for _, p in results] for k in results[0][1]},
                             "skin_condition": cond.name, "hydration": cond.hydration,
                             "case": args.case}
        emit_json(payload, args.argv)
        return
    labels = {"probe_radius": ("R0", "m"), "shear_strength": ("tau", "Pa"),
              "loss_fraction": ("beta", ""), "work_of_adhesion": ("W12", "N/m")}
    varied = [k for k in labels if len({float(p[k]) for _, p in results}) > 1]
    fixed = [f"{labels[k][0]} = {_shown(results[0][1][k], labels[k][1])}"
             for k in labels if k not in varied]
    print(f"tactile probe: on the forearm ({first.inputs['skin']}), skin {cond.name} at "
          f"{cond.hydration:g} AU, " + ", ".join(fixed) + f"; F_mu = k F^n over "
          f"{format_quantity(loads[0], 'N')} - {format_quantity(loads[-1], 'N')}")
    cols = [(labels[k][0], [_shown(p[k], labels[k][1]) for _, p in results]) for k in varied]
    cols += [("k", [f"{r.coefficient_k:.4g}" for r, _ in results]),
             ("n", [f"{r.exponent_n:.3f}" for r, _ in results]),
             (f"mu({format_quantity(loads[0], 'N')})",
              [number(r.friction_coefficient[0], ".3f") for r, _ in results]),
             (f"mu({format_quantity(loads[-1], 'N')})",
              [number(r.friction_coefficient[-1], ".3f") for r, _ in results]),
             ("valid", ["yes" if np.all(r.valid) else "NO" for r, _ in results])]
    print(columns(cols))
    _print_row_notes([sorted({w for ws in r.warnings for w in ws}) for r, _ in results],
                     "at some loads; ")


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


_LIST = "; a list (a,b,c) or a range START:STOP:COUNT[:log] gives one row per value"


def _examples(*lines: str) -> str:
    return "Examples:\n" + "\n".join(f"  {ln}" for ln in lines)


def _add_predict(sub) -> None:
    import argparse

    from .surface import add_surface_source

    p = sub.add_parser("predict", help="fingerpad on a texture or a measured surface (Ch 3)",
                       description="Coefficient of friction of the fingerpad on a texture of "
                                   "spherically-tipped asperities, split into adhesion and "
                                   "deformation (Eq 3.2-3.9); or on a measured or generated "
                                   "rough surface (--topography, --sandpaper: its summits in "
                                   "JKR contact, docs/real-surfaces.md). Every quantity option "
                                   "takes one value, a list (0.2N,0.5N,1N) or a range "
                                   "(0.2N:5N:6 linear, 1um:10um:5:log), taken element by "
                                   "element: one table row per value.",
                       formatter_class=argparse.RawDescriptionHelpFormatter,
                       epilog=_examples(
                           "tactile predict --texture R5-L50",
                           "tactile predict --texture R5-L20 --load 0.2N:5N:6 --skin damp",
                           "tactile predict --tip-radius 2um,5um,10um --spacing 50um --load 1N "
                           "--format json"))
    p.add_argument("--tip-radius", metavar="LENGTH",
                   help="asperity tip radius R, e.g. 5um (default: the --texture preset's)"
                        + _LIST)
    p.add_argument("--spacing", metavar="LENGTH",
                   help="asperity spacing lambda, e.g. 50um (default: the --texture preset's)"
                        + _LIST)
    p.add_argument("--load", "--normal-load", dest="load", default="1N", metavar="FORCE",
                   help="normal load F on the fingerpad (default: %(default)s; tactile loads "
                        "are a few N, above 50 N is invalid)" + _LIST)
    p.add_argument("--texture", metavar="NAME",
                   help="texture preset (R2-L20, R5-L20, R5-L50, R5-L100, R10-L100, R20-L200, "
                        "m1-m4, TPU1-TPU4; see 'tactile presets'); explicit --tip-radius and "
                        "--spacing override it (default: none)")
    add_surface_source(p)
    add_skin_state(p)
    p.add_argument("--work-of-adhesion", metavar="ENERGY",
                   help="work of adhesion W12, e.g. 20mN/m (default: the --skin state's: 0, "
                        "20, 82.7 or 100 mN/m)" + _LIST)
    p.add_argument("--countersurface", metavar="MATERIAL",
                   help="countersurface material: rigid, 'stainless steel', glass, PP, TPU, "
                        "silicone (default: the texture preset's material, else rigid)")
    p.add_argument("--countersurface-young-modulus", metavar="PRESSURE",
                   help="countersurface Young's modulus, e.g. 20MPa, with "
                        "--countersurface-poisson (default: the --countersurface material's)"
                        + _LIST)
    p.add_argument("--countersurface-poisson", "--countersurface-poisson-ratio",
                   dest="countersurface_poisson", metavar="NUMBER",
                   help="countersurface Poisson ratio, a plain number from 0 to 0.5, e.g. 0.45 "
                        "(default: the --countersurface material's)" + _LIST)
    p.add_argument("--shear-strength", metavar="PRESSURE",
                   help="constant interfacial shear strength tau, e.g. 2MPa (default: the "
                        "calibrated law, see --calibration)" + _LIST)
    add_law_parameters(p)
    p.add_argument("--loss-fraction", metavar="NUMBER",
                   help="viscoelastic loss fraction beta, a plain number from 0 to 1 (default: "
                        "the calibration's 0.55, mapped to the --skin state)" + _LIST)
    add_finger(p)
    add_calibration(p)
    p.add_argument("--samples", type=integer("--samples", 0, 10**6), default=0,
                   help="Monte Carlo draws of the finger population for a band (median, "
                        "5-95%%) of mu, a whole number (default: %(default)s, no band)")
    p.add_argument("--seed", type=integer("--seed", 0, 2**32 - 1), default=None,
                   help="seed of the Monte Carlo draws, a whole number (default: a new one "
                        "each run)")
    p.add_argument("--shear-strength-at", choices=("reference", "contact"), default="reference",
                   help="on damp skin or a soft countersurface, evaluate the shear-strength law "
                        "on the calibrated contact (reference: the interface keeps its shear "
                        "strength, softening adds real area) or on the softened contact "
                        "(default: %(default)s)")
    p.add_argument("--deformation-load", choices=("applied", "apparent"), default="applied",
                   help="load in the deformation term: F as printed in Eq 3.9 (applied) or "
                        "the total apparent load (default: %(default)s)")
    add_format(p)
    p.set_defaults(run=run_predict)


def _add_skin(sub) -> None:
    import argparse

    skin = sub.add_parser("skin", help="layered-skin modulus and contact (Ch 2.2, Paper B)",
                          description="The layered skin of the forearm (Table 2.1): its "
                                      "effective modulus against contact length scale, and a "
                                      "sphere or flat punch in contact with it.",
                          formatter_class=argparse.RawDescriptionHelpFormatter,
                          epilog=_examples("tactile skin modulus --length-scale 1um:10mm:13:log",
                                           "tactile skin contact --probe-radius 8mm --load 1N"))
    skin.set_defaults(help_parser=skin)
    skin_sub = skin.add_subparsers(dest="skin_command", metavar="SUBCOMMAND")
    sm = skin_sub.add_parser(
        "modulus", help="E*_eff(a) and its local exponent (Eq 2.9-2.10)",
        description="The effective reduced modulus E*_eff(a) of the layered skin at contact "
                    "length scale a (Eq 2.9) and its local exponent d lnE/d lna (Eq 2.10), or "
                    "the exact multilayer solution's punch modulus.",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog=_examples("tactile skin modulus --length-scale 1um:10mm:13:log --band",
                         "tactile skin modulus --length-scale 10um,100um,1mm --hydration 97AU",
                         "tactile skin modulus --length-scale 1um:1mm:7:log --method exact "
                         "--format json"))
    sm.add_argument("--length-scale", required=True, metavar="LENGTH",
                    help="contact length scale a (a contact radius), e.g. 1um (required)"
                         + _LIST)
    sm.add_argument("--band", action="store_true",
                    help="also the envelope over the Paper B Table 2 ranges (default: off)")
    sc = skin_sub.add_parser(
        "contact", help="sphere on layered skin (Paper B Fig 8)",
        description="A sphere (or flat punch) pressed on the layered skin, load- or "
                    "indentation-controlled: contact radius, indentation and the "
                    "Hertz-equivalent modulus (Paper B Fig 8).",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog=_examples("tactile skin contact --probe-radius 8mm --load 1N",
                         "tactile skin contact --probe-radius 1mm,2mm,4mm --load 0.1N",
                         "tactile skin contact --method exact --layer 25um:500MPa --substrate "
                         "1.5MPa --probe-radius 1mm --load 67uN"))
    sc.add_argument("--probe-radius", required=True, metavar="LENGTH",
                    help="sphere (or punch) radius, e.g. 8mm (required)" + _LIST)
    sc.add_argument("--load", "--normal-load", dest="load", metavar="FORCE",
                    help="normal load, e.g. 1N (default: none; give it or --indentation)"
                         + _LIST)
    sc.add_argument("--indentation", metavar="LENGTH",
                    help="indentation depth instead of a load, e.g. 10um (default: none)"
                         + _LIST)
    sc.add_argument("--indenter", choices=("sphere", "flat"), default="sphere",
                    help="a sphere of --probe-radius or a flat punch of that radius (flat needs "
                         "--method exact) (default: %(default)s)")
    sc.add_argument("--work-of-adhesion", default="0N/m", metavar="ENERGY",
                    help="W12 for JKR adhesion on the exact model's compliance, e.g. 20mN/m "
                         "(default: %(default)s)")
    for parser, run in ((sm, run_skin_modulus), (sc, run_skin_contact)):
        parser.add_argument("--method", choices=("thesis", "exact"), default="thesis",
                            help="thesis: the effective-modulus formula Eq 2.9-2.10; exact: "
                                 "the bonded multilayer elastic solution (default: "
                                 "%(default)s)")
        parser.add_argument("--skin-preset", default=None, metavar="PRESET",
                            help="forearm-dry or forearm-wet (Table 2.1) (default: "
                                 "forearm-dry)")
        parser.add_argument("--hydration", metavar="READING",
                            help="the forearm with its stratum corneum at a Corneometer "
                                 "reading, e.g. 97AU (Table 2.1 dry to wet) (default: none, "
                                 "the --skin-preset)")
        parser.add_argument("--layer", action="append", metavar="THICKNESS:MODULUS[:POISSON]",
                            help="a layer of a custom skin, top first (repeat the flag); "
                                 "MODULUS is the reduced modulus E* as in Table 2.1, POISSON "
                                 "0.49 by default, e.g. --layer 25um:500MPa (default: none)")
        parser.add_argument("--substrate", metavar="MODULUS[:POISSON]",
                            help="the half-space under the --layer stack, e.g. 0.25MPa "
                                 "(default: none)")
        add_format(parser)
        parser.set_defaults(run=run)


def _add_probe(sub) -> None:
    import argparse

    pr = sub.add_parser("probe", help="smooth sphere on the forearm (Ch 2.2-2.3)",
                        description="Friction force against load for a smooth spherical probe "
                                    "on the volar forearm and the exponent n of F_mu = k F^n. "
                                    "--probe-radius, --shear-strength, --loss-fraction and "
                                    "--work-of-adhesion take lists or ranges: one fit per "
                                    "value, one table row each.",
                        formatter_class=argparse.RawDescriptionHelpFormatter,
                        epilog=_examples(
                            "tactile probe --case 6",
                            "tactile probe --probe-radius 7.8mm --load-range 0.01N:2N:50:log "
                            "--skin cleaned",
                            "tactile probe --probe-radius 2mm,5mm,10mm --load-range 0.01N:2N "
                            "--format json"))
    pr.add_argument("--probe-radius", metavar="LENGTH",
                    help="probe radius R0, e.g. 7.8mm (default: none; give it with "
                         "--load-range, or --case)" + "; a list or a range gives one fit per "
                                                      "value")
    pr.add_argument("--load-range", metavar="START:STOP[:COUNT[:log]]",
                    help="the loads of the fit, linear unless ':log', e.g. 0.01N:2N or "
                         "0.01N:2N:50:log (default: none; COUNT defaults to --points)")
    pr.add_argument("--case", type=int, metavar="N",
                    help="a literature case of Table 2.2, a whole number from 1 to 9: its probe "
                         "radius, load range (--points loads, log-spaced as the validation "
                         "report takes them) and skin state (default: none)")
    add_skin_state(pr, default=None)     # normal, or the state of --case
    pr.add_argument("--work-of-adhesion", metavar="ENERGY",
                    help="W12, e.g. 20mN/m, overrides --skin (default: the skin state's)"
                         "; a list or a range gives one fit per value")
    pr.add_argument("--shear-strength", default="10kPa", metavar="PRESSURE",
                    help="interfacial shear strength tau (default: %(default)s, within the "
                         "5-25 kPa of Adams et al., Paper A); a list or a range gives one fit "
                         "per value")
    pr.add_argument("--loss-fraction", default="0.3", metavar="NUMBER",
                    help="viscoelastic loss fraction beta, a plain number from 0 to 1 "
                         "(default: %(default)s; 0.24-0.43, Ch 2.3); a list or a range gives "
                         "one fit per value")
    pr.add_argument("--skin-preset", default=None, metavar="PRESET",
                    help="forearm-dry or forearm-wet (default: the forearm with its stratum "
                         "corneum at the skin state's reading, Table 2.1 dry to wet)")
    pr.add_argument("--method", choices=("thesis", "exact"), default="thesis",
                    help="the skin model the fitted power laws describe: Eq 2.9-2.10 (thesis) "
                         "or the exact bonded multilayer solution (default: %(default)s)")
    pr.add_argument("--laws", choices=("fitted", "thesis"), default="fitted",
                    help="power laws fitted to E*_eff over the scales in use, or the Ch 2.3 "
                         "constants read in SI (default: %(default)s)")
    pr.add_argument("--adhesion", choices=("macro", "none"), default="macro",
                    help="JKR on the whole probe (macro) or none (default: %(default)s)")
    pr.add_argument("--points", type=integer("--points", 2, 10**6), default=50,
                    help="loads in the range when --load-range gives no COUNT, a whole number "
                         "(default: %(default)s)")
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
    import argparse

    ps = sub.add_parser("presets", help="list the bundled textures, fingers and skin presets",
                        description="The bundled presets: textures (Table 4.1, Paper D), "
                                    "fingers, skin conditions, countersurfaces and skin "
                                    "presets, with their sources.",
                        formatter_class=argparse.RawDescriptionHelpFormatter,
                        epilog=_examples("tactile presets",
                                         "tactile presets --format json"))
    add_format(ps)
    ps.set_defaults(run=run_presets)
