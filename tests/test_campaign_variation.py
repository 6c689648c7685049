"""Sources of variation of a campaign (Paper E Sec 3.1-3.7) recovered from synthetic strokes
generated with known effects."""

import json
import math
import time

import numpy as np
import pandas as pd
import pytest

from tactile_friction.campaign import variation as V
from tactile_friction.campaign.plots import (
    plot_hydration,
    plot_repeat_trend,
    plot_variance_shares,
)
from tactile_friction.campaign.variation import (
    hydration_correlation,
    repeat_trend_by_repeat,
    variance_components,
)
from tactile_friction.measurement.stats import repeat_trend
from tactile_friction.units import InputError

PNG = b"\x89PNG\r\n\x1a\n"


def exact_sd(rng, n, sd):
    """n effects with a sample SD (ddof 1) of exactly ``sd``: the data hold a known variance."""
    e = rng.normal(size=n)
    if n < 2:
        return np.zeros(n)
    e = (e - e.mean()) / e.std(ddof=1)
    return sd * e


def campaign(seed=0, n_subjects=8, recordings_per_subject=60, strokes=10, sd_subject=0.15,
             sd_recording=0.08, sd_stroke=0.10, mu0=0.4):
    """ln mu = ln mu0 + subject + recording + stroke; ``sample`` (5 levels) and ``direction``
    have no effect, ``digit`` has one level."""
    rng = np.random.default_rng(seed)
    n_rec = n_subjects * recordings_per_subject
    subject = np.repeat(np.arange(n_subjects), recordings_per_subject)
    sample = rng.integers(0, 5, n_rec)
    rec_mean = math.log(mu0) + exact_sd(rng, n_subjects, sd_subject)[subject] + rng.normal(
        0, sd_recording, n_rec)
    rec = np.repeat(np.arange(n_rec), strokes)
    n = rec.size
    y = rec_mean[rec] + rng.normal(0, sd_stroke, n)
    return pd.DataFrame({
        "recording": rec + 100, "friction_coefficient": np.exp(y),
        "direction": np.where(np.arange(n) % 2, "towards", "away"),
        "subject": np.array([f"S{i}" for i in range(n_subjects)])[subject[rec]],
        "digit": "index", "sample": np.array(list("ABCDE"))[sample[rec]],
        "skin": None, "hydration": np.nan, "orientation": math.radians(30), "load": 1.0,
        "repeat": 1, "day": "2024-03-01"})


@pytest.fixture(scope="module")
def known():
    return campaign()


@pytest.fixture(scope="module")
def decomposition(known):
    return variance_components(known)


# -- variance components ---------------------------------------------------------------------------

def test_known_variances_are_recovered_within_their_errors(decomposition):
    d = decomposition
    assert d.components == ("subject", "sample", "direction", "recording", "stroke")
    assert d.unit == ("recording", "direction")
    assert d.n_strokes == 4800 and d.n_recordings == 480 and d.n_units == 960
    for name, sd in (("subject", 0.15), ("recording", 0.08), ("stroke", 0.10)):
        v, se = d.variances[name], d.standard_errors[name]
        assert 0 < se < v
        assert abs(v - sd ** 2) < 3 * se, (name, v, sd ** 2, se)
    # the factors without effect: a share near 0, consistent with 0
    for name in ("sample", "direction"):
        assert d.shares[name] < 0.02
        assert d.variances[name] < 3 * d.standard_errors[name] + 1e-12
    assert sum(d.shares.values()) == pytest.approx(1.0)
    assert d.total_variance == pytest.approx(sum(d.variances.values()))
    assert d.mean == pytest.approx(math.log(0.4), abs=3 * d.mean_se + 0.01)
    assert d.levels["subject"] == 8 and d.levels["digit"] == 1
    assert "one level" in d.dropped["digit"] and d.dropped["skin"] == "all missing"
    assert d.converged


def test_log_variance_is_the_relative_spread_of_paper_e(decomposition):
    # Paper E Sec 3.7: an SD of 10-20 %; ln mu with a stroke SD of 0.10 is a 10 % spread
    assert decomposition.standard_deviations["stroke"] == pytest.approx(0.10, abs=0.005)
    lin = variance_components(campaign(), response="linear")
    rel = math.sqrt(lin.variances["stroke"]) / 0.4
    assert rel == pytest.approx(0.10, rel=0.15)
    assert lin.units["variances"] == "mu^2 [-]"


def test_the_fast_reml_agrees_with_statsmodels_mixedlm():
    frame = campaign(seed=4, n_subjects=6, recordings_per_subject=25, strokes=4)
    frame = frame.drop(columns="direction")
    fast = variance_components(frame, ["subject", "sample"])
    slow = variance_components(frame, ["subject", "sample"], method="statsmodels")
    assert "statsmodels" in slow.method
    for k in fast.components:
        assert fast.variances[k] == pytest.approx(slow.variances[k], rel=2e-3, abs=1e-6), k
        assert fast.standard_errors[k] == pytest.approx(slow.standard_errors[k], rel=2e-2, abs=1e-6)
    assert fast.mean == pytest.approx(slow.mean, abs=1e-4)


def test_reml_terms_match_the_dense_formulas():
    rng = np.random.default_rng(2)
    n, nlev = 80, [4, 3]
    codes = [rng.integers(0, L, n) for L in nlev]
    y = rng.normal(size=n) + rng.normal(0, 1, 4)[codes[0]]
    G, Ly, yy, offs = V._gram(codes, nlev, y)
    theta = np.array([0.7, 0.2, 0.9])
    t = V._reml_terms(theta, G, Ly, yy, n, offs, want_info=True)
    Z = [np.eye(L)[c] for L, c in zip(nlev, codes, strict=True)]
    Vs = [z @ z.T for z in Z] + [np.eye(n)]
    Vm = sum(th * v for th, v in zip(theta, Vs, strict=True))
    Vi = np.linalg.inv(Vm)
    one = np.ones((n, 1))
    xvx = (one.T @ Vi @ one).item()
    P = Vi - Vi @ one @ one.T @ Vi / xvx
    ll = -0.5 * (np.linalg.slogdet(Vm)[1] + math.log(xvx) + y @ P @ y)
    assert t["ll"] == pytest.approx(ll, rel=1e-10)
    grad = [-0.5 * (np.trace(P @ v) - y @ P @ v @ P @ y) for v in Vs]
    np.testing.assert_allclose(t["grad"], grad, rtol=1e-8)
    info = [[0.5 * np.trace(P @ a @ P @ b) for b in Vs] for a in Vs]
    np.testing.assert_allclose(t["info"], info, rtol=1e-8)


def test_nan_mu_is_dropped_and_noted(known):
    frame = known.copy()
    frame.loc[frame.index[::7], "friction_coefficient"] = np.nan
    d = variance_components(frame)
    assert d.n_strokes == int(frame["friction_coefficient"].notna().sum())
    assert any("NaN friction coefficient" in note for note in d.notes)
    ref = variance_components(frame.dropna(subset=["friction_coefficient"]))
    assert d.variances == pytest.approx(ref.variances)


def test_single_recording_gives_only_the_stroke_component(known):
    one = known[known["recording"] == 100].drop(columns="direction")
    d = variance_components(one)
    assert d.components == ("recording", "stroke")
    assert math.isnan(d.variances["recording"]) and math.isnan(d.shares["recording"])
    y = np.log(one["friction_coefficient"])
    assert d.variances["stroke"] == pytest.approx(np.var(y, ddof=1))
    assert d.shares["stroke"] == 1.0
    assert any("single unit" in note for note in d.notes)
    assert json.dumps(d.to_json(), allow_nan=False)
    assert plot_variance_shares(d).startswith(PNG)


def test_single_recording_with_both_directions(known):
    d = variance_components(known[known["recording"] == 100])
    assert d.n_units == 2 and "direction" in d.dropped
    assert math.isfinite(d.variances["recording"])
    assert sum(v for v in d.shares.values() if math.isfinite(v)) == pytest.approx(1.0)


def test_no_factor_with_two_levels():
    frame = campaign(n_subjects=1, recordings_per_subject=40).drop(columns="direction")
    d = variance_components(frame.assign(sample="A"))
    assert d.components == ("recording", "stroke")
    assert "one level" in d.dropped["subject"]
    assert d.variances["recording"] == pytest.approx(0.08 ** 2, abs=3 * d.standard_errors["recording"])
    assert sum(d.shares.values()) == pytest.approx(1.0)


def test_unknown_factor_and_bad_input_raise(known):
    with pytest.raises(InputError, match="unknown factor 'finger'"):
        variance_components(known, ["finger"])
    with pytest.raises(InputError, match="hydration_correlation"):
        variance_components(known, ["hydration"])
    with pytest.raises(InputError, match="empty"):
        variance_components(known.iloc[:0])
    with pytest.raises(InputError, match="usable friction"):
        variance_components(known.assign(friction_coefficient=np.nan))
    with pytest.raises(InputError, match="response"):
        variance_components(known, response="sqrt")
    with pytest.raises(InputError, match="no column recording"):
        variance_components(known.drop(columns="recording"))


def test_missing_factor_values_and_columns(known):
    frame = known.copy()
    frame.loc[frame["recording"] < 130, "sample"] = None
    d = variance_components(frame, ["subject", "sample", "speed"])
    assert d.dropped["speed"].startswith("not recorded")
    assert d.n_strokes == len(frame) - 300
    assert any("left out" in note and "sample" in note for note in d.notes)
    assert d.unit == ("recording",)


def test_aliased_and_nested_factors_are_reported():
    frame = campaign(seed=1, n_subjects=8, recordings_per_subject=20, strokes=4)
    subject = frame["subject"].str[1:].astype(int)
    frame["digit"] = np.array(["index", "middle"])[subject % 2]     # each subject one digit
    frame["day"] = "d" + subject.astype(str)                          # one day per subject
    d = variance_components(frame, ["subject", "digit", "day"])
    assert "aliased with subject" in d.dropped["day"]
    assert any("subject is nested in digit" in c for c in d.confounded)
    assert "digit" in d.components
    assert sum(d.shares.values()) == pytest.approx(1.0)


def test_a_factor_with_a_level_per_recording_is_aliased_with_recording(known):
    frame = known.assign(day=known["recording"].astype(str))
    d = variance_components(frame, ["subject", "day"])
    assert "between-recording" in d.dropped["day"]


def test_json_is_standard():
    frame = campaign(n_subjects=1, recordings_per_subject=1).drop(columns="direction")
    d = variance_components(frame)
    out = d.to_json()
    text = json.dumps(out, allow_nan=False)
    assert out["variances"]["recording"] is None and "(ln mu)^2" in text


def test_speed_on_a_large_campaign():
    rng = np.random.default_rng(5)
    n_rec, per = 10_000, 10
    rec = np.repeat(np.arange(n_rec), per)
    lv = {"subject": 20, "digit": 3, "sample": 40, "skin": 2, "orientation": 3, "load": 2, "day": 60}
    codes = {f: rng.integers(0, L, n_rec) for f, L in lv.items()}
    y = sum(rng.normal(0, 0.1, L)[codes[f]] for f, L in lv.items()) + rng.normal(0, 0.05, n_rec)
    n = rec.size
    frame = pd.DataFrame({"recording": rec,
                          "friction_coefficient": np.exp(-1 + y[rec] + rng.normal(0, 0.1, n)),
                          "direction": np.where(np.arange(n) % 2, "towards", "away"),
                          **{f: codes[f][rec].astype(str) for f in ("subject", "digit", "sample",
                                                                    "skin", "day")},
                          "orientation": np.radians([20.0, 30, 40])[codes["orientation"][rec]],
                          "load": np.array([1.0, 2.0])[codes["load"][rec]]})
    t0 = time.perf_counter()
    d = variance_components(frame)
    elapsed = time.perf_counter() - t0
    print(f"variance_components on {n} strokes, {n_rec} recordings: {elapsed:.2f} s")
    assert d.n_strokes == n and d.n_units == 2 * n_rec and d.converged
    assert len(d.components) == 10
    assert d.variances["stroke"] == pytest.approx(0.01, rel=0.02)


# -- repeats ---------------------------------------------------------------------------------------

def repeats_frame(seed=3, repeats=30, per_repeat=4, strokes=8, sd_recording=0.01, sd_stroke=0.02):
    rng = np.random.default_rng(seed)
    k = np.repeat(np.arange(1, repeats + 1), per_repeat)
    mu = 0.35 + 0.1 * np.exp(-(k - 1) / 6.0) + rng.normal(0, sd_recording, k.size)
    rec = np.repeat(np.arange(k.size), strokes)
    return pd.DataFrame({"recording": rec, "repeat": k[rec], "direction": "towards",
                         "friction_coefficient": mu[rec] + rng.normal(0, sd_stroke, rec.size)})


def test_repeat_trend_of_fig_10_is_recovered():
    frame = repeats_frame()
    fit = repeat_trend_by_repeat(frame)
    assert fit.model == "exponential" and fit.reason is None
    for value, true, se in ((fit.plateau, 0.35, fit.plateau_se), (fit.amplitude, 0.1, fit.amplitude_se),
                            (fit.decay_repeats, 6.0, fit.decay_repeats_se)):
        assert 0 < se < abs(true)
        assert abs(value - true) < 3 * se, (value, true, se)
    # 95 % of the decrease is over after 3 decay constants: k = 1 + 6 ln 20 = 19
    assert fit.levels_off
    assert 15 <= fit.levels_off_at <= 24
    assert abs(fit.levels_off_at - (1 + 6 * math.log(20))) < 3 * fit.levels_off_at_se
    assert fit.repeats == tuple(range(1, 31)) and fit.repeat_counts == (4,) * 30
    assert fit.n_recordings == 120
    assert json.dumps(fit.to_json(), allow_nan=False)
    assert plot_repeat_trend(frame, fit).startswith(PNG)


def test_repeat_trend_without_a_trend_and_without_repeats():
    rng = np.random.default_rng(8)
    flat = pd.DataFrame({"recording": np.arange(60), "repeat": np.tile(np.arange(1, 21), 3),
                         "friction_coefficient": 0.4 + rng.normal(0, 0.01, 60)})
    fit = repeat_trend_by_repeat(flat)
    assert fit.levels_off and fit.levels_off_at == 1
    few = flat[flat["repeat"] <= 2]
    none = repeat_trend_by_repeat(few)
    assert none.model == "none" and "fewer than 3" in none.reason
    assert plot_repeat_trend(few, none).startswith(PNG)
    assert repeat_trend_by_repeat(flat.drop(columns="repeat")).model == "none"


def test_repeat_trend_takes_repeat_numbers_and_gives_errors():
    k = np.repeat(np.arange(1, 31), 3).astype(float)
    rng = np.random.default_rng(0)
    mu = 0.35 + 0.2 * np.exp(-(k - 1) / 5.0) + rng.normal(0, 0.005, k.size)
    order = rng.permutation(k.size)                     # any order
    tr = repeat_trend(mu[order], repeats=k[order])
    assert tr.model == "exponential" and tr.n_values == 90 and tr.n_repeats == 30
    assert abs(tr.plateau - 0.35) < 3 * tr.plateau_se
    assert abs(tr.amplitude - 0.2) < 3 * tr.amplitude_se
    assert abs(tr.decay_repeats - 5.0) < 3 * tr.decay_repeats_se
    assert tr.initial == pytest.approx(tr.plateau + tr.amplitude)
    assert 10 <= tr.levels_off_at <= 18
    lin = repeat_trend(np.linspace(0.5, 0.3, 6))          # a straight line: no decay resolved
    if lin.model == "linear":
        assert math.isnan(lin.plateau_se) and math.isnan(lin.decay_repeats_se)
    with pytest.raises(InputError, match="distinct"):
        repeat_trend([0.4, 0.41, 0.42, 0.4], repeats=[1, 1, 2, 2])
    with pytest.raises(InputError, match="repeat numbers"):
        repeat_trend([0.4, 0.41, 0.42], repeats=[1, 2])


# -- hydration -------------------------------------------------------------------------------------

def hydration_frame(seed=11, slope=0.006, n_normal=120, n_damp=60, strokes=5):
    rng = np.random.default_rng(seed)
    h = np.concatenate([rng.uniform(34, 49, n_normal), rng.uniform(77, 108, n_damp)])
    skin = np.array(["normal"] * n_normal + ["damp"] * n_damp)
    mu = np.where(skin == "normal", 0.4 + slope * (h - 42), 1.3) + rng.normal(0, 0.03, h.size)
    rec = np.repeat(np.arange(h.size), strokes)
    return pd.DataFrame({"recording": rec, "skin": skin[rec], "hydration": h[rec],
                         "direction": "away",
                         "friction_coefficient": mu[rec] + rng.normal(0, 0.02, rec.size)})


def test_a_known_hydration_slope_is_recovered():
    frame = hydration_frame()
    c = hydration_correlation(frame)
    normal = c.by_skin["normal"]
    assert normal.n_recordings == 120 and normal.reason is None
    assert abs(normal.slope - 0.006) < 2 * normal.slope_se
    assert normal.pearson_p < 1e-6 and normal.pearson_ci_low < normal.pearson_r < normal.pearson_ci_high
    assert normal.spearman_rho > 0.5
    assert 34 <= normal.hydration_min < normal.hydration_max <= 49
    # overall, the damp skin dominates (Paper E Sec 3.1: much higher mu)
    assert c.overall.n_recordings == 180 and c.overall.pearson_r > 0.9
    assert set(c.by_skin) == {"damp", "normal"}
    assert json.dumps(c.to_json(), allow_nan=False)
    assert plot_hydration(frame, c).startswith(PNG)


def test_no_correlation_within_normal_skin():
    # Paper E Sec 3.7: no correlation between hydration and friction within normal skin
    c = hydration_correlation(hydration_frame(seed=12, slope=0.0))
    normal = c.by_skin["normal"]
    assert abs(normal.pearson_r) < 0.15 and normal.pearson_p > 0.05
    assert normal.pearson_ci_low < 0 < normal.pearson_ci_high
    assert abs(normal.slope) < 2 * normal.slope_se
    z = math.atanh(normal.pearson_r)
    assert math.tanh(z + 1.959964 / math.sqrt(117)) == pytest.approx(normal.pearson_ci_high)


def test_hydration_degenerate_cases():
    frame = hydration_frame(n_normal=2, n_damp=0)
    c = hydration_correlation(frame)
    assert math.isnan(c.overall.pearson_r) and "fewer than 3" in c.overall.reason
    constant = hydration_frame(n_normal=10, n_damp=0).assign(hydration=40.0)
    c = hydration_correlation(constant)
    assert "do not vary" in c.overall.reason and math.isnan(c.overall.slope)
    missing = hydration_frame(n_normal=10, n_damp=0)
    missing.loc[missing["recording"] < 4, "hydration"] = np.nan
    c = hydration_correlation(missing)
    assert c.n_without_reading == 4 and c.overall.n_recordings == 6
    assert json.dumps(c.to_json(), allow_nan=False)
    assert plot_hydration(constant, hydration_correlation(constant)).startswith(PNG)
    none = hydration_correlation(missing.drop(columns=["hydration", "skin"]))
    assert none.overall.reason is not None and none.by_skin == {}


def test_variance_shares_plot(decomposition):
    assert plot_variance_shares(decomposition).startswith(PNG)
