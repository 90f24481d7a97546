"""The engine's lifetime, seen from the window: start a run, stop it, hear how it ends.

The engine runs its own worker thread and reports state changes from there; this object carries
them to the GUI thread as a queued Qt signal and keeps the engine for as long as it runs. The
window never waits on it, except when it closes.
"""

from __future__ import annotations

from collections.abc import Callable

from PySide6.QtCore import QObject, Signal

from gyrosoft.acquisition.device import Device, SupportsHead
from gyrosoft.acquisition.engine import Engine, State
from gyrosoft.acquisition.recording import RecordingSink
from gyrosoft.i18n import Message
from gyrosoft.settings import AcquisitionSettings


class Acquisition(QObject):
    #: (state, why: a Message) on the GUI thread: RUNNING once data flows, FINISHED or FAILED at
    #: the end.
    state_changed = Signal(object, object)
    _from_worker = Signal(object, object)

    def __init__(self, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.engine: Engine | None = None
        self._prepare: Callable[[Device], None] | None = None
        self._from_worker.connect(self._relay)

    @property
    def running(self) -> bool:
        return self.engine is not None and self.engine.running

    @property
    def stopping(self) -> bool:
        return self.engine is not None and self.engine.running and self.engine.stop_requested

    def prepare_next(self, setup: Callable[[Device], None] | None) -> None:
        """Have *setup* prepare the device of the next run only, before its first sample (the
        calibration tab sets a simulated generator this way: set once data flows, it could miss a
        short run in fast pace). None forgets a setup not used yet."""
        self._prepare = setup

    def start(self, device: Device, settings: AcquisitionSettings, sink: RecordingSink) -> Engine:
        if self.running:
            raise RuntimeError("a run is going on already")
        setup, self._prepare = self._prepare, None
        if setup is not None:
            setup(device)
        self.engine = Engine(device, settings, sink, on_state=self._from_worker.emit)
        self.engine.start()
        return self.engine

    def stop(self) -> None:
        if self.engine is not None:
            self.engine.request_stop()

    def set_head(self, h_deg: float, delta_deg: float) -> bool:
        """Turn a simulated head; True if the device has one (and it is running)."""
        if self.running and isinstance(self.engine.device, SupportsHead):
            self.engine.device.set_head(h_deg, delta_deg)
            return True
        return False

    def note(self, kind: str, data: dict) -> None:
        """An event at the next sample of the run (the angles the operator set, for example)."""
        if self.running:
            self.engine.note(kind, data)

    def shutdown(self) -> None:
        """The window closes: stop the run within a second and forget its last news."""
        if self.engine is not None:
            self.engine.stop(timeout_s=1.0)
        self._from_worker.disconnect(self._relay)

    def _relay(self, state: State, message: Message) -> None:
        if self.engine is not None:
            self.state_changed.emit(state, message)
