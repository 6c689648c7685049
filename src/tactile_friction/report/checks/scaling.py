"""Paper D checks: the scaling law, the elastic criterion and the load exponents of textures."""

from __future__ import annotations

from functools import cache, partial

import numpy as np

from ...models.scaling import minimum_modulus_for_elastic_contact, scaling_coefficients
from .registry import CheckSpec, Computed, printed_check
from .texture import calibrated_chain

__all__ = ["checks"]

_check = partial(printed_check, group="scaling law")

_PD_NOTE = ("Exponent of mu ~ F^n over 0.5, 1 and 2 N for m1-m4 with the thesis finger, "
            "W12 = 20 mN/m and the default tau. Paper D attributes its strong load dependence to "
            "normal adhesion; the JKR per-asperity adhesion of the model gives a much weaker one "
            "(Paper D's own Eq 12 predicts n > -1/3 without adhesion).")


def _coefficient(term: int, fmt: str, prefactor: str) -> Computed:
    """C_adh (``term`` 0) or C_def (1) of Paper D Eq 6 for the Sec 3.1.1 example."""
    args = (10e6, 0.31, 100e6, 60e-6, 2.0)
    full = float(scaling_coefficients(*args, with_prefactors=True)[term])
    name = ("C_adh", "C_def")[term]
    return Computed(float(scaling_coefficients(*args)[term]),
                    f"Without the prefactor {prefactor}; with it {name} = {full:{fmt}}.")


def _e_min():
    return Computed(float(minimum_modulus_for_elastic_contact(0.017, 2.0, 60e-6)) / 1e6,
                    "E* > 3/4 (R/lambda)^-2 F/A0; 'exceeds 86 MPa' is read as 86-87 MPa.")


@cache
def _paper_d_exponents() -> list[float]:
    f = np.array([0.5, 1.0, 2.0])
    return [float(np.polyfit(np.log(f), np.log(calibrated_chain(name, f).friction_coefficient),
                             1)[0])
            for name in ("m1", "m2", "m3", "m4")]


def checks() -> list[CheckSpec]:
    """The Paper D checks, in report order."""
    metal = "load exponent of mu, metal textures m1-m4"
    return [
        _check("paperD.C_adh", "C_adh of Eq 6 (tau 10 MPa, E 100 MPa, A0 60 mm^2, F 2 N)", "1",
               partial(_coefficient, 0, ".2f", "pi (3/4)^(2/3)")),
        _check("paperD.C_def", "C_def of Eq 6 (beta 0.31, E 100 MPa, A0 60 mm^2, F 2 N)", "1",
               partial(_coefficient, 1, ".4f", "3/16 (3/4)^(1/3)")),
        _check("paperD.E-min", "Minimum modulus for elastic asperity contact, R/lambda = 0.017, "
               "2 N, 60 mm^2 (Eq 8)", "MPa", _e_min),
        _check("paperD.texture-exponent-min", f"Most negative {metal}", "1",
               lambda: Computed(min(_paper_d_exponents()), _PD_NOTE)),
        _check("paperD.texture-exponent-max", f"Least negative {metal}", "1",
               lambda: Computed(max(_paper_d_exponents()), _PD_NOTE)),
    ]
