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
