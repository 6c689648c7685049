"""The checks of ``tactile validate``: every published number the model computes.

Each check recomputes a number from the model and compares it with the value the thesis prints
(:mod:`.published` holds the agreement rules). Nothing here is tuned to agree: where the model
does not reproduce a number the check says so, and its note explains why.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import cache

import numpy as np

from ..bodies import PROBE_CASES, finger_preset, skin_condition, texture_preset
from ..calibration import DEFAULT_LOSS_FRACTION, default_calibration, per_sample_shear_strength
from ..contact import hertz_max_pressure, max_surface_tensile_stress, max_von_mises_stress
from ..data import read_table
from ..friction import lipid_film_thickness, pressure_dependent_shear_strength, viscous_shear_strength
from ..models.finger_on_texture import finger_on_texture
from ..models.probe_on_skin import (
    DEFAULT_FEATURE_DENSITY,
    DEFAULT_ROUGHNESS_RZ,
    THESIS_CH23_LAWS,
    plateau_radius,
    probe_on_forearm,
    real_contact_area_closed_form,
)
from ..models.scaling import minimum_modulus_for_elastic_contact, scaling_coefficients
from ..skin import length_scale_from_indentation, skin_preset
from .published import Published

__all__ = ["CHECKS", "CheckResult", "CheckSpec", "literature_points", "run_checks"]

#: Shear strength of the forearm probe checks [Pa] (the thesis's fitting parameter is not
#: printed; 10 kPa lies inside the 5-25 kPa Paper A gives for Adams et al.).
PROBE_SHEAR_STRENGTH = 10e3
PROBE_LOSS_FRACTION = 0.3


@dataclass(frozen=True)
class CheckSpec:
    id: str
    description: str
    unit: str
    published: Published
    compute: Callable[[], tuple]
    group: str


@dataclass(frozen=True)
class CheckResult:
    id: str
    description: str
    published: Published
    computed: float
    unit: str
    agrees: bool
    note: str
    group: str

    def as_json(self) -> dict:
        return {"id": self.id, "description": self.description,
                "published": self.published.as_json(), "computed": self.computed,
                "unit": self.unit, "agrees": self.agrees, "note": self.note,
                "group": self.group}


CHECKS: list[CheckSpec] = []


def check(id: str, description: str, unit: str, published: Published, group: str):
    """Register ``fn`` (returning computed value and note) as a check.

    Parameters
    ----------
    id, description, unit : str
        Identifier, what is computed, unit of the computed value.
    published : Published
        The printed value, its source and agreement rule.
    group : str
        Model level the check belongs to (a section of the report).
    """

    def register(fn):
        CHECKS.append(CheckSpec(id, description, unit, published, fn, group))
        return fn
    return register


DRY = skin_preset("forearm-dry")
FINGER = finger_preset("thesis-index")

# -- Level 1: skin elasticity (Ch 2.2.1, Paper B) ----------------------------------------------


@check("skin.modulus-1um", "E*_eff of the forearm (Table 2.1) at a = 1 um", "MPa",
       Published("about 1 MPa at a length scale of 1 um", "Thesis Ch 5.1; Paper B Conclusions",
                 "decimals", value=1.0, decimals=0), "skin elasticity")
def _modulus_1um():
    return float(DRY.effective_modulus(1e-6)) / 1e6, "Eq 2.9-2.10 with Table 2.1 (dry)."


@check("skin.modulus-mm", "Minimum of E*_eff over 1-3 mm length scales", "kPa",
       Published("several kPa at the millimeter scale", "Thesis Ch 5.1", "range", low=1.0,
                 high=20.0, decimals=0), "skin elasticity")
def _modulus_mm():
    a = np.geomspace(1e-3, 3e-3, 50)
    e = DRY.effective_modulus(a) / 1e3
    return float(e.min()), (f"E*_eff is {e.min():.1f}-{e.max():.1f} kPa over 1-3 mm. 'Several kPa' "
                            "is read as 1-20 kPa; the in vivo literature of Ch 2.2.1 spans 5-53 kPa.")


def _paper_b_abstract(radius):
    a = float(length_scale_from_indentation(10e-6, "sphere", tip_radius=radius))
    return float(DRY.effective_modulus(a)) / 1e6, a


@check("skin.paperB-10um-R10um", "E*_eff at 10 um indentation with a 10 um radius indenter",
       "MPa", Published("0.15 MPa", "Paper B Abstract", "relative", value=0.15, tolerance=0.10),
       "skin elasticity")
def _paper_b_small():
    e, a = _paper_b_abstract(10e-6)
    return e, (f"a = sqrt(delta R) = {a * 1e6:.1f} um (Paper B Eq 8). The abstract's pair 0.15 -> "
               "0.015 MPa is exactly a factor 10 and reads as rounded off Fig 6; agreement within "
               "10% is required.")


@check("skin.paperB-10um-R10mm", "E*_eff at 10 um indentation with a 10 mm radius indenter",
       "MPa", Published("0.015 MPa", "Paper B Abstract", "relative", value=0.015,
                        tolerance=0.10), "skin elasticity")
def _paper_b_large():
    e, a = _paper_b_abstract(10e-3)
    return e, f"a = sqrt(delta R) = {a * 1e3:.3f} mm (Paper B Eq 8); tolerance as above."


def _probe_fit():
    loads = np.geomspace(0.01, 2.0, 20)
    return probe_on_forearm(7.8e-3, loads, shear_strength=PROBE_SHEAR_STRENGTH)


@check("skin.exponent-macro", "Macro power-law exponent of E*_eff (fit over the contact radii "
       "of a 7.8 mm probe at 0.01-2 N)", "1",
       Published("alpha ~ 0.47", "Thesis Fig 2.3 caption; Ch 2.2.1", "relative", value=0.47,
                 tolerance=0.10), "skin elasticity")
def _exp_macro():
    res = _probe_fit()
    return res.macro_exponent, ("Log-log fit of Eq 2.9 over the scales the probe of Table 2.2 "
                                "case 6 uses; '~' is a value read off a figure: within 10%.")


@check("skin.exponent-meso", "Meso power-law exponent of E*_eff (fit over the microrelief "
       "plateau contact radii of the same probe)", "1",
       Published("beta ~ -0.64", "Thesis Fig 2.3 caption; Ch 2.3", "relative", value=-0.64,
                 tolerance=0.10), "skin elasticity")
def _exp_meso():
    res = _probe_fit()
    return res.meso_exponent, ("Fit over the plateau contact radii (R_i = "
                               f"{res.plateau_radius * 1e6:.1f} um); within 10%.")


@check("skin.exponent-micro", "Micro power-law exponent of E*_eff (fit over 1-10 um)", "1",
       Published("gamma ~ -0.96", "Thesis Fig 2.3 caption", "relative", value=-0.96,
                 tolerance=0.10), "skin elasticity")
def _exp_micro():
    return DRY.power_law(1e-6, 10e-6).exponent, ("Fit over the scale of surface roughness "
                                                 "(< 10 um, Ch 2.2.1); within 10%.")


@check("skin.ch23-meso-constant", "Ch 2.3 meso law Ci = 6, beta = -0.64 read in SI, against the "
       "layered curve at a = 50 um", "kPa",
       Published("the generalized curve of Fig 2.3 (Eq 2.9 at 50 um)", "Thesis Ch 2.3",
                 "relative", value=float(DRY.effective_modulus(50e-6)) / 1e3, tolerance=0.25),
       "skin elasticity")
def _ch23_meso():
    e = float(THESIS_CH23_LAWS[1].modulus(50e-6)) / 1e3
    return e, ("The text gives no units for Ci = 6. Read in SI (Pa, m) it is about 11x below the "
               "curve it is said to describe; read with a in mm and E in kPa it gives "
               f"{6 * 0.05 ** -0.64:.0f} kPa. Not tuned: the default uses power laws fitted to "
               "the curve.")


@check("skin.ch23-macro-constant", "Ch 2.3 macro law C0 = 1e5, alpha = 0.47 read in SI, against "
       "the layered curve at a = 3 mm", "kPa",
       Published("the generalized curve of Fig 2.3 (Eq 2.9 at 3 mm)", "Thesis Ch 2.3",
                 "relative", value=float(DRY.effective_modulus(3e-3)) / 1e3, tolerance=0.25),
       "skin elasticity")
def _ch23_macro():
    e = float(THESIS_CH23_LAWS[0].modulus(3e-3)) / 1e3
    return e, ("C0 = 1e5 in SI gives about a third of the curve at 3 mm; the unit reading of the "
               "printed constants is unknown (docs/errata.md).")


# -- Level 2a: probe on the forearm (Ch 2.2-2.3) ---------------------------------------------


def _area_exponents():
    macro, meso = THESIS_CH23_LAWS
    f = np.geomspace(0.01, 2.0, 20)
    a0 = macro.contact_area(7.8e-3, f)
    real = real_contact_area_closed_form(7.8e-3, f, macro, meso, DEFAULT_FEATURE_DENSITY,
                                         plateau_radius(DEFAULT_FEATURE_DENSITY,
                                                        DEFAULT_ROUGHNESS_RZ))
    return (float(np.polyfit(np.log(f), np.log(a0), 1)[0]),
            float(np.polyfit(np.log(f), np.log(real), 1)[0]))


@check("probe.A0-exponent", "Exponent of A0 ~ F^m with alpha = 0.47 (Eq 2.12)", "1",
       Published("0.58", "Thesis Ch 2.2.1 (after Eq 2.13)", "decimals", value=0.58, decimals=2),
       "probe on forearm")
def _a0_exp():
    return _area_exponents()[0], "Log-log slope of Eq 2.12 over 0.01-2 N; 2/(3 + alpha)."


@check("probe.Areal-exponent", "Exponent of A_real ~ F^m with alpha = 0.47, beta = -0.64 "
       "(Eq 2.21)", "1", Published("0.94", "Thesis Ch 2.2.2 (after Eq 2.22)", "decimals",
                                   value=0.94, decimals=2), "probe on forearm")
def _areal_exp():
    return _area_exponents()[1], ("Log-log slope of the closed form Eq 2.21-2.22 (equal to the "
                                  "integral Eq 2.20 with the 1/pi erratum of Eq 2.17).")


@cache
def _case_exponents() -> dict[int, float]:
    out = {}
    for c in PROBE_CASES:
        loads = np.geomspace(c.load_min, c.load_max, 30)
        res = probe_on_forearm(c.probe_radius, loads, shear_strength=PROBE_SHEAR_STRENGTH,
                               loss_fraction=PROBE_LOSS_FRACTION,
                               work_of_adhesion=skin_condition(c.skin).work_of_adhesion)
        out[c.case] = res.exponent_n
    return out


_PROBE_NOTE = (f"tau = {PROBE_SHEAR_STRENGTH / 1e3:g} kPa and beta = {PROBE_LOSS_FRACTION:g} "
               "(the thesis fits tau per case and does not print it); W12 = 0 / 20 / 100 mN/m "
               "for cleaned / normal / hydrated; power laws fitted to Eq 2.9 per case.")


@check("probe.n-min", "Smallest exponent n of F_mu = k F^n over the nine Table 2.2 cases", "1",
       Published("n varies between 0.67 and 1.11", "Thesis Ch 2.1 (Fig 2.1)", "range", low=0.67,
                 high=1.11, decimals=2), "probe on forearm")
def _n_min():
    n = _case_exponents()
    return min(n.values()), _PROBE_NOTE


@check("probe.n-max", "Largest exponent n of F_mu = k F^n over the nine Table 2.2 cases", "1",
       Published("n varies between 0.67 and 1.11", "Thesis Ch 2.1 (Fig 2.1)", "range", low=0.67,
                 high=1.11, decimals=2), "probe on forearm")
def _n_max():
    n = _case_exponents()
    return max(n.values()), _PROBE_NOTE


for _case in (5, 7):
    check(f"probe.n-hydrated-case{_case}", f"Exponent n for Table 2.2 case {_case} (wet skin)",
          "1", Published("n -> 0.8", "Thesis Ch 2.3 (Fig 2.5): cases 5 and 7", "decimals",
                         value=0.8, decimals=1), "probe on forearm")(
        lambda c=_case: (_case_exponents()[c], _PROBE_NOTE))

for _case in (4, 6):
    check(f"probe.n-cleaned-case{_case}", f"Exponent n for Table 2.2 case {_case} (cleaned skin)",
          "1", Published("n > 1 for cleaned skin", "Thesis Ch 2.3 (Fig 2.5)", "greater",
                         value=1.0), "probe on forearm")(
        lambda c=_case: (_case_exponents()[c], _PROBE_NOTE + " With cleaned skin n > 1 needs "
                         "the deformation term to outgrow adhesion; at this tau it does not, and "
                         "the thesis's fitted tau is not printed."))

# -- Level 2b: fingerpad on textures (Ch 3-4, Paper C) -----------------------------------------


@check("finger.alpha", "Macro exponent alpha of the fingerpad from the inkpad exponent n = 0.36",
       "1", Published("alpha = 2.56", "Thesis Ch 3.2.1; Paper C Sec 4", "decimals", value=2.56,
                      decimals=2), "fingerpad on texture")
def _alpha():
    return FINGER.modulus_exponent, "alpha = 2/n - 3 (Eq 3.2)."


@check("finger.modulus-1N", "Effective modulus of the fingerpad at 1 N", "kPa",
       Published("approximately 47 kPa", "Thesis Ch 3.2.1; Paper C Sec 4", "decimals", value=47,
                 decimals=0), "fingerpad on texture")
def _e1n():
    return float(FINGER.modulus_at_load(1.0)) / 1e3, (
        "C0 is not printed and is derived from this value (MODEL_NOTES), so the check confirms "
        f"the derivation round trip: A0(1 N) = {float(FINGER.apparent_contact_area(1.0)) * 1e6:.1f} "
        "mm^2.")


@check("finger.ridge-ratio", "Fingerprint contact ratio A1/A0 = 2 a1 eta", "1",
       Published("approximately 0.59", "Thesis Ch 3.2.1; Paper C Sec 4", "decimals", value=0.59,
                 decimals=2), "fingerpad on texture")
def _ridge():
    return FINGER.ridge_area_ratio, "a1 = 175 um, eta = 1.680/mm (Paper C Table 3)."


_DRY_TEXTURES = ("R5-L20", "R5-L50", "R5-L100", "R2-L20", "R10-L100")


@cache
def _tau_per_sample() -> dict[str, tuple[float, float]]:
    return {t: (mu, tau) for t, mu, tau in per_sample_shear_strength(DEFAULT_LOSS_FRACTION)}


for _tex in _DRY_TEXTURES:
    check(f"texture.tau-{_tex}", f"Shear strength that reproduces the measured mu on {_tex} "
          "(dry skin, 1 N, beta = 0.55)", "MPa",
          Published("between 1.4 and 4.5 MPa", "Thesis Ch 4.2; Paper C Sec 4", "range", low=1.4,
                    high=4.5, decimals=1), "fingerpad on texture")(
        lambda t=_tex: (_tau_per_sample()[t][1] / 1e6,
                        f"Measured mu = {_tau_per_sample()[t][0]:g} (Ch 4.2); W12 = 20 mN/m; "
                        "Eq 3.9 solved for tau."))


def _measured(skin: str) -> dict[str, float]:
    return {r["texture"]: float(r["friction_coefficient"]) for r in read_table("measured_friction")
            if r["skin"] == skin}


for _tex in _DRY_TEXTURES:
    _mu = _measured("normal")[_tex]
    check(f"texture.mu-dry-{_tex}", f"Coefficient of friction on {_tex}, dry skin, 1 N, with the "
          "default calibration (one tau for all textures)", "1",
          Published(f"{_mu:g}, SD 10-20%", "Thesis Ch 4.2 (Figs 4.8-4.9); Paper E Sec 4.2",
                    "relative", value=_mu, tolerance=0.20), "fingerpad on texture")(
        lambda t=_tex: (float(finger_on_texture(
            texture_preset(t).tip_radius, texture_preset(t).spacing, 1.0,
            shear_strength=default_calibration().shear_strength,
            loss_fraction=DEFAULT_LOSS_FRACTION)
            .friction_coefficient),
            f"tau = {default_calibration().shear_strength / 1e6:.2f} MPa, the least-squares "
            "constant over the five dry textures; agreement within the 20% measurement SD. A "
            "single tau does not fit all five: the model's dependence on tip radius at fixed "
            "spacing is stronger than measured (the thesis fits tau per sample, 1.4-4.5 MPa)."))

for _tex in _DRY_TEXTURES:
    _mu = _measured("damp")[_tex]
    check(f"texture.mu-damp-{_tex}", f"Coefficient of friction on {_tex}, damp skin, 1 N "
          "(W12 = 100 mN/m, the dry calibration otherwise)", "1",
          Published(f"about {_mu:g}", "Thesis Ch 4.2 (Fig 4.10); Paper E Sec 3.1", "relative",
                    value=_mu, tolerance=0.20), "fingerpad on texture")(
        lambda t=_tex: (float(finger_on_texture(
            texture_preset(t).tip_radius, texture_preset(t).spacing, 1.0,
            work_of_adhesion=skin_condition("hydrated").work_of_adhesion,
            shear_strength=default_calibration().shear_strength,
            loss_fraction=DEFAULT_LOSS_FRACTION)
            .friction_coefficient),
            "Only W12 changes with hydration here; the thesis attributes the threefold rise to "
            "softening of the stratum corneum, for which it gives no fingerpad power law."))


def _adhesion_force(w):
    t = texture_preset("R5-L20")
    return float(finger_on_texture(t.tip_radius, t.spacing, 1.0, work_of_adhesion=w,
                                   shear_strength=0.0).adhesion_force)


@check("texture.adhesion-force-min", "Total adhesion force, R5-L20, 1 N, cleaned skin (W12 = 0)",
       "N", Published("varies between 0 and 0.3 N", "Thesis Ch 4.2 (Eq 4.3); Paper E Sec 4.3",
                      "range", low=0.0, high=0.3, decimals=1), "fingerpad on texture")
def _fadh_min():
    return _adhesion_force(0.0), "N F_adh,i = N 3/2 pi R W12 (Eq 2.23, 3.6)."


@check("texture.adhesion-force-max", "Total adhesion force, R5-L20, 1 N, hydrated skin "
       "(W12 = 100 mN/m)", "N",
       Published("varies between 0 and 0.3 N", "Thesis Ch 4.2 (Eq 4.3); Paper E Sec 4.3", "range",
                 low=0.0, high=0.3, decimals=1), "fingerpad on texture")
def _fadh_max():
    return _adhesion_force(0.1), ("N = 1.45e5 asperities in contact; W12 = 100 mN/m is the "
                                  "hydrated value of Ch 2.3.")


def _mu_def(beta):
    out = []
    for t in _DRY_TEXTURES:
        tex = texture_preset(t)
        out.append(float(finger_on_texture(tex.tip_radius, tex.spacing, 1.0, shear_strength=0.0,
                                           loss_fraction=beta).deformation_friction_coefficient))
    return min(out), max(out)


_MUDEF_NOTE = ("Over the five dry textures at 1 N with Eq 3.9 as printed (deformation term times "
               "the applied load). With the apparent load instead (MODEL_NOTES option) the range "
               "is {app}.")


def _mudef_apparent(beta):
    out = []
    for t in _DRY_TEXTURES:
        tex = texture_preset(t)
        out.append(float(finger_on_texture(
            tex.tip_radius, tex.spacing, 1.0, shear_strength=0.0, loss_fraction=beta,
            deformation_load="apparent").deformation_friction_coefficient))
    return f"{min(out):.3f}-{max(out):.3f}"


@check("texture.mu-def-min", "Smallest deformation friction coefficient (beta = 0.5)", "1",
       Published("between 0.03 and 0.08 for beta = 0.5", "Paper C Sec 4", "range", low=0.03,
                 high=0.08, decimals=2), "fingerpad on texture")
def _mudef_min():
    return _mu_def(0.5)[0], _MUDEF_NOTE.format(app=_mudef_apparent(0.5))


@check("texture.mu-def-max", "Largest deformation friction coefficient (beta = 0.5)", "1",
       Published("between 0.03 and 0.08 for beta = 0.5", "Paper C Sec 4", "range", low=0.03,
                 high=0.08, decimals=2), "fingerpad on texture")
def _mudef_max():
    return _mu_def(0.5)[1], _MUDEF_NOTE.format(app=_mudef_apparent(0.5))


# -- Paper D: scaling law, elastic criterion, load exponents -----------------------------------


@check("paperD.C_adh", "C_adh of Eq 6 (tau 10 MPa, E 100 MPa, A0 60 mm^2, F 2 N)", "1",
       Published("C_adh ~ 1.4", "Paper D Sec 3.1.1", "decimals", value=1.4, decimals=1),
       "scaling law")
def _cadh():
    c, _ = scaling_coefficients(10e6, 0.31, 100e6, 60e-6, 2.0)
    full, _ = scaling_coefficients(10e6, 0.31, 100e6, 60e-6, 2.0, with_prefactors=True)
    return float(c), f"Without the prefactor pi (3/4)^(2/3); with it C_adh = {float(full):.2f}."


@check("paperD.C_def", "C_def of Eq 6 (beta 0.31, E 100 MPa, A0 60 mm^2, F 2 N)", "1",
       Published("C_def ~ 0.02", "Paper D Sec 3.1.1", "decimals", value=0.02, decimals=2),
       "scaling law")
def _cdef():
    _, c = scaling_coefficients(10e6, 0.31, 100e6, 60e-6, 2.0)
    _, full = scaling_coefficients(10e6, 0.31, 100e6, 60e-6, 2.0, with_prefactors=True)
    return float(c), f"Without the prefactor 3/16 (3/4)^(1/3); with it C_def = {float(full):.4f}."


@check("paperD.E-min", "Minimum modulus for elastic asperity contact, R/lambda = 0.017, 2 N, "
       "60 mm^2 (Eq 8)", "MPa",
       Published("exceeds 86 MPa", "Paper D Sec 3.1.2", "range", low=86, high=87, decimals=6),
       "scaling law")
def _emin():
    return float(minimum_modulus_for_elastic_contact(0.017, 2.0, 60e-6)) / 1e6, \
        "E* > 3/4 (R/lambda)^-2 F/A0; 'exceeds 86 MPa' is read as 86-87 MPa."


@cache
def _paper_d_exponents() -> list[float]:
    f = np.array([0.5, 1.0, 2.0])
    out = []
    for name in ("m1", "m2", "m3", "m4"):
        t = texture_preset(name)
        res = finger_on_texture(t.tip_radius, t.spacing, f,
                                shear_strength=default_calibration().shear_strength,
                                loss_fraction=DEFAULT_LOSS_FRACTION)
        out.append(float(np.polyfit(np.log(f), np.log(res.friction_coefficient), 1)[0]))
    return out


_PD_NOTE = ("Exponent of mu ~ F^n over 0.5, 1 and 2 N for m1-m4 with the thesis finger, "
            "W12 = 20 mN/m and the default tau. Paper D attributes its strong load dependence to "
            "normal adhesion; the JKR per-asperity adhesion of the model gives a much weaker one "
            "(Paper D's own Eq 12 predicts n > -1/3 without adhesion).")


@check("paperD.texture-exponent-min", "Most negative load exponent of mu, metal textures m1-m4",
       "1", Published("n from -0.83 to -0.65", "Paper D Sec 3.2", "range", low=-0.83, high=-0.65,
                      decimals=2), "scaling law")
def _pd_min():
    return min(_paper_d_exponents()), _PD_NOTE


@check("paperD.texture-exponent-max", "Least negative load exponent of mu, metal textures m1-m4",
       "1", Published("n from -0.83 to -0.65", "Paper D Sec 3.2", "range", low=-0.83, high=-0.65,
                      decimals=2), "scaling law")
def _pd_max():
    return max(_paper_d_exponents()), _PD_NOTE


# -- Paper A: stresses and shear-strength laws -------------------------------------------------


@check("paperA.tensile-stress", "sigma_x / (p0 mu) of a sliding sphere, nu = 0.49 (Eq 7)", "1",
       Published("sigma_x/p0 ~ 1.76 mu", "Paper A (after Eq 8)", "decimals", value=1.76,
                 decimals=2), "friction laws")
def _sigma():
    f, a = 1.0, 1e-3
    p0 = float(hertz_max_pressure(f, a))
    slope = (float(max_surface_tensile_stress(f, a, 1.0)) - float(
        max_surface_tensile_stress(f, a, 0.0))) / p0
    return slope, "The friction-proportional part of Eq 7; (1 - 2 nu)/3 = 0.007 is the rest."


@check("paperA.von-mises", "tau_vM / (p0 mu) of a sliding sphere at mu = 1, nu = 0.49 (Eq 8)",
       "1", Published("tau_vM/p0 ~ 0.9 mu", "Paper A (after Eq 8)", "decimals", value=0.9,
                      decimals=1), "friction laws")
def _vm():
    f, a = 1.0, 1e-3
    return float(max_von_mises_stress(f, a, 1.0)) / float(hertz_max_pressure(f, a)), "Eq 8."


def _viscous_range():
    t = lipid_film_thickness(np.array([1.5e-5, 4e-5]))
    tau = viscous_shear_strength(0.17, np.array([[1e-3], [10e-3]]), t) / 1e3
    return float(tau.min()), float(tau.max())


@check("paperA.viscous-min", "Lipid-film shear strength, 1 mm/s, SSL 4 ug/cm^2 (Eq 11)", "kPa",
       Published("in the order of 10 to 100 kPa", "Paper A (after Eq 11)", "order", value=10.0),
       "friction laws")
def _visc_min():
    return _viscous_range()[0], ("eta = 0.17 Pa s, rho = 0.9 g/cm^3, t = SSL/rho = 44 nm; "
                                 "'order of' compares powers of ten.")


@check("paperA.viscous-max", "Lipid-film shear strength, 10 mm/s, SSL 1.5 ug/cm^2 (Eq 11)", "kPa",
       Published("in the order of 10 to 100 kPa", "Paper A (after Eq 11)", "order", value=100.0),
       "friction laws")
def _visc_max():
    return _viscous_range()[1], "t = 17 nm."


@check("paperA.adams-glass-min", "tau0 + alpha p for wet skin on glass at p = 1 kPa (Eq 12)", "kPa",
       Published("5 to 25 kPa for pressures of 1-17 kPa", "Paper A (after Eq 12)", "range",
                 low=5, high=25, decimals=0), "friction laws")
def _adams_min():
    return float(pressure_dependent_shear_strength(4.8e3, 0.8, 1e3)) / 1e3, \
        "tau0 = 4.8 kPa, alpha = 0.8 (Adams et al., glass)."


@check("paperA.adams-glass-max", "tau0 + alpha p for wet skin on glass at p = 17 kPa (Eq 12)",
       "kPa", Published("5 to 25 kPa for pressures of 1-17 kPa", "Paper A (after Eq 12)", "range",
                        low=5, high=25, decimals=0), "friction laws")
def _adams_max():
    return float(pressure_dependent_shear_strength(4.8e3, 0.8, 17e3)) / 1e3, \
        "With PP (tau0 = 6.1 kPa, alpha = 2) the value at 17 kPa would be 40 kPa."


# -- Paper B literature moduli against E*_eff(a) and its band --------------------------------


@dataclass(frozen=True)
class LiteraturePoint:
    id: str
    study: str
    tissue: str
    in_vivo: bool
    length_scale: float      # m
    modulus: float           # Pa
    how: str
    source: str
    subject: str


def literature_points() -> list[LiteraturePoint]:
    """The Paper B moduli with their contact length scale (Paper B Eq 8-9, or Hertz)."""
    out = []
    for r in read_table("literature_moduli"):
        e = float(r["modulus"])
        if r["indentation"]:
            d = float(r["indentation"])
            if r["tip"] == "sphere":
                a = float(length_scale_from_indentation(d, "sphere",
                                                        tip_radius=float(r["tip_radius"])))
                how = f"a = sqrt(delta R), delta = {d * 1e6:g} um, R = {float(r['tip_radius']) * 1e3:g} mm"
            elif r["tip"] == "cone":
                a = float(length_scale_from_indentation(
                    d, "cone", half_angle=np.radians(float(r["half_angle_deg"]))))
                how = f"a = 2 delta/(pi tan alpha), delta = {d * 1e3:g} mm, alpha = {r['half_angle_deg']} deg"
            else:
                a = float(length_scale_from_indentation(d, "berkovich"))
                how = f"Berkovich a = 2.79 delta, delta = {d * 1e6:g} um"
        else:
            r0, f = float(r["tip_radius"]), float(r["normal_load"])
            a = float(np.cbrt(0.75 * r0 * f / e))
            how = f"Hertz a = (3RF/4E)^(1/3) with the stated modulus, F = {f * 1e3:g} mN"
        out.append(LiteraturePoint(r["id"], f"{r['study']} {r['reference']}", r["tissue"],
                                   r["in_vivo"] == "yes", a, e, how, r["source"], r["subject"]))
    return out


def _literature_check(point: LiteraturePoint) -> CheckSpec:
    skin = skin_preset("forearm-wet" if "wet" in point.tissue else "forearm-dry")

    def compute():
        lo, hi = skin.modulus_band(point.length_scale)
        e = float(skin.effective_modulus(point.length_scale))
        inside = bool(float(lo) <= point.modulus <= float(hi))
        why = ""
        if not inside:
            if not point.in_vivo:
                why = (" Isolated stratum corneum on a rigid substrate: Paper B notes the layered "
                       "skin is dominated by its softer layers, so E*_eff is far below isolated-SC "
                       "values.")
            elif point.modulus < float(lo):
                why = (" Below the band: Paper B attributes lower moduli to age and gender "
                       "(older, female subjects) through the dermis.")
            else:
                why = " Above the band: male subjects and muscle tension raise the modulus (Paper B)."
        return e / 1e3, (
            f"{point.how}: a = {point.length_scale * 1e3:.4g} mm. Computed is E*_eff({skin.name})"
            f"(a); its band from the Paper B Table 2 ranges is {float(lo) / 1e3:.4g}-"
            f"{float(hi) / 1e3:.4g} kPa. Agrees when the measured value lies in the band "
            f"(measured / computed = {point.modulus / e:.2g}).{why}"), inside

    published = Published(f"{point.modulus / 1e3:g} kPa ({point.tissue}"
                          f"{', ' + point.subject if point.subject else ''})",
                          f"{point.source}; {point.study}", "band", value=point.modulus / 1e3)
    return CheckSpec(f"literature.{point.id}",
                     f"Literature modulus {point.study} against the E*_eff(a) band",
                     "kPa", published, compute, "literature moduli")


CHECKS.extend(_literature_check(p) for p in literature_points())


def run_checks(specs: list[CheckSpec] | None = None, progress=None) -> list[CheckResult]:
    """Evaluate ``specs`` (all checks by default); ``progress`` is called after each."""
    results = []
    for spec in (CHECKS if specs is None else specs):
        out = spec.compute()
        computed, note = float(out[0]), out[1]
        # a check may decide agreement itself (the literature band); otherwise the rule does
        agrees = bool(out[2]) if len(out) > 2 else spec.published.agrees(computed)
        results.append(CheckResult(spec.id, spec.description, spec.published, computed,
                                   spec.unit, agrees, note, spec.group))
        if progress is not None:
            progress(spec.id)
    return results
