"""The command line (run in process, as ``tactile`` would run it): outputs, JSON keys, exit status
and errors."""

import json

import pytest

from .reference import JSON_KEYS
from .reference import run_cli as run


def test_predict_table_and_json():
    out = run("predict", "--texture", "R5-L50")
    assert out.returncode == 0, out.stderr
    assert "friction coefficient" in out.stdout and "adhesion part" in out.stdout
    js = run("predict", "--tip-radius", "5um", "--spacing", "50um", "--load", "1N",
             "--format", "json")
    d = json.loads(js.stdout)
    assert JSON_KEYS | {"version", "command"} <= set(d)
    assert d["inputs"]["tip_radius"] == pytest.approx(5e-6)
    assert d["command"].startswith("tactile predict")


def test_predict_options():
    d = json.loads(run("predict", "--texture", "R5-L20", "--skin", "hydrated",
                       "--shear-strength", "2MPa", "--loss-fraction", "0.3", "--format",
                       "json").stdout)
    assert d["inputs"]["work_of_adhesion"] == pytest.approx(0.1)
    assert d["inputs"]["shear_strength"] == pytest.approx(2e6)
    d = json.loads(run("predict", "--texture", "R5-L20", "--shear-law", "pressure",
                       "--intrinsic-shear-strength", "1kPa", "--pressure-coefficient", "0.8",
                       "--format", "json").stdout)
    assert d["inputs"]["shear_law"] == "pressure"


def test_skin_commands():
    d = json.loads(run("skin", "modulus", "--length-scale", "1um", "--format", "json").stdout)
    assert {"length_scale", "effective_modulus", "local_exponent", "inputs", "version"} <= set(d)
    assert round(d["effective_modulus"] / 1e6) == 1
    d = json.loads(run("skin", "modulus", "--length-scale", "1um:1mm:4", "--band", "--format",
                       "json").stdout)
    assert len(d["effective_modulus"]) == 4 and len(d["effective_modulus_min"]) == 4
    d = json.loads(run("skin", "contact", "--probe-radius", "8mm", "--load", "1N", "--format",
                       "json").stdout)
    assert {"contact_radius", "indentation", "effective_modulus", "inputs", "version"} <= set(d)
    assert 5e-3 < d["contact_radius"] < 7e-3


def test_probe_command():
    d = json.loads(run("probe", "--probe-radius", "7.8mm", "--load-range", "0.01N:2N",
                       "--skin", "cleaned", "--format", "json").stdout)
    assert {"loads", "apparent_contact_area", "real_contact_area", "friction_force",
            "exponent_n", "coefficient_k", "inputs", "version"} <= set(d)
    assert len(d["loads"]) == 50
    out = run("probe", "--case", "7")
    assert out.returncode == 0 and "n =" in out.stdout


@pytest.mark.parametrize("args, fragment", [
    (("predict", "--tip-radius", "5", "--spacing", "50um"), "--tip-radius = '5' has no unit"),
    (("predict", "--tip-radius", "5N", "--spacing", "50um"), "wrong dimension"),
    (("predict", "--tip-radius=-5um", "--spacing", "50um"), "out of range: expected > 0 m"),
    (("predict", "--tip-radius", "nan um", "--spacing", "50um"), "not a number"),
    (("predict", "--tip-radius", "inf um", "--spacing", "50um"), "out of range"),
    (("predict", "--texture", "R9"), "is unknown"),
    (("predict",), "give --tip-radius and --spacing"),
    (("skin", "modulus", "--length-scale", "1um", "--skin-preset", "sole"), "is unknown"),
    (("probe", "--case", "12"), "--case = 12 is unknown"),
    (("probe", "--probe-radius", "8mm", "--load-range", "2N:1N"), "STOP must be larger"),
])
def test_bad_input_exit_2_one_line_no_traceback(args, fragment):
    out = run(*args)
    assert out.returncode == 2
    assert "Traceback" not in out.stderr
    lines = [line for line in out.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and fragment in lines[0]


def test_help():
    out = run("--help")
    assert out.returncode == 0 and "predict" in out.stdout and "Examples" in out.stdout
    out = run("predict", "--help")
    assert "--tip-radius" in out.stdout and "--shear-law" in out.stdout
    assert run().returncode == 2                       # no command: usage, status 2
    out = run("skin")
    assert out.returncode == 2 and "modulus" in out.stderr
