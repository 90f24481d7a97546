"""One way to run long work off the GUI thread: a job with progress, Cancel, and a result or a
sentence.

A job is a plain function ``work(progress, cancelled) -> result`` that knows nothing of Qt: it
calls ``progress(fraction)`` now and then and returns early (raising :class:`JobCancelled`)
when ``cancelled()`` turns true. It runs in a plain Python thread, so the window stays
responsive; its progress and its result (or the error as one sentence) come back on the GUI
thread as queued signals of the :class:`Job`, which lives in the GUI thread and is deleted there.

No Qt object lives, or is destroyed, in the worker thread, and the worker never holds the last
reference to anything the work was given. A Python subclass of QObject destroyed in another
thread (a worker moved to a QThread and deleted there by ``deleteLater``, or a widget whose last
reference a work function's closure dropped as the thread ended) asks Python about overridden
virtuals from inside ``~QObject``, holding one of Qt's connection locks while it waits for the
interpreter lock; a GUI thread that holds the interpreter lock and connects a signal under the
same lock then waits for it forever. The test suite hung that way about one run in five. So the
work function is kept by the job, on the GUI thread, and dropped there when the job ends; and a
runner whose window is closing starts nothing more.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from typing import Any

from PySide6.QtCore import QObject, Qt, Signal
from PySide6.QtWidgets import QProgressDialog, QWidget

from gyrosoft.i18n import Message, MessageError
from gyrosoft.ui.language import translated

Progress = Callable[[float], None]
Cancelled = Callable[[], bool]
Work = Callable[[Progress, Cancelled], Any]


class JobCancelled(Exception):
    """Raised by a job's work when it saw the cancel request; nothing it made is kept."""


class JobError(MessageError):
    """A failure the work expected (a bad file, no space): its message is shown, translated
    when it is a :class:`~gyrosoft.i18n.Message` of the code outside ui/."""


def plain_message(exc: BaseException) -> str:
    """The sentence for a failure: the message of an expected error (translated when it carries
    a :class:`~gyrosoft.i18n.Message`), else its type and text."""
    message = getattr(exc, "message", None)
    if isinstance(message, Message):
        return translated(message)
    if isinstance(exc, (JobError, OSError, ValueError)):
        if isinstance(exc, OSError) and exc.strerror:
            return f"{exc.filename}: {exc.strerror}" if exc.filename else exc.strerror
        return str(exc)
    return f"{type(exc).__name__}: {exc}"


class Job(QObject):
    """One piece of work running in its own thread; optionally with a progress dialog."""

    progress = Signal(float)
    #: The work ended: its result (None when cancelled or failed), the error sentence ("" if
    #: none) and whether it was cancelled.
    done = Signal(object, str, bool)
    _ended = Signal(object, str, bool)  # emitted by the worker thread, delivered on the GUI thread

    def __init__(
        self,
        work: Work,
        parent: QObject,
        title: str = "",
        dialog_parent: QWidget | None = None,
        describe_error: Callable[[BaseException], str] = plain_message,
    ) -> None:
        super().__init__(parent)
        self.title = title
        self.running = False
        self._cancel = threading.Event()
        self._work: Work | None = work  # released on the GUI thread (see the module)
        self._describe: Callable[[BaseException], str] | None = describe_error
        self._thread = threading.Thread(target=self._run, name="gyrosoft-job", daemon=True)
        self._ended.connect(self._on_finished, Qt.ConnectionType.QueuedConnection)
        self.dialog: QProgressDialog | None = None
        if dialog_parent is not None:
            dialog = QProgressDialog(title, self.tr("Cancel"), 0, 1000, dialog_parent)
            dialog.setObjectName("job_progress")
            # Not modal: Stop and the dividing head stay usable while a long job runs.
            dialog.setWindowModality(Qt.WindowModality.NonModal)
            dialog.setMinimumDuration(300)
            dialog.canceled.connect(self.cancel)
            self.progress.connect(lambda f: dialog.setValue(int(1000 * min(1.0, max(0.0, f)))))
            self.dialog = dialog

    def start(self) -> Job:
        self.running = True
        self._thread.start()
        return self

    def end_at_once(self) -> Job:
        """End as cancelled without running (the window is closing)."""
        self._ended.emit(None, "", True)
        return self

    def cancel(self) -> None:
        self._cancel.set()

    def cancel_and_wait(self) -> None:
        """When the window closes: ask the work to stop, and wait for it."""
        if self.running:
            self._cancel.set()
            self._thread.join()

    def _run(self) -> None:
        """The worker thread: the work, then one ``_ended`` signal (result, error sentence,
        cancelled). It holds the work function only while calling it."""
        try:
            result = self._work(self.progress.emit, self._cancel.is_set)
        except JobCancelled:
            self._ended.emit(None, "", True)
        except Exception as exc:  # a job never takes the window down: its failure is a sentence
            self._ended.emit(None, self._describe(exc), False)
        else:
            self._ended.emit(result, "", self._cancel.is_set() and result is None)

    def _on_finished(self, result: Any, error: str, cancelled: bool) -> None:
        self.running = False
        self._work = self._describe = None
        if self.dialog is not None:
            self.dialog.reset()
            self.dialog.deleteLater()
            self.dialog = None
        self.done.emit(result, error, cancelled)
        self.deleteLater()  # on the GUI thread, where it lives


class JobRunner(QObject):
    """Starts jobs and keeps them until they end (so that closing the window can wait for them)."""

    def __init__(self, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.jobs: list[Job] = []
        self.closing = False  # set by cancel_all_and_wait: no job starts after it

    def run(
        self,
        work: Work,
        on_done: Callable[[Any, str, bool], None],
        title: str = "",
        dialog_parent: QWidget | None = None,
        describe_error: Callable[[BaseException], str] = plain_message,
    ) -> Job:
        job = Job(work, self, title, dialog_parent, describe_error)
        self.jobs.append(job)

        def finished(result: Any, error: str, cancelled: bool) -> None:
            if job in self.jobs:
                self.jobs.remove(job)
            on_done(result, error, cancelled)

        job.done.connect(finished)
        return job.end_at_once() if self.closing else job.start()

    @property
    def busy(self) -> bool:
        return bool(self.jobs)

    def cancel_all_and_wait(self) -> None:
        """The window closes: stop every job, wait for them, and start no more."""
        self.closing = True
        for job in list(self.jobs):
            job.cancel_and_wait()
