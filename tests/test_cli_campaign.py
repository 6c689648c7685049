"""``tactile campaign`` on the command line (issue 17, items 2, 4, 5): in process, except where
the process boundary is what is tested (test_campaign_store.py)."""

from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd
import pytest

from tactile_friction.campaign.simulate import simulate_campaign
from tactile_friction.campaign.store import CampaignStore
from tactile_friction.cli import main
from tactile_friction.fileio import MANIFEST


def run(capsys, *argv):
    status = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return status, out, err


@pytest.fixture(scope="module")
def sim(tmp_path_factory):
    d = tmp_path_factory.mktemp("sim")
    return simulate_campaign(d, digits=("index", "middle", "ring"), samples=("R5-L50", "foil"),
                             repeats=3, digit_effects={"ring": 0.3}, seed=7)


@pytest.fixture()
def store(tmp_path, sim, capsys):
    db = tmp_path / "lab.db"
    status, out, err = run(capsys, "campaign", "add", db, *sim.files, "--metadata",
                           sim.metadata, "--towards=-x", "--speed", "10mm/s")
    assert status == 0, err
    return db


def test_add_reports_and_is_idempotent(tmp_path, sim, store, capsys):
    before = {f: open(f, "rb").read() for f in sim.files}
    status, out, err = run(capsys, "campaign", "add", store, *sim.files[:2], "--towards=-x",
                           "--format", "json")
    assert status == 0, err
    d = json.loads(out)
    assert d["added"] == [] and len(d["skipped"]) == 2
    assert all("already in the store" in s["reason"] for s in d["skipped"])
    assert {f: open(f, "rb").read() for f in sim.files} == before       # inputs untouched
    status, out, _ = run(capsys, "campaign", "list", store, "--format", "json")
    recs = json.loads(out)["recordings"]
    assert len(recs) == len(sim.files) == 18
    truth = {t["file"]: t for t in sim.truth}
    for r in recs:
        t = truth[r["path"].rsplit("/", 1)[-1]]
        assert (r["digit"], r["sample"], r["repeat"], r["load"]) == (t["digit"], t["sample"],
                                                                     t["repeat"], 1.0)
        assert r["hydration"] == pytest.approx(t["hydration"], abs=0.005)
        assert r["texture"] == ("R5-L50" if t["sample"] == "R5-L50" else None)
        assert r["speed"] == pytest.approx(0.01)


def test_report_statistics_equal_an_independent_computation(store, capsys):
    status, out, err = run(capsys, "campaign", "report", store, "--by", "digit,direction",
                           "--format", "json")
    assert status == 0, err
    d = json.loads(out)
    with CampaignStore(store) as s:
        frame = s.strokes_frame()
    assert len(d["groups"]) == 6
    for g in d["groups"]:
        sel = frame[(frame.digit == g["digit"]) & (frame.direction == g["direction"])]
        mu = sel.friction_coefficient.to_numpy()
        rec_means = [sel[sel.recording == r].friction_coefficient.mean()
                     for r in sorted(set(sel.recording))]
        assert g["strokes"] == mu.size and g["recordings"] == len(rec_means) == 6
        assert g["mean"] == pytest.approx(mu.mean(), rel=1e-12)
        assert g["sd"] == pytest.approx(np.std(mu, ddof=1), rel=1e-12)
        assert g["sd_of_recording_means"] == pytest.approx(np.std(rec_means, ddof=1),
                                                           rel=1e-12)
        assert g["cv"] == pytest.approx(np.std(mu, ddof=1) / mu.mean(), rel=1e-12)
        assert g["stick_slip_share"] == pytest.approx(sel.stick_slip.astype(float).mean())
    _, out, _ = run(capsys, "campaign", "report", store, "--by", "digit", "--population-sd",
                    "--format", "json")
    for g in json.loads(out)["groups"]:
        mu = frame[frame.digit == g["digit"]].friction_coefficient.to_numpy()
        assert g["sd"] == pytest.approx(np.std(mu, ddof=0), rel=1e-12)
    ring = [g for g in json.loads(out)["groups"] if g["digit"] == "ring"][0]
    index = [g for g in json.loads(out)["groups"] if g["digit"] == "index"][0]
    # the simulated ring-finger effect, exp(0.3) = 1.35, within the noise of 6 recordings
    assert ring["mean"] / index["mean"] == pytest.approx(math.exp(0.3), rel=0.08)


def test_report_table_hydration_bins_and_bad_factor(store, capsys):
    status, out, _ = run(capsys, "campaign", "report", store, "--by", "hydration")
    assert status == 0 and "AU" in out and "SD of rec. means" in out
    _, out, _ = run(capsys, "campaign", "report", store, "--by", "hydration", "--format",
                    "json")
    d = json.loads(out)
    assert d["hydration_bin"] == 10.0
    assert all(g["hydration"] % 10 == 0 for g in d["groups"])
    assert sum(g["recordings"] for g in d["groups"]) == 18
    status, _, err = run(capsys, "campaign", "report", store, "--by", "colour")
    assert status == 2 and "factor 'colour' is unknown" in err and "\n" == err[-1]
    assert err.count("\n") == 1


def test_predict_puts_the_model_beside_the_measurement(store, capsys):
    status, out, err = run(capsys, "campaign", "report", store, "--by", "sample,skin",
                           "--predict", "--format", "json")
    assert status == 0, err
    d = json.loads(out)
    preds = {p["sample"]: p for p in d["predictions"]}
    assert preds["foil"]["predicted"] is None and "not a texture preset" in preds["foil"]["note"]
    p = preds["R5-L50"]
    from tactile_friction.api import predict

    with CampaignStore(store) as s:
        frame = s.strokes_frame()
    sel = frame[frame["sample"] == "R5-L50"]
    hyd = sel.groupby("recording").hydration.first().mean()
    want = predict(texture="R5-L50", normal_load=sel.normal_load.mean(), skin="normal",
                   hydration=hyd)
    assert p["predicted"] == pytest.approx(float(want.friction_coefficient), rel=1e-12)
    assert p["adhesion_friction_coefficient"] + p["deformation_friction_coefficient"] == \
        pytest.approx(p["predicted"], rel=1e-9)
    rec_means = sel.groupby("recording").friction_coefficient.mean()
    assert p["sd_basis"] == "recording means"
    assert p["residual_sd"] == pytest.approx((sel.friction_coefficient.mean() - p["predicted"])
                                             / rec_means.std(ddof=1), rel=1e-9)
    assert p["held_out"] is True and "held out" in d["predictions_note"]


def test_report_output_directory_is_one_set(tmp_path, store, capsys):
    out_dir = tmp_path / "report"
    status, _, err = run(capsys, "campaign", "report", store, "--by", "sample,skin",
                         "--predict", "--output", out_dir)
    assert status == 0, err
    names = sorted(p.name for p in out_dir.iterdir())
    assert names == sorted([MANIFEST, "groups.csv", "group_means.png", "parity.png",
                            "predictions.csv", "report.html", "report.json"])
    assert (out_dir / "group_means.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    html = (out_dir / "report.html").read_text()
    assert "held out" in html and "R5-L50" in html
    groups = pd.read_csv(out_dir / "groups.csv", comment="#")
    assert list(groups.columns[:2]) == ["sample", "skin"] and len(groups) == 2
    manifest = json.loads((out_dir / MANIFEST).read_text())
    assert "report.json" in manifest["files"] and manifest["command"].startswith("tactile")
    # written by tactile: replaced whole on a second run
    status, _, _ = run(capsys, "campaign", "report", store, "--by", "digit", "--output",
                       out_dir)
    assert status == 0 and not (out_dir / "predictions.csv").exists()
    # a folder tactile did not write is refused without --overwrite, and left alone
    other = tmp_path / "mine"
    other.mkdir()
    (other / "thesis.tex").write_text("precious")
    status, _, err = run(capsys, "campaign", "report", store, "--by", "digit", "--output",
                         other)
    assert status == 2 and "--overwrite" in err
    assert [p.name for p in other.iterdir()] == ["thesis.tex"]
    # a folder that holds the store is never replaced
    status, _, err = run(capsys, "campaign", "report", store, "--by", "digit", "--output",
                         store.parent, "--overwrite")
    assert status == 2 and "holds the input" in err and store.exists()
    assert not list(tmp_path.glob(".*.tmp"))


def test_set_changes_conditions_and_dependent_features(store, sim, capsys):
    first = sim.files[0]
    with CampaignStore(store) as s:
        row = s.find(first)
        before = s.stroke_rows(row["id"])
    assert all(r["expected_fundamental"] == pytest.approx(r["sliding_speed"] / 50e-6)
               for r in before)
    status, out, err = run(capsys, "campaign", "set", store, first, "--sample", "R2-L20",
                           "--skin", "damp")
    assert status == 0, err
    with CampaignStore(store) as s:
        rec = [r for r in s.recordings() if r["id"] == row["id"]][0]
        after = s.stroke_rows(row["id"])
    assert (rec["sample"], rec["texture"], rec["skin"]) == ("R2-L20", "R2-L20", "damp")
    assert rec["digit"] == "index"                                        # kept
    for b, a in zip(before, after, strict=True):
        assert a["expected_fundamental"] == pytest.approx(a["sliding_speed"] / 20e-6)
        assert a["fundamental_above_nyquist"] == 1
        assert a["dominant_frequency"] == b["dominant_frequency"]        # the signal's own
    status, _, err = run(capsys, "campaign", "set", store, "nothing.csv", "--skin", "damp")
    assert status == 2 and "no such recording" in err
    status, _, err = run(capsys, "campaign", "set", store, first)
    assert status == 2 and "at least one condition" in err


def test_features_are_stored_with_the_strokes(store, capsys):
    with CampaignStore(store) as s:
        frame = s.strokes_frame(spectra=True)
    r5 = frame[frame["sample"] == "R5-L50"]
    # position column: measured speed near the simulated 10 mm/s; 10 mm/s / 50 um = 200 Hz,
    # above the 50 Hz Nyquist frequency of 100 Hz sampling
    assert r5.sliding_speed.to_numpy() == pytest.approx(0.010, rel=0.03)
    assert (r5.speed_source == "position").all()
    assert r5.expected_fundamental.to_numpy() == pytest.approx(200.0, rel=0.03)
    assert r5.fundamental_above_nyquist.all()
    assert r5.nyquist_frequency.to_numpy() == pytest.approx(50.0, rel=1e-9)
    foil = frame[frame["sample"] == "foil"]
    assert foil.expected_fundamental.isna().all() and not foil.fundamental_above_nyquist.any()
    spec = np.frombuffer(frame.spectrum.iloc[0], dtype="<f4")
    assert spec.size > 3 and np.all(spec[np.isfinite(spec)] >= 0)
    assert (frame.dominant_frequency.dropna() < 50.0).all()


def test_export_parquet_and_csv(tmp_path, store, capsys):
    pq = tmp_path / "strokes.parquet"
    status, _, err = run(capsys, "campaign", "export", store, "--output", pq)
    assert status == 0, err
    back = pd.read_parquet(pq)
    with CampaignStore(store) as s:
        frame = s.strokes_frame()
    assert len(back) == len(frame) == 18 * 6
    assert back.friction_coefficient.to_numpy() == pytest.approx(
        frame.friction_coefficient.to_numpy(), rel=0, abs=0)
    import pyarrow.parquet as papq

    meta = papq.read_schema(pq).metadata
    assert meta[b"tactile_command"].startswith(b"tactile campaign export")
    csv_path = tmp_path / "strokes.csv"
    status, _, _ = run(capsys, "campaign", "export", store, "--output", csv_path)
    assert status == 0
    text = csv_path.read_text()
    assert text.startswith("# tactile-friction")
    assert len(pd.read_csv(csv_path, comment="#")) == len(frame)
    status, _, err = run(capsys, "campaign", "export", store, "--output", tmp_path / "s.xlsx")
    assert status == 2 and ".parquet or .csv" in err


def test_bad_inputs_are_one_line_errors(tmp_path, sim, capsys):
    db = tmp_path / "x.db"
    cases = [
        (["campaign", "add", db, sim.files[0], "--digit", "toe"], "--digit"),
        (["campaign", "add", db, sim.files[0], "--orientation", "30"], "e.g. 30deg"),
        (["campaign", "add", db, sim.files[0], "--day", "yesterday"], "--day"),
        (["campaign", "add", db, tmp_path / "missing.csv"], "no such file"),
        (["campaign", "add", db, sim.files[0], "--subject", "A", "--metadata",
          sim.metadata, "--digit", "thumb"], "on the command line but"),
        (["campaign", "report", tmp_path / "none.db", "--by", "digit"], "does not exist"),
        (["campaign", "add", tmp_path, sim.files[0]], "is a directory"),
    ]
    for argv, match in cases:
        status, _, err = run(capsys, *argv)
        assert status == 2, (argv, err)
        assert match in err and err.count("\n") == 1, (argv, err)
    assert not db.exists() or CampaignStore(db).recordings() == []


@pytest.fixture(scope="module")
def effects_store(tmp_path_factory):
    """A campaign simulated under known effects: a ring-finger effect of +0.3 in ln mu (Paper
    E Sec 3.2: the ring finger is higher), a hydration slope of 0.01 per AU in ln mu, added
    through the command line with its sidecar table."""
    d = tmp_path_factory.mktemp("effects")
    sim = simulate_campaign(d, digits=("index", "middle", "ring"), repeats=12,
                            digit_effects={"middle": 0.05, "ring": 0.3}, hydration_slope=0.01,
                            hydration_sd=10.0, recording_sd=0.04, seed=11)
    db = d / "effects.db"
    assert main(["campaign", "add", str(db), *sim.files, "--metadata", sim.metadata,
                 "--towards=-x"]) == 0
    return db, sim


def test_variation_recovers_the_simulated_finger_and_hydration_effects(effects_store, capsys):
    db, sim = effects_store
    status, out, err = run(capsys, "campaign", "variation", db, "--format", "json")
    assert status == 0, err
    d = json.loads(out)
    vc = d["variance_components"]
    # the digit variance the data hold: the sample variance of the three effects (and the
    # recording noise on top); the estimate within 2 of its standard errors
    effects = np.array([0.0, 0.05, 0.3])
    present = np.var(effects, ddof=1)
    assert abs(vc["variances"]["digit"] - present) < 2 * vc["standard_errors"]["digit"]
    assert vc["shares"]["digit"] > 0.5 and vc["shares"]["direction"] < 0.05
    # recording noise 0.04 plus what the hydration slope adds between recordings
    # (0.01/AU x 10 AU = 0.1): not a recorded categorical factor, so in "recording"
    between = 0.04 ** 2 + (0.01 * np.std([t["hydration"] for t in sim.truth], ddof=1)) ** 2
    assert abs(vc["variances"]["recording"] - between) < 3 * vc["standard_errors"]["recording"]
    hy = d["hydration_correlation"]["overall"]
    mu = np.array([t["mu"] for t in sim.truth])
    # d mu / d AU = 0.01 mu on average; within 3 SE (the digit effects add scatter, so the
    # overall correlation is modest: r = 0.31 over 36 recordings in this seeded case)
    assert abs(hy["slope"] - 0.01 * mu.mean()) < 3 * hy["slope_se"]
    assert hy["slope"] > hy["slope_se"] and hy["pearson_r"] > 0


def test_variation_recovers_a_repeat_trend(tmp_path, capsys):
    sim = simulate_campaign(tmp_path, repeats=30, repeat_amplitude=0.25, repeat_decay=6.0,
                            recording_sd=0.02, seed=5)
    db = tmp_path / "repeats.db"
    assert main(["campaign", "add", str(db), *sim.files, "--metadata", sim.metadata,
                 "--towards=-x"]) == 0
    capsys.readouterr()
    out_dir = tmp_path / "var"
    status, out, err = run(capsys, "campaign", "variation", db, "--format", "json",
                           "--output", out_dir)
    assert status == 0, err
    tr = json.loads(out)["repeat_trend"]
    assert tr["model"] == "exponential"
    # mu = 0.4 (1 + 0.25 exp(-(k-1)/6)): plateau 0.4, amplitude 0.1, k0 = 6
    assert abs(tr["plateau"] - 0.4) < 3 * tr["plateau_se"]
    assert abs(tr["amplitude"] - 0.1) < 3 * tr["amplitude_se"]
    assert abs(tr["decay_repeats"] - 6.0) < 3 * tr["decay_repeats_se"]
    assert tr["levels_off"] and 12 <= tr["levels_off_at"] <= 26      # "after about 20"
    names = sorted(p.name for p in out_dir.iterdir())
    assert names == sorted([MANIFEST, "hydration.png", "repeat_trend.png",
                            "variance_shares.png", "variation.json"])
    status, out, _ = run(capsys, "campaign", "variation", db)
    assert status == 0 and "repeat trend (Paper E Fig 10, exponential)" in out


def test_outputs_never_replace_inputs_and_need_overwrite(tmp_path, sim, capsys):
    """Review findings: export over a recording or a foreign file, a report folder holding
    the recordings, a failed add leaving an empty store."""
    recs = tmp_path / "recs"
    recs.mkdir()
    rec = recs / "r.csv"
    rec.write_bytes(open(sim.files[0], "rb").read())
    db = tmp_path / "o.db"
    assert run(capsys, "campaign", "add", db, rec, "--towards=-x")[0] == 0
    before = rec.read_bytes()
    status, _, err = run(capsys, "campaign", "export", db, "--output", rec)
    assert status == 2 and "is an input" in err and rec.read_bytes() == before
    notes = tmp_path / "notes.csv"
    notes.write_text("my notes\n")
    status, _, err = run(capsys, "campaign", "export", db, "--output", notes)
    assert status == 2 and "--overwrite" in err and notes.read_text() == "my notes\n"
    assert run(capsys, "campaign", "export", db, "--output", notes, "--overwrite")[0] == 0
    assert run(capsys, "campaign", "export", db, "--output", notes)[0] == 0   # ours now
    status, _, err = run(capsys, "campaign", "report", db, "--by", "digit", "--output", recs,
                         "--overwrite")
    assert status == 2 and "holds the input" in err and rec.read_bytes() == before
    status, _, err = run(capsys, "campaign", "report", db, "--by", "digit", "--output", "")
    assert status == 2 and "--output is empty" in err
    broken = tmp_path / "broken.csv"
    broken.write_text("time [s],Fx [N]\n0,1\n")
    fresh = tmp_path / "fresh.db"
    assert run(capsys, "campaign", "add", fresh, broken)[0] == 2
    assert not fresh.exists()


def test_select_orientation_groups_and_null_reasons(tmp_path, sim, capsys):
    db = tmp_path / "s.db"
    for deg, f in zip(("30deg", "30.04deg", "45deg"), sim.files[:3], strict=True):
        assert run(capsys, "campaign", "add", db, f, "--towards=-x", "--orientation", deg,
                   "--subject", "A" if deg != "45deg" else "B")[0] == 0
    _, out, _ = run(capsys, "campaign", "report", db, "--by", "orientation", "--format", "json")
    groups = json.loads(out)["groups"]
    assert [round(math.degrees(g["orientation"]), 6) for g in groups] == [30.0, 45.0]
    assert groups[1]["sd_of_recording_means"] is None
    assert any("sd_of_recording_means" in w for w in groups[1]["warnings"])
    _, out, _ = run(capsys, "campaign", "report", db, "--by", "subject", "--select",
                    "orientation=45deg", "--format", "json")
    assert [g["subject"] for g in json.loads(out)["groups"]] == ["B"]
    status, _, err = run(capsys, "campaign", "report", db, "--by", "subject", "--select",
                         "colour=red")
    assert status == 2 and "--select" in err
