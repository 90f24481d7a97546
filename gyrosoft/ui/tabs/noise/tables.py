"""A titled, read-only table of the noise tab, exported as CSV.

Cells are text or numbers. Numbers are shown to a few significant digits and exported in
full (``repr``), so a CSV opened elsewhere holds the values computed, not the rounded ones.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from PySide6.QtCore import Qt
from PySide6.QtWidgets import (
    QAbstractItemView,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QTableWidget,
    QTableWidgetItem,
    QToolButton,
    QVBoxLayout,
    QWidget,
)

from gyrosoft.storage.atomic import atomic_output
from gyrosoft.ui.language import fill, write_failure_text
from gyrosoft.ui.tabs.noise.figure import ExportPlace
from gyrosoft.ui.tabs.noise.text import fmt

Cell = str | float | int | None
RAW = Qt.ItemDataRole.UserRole


class TablePanel(QWidget):
    def __init__(
        self, name: str, title: str, place: ExportPlace, compact: bool = False, parent: QWidget | None = None
    ) -> None:
        """A *compact* table is as tall as its rows (it does not stretch)."""
        super().__init__(parent)
        self.setObjectName(f"table_{name}")
        self.compact = compact
        self.name = name
        self.place = place
        self.title = QLabel(f"<b>{title}</b>", wordWrap=True)
        self.export_button = QToolButton(objectName=f"export_{name}", text=self.tr("Export…"))
        self.export_button.setToolTip(self.tr("Export the table as CSV"))
        self.export_button.clicked.connect(self.export_dialog)
        self.table = QTableWidget(0, 0)
        self.table.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        self.table.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.table.verticalHeader().setVisible(False)
        self.table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
        self.table.horizontalHeader().setStretchLastSection(False)  # long cells scroll, never elided
        self.table.setWordWrap(False)
        header = QHBoxLayout()
        header.setContentsMargins(0, 0, 0, 0)
        header.addWidget(self.title, 1)
        header.addWidget(self.export_button)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(4, 4, 4, 4)
        layout.setSpacing(2)
        layout.addLayout(header)
        layout.addWidget(self.table, 1)

    def fill(
        self, headers: Sequence[str], rows: Sequence[Sequence[Cell]], bold_row: int | None = None
    ) -> None:
        self.table.clear()
        self.table.setColumnCount(len(headers))
        self.table.setHorizontalHeaderLabels(list(headers))
        self.table.setRowCount(len(rows))
        for r, row in enumerate(rows):
            for c, cell in enumerate(row):
                item = QTableWidgetItem(cell if isinstance(cell, str) else fmt(cell))
                item.setToolTip(item.text())
                if not isinstance(cell, str):
                    item.setData(RAW, _number(cell))
                    item.setTextAlignment(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
                if r == bold_row:
                    font = item.font()
                    font.setBold(True)
                    item.setFont(font)
                self.table.setItem(r, c, item)
        self.export_button.setEnabled(bool(rows))
        if self.compact:
            self.table.resizeRowsToContents()
            rows_px = sum(self.table.rowHeight(r) for r in range(self.table.rowCount()))
            header_px = self.table.horizontalHeader().sizeHint().height()
            scroll_px = self.table.horizontalScrollBar().sizeHint().height()
            self.table.setFixedHeight(rows_px + header_px + scroll_px + 2 * self.table.frameWidth() + 2)

    def headers(self) -> list[str]:
        return [self.table.horizontalHeaderItem(c).text() for c in range(self.table.columnCount())]

    def texts(self) -> list[list[str]]:
        """The cells as shown (for tests and the CSV's text cells)."""
        return [
            [
                self.table.item(r, c).text() if self.table.item(r, c) else ""
                for c in range(self.table.columnCount())
            ]
            for r in range(self.table.rowCount())
        ]

    def export_dialog(self) -> None:
        answer = self.place.ask(
            self, self.tr("Export table"), f"gyrosoft-{self.name}.csv", self.tr("CSV table (*.csv)")
        )
        if answer is None:
            return
        path = answer[0] if answer[0].suffix else answer[0].with_suffix(".csv")
        try:
            self.export(path)
        except OSError as exc:
            self.title.setToolTip(
                write_failure_text(exc, fill(self.tr("Could not write {0}: {1}"), path, exc.strerror or exc))
            )

    def export(self, path: Path) -> None:
        """The table as CSV (UTF-8 with a BOM, so that spreadsheet programs read the units)."""
        path = Path(path)
        with atomic_output(path) as tmp, open(tmp, "w", newline="", encoding="utf-8-sig") as f:
            writer = csv.writer(f)
            writer.writerow(self.headers())
            for r in range(self.table.rowCount()):
                writer.writerow([_raw(self.table.item(r, c)) for c in range(self.table.columnCount())])


def _raw(item: QTableWidgetItem | None) -> str:
    if item is None:
        return ""
    value = item.data(RAW)
    if value is None:
        return item.text()
    if isinstance(value, int):
        return str(value)
    return repr(float(value)) if math.isfinite(value) else ""


def _number(cell: float | int | None) -> float | int:
    if cell is None:
        return math.nan
    return int(cell) if isinstance(cell, (int, np.integer)) else float(cell)
