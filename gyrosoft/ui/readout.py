"""The readout: the cursors' times and values, and statistics of the span between them.

For each channel, in its unit and in ADC codes: n, the mean (the number this lab is about, so
it is drawn large), the standard deviation, min, max and peak-to-peak, and what one code is
worth. The span is the one between the two cursors, or, with the cursors off, the span in view.
While recording the statistics follow the data; they are exact (integer sums of codes), and
cost the same after an hour as after a minute (:mod:`gyrosoft.analysis.levels`).
"""

from __future__ import annotations

import math

import numpy as np
from PySide6.QtCore import Qt
from PySide6.QtGui import QFont
from PySide6.QtWidgets import (
    QAbstractItemView,
    QHeaderView,
    QLabel,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from gyrosoft.acquisition.adc import Scale
from gyrosoft.analysis.levels import CodeStats
from gyrosoft.channels import ChannelSpec
from gyrosoft.ui.language import fill, localized
from gyrosoft.ui.shown import shown_label

COLUMNS = ("channel", "mean", "std", "min", "max", "p2p", "n", "t1", "t2", "code", "mean_c", "std_c", "p2p_c")


def decimals_for(step: float | None) -> int:
    """Decimals that show a quantity changing by *step* (one more than the step's own)."""
    if step is None or not math.isfinite(step) or step <= 0:
        return 6
    return max(0, min(9, math.ceil(-math.log10(step)) + 1))


def format_value(value: float, step: float | None) -> str:
    if value is None or not math.isfinite(value):
        return "—"
    return localized(f"{value:.{decimals_for(step)}f}")


class Readout(QWidget):
    """Cursor values and span statistics, a row per channel."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("readout")
        self.span_label = QLabel(objectName="readout_span")
        self.span_label.setWordWrap(True)
        self.table = QTableWidget(0, len(COLUMNS), objectName="readout_table")
        self.table.setHorizontalHeaderLabels(
            [
                self.tr("Channel"),
                self.tr("Mean"),
                self.tr("Std dev"),
                self.tr("Min"),
                self.tr("Max"),
                self.tr("Peak-to-peak"),
                self.tr("n"),
                self.tr("At T1"),
                self.tr("At T2"),
                self.tr("1 code"),
                self.tr("Mean, codes"),
                self.tr("Std dev, codes"),
                self.tr("P-p, codes"),
            ]
        )
        self.table.verticalHeader().hide()
        self.table.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        self.table.setSelectionMode(QAbstractItemView.SelectionMode.ContiguousSelection)
        self.table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
        self.table.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAsNeeded)
        self.big = QFont(self.font())
        self.big.setPointSizeF(self.font().pointSizeF() * 1.3)
        self.big.setBold(True)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(4, 2, 4, 2)
        layout.addWidget(self.span_label)
        layout.addWidget(self.table)
        self.stats: CodeStats | None = None
        self._rows_sized = 0
        self.values: dict[str, list[float]] = {}

    def show_stats(
        self,
        specs: tuple[ChannelSpec, ...],
        conversion: Scale | None,
        stats: CodeStats | None,
        span_s: tuple[float, float] | None,
        cursors: bool,
        at_cursors: tuple[np.ndarray | None, np.ndarray | None] = (None, None),
    ) -> None:
        """Fill the table: *stats* in codes (or volts, for a recording held as volts)."""
        self.stats = stats
        lsb = conversion.lsb_volts if conversion is not None else None
        if span_s is None:
            self.span_label.setText(self.tr("No data yet."))
        else:
            t0, t1 = span_s
            what = self.tr("Between the cursors") if cursors else self.tr("In view")
            count = localized(f"{stats.n:,}") if stats is not None else "0"
            self.span_label.setText(
                fill(
                    self.tr("{0}: T1 = {1:.4f} s, T2 = {2:.4f} s, ΔT = {3:.4f} s, {4} samples"),
                    what,
                    t0,
                    t1,
                    t1 - t0,
                    count,
                )
            )
        count = len(stats.mean) if stats is not None else len(specs)
        rows = [c for c, s in enumerate(specs[:count]) if s.shown]
        self.table.setRowCount(len(rows))
        self.values = {name: [] for name in COLUMNS}
        for r, c in enumerate(rows):
            spec = specs[c]
            step = spec.step(lsb)
            in_unit = self._converter(spec, conversion)
            cells = {"channel": shown_label(spec)}
            if stats is not None and conversion is not None:
                mean = in_unit(stats.mean[c])
                std = abs(spec.scale) * (stats.std[c] * (lsb if lsb is not None else 1.0))
                lo, hi = in_unit(stats.min[c]), in_unit(stats.max[c])
                if spec.scale < 0:
                    lo, hi = hi, lo
                codes = lsb is not None
                cells["mean"] = format_value(mean, step / 10 if step else None)
                cells["std"] = format_value(std, step / 10 if step else None)
                cells["min"] = format_value(lo, step)
                cells["max"] = format_value(hi, step)
                p2p = hi - lo
                cells["p2p"] = format_value(p2p, step)
                if codes:
                    cells["mean_c"] = localized(f"{stats.mean[c]:.2f}")
                    cells["std_c"] = localized(f"{stats.std[c]:.2f}")
                    cells["p2p_c"] = f"{stats.max[c] - stats.min[c]:.0f}"
                cells["n"] = localized(f"{stats.n:,}")
                self.values["mean"].append(mean)
                self.values["std"].append(std)
                self.values["min"].append(lo)
                self.values["max"].append(hi)
                self.values["p2p"].append(p2p)
            for k, name in ((0, "t1"), (1, "t2")):
                sample = at_cursors[k]
                if sample is not None and conversion is not None and cursors:
                    v = in_unit(sample[c])
                    cells[name] = format_value(v, step)
                    self.values[name].append(v)
                else:
                    cells[name] = "—"
            cells["code"] = (
                format_value(step, step / 100) + f" {spec.unit}" if step else self.tr("volts as recorded")
            )
            for col, name in enumerate(COLUMNS):
                item = self.table.item(r, col)
                if item is None:
                    item = QTableWidgetItem()
                    item.setTextAlignment(
                        (Qt.AlignmentFlag.AlignRight if col else Qt.AlignmentFlag.AlignLeft)
                        | Qt.AlignmentFlag.AlignVCenter
                    )
                    if name == "mean":
                        item.setFont(self.big)
                    self.table.setItem(r, col, item)
                text = cells.get(name, "—")
                if item.text() != text:  # an unchanged cell costs nothing to repaint
                    item.setText(text)
        if self.table.rowCount() and self._rows_sized != len(rows):
            self._rows_sized = len(rows)
            self.table.resizeRowsToContents()

    @staticmethod
    def _converter(spec: ChannelSpec, conversion: Scale | None):
        def in_unit(code: float) -> float:
            if conversion is None:
                return math.nan
            volts = float(conversion.to_volts(np.array([code], dtype=np.float64))[0])
            return float(spec.value(volts))

        return in_unit
