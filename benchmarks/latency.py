"""The window benchmarks' measure of lag: a precise timer of ``interval_ms`` notes how late each
timeout comes against when it was due. A busy GUI thread delays it; that delay is what a user
feels as a sluggish window (bench_acquisition.py, bench_noise_tab.py)."""

from __future__ import annotations

import time

import numpy as np
from PySide6.QtCore import Qt, QTimer


class LatencyProbe:
    def __init__(self, interval_ms: int = 10) -> None:
        self.interval_s = interval_ms / 1000
        self.lateness: list[float] = []  # seconds each timeout came after it was due
        self._due = 0.0
        self._timer = QTimer(timerType=Qt.TimerType.PreciseTimer, singleShot=True, interval=interval_ms)
        self._timer.timeout.connect(self._on_timeout)

    def start(self) -> None:
        self._due = time.perf_counter() + self.interval_s
        self._timer.start()

    def stop(self) -> None:
        self._timer.stop()

    def take(self) -> list[float]:
        """What was noted so far; the probe goes on from nothing."""
        taken, self.lateness = self.lateness, []
        return taken

    def _on_timeout(self) -> None:
        now = time.perf_counter()
        self.lateness.append(now - self._due)
        self._due = now + self.interval_s
        self._timer.start()


def percentiles_ms(lateness: list[float], qs=(50, 99, 100)) -> dict[str, float]:
    """``{"p50": …, "p99": …, "p100": …}`` of *lateness* (seconds), in milliseconds."""
    return {f"p{q}": round(float(np.percentile(lateness, q)) * 1000, 2) for q in qs}
