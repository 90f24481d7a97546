"""The recording browser: the session's recordings, and what the operator writes about each.

Each row shows the recording's name, length, the head's angles h and δ, each channel's mean
(in the channel's unit; summed in the background, once per recording) and its state.
Selecting a recording shows it in the plot and the table. Names are edited in place (F2 or a
double click); Delete asks first; operator, sensor serial number and notes are saved as soon as
the field is left.
"""

from __future__ import annotations

from datetime import datetime

import numpy as np
from PySide6.QtCore import QCoreApplication, Qt, QTimer, Signal
from PySide6.QtGui import QKeySequence, QShortcut
from PySide6.QtWidgets import (
    QAbstractItemView,
    QFormLayout,
    QHeaderView,
    QLineEdit,
    QMessageBox,
    QPlainTextEdit,
    QPushButton,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from gyrosoft.acquisition.recording import head_angles
from gyrosoft.analysis.levels import StatsAccumulator
from gyrosoft.channels import ChannelSpec
from gyrosoft.storage.session import RecordingSummary, Session, SessionError
from gyrosoft.ui.jobs import JobCancelled, plain_message
from gyrosoft.ui.language import fill
from gyrosoft.ui.readout import format_value

COLUMNS = ("name", "length", "h", "delta", "mean", "state")
MEAN_CHUNK_ROWS = 1 << 20
RECOVERY_RETRY_MS = 2000


class NotesEdit(QPlainTextEdit):
    """Notes, saved when the field loses focus (as a line edit's editingFinished)."""

    finished = Signal()

    def focusOutEvent(self, event) -> None:
        super().focusOutEvent(event)
        self.finished.emit()


class RecordingBrowser(QWidget):
    selected = Signal(int)  # a recording id
    changed = Signal()  # something was renamed, deleted or annotated

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        # A recording its writer left "recording" is recovered once its lock is free, which on
        # Windows comes a while after the writer died: asked again while one is listed so.
        self._recovery = QTimer(self, interval=RECOVERY_RETRY_MS, objectName="recovery_retry")
        self._recovery.timeout.connect(self._retry_recovery)
        self.setObjectName("recording_browser")
        self.session: Session | None = None
        self._ids: list[int] = []
        self._busy: set[int] = set()  # recordings being recorded: not to be deleted
        self._shown: int | None = None  # the recording whose details the fields show
        self.table = QTableWidget(0, len(COLUMNS), objectName="recordings")
        self.table.setHorizontalHeaderLabels(
            [
                self.tr("Name"),
                self.tr("Length"),
                self.tr("h, °"),
                self.tr("δ, °"),
                self.tr("Mean"),
                self.tr("State"),
            ]
        )
        self.table.verticalHeader().hide()
        self.table.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.table.setSelectionMode(QAbstractItemView.SelectionMode.SingleSelection)
        self.table.setEditTriggers(
            QAbstractItemView.EditTrigger.DoubleClicked
            | QAbstractItemView.EditTrigger.EditKeyPressed
            | QAbstractItemView.EditTrigger.SelectedClicked
        )
        # Every column as wide as its contents, names on one line, and a scroll bar when the dock
        # is narrower: a name squeezed to "h 45°…" no longer says which position it is.
        header = self.table.horizontalHeader()
        for column in range(len(COLUMNS)):
            header.setSectionResizeMode(column, QHeaderView.ResizeMode.ResizeToContents)
        header.setStretchLastSection(True)
        self.table.setWordWrap(False)
        self.table.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAsNeeded)
        self.means: dict[tuple[int, int], str] = {}  # (id, samples) -> the means' text
        self._mean_jobs: set[int] = set()
        self.jobs = None  # a JobRunner, to sum the means in the background
        self.specs: tuple = ()
        self.table.itemSelectionChanged.connect(self._on_selection)
        self.table.itemChanged.connect(self._on_item_changed)
        self.delete_button = QPushButton(self.tr("Delete…"), objectName="recording_delete")
        self.delete_button.clicked.connect(self.delete_selected)
        QShortcut(QKeySequence.StandardKey.Delete, self.table, self.delete_selected)
        self.operator = QLineEdit(objectName="recording_operator")
        self.sensor = QLineEdit(objectName="recording_sensor")
        self.notes = NotesEdit(objectName="recording_notes")
        self.notes.setPlaceholderText(self.tr("Notes: position, conditions, anything worth keeping"))
        self.notes.setMaximumHeight(90)
        self.operator.editingFinished.connect(lambda: self._save("operator", self.operator.text()))
        self.sensor.editingFinished.connect(lambda: self._save("sensor_serial", self.sensor.text()))
        self.notes.finished.connect(lambda: self._save("notes", self.notes.toPlainText()))
        form = QFormLayout()
        form.addRow(self.tr("Operator:"), self.operator)
        form.addRow(self.tr("Sensor serial:"), self.sensor)
        layout = QVBoxLayout(self)
        layout.addWidget(self.table, 1)
        layout.addLayout(form)
        layout.addWidget(self.notes)
        layout.addWidget(self.delete_button)
        self._show_details(None)

    # --- contents -----------------------------------------------------------------------------
    def set_session(self, session: Session | None) -> None:
        self.save_edits()
        self.session = session
        self.refresh()

    def save_edits(self) -> None:
        """Keep what is typed in the fields of the selected recording (before they are reloaded)."""
        rid, session = self._shown, self.session
        if rid is None or session is None or rid not in self._ids:
            return
        typed = {
            "operator": self.operator.text(),
            "sensor_serial": self.sensor.text(),
            "notes": self.notes.toPlainText(),
        }
        stored = next((s for s in session.recordings() if s.id == rid), None)
        if stored is not None:
            changed = {k: v for k, v in typed.items() if getattr(stored, k) != v}
            if changed:
                session.update(rid, **changed)

    def set_busy(self, ids: set[int]) -> None:
        self._busy = ids
        self._show_details(self.current_id())

    def refresh(self, select: int | None = None) -> None:
        self.save_edits()
        keep = select if select is not None else self.current_id()
        if self.session is not None:
            self.session.recover()
        summaries = self.session.recordings() if self.session is not None else []
        if any(s.state == "recording" for s in summaries):
            self._recovery.start()
        else:
            self._recovery.stop()
        self.table.blockSignals(True)
        self.table.setRowCount(len(summaries))
        self._ids = [s.id for s in summaries]
        for row, s in enumerate(summaries):
            self._fill(row, s)
        self.table.blockSignals(False)
        if keep in self._ids:
            self.table.selectRow(self._ids.index(keep))
        else:
            self._show_details(None)

    def _retry_recovery(self) -> None:
        if self.session is not None and self.session.recover():
            self.refresh()

    def _fill(self, row: int, s: RecordingSummary) -> None:
        started = datetime.fromisoformat(s.started_utc).astimezone().strftime("%Y-%m-%d %H:%M:%S")
        state = {
            "recording": self.tr("recording"),
            "complete": self.tr("complete"),
            "recovered": self.tr("recovered after a crash"),
        }.get(s.state, s.state)
        if s.samples_lost:
            state += fill(self.tr(", {0} lost"), f"{s.samples_lost:,}")
        tip = fill(
            self.tr("Started {0} · {1} channels at {2:g} S/s · {3} samples\n{4}"),
            started,
            s.channels,
            s.sample_rate_hz,
            f"{s.n_samples:,}",
            s.device,
        )
        if s.source:
            tip += "\n" + fill(self.tr("Imported from {0}"), s.source)
        angles = self._angles(s.id)
        h, delta = (f"{angles[0]:g}", f"{angles[1]:g}") if angles is not None else ("", "")
        means = self.means.get((s.id, s.n_samples), "")
        if not means and s.state != "recording":
            self._sum_means(s.id, s.n_samples)
        for col, text in enumerate([s.name, _duration(s.duration_s), h, delta, means, state]):
            item = QTableWidgetItem(text)
            if col != 0:
                item.setFlags(item.flags() & ~Qt.ItemFlag.ItemIsEditable)
            item.setToolTip(tip)
            self.table.setItem(row, col, item)

    def _angles(self, rid: int):
        try:
            return head_angles(self.session.recording(rid).events) if self.session is not None else None
        except SessionError:
            return None

    def set_channels(self, specs: tuple) -> None:
        """Names and units of the channels, for the means (shown again in the new units)."""
        self.specs = tuple(specs)
        self.means.clear()
        self.refresh()

    def _sum_means(self, rid: int, n: int) -> None:
        """Each channel's mean over the whole recording, summed off the GUI thread."""
        if self.jobs is None or self.session is None or rid in self._mean_jobs:
            return
        rec = self.session.recording(rid)
        specs = self.specs
        self._mean_jobs.add(rid)

        def work(progress, cancelled):
            acc = StatsAccumulator()
            for r0 in range(0, n, MEAN_CHUNK_ROWS):
                if cancelled():
                    raise JobCancelled()
                acc.add(rec.rows(r0, min(n, r0 + MEAN_CHUNK_ROWS))[1])
            stats = acc.result()
            if stats is None:
                return ""
            volts = rec.conversion.to_volts(np.asarray(stats.mean))
            parts = []
            for c, v in enumerate(volts.tolist()):
                spec = specs[c] if c < len(specs) else ChannelSpec(f"Channel {c}")
                step = spec.step(rec.conversion.lsb_volts)
                parts.append(f"{format_value(float(spec.value(v)), step / 10 if step else None)} {spec.unit}")
            return " · ".join(parts)

        def done(text, error: str, cancelled: bool) -> None:
            self._mean_jobs.discard(rid)
            if text and not error and not cancelled:
                self.means[(rid, n)] = text
                if rid in self._ids:
                    item = self.table.item(self._ids.index(rid), COLUMNS.index("mean"))
                    if item is not None:
                        item.setText(text)

        self.jobs.run(work, done)

    def show_length(self, rid: int, seconds: float) -> None:
        """Update a recording's length while it grows (cheaper than a refresh, and no edit is lost)."""
        if rid in self._ids:
            item = self.table.item(self._ids.index(rid), 1)
            if item is not None:
                item.setText(_duration(seconds))

    def count(self) -> int:
        return len(self._ids)

    def current_id(self) -> int | None:
        rows = self.table.selectionModel().selectedRows() if self.table.selectionModel() else []
        return self._ids[rows[0].row()] if rows else None

    def select(self, rid: int) -> None:
        if rid in self._ids:
            self.table.selectRow(self._ids.index(rid))

    # --- editing ---------------------------------------------------------------------------
    def _on_selection(self) -> None:
        self.save_edits()
        rid = self.current_id()
        self._show_details(rid)
        if rid is not None:
            self.selected.emit(rid)

    def _show_details(self, rid: int | None) -> None:
        self.save_edits()  # what was typed for the recording shown so far is never dropped
        summary = None
        if rid is not None and self.session is not None:
            summary = next((s for s in self.session.recordings() if s.id == rid), None)
        self._shown = rid if summary is not None else None
        for widget in (self.operator, self.sensor, self.notes):
            widget.setEnabled(summary is not None)
        deletable = summary is not None and rid not in self._busy and summary.state != "recording"
        self.delete_button.setEnabled(deletable)
        self.operator.setText(summary.operator if summary else "")
        self.sensor.setText(summary.sensor_serial if summary else "")
        self.notes.setPlainText(summary.notes if summary else "")

    def _on_item_changed(self, item: QTableWidgetItem) -> None:
        if item.column() != 0 or self.session is None:
            return
        rid = self._ids[item.row()]
        name = item.text().strip()
        if name:
            self.session.update(rid, name=name)
            self.changed.emit()
        self.refresh(select=rid)

    def _save(self, field: str, value: str) -> None:
        rid = self.current_id()
        if rid is None or self.session is None:
            return
        self.session.update(rid, **{field: value})
        self.changed.emit()

    def delete_selected(self) -> None:
        rid = self.current_id()
        if rid is None or self.session is None or rid in self._busy:
            return
        name = self.table.item(self._ids.index(rid), 0).text()
        if not self.confirm(
            self.tr("Delete recording?"),
            fill(self.tr("Delete “{0}” and all its samples from the session? This cannot be undone."), name),
        ):
            return
        try:
            self.session.delete(rid)
        except SessionError as exc:  # e.g. another program is still recording it
            QMessageBox.warning(self, self.tr("Cannot delete"), plain_message(exc))
            return
        self._shown = None
        self.refresh()
        self.changed.emit()

    def confirm(self, title: str, text: str) -> bool:
        answer = QMessageBox.question(
            self, title, text, QMessageBox.StandardButton.Yes | QMessageBox.StandardButton.No
        )
        return answer == QMessageBox.StandardButton.Yes


def _duration(seconds: float) -> str:
    if seconds < 60:
        return fill(QCoreApplication.translate("RecordingBrowser", "{0:.1f} s"), seconds)
    minutes, s = divmod(round(seconds), 60)
    hours, m = divmod(minutes, 60)
    return f"{hours}:{m:02d}:{s:02d}" if hours else f"{m}:{s:02d}"
