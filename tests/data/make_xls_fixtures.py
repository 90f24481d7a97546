"""Writes the .xls fixtures beside this file (run once; the files are committed).

xlrd, which Gyrosoft reads .xls with, cannot write, so the fixtures are made with xlwt (a pure-Python
BIFF8 writer, not a dependency of Gyrosoft), installed aside for the purpose:

    pip install --target /tmp/xlwt_pkg xlwt==1.3.0
    PYTHONPATH=/tmp/xlwt_pkg python tests/data/make_xls_fixtures.py

The values are those tests/test_importing.py expects (the manual's example, and formulas it repeats).
"""

from __future__ import annotations

from pathlib import Path

import xlwt

HERE = Path(__file__).parent
MANUAL = [-1.289, -1.289, -1.292, -1.292, -1.289, -1.292, -1.287, -1.287, -1.284, -1.294, -1.292, -1.294]
MANUAL += [-1.292, -1.287, -1.277]
BLOCK_COLUMNS = 255  # an .xls row holds 256 cells: the label, then 255 values


def channel_value(channel: int, i: int) -> float:
    return round(-1.289 + 0.001 * ((i * 7) % 23), 3) if channel == 0 else round(0.5 - 0.001 * (i % 17), 3)


def old_table(sheet, top: int, indices: list[int], channels: list[list], label_offset: int = 0) -> int:
    """Title, indices and channel rows from row *top* (0-based); returns the row after them."""
    sheet.write(top, 0, "Таблица")
    for c, i in enumerate(indices, start=1):
        sheet.write(top + 1, c, i)
    for ch, values in enumerate(channels):
        sheet.write(top + 2 + ch, 0, f"Канал {ch + label_offset}")
        for c, v in enumerate(values, start=1):
            sheet.write(top + 2 + ch, c, v)
    return top + 2 + len(channels)


def main() -> None:
    book = xlwt.Workbook(encoding="utf-8")
    old_table(book.add_sheet("Лист1"), 0, list(range(15)), [MANUAL])
    book.save(str(HERE / "old_manual.xls"))

    book = xlwt.Workbook(encoding="utf-8")
    sheet = book.add_sheet("Лист1")
    row, samples = 0, 600
    for first in range(0, samples, BLOCK_COLUMNS):
        indices = list(range(first, min(first + BLOCK_COLUMNS, samples)))
        row = old_table(sheet, row, indices, [[channel_value(ch, i) for i in indices] for ch in (0, 1)]) + 1
    book.save(str(HERE / "old_blocks.xls"))

    book = xlwt.Workbook(encoding="utf-8")
    text_cells = [[f"{v:.3f}".replace(".", ",") for v in MANUAL]]  # numbers stored as text, Russian style
    old_table(book.add_sheet("Лист1"), 0, list(range(15)), text_cells)
    book.save(str(HERE / "old_text_cells.xls"))

    book = xlwt.Workbook(encoding="utf-8")
    sheet = book.add_sheet("Лист1", cell_overwrite_ok=True)
    old_table(sheet, 0, list(range(15)), [MANUAL])
    sheet.write(2, 4, "abc")  # E3: text in a number cell
    book.save(str(HERE / "old_bad_cell.xls"))


if __name__ == "__main__":
    main()
