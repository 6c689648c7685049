"""The campaign store (issue 17, item 1): schema, identity by content, one transaction per add
(a kill mid-add leaves the store as before), concurrent adds, forward migration."""

from __future__ import annotations

import os
import signal
import sqlite3
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest

from tactile_friction.campaign.conditions import (
    match_metadata,
    merge_conditions,
    parse_conditions,
    read_metadata,
)
from tactile_friction.campaign.ingest import analyse_files, file_digest, header_units
from tactile_friction.campaign.simulate import simulate_campaign
from tactile_friction.campaign.store import (
    SCHEMA_VERSION,
    STROKE_FIELDS,
    CampaignStore,
    StoreError,
)
from tactile_friction.measurement import (
    AnalysisOptions,
    ReaderOptions,
    analyze_recording,
    read_recording,
)
from tactile_friction.units import InputError

AOPTS = AnalysisOptions(towards="-x")
ROPTS = ReaderOptions()


@pytest.fixture(scope="module")
def campaign(tmp_path_factory):
    d = tmp_path_factory.mktemp("camp")
    return simulate_campaign(d, digits=("index", "ring"), repeats=4,
                             digit_effects={"ring": 0.3}, seed=3)


def _entries(files, conditions=None):
    conds = conditions or {}
    return analyse_files(list(files), lambda p: dict(conds), ROPTS, AOPTS)[0]


def test_add_stores_every_stroke_field_and_provenance(tmp_path, campaign):
    db = tmp_path / "c.db"
    entries = _entries(campaign.files[:2], parse_conditions({"subject": "S1", "load": "1N"}))
    with CampaignStore(db) as store:
        summary = store.add(entries, command="tactile campaign add test")
        assert [p for p, _ in summary.added] == list(campaign.files[:2])
        assert store.schema_version == SCHEMA_VERSION
        rows = store.stroke_rows(summary.added[0][1])
        rec = store.recordings()[0]
        mode = store.conn.execute("PRAGMA journal_mode").fetchone()[0]
    assert mode == "wal"
    an = analyze_recording(read_recording(campaign.files[0]), AOPTS)
    assert len(rows) == len(an.strokes)
    for row, s in zip(rows, an.strokes, strict=True):
        for k in STROKE_FIELDS:
            key = "index" if k == "stroke_index" else k
            want = getattr(s, key)
            got = row[k]
            if k == "slip_times":
                assert got is not None
                continue
            if isinstance(want, float) and not np.isfinite(want):
                assert got is None
            elif isinstance(want, bool):
                assert bool(got) is want
            elif want is None:
                assert got is None
            elif isinstance(want, str):
                assert got == want
            else:
                assert got == pytest.approx(want, rel=1e-12), k
    data = Path(campaign.files[0]).read_bytes()
    assert rec["sha256"] == file_digest(data)
    assert rec["subject"] == "S1" and rec["load"] == 1.0
    with sqlite3.connect(db) as conn:
        r = conn.execute("SELECT units, reader_options, package_version, command, size "
                         "FROM recordings WHERE id=1").fetchone()
    assert '"time": "s"' in r[0] and '"Fz": "N"' in r[0]
    assert '"fz_column": "Fz"' in r[1]
    assert r[2] and r[3] == "tactile campaign add test" and r[4] == len(data)


def test_same_content_twice_adds_nothing_and_says_so(tmp_path, campaign):
    db = tmp_path / "c.db"
    with CampaignStore(db) as store:
        store.add(_entries(campaign.files[:1]))
        copy = tmp_path / "copy.csv"
        copy.write_bytes(Path(campaign.files[0]).read_bytes())
        summary = store.add(_entries([copy, campaign.files[1], campaign.files[1]]))
        assert [p for p, _ in summary.added] == [campaign.files[1]]
        reasons = dict(summary.skipped)
        assert "already in the store" in reasons[str(copy)]
        assert campaign.files[0] in reasons[str(copy)]
        assert len(summary.skipped) == 2
        assert len(store.recordings()) == 2


def test_failed_add_is_rolled_back(tmp_path, campaign, monkeypatch):
    db = tmp_path / "c.db"
    with CampaignStore(db) as store:
        store.add(_entries(campaign.files[:1]))
    entries = _entries(campaign.files[1:4])

    class Boom(list):
        def __iter__(self):
            yield list.__getitem__(self, 0)
            raise RuntimeError("disk gone")

    bad = [entries[0], entries[1].__class__(**{**entries[1].__dict__,
                                               "strokes": Boom(entries[1].strokes)})]
    with CampaignStore(db) as store:
        with pytest.raises(RuntimeError):
            store.add(bad)
        assert len(store.recordings()) == 1
        assert store.conn.execute("SELECT count(*) FROM strokes").fetchone()[0] == \
            len(_entries(campaign.files[:1])[0].strokes)


_KILL_CHILD = textwrap.dedent("""
    import sys, time
    from tactile_friction.campaign.ingest import analyse_files
    from tactile_friction.campaign.store import CampaignStore
    from tactile_friction.measurement import AnalysisOptions, ReaderOptions
    entries, _ = analyse_files(sys.argv[2:], lambda p: {}, ReaderOptions(),
                               AnalysisOptions(towards="-x"))

    class Slow(list):
        def __iter__(self):
            for i, s in enumerate(list.__iter__(self)):
                if i == 1:
                    print("inside", flush=True)
                    time.sleep(60)
                yield s

    last = entries[-1]
    entries[-1] = type(last)(**{**last.__dict__, "strokes": Slow(last.strokes)})
    with CampaignStore(sys.argv[1]) as store:
        store.add(entries)
""")


def test_kill_mid_add_leaves_the_store_as_before(tmp_path, campaign):
    db = tmp_path / "c.db"
    with CampaignStore(db) as store:
        store.add(_entries(campaign.files[:1]))
    proc = subprocess.Popen([sys.executable, "-c", _KILL_CHILD, str(db),
                             *campaign.files[1:4]], stdout=subprocess.PIPE, text=True)
    try:
        assert proc.stdout.readline().strip() == "inside"     # in the open transaction
        # two recordings are inserted, the third is half-way through its strokes
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == -signal.SIGKILL
    with CampaignStore(db) as store:
        assert store.conn.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
        assert [r["path"] for r in store.recordings()] == [campaign.files[0]]
        n = store.conn.execute("SELECT count(*) FROM strokes").fetchone()[0]
    assert n == len(_entries(campaign.files[:1])[0].strokes)


def test_four_processes_adding_at_once_all_land(tmp_path, campaign):
    db = tmp_path / "c.db"
    files = list(campaign.files[:8])
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    procs = [subprocess.Popen([sys.executable, "-m", "tactile_friction", "campaign", "add",
                               str(db), *files[2 * i:2 * i + 2], "--towards=-x",
                               "--subject", f"P{i}"], env=env, stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True) for i in range(4)]
    outs = [p.communicate(timeout=120) for p in procs]
    assert [p.returncode for p in procs] == [0, 0, 0, 0], outs
    with CampaignStore(db) as store:
        recs = store.recordings()
    assert sorted(r["path"] for r in recs) == sorted(files)
    assert {r["path"]: r["subject"] for r in recs} == {
        f: f"P{i // 2}" for i, f in enumerate(files)}


def test_schema_migrates_forward_and_keeps_data(tmp_path):
    db = tmp_path / "old.db"
    with CampaignStore(db, upto=1) as store:
        assert store.schema_version == 1
        store.conn.execute(
            "INSERT INTO recordings (path, name, sha256, size, reader_options, "
            "analysis_options, units, added_at, package_version, warnings) VALUES "
            "('a.csv', 'a.csv', 'abc', 10, '{}', '{}', '{}', 'then', '0.0.1', '[]')")
        store.conn.execute("INSERT INTO conditions (recording_id, subject, updated_at) "
                           "VALUES (1, 'S9', 'then')")
        store.conn.execute("INSERT INTO strokes (recording_id, stroke_index, direction, "
                           "friction_coefficient, stick_slip) VALUES (1, 1, 'towards', 0.4, 0)")
        cols = [r[1] for r in store.conn.execute("PRAGMA table_info(strokes)")]
        assert "dominant_frequency" not in cols
    with CampaignStore(db) as store:
        assert store.schema_version == SCHEMA_VERSION == 2
        frame = store.strokes_frame()
        assert frame["subject"].tolist() == ["S9"]
        assert frame["friction_coefficient"].tolist() == [0.4]
        assert frame["dominant_frequency"].isna().all()
        assert store.recordings()[0]["speed"] is None


def test_newer_or_foreign_files_are_refused_untouched(tmp_path):
    db = tmp_path / "new.db"
    with CampaignStore(db) as store:
        store.conn.execute("UPDATE meta SET value='99' WHERE key='schema_version'")
    before = db.read_bytes()
    with pytest.raises(StoreError, match="schema version 99, newer"):
        CampaignStore(db)
    assert db.read_bytes() == before
    text = tmp_path / "notes.txt"
    text.write_text("hello")
    with pytest.raises(StoreError, match="not a campaign store"):
        CampaignStore(text)
    assert text.read_text() == "hello"
    other = tmp_path / "other.sqlite"
    with sqlite3.connect(other) as conn:
        conn.execute("CREATE TABLE x (a)")
    before = other.read_bytes()
    with pytest.raises(StoreError, match="not a campaign store"):
        CampaignStore(other)
    assert other.read_bytes() == before                 # not switched to WAL either
    with pytest.raises(StoreError, match="does not exist"):
        CampaignStore(tmp_path / "missing.db", create=False)
    with pytest.raises(StoreError, match="is a directory"):
        CampaignStore(tmp_path)


def test_find_by_content_path_or_unique_name(tmp_path, campaign):
    db = tmp_path / "c.db"
    with CampaignStore(db) as store:
        store.add(_entries(campaign.files[:2]))
        assert store.find(campaign.files[1])["path"] == campaign.files[1]
        assert store.find(Path(campaign.files[0]).name)["path"] == campaign.files[0]
        stranger = tmp_path / "stranger.csv"
        stranger.write_text("time [s],Fx [N],Fy [N],Fz [N]\n0,0,0,1\n")
        with pytest.raises(StoreError, match="no such recording"):
            store.find(stranger)
        with pytest.raises(StoreError, match="no such recording"):
            store.find("nothing.csv")
        # a file changed since it was added is found by its stored path, with a note
        changed = tmp_path / "changed.csv"
        changed.write_bytes(Path(campaign.files[2]).read_bytes())
        store.add(_entries([changed]))
        changed.write_bytes(changed.read_bytes() + b"# a comment added later\n")
        row, note = store.locate(changed)
        assert row["path"] == str(changed) and "content differs" in note


def test_conditions_parse_to_si_and_refuse_bad_values():
    c = parse_conditions({"subject": "S1", "digit": "Ring", "sample": "R5-L50", "skin": "dry",
                          "hydration": "42AU", "orientation": "30deg", "load": "1.5N",
                          "repeat": "3", "day": "2026-03-14", "speed": "10mm/s"})
    assert c["digit"] == "ring" and c["skin"] == "normal" and c["texture"] == "R5-L50"
    assert c["orientation"] == pytest.approx(np.pi / 6, rel=1e-12)
    assert (c["hydration"], c["load"], c["repeat"], c["speed"]) == (42.0, 1.5, 3, 0.01)
    assert parse_conditions({"sample": "my-foil"})["texture"] is None
    for bad, match in [({"digit": "toe"}, "--digit"), ({"skin": "wet"}, "wet"),
                       ({"hydration": "42"}, "no unit"), ({"orientation": "120deg"}, "90deg"),
                       ({"load": "-1N"}, "--load"), ({"repeat": "0"}, "--repeat"),
                       ({"repeat": "2.5"}, "--repeat"), ({"day": "14/03/2026"}, "--day"),
                       ({"day": "2026-3-4"}, "--day"), ({"subject": " "}, "--subject"),
                       ({"speed": "10mm"}, "--speed")]:
        with pytest.raises(InputError, match=match):
            parse_conditions(bad)


def test_metadata_sidecar_units_matching_and_conflicts(tmp_path):
    meta = tmp_path / "m.csv"
    meta.write_text("\ufefffile;digit;load [N];orientation;hydration [AU]\n"
                    "day1/a.csv;ring;1.5;30deg;55\nb.csv;index;2N;;\n", encoding="utf-8")
    rows = read_metadata(meta)
    assert rows["day1/a.csv"]["load"] == 1.5 and rows["b.csv"]["load"] == 2.0
    assert rows["day1/a.csv"]["hydration"] == 55.0 and "orientation" not in rows["b.csv"]
    found = match_metadata(["elsewhere/b.csv", "day1/a.csv", "c.csv"], rows)
    assert found["elsewhere/b.csv"] == rows["b.csv"]                     # by base name
    assert found["day1/a.csv"]["digit"] == "ring" and found["c.csv"] is None
    merged = merge_conditions("b.csv", {"subject": "S1"}, rows["b.csv"])
    assert merged == {"subject": "S1", "digit": "index", "load": 2.0}
    with pytest.raises(InputError, match="on the command line but"):
        merge_conditions("b.csv", {"digit": "ring"}, rows["b.csv"])
    # one base-name row cannot label two recordings of different folders
    with pytest.raises(InputError, match="matches 2 of the files given by base name"):
        match_metadata(["c/b.csv", "d/b.csv"], rows)
    two = tmp_path / "two.csv"
    two.write_text("file,digit\nx/r.csv,ring\ny/r.csv,index\n")
    with pytest.raises(InputError, match="matches 2 rows"):
        match_metadata(["z/r.csv"], read_metadata(two))
    assert match_metadata(["x/r.csv"], read_metadata(two))["x/r.csv"]["digit"] == "ring"
    bad = tmp_path / "bad.csv"
    bad.write_text("file,load [N]\na.csv,1\nb.csv,abc\n")
    with pytest.raises(InputError, match=r"bad.csv:3"):
        read_metadata(bad)
    bad.write_text("file,colour\na.csv,red\n")
    with pytest.raises(InputError, match="unknown column"):
        read_metadata(bad)
    bad.write_text("name,load\na.csv,1N\n")
    with pytest.raises(InputError, match="no 'file' column"):
        read_metadata(bad)
    bad.write_text("file,load\na.csv,1N,2\n")
    with pytest.raises(InputError, match=r"bad.csv:2: 3 cells"):
        read_metadata(bad)


def test_header_units_are_recorded_as_the_file_gives_them():
    data = b"# comment\ntime [ms];Fx [mN];Fy [mN];Fz [N]\n0;1;2;3\n"
    assert header_units(data) == {"time": "ms", "Fx": "mN", "Fy": "mN", "Fz": "N"}


def test_unreadable_file_adds_nothing(tmp_path, campaign, capsys):
    from tactile_friction.campaign.ingest import IngestError
    from tactile_friction.cli import main

    broken = tmp_path / "broken.csv"
    broken.write_text("time [s],Fx [N],Fy [N],Fz [N]\n0,0,0,1\n0.01,x,0,1\n")
    with pytest.raises(IngestError, match="nothing was added") as info:
        _entries([campaign.files[0], broken])
    assert "broken.csv:3" in str(info.value)
    db = tmp_path / "c.db"
    assert main(["campaign", "add", str(db), campaign.files[0], str(broken)]) == 2
    err = capsys.readouterr().err
    assert "broken.csv:3" in err and "nothing was added" in err
    with CampaignStore(db) as store:
        assert store.recordings() == []


def test_open_store_waits_for_a_writer(tmp_path, campaign):
    """A second writer waits for the first one's transaction instead of failing."""
    db = tmp_path / "c.db"
    CampaignStore(db).close()
    holder = sqlite3.connect(db, isolation_level=None)
    holder.execute("BEGIN IMMEDIATE")
    proc = subprocess.Popen([sys.executable, "-c", textwrap.dedent(f"""
        from tactile_friction.campaign.ingest import analyse_files
        from tactile_friction.campaign.store import CampaignStore
        from tactile_friction.measurement import AnalysisOptions, ReaderOptions
        e, _ = analyse_files([{campaign.files[0]!r}], lambda p: {{}}, ReaderOptions(),
                             AnalysisOptions(towards="-x"))
        with CampaignStore({str(db)!r}) as s:
            print(len(s.add(e).added))
    """)], stdout=subprocess.PIPE, text=True)
    time.sleep(1.5)
    assert proc.poll() is None            # waiting on the lock, not failed
    holder.execute("ROLLBACK")
    holder.close()
    out, _ = proc.communicate(timeout=60)
    assert out.strip() == "1" and proc.returncode == 0
