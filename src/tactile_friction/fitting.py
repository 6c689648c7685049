r"""Calibration: fit the model to measured coefficients of friction (``tactile fit``).

The data are points (tip radius, spacing, normal load, skin state, measured mu). The model is
the fingerpad-on-texture chain (Eq 3.2-3.9) with a shear-strength law. Fitted: the law's
parameters, and optionally the loss fraction and a work of adhesion per skin state.

Laws compared (Paper A Eq 11-12; the thesis's reading is the constant):

* ``constant``: tau;
* ``pressure``: tau = tau0 + alpha p, p = F/A_real (Paper A Eq 12);
* ``viscous``: tau = eta v / t with eta = 0.17 Pa s and v = 10 mm/s (Paper A, Ch 4.1.2), fitted
  film thickness t. Over data at one sliding speed it fits exactly as ``constant`` does; it is
  kept so that its film thickness can be compared with the 17-44 nm of Paper A.

Residuals are relative, (mu_model - mu)/mu, so that damp (mu ~ 1.5) and dry (mu ~ 0.4) points
weigh alike. Standard errors from the Jacobian at the optimum, s^2 (J^T J)^-1 with
s^2 = sum r^2/(n - p). Leave-one-out: each point is predicted by a fit to the others; the mean
absolute relative error ranks the laws (``best``).
"""

from __future__ import annotations

import csv
import json
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path

import numpy as np
from scipy import optimize

from .bodies.condition import skin_condition
from .bodies.finger import Fingerpad, finger_preset
from .bodies.texture import texture_preset
from .data import read_table
from .friction import ConstantShear, PressureDependentShear, ViscousFilmShear
from .models.finger_on_texture import DEFAULT_LOSS_FRACTION, finger_on_texture
from .units import InputError

__all__ = ["FitData", "FitResult", "LAWS", "LawFit", "best_calibration", "compare_laws",
           "fit_law", "load_fit_data", "thesis_fit_data"]

VISCOSITY = ViscousFilmShear.viscosity                # Pa s, Paper A
SLIDING_VELOCITY = ViscousFilmShear.sliding_velocity  # m/s, Ch 4.1.2

#: name -> (parameter names, initial values, lower bounds, upper bounds, units)
LAWS = {
    "constant": (("shear_strength",), (2e6,), (0.0,), (1e9,), ("Pa",)),
    "pressure": (("intrinsic_shear_strength", "pressure_coefficient"), (1e6, 0.1), (0.0, 0.0),
                 (1e9, 10.0), ("Pa", "1")),
    "viscous": (("film_thickness",), (1e-9,), (1e-13,), (1e-3,), ("m",)),
}


def _law(name, p):
    if name == "constant":
        return ConstantShear(p[0])
    if name == "pressure":
        return PressureDependentShear(p[0], p[1])
    if name == "viscous":
        return ViscousFilmShear(film_thickness=p[0])
    raise InputError(f"law = {name!r} is unknown: expected one of {', '.join(LAWS)}")


@dataclass(frozen=True)
class FitData:
    """Measured points to fit (SI)."""

    tip_radius: np.ndarray
    spacing: np.ndarray
    normal_load: np.ndarray
    skin: tuple[str, ...]
    friction_coefficient: np.ndarray
    labels: tuple[str, ...]
    sources: tuple[str, ...]

    def __len__(self):
        return self.friction_coefficient.size

    def subset(self, keep) -> FitData:
        keep = np.asarray(keep)
        idx = np.flatnonzero(keep) if keep.dtype == bool else keep
        return FitData(self.tip_radius[idx], self.spacing[idx], self.normal_load[idx],
                       tuple(self.skin[i] for i in idx), self.friction_coefficient[idx],
                       tuple(self.labels[i] for i in idx), tuple(self.sources[i] for i in idx))

    def describe(self) -> list[dict]:
        return [{"label": lab, "tip_radius": float(r), "spacing": float(s),
                 "normal_load": float(f), "skin": sk, "friction_coefficient": float(m),
                 "source": src}
                for lab, r, s, f, sk, m, src in zip(self.labels, self.tip_radius, self.spacing,
                                                    self.normal_load, self.skin,
                                                    self.friction_coefficient, self.sources,
                                                    strict=True)]


def thesis_fit_data(skins=("normal",)) -> FitData:
    """The bundled measurements of Ch 4.2 (``measured_friction.csv``) for the given skin states."""
    rows = [r for r in read_table("measured_friction") if r["skin"] in skins]
    if not rows:
        raise InputError(f"no bundled measurements for skin {', '.join(skins)} (available: "
                         "normal, damp)")
    tex = [texture_preset(r["texture"]) for r in rows]
    return FitData(np.array([t.tip_radius for t in tex]), np.array([t.spacing for t in tex]),
                   np.array([float(r["normal_load"]) for r in rows]),
                   tuple(r["skin"] for r in rows),
                   np.array([float(r["friction_coefficient"]) for r in rows]),
                   tuple(f"{r['texture']} {r['skin']} {float(r['normal_load']):g} N"
                         for r in rows), tuple(r["source"] for r in rows))


def load_fit_data(path, *, texture: str | None = None, skin: str = "normal") -> FitData:
    """Measurements from a CSV or from ``tactile analyze --format json`` output.

    CSV columns: ``texture`` (a preset) or ``tip_radius [um]`` and ``spacing [um]``;
    ``normal_load [N]``; ``friction_coefficient``; optional ``skin`` (default ``skin``).
    JSON (analyze output): one point per file, at its mean normal load; ``texture`` names the
    texture of every file.

    Parameters
    ----------
    path : str or Path
        The data file.
    texture : str, optional
        Texture preset for analyze output (required there).
    skin : str
        Skin state of points without one.
    """
    from .measurement.io import _HEADER, MeasurementFileError, _scale

    p = Path(path)
    if not p.is_file():
        raise InputError(f"data = {str(p)!r}: no such file")
    if p.suffix.lower() == ".json":
        try:
            doc = json.loads(p.read_text())
        except json.JSONDecodeError as exc:
            raise InputError(f"data = {str(p)!r} is not valid JSON: {exc}") from None
        if texture is None:
            raise InputError("analyze output has no texture geometry: give --texture NAME")
        t = texture_preset(texture)
        files = [f for f in doc.get("files", []) if f.get("friction_coefficient") is not None]
        if not files:
            raise InputError(f"data = {str(p)!r}: no files with a coefficient of friction")
        loads = [float(np.mean([s["normal_load"] for s in f["strokes"]])) for f in files]
        return FitData(np.full(len(files), t.tip_radius), np.full(len(files), t.spacing),
                       np.array(loads), (skin,) * len(files),
                       np.array([float(f["friction_coefficient"]) for f in files]),
                       tuple(f["path"] for f in files), (f"tactile analyze: {p.name}",) * len(files))
    with p.open(newline="", encoding="utf-8-sig") as fh:
        lines = [line for line in fh if line.strip() and not line.startswith("#")]
    reader = csv.reader(lines)
    try:
        header = next(reader)
    except StopIteration:
        raise MeasurementFileError(p, None, "empty file") from None
    cols = {}
    for i, cell in enumerate(header):
        m = _HEADER.match(cell)
        cols[m.group("name").strip().lower()] = (i, (m.group("unit") or "").strip())
    need = {"normal_load", "friction_coefficient"}
    if not need <= set(cols) or not ({"texture"} <= set(cols) or {"tip_radius", "spacing"}
                                      <= set(cols)):
        raise MeasurementFileError(p, 1, "expected columns normal_load [N], "
                                   "friction_coefficient and texture (or tip_radius [um] and "
                                   f"spacing [um]); found {', '.join(header)}")
    scale = {k: _scale(cols[k][1] or unit, unit, p, 1, k) for k, unit in
             (("tip_radius", "m"), ("spacing", "m"), ("normal_load", "N")) if k in cols}
    r, lam, f, sk, mu, lab = [], [], [], [], [], []
    for n, row in enumerate(reader, start=2):
        try:
            if "texture" in cols and row[cols["texture"][0]].strip():
                t = texture_preset(row[cols["texture"][0]].strip())
                r.append(t.tip_radius)
                lam.append(t.spacing)
                lab.append(t.name)
            else:
                r.append(float(row[cols["tip_radius"][0]]) * scale["tip_radius"])
                lam.append(float(row[cols["spacing"][0]]) * scale["spacing"])
                lab.append(f"R {r[-1] * 1e6:g} um, spacing {lam[-1] * 1e6:g} um")
            f.append(float(row[cols["normal_load"][0]]) * scale["normal_load"])
            mu.append(float(row[cols["friction_coefficient"][0]]))
            sk.append(row[cols["skin"][0]].strip() if "skin" in cols else skin)
        except (ValueError, IndexError, KeyError):
            raise MeasurementFileError(p, n, "a cell is missing or not a number") from None
        except InputError as exc:
            raise MeasurementFileError(p, n, str(exc)) from None
    if not mu:
        raise MeasurementFileError(p, 2, "no data rows")
    for k, v in enumerate(mu):
        if not (np.isfinite(v) and v > 0):
            raise InputError(f"friction_coefficient = {v:g} (point {k + 1}) is out of range: "
                             "expected > 0")
    return FitData(np.array(r), np.array(lam), np.array(f), tuple(sk), np.array(mu),
                   tuple(f"{x} {s} {fi:g} N" for x, s, fi in zip(lab, sk, f, strict=True)),
                   (str(p),) * len(mu))


@dataclass(frozen=True)
class LawFit:
    """One law fitted to one data set."""

    name: str
    parameters: dict             # name -> (value, standard error)
    units: dict
    predicted: np.ndarray
    residuals: np.ndarray        # mu_model - mu
    rmse: float
    loo_mean_abs_relative_error: float
    loo_predicted: np.ndarray
    fitted: tuple[str, ...]

    def shear_law(self):
        names = LAWS[self.name][0]
        return _law(self.name, [self.parameters[n][0] for n in names])

    def as_json(self) -> dict:
        return {"name": self.name,
                "parameters": {k: {"value": v, "standard_error": se, "unit": self.units[k]}
                               for k, (v, se) in self.parameters.items()},
                "rmse": self.rmse, "loo_mean_abs_relative_error":
                    self.loo_mean_abs_relative_error,
                "predicted": self.predicted.tolist(), "residuals": self.residuals.tolist(),
                "loo_predicted": self.loo_predicted.tolist()}


@dataclass(frozen=True)
class FitResult:
    laws: tuple[LawFit, ...]
    best: str
    data: FitData
    finger: str
    options: dict = field(default_factory=dict)

    def law(self, name: str) -> LawFit:
        return next(lf for lf in self.laws if lf.name == name)


def _unpack(name, theta, skins, fit_loss, fit_w):
    k = len(LAWS[name][0])
    law_p = theta[:k]
    pos = k
    beta = DEFAULT_LOSS_FRACTION
    if fit_loss:
        beta = theta[pos]
        pos += 1
    w = {s: skin_condition(_cond(s)).work_of_adhesion for s in skins}
    if fit_w:
        for s in skins:
            w[s] = theta[pos]
            pos += 1
    return law_p, beta, w


def _cond(skin: str) -> str:
    return {"damp": "hydrated", "wet": "hydrated", "dry": "normal"}.get(skin, skin)


def _predict(name, theta, data: FitData, finger, fit_loss, fit_w):
    skins = tuple(dict.fromkeys(data.skin))
    law_p, beta, w = _unpack(name, theta, skins, fit_loss, fit_w)
    wa = np.array([w[s] for s in data.skin])
    res = finger_on_texture(data.tip_radius, data.spacing, data.normal_load,
                            work_of_adhesion=wa, shear_law=_law(name, law_p),
                            loss_fraction=beta, finger=finger)
    return np.asarray(res.friction_coefficient, dtype=float)


def _solve(name, data, finger, fit_loss, fit_w, x0=None):
    names, init, lo, hi, _ = LAWS[name]
    skins = tuple(dict.fromkeys(data.skin))
    init, lo, hi = list(init), list(lo), list(hi)
    if fit_loss:
        init.append(DEFAULT_LOSS_FRACTION)
        lo.append(0.0)
        hi.append(1.0)
    if fit_w:
        for s in skins:
            init.append(skin_condition(_cond(s)).work_of_adhesion)
            lo.append(0.0)
            hi.append(1.0)
    x0 = np.array(init if x0 is None else x0, dtype=float)
    scale = np.where(np.array(init) > 0, np.array(init), 1.0)

    def resid(z):
        return (_predict(name, z * scale, data, finger, fit_loss, fit_w)
                - data.friction_coefficient) / data.friction_coefficient

    sol = optimize.least_squares(resid, x0 / scale, bounds=(np.array(lo) / scale,
                                                            np.array(hi) / scale),
                                 x_scale="jac", xtol=1e-12, ftol=1e-12, gtol=1e-12)
    theta = sol.x * scale
    n, p = len(data), theta.size
    cov = np.full((p, p), np.nan)
    if n > p:
        s2 = float(sol.fun @ sol.fun) / (n - p)
        jac = sol.jac / scale
        try:
            cov = np.linalg.inv(jac.T @ jac) * s2
        except np.linalg.LinAlgError:
            pass
    return theta, cov


def fit_law(name: str, data: FitData, *, finger: Fingerpad | str = "thesis-index",
            fit_loss_fraction: bool = False, fit_work_of_adhesion: bool = False) -> LawFit:
    """Fit one shear-strength law (see the module docstring) and cross-validate it.

    Parameters
    ----------
    name : str
        ``constant``, ``pressure`` or ``viscous``.
    data : FitData
        The measurements.
    finger : Fingerpad or str
        The fingerpad of the measurements.
    fit_loss_fraction : bool
        Also fit beta (else 0.55, Ch 4.2).
    fit_work_of_adhesion : bool
        Also fit one W12 per skin state (else 0 / 20 / 100 mN/m).
    """
    if name not in LAWS:
        raise InputError(f"law = {name!r} is unknown: expected one of {', '.join(LAWS)}")
    fp = finger_preset(finger) if isinstance(finger, str) else finger
    n_par = len(LAWS[name][0]) + int(fit_loss_fraction) + (
        len(set(data.skin)) if fit_work_of_adhesion else 0)
    if len(data) <= n_par:
        raise InputError(f"{len(data)} data points cannot determine {n_par} parameters of the "
                         f"{name!r} law: give more points or fit fewer parameters")
    theta, cov = _solve(name, data, fp, fit_loss_fraction, fit_work_of_adhesion)
    pred = _predict(name, theta, data, fp, fit_loss_fraction, fit_work_of_adhesion)
    loo = np.empty(len(data))
    for i in range(len(data)):
        keep = np.ones(len(data), bool)
        keep[i] = False
        sub = data.subset(keep)
        if len(sub) <= n_par or (fit_work_of_adhesion and set(sub.skin) != set(data.skin)):
            loo[i] = np.nan
            continue
        th, _ = _solve(name, sub, fp, fit_loss_fraction, fit_work_of_adhesion, x0=theta)
        loo[i] = _predict(name, th, data.subset([i]), fp, fit_loss_fraction,
                          fit_work_of_adhesion)[0]
    names, _, _, _, units = LAWS[name]
    pnames = list(names)
    punits = dict(zip(names, units, strict=True))
    if fit_loss_fraction:
        pnames.append("loss_fraction")
        punits["loss_fraction"] = "1"
    if fit_work_of_adhesion:
        for s in dict.fromkeys(data.skin):
            pnames.append(f"work_of_adhesion[{s}]")
            punits[f"work_of_adhesion[{s}]"] = "N/m"
    se = np.sqrt(np.diag(cov)) if np.all(np.isfinite(cov)) else np.full(theta.size, np.nan)
    resid = pred - data.friction_coefficient
    rel = np.abs(loo - data.friction_coefficient) / data.friction_coefficient
    return LawFit(name, {k: (float(v), float(e)) for k, v, e in zip(pnames, theta, se,
                                                                     strict=True)},
                  punits, pred, resid, float(np.sqrt(np.mean(resid**2))),
                  float(np.nanmean(rel)) if np.isfinite(rel).any() else float("nan"), loo,
                  tuple(pnames))


def compare_laws(data: FitData | None = None, *, laws=tuple(LAWS), finger="thesis-index",
                 fit_loss_fraction: bool = False,
                 fit_work_of_adhesion: bool = False) -> FitResult:
    """Fit every law in ``laws`` to ``data`` (the thesis's dry-skin points by default) and
    rank them by leave-one-out error."""
    data = thesis_fit_data() if data is None else data
    fits = tuple(fit_law(name, data, finger=finger, fit_loss_fraction=fit_loss_fraction,
                         fit_work_of_adhesion=fit_work_of_adhesion) for name in laws)
    scored = [f for f in fits if np.isfinite(f.loo_mean_abs_relative_error)]
    best = min(scored or fits, key=lambda f: (f.loo_mean_abs_relative_error, len(f.parameters)))
    return FitResult(fits, best.name, data, finger if isinstance(finger, str) else finger.name,
                     {"fit_loss_fraction": fit_loss_fraction,
                      "fit_work_of_adhesion": fit_work_of_adhesion})


@cache
def best_calibration() -> tuple[LawFit, str]:
    """The best-supported calibration on the bundled thesis data, and its provenance text."""
    res = compare_laws()
    best = res.law(res.best)
    params = ", ".join(f"{k} = {v:.4g}" for k, (v, _) in best.parameters.items())
    return best, (f"shear law '{best.name}' ({params}) fitted to the {len(res.data)} dry-skin "
                  f"textures of Thesis Ch 4.2 (beta = 0.55, W12 = 20 mN/m); best of "
                  f"{', '.join(f.name for f in res.laws)} by leave-one-out error "
                  f"({best.loo_mean_abs_relative_error:.1%}); see 'tactile fit'")
