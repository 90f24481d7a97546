"""The tab's plots: pyqtgraph panels with fixed units (no SI prefixes), items created once and
updated with setData, and saved as PNG (pyqtgraph's exporter) or SVG (written from their data by
:mod:`gyrosoft.storage.svg_figure`, as the live plots are)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pyqtgraph as pg
import pyqtgraph.exporters as pg_exporters
from PySide6.QtCore import Qt

from gyrosoft.storage.atomic import atomic_output
from gyrosoft.storage.svg_figure import Axis, Curve, Panel, figure_svg
from gyrosoft.ui.text_scale import scaled_px

LEFT_AXIS_PX = 64
BOTTOM_AXIS_PX = 44


@dataclass
class _Item:
    item: pg.PlotDataItem
    colour: str
    line: bool
    markers: bool


class Figure(pg.GraphicsLayoutWidget):
    """Panels side by side (or stacked) whose curves and points can be written as SVG."""

    def __init__(self, parent=None) -> None:
        super().__init__(parent)
        self.setBackground("w")
        self.ci.setContentsMargins(4, 4, 10, 4)
        self.panels: list[pg.PlotItem] = []
        self._items: dict[int, list[_Item]] = {}
        self._x_labels: dict[int, str] = {}
        self._y_labels: dict[int, str] = {}

    def add_panel(self, row: int, col: int, title: str, x_label: str, y_label: str) -> pg.PlotItem:
        plot = self.addPlot(row=row, col=col, title=title)
        plot.showGrid(x=True, y=True, alpha=0.25)
        plot.hideButtons()
        for side, text, size in (("bottom", x_label, BOTTOM_AXIS_PX), ("left", y_label, LEFT_AXIS_PX)):
            axis = plot.getAxis(side)
            axis.enableAutoSIPrefix(False)  # fixed units: a residual axis never turns from mV to µV
            axis.setLabel(text)
            if side == "left":
                axis.setWidth(scaled_px(size))
            else:
                axis.setHeight(scaled_px(size))
        number = len(self.panels)
        self.panels.append(plot)
        self._items[number] = []
        self._x_labels[number], self._y_labels[number] = x_label, y_label
        return plot

    def add_curve(
        self,
        panel: int,
        colour: str,
        line: bool = True,
        markers: bool = False,
        dashed: bool = False,
        size: float = 7,
    ) -> pg.PlotDataItem:
        style = Qt.PenStyle.DashLine if dashed else Qt.PenStyle.SolidLine
        pen = pg.mkPen(colour, width=1.5, style=style) if line else None
        kwargs = (
            {"symbol": "o", "symbolSize": size, "symbolBrush": colour, "symbolPen": None} if markers else {}
        )
        item = self.panels[panel].plot([], [], pen=pen, **kwargs)
        self._items[panel].append(_Item(item, colour, line, markers))
        return item

    def figure(self) -> list[Panel]:
        """What the panels show, as data for :func:`figure_svg`."""
        out = []
        for number, plot in enumerate(self.panels):
            vb = plot.getViewBox()
            area = self.mapFromScene(vb.sceneBoundingRect()).boundingRect()
            (x0, x1), (y0, y1) = vb.viewRange()
            curves = []
            for entry in self._items[number]:
                x, y = entry.item.getData()
                if x is not None and len(x):
                    curves.append(
                        Curve(np.asarray(x), np.asarray(y), entry.colour, entry.line, entry.markers)
                    )
            out.append(
                Panel(
                    area.left(),
                    area.top(),
                    area.width(),
                    area.height(),
                    _axis(plot.getAxis("bottom"), x0, x1, area.width(), self._x_labels[number]),
                    _axis(plot.getAxis("left"), y0, y1, area.height(), self._y_labels[number]),
                    curves,
                )
            )
        return out

    def save(self, path: Path, title: str = "") -> None:
        """PNG (twice the size shown) or SVG, by the extension; written whole or not at all."""
        path = Path(path)
        with atomic_output(path) as tmp:
            if path.suffix.lower() == ".svg":
                size = self.size()
                Path(tmp).write_text(
                    figure_svg(size.width(), size.height(), self.figure(), title), encoding="utf-8"
                )
            else:
                exporter = pg_exporters.ImageExporter(self.ci)
                exporter.parameters()["width"] = max(800, 2 * int(self.width()))
                exporter.export(str(tmp))


def _axis(axis: pg.AxisItem, lo: float, hi: float, length_px: float, label: str) -> Axis:
    levels = axis.tickValues(lo, hi, length_px)
    ticks: list[tuple[float, str]] = []
    if levels:
        spacing, values = levels[0]
        values = [v for v in values if lo <= v <= hi]
        ticks = list(zip(values, axis.tickStrings(values, 1.0, spacing), strict=True))
    return Axis(lo, hi, ticks, label)
