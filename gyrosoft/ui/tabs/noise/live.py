"""The live spectrum: Welch's estimate of the last N seconds of the recording being made, about
twice a second, to spot hum or a resonance while on the bench.

Each estimate is a small job (read the last seconds from the recording, split at gaps; Welch over
the gap-free stretches); a tick that comes while the previous estimate still runs is skipped, so
a slow machine draws less often instead of queueing work.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from PySide6.QtCore import QObject, QTimer, Signal

from gyrosoft.analysis.noise.spectrum import Spectrum, default_segment, welch
from gyrosoft.studies.noise import NoiseParams
from gyrosoft.studies.segments import channel_segments
from gyrosoft.ui.jobs import JobCancelled, JobRunner
from gyrosoft.ui.language import fill
from gyrosoft.ui.tabs.noise.text import count, error_text, fmt
from gyrosoft.ui.workspace import Workspace

LIVE_INTERVAL_MS = 500
MIN_LIVE_SAMPLES = 16


@dataclass(frozen=True)
class LiveRequest:
    channel: int
    seconds: float
    params: NoiseParams


def live_spectrum(rec, request: LiveRequest, cancelled: Callable[[], bool]) -> tuple[Spectrum, int, float]:
    """Welch's PSD of the last *seconds* of *rec* (as it stands now); with the samples used and
    the time of the last one."""
    snap = rec.snapshot()
    n = snap.n_samples
    if n < MIN_LIVE_SAMPLES:
        raise JobCancelled()  # nothing to draw yet: not an error
    fs = rec.sample_rate_hz
    end_s = (int(rec.rows(n - 1, n)[0][-1]) + 1) / fs
    read = channel_segments(
        rec, request.channel, max(0.0, end_s - request.seconds), None, snap, cancel=cancelled
    )
    runs = [r for r in read.arrays if r.size >= MIN_LIVE_SAMPLES]
    if not runs:
        raise JobCancelled()
    p = request.params
    longest = max(r.size for r in runs)
    fit = 1 << (longest.bit_length() - 1)  # the frame must fit in the longest gap-free stretch
    segment = min(p.welch_segment or default_segment(runs), fit)
    spectrum = welch(runs, fs, segment, p.welch_window, p.welch_overlap)
    return spectrum, read.n_rows, end_s


class LiveSpectrum(QObject):
    #: A new live estimate (a Spectrum, or None to hide it) and the sentence saying what it used.
    updated = Signal(object, str)

    def __init__(
        self, workspace: Workspace, jobs: JobRunner, request: Callable[[], LiveRequest], parent=None
    ) -> None:
        super().__init__(parent)
        self.workspace = workspace
        self.jobs = jobs
        self.request = request
        self.redraws = 0  # estimates drawn, for tests and the benchmark
        self.skipped = 0
        self._job = None
        self.timer = QTimer(self, interval=LIVE_INTERVAL_MS)
        self.timer.timeout.connect(self.tick)

    @property
    def enabled(self) -> bool:
        return self.timer.isActive()

    def set_enabled(self, on: bool) -> None:
        if on:
            self.timer.start()
            self.tick()
        else:
            self.timer.stop()
            if self._job is not None:
                self._job.cancel()
            self.updated.emit(None, "")

    def tick(self) -> None:
        rec = self.workspace.recording
        if not self.workspace.live or rec is None or rec.info is None:
            self.updated.emit(
                None, self.tr("Live: waiting for a recording to start (Start, or Record and analyse).")
            )
            return
        if self._job is not None:
            self.skipped += 1
            return
        request = self.request()
        if not 0 <= request.channel < rec.channels:
            return

        def work(progress, cancelled):
            return live_spectrum(rec, request, cancelled)

        self._job = self.jobs.run(
            work, lambda r, e, c: self._done(rec, request, r, e, c), describe_error=error_text
        )

    def _done(self, rec, request: LiveRequest, result, error: str, cancelled: bool) -> None:
        self._job = None
        if not self.enabled or cancelled or rec is not self.workspace.recording:
            return
        if error:
            self.updated.emit(None, fill(self.tr("Live: {0}"), error))
            return
        spectrum, used, end_s = result
        self.redraws += 1
        self.updated.emit(
            spectrum,
            fill(
                self.tr("Live: the last {0} s up to {1} s — {2} samples, {3} frames of {4}."),
                fmt(request.seconds, 4),
                fmt(end_s, 6),
                count(used),
                count(spectrum.frames),
                count(spectrum.segment_samples),
            ),
        )
