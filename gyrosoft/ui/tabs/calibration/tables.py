"""Tables as the tab shows them, and as CSV files; the file dialogs for tables and pictures."""

from __future__ import annotations

import csv
import re
from pathlib import Path

from PySide6.QtCore import QCoreApplication, Qt
from PySide6.QtWidgets import (
    QAbstractItemView,
    QFileDialog,
    QHeaderView,
    QMessageBox,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from gyrosoft.storage.atomic import atomic_output
from gyrosoft.ui.language import localized
from gyrosoft.ui.shown import shown_unit


def make_table(name: str) -> QTableWidget:
    table = QTableWidget(objectName=name)
    table.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
    table.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
    table.verticalHeader().setVisible(False)
    table.verticalHeader().setDefaultSectionSize(table.fontMetrics().height() + 6)
    # Every column as wide as its contents, the last too: a stretched last column shrinks to the
    # room left and elides its texts (the verdicts with their limits); the table scrolls instead.
    table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
    table.horizontalHeader().setStretchLastSection(False)
    table.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAsNeeded)
    table.setAlternatingRowColors(True)
    table.setMinimumHeight(3 * table.verticalHeader().defaultSectionSize())
    return table


# A cell that is a number (``-3.25``, ``1.5e-07``, ``0.501 ± 0.003``): shown in the locale's
# decimal mark, while the table's CSV keeps the point (the cell holds its file text too).
NUMBER = re.compile(r"[-+−≤≥]?\s?\d[\d.eE+−-]*(\s±\s\d[\d.eE+−-]*)?(\s%)?")
FILE_TEXT = Qt.ItemDataRole.UserRole + 7


def fill(
    table: QTableWidget,
    headers: list[str],
    rows: list[list[str]],
    right_from: int = 1,
    units: int | None = None,
) -> None:
    """Replace the table's contents (numbers right-aligned from column *right_from*; the cells of
    column *units* are units, shown in the language's symbols and kept Latin for the CSV)."""
    table.clear()
    table.setColumnCount(len(headers))
    table.setRowCount(len(rows))
    table.setHorizontalHeaderLabels(headers)
    for r, row in enumerate(rows):
        for c, text in enumerate(row):
            shown = shown_unit(text) if c == units else localized(text) if NUMBER.fullmatch(text) else text
            item = QTableWidgetItem(shown)
            item.setData(FILE_TEXT, text)
            if c >= right_from:
                item.setTextAlignment(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
            table.setItem(r, c, item)


def _file_text(item: QTableWidgetItem | None) -> str:
    if item is None:
        return ""
    kept = item.data(FILE_TEXT)
    return kept if isinstance(kept, str) else item.text()


def contents(table: QTableWidget) -> tuple[list[str], list[list[str]]]:
    headers = [table.horizontalHeaderItem(c).text() for c in range(table.columnCount())]
    rows = [
        [_file_text(table.item(r, c)) for c in range(table.columnCount())] for r in range(table.rowCount())
    ]
    return headers, rows


def write_csv(path: Path, headers: list[str], rows: list[list[str]]) -> None:
    """A table as CSV (UTF-8 with a BOM, so that Excel reads the units' symbols right)."""
    with atomic_output(Path(path)) as tmp, open(tmp, "w", newline="", encoding="utf-8-sig") as out:
        writer = csv.writer(out)
        writer.writerow(headers)
        writer.writerows(rows)


def ask_csv(parent: QWidget, suggested: str) -> Path | None:
    name, _ = QFileDialog.getSaveFileName(
        parent,
        QCoreApplication.translate("CalibrationTab", "Export the table"),
        suggested,
        QCoreApplication.translate("CalibrationTab", "CSV (*.csv)"),
    )
    if not name:
        return None
    path = Path(name)
    return path if path.suffix.lower() == ".csv" else path.with_name(path.name + ".csv")


def ask_picture(parent: QWidget, suggested: str) -> Path | None:
    name, chosen = QFileDialog.getSaveFileName(
        parent,
        QCoreApplication.translate("CalibrationTab", "Save picture"),
        suggested,
        QCoreApplication.translate("CalibrationTab", "PNG image (*.png);;SVG drawing (*.svg)"),
    )
    if not name:
        return None
    path = Path(name)
    if path.suffix.lower() not in (".png", ".svg"):
        path = path.with_name(path.name + (".svg" if "svg" in chosen.lower() else ".png"))
    return path


def warn(parent: QWidget, title: str, text: str) -> None:
    """A warning that does not block: the display and a plan going on keep running."""
    box = QMessageBox(QMessageBox.Icon.Warning, title, text, QMessageBox.StandardButton.Ok, parent)
    box.setObjectName("calibration_warning")
    box.open()


class Pages(QWidget):
    """Pages of which one is shown, the others hidden and taking no room (a QStackedWidget is as
    tall as its tallest page)."""

    def __init__(self, *pages: QWidget) -> None:
        super().__init__()
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        self.pages = list(pages)
        for page in pages:
            layout.addWidget(page)
        self._current = -1
        self.setCurrentIndex(0)

    def setCurrentIndex(self, index: int) -> None:
        self._current = index
        for i, page in enumerate(self.pages):
            page.setVisible(i == index)

    def currentIndex(self) -> int:
        return self._current
