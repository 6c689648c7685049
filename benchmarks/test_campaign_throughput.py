"""Throughput of the campaign store (issue 17, item 6).

Targets (absolute, on this 2-core kind of machine, reported with a baseline of the same run):

- adding 1,000 one-minute 100 Hz recordings (read, hash, analyse, features, one transaction)
  in under 60 s on one core, through ``tactile campaign add`` with a ``--metadata`` table;
  the baseline is the plain analysis of the same files
  (``read_recording`` + ``analyze_recording``), so the ratio is the cost of the store and the
  signal features on top of ``tactile analyze``;
- ``tactile campaign report`` on 10^5 strokes in under 2 s; the baseline is reading the same
  strokes from SQLite into pandas (``pandas.read_sql_query``).
"""

import contextlib
import io
import sqlite3
import time
from pathlib import Path

import numpy as np
import pytest

from tactile_friction.campaign.store import CampaignStore, RecordingEntry
from tactile_friction.cli import main
from tactile_friction.measurement import (
    AnalysisOptions,
    analyze_recording,
    read_recording,
    simulate_recording,
)

N_FILES = 1000
N_STROKES = 100_000


@pytest.fixture(scope="module")
def recordings(tmp_path_factory):
    folder = tmp_path_factory.mktemp("campaign")
    base = simulate_recording(duration=60.0, sample_rate=100.0, seed=1)
    rng = np.random.default_rng(2)
    files = []
    for i in range(N_FILES):          # one simulated minute, forces scaled per recording
        k = rng.uniform(0.8, 1.2)
        path = folder / f"rec_{i:04d}.csv"
        from tactile_friction.measurement import write_recording

        write_recording(path, base.time, base.fx * k, base.fy * k, base.fz,
                        position=base.position, comment=f"recording {i}")
        files.append(str(path))
    meta = folder / "conditions.csv"
    meta.write_text("file,subject,digit,sample,load [N],repeat\n" + "".join(
        f"{Path(f).name},S{i % 7},index,R5-L50,1,{i % 30 + 1}\n" for i, f in enumerate(files)))
    return folder, files, meta


def test_add_1000_one_minute_recordings(benchmark, recordings, throughput, tmp_path):
    folder, files, meta = recordings
    start = time.perf_counter()
    for f in files:
        analyze_recording(read_recording(f), AnalysisOptions(towards="-x"))
    baseline = time.perf_counter() - start
    counter = iter(range(10))

    def add():                      # the command a lab runs: options and a sidecar table
        db = tmp_path / f"bench{next(counter)}.db"
        with contextlib.redirect_stdout(io.StringIO()):
            status = main(["campaign", "add", str(db), *files, "--metadata", str(meta),
                           "--towards=-x"])
        return status, db

    status, db = benchmark.pedantic(add, rounds=1, iterations=1)
    assert status == 0
    with CampaignStore(db) as store:
        assert len(store.recordings()) == N_FILES
    seconds = benchmark.stats.stats.median
    throughput[f"campaign add of {N_FILES} one-minute 100 Hz recordings ({seconds:.1f} s; "
               "target < 60 s)"] = {
        "points_per_second": N_FILES / seconds, "ratio": seconds / baseline,
        "baseline": f"the plain analysis of the same files ({baseline:.1f} s)"}


@pytest.fixture(scope="module")
def big_store(tmp_path_factory):
    db = tmp_path_factory.mktemp("big") / "big.db"
    rng = np.random.default_rng(5)
    n_rec, per = N_STROKES // 10, 10
    digits = np.array(["index", "middle", "ring"])
    entries = []
    for r in range(n_rec):
        mu = rng.lognormal(np.log(0.4), 0.15, per)
        strokes = [{"stroke_index": k + 1, "direction": "towards" if k % 2 else "away",
                    "friction_coefficient": float(m), "normal_load": 1.0,
                    "stick_slip": bool(rng.random() < 0.1)} for k, m in enumerate(mu)]
        entries.append(RecordingEntry(
            path=f"r{r}.csv", sha256=f"{r:064x}", size=1, reader_options={},
            analysis_options={}, units={}, recording={}, strokes=strokes,
            conditions={"subject": f"S{r % 20}", "digit": str(digits[r % 3]),
                        "sample": f"T{r % 5}", "skin": "normal", "repeat": r % 30 + 1,
                        "hydration": float(rng.normal(42, 5))}))
    with CampaignStore(db) as store:
        store.add(entries)
    return db


def test_report_on_100k_strokes(benchmark, big_store, throughput):
    import pandas as pd

    start = time.perf_counter()
    with sqlite3.connect(big_store) as conn:
        frame = pd.read_sql_query("SELECT * FROM strokes", conn)
    baseline = time.perf_counter() - start
    assert len(frame) == N_STROKES

    def report():
        with contextlib.redirect_stdout(io.StringIO()) as out:
            status = main(["campaign", "report", str(big_store), "--by",
                           "subject,digit,sample,direction", "--format", "json"])
        return status, out.getvalue()

    status, text = benchmark.pedantic(report, rounds=5, iterations=1)
    assert status == 0 and '"groups"' in text
    seconds = benchmark.stats.stats.median
    throughput[f"campaign report on {N_STROKES} strokes ({seconds:.2f} s; target < 2 s)"] = {
        "points_per_second": N_STROKES / seconds, "ratio": seconds / baseline,
        "baseline": f"pandas.read_sql_query of the strokes ({baseline:.2f} s)"}


def test_variation_on_100k_strokes(benchmark, big_store, throughput):
    def variation():
        with contextlib.redirect_stdout(io.StringIO()):
            return main(["campaign", "variation", str(big_store), "--format", "json"])

    assert benchmark.pedantic(variation, rounds=1, iterations=1) == 0
    seconds = benchmark.stats.stats.median
    throughput[f"campaign variation on {N_STROKES} strokes ({seconds:.2f} s)"] = {
        "points_per_second": N_STROKES / seconds}
