"""Lists and ranges in ``predict``, ``skin modulus``, ``skin contact`` and ``probe`` (issue 14,
conventions page): element by element, a table with one row per value, JSON arrays; and the
API's keyword suggestions and absurd-input flags."""

import json

import numpy as np
import pytest

import tactile_friction as tf
from tactile_friction.models.probe_on_skin import probe_on_forearm
from tactile_friction.skin import skin_preset
from tactile_friction.skin.skin import forearm_skin_at

from .reference import run_cli as run


def _json(*argv):
    out = run(*argv, "--format", "json")
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)


def test_predict_load_range_is_linear_and_matches_the_api():
    d = _json("predict", "--texture", "R5-L20", "--load", "0.2N:5N:6")
    loads = np.linspace(0.2, 5.0, 6)
    assert d["inputs"]["normal_load"] == pytest.approx(loads, rel=1e-12)
    api = tf.predict(texture="R5-L20", normal_load=loads)
    assert d["friction_coefficient"] == pytest.approx(api.friction_coefficient, rel=1e-12)
    # friction falls with load on the fingerpad (Thesis Ch 3: adhesion's share falls)
    assert np.all(np.diff(d["friction_coefficient"]) < 0)


def test_predict_table_has_one_row_per_value_and_names_the_varied_input():
    out = run("predict", "--texture", "R5-L20", "--load", "0.2N:5N:6")
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    header = next(i for i, ln in enumerate(lines) if ln.split()[:2] == ["F", "mu"])
    rows = lines[header + 1:header + 7]
    assert [r.split()[0] + " " + r.split()[1] for r in rows][0] == "200 mN"
    assert rows[-1].split()[:2] == ["5", "N"]
    mus = [float(r.split()[2]) for r in rows]
    expected = tf.predict(texture="R5-L20", normal_load=np.linspace(0.2, 5, 6))
    assert mus == pytest.approx(expected.friction_coefficient, abs=5e-4)   # printed .3f
    assert "F = " not in lines[0]            # the varied input is a column, not in the title


def test_predict_lists_broadcast_element_by_element():
    d = _json("predict", "--tip-radius", "2um,5um,10um", "--spacing", "50um",
              "--load", "1N,2N,3N")
    api = tf.predict(tip_radius=[2e-6, 5e-6, 10e-6], spacing=50e-6, normal_load=[1, 2, 3])
    assert d["friction_coefficient"] == pytest.approx(api.friction_coefficient, rel=1e-12)
    assert len(d["valid"]) == 3 and len(d["warnings"]) == 3


def test_predict_lists_of_different_lengths_are_refused_naming_both():
    out = run("predict", "--texture", "R5-L20", "--load", "1N,2N", "--spacing",
              "10um,20um,30um")
    assert out.returncode == 2
    assert "--load has 2 values" in out.stderr and "--spacing has 3 values" in out.stderr
    assert "Traceback" not in out.stderr and len(out.stderr.strip().splitlines()) == 1


def test_predict_list_of_a_one_per_call_option_matches_single_calls():
    """A countersurface modulus or a law parameter is one value per chain call: each row is
    computed on its own and the rows joined, the same numbers as one call per value."""
    d = _json("predict", "--texture", "R5-L20", "--countersurface-young-modulus",
              "5MPa,50MPa,1GPa", "--countersurface-poisson", "0.45")
    singles = [tf.predict(texture="R5-L20", countersurface_young_modulus=e,
                          countersurface_poisson_ratio=0.45).friction_coefficient
               for e in (5e6, 50e6, 1e9)]
    assert d["friction_coefficient"] == pytest.approx(singles, rel=1e-12)
    assert singles[0] > singles[1] > singles[2]     # a softer countersurface: more real area
    d = _json("predict", "--texture", "R5-L20", "--shear-law", "pressure",
              "--intrinsic-shear-strength", "0.5MPa,1MPa", "--pressure-coefficient", "0.5")
    singles = [tf.predict(texture="R5-L20", shear_law="pressure", intrinsic_shear_strength=t,
                          pressure_coefficient=0.5).friction_coefficient for t in (5e5, 1e6)]
    assert d["friction_coefficient"] == pytest.approx(singles, rel=1e-12)


def test_predict_samples_with_a_list_is_refused():
    out = run("predict", "--texture", "R5-L20", "--load", "1N,2N", "--samples", "10")
    assert out.returncode == 2 and "--samples" in out.stderr


def test_skin_modulus_list_and_log_range():
    skin = skin_preset("forearm-dry")
    d = _json("skin", "modulus", "--length-scale", "1um,10um,100um")
    assert d["effective_modulus"] == pytest.approx(skin.modulus(np.array([1e-6, 1e-5, 1e-4])),
                                                   rel=1e-12)
    d = _json("skin", "modulus", "--length-scale", "1um:10mm:5:log")
    assert d["length_scale"] == pytest.approx(np.geomspace(1e-6, 1e-2, 5), rel=1e-12)
    d = _json("skin", "modulus", "--length-scale", "1um:10mm:5")      # linear by default
    assert d["length_scale"] == pytest.approx(np.linspace(1e-6, 1e-2, 5), rel=1e-12)


def test_skin_contact_lists_broadcast_and_lengths_checked():
    d = _json("skin", "contact", "--probe-radius", "1mm,2mm,4mm", "--load", "0.1N")
    skin = skin_preset("forearm-dry")
    ref = skin.contact(np.array([1e-3, 2e-3, 4e-3]), 0.1)
    assert d["contact_radius"] == pytest.approx(ref.contact_radius, rel=1e-10)
    out = run("skin", "contact", "--probe-radius", "1mm,2mm", "--load", "0.1N,0.2N,0.3N")
    assert out.returncode == 2 and "--probe-radius has 2 values" in out.stderr


def test_probe_radius_list_is_one_fit_per_radius():
    d = _json("probe", "--probe-radius", "2mm,5mm", "--load-range", "0.01N:2N:20",
              "--skin", "cleaned")
    assert np.shape(d["friction_force"]) == (2, 20)
    for i, r in enumerate((2e-3, 5e-3)):
        ref = probe_on_forearm(r, np.linspace(0.01, 2.0, 20), shear_strength=10e3,
                               loss_fraction=0.3, work_of_adhesion=0.0,
                               skin=forearm_skin_at(42.0), hydration=42.0)
        assert d["exponent_n"][i] == pytest.approx(ref.exponent_n, rel=1e-10)
    out = run("probe", "--probe-radius", "2mm,5mm", "--load-range", "0.01N:2N",
              "--shear-strength", "5kPa,10kPa,20kPa")
    assert out.returncode == 2 and "--shear-strength has 3 values" in out.stderr
    out = run("probe", "--probe-radius", "5mm", "--load-range", "0.01N:2N",
              "--shear-strength", "5kPa:25kPa:3")
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    assert lines[1].split()[0] == "tau"
    assert [ln.split()[0] + ln.split()[1] for ln in lines[2:5]] == ["5kPa", "15kPa", "25kPa"]
    k = [float(ln.split()[2]) for ln in lines[2:5]]
    assert k[0] < k[1] < k[2]           # the adhesion term scales with tau (Eq 2.3)


def test_probe_load_range_is_linear_unless_log():
    d = _json("probe", "--probe-radius", "5mm", "--load-range", "0.01N:2N:5")
    assert d["normal_load"] == pytest.approx(np.linspace(0.01, 2, 5), rel=1e-12)
    d = _json("probe", "--probe-radius", "5mm", "--load-range", "0.01N:2N:5:log")
    assert d["normal_load"] == pytest.approx(np.geomspace(0.01, 2, 5), rel=1e-12)


@pytest.mark.parametrize(("kwargs", "fragment"), [
    ({"load": 1.0}, "'load': did you mean 'normal_load'"),
    ({"tip_raduis": 5e-6}, "did you mean 'tip_radius'"),
    ({"W12": 0.02}, "did you mean 'work_of_adhesion'"),
    ({"pressure_coefficient": 0.1}, "give shear_law='pressure' with it"),
    ({"shear_law": "pressure", "intrinsic_shear_strength": 1e5, "pressure_coeff": 0.1},
     "did you mean 'pressure_coefficient'"),
])
def test_unknown_keyword_suggests_the_name(kwargs, fragment):
    with pytest.raises(tf.InputError, match=fragment.replace("(", r"\(")):
        tf.predict(texture="R5-L20", **kwargs)


def test_kilonewton_load_on_a_fingerpad_is_invalid_with_its_reason():
    r = tf.predict(texture="R5-L20", normal_load=[1.0, 49.0, 51.0, 1000.0])
    grip = [any("above 50 N" in w for w in ws) for ws in r.warnings]
    assert grip == [False, False, True, True]
    assert not r.valid[2] and not r.valid[3]
    out = run("predict", "--texture", "R5-L20", "--load", "1kN")
    assert out.returncode == 0 and "valid: NO" in out.stdout and "above 50 N" in out.stdout


def test_a_tip_radius_of_metres_is_never_valid():
    for spacing in (50e-6, 10.0):
        r = tf.predict(tip_radius=5.0, spacing=spacing)
        assert not r.valid and any(w.startswith("invalid") for w in r.warnings)


def test_lists_of_texts_in_the_api():
    r = tf.predict(tip_radius=["2 um", "5um"], spacing="50 um", normal_load=["1 N", "500 mN"])
    ref = tf.predict(tip_radius=[2e-6, 5e-6], spacing=50e-6, normal_load=[1.0, 0.5])
    assert r.friction_coefficient == pytest.approx(ref.friction_coefficient, rel=1e-12)


@pytest.mark.parametrize("argv", [
    ["--load", "1N,1N"], ["--tip-radius", "5um,5um"], ["--work-of-adhesion", "20mN/m,20mN/m"],
    ["--loss-fraction", "0.5,0.5"], ["--hydration", "42AU,42AU"],
    ["--skin", "cleaned", "--hydration", "42AU,97AU"], ["--hydration", "10AU,20AU"],
])
def test_lists_of_equal_values_print_a_table(argv):
    """A list whose values (or whose derived inputs) are all equal is still a list of rows."""
    out = run("predict", "--texture", "R5-L20", *argv)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    start = next(i for i, ln in enumerate(lines) if ln.split()[-1:] == ["valid"])
    rows = lines[start + 1:start + 3]
    assert [r.split()[-1] in ("yes", "NO") for r in rows] == [True, True], lines
    # mu is the cell before the adhesion share (cells with units hold a space)
    mus = [float(r.split()[next(i for i, c in enumerate(r.split()) if c.endswith("%")) - 1])
           for r in rows]
    assert all(0.1 < m < 5 for m in mus)
    assert not lines[start + 3].split()[-1:] == ["yes"]       # two rows, not three


def test_constant_law_with_a_list_of_shear_strengths():
    d = _json("predict", "--texture", "R5-L20", "--shear-law", "constant", "--shear-strength",
              "1MPa,2MPa")
    ref = tf.predict(texture="R5-L20", shear_strength=[1e6, 2e6])
    assert d["friction_coefficient"] == pytest.approx(ref.friction_coefficient, rel=1e-12)
    api = tf.predict(texture="R5-L20", shear_law="constant", shear_strength=[1e6, 2e6])
    assert api.friction_coefficient == pytest.approx(ref.friction_coefficient, rel=1e-12)
    with pytest.raises(tf.InputError, match="intrinsic_shear_strength = .*one value per call"):
        tf.predict(texture="R5-L20", shear_law="pressure", intrinsic_shear_strength=[1e5, 2e5],
                   pressure_coefficient=0.1)


def test_json_keeps_a_list_input_a_list_in_both_paths():
    one_call = _json("predict", "--texture", "R5-L20", "--load", "1N,1N")
    per_row = _json("predict", "--texture", "R5-L20", "--countersurface-young-modulus",
                    "20MPa,30MPa", "--countersurface-poisson", "0.45", "--load", "1N,1N")
    assert one_call["inputs"]["normal_load"] == [1.0, 1.0]
    assert per_row["inputs"]["normal_load"] == [1.0, 1.0]
    probe = _json("probe", "--probe-radius", "2mm,5mm", "--load-range", "0.01N:2N:5")
    assert probe["loads"] == probe["normal_load"] and np.shape(probe["loads"]) == (2, 5)


@pytest.mark.parametrize(("argv", "flag"), [
    (["predict", "--texture", "R5-L20", "--load", "0.2N:5N:100000000"], "--load"),
    (["skin", "modulus", "--length-scale", "1um:1mm:200000"], "--length-scale"),
    (["probe", "--probe-radius", "1mm:10mm:5000", "--load-range", "0.01N:2N"],
     "--probe-radius"),
])
def test_huge_ranges_are_refused_before_they_are_made(argv, flag):
    out = run(*argv)
    assert out.returncode == 2 and flag in out.stderr and "tactile sweep" in out.stderr


def test_predict_surface_suggests_its_own_keywords():
    with pytest.raises(tf.InputError, match="not a parameter of predict_surface; 'detrnd': "
                                            "did you mean 'detrend'"):
        tf.predict_surface(sandpaper="P400", detrnd="slope")


@pytest.mark.parametrize("text", ["nan", "1N,nan", "1N,-inf", "inf"])
def test_a_bare_nan_or_inf_is_not_given_a_unit_in_the_example(text):
    out = run("predict", "--texture", "R5-L20", "--load", text)
    assert out.returncode == 2 and "is not a finite quantity" in out.stderr
    assert "nanN" not in out.stderr and "nan N" not in out.stderr and "infN" not in out.stderr


def test_a_list_of_countersurfaces_broadcasts_in_one_chain_call():
    """Young's moduli and Poisson ratios as arrays go through the chain at once (Eq 2.7 element
    by element), the same numbers as one call per countersurface; a mismatch names both."""
    e, nu = np.array([5e6, 50e6, 1e9]), np.array([0.45, 0.4, 0.3])
    r = tf.predict(texture="R5-L20", countersurface_young_modulus=["5 MPa", "50MPa", "1 GPa"],
                   countersurface_poisson_ratio=nu)
    singles = [tf.predict(texture="R5-L20", countersurface_young_modulus=ei,
                          countersurface_poisson_ratio=ni).friction_coefficient
               for ei, ni in zip(e, nu, strict=True)]
    assert r.friction_coefficient == pytest.approx(singles, rel=1e-12)
    assert r.inputs["countersurface_young_modulus"] == pytest.approx(e)
    assert all(any("countersurface other than" in w for w in ws) for ws in r.warnings)
    with pytest.raises(tf.InputError, match="countersurface_young_modulus .2,., "
                                            "countersurface_poisson_ratio .3,."):
        tf.predict(texture="R5-L20", countersurface_young_modulus=[1e6, 2e6],
                   countersurface_poisson_ratio=[0.4, 0.3, 0.2])
    with pytest.raises(tf.InputError, match="countersurface_young_modulus = -2e.06 Pa is out of "
                                            "range: expected > 0"):
        tf.predict(texture="R5-L20", countersurface_young_modulus=[1e6, -2e6],
                   countersurface_poisson_ratio=0.4)


def test_a_prediction_on_a_calibration_point_says_it_is_fitted():
    """The default calibration was fitted on the five dry textures of Ch 4.2 at 1 N: predict
    says so on those textures (mu there is fitted, not held out), and not elsewhere."""
    d = _json("predict", "--texture", "R5-L20")
    assert d["inputs"]["calibration_points"] == ["R5-L20 normal 1 N"]
    assert d["friction_coefficient"] == pytest.approx(0.48, abs=0.005)   # Ch 4.2's 0.48
    assert _json("predict", "--texture", "TPU1")["inputs"]["calibration_points"] == []
    given = _json("predict", "--texture", "R5-L20", "--shear-strength", "2MPa")
    assert "calibration_points" not in given["inputs"]
    out = run("predict", "--texture", "R2-L20", "--load", "1N,2N")
    assert "fitted, not held out: the calibration was fitted on R2-L20 normal 1 N" in out.stdout
    assert "fitted, not held out" not in run("predict", "--texture", "R20-L200").stdout
