"""Readers of load-cell recordings: canonical CSV, other layouts, and malformed files."""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tactile_friction.measurement import (
    MeasurementFileError,
    ReaderOptions,
    read_recording,
    simulate_recording,
)

GOOD = "time [s],Fx [N],Fy [N],Fz [N]\n" + "\n".join(
    f"{i * 0.01:.2f},{0.1 * np.sin(i / 5):.4f},0.01,{1.0 + 0.01 * i:.3f}" for i in range(50))


def write(tmp_path, text, name="rec.csv"):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_canonical_round_trip_mN_and_position(tmp_path):
    sim = simulate_recording(strokes=2, seed=1)
    p = sim.write_csv(tmp_path / "r.csv", force_unit="mN", with_position=True)
    rec = read_recording(p)
    np.testing.assert_allclose(rec.fz, sim.fz, atol=1e-9)
    np.testing.assert_allclose(rec.fx, sim.fx, atol=1e-9)
    np.testing.assert_allclose(rec.position, sim.position, atol=1e-9)
    assert rec.sample_interval == pytest.approx(0.01)


def test_input_file_is_not_modified(tmp_path):
    p = write(tmp_path, GOOD)
    before = p.read_bytes(), p.stat().st_mtime_ns
    read_recording(p)
    assert (p.read_bytes(), p.stat().st_mtime_ns) == before


def test_other_layout_through_options(tmp_path):
    text = "# exported by a DAQ\n\nt;Force X;Force Y;Normal\n" + "\n".join(
        f"{i * 10};{100 + i};0;{1000 + i}" for i in range(20))
    opts = ReaderOptions(delimiter=";", time_column="t", fx_column="Force X",
                         fy_column="Force Y", fz_column="Normal",
                         units={"time": "ms", "Fx": "mN", "Fy": "mN", "Fz": "mN"})
    rec = read_recording(write(tmp_path, text), opts)
    assert rec.time[1] == pytest.approx(0.01)
    assert rec.fz[0] == pytest.approx(1.0) and rec.fx[1] == pytest.approx(0.101)


def test_whitespace_and_tab_delimiters(tmp_path):
    tab = GOOD.replace(",", "\t")
    assert read_recording(write(tmp_path, tab, "t.tsv")).fz.size == 50
    ws = "time(s) Fx(N) Fy(N) Fz(N)\n" + "\n".join(f"{i * 0.01} 0.1 0 1" for i in range(10))
    assert read_recording(write(tmp_path, ws, "w.txt")).fz.size == 10


@pytest.mark.parametrize("mutate, line, fragment", [
    (lambda t: t.replace("Fz [N]", "Fn [N]"), 1, "missing column 'Fz'"),
    (lambda t: t.replace("Fz [N]", "Fz"), 1, "has no unit"),
    (lambda t: t.replace("Fz [N]", "Fz [furlong]"), 1, "unknown unit 'furlong'"),
    (lambda t: t.replace("Fx [N]", "Fx [s]"), 1, "unknown unit 's'"),
    (lambda t: t.replace("0.05,", "0.05x,", 1), 7, "non-numeric"),
    (lambda t: t.replace("\n0.10,", "\n0.10,,0.01,1.1\n#", 1), 12, "non-numeric"),
    (lambda t: t.replace("0.20,", "0.01,", 1), 22, "time does not increase"),
    (lambda t: "\n".join(line for line in t.split("\n") if not line.startswith(
        tuple(f"0.3{i}," for i in range(10)))), 32, "gap in the sampling"),
    (lambda t: t.replace(",1.100\n", ",250.0\n", 1), 12, "saturated sensor"),
])
def test_malformed_file_names_line_and_problem(tmp_path, mutate, line, fragment):
    p = write(tmp_path, mutate(GOOD))
    with pytest.raises(MeasurementFileError) as err:
        read_recording(p)
    assert err.value.line == line, str(err.value)
    assert fragment in str(err.value)
    assert str(err.value).startswith(f"{p}:{line}: ")


def test_gaps_and_saturation_can_be_warnings(tmp_path):
    text = "\n".join(line for line in GOOD.split("\n") if not line.startswith(
        ("0.30,", "0.31,"))).replace(",1.100\n", ",250.0\n", 1)
    rec = read_recording(write(tmp_path, text), ReaderOptions(allow_gaps=True,
                                                             allow_saturation=True))
    assert len(rec.warnings) == 2 and "line 32" in rec.warnings[0]


def test_comments_keep_file_line_numbers(tmp_path):
    text = "# a\n# b\n" + GOOD.replace("0.05,", "0.05x,", 1)
    with pytest.raises(MeasurementFileError) as err:
        read_recording(write(tmp_path, text))
    assert err.value.line == 9


def test_missing_and_empty_files(tmp_path):
    with pytest.raises(MeasurementFileError, match="no such file"):
        read_recording(tmp_path / "nope.csv")
    with pytest.raises(MeasurementFileError, match="empty file"):
        read_recording(write(tmp_path, "# only a comment\n"))
    with pytest.raises(MeasurementFileError, match="fewer than two data rows"):
        read_recording(write(tmp_path, "time [s],Fx [N],Fy [N],Fz [N]\n0,0,0,1\n"))


cell = st.one_of(st.floats(allow_nan=False, allow_infinity=False, width=32).map(
    lambda v: f"{v:.4g}"), st.sampled_from(["", "nan", "x", "1e", "--1", "1,2", " "]))


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(rows=st.lists(st.lists(cell, min_size=1, max_size=6), min_size=0, max_size=8),
       header=st.sampled_from(["time [s],Fx [N],Fy [N],Fz [N]", "time [s],Fx [mN],Fz [N]",
                               "time,Fx [N],Fy [N],Fz [N]", "a,b,c", ""]))
def test_reader_never_crashes_on_garbage(tmp_path, rows, header):
    """Any input either reads or raises MeasurementFileError with a line number or file."""
    text = header + "\n" + "\n".join(",".join(r) for r in rows)
    p = write(tmp_path, text, "fuzz.csv")
    try:
        rec = read_recording(p)
    except MeasurementFileError as exc:
        assert str(exc).startswith(str(p))
        assert exc.line is None or 1 <= exc.line <= text.count("\n") + 1
    else:
        assert rec.time.size >= 2
        assert np.all(np.diff(rec.time) > 0)
        assert np.all(np.isfinite(rec.fz))


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(n=st.integers(3, 40), bad=st.data())
def test_single_bad_cell_is_located(tmp_path, n, bad):
    rows = [f"{i * 0.01:.2f},0.1,0.0,1.0" for i in range(n)]
    k = bad.draw(st.integers(0, n - 1))
    col = bad.draw(st.integers(1, 3))
    cells = rows[k].split(",")
    cells[col] = bad.draw(st.sampled_from(["abc", "", "1..2"]))
    rows[k] = ",".join(cells)
    p = write(tmp_path, "time [s],Fx [N],Fy [N],Fz [N]\n" + "\n".join(rows), "one.csv")
    with pytest.raises(MeasurementFileError) as err:
        read_recording(p)
    assert err.value.line == k + 2


def test_hydration_column_is_read_and_reported(tmp_path):
    from tactile_friction.measurement import AnalysisOptions, analyze_recording

    sim = simulate_recording(strokes=2, seed=1)
    lines = ["time [s],Fx [N],Fy [N],Fz [N],hydration [AU]"] + [
        f"{t:.2f},{x:.6g},{y:.6g},{z:.6g},{42 + (i % 3)}" for i, (t, x, y, z) in enumerate(
            zip(sim.time, sim.fx, sim.fy, sim.fz, strict=True))]
    rec = read_recording(write(tmp_path, "\n".join(lines)))
    assert rec.hydration is not None and rec.hydration.min() == 42
    an = analyze_recording(rec, AnalysisOptions(towards="-x"))
    assert 42 < an.hydration < 44 and an.as_json()["hydration"] == an.hydration
    plain = read_recording(sim.write_csv(tmp_path / "p.csv"))
    assert plain.hydration is None
