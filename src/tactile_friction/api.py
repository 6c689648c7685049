"""The top-level Python API: :func:`predict` (the inputs of ``tactile predict``)."""

from __future__ import annotations

import numpy as np

from .bodies.condition import skin_condition
from .bodies.finger import Fingerpad, finger_preset
from .bodies.texture import texture_preset
from .calibration import DEFAULT_LOSS_FRACTION, default_calibration
from .friction import ShearLaw
from .friction import shear_law as make_shear_law
from .models.finger_on_texture import FingerTextureResult, finger_on_texture
from .units import InputError, as_si

__all__ = ["predict"]

_LAW_PARAMETERS = {
    "pressure": {"intrinsic_shear_strength": "Pa", "pressure_coefficient": ""},
    "viscous": {"viscosity": "Pa*s", "sliding_velocity": "m/s", "film_thickness": "m"},
    "constant": {"shear_strength_value": "Pa"},
}


def _resolve_finger(finger: str | Fingerpad) -> Fingerpad:
    """A Fingerpad from an object, a preset name or a finger file (``.toml``)."""
    if isinstance(finger, Fingerpad):
        return finger
    if str(finger).endswith(".toml") or "/" in str(finger):
        from .measurement.finger_profile import read_finger_file

        return read_finger_file(finger)
    return finger_preset(finger)


def predict(tip_radius=None, spacing=None, normal_load=1.0, *, texture: str | None = None,
            skin: str = "normal", work_of_adhesion=None, shear_strength=None,
            shear_law: str | ShearLaw | None = None, loss_fraction=None,
            finger: str | Fingerpad = "thesis-index", deformation_load: str = "applied",
            **shear_parameters) -> FingerTextureResult:
    """Coefficient of friction of a fingerpad on a regular texture, with its explanation.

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
        ``cleaned``, ``normal`` (default) or ``hydrated``: sets the work of adhesion.
    work_of_adhesion : quantity, optional
        W12 [N/m]; overrides what ``skin`` implies.
    shear_strength : quantity, optional
        A constant shear strength tau [Pa] (the thesis's reading).
    shear_law : str or ShearLaw, optional
        ``pressure`` (tau0 + alpha p, Paper A Eq 12) or ``viscous`` (eta v / t, Paper A Eq 11)
        with their parameters as keyword arguments, or a ShearLaw object.
    loss_fraction : float, optional
        beta [-]; 0.55 (Ch 4.2) by default.
    finger : str or Fingerpad
        The fingerpad: a preset name (``thesis-index``, the default), a finger file written by
        ``tactile finger-profile`` (``.toml``) or a Fingerpad.
    deformation_load : {"applied", "apparent"}
        Load in the deformation term (Eq 3.9 as printed, or the total apparent load).

    With neither ``shear_strength`` nor ``shear_law`` the default calibration applies: the
    shear-strength law with the lowest leave-one-out error on the thesis's dry-skin measurements
    (:func:`tactile_friction.fitting.best_calibration`; with a ``loss_fraction`` other than the
    default, the least-squares constant at that loss fraction); its provenance is recorded in
    ``result.inputs["calibration"]``.
    """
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
    cond = skin_condition(skin)
    w = cond.work_of_adhesion if work_of_adhesion is None else as_si(
        work_of_adhesion, "work_of_adhesion", "N/m", min_inclusive=True)
    beta = DEFAULT_LOSS_FRACTION if loss_fraction is None else as_si(
        loss_fraction, "loss_fraction", "", minimum=0.0, maximum=1.0, min_inclusive=True)
    fp = _resolve_finger(finger)

    calibration = None
    law: ShearLaw | None = None
    tau = None
    if shear_strength is not None and shear_law is not None:
        raise InputError("give shear_strength (a constant) or shear_law, not both")
    if shear_strength is not None:
        tau = as_si(shear_strength, "shear_strength", "Pa", min_inclusive=True)
    elif shear_law is not None:
        if isinstance(shear_law, ShearLaw):
            law = shear_law
        else:
            expected = _LAW_PARAMETERS.get(shear_law)
            if expected is None:
                raise InputError(f"shear_law = {shear_law!r} is unknown: expected one of "
                                 f"{', '.join(_LAW_PARAMETERS)}")
            unknown = set(shear_parameters) - set(expected)
            if unknown:
                raise InputError(f"shear_law {shear_law!r} takes {', '.join(expected)}; "
                                 f"unknown: {', '.join(sorted(unknown))}")
            params = {k: as_si(v, k, expected[k], min_inclusive=True)
                      for k, v in shear_parameters.items()}
            law = make_shear_law(shear_law, **params)
    else:
        if shear_parameters:
            raise InputError(f"unexpected arguments: {', '.join(sorted(shear_parameters))}")
        if loss_fraction is None:
            from .fitting import best_calibration

            best, calibration = best_calibration()
            law = best.shear_law()
        else:       # the best law was fitted at beta = 0.55: refit the constant at this beta
            cal = default_calibration(float(np.mean(beta)))
            tau = cal.shear_strength
            calibration = cal.provenance

    heights = {}
    if tex is not None:
        heights = {"asperity_height": tex.asperity_height, "saddle_height": tex.saddle_height}
    result = finger_on_texture(r, lam, f, work_of_adhesion=w, shear_strength=tau,
                               shear_law=law, loss_fraction=beta, finger=fp,
                               deformation_load=deformation_load, **heights)
    result.inputs.update({"skin": cond.name, "texture": texture})
    if calibration is not None:
        result.inputs["calibration"] = calibration
    return result
