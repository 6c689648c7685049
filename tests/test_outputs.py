"""Nothing lost (issue 16, items 2-3): no output replaces an input, a file tactile did not write
is replaced only with --overwrite, a folder of outputs is moved into place as one set, and the
failures a user can cause are one-line errors with the conventions page's exit statuses."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from tactile_friction.cli import main
from tactile_friction.fileio import MANIFEST
from tactile_friction.measurement import simulate_recording


def run(capsys, *argv):
    status = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return status, out, err


def one_line(err: str) -> bool:
    return err.count("\n") == 1 and "Traceback" not in err


@pytest.fixture()
def rec(tmp_path):
    path = tmp_path / "rec.csv"
    simulate_recording(strokes=4, seed=2).write_csv(path)
    return path


def test_analyze_never_replaces_its_input(tmp_path, rec, capsys):
    d = tmp_path / "D"
    d.mkdir()
    inside = d / "strokes.csv"
    inside.write_bytes(rec.read_bytes())
    before = inside.read_bytes()
    status, _, err = run(capsys, "analyze", inside, "--output", d, "--towards=-x")
    assert status == 2 and "holds the input" in err and one_line(err)
    status, _, err = run(capsys, "analyze", inside, "--output", d, "--overwrite")
    assert status == 2 and inside.read_bytes() == before


def test_analyze_keeps_one_plot_per_recording(tmp_path, rec, capsys):
    files = []
    for day in ("day1", "day2"):
        (tmp_path / day).mkdir()
        f = tmp_path / day / "rec.csv"
        simulate_recording(strokes=4, seed=len(files) + 5).write_csv(f)
        files.append(f)
    out = tmp_path / "o"
    assert run(capsys, "analyze", *files, "--output", out)[0] == 0
    names = sorted(p.name for p in out.iterdir())
    assert names == sorted(["analysis.json", "day1_rec.png", "day2_rec.png", "strokes.csv",
                            MANIFEST])


def test_a_folder_tactile_did_not_write_needs_overwrite(tmp_path, rec, capsys):
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "thesis.tex").write_text("precious")
    status, _, err = run(capsys, "analyze", rec, "--output", mine)
    assert status == 2 and "--overwrite" in err and one_line(err)
    assert [p.name for p in mine.iterdir()] == ["thesis.tex"]
    assert run(capsys, "analyze", rec, "--output", mine, "--overwrite")[0] == 0
    assert not (mine / "thesis.tex").exists() and (mine / MANIFEST).exists()
    assert run(capsys, "analyze", rec, "--output", mine)[0] == 0       # ours now: replaced
    assert not list(tmp_path.glob(".*.tmp"))


def test_a_failed_write_leaves_the_old_set(tmp_path, rec, capsys, monkeypatch):
    out = tmp_path / "o"
    assert run(capsys, "analyze", rec, "--output", out)[0] == 0
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    import tactile_friction.measurement.plots as plots

    def broken(*a, **k):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(plots, "plot_recording", broken)
    status, _, err = run(capsys, "analyze", rec, "--output", out)
    assert status == 3 and "No space left" in err and one_line(err)
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
    assert not list(tmp_path.glob(".*.tmp"))


def test_single_file_outputs_follow_the_same_rule(tmp_path, rec, capsys):
    foreign = tmp_path / "notes.csv"
    foreign.write_text("my notes\n")
    status, _, err = run(capsys, "simulate", "--output", foreign, "--strokes", "2")
    assert status == 2 and "--overwrite" in err and foreign.read_text() == "my notes\n"
    assert run(capsys, "simulate", "--output", foreign, "--strokes", "2", "--overwrite")[0] == 0
    assert run(capsys, "simulate", "--output", foreign, "--strokes", "2")[0] == 0   # ours
    nc = tmp_path / "s.nc"
    nc.write_bytes(b"not a sweep")
    status, _, err = run(capsys, "sweep", "--tip-radius", "2um,5um", "--spacing", "50um",
                         "--output", nc)
    assert status == 2 and "--overwrite" in err and nc.read_bytes() == b"not a sweep"
    assert run(capsys, "sweep", "--tip-radius", "2um,5um", "--spacing", "50um", "--output",
               nc, "--overwrite")[0] == 0
    assert run(capsys, "sweep", "--tip-radius", "2um,5um", "--spacing", "50um", "--output",
               nc)[0] == 0                                                  # ours: replaced
    png = tmp_path / "fit.png"
    assert run(capsys, "fit", "--plot", png)[0] == 0
    assert run(capsys, "fit", "--plot", png)[0] == 0                        # a tactile PNG
    # an output that is an input of the same command
    status, _, err = run(capsys, "topography", rec, "--plot", rec, "--unit", "um", "--size",
                         "1mm")
    assert status == 2 and rec.read_bytes()[:1] == b"#"


def test_concurrent_sweeps_to_one_path_all_succeed(tmp_path):
    nc = tmp_path / "s.nc"
    cmd = [sys.executable, "-m", "tactile_friction", "sweep", "--tip-radius", "1um:20um:6",
           "--spacing", "20um", "--output", str(nc)]
    procs = [subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                              text=True) for _ in range(4)]
    errs = [p.communicate(timeout=120)[1] for p in procs]
    assert [p.returncode for p in procs] == [0, 0, 0, 0], errs
    import xarray as xr

    with xr.open_dataset(nc, engine="h5netcdf") as ds:
        assert ds.sizes["tip_radius"] == 6
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.nc"]          # no temporaries


@pytest.mark.parametrize("argv, status, match", [
    (["predict", "--texture", "R5-L50", "--samples", "100", "--seed=-1"], 2, "--seed"),
    (["predict", "--texture", "R5-L50", "--samples", "1000000000000"], 2, "--samples"),
    (["probe", "--probe-radius", "5mm", "--load-range", "0.1N:1N", "--points", "0"], 2,
     "--points"),
    (["design", "--target", "0.5", "--grid", "1"], 2, "--grid"),
    (["variability", "--texture", "R5-L20", "--samples", "1e12"], 2, "--samples"),
    (["predict", "--texture", "R5-L50", "--finger", "/dev/zero"], 2, "not a finger file"),
    (["predict", "--texture", "R5-L50", "--shear-law", "pressure",
      "--intrinsic-shear-strength", "1kPa"], 2, "--pressure-coefficient"),
    (["sweep", "--tip-radius", "5um", "--spacing", "20um"], 2, "swept axis"),
    (["simulate", "--output", "/proc/no/such/dir/x.csv"], 2, "/proc/no/such/dir/x.csv"),
    (["predict", "--colour", "red"], 2, "unrecognized arguments"),
])
def test_failures_are_one_line_errors(capsys, argv, status, match):
    code, _, err = run(capsys, *argv)
    assert code == status, err
    assert match in err and one_line(err), err


def test_output_path_that_is_a_folder_or_has_no_parent(tmp_path, capsys):
    code, _, err = run(capsys, "simulate", "--output", tmp_path, "--strokes", "2")
    assert code == 2 and one_line(err)
    code, _, err = run(capsys, "simulate", "--output", tmp_path / "no" / "x.csv")
    assert code == 2 and one_line(err) and str(tmp_path / "no" / "x.csv") in err


def test_non_finite_results_print_and_serialise(capsys):
    code, out, err = run(capsys, "predict", "--texture", "R5-L50", "--load=1e308N")
    assert code == 0 and "valid: NO" in out and err == ""
    code, out, _ = run(capsys, "predict", "--texture", "R5-L50", "--load=1e308N", "--format",
                       "json")

    def refuse(name):
        raise ValueError(f"non-standard JSON constant {name}")

    d = json.loads(out, parse_constant=refuse)
    # F_mu = mu F overflows at 1e308 N: a non-finite field is null; mu (finite, 1e45) is
    # flagged beyond any measured friction
    assert d["valid"] is False and d["friction_force"] is None
    assert any("not finite" in w for w in d["warnings"])
    assert any("friction coefficient above 5" in w for w in d["warnings"]), d["warnings"]


def test_sweep_over_the_shear_strength(capsys):
    code, out, err = run(capsys, "sweep", "--tip-radius", "5um", "--spacing", "20um",
                         "--shear-strength", "1MPa:3MPa:3", "--format", "json")
    assert code == 0, err
    d = json.loads(out)
    assert d["axes"]["shear_strength"] == [1e6, 2e6, 3e6]
    assert "shear_strength" not in d["fields"]


def test_manifest_records_the_set(tmp_path, rec, capsys):
    out = tmp_path / "o"
    assert run(capsys, "analyze", rec, "--output", out)[0] == 0
    m = json.loads((out / MANIFEST).read_text())
    assert sorted(m["files"]) == sorted(p.name for p in out.iterdir() if p.name != MANIFEST)
    assert m["command"].startswith("tactile analyze") and m["version"]
    assert Path(out / "analysis.json").exists()
