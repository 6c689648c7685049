"""analyze, finger-profile, indentation and simulate on the command line."""

import csv
import json

import numpy as np

from tactile_friction.bodies import finger_preset
from tactile_friction.measurement import simulate_recording

from .reference import run_cli as run


def test_analyze_json_csv_and_outputs(tmp_path):
    files = []
    for k, seed in enumerate((1, 2, 3)):
        sim = simulate_recording(strokes=4, seed=seed, stick_slip_strokes=(1,) if k == 0 else ())
        files.append(str(sim.write_csv(tmp_path / f"rec{k}.csv", force_unit="mN")))
    before = [open(f, "rb").read() for f in files]
    out = run("analyze", *files, "--towards=-x", "--format", "json", "--output",
              str(tmp_path / "out"))
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    assert len(d["files"]) == 3 and "version" in d
    stroke_keys = {"index", "direction", "start_time", "end_time", "steady_start",
                   "steady_end", "friction_coefficient", "normal_load", "normal_load_sd",
                   "peak_friction_coefficient", "stick_slip_events"}
    for f in d["files"]:
        assert {"path", "strokes", "friction_coefficient", "friction_coefficient_sd",
                "warnings"} <= set(f)
        assert len(f["strokes"]) == 4 and stroke_keys <= set(f["strokes"][0])
        assert {s["direction"] for s in f["strokes"]} == {"towards", "away"}
    assert d["files"][0]["strokes"][1]["stick_slip_events"] >= 3
    assert d["repeats"]["friction_coefficient"] and "levels_off_at" in d["repeats"]
    assert [open(f, "rb").read() for f in files] == before              # inputs untouched
    rows = list(csv.DictReader(line for line in open(tmp_path / "out" / "strokes.csv")
                               if not line.startswith("#")))
    assert len(rows) == 12
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == [
        "analysis.json", "rec0.png", "rec1.png", "rec2.png", "strokes.csv",
        "tactile-manifest.json"]
    assert (tmp_path / "out" / "rec0.png").read_bytes()[:4] == b"\x89PNG"
    text = run("analyze", files[0], "--towards=-x")
    assert text.returncode == 0 and "stick-slip" in text.stdout and "Eq 3" in text.stdout
    c = run("analyze", files[0], "--format", "csv")
    assert c.stdout.splitlines()[0].startswith("file,index,direction")


def test_analyze_bad_file_writes_nothing(tmp_path):
    good = simulate_recording(strokes=2, seed=1).write_csv(tmp_path / "good.csv")
    bad = tmp_path / "bad.csv"
    bad.write_text("time [s],Fx [N],Fy [N],Fz [N]\n0,0,0,1\n0.01,0,zero,1\n0.02,0,0,1\n")
    out = run("analyze", str(good), str(bad), "--output", str(tmp_path / "o"))
    assert out.returncode == 2
    assert f"{bad}:3: non-numeric cell 'zero' in column 'Fy'" in out.stderr
    assert "Traceback" not in out.stderr
    assert not (tmp_path / "o").exists()


def test_finger_profile_to_predict(tmp_path):
    finger = finger_preset("thesis-index")
    f = np.array([0.25, 0.5, 1.0, 2.0, 4.0])
    ink = tmp_path / "ink.csv"
    ink.write_text("load [N],area [mm^2]\n" + "\n".join(
        f"{x},{finger.apparent_contact_area(x) * 1e6:.6f}" for x in f))
    toml = tmp_path / "me.toml"
    out = run("finger-profile", "--inkpad", str(ink), "--finger-radius", "11mm",
              "--ridge-widths", "300um,350um,400um", "--furrow-widths", "210um,245um,280um",
              "--output", str(toml), "--format", "json")
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    assert round(d["inkpad"]["modulus_exponent"], 2) == 2.56
    assert round(d["inkpad"]["modulus_at_1N"] / 1e3) == 47
    assert round(d["replica"]["ridge_density"] / 1e3, 2) == 1.68
    p1 = json.loads(run("predict", "--texture", "R5-L50", "--finger", str(toml), "--format",
                        "json").stdout)
    p0 = json.loads(run("predict", "--texture", "R5-L50", "--format", "json").stdout)
    assert abs(p1["friction_coefficient"] / p0["friction_coefficient"] - 1) < 1e-4


def test_indentation_command(tmp_path):
    r, e = 500e-6, 3.44e6
    d = np.linspace(0, 2e-6, 40)
    f = 4 / 3 * e * np.sqrt(r) * d**1.5
    curve = tmp_path / "ind.csv"
    curve.write_text("depth [um],load [mN]\n" + "\n".join(
        f"{x * 1e6:.6f},{y * 1e3:.9f}" for x, y in zip(np.r_[d, d[::-1][1:]],
                                                        np.r_[f, f[::-1][1:]], strict=True)))
    out = run("indentation", str(curve), "--tip", "sphere", "--tip-radius", "500um",
              "--format", "json")
    assert out.returncode == 0, out.stderr
    js = json.loads(out.stdout)
    assert abs(js["hertz_modulus"] / e - 1) < 1e-4
    assert abs(js["oliver_pharr_modulus"] / e - 1) < 0.02
    assert js["length_scale"] > 0 and len(js["model_band"]) == 2
    bad = run("indentation", str(curve), "--tip", "sphere")
    assert bad.returncode == 2 and "--tip-radius is required" in bad.stderr


def test_simulate_command(tmp_path):
    out = run("simulate", "--output", str(tmp_path / "s.csv"), "--strokes", "3", "--seed", "2",
              "--stick-slip", "1")
    assert out.returncode == 0, out.stderr
    truth = json.loads((tmp_path / "s.truth.json").read_text())
    assert len(truth["strokes"]) == 3 and truth["strokes"][1]["stick_slip"]
    an = json.loads(run("analyze", str(tmp_path / "s.csv"), "--towards=-x", "--format",
                        "json").stdout)
    got = [s["friction_coefficient"] for s in an["files"][0]["strokes"]]
    want = [s["friction_coefficient"] for s in truth["strokes"]]
    assert np.allclose(got[::2], want[::2], rtol=0.01)


def test_simulate_duration_and_sampling_rate(tmp_path):
    out = run("simulate", "--output", str(tmp_path / "d.csv"), "--duration", "30s",
              "--sampling-rate", "1kHz", "--seed", "4", "--stick-slip", "2", "--format", "json")
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    # the strokes repeat to fill 30 s: (30 s - 2 x 0.6 s settling) / 1.65 s per stroke
    assert d["strokes"] == 17 and d["samples"] == 30000 and d["sample_rate"] == 1000.0
    truth = json.loads((tmp_path / "d.truth.json").read_text())
    assert len(truth["strokes"]) == 17 and truth["strokes"][2]["stick_slip"]
    lines = [line for line in (tmp_path / "d.csv").read_text().splitlines()
             if not line.startswith("#")]
    assert len(lines) == 30001 and lines[3].startswith("0.002000,")
    an = json.loads(run("analyze", str(tmp_path / "d.csv"), "--towards=-x", "--format",
                        "json").stdout)
    got = an["files"][0]["strokes"]
    assert len(got) == 17 and [s["stick_slip"] for s in got].count(True) == 1 and got[2][
        "stick_slip"]


def test_simulate_refuses_strokes_with_duration(tmp_path):
    out = run("simulate", "--output", str(tmp_path / "x.csv"), "--duration", "1min",
              "--strokes", "3")
    assert out.returncode == 2
    assert "give either --strokes or --duration, not both" in out.stderr
    assert "Traceback" not in out.stderr and not (tmp_path / "x.csv").exists()
    bad = run("simulate", "--output", str(tmp_path / "x.csv"), "--sampling-rate", "100")
    assert bad.returncode == 2 and "--sampling-rate" in bad.stderr
