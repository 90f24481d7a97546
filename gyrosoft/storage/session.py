"""A session file: recordings kept safe on disk from the moment their samples arrive.

:class:`Session` opens or creates a ``*.gyro`` file, lists its recordings, renames, deletes and
annotates them, imports tables into it, and hands out a :class:`SessionWriter` for a new
recording and a :class:`StoredRecording` (a read-only :class:`RecordingView`) for any recording,
including one another process is still writing. Opening a file also recovers recordings left
by a crash: a recording still marked ``recording`` whose writer's lock is free is marked
``recovered``; everything committed before the crash is in it. Windows frees a dead process's
lock only after a while, so opening waits a moment for the lock of a writer that is no longer
running, and :meth:`Session.recover` (the recording browser's refresh) tries again later.

On a network drive a session uses a rollback journal, not WAL (:mod:`gyrosoft.storage.places`):
:attr:`Session.journal` says which, :attr:`Session.storage_note` says so to the user.
"""

from __future__ import annotations

import errno
import itertools
import json
import os
import secrets
import sqlite3
import threading
import time
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

import numpy as np

from gyrosoft import __version__
from gyrosoft.acquisition.adc import Conversion, VoltsAsRecorded
from gyrosoft.acquisition.device import DeviceInfo, Event, StreamFormat
from gyrosoft.acquisition.recording import (
    Gap,
    RecordingEnd,
    RecordingInfo,
    Snapshot,
    StreamFacts,
    snapshot_of,
)
from gyrosoft.analysis.envelope import Run, bin_size_for, coarsen_envelope, minmax_envelope
from gyrosoft.files import in_use
from gyrosoft.files.in_use import FileInUseError
from gyrosoft.i18n import QT_TRANSLATE_NOOP, Message, MessageError
from gyrosoft.settings import AcquisitionSettings
from gyrosoft.storage.atomic import STEM_KEPT, partial_name
from gyrosoft.storage.filelock import FileLock, process_alive
from gyrosoft.storage.output_check import OutputError, check_output, reason_message
from gyrosoft.storage.places import journal_mode
from gyrosoft.storage.session_schema import (
    CHUNK_ROWS,
    FORMAT,
    INSERT_CHUNK,
    OVERVIEW_BIN,
    SCHEMA,
    SCHEMA_VERSION,
    connect,
    connect_read_only,
    migrate,
    read_rows,
    rollback,
    write_failure,
)
from gyrosoft.storage.session_writer import SessionWriter, lock_path

EDITABLE = ("name", "operator", "sensor_serial", "notes")
RECOVERED_REASON = "recovered after the program ended unexpectedly"
INTERRUPTED_REASON = "the program recording it ended unexpectedly (not yet marked recovered)"
RECOVERY_TRIES = 5  # at opening, while a dead writer's lock is still held (Windows frees it late) …
RECOVERY_WAIT_S = 0.2  # … this far apart
_pause = time.sleep


class SessionError(MessageError):
    """A session file that cannot be used: :attr:`message` names the file and the reason,
    translatably (the window translates it; ``str()`` is the English the CLI prints)."""

    CONTEXT = "Session"


@dataclass(frozen=True)
class RecordingSummary:
    """One line of the recording browser."""

    id: int
    name: str
    state: str  # "recording", "complete" or "recovered"
    started_utc: str
    channels: int
    sample_rate_hz: float
    n_samples: int
    samples_lost: int
    operator: str
    sensor_serial: str
    notes: str
    device: str
    source: str

    @property
    def duration_s(self) -> float:
        return self.n_samples / self.sample_rate_hz


class Session:
    def __init__(self, path: Path, create: bool = False, read_only: bool = False) -> None:
        self.path = Path(path)
        self.read_only = read_only
        self.recovered: list[int] = []
        self._owner = threading.get_ident()
        self._local = threading.local()
        self.con: sqlite3.Connection | None = None
        try:
            if create:
                _create_atomically(self.path)
            elif self.path.is_dir():
                raise SessionError(
                    QT_TRANSLATE_NOOP("Session", "{path}: that is a folder, not a session file"),
                    path=self.path,
                )
            elif not self.path.is_file():
                raise SessionError(
                    QT_TRANSLATE_NOOP("Session", "{path}: no such session file"), path=self.path
                )
            _check_is_session(self.path)  # read-only: a file that is not ours stays untouched
            self.con = connect_read_only(self.path) if read_only else connect(self.path)
            self._check_version()
            if not read_only:
                self.recovered = self._recover_at_open()
        except BaseException as exc:
            if self.con is not None:
                self.con.close()  # as the last connection, it takes its -wal and -shm with it
            if isinstance(exc, sqlite3.DatabaseError):
                raise SessionError(
                    QT_TRANSLATE_NOOP("Session", "{path}: not a readable Gyrosoft session file ({reason})"),
                    path=self.path,
                    reason=str(exc),
                ) from None
            if isinstance(exc, OSError):
                raise SessionError(
                    QT_TRANSLATE_NOOP("Session", "{path}: cannot be opened: {reason}"),
                    path=self.path,
                    reason=reason_message(exc),
                ) from None
            raise

    @classmethod
    def open(cls, path: Path | str, read_only: bool = False) -> Session:
        """Open an existing session; *read_only* changes nothing and leaves no file beside it
        (no crash recovery either: a recording left by a crash reads as ``interrupted``)."""
        return cls(Path(path), read_only=read_only)

    @classmethod
    def create(cls, path: Path | str) -> Session:
        """Open *path*, creating an empty session there if there is none."""
        return cls(Path(path), create=True)

    def close(self) -> None:
        if self.con is not None:
            self.con.close()

    @property
    def journal(self) -> str:
        """SQLite's journal mode in use: ``wal``, or ``delete`` (a rollback journal)."""
        return str(self.con.execute("PRAGMA journal_mode").fetchone()[0]).lower()

    @property
    def storage_note(self) -> Message | None:
        """What the user should know about where the file is: on a network drive, that it is
        written with a rollback journal, one program at a time."""
        if self.read_only or journal_mode(self.path) == "wal":
            return None
        return Message(
            "Session",
            QT_TRANSLATE_NOOP(
                "Session",
                "{file} is on a network drive: it is written with a rollback journal instead of a "
                "write-ahead log, so only one program at a time should record into it",
            ),
            {"file": self.path.name},
        )

    def recover(self) -> list[int]:
        """Recover the recordings whose writer has died since the last look (a lock Windows had
        not yet freed at opening); their ids, also added to :attr:`recovered`."""
        if self.read_only:
            return []
        found = self._recover()
        self.recovered += found
        return found

    def writer_alive(self, rid: int) -> bool:
        """Whether a live process holds the writer's lock of recording *rid* (never creates it)."""
        lock = FileLock(lock_path(self.path, rid))
        if not lock.acquire(create=False):
            return lock.path.exists()
        lock.release(remove=False)
        return False

    def reader(self) -> sqlite3.Connection:
        """A connection for the calling thread (SQLite connections belong to their thread): an
        export running in a worker thread reads through its own."""
        if threading.get_ident() == self._owner:
            return self.con
        con = getattr(self._local, "con", None)
        if con is None:
            con = self._local.con = connect_read_only(self.path) if self.read_only else connect(self.path)
        return con

    def _check_version(self) -> None:
        facts = dict(self.con.execute("SELECT key, value FROM session"))
        try:
            version = int(facts.get("schema_version", "1"))
        except ValueError:
            raise SessionError(
                QT_TRANSLATE_NOOP("Session", "{path}: its schema version {version!r} is not a number"),
                path=self.path,
                version=facts["schema_version"],
            ) from None
        if version > SCHEMA_VERSION:
            raise SessionError(
                QT_TRANSLATE_NOOP(
                    "Session",
                    "{path}: written by a newer Gyrosoft (schema {version}); this one reads up to {known}",
                ),
                path=self.path,
                version=facts["schema_version"],
                known=SCHEMA_VERSION,
            )
        if version < SCHEMA_VERSION and not self.read_only:  # a read-only look changes nothing
            migrate(self.con, version)

    def _recover_at_open(self) -> list[int]:
        """Recover, and wait a moment for the locks of writers that are no longer running."""
        recovered = self._recover()
        for _ in range(RECOVERY_TRIES):
            if not self._dead_writer_locked():
                break
            _pause(RECOVERY_WAIT_S)
            recovered += self._recover()
        return recovered

    def _dead_writer_locked(self) -> bool:
        """Whether a recording marked ``recording`` names a writer process that is not running
        here while its lock is still held (a writer on another computer looks the same, and is
        waited for as briefly)."""
        rows = self.con.execute("SELECT id, writer_pid FROM recordings WHERE state = 'recording'").fetchall()
        return any(
            pid is not None and pid != os.getpid() and not process_alive(pid) and self.writer_alive(rid)
            for rid, pid in rows
        )

    def _recover(self) -> list[int]:
        """Mark recordings whose writer died as recovered; their committed samples stand."""
        recovered = []
        for (rid,) in self.con.execute("SELECT id FROM recordings WHERE state = 'recording'").fetchall():
            lock = FileLock(lock_path(self.path, rid))
            if not lock.acquire():
                continue  # its writer is alive: a recording in progress, readable as it grows
            try:
                self.con.execute("BEGIN IMMEDIATE")
                self._repair_totals(rid)
                ended = self._last_sample_time(rid)
                cur = self.con.execute(
                    "UPDATE recordings SET state = 'recovered', writer_pid = NULL, ended_utc = ?,"
                    " stop_reason = ? WHERE id = ? AND state = 'recording'",
                    (ended, RECOVERED_REASON, rid),
                )
                self.con.execute("COMMIT")
                if cur.rowcount:
                    recovered.append(rid)
            finally:
                lock.release()
        return recovered

    def _last_sample_time(self, rid: int) -> str | None:
        """When the last committed sample arrived (its chunk's wall time plus its place in it)."""
        row = self.con.execute(
            "SELECT c.first_wall_utc, c.n, r.sample_rate_hz FROM chunks c"
            " JOIN recordings r ON r.id = c.recording_id"
            " WHERE c.recording_id = ? ORDER BY c.first_row DESC LIMIT 1",
            (rid,),
        ).fetchone()
        if row is None or row[0] is None:
            return None
        wall, n, rate = row
        return datetime.fromtimestamp(wall + (n - 1) / rate, timezone.utc).isoformat()

    def _repair_totals(self, rid: int) -> None:
        """After a crash the totals may trail the chunks: recount them from the chunks."""
        row = self.con.execute(
            "SELECT COALESCE(SUM(n), 0), COALESCE(MAX(first_index + n), 0)"
            " FROM chunks WHERE recording_id = ?",
            (rid,),
        ).fetchone()
        self.con.execute(
            "UPDATE recordings SET n_rows = ?, next_index = ? WHERE id = ?", (row[0], row[1], rid)
        )

    # --- listing and editing -------------------------------------------------------------------
    def recordings(self) -> list[RecordingSummary]:
        # Through the calling thread's connection: analysis jobs list the recordings they read.
        rows = (
            self.reader()
            .execute(
                "SELECT r.id, r.name, r.state, r.started_utc, r.channels, r.sample_rate_hz, r.n_rows,"
                " (SELECT COALESCE(SUM(count), 0) FROM gaps g WHERE g.recording_id = r.id),"
                " r.operator, r.sensor_serial, r.notes, r.device, r.source FROM recordings r ORDER BY r.id"
            )
            .fetchall()
        )
        return [
            RecordingSummary(*row[:11], device=json.loads(row[11]).get("description", ""), source=row[12])
            for row in rows
        ]

    def find(self, name_or_index: str) -> int:
        """A recording's id from its name, or from its position (1, 2 …) in the list."""
        summaries = self.recordings()
        by_name = [s.id for s in summaries if s.name == name_or_index]
        if len(by_name) == 1:
            return by_name[0]
        if len(by_name) > 1:
            raise SessionError(
                QT_TRANSLATE_NOOP("Session", "{file}: {n} recordings are named {name!r}; give its number"),
                file=self.path.name,
                n=len(by_name),
                name=name_or_index,
            )
        if name_or_index.isdigit() and 1 <= int(name_or_index) <= len(summaries):
            return summaries[int(name_or_index) - 1].id
        names = ", ".join(f"{i}: {s.name}" for i, s in enumerate(summaries, start=1)) or "none"
        raise SessionError(
            QT_TRANSLATE_NOOP("Session", "{file}: no recording {name!r} (there are: {names})"),
            file=self.path.name,
            name=name_or_index,
            names=names,
        )

    def update(self, rid: int, **fields: str) -> None:
        """Set a recording's name, operator, sensor serial number or notes."""
        unknown = set(fields) - set(EDITABLE)
        if unknown:
            raise ValueError(f"not editable: {', '.join(sorted(unknown))}")
        if "name" in fields and not fields["name"].strip():
            raise ValueError("a recording needs a name")
        for key, value in fields.items():
            self.con.execute(f"UPDATE recordings SET {key} = ? WHERE id = ?", (value, rid))

    def delete(self, rid: int) -> None:
        if self.recording(rid).state == "recording":
            raise SessionError(
                QT_TRANSLATE_NOOP("Session", "{file}: recording {rid} is still being recorded"),
                file=self.path.name,
                rid=rid,
            )
        self.con.execute("BEGIN IMMEDIATE")
        for table in ("chunks", "gaps", "events"):
            self.con.execute(f"DELETE FROM {table} WHERE recording_id = ?", (rid,))
        self.con.execute("DELETE FROM recordings WHERE id = ?", (rid,))
        self.con.execute("COMMIT")

    def next_name(self) -> str:
        """ "Recording N", N one more than the recordings there are, and not a name in use."""
        names = {s.name for s in self.recordings()}
        n = len(names) + 1
        while f"Recording {n}" in names:
            n += 1
        return f"Recording {n}"

    # --- recordings in and out -------------------------------------------------------------------
    def new_recording(
        self, name: str | None = None, operator: str = "", sensor_serial: str = ""
    ) -> SessionWriter:
        """A sink for the engine: the recording is created when the engine begins it."""
        return SessionWriter(self.path, name or self.next_name(), operator, sensor_serial)

    def recording(self, rid: int) -> StoredRecording:
        return StoredRecording(self, rid)

    def add_table(
        self,
        name: str,
        info: RecordingInfo,
        index: np.ndarray,
        values: np.ndarray,
        metadata: dict[str, Any] | None = None,
        source: str = "",
        events: tuple[Event, ...] | list[Event] = (),
        annotations: dict[str, str] | None = None,
        counters: dict[str, int] | None = None,
        stop_reason: str = "imported",
        state: str = "complete",
    ) -> int:
        """Store a whole recording at once (an import, or a recording copied from another
        session with its events and the operator's words), in one transaction: all or nothing.
        *state* is ``complete``, or ``partial`` for a copy of a recording that was still being
        recorded (or had been interrupted): the copy lacks what came after."""
        if state not in ("complete", "partial"):
            raise ValueError(f"a stored table is complete or partial, not {state!r}")
        stream, scale = info.stream, info.stream.conversion
        volts = isinstance(scale, VoltsAsRecorded)
        dtype = "<f8" if volts else "<u2"
        values = np.asarray(values, dtype=np.float64 if volts else np.uint16)
        con = self.con
        con.execute("BEGIN IMMEDIATE")
        try:
            cur = con.execute(
                "INSERT INTO recordings (name, state, kind, channels, sample_rate_hz,"
                " bits, vmin, vmax, gain, settings, device, started_utc, ended_utc,"
                " stop_reason, n_rows, next_index, counters, source)"
                " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                (
                    name,
                    state,
                    "volts" if volts else "codes",
                    stream.channels,
                    stream.sample_rate_hz,
                    None if volts else scale.bits,
                    None if volts else scale.vmin,
                    None if volts else scale.vmax,
                    None if volts else scale.gain,
                    json.dumps(info.settings.to_dict()),
                    json.dumps(
                        {
                            "kind": info.device.kind,
                            "description": info.device.description,
                            "identification": {**info.device.identification, **(metadata or {})},
                        }
                    ),
                    info.started_utc.isoformat(),
                    info.started_utc.isoformat(),
                    stop_reason,
                    int(values.shape[0]),
                    int(index[-1]) + 1 if index.size else 0,
                    json.dumps(counters or {"samples_recorded": int(values.shape[0])}),
                    source,
                ),
            )
            rid = int(cur.lastrowid)
            runs = np.flatnonzero(np.diff(index) != 1) + 1
            bounds = [0, *runs.tolist(), index.size]
            for a, b in itertools.pairwise(bounds):
                if a:  # a run after the first begins after a gap
                    con.execute(
                        "INSERT INTO gaps (recording_id, first_index, count, estimated) VALUES (?, ?, ?, 0)",
                        (rid, int(index[a - 1]) + 1, int(index[a] - index[a - 1] - 1)),
                    )
                for start in range(a, b, CHUNK_ROWS):
                    stop = min(b, start + CHUNK_ROWS)
                    data = values[start:stop]
                    ov_index, ov_values = minmax_envelope(data, int(index[start]), OVERVIEW_BIN)
                    con.execute(
                        INSERT_CHUNK,
                        (
                            rid,
                            start,
                            int(index[start]),
                            stop - start,
                            data.astype(dtype).tobytes(),
                            ov_index.astype("<f8").tobytes(),
                            ov_values.astype(dtype).tobytes(),
                            None,  # an import: when the samples were taken is not known to the second
                        ),
                    )
            con.executemany(
                "INSERT INTO events (recording_id, sample_index, kind, data) VALUES (?, ?, ?, ?)",
                [(rid, e.index, e.kind, json.dumps(e.data)) for e in events],
            )
            words = dict(annotations or {})
            words.pop("recording_name", None)  # the name is the recording's own column
            for key in ("operator", "sensor_serial", "notes"):
                if words.get(key):
                    con.execute(f"UPDATE recordings SET {key} = ? WHERE id = ?", (words[key], rid))
            con.execute("COMMIT")
        except sqlite3.Error as exc:
            rollback(con)
            raise SessionError(
                QT_TRANSLATE_NOOP("Session", "{path}: cannot be written: {reason}"),
                path=self.path,
                reason=write_failure(exc),
            ) from None
        except BaseException:
            rollback(con)
            raise
        return rid

    def save_as(self, target: Path) -> None:
        """Copy the whole session to *target* (SQLite's online backup: consistent while in use).

        A session already at *target* is replaced only if nobody is recording into it, nor
        holding it open; its write-ahead log goes with it, so none of its old pages can creep into
        the copy. The copy is made under a unique hidden name, which no failure leaves behind.
        """
        target = Path(target)
        if target.resolve() == self.path.resolve():
            raise SessionError(
                QT_TRANSLATE_NOOP("Session", "{path}: that is this session's own file"), path=target
            )
        try:
            check_output(target)
        except OutputError as exc:
            raise SessionError(exc.message) from None
        if target.exists() and _recording_into(target):
            raise SessionError(
                QT_TRANSLATE_NOOP(
                    "Session", "{path}: another program is recording into it; choose another name"
                ),
                path=target,
            )
        tmp = partial_name(target)
        try:
            dest = sqlite3.connect(str(tmp))
            try:
                self.con.backup(dest)
                dest.execute("PRAGMA journal_mode=DELETE")  # the copy is one self-contained file
            finally:
                dest.close()
            with open(tmp, "rb+") as fh:
                os.fsync(fh.fileno())
            for suffix in ("-wal", "-shm"):
                if not in_use.remove(Path(f"{target}{suffix}")):
                    raise FileInUseError(target)  # another program has the old session open
            in_use.replace(tmp, target)
        except FileInUseError as exc:
            raise SessionError(exc.message) from None
        except sqlite3.Error as exc:
            raise SessionError(
                QT_TRANSLATE_NOOP("Session", "{path}: cannot be written: {reason}"),
                path=target,
                reason=write_failure(exc),
            ) from None
        finally:
            in_use.remove(tmp)  # gone already when the copy took its place
            in_use.remove(Path(f"{tmp}-journal"))


def _check_is_session(path: Path) -> None:
    """Refuse, without writing anything or leaving any file, what is not a Gyrosoft session: an
    empty file, a file that is no SQLite database, or another program's database.

    The file is never opened but by SQLite: closing a descriptor of it (after reading its header)
    would drop every POSIX lock this process holds on it, and the window reads its own session
    so (the lab report) while it records into it: another program closing the session then
    takes itself for its last user and deletes the write-ahead log the recording is written to."""
    if os.stat(path).st_size == 0:
        raise SessionError(
            QT_TRANSLATE_NOOP("Session", "{path}: an empty file, not a Gyrosoft session file"), path=path
        )
    if not os.access(path, os.R_OK):
        raise PermissionError(errno.EACCES, os.strerror(errno.EACCES), str(path))
    try:
        con = connect_read_only(path)
        try:
            tables = {r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type='table'")}
            facts = dict(con.execute("SELECT key, value FROM session")) if "session" in tables else {}
        finally:
            con.close()
    except sqlite3.DatabaseError as exc:
        if "not a database" not in str(exc):
            raise
        raise SessionError(
            QT_TRANSLATE_NOOP("Session", "{path}: not a Gyrosoft session file"), path=path
        ) from None
    if facts.get("format") != FORMAT:
        if tables:
            raise SessionError(
                QT_TRANSLATE_NOOP("Session", "{path}: an SQLite file, but not a Gyrosoft session"), path=path
            )
        raise SessionError(QT_TRANSLATE_NOOP("Session", "{path}: not a Gyrosoft session file"), path=path)


def _create_atomically(path: Path) -> None:
    """Make an empty session at *path* unless a file is there, so that no other program can
    ever see it half made: it is built under a hidden name, then linked into place, which fails
    if another process got there first (theirs is then used, as a session it already is)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    try:
        check_output(path)
    except OutputError as exc:
        raise SessionError(exc.message) from None
    if path.exists():
        return
    tmp = creating_name(path)
    try:
        _build_empty(tmp)
        _place_new(tmp, path)
    except sqlite3.Error as exc:
        raise SessionError(
            QT_TRANSLATE_NOOP("Session", "{path}: cannot be created: {reason}"),
            path=path,
            reason=write_failure(exc),
        ) from None
    finally:
        tmp.unlink(missing_ok=True)


def creating_name(path: Path) -> Path:
    """The hidden name a new session is built under, beside *path*."""
    return path.with_name(f".{path.stem[:STEM_KEPT]}.{secrets.token_hex(4)}.creating")


def _build_empty(tmp: Path) -> None:
    """An empty session, schema and facts, in WAL mode (kept in the file's header); with a
    rollback journal on a network drive."""
    con = sqlite3.connect(str(tmp), isolation_level=None)
    try:
        con.executescript(SCHEMA)
        con.executemany(
            "INSERT INTO session (key, value) VALUES (?, ?)",
            [
                ("format", FORMAT),
                ("schema_version", str(SCHEMA_VERSION)),
                ("created_utc", datetime.now(timezone.utc).isoformat(timespec="seconds")),
                ("program", f"Gyrosoft {__version__}"),
            ],
        )
        con.execute(f"PRAGMA journal_mode={journal_mode(tmp)}")  # WAL is kept in the file's header
    finally:
        con.close()


def _place_new(tmp: Path, path: Path) -> None:
    """Give *tmp* the name *path*, only if nothing has that name yet (atomically where it can)."""
    try:
        if os.name == "nt":
            os.rename(tmp, path)  # refuses an existing target on Windows
        else:
            os.link(tmp, path)  # refuses an existing target; rename would replace it
    except FileExistsError:
        return  # another process made it first
    except OSError:  # a file system without hard links: the small race is the lesser harm
        if not path.exists():
            os.replace(tmp, path)


def _recording_into(path: Path) -> bool:
    """Whether some process holds a writer's lock on a recording of the session at *path*."""
    for lock_file in path.parent.glob(f".{path.name}.rec*.lock"):
        lock = FileLock(lock_file)
        if not lock.acquire():
            return True
        lock.release(remove=False)
    return False


class StoredRecording(StreamFacts):
    """A recording in a session file, read as it stands (and as it grows, if still recording)."""

    def __init__(self, session: Session, rid: int) -> None:
        self.session = session
        self.id = self.recording_id = rid
        row = (
            session.reader()
            .execute(
                "SELECT name, state, kind, channels, sample_rate_hz, bits, vmin, vmax, gain,"
                " settings, device, started_utc, source FROM recordings WHERE id = ?",
                (rid,),
            )
            .fetchone()
        )
        if row is None:
            raise SessionError(
                QT_TRANSLATE_NOOP("Session", "{file}: no recording {rid}"), file=session.path.name, rid=rid
            )
        name, _state, kind, channels, rate, bits, vmin, vmax, gain, settings, device, started, source = row
        self.name, self.source = name, source
        scale = VoltsAsRecorded() if kind == "volts" else Conversion(bits, vmin, vmax, gain)
        self._dtype = np.float64 if kind == "volts" else np.uint16
        d = json.loads(device)
        self.info = RecordingInfo(
            AcquisitionSettings.from_dict(json.loads(settings)),
            StreamFormat(channels, rate, scale),
            DeviceInfo(d.get("kind", ""), d.get("description", ""), d.get("identification", {})),
            datetime.fromisoformat(started),
        )

    @property
    def state(self) -> str:
        """As the file says; in a session opened read-only, ``interrupted`` for a recording
        still marked ``recording`` whose writer is gone (the next writable open recovers it)."""
        return self._live_state(self._row("state")[0])

    def _live_state(self, state: str) -> str:
        if state == "recording" and self.session.read_only and not self.session.writer_alive(self.id):
            return "interrupted"
        return state

    @property
    def annotations(self) -> dict[str, str]:
        """What the operator wrote about the recording, for exports' metadata."""
        name, operator, sensor, notes = self._row("name, operator, sensor_serial, notes")
        return {"recording_name": name, "operator": operator, "sensor_serial": sensor, "notes": notes}

    # --- RecordingView ------------------------------------------------------------------------------
    def _row(self, columns: str) -> tuple:
        return (
            self.session.reader()
            .execute(f"SELECT {columns} FROM recordings WHERE id = ?", (self.id,))
            .fetchone()
        )

    @property
    def end(self) -> RecordingEnd | None:
        state, ended, reason, elapsed = self._row("state, ended_utc, stop_reason, elapsed_s")
        state = self._live_state(state)
        if state == "recording":
            return None
        when = datetime.fromisoformat(ended) if ended else self.info.started_utc
        if state in ("recovered", "interrupted"):
            words = RECOVERED_REASON if state == "recovered" else INTERRUPTED_REASON
            return RecordingEnd(when, words, (when - self.info.started_utc).total_seconds())
        return RecordingEnd(when, reason or "", elapsed or 0.0)

    @property
    def gaps(self) -> list[Gap]:
        rows = self.session.reader().execute(
            "SELECT first_index, count, estimated FROM gaps WHERE recording_id = ? ORDER BY first_index",
            (self.id,),
        )
        return [Gap(i, c, bool(e)) for i, c, e in rows]

    @property
    def events(self) -> list[Event]:
        rows = self.session.reader().execute(
            "SELECT sample_index, kind, data FROM events WHERE recording_id = ? ORDER BY rowid", (self.id,)
        )
        return [Event(i, k, json.loads(d)) for i, k, d in rows]

    @property
    def counters(self) -> dict[str, int]:
        return json.loads(self._row("counters")[0])

    @property
    def n_samples(self) -> int:
        return int(self._row("n_rows")[0])

    @property
    def clipped(self) -> list[int]:
        return json.loads(self._row("clipped")[0]) or [0] * self.channels

    def snapshot(self) -> Snapshot:
        con = self.session.reader()
        con.execute("BEGIN")  # one read transaction: all of it as of one commit
        try:
            n, counters, clipped, following = self._row("n_rows, counters, clipped, next_index")
            end = self.end
            gaps, events = self.gaps, self.events
        finally:
            con.execute("COMMIT")
        clipped_list = json.loads(clipped) or [0] * self.channels
        return snapshot_of(n, following, gaps, events, clipped_list, json.loads(counters), end)

    def rows(self, r0: int, r1: int) -> tuple[np.ndarray, np.ndarray]:
        index, values = read_rows(self.session.reader(), self.id, max(0, r0), r1, self._dtype)
        return index, values.reshape(index.size, self.channels)

    # --- for drawing -------------------------------------------------------------------------
    def span(self) -> tuple[int, int]:
        first = (
            self.session.reader()
            .execute(
                "SELECT MIN(first_index), MAX(first_index + n) FROM chunks WHERE recording_id = ?", (self.id,)
            )
            .fetchone()
        )
        return (first[0] or 0, first[1] or 0)

    def drawable_span(self) -> tuple[int, int]:
        """What a plot of "all data" shows (the same as :meth:`span` for a stored recording)."""
        return self.span()

    def envelope(self, i0: int, i1: int, max_bins: int) -> list[Run]:
        """Min/max envelopes of [i0, i1), one per gap-free run: from the stored overview when the
        span is long, from the samples when it is short. Memory stays within a few screenfuls."""
        b = bin_size_for(max(0, i1 - i0), max_bins)
        use_overview = b >= OVERVIEW_BIN
        column = "ov_index, ov_values" if use_overview else "data"
        chunks = (
            self.session.reader()
            .execute(
                f"SELECT first_index, n, {column} FROM chunks WHERE recording_id = ? AND first_index < ?"
                " AND first_index + n > ? ORDER BY first_index",
                (self.id, i1, i0),
            )
            .fetchall()
        )
        stored = np.dtype("<f8") if self._dtype == np.float64 else np.dtype("<u2")
        runs: list[Run] = []
        pieces: list[tuple[np.ndarray, np.ndarray]] = []
        last_end: int | None = None

        def close_run() -> None:
            if pieces:
                runs.append(
                    Run(np.concatenate([p[0] for p in pieces]), np.concatenate([p[1] for p in pieces]))
                )
                pieces.clear()

        for row in chunks:
            first_index, n = row[0], row[1]
            if last_end is not None and first_index != last_end:
                close_run()
            last_end = first_index + n
            if use_overview:
                x = np.frombuffer(row[2], dtype="<f8")
                y = np.frombuffer(row[3], dtype=stored).reshape(x.size, self.channels)
                keep = (x >= i0) & (x < i1)
                pieces.append(coarsen_envelope(x[keep], y[keep], b))
            else:
                values = np.frombuffer(row[2], dtype=stored).reshape(n, self.channels)
                a, z = max(i0, first_index) - first_index, min(i1, first_index + n) - first_index
                pieces.append(minmax_envelope(values[a:z], first_index + a, b))
        close_run()
        return runs
