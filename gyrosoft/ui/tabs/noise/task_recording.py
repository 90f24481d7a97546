"""The one-click recording for the manual's task: a few seconds at a given sample period at the
head's current position, through the window's own Start, then the operator's settings back.

The run is the window's ordinary one (it goes into the session with its position's name); this
object only swaps the settings in and out around it and says when it ended, so that the tab can
analyse it.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Protocol

from PySide6.QtCore import QCoreApplication, QObject, Signal

from gyrosoft.acquisition.engine import State
from gyrosoft.acquisition.recording import RecordingView
from gyrosoft.i18n import Message
from gyrosoft.settings import CONTEXT as SETTINGS_CONTEXT
from gyrosoft.settings import AcquisitionSettings
from gyrosoft.ui.acquisition import Acquisition
from gyrosoft.ui.language import fill, translated
from gyrosoft.ui.tabs.noise.form import TaskPlan

STEP_MS = 500.0  # the step a task recording aims at: as the old Gyrosoft's default


class RunsRecordings(Protocol):
    """What the task recording needs of the window (its public methods)."""

    settings: AcquisitionSettings

    @property
    def running(self) -> bool: ...

    @property
    def recording(self) -> RecordingView | None: ...

    def apply_settings(self, settings: AcquisitionSettings) -> None: ...

    def start(self) -> None: ...


def task_settings(settings: AcquisitionSettings, plan: TaskPlan) -> AcquisitionSettings:
    """*settings* with the task's sample period (Points per a Step of about 500 ms, so that the
    period is exact) and length; channels, gain and range stay the operator's."""
    points = max(1, round(STEP_MS / plan.period_ms))
    return replace(settings, step_ms=plan.period_ms * points, points=points, length_s=plan.length_s)


class TaskRecorder(QObject):
    #: The task's run ended: the recording made (the window shows it now).
    recorded = Signal(object)
    #: It failed or could not start: the sentence why.
    failed = Signal(str)

    def __init__(
        self, window: RunsRecordings, acquisition: Acquisition, parent: QObject | None = None
    ) -> None:
        super().__init__(parent)
        self.window = window
        self.saved: AcquisitionSettings | None = None
        acquisition.state_changed.connect(self._on_state)

    @property
    def active(self) -> bool:
        return self.saved is not None

    def start(self, plan: TaskPlan) -> str | None:
        """Record for the task; None once started, else the reason it did not."""
        if self.active or self.window.running:
            return self.tr("A recording is being made: stop it first.")
        task = task_settings(self.window.settings, plan)
        errors = task.validate()
        if errors:
            e = errors[0]
            return fill(QCoreApplication.translate(SETTINGS_CONTEXT, e.text), **e.params)
        self.saved = self.window.settings
        self.window.apply_settings(task)
        self.window.start()
        if not self.window.running:
            self._restore()
            return self.tr("The recording could not be started (see the window's message).")
        return None

    def _restore(self) -> None:
        saved, self.saved = self.saved, None
        if saved is not None:
            self.window.apply_settings(saved)

    def _on_state(self, state: State, message: Message) -> None:
        if not self.active or state not in (State.FINISHED, State.FAILED):
            return
        self._restore()
        rec = self.window.recording
        if state is State.FAILED:
            self.failed.emit(translated(message))
        elif rec is None or rec.n_samples == 0:
            self.failed.emit(self.tr("The task's recording holds no samples."))
        else:
            self.recorded.emit(rec)
