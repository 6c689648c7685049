"""The campaign store: one SQLite file per measurement campaign (Paper E Sec 3, Thesis Ch 4).

A campaign is many recordings made under recorded conditions (subject, digit, sample, skin
state, hydration, orientation, load, repeat, day). The store keeps, per recording, where it came
from (path, SHA-256 of its content, reader and analysis options, the units of its header, when
it was added and the package version that analysed it), its conditions, and every stroke with
every field ``tactile analyze`` reports plus the signal features of
:mod:`tactile_friction.measurement.features`.

Rules:

- zero set-up: the standard library's ``sqlite3``, WAL journal (several processes can add at
  once; a writer waits up to :data:`BUSY_TIMEOUT` seconds for another's transaction);
- a recording is identified by its content: adding a file whose SHA-256 is already in the store
  adds nothing and says so (:class:`AddSummary` ``skipped``);
- every add is one transaction (``BEGIN IMMEDIATE`` ... ``COMMIT``): files are read and analysed
  before it begins, so a kill at any point leaves the store as it was or with the whole add;
- the schema is versioned (``meta.schema_version``) and migrates forward on open, one step
  at a time (:data:`MIGRATIONS`); a store written by a newer package is refused, not altered.
"""

from __future__ import annotations

import datetime as _dt
import json
import sqlite3
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .. import __version__
from ..units import InputError

__all__ = ["BUSY_TIMEOUT", "CONDITION_FIELDS", "MIGRATIONS", "SCHEMA_VERSION", "STROKE_FIELDS",
           "AddSummary", "CampaignStore", "RecordingEntry", "StoreError"]

#: Seconds a writer waits for another process's transaction before giving up.
BUSY_TIMEOUT = 120.0

#: Conditions of a recording, in SI (hydration in AU, orientation in rad, load in N, speed in
#: m/s); ``texture`` is the preset a ``sample`` name links to.
CONDITION_FIELDS = ("subject", "digit", "sample", "texture", "skin", "hydration", "orientation",
                    "load", "repeat", "day", "speed")

#: Stroke columns: every field of ``StrokeResult`` (``index`` stored as ``stroke_index``).
STROKE_FIELDS = ("stroke_index", "direction", "start_time", "end_time", "steady_start",
                 "steady_end", "friction_coefficient", "friction_coefficient_sd", "normal_load",
                 "normal_load_sd", "peak_friction_coefficient", "friction_rate", "friction_trend",
                 "stick_slip", "stick_slip_events", "stick_slip_amplitude", "stick_slip_frequency",
                 "real_friction_coefficient", "slip_times")

#: Signal features stored with the strokes (schema 2).
FEATURE_FIELDS = ("dominant_frequency", "dominant_amplitude", "sliding_speed", "speed_source",
                  "expected_fundamental", "nyquist_frequency", "fundamental_above_nyquist",
                  "spectrum_resolution", "spectrum")

_V1 = """
CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE recordings (
    id INTEGER PRIMARY KEY,
    path TEXT NOT NULL,
    name TEXT NOT NULL,
    sha256 TEXT NOT NULL UNIQUE,
    size INTEGER NOT NULL,
    reader_options TEXT NOT NULL,
    analysis_options TEXT NOT NULL,
    units TEXT NOT NULL,
    added_at TEXT NOT NULL,
    package_version TEXT NOT NULL,
    command TEXT,
    duration REAL,
    samples INTEGER,
    sample_rate REAL,
    excluded_samples INTEGER,
    friction_coefficient REAL,
    friction_coefficient_sd REAL,
    measured_hydration REAL,
    warnings TEXT NOT NULL
);
CREATE TABLE conditions (
    recording_id INTEGER PRIMARY KEY REFERENCES recordings(id) ON DELETE CASCADE,
    subject TEXT, digit TEXT, sample TEXT, texture TEXT, skin TEXT,
    hydration REAL, orientation REAL, load REAL, repeat INTEGER, day TEXT,
    updated_at TEXT NOT NULL
);
CREATE TABLE strokes (
    id INTEGER PRIMARY KEY,
    recording_id INTEGER NOT NULL REFERENCES recordings(id) ON DELETE CASCADE,
    stroke_index INTEGER NOT NULL, direction TEXT NOT NULL,
    start_time REAL, end_time REAL, steady_start REAL, steady_end REAL,
    friction_coefficient REAL, friction_coefficient_sd REAL,
    normal_load REAL, normal_load_sd REAL, peak_friction_coefficient REAL,
    friction_rate REAL, friction_trend REAL,
    stick_slip INTEGER NOT NULL, stick_slip_events INTEGER, stick_slip_amplitude REAL,
    stick_slip_frequency REAL, real_friction_coefficient REAL, slip_times TEXT
);
CREATE INDEX strokes_recording ON strokes(recording_id);
"""

_V2 = """
ALTER TABLE conditions ADD COLUMN speed REAL;
ALTER TABLE strokes ADD COLUMN dominant_frequency REAL;
ALTER TABLE strokes ADD COLUMN dominant_amplitude REAL;
ALTER TABLE strokes ADD COLUMN sliding_speed REAL;
ALTER TABLE strokes ADD COLUMN speed_source TEXT;
ALTER TABLE strokes ADD COLUMN expected_fundamental REAL;
ALTER TABLE strokes ADD COLUMN nyquist_frequency REAL;
ALTER TABLE strokes ADD COLUMN fundamental_above_nyquist INTEGER;
ALTER TABLE strokes ADD COLUMN spectrum_resolution REAL;
ALTER TABLE strokes ADD COLUMN spectrum BLOB;
"""

#: Schema steps: ``MIGRATIONS[k]`` takes a store from version k to k + 1 (1: the tables of
#: recordings, conditions and strokes; 2: the signal features and the speed condition).
MIGRATIONS: tuple[str, ...] = (_V1, _V2)
SCHEMA_VERSION = len(MIGRATIONS)


class StoreError(InputError):
    """A campaign store that cannot be used as given (not a store, newer, unknown file)."""


@dataclass(frozen=True)
class RecordingEntry:
    """One analysed recording, ready to be added (built by :mod:`.campaign.ingest`)."""

    path: str
    sha256: str
    size: int
    reader_options: dict
    analysis_options: dict
    units: dict
    recording: dict            # duration, samples, sample_rate, excluded_samples, mu, sd, ...
    conditions: dict           # CONDITION_FIELDS (missing -> None)
    strokes: list[dict]        # STROKE_FIELDS + FEATURE_FIELDS per stroke
    warnings: tuple[str, ...] = ()


@dataclass
class AddSummary:
    """What an add did: ids of the recordings added, and files skipped with the reason."""

    added: list[tuple[str, int]] = field(default_factory=list)       # (path, recording id)
    skipped: list[tuple[str, str]] = field(default_factory=list)     # (path, reason)
    strokes: int = 0


def _now() -> str:
    return _dt.datetime.now(_dt.UTC).isoformat(timespec="seconds")


def _float_or_none(v):
    if v is None:
        return None
    if isinstance(v, (bool, np.bool_)):
        return int(v)
    if isinstance(v, (float, np.floating)):
        v = float(v)
        return v if np.isfinite(v) else None
    if isinstance(v, (int, np.integer)):
        return int(v)
    return v


class CampaignStore:
    """A campaign's SQLite store; create it, or open and migrate an existing one.

    Parameters
    ----------
    path : str or os.PathLike
        The store file (``campaign.db``).
    create : bool
        Create the store when ``path`` does not exist (else an error naming the path).
    upto : int, optional
        Migrate only up to this schema version (for tests of the migration).

    Examples
    --------
    >>> with CampaignStore("campaign.db") as store:          # doctest: +SKIP
    ...     store.recordings()
    """

    def __init__(self, path, *, create: bool = True, upto: int | None = None):
        self.path = Path(path)
        if self.path.is_dir():
            raise StoreError(f"campaign store {str(self.path)!r} is a directory: give a file "
                             "such as campaign.db")
        exists = self.path.exists()
        if not exists and not create:
            raise StoreError(f"campaign store {str(self.path)!r} does not exist: create it "
                             "with tactile campaign add")
        if not exists and not self.path.parent.is_dir():
            raise StoreError(f"campaign store {str(self.path)!r}: its folder does not exist")
        if exists:
            with open(self.path, "rb") as fh:
                head = fh.read(16)
            if head and head != b"SQLite format 3\x00":
                raise StoreError(f"{str(self.path)!r} is not a campaign store (not an SQLite "
                                 "file); it was left untouched")
        self.conn = sqlite3.connect(self.path, timeout=BUSY_TIMEOUT, isolation_level=None)
        self.conn.row_factory = sqlite3.Row
        try:
            self._check_version(self._version())     # reads only: a foreign file is not touched
            self.conn.execute("PRAGMA journal_mode=WAL")
            self.conn.execute("PRAGMA foreign_keys=ON")
            self.conn.execute("PRAGMA synchronous=NORMAL")
            self._migrate(SCHEMA_VERSION if upto is None else upto)
        except StoreError:
            self.conn.close()
            raise
        except sqlite3.DatabaseError as exc:
            self.conn.close()
            raise StoreError(f"{str(self.path)!r} is not a usable campaign store ({exc}); it "
                             "was left untouched") from exc

    # -- schema -----------------------------------------------------------------------------
    def _version(self) -> int:
        has_meta = self.conn.execute(
            "SELECT 1 FROM sqlite_master WHERE type='table' AND name='meta'").fetchone()
        if not has_meta:
            tables = self.conn.execute("SELECT count(*) FROM sqlite_master").fetchone()[0]
            if tables:
                raise StoreError(f"{str(self.path)!r} is an SQLite file but not a campaign "
                                 "store; it was left untouched")
            return 0
        row = self.conn.execute("SELECT value FROM meta WHERE key='schema_version'").fetchone()
        return int(row[0]) if row else 0

    @property
    def schema_version(self) -> int:
        """The store's schema version."""
        return self._version()

    def _check_version(self, version: int) -> None:
        if version > SCHEMA_VERSION:
            raise StoreError(f"{str(self.path)!r} has schema version {version}, newer than "
                             f"this package's {SCHEMA_VERSION} (tactile {__version__}): "
                             "upgrade tactile-friction; the store was left untouched")

    def _migrate(self, target: int) -> None:
        if self._version() >= target:
            return
        self.conn.execute("BEGIN IMMEDIATE")
        try:
            version = self._version()            # again, inside the lock
            self._check_version(version)
            for step in range(version, target):
                for statement in MIGRATIONS[step].split(";"):
                    if statement.strip():
                        self.conn.execute(statement)
                if step == 0:
                    self.conn.execute("INSERT INTO meta VALUES ('created_at', ?), "
                                      "('created_by', ?)", (_now(), __version__))
                self.conn.execute("INSERT OR REPLACE INTO meta VALUES ('schema_version', ?)",
                                  (str(step + 1),))
            self.conn.execute("COMMIT")
        except BaseException:
            self.conn.execute("ROLLBACK")
            raise

    # -- context ----------------------------------------------------------------------------
    def close(self) -> None:
        """Close the connection."""
        self.conn.close()

    def __enter__(self) -> CampaignStore:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # -- writing ----------------------------------------------------------------------------
    def known_hashes(self, hashes: Iterable[str]) -> dict[str, str]:
        """The stored path of each of ``hashes`` already in the store.

        Parameters
        ----------
        hashes : iterable of str
            SHA-256 hex digests.
        """
        hashes = list(hashes)
        out: dict[str, str] = {}
        for i in range(0, len(hashes), 500):
            chunk = hashes[i:i + 500]
            marks = ",".join("?" * len(chunk))
            for row in self.conn.execute(
                    f"SELECT sha256, path FROM recordings WHERE sha256 IN ({marks})", chunk):
                out[row[0]] = row[1]
        return out

    def add(self, entries: Sequence[RecordingEntry], *, command: str | None = None) -> AddSummary:
        """Add analysed recordings in one transaction; a recording whose content is already in
        the store (by SHA-256) is skipped with the reason.

        Parameters
        ----------
        entries : sequence of RecordingEntry
            The recordings, read and analysed.
        command : str, optional
            The command line that added them (provenance).
        """
        summary = AddSummary()
        now = _now()
        rec_cols = ("path", "name", "sha256", "size", "reader_options", "analysis_options",
                    "units", "added_at", "package_version", "command", "duration", "samples",
                    "sample_rate", "excluded_samples", "friction_coefficient",
                    "friction_coefficient_sd", "measured_hydration", "warnings")
        stroke_cols = ("recording_id",) + STROKE_FIELDS + FEATURE_FIELDS
        cond_cols = ("recording_id",) + CONDITION_FIELDS + ("updated_at",)
        rec_sql = (f"INSERT OR IGNORE INTO recordings ({','.join(rec_cols)}) VALUES "
                   f"({','.join('?' * len(rec_cols))})")
        stroke_sql = (f"INSERT INTO strokes ({','.join(stroke_cols)}) VALUES "
                      f"({','.join('?' * len(stroke_cols))})")
        cond_sql = (f"INSERT INTO conditions ({','.join(cond_cols)}) VALUES "
                    f"({','.join('?' * len(cond_cols))})")
        self.conn.execute("BEGIN IMMEDIATE")
        try:
            known = self.known_hashes(e.sha256 for e in entries)
            seen: dict[str, str] = {}
            for e in entries:
                if e.sha256 in known:
                    summary.skipped.append((e.path, f"already in the store (same content as "
                                                    f"{known[e.sha256]})"))
                    continue
                if e.sha256 in seen:
                    summary.skipped.append((e.path, f"same content as {seen[e.sha256]}, given "
                                                    "in this add"))
                    continue
                seen[e.sha256] = e.path
                r = e.recording
                cur = self.conn.execute(rec_sql, (
                    e.path, Path(e.path).name, e.sha256, e.size,
                    json.dumps(e.reader_options, sort_keys=True),
                    json.dumps(e.analysis_options, sort_keys=True), json.dumps(e.units),
                    now, __version__, command, *(_float_or_none(r.get(k)) for k in (
                        "duration", "samples", "sample_rate", "excluded_samples",
                        "friction_coefficient", "friction_coefficient_sd", "hydration")),
                    json.dumps(list(e.warnings))))
                if cur.rowcount == 0:           # added by another process meanwhile
                    summary.skipped.append((e.path, "already in the store (added meanwhile)"))
                    continue
                rid = cur.lastrowid
                self.conn.execute(cond_sql, (rid, *(_float_or_none(e.conditions.get(k))
                                                    for k in CONDITION_FIELDS), now))
                self.conn.executemany(stroke_sql, (
                    (rid, *(_stroke_value(k, s.get(k)) for k in stroke_cols[1:]))
                    for s in e.strokes))
                summary.added.append((e.path, rid))
                summary.strokes += len(e.strokes)
            self.conn.execute("COMMIT")
        except BaseException:
            self.conn.execute("ROLLBACK")
            raise
        return summary

    def find(self, path=None, *, sha256: str | None = None) -> sqlite3.Row:
        """The stored recording of a file (see :meth:`locate`).

        Parameters
        ----------
        path : str or os.PathLike, optional
            The recording file, or its stored path or base name.
        sha256 : str, optional
            Its content hash instead.
        """
        return self.locate(path, sha256=sha256)[0]

    def locate(self, path=None, *, sha256: str | None = None) -> tuple[sqlite3.Row, str | None]:
        """The stored recording of a file: by the content of ``path`` when it exists, else by
        its path as stored or its base name (which must then be unique). A file whose content
        changed since it was added is found by its stored path, with a note saying so.

        Parameters
        ----------
        path : str or os.PathLike, optional
            The recording file, or its stored path or base name.
        sha256 : str, optional
            Its content hash instead.

        Returns
        -------
        row : sqlite3.Row
            The recording.
        note : str or None
            Why it was found other than by its content.
        """
        note = None
        if sha256 is None and path is not None and Path(path).is_file():
            from .ingest import file_digest

            digest = file_digest(Path(path).read_bytes())
            row = self.conn.execute("SELECT * FROM recordings WHERE sha256=?",
                                    (digest,)).fetchone()
            if row is not None:
                return row, None
            note = (f"{path}: its content differs from what was added; the recording stored "
                    "under this path was changed")
        elif sha256 is not None:
            row = self.conn.execute("SELECT * FROM recordings WHERE sha256=?",
                                    (sha256,)).fetchone()
            if row is None:
                raise StoreError(f"no recording with content {sha256[:12]}... in the store")
            return row, None
        rows = self.conn.execute("SELECT * FROM recordings WHERE path=? OR name=?",
                                 (str(path), Path(str(path)).name)).fetchall()
        exact = [r for r in rows if r["path"] == str(path)]
        rows = exact or rows
        if not rows:
            raise StoreError(f"{path}: no such recording in the campaign store (add it with "
                             "tactile campaign add)")
        if len(rows) > 1:
            raise StoreError(f"{path}: {len(rows)} recordings have this name ("
                             + ", ".join(r["path"] for r in rows) + "); give the path as stored")
        return rows[0], note

    def set_conditions(self, recording_id: int, conditions: dict,
                       strokes: Sequence[dict] | None = None) -> None:
        """Change the conditions of a stored recording (only the keys given), and optionally
        the stroke features that depend on them, in one transaction.

        Parameters
        ----------
        recording_id : int
            The recording's id.
        conditions : dict
            Condition fields to set (a key of :data:`CONDITION_FIELDS`).
        strokes : sequence of dict, optional
            ``{"id": stroke id, field: value}`` updates of the stroke features.
        """
        unknown = set(conditions) - set(CONDITION_FIELDS)
        if unknown:
            raise InputError(f"unknown condition(s) {sorted(unknown)}: expected "
                             f"{', '.join(CONDITION_FIELDS)}")
        self.conn.execute("BEGIN IMMEDIATE")
        try:
            if conditions:
                keys = list(conditions)
                self.conn.execute(
                    f"UPDATE conditions SET {', '.join(f'{k}=?' for k in keys)}, updated_at=? "
                    "WHERE recording_id=?",
                    (*(_float_or_none(conditions[k]) for k in keys), _now(), recording_id))
            for s in strokes or ():
                keys = [k for k in s if k != "id"]
                if keys:
                    self.conn.execute(
                        f"UPDATE strokes SET {', '.join(f'{k}=?' for k in keys)} WHERE id=? "
                        "AND recording_id=?",
                        (*(_stroke_value(k, s[k]) for k in keys), s["id"], recording_id))
            self.conn.execute("COMMIT")
        except BaseException:
            self.conn.execute("ROLLBACK")
            raise

    # -- reading ----------------------------------------------------------------------------
    def recordings(self) -> list[dict]:
        """Every recording with its conditions, in the order added."""
        rows = self.conn.execute(
            "SELECT r.id, r.path, r.sha256, r.added_at, r.package_version, r.duration, "
            "r.samples, r.sample_rate, r.friction_coefficient, r.friction_coefficient_sd, "
            "r.measured_hydration, (SELECT count(*) FROM strokes s WHERE s.recording_id=r.id) "
            "AS strokes, " + ", ".join(f"c.{k}" for k in CONDITION_FIELDS)
            + " FROM recordings r JOIN conditions c ON c.recording_id=r.id ORDER BY r.id")
        return [dict(r) for r in rows]

    def stroke_rows(self, recording_id: int) -> list[dict]:
        """The strokes of one recording (with their features).

        Parameters
        ----------
        recording_id : int
            The recording's id.
        """
        return [dict(r) for r in self.conn.execute(
            "SELECT * FROM strokes WHERE recording_id=? ORDER BY stroke_index", (recording_id,))]

    def strokes_frame(self, *, spectra: bool = False):
        """All strokes joined with their recording's conditions, as a pandas DataFrame (one row
        per stroke; ``recording`` is the recording id). The factor ``hydration`` is the
        condition's reading, else the mean reading of the recording's Corneometer column.

        Parameters
        ----------
        spectra : bool
            Include the stored spectra (bytes of float32 amplitudes).
        """
        import pandas as pd

        cols = [f"s.{k}" for k in STROKE_FIELDS + FEATURE_FIELDS if spectra or k != "spectrum"]
        query = ("SELECT s.recording_id AS recording, r.path AS path, "
                 + ", ".join(cols) + ", "
                 + ", ".join(f"c.{k}" for k in CONDITION_FIELDS if k != "hydration")
                 + ", coalesce(c.hydration, r.measured_hydration) AS hydration, "
                 "c.hydration IS NULL AND r.measured_hydration IS NOT NULL AS hydration_measured"
                 " FROM strokes s JOIN recordings r ON r.id=s.recording_id "
                 "JOIN conditions c ON c.recording_id=r.id ORDER BY s.recording_id, "
                 "s.stroke_index")
        cur = self.conn.execute(query)
        names = [d[0] for d in cur.description]
        frame = pd.DataFrame.from_records(cur.fetchall(), columns=names, coerce_float=True)
        for k in ("stick_slip", "fundamental_above_nyquist", "hydration_measured"):
            if k in frame:
                frame[k] = frame[k].astype("boolean")
        return frame


def _stroke_value(key: str, value):
    if key == "slip_times":
        return None if value is None else json.dumps([float(t) for t in value])
    if key == "spectrum":
        return None if value is None else np.asarray(value, dtype="<f4").tobytes()
    return _float_or_none(value)
