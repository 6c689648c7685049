"""From recording files and their conditions to store entries: content hash, header units,
the analysis of ``tactile analyze`` and the signal features (Paper E Sec 2.1, 3.7)."""

from __future__ import annotations

import csv
import hashlib
from collections.abc import Sequence
from dataclasses import asdict
from pathlib import Path

import numpy as np

from ..units import InputError
from .store import RecordingEntry

__all__ = ["IngestError", "analyse_files", "file_digest", "header_units"]


class IngestError(InputError):
    """One or more files of an add could not be read or analysed (nothing was added)."""

    def __init__(self, errors: Sequence[str], total: int):
        self.errors = list(errors)
        super().__init__("; ".join(self.errors) + f" ({len(self.errors)} of {total} file(s) "
                         "could not be read; nothing was added)")


def file_digest(data: bytes) -> str:
    """SHA-256 hex digest of a file's content (the identity of a recording in a store).

    Parameters
    ----------
    data : bytes
        The file's bytes.
    """
    return hashlib.sha256(data).hexdigest()


def header_units(data: bytes, delimiter: str | None = None) -> dict[str, str]:
    """The units stated in a recording's header (``time [s]`` -> ``{"time": "s"}``), as the
    file gives them (the store records them beside the SI values it keeps).

    Parameters
    ----------
    data : bytes
        The file's first bytes (a few kB are enough).
    delimiter : str, optional
        Column separator (else the most frequent of ``,``, ``;``, tab in the header).
    """
    from ..measurement.io import parse_header_cell

    head = data[:65536].decode("utf-8-sig", errors="replace")
    for line in head.splitlines():
        if line.strip() and not line.lstrip().startswith("#"):
            delim = delimiter or max(",;\t", key=line.count)
            cells = next(csv.reader([line], delimiter=delim)) if line.count(delim) else \
                line.split()
            return {n: u for n, u in (parse_header_cell(c) for c in cells)}
    return {}


def _spacing_of(conditions: dict) -> float | None:
    texture = conditions.get("texture")
    if not texture:
        return None
    from ..bodies.texture import texture_preset

    return float(texture_preset(texture).spacing)


def stroke_records(analysis, features) -> list[dict]:
    """The stored rows of a recording's strokes: every ``StrokeResult`` field and the signal
    features.

    Parameters
    ----------
    analysis : RecordingAnalysis
        From :func:`tactile_friction.measurement.analyze_recording`.
    features : StrokeFeatures
        From :func:`tactile_friction.measurement.features.stroke_features`.
    """
    rows = []
    for i, s in enumerate(analysis.strokes):
        d = asdict(s)
        d["stroke_index"] = d.pop("index")
        freq, amp = features.spectra[i]
        source = features.speed_source
        d.update(dominant_frequency=features.dominant_frequency[i],
                 dominant_amplitude=features.dominant_amplitude[i],
                 sliding_speed=features.sliding_speed[i],
                 speed_source=source if isinstance(source, str) else source[i],
                 expected_fundamental=features.expected_fundamental[i],
                 nyquist_frequency=features.nyquist_frequency,
                 fundamental_above_nyquist=bool(features.fundamental_above_nyquist[i]),
                 spectrum_resolution=float(freq[1] - freq[0]) if len(freq) > 1 else None,
                 spectrum=np.asarray(amp, dtype=float))
        rows.append(d)
    return rows


def analyse_files(paths: Sequence[str], conditions_of, reader_options, analysis_options,
                  *, known=None, progress: bool | None = None) -> tuple[list, list]:
    """Read, hash and analyse recordings into store entries.

    Parameters
    ----------
    paths : sequence of str
        The recording files.
    conditions_of : callable
        ``conditions_of(path) -> dict`` of SI conditions.
    reader_options : ReaderOptions
        How to read the files (as ``tactile analyze``).
    analysis_options : AnalysisOptions
        How to split strokes (as ``tactile analyze``).
    known : callable, optional
        ``known(sha256) -> str or None``: the stored path of a content already in the store;
        such files are hashed but not analysed (each file is read once).
    progress : bool or None
        Show a progress bar (None: when standard error is a terminal).

    Returns
    -------
    entries : list of RecordingEntry
        The analysed recordings (files whose content is in ``skip`` are left out).
    skipped : list of tuple
        ``(path, reason)`` of the files left out because their content is in the store.
    """
    import sys

    from tqdm import tqdm

    from ..measurement import MeasurementFileError, analyze_recording, read_recording
    from ..measurement.features import stroke_features

    entries, skipped, errors = [], [], []
    ropts = {k: v for k, v in asdict(reader_options).items() if k != "saturation"}
    aopts = asdict(analysis_options)
    for path in tqdm(paths, desc="tactile campaign add", unit="file", file=sys.stderr,
                     disable=None if progress is None else not progress):
        p = Path(path)
        try:
            data = p.read_bytes()
        except IsADirectoryError:
            errors.append(f"{path}: is a directory, not a recording")
            continue
        except FileNotFoundError:
            errors.append(f"{path}: no such file")
            continue
        digest = file_digest(data)
        stored = known(digest) if known is not None else None
        if stored is not None:
            skipped.append((str(path), f"already in the store (same content as {stored})"))
            continue
        try:
            conditions = conditions_of(str(path))
            rec = read_recording(p, reader_options)
            an = analyze_recording(rec, analysis_options)
            feats = stroke_features(rec, an, spacing=_spacing_of(conditions),
                                    speed=conditions.get("speed"),
                                    min_normal_load=analysis_options.min_normal_load)
        except MeasurementFileError as exc:
            errors.append(str(exc))
            continue
        except InputError as exc:
            errors.append(f"{path}: {exc}")
            continue
        summary = {"duration": an.duration, "samples": an.samples,
                   "sample_rate": 1.0 / rec.sample_interval if rec.sample_interval > 0
                   else None, "excluded_samples": an.excluded_samples,
                   "friction_coefficient": an.friction_coefficient,
                   "friction_coefficient_sd": an.friction_coefficient_sd,
                   "hydration": an.hydration}
        entries.append(RecordingEntry(
            path=str(path), sha256=digest, size=len(data), reader_options=ropts,
            analysis_options=aopts, units={"header": header_units(data, reader_options.delimiter),
                                           "given": dict(reader_options.units)},
            recording=summary, conditions=conditions, strokes=stroke_records(an, feats),
            warnings=tuple(an.warnings)))
    if errors:
        raise IngestError(errors, len(paths))
    return entries, skipped


def feature_updates(strokes: Sequence[dict], conditions: dict, sample_rate) -> list[dict]:
    """The stroke features that depend on the conditions (the sliding speed when none was
    measured, the texture fundamental v/lambda and its Nyquist flag), recomputed for changed
    conditions; the spectra themselves do not depend on them.

    Parameters
    ----------
    strokes : sequence of dict
        Stored stroke rows (with ``id``, ``sliding_speed``, ``speed_source``).
    conditions : dict
        The recording's conditions after the change.
    sample_rate : float
        The recording's sampling rate [Hz].
    """
    from ..measurement.features import expected_fundamental, reaches_nyquist

    spacing = _spacing_of(conditions)
    given = conditions.get("speed")
    nyquist = 0.5 * float(sample_rate) if sample_rate else float("nan")
    out = []
    for s in strokes:
        if s.get("speed_source") == "position":
            speed, source = s["sliding_speed"], "position"
        elif given is not None:
            speed, source = float(given), "given"
        else:
            speed, source = float("nan"), "none"
        f = (float(expected_fundamental(speed, spacing))
             if spacing is not None and speed is not None and np.isfinite(speed)
             else float("nan"))
        out.append({"id": s["id"], "sliding_speed": speed, "speed_source": source,
                    "expected_fundamental": f,
                    "fundamental_above_nyquist": bool(reaches_nyquist(f, nyquist))})
    return out
