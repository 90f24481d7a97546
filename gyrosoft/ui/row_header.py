"""The table's vertical header: the sample index of each row, sized from one question.

Qt sizes a header from the contents of its first and last hundred sections, asking the model
for each of them several times, and does it again after every append (five times a second while
recording): in the live-display benchmark at 8 channels, 130,000 header queries in 13 s, against
33,000 with this header. Indices only grow, so the last row's label is the widest: its size is
the header's.
"""

from __future__ import annotations

from PySide6.QtCore import QSize, Qt
from PySide6.QtWidgets import QHeaderView


class RowIndexHeader(QHeaderView):
    def __init__(self, parent=None) -> None:
        super().__init__(Qt.Orientation.Vertical, parent)

    def sizeHint(self) -> QSize:
        model = self.model()
        rows = model.rowCount() if model is not None else 0
        widest = self.sectionSizeFromContents(rows - 1).width() if rows else 0
        return QSize(max(widest, self.minimumSectionSize()), self.defaultSectionSize())
