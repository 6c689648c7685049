"""Level 2b checks: the fingerpad on textures (Ch 3-4, Paper C, Paper E)."""

from __future__ import annotations

from functools import cache, partial

from ...bodies import finger_preset, skin_condition, texture_preset
from ...calibration import DEFAULT_LOSS_FRACTION, default_calibration, per_sample_shear_strength
from ...data import read_table
from ...models.finger_on_texture import finger_on_texture
from ..published import Published
from .registry import CheckSpec, Computed, printed_check

__all__ = ["DRY_TEXTURES", "calibrated_chain", "checks"]

#: The five dry-skin textures of Ch 4.2 with measured coefficients of friction.
DRY_TEXTURES = ("R5-L20", "R5-L50", "R5-L100", "R2-L20", "R10-L100")

_GROUP = "fingerpad on texture"
_check = partial(printed_check, group=_GROUP)

_MU_DRY_NOTE = (
    "the least-squares constant over the five dry textures; agreement within the 20% measurement "
    "SD. A single tau does not fit all five: the model's dependence on tip radius at fixed "
    "spacing is stronger than measured (the thesis fits tau per sample, 1.4-4.5 MPa).")
_MU_DAMP_NOTE = ("Only W12 changes with hydration here; the thesis attributes the threefold rise "
                 "to softening of the stratum corneum, for which it gives no fingerpad power law.")
_MUDEF_NOTE = ("Over the five dry textures at 1 N with Eq 3.9 as printed (deformation term times "
               "the applied load). With the apparent load instead (deformation_load='apparent', "
               "docs/errata.md) the range is {app}.")


@cache
def _finger():
    return finger_preset("thesis-index")


def calibrated_chain(texture: str, normal_load, **options):
    """The finger-on-texture chain with the default calibration (tau and beta of Ch 4.2).

    Parameters
    ----------
    texture : str
        Bundled texture name.
    normal_load : float or array_like
        Applied load [N].
    **options
        Further keyword arguments of
        :func:`~tactile_friction.models.finger_on_texture.finger_on_texture`.
    """
    t = texture_preset(texture)
    return finger_on_texture(t.tip_radius, t.spacing, normal_load,
                             shear_strength=default_calibration().shear_strength,
                             loss_fraction=DEFAULT_LOSS_FRACTION, **options)


def _alpha():
    return Computed(_finger().modulus_exponent, "alpha = 2/n - 3 (Eq 3.2).")


def _modulus_1n():
    finger = _finger()
    return Computed(float(finger.modulus_at_load(1.0)) / 1e3, (
        "C0 is not printed and is derived from this value (docs/errata.md), so the check confirms "
        f"the derivation round trip: A0(1 N) = {float(finger.apparent_contact_area(1.0)) * 1e6:.1f} "
        "mm^2."))


def _ridge():
    return Computed(_finger().ridge_area_ratio, "a1 = 175 um, eta = 1.680/mm (Paper C Table 3).")


@cache
def _tau_per_sample() -> dict[str, tuple[float, float]]:
    return {t: (mu, tau) for t, mu, tau in per_sample_shear_strength(DEFAULT_LOSS_FRACTION)}


def _tau(texture):
    mu, tau = _tau_per_sample()[texture]
    return Computed(tau / 1e6, f"Measured mu = {mu:g} (Ch 4.2); W12 = 20 mN/m; Eq 3.9 solved for tau.")


def _mu_dry(texture):
    return Computed(float(calibrated_chain(texture, 1.0).friction_coefficient),
                    f"tau = {default_calibration().shear_strength / 1e6:.2f} MPa, {_MU_DRY_NOTE}")


def _mu_damp(texture):
    w = skin_condition("hydrated").work_of_adhesion
    return Computed(float(calibrated_chain(texture, 1.0, work_of_adhesion=w).friction_coefficient),
                    _MU_DAMP_NOTE)


def _measured_checks(skin: str, stem: str, condition: str, text: str, source: str,
                     compute) -> list[CheckSpec]:
    """One check per dry texture against ``measured_friction.csv`` (skin state ``skin``)."""
    measured = {r["texture"]: float(r["friction_coefficient"])
                for r in read_table("measured_friction") if r["skin"] == skin}
    return [CheckSpec(f"texture.{stem}-{t}", f"Coefficient of friction on {t}, {condition}", "1",
                      Published(text.format(mu=measured[t]), source, "relative", value=measured[t],
                                tolerance=0.20),
                      partial(compute, t), _GROUP)
            for t in DRY_TEXTURES]


def _adhesion_force(w, note):
    t = texture_preset("R5-L20")
    return Computed(float(finger_on_texture(t.tip_radius, t.spacing, 1.0, work_of_adhesion=w,
                                            shear_strength=0.0).adhesion_force), note)


@cache
def _mu_def_range(beta: float, deformation_load: str) -> tuple[float, float]:
    out = []
    for t in DRY_TEXTURES:
        tex = texture_preset(t)
        out.append(float(finger_on_texture(
            tex.tip_radius, tex.spacing, 1.0, shear_strength=0.0, loss_fraction=beta,
            deformation_load=deformation_load).deformation_friction_coefficient))
    return min(out), max(out)


def _mu_def(end: int):
    low, high = _mu_def_range(0.5, "apparent")
    return Computed(_mu_def_range(0.5, "applied")[end],
                    _MUDEF_NOTE.format(app=f"{low:.3f}-{high:.3f}"))


def checks() -> list[CheckSpec]:
    """The fingerpad-on-texture checks, in report order."""
    return [
        _check("finger.alpha", "Macro exponent alpha of the fingerpad from the inkpad exponent "
               "n = 0.36", "1", _alpha),
        _check("finger.modulus-1N", "Effective modulus of the fingerpad at 1 N", "kPa",
               _modulus_1n),
        _check("finger.ridge-ratio", "Fingerprint contact ratio A1/A0 = 2 a1 eta", "1", _ridge),
        *(_check(f"texture.tau-{t}", f"Shear strength that reproduces the measured mu on {t} "
                 "(dry skin, 1 N, beta = 0.55)", "MPa", partial(_tau, t)) for t in DRY_TEXTURES),
        *_measured_checks("normal", "mu-dry", "dry skin, 1 N, with the default calibration (one "
                          "tau for all textures)", "{mu:g}, SD 10-20%",
                          "Thesis Ch 4.2 (Figs 4.8-4.9); Paper E Sec 4.2", _mu_dry),
        *_measured_checks("damp", "mu-damp", "damp skin, 1 N (W12 = 100 mN/m, the dry calibration "
                          "otherwise)", "about {mu:g}", "Thesis Ch 4.2 (Fig 4.10); Paper E Sec 3.1",
                          _mu_damp),
        _check("texture.adhesion-force-min", "Total adhesion force, R5-L20, 1 N, cleaned skin "
               "(W12 = 0)", "N", partial(_adhesion_force, 0.0,
                                         "N F_adh,i = N 3/2 pi R W12 (Eq 2.23, 3.6).")),
        _check("texture.adhesion-force-max", "Total adhesion force, R5-L20, 1 N, hydrated skin "
               "(W12 = 100 mN/m)", "N", partial(_adhesion_force, 0.1, (
                   "N = 1.45e5 asperities in contact; W12 = 100 mN/m is the hydrated value of "
                   "Ch 2.3."))),
        _check("texture.mu-def-min", "Smallest deformation friction coefficient (beta = 0.5)", "1",
               partial(_mu_def, 0)),
        _check("texture.mu-def-max", "Largest deformation friction coefficient (beta = 0.5)", "1",
               partial(_mu_def, 1)),
    ]
