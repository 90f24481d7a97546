"""The Acquisition tab: the live or stored recording as plots, a table of values and a readout.

It draws what the workspace shows: the run being recorded (from the engine's display ring, on
the window's display timer) or a stored recording of the session (from its file). It also
keeps the plot's markers (head turns, gaps, restarts) and the readout's statistics up to date.
"""

from __future__ import annotations

import math

import numpy as np
from PySide6.QtCore import QCoreApplication, Qt, QTimer, Signal
from PySide6.QtWidgets import QHeaderView, QSplitter, QTableView, QVBoxLayout, QWidget

from gyrosoft.acquisition.adc import Scale
from gyrosoft.acquisition.recording import HEAD_EVENT, RecordingView, position_name
from gyrosoft.acquisition.ring import RingBuffer
from gyrosoft.analysis.levels import CodeStats, StatsAccumulator, code_stats
from gyrosoft.storage.spans import RowFinder, rows_of_indices
from gyrosoft.ui.jobs import JobCancelled, JobRunner
from gyrosoft.ui.language import fill
from gyrosoft.ui.plots import LivePlots, Marker
from gyrosoft.ui.readout import Readout
from gyrosoft.ui.row_header import RowIndexHeader
from gyrosoft.ui.table_model import SamplesTableModel
from gyrosoft.ui.workspace import Workspace

TABLE_EVERY_TICKS = 12  # numbers scrolling by cannot be read: the table follows new rows at 2.5 Hz
READOUT_EVERY_TICKS = 8  # statistics while recording: about 4 times a second
MARKERS_EVERY_TICKS = 10
INLINE_STATS_ROWS = 2_000_000  # a stored span longer than this is summed in the background
STATS_CHUNK_ROWS = 1 << 20


class AcquisitionTab(QWidget):
    #: The span the readout describes changed (seconds; None: nothing shown).
    span_changed = Signal(object)

    def __init__(self, workspace: Workspace, jobs: JobRunner, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("tab_acquisition")
        self.workspace = workspace
        self.jobs = jobs
        self.plots = LivePlots()
        self.plots.setObjectName("plots")
        self.table_model = SamplesTableModel(self)
        self.table = QTableView(objectName="table")
        self.table.setVerticalHeader(RowIndexHeader(self.table))
        self.table.setModel(self.table_model)
        self.table.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAsNeeded)
        self.table.setHorizontalScrollMode(QTableView.ScrollMode.ScrollPerPixel)
        # The table follows new rows until the user scrolls away from the end, and again once
        # they scroll back to it (judged from the user's own scrolling, not from the scroll bar's
        # range, which Qt updates later than the rows arrive).
        self.table_follows = True
        self.table.verticalScrollBar().actionTriggered.connect(self._on_table_scrolled)
        header = self.table.verticalHeader()
        header.setSectionResizeMode(QHeaderView.ResizeMode.Fixed)
        header.setDefaultSectionSize(self.table.fontMetrics().height() + 6)
        self.table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.Interactive)
        self.table.horizontalHeader().setStretchLastSection(False)
        self.readout = Readout()
        self.splitter = QSplitter(Qt.Orientation.Horizontal)
        self.splitter.addWidget(self.plots)
        self.splitter.addWidget(self.table)
        self.splitter.setStretchFactor(0, 3)
        self.splitter.setStretchFactor(1, 1)
        self.splitter.setSizes([900, 380])
        self.vertical = QSplitter(Qt.Orientation.Vertical)
        self.vertical.addWidget(self.splitter)
        self.vertical.addWidget(self.readout)
        self.vertical.setStretchFactor(0, 4)
        self.vertical.setStretchFactor(1, 1)
        self.vertical.setSizes([600, 170])
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(self.vertical)

        self.ring: RingBuffer | None = None
        self.recording: RecordingView | None = None
        self.conversion: Scale | None = None
        self.rate = 1.0
        self.ticks = 0
        self._stats_job = None
        self._stats_pending = False
        self._readout_timer = QTimer(self, singleShot=True, interval=120)
        self._readout_timer.timeout.connect(self.update_readout)
        self.plots.cursors_moved.connect(lambda _t: self._readout_timer.start())
        self.plots.x_moved_by_user.connect(self._readout_timer.start)
        workspace.channels_changed.connect(self._on_channels)

    # --- what is shown ---------------------------------------------------------------------
    def show_empty(self, rate: float, channels: int) -> None:
        self.ring, self.recording, self.conversion, self.rate = None, None, None, rate
        self.plots.set_source(None, rate, None, channels)
        self.table_model.set_recording(None, channels)
        self._size_columns()
        self.readout.show_stats(self.workspace.channels, None, None, None, False)

    def show_live(self, ring: RingBuffer, rate: float, conversion: Scale, channels: int, rec) -> None:
        self.ring, self.recording, self.conversion, self.rate = ring, rec, conversion, rate
        self._rows = RowFinder(rec)
        self.plots.set_source(ring, rate, conversion, channels)
        self.table_model.set_recording(rec)
        self._size_columns()
        self.update_readout()

    def show_stored(self, rec: RecordingView) -> None:
        self.ring, self.recording, self.conversion, self.rate = None, rec, rec.conversion, rec.sample_rate_hz
        self._rows = RowFinder(rec)
        self.plots.set_source(rec, rec.sample_rate_hz, rec.conversion, rec.channels)
        self.table_model.set_recording(rec)
        self._size_columns()
        if self.table_follows:
            self.table.scrollToBottom()
        self.update_markers()
        self.update_readout()

    def _on_channels(self, specs) -> None:
        self.plots.set_channels(specs)
        self.table_model.set_channels(specs)
        self._size_columns()
        self.update_readout()

    def _size_columns(self) -> None:
        """Columns as wide as their widest text (header or value): nothing elided; the table
        scrolls sideways when they do not fit."""
        metrics = self.table.fontMetrics()
        header = self.table.horizontalHeader()
        for col, text in enumerate(self.table_model.widest_texts()):
            header.resizeSection(col, metrics.horizontalAdvance(text) + 24)

    def retranslate(self) -> None:
        """What the language switch cannot match: the plots' channel labels and time unit, the
        table's headers and number marks, the statistics."""
        self.plots.retranslate()
        self.table_model.retranslate()
        self.update_readout()

    # --- the display timer -------------------------------------------------------------------
    def tick(self, running: bool) -> bool:
        """One display update; True if the plot was redrawn."""
        drawn = self.plots.redraw()
        self.ticks += 1
        table_turn = self.ticks % TABLE_EVERY_TICKS == 0 or not running
        if table_turn and self.table.isVisible():
            # New rows and the scroll to them in one repaint of the table, not two.
            self.table.setUpdatesEnabled(False)
            try:
                if self.table_model.refresh() and self.table_follows:
                    bar = self.table.verticalScrollBar()  # as scrollToBottom, without its relayout
                    bar.setValue(bar.maximum())
            finally:
                self.table.setUpdatesEnabled(True)
        elif table_turn:
            self.table_model.refresh()
        if running and self.ticks % MARKERS_EVERY_TICKS == 0:
            self.update_markers()
        if running and self.ticks % READOUT_EVERY_TICKS == 0 and self.readout.isVisible():
            self.update_readout()
        return drawn

    def _on_table_scrolled(self, _action: int) -> None:
        bar = self.table.verticalScrollBar()
        QTimer.singleShot(0, lambda: setattr(self, "table_follows", bar.value() >= bar.maximum()))

    # --- markers ----------------------------------------------------------------------------
    def update_markers(self) -> None:
        rec = self.recording
        if rec is None or rec.info is None:
            self.plots.set_markers([])
            return
        snap = rec.snapshot()
        self.plots.set_markers(markers_of(snap.events, snap.gaps, rec.sample_rate_hz))

    # --- the readout --------------------------------------------------------------------------
    def readout_span(self) -> tuple[float, float] | None:
        if self.plots.cursors is not None:
            return self.plots.cursors
        return self.plots.view_span_s()

    def update_readout(self) -> None:
        """Statistics of the span between the cursors (or in view), for every channel."""
        rec, conv = self.recording, self.conversion
        specs = self.workspace.channels
        span = self.readout_span()
        cursors = self.plots.cursors is not None
        if rec is None or conv is None or span is None or rec.info is None:
            self.readout.show_stats(specs, None, None, None, cursors)
            return
        self.span_changed.emit(span)
        i0, i1 = math.floor(span[0] * self.rate + 0.5), math.floor(span[1] * self.rate + 0.5)
        at = (self._sample_at(span[0]), self._sample_at(span[1])) if cursors else (None, None)
        if self.ring is not None:
            stats = self.ring.stats(i0, i1, self._rows.codes_in)
            self.readout.show_stats(specs, conv, stats, span, cursors, at)
            return
        r0, r1 = rows_of_indices(rec, i0, i1)
        if r1 - r0 <= INLINE_STATS_ROWS:
            stats = code_stats(rec.rows(r0, r1)[1]) if r1 > r0 else None
            self.readout.show_stats(specs, conv, stats, span, cursors, at)
            return
        self._stats_in_background(rec, r0, r1, span, cursors, at)

    def _stats_in_background(self, rec, r0: int, r1: int, span, cursors: bool, at) -> None:
        if self._stats_job is not None:
            self._stats_job.cancel()
            self._stats_pending = True
            return

        def work(progress, cancelled) -> CodeStats | None:
            acc = StatsAccumulator()
            for a in range(r0, r1, STATS_CHUNK_ROWS):
                if cancelled():
                    raise JobCancelled()
                acc.add(rec.rows(a, min(r1, a + STATS_CHUNK_ROWS))[1])
                progress((a - r0) / (r1 - r0))
            return acc.result()

        def done(result, error: str, cancelled: bool) -> None:
            self._stats_job = None
            if self._stats_pending:
                self._stats_pending = False
                self.update_readout()
            elif not cancelled and not error and rec is self.recording:
                self.readout.show_stats(self.workspace.channels, rec.conversion, result, span, cursors, at)

        self.readout.span_label.setText(fill(self.tr("Summing {0} samples…"), f"{r1 - r0:,}"))
        self._stats_job = self.jobs.run(work, done)

    def _sample_at(self, t: float) -> np.ndarray | None:
        """The codes of the sample nearest to time *t* (None in a gap or outside the recording)."""
        rec = self.recording
        if rec is None:
            return None
        i = round(t * self.rate)
        if self.ring is not None:
            held = self.ring.raw(i, i + 1)
            if held is not None:
                return held[0] if held.shape[0] else None
        codes = self._rows.codes_in(i, i + 1)
        return codes[0] if codes.shape[0] else None


def markers_of(events, gaps, rate: float) -> list[Marker]:
    """Head turns (with their angles), gaps and restarts as plot markers, in time order."""
    markers = []
    for e in events:
        if e.kind == HEAD_EVENT:
            try:
                label = position_name(float(e.data["h_deg"]), float(e.data["delta_deg"]))
            except (KeyError, TypeError, ValueError):
                continue
            markers.append(Marker(e.index / rate, "head", label))
        elif e.kind == "segment":
            markers.append(
                Marker(e.index / rate, "restart", QCoreApplication.translate("AcquisitionTab", "restart"))
            )
    for g in gaps:
        markers.append(
            Marker(
                g.index / rate,
                "gap",
                fill(QCoreApplication.translate("AcquisitionTab", "gap: {0} lost"), f"{g.count:,}"),
            )
        )
    return sorted(markers, key=lambda m: m.time_s)
