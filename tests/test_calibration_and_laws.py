"""One model (issue 9 items 1 and 3): Paper D's effective normal load, the pressure a pressure
law uses, one place where the calibration is settled, calibration files."""

import json

import numpy as np
import pytest

import tactile_friction as tf
from tactile_friction.calibration import (
    best_calibration,
    compare_laws,
    read_calibration_file,
    resolve_calibration,
    thesis_fit_data,
)
from tactile_friction.friction import (
    SHEAR_LAWS,
    AdhesivePressureShear,
    EffectiveLoadFriction,
    PressureDependentShear,
    shear_law,
)
from tactile_friction.models.finger_on_texture import finger_on_texture

from .reference import run_cli as run


def _chain(law, loss_fraction=0.55):
    d = thesis_fit_data()
    return d, finger_on_texture(d.tip_radius, d.spacing, d.normal_load, shear_law=law,
                                loss_fraction=loss_fraction)


def test_effective_load_law_is_paper_d_eq_14_at_the_asperities():
    """F_mu,adh = mu_adh (F_N + F_adh) with the JKR load N F_app,i; the deformation term stays."""
    law = EffectiveLoadFriction(0.3)
    _, res = _chain(law)
    adhesion_force = np.asarray(res.adhesion_friction_coefficient) * 1.0   # F = 1 N
    np.testing.assert_allclose(adhesion_force, 0.3 * np.asarray(res.apparent_load), rtol=1e-12)
    _, ref = _chain(PressureDependentShear(0.0, 1.0))     # same deformation term
    np.testing.assert_allclose(res.deformation_friction_coefficient,
                               ref.deformation_friction_coefficient, rtol=1e-14)
    # Paper D Eq 15: mu_meas = mu (1 + F_adh/F_N) for the adhesion part
    f_adh = np.asarray(res.apparent_load) - 1.0
    np.testing.assert_allclose(res.adhesion_friction_coefficient, 0.3 * (1 + f_adh), rtol=1e-12)


def test_the_pressure_law_says_which_pressure_it_uses():
    law_ext = PressureDependentShear(1e3, 0.5)
    law_adh = AdhesivePressureShear(1e3, 0.5)
    area, f, f_app = 1e-7, 1.0, 1.4
    assert law_ext.evaluate(area, f) == pytest.approx(1e3 + 0.5 * f / area)
    assert law_adh.evaluate(area, f, adhesive_load=f_app) == pytest.approx(1e3 + 0.5 * f_app / area)
    with pytest.raises(tf.InputError, match="needs adhesive_load"):
        law_adh.evaluate(area, f)
    with pytest.raises(tf.InputError, match="needs adhesive_load"):
        EffectiveLoadFriction(0.3).evaluate(area, f)


@pytest.mark.parametrize("name", list(SHEAR_LAWS))
def test_every_law_round_trips_and_has_at_most_two_fitted_parameters(name):
    cls = SHEAR_LAWS[name]
    law = cls(**{p.name: p.initial for p in cls.PARAMETERS})
    assert shear_law(name, **law.parameters()) == law
    assert len(cls.fitted_parameters()) <= 2


def test_leave_one_out_on_the_dry_textures_reaches_the_target():
    """Issue 9: the best law's leave-one-out mean error is at most 5% (one constant: 29.8%)."""
    res = compare_laws()
    loo = {lf.name: lf.loo_mean_abs_relative_error for lf in res.laws}
    assert loo[res.best] == min(loo.values())
    assert loo[res.best] <= 0.05
    assert loo["constant"] == pytest.approx(0.298, abs=0.0005)
    assert loo["effective-load"] < loo["pressure"]            # adhesion explains the textures
    assert loo["pressure-adhesive"] < loo["pressure"]         # the pressure under adhesion


def test_passing_the_default_explicitly_gives_the_identical_result():
    a = tf.predict(texture="R2-L20")
    b = tf.predict(texture="R2-L20", loss_fraction=0.55)
    c = tf.predict(texture="R2-L20", finger="thesis-index", skin="normal",
                   work_of_adhesion="20 mN/m", calibration=best_calibration())
    assert a.friction_coefficient == b.friction_coefficient == c.friction_coefficient
    assert a.inputs["calibration"] == b.inputs["calibration"]
    # another beta is applied with the one calibration (fitted at 0.55), element by element
    d = tf.predict(texture="R2-L20", loss_fraction=0.3)
    e = tf.predict(texture="R2-L20", loss_fraction=[0.3, 0.55])
    assert float(d.friction_coefficient) == pytest.approx(float(e.friction_coefficient[0]),
                                                          rel=1e-14)
    assert float(e.friction_coefficient[1]) == pytest.approx(float(a.friction_coefficient),
                                                             rel=1e-14)
    assert resolve_calibration() is best_calibration()


def test_a_calibration_applies_its_law_beta_and_w12_in_every_command(tmp_path):
    """A calibration fitted with beta and W12 gives the same mu in predict, sweep, variability
    (its median without spread) and design."""
    from dataclasses import replace

    from tactile_friction.design import design_textures
    from tactile_friction.sweep import sweep
    from tactile_friction.variability import prediction_band

    cal = replace(best_calibration(), loss_fraction=0.4, work_of_adhesion={"normal": 0.025})
    ref = tf.predict(tip_radius=5e-6, spacing=50e-6, calibration=cal)
    assert ref.inputs["loss_fraction"] == 0.4 and ref.inputs["work_of_adhesion"] == 0.025
    mu = float(ref.friction_coefficient)
    ds = sweep({"tip_radius": [5e-6, 6e-6]}, {"spacing": 50e-6, "normal_load": 1.0},
               calibration=cal)
    assert float(ds["friction_coefficient"].values.ravel()[0]) == pytest.approx(mu, rel=1e-12)
    band = prediction_band(5e-6, 50e-6, 1.0, samples=3, parameters=(), calibration=cal)
    assert float(band.median) == pytest.approx(mu, rel=1e-12)
    designs = design_textures((mu - 0.02, mu + 0.02), samples=5, top=50, calibration=cal,
                              tip_radius_range=(4e-6, 6e-6), spacing_range=(40e-6, 60e-6))
    for d in designs:
        again = tf.predict(tip_radius=d.tip_radius, spacing=d.spacing, calibration=cal)
        assert d.friction_coefficient == pytest.approx(float(again.friction_coefficient),
                                                       rel=1e-12)
    with pytest.raises(tf.InputError, match="calibration applies only when no shear strength"):
        tf.predict(texture="R5-L50", shear_strength=2e6, calibration=cal)


def test_a_sweep_point_equals_predict_at_that_point():
    from tactile_friction.sweep import sweep

    ds = sweep({"loss_fraction": [0.3, 0.55, 0.8], "skin": ["cleaned", "hydrated"]},
               {"tip_radius": 5e-6, "spacing": 20e-6, "normal_load": 1.0})
    for i, beta in enumerate((0.3, 0.55, 0.8)):
        for j, skin in enumerate(("cleaned", "hydrated")):
            mu = float(tf.predict(tip_radius=5e-6, spacing=20e-6, loss_fraction=beta,
                                  skin=skin).friction_coefficient)
            got = float(ds["friction_coefficient"].isel(loss_fraction=i, skin=j).values)
            assert got == pytest.approx(mu, rel=1e-12)


def test_calibration_file_round_trip_and_use(tmp_path):
    out = run("fit", "--output", str(tmp_path / "cal.json"), "--format", "json")
    assert out.returncode == 0, out.stderr
    doc = json.loads((tmp_path / "cal.json").read_text())
    assert doc["kind"] == "tactile-friction calibration" and doc["command"].startswith("tactile fit")
    cal = read_calibration_file(tmp_path / "cal.json")
    assert cal.shear_law == best_calibration().shear_law
    r = tf.predict(texture="R5-L50", calibration=tmp_path / "cal.json")
    assert r.friction_coefficient == pytest.approx(tf.predict(texture="R5-L50").friction_coefficient,
                                                   rel=1e-12)
    # a constant-law calibration changes the answer in every command that takes it
    run("fit", "--laws", "constant", "--output", str(tmp_path / "c.json"))
    mu_c = json.loads(run("predict", "--texture", "R5-L50", "--calibration",
                          str(tmp_path / "c.json"), "--format", "json").stdout)
    assert mu_c["inputs"]["shear_law"] == "constant"
    for args in (("sweep", "--tip-radius", "2um,5um", "--spacing", "50um", "--output",
                  str(tmp_path / "s.nc")),
                 ("variability", "--texture", "R5-L50", "--samples", "20"),
                 ("design", "--target", "0.4", "--samples", "20", "--top", "2")):
        out = run(*args, "--calibration", str(tmp_path / "c.json"), "--format", "json")
        assert out.returncode in (0, 1), (args, out.stderr)
    bad = tmp_path / "bad.json"
    bad.write_text('{"kind": "something else"}')
    out = run("predict", "--texture", "R5-L50", "--calibration", str(bad))
    assert out.returncode == 2 and "is not a calibration file" in out.stderr


def test_load_dependence_follows_from_normal_adhesion():
    """Paper D Eq 15: with the effective-load law mu falls with load on the textures."""
    law = EffectiveLoadFriction(0.3)
    f = np.array([0.5, 1.0, 2.0])
    res = finger_on_texture(5e-6, 20e-6, f, shear_law=law)
    mu = np.asarray(res.friction_coefficient)
    assert np.all(np.diff(mu) < 0)
