"""Sources of variation of in-vivo friction measurements (Paper E Sec 3.1-3.7).

A campaign hands over one row per stroke (``recording``, ``friction_coefficient``,
``direction`` and the condition columns ``subject``, ``digit``, ``sample``, ``skin``,
``hydration`` [AU], ``orientation`` [rad], ``load`` [N], ``repeat``, ``day``). Three analyses:

* :func:`variance_components` - how much of the variance of ln mu each recorded condition
  explains, how much is between recordings (time of day, ...) and how much between the strokes
  of a recording (Paper E Sec 3.7: the SD of the measurements is 10-20 %);
* :func:`repeat_trend_by_repeat` - mu against the number of repeats, the exponential approach
  to a plateau and where it levels off (Paper E Sec 3.6, Fig 10: constant after about 20);
* :func:`hydration_correlation` - mu against the Corneometer reading, overall and within each
  skin state (Paper E Sec 3.1 and 3.7: no correlation within normal skin, 34-49 AU).

The results are frozen dataclasses with ``to_json()`` (standard JSON: NaN and inf become None)
and a ``units`` mapping; the plots return PNG bytes drawn on standalone matplotlib Figures.
pandas, scipy, statsmodels and matplotlib are imported inside the functions so that importing this
module stays cheap.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence
from dataclasses import dataclass, field, fields, is_dataclass
from typing import TYPE_CHECKING

import numpy as np

from ..units import InputError

if TYPE_CHECKING:
    import pandas as pd

__all__ = [
    "CATEGORICAL_FACTORS", "HydrationCorrelation", "HydrationStats", "RepeatTrendFit",
    "VarianceDecomposition", "check_frame", "hydration_correlation", "recording_means",
    "repeat_trend_by_repeat", "variance_components",
]

#: Categorical factors analysed by default, in this order (Paper E Sec 3.1-3.5, 3.7).
#: ``orientation`` [rad] and ``load`` [N] are taken as categorical levels (the nominal
#: conditions); ``direction`` varies within a recording.
CATEGORICAL_FACTORS = ("subject", "digit", "sample", "skin", "orientation", "load", "day",
                       "direction")
#: Further columns of a campaign accepted as categorical factors when asked for by name.
_EXTRA_FACTORS = ("texture", "speed")
_NUMERIC_LEVELS = ("orientation", "load", "speed")
_NOT_CATEGORICAL = {
    "hydration": "hydration is a continuous reading [AU]: use hydration_correlation",
    "repeat": "repeat is an order, not a categorical factor: use repeat_trend_by_repeat",
    "recording": "the recording is always a component (between-recording variation)",
    "stroke": "the stroke is always a component (within-recording variation)",
}
_Z975 = 1.959963984540054       # two-sided 95 % normal quantile


# -- shared helpers ------------------------------------------------------------------------------

def _json_value(v):
    """A standard-JSON value of ``v`` (NaN/inf -> None, tuples -> lists, numpy -> Python)."""
    if is_dataclass(v) and not isinstance(v, type):
        return {f.name: _json_value(getattr(v, f.name)) for f in fields(v)}
    if isinstance(v, dict):
        return {str(k): _json_value(x) for k, x in v.items()}
    if isinstance(v, (list, tuple, np.ndarray)):
        return [_json_value(x) for x in v]
    if isinstance(v, (bool, np.bool_)):
        return bool(v)
    if isinstance(v, (int, np.integer)):
        return int(v)
    if isinstance(v, (float, np.floating)):
        f = float(v)
        return f if math.isfinite(f) else None
    if v is None or isinstance(v, str):
        return v
    return str(v)


def check_frame(strokes, *, name: str) -> pd.DataFrame:
    """``strokes`` if it is a non-empty frame with ``recording`` and ``friction_coefficient``
    columns, else an ``InputError`` naming ``name``.

    Parameters
    ----------
    strokes : pandas.DataFrame
        One row per stroke.
    name : str
        The caller, for the message.
    """
    import pandas as pd

    if not isinstance(strokes, pd.DataFrame):
        raise InputError(f"{name}: strokes must be a pandas DataFrame (got {type(strokes).__name__})")
    if len(strokes) == 0:
        raise InputError(f"{name}: the strokes frame is empty")
    missing = [c for c in ("recording", "friction_coefficient") if c not in strokes.columns]
    if missing:
        raise InputError(f"{name}: the strokes frame has no column {', '.join(missing)}")
    return strokes


def _finite_mu(strokes: pd.DataFrame) -> np.ndarray:
    import pandas as pd

    return pd.to_numeric(strokes["friction_coefficient"], errors="coerce").to_numpy(float)


def recording_means(strokes: pd.DataFrame, by_repeat: bool = False) -> pd.DataFrame:
    """One row per recording (per recording and repeat with ``by_repeat``): mu mean, strokes,
    hydration mean [AU], first skin state and repeat. Strokes with NaN mu are left out.

    Parameters
    ----------
    strokes : pandas.DataFrame
        One row per stroke.
    by_repeat : bool
        Group by recording and repeat.
    """
    import pandas as pd

    mu = _finite_mu(strokes)
    keep = np.isfinite(mu) & strokes["recording"].notna().to_numpy()
    cols = {"recording": strokes["recording"].to_numpy()[keep], "mu": mu[keep]}
    for c, numeric in (("hydration", True), ("repeat", True), ("skin", False)):
        if c in strokes.columns:
            v = strokes[c].to_numpy()[keep]
            cols[c] = pd.to_numeric(pd.Series(v), errors="coerce").to_numpy(float) if numeric else v
        else:
            cols[c] = np.full(int(keep.sum()), np.nan if numeric else None, dtype=float if numeric
                              else object)
    df = pd.DataFrame(cols)
    if "skin" in df:
        s = df["skin"].astype("string").str.strip()
        df["skin"] = s.mask(s == "")
    keys = ["recording", "repeat"] if by_repeat else ["recording"]
    g = df.groupby(keys, sort=True, dropna=True)
    out = g.agg(mu=("mu", "mean"), strokes=("mu", "size"), hydration=("hydration", "mean"),
                skin=("skin", "first"), **({} if by_repeat else {"repeat": ("repeat", "first")}))
    return out.reset_index()


# -- variance components -------------------------------------------------------------------------

@dataclass(frozen=True)
class VarianceDecomposition:
    """Variance components of the response (ln mu by default) of a campaign (Paper E Sec 3.7).

    ``components`` lists the factors used, then ``"recording"`` (between-recording variation
    the factors do not explain: time of day, repositioning, ...) and ``"stroke"`` (between the
    strokes of a recording). ``variances`` [response units squared], ``standard_errors``
    (same), ``standard_deviations`` (square roots; for ln mu about the relative SD),
    ``shares`` (of ``total_variance``, summing to 1 over the finite components) and
    ``share_standard_errors`` (delta method) are keyed by component.
    """

    response: str                       # "log" (ln mu) or "linear" (mu)
    components: tuple[str, ...]
    variances: dict[str, float]
    standard_errors: dict[str, float]
    standard_deviations: dict[str, float]
    shares: dict[str, float]
    share_standard_errors: dict[str, float]
    total_variance: float
    mean: float                         # GLS mean of the response over the units
    mean_se: float
    levels: dict[str, int]              # distinct levels of every factor considered
    dropped: dict[str, str]             # factor -> why it is not a component
    confounded: tuple[str, ...]         # aliasing / nesting between factors
    notes: tuple[str, ...]
    unit: tuple[str, ...]               # columns that define a unit (recording [x direction])
    n_strokes: int
    n_units: int
    n_recordings: int
    within_df: int                      # degrees of freedom of the within-unit variance
    mean_inverse_strokes: float         # mean of 1/n over the units
    unit_residual_variance: float       # residual variance of the unit means (before the split)
    method: str
    converged: bool
    units: dict[str, str] = field(default_factory=dict)

    def to_json(self) -> dict:
        """The decomposition as standard-JSON values (None for NaN/inf)."""
        return _json_value(self)


def _factor_codes(series: pd.Series, name: str) -> tuple[np.ndarray, list[str]]:
    """Integer codes of a factor column (-1 for missing) and the labels of the levels."""
    import pandas as pd

    if name in _NUMERIC_LEVELS:
        v = pd.to_numeric(series, errors="coerce").to_numpy(float)
        v = np.where(np.isfinite(v), np.round(v, 9), np.nan)
        codes, uniques = pd.factorize(v, sort=True)
        return codes.astype(np.int64), [f"{u:g}" for u in uniques]
    s = series.astype("string").str.strip()
    bad = s.isna() | (s == "")
    if name == "direction":
        bad |= s.str.lower() == "unknown"
    codes, uniques = pd.factorize(s.mask(bad), sort=True)
    return codes.astype(np.int64), [str(u) for u in uniques]


def _resolve_factors(strokes: pd.DataFrame, factors) -> list[str]:
    if factors is None:
        return list(CATEGORICAL_FACTORS)
    if isinstance(factors, str):
        factors = [factors]
    out = []
    for f in factors:
        if f in _NOT_CATEGORICAL:
            raise InputError(f"variance_components: factor {f!r}: {_NOT_CATEGORICAL[f]}")
        if f not in CATEGORICAL_FACTORS + _EXTRA_FACTORS:
            raise InputError(f"variance_components: unknown factor {f!r}; known factors: "
                             + ", ".join(CATEGORICAL_FACTORS + _EXTRA_FACTORS))
        if f not in out:
            out.append(f)
    return out


def _gram(codes: list[np.ndarray], nlev: list[int], y: np.ndarray):
    """Cross-products of L = [Z_1 ... Z_m, 1] (indicator designs and the intercept) with
    itself and with y: the sufficient statistics of the variance-component model."""
    offs = np.concatenate([[0], np.cumsum(nlev)]).astype(int)
    q = int(offs[-1])
    G = np.empty((q + 1, q + 1))
    Ly = np.empty(q + 1)
    for i, (ci, li) in enumerate(zip(codes, nlev, strict=True)):
        si = slice(offs[i], offs[i + 1])
        for j in range(i, len(codes)):
            lj = nlev[j]
            blk = np.bincount(ci * lj + codes[j], minlength=li * lj).reshape(li, lj)
            sj = slice(offs[j], offs[j + 1])
            G[si, sj] = blk
            G[sj, si] = blk.T
        cnt = np.bincount(ci, minlength=li)
        G[si, q] = cnt
        G[q, si] = cnt
        Ly[si] = np.bincount(ci, weights=y, minlength=li)
    G[q, q] = y.size
    Ly[q] = y.sum()
    return G, Ly, float(y @ y), offs


def _reml_terms(theta, G, Ly, yy, n, offs, want_info=False):
    r"""REML log-likelihood of y = b0 + sum_f Z_f u_f + e, u_f ~ N(0, d_f I), e ~ N(0, s I),
    with its gradient (and the expected information) in theta = (d_1..d_m, s), from the
    cross-products only (Woodbury identity; O(q^3) with q the total number of levels).

    P = V^-1 - V^-1 X (X'V^-1X)^-1 X'V^-1 is written a I - L S L' with L = [Z 1]; then
    L'PL = G T (T = aI - SG), L'Py = a L'y - G S L'y and the traces follow from G alone.
    """
    from scipy import linalg

    m = len(offs) - 1
    q = int(offs[-1])
    nlev = np.diff(offs)
    d = np.repeat(np.asarray(theta[:m], float), nlev)
    s = float(theta[m])
    a = 1.0 / s
    sq = np.sqrt(np.maximum(d, 0.0))
    ZtZ, z1, zy = G[:q, :q], G[:q, q], Ly[:q]
    M = sq[:, None] * ZtZ * sq[None, :]
    M[np.diag_indices(q)] += s
    cf = linalg.cho_factor(M, lower=True, check_finite=False)
    R = sq[:, None] * linalg.cho_solve(cf, np.diag(sq), check_finite=False)   # D^.5 M^-1 D^.5
    logdet_v = (n - q) * math.log(s) + 2.0 * float(np.log(np.diag(cf[0])).sum())
    rz1, rzy = R @ z1, R @ zy
    xvx = a * (n - z1 @ rz1)
    if not xvx > 0:
        raise np.linalg.LinAlgError("X'V^-1X is not positive (ill-conditioned)")
    xvy = a * (Ly[q] - z1 @ rzy)
    yvy = a * (yy - zy @ rzy)
    h = 1.0 / xvx
    beta = h * xvy
    ll = -0.5 * (logdet_v + math.log(xvx) + (yvy - xvy * beta))
    S = np.zeros((q + 1, q + 1))
    S[:q, :q] = a * R
    b = np.append(-rz1, 1.0)
    S += (a * a * h) * np.outer(b, b)
    SG = S @ G
    T = -SG
    T[np.diag_indices(q + 1)] += a
    K = G @ T                                   # L'PL
    SLy = S @ Ly
    g = a * Ly - G @ SLy                        # L'Py
    tr_sg = float(np.trace(SG))
    tr_p = a * n - tr_sg
    pyy = a * a * yy - 2 * a * float(Ly @ SLy) + float(SLy @ (G @ SLy))
    grad = np.empty(m + 1)
    blocks = [slice(offs[i], offs[i + 1]) for i in range(m)]
    for i, bi in enumerate(blocks):
        grad[i] = -0.5 * (float(np.trace(K[bi, bi])) - float(g[bi] @ g[bi]))
    grad[m] = -0.5 * (tr_p - pyy)
    out = {"ll": ll, "grad": grad, "beta": beta, "beta_var": h}
    if want_info:
        info = np.empty((m + 1, m + 1))
        TGT = T.T @ K
        for i, bi in enumerate(blocks):
            for j in range(i, m):
                info[i, j] = info[j, i] = 0.5 * float(np.sum(K[bi, blocks[j]] ** 2))
            info[i, m] = info[m, i] = 0.5 * float(np.trace(TGT[bi, bi]))
        info[m, m] = 0.5 * (a * a * n - 2 * a * tr_sg + float(np.sum(SG * SG.T)))
        out["info"] = info
    return out


def _fit_reml(codes, nlev, y):
    """REML estimates of the variance components and the residual variance of ``y`` (the unit
    means): Fisher scoring (Harville 1977) on the exact REML likelihood computed from the
    sufficient statistics, projected on the bounds (components >= 0) with step halving."""
    center, scale = float(y.mean()), float(y.std())
    if not scale > 0:
        scale = 1.0
    ys = (y - center) / scale
    G, Ly, yy, offs = _gram(codes, nlev, ys)
    n, m = ys.size, len(codes)
    s_min = 1e-8

    def terms(th, info):
        try:
            t = _reml_terms(th, G, Ly, yy, n, offs, want_info=info)
        except (np.linalg.LinAlgError, ValueError, ZeroDivisionError):
            return None
        return t if np.isfinite(t["ll"]) else None

    theta = np.append(np.full(m, 0.5 / m), 0.5)
    t = terms(theta, True)
    converged, n_iter = False, 0
    while n_iter < 200:
        n_iter += 1
        g, info = t["grad"], t["info"]
        free = np.ones(m + 1, bool)
        free[:m] = ~((theta[:m] <= 0) & (g[:m] <= 0))       # held at the bound
        step = np.zeros(m + 1)
        try:
            step[free] = np.linalg.solve(info[np.ix_(free, free)], g[free])
        except np.linalg.LinAlgError:
            step[free] = np.linalg.lstsq(info[np.ix_(free, free)], g[free], rcond=None)[0]
        alpha, new_t = 1.0, None
        while alpha > 1e-10:
            new = theta + alpha * step
            new[:m] = np.maximum(new[:m], 0.0)
            new[m] = max(new[m], s_min)
            cand = terms(new, False)
            if cand is not None and cand["ll"] >= t["ll"] - 1e-12 * abs(t["ll"]):
                new_t = cand
                break
            alpha /= 2
        if new_t is None:
            converged = bool(np.max(np.abs(g[free]) * np.sqrt(np.diag(np.linalg.pinv(info))[free]))
                             < 1e-4)
            break
        gain = new_t["ll"] - t["ll"]
        moved = float(np.max(np.abs(new - theta)))
        theta = new
        t = terms(theta, True)
        if t is None:
            break
        if gain < 1e-10 * (1 + abs(new_t["ll"])) and moved < 1e-7:
            converged = True
            break
    theta[:m] = np.where(theta[:m] < 1e-12, 0.0, theta[:m])
    return _finish(theta, G, Ly, yy, n, offs, center, scale, converged,
                   f"Fisher scoring, {n_iter} iterations")


def _finish(theta, G, Ly, yy, n, offs, center, scale, converged, message):
    """Estimates in the response's units with the inverse expected information as covariance."""
    t = _reml_terms(theta, G, Ly, yy, n, offs, want_info=True)
    notes = []
    try:
        cov = np.linalg.inv(t["info"])
        if not np.all(np.isfinite(cov)):
            raise np.linalg.LinAlgError
    except np.linalg.LinAlgError:
        cov = np.linalg.pinv(t["info"])
        notes.append("the information matrix of the variance components is singular (the "
                     "components are not all identifiable); a pseudo-inverse gives the errors")
    s2 = scale * scale
    return {"vc": theta[:-1] * s2, "res": float(theta[-1] * s2), "cov": cov * s2 * s2,
            "mean": center + scale * t["beta"], "mean_se": scale * math.sqrt(t["beta_var"]),
            "converged": converged, "message": message, "notes": notes}


def _fit_statsmodels(codes, nlev, y):
    """The same REML fit with statsmodels ``MixedLM`` (one group, one variance component per
    factor via ``vc_formula``); errors from the expected information as for ``reml``."""
    import pandas as pd
    from statsmodels.regression.mixed_linear_model import MixedLM

    center, scale = float(y.mean()), float(y.std())
    if not scale > 0:
        scale = 1.0
    ys = (y - center) / scale
    data = pd.DataFrame({"y": ys, **{f"c{i}": c for i, c in enumerate(codes)}})
    vcf = {f"c{i}": f"0 + C(c{i})" for i in range(len(codes))}
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        md = MixedLM.from_formula("y ~ 1", data=data, groups=np.ones(ys.size), vc_formula=vcf)
        r = md.fit(reml=True)
    vc = dict(zip(md.exog_vc.names, np.asarray(r.vcomp, float), strict=True))
    theta = np.array([vc[f"c{i}"] for i in range(len(codes))] + [float(r.scale)])
    G, Ly, yy, offs = _gram(codes, nlev, ys)
    out = _finish(theta, G, Ly, yy, ys.size, offs, center, scale, bool(r.converged),
                  "statsmodels MixedLM")
    out["mean"] = center + scale * float(np.asarray(r.fe_params)[0])
    msgs = sorted({str(w.message).splitlines()[0] for w in caught})
    out["notes"] += [f"statsmodels: {m}" for m in msgs]
    return out


def variance_components(strokes: pd.DataFrame, factors: Sequence[str] | None = None, *,
                        response: str = "log", method: str = "reml") -> VarianceDecomposition:
    r"""Variance decomposition of ln mu over the recorded conditions (Paper E Sec 3.7).

    Model (crossed random effects, REML): for the strokes j of unit u (a recording, or a
    recording x direction when ``direction`` is a factor; in general a recording x every
    factor that varies within a recording),

    .. math::  y_{uj} = \beta_0 + \sum_f b_{f, l_f(u)} + r_u + e_{uj},\quad
               b_f \sim N(0, \sigma^2_f),\ r_u \sim N(0, \sigma^2_{rec}),\ e \sim N(0, \sigma^2_w)

    with y = ln mu (``response="log"``: a variance of 0.01 is an SD of about 10 %, the scale
    of the 10-20 % SD of Paper E Sec 3.7) or y = mu (``"linear"``). It is fitted by the
    nested-design reduction, which keeps it fast on 10^5 strokes and 10^4 recordings:

    1. the within-unit (stroke) variance is the pooled variance of y within units,
       :math:`s^2_w = \sum (y - \bar y_u)^2 / (N - U)`, with normal-theory standard error
       :math:`s^2_w \sqrt{2/(N-U)}`;
    2. the unit means :math:`\bar y_u` are fitted with one variance component per factor
       that has 2 or more levels (REML, one group, crossed components: the model of
       statsmodels ``MixedLM.from_formula(..., groups=1, vc_formula={f: "0 + C(f)"})``);
       its residual variance estimates :math:`\sigma^2_{rec} + \sigma^2_w\,\overline{1/n_u}`,
       so the between-recording component is that minus :math:`s^2_w\,\overline{1/n_u}`,
       clipped at 0 (a note says so when it is).

    ``method="reml"`` (default) maximises the exact REML likelihood of step 2 itself, from the
    cross-products of the indicator designs (Woodbury identity, O(q^3) per iteration with q the
    total number of levels, independent of the number of units); ``method="statsmodels"`` fits
    the same model with statsmodels ``MixedLM`` (same estimates, about 10^3 times slower on
    10^4 units: statsmodels works with the dense n x q design).

    Uncertainty: the standard errors are the square roots of the diagonal of the inverse
    expected (Fisher) information of the REML likelihood, :math:`I_{ij} = \tfrac12
    \mathrm{tr}(P V_i P V_j)` (Harville 1977), evaluated at the estimates; for the
    between-recording component var = var(residual) + :math:`\overline{1/n}^2` var(s^2_w), the
    within-unit sum of squares being independent of the unit means. The expected information
    was chosen over the Hessian statsmodels reports (``bse_re``) because that profiles the
    residual variance out (no error for it, hence none for the between-recording component)
    and is not positive definite when a component sits at 0, which is exactly the case of a
    factor without effect; a parametric bootstrap would cost a refit per replicate. The errors
    are asymptotic: with few levels (8 subjects) a variance's sampling distribution is skewed
    and the error is a rough guide (about :math:`\sigma^2_f \sqrt{2/(L_f - 1)}`). Errors of
    the shares follow by the delta method.

    Handling of the data: strokes with NaN mu (or mu <= 0 for the log) are dropped; a factor
    value of None/NaN/"" (and direction "unknown") is missing, and strokes missing a used
    factor are left out (complete cases, with a note). A factor is dropped, with the reason,
    when it is all missing, has one level, has a level per unit (aliased with the
    between-recording component) or has levels one-to-one with an earlier factor (aliased:
    only their sum is identified; it is kept in the earlier one). Nesting (each level of one
    factor with one level of another, e.g. each subject used exactly one digit) is noted in
    ``confounded``; only pairwise aliasing is checked. With no factor left only the recording
    and stroke components remain; with a single unit the between-recording component is NaN.

    Parameters
    ----------
    strokes : pandas.DataFrame
        One row per stroke: ``recording``, ``friction_coefficient`` [-] and the factor columns.
    factors : sequence of str, optional
        Categorical factors to analyse, of ``subject``, ``digit``, ``sample``, ``skin``,
        ``orientation`` [rad], ``load`` [N], ``day``, ``direction`` (and ``texture``,
        ``speed``); default all of the first eight.
    response : {"log", "linear"}
        Decompose ln mu (default; variances [-] of ln mu) or mu itself.
    method : {"reml", "statsmodels"}
        REML on the sufficient statistics (fast) or statsmodels ``MixedLM`` (cross-check).

    Returns
    -------
    VarianceDecomposition

    Raises
    ------
    InputError
        An empty frame, no finite mu, a missing ``recording``/``friction_coefficient``
        column, an unknown factor, or an unknown ``response`` or ``method``.
    """
    import pandas as pd

    frame = check_frame(strokes, name="variance_components")
    if response not in ("log", "linear"):
        raise InputError(f"variance_components: response must be 'log' or 'linear' (got {response!r})")
    if method not in ("reml", "statsmodels"):
        raise InputError(f"variance_components: method must be 'reml' or 'statsmodels' (got {method!r})")
    requested = _resolve_factors(frame, factors)
    notes: list[str] = []
    mu = _finite_mu(frame)
    ok = np.isfinite(mu) & frame["recording"].notna().to_numpy()
    n_nan = int((~np.isfinite(mu)).sum())
    if n_nan:
        notes.append(f"{n_nan} stroke(s) with NaN friction coefficient dropped")
    n_norec = int(frame["recording"].isna().sum())
    if n_norec:
        notes.append(f"{n_norec} stroke(s) without a recording id dropped")
    if response == "log":
        nonpos = ok & ~(mu > 0)
        if nonpos.any():
            notes.append(f"{int(nonpos.sum())} stroke(s) with mu <= 0 dropped (no logarithm)")
        ok &= mu > 0
    if not ok.any():
        raise InputError("variance_components: no stroke with a usable friction coefficient")
    sub = frame.loc[ok]
    y = np.log(mu[ok]) if response == "log" else mu[ok]
    rec = pd.factorize(sub["recording"])[0]

    codes: dict[str, np.ndarray] = {}
    labels: dict[str, list[str]] = {}
    dropped: dict[str, str] = {}
    levels: dict[str, int] = {}
    for f in requested:
        if f not in sub.columns:
            dropped[f] = "not recorded (no such column)"
            levels[f] = 0
            continue
        codes[f], labels[f] = _factor_codes(sub[f], f)
    active = [f for f in requested if f in codes]
    for f in list(active):
        present = np.unique(codes[f][codes[f] >= 0])
        levels[f] = int(present.size)
        if present.size == 0:
            dropped[f] = "all missing"
        elif present.size == 1:
            dropped[f] = f"one level only ({labels[f][present[0]]})"
        if present.size < 2:
            active.remove(f)
    mask = np.ones(y.size, bool)
    while active:
        mask = np.logical_and.reduce([codes[f] >= 0 for f in active])
        if not mask.any():
            worst = max(active, key=lambda f: int((codes[f] < 0).sum()))
            dropped[worst] = "missing on too many strokes to be analysed with the other factors"
            active.remove(worst)
            continue
        few = [f for f in active if np.unique(codes[f][mask]).size < 2]
        if not few:
            break
        for f in few:
            dropped[f] = "one level only among the strokes with all factors recorded"
            active.remove(f)
    if not active:
        mask = np.ones(y.size, bool)
    if not mask.all():
        notes.append(f"{int((~mask).sum())} stroke(s) left out: a value of "
                     f"{', '.join(f for f in active if (codes[f] < 0).any())} is missing")
    y, rec = y[mask], rec[mask]
    codes = {f: codes[f][mask] for f in active}

    # units: recording x every factor that varies within a recording
    n_rec = int(np.unique(rec).size)
    within = [f for f in active
              if np.unique(rec * (int(codes[f].max()) + 1) + codes[f]).size > n_rec]
    unit_cols = ["recording"] + within
    if within:
        notes.append(f"{', '.join(within)} varies within recordings: a unit is a recording x "
                     f"{' x '.join(within)}; the 'recording' component includes their interaction")
    key = pd.DataFrame({"r": rec, **{f: codes[f] for f in within}})
    unit = key.groupby(list(key.columns), sort=False).ngroup().to_numpy() if within else \
        pd.factorize(rec)[0]
    n_units = int(unit.max()) + 1
    n_u = np.bincount(unit, minlength=n_units).astype(float)
    ybar = np.bincount(unit, weights=y, minlength=n_units) / n_u
    ss_w = float(np.sum((y - ybar[unit]) ** 2))
    df_w = int(y.size - n_units)
    inv_n = float(np.mean(1.0 / n_u))
    first = np.unique(unit, return_index=True)[1]
    ucodes = {f: np.unique(codes[f][first], return_inverse=True)[1].astype(np.int64) for f in active}

    confounded: list[str] = []
    for f in list(active):
        lf = int(ucodes[f].max()) + 1
        if lf == n_units and n_units > 1:
            dropped[f] = ("a level per unit: aliased with the between-recording component "
                          "(included in 'recording')")
            confounded.append(f"{f} has a level per recording: its component is in 'recording'")
            active.remove(f)
        elif lf < 2:
            dropped[f] = "one level only among the strokes with all factors recorded"
            active.remove(f)
    for fa in list(active):
        if fa not in active:
            continue
        for fb in active[active.index(fa) + 1:]:
            la, lb = int(ucodes[fa].max()) + 1, int(ucodes[fb].max()) + 1
            combos = np.unique(ucodes[fa] * lb + ucodes[fb]).size
            if combos == la == lb:
                dropped[fb] = f"aliased with {fa} (levels one-to-one): its component is in {fa}'s"
                confounded.append(f"{fa} and {fb} are aliased (one-to-one levels): the {fa} "
                                  "component is their sum")
                active.remove(fb)
            elif combos == la:
                confounded.append(f"{fa} is nested in {fb} (each level of {fa} occurs with one "
                                  f"level of {fb}): {fb} is estimated from {lb} groups of {fa} levels")
            elif combos == lb:
                confounded.append(f"{fb} is nested in {fa} (each level of {fb} occurs with one "
                                  f"level of {fa}): {fa} is estimated from {la} groups of {fb} levels")

    # within-unit variance
    if df_w > 0:
        s2_w = ss_w / df_w
        var_w = 2.0 * s2_w * s2_w / df_w
    else:
        s2_w, var_w = math.nan, math.nan
        notes.append("no unit has two strokes: the stroke-to-stroke variance is not identified "
                     "and is included in 'recording'")

    m = len(active)
    converged = True
    if n_units < 2:
        notes.append("a single unit (recording): the between-recording variation is not estimable")
        fit = {"vc": np.zeros(0), "res": math.nan, "cov": np.full((1, 1), math.nan),
               "mean": float(ybar[0]), "mean_se": math.nan, "notes": []}
        used_method = "single unit"
    elif m == 0:
        res = float(np.var(ybar, ddof=1))
        fit = {"vc": np.zeros(0), "res": res, "cov": np.array([[2 * res * res / (n_units - 1)]]),
               "mean": float(ybar.mean()), "mean_se": math.sqrt(res / n_units), "notes": []}
        used_method = "moments (no factor: the variance of the unit means)"
    else:
        nlev = [int(ucodes[f].max()) + 1 for f in active]
        clist = [ucodes[f] for f in active]
        fit = (_fit_reml(clist, nlev, ybar) if method == "reml"
               else _fit_statsmodels(clist, nlev, ybar))
        converged = bool(fit["converged"])
        if not converged:
            notes.append(f"the REML fit did not report convergence ({fit['message']})")
        used_method = ("REML on unit means (sufficient statistics)" if method == "reml"
                       else "REML on unit means (statsmodels MixedLM)")
    notes += fit["notes"]

    # components and their covariance: theta = (vc_1..vc_m, residual, s2_w)
    res = fit["res"]
    c = inv_n if np.isfinite(s2_w) else 0.0
    between = res - c * (s2_w if np.isfinite(s2_w) else 0.0)
    if np.isfinite(between) and between < 0:
        notes.append(f"the between-recording variance came out negative ({between:.3g}: the "
                     "residual of the unit means is below the within part s2_w mean(1/n)); "
                     "clipped at 0")
        between = 0.0
    names = list(active) + ["recording", "stroke"]
    values = np.array(list(fit["vc"]) + [between, s2_w], dtype=float)
    cov_t = np.zeros((m + 2, m + 2))
    cov_t[:m + 1, :m + 1] = fit["cov"]
    cov_t[m + 1, m + 1] = var_w if np.isfinite(var_w) else 0.0
    A = np.eye(m + 2)
    A[m, m + 1] = -c
    cov_v = A @ cov_t @ A.T
    se = np.sqrt(np.clip(np.diag(cov_v), 0.0, None))
    se[~np.isfinite(values)] = math.nan
    if not np.isfinite(var_w):
        se[m + 1] = math.nan
    finite = np.isfinite(values)
    total = float(values[finite].sum())
    shares = np.full(values.size, math.nan)
    share_se = np.full(values.size, math.nan)
    if total > 0:
        shares[finite] = values[finite] / total
        idx = np.flatnonzero(finite)
        J = (np.eye(idx.size) - shares[idx][:, None]) / total        # d share_i / d v_j
        cs = np.nan_to_num(cov_v[np.ix_(idx, idx)])
        share_se[idx] = np.sqrt(np.clip(np.diag(J @ cs @ J.T), 0.0, None))
    elif finite.any():
        shares[finite] = 0.0
        notes.append("the response does not vary: every share is 0")
    unit_txt = "(ln mu)^2 [-]" if response == "log" else "mu^2 [-]"
    return VarianceDecomposition(
        response=response, components=tuple(names),
        variances=dict(zip(names, map(float, values), strict=True)),
        standard_errors=dict(zip(names, map(float, se), strict=True)),
        standard_deviations={k: (math.sqrt(v) if v >= 0 else math.nan) if np.isfinite(v)
                             else math.nan for k, v in zip(names, values, strict=True)},
        shares=dict(zip(names, map(float, shares), strict=True)),
        share_standard_errors=dict(zip(names, map(float, share_se), strict=True)),
        total_variance=total, mean=float(fit["mean"]), mean_se=float(fit["mean_se"]),
        levels={f: levels[f] for f in requested},
        dropped={f: dropped[f] for f in requested if f in dropped},
        confounded=tuple(confounded), notes=tuple(notes),
        unit=tuple(unit_cols), n_strokes=int(y.size), n_units=n_units, n_recordings=n_rec,
        within_df=df_w, mean_inverse_strokes=inv_n, unit_residual_variance=float(res),
        method=used_method, converged=converged,
        units={"variances": unit_txt, "standard_errors": unit_txt, "total_variance": unit_txt,
               "unit_residual_variance": unit_txt,
               "standard_deviations": "ln mu [-] (about the relative SD)" if response == "log"
               else "mu [-]",
               "shares": "fraction of total_variance [-]",
               "mean": "ln mu [-]" if response == "log" else "mu [-]",
               "mean_inverse_strokes": "1/strokes [-]"})


# -- repeats ---------------------------------------------------------------------------------------

@dataclass(frozen=True)
class RepeatTrendFit:
    """mu of the recordings against the repeat number (Paper E Sec 3.6, Fig 10):
    mu = plateau + amplitude exp(-(k-1)/decay_repeats), with standard errors from the fit."""

    model: str                      # "exponential", "linear" or "none" (see reason)
    plateau: float                  # mu_inf [-]
    plateau_se: float
    amplitude: float                # A [-] (mu at k = 1 minus the plateau)
    amplitude_se: float
    decay_repeats: float            # k0 [repeats]
    decay_repeats_se: float
    initial: float                  # fitted mu at k = 1 [-]
    slope: float                    # linear trend [mu per repeat]
    slope_se: float
    levels_off: bool | None         # whether mu reaches its plateau within the repeats measured
    levels_off_at: float | None     # repeat from which the remaining decrease < settle_fraction
    levels_off_at_se: float
    levels_off_at_data: int | None  # first repeat whose mean stays within tolerance of plateau
    tolerance: float
    settle_fraction: float
    n_recordings: int
    n_strokes: int
    repeats: tuple[int, ...]        # the distinct repeat numbers
    repeat_means: tuple[float, ...]   # mean over the recordings of each repeat [-]
    repeat_counts: tuple[int, ...]    # recordings per repeat
    reason: str | None
    notes: tuple[str, ...] = ()
    units: dict[str, str] = field(default_factory=dict)

    def to_json(self) -> dict:
        """The fit as standard-JSON values (None for NaN/inf)."""
        return _json_value(self)


def repeat_trend_by_repeat(strokes: pd.DataFrame, *, tolerance: float = 0.05,
                           settle_fraction: float = 0.05) -> RepeatTrendFit:
    r"""Fit the decrease of mu with the number of repeats and where it levels off (Paper E
    Sec 3.6, Fig 10: mu decreases with the repeats and is constant after about 20).

    Each recording (each recording x repeat, if the repeat changes within one) gives the mean
    mu of its strokes; :func:`tactile_friction.measurement.stats.repeat_trend` fits
    :math:`\mu = \mu_\infty + A e^{-(k-1)/k_0}` to these means against their repeat k (least
    squares, several recordings per repeat allowed) with standard errors from the fit
    covariance. mu levels off at :math:`k^* = 1 + k_0 \ln(1/f)` (f = ``settle_fraction``: the
    remaining decrease is a fraction f of A; 3.0 decay constants for f = 5 %), with standard
    error :math:`\ln(1/f)\,\sigma_{k_0}`; ``levels_off`` is True when :math:`k^*` lies within the
    repeats measured. An amplitude within 2 standard errors of 0 (or a linear slope within 2
    of 0) means no resolved trend: constant from the first repeat. A resolved linear trend
    (the exponential not resolved) has not levelled off. ``levels_off_at_data`` is the rule of
    :func:`repeat_trend` on the means of each repeat (within ``tolerance`` of the plateau).
    All recordings are pooled: pass one subject and sample for a trend free of their effects.

    Parameters
    ----------
    strokes : pandas.DataFrame
        One row per stroke with ``recording``, ``friction_coefficient`` [-] and ``repeat``.
    tolerance : float
        Relative band around the plateau for ``levels_off_at_data``.
    settle_fraction : float
        Fraction of the amplitude left at the repeat where mu is said to level off.

    Returns
    -------
    RepeatTrendFit
        With ``model="none"`` and a ``reason`` when fewer than 3 distinct repeats are recorded.
    """
    import pandas as pd
    from scipy import stats

    from ..measurement.stats import repeat_trend

    frame = check_frame(strokes, name="repeat_trend_by_repeat")
    if not 0 < settle_fraction < 1:
        raise InputError(f"repeat_trend_by_repeat: settle_fraction must be in (0, 1) (got {settle_fraction})")
    units = {"plateau": "mu [-]", "amplitude": "mu [-]", "initial": "mu [-]",
             "decay_repeats": "repeats", "slope": "mu per repeat [1/repeat]",
             "levels_off_at": "repeat number", "repeat_means": "mu [-]"}
    nan = math.nan
    if "repeat" in frame.columns:
        tab = recording_means(frame, by_repeat=True)
    else:
        tab = pd.DataFrame({"repeat": [], "mu": [], "strokes": []})
    per = tab.groupby("repeat")["mu"].agg(["mean", "size"]) if len(tab) else None
    reps = tuple(int(round(k)) for k in per.index) if per is not None else ()
    base = dict(tolerance=tolerance, settle_fraction=settle_fraction, n_recordings=int(len(tab)),
                n_strokes=int(tab["strokes"].sum()) if len(tab) else 0, repeats=reps,
                repeat_means=tuple(map(float, per["mean"])) if per is not None else (),
                repeat_counts=tuple(map(int, per["size"])) if per is not None else (), units=units)
    if len(reps) < 3:
        return RepeatTrendFit("none", nan, nan, nan, nan, nan, nan, nan, nan, nan, None, None, nan,
                              None, reason=f"fewer than 3 distinct repeats recorded ({len(reps)})",
                              **base)
    x, yv = tab["repeat"].to_numpy(float), tab["mu"].to_numpy(float)
    tr = repeat_trend(yv, tolerance=tolerance, repeats=x)
    lin = stats.linregress(x, yv)
    slope_se = float(lin.stderr)
    notes = []
    kmin, kmax = float(min(reps)), float(max(reps))
    ln = math.log(1.0 / settle_fraction)
    if tr.model == "exponential" and not (abs(tr.amplitude) <= 2 * tr.amplitude_se):
        at = 1.0 + tr.decay_repeats * ln
        at_se = ln * tr.decay_repeats_se
        levels = at <= kmax
        if not levels:
            notes.append(f"mu has not levelled off within the repeats measured (k <= {kmax:g}); "
                         f"the fit puts it at k = {at:.1f}")
        if not np.isfinite(tr.amplitude_se):
            notes.append("the fit covariance could not be estimated (as many repeats as parameters)")
    elif tr.model == "exponential" or abs(tr.slope) <= 2 * slope_se:
        at, at_se, levels = kmin, nan, True
        notes.append("no resolved trend over the repeats (amplitude or slope within 2 standard "
                     "errors of 0): mu is constant from the first repeat")
    else:
        at, at_se, levels = None, nan, False
        notes.append("the exponential approach was not resolved and mu changes linearly "
                     f"({tr.slope:.3g} +- {slope_se:.2g} per repeat): no plateau")
    return RepeatTrendFit(tr.model, tr.plateau, tr.plateau_se, tr.amplitude, tr.amplitude_se,
                          tr.decay_repeats, tr.decay_repeats_se, tr.initial, tr.slope, slope_se,
                          levels, at, at_se, tr.levels_off_at, reason=None, notes=tuple(notes),
                          **base)


# -- hydration -------------------------------------------------------------------------------------

@dataclass(frozen=True)
class HydrationStats:
    """Correlation of mu with the hydration reading over a set of recordings (Paper E Sec 3.7)."""

    n_recordings: int
    pearson_r: float
    pearson_p: float
    pearson_ci_low: float            # 95 % confidence interval of r (Fisher z)
    pearson_ci_high: float
    spearman_rho: float
    spearman_p: float
    slope: float                     # d mu / d hydration [1/AU]
    slope_se: float
    intercept: float                 # mu at 0 AU [-]
    intercept_se: float
    hydration_min: float             # [AU]
    hydration_max: float
    hydration_mean: float
    mu_mean: float                   # [-]
    reason: str | None               # why the statistics are NaN, else None

    def to_json(self) -> dict:
        """The statistics as standard-JSON values (None for NaN/inf)."""
        return _json_value(self)


@dataclass(frozen=True)
class HydrationCorrelation:
    """mu against the Corneometer reading, overall and within each skin state (Paper E 3.1, 3.7)."""

    overall: HydrationStats
    by_skin: dict[str, HydrationStats]
    n_recordings: int                       # recordings with a finite mu
    n_without_reading: int                  # of them, without a hydration reading
    notes: tuple[str, ...] = ()
    units: dict[str, str] = field(default_factory=dict)

    def to_json(self) -> dict:
        """The correlation as standard-JSON values (None for NaN/inf)."""
        return _json_value(self)


def _hydration_stats(h: np.ndarray, mu: np.ndarray) -> HydrationStats:
    from scipy import stats

    ok = np.isfinite(h) & np.isfinite(mu)
    h, mu = h[ok], mu[ok]
    n = int(h.size)
    nan = math.nan
    desc = (float(h.min()) if n else nan, float(h.max()) if n else nan,
            float(h.mean()) if n else nan, float(mu.mean()) if n else nan)

    def empty(reason):
        return HydrationStats(n, nan, nan, nan, nan, nan, nan, nan, nan, nan, nan, *desc, reason)

    if n < 3:
        return empty(f"fewer than 3 recordings with a hydration reading ({n})")
    if np.ptp(h) == 0:
        return empty(f"the hydration readings do not vary (all {h[0]:g} AU)")
    if np.ptp(mu) == 0:
        return empty("the friction coefficient does not vary")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        r, p = stats.pearsonr(h, mu)
        rho, p_s = stats.spearmanr(h, mu)
    r = float(r)
    if n > 3:
        z = math.atanh(min(max(r, -1 + 1e-15), 1 - 1e-15))
        half = _Z975 / math.sqrt(n - 3)
        lo, hi = math.tanh(z - half), math.tanh(z + half)
    else:
        lo, hi = -1.0, 1.0
    lr = stats.linregress(h, mu)
    return HydrationStats(n, r, float(p), lo, hi, float(rho), float(p_s), float(lr.slope),
                          float(lr.stderr), float(lr.intercept), float(lr.intercept_stderr),
                          *desc, None)


def hydration_correlation(strokes: pd.DataFrame) -> HydrationCorrelation:
    r"""Correlation of mu with the hydration reading, on recording means (Paper E Sec 3.1, 3.7).

    Each recording gives the mean mu of its strokes (NaN mu dropped) and the mean of its
    hydration readings [AU]. Over the recordings with a reading: Pearson r with its p-value and
    95 % confidence interval (Fisher z: :math:`\tanh(\mathrm{atanh}\,r \pm 1.96/\sqrt{n-3})`),
    Spearman rho with its p-value, and the least-squares slope d mu / d AU with its standard
    error (``scipy.stats.linregress``); overall and within each skin state present (Paper E
    Sec 3.7 finds no correlation within normal skin, 34-49 AU, while damp skin, 77-108 AU,
    has a much higher mu, Sec 3.1 - so the overall correlation mostly reflects the skin
    state). The statistics are NaN with a ``reason`` when fewer than 3 recordings have a
    reading, or the readings (or mu) do not vary.

    Parameters
    ----------
    strokes : pandas.DataFrame
        One row per stroke: ``recording``, ``friction_coefficient`` [-], ``hydration`` [AU]
        and optionally ``skin``.

    Returns
    -------
    HydrationCorrelation
    """
    frame = check_frame(strokes, name="hydration_correlation")
    tab = recording_means(frame)
    notes = []
    if "hydration" not in frame.columns:
        notes.append("the strokes have no hydration column")
    h, mu = tab["hydration"].to_numpy(float), tab["mu"].to_numpy(float)
    overall = _hydration_stats(h, mu)
    by_skin = {}
    skins = tab["skin"]
    for s in sorted(skins.dropna().unique()):     # one fit per skin state
        sel = (skins == s).to_numpy(dtype=bool, na_value=False)
        by_skin[str(s)] = _hydration_stats(h[sel], mu[sel])
    n_without = int((~np.isfinite(h)).sum())
    if n_without:
        notes.append(f"{n_without} recording(s) without a hydration reading left out")
    units = {"slope": "mu per AU [1/AU]", "slope_se": "[1/AU]", "intercept": "mu [-]",
             "hydration_min": "AU", "hydration_max": "AU", "hydration_mean": "AU",
             "mu_mean": "mu [-]", "pearson_r": "[-]", "spearman_rho": "[-]"}
    return HydrationCorrelation(overall, by_skin, int(len(tab)), n_without, tuple(notes), units)
