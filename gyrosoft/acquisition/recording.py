"""Where every acquired sample goes: the recording interface and its in-memory implementation.

The engine writes through :class:`RecordingSink`; a later backend keeps the same interface on
disk. Samples are stored as raw codes in arrival order ("rows"); a row's sample index (and so
its time) follows from the runs of consecutive indices, so gaps cost nothing to store and can
never be closed up by accident.
"""

from __future__ import annotations

import bisect
import os
import threading
from dataclasses import dataclass
from datetime import datetime
from typing import Protocol

import numpy as np

from gyrosoft.acquisition.adc import Conversion
from gyrosoft.acquisition.device import DeviceInfo, Event, StreamFormat
from gyrosoft.i18n import MessageError
from gyrosoft.settings import AcquisitionSettings


@dataclass(frozen=True)
class Gap:
    """Samples the device lost: ``count`` samples from ``index`` on."""

    index: int
    count: int
    estimated: bool = False  # True when the device restarted and the length was taken from the clock


@dataclass(frozen=True)
class RecordingInfo:
    """What is known when a recording begins."""

    settings: AcquisitionSettings
    stream: StreamFormat
    device: DeviceInfo
    started_utc: datetime


@dataclass(frozen=True)
class RecordingEnd:
    """What is known when it ends."""

    ended_utc: datetime
    reason: str
    elapsed_s: float


@dataclass(frozen=True)
class Snapshot:
    """A recording's state at one instant, consistent in itself: what an export describes.

    While recording, gaps and events not yet followed by their samples are left out, so the
    description matches the rows it goes with exactly.
    """

    n_samples: int
    gaps: tuple[Gap, ...]
    events: tuple[Event, ...]
    clipped: tuple[int, ...]
    counters: dict[str, int]
    end: RecordingEnd | None

    @property
    def samples_lost(self) -> int:
        return sum(g.count for g in self.gaps)


def snapshot_of(
    n_samples: int,
    following: int,
    gaps: list[Gap],
    events: list[Event],
    clipped,
    counters: dict[str, int],
    end: RecordingEnd | None,
) -> Snapshot:
    """A snapshot; while recording, gaps and events at or after *following* (the index after the
    last sample) are left out: their samples have not arrived yet."""
    return Snapshot(
        n_samples=n_samples,
        gaps=tuple(g for g in gaps if end is not None or g.index < following),
        events=tuple(e for e in events if end is not None or e.index < following),
        clipped=tuple(int(c) for c in clipped),
        counters=dict(counters),
        end=end,
    )


class StreamFacts:
    """The facts every recording derives from its RecordingInfo and its gaps, and what a
    recording outside a session lacks (an id, a name, the operator's words)."""

    info: RecordingInfo | None
    end: RecordingEnd | None
    gaps: list[Gap]
    recording_id: int | None = None  # its id in a session file; None in memory or a plain file
    name: str = ""  # its name in a session, or that of the file it came from

    @property
    def annotations(self) -> dict[str, str]:
        """What the operator wrote about it (name, operator, sensor serial, notes)."""
        return {}

    @property
    def state(self) -> str:
        """``recording`` while samples may still arrive, else ``complete`` (or ``recovered``)."""
        return "recording" if self.end is None else "complete"

    @property
    def conversion(self):
        assert self.info is not None
        return self.info.stream.conversion

    @property
    def sample_rate_hz(self) -> float:
        assert self.info is not None
        return self.info.stream.sample_rate_hz

    @property
    def channels(self) -> int:
        assert self.info is not None
        return self.info.stream.channels

    @property
    def samples_lost(self) -> int:
        return sum(g.count for g in self.gaps)


class GrowingRecording(StreamFacts):
    """What a recording appended to in memory shares: its clipped counts and its snapshots.

    Subclasses keep ``_lock``, ``_rows``, ``_clipped`` (per channel), ``counters``, ``end`` and
    a ``next_index`` (the index after the last sample).
    """

    _lock: threading.Lock
    _rows: int
    _clipped: np.ndarray
    counters: dict[str, int]
    end: RecordingEnd | None
    events: list[Event]

    @property
    def next_index(self) -> int:
        raise NotImplementedError

    @property
    def clipped(self) -> list[int]:
        """Per channel, how many codes sat at either end of the ADC's range."""
        return [int(c) for c in self._clipped]

    def snapshot(self) -> Snapshot:
        with self._lock:
            return snapshot_of(
                self._rows, self.next_index, self.gaps, self.events, self._clipped, self.counters, self.end
            )


class RecordingSink(Protocol):
    def begin(self, info: RecordingInfo) -> None: ...

    def append(self, index: int, codes: np.ndarray) -> None:
        """Store consecutive samples starting at sample *index* (never before the last one)."""
        ...

    def add_gap(self, gap: Gap) -> None: ...

    def add_event(self, event: Event) -> None: ...

    def update_counters(self, counters: dict[str, int]) -> None:
        """The latest counters of the run and its link (samples recorded and lost, frames, CRC…)."""
        ...

    def finish(self, end: RecordingEnd) -> None: ...


class RecordingView(Protocol):
    """The read side of a recording, as exports and the GUI use it."""

    info: RecordingInfo | None
    end: RecordingEnd | None
    gaps: list[Gap]
    events: list[Event]
    counters: dict[str, int]
    recording_id: int | None
    name: str

    @property
    def annotations(self) -> dict[str, str]: ...

    @property
    def state(self) -> str: ...

    @property
    def n_samples(self) -> int: ...

    @property
    def samples_lost(self) -> int: ...

    @property
    def clipped(self) -> list[int]: ...

    @property
    def conversion(self) -> Conversion: ...

    @property
    def sample_rate_hz(self) -> float: ...

    @property
    def channels(self) -> int: ...

    def rows(self, r0: int, r1: int) -> tuple[np.ndarray, np.ndarray]: ...

    def snapshot(self) -> Snapshot: ...


CHUNK_ROWS = 65536


def default_memory_budget() -> int:
    """Bytes a recording may hold in memory: half of the machine's RAM (4 GiB if unknown)."""
    try:
        return os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE") // 2
    except (AttributeError, ValueError, OSError):
        return 4 << 30


class RecordingFull(Exception):
    """The recording has filled the memory set aside for it; what it holds is intact."""


class RecordingWriteError(MessageError):
    """The recording could not be stored (a disk full, a medium gone): the run must stop at once.

    What was stored before it is intact; the message names the file and the reason."""

    CONTEXT = "Recording"


class MemoryRecording(GrowingRecording):
    """A recording held in memory; safe to read from one thread while another appends.

    Samples live in fixed-size chunks, so appending never copies what is already stored (a
    growing array would, stalling the worker for longer the longer the recording).
    """

    def __init__(self, max_bytes: int | None = None) -> None:
        self.max_bytes = default_memory_budget() if max_bytes is None else max_bytes
        self.info: RecordingInfo | None = None
        self.end: RecordingEnd | None = None
        self.gaps: list[Gap] = []
        self.events: list[Event] = []
        self.counters: dict[str, int] = {}
        self._chunks: list[np.ndarray] = []
        self._rows = 0
        self._run_rows: list[int] = []  # first row of each run of consecutive indices
        self._run_index: list[int] = []  # sample index of that row
        self._clipped: np.ndarray = np.zeros(0, dtype=np.int64)
        self._lock = threading.Lock()

    # --- RecordingSink ---------------------------------------------------------------
    def begin(self, info: RecordingInfo) -> None:
        self.info = info
        self._clipped = np.zeros(info.stream.channels, dtype=np.int64)

    def append(self, index: int, codes: np.ndarray) -> None:
        n = codes.shape[0]
        if n == 0:
            return
        assert self.info is not None, "begin() first"
        if (self._rows + n) * codes.shape[1] * 2 > self.max_bytes:
            raise RecordingFull(f"{self.max_bytes / 2**30:.1f} GiB")
        max_code = self.info.stream.conversion.max_code
        clipped = np.count_nonzero((codes == 0) | (codes == max_code), axis=0)
        with self._lock:
            if self._rows and index < self.next_index:
                raise ValueError(f"samples at {index} would overlap those up to {self.next_index}")
            if not self._rows or index != self.next_index:
                self._run_rows.append(self._rows)
                self._run_index.append(index)
            done = 0
            while done < n:
                pos = self._rows % CHUNK_ROWS
                if pos == 0:
                    self._chunks.append(np.empty((CHUNK_ROWS, codes.shape[1]), dtype=np.uint16))
                take = min(n - done, CHUNK_ROWS - pos)
                self._chunks[-1][pos : pos + take] = codes[done : done + take]
                done += take
                self._rows += take
            self._clipped += clipped

    def add_gap(self, gap: Gap) -> None:
        with self._lock:
            self.gaps.append(gap)

    def add_event(self, event: Event) -> None:
        with self._lock:
            self.events.append(event)

    def update_counters(self, counters: dict[str, int]) -> None:
        with self._lock:
            self.counters = dict(counters)

    def finish(self, end: RecordingEnd) -> None:
        with self._lock:
            self.end = end

    # --- reading ---------------------------------------------------------------------
    @property
    def n_samples(self) -> int:
        """Samples recorded per channel (gaps not counted)."""
        return self._rows

    @property
    def next_index(self) -> int:
        """Sample index just after the last recorded sample."""
        if not self._rows:
            return 0
        return self._run_index[-1] + (self._rows - self._run_rows[-1])

    def rows(self, r0: int, r1: int) -> tuple[np.ndarray, np.ndarray]:
        """Sample indices (int64) and a copy of the codes for rows r0 … r1 − 1."""
        with self._lock:
            r0, r1 = max(0, r0), min(r1, self._rows)
            if r1 <= r0:
                return np.zeros(0, np.int64), np.zeros((0, self.channels), np.uint16)
            first, last = r0 // CHUNK_ROWS, (r1 - 1) // CHUNK_ROWS
            codes = np.concatenate(
                [
                    self._chunks[c][max(r0 - c * CHUNK_ROWS, 0) : min(r1 - c * CHUNK_ROWS, CHUNK_ROWS)]
                    for c in range(first, last + 1)
                ]
            )
            run_rows, run_index = list(self._run_rows), list(self._run_index)
        index = np.empty(r1 - r0, dtype=np.int64)
        k = bisect.bisect_right(run_rows, r0) - 1
        row = r0
        while row < r1:
            stop = run_rows[k + 1] if k + 1 < len(run_rows) else r1
            stop = min(stop, r1)
            index[row - r0 : stop - r0] = run_index[k] + np.arange(row - run_rows[k], stop - run_rows[k])
            row, k = stop, k + 1
        return index, codes


HEAD_EVENT = "head"


def head_angles(events: list[Event] | tuple[Event, ...]) -> tuple[float, float] | None:
    """(h, δ) in degrees of the first dividing-head event, which a position's recording starts
    with (the simulator's own, or the angles the operator confirmed), or None if there is none."""
    for event in events:
        if event.kind == HEAD_EVENT:
            try:
                return float(event.data["h_deg"]), float(event.data["delta_deg"])
            except (KeyError, TypeError, ValueError):
                continue
    return None


def position_name(h_deg: float, delta_deg: float) -> str:
    """A recording's name from its angles, as the position workflow gives it: ``h 0°, δ 90°``."""
    return f"h {h_deg:g}°, δ {delta_deg:g}°"
