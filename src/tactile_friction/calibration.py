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

from .bodies.condition import skin_condition
from .bodies.texture import texture_preset
from .data import read_table
from .models.finger_on_texture import finger_on_texture

__all__ = ["Calibration", "default_calibration", "per_sample_shear_strength"]

DEFAULT_LOSS_FRACTION = 0.55   # Thesis Ch 4.2 / Paper C Sec 4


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


def _dry_rows():
    return [r for r in read_table("measured_friction") if r["skin"] == "normal"]


def per_sample_shear_strength(loss_fraction: float = DEFAULT_LOSS_FRACTION,
                              work_of_adhesion: float | None = None):
    """Shear strength that reproduces each dry-skin measurement exactly (the thesis's fit).

    Returns a list of (texture, measured mu, tau [Pa]).
    """
    w = skin_condition("normal").work_of_adhesion if work_of_adhesion is None else \
        work_of_adhesion
    out = []
    for row in _dry_rows():
        tex = texture_preset(row["texture"])
        f = float(row["normal_load"])
        res = finger_on_texture(tex.tip_radius, tex.spacing, f, work_of_adhesion=w,
                                shear_strength=0.0, loss_fraction=loss_fraction)
        mu = float(row["friction_coefficient"])
        tau = (mu - float(res.deformation_friction_coefficient)) * f / float(
            res.real_contact_area)
        out.append((row["texture"], mu, tau))
    return out


@lru_cache(maxsize=8)
def default_calibration(loss_fraction: float = DEFAULT_LOSS_FRACTION,
                        work_of_adhesion: float | None = None) -> Calibration:
    """Least-squares constant shear strength over the dry-skin textures of Ch 4.2."""
    w = skin_condition("normal").work_of_adhesion if work_of_adhesion is None else \
        work_of_adhesion
    rows = _dry_rows()
    x, y = [], []
    for row in rows:
        tex = texture_preset(row["texture"])
        f = float(row["normal_load"])
        res = finger_on_texture(tex.tip_radius, tex.spacing, f, work_of_adhesion=w,
                                shear_strength=0.0, loss_fraction=loss_fraction)
        x.append(float(res.real_contact_area) / f)
        y.append(float(row["friction_coefficient"]) - float(res.deformation_friction_coefficient))
    x, y = np.array(x), np.array(y)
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
