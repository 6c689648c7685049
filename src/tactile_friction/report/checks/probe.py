"""Level 2a checks: a spherical probe on the forearm (Ch 2.2-2.3, Table 2.2)."""

from __future__ import annotations

from functools import cache, partial

import numpy as np

from ...bodies import PROBE_CASES, skin_condition
from ...models.probe_on_skin import (
    DEFAULT_FEATURE_DENSITY,
    DEFAULT_ROUGHNESS_RZ,
    THESIS_CH23_LAWS,
    plateau_radius,
    probe_on_forearm,
    real_contact_area_closed_form,
)
from .registry import CheckSpec, Computed, printed_check

__all__ = ["PROBE_LOSS_FRACTION", "PROBE_SHEAR_STRENGTH", "checks"]

#: Shear strength of the forearm probe checks [Pa] (the thesis's fitting parameter is not
#: printed; 10 kPa lies inside the 5-25 kPa Paper A gives for Adams et al.).
PROBE_SHEAR_STRENGTH = 10e3
PROBE_LOSS_FRACTION = 0.3

_check = partial(printed_check, group="probe on forearm")

_PROBE_NOTE = (f"tau = {PROBE_SHEAR_STRENGTH / 1e3:g} kPa and beta = {PROBE_LOSS_FRACTION:g} "
               "(the thesis fits tau per case and does not print it); W12 = 0 / 20 / 100 mN/m "
               "for cleaned / normal / hydrated; power laws fitted to Eq 2.9 per case.")
_CLEANED_NOTE = (_PROBE_NOTE + " With cleaned skin n > 1 needs the deformation term to outgrow "
                 "adhesion; at this tau it does not, and the thesis's fitted tau is not printed.")


@cache
def _area_exponents() -> tuple[float, float]:
    macro, meso = THESIS_CH23_LAWS
    f = np.geomspace(0.01, 2.0, 20)
    a0 = macro.contact_area(7.8e-3, f)
    real = real_contact_area_closed_form(7.8e-3, f, macro, meso, DEFAULT_FEATURE_DENSITY,
                                         plateau_radius(DEFAULT_FEATURE_DENSITY,
                                                        DEFAULT_ROUGHNESS_RZ))
    return (float(np.polyfit(np.log(f), np.log(a0), 1)[0]),
            float(np.polyfit(np.log(f), np.log(real), 1)[0]))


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


def _a0_exp():
    return Computed(_area_exponents()[0], "Log-log slope of Eq 2.12 over 0.01-2 N; 2/(3 + alpha).")


def _areal_exp():
    return Computed(_area_exponents()[1], (
        "Log-log slope of the closed form Eq 2.21-2.22 (equal to the integral Eq 2.20 with the "
        "1/pi erratum of Eq 2.17)."))


def _extreme(pick):
    return Computed(pick(_case_exponents().values()), _PROBE_NOTE)


def _case(case: int, note: str):
    return Computed(_case_exponents()[case], note)


def checks() -> list[CheckSpec]:
    """The probe-on-forearm checks, in report order."""
    nine = "over the nine Table 2.2 cases"
    return [
        _check("probe.A0-exponent", "Exponent of A0 ~ F^m with alpha = 0.47 (Eq 2.12)", "1",
               _a0_exp),
        _check("probe.Areal-exponent", "Exponent of A_real ~ F^m with alpha = 0.47, beta = -0.64 "
               "(Eq 2.21)", "1", _areal_exp),
        _check("probe.n-min", f"Smallest exponent n of F_mu = k F^n {nine}", "1",
               partial(_extreme, min)),
        _check("probe.n-max", f"Largest exponent n of F_mu = k F^n {nine}", "1",
               partial(_extreme, max)),
        *(_check(f"probe.n-hydrated-case{c}", f"Exponent n for Table 2.2 case {c} (wet skin)",
                 "1", partial(_case, c, _PROBE_NOTE)) for c in (5, 7)),
        *(_check(f"probe.n-cleaned-case{c}", f"Exponent n for Table 2.2 case {c} (cleaned skin)",
                 "1", partial(_case, c, _CLEANED_NOTE)) for c in (4, 6)),
    ]
