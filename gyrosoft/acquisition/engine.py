"""The acquisition engine: one worker thread between a device and a recording.

The worker reads blocks from the device and hands each one, whole, to the recording (which
keeps every sample) and to the display ring buffer (which keeps the latest). It does no GUI
work: the GUI polls :meth:`Engine.status` and the ring on its own timer. Stop is cooperative:
a flag checked between reads, which never wait longer than ``READ_TIMEOUT_S``.
"""

from __future__ import annotations

import enum
import logging
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from datetime import datetime, timezone
from typing import Any

from gyrosoft.acquisition.device import (
    Block,
    Device,
    DeviceError,
    DeviceInfo,
    EndOfStream,
    Event,
    StreamFormat,
    SupportsLink,
)
from gyrosoft.acquisition.recording import (
    Gap,
    RecordingEnd,
    RecordingFull,
    RecordingInfo,
    RecordingSink,
    RecordingWriteError,
)
from gyrosoft.acquisition.ring import RingBuffer
from gyrosoft.i18n import QT_TRANSLATE_NOOP, Message
from gyrosoft.settings import AcquisitionSettings

log = logging.getLogger(__name__)

# Why a run ended, in the words recordings keep (English); the window shows them translated: the
# state callback carries them as Messages.
STOPPED_BY_USER = QT_TRANSLATE_NOOP("Engine", "stopped by the user")
LENGTH_REACHED = QT_TRANSLATE_NOOP("Engine", "recording length reached")
END_OF_DATA = QT_TRANSLATE_NOOP("Engine", "end of the device's data")
MEMORY_FULL = QT_TRANSLATE_NOOP(
    "Engine", "the recording filled the memory set aside for it: export it, then start again"
)

WRITE_FAILED = QT_TRANSLATE_NOOP("Engine", "write error: {reason}")
DEVICE_FAILED = QT_TRANSLATE_NOOP("Engine", "device error: {reason}")
INTERNAL_ERROR = QT_TRANSLATE_NOOP("Engine", "internal error: {reason}")
INTERNAL_ERROR_SAID = QT_TRANSLATE_NOOP("Engine", "Internal error in acquisition: {reason}")
NOT_FINISHED = QT_TRANSLATE_NOOP("Engine", "Could not finish writing the recording: {reason}")
NOT_BACK = QT_TRANSLATE_NOOP(
    "Engine", "device error: {note}: not back by the end of the recording length ({s:g} s)"
)
SILENT_TO_THE_END = QT_TRANSLATE_NOOP(
    "Engine", "device error: the device sent nothing in the last {s:g} s of the recording length"
)
NO_MESSAGE = Message("Engine", "")
# A link's note, "reconnecting…", once the wait is over (see _out_of_time).
QT_TRANSLATE_NOOP("Device", "Connection to {port} lost; reconnecting")


def said(text: str, /, **params: Any) -> Message:
    """A stop reason of the engine (*text* one of the marked sentences above)."""
    return Message("Engine", text, params)


READ_TIMEOUT_S = 0.1
# A recording of a set length ends on the clock this long after that length at the latest, even if
# the device delivers nothing (a port that never comes back): the length bounds the run.
LENGTH_GRACE_S = 2.0
DISPLAY_RING_SAMPLES = 1 << 21  # per channel: 2 M samples (5.8 h at 100 S/s, 84 s at 25 kS/s)


class State(enum.Enum):
    IDLE = "idle"
    STARTING = "starting"
    RUNNING = "running"
    STOPPING = "stopping"
    FINISHED = "finished"
    FAILED = "failed"


@dataclass(frozen=True)
class Status:
    """A snapshot for the status bar and the CLI."""

    state: State
    device: str
    sample_rate_hz: float
    channels: int
    samples_recorded: int
    samples_lost: int
    elapsed_s: float
    message: str = ""  # why the run ended, in English (the CLI's words)
    link: dict[str, int] = field(default_factory=dict)  # the device link's counters, if it has a link
    note: str = ""  # what the link is doing now ("reconnecting…"), if anything
    note_message: Message | None = None  # note, translatable


#: (state, why): the reason a run ended (or failed), for the window to translate.
StateCallback = Callable[[State, Message], None]


class Engine:
    """Runs one acquisition: create, :meth:`start`, then :meth:`stop` (or let the length end it)."""

    def __init__(
        self,
        device: Device,
        settings: AcquisitionSettings,
        recording: RecordingSink,
        on_state: StateCallback | None = None,
        ring_samples: int = DISPLAY_RING_SAMPLES,
    ) -> None:
        self.device = device
        self.settings = settings
        self.recording = recording
        self.ring: RingBuffer | None = None
        self.info: DeviceInfo | None = None
        self.stream: StreamFormat | None = None
        self._on_state = on_state
        self._ring_samples = ring_samples
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._state = State.IDLE
        self._message = NO_MESSAGE
        self._recorded = 0
        self._lost = 0
        self._next = 0  # recording index expected next
        self._offset = 0  # recording index = device index + offset (changes at a device restart)
        self._t_start = 0.0
        self._t_end: float | None = None
        self._t_last_block = 0.0
        self._first_block = True
        self._notes: list[tuple[str, dict]] = []  # events to record at the next sample
        self._notes_lock = threading.Lock()
        self._stop_reason = STOPPED_BY_USER

    # --- control (any thread) ------------------------------------------------------------
    def start(self) -> None:
        if self._thread is not None:
            raise RuntimeError("an Engine runs once; make a new one for the next run")
        self._set_state(State.STARTING)
        self._thread = threading.Thread(target=self._run, name="gyrosoft-acquisition", daemon=True)
        self._thread.start()

    def note(self, kind: str, data: dict) -> None:
        """Record an event at the next sample to arrive (from any thread): the angles an operator
        says the dividing head was turned to, for a device that cannot know them itself."""
        with self._notes_lock:
            self._notes.append((kind, dict(data)))

    def request_stop(self, reason: str | None = None) -> None:
        """Ask the worker to stop, without waiting (it ends within one read timeout); *reason*
        is the stop reason recorded (default: stopped by the user)."""
        if reason is not None and not self._stop.is_set():
            self._stop_reason = reason
        self._stop.set()

    def stop(self, timeout_s: float = 1.0) -> bool:
        """Ask the worker to stop and wait for it; True if it has ended."""
        self._stop.set()
        return self.wait(timeout_s)

    def wait(self, timeout_s: float | None = None) -> bool:
        if self._thread is None:
            return True
        self._thread.join(timeout_s)
        return not self._thread.is_alive()

    @property
    def stop_requested(self) -> bool:
        return self._stop.is_set()

    @property
    def state(self) -> State:
        return self._state

    @property
    def running(self) -> bool:
        return self._state in (State.STARTING, State.RUNNING, State.STOPPING)

    def status(self) -> Status:
        stream = self.stream
        end = self._t_end if self._t_end is not None else time.monotonic()
        return Status(
            state=self._state,
            device=self.info.description if self.info else "",
            sample_rate_hz=stream.sample_rate_hz if stream else self.settings.sample_rate_hz,
            channels=stream.channels if stream else self.settings.channels,
            samples_recorded=self._recorded,
            samples_lost=self._lost,
            elapsed_s=(end - self._t_start) if self._t_start else 0.0,
            message=self._message.english,
            link=self.device.link_counters() if isinstance(self.device, SupportsLink) else {},
            note=self.device.note if isinstance(self.device, SupportsLink) else "",
            note_message=self.device.note_message if isinstance(self.device, SupportsLink) else None,
        )

    # --- the worker ------------------------------------------------------------------------
    def _set_state(self, state: State, message: Message = NO_MESSAGE) -> None:
        self._state, self._message = state, message
        if self._on_state is not None:
            self._on_state(state, message)

    def _run(self) -> None:
        reason = said(STOPPED_BY_USER)
        failed = False
        started = False
        try:
            self.info = self.device.open()
            # The stream format is the device's word: a replayed file brings its own channels and rate.
            self.stream = self.device.configure(self.settings)
            self.ring = RingBuffer(self._ring_samples, self.stream.channels)
            self.recording.begin(
                RecordingInfo(self.settings, self.stream, self.info, datetime.now(timezone.utc))
            )
            started = True
            self.device.start()
            self._t_start = self._t_last_block = time.monotonic()
            self._set_state(State.RUNNING)
            target = self.settings.target_samples
            deadline = self._t_start + self.settings.length_s + LENGTH_GRACE_S if target else None
            while not self._stop.is_set():
                try:
                    block = self.device.read_block(READ_TIMEOUT_S)
                except EndOfStream:
                    reason = said(END_OF_DATA)
                    break
                if block is not None:
                    try:
                        self._take(block, target)
                    except RecordingFull:
                        reason = said(MEMORY_FULL)
                        break
                if target is not None and self._next >= target:
                    reason = said(LENGTH_REACHED)
                    break
                if deadline is not None and time.monotonic() > deadline:
                    failed, reason = True, self._out_of_time(target)
                    break
            else:
                reason = said(self._stop_reason)
            self._set_state(State.STOPPING)
            self.device.stop()
        except DeviceError as exc:
            failed, reason = True, said(DEVICE_FAILED, reason=exc.message)
            self._message = exc.message
        except RecordingWriteError as exc:
            failed, reason = True, said(WRITE_FAILED, reason=exc.message)
            self._message = reason
        except Exception as exc:  # a bug must not leave the run hanging: report and end
            log.exception("acquisition failed")
            failed, reason = True, said(INTERNAL_ERROR, reason=repr(exc))
            self._message = said(INTERNAL_ERROR_SAID, reason=repr(exc))
        finally:
            self._t_end = time.monotonic()
            try:
                self.device.close()
            except Exception:  # closing a broken device must not hide the original problem
                log.exception("closing the device failed")
            if started:
                try:
                    self.recording.update_counters(self._counters())
                    self.recording.finish(
                        RecordingEnd(datetime.now(timezone.utc), reason.english, self._t_end - self._t_start)
                    )
                except RecordingWriteError as exc:
                    if reason.text != WRITE_FAILED:  # the first failure is the one to tell
                        reason = self._message = said(WRITE_FAILED, reason=exc.message)
                    failed = True
                except Exception as exc:  # the run must still end, and say why
                    log.exception("finishing the recording failed")
                    failed, reason = True, said(INTERNAL_ERROR, reason=str(exc))
                    self._message = said(NOT_FINISHED, reason=str(exc))
            if failed:
                self._set_state(State.FAILED, self._message if self._message.text else reason)
            else:
                self._set_state(State.FINISHED, reason)

    def _take(self, block: Block, target: int | None) -> None:
        now = time.monotonic()
        codes = block.codes
        if self._first_block:
            # The recording starts at index 0 wherever the device's count stands (a listen-only
            # source may have been sending for hours); nothing before it was lost.
            self._first_block = False
            self._offset = -block.first_index
            if block.first_index:
                self.recording.add_event(Event(0, "start", {"device_index": block.first_index}))
        elif block.new_segment:
            # The device restarted: its count began again. Place the new segment after the old
            # one, leaving a gap as long as the clock says the device was silent.
            assert self.stream is not None
            silent = max(0, round((now - self._t_last_block) * self.stream.sample_rate_hz) - block.n)
            self._offset = self._next + silent - block.first_index
            if silent:
                self._record_gap(Gap(self._next, silent, estimated=True), target)
            self._next += silent  # the gap is accounted for: the segment starts here
            self.recording.add_event(Event(self._next, "segment", {"device_index": block.first_index}))
        index = block.first_index + self._offset
        if index < self._next:
            # Samples sent again without a restart (a device fault): keep the first copy only.
            dropped = min(self._next - index, codes.shape[0])
            codes, index = codes[dropped:], index + dropped
            self.recording.add_event(Event(self._next, "overlap", {"samples_dropped": dropped}))
            if not codes.shape[0]:
                return
        elif index > self._next:
            self._record_gap(Gap(self._next, index - self._next), target)
        if target is not None and index + codes.shape[0] > target:
            codes = codes[: max(0, target - index)]
        for event in block.events:
            self.recording.add_event(replace(event, index=event.index + self._offset))
        if self._notes:
            with self._notes_lock:
                notes, self._notes = self._notes, []
            for kind, data in notes:
                self.recording.add_event(Event(index, kind, data))
        self.recording.append(index, codes)
        self.recording.update_counters(self._counters())
        assert self.ring is not None
        self.ring.write(index, codes)
        self._recorded += codes.shape[0]
        self._next = index + codes.shape[0]
        self._t_last_block = now

    def _out_of_time(self, target: int) -> Message:
        """The recording length has passed on the clock without its samples: the rest is lost."""
        assert self.stream is not None
        self._record_gap(Gap(self._next, target - self._next, estimated=True), target)
        if isinstance(self.device, SupportsLink) and self.device.note:
            note: Message | str = self.device.note.rstrip("…. ")
            if self.device.note_message is not None:  # its words without the "…" of the wait
                note = replace(self.device.note_message, text=self.device.note_message.text.rstrip("…. "))
            return said(NOT_BACK, note=note, s=self.settings.length_s)
        return said(SILENT_TO_THE_END, s=time.monotonic() - self._t_last_block)

    def _counters(self) -> dict[str, int]:
        """The run's counters; the link's own count of lost samples (sequence gaps only) is kept
        as ``link_samples_lost``, so ``samples_lost`` is every lost sample, as the gaps say."""
        link = self.device.link_counters() if isinstance(self.device, SupportsLink) else {}
        if "samples_lost" in link:
            link = {("link_samples_lost" if k == "samples_lost" else k): v for k, v in link.items()}
        return {"samples_recorded": self._recorded, "samples_lost": self._lost, **link}

    def _record_gap(self, gap: Gap, target: int | None) -> None:
        """Record a gap, but only the part of it inside the recording's length."""
        if target is not None:
            gap = replace(gap, count=min(gap.count, max(0, target - gap.index)))
        if gap.count:
            self.recording.add_gap(gap)
            self._lost += gap.count
