"""The table of values: a model over the recording, so a million rows cost a few pages of memory.

Rows are recorded samples (the vertical header shows each one's sample index, so a gap shows as
a jump); columns are time and one per channel, in the channel's unit (volts unless the channel
table says otherwise), to the resolution of one ADC code. Cells are fetched a page at a time
from the recording and converted on demand.
"""

from __future__ import annotations

import math
from collections import OrderedDict

import numpy as np
from PySide6.QtCore import QAbstractTableModel, QModelIndex, QPersistentModelIndex, Qt

from gyrosoft.acquisition.recording import RecordingView
from gyrosoft.channels import ChannelSpec
from gyrosoft.ui.language import fill, localized
from gyrosoft.ui.shown import shown_label

PAGE_ROWS = 512
PAGES_KEPT = 16
# Qt's header keeps pixel positions in 32-bit integers: at about 20 px a row, a table of more than
# ~100 million rows would overflow. Longer recordings show their first MAX_ROWS rows (and say so).
MAX_ROWS = 100_000_000
VOLTS_STEP = 1e-6  # for values imported as volts: there is no LSB to size the decimals by

Index = QModelIndex | QPersistentModelIndex
DISPLAY = Qt.ItemDataRole.DisplayRole
TOOLTIP = Qt.ItemDataRole.ToolTipRole
ALIGNMENT = Qt.ItemDataRole.TextAlignmentRole
RIGHT_ALIGNED = int(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)


class SamplesTableModel(QAbstractTableModel):
    def __init__(self, parent=None) -> None:
        super().__init__(parent)
        self._rec: RecordingView | None = None
        self._rows = 0
        self._truncated = False  # the recording has more rows than the table can show
        self._channels = 0
        self._pages: OrderedDict[int, tuple[np.ndarray, np.ndarray, np.ndarray]] = OrderedDict()
        self._time_format = "{:.3f}"
        self._specs: tuple[ChannelSpec, ...] = ()
        self._formats: list[str] = []

    def set_recording(self, rec: RecordingView | None, channels: int = 0) -> None:
        """Show *rec*; without one (or before it begins), empty columns for *channels*."""
        self.beginResetModel()
        self._rec = rec
        self._rows = 0
        self._truncated = False
        self._pages.clear()
        self._channels = rec.channels if rec is not None and rec.info is not None else channels
        if rec is not None and rec.info is not None:
            self._time_format = f"{{:.{_decimals(1.0 / rec.sample_rate_hz)}f}}"
        self._update_formats()
        self.endResetModel()
        self.refresh()

    def set_channels(self, specs: tuple[ChannelSpec, ...]) -> None:
        """Names, units and scales of the channels (the table shows every channel)."""
        self._specs = tuple(specs)
        self._pages.clear()
        self._update_formats()
        if self._channels:
            self.headerDataChanged.emit(Qt.Orientation.Horizontal, 0, self._channels)
            self.dataChanged.emit(self.index(0, 1), self.index(max(0, self._rows - 1), self._channels))

    def spec(self, c: int) -> ChannelSpec:
        return self._specs[c] if c < len(self._specs) else ChannelSpec(f"Channel {c}")

    def _update_formats(self) -> None:
        lsb = self._rec.conversion.lsb_volts if self._rec is not None and self._rec.info is not None else None
        self._formats = [
            f"{{:.{_decimals(self.spec(c).step(lsb) or abs(self.spec(c).scale) * VOLTS_STEP)}f}}"
            for c in range(self._channels)
        ]

    def widest_texts(self) -> list[str]:
        """For each column, the widest text it can show (to size the columns without asking Qt to
        measure a million rows): the header, or a value at the ends of the ADC range."""
        texts = [
            max(self.headerData(0, Qt.Orientation.Horizontal) or "", "-" + self._time_format.format(1e5))
        ]
        rec = self._rec
        for c in range(self._channels):
            header = self.headerData(c + 1, Qt.Orientation.Horizontal) or ""
            sample = "-0.0"
            if rec is not None and rec.info is not None and rec.conversion.max_code is not None:
                ends = rec.conversion.to_volts(np.array([0, rec.conversion.max_code]))
                sample = max((self._formats[c].format(self.spec(c).value(v)) for v in ends), key=len)
            texts.append(max(header, "-" + sample, key=len))
        return texts

    def refresh(self) -> int:
        """Take in rows appended since the last refresh; returns how many arrived."""
        rec = self._rec
        if rec is None or rec.info is None:
            return 0
        if self._channels != rec.channels:
            self.set_recording(rec)
            return self._rows
        total = rec.n_samples
        if (total > MAX_ROWS) != self._truncated:
            self._truncated = total > MAX_ROWS
            self.headerDataChanged.emit(Qt.Orientation.Horizontal, 0, 0)
        n = min(total, MAX_ROWS)
        added = n - self._rows
        if added > 0:
            last_page = (self._rows - 1) // PAGE_ROWS if self._rows else None
            if last_page is not None:
                self._pages.pop(last_page, None)  # it may have been cached while partly filled
            self.beginInsertRows(QModelIndex(), self._rows, n - 1)
            self._rows = n
            self.endInsertRows()
        return max(0, added)

    # --- Qt model interface ----------------------------------------------------------------
    def rowCount(self, parent: Index = QModelIndex()) -> int:
        return 0 if parent.isValid() else self._rows

    def columnCount(self, parent: Index = QModelIndex()) -> int:
        return 0 if parent.isValid() or not self._channels else 1 + self._channels

    def data(self, index: Index, role: int = DISPLAY):
        # Qt asks for a dozen roles per cell per repaint: answer the unused ones first, cheaply.
        if role not in (DISPLAY, TOOLTIP):
            return RIGHT_ALIGNED if role == ALIGNMENT else None
        if not index.isValid():
            return None
        _, times, volts = self._page_of(index.row())
        r = index.row() % PAGE_ROWS
        if index.column() == 0:
            return localized(self._time_format.format(times[r]))
        c = index.column() - 1
        return localized(self._formats[c].format(self.spec(c).value(volts[r, c])))

    def retranslate(self) -> None:
        """The time column's header in the language just chosen (the values' marks too)."""
        self.headerDataChanged.emit(Qt.Orientation.Horizontal, 0, max(0, self.columnCount() - 1))
        if self.rowCount():
            self.dataChanged.emit(self.index(0, 0), self.index(self.rowCount() - 1, self.columnCount() - 1))

    def headerData(self, section: int, orientation: Qt.Orientation, role: int = DISPLAY):
        if role != DISPLAY:
            return None
        if orientation == Qt.Orientation.Horizontal:
            if section == 0:
                if self._truncated:
                    return fill(self.tr("Time, s (first {0} samples)"), f"{MAX_ROWS:,}")
                return self.tr("Time, s")
            return shown_label(self.spec(section - 1))
        if 0 <= section < self._rows:
            index, _, _ = self._page_of(section)
            return str(index[section % PAGE_ROWS])
        return None

    def sample(self, row: int) -> tuple[int, float, np.ndarray]:
        """Sample index, time and volts of a row (for tests and tooltips)."""
        index, times, volts = self._page_of(row)
        r = row % PAGE_ROWS
        return int(index[r]), float(times[r]), volts[r]

    def _page_of(self, row: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        page = row // PAGE_ROWS
        cached = self._pages.get(page)
        if cached is not None:
            self._pages.move_to_end(page)
            return cached
        assert self._rec is not None
        index, codes = self._rec.rows(page * PAGE_ROWS, min((page + 1) * PAGE_ROWS, self._rows))
        cached = (index, index / self._rec.sample_rate_hz, self._rec.conversion.to_volts(codes))
        self._pages[page] = cached
        while len(self._pages) > PAGES_KEPT:
            self._pages.popitem(last=False)
        return cached


def _decimals(step: float) -> int:
    """Decimals that show a quantity changing by *step* (one more than the step's own)."""
    return max(1, min(9, math.ceil(-math.log10(step)) + 1))
