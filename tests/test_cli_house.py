"""The ``cli`` package: one error mapping, one provenance, one IO layer, one law registry."""

import errno
import json
import subprocess
import sys
import tomllib

import numpy as np
import pytest

import tactile_friction as tf
from tactile_friction.cli import build_parser, main
from tactile_friction.cli._output import jsonable, provenance
from tactile_friction.friction import SHEAR_LAWS
from tactile_friction.measurement import MeasurementFileError
from tactile_friction.measurement.io import parse_header_cell, read_columns

from .reference import run_cli as run
from .reference import run_cli_process


def test_python_dash_m_package_runs_the_command_line():
    out = subprocess.run([sys.executable, "-m", "tactile_friction", "--version"],
                         capture_output=True, text=True, timeout=60)
    assert out.returncode == 0 and out.stdout.strip() == f"tactile {tf.__version__}"
    # ``python -m tactile_friction.cli`` too, its status through sys.exit, and the same
    # status and streams as the in-process run the other CLI tests use
    for args in (("--version",), ("predict", "--texture", "R9")):
        real, here = run_cli_process(*args), run(*args)
        assert (real.returncode, real.stdout, real.stderr) == (
            here.returncode, here.stdout, here.stderr), args
    assert real.returncode == 2 and real.stderr.startswith("tactile: error: ")


def test_every_command_returns_its_status_from_a_run_function():
    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    for name, p in sub.choices.items():
        if name in ("skin", "campaign"):
            inner = next(a for a in p._actions if a.dest == f"{name}_command")
            runs = [q.get_default("run") for q in inner.choices.values()]
        else:
            runs = [p.get_default("run")]
        for fn in runs:
            assert callable(fn) and fn.__name__.startswith("run_"), name
            assert fn.__module__.startswith("tactile_friction.cli."), name


def test_exit_status_2_for_an_output_path_that_cannot_be_used(tmp_path, capsys):
    missing_parent = tmp_path / "no" / "such" / "dir"
    (tmp_path / "no").write_text("a file where a directory is needed")
    code = main(["simulate", "--output", str(missing_parent / "rec.csv"), "--strokes", "2"])
    err = capsys.readouterr().err
    assert code == 2 and err.startswith("tactile: error: ") and "Traceback" not in err


def _presets_running(monkeypatch, fn):
    """Make ``tactile presets`` run ``fn`` (the parser binds run functions at build time)."""
    original = build_parser

    def patched():
        p = original()
        sub = next(a for a in p._actions if a.dest == "command")
        sub.choices["presets"].set_defaults(run=fn)
        return p

    monkeypatch.setattr("tactile_friction.cli.build_parser", patched)


@pytest.mark.parametrize(("exc", "status"), [
    (PermissionError(errno.EACCES, "Permission denied", "/x/out.csv"), 3),
    (OSError(errno.ENOSPC, "No space left on device", "/x/out.csv"), 3),
    (MemoryError(), 3),
    (IsADirectoryError(errno.EISDIR, "Is a directory", "/x"), 2),
    (KeyboardInterrupt(), 130),
    (RuntimeError("kaput"), 70),
])
def test_failures_become_one_line_and_the_conventions_status(monkeypatch, capsys, exc, status):
    def fail(args):
        raise exc

    _presets_running(monkeypatch, fail)
    assert main(["presets"]) == status
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("tactile: ") and "Traceback" not in err
    if status == 70:
        assert "RuntimeError: kaput" in err and "bug" in err
    if isinstance(exc, OSError):
        assert "/x" in err


def test_json_is_standard_and_non_finite_values_are_null():
    assert jsonable({"a": np.array([1.0, np.nan, np.inf]), "b": (np.float64(2.5), np.int64(3)),
                     "c": np.bool_(True)}) == {"a": [1.0, None, None], "b": [2.5, 3], "c": True}
    out = run("predict", "--texture", "R5-L50", "--load", "1e308N", "--format", "json")
    assert "NaN" not in out.stdout and "Infinity" not in out.stdout
    json.loads(out.stdout)          # standard JSON (would raise on NaN with strict parsers)


def test_provenance_is_written_the_same_way_everywhere(tmp_path):
    """JSON on stdout, analysis.json, netCDF attributes and finger files: version + command."""
    import xarray as xr

    expected = provenance(["x"])
    assert set(expected) == {"version", "command"} and expected["version"] == tf.__version__
    rec = tmp_path / "rec.csv"
    assert run("simulate", "--output", str(rec), "--strokes", "4", "--seed", "1").returncode == 0
    assert run("analyze", str(rec), "--output", str(tmp_path / "out")).returncode == 0
    analysis = json.loads((tmp_path / "out" / "analysis.json").read_text())
    truth = json.loads(rec.with_suffix(".truth.json").read_text())
    nc = tmp_path / "s.nc"
    assert run("sweep", "--tip-radius", "2um,5um", "--spacing", "50um", "--shear-strength",
               "2MPa", "--output", str(nc)).returncode == 0
    with xr.open_dataset(nc, engine="h5netcdf") as ds:
        attrs = dict(ds.attrs)
    ink = tmp_path / "ink.csv"
    ink.write_text("load [N],area [mm^2]\n" + "\n".join(
        f"{f},{98.5 * f ** 0.36 * (1 + 0.01 * k)}" for k, f in enumerate([0.2, 0.5, 1, 2, 4])))
    toml = tmp_path / "me.toml"
    assert run("finger-profile", "--inkpad", str(ink), "--output", str(toml)).returncode == 0
    finger = tomllib.loads(toml.read_text())
    stdout = json.loads(run("presets", "--format", "json").stdout)
    csv_heads = [(tmp_path / "out" / "strokes.csv").read_text().splitlines()[:2],
                 rec.read_text().splitlines()[1:3]]     # after the 'simulated by' line
    for head, command in zip(csv_heads, ("tactile analyze", "tactile simulate"), strict=True):
        assert head[0] == f"# tactile-friction {tf.__version__}", head
        assert head[1].startswith(f"# command: {command}")
    for doc, command in ((analysis, "tactile analyze"), (truth, "tactile simulate"),
                         (attrs, "tactile sweep"), (finger, "tactile finger-profile"),
                         (stdout, "tactile presets")):
        assert doc["version"] == tf.__version__
        assert doc["command"].startswith(command)


def test_finger_file_is_accepted_wherever_a_finger_is_taken(tmp_path):
    from dataclasses import replace

    from tactile_friction.bodies import finger_preset, write_finger_file

    path = write_finger_file(tmp_path / "wide.toml",
                             replace(finger_preset("thesis-index"), name="wide", radius=14e-3))
    for args in (("predict", "--texture", "R5-L50", "--shear-strength", "2MPa"),
                 ("variability", "--texture", "R5-L50", "--samples", "20"),
                 ("sweep", "--tip-radius", "2um,5um", "--spacing", "50um", "--shear-strength",
                  "2MPa", "--output", str(tmp_path / "s.nc")),
                 ("fit", "--laws", "constant")):
        out = run(*args, "--finger", str(path), "--format", "json")
        assert out.returncode == 0, (args, out.stderr)
    out = run("predict", "--texture", "R5-L50", "--finger", str(path), "--format", "json")
    assert json.loads(out.stdout)["inputs"]["finger"] == "wide"


def test_shear_law_flags_come_from_the_registry():
    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    flags = {o for a in sub.choices["predict"]._actions for o in a.option_strings}
    for cls in SHEAR_LAWS.values():
        for p in cls.PARAMETERS:
            assert "--" + p.name.replace("_", "-") in flags
    law = next(a for a in sub.choices["predict"]._actions if a.dest == "shear_law")
    assert tuple(law.choices) == tuple(SHEAR_LAWS)


def test_shear_law_parameters_are_checked_against_the_law():
    out = run("predict", "--texture", "R5-L50", "--shear-law", "pressure",
              "--intrinsic-shear-strength", "1kPa")
    assert out.returncode == 2 and "--shear-law pressure needs --pressure-coefficient" in out.stderr
    out = run("predict", "--texture", "R5-L50", "--shear-law", "pressure", "--film-thickness",
              "20nm", "--intrinsic-shear-strength", "1kPa", "--pressure-coefficient", "0.8")
    assert out.returncode == 2 and "--film-thickness is not a parameter" in out.stderr
    out = run("predict", "--texture", "R5-L50", "--film-thickness", "20nm")
    assert out.returncode == 2 and "needs --shear-law" in out.stderr
    d = json.loads(run("predict", "--texture", "R5-L50", "--shear-law", "constant",
                       "--shear-strength", "2MPa", "--format", "json").stdout)
    e = json.loads(run("predict", "--texture", "R5-L50", "--shear-strength", "2MPa",
                       "--format", "json").stdout)
    assert d["friction_coefficient"] == e["friction_coefficient"]


def test_probe_json_says_normal_load():
    d = json.loads(run("probe", "--case", "6", "--points", "5", "--format", "json").stdout)
    assert len(d["normal_load"]) == 5 and d["loads"] == d["normal_load"]


# -- the one column reader --------------------------------------------------------------------


def test_header_cells_split_into_name_and_unit():
    assert parse_header_cell(" load [mN] ") == ("load", "mN")
    assert parse_header_cell("area (mm^2)") == ("area", "mm^2")
    assert parse_header_cell("texture") == ("texture", "")


def test_read_columns_reads_text_and_empty_cells(tmp_path):
    p = tmp_path / "d.csv"
    p.write_text("# comment\ntexture,tip_radius [um],normal_load [mN],friction_coefficient\n"
                 "R5-L20,,1000,0.5\n,5,500,0.4\n")
    values, lines = read_columns(
        p, {"texture": ("texture", ""), "tip_radius": ("tip_radius", "m"),
            "normal_load": ("normal_load", "N"), "mu": ("friction_coefficient", "")},
        text=("texture",), allow_empty=("tip_radius",))
    assert list(values["texture"]) == ["R5-L20", ""]
    assert np.isnan(values["tip_radius"][0]) and values["tip_radius"][1] == pytest.approx(5e-6)
    np.testing.assert_allclose(values["normal_load"], [1.0, 0.5])
    assert list(lines) == [3, 4]
    with pytest.raises(MeasurementFileError, match=r"d.csv:3: empty or non-numeric cell in "
                                                  r"column 'tip_radius'"):
        read_columns(p, {"tip_radius": ("tip_radius", "m")})


def test_fit_data_errors_name_the_line(tmp_path):
    from tactile_friction.calibration import load_fit_data

    p = tmp_path / "fit.csv"
    p.write_text("tip_radius [um],spacing [um],normal_load [N],friction_coefficient\n"
                 "5,20,1,0.5\n5,,1,0.4\n")
    with pytest.raises(MeasurementFileError, match=r"fit.csv:3: give a texture or both"):
        load_fit_data(p)
    p.write_text("texture,normal_load [N],friction_coefficient\nR5-L20,1,0.5\nR5-L50,1,-0.1\n")
    with pytest.raises(MeasurementFileError, match=r"fit.csv:3: friction_coefficient = -0.1"):
        load_fit_data(p)
    p.write_text("texture,normal_load [N],friction_coefficient\nR5-L20,1,0.5\nR99,1,0.4\n")
    with pytest.raises(MeasurementFileError, match=r"fit.csv:3: texture = 'R99' is unknown"):
        load_fit_data(p)
    p.write_text("texture,normal_load [N],friction_coefficient\nR5-L20,-1,0.5\n")
    with pytest.raises(MeasurementFileError, match=r"fit.csv:2: normal_load = -1 N is out of"):
        load_fit_data(p)
    p.write_text("texture,normal_load,friction_coefficient\nR5-L20,1,0.5\n")
    with pytest.raises(MeasurementFileError, match="'normal_load' has no unit"):
        load_fit_data(p)


def test_direction_filter_recomputes_the_recording_mean():
    from tactile_friction.measurement import (
        analyze_recording,
        simulate_recording,
        strokes_in_direction,
    )
    from tactile_friction.measurement.io import Recording

    sim = simulate_recording(strokes=6, friction_coefficient=0.4, seed=3)
    rec = Recording("sim", sim.time, sim.fx, sim.fy, sim.fz)
    an = analyze_recording(rec)
    assert strokes_in_direction(an, "all") is an
    kept = strokes_in_direction(an, "unknown")
    assert len(kept.strokes) == sum(s.direction == "unknown" for s in an.strokes)
    assert kept.friction_coefficient == pytest.approx(
        np.mean([s.friction_coefficient for s in kept.strokes]))
    assert "only 'unknown' strokes kept" in kept.warnings
    with pytest.raises(tf.InputError, match="direction = 'up'"):
        strokes_in_direction(an, "up")


def test_a_missing_output_folder_is_bad_input_named_by_its_path(tmp_path, capsys):
    target = tmp_path / "no" / "sub" / "p.png"
    assert main(["fit", "--laws", "constant", "--plot", str(target)]) == 2
    err = capsys.readouterr().err
    assert str(target) in err and ".tmp" not in err
    assert not (tmp_path / "no").exists()               # no folder tree was created
    (tmp_path / "isdir").mkdir()
    assert main(["fit", "--laws", "constant", "--plot", str(tmp_path / "isdir")]) == 2
    err = capsys.readouterr().err
    assert str(tmp_path / "isdir") in err and ".tmp" not in err


def test_predict_takes_every_law_by_name_with_its_parameters():
    from tactile_friction.friction import ConstantShear, PressureDependentShear

    for law in (ConstantShear(2e6), PressureDependentShear(1e3, 0.8)):
        by_name = tf.predict(texture="R5-L50", shear_law=law.name, **law.parameters())
        by_object = tf.predict(texture="R5-L50", shear_law=law)
        assert by_name.friction_coefficient == pytest.approx(by_object.friction_coefficient,
                                                             rel=1e-14)
    constant = tf.predict(texture="R5-L50", shear_strength=2e6)
    assert constant.friction_coefficient == pytest.approx(
        tf.predict(texture="R5-L50", shear_law="constant", shear_strength="2 MPa")
        .friction_coefficient, rel=1e-14)


def test_a_sweep_without_a_swept_axis_and_a_foreign_json_are_bad_input(tmp_path):
    out = run("sweep", "--tip-radius", "5um", "--spacing", "50um", "--output",
              str(tmp_path / "s.nc"))
    assert out.returncode == 2 and "at least one swept axis" in out.stderr
    (tmp_path / "l.json").write_text("[1, 2]")
    out = run("fit", str(tmp_path / "l.json"), "--texture", "R5-L20")
    assert out.returncode == 2 and "not 'tactile analyze --format json' output" in out.stderr


def test_unknown_names_in_results_and_writers_are_input_errors(tmp_path):
    from tactile_friction.calibration import compare_laws
    from tactile_friction.measurement.io import write_recording

    res = compare_laws(laws=("constant",))
    with pytest.raises(tf.InputError, match="law = 'pressure' was not fitted"):
        res.law("pressure")
    with pytest.raises(tf.InputError, match="force_unit = 'kN' is unknown"):
        write_recording(tmp_path / "r.csv", [0, 1], [0, 0], [0, 0], [1, 1], force_unit="kN")
    assert not (tmp_path / "r.csv").exists()
