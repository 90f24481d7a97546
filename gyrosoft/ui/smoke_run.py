"""The window's self-check for a built program (``gyrosoft --smoke-test OUT.xlsx``, hidden).

An installer's smoke test (packaging/smoke_test.py) must know that the frozen program can do what
an operator does on the first day, not only that it starts: so it checks that its package data
(found through importlib.resources, as a frozen program must) is there, the window opens, records one
second from the device it was given (the simulator by default), stops, writes the recording as
.xlsx through the same background export the menu uses, and quits with exit status 0 — or 1 with
one line on stderr if any step fails or nothing has happened within :data:`DEADLINE_MS`.
"""

from __future__ import annotations

import sys
from importlib.resources import files
from pathlib import Path

from PySide6.QtCore import QCoreApplication, QObject, QTimer
from PySide6.QtGui import QPixmap

import gyrosoft.resources
from gyrosoft.acquisition.engine import State
from gyrosoft.i18n import Message
from gyrosoft.storage.export import ExportOptions
from gyrosoft.storage.output_check import OutputError, check_output
from gyrosoft.ui.export_flow import ExportRequest
from gyrosoft.ui.main_window import MainWindow

RECORD_S = 1.0  # one second of samples, at the window's sample rate
DEADLINE_MS = 60_000  # a frozen build on a slow lab PC starts in seconds, never in a minute
POLL_MS = 50


def missing_resources() -> list[str]:
    """What the program's package data lacks that a build must carry: the icon (and Qt's SVG
    reader, which draws it) and the firmware. Translations are counted by :func:`translations`."""
    root = files(gyrosoft.resources)
    svg = root / "icons" / "gyrosoft.svg"
    missing = []
    if not svg.is_file():
        missing.append("icons/gyrosoft.svg")
    elif not QPixmap().loadFromData(svg.read_bytes(), "SVG"):
        missing.append("Qt's SVG image plugin (icons/gyrosoft.svg does not load)")
    missing += [
        f"firmware/{name}" for name in ("main.py", "gyrolink.py") if not (root / "firmware" / name).is_file()
    ]
    return missing


def translations() -> int:
    """How many compiled translations (*.qm) the package data holds."""
    folder = files(gyrosoft.resources) / "translations"
    return sum(1 for p in folder.iterdir() if p.name.endswith(".qm")) if folder.is_dir() else 0


class SmokeRun(QObject):
    """Drives *window* through start, one second, stop and an .xlsx export to *target*; ends the
    application's event loop with the outcome (:attr:`exit_code`)."""

    def __init__(self, window: MainWindow, target: Path) -> None:
        super().__init__(window)
        self.window = window
        self.target = target
        self.exit_code: int | None = None
        self._wanted = max(1, round(RECORD_S * window.settings.sample_rate_hz))
        self._poll = QTimer(self)
        self._poll.setInterval(POLL_MS)
        self._poll.timeout.connect(self._check_samples)
        self._deadline = QTimer(self)
        self._deadline.setSingleShot(True)
        self._deadline.timeout.connect(lambda: self._finish(1, "nothing written within the deadline"))
        window.acquisition.state_changed.connect(self._on_state)

    def start(self) -> None:
        missing = missing_resources()
        if missing:
            self._finish(1, "the package data lacks " + ", ".join(missing))
            return
        try:
            check_output(self.target)  # before the recording, as ``gyrosoft record`` does
        except OutputError as exc:
            self._finish(1, str(exc))
            return
        self._deadline.start(DEADLINE_MS)
        self.window.start()
        if not self.window.running:
            self._finish(1, f"the recording did not start on {self.window.device_spec}")
            return
        self._poll.start()

    def _check_samples(self) -> None:
        rec = self.window.recording
        if rec is not None and rec.n_samples >= self._wanted:
            self._poll.stop()
            self.window.stop()

    def _on_state(self, state: State, message: Message) -> None:
        if self.exit_code is not None:
            return
        if state is State.FAILED:
            self._finish(1, f"the recording failed: {message.english}")
        elif state is State.FINISHED:
            self._poll.stop()
            QTimer.singleShot(0, self._export)  # after the window has shown the finished recording

    def _export(self) -> None:
        rec = self.window.recording
        if rec is None or rec.n_samples < self._wanted:
            got = rec.n_samples if rec is not None else 0
            self._finish(1, f"the recording ended with {got} of {self._wanted} samples")
            return
        job = self.window.run_export(ExportRequest(self.target, ExportOptions(), open_after=False))
        job.done.connect(self._on_written)

    def _on_written(self, path, error: str, cancelled: bool) -> None:
        if path and self.target.is_file():
            n = self.window.recording.n_samples
            print(f"gyrosoft smoke test: {n} samples written to {self.target}")
            print(f"gyrosoft smoke test: icon, firmware and {translations()} compiled translations found")
            self._finish(0, "")
        else:
            self._finish(1, f"{self.target}: {error or 'the export was cancelled'}")

    def _finish(self, code: int, reason: str) -> None:
        if self.exit_code is not None:
            return
        self.exit_code = code
        self._poll.stop()
        self._deadline.stop()
        if reason:
            print(f"gyrosoft smoke test: {reason}", file=sys.stderr)
        self.window.close()  # the session file closed as when the operator quits
        QCoreApplication.exit(code)
