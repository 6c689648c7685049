"""Throughput of the measurement analysis (issue #4): at least one hour of 100 Hz recording
analysed per second of wall time (read + segment + measure), reported as a number and as the
ratio to a per-line Python ``csv`` reader of the same file timed in the same run."""

import csv

import pytest

from tactile_friction.measurement import (
    AnalysisOptions,
    analyze_recording,
    read_recording,
    simulate_recording,
)


@pytest.fixture(scope="module")
def hour_file(tmp_path_factory):
    sim = simulate_recording(strokes=2200, seed=7, stick_slip_strokes=range(0, 2200, 7))
    path = tmp_path_factory.mktemp("bench") / "hour.csv"
    sim.write_csv(path, force_unit="mN")
    return path, float(sim.time[-1])


def _analyse(path):
    return analyze_recording(read_recording(path), AnalysisOptions(towards="-x"))


def _csv_baseline(path):
    rows = []
    with open(path, newline="") as fh:
        reader = csv.reader(line for line in fh if not line.startswith("#"))
        next(reader)
        for row in reader:
            rows.append([float(v) for v in row])
    return rows


def test_analysis_baseline_csv_reader(benchmark, hour_file, throughput):
    path, seconds = hour_file
    benchmark.pedantic(_csv_baseline, args=(path,), rounds=2, iterations=1)
    throughput["per-line csv reader (baseline)"] = {
        "points_per_second": seconds * 100 / benchmark.stats.stats.median}


def test_analysis_hour_per_second(benchmark, hour_file, throughput):
    path, seconds = hour_file
    res = benchmark.pedantic(_analyse, args=(path,), rounds=3, iterations=1, warmup_rounds=1)
    assert len(res.strokes) == 2200
    rate = seconds * 100 / benchmark.stats.stats.median
    hours_per_second = seconds / 3600 / benchmark.stats.stats.median
    benchmark.extra_info["recording_hours_per_second"] = hours_per_second
    info = {"points_per_second": rate,
            "target": f">= 1 h of recording per s; {hours_per_second:.2f} h/s"}
    base = throughput.get("per-line csv reader (baseline)")
    if base:
        info["ratio"] = rate / base["points_per_second"]
        info["baseline"] = "a per-line Python csv reader that only parses the file"
    throughput["analyze (read + strokes), 100 Hz samples"] = info
