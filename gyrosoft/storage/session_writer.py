"""Streaming a recording into a session file, from the engine's worker thread.

Samples collect in memory and are committed at least every ``COMMIT_EVERY_S`` (and whenever a
chunk fills), so a crash or a power cut loses at most the last second. The chunk being filled is
rewritten in place at each commit until it holds ``CHUNK_ROWS`` rows, so a day-long recording is
about a thousand chunks, not a hundred thousand slivers. Each commit is one transaction: sealed
chunks, the open chunk, gaps, events and totals together, so a crash never leaves samples
without the gaps that precede them. The SQL runs outside the in-memory lock, so the window's
reads never wait on the disk. The writer is also a :class:`RecordingView`: the window reads
committed rows from the file and the rest from memory.
"""

from __future__ import annotations

import json
import logging
import os
import sqlite3
import threading
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from gyrosoft.acquisition.device import Event
from gyrosoft.acquisition.recording import (
    Gap,
    GrowingRecording,
    RecordingEnd,
    RecordingInfo,
    RecordingWriteError,
)
from gyrosoft.analysis.envelope import minmax_envelope
from gyrosoft.i18n import QT_TRANSLATE_NOOP, Message
from gyrosoft.storage.filelock import FileLock
from gyrosoft.storage.session_schema import (
    CHUNK_ROWS,
    INSERT_CHUNK,
    OVERVIEW_BIN,
    connect,
    is_busy,
    read_rows,
    rollback,
    write_failure,
)

log = logging.getLogger(__name__)

COMMIT_EVERY_S = 0.5
FINAL_COMMIT_TRIES = 3  # each waits up to the connection's busy timeout


def lock_path(session: Path, recording_id: int) -> Path:
    return session.with_name(f".{session.name}.rec{recording_id}.lock")


class SessionWriteError(RecordingWriteError):
    """The session file could not be written (a disk full, another program holding it)."""


@dataclass
class _Chunk:
    first_row: int
    first_index: int
    wall: float  # when its first sample arrived (UTC, Unix seconds)
    parts: list[np.ndarray]
    rows: int = 0

    def data(self) -> np.ndarray:
        if len(self.parts) > 1:
            self.parts = [np.concatenate(self.parts)]
        return self.parts[0]


class SessionWriter(GrowingRecording):
    """A RecordingSink (and RecordingView) that writes one new recording into a session file."""

    def __init__(self, path: Path, name: str, operator: str = "", sensor_serial: str = "") -> None:
        self.path = Path(path)
        self.name = name
        self.operator, self.sensor_serial = operator, sensor_serial
        self.recording_id: int | None = None
        self.info: RecordingInfo | None = None
        self.end: RecordingEnd | None = None
        self.gaps: list[Gap] = []
        self.events: list[Event] = []
        self.counters: dict[str, int] = {}
        self._lock = threading.Lock()
        self._con: sqlite3.Connection | None = None  # the worker thread's connection
        self._file_lock: FileLock | None = None
        self._rows = 0
        self._next = 0
        self._clipped: np.ndarray = np.zeros(0, np.int64)
        self._open: _Chunk | None = None  # the chunk being filled
        self._sealed: list[_Chunk] = []  # full (or cut by a gap) chunks not yet in the file
        self._file_rows = 0  # rows before this are in sealed chunks already committed
        self._pending_gaps: list[Gap] = []
        self._pending_events: list[Event] = []
        self._last_commit = 0.0
        self._committed_rows = 0  # rows per channel in the file as of the last commit
        self._failure: Message | None = None  # why a commit failed (not busy): nothing more is written
        self._readers = threading.local()

    # --- RecordingSink (the worker thread) ---------------------------------------------------
    def begin(self, info: RecordingInfo) -> None:
        self.info = info
        self._clipped = np.zeros(info.stream.channels, np.int64)
        try:
            self._begin(info)
        except sqlite3.Error as exc:
            if self._con is not None:
                self._con.close()
                self._con = None
            raise SessionWriteError(
                QT_TRANSLATE_NOOP("Recording", "{file}: cannot start a recording: {reason}"),
                file=self.path.name,
                reason=write_failure(exc),
            ) from None
        self._last_commit = time.monotonic()

    def _begin(self, info: RecordingInfo) -> None:
        stream, conv = info.stream, info.stream.conversion
        con = self._con = connect(self.path)
        # The row and its writer's lock appear together: a reader can never see a recording
        # marked "recording" without a live lock, and take it for a crash.
        con.execute("BEGIN IMMEDIATE")
        try:
            cur = con.execute(
                "INSERT INTO recordings (name, state, kind, channels, sample_rate_hz, bits, vmin, vmax, gain,"
                " settings, device, started_utc, operator, sensor_serial, writer_pid)"
                " VALUES (?, 'recording', 'codes', ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                (
                    self.name,
                    stream.channels,
                    stream.sample_rate_hz,
                    conv.bits,
                    conv.vmin,
                    conv.vmax,
                    conv.gain,
                    json.dumps(info.settings.to_dict()),
                    json.dumps(asdict(info.device)),
                    info.started_utc.isoformat(),
                    self.operator,
                    self.sensor_serial,
                    os.getpid(),
                ),
            )
            self.recording_id = int(cur.lastrowid)
            lock = FileLock(lock_path(self.path, self.recording_id))
            if not lock.acquire():
                raise SessionWriteError(
                    QT_TRANSLATE_NOOP("Recording", "{file}: recording {id} is locked by another program"),
                    file=self.path.name,
                    id=self.recording_id,
                )
            self._file_lock = lock
            con.execute("COMMIT")
        except BaseException:
            rollback(con)
            raise

    def append(self, index: int, codes: np.ndarray) -> None:
        n = codes.shape[0]
        if n == 0:
            return
        assert self.info is not None
        max_code = self.info.stream.conversion.max_code
        with self._lock:
            if self._rows and index < self._next:
                raise ValueError(f"samples at {index} would overlap those up to {self._next}")
            done = 0
            while done < n:
                chunk = self._open
                if chunk is not None and (index + done != self._next or chunk.rows >= CHUNK_ROWS):
                    self._sealed.append(chunk)
                    chunk = self._open = None
                if chunk is None:
                    chunk = self._open = _Chunk(self._rows, index + done, time.time(), [])
                take = min(n - done, CHUNK_ROWS - chunk.rows)
                part = codes[done : done + take].copy()
                chunk.parts.append(part)
                chunk.rows += take
                self._rows += take
                self._next = index + done + take
                self._clipped += np.count_nonzero((part == 0) | (part == max_code), axis=0)
                done += take
        if time.monotonic() - self._last_commit >= COMMIT_EVERY_S:
            self._commit_or_wait()

    def add_gap(self, gap: Gap) -> None:
        with self._lock:
            self.gaps.append(gap)
            self._pending_gaps.append(gap)

    def add_event(self, event: Event) -> None:
        with self._lock:
            self.events.append(event)
            self._pending_events.append(event)

    def update_counters(self, counters: dict[str, int]) -> None:
        with self._lock:
            self.counters = dict(counters)

    def finish(self, end: RecordingEnd) -> None:
        """The last commit (retried while the file is busy), then the connection and the lock are
        let go whatever happens. After a failed commit only the end is marked, if the disk lets."""
        with self._lock:
            self.end = end
        try:
            if self._failure is not None:
                self._mark_ended(end)
                return
            for attempt in range(FINAL_COMMIT_TRIES):
                try:
                    self.commit(end)
                    return
                except sqlite3.Error as exc:
                    if not is_busy(exc):
                        raise self._failed(exc) from None
                    if attempt == FINAL_COMMIT_TRIES - 1:
                        unsaved = self._rows - self._committed_rows
                        raise SessionWriteError(
                            QT_TRANSLATE_NOOP(
                                "Recording",
                                "{file}: up to {n:,} samples could not be written ({reason}); "
                                "the rest is in the file",
                            ),
                            file=self.path.name,
                            n=unsaved,
                            reason=str(exc),
                        ) from None
        finally:
            if self._con is not None:
                self._con.close()
                self._con = None
            if self._file_lock is not None:
                self._file_lock.release()
                self._file_lock = None

    # --- committing ------------------------------------------------------------------------------
    def _commit_or_wait(self) -> None:
        """A commit during the run; if the file is busy, the samples wait in memory for the next.
        Any other failure (the disk full) stops the run at once: nothing more can be kept."""
        try:
            self.commit()
        except sqlite3.Error as exc:
            if not is_busy(exc):
                raise self._failed(exc) from None
            log.warning("session %s busy; samples kept in memory until the next commit", self.path)
            self._last_commit = time.monotonic()

    def _failed(self, exc: sqlite3.Error) -> SessionWriteError:
        self._failure = write_failure(exc)
        assert self.info is not None
        kept = self._committed_rows
        return SessionWriteError(
            QT_TRANSLATE_NOOP(
                "Recording",
                "{file}: {reason}; the recording stopped: the {n:,} samples per channel ({s:.1f} s) "
                "committed before are kept in the file",
            ),
            file=self.path.name,
            reason=self._failure,
            n=kept,
            s=kept / self.info.stream.sample_rate_hz,
        )

    def _mark_ended(self, end: RecordingEnd) -> None:
        """After a failed commit: the recording's end, without its unwritten samples. If even this
        cannot be written, the next open recovers the recording (its lock is free by then)."""
        assert self._con is not None
        try:
            self._con.execute("BEGIN IMMEDIATE")
            self._con.execute(
                "UPDATE recordings SET state = 'complete', ended_utc = ?, stop_reason = ?, elapsed_s = ?,"
                " writer_pid = NULL WHERE id = ?",
                (end.ended_utc.isoformat(), end.reason, end.elapsed_s, self.recording_id),
            )
            self._con.execute("COMMIT")
        except sqlite3.Error:
            rollback(self._con)

    def commit(self, end: RecordingEnd | None = None) -> None:
        """Make everything appended so far durable (worker thread), in one transaction."""
        assert self._con is not None
        with self._lock:  # take what to write; the SQL runs without the lock
            sealed = list(self._sealed)
            open_chunk = self._open
            open_data = open_chunk.data() if open_chunk is not None else None
            gaps, events = list(self._pending_gaps), list(self._pending_events)
            totals = (self._rows, self._next, json.dumps(self.counters), json.dumps(self._clipped.tolist()))
        chunks = [(c, c.data()) for c in sealed]
        if open_chunk is not None and open_data is not None:
            chunks.append((open_chunk, open_data))
        con = self._con
        con.execute("BEGIN IMMEDIATE")
        try:
            for chunk, data in chunks:
                ov_index, ov_values = minmax_envelope(data, chunk.first_index, OVERVIEW_BIN)
                con.execute(
                    INSERT_CHUNK,
                    (
                        self.recording_id,
                        chunk.first_row,
                        chunk.first_index,
                        data.shape[0],
                        data.astype("<u2").tobytes(),
                        ov_index.astype("<f8").tobytes(),
                        ov_values.astype("<u2").tobytes(),
                        chunk.wall,
                    ),
                )
            con.executemany(
                "INSERT INTO gaps (recording_id, first_index, count, estimated) VALUES (?, ?, ?, ?)",
                [(self.recording_id, g.index, g.count, int(g.estimated)) for g in gaps],
            )
            con.executemany(
                "INSERT INTO events (recording_id, sample_index, kind, data) VALUES (?, ?, ?, ?)",
                [(self.recording_id, e.index, e.kind, json.dumps(e.data)) for e in events],
            )
            con.execute(
                "UPDATE recordings SET n_rows = ?, next_index = ?, counters = ?, clipped = ? WHERE id = ?",
                (*totals, self.recording_id),
            )
            if end is not None:
                con.execute(
                    "UPDATE recordings SET state = 'complete', ended_utc = ?, stop_reason = ?,"
                    " elapsed_s = ?, writer_pid = NULL WHERE id = ?",
                    (end.ended_utc.isoformat(), end.reason, end.elapsed_s, self.recording_id),
                )
            con.execute("COMMIT")
        except BaseException:
            rollback(con)
            raise
        self._committed_rows = totals[0]
        with self._lock:  # what was written is no longer pending
            del self._sealed[: len(sealed)]
            del self._pending_gaps[: len(gaps)]
            del self._pending_events[: len(events)]
            if sealed:
                last = sealed[-1]
                self._file_rows = max(self._file_rows, last.first_row + last.rows)
        self._last_commit = time.monotonic()

    # --- RecordingView (any thread) ----------------------------------------------------------------
    @property
    def n_samples(self) -> int:
        return self._rows

    @property
    def annotations(self) -> dict[str, str]:
        return {
            "recording_name": self.name,
            "operator": self.operator,
            "sensor_serial": self.sensor_serial,
            "notes": "",
        }

    @property
    def next_index(self) -> int:
        return self._next

    def rows(self, r0: int, r1: int) -> tuple[np.ndarray, np.ndarray]:
        """Rows of committed sealed chunks from the file (this thread's own connection), the rest
        (sealed chunks not yet committed, and the open chunk) from memory."""
        with self._lock:
            r0, r1 = max(0, r0), min(r1, self._rows)
            file_rows = self._file_rows
            memory = [(c.first_row, c.first_index, c.data()) for c in self._sealed]
            if self._open is not None:
                memory.append((self._open.first_row, self._open.first_index, self._open.data()))
        parts_index, parts_codes = [], []
        if r0 < min(r1, file_rows):
            index, codes = read_rows(self._reader(), self.recording_id, r0, min(r1, file_rows), np.uint16)
            parts_index.append(index)
            parts_codes.append(codes.reshape(index.size, self.channels))
        for first_row, first_index, data in memory:
            a, b = max(r0, first_row) - first_row, min(r1, first_row + data.shape[0]) - first_row
            if b > a:
                parts_index.append(first_index + np.arange(a, b, dtype=np.int64))
                parts_codes.append(data[a:b])
        if not parts_index:
            return np.zeros(0, np.int64), np.zeros((0, self.channels), np.uint16)
        return np.concatenate(parts_index), np.concatenate(parts_codes)

    def _reader(self) -> sqlite3.Connection:
        con = getattr(self._readers, "con", None)
        if con is None:
            con = connect(self.path)
            self._readers.con = con
        return con
