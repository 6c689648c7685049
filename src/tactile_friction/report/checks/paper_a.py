"""Paper A checks: stresses of a sliding sphere and the shear-strength laws."""

from __future__ import annotations

from functools import partial

import numpy as np

from ...contact import (
    hertz_max_pressure,
    max_surface_tensile_stress,
    trailing_edge_von_mises_shear_stress,
)
from ...friction import lipid_film_thickness, pressure_dependent_shear_strength, viscous_shear_strength
from .registry import CheckSpec, Computed, printed_check

__all__ = ["checks"]

_check = partial(printed_check, group="friction laws")

#: Load [N] and contact radius [m] of the sliding-sphere checks (the ratios do not depend on them).
_F, _A = 1.0, 1e-3


def _tensile():
    slope = (float(max_surface_tensile_stress(_F, _A, 1.0))
             - float(max_surface_tensile_stress(_F, _A, 0.0))) / float(hertz_max_pressure(_F, _A))
    return Computed(slope, "The friction-proportional part of Eq 7; (1 - 2 nu)/3 = 0.007 is the rest.")


def _von_mises():
    return Computed(float(trailing_edge_von_mises_shear_stress(_F, _A, 1.0))
                    / float(hertz_max_pressure(_F, _A)),
                    "Eq 8.")


def _viscous(end: int, note: str) -> Computed:
    """Lowest (``end`` 0) or highest (1) lipid-film shear strength of Paper A Eq 11 [kPa]."""
    t = lipid_film_thickness(np.array([1.5e-5, 4e-5]))
    tau = viscous_shear_strength(0.17, np.array([[1e-3], [10e-3]]), t) / 1e3
    return Computed(float((tau.min(), tau.max())[end]), note)


def _adams(pressure: float, note: str) -> Computed:
    """Adams et al.'s tau0 + alpha p for wet skin on glass (Paper A Eq 12) [kPa]."""
    return Computed(float(pressure_dependent_shear_strength(4.8e3, 0.8, pressure)) / 1e3, note)


def checks() -> list[CheckSpec]:
    """The Paper A checks, in report order."""
    adams = "tau0 + alpha p for wet skin on glass at p = {} kPa (Eq 12)"
    return [
        _check("paperA.tensile-stress", "sigma_x / (p0 mu) of a sliding sphere, nu = 0.49 (Eq 7)",
               "1", _tensile),
        _check("paperA.von-mises", "tau_vM / (p0 mu) of a sliding sphere at mu = 1, nu = 0.49 "
               "(Eq 8)", "1", _von_mises),
        _check("paperA.viscous-min", "Lipid-film shear strength, 1 mm/s, SSL 4 ug/cm^2 (Eq 11)",
               "kPa", partial(_viscous, 0, "eta = 0.17 Pa s, rho = 0.9 g/cm^3, t = SSL/rho = 44 "
                              "nm; 'order of' compares powers of ten.")),
        _check("paperA.viscous-max", "Lipid-film shear strength, 10 mm/s, SSL 1.5 ug/cm^2 "
               "(Eq 11)", "kPa", partial(_viscous, 1, "t = 17 nm.")),
        _check("paperA.adams-glass-min", adams.format(1), "kPa", partial(
            _adams, 1e3, "tau0 = 4.8 kPa, alpha = 0.8 (Adams et al., glass).")),
        _check("paperA.adams-glass-max", adams.format(17), "kPa", partial(
            _adams, 17e3, "With PP (tau0 = 6.1 kPa, alpha = 2) the value at 17 kPa would be 40 kPa.")),
    ]
