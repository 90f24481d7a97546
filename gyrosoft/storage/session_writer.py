"""Streaming a recording into a session file, from the engine's worker thread.

Samples collect in memory and are committed at least every ``COMMIT_EVERY_S`` (and whenever a
chunk fills), so a crash or a power cut loses at most the last half second. The chunk being
filled is rewritten in place at each commit until it holds ``CHUNK_ROWS`` rows, so a day-long
recording is about a thousand chunks, not a hundred thousand slivers. The writer is also a
:class:`RecordingView`: the window reads committed rows from the file and the rest from memory.
"""

from __future__ import annotations

import json
import os
import threading
import time
from dataclasses import asdict
from pathlib import Path

import numpy as np

from gyrosoft.acquisition.device import Event
from gyrosoft.acquisition.recording import (
    Gap,
    RecordingEnd,
    RecordingInfo,
    Snapshot,
    StreamFacts,
    snapshot_of,
)
from gyrosoft.analysis.envelope import minmax_envelope
from gyrosoft.storage.filelock import FileLock
from gyrosoft.storage.session_schema import CHUNK_ROWS, INSERT_CHUNK, OVERVIEW_BIN, connect

COMMIT_EVERY_S = 0.5


def lock_path(session: Path, recording_id: int) -> Path:
    return session.with_name(f".{session.name}.rec{recording_id}.lock")


class SessionWriter(StreamFacts):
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
        self._con = None  # the worker thread's connection
        self._file_lock: FileLock | None = None
        self._rows = 0
        self._next = 0
        self._clipped: np.ndarray = np.zeros(0, np.int64)
        self._chunk_first_row = 0  # the open chunk: its first row and first sample index
        self._chunk_first_index = 0
        self._chunk: list[np.ndarray] = []  # its rows (committed or not)
        self._chunk_rows = 0
        self._chunk_wall = 0.0  # when its first sample arrived (UTC, Unix seconds)
        self._pending_gaps: list[Gap] = []
        self._pending_events: list[Event] = []
        self._last_commit = 0.0
        self._readers = threading.local()

    # --- RecordingSink (the worker thread) ---------------------------------------------------
    def begin(self, info: RecordingInfo) -> None:
        self.info = info
        stream, conv = info.stream, info.stream.conversion
        self._clipped = np.zeros(stream.channels, np.int64)
        self._con = connect(self.path)
        cur = self._con.execute(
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
        self._file_lock = FileLock(lock_path(self.path, self.recording_id))
        self._file_lock.acquire()
        self._last_commit = time.monotonic()

    def append(self, index: int, codes: np.ndarray) -> None:
        n = codes.shape[0]
        if n == 0:
            return
        assert self.info is not None
        max_code = self.info.stream.conversion.max_code
        with self._lock:
            if self._rows and index < self._next:
                raise ValueError(f"samples at {index} would overlap those up to {self._next}")
            if self._chunk_rows and (index != self._next or self._chunk_rows >= CHUNK_ROWS):
                self._seal_chunk()
            if not self._chunk_rows:
                self._chunk_first_row, self._chunk_first_index = self._rows, index
                self._chunk_wall = time.time()
            room = CHUNK_ROWS - self._chunk_rows
            first, rest = codes[:room], codes[room:]
            self._chunk.append(first.copy())
            self._chunk_rows += first.shape[0]
            self._rows += first.shape[0]
            self._next = index + first.shape[0]
            self._clipped += np.count_nonzero((first == 0) | (first == max_code), axis=0)
        if rest.shape[0]:
            self.append(index + first.shape[0], rest)
            return
        if time.monotonic() - self._last_commit >= COMMIT_EVERY_S:
            self.commit()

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
        with self._lock:
            self.end = end
        self.commit(end)
        assert self._con is not None and self._file_lock is not None
        self._con.close()
        self._con = None
        self._file_lock.release()

    # --- committing ------------------------------------------------------------------------------
    def _seal_chunk(self) -> None:
        """Write the open chunk for the last time (called with the lock held)."""
        self._write_chunk()
        self._chunk, self._chunk_rows = [], 0

    def _write_chunk(self) -> None:
        if not self._chunk_rows:
            return
        assert self._con is not None
        data = np.concatenate(self._chunk) if len(self._chunk) > 1 else self._chunk[0]
        self._chunk = [data]
        ov_index, ov_values = minmax_envelope(data, self._chunk_first_index, OVERVIEW_BIN)
        self._con.execute(
            INSERT_CHUNK,
            (
                self.recording_id,
                self._chunk_first_row,
                self._chunk_first_index,
                self._chunk_rows,
                data.astype("<u2").tobytes(),
                ov_index.astype("<f8").tobytes(),
                ov_values.astype("<u2").tobytes(),
                self._chunk_wall,
            ),
        )

    def commit(self, end: RecordingEnd | None = None) -> None:
        """Make everything appended so far durable (worker thread)."""
        assert self._con is not None
        with self._lock:
            con = self._con
            con.execute("BEGIN IMMEDIATE")
            try:
                self._write_chunk()
                con.executemany(
                    "INSERT INTO gaps (recording_id, first_index, count, estimated) VALUES (?, ?, ?, ?)",
                    [(self.recording_id, g.index, g.count, int(g.estimated)) for g in self._pending_gaps],
                )
                con.executemany(
                    "INSERT INTO events (recording_id, sample_index, kind, data) VALUES (?, ?, ?, ?)",
                    [(self.recording_id, e.index, e.kind, json.dumps(e.data)) for e in self._pending_events],
                )
                con.execute(
                    "UPDATE recordings SET n_rows = ?, next_index = ?, counters = ?, clipped = ?"
                    " WHERE id = ?",
                    (
                        self._rows,
                        self._next,
                        json.dumps(self.counters),
                        json.dumps(self._clipped.tolist()),
                        self.recording_id,
                    ),
                )
                if end is not None:
                    con.execute(
                        "UPDATE recordings SET state = 'complete', ended_utc = ?, stop_reason = ?,"
                        " elapsed_s = ?, writer_pid = NULL WHERE id = ?",
                        (end.ended_utc.isoformat(), end.reason, end.elapsed_s, self.recording_id),
                    )
                con.execute("COMMIT")
            except BaseException:
                con.execute("ROLLBACK")
                raise
            self._pending_gaps.clear()
            self._pending_events.clear()
        self._last_commit = time.monotonic()

    # --- RecordingView (any thread) ----------------------------------------------------------------
    @property
    def n_samples(self) -> int:
        return self._rows

    @property
    def clipped(self) -> list[int]:
        return [int(c) for c in self._clipped]

    def snapshot(self) -> Snapshot:
        with self._lock:
            return snapshot_of(
                self._rows, self._next, self.gaps, self.events, self._clipped, self.counters, self.end
            )

    def rows(self, r0: int, r1: int) -> tuple[np.ndarray, np.ndarray]:
        """Committed rows from the file (through this thread's own connection), the rest from memory."""
        from gyrosoft.storage.session import read_rows

        with self._lock:  # rows before the open chunk are in the file; the open chunk is in memory
            r0, r1 = max(0, r0), min(r1, self._rows)
            memory_from = self._chunk_first_row if self._chunk_rows else self._rows
            chunk = np.concatenate(self._chunk) if self._chunk else np.zeros((0, self.channels), np.uint16)
            chunk_index = self._chunk_first_index
        parts_index, parts_codes = [], []
        if r0 < min(r1, memory_from):
            index, codes = read_rows(self._reader(), self.recording_id, r0, min(r1, memory_from), np.uint16)
            parts_index.append(index)
            parts_codes.append(codes)
        if r1 > memory_from:
            a, b = max(r0, memory_from) - memory_from, r1 - memory_from
            parts_index.append(chunk_index + np.arange(a, b, dtype=np.int64))
            parts_codes.append(chunk[a:b])
        if not parts_index:
            return np.zeros(0, np.int64), np.zeros((0, self.channels), np.uint16)
        return np.concatenate(parts_index), np.concatenate(parts_codes)

    def _reader(self):
        con = getattr(self._readers, "con", None)
        if con is None:
            con = connect(self.path)
            self._readers.con = con
        return con
