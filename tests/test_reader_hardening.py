"""The recording reader against the fuzz findings (issue 16 item 5, issue 14 item 3): the sign
and tare of the forces, implausible time units, odd file formats, bad rows, dropped samples,
and messages that name the option that fixes them. Every file is written in ``tmp_path`` from
a simulated recording; the values read are compared with the canonical file's."""

import re

import numpy as np
import pytest

from tactile_friction.measurement import (
    AnalysisOptions,
    MeasurementFileError,
    ReaderOptions,
    analyze_recording,
    read_recording,
    simulate_recording,
    write_recording,
)
from tactile_friction.measurement import io as mio
from tactile_friction.units import InputError


@pytest.fixture(scope="module")
def sim():
    return simulate_recording(strokes=4, seed=1)


def write(tmp_path, sim, name="rec.csv", fx=None, fy=None, fz=None, time=None, **kw):
    """A canonical recording of ``sim`` (header on line 1, sample k on line k + 2)."""
    return write_recording(tmp_path / name, sim.time if time is None else time,
                           sim.fx if fx is None else fx, sim.fy if fy is None else fy,
                           sim.fz if fz is None else fz, **kw)


def lines_of(tmp_path, sim, **kw):
    return write(tmp_path, sim, "canonical.csv", **kw).read_text().splitlines()


def save(tmp_path, name, lines, newline="\n", encoding="utf-8"):
    p = tmp_path / name
    p.write_bytes((newline.join(lines) + newline).encode(encoding))
    return p


def same(rec, ref):
    """The recording equals the reference recording value for value."""
    for key in ("time", "fx", "fy", "fz"):
        np.testing.assert_array_equal(getattr(rec, key), getattr(ref, key), err_msg=key)


def mu(rec):
    return analyze_recording(rec, AnalysisOptions(towards="-x")).friction_coefficient


# --- 1. the sign of the normal force ----------------------------------------------------------

def test_compression_negative_sensor_is_flipped_with_a_warning(tmp_path, sim):
    ref = read_recording(write(tmp_path, sim))
    assert ref.warnings == ()
    p = write(tmp_path, sim, "neg.csv", fz=-sim.fz)
    rec = read_recording(p)
    same(rec, ref)
    assert len(rec.warnings) == 1
    assert "Fz is negative under load (down to -1.1" in rec.warnings[0]
    assert "sign flipped" in rec.warnings[0] and "--normal-force-sign positive" in rec.warnings[0]
    assert mu(rec) == mu(ref) and np.isfinite(mu(rec))
    # "negative" flips always, silently; "positive" keeps the sign, and says nothing is loaded
    forced = read_recording(p, ReaderOptions(normal_force_sign="negative"))
    same(forced, ref)
    assert forced.warnings == ()
    kept = read_recording(p, ReaderOptions(normal_force_sign="positive"))
    np.testing.assert_array_equal(kept.fz, -ref.fz)
    assert len(kept.warnings) == 1 and "Fz never reaches 0.1 N" in kept.warnings[0]
    for option in ("--normal-force-sign", "--min-normal-load"):
        assert option in kept.warnings[0]
    flipped = read_recording(write(tmp_path, sim, "pos.csv"),
                             ReaderOptions(normal_force_sign="negative"))
    np.testing.assert_array_equal(flipped.fz, -ref.fz)


def test_zero_or_unloaded_normal_force(tmp_path, sim):
    p = write(tmp_path, sim, "zero.csv", fz=np.zeros_like(sim.fz))
    with pytest.raises(MeasurementFileError) as err:
        read_recording(p)
    message = str(err.value)
    assert message.startswith(f"{p}: Fz is 0 N in every sample")
    for option in ("--fz-column", "--normal-force-sign", "--min-normal-load"):
        assert option in message
    light = read_recording(write(tmp_path, sim, "light.csv", fz=0.05 * sim.fz))
    assert len(light.warnings) == 1
    assert light.warnings[0].startswith("Fz never reaches 0.1 N (largest 0.055 N, smallest 0 N)")
    for option in ("--normal-force-sign", "--min-normal-load", "--force-unit"):
        assert option in light.warnings[0]
    with pytest.raises(InputError, match="normal_force_sign = 'down' is unknown"):
        ReaderOptions(normal_force_sign="down")


# --- 2. an untared sensor ---------------------------------------------------------------------

def test_untared_offset_is_reported_and_tare_subtracts_it(tmp_path, sim):
    ref = read_recording(write(tmp_path, sim))
    p = write(tmp_path, sim, "offset.csv", fx=sim.fx + 0.3, fy=sim.fy + 0.3, fz=sim.fz + 0.3)
    rec = read_recording(p)
    np.testing.assert_allclose(rec.fz, ref.fz + 0.3, atol=1e-9)      # reported, not changed
    assert len(rec.warnings) == 1
    assert rec.warnings[0].startswith("the sensor was not tared: it reads Fz 0.3 N, Fx 0.3 N, "
                                      "Fy 0.3 N with the finger off the sensor")
    assert "--tare subtracts it" in rec.warnings[0] and "mu by about -2" in rec.warnings[0]
    # an offset of Fz alone lowers mu by the 23% of the issue
    fz_only = read_recording(write(tmp_path, sim, "fz.csv", fz=sim.fz + 0.3))
    assert "it reads Fz 0.3 N, Fx 0 N, Fy 0 N" in fz_only.warnings[0]
    assert mu(fz_only) / mu(ref) - 1 == pytest.approx(-0.23, abs=0.02)
    assert mu(read_recording(write(tmp_path, sim, "fz.csv", fz=sim.fz + 0.3),
                             ReaderOptions(tare=True))) == pytest.approx(mu(ref), rel=1e-9)
    tared = read_recording(p, ReaderOptions(tare=True))
    for key in ("fx", "fy", "fz"):
        np.testing.assert_allclose(getattr(tared, key), getattr(ref, key), atol=1e-9)
    assert len(tared.warnings) == 1
    assert tared.warnings[0].startswith("tared: subtracted the unloaded reading (Fz 0.3 N, "
                                        "Fx 0.3 N, Fy 0.3 N; the median of the ")
    assert mu(tared) == pytest.approx(mu(ref), rel=1e-9)
    # a compression-negative sensor with an offset: flipped, then tared
    neg = read_recording(write(tmp_path, sim, "negoff.csv", fz=-(sim.fz + 0.3)),
                         ReaderOptions(tare=True))
    np.testing.assert_allclose(neg.fz, ref.fz, atol=1e-9)
    assert "sign flipped" in neg.warnings[0] and "tared" in neg.warnings[1]


def test_tared_recordings_are_left_alone(tmp_path, sim):
    p = write(tmp_path, sim)
    ref = read_recording(p)
    assert ref.warnings == ()
    tared = read_recording(p, ReaderOptions(tare=True))
    same(tared, ref)                                      # the unloaded reading is 0 N
    assert len(tared.warnings) == 1
    assert re.fullmatch(r"tared: subtracted the unloaded reading \(Fz 0 N, Fx 0 N, Fy 0 N; "
                        r"the median of the \d+ samples with the finger off the sensor\)",
                        tared.warnings[0])
    for seed in range(2, 8):                              # other simulated recordings
        other = simulate_recording(strokes=3, seed=seed, sample_rate=500.0)
        assert read_recording(write(tmp_path, other, "o.csv")).warnings == ()
    # a recording cut from the middle of the sliding has no unloaded part: nothing is said
    k0, k1 = 150, sim.time.size - 150
    cut = write(tmp_path, sim, "cut.csv", time=sim.time[k0:k1], fx=sim.fx[k0:k1],
                fy=sim.fy[k0:k1], fz=sim.fz[k0:k1] + 0.3)
    assert read_recording(cut).warnings == ()
    assert read_recording(cut, ReaderOptions(tare=True)).warnings == (
        "--tare: no unloaded part found (the recording neither starts nor ends with the finger "
        "off the sensor): nothing subtracted",)


# --- 3. implausible time units ----------------------------------------------------------------

def test_time_in_another_unit_than_the_header_says(tmp_path, sim):
    ref = read_recording(write(tmp_path, sim))
    p = write(tmp_path, sim, "ms.csv", time=sim.time * 1e3)          # ms under "time [s]"
    rec = read_recording(p)
    assert len(rec.warnings) == 1
    assert rec.warnings[0].startswith("the time column gives a sampling rate of 0.1 Hz (median "
                                      "time step 10 s), outside the 10 Hz-100 kHz of a load "
                                      "cell")
    assert "--time-unit" in rec.warnings[0]
    fixed = read_recording(p, ReaderOptions(units={"time": "ms"}))    # --time-unit ms
    np.testing.assert_allclose(fixed.time, ref.time, rtol=0, atol=1e-12)
    assert fixed.warnings == ("column 'time' read in ms as --time-unit says, not in the [s] "
                              "of its header",)
    assert fixed.sample_interval == pytest.approx(0.01)
    lines = lines_of(tmp_path, sim)                      # s under "time [us]"
    fast = read_recording(save(tmp_path, "us.csv", [lines[0].replace("[s]", "[us]")] + lines[1:]))
    assert "a sampling rate of 1e+08 Hz" in fast.warnings[0] and "--time-unit" in fast.warnings[0]


def test_a_recording_of_days_is_implausible(tmp_path, sim, monkeypatch):
    monkeypatch.setattr(mio, "_LONGEST", 5.0)             # (a day of samples is a big file)
    rec = read_recording(write(tmp_path, sim))
    assert rec.warnings == ("the time column gives a recording of 7.79 s, over a day: is it in "
                            "another unit than its header says (ms under [s])? give the unit "
                            "with --time-unit (e.g. --time-unit ms), which takes precedence "
                            "over the header",)


# --- 4. formats -------------------------------------------------------------------------------

def test_duplicate_column_names_are_refused(tmp_path, sim):
    lines = lines_of(tmp_path, sim)
    dup = [lines[0] + ",Fz [mN]"] + [row + ",0" for row in lines[1:]]
    p = save(tmp_path, "dup.csv", ["# exported twice"] + dup)
    with pytest.raises(MeasurementFileError) as err:
        read_recording(p)
    assert err.value.line == 2
    assert str(err.value) == (f"{p}:2: duplicate column 'Fz': columns 4, 5 of the header have "
                              "that name, so which one to read is ambiguous; rename all but "
                              "one, or read another column with --fz-column")


def test_a_row_with_an_extra_cell(tmp_path, sim):
    lines = lines_of(tmp_path, sim)
    k = 300                                               # sample 300, on line 302
    lines[k + 1] += ",7"
    p = save(tmp_path, "extra.csv", lines)
    with pytest.raises(MeasurementFileError) as err:
        read_recording(p)
    assert err.value.line == k + 2
    assert str(err.value) == (f"{p}:{k + 2}: 5 cells where the header has 4; correct the row, "
                              "or give --skip-bad-rows to leave out such rows")
    rec = read_recording(p, ReaderOptions(skip_bad_rows=True))
    ref = read_recording(write(tmp_path, sim))
    assert rec.warnings[0] == (f"1 bad row(s) left out (--skip-bad-rows); the first, line "
                               f"{k + 2}: 5 cells where the header has 4")
    assert rec.warnings[1].startswith(f"line {k + 3}: 1 dropped sample(s) in 1 gap(s)")
    np.testing.assert_allclose(rec.time, ref.time, atol=1e-12)
    keep = np.arange(ref.time.size) != k
    np.testing.assert_array_equal(rec.fz[keep], ref.fz[keep])
    assert rec.fz[k] == pytest.approx((ref.fz[k - 1] + ref.fz[k + 1]) / 2)
    # in a file with more columns than are read (the parser skips the rest)
    lines = lines_of(tmp_path, sim)
    wide = [lines[0] + ",note"] + [row + ",x" for row in lines[1:]]
    wide[k + 1] += ",y"
    with pytest.raises(MeasurementFileError, match=f":{k + 2}: 6 cells where the header has 5"):
        read_recording(save(tmp_path, "wide.csv", wide))
    # a separator ending every row is an empty cell, not an extra one
    same(read_recording(save(tmp_path, "trail.csv", [lines[0]] + [r + "," for r in lines[1:]])),
         ref)


def test_encodings_bom_and_line_ends(tmp_path, sim, monkeypatch):
    ref = read_recording(write(tmp_path, sim))
    lines = lines_of(tmp_path, sim)
    same(read_recording(save(tmp_path, "u16.csv", lines, encoding="utf-16")), ref)   # BOM
    same(read_recording(save(tmp_path, "u16be.csv", ["\ufeff" + lines[0]] + lines[1:],
                             encoding="utf-16-be")), ref)
    # Latin-1: a comment and the unit of the time column (micro sign, byte 0xb5)
    latin = ["# Oberfläche: Glas; Prüfer: Jörg", lines[0].replace("time [s]", "time [µs]")]
    latin += [f"{1e6 * t:.1f}," + row.split(",", 1)[1] for t, row in zip(sim.time, lines[1:],
                                                                         strict=True)]
    rec = read_recording(save(tmp_path, "latin.csv", latin, encoding="latin-1"))
    np.testing.assert_allclose(rec.time, ref.time, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(rec.fz, ref.fz)
    assert rec.warnings == ("not UTF-8 (the first byte that is not, on line 1): read as Latin-1",)
    # a UTF-8 byte-order mark and CRLF line ends: still the one-pass parse
    monkeypatch.setattr(mio, "_read_table_by_lines", lambda *a, **k: pytest.fail("slow path"))
    same(read_recording(save(tmp_path, "bom.csv", ["\ufeff" + lines[0]] + lines[1:],
                             newline="\r\n")), ref)


def test_quoted_headers_and_aligned_columns(tmp_path, sim):
    ref = read_recording(write(tmp_path, sim))
    lines = lines_of(tmp_path, sim)
    header = ",".join(f'"{c}"' for c in lines[0].split(","))
    assert header == '"time [s]","Fx [N]","Fy [N]","Fz [N]"'
    same(read_recording(save(tmp_path, "q.csv", [header] + lines[1:])), ref)
    quoted = [header] + [",".join(f'"{c}"' for c in row.split(",")) for row in lines[1:]]
    same(read_recording(save(tmp_path, "qq.csv", quoted)), ref)
    # columns aligned by several spaces (names with a space), or by several tabs
    spaced = ["".join(f"{c:>16}" for c in row.split(",")) for row in lines]
    assert spaced[0].split() == ["time", "[s]", "Fx", "[N]", "Fy", "[N]", "Fz", "[N]"]
    same(read_recording(save(tmp_path, "s.txt", spaced)), ref)
    tabbed = ["\t\t".join(row.split(",")) for row in lines]
    same(read_recording(save(tmp_path, "t.txt", tabbed)), ref)
    mixed = [" \t ".join(row.split(",")) for row in lines]
    same(read_recording(save(tmp_path, "m.txt", mixed)), ref)
    single = [" ".join(row.split(",")) for row in lines]        # time [s] Fx [N] ...
    same(read_recording(save(tmp_path, "w.txt", single)), ref)


def test_decimal_commas_with_semicolons_or_tabs(tmp_path, sim):
    ref = read_recording(write(tmp_path, sim))
    lines = lines_of(tmp_path, sim)
    for sep in (";", "\t"):
        euro = [lines[0].replace(",", sep)] + [row.replace(",", sep).replace(".", ",")
                                               for row in lines[1:]]
        assert euro[2].startswith(f"0,010000{sep}")
        rec = read_recording(save(tmp_path, "euro.csv", euro))
        same(rec, ref)
        assert rec.warnings == ()
        # the mark given: a point refuses commas, and names the option
        with pytest.raises(MeasurementFileError) as err:
            read_recording(save(tmp_path, "euro.csv", euro), ReaderOptions(decimal="."))
        assert err.value.line == 2 and "(a decimal comma? give --decimal ,)" in str(err.value)
    # with ',' separating the columns a decimal comma is never read: the cells do not fit
    p = save(tmp_path, "comma.csv", ["time [s],Fx [N],Fy [N],Fz [N]", "0,00,0,0,0,0,1,0",
                                     "0,01,0,0,0,0,1,0"])
    with pytest.raises(MeasurementFileError, match=":2: 8 cells where the header has 4"):
        read_recording(p)


# --- 5. bad cells -----------------------------------------------------------------------------

def test_bad_cells_are_located_and_can_be_skipped(tmp_path, sim):
    ref = read_recording(write(tmp_path, sim))
    lines = lines_of(tmp_path, sim)
    bad = {200: "", 500: "abc"}                           # sample -> its Fy cell
    for k, cell in bad.items():
        cells = lines[k + 2 - 1].split(",")
        cells[2] = cell
        lines[k + 1] = ",".join(cells)
    p = save(tmp_path, "bad.csv", lines)
    with pytest.raises(MeasurementFileError) as err:      # (non-numeric cells are found first)
        read_recording(p)
    assert str(err.value) == (f"{p}:502: non-numeric cell 'abc' in column 'Fy'; correct the "
                              "row, or give --skip-bad-rows to leave out such rows")
    fixed = lines[:501] + [lines[501].replace(",abc,", ",0.5,")] + lines[502:]
    with pytest.raises(MeasurementFileError) as err:
        read_recording(save(tmp_path, "empty.csv", fixed))
    assert str(err.value).endswith(":202: empty or non-numeric cell in column 'Fy'; correct "
                                   "the row, or give --skip-bad-rows to leave out such rows")
    rec = read_recording(p, ReaderOptions(skip_bad_rows=True))
    assert rec.warnings[0] == ("2 bad row(s) left out (--skip-bad-rows); the first, line 202: "
                               "empty cell in column 'Fy'")
    assert rec.warnings[1].startswith("line 203: 2 dropped sample(s) in 2 gap(s) of at most 5 "
                                      "sampling periods filled by linear interpolation")
    keep = ~np.isin(np.arange(ref.time.size), list(bad))
    np.testing.assert_allclose(rec.time, ref.time, atol=1e-12)
    np.testing.assert_array_equal(rec.fy[keep], ref.fy[keep])
    for k in bad:
        assert rec.fy[k] == pytest.approx((ref.fy[k - 1] + ref.fy[k + 1]) / 2)


# --- 6. gaps ----------------------------------------------------------------------------------

def test_dropped_samples_are_filled_in_every_column(tmp_path, sim):
    lines = lines_of(tmp_path, sim, position=sim.position)
    ref = read_recording(write(tmp_path, sim, position=sim.position))
    dropped = [100, 101, 102, 400]                        # a gap of 4 periods and one of 2
    p = save(tmp_path, "drop.csv", [x for i, x in enumerate(lines) if i - 1 not in dropped])
    rec = read_recording(p)
    assert rec.warnings == ("line 102: 4 dropped sample(s) in 2 gap(s) of at most 5 sampling "
                            "periods filled by linear interpolation in every column (the "
                            "first gap between 0.99 s and 1.03 s)",)
    keep = ~np.isin(np.arange(ref.time.size), dropped)
    np.testing.assert_allclose(rec.time, ref.time, rtol=0, atol=1e-12)
    for key in ("fx", "fy", "fz", "position"):
        want = np.interp(ref.time, ref.time[keep], getattr(ref, key)[keep])
        np.testing.assert_allclose(getattr(rec, key), want, rtol=0, atol=1e-12, err_msg=key)
        np.testing.assert_array_equal(getattr(rec, key)[keep], getattr(ref, key)[keep])
    assert rec.sample_interval == pytest.approx(0.01)


def test_longer_gaps_are_errors_naming_allow_gaps(tmp_path, sim):
    lines = lines_of(tmp_path, sim)
    ref = read_recording(write(tmp_path, sim))
    dropped = set(range(100, 106))                        # 7 periods
    p = save(tmp_path, "gap.csv", [x for i, x in enumerate(lines) if i - 1 not in dropped])
    with pytest.raises(MeasurementFileError) as err:
        read_recording(p)
    assert str(err.value) == (f"{p}:102: gap in the sampling: 0.07 s between 0.99 s and 1.06 s "
                              "(median step 0.01 s; 1 gap(s) of more than 5 sampling periods "
                              "in all); --allow-gaps reads the recording with its gaps")
    rec = read_recording(p, ReaderOptions(allow_gaps=True))
    assert rec.time.size == ref.time.size - 6             # not filled
    assert rec.warnings == ("line 102: gap in the sampling: 0.07 s between 0.99 s and 1.06 s "
                            "(median step 0.01 s; 1 gap(s) of more than 5 sampling periods in "
                            "all), read as they are (--allow-gaps)",)
    short = save(tmp_path, "short.csv", [x for i, x in enumerate(lines) if i - 1 != 100])
    with pytest.raises(MeasurementFileError, match="--allow-gaps"):
        read_recording(short, ReaderOptions(fill_gaps=0))
    with pytest.raises(InputError, match="fill_gaps"):
        ReaderOptions(fill_gaps=-1)


# --- 7. every error names the option that fixes it --------------------------------------------

@pytest.mark.parametrize("mutate, line, option", [
    (lambda ls: [ls[0].replace("time [s]", "time")] + ls[1:], 1, "--time-unit"),
    (lambda ls: [ls[0].replace("Fz [N]", "Fz")] + ls[1:], 1, "--force-unit"),
    (lambda ls: [ls[0].replace("Fz [N]", "Fz [furlong]")] + ls[1:], 1, "--force-unit"),
    (lambda ls: [ls[0].replace("Fz [N]", "Fn [N]")] + ls[1:], 1, "--fz-column"),
    (lambda ls: ls[:10] + [ls[10].replace(",", ",x", 1)] + ls[11:], 11, "--skip-bad-rows"),
    (lambda ls: ls[:10] + [ls[10].rsplit(",", 1)[0]] + ls[11:], 11, "--skip-bad-rows"),
    (lambda ls: ls[:10] + ls[30:], 11, "--allow-gaps"),
    (lambda ls: ls[:10] + [ls[10].rsplit(",", 1)[0] + ",250"] + ls[11:], 11,
     "--allow-saturation"),
])
def test_errors_name_the_option_that_fixes_them(tmp_path, sim, mutate, line, option):
    p = save(tmp_path, "m.csv", mutate(lines_of(tmp_path, sim)))
    with pytest.raises(MeasurementFileError) as err:
        read_recording(p)
    assert err.value.line == line and str(err.value).startswith(f"{p}:{line}: ")
    assert option in str(err.value)
    fixes = {"--time-unit": ReaderOptions(units={"time": "s"}),
             "--force-unit": ReaderOptions(units={"Fz": "N"}),
             "--fz-column": ReaderOptions(fz_column="Fn"),
             "--skip-bad-rows": ReaderOptions(skip_bad_rows=True),
             "--allow-gaps": ReaderOptions(allow_gaps=True),
             "--allow-saturation": ReaderOptions(allow_saturation=True)}
    assert read_recording(p, fixes[option]).time.size > 700


def test_odd_inputs_are_not_modified(tmp_path, sim):
    lines = lines_of(tmp_path, sim)
    files = [save(tmp_path, "u16.csv", lines, encoding="utf-16"),
             save(tmp_path, "euro.csv", [r.replace(",", ";").replace(".", ",") for r in lines]),
             save(tmp_path, "drop.csv", lines[:50] + lines[52:]),
             write(tmp_path, sim, "neg.csv", fz=-sim.fz - 0.3)]
    before = [(f.read_bytes(), f.stat().st_mtime_ns) for f in files]
    for f in files:
        read_recording(f, ReaderOptions(tare=True, skip_bad_rows=True))
    assert [(f.read_bytes(), f.stat().st_mtime_ns) for f in files] == before
