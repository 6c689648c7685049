"""Inkpad fit, replica ridges, finger files (Ch 3.2.1) and indentation analysis (Paper B Eq 7-9)."""

import numpy as np
import pytest

import tactile_friction as tf
from tactile_friction.bodies import (
    finger_preset,
    read_finger_file,
    resolve_finger,
    write_finger_file,
)
from tactile_friction.measurement import analyze_indentation, fit_inkpad, ridge_geometry
from tactile_friction.units import InputError

THESIS = finger_preset("thesis-index")


def inkpad_data(seed=0, scatter=0.02):
    """Prints consistent with the thesis finger: A0 = 98.5 mm^2 F^0.36 with 2% scatter."""
    rng = np.random.default_rng(seed)
    f = np.repeat([0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0], 4)
    a = THESIS.apparent_contact_area(f) * np.exp(scatter * rng.standard_normal(f.size))
    return f, a


def test_inkpad_fit_recovers_thesis_finger():
    f, a = inkpad_data()
    fit = fit_inkpad(f, a, 11e-3)
    assert round(fit.modulus_exponent, 2) == pytest.approx(2.56, abs=2 * fit.modulus_exponent_se)
    assert fit.modulus_at_1N / 1e3 == pytest.approx(47, abs=2 * fit.modulus_at_1N_se / 1e3)
    assert fit.area_exponent == pytest.approx(0.36, abs=3 * fit.area_exponent_se)
    exact = fit_inkpad(f, THESIS.apparent_contact_area(f), 11e-3)     # no scatter
    assert round(exact.modulus_exponent, 2) == 2.56
    assert round(exact.modulus_at_1N / 1e3) == 47
    assert exact.macro_coefficient == pytest.approx(THESIS.macro_coefficient, rel=1e-9)
    assert exact.area_exponent_se < 1e-12


def test_inkpad_uncertainty_is_calibrated():
    """The standard error of n matches the scatter of n over repeated synthetic experiments."""
    ns, ses = [], []
    for seed in range(200):
        fit = fit_inkpad(*inkpad_data(seed, scatter=0.05), 11e-3)
        ns.append(fit.area_exponent)
        ses.append(fit.area_exponent_se)
    assert np.std(ns) == pytest.approx(np.mean(ses), rel=0.15)


def test_ridge_geometry_ch_3_2_1():
    """300-400 um ridges and 210-280 um furrows give 1.68/mm and 175 um (Ch 3.2.1)."""
    g = ridge_geometry(np.linspace(300e-6, 400e-6, 11), np.linspace(210e-6, 280e-6, 8))
    assert round(g.ridge_density / 1e3, 2) == 1.68
    assert g.ridge_half_width == pytest.approx(175e-6)
    assert round(g.ridge_area_ratio, 2) == 0.59


def test_finger_file_round_trip_and_predict(tmp_path):
    p = write_finger_file(tmp_path / "f.toml", THESIS, uncertainties={"area_exponent": 0.01})
    back = read_finger_file(p)
    for key in ("radius", "area_exponent", "modulus_at_1N", "ridge_density",
                "ridge_half_width", "micro_coefficient", "micro_exponent"):
        assert getattr(back, key) == pytest.approx(getattr(THESIS, key), rel=1e-15)
    a = tf.predict(texture="R5-L50", finger=str(p))
    b = tf.predict(texture="R5-L50")
    assert a.friction_coefficient == pytest.approx(b.friction_coefficient, rel=1e-12)
    (tmp_path / "u.toml").write_text('radius = "9 mm"\nridge_density = "2 /mm"\n')
    f = read_finger_file(tmp_path / "u.toml")
    assert f.radius == pytest.approx(9e-3) and f.ridge_density == pytest.approx(2000)
    (tmp_path / "bad.toml").write_text("radius = -1\n")
    with pytest.raises(InputError, match="radius = -1"):
        read_finger_file(tmp_path / "bad.toml")
    (tmp_path / "typo.toml").write_text("radus = 0.01\n")
    with pytest.raises(InputError, match="unknown keys: radus"):
        read_finger_file(tmp_path / "typo.toml")


def test_finger_file_with_quotes_and_provenance_round_trips(tmp_path):
    """A name with quotes and backslashes stays valid TOML; provenance keys are kept apart."""
    from dataclasses import replace

    odd = replace(THESIS, name='my "left" index \\ 2', source="inkpad 'A'")
    p = write_finger_file(tmp_path / "q.toml", odd,
                          provenance={"version": tf.__version__, "command": "tactile x"})
    back = read_finger_file(p)
    assert back.name == odd.name and back.source == odd.source
    assert 'version = "' in p.read_text() and 'command = "tactile x"' in p.read_text()


def test_resolve_finger_takes_objects_presets_and_files(tmp_path):
    assert resolve_finger(THESIS) is THESIS
    assert resolve_finger("thesis-index") == THESIS
    p = write_finger_file(tmp_path / "f.toml", THESIS)
    assert resolve_finger(p).radius == THESIS.radius
    assert resolve_finger(str(p)).radius == THESIS.radius
    with pytest.raises(InputError, match="thesis-index"):
        resolve_finger("no-such-finger")


def hertz_curve(e, r, dmax, n=60):
    d = np.linspace(0, dmax, n)
    f = 4 / 3 * e * np.sqrt(r) * d**1.5
    return np.concatenate([d, d[::-1][1:]]), np.concatenate([f, f[::-1][1:]])


def test_indentation_elastic_sphere_both_methods():
    """For an elastic Hertz contact, Oliver-Pharr (Eq 7 with A = pi delta R, Eq 8) and the
    Hertz fit both return E*."""
    d, f = hertz_curve(3.44e6, 500e-6, 2e-6)       # Geerligs et al. (Paper B)
    res = analyze_indentation(d, f, tip="sphere", tip_radius=500e-6, unload_fraction=0.1)
    assert res.hertz_modulus == pytest.approx(3.44e6, rel=1e-9)
    assert res.oliver_pharr_modulus == pytest.approx(3.44e6, rel=0.01)
    assert res.length_scale == pytest.approx(np.sqrt(2e-6 * 500e-6))


def test_indentation_cone_sneddon():
    e, alpha = 15e3, np.radians(45)
    d = np.linspace(0, 1.5e-3, 80)
    f = 2 / np.pi * e * np.tan(alpha) * d**2
    res = analyze_indentation(np.concatenate([d, d[::-1][1:]]), np.concatenate([f, f[::-1][1:]]),
                              tip="cone", half_angle=alpha, unload_fraction=0.1)
    assert res.hertz_modulus == pytest.approx(e, rel=1e-9)
    # Sneddon: dF/dd = 2 E* a with a = 2 d/(pi tan a): Oliver-Pharr recovers E*
    assert res.oliver_pharr_modulus == pytest.approx(e, rel=0.01)
    assert res.length_scale == pytest.approx(2 / np.pi * 1.5e-3)


def test_indentation_errors():
    with pytest.raises(InputError, match="at least 6"):
        analyze_indentation([0, 1e-6], [0, 1e-3], tip="sphere", tip_radius=1e-3)
    d, f = hertz_curve(1e6, 1e-4, 1e-6)
    with pytest.raises(InputError, match="tip_radius"):
        analyze_indentation(d, f, tip="sphere")
    with pytest.raises(InputError, match="unload_fraction"):
        analyze_indentation(d, f, tip="sphere", tip_radius=1e-4, unload_fraction=0)
