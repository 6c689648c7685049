"""The top-level Python API: :func:`predict` (the inputs of ``tactile predict``)."""

from __future__ import annotations

import dataclasses
import functools
import math

import numpy as np

from .bodies.condition import skin_condition
from .bodies.countersurface import Countersurface, countersurface_moduli, resolve_countersurface
from .bodies.finger import FINGER_PRESETS, Fingerpad
from .bodies.finger_file import resolve_finger
from .bodies.texture import texture_preset
from .calibration import resolve_model_inputs
from .friction import ShearLaw
from .friction import shear_law as make_shear_law
from .models.finger_on_surface import FingerSurfaceResult
from .models.finger_on_texture import FingerTextureResult, finger_on_texture
from .units import InputError, as_si
from .validity import evaluate_limits

__all__ = ["predict", "predict_surface", "sandpaper_summits"]

#: Argument types without a shape (skipped by :func:`_check_shapes` without asking numpy).
_NO_SHAPE = (float, int, str, type(None))


def _check_shapes(**named) -> None:
    """Refuse inputs whose shapes do not broadcast together, naming them (numpy's message
    names only argument positions)."""
    shapes = {k: np.shape(v) for k, v in named.items()
              if type(v) not in _NO_SHAPE and np.shape(v) != ()}
    if len(shapes) < 2:             # nothing to broadcast against
        return
    try:
        np.broadcast_shapes(*shapes.values())
    except ValueError:
        listed = ", ".join(f"{k} {v}" for k, v in shapes.items())
        raise InputError(f"inputs of shapes {listed} do not broadcast together: give arrays of "
                         "one length (or length 1), or shapes numpy broadcasts") from None


def predict(tip_radius=None, spacing=None, normal_load=1.0, *, texture: str | None = None,
            skin: str = "normal", work_of_adhesion=None, shear_strength=None,
            shear_law: str | ShearLaw | None = None, loss_fraction=None,
            finger: str | Fingerpad = "thesis-index", deformation_load: str = "applied",
            calibration=None, hydration=None, countersurface: str | Countersurface | None = None,
            countersurface_young_modulus=None, countersurface_poisson_ratio=None,
            shear_strength_at: str = "reference", topography=None, sandpaper: str | None = None,
            **shear_parameters) -> FingerTextureResult | FingerSurfaceResult:
    """Coefficient of friction of a fingerpad on a regular texture, with its explanation.

    With ``topography`` or ``sandpaper`` the surface is a rough one instead, and the result
    that of :func:`predict_surface`.

    Every quantity may be a float or array in SI, a pint quantity, or a text with its unit
    (``"5 um"``); arrays broadcast together. Results are arrays when inputs are.

    Parameters
    ----------
    tip_radius : quantity, optional
        Asperity tip radius R [m]; from ``texture`` if omitted.
    spacing : quantity, optional
        Asperity spacing lambda [m]; from ``texture`` if omitted.
    normal_load : quantity
        Applied normal load F [N]; 1 N by default.
    texture : str, optional
        A texture preset (``R5-L50``; see ``TEXTURE_PRESETS``); explicit values override it.
    skin : str
        ``cleaned``, ``normal`` (default), ``damp`` or ``hydrated`` (conventions page): sets
        the Corneometer reading (42 / 42 / 97 / 110 AU) and through it the stratum-corneum
        softening, the loss fraction and the work of adhesion (docs/hydration.md); ``cleaned``
        has W12 = 0.
    hydration : quantity, optional
        Corneometer reading [AU] (``"97 AU"``) overriding the state's reading.
    work_of_adhesion : quantity, optional
        W12 [N/m]; overrides what ``skin`` implies.
    shear_strength : quantity, optional
        A constant shear strength tau [Pa] (the thesis's reading).
    shear_law : str or ShearLaw, optional
        ``pressure`` (tau0 + alpha p, Paper A Eq 12) or ``viscous`` (eta v / t, Paper A Eq 11)
        with their parameters as keyword arguments, or a ShearLaw object.
    loss_fraction : float, optional
        beta [-]; 0.55 (Ch 4.2) for normal skin by default, mapped to the skin state.
    finger : str or Fingerpad
        The fingerpad: a preset name (``thesis-index``, the default), a finger file written by
        ``tactile finger-profile`` (``.toml``) or a Fingerpad.
    deformation_load : {"applied", "apparent"}
        Load in the deformation term (Eq 3.9 as printed, or the total apparent load).
    calibration : ModelCalibration, str or os.PathLike, optional
        The calibration applied when neither ``shear_strength`` nor ``shear_law`` is given: a
        file from ``tactile fit --output``, or the default (see Notes).
    countersurface : str or Countersurface, optional
        The countersurface material (a preset of ``COUNTERSURFACE_PRESETS``: ``rigid``,
        ``stainless steel``, ``glass``, ``PP``, ``TPU``, ``silicone``); by default the
        texture preset's material, else rigid (the thesis's assumption).
    countersurface_young_modulus, countersurface_poisson_ratio : quantity, optional
        A countersurface by its Young's modulus [Pa] and Poisson ratio [-], given together.
    shear_strength_at : {"reference", "contact"}
        Where the shear-strength law is evaluated on a softened or compliant contact: on the
        calibrated contact (default; the interface keeps its shear strength, the thesis's
        hydration mechanism) or on the contact itself (see ``finger_on_texture``).
    topography : str, os.PathLike or SurfacePatch, optional
        A measured or generated surface instead of a regular texture (:func:`predict_surface`).
    sandpaper : str, optional
        A sandpaper grade (``P400``) instead of a regular texture (:func:`predict_surface`).
    **shear_parameters
        Parameters of the named ``shear_law`` (see its ``PARAMETERS``; texts with units are
        accepted, e.g. ``intrinsic_shear_strength="1 kPa"``).

    Notes
    -----
    With neither ``shear_strength`` nor ``shear_law`` a calibration applies
    (:func:`tactile_friction.calibration.resolve_calibration`, the one place where it is
    settled): ``calibration`` if given (its law, and its loss fraction and works of adhesion
    unless given here), else the shear-strength law with the lowest leave-one-out error on the
    thesis's dry-skin measurements, fitted at beta = 0.55 (so that passing the defaults
    explicitly gives the identical result; another loss fraction is applied with that law, and
    ``tactile fit --loss-fraction B --output FILE`` calibrates at another one). Its provenance
    is recorded in ``result.inputs["calibration"]`` (:func:`resolve_model_inputs`).
    """
    if topography is not None or sandpaper is not None:
        if tip_radius is not None or spacing is not None or texture is not None:
            raise InputError("give a texture (texture, or tip_radius and spacing) or a surface "
                             "(topography or sandpaper), not both")
        return predict_surface(topography=topography, sandpaper=sandpaper,
                               normal_load=normal_load, skin=skin,
                               work_of_adhesion=work_of_adhesion,
                               shear_strength=shear_strength, shear_law=shear_law,
                               loss_fraction=loss_fraction, finger=finger,
                               deformation_load=deformation_load, calibration=calibration,
                               hydration=hydration, countersurface=countersurface,
                               countersurface_young_modulus=countersurface_young_modulus,
                               countersurface_poisson_ratio=countersurface_poisson_ratio,
                               shear_strength_at=shear_strength_at, **shear_parameters)
    tex = texture_preset(texture) if texture is not None else None
    if tip_radius is None:
        if tex is None:
            raise InputError("tip_radius is required (or give a texture preset)")
        tip_radius = tex.tip_radius
    if spacing is None:
        if tex is None:
            raise InputError("spacing is required (or give a texture preset)")
        spacing = tex.spacing
    r = as_si(tip_radius, "tip_radius", "m")
    lam = as_si(spacing, "spacing", "m")
    f = as_si(normal_load, "normal_load", "N")
    _check_shapes(tip_radius=r, spacing=lam, normal_load=f, work_of_adhesion=work_of_adhesion,
                  shear_strength=shear_strength, loss_fraction=loss_fraction,
                  hydration=hydration,
                  countersurface_young_modulus=countersurface_young_modulus,
                  countersurface_poisson_ratio=countersurface_poisson_ratio)
    st = _settle(skin, hydration, countersurface, countersurface_young_modulus,
                 countersurface_poisson_ratio, None if tex is None else tex.material,
                 work_of_adhesion, loss_fraction, finger, shear_strength, shear_law,
                 calibration, shear_parameters)
    settled = st.settled
    heights = {}
    if tex is not None:
        heights = {"asperity_height": tex.asperity_height, "saddle_height": tex.saddle_height}
    result = finger_on_texture(r, lam, f, work_of_adhesion=settled.work_of_adhesion,
                               shear_strength=settled.shear_strength,
                               shear_law=settled.shear_law,
                               loss_fraction=settled.loss_fraction, finger=st.finger,
                               deformation_load=deformation_load, hydration=settled.hydration,
                               countersurface_modulus=st.countersurface_modulus,
                               shear_strength_at=shear_strength_at, **heights)
    result.inputs["texture"] = texture
    cal = st.settled.calibration           # set when the calibrated law applies
    if cal is not None:
        # where the calibration was fitted, mu there is a fitted value, not a prediction
        result.inputs["calibration_points"] = cal.points_of(texture)
    return _finish(result, st)


@dataclasses.dataclass(frozen=True)
class _Settled:
    """What predict and predict_surface settle the same way before calling a chain."""

    settled: object            # calibration.ModelInputs
    condition: object          # bodies.condition.SkinCondition
    countersurface: Countersurface
    finger: Fingerpad
    hydration: object          # the reading given, or None
    moduli: tuple | None = None    # (E [Pa], nu) arrays of custom countersurfaces, or None

    @property
    def countersurface_modulus(self):
        """Reduced modulus of the countersurface(s), Eq 2.7 [Pa]; None when rigid."""
        if self.moduli is not None:
            e, nu = self.moduli
            return e / (1.0 - nu**2)
        e = self.countersurface.reduced_modulus
        return None if math.isinf(e) else e


#: Argument types :func:`_settle` remembers its result for (settled from bundled data only).
_PLAIN = (str, float, int, type(None))


def _settle_key(args: tuple, shear_parameters: dict):
    """The cache key of :func:`_settle`'s arguments, or None when they are not all plain.

    Plain: numbers, names and None (no arrays, no pint quantities), a finger that is a preset
    or a Fingerpad (not a file, which may change), a law given by name or as a (frozen)
    ShearLaw, a preset countersurface or a Countersurface, and no calibration file or object
    (the default calibration is itself computed once, ``calibration.best_calibration``).
    """
    (skin, hydration, countersurface, young, poisson, default_material, work_of_adhesion,
     loss_fraction, finger, shear_strength, shear_law, calibration) = args
    if calibration is not None:
        return None
    for value in (skin, hydration, young, poisson, default_material, work_of_adhesion,
                  loss_fraction, shear_strength):
        if type(value) not in _PLAIN:
            return None
    if not (type(countersurface) in _PLAIN or isinstance(countersurface, Countersurface)):
        return None
    if not (isinstance(finger, Fingerpad) or (type(finger) is str and finger in FINGER_PRESETS)):
        return None
    if not (type(shear_law) in _PLAIN or isinstance(shear_law, ShearLaw)):
        return None
    if any(type(v) not in _PLAIN for v in shear_parameters.values()):
        return None
    return args + (tuple(sorted(shear_parameters.items())),)


@functools.lru_cache(maxsize=256)
def _settle_cached(*key) -> _Settled:
    return _settle_now(*key[:-1], dict(key[-1]))


def _settle(*args) -> _Settled:
    """Skin state, countersurface, finger and the calibrated law, settled once for a chain.

    The same arguments settle the same way (from bundled tables and the default calibration,
    which do not change), so plain arguments (``_settle_key``) are settled once and
    remembered: a scalar ``predict`` does not map the skin state again on every call.
    """
    *positional, shear_parameters = args
    key = _settle_key(tuple(positional), shear_parameters)
    if key is not None:
        try:
            return _settle_cached(*key)
        except TypeError:               # an unhashable law or countersurface: settle anew
            pass
    return _settle_now(*args)


def _settle_now(skin, hydration, countersurface, countersurface_young_modulus,
                countersurface_poisson_ratio, default_material, work_of_adhesion, loss_fraction,
                finger, shear_strength, shear_law, calibration, shear_parameters) -> _Settled:
    """What :func:`_settle` computes."""
    cond = skin_condition(skin)
    h = None if hydration is None else as_si(hydration, "hydration", "AU", min_inclusive=True)
    moduli = None
    if (np.ndim(countersurface_young_modulus) or np.ndim(countersurface_poisson_ratio)) and \
            countersurface is None and countersurface_young_modulus is not None and \
            countersurface_poisson_ratio is not None:
        # a list of custom countersurfaces: their moduli broadcast through the chain (Eq 2.7)
        moduli = countersurface_moduli(countersurface_young_modulus,
                                       countersurface_poisson_ratio)
        cs = Countersurface(float(moduli[0].flat[0]), float(moduli[1].flat[0]))
    else:
        cs = resolve_countersurface(countersurface, countersurface_young_modulus,
                                    countersurface_poisson_ratio, default=default_material)
    w = None if work_of_adhesion is None else as_si(
        work_of_adhesion, "work_of_adhesion", "N/m", min_inclusive=True)
    beta = None if loss_fraction is None else as_si(
        loss_fraction, "loss_fraction", "", minimum=0.0, maximum=1.0, min_inclusive=True)
    fp = resolve_finger(finger)

    if shear_strength is not None and shear_law not in (None, "constant"):
        raise InputError("give shear_strength (a constant) or shear_law, not both")
    if shear_parameters:
        _check_keywords(shear_parameters, shear_law)
    tau = None if shear_strength is None else as_si(shear_strength, "shear_strength", "Pa",
                                                    min_inclusive=True)
    arrays = [k for k, v in shear_parameters.items() if np.ndim(v)]
    if arrays:
        raise InputError(f"{', '.join(arrays)} = {shear_parameters[arrays[0]]!r}: a law's "
                         f"parameter takes one value per call (give the values one call at a "
                         f"time; 'tactile predict' does so for a list)")
    if shear_law == "constant" and tau is not None and np.ndim(tau):
        law = None                   # the constant law of an array of shear strengths
    elif shear_law == "constant":    # the constant law by name: its parameter is shear_strength
        law, tau = make_shear_law("constant", **({} if tau is None else {"shear_strength": tau}),
                                  **shear_parameters), None
    else:
        law = shear_law if isinstance(shear_law, ShearLaw) or shear_law is None else \
            make_shear_law(shear_law, **shear_parameters)
    settled = resolve_model_inputs(tau, law, calibration=calibration, loss_fraction=beta,
                                   work_of_adhesion=w, skin=cond.name, hydration=h)
    return _Settled(settled, cond, cs, fp, h, moduli)


#: Names users reach for, and the keyword :func:`predict` calls them.
_ALIASES = {"load": "normal_load", "force": "normal_load", "F": "normal_load",
            "radius": "tip_radius", "R": "tip_radius", "asperity_radius": "tip_radius",
            "pitch": "spacing", "period": "spacing", "wavelength": "spacing",
            "W12": "work_of_adhesion", "adhesion_energy": "work_of_adhesion",
            "surface_energy": "work_of_adhesion", "beta": "loss_fraction",
            "tau": "shear_strength", "skin_state": "skin", "skin_condition": "skin",
            "material": "countersurface", "counter_surface": "countersurface",
            "young_modulus": "countersurface_young_modulus",
            "poisson_ratio": "countersurface_poisson_ratio", "law": "shear_law"}


def _check_keywords(extra: dict, shear_law, function=None) -> None:
    """Refuse keywords that are not a parameter of ``function`` (:func:`predict` by default)
    nor of the named shear law, suggesting the nearest name (``load`` -> ``normal_load``)."""
    import difflib
    import inspect

    from .friction import SHEAR_LAWS

    function = predict if function is None else function
    own = [p for p in inspect.signature(function).parameters if p != "shear_parameters"]
    law_cls = SHEAR_LAWS.get(shear_law) if isinstance(shear_law, str) else None
    law_params = [p.name for p in law_cls.PARAMETERS] if law_cls is not None else []
    every_law = sorted({p.name for cls in SHEAR_LAWS.values() for p in cls.PARAMETERS})
    if law_cls is not None:
        unknown = [k for k in extra if k not in law_params]
    elif shear_law is None:
        unknown = list(extra)
    else:
        return                      # a ShearLaw object or an unknown name: the law says
    if not unknown:
        return
    hints = []
    for k in sorted(unknown):
        if k in every_law:
            laws = [n for n, cls in SHEAR_LAWS.items() if k in [p.name for p in cls.PARAMETERS]]
            hints.append(f"{k!r} is a parameter of the shear law{'s' if len(laws) > 1 else ''} "
                         f"{', '.join(map(repr, laws))}: give shear_law={laws[0]!r} with it")
            continue
        best = _ALIASES.get(k) or next(iter(difflib.get_close_matches(
            k, own + law_params + every_law, n=1, cutoff=0.6)), None)
        if best in every_law and best not in law_params:
            hints.append(f"{k!r}: did you mean {best!r} (a parameter of a shear law: give "
                         f"shear_law with it)?")
        elif best:
            hints.append(f"{k!r}: did you mean {best!r}?")
        else:
            hints.append(f"{k!r} is not a parameter")
    where = f"of shear_law {shear_law!r} ({', '.join(law_params)}) or " if law_cls else ""
    raise InputError(f"unexpected keyword argument{'s' if len(unknown) > 1 else ''} "
                     f"{', '.join(map(repr, sorted(unknown)))}: not a parameter {where}of "
                     f"{function.__name__}; " + "; ".join(hints))


def _finish(result, st: _Settled):
    """The inputs every prediction records, and the countersurface caution, on a result."""
    cond, cs, cal = st.condition, st.countersurface, st.settled.calibration
    result.inputs.update({"skin": cond.name,
                          "hydration": cond.hydration if st.hydration is None else st.hydration,
                          "countersurface": cs.name})
    if st.moduli is not None:
        result.inputs.update({"countersurface_young_modulus": st.moduli[0],
                              "countersurface_poisson_ratio": st.moduli[1]})
    elif not math.isinf(cs.reduced_modulus):
        result.inputs.update({"countersurface_young_modulus": cs.young_modulus,
                              "countersurface_poisson_ratio": cs.poisson_ratio})
    if cal is not None:
        result.inputs["calibration"] = cal.provenance
        metal = {"rigid", "stainless steel"}
        if cs.name != cal.countersurface and not {cs.name, cal.countersurface} <= metal:
            # the calibrated interface on another material: a caution, per result, set on
            # the chain's own new result (a copy would make its result checks again, and
            # derive the fields they read)
            object.__setattr__(result, "validity_flags", np.asarray(
                result.validity_flags) | evaluate_limits(countersurface_mismatch=1.0))
    return result


@functools.lru_cache(maxsize=32)
def _sandpaper_summits(grade: str):
    from .models.finger_on_surface import SummitLadder
    from .surface.sandpaper import sandpaper_topography

    return SummitLadder(sandpaper_topography(grade))


def sandpaper_summits(grade: str):
    """The summit ladder of a sandpaper grade's generated topography (``surface.sandpaper``,
    default size and seed), generated once per grade and kept.

    Parameters
    ----------
    grade : str
        A FEPA P grade, ``P80`` to ``P2500``.
    """
    from .surface.sandpaper import sandpaper_preset

    return _sandpaper_summits(sandpaper_preset(grade).grade)


def predict_surface(topography=None, normal_load=1.0, *, sandpaper: str | None = None,
                    skin: str = "normal", work_of_adhesion=None, shear_strength=None,
                    shear_law: str | ShearLaw | None = None, loss_fraction=None,
                    finger: str | Fingerpad = "thesis-index", deformation_load: str = "applied",
                    calibration=None, hydration=None,
                    countersurface: str | Countersurface | None = None,
                    countersurface_young_modulus=None, countersurface_poisson_ratio=None,
                    shear_strength_at: str = "reference", unit=None, physical_sizes=None,
                    detrend: str = "slope", return_contacts: bool = False,
                    **shear_parameters):
    """Coefficient of friction of a fingerpad on a measured or generated rough surface.

    The rough-surface chain (``models.finger_on_surface``: summits of the scan in JKR contact,
    the scan scaled to the ridge contact) with the inputs settled as in :func:`predict`.

    Parameters
    ----------
    topography : str, os.PathLike, SurfacePatch or SummitLadder, optional
        A topography file (every format SurfaceTopography reads), a patch, or its summits.
    normal_load : quantity
        Applied normal load F [N]; 1 N by default.
    sandpaper : str, optional
        A sandpaper grade (``P400``; ``surface.sandpaper``): its generated topography, on
        silicon carbide. Give it or ``topography``.
    skin, work_of_adhesion, shear_strength, shear_law, loss_fraction, finger : optional
        As in :func:`predict`.
    deformation_load, calibration, hydration, countersurface : optional
        As in :func:`predict`; a sandpaper's countersurface is silicon carbide (rigid).
    countersurface_young_modulus, countersurface_poisson_ratio : quantity, optional
        As in :func:`predict`.
    shear_strength_at : {"reference", "contact"}
        As in :func:`predict`.
    unit : str, optional
        Height unit of a file that does not state it (``"um"``).
    physical_sizes : tuple, optional
        Scan size (x, y) [m] of a file that does not state it.
    detrend : {"none", "height", "slope", "curvature"}
        Detrending of a file read (default: a plane removed, the scan's tilt).
    return_contacts : bool
        Also return the contact spots of the scan at the (one) load, as ``finger_on_surface``.
    **shear_parameters
        Parameters of the named ``shear_law``.

    Returns
    -------
    FingerSurfaceResult, or (FingerSurfaceResult, dict) with ``return_contacts``
    """
    from .models.finger_on_surface import SummitLadder, finger_on_surface

    if (topography is None) == (sandpaper is None):
        raise InputError("give exactly one of topography (a file) and sandpaper (a grade)")
    default_material = None
    if sandpaper is not None:
        surface = sandpaper_summits(sandpaper)
        default_material = "rigid"
    elif isinstance(topography, SummitLadder) or hasattr(topography, "heights"):
        surface = topography
    else:
        from .surface.topography import read_topography

        surface = read_topography(topography, unit=unit, physical_sizes=physical_sizes,
                                  detrend=detrend)
    f = as_si(normal_load, "normal_load", "N")
    if shear_parameters:
        _check_keywords(shear_parameters, shear_law, predict_surface)
    st = _settle(skin, hydration, countersurface, countersurface_young_modulus,
                 countersurface_poisson_ratio, default_material, work_of_adhesion,
                 loss_fraction, finger, shear_strength, shear_law, calibration,
                 shear_parameters)
    settled = st.settled
    result = finger_on_surface(surface, f, work_of_adhesion=settled.work_of_adhesion,
                               shear_strength=settled.shear_strength,
                               shear_law=settled.shear_law,
                               loss_fraction=settled.loss_fraction, finger=st.finger,
                               deformation_load=deformation_load, hydration=settled.hydration,
                               countersurface_modulus=st.countersurface_modulus,
                               shear_strength_at=shear_strength_at,
                               return_contacts=return_contacts)
    if return_contacts:
        result, spots = result
        result.inputs["sandpaper"] = sandpaper
        return _finish(result, st), spots
    result.inputs["sandpaper"] = sandpaper
    return _finish(result, st)
