r"""Default calibration of the shear strength on the bundled thesis measurements.

The thesis fits the interfacial shear strength per sample (1.4-4.5 MPa, Ch 4.2) with
beta = 0.55 and W12 = 20 mN/m. For prediction one value is needed: the default is the
least-squares shear strength over the five dry-skin textures of ``measured_friction.csv``
(Ch 4.2). Because mu = tau A_real/F + mu_def is linear in tau, the least-squares value is
closed-form: :math:`\tau = \sum x_k(\mu_k - \mu_{def,k})/\sum x_k^2` with
:math:`x_k = A_{real,k}/F_k`.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .models.finger_on_texture import (
    DEFAULT_LOSS_FRACTION,
    DEFAULT_WORK_OF_ADHESION,
    finger_on_texture,
)

__all__ = ["Calibration", "DEFAULT_LOSS_FRACTION", "default_calibration",
           "per_sample_shear_strength"]


@dataclass(frozen=True)
class Calibration:
    """A calibrated constant shear strength and how it was obtained."""

    shear_strength: float          # Pa
    shear_strength_se: float       # Pa, standard error of the least-squares value
    loss_fraction: float           # -
    work_of_adhesion: float        # N/m
    rmse: float                    # - (coefficient of friction)
    points: int
    provenance: str


def _dry_terms(loss_fraction: float, work_of_adhesion: float | None):
    """x = A_real/F and mu - mu_def of the dry-skin points, one vectorised chain call."""
    from .fitting import thesis_fit_data

    data = thesis_fit_data(("normal",))
    w = DEFAULT_WORK_OF_ADHESION if work_of_adhesion is None else work_of_adhesion
    res = finger_on_texture(data.tip_radius, data.spacing, data.normal_load, work_of_adhesion=w,
                            shear_strength=0.0, loss_fraction=loss_fraction)
    x = np.asarray(res.real_contact_area) / data.normal_load
    y = data.friction_coefficient - np.asarray(res.deformation_friction_coefficient)
    return data, x, y, w


def per_sample_shear_strength(loss_fraction: float = DEFAULT_LOSS_FRACTION,
                              work_of_adhesion: float | None = None):
    """Shear strength that reproduces each dry-skin measurement exactly (the thesis's fit).

    Eq 3.9 solved for tau: tau = (mu - mu_def) F / A_real. Returns a list of
    (texture, measured mu, tau [Pa]).
    """
    data, x, y, _ = _dry_terms(loss_fraction, work_of_adhesion)
    return [(label.split()[0], float(mu), float(tau))
            for label, mu, tau in zip(data.labels, data.friction_coefficient, y / x, strict=True)]


@lru_cache(maxsize=8)
def default_calibration(loss_fraction: float = DEFAULT_LOSS_FRACTION,
                        work_of_adhesion: float | None = None) -> Calibration:
    """Least-squares constant shear strength over the dry-skin textures of Ch 4.2."""
    data, x, y, w = _dry_terms(loss_fraction, work_of_adhesion)
    tau = float(np.sum(x * y) / np.sum(x * x))
    resid = y - tau * x
    dof = max(len(x) - 1, 1)
    se = float(np.sqrt(np.sum(resid**2) / dof / np.sum(x * x)))
    return Calibration(
        shear_strength=tau, shear_strength_se=se, loss_fraction=loss_fraction,
        work_of_adhesion=w, rmse=float(np.sqrt(np.mean(resid**2))), points=len(x),
        provenance=(f"least-squares constant shear strength over the {len(x)} dry-skin "
                    f"textures of Thesis Ch 4.2 (1 N, thesis index finger), beta = "
                    f"{loss_fraction:g}, W12 = {w * 1e3:g} mN/m"))
