r"""Calibration: fit the model to measured coefficients of friction (``tactile fit``).

The data are points (tip radius, spacing, normal load, skin state, measured mu). The model is
the fingerpad-on-texture chain (Eq 3.2-3.9) with a shear-strength law from the registry
:data:`tactile_friction.friction.SHEAR_LAWS` (Paper A Eq 11-12; the thesis's reading is the
constant). Fitted: the law's fitted parameters (``LawParameter.fitted``), and optionally the loss
fraction and a work of adhesion per skin state.

* ``constant``: tau;
* ``pressure``: tau = tau0 + alpha p, p = F/A_real (Paper A Eq 12);
* ``viscous``: tau = eta v / t with eta = 0.17 Pa s and v = 10 mm/s (Paper A, Ch 4.1.2), fitted
  film thickness t. Over data at one sliding speed it fits exactly as ``constant`` does; it is
  kept so that its film thickness can be compared with the 17-44 nm of Paper A.

Residuals are relative, (mu_model - mu)/mu, so that damp (mu ~ 1.5) and dry (mu ~ 0.4) points
weigh alike. Standard errors from the Jacobian at the optimum, s^2 (J^T J)^-1 with
s^2 = sum r^2/(n - p). Leave-one-out: each point is predicted by a fit to the others; the mean
absolute relative error ranks the laws (``best``).

The thesis fits the shear strength per sample (1.4-4.5 MPa, Ch 4.2) with beta = 0.55 and
W12 = 20 mN/m: :func:`per_sample_shear_strength`. :func:`default_calibration` is the
least-squares constant over the five dry textures, closed-form because mu = tau A_real/F + mu_def
is linear in tau: :math:`\tau = \sum x_k(\mu_k - \mu_{def,k})/\sum x_k^2`, :math:`x_k =
A_{real,k}/F_k`. :func:`best_calibration` is the law with the lowest leave-one-out error, the
default of ``predict``.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field, replace
from functools import lru_cache
from pathlib import Path

import numpy as np

from .bodies.condition import SKIN_CONDITIONS, skin_condition
from .bodies.finger_file import resolve_finger
from .bodies.texture import texture_preset
from .data import read_table
from .friction import SHEAR_LAWS, ShearLaw, shear_law
from .models.finger_on_texture import (
    DEFAULT_LOSS_FRACTION,
    DEFAULT_WORK_OF_ADHESION,
    finger_on_texture,
)
from .units import InputError, as_si

__all__ = ["Calibration", "DEFAULT_LOSS_FRACTION", "FitData", "FitResult", "LawFit",
           "ModelCalibration", "ModelInputs", "best_calibration", "calibration_from_fit",
           "compare_laws", "default_calibration", "fit_default", "fit_law", "held_out_calibration",
           "load_fit_data", "parity_plot",
           "per_sample_shear_strength", "read_calibration_file", "resolve_calibration",
           "resolve_model_inputs", "thesis_fit_data", "write_calibration_file",
           "write_default_calibration"]


# -- data ---------------------------------------------------------------------------------------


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
    #: reduced modulus of each point's countersurface [Pa] (inf: rigid); None: all rigid
    countersurface_modulus: np.ndarray | None = None

    def __len__(self):
        return self.friction_coefficient.size

    def subset(self, keep) -> FitData:
        """The points selected by a boolean mask or an index array.

        Parameters
        ----------
        keep : array_like of bool or int
            A boolean mask with one entry per point, or the indices of the points to keep.
        """
        keep = np.asarray(keep)
        idx = np.flatnonzero(keep) if keep.dtype == bool else keep
        cs = self.countersurface_modulus
        return FitData(self.tip_radius[idx], self.spacing[idx], self.normal_load[idx],
                       tuple(self.skin[i] for i in idx), self.friction_coefficient[idx],
                       tuple(self.labels[i] for i in idx), tuple(self.sources[i] for i in idx),
                       None if cs is None else cs[idx])

    def describe(self) -> list[dict]:
        """One dictionary per point (SI), for JSON output."""
        return [{"label": lab, "tip_radius": float(r), "spacing": float(s),
                 "normal_load": float(f), "skin": sk, "friction_coefficient": float(m),
                 "source": src}
                for lab, r, s, f, sk, m, src in zip(self.labels, self.tip_radius, self.spacing,
                                                    self.normal_load, self.skin,
                                                    self.friction_coefficient, self.sources,
                                                    strict=True)]


def _fit_data(textures_or_geometry, normal_load, skins, mu, sources) -> FitData:
    """FitData from per-point texture names (or (tip_radius, spacing) pairs); a texture preset
    brings its material as the countersurface (as ``predict`` does), a pair is rigid."""
    from .bodies.countersurface import resolve_countersurface

    r, lam, labels, cs = [], [], [], []
    for item in textures_or_geometry:
        if isinstance(item, str):
            t = texture_preset(item)
            r.append(t.tip_radius)
            lam.append(t.spacing)
            labels.append(t.name)
            cs.append(resolve_countersurface(t.material or None).reduced_modulus)
        else:
            r.append(float(item[0]))
            lam.append(float(item[1]))
            labels.append(f"R {item[0] * 1e6:g} um, spacing {item[1] * 1e6:g} um")
            cs.append(np.inf)
    f = np.asarray(normal_load, dtype=float)
    return FitData(np.array(r), np.array(lam), f, tuple(skins), np.asarray(mu, dtype=float),
                   tuple(f"{lab} {s} {fi:g} N" for lab, s, fi in zip(labels, skins, f,
                                                                     strict=True)),
                   tuple(sources), None if np.isinf(cs).all() else np.array(cs))


def thesis_fit_data(skins=("normal",)) -> FitData:
    """The bundled measurements of Ch 4.2 (``measured_friction.csv``) for the given skin states.

    Parameters
    ----------
    skins : tuple of str
        Skin states to include: ``normal`` (dry, the default) and/or ``damp``.
    """
    rows = [r for r in read_table("measured_friction") if r["skin"] in skins]
    if not rows:
        raise InputError(f"no bundled measurements for skin {', '.join(skins)} (available: "
                         "normal, damp)")
    return _fit_data([r["texture"] for r in rows], [float(r["normal_load"]) for r in rows],
                     [r["skin"] for r in rows],
                     [float(r["friction_coefficient"]) for r in rows],
                     [r["source"] for r in rows])


def _analyze_json_data(p: Path, texture: str | None, skin: str) -> FitData:
    try:
        doc = json.loads(p.read_text(encoding="utf-8"))
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise InputError(f"data = {str(p)!r} is not valid JSON: {exc}") from None
    if not isinstance(doc, dict) or not isinstance(doc.get("files", []), list):
        raise InputError(f"data = {str(p)!r} is not 'tactile analyze --format json' output "
                         "(expected an object with a 'files' list)")
    if texture is None:
        raise InputError("analyze output has no texture geometry: give --texture NAME")
    files = [f for f in doc.get("files", []) if isinstance(f, dict)
             and f.get("friction_coefficient") is not None]
    if not files:
        raise InputError(f"data = {str(p)!r}: no files with a coefficient of friction")
    try:
        loads = [float(np.mean([s["normal_load"] for s in f["strokes"]])) for f in files]
        mus = [float(f["friction_coefficient"]) for f in files]
        paths = tuple(str(f["path"]) for f in files)
    except (KeyError, TypeError, ValueError) as exc:
        raise InputError(f"data = {str(p)!r}: a file entry lacks {exc} (expected the keys of "
                         "'tactile analyze --format json': path, strokes with normal_load, "
                         "friction_coefficient)") from None
    data = _fit_data([texture] * len(files), loads, [skin] * len(files), mus,
                     [f"tactile analyze: {p.name}"] * len(files))
    return FitData(data.tip_radius, data.spacing, data.normal_load, data.skin,
                   data.friction_coefficient, paths, data.sources, data.countersurface_modulus)


def load_fit_data(path, *, texture: str | None = None, skin: str = "normal") -> FitData:
    """Measurements from a CSV or from ``tactile analyze --format json`` output.

    CSV columns (read by :func:`tactile_friction.measurement.io.read_columns`): ``texture`` (a
    preset) or ``tip_radius [um]`` and ``spacing [um]``; ``normal_load [N]``;
    ``friction_coefficient``; optional ``skin`` (default ``skin``). JSON (analyze output): one
    point per file, at its mean normal load; ``texture`` names the texture of every file.

    Parameters
    ----------
    path : str or Path
        The data file.
    texture : str, optional
        Texture preset for analyze output (required there).
    skin : str
        Skin state of points without one.
    """
    from .measurement.io import MeasurementFileError, read_columns

    p = Path(path)
    if not p.is_file():
        raise InputError(f"data = {str(p)!r}: no such file")
    if p.suffix.lower() == ".json":
        return _analyze_json_data(p, texture, skin)
    columns = {"texture": ("texture", ""), "tip_radius": ("tip_radius", "m"),
               "spacing": ("spacing", "m"), "normal_load": ("normal_load", "N"),
               "friction_coefficient": ("friction_coefficient", ""), "skin": ("skin", "")}
    values, lines = read_columns(p, columns, optional=("texture", "tip_radius", "spacing", "skin"),
                                 text=("texture", "skin"), allow_empty=("tip_radius", "spacing"),
                                 min_rows=1)
    n = lines.size
    names = values["texture"] if values["texture"] is not None else np.full(n, "")
    if values["texture"] is None and values["tip_radius"] is None:
        raise MeasurementFileError(p, int(lines[0]) - 1, "expected a texture column or "
                                   "tip_radius [um] and spacing [um]")
    geometry = []
    for k in range(n):
        if names[k]:
            try:
                texture_preset(str(names[k]))
            except InputError as exc:
                raise MeasurementFileError(p, int(lines[k]), str(exc)) from None
            geometry.append(str(names[k]))
            continue
        rk = values["tip_radius"][k] if values["tip_radius"] is not None else np.nan
        sk = values["spacing"][k] if values["spacing"] is not None else np.nan
        if not (np.isfinite(rk) and np.isfinite(sk)):
            raise MeasurementFileError(p, int(lines[k]), "give a texture or both tip_radius "
                                       "and spacing")
        geometry.append((rk, sk))
    for key, unit in (("normal_load", " N"), ("friction_coefficient", "")):
        bad = np.flatnonzero(~(np.isfinite(values[key]) & (values[key] > 0)))
        if bad.size:
            raise MeasurementFileError(p, int(lines[bad[0]]), f"{key} = {values[key][bad[0]]:g}"
                                       f"{unit} is out of range: expected > 0 (finite)")
    mu = values["friction_coefficient"]
    skins = [s or skin for s in values["skin"]] if values["skin"] is not None else [skin] * n
    return _fit_data(geometry, values["normal_load"], skins, mu, [str(p)] * n)


# -- fitting ------------------------------------------------------------------------------------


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

    def shear_law(self) -> ShearLaw:
        """The fitted law as an object of the registry."""
        cls = SHEAR_LAWS[self.name]
        return cls(**{p.name: self.parameters[p.name][0] for p in cls.fitted_parameters()})

    def as_json(self) -> dict:
        """SI values with their standard errors and units, for JSON output."""
        return {"name": self.name,
                "parameters": {k: {"value": v, "standard_error": se, "unit": self.units[k]}
                               for k, (v, se) in self.parameters.items()},
                "rmse": self.rmse, "loo_mean_abs_relative_error":
                    self.loo_mean_abs_relative_error,
                "predicted": self.predicted.tolist(), "residuals": self.residuals.tolist(),
                "loo_predicted": self.loo_predicted.tolist()}


@dataclass(frozen=True)
class FitResult:
    """Every law fitted to one data set, and the best by leave-one-out."""

    laws: tuple[LawFit, ...]
    best: str
    data: FitData
    finger: str
    options: dict = field(default_factory=dict)

    def law(self, name: str) -> LawFit:
        """The fit of the law ``name``.

        Parameters
        ----------
        name : str
            Name of a fitted law, a key of :data:`tactile_friction.friction.SHEAR_LAWS`.
        """
        for lf in self.laws:
            if lf.name == name:
                return lf
        raise InputError(f"law = {name!r} was not fitted: expected one of "
                         f"{', '.join(lf.name for lf in self.laws)}")


@dataclass(frozen=True)
class _Problem:
    """What is fitted: the law's fitted parameters, then beta, then one W12 per skin state."""

    law: type[ShearLaw]
    skins: tuple[str, ...]
    fit_loss: bool
    fit_w: bool
    loss_fraction: float = DEFAULT_LOSS_FRACTION     # fixed beta, or the start when fitted

    @property
    def names(self) -> list[str]:
        return ([p.name for p in self.law.fitted_parameters()]
                + (["loss_fraction"] if self.fit_loss else [])
                + ([f"work_of_adhesion[{s}]" for s in self.skins] if self.fit_w else []))

    @property
    def units(self) -> dict[str, str]:
        out = {p.name: p.unit or "1" for p in self.law.fitted_parameters()}
        return {**out, **{n: "1" if n == "loss_fraction" else "N/m"
                          for n in self.names if n not in out}}

    def start_and_bounds(self):
        law_p = self.law.fitted_parameters()
        init = [p.initial for p in law_p]
        lo = [p.lower for p in law_p]
        hi = [p.upper for p in law_p]
        if self.fit_loss:
            init, lo, hi = init + [self.loss_fraction], lo + [0.0], hi + [1.0]
        if self.fit_w:
            w = [skin_condition(s).work_of_adhesion for s in self.skins]
            init, lo, hi = init + w, lo + [0.0] * len(w), hi + [1.0] * len(w)
        return np.array(init, float), np.array(lo, float), np.array(hi, float)

    def predict(self, theta, data: FitData, finger) -> np.ndarray:
        k = len(self.law.fitted_parameters())
        law = self.law(**dict(zip([p.name for p in self.law.fitted_parameters()], theta[:k],
                                  strict=True)))
        beta = theta[k] if self.fit_loss else self.loss_fraction
        w = {s: skin_condition(s).work_of_adhesion for s in self.skins}
        if self.fit_w:
            w = dict(zip(self.skins, theta[k + int(self.fit_loss):], strict=True))
        conds = [skin_condition(s) for s in data.skin]
        # beta is normal skin's; other states map it (and soften the SC) by their reading
        extra = {}
        if any(c.micro_modulus_factor != 1.0 for c in conds):
            extra["hydration"] = np.array([c.hydration for c in conds])
        if data.countersurface_modulus is not None:     # each texture's material (predict's)
            extra["countersurface_modulus"] = data.countersurface_modulus
        res = finger_on_texture(data.tip_radius, data.spacing, data.normal_load,
                                work_of_adhesion=np.array([w[s] for s in data.skin]),
                                shear_law=law, loss_fraction=np.array(
                                    [c.loss_fraction_from(beta) for c in conds]),
                                finger=finger, **extra)
        return np.asarray(res.friction_coefficient, dtype=float)


def _solve(problem: _Problem, data: FitData, finger, x0=None):
    from scipy import optimize  # imported here: predicting with a stored law needs none

    init, lo, hi = problem.start_and_bounds()
    x0 = init if x0 is None else np.asarray(x0, dtype=float)
    scale = np.where(init > 0, init, 1.0)

    def resid(z):
        return (problem.predict(z * scale, data, finger) - data.friction_coefficient) \
            / data.friction_coefficient

    sol = optimize.least_squares(resid, x0 / scale, bounds=(lo / scale, hi / scale),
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


def fit_law(name: str, data: FitData, *, finger="thesis-index",
            fit_loss_fraction: bool = False, fit_work_of_adhesion: bool = False,
            loss_fraction: float = DEFAULT_LOSS_FRACTION) -> LawFit:
    """Fit one shear-strength law (see the module docstring) and cross-validate it.

    Parameters
    ----------
    name : str
        A law of :data:`tactile_friction.friction.SHEAR_LAWS`.
    data : FitData
        The measurements.
    finger : Fingerpad or str
        The fingerpad of the measurements: a preset name, a finger file or a Fingerpad.
    fit_loss_fraction : bool
        Also fit beta (else 0.55, Ch 4.2).
    fit_work_of_adhesion : bool
        Also fit one W12 per skin state (else that of the state, ``bodies.condition``).
    loss_fraction : float
        beta [-] held fixed (or the start of its fit); 0.55 (Ch 4.2).
    """
    if name not in SHEAR_LAWS:
        raise InputError(f"law = {name!r} is unknown: expected one of {', '.join(SHEAR_LAWS)}")
    fp = resolve_finger(finger)
    problem = _Problem(SHEAR_LAWS[name], tuple(dict.fromkeys(data.skin)), fit_loss_fraction,
                       fit_work_of_adhesion, float(loss_fraction))
    n_par = len(problem.names)
    if len(data) <= n_par:
        raise InputError(f"{len(data)} data points cannot determine {n_par} parameters of the "
                         f"{name!r} law: give more points or fit fewer parameters")
    theta, cov = _solve(problem, data, fp)
    pred = problem.predict(theta, data, fp)
    loo = np.full(len(data), np.nan)
    for i in range(len(data)):
        sub = data.subset(np.arange(len(data)) != i)
        if len(sub) <= n_par or (fit_work_of_adhesion and set(sub.skin) != set(data.skin)):
            continue
        th, _ = _solve(problem, sub, fp, x0=theta)
        loo[i] = problem.predict(th, data.subset([i]), fp)[0]
    se = np.sqrt(np.diag(cov)) if np.all(np.isfinite(cov)) else np.full(theta.size, np.nan)
    resid = pred - data.friction_coefficient
    rel = np.abs(loo - data.friction_coefficient) / data.friction_coefficient
    return LawFit(name, {k: (float(v), float(e)) for k, v, e in zip(problem.names, theta, se,
                                                                     strict=True)},
                  problem.units, pred, resid, float(np.sqrt(np.mean(resid**2))),
                  float(np.nanmean(rel)) if np.isfinite(rel).any() else float("nan"), loo,
                  tuple(problem.names))


def compare_laws(data: FitData | None = None, *, laws=tuple(SHEAR_LAWS), finger="thesis-index",
                 fit_loss_fraction: bool = False, fit_work_of_adhesion: bool = False,
                 loss_fraction: float = DEFAULT_LOSS_FRACTION) -> FitResult:
    """Fit every law in ``laws`` to ``data`` and rank them by leave-one-out error.

    Parameters
    ----------
    data : FitData, optional
        The measurements; the thesis's dry-skin points (Ch 4.2) by default.
    laws : tuple of str
        Law names of :data:`tactile_friction.friction.SHEAR_LAWS` (all by default).
    finger : Fingerpad or str
        The fingerpad of the measurements.
    fit_loss_fraction : bool
        Also fit beta.
    fit_work_of_adhesion : bool
        Also fit one W12 per skin state.
    loss_fraction : float
        beta [-] held fixed (or the start of its fit); 0.55 (Ch 4.2).
    """
    data = thesis_fit_data() if data is None else data
    fits = tuple(fit_law(name, data, finger=finger, fit_loss_fraction=fit_loss_fraction,
                         fit_work_of_adhesion=fit_work_of_adhesion,
                         loss_fraction=loss_fraction) for name in laws)
    scored = [f for f in fits if np.isfinite(f.loo_mean_abs_relative_error)]
    best = min(scored or fits, key=lambda f: (f.loo_mean_abs_relative_error, len(f.parameters)))
    return FitResult(fits, best.name, data, resolve_finger(finger).name,
                     {"fit_loss_fraction": fit_loss_fraction,
                      "fit_work_of_adhesion": fit_work_of_adhesion,
                      "loss_fraction": float(loss_fraction)})


@dataclass(frozen=True)
class ModelCalibration:
    """The calibrated model: a shear-strength law with the loss fraction (and any works of
    adhesion) it was fitted with, its leave-one-out error and where it comes from.

    This is what ``tactile fit --output`` writes and ``--calibration FILE`` applies.
    """

    shear_law: ShearLaw
    loss_fraction: float                      # -
    loo_mean_abs_relative_error: float        # -
    provenance: str
    work_of_adhesion: dict = field(default_factory=dict)   # skin state -> W12 [N/m], if fitted
    points: int = 0
    finger: str = "thesis-index"              # the finger of the calibration data
    countersurface: str = "stainless steel"   # the material of the calibration data
    fitted_on: tuple = ()                     # the labels of its points ("R5-L20 normal 1 N")

    def points_of(self, texture: str | None) -> list[str]:
        """The calibration's points on ``texture`` (a preset name): where ``predict`` gives a
        fitted value, not a held-out prediction.

        Parameters
        ----------
        texture : str or None
            A texture preset name.
        """
        if not texture:
            return []
        return [label for label in self.fitted_on if label.split(" ", 1)[0] == texture]

    def as_json(self) -> dict:
        """The calibration as written to a calibration file (SI)."""
        return {"kind": "tactile-friction calibration", "shear_law": self.shear_law.name,
                "parameters": self.shear_law.parameters(), "loss_fraction": self.loss_fraction,
                "work_of_adhesion": dict(self.work_of_adhesion),
                "loo_mean_abs_relative_error": self.loo_mean_abs_relative_error,
                "points": self.points, "finger": self.finger,
                "countersurface": self.countersurface, "fitted_on": list(self.fitted_on),
                "provenance": self.provenance}


def calibration_from_fit(result: FitResult, law: str | None = None,
                         source: str = "the bundled dry-skin textures of Thesis Ch 4.2"
                         ) -> ModelCalibration:
    """The calibration of one law of a :func:`compare_laws` result (its best law by default).

    Parameters
    ----------
    result : FitResult
        The fits.
    law : str, optional
        Which law; ``result.best`` by default.
    source : str
        The data, in words, for the provenance text.
    """
    fit = result.law(law or result.best)
    values = {k: v for k, (v, _) in fit.parameters.items()}
    beta = values.get("loss_fraction", result.options.get("loss_fraction",
                                                          DEFAULT_LOSS_FRACTION))
    w = {k[len("work_of_adhesion["):-1]: v for k, v in values.items()
         if k.startswith("work_of_adhesion[")}
    params = ", ".join(f"{k} = {v:.4g}" for k, v in values.items())
    provenance = (f"shear law '{fit.name}' ({params}) fitted to the {len(result.data)} points of "
                  f"{source} (beta = {beta:g}, W12 = "
                  + (", ".join(f"{s} {v * 1e3:.3g} mN/m" for s, v in w.items()) if w else
                     f"{DEFAULT_WORK_OF_ADHESION * 1e3:g} mN/m for normal skin")
                  + f"; finger {result.finger}); {'best' if fit.name == result.best else 'one'} of "
                  f"{', '.join(f.name for f in result.laws)} by leave-one-out error "
                  f"({fit.loo_mean_abs_relative_error:.1%}); see 'tactile fit'")
    return ModelCalibration(fit.shear_law(), float(beta), fit.loo_mean_abs_relative_error,
                            provenance, w, len(result.data), result.finger,
                            _countersurface_of(result.data), tuple(result.data.labels))


def _countersurface_of(data: FitData) -> str:
    """The countersurface material of fitting data: one preset's name, ``rigid`` (geometry
    without a material) or ``mixed``."""
    from .bodies.countersurface import COUNTERSURFACE_PRESETS

    cs = data.countersurface_modulus
    if cs is None:
        return "rigid"
    names = {next((k for k, c in COUNTERSURFACE_PRESETS.items() if c.reduced_modulus == v),
                  "custom") for v in np.unique(cs)}
    return names.pop() if len(names) == 1 else "mixed"


#: The bundled default calibration (``data/default_calibration.json``): :func:`fit_default`'s
#: result stored so that ``predict`` neither refits nor imports scipy; a test refits it and
#: compares (regenerate with ``python -m tactile_friction.calibration``).
DEFAULT_CALIBRATION_FILE = "default_calibration.json"


def fit_default(loss_fraction: float = DEFAULT_LOSS_FRACTION) -> ModelCalibration:
    """The default calibration fitted now: of every law of the registry, the one with the lowest
    leave-one-out error on the five dry-skin textures of Ch 4.2, fitted at ``loss_fraction``.

    Parameters
    ----------
    loss_fraction : float
        beta [-] of the fit; 0.55 (Ch 4.2).
    """
    return calibration_from_fit(compare_laws(loss_fraction=float(loss_fraction)))


def _calibration_from_json(doc: dict, where: str) -> ModelCalibration:
    """A :class:`ModelCalibration` from the JSON of :meth:`ModelCalibration.as_json`; errors
    name ``where`` (the file)."""
    try:
        law = shear_law(doc["shear_law"], **doc["parameters"])
        beta = float(doc["loss_fraction"])
        w = {}
        for k, v in doc.get("work_of_adhesion", {}).items():
            try:
                w[str(k)] = float(v)
            except (TypeError, ValueError):
                raise InputError(f"calibration = {where!r}: work_of_adhesion[{k}] = {v!r} is "
                                 "not a number (N/m)") from None
    except InputError:
        raise
    except (KeyError, TypeError, ValueError, AttributeError) as exc:
        raise InputError(f"calibration = {where!r}: missing or bad entry {exc}") from None
    if not 0.0 <= beta <= 1.0:
        raise InputError(f"calibration = {where!r}: loss_fraction = {beta:g} is out of range: "
                         "expected 0 to 1")
    return ModelCalibration(law, beta, float(doc.get("loo_mean_abs_relative_error", "nan")),
                            str(doc.get("provenance", "")), w, int(doc.get("points", 0)),
                            str(doc.get("finger", "thesis-index")),
                            str(doc.get("countersurface", "stainless steel")),
                            tuple(str(x) for x in doc.get("fitted_on", ())))


@lru_cache(maxsize=16)
def best_calibration(loss_fraction: float = DEFAULT_LOSS_FRACTION) -> ModelCalibration:
    """The default calibration: of every law of the registry, the one with the lowest
    leave-one-out error on the five dry-skin textures of Ch 4.2, fitted at ``loss_fraction``.

    At beta = 0.55 (the thesis's, Ch 4.2) it is read from the bundled
    ``data/default_calibration.json`` (the stored result of :func:`fit_default`, checked against
    a refit by the tests); at another loss fraction it is fitted now.

    Parameters
    ----------
    loss_fraction : float
        beta [-] of the fit; 0.55 (Ch 4.2).
    """
    if float(loss_fraction) == DEFAULT_LOSS_FRACTION:
        from importlib import resources

        text = resources.files("tactile_friction.data").joinpath(
            DEFAULT_CALIBRATION_FILE).read_text(encoding="utf-8")
        return _calibration_from_json(json.loads(text), DEFAULT_CALIBRATION_FILE)
    return fit_default(loss_fraction)


def write_default_calibration(path=None) -> Path:
    """Refit the default calibration (:func:`fit_default`) and store it in the package's
    ``data/default_calibration.json`` (or ``path``); run after the calibration data, the
    chain or the law registry change (``python -m tactile_friction.calibration``).

    Parameters
    ----------
    path : str or Path, optional
        Where to write; the package's data folder by default.
    """
    from .fileio import write_atomic

    target = Path(path) if path is not None else Path(__file__).parent / "data" / \
        DEFAULT_CALIBRATION_FILE
    doc = fit_default().as_json()
    return write_atomic(target, json.dumps(doc, indent=2, allow_nan=False) + "\n")


def held_out_calibration(index: int, data: FitData | None = None, *,
                         loss_fraction: float = DEFAULT_LOSS_FRACTION) -> ModelCalibration:
    """The default calibration refitted without point ``index``: the law is chosen and fitted
    on the other points only, so that a prediction of that point with it is held out.

    Parameters
    ----------
    index : int
        The point left out (an index into ``data``).
    data : FitData, optional
        The calibration data; the five dry-skin textures of Ch 4.2 by default.
    loss_fraction : float
        beta [-] of the fit; 0.55 (Ch 4.2).
    """
    data = thesis_fit_data() if data is None else data
    if not 0 <= index < len(data):
        raise InputError(f"index = {index} is out of range: expected 0 to {len(data) - 1}")
    keep = np.arange(len(data)) != index
    cal = calibration_from_fit(compare_laws(data.subset(keep), loss_fraction=loss_fraction),
                               source=f"the calibration data without {data.labels[index]}")
    return cal


def write_calibration_file(path, calibration: ModelCalibration, *,
                           provenance: dict | None = None) -> Path:
    """Write a calibration file (JSON, SI), whole or not at all.

    Parameters
    ----------
    path : str or Path
        Destination ``.json`` file.
    calibration : ModelCalibration
        What to store.
    provenance : dict, optional
        ``version`` and ``command`` that made it.
    """
    from .fileio import write_atomic

    doc = {**calibration.as_json(), **(provenance or {})}
    return write_atomic(path, json.dumps(doc, indent=2, allow_nan=False) + "\n")


def read_calibration_file(path) -> ModelCalibration:
    """Read a calibration file written by ``tactile fit --output``.

    Parameters
    ----------
    path : str or Path
        The ``.json`` file.
    """
    p = Path(path)
    try:
        doc = json.loads(p.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise InputError(f"calibration = {str(p)!r}: no such file") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise InputError(f"calibration = {str(p)!r} is not a calibration file (JSON from "
                         f"'tactile fit --output'): {exc}") from None
    if not isinstance(doc, dict) or doc.get("kind") != "tactile-friction calibration":
        raise InputError(f"calibration = {str(p)!r} is not a calibration file (written by "
                         "'tactile fit --output')")
    cal = _calibration_from_json(doc, str(p))
    return replace(cal, provenance=f"{cal.provenance} (file {p})")


def resolve_calibration(calibration=None) -> ModelCalibration:
    """The one place where the calibration is settled.

    Parameters
    ----------
    calibration : ModelCalibration, str or os.PathLike, optional
        A calibration, or a file from ``tactile fit --output``; by default the best law on the
        thesis's dry-skin data fitted at beta = 0.55 (:func:`best_calibration`). To calibrate at
        another loss fraction, fit at it (``tactile fit --loss-fraction 0.3 --output FILE``).
    """
    if isinstance(calibration, ModelCalibration):
        return calibration
    if calibration is not None:
        return read_calibration_file(calibration)
    return best_calibration()


@dataclass(frozen=True)
class ModelInputs:
    """The friction inputs of a chain with every default settled: what was given, else the
    calibration's (its law, loss fraction and works of adhesion), else the defaults; the skin
    state's hydration maps the normal-skin values to the state (``skin.hydration``)."""

    shear_strength: object        # Pa, or None with a law
    shear_law: ShearLaw | None
    loss_fraction: object         # -
    work_of_adhesion: object      # N/m
    calibration: ModelCalibration | None
    hydration: float | None = None    # AU, the reading of the state (None: normal skin)

    def normal_reference(self) -> tuple[float, float]:
        """(W12, beta) of normal skin: the calibration's, else Ch 2.3 / Ch 4.2."""
        cal = self.calibration
        w = SKIN_CONDITIONS["normal"].work_of_adhesion
        beta = DEFAULT_LOSS_FRACTION
        if cal is not None:
            w = cal.work_of_adhesion.get("normal", w)
            beta = cal.loss_fraction
        return w, beta

    def work_of_adhesion_of(self, skin: str, hydration=None):
        """W12 [N/m] of a skin state: the calibration's if it fitted that state (at its own
        reading), else mapped from normal skin's by the reading (Ch 2.3, ``skin.hydration``).

        Parameters
        ----------
        skin : str
            A skin state (``cleaned``, ``normal``, ``damp``, ``hydrated``).
        hydration : array_like or str, optional
            A reading [AU] overriding the state's (arrays give arrays).
        """
        if hydration is not None:
            return self.state_inputs(skin, hydration)["work_of_adhesion"]
        cond = skin_condition(skin)
        if self.calibration is not None and cond.name in self.calibration.work_of_adhesion:
            return self.calibration.work_of_adhesion[cond.name]
        return cond.work_of_adhesion_from(self.normal_reference()[0])

    def state_inputs(self, skin: str, hydration=None) -> dict:
        """Chain keywords of a skin state: ``work_of_adhesion``, ``loss_fraction`` (beta mapped
        from normal skin's, Ch 4.2) and ``hydration`` (None for the state's own reading at the
        dry end); vectorised over a given reading.

        Parameters
        ----------
        skin : str
            A skin state.
        hydration : array_like or str, optional
            A reading [AU] overriding the state's (``"70 AU"`` or an array).
        """
        from .skin.hydration import state_properties

        cond = skin_condition(skin)
        w_ref, beta_ref = self.normal_reference()
        if hydration is None:
            dry_end = cond.micro_modulus_factor == 1.0 and not cond.outside_data
            return {"work_of_adhesion": self.work_of_adhesion_of(skin),
                    "loss_fraction": cond.loss_fraction_from(beta_ref),
                    "hydration": None if dry_end else cond.hydration}
        h = as_si(hydration, "hydration", "AU", min_inclusive=True)
        w, beta = state_properties(h, lipid_film=cond.lipid_film, work_of_adhesion=w_ref,
                                   loss_fraction=beta_ref)
        return {"work_of_adhesion": w if np.ndim(w) else float(w),
                "loss_fraction": beta if np.ndim(beta) else float(beta),
                "hydration": h}


def resolve_model_inputs(shear_strength=None, shear_law: ShearLaw | None = None, *,
                         calibration=None, loss_fraction=None, work_of_adhesion=None,
                         skin: str = "normal", hydration=None) -> ModelInputs:
    """Settle the friction inputs of a chain, the same way for every command and the API.

    With neither ``shear_strength`` nor ``shear_law`` the calibration of
    :func:`resolve_calibration` supplies the law, and, where not given, the loss fraction and
    the work of adhesion it was fitted with for normal skin. The skin state (and a reading
    that overrides its own) maps both to the state (docs/hydration.md): beta and W12 linear in
    the hydration fraction, and the stratum-corneum softening through the reading the result
    carries. A calibration given together with a shear strength or law is refused (it would
    be ignored).

    Parameters
    ----------
    shear_strength : array_like, optional
        A constant shear strength [Pa].
    shear_law : ShearLaw or str, optional
        A law object of :data:`tactile_friction.friction.SHEAR_LAWS`, or its name (its
        parameters must then have defaults, else an ``InputError`` names them).
    calibration : ModelCalibration, str or os.PathLike, optional
        As for :func:`resolve_calibration`.
    loss_fraction : array_like, optional
        beta [-]; the calibration's (or 0.55, Ch 4.2) mapped to the skin state.
    work_of_adhesion : array_like, optional
        W12 [N/m]; the calibration's for ``skin`` if it fitted one, else that of ``skin``
        (Ch 2.3) mapped from normal skin's.
    skin : str
        Skin state (``cleaned``, ``normal``, ``damp``, ``hydrated``).
    hydration : float or str, optional
        Corneometer reading [AU] overriding the state's (``"70 AU"``).
    """
    cal = None
    if isinstance(shear_law, str):          # a law by name: its default parameters, or an error
        from .friction import shear_law as law_by_name

        shear_law = law_by_name(shear_law)
    if shear_strength is None and shear_law is None:
        cal = resolve_calibration(calibration)
        shear_law = cal.shear_law
    elif calibration is not None:
        raise InputError("calibration applies only when no shear strength or shear law is "
                         "given: give one or the other")
    inputs = ModelInputs(shear_strength, shear_law, None, None, cal)
    state = inputs.state_inputs(skin, hydration)
    beta = loss_fraction if loss_fraction is not None else state["loss_fraction"]
    w = work_of_adhesion if work_of_adhesion is not None else state["work_of_adhesion"]
    return replace(inputs, loss_fraction=beta, work_of_adhesion=w,
                   hydration=state["hydration"])


def parity_plot(result: FitResult) -> bytes:
    """PNG of measured against fitted (dots) and left-out (crosses) mu, one colour per law.

    Parameters
    ----------
    result : FitResult
        The output of :func:`compare_laws`.
    """
    import io

    from matplotlib.figure import Figure

    fig = Figure(figsize=(5.5, 5))
    ax = fig.subplots()
    m = result.data.friction_coefficient
    for i, lf in enumerate(result.laws):
        ax.plot(m, lf.predicted, "o", color=f"C{i}", label=f"{lf.name} (RMSE {lf.rmse:.3f})")
        ax.plot(m, lf.loo_predicted, "x", color=f"C{i}",
                label=f"{lf.name} left out ({lf.loo_mean_abs_relative_error:.0%})")
    lim = [0, 1.15 * max(m.max(), max(np.nanmax(lf.predicted) for lf in result.laws))]
    ax.plot(lim, lim, "k:", lw=1)
    ax.set_xlim(lim)
    ax.set_ylim(lim)
    ax.set_xlabel("measured coefficient of friction [-]")
    ax.set_ylabel("model [-]")
    ax.set_title(f"tactile fit: best law '{result.best}' (leave-one-out)")
    ax.legend(fontsize=7)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110, bbox_inches="tight",
                metadata={"Software": "tactile-friction"})
    return buf.getvalue()


# -- the constant shear strength of the thesis --------------------------------------------------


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

    Parameters
    ----------
    loss_fraction : float
        beta [-]; 0.55 (Ch 4.2).
    work_of_adhesion : float, optional
        W12 [N/m]; 20 mN/m (Paper C Table 3) by default.
    """
    data, x, y, _ = _dry_terms(loss_fraction, work_of_adhesion)
    return [(label.split()[0], float(mu), float(tau))
            for label, mu, tau in zip(data.labels, data.friction_coefficient, y / x, strict=True)]


@lru_cache(maxsize=8)
def default_calibration(loss_fraction: float = DEFAULT_LOSS_FRACTION,
                        work_of_adhesion: float | None = None) -> Calibration:
    """Least-squares constant shear strength over the dry-skin textures of Ch 4.2.

    Parameters
    ----------
    loss_fraction : float
        beta [-] at which tau is fitted; 0.55 (Ch 4.2).
    work_of_adhesion : float, optional
        W12 [N/m]; 20 mN/m (Paper C Table 3) by default.
    """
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


if __name__ == "__main__":                              # pragma: no cover - maintenance
    print(write_default_calibration())
