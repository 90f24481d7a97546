"""The positions of a calibration as a table: angles, measurements, mean and spread, flags, and
whether each is used (the check box; clipped positions start left out)."""

from __future__ import annotations

import math
from dataclasses import replace

from PySide6.QtCore import QAbstractTableModel, QModelIndex, QObject, Qt, Signal
from PySide6.QtGui import QBrush, QColor

from gyrosoft.studies.positions import Position
from gyrosoft.ui.language import fill
from gyrosoft.ui.tabs.calibration.texts import number

FLAGGED = QColor("#fde2e1")
LEFT_OUT = QColor("#eeeeee")


class PositionsModel(QAbstractTableModel):
    #: the operator included or left out a position (its row)
    included_changed = Signal(int, bool)

    def __init__(self, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.positions: list[Position] = []
        self.headers = self._headers()

    def _headers(self) -> list[str]:
        return [
            self.tr("Use"),
            self.tr("h, °"),
            self.tr("δ, °"),
            self.tr("Visit"),
            self.tr("Measurements"),
            self.tr("Mean U, V"),
            self.tr("± SE, mV"),
            self.tr("Spread, mV"),
            self.tr("Flags"),
            self.tr("Source"),
        ]

    def retranslate(self) -> None:
        """Headers and flags in the language just chosen."""
        self.headers = self._headers()
        self.headerDataChanged.emit(Qt.Orientation.Horizontal, 0, len(self.headers) - 1)
        if self.positions:
            self.dataChanged.emit(
                self.index(0, 0), self.index(len(self.positions) - 1, len(self.headers) - 1)
            )

    def set_positions(self, positions: list[Position]) -> None:
        self.beginResetModel()
        self.positions = list(positions)
        self.endResetModel()

    def rowCount(self, parent: QModelIndex = QModelIndex()) -> int:
        return 0 if parent.isValid() else len(self.positions)

    def columnCount(self, parent: QModelIndex = QModelIndex()) -> int:
        return 0 if parent.isValid() else len(self.headers)

    def headerData(self, section: int, orientation: Qt.Orientation, role: int = Qt.ItemDataRole.DisplayRole):
        if role != Qt.ItemDataRole.DisplayRole:
            return None
        return self.headers[section] if orientation == Qt.Orientation.Horizontal else str(section + 1)

    def flag_words(self, p: Position) -> str:
        words = {
            "clipped": fill(self.tr("clipped ({0} codes at the range's end)"), p.clipped_samples),
            "lost_samples": fill(self.tr("{0} samples lost"), p.lost_samples),
            "high_spread": self.tr("spread far above the others'"),
        }
        return "; ".join(words[f] for f in p.flags)

    def cells(self, p: Position) -> list[str]:
        sem = p.sem_v
        spread = p.spread_v
        return [
            self.tr("yes") if p.included else self.tr("no"),
            f"{p.h_deg:g}",
            f"{p.delta_deg:g}",
            str(p.visit + 1),
            str(len(p.measurements)),
            number(p.mean_v, sem if math.isfinite(sem) else None),
            f"{sem * 1e3:.3f}" if math.isfinite(sem) else "—",
            f"{spread * 1e3:.3f}" if math.isfinite(spread) else "—",
            self.flag_words(p),
            p.source,
        ]

    def data(self, index: QModelIndex, role: int = Qt.ItemDataRole.DisplayRole):
        if not index.isValid():
            return None
        p = self.positions[index.row()]
        column = index.column()
        if role == Qt.ItemDataRole.DisplayRole and column > 0:
            return self.cells(p)[column]
        if role == Qt.ItemDataRole.CheckStateRole and column == 0:
            return Qt.CheckState.Checked if p.included else Qt.CheckState.Unchecked
        if role == Qt.ItemDataRole.BackgroundRole:
            if not p.included:
                return QBrush(LEFT_OUT)
            if p.flags:
                return QBrush(FLAGGED)
        if role == Qt.ItemDataRole.ToolTipRole and p.flags:
            return fill(self.tr("Flagged: {0}. Select the row and measure it again."), self.flag_words(p))
        if role == Qt.ItemDataRole.TextAlignmentRole and 0 < column < 8:
            return int(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
        return None

    def flags(self, index: QModelIndex) -> Qt.ItemFlag:
        base = super().flags(index)
        return base | Qt.ItemFlag.ItemIsUserCheckable if index.column() == 0 else base

    def setData(self, index: QModelIndex, value, role: int = Qt.ItemDataRole.EditRole) -> bool:
        if role != Qt.ItemDataRole.CheckStateRole or index.column() != 0:
            return False
        included = Qt.CheckState(value) == Qt.CheckState.Checked
        row = index.row()
        self.positions[row] = replace(self.positions[row], included=included)
        self.dataChanged.emit(self.index(row, 0), self.index(row, self.columnCount() - 1))
        self.included_changed.emit(row, included)
        return True

    def table(self) -> tuple[list[str], list[list[str]]]:
        """Headers and rows as shown, for a CSV."""
        return self.headers, [self.cells(p) for p in self.positions]
