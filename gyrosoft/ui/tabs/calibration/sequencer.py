"""A plan carried out one recording per step: prompt, wait for the operator (a real head) or not
(the simulator), let the head settle, record a set length, move on.

The window does the recording (its public start() and stop(); it names each recording from the
head's angles and records them as an event); this object only says when. A step whose recording
did not reach its length (Stop pressed, a device failure) stays to be done, and the plan pauses.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

from PySide6.QtCore import QObject, QTimer, Signal

from gyrosoft.acquisition.engine import LENGTH_REACHED, State
from gyrosoft.i18n import Message
from gyrosoft.ui.acquisition import Acquisition
from gyrosoft.ui.language import translated
from gyrosoft.ui.tabs.calibration.host import Host
from gyrosoft.ui.workspace import Workspace

IDLE, WAITING, SETTLING, RECORDING, MOVING = "idle", "waiting", "settling", "recording", "moving"


class Sequencer(QObject):
    waiting = Signal(int)  # the step to set up now (by hand: until confirm())
    settling = Signal(int, float)  # step, seconds
    recording = Signal(int)  # step: its recording has started
    recorded = Signal(int, int)  # step, recording id: it reached its length
    ended = Signal(bool, str)  # completed; otherwise why it paused ("" when the operator stopped it)

    def __init__(self, host: Host, acquisition: Acquisition, workspace: Workspace, parent: QObject) -> None:
        super().__init__(parent)
        self.host, self.acquisition, self.workspace = host, acquisition, workspace
        self.phase = IDLE
        self.current: int | None = None
        self.queue: list[int] = []
        self.by_hand = False
        self._timer = QTimer(self)
        self._timer.setSingleShot(True)
        self._timer.timeout.connect(self._record)
        self._setup: Callable[[int], None] = lambda step: None
        self._after_start: Callable[[int], None] = lambda step: None
        self._saved = None
        self._writer = None
        self._settle_s = 0.0
        acquisition.state_changed.connect(self._on_state)

    @property
    def active(self) -> bool:
        return self.phase != IDLE

    def begin(
        self,
        steps: list[int],
        length_s: float,
        settle_s: float,
        by_hand: bool,
        setup: Callable[[int], None],
        after_start: Callable[[int], None] | None = None,
    ) -> bool:
        """Carry out *steps*: *setup(step)* just before each Start (turn the head, set the
        generator), *after_start(step)* just after it. False if a run is going on already."""
        if self.active or self.host.running or not steps:
            return False
        self._saved = self.host.settings
        self.host.apply_settings(replace(self._saved, length_s=length_s))
        self.queue, self._settle_s, self.by_hand = list(steps), settle_s, by_hand
        self._setup, self._after_start = setup, after_start or (lambda step: None)
        self._next()
        return True

    def confirm(self) -> None:
        """The operator has set the head (or the generator): settle, then record."""
        if self.phase == WAITING:
            self._settle()

    def skip(self) -> None:
        if self.phase == WAITING:
            self._next()

    def stop(self) -> None:
        """Stop the plan; a recording going on is stopped and its step stays to be done."""
        if self.phase == RECORDING and self.host.running:
            self.host.stop()  # the end of the run ends the plan, in _on_state
            return
        if self.active:
            self._timer.stop()
            if self.current is not None:
                self.queue.insert(0, self.current)
            self._end(False, "")

    def _next(self) -> None:
        if not self.queue:
            self._end(True, "")
            return
        self.current = self.queue.pop(0)
        self.phase = WAITING
        self.waiting.emit(self.current)
        if not self.by_hand and self.phase == WAITING:
            self._settle()

    def _continue(self) -> None:
        if self.phase == MOVING:
            self._next()

    def _settle(self) -> None:
        self.phase = SETTLING
        self.settling.emit(self.current, self._settle_s)
        self._timer.start(round(self._settle_s * 1000))

    def _record(self) -> None:
        step = self.current
        if self.host.running:
            self.queue.insert(0, step)
            self._end(False, self.tr("A recording is going on already; stop it first."))
            return
        self.phase = RECORDING
        self._setup(step)
        before = self.acquisition.engine
        self.host.start()
        self._writer = self.workspace.recording
        # A new engine: the run started (in fast pace it may be over already; its end is on its way).
        if self.acquisition.engine is before or self._writer is None:
            self.acquisition.prepare_next(None)
            self.queue.insert(0, step)
            self._end(False, self.tr("The recording could not start."))
            return
        self._after_start(step)
        self.recording.emit(step)

    def _on_state(self, state: State, message: Message) -> None:
        if self.phase != RECORDING or state not in (State.FINISHED, State.FAILED):
            return
        step, rid = self.current, getattr(self._writer, "recording_id", None)
        if state is State.FINISHED and message.text == LENGTH_REACHED and rid is not None:
            self.phase, self.current = MOVING, None  # between steps: nothing to confirm or redo
            self.recorded.emit(step, rid)
            QTimer.singleShot(0, self._continue)
            return
        self.queue.insert(0, step)
        self._end(False, translated(message))

    def _end(self, completed: bool, reason: str) -> None:
        self._timer.stop()
        self.phase, self.current, self._writer = IDLE, None, None
        if self._saved is not None:
            self.host.apply_settings(self._saved)
            self._saved = None
        self.ended.emit(completed, reason)
