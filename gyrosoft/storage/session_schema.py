"""The layout of a session file (``*.gyro``: SQLite, WAL mode), shared by its reader and writer.

- ``session``: key/value facts about the file (format, schema version, program).
- ``recordings``: one row per recording: its stream (channels, rate, how values become volts),
  settings, device, times, state (``recording`` → ``complete``, or ``recovered`` after a crash),
  counters, and what the operator adds (name, operator, sensor serial number, notes).
- ``chunks``: the samples, as raw little-endian codes (``<u2``) or, for tables imported as volts,
  ``<f8``; each chunk a gap-free run of at most ``CHUNK_ROWS`` rows, with its first sample's
  index (its time on the sample clock), the wall-clock time (UTC, Unix seconds) its first sample
  arrived, and its min/max overview (one min and one max per ``OVERVIEW_BIN`` samples) for
  drawing long recordings quickly.
- ``gaps`` and ``events``: as the engine reports them.
- ``analyses`` (schema 2): results of analyses kept with the session (a calibration, a noise
  analysis …): kind, name, the recordings they read, their parameters and result as JSON, and
  when they were made.

Schema versions: 1 the first; 2 adds ``analyses``. Opening an older file migrates it in place
(:data:`MIGRATIONS`, each step one transaction), so old files keep opening; a file of a newer
schema is refused.
"""

from __future__ import annotations

import contextlib
import sqlite3
from pathlib import Path

import numpy as np

from gyrosoft.i18n import QT_TRANSLATE_NOOP, Message
from gyrosoft.storage.places import journal_mode, sqlite_uri

FORMAT = "Gyrosoft session"
SCHEMA_VERSION = 2
CHUNK_ROWS = 65536
OVERVIEW_BIN = 1024
BUSY_TIMEOUT_S = 10.0

SCHEMA = """
CREATE TABLE IF NOT EXISTS session (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS recordings (
    id INTEGER PRIMARY KEY,
    name TEXT NOT NULL,
    state TEXT NOT NULL,
    kind TEXT NOT NULL,
    channels INTEGER NOT NULL,
    sample_rate_hz REAL NOT NULL,
    bits INTEGER, vmin REAL, vmax REAL, gain REAL,
    settings TEXT NOT NULL,
    device TEXT NOT NULL,
    started_utc TEXT NOT NULL,
    ended_utc TEXT,
    stop_reason TEXT,
    elapsed_s REAL,
    n_rows INTEGER NOT NULL DEFAULT 0,
    next_index INTEGER NOT NULL DEFAULT 0,
    counters TEXT NOT NULL DEFAULT '{}',
    clipped TEXT NOT NULL DEFAULT '[]',
    operator TEXT NOT NULL DEFAULT '',
    sensor_serial TEXT NOT NULL DEFAULT '',
    notes TEXT NOT NULL DEFAULT '',
    source TEXT NOT NULL DEFAULT '',
    writer_pid INTEGER
);
CREATE TABLE IF NOT EXISTS chunks (
    recording_id INTEGER NOT NULL REFERENCES recordings(id) ON DELETE CASCADE,
    first_row INTEGER NOT NULL,
    first_index INTEGER NOT NULL,
    n INTEGER NOT NULL,
    data BLOB NOT NULL,
    ov_index BLOB NOT NULL,
    ov_values BLOB NOT NULL,
    first_wall_utc REAL,
    PRIMARY KEY (recording_id, first_row)
);
CREATE INDEX IF NOT EXISTS chunks_by_index ON chunks (recording_id, first_index);
CREATE TABLE IF NOT EXISTS gaps (
    recording_id INTEGER NOT NULL REFERENCES recordings(id) ON DELETE CASCADE,
    first_index INTEGER NOT NULL,
    count INTEGER NOT NULL,
    estimated INTEGER NOT NULL
);
CREATE TABLE IF NOT EXISTS events (
    recording_id INTEGER NOT NULL REFERENCES recordings(id) ON DELETE CASCADE,
    sample_index INTEGER NOT NULL,
    kind TEXT NOT NULL,
    data TEXT NOT NULL
);
CREATE INDEX IF NOT EXISTS gaps_by_recording ON gaps (recording_id);
CREATE INDEX IF NOT EXISTS events_by_recording ON events (recording_id);
"""

ANALYSES = """
CREATE TABLE IF NOT EXISTS analyses (
    id INTEGER PRIMARY KEY,
    kind TEXT NOT NULL,
    name TEXT NOT NULL,
    recording_ids TEXT NOT NULL DEFAULT '[]',
    parameters TEXT NOT NULL DEFAULT '{}',
    result TEXT NOT NULL DEFAULT '{}',
    created_utc TEXT NOT NULL
);
CREATE INDEX IF NOT EXISTS analyses_by_kind ON analyses (kind);
"""

SCHEMA += ANALYSES

#: From version N to N + 1: the statements to run.
MIGRATIONS: dict[int, str] = {1: ANALYSES}


INSERT_CHUNK = (
    "INSERT OR REPLACE INTO chunks (recording_id, first_row, first_index, n, data, ov_index, ov_values,"
    " first_wall_utc) VALUES (?, ?, ?, ?, ?, ?, ?, ?)"
)


def migrate(con: sqlite3.Connection, version: int) -> None:
    """Bring a session of schema *version* up to :data:`SCHEMA_VERSION`, one step per transaction."""
    while version < SCHEMA_VERSION:
        con.execute("BEGIN IMMEDIATE")
        try:
            for statement in filter(str.strip, MIGRATIONS[version].split(";")):
                con.execute(statement)
            con.execute("UPDATE session SET value = ? WHERE key = 'schema_version'", (str(version + 1),))
            con.execute("COMMIT")
        except BaseException:
            con.execute("ROLLBACK")
            raise
        version += 1


def connect(path: Path) -> sqlite3.Connection:
    """A connection with the settings every user of the file needs (WAL, or a rollback journal
    on a network drive: see :mod:`gyrosoft.storage.places`; durable commits)."""
    if not Path(path).is_file():
        raise FileNotFoundError(path)
    con = sqlite3.connect(str(path), timeout=BUSY_TIMEOUT_S, isolation_level=None, check_same_thread=True)
    con.execute(f"PRAGMA journal_mode={journal_mode(path)}")
    con.execute("PRAGMA synchronous=FULL")  # a commit survives a power cut, not just a crash
    con.execute("PRAGMA foreign_keys=ON")
    return con


def read_rows(con: sqlite3.Connection, rid: int, r0: int, r1: int, dtype) -> tuple[np.ndarray, np.ndarray]:
    """Sample indices and values of rows r0 … r1 − 1 of recording *rid*."""
    # From the chunk that holds row r0 (found through the primary key) on: "first_row + n > r0"
    # alone cannot use the key, and would visit every chunk before r0 — a binary search over a
    # long recording made of such reads grew with its length.
    chunks = con.execute(
        "SELECT first_row, first_index, n, data FROM chunks WHERE recording_id = ? AND first_row < ?"
        " AND first_row >= COALESCE((SELECT first_row FROM chunks WHERE recording_id = ? AND first_row <= ?"
        " ORDER BY first_row DESC LIMIT 1), 0) AND first_row + n > ? ORDER BY first_row",
        (rid, r1, rid, r0, r0),
    ).fetchall()
    stored = np.dtype("<u2") if np.dtype(dtype) == np.uint16 else np.dtype("<f8")
    parts_index, parts_values = [], []
    for first_row, first_index, n, data in chunks:
        values = np.frombuffer(data, dtype=stored).reshape(n, -1)
        a, b = max(r0, first_row) - first_row, min(r1, first_row + n) - first_row
        parts_index.append(first_index + np.arange(a, b, dtype=np.int64))
        parts_values.append(values[a:b].astype(dtype))
    if not parts_index:
        return np.zeros(0, np.int64), np.zeros((0, 1), dtype)
    return np.concatenate(parts_index), np.concatenate(parts_values)


def connect_read_only(path: Path) -> sqlite3.Connection:
    """A connection that neither changes the file nor leaves a file beside it.

    - Another program has the session open (its ``-wal``/``-shm`` are there; or a crash left
      them): read through them, read-only, seeing its commits as they come.
    - Nobody has it open: an ordinary connection that refuses writes (``query_only``); closing
      it, as the last one, removes the ``-wal``/``-shm`` it made, so nothing is left.
    - The folder takes no files (a read-only medium): the file is read as immutable.
    """
    path = Path(path)
    uri = sqlite_uri(path.resolve())
    if any(Path(f"{path}{suffix}").exists() for suffix in ("-wal", "-shm")):
        con = sqlite3.connect(f"{uri}?mode=ro", uri=True, timeout=BUSY_TIMEOUT_S, isolation_level=None)
    else:
        con = sqlite3.connect(f"{uri}?mode=rw", uri=True, timeout=BUSY_TIMEOUT_S, isolation_level=None)
        try:
            con.execute("PRAGMA query_only=ON")
            con.execute("SELECT COUNT(*) FROM sqlite_master").fetchone()
        except sqlite3.OperationalError as exc:
            con.close()
            if "unable to open" not in str(exc):
                raise
            # It cannot make its -shm: a folder (or medium) that takes no files. Nobody can be
            # writing there, so the file is read as it is.
            con = sqlite3.connect(f"{uri}?mode=ro&immutable=1", uri=True, isolation_level=None)
        except BaseException:
            con.close()  # a damaged file: the -wal and -shm just made go with the connection
            raise
    con.execute("PRAGMA foreign_keys=ON")
    return con


def rollback(con: sqlite3.Connection) -> None:
    """Undo the transaction under way, quietly: after a disk full SQLite may have rolled it back
    itself, and a failing ROLLBACK must never hide the error that made it necessary."""
    with contextlib.suppress(sqlite3.Error):
        con.execute("ROLLBACK")


def is_busy(exc: sqlite3.Error) -> bool:
    """Whether *exc* is another connection holding the file (wait and retry), not a failure."""
    code = getattr(exc, "sqlite_errorcode", None)  # Python 3.11 and later
    if code is not None:
        return code & 0xFF in (sqlite3.SQLITE_BUSY, sqlite3.SQLITE_LOCKED)
    text = str(exc)
    return "locked" in text or "busy" in text


def write_failure(exc: sqlite3.Error) -> Message:
    """The user's words for why SQLite could not write: "the disk is full" above all."""
    code = getattr(exc, "sqlite_errorcode", 0) & 0xFF
    text = str(exc)
    if code == sqlite3.SQLITE_FULL or "full" in text:
        return Message("Session", QT_TRANSLATE_NOOP("Session", "the disk is full ({text})"), {"text": text})
    if code == sqlite3.SQLITE_READONLY or "readonly" in text:
        words = QT_TRANSLATE_NOOP("Session", "the file can no longer be written ({text})")
        return Message("Session", words, {"text": text})
    if code == sqlite3.SQLITE_IOERR or "I/O" in text:
        words = QT_TRANSLATE_NOOP("Session", "the disk could not be written: full or failing ({text})")
        return Message("Session", words, {"text": text})
    return Message("Session", text)
