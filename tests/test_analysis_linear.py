"""Analysis linear in the recording's length (the performance issue): the reader parses data
rows in one pass of the C parser and finds line numbers only for messages, with exactly the
results of the line-by-line rules; the stroke analysis works block by block and stroke by
stroke, with the results of the whole-recording formulas. No timings are asserted here (the
benchmarks report them)."""

import io as _io
import re

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tactile_friction.measurement import (
    AnalysisOptions,
    MeasurementFileError,
    Recording,
    analyze_recording,
    read_recording,
    simulate_recording,
)
from tactile_friction.measurement import io as mio
from tactile_friction.measurement import strokes as mst
from tactile_friction.units import InputError

# --- the reader -------------------------------------------------------------------------------

def reference_read_columns(path, columns, *, delimiter=None, units=None, optional=(), text=(),
                           allow_empty=(), min_rows=2):
    """The rules of the reader, line by line (the implementation before the fast parse)."""
    import pandas as pd

    units = units or {}
    raw, _ = mio._decode_text(path.read_bytes(), path)      # UTF-8, UTF-16 (BOM), Latin-1
    lines = raw.splitlines()
    content = [i for i, line in enumerate(lines)
               if line.strip() and not line.lstrip().startswith("#")]
    if not content:
        raise MeasurementFileError(path, None, "empty file: no header row")
    header_line = content[0] + 1
    delim, parsed, where, scales = mio._header_columns(path, lines[content[0]], header_line,
                                                       columns, delimiter, units, optional, text)
    data_index = np.array(content[1:], dtype=np.int64)
    if data_index.size < max(min_rows, 1):
        raise MeasurementFileError(path, header_line + 1, "no data rows" if not data_index.size
                                   else f"fewer than {mio._COUNT.get(min_rows, min_rows)} data "
                                   "rows")
    width = len(parsed)
    for i in data_index:            # a non-blank cell beyond the header's is refused
        cells = lines[i].split(delim) if delim else lines[i].split()
        if len(cells) > width and any(c.strip() for c in cells[width:]):
            raise MeasurementFileError(path, int(i) + 1, f"{len(cells)} cells where the "
                                       f"header has {width}")
    body = "\n".join(lines[i] for i in data_index)
    text_cols = {where[k] for k in text if k in where}
    usecols = sorted(set(where.values()))
    try:
        frame = pd.read_csv(_io.StringIO(body), sep=delim if delim else r"\s+", header=None,
                            usecols=usecols, engine="c" if delim else "python",
                            dtype={c: (str if c in text_cols else float) for c in usecols},
                            skip_blank_lines=False, na_filter=True)
    except (ValueError, pd.errors.ParserError):
        frame = None
    if frame is not None and not set(usecols) <= set(frame.columns):
        frame = None                    # (the first rows shorter than the header)
    if frame is None or frame.shape[0] != data_index.size:
        width = len(parsed)
        for i in data_index:
            cells = lines[i].split(delim) if delim else lines[i].split()
            if len(cells) < width:
                raise MeasurementFileError(path, int(i) + 1, f"{len(cells)} cells where the "
                                           f"header has {width}")
            for idx in where.values():
                cell = cells[idx].strip()
                if idx in text_cols or not cell:
                    continue
                try:
                    v = float(cell)
                except ValueError:
                    raise MeasurementFileError(path, int(i) + 1, f"non-numeric cell {cell!r} "
                                               f"in column {parsed[idx][0]!r}") from None
                if np.isnan(v):
                    raise MeasurementFileError(path, int(i) + 1, "empty or non-numeric cell "
                                               f"in column {parsed[idx][0]!r}")
        raise MeasurementFileError(path, None, "could not be parsed as a delimited table")
    out = {}
    for key, idx in where.items():
        column = frame[idx]
        if idx in text_cols:
            out[key] = column.fillna("").str.strip().to_numpy(dtype=str)
            continue
        values = column.to_numpy(dtype=float)
        bad = np.flatnonzero(np.isnan(values))
        if bad.size and key not in allow_empty:
            raise MeasurementFileError(path, int(data_index[bad[0]]) + 1, "empty or "
                                       f"non-numeric cell in column {parsed[idx][0]!r}")
        out[key] = values * scales[key]
    for key in optional:
        out.setdefault(key, None)
    return out, data_index + 1


def outcome(read, path, **kw):
    try:
        values, lines = read(path, **kw)
    except MeasurementFileError as exc:
        return "error", str(exc)
    return ("ok", {k: None if v is None else v.tolist() for k, v in values.items()},
            [int(x) for x in lines])


HEADERS = ["time [s],Fx [N],Fy [N],Fz [N]", "time [s];Fx [mN];Fy [mN];Fz [mN]",
           "time [s]\tFx [N]\tFy [N]\tFz [N]", "time(s) Fx(N) Fy(N) Fz(N)",
           "texture,load [N],mu", "time [s],Fz [N],note"]
CELLS = ["1", "2.5", "-0.7", "1e3", " 3 ", "", " ", "nan", "NA", "x", "1e", "inf", "4#x", '"5"',
         '"', "µ", "\x0c", "\x1f", "0x1"]
NOISE_LINES = ["", "   ", "\t", "# a comment", "  # indented comment", "#", "\x0c", "µ"]


@st.composite
def delimited_files(draw):
    header = draw(st.sampled_from(HEADERS))
    delim = next((d for d in (",", ";", "\t") if d in header), " ")
    width = len(header.split(delim)) if delim != " " else len(header.split())
    lines = draw(st.lists(st.sampled_from(NOISE_LINES), max_size=2)) + [header]
    t = 0.0
    for _ in range(draw(st.integers(0, 9))):
        kind = draw(st.integers(0, 9))
        if kind == 0:
            lines.append(draw(st.sampled_from(NOISE_LINES)))
            continue
        t += 0.01
        if kind <= 6:
            cells = [f"{t:.2f}"] + [f"{draw(st.floats(-3, 3)):.3f}" for _ in range(width - 1)]
        else:
            cells = draw(st.lists(st.sampled_from(CELLS), min_size=1, max_size=width + 1))
        lines.append(delim.join(cells))
    newline = draw(st.sampled_from(["\n", "\n", "\r\n", "\r"]))
    text = newline.join(lines) + draw(st.sampled_from(["", newline]))
    data = (draw(st.sampled_from(["", "\ufeff"])) + text).encode()
    if draw(st.integers(0, 30)) == 0:
        data += b"\xff"                     # not UTF-8
    return data


COLUMN_SETS = [
    dict(columns={"t": ("time", "s"), "x": ("Fx", "N"), "z": ("Fz", "N")}),
    dict(columns={"t": ("time", "s"), "z": ("Fz", "N"), "note": ("note", "")}, text=("note",),
         optional=("note",)),
    dict(columns={"texture": ("texture", ""), "load": ("load", "N"), "mu": ("mu", "")},
         text=("texture",), allow_empty=("mu",), min_rows=1),
]


@settings(max_examples=400, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=delimited_files(), which=st.integers(0, len(COLUMN_SETS) - 1),
       block=st.sampled_from([1, 2, 3, 7, 64, 1 << 18]))
def test_fast_reader_gives_the_line_by_line_result(tmp_path, monkeypatch, data, which, block):
    """Values, line numbers and error messages equal those of the line-by-line rules for
    any file: comments and blank lines among the data, CRLF or CR line ends, quotes, '#' in
    a cell, form feeds, non-ASCII and non-UTF-8 bytes, and scans that cut lines anywhere."""
    monkeypatch.setattr(mio, "_SCAN_BYTES", block)
    path = tmp_path / "f.csv"
    path.write_bytes(data)
    kw = COLUMN_SETS[which]
    assert repr(outcome(mio.read_columns, path, **kw)) == repr(
        outcome(reference_read_columns, path, **kw))         # (repr: NaN equals NaN)


def canonical(tmp_path, crlf=False, comments=False, rows=3000):
    sim = simulate_recording(strokes=4, seed=2)
    path = sim.write_csv(tmp_path / "rec.csv", force_unit="mN", with_position=True)
    text = path.read_text()
    if comments:        # comment lines and blank lines among the data rows
        lines = text.splitlines()
        for k in range(len(lines) - 1, 3, -97):
            lines[k:k] = ["# marker", "", "   "]
        text = "\n".join(lines) + "\n"
    if crlf:
        text = text.replace("\n", "\r\n")
    path.write_bytes(text.encode())
    return path, sim


@pytest.mark.parametrize("crlf, comments", [(False, False), (True, False), (False, True),
                                            (True, True)])
def test_recordings_take_the_fast_path_and_count_no_lines(tmp_path, monkeypatch, crlf,
                                                          comments):
    """A recording (provenance comments, units in the header, CRLF, comments and blank lines
    among the rows) is parsed in one pass; the file's line numbers are not worked out."""
    path, sim = canonical(tmp_path, crlf, comments)

    def refuse(*args, **kwargs):
        raise AssertionError("not on the fast path")

    monkeypatch.setattr(mio, "_read_table_by_lines", refuse)
    monkeypatch.setattr(mio, "_content_lines", refuse)
    monkeypatch.setattr(mio, "_locate_in_file", refuse)
    rec = read_recording(path)
    np.testing.assert_allclose(rec.fz, sim.fz, atol=1e-9)
    np.testing.assert_allclose(rec.position, sim.position, atol=1e-9)
    assert rec.sample_interval == pytest.approx(0.01)


@pytest.mark.parametrize("comments", [False, True])
def test_late_bad_cells_are_located_without_the_line_by_line_reader(tmp_path, monkeypatch,
                                                                    comments):
    path, _ = canonical(tmp_path, comments=comments)
    lines = path.read_text().splitlines()
    monkeypatch.setattr(mio, "_read_table_by_lines", lambda *a, **k: pytest.fail("slow path"))
    k = len(lines) - 5
    cells = lines[k].split(",")
    for bad, message in (("12.x5", "non-numeric cell '12.x5' in column 'Fy'"),
                         ("", "empty or non-numeric cell in column 'Fy'"),
                         ("nan", "empty or non-numeric cell in column 'Fy'")):
        cells[2] = bad
        path.write_text("\n".join(lines[:k] + [",".join(cells)] + lines[k + 1:]) + "\n")
        with pytest.raises(MeasurementFileError) as err:
            read_recording(path)
        assert err.value.line == k + 1 and message in str(err.value)
    # an error found after the parse (time going back) names its line as well
    cells = lines[k].split(",")
    cells[0] = "0.0"
    path.write_text("\n".join(lines[:k] + [",".join(cells)] + lines[k + 1:]) + "\n")
    with pytest.raises(MeasurementFileError, match="time does not increase") as err:
        read_recording(path)
    assert err.value.line == k + 1


def test_read_columns_keeps_its_api(tmp_path):
    path, _ = canonical(tmp_path, comments=True)
    values, lines = mio.read_columns(path, {"t": ("time", "s"), "z": ("Fz", "N"),
                                            "h": ("hydration", "")}, optional=("h",))
    text = path.read_text().splitlines()
    assert isinstance(lines, np.ndarray) and lines.size == values["t"].size
    assert values["h"] is None
    for i in (0, 1, 500, lines.size - 1):
        assert float(text[lines[i] - 1].split(",")[0]) == pytest.approx(values["t"][i])


def test_one_column_read_under_two_keys_is_scaled_once_per_key(tmp_path):
    p = tmp_path / "two.csv"
    p.write_text("time [s],load [mN]\n0,1000\n0.01,2000\n")
    values, _ = mio.read_columns(p, {"t": ("time", "s"), "a": ("load", "N"),
                                     "b": ("load", "N")})
    assert values["a"].tolist() == values["b"].tolist() == [1.0, 2.0]
    values["a"][0] = 5.0
    assert values["b"][0] == 1.0


def test_write_recording_streams_the_same_text(tmp_path, monkeypatch):
    sim = simulate_recording(strokes=2, seed=4)
    monkeypatch.setattr(mio, "_WRITE_ROWS", 7)
    path = mio.write_recording(tmp_path / "w.csv", sim.time, sim.fx, sim.fy, sim.fz,
                               position=sim.position, force_unit="mN", comment="a\nb")
    buf = _io.StringIO()
    buf.write("# a\n# b\n")
    np.savetxt(buf, np.column_stack([sim.time, sim.fx * 1e3, sim.fy * 1e3, sim.fz * 1e3,
                                     sim.position * 1e3]), delimiter=",", comments="",
               header="time [s],Fx [mN],Fy [mN],Fz [mN],position [mm]",
               fmt=["%.6f"] + ["%.9g"] * 4)
    assert path.read_text() == buf.getvalue()


def test_median_and_percentile_are_numpys():
    rng = np.random.default_rng(3)
    for n in (1, 2, 4095, 4096, 5000, 20001):
        for x in (np.diff(np.round(np.arange(n + 1) * 0.01, 6)), rng.standard_normal(n),
                  rng.integers(0, 3, n).astype(float), np.zeros(n)):
            assert mio._median(x.copy()) == np.median(x)
            assert mst._percentile_90(np.abs(x)) == np.percentile(np.abs(x), 90)


# --- the stroke analysis ----------------------------------------------------------------------

def long_recording(seconds=900.0, rate=100.0):
    sim = simulate_recording(duration=seconds, sample_rate=rate, seed=11,
                             stick_slip_strokes=range(1, 1000, 9))
    return sim, Recording("long", sim.time, sim.fx, sim.fy, sim.fz, None)


def assert_same_analysis(a, b, rtol=1e-9):
    assert len(a.strokes) == len(b.strokes) and a.warnings == b.warnings
    for x, y in zip(a.strokes, b.strokes, strict=True):
        assert (x.direction, x.stick_slip, x.stick_slip_events) == (
            y.direction, y.stick_slip, y.stick_slip_events)
        for name in ("start_time", "end_time", "friction_coefficient", "normal_load",
                     "peak_friction_coefficient", "friction_rate", "stick_slip_amplitude",
                     "stick_slip_frequency"):
            assert getattr(x, name) == pytest.approx(getattr(y, name), rel=rtol, abs=1e-12)
        np.testing.assert_allclose(x.slip_times, y.slip_times, rtol=1e-12)


def test_the_block_size_does_not_change_the_result(monkeypatch):
    _, rec = long_recording(120.0)
    whole = analyze_recording(rec, AnalysisOptions(towards="-x"))
    assert any(s.stick_slip for s in whole.strokes)
    for block in (97, 1000, 4096):
        monkeypatch.setattr(mst, "_BLOCK", block)
        assert_same_analysis(whole, analyze_recording(rec, AnalysisOptions(towards="-x")))


def test_per_stroke_work_is_on_the_strokes_own_samples(monkeypatch):
    """The strokes are measured on their own samples (steady window and a margin), in blocks:
    the samples handled are fewer than the recording's, whatever its length."""
    _, rec = long_recording(600.0)
    seen = []
    original = mst._measure_group

    def spy(rec_, opt, loaded, ks, e0, e1, *args):
        seen.append(int((e1[ks] - e0[ks]).sum()))
        return original(rec_, opt, loaded, ks, e0, e1, *args)

    monkeypatch.setattr(mst, "_measure_group", spy)
    monkeypatch.setattr(mst, "_BLOCK", 5000)
    res = analyze_recording(rec, AnalysisOptions(towards="-x"))
    assert len(seen) >= 4 and max(seen) <= 5000 + 200
    assert sum(seen) < 0.6 * rec.time.size
    assert sum(s.stick_slip for s in res.strokes) >= 30


def test_strokes_late_in_a_long_recording_are_measured_as_early_ones():
    """The same strokes after two hours without load give the same results: time is taken
    from each stroke's steady start, so the trend of mu keeps its digits (sums of squared
    times since the start of the recording did not)."""
    sim, rec = long_recording(60.0)
    rest = np.arange(1, 720_001) * 0.01
    zero = np.zeros(rest.size)
    late = Recording("late", np.concatenate([rest - rest[-1] - 0.01 + rec.time[0], rec.time])
                     + 7200.0, np.concatenate([zero, rec.fx]),
                     np.concatenate([zero, rec.fy]), np.concatenate([zero, rec.fz]))
    a = analyze_recording(rec, AnalysisOptions(towards="-x"))
    b = analyze_recording(late, AnalysisOptions(towards="-x"))
    assert len(a.strokes) == len(b.strokes) > 20
    for x, y in zip(a.strokes, b.strokes, strict=True):
        assert y.start_time == pytest.approx(x.start_time + 7200.0, abs=1e-9)
        assert y.friction_trend == pytest.approx(x.friction_trend, rel=1e-6, abs=1e-9)
        assert y.friction_coefficient == pytest.approx(x.friction_coefficient, rel=1e-9)
        assert y.friction_coefficient_sd == pytest.approx(x.friction_coefficient_sd, rel=1e-6)
        assert y.normal_load_sd == pytest.approx(x.normal_load_sd, rel=1e-6)


def test_kilohertz_recording_recovers_the_truth():
    sim = simulate_recording(strokes=6, seed=4, sample_rate=1000.0, stick_slip_strokes=(2,))
    res = analyze_recording(Recording("k", sim.time, sim.fx, sim.fy, sim.fz),
                            AnalysisOptions(towards=sim.towards))
    assert len(res.strokes) == 6
    for got, truth in zip(res.strokes, sim.strokes, strict=True):
        assert got.direction == truth.direction and got.stick_slip == truth.stick_slip
        assert got.friction_coefficient == pytest.approx(truth.friction_coefficient, rel=0.01)


def reference_robust_noise(d):
    if d.size < 4:
        return 0.0
    dev = np.abs(d - np.median(d))
    kept = np.sort(dev)[: max(2, int(0.75 * dev.size))]
    return float(np.sqrt(np.mean(kept**2)) / mst._TRUNCATED_RMS_75)


def test_grouped_helpers_match_their_one_group_forms():
    rng = np.random.default_rng(5)
    counts = rng.integers(0, 60, 40)
    counts[7] = 900                                   # one group far longer than the rest
    groups = np.repeat(np.arange(counts.size), counts)
    values = np.round(rng.standard_normal(groups.size) * 4) / 4      # quantised: ties
    noise = mst._robust_noises(values, groups, counts.size)
    medians = mst._group_median(values, groups, counts.size)
    first = np.concatenate([[0], np.cumsum(counts)])
    for k in range(counts.size):
        part = values[first[k]:first[k + 1]]
        assert noise[k] == pytest.approx(reference_robust_noise(part), rel=1e-12, abs=1e-15)
        if part.size:
            assert medians[k] == np.median(part)
        else:
            assert np.isnan(medians[k])
    x = rng.standard_normal(3000).cumsum()
    t = np.cumsum(rng.uniform(0.5, 1.5, 3000))
    np.testing.assert_allclose(mst._gradient(x, t), np.gradient(x, t), rtol=1e-12, atol=1e-12)
    for n in (1, 2, 5, 16, 17, 64, 500, 4000):
        pad = n // 2
        want = np.convolve(np.pad(x, (pad, n - 1 - pad), mode="edge"), np.ones(n) / n,
                           mode="valid") if n > 1 else x
        np.testing.assert_allclose(mst._moving_mean(x, n), want, rtol=0, atol=1e-9)


def reference_stick_slip_mean(t, mu, slips):
    edges = 0.5 * (t[slips] + t[slips + 1])
    total = span = 0.0
    for c in range(slips.size - 1):
        sel = slice(slips[c] + 1, slips[c + 1] + 1)
        ok = np.isfinite(mu[sel])
        if ok.sum() < 2:
            continue
        slope, icpt = np.polyfit(t[sel][ok], mu[sel][ok], 1)
        a, b = edges[c], edges[c + 1]
        total += icpt * (b - a) + 0.5 * slope * (b * b - a * a)
        span += b - a
    return total / span if span > 0 else float("nan")


def test_stick_slip_means_match_the_cycle_by_cycle_fit():
    rng = np.random.default_rng(8)
    t = np.arange(4000) * 0.01
    mu = 0.4 + 0.1 * ((t * 7.3) % 1.0) + 0.003 * rng.standard_normal(t.size)
    mu[rng.integers(0, t.size, 40)] = np.nan
    slips = [np.sort(rng.choice(np.arange(k * 1000, k * 1000 + 990), size, replace=False))
             for k, size in enumerate((9, 2, 1, 14))]
    owner = np.concatenate([np.full(s.size, k) for k, s in enumerate(slips)])
    got = mst._stick_slip_means(t, mu, np.concatenate(slips), owner, 5)
    for k, s in enumerate(slips):
        want = reference_stick_slip_mean(t, mu, s)
        if np.isnan(want):
            assert np.isnan(got[k])
        else:
            assert got[k] == pytest.approx(want, rel=1e-10)
    assert np.isnan(got[4])                          # a stroke without slips


# --- the simulator ----------------------------------------------------------------------------

def test_duration_repeats_the_strokes_to_fill_it():
    sim = simulate_recording(duration=60.0, sample_rate=250.0, seed=3)
    period = 0.012 / 0.010 + 0.15 + 0.3
    assert len(sim.strokes) == int((60.0 - 2 * 0.6) // period) == 35
    assert sim.time.size == 15000 and sim.time[-1] < 60.0 and sim.sample_rate == 250.0
    same = simulate_recording(strokes=35, sample_rate=250.0, seed=3)
    assert [(s.start_time, s.end_time, s.friction_coefficient) for s in sim.strokes] == [
        (s.start_time, s.end_time, s.friction_coefficient) for s in same.strokes]
    assert simulate_recording(duration=2.85, seed=1).strokes[0].index == 0


@pytest.mark.parametrize("kw, message", [
    (dict(duration=60.0, strokes=3), "either strokes or duration"),
    (dict(duration=2.0), "duration = 2 s is out of range"),
    (dict(duration=float("nan")), "duration = nan s is out of range"),
    (dict(sample_rate=0.0), "sample_rate = 0.0 is out of range"),
    (dict(strokes=0), "strokes = 0 is out of range"),
])
def test_simulator_refuses_bad_lengths(kw, message):
    with pytest.raises(InputError, match=re.escape(message)):
        simulate_recording(**kw)
