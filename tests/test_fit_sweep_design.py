"""Calibration, sweeps, variability and inverse design (issue #5)."""

import json
import tracemalloc

import numpy as np
import pytest

import tactile_friction as tf
from tactile_friction.calibration import (
    FitData,
    best_calibration,
    compare_laws,
    fit_law,
    load_fit_data,
    thesis_fit_data,
)
from tactile_friction.design import design_textures
from tactile_friction.friction import SHEAR_LAWS, PressureDependentShear
from tactile_friction.models.finger_on_texture import finger_on_texture
from tactile_friction.sweep import plot_sweep, sweep
from tactile_friction.units import InputError
from tactile_friction.variability import prediction_band, sample_inputs, sensitivity

from .reference import run_cli as run


def synthetic(law, beta=0.55, w=0.02, noise=0.0, seed=0):
    rng = np.random.default_rng(seed)
    r = np.repeat([2e-6, 5e-6, 10e-6], 4)
    lam = np.tile([20e-6, 50e-6, 100e-6, 150e-6], 3)
    f = np.where(np.arange(12) % 2, 2.0, 1.0)
    mu = finger_on_texture(r, lam, f, work_of_adhesion=w, shear_law=law,
                           loss_fraction=beta).friction_coefficient
    mu = mu * (1 + noise * rng.standard_normal(mu.size))
    return FitData(r, lam, f, ("normal",) * 12, mu, tuple(map(str, range(12))),
                   ("synthetic",) * 12)


def test_fit_recovers_known_parameters():
    true = PressureDependentShear(0.8e6, 0.25)
    res = fit_law("pressure", synthetic(true))
    assert res.parameters["intrinsic_shear_strength"][0] == pytest.approx(0.8e6, rel=1e-5)
    assert res.parameters["pressure_coefficient"][0] == pytest.approx(0.25, rel=1e-5)
    assert res.rmse < 1e-8 and res.loo_mean_abs_relative_error < 1e-6
    noisy = fit_law("pressure", synthetic(true, noise=0.02, seed=3), fit_loss_fraction=True)
    for name, want in (("intrinsic_shear_strength", 0.8e6), ("pressure_coefficient", 0.25),
                       ("loss_fraction", 0.55)):
        value, se = noisy.parameters[name]
        assert abs(value - want) < 3 * se + 1e-12, name


def test_law_comparison_prefers_the_true_law():
    data = synthetic(PressureDependentShear(0.5e6, 0.3), noise=0.01, seed=1)
    res = compare_laws(data)
    assert res.best == "pressure"
    assert res.law("pressure").loo_mean_abs_relative_error < \
        res.law("constant").loo_mean_abs_relative_error


def test_thesis_leave_one_out_is_reported():
    res = compare_laws()
    assert {lf.name for lf in res.laws} == set(SHEAR_LAWS)
    for lf in res.laws:
        assert np.all(np.isfinite(lf.loo_predicted)) and lf.loo_mean_abs_relative_error > 0
        assert set(lf.as_json()) >= {"name", "parameters", "rmse", "loo_mean_abs_relative_error"}
    const = res.law("constant")
    assert 1.4e6 <= const.parameters["shear_strength"][0] <= 4.5e6    # the thesis's range
    best = best_calibration()
    assert best.shear_law.name == res.best and "leave-one-out" in best.provenance
    # predict uses the best calibration
    r = tf.predict(texture="R5-L50")
    assert r.inputs["shear_law"] == res.best and "leave-one-out" in r.inputs["calibration"]


def test_fit_data_from_csv_and_errors(tmp_path):
    p = tmp_path / "m.csv"
    p.write_text("texture,normal_load [N],friction_coefficient,skin\nR5-L20,1,0.5,normal\n"
                 "R5-L50,1,0.4,normal\nR5-L100,1,0.35,normal\n")
    d = load_fit_data(p)
    assert len(d) == 3 and d.tip_radius[0] == 5e-6
    q = tmp_path / "g.csv"
    q.write_text("tip_radius [um],spacing [um],normal_load [mN],friction_coefficient\n"
                 "5,20,1000,0.5\n5,x,1000,0.4\n")
    with pytest.raises(InputError, match="g.csv:3"):
        load_fit_data(q)
    with pytest.raises(InputError, match="cannot determine"):
        fit_law("pressure", thesis_fit_data().subset([0, 1]))


def test_sweep_matches_predict_and_masks_invalid(tmp_path):
    r = np.geomspace(1e-6, 20e-6, 7)
    lam = np.geomspace(10e-6, 400e-6, 9)
    ds = sweep({"tip_radius": r, "spacing": lam, "normal_load": [1.0, 2.0]},
               chunk_points=17)
    assert ds["friction_coefficient"].dims == ("tip_radius", "spacing", "normal_load")
    for i, j, k in ((0, 0, 0), (3, 4, 1), (6, 8, 0)):
        p = tf.predict(r[i], lam[j], [1.0, 2.0][k])
        assert float(ds["friction_coefficient"][i, j, k]) == pytest.approx(
            float(p.friction_coefficient), rel=1e-12)
        assert int(ds["valid"][i, j, k]) == int(p.valid)
    assert 0 < int(ds["valid"].sum()) < ds["valid"].size       # some of the grid is invalid
    assert ds["real_contact_area"].attrs["units"] == "m^2"
    ds.to_netcdf(tmp_path / "s.nc", engine="scipy")
    import xarray as xr

    back = xr.open_dataset(tmp_path / "s.nc", engine="scipy")
    np.testing.assert_allclose(back["friction_coefficient"], ds["friction_coefficient"])
    back.close()
    assert plot_sweep(ds, "spacing", "tip_radius")[:4] == b"\x89PNG"


def test_sweep_dask_and_skin_dimension():
    axes = {"tip_radius": [5e-6], "spacing": [20e-6, 50e-6], "skin": ["cleaned", "hydrated"]}
    a = sweep(axes, {"normal_load": 1.0})
    b = sweep(axes, {"normal_load": 1.0}, scheduler="threads", chunk_points=1)
    np.testing.assert_array_equal(a["friction_coefficient"], b["friction_coefficient"])
    mu = a["friction_coefficient"].values[0]
    assert np.all(mu[:, 1] > mu[:, 0])                          # hydrated > cleaned


def test_sweep_memory_is_bounded():
    axes = {"tip_radius": np.geomspace(1e-6, 20e-6, 100), "spacing": np.geomspace(
        10e-6, 300e-6, 100), "normal_load": np.linspace(0.5, 2, 20)}    # 200,000 points
    peaks = {}
    for chunk in (5_000, 200_000):
        tracemalloc.start()
        ds = sweep(axes, chunk_points=chunk)
        peaks[chunk] = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        result = sum(v.nbytes for v in ds.data_vars.values())
    assert peaks[5_000] < result * 1.6             # results + a small chunk of temporaries
    assert peaks[5_000] < 0.6 * peaks[200_000]     # the chunk size bounds the temporaries


def test_monte_carlo_reproducible_and_bands():
    a = prediction_band(5e-6, 20e-6, 1.0, samples=300, seed=42)
    b = prediction_band(5e-6, 20e-6, 1.0, samples=300, seed=42)
    c = prediction_band(5e-6, 20e-6, 1.0, samples=300, seed=43)
    assert float(a.median) == float(b.median) and float(a.p05) == float(b.p05)
    assert float(a.median) != float(c.median)
    assert a.p05 < a.median < a.p95
    arr = prediction_band(np.array([5e-6, 10e-6]), 50e-6, 1.0, samples=100, seed=1)
    assert arr.median.shape == (2,)
    s1 = sweep({"tip_radius": [5e-6, 10e-6], "spacing": [20e-6]}, {"normal_load": 1.0},
               samples=50, seed=7)
    s2 = sweep({"tip_radius": [5e-6, 10e-6], "spacing": [20e-6]}, {"normal_load": 1.0},
               samples=50, seed=7)
    np.testing.assert_array_equal(s1["friction_coefficient_p95"], s2["friction_coefficient_p95"])
    # one name for the band's median in sweep, variability and predict
    band = prediction_band([5e-6, 10e-6], 20e-6, 1.0, samples=50, seed=7)
    np.testing.assert_allclose(s1["friction_coefficient_median"].values.ravel(), band.median)
    draws = sample_inputs(1000, seed=0)
    assert 0.016 <= draws["work_of_adhesion"].min() and draws["work_of_adhesion"].max() <= 0.028
    with pytest.raises(InputError):
        sample_inputs(0)


def test_sensitivity_ranks_inputs():
    res = sensitivity(5e-6, 20e-6, 1.0, base_samples=64, seed=1)
    assert [d["ST"] for d in res] == sorted((d["ST"] for d in res), reverse=True)
    by = {d["parameter"]: d for d in res}
    # A0 at exactly 1 N is fixed by E(1 N), so the area exponent cannot matter there
    assert by["area_exponent"]["ST"] < 1e-6
    assert all(d["source"] for d in res)


def test_every_design_meets_its_target_and_is_valid():
    designs = design_textures(0.45, tolerance=0.03, samples=100, seed=2, top=8)
    assert designs
    for d in designs:
        res = finger_on_texture(d.tip_radius, d.spacing, 1.0, work_of_adhesion=0.02,
                                shear_law=best_calibration().shear_law,
                                asperity_height=d.asperity_height, saddle_height=d.saddle_height)
        assert 0.42 <= float(res.friction_coefficient) <= 0.48
        assert bool(res.valid)
        assert d.friction_coefficient == pytest.approx(float(res.friction_coefficient))
        assert 1e-6 <= d.tip_radius <= 20e-6 and 10e-6 <= d.spacing <= 300e-6
    probs = [d.probability_in_target for d in designs]
    assert probs == sorted(probs, reverse=True)
    assert design_textures(5.0, tolerance=0.01, samples=10) == []
    with pytest.raises(InputError):
        design_textures((0.5, 0.4))


def test_cli_fit_sweep_design_json(tmp_path):
    d = json.loads(run("fit", "--format", "json", "--plot", str(tmp_path / "f.png")).stdout)
    assert {"laws", "best", "data", "version"} <= set(d)
    assert all({"name", "parameters", "rmse", "loo_mean_abs_relative_error"} <= set(lf)
               for lf in d["laws"])
    assert (tmp_path / "f.png").read_bytes()[:4] == b"\x89PNG"
    s = json.loads(run("sweep", "--tip-radius", "1um:20um:5", "--spacing", "10um:200um:4",
                       "--load", "1N", "--output", str(tmp_path / "s.nc"), "--plot",
                       str(tmp_path / "s.png"), "--format", "json").stdout)
    assert {"output", "points", "valid_points", "dimensions", "version"} <= set(s)
    assert s["points"] == 20 and (tmp_path / "s.nc").exists()
    g = json.loads(run("design", "--target", "0.45", "--tolerance", "0.03", "--samples", "50",
                       "--top", "3", "--format", "json").stdout)
    assert len(g["designs"]) == 3
    assert g["inputs"]["normal_load"] == pytest.approx(1.0)      # SI, not the flag's text
    bad = run("sweep", "--spacing", "10um:200um:4", "--output", str(tmp_path / "x.nc"))
    assert bad.returncode == 2 and "--tip-radius is required" in bad.stderr
    p = json.loads(run("predict", "--texture", "R5-L20", "--samples", "100", "--seed", "3",
                       "--format", "json").stdout)
    band = p["friction_coefficient_band"]
    assert band["p05"] < band["median"] < band["p95"]


def test_sweep_on_a_distributed_scheduler_by_address():
    distributed = pytest.importorskip("distributed")
    axes = {"tip_radius": [2e-6, 5e-6], "spacing": [20e-6, 50e-6, 100e-6]}
    local = sweep(axes, {"normal_load": 1.0})
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster:
        remote = sweep(axes, {"normal_load": 1.0}, scheduler=cluster.scheduler_address,
                       chunk_points=2)
    np.testing.assert_array_equal(local["friction_coefficient"], remote["friction_coefficient"])


# -- issue 14: bounds and their flags in design, units and ill-determined parameters in fit,
# -- help that teaches, and sweep tables and heatmaps in the units typed


def test_design_at_a_bound_is_flagged_as_data():
    from tactile_friction.design import search_designs

    first = search_designs(0.45, grid=12, samples=5)
    assert first.bounds == {"tip_radius": (1e-6, 20e-6), "spacing": (10e-6, 300e-6),
                            "asperity_height": (10e-6, 30e-6)}
    high = first.highest             # the highest mu of a valid texture within the bounds
    assert high["at_bounds"] == {"spacing": "lower"}    # smaller spacing, more asperities
    # a target only that texture reaches: every candidate sits at the lower spacing bound
    mu = high["friction_coefficient"]
    s = search_designs((mu * 0.999, mu * 1.001), grid=12, samples=5)
    assert s.designs and s.all_at_bound and s.outside_reach is None
    for d in s.designs:
        assert d.at_bounds == {"spacing": "lower"} and d.spacing == pytest.approx(10e-6)
        assert d.near_bounds["spacing"] == "lower"
    assert s.region_at_bounds["spacing"] == ("lower",)
    # a candidate inside the bounds carries no flag
    inner = [d for d in search_designs(0.45, tolerance=0.03, samples=5).designs
             if 1e-6 < d.tip_radius < 20e-6 and 10e-6 < d.spacing < 300e-6]
    assert inner and all(d.at_bounds == {} for d in inner)
    # targets outside what the bounds reach, and on which side
    assert search_designs(5.0, grid=12, samples=5).outside_reach == "above"
    low = search_designs(0.2, grid=12, samples=5)
    assert low.designs == [] and low.outside_reach == "below"
    assert low.lowest["friction_coefficient"] > 0.25


def test_cli_design_prints_bounds_and_the_reason_of_a_bound():
    from tactile_friction.design import search_designs

    mu = search_designs(0.45, grid=12, samples=5).highest["friction_coefficient"]
    lo, hi = f"{mu * 0.999:.6f}", f"{mu * 1.001:.6f}"
    d = json.loads(run("design", "--target-range", f"{lo}:{hi}", "--grid", "12", "--samples",
                       "5", "--format", "json").stdout)
    bounds = d["search"]["bounds"]
    assert bounds["tip_radius"]["text"] == "tip radius 1 um - 20 um"
    assert bounds["spacing"]["text"] == "spacing 10 um - 300 um"
    assert bounds["spacing"] | {"min": 10e-6, "max": 300e-6, "option": "--spacing"} == \
        bounds["spacing"]
    assert bounds["asperity_height"]["searched"] is False
    assert d["search"]["all_candidates_at_bound"] is True
    for c in d["designs"]:
        assert c["at_bounds"] == {"spacing": "lower"} and c["at_search_bound"] is True
        assert c["bound_notes"] == ["at the lower search bound of spacing (10 um): widen "
                                    "--spacing to look further (e.g. --spacing 5um:300um)"]
    assert any("sit" in n and "at a search bound" in n for n in d["notes"])
    table = run("design", "--target-range", f"{lo}:{hi}", "--grid", "12", "--samples", "5")
    assert table.returncode == 0
    text = " ".join(table.stdout.split())
    assert "tip radius 1 um - 20 um, spacing 10 um - 300 um" in text
    assert "asperity height 10 um - 30 um" in text
    assert "spacing min" in text and "at a search bound" in text
    assert "at the lower search bound of spacing (10 um): widen --spacing" in text
    # a target above what the bounds reach: the reason, and which bound to widen (exit 0)
    out = run("design", "--target", "5", "--grid", "12", "--samples", "5", "--format", "json")
    e = json.loads(out.stdout)
    assert out.returncode == 0 and e["designs"] == []
    assert e["search"]["target_outside_reach"] == "above"
    assert "above what the search bounds reach" in e["note"] and "--spacing" in e["note"]
    bad = run("design", "--target", "0,5")
    assert bad.returncode == 2 and "--target" in bad.stderr


def _ill_determined_csv(path):
    """Twelve points of tau = tau0 + alpha p with tau0 (100 Pa) far below what 2% noise lets
    the fit resolve: the pressure law wins, its tau0 ill-determined."""
    r = np.repeat([2e-6, 5e-6, 10e-6], 4)
    lam = np.tile([20e-6, 50e-6, 100e-6, 150e-6], 3)
    f = np.where(np.arange(12) % 2, 2.0, 1.0)
    mu = finger_on_texture(r, lam, f, work_of_adhesion=0.02, loss_fraction=0.55,
                           shear_law=PressureDependentShear(100.0, 0.3)).friction_coefficient
    mu = mu * (1 + 0.02 * np.random.default_rng(1).standard_normal(mu.size))
    rows = [f"{a * 1e6:g},{b * 1e6:g},{c:g},{m:.5f}" for a, b, c, m in zip(r, lam, f, mu,
                                                                           strict=True)]
    path.write_text("tip_radius [um],spacing [um],normal_load [N],friction_coefficient\n"
                    + "\n".join(rows) + "\n")
    return path


def test_fit_flags_an_ill_determined_parameter_of_the_best_law(tmp_path):
    from tactile_friction.cli.design import ill_determined

    assert ill_determined(1.0, 0.5) is None
    assert "standard error" in ill_determined(1.0, 1.0)
    assert "singular" in ill_determined(1.0, float("nan"))
    assert "singular" in ill_determined(1.0, None)
    data = _ill_determined_csv(tmp_path / "m.csv")
    d = json.loads(run("fit", str(data), "--laws", "constant,pressure", "--format",
                       "json").stdout)
    assert d["best"] == "pressure"
    assert d["best_ill_determined"] == ["intrinsic_shear_strength"]
    laws = {lf["name"]: lf for lf in d["laws"]}
    p = laws["pressure"]["parameters"]
    assert p["intrinsic_shear_strength"]["unit"] == "Pa"
    assert p["intrinsic_shear_strength"]["ill_determined"] is True
    se = p["intrinsic_shear_strength"]["standard_error"]
    assert se >= abs(p["intrinsic_shear_strength"]["value"])
    assert p["pressure_coefficient"] | {"unit": "1", "ill_determined": False} == \
        p["pressure_coefficient"]
    assert laws["constant"]["ill_determined"] == []
    assert any("the best law, pressure" in n and "do not pin it down" in n for n in d["notes"])
    table = run("fit", str(data), "--laws", "constant,pressure")
    text = " ".join(table.stdout.split())
    assert table.returncode == 0 and "ill-determined" in text
    assert "the best law, pressure, has an ill-determined parameter" in text
    assert " kPa " in text and "(plain number)" in text   # every parameter with its unit
    # the default data: units and standard errors; the best law (effective-load) is determined
    text = run("fit").stdout
    assert "shear_strength" in text and "1.854 MPa" in text and "0.29 MPa" in text
    assert "film_thickness" in text and " nm" in text
    assert "ill-determined" in text.split("pressure-adhesive")[0].split("\n  pressure ")[1]
    assert "the best law" not in text


def test_a_singular_fit_has_no_standard_error_and_is_flagged():
    r, lam, f = np.full(5, 5e-6), np.full(5, 20e-6), np.ones(5)      # one texture, one load
    mu = np.array([0.47, 0.48, 0.49, 0.48, 0.475])
    data = FitData(r, lam, f, ("normal",) * 5, mu, tuple("abcde"), ("repeats",) * 5)
    from tactile_friction.cli.design import ill_determined

    fit = fit_law("pressure", data)        # tau0 and alpha p cannot be told apart at one p
    assert all(ill_determined(v, se) for v, se in fit.parameters.values())
    assert ill_determined(*fit_law("constant", data).parameters["shear_strength"]) is None


def test_help_of_fit_sweep_design_variability_teaches():
    import argparse
    import shlex

    from tactile_friction.cli import build_parser

    parser = build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    for name in ("fit", "sweep", "design", "variability"):
        p = sub.choices[name]
        assert p.formatter_class is argparse.RawDescriptionHelpFormatter
        for a in p._actions:
            if isinstance(a, argparse._HelpAction) or a.dest == "overwrite":
                continue            # --overwrite is added for every command in cli/__init__
            assert a.help, (name, a.dest)
            text = p._get_formatter()._expand_help(a)          # %(default)s filled in
            has_default = a.default not in (None, argparse.SUPPRESS)
            assert "default" in text or not has_default, (name, a.dest, text)
            if has_default and not isinstance(a.default, (bool, list)):
                assert str(a.default) in text, (name, a.dest, text)
        lines = p.epilog.splitlines()
        assert lines[0] == "Examples:" and 2 <= len(lines) - 1 <= 3
        for line in lines[1:]:
            argv = shlex.split(line)
            assert argv[:2] == ["tactile", name]
            assert parser.parse_args(argv[1:]).command == name
    shown = run("sweep", "--help").stdout
    assert "Examples:\n  tactile sweep --texture R5-L20 --load 0.2N:5N:6\n" in shown
    assert "5-95% band" in run("variability", "--help").stdout        # no stray %%


def test_variability_refuses_a_base_sample_count_that_is_not_a_power_of_two():
    out = run("variability", "--texture", "R5-L20", "--sensitivity", "--base-samples", "100")
    assert out.returncode == 2 and "power of 2" in out.stderr and "128" in out.stderr


def test_sweep_tables_one_row_per_point():
    out = run("sweep", "--texture", "R5-L20", "--load", "0.2N:5N:6")
    assert out.returncode == 0
    rows = out.stdout.splitlines()[2:]
    assert len(rows) == 6 and rows[0].split()[:2] == ["200", "mN"]
    assert rows[-1].split()[:2] == ["5", "N"]                    # linear: 0.2, 1.16, ... 5 N
    assert rows[1].split()[:2] == ["1.16", "N"]
    two = run("sweep", "--tip-radius", "2um,5um", "--spacing", "20um:100um:3")
    lines = two.stdout.splitlines()
    assert two.returncode == 0 and "tip_radius" in lines[1] and "spacing" in lines[1]
    assert len(lines) == 2 + 6 and lines[3].split()[:4] == ["2", "um", "60", "um"]
    bad = run("sweep", "--tip-radius", "1um:20um:3", "--spacing", "10um:300um:3", "--plot",
              "x.png", "--plot-axes", "load,spacing")
    assert bad.returncode == 2 and "--plot-axes" in bad.stderr


def test_heatmap_axes_in_the_units_typed_and_log_only_when_log_spaced(tmp_path):
    from tactile_friction.cli import build_parser
    from tactile_friction.cli.design import axis_display, sweep_plot_options
    from tactile_friction.sweep import sweep_figure

    assert axis_display("1um:20um:40", "--tip-radius", "m") == ("um", pytest.approx(1e-6))
    assert axis_display("100mN:2N:5", "--load", "N") == ("mN", pytest.approx(1e-3))
    assert axis_display("0.2N,0.5N", "--load", "N") == ("N", 1.0)
    assert axis_display("0.3:0.7:3", "--loss-fraction", "") == ("-", 1.0)

    def options(*argv):
        return sweep_plot_options(build_parser().parse_args(["sweep", *argv]))

    o = options("--tip-radius", "1um:20um:4", "--load", "100mN:2N:5")
    assert o["units"]["tip_radius"][0] == "um" and o["units"]["normal_load"][0] == "mN"
    assert o["log"] == set()                                   # ranges are linear by default
    assert options("--spacing", "10um:300um:4:log")["log"] == {"spacing"}
    assert options("--spacing", "10um:300um:4", "--log")["log"] == {"spacing"}
    assert options("--spacing", "10um:300um:4:lin", "--log")["log"] == set()
    assert options("--spacing", "10um,20um", "--log")["log"] == set()     # a list: linear

    ds = sweep({"tip_radius": np.linspace(1e-6, 20e-6, 4),
                "normal_load": np.linspace(0.1, 2.0, 5)}, {"spacing": 50e-6})
    fig = sweep_figure(ds, "normal_load", "tip_radius", **o)
    ax = fig.axes[0]
    assert ax.get_xlabel() == "normal load [mN]" and ax.get_ylabel() == "tip radius [um]"
    assert ax.get_xscale() == "linear" and ax.get_yscale() == "linear"
    lo, hi = ax.get_xlim()
    assert 0 <= lo < 100 and 2000 < hi < 2300                 # mN, not N
    ds = sweep({"spacing": np.geomspace(10e-6, 300e-6, 4), "skin": ["normal", "damp"]},
               {"tip_radius": 5e-6, "normal_load": 1.0})
    fig = sweep_figure(ds, "skin", "spacing", units={"spacing": ("um", 1e-6)},
                       log={"spacing"})
    ax = fig.axes[0]
    assert ax.get_yscale() == "log" and ax.get_ylabel() == "spacing [um]"
    assert [t.get_text() for t in ax.get_xticklabels()] == ["normal", "damp"]
    # without being told, a constant ratio is log and a constant step linear
    assert sweep_figure(ds, "skin", "spacing").axes[0].get_yscale() == "log"
    # through the command line, a skin axis in the heatmap (it used to fail)
    png = tmp_path / "h.png"
    out = run("sweep", "--texture", "R5-L20", "--load", "100mN:2N:3", "--skin", "normal,damp",
              "--plot", str(png))
    assert out.returncode == 0, out.stderr
    assert png.read_bytes()[:4] == b"\x89PNG"


def test_sweep_texture_takes_its_material_as_predict_does():
    """``sweep --texture TPU1`` sweeps on moulded TPU (the preset's material), as ``predict``
    does; ``--countersurface rigid`` gives the thesis's rigid countersurface."""
    import tactile_friction as tf

    loads = [0.5, 1.0, 2.0]
    out = run("sweep", "--texture", "TPU1", "--load", "0.5N,1N,2N", "--format", "json")
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    mu = np.asarray(d["fields"]["friction_coefficient"], dtype=float).ravel()
    ref = tf.predict(texture="TPU1", normal_load=loads).friction_coefficient
    assert mu == pytest.approx(ref, rel=1e-12)
    rigid = json.loads(run("sweep", "--texture", "TPU1", "--load", "0.5N,1N,2N",
                           "--countersurface", "rigid", "--format", "json").stdout)
    ref_rigid = tf.predict(texture="TPU1", normal_load=loads,
                           countersurface="rigid").friction_coefficient
    assert np.asarray(rigid["fields"]["friction_coefficient"], float).ravel() == pytest.approx(
        ref_rigid, rel=1e-12)
    assert np.all(ref > ref_rigid)      # the compliant TPU adds real contact area
