"""Level 1 checks: skin elasticity, E*_eff(a) of the forearm (Ch 2.2.1, Ch 2.3, Paper B).

Reproduction checks: E*_eff(a) of Eq 2.9-2.10 with Table 2.1, called as the thesis's formula
(:func:`~tactile_friction.skin.layered.layered_effective_modulus` with the Table 2.1 layers),
whatever skin model the package ships as its default. The two Ch 2.3 power-law constants are
context checks: their units are not printed (see ``_CH23_WHY``).
"""

from __future__ import annotations

from functools import cache, partial

import numpy as np

from ...models.probe_on_skin import THESIS_CH23_LAWS, probe_on_forearm
from ...skin import LayeredSkin, length_scale_from_indentation, skin_preset
from ...skin.layered import layered_effective_modulus
from .probe import PROBE_SHEAR_STRENGTH
from .registry import CheckSpec, Computed, printed_check

__all__ = ["checks"]

_check = partial(printed_check, group="skin elasticity")


@cache
def _dry_skin() -> LayeredSkin:
    """The dry forearm of Table 2.1 (built on first use)."""
    return skin_preset("forearm-dry")


def _eq_2_9(a):
    """E*_eff(a) of Eq 2.9-2.10 with the dry layers of Table 2.1 [Pa]."""
    s = _dry_skin()
    return layered_effective_modulus(a, s.thicknesses, s.moduli, s.substrate_modulus)


def _modulus(a: float) -> float:
    return float(_eq_2_9(a))


def _modulus_1um():
    return Computed(_modulus(1e-6) / 1e6, "Eq 2.9-2.10 with Table 2.1 (dry).")


def _modulus_mm():
    e = _eq_2_9(np.geomspace(1e-3, 3e-3, 50)) / 1e3
    return Computed(float(e.min()), (
        f"E*_eff is {e.min():.1f}-{e.max():.1f} kPa over 1-3 mm. 'Several kPa' is read as 1-20 "
        "kPa; the in vivo literature of Ch 2.2.1 spans 5-53 kPa."))


def _paper_b_abstract(radius):
    a = float(length_scale_from_indentation(10e-6, "sphere", tip_radius=radius))
    return _modulus(a) / 1e6, a


def _paper_b_small():
    e, a = _paper_b_abstract(10e-6)
    return Computed(e, (
        f"a = sqrt(delta R) = {a * 1e6:.1f} um (Paper B Eq 8). The abstract's pair 0.15 -> 0.015 "
        "MPa is exactly a factor 10 and reads as rounded off Fig 6; agreement within 10% is "
        "required."))


def _paper_b_large():
    e, a = _paper_b_abstract(10e-3)
    return Computed(e, f"a = sqrt(delta R) = {a * 1e3:.3f} mm (Paper B Eq 8); tolerance as above.")


@cache
def _probe_fit():
    loads = np.geomspace(0.01, 2.0, 20)
    # the power laws fitted to Eq 2.9 over the contact radii of the probe (independent of tau)
    return probe_on_forearm(7.8e-3, loads, shear_strength=PROBE_SHEAR_STRENGTH,
                            skin=_dry_skin(), laws="fitted", adhesion="macro")


def _exp_macro():
    return Computed(_probe_fit().macro_exponent, (
        "Log-log fit of Eq 2.9 over the scales the probe of Table 2.2 case 6 uses; '~' is a value "
        "read off a figure: within 10%."))


def _exp_meso():
    res = _probe_fit()
    return Computed(res.meso_exponent, ("Fit over the plateau contact radii (R_i = "
                                        f"{res.plateau_radius * 1e6:.1f} um); within 10%."))


def _exp_micro():
    return Computed(_dry_skin().power_law(1e-6, 10e-6).exponent,
                    "Fit over the scale of surface roughness (< 10 um, Ch 2.2.1); within 10%.")


_CH23_WHY = (
    " Context, not reproduction: the text prints C0 and Ci without units, so there is no printed "
    "precision to reproduce them at; the unit-free part of the same fit, the exponents alpha and "
    "beta, is reproduced by skin.exponent-macro and skin.exponent-meso (which agree). This check "
    "states how the constants, read in SI, relate to the curve the thesis says they describe "
    "(docs/errata.md, 'Units of the Ch 2.3 power-law constants').")


def _ch23(law: int, a: float, note: str) -> Computed:
    """Ch 2.3 law ``law`` (0 macro, 1 meso) read in SI at ``a``, against the layered curve."""
    return Computed(float(THESIS_CH23_LAWS[law].modulus(a)) / 1e3, note + _CH23_WHY,
                    reference=_modulus(a) / 1e3)


def _ch23_meso():
    return _ch23(1, 50e-6, (
        "The text gives no units for Ci = 6. Read in SI (Pa, m) it is about 11x below the curve "
        f"it is said to describe; read with a in mm and E in kPa it gives {6 * 0.05 ** -0.64:.0f} "
        "kPa. Not tuned: the default uses power laws fitted to the curve."))


def _ch23_macro():
    return _ch23(0, 3e-3, ("C0 = 1e5 in SI gives about a third of the curve at 3 mm; the unit "
                           "reading of the printed constants is unknown (docs/errata.md)."))


def checks() -> list[CheckSpec]:
    """The skin-elasticity checks, in report order."""
    return [
        _check("skin.modulus-1um", "E*_eff of the forearm (Table 2.1) at a = 1 um", "MPa",
               _modulus_1um),
        _check("skin.modulus-mm", "Minimum of E*_eff over 1-3 mm length scales", "kPa",
               _modulus_mm),
        _check("skin.paperB-10um-R10um", "E*_eff at 10 um indentation with a 10 um radius "
               "indenter", "MPa", _paper_b_small),
        _check("skin.paperB-10um-R10mm", "E*_eff at 10 um indentation with a 10 mm radius "
               "indenter", "MPa", _paper_b_large),
        _check("skin.exponent-macro", "Macro power-law exponent of E*_eff (fit over the contact "
               "radii of a 7.8 mm probe at 0.01-2 N)", "1", _exp_macro),
        _check("skin.exponent-meso", "Meso power-law exponent of E*_eff (fit over the microrelief "
               "plateau contact radii of the same probe)", "1", _exp_meso),
        _check("skin.exponent-micro", "Micro power-law exponent of E*_eff (fit over 1-10 um)", "1",
               _exp_micro),
        _check("skin.ch23-meso-constant", "Ch 2.3 meso law Ci = 6, beta = -0.64 read in SI, "
               "against the layered curve at a = 50 um", "kPa", _ch23_meso, section="context"),
        _check("skin.ch23-macro-constant", "Ch 2.3 macro law C0 = 1e5, alpha = 0.47 read in SI, "
               "against the layered curve at a = 3 mm", "kPa", _ch23_macro, section="context"),
    ]
