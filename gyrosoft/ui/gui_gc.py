"""Python's cyclic garbage collector, run on the GUI thread only.

Left to itself the collector runs in whichever thread happens to allocate when a threshold is
crossed — a job reading the session, the acquisition engine — and frees whatever cycles are
unreachable then, Qt objects of a closed dialog or pyqtgraph item included. A Qt object
destroyed in a worker thread calls back into Python from inside ``~QObject`` while it holds one
of Qt's connection locks, and deadlocks against a GUI thread that holds the interpreter lock and
wants the same Qt lock (seen in the test suite as a hang about one run in five). So automatic
collection is turned off and this timer collects on the GUI thread instead, as pyqtgraph's own
``GarbageCollector`` recommends; objects freed by their reference count are not affected.
"""

from __future__ import annotations

import gc

from PySide6.QtCore import QObject, QTimer

CHECK_MS = 1000


class GuiThreadCollector(QObject):
    """Collects the generation whose allocation count passed its threshold, once a second."""

    def __init__(self, parent: QObject) -> None:
        super().__init__(parent)
        self.thresholds = gc.get_threshold()
        gc.disable()
        self.timer = QTimer(self, interval=CHECK_MS)
        self.timer.timeout.connect(self.check)
        self.timer.start()

    def check(self) -> None:
        counts = gc.get_count()
        for generation in (2, 1, 0):
            if counts[generation] > self.thresholds[generation]:
                gc.collect(generation)
                return


def collect_on_gui_thread(app: QObject) -> None:
    """Install the collector on *app* (once)."""
    if app.findChild(GuiThreadCollector) is None:
        GuiThreadCollector(app)
