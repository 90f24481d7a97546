"""Positions from what exists already: the session's recordings (one per position, or head events
inside one), the still segments of a recording without events (the operator types the angles),
or a positions CSV. Each widget only says what was asked; the tab loads it in a job."""

from __future__ import annotations

from pathlib import Path

from PySide6.QtCore import Qt, Signal
from PySide6.QtWidgets import (
    QComboBox,
    QDoubleSpinBox,
    QFileDialog,
    QFormLayout,
    QHBoxLayout,
    QLabel,
    QListWidget,
    QListWidgetItem,
    QPlainTextEdit,
    QPushButton,
    QVBoxLayout,
    QWidget,
)

from gyrosoft.storage.session import RecordingSummary


def _settle_box(name: str, value: float) -> QDoubleSpinBox:
    box = QDoubleSpinBox(objectName=name)
    box.setRange(0.0, 600.0)
    box.setDecimals(1)
    box.setValue(value)
    box.setSuffix(" s")
    return box


class RecordingList(QListWidget):
    """The session's recordings, each with a check box."""

    def set_recordings(self, summaries: list[RecordingSummary], checked: bool = True) -> None:
        was = {
            self.item(i).data(Qt.ItemDataRole.UserRole): self.item(i).checkState()
            for i in range(self.count())
        }
        self.clear()
        for s in summaries:
            item = QListWidgetItem(s.name)
            item.setData(Qt.ItemDataRole.UserRole, s.id)
            item.setToolTip(s.notes or s.name)
            state = was.get(s.id, Qt.CheckState.Checked if checked else Qt.CheckState.Unchecked)
            item.setCheckState(state)
            self.addItem(item)

    def checked_ids(self) -> list[int]:
        return [
            self.item(i).data(Qt.ItemDataRole.UserRole)
            for i in range(self.count())
            if self.item(i).checkState() == Qt.CheckState.Checked
        ]

    def check_all(self, state: bool) -> None:
        for i in range(self.count()):
            self.item(i).setCheckState(Qt.CheckState.Checked if state else Qt.CheckState.Unchecked)


class RecordingsSource(QWidget):
    """Positions from the session's recordings: head events (the settle trimmed after each turn),
    else the angles in a recording's name or notes."""

    requested = Signal(list, float)  # recording ids, settle time

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.list = RecordingList(objectName="source_recordings")
        self.settle = _settle_box("source_settle", 1.0)
        self.settle.setToolTip(self.tr("Left out after every turn of the head inside a recording"))
        self.load = QPushButton(self.tr("Take positions from these recordings"), objectName="source_load")
        self.load.clicked.connect(lambda: self.requested.emit(self.list.checked_ids(), self.settle.value()))
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        words = QLabel(
            self.tr(
                "One position per recording (its head event, or h=…, δ=… in its name or notes), or one "
                "per turn of the head inside a recording:"
            )
        )
        words.setWordWrap(True)
        layout.addWidget(words)
        layout.addWidget(self.list, 1)
        row = QHBoxLayout()
        everything = QPushButton(self.tr("All"))
        nothing = QPushButton(self.tr("None"))
        everything.clicked.connect(lambda: self.list.check_all(True))
        nothing.clicked.connect(lambda: self.list.check_all(False))
        row.addWidget(everything)
        row.addWidget(nothing)
        row.addStretch(1)
        layout.addLayout(row)
        form = QFormLayout()
        form.addRow(self.tr("Settle after a turn:"), self.settle)
        layout.addLayout(form)
        layout.addWidget(self.load)


class StillSource(QWidget):
    """Positions from the still segments of one recording without events: the operator gives the
    angles of the segments in order."""

    requested = Signal(int, str, float)  # recording id, the angles typed, settle time

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.recording = QComboBox(objectName="still_recording")
        self.angles = QPlainTextEdit(objectName="still_angles")
        self.angles.setPlaceholderText(
            self.tr("The angles of each still segment in order, one a line: h δ\n0 0\n0 180")
        )
        self.angles.setMaximumHeight(110)
        self.settle = _settle_box("still_settle", 1.0)
        self.find = QPushButton(self.tr("Find the still segments"), objectName="still_find")
        self.find.clicked.connect(self._request)
        form = QFormLayout(self)
        form.setContentsMargins(0, 0, 0, 0)
        form.addRow(self.tr("Recording:"), self.recording)
        form.addRow(self.tr("Angles:"), self.angles)
        form.addRow(self.tr("Settle after a change:"), self.settle)
        form.addRow(self.find)

    def set_recordings(self, summaries: list[RecordingSummary]) -> None:
        current = self.recording.currentData()
        self.recording.clear()
        for s in summaries:
            self.recording.addItem(s.name, s.id)
        index = self.recording.findData(current)
        if index >= 0:
            self.recording.setCurrentIndex(index)

    def _request(self) -> None:
        rid = self.recording.currentData()
        if rid is not None:
            self.requested.emit(rid, self.angles.toPlainText(), self.settle.value())


class CsvSource(QWidget):
    """Positions from a positions CSV (h_deg, delta_deg, U_V; one row per measurement)."""

    requested = Signal(object)  # Path

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.open = QPushButton(self.tr("Open a positions CSV…"), objectName="csv_open")
        self.open.clicked.connect(self._ask)
        self.path = QLabel(objectName="csv_path")
        self.path.setWordWrap(True)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        text = QLabel(
            self.tr(
                "A header with h_deg, delta_deg and U_V (other columns ignored), one row per measurement; "
                "consecutive rows at the same angles are one position."
            )
        )
        text.setWordWrap(True)
        layout.addWidget(text)
        layout.addWidget(self.open)
        layout.addWidget(self.path)
        layout.addStretch(1)

    def _ask(self) -> None:
        name, _ = QFileDialog.getOpenFileName(
            self, self.tr("Open a positions CSV"), "", self.tr("CSV files (*.csv *.txt);;All files (*)")
        )
        if name:
            self.path.setText(name)
            self.requested.emit(Path(name))
