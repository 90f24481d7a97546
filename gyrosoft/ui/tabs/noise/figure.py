"""One plot of the noise tab: its title, what data it shows, its options, and Save as PNG/SVG.

Curves are created once (by key) and updated with ``setData``. Axes keep one unit each (no SI
prefix rescaling, as in the live plot); log axes are pyqtgraph's own, fed only positive values,
so a zero bin or a negative ACF lag never becomes −∞ on screen. The SVG is written from the
plot's data by :func:`figure_svg` (pyqtgraph's SVG exporter breaks on recent Qt), the PNG by
pyqtgraph's image exporter at twice the size shown.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pyqtgraph as pg
import pyqtgraph.exporters as pg_exporters
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QFileDialog, QHBoxLayout, QLabel, QToolButton, QVBoxLayout, QWidget

from gyrosoft.storage.atomic import atomic_output
from gyrosoft.storage.svg_figure import Axis, Curve, Panel, figure_svg
from gyrosoft.ui.language import fill, localized, write_failure_text
from gyrosoft.ui.plots import LocalizedAxis
from gyrosoft.ui.text_scale import scaled_px

SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def decade_text(value: float) -> str:
    """A log axis's label: plain from 0.001 to 10000, a power of ten beyond."""
    k = round(np.log10(value))
    if abs(np.log10(value) - k) > 1e-6:
        return f"{value:.2g}"
    return f"{value:g}" if -3 <= k <= 4 else "10" + str(k).translate(SUPERSCRIPT)


class Axis10(LocalizedAxis):
    """An axis whose log mode labels the decades only (pyqtgraph's labels every minor tick,
    which overlap); with less than a decade in view, every tick it draws."""

    def tickStrings(self, values, scale, spacing):
        if not self.logMode:
            return super().tickStrings(values, scale, spacing)
        lo, hi = self.range
        whole = hi - lo >= 1.0
        return ["" if whole and abs(v - round(v)) > 1e-6 else localized(decade_text(10.0**v)) for v in values]


class ExportPlace:
    """Where the tab's pictures and tables go: the folder last chosen, and the file dialog."""

    def __init__(self, folder: Path | None = None) -> None:
        self.folder = folder or Path.home()

    def ask(self, parent: QWidget, title: str, name: str, filters: str) -> tuple[Path, str] | None:
        folder = self.folder if self.folder.is_dir() else Path.home()
        chosen, selected = QFileDialog.getSaveFileName(parent, title, str(folder / name), filters)
        if not chosen:
            return None
        self.folder = Path(chosen).parent
        return Path(chosen), selected


class PlotPanel(QWidget):
    """A titled pyqtgraph plot with a caption (the data it used), options and a Save button."""

    def __init__(
        self,
        name: str,
        title: str,
        x_label: str,
        y_label: str,
        place: ExportPlace,
        log_x: bool = False,
        log_y: bool = False,
        legend_at: str = "top right",
        parent: QWidget | None = None,
    ) -> None:
        """*legend_at*: "top right" or "bottom left", where the curves leave room for it."""
        super().__init__(parent)
        self.setObjectName(f"plot_{name}")
        self.name = name
        self.place = place
        self.log_x, self.log_y = log_x, log_y
        self.title = QLabel(f"<b>{title}</b>", wordWrap=True)  # wraps on a small screen, never elided
        self.options = QHBoxLayout()
        self.options.setSpacing(6)
        self.save_button = QToolButton(objectName=f"save_{name}", text=self.tr("Save…"))
        self.save_button.setToolTip(self.tr("Save the picture as PNG or SVG"))
        self.save_button.clicked.connect(self.save_dialog)
        header = QHBoxLayout()
        header.setContentsMargins(0, 0, 0, 0)
        header.addWidget(self.title, 1)
        header.addWidget(self.save_button)
        options_row = QHBoxLayout()
        options_row.addLayout(self.options)
        options_row.addStretch(1)
        self.caption = QLabel(objectName=f"caption_{name}", wordWrap=True)
        self.caption.setStyleSheet("color: #555;")
        self.widget = pg.PlotWidget(
            background="w", axisItems={"left": Axis10("left"), "bottom": Axis10("bottom")}
        )
        self.item = self.widget.getPlotItem()
        self.item.setLogMode(log_x, log_y)
        self.item.showGrid(x=True, y=True, alpha=0.2)
        self.set_axis_label("bottom", x_label)
        self.set_axis_label("left", y_label)
        for side in ("left", "bottom"):
            axis = self.item.getAxis(side)
            axis.enableAutoSIPrefix(False)
            axis.setTextPen("#333333")
            axis.setPen("#888888")
        self.item.getAxis("left").setWidth(scaled_px(72))
        offset = (6, -6) if legend_at == "bottom left" else (-6, 6)
        self.legend = self.item.addLegend(offset=offset, labelTextSize="8pt", labelTextColor="#333333")
        self.legend.setBrush(pg.mkBrush(255, 255, 255, 210))
        self.curves: dict[str, pg.PlotDataItem] = {}
        self._names: dict[str, str] = {}
        self._unlisted: set[str] = set()
        self._listed: dict[str, str] = {}  # the legend's entries: key → name
        layout = QVBoxLayout(self)
        layout.setContentsMargins(4, 4, 4, 4)
        layout.setSpacing(2)
        layout.addLayout(header)
        layout.addLayout(options_row)
        layout.addWidget(self.caption)
        layout.addWidget(self.widget, 1)

    def set_axis_label(self, side: str, text: str) -> None:
        self.item.setLabel(side, text, color="#333333")

    # --- curves --------------------------------------------------------------------------------
    def add_curve(
        self,
        key: str,
        name: str,
        colour: str,
        width: float = 1.5,
        dash: bool = False,
        symbol: str | None = None,
        legend: bool = True,
    ) -> pg.PlotDataItem:
        style = Qt.PenStyle.DashLine if dash else Qt.PenStyle.SolidLine
        item = pg.PlotDataItem(pen=pg.mkPen(colour, width=width, style=style))
        if symbol:
            item.setSymbol(symbol)
            item.setSymbolSize(5)
            item.setSymbolBrush(pg.mkBrush(colour))
            item.setSymbolPen(None)
        item.setVisible(False)
        self.item.addItem(item)
        self.curves[key] = item
        self._names[key] = name
        if not legend:
            self._unlisted.add(key)
        return item

    def set_curve(self, key: str, x, y, name: str | None = None) -> None:
        """Show curve *key* with (x, y), or hide it (x None or empty). On a log axis values that
        are not positive are left out (the line breaks there)."""
        item = self.curves[key]
        if name is not None:
            self._names[key] = name
        if x is None or y is None or len(x) == 0:
            item.setData([], [])
            self._show(key, False)
            return
        x = np.asarray(x, dtype=np.float64)
        y = np.asarray(y, dtype=np.float64)
        bad = ~(np.isfinite(x) & np.isfinite(y))
        if self.log_x:
            bad |= x <= 0
        if self.log_y:
            bad |= y <= 0
        if bad.any():
            x, y = x.copy(), y.copy()
            y[bad] = np.nan
            x[bad] = np.nan if self.log_x else x[bad]
        item.setData(x, y, connect="finite" if bad.any() else "all")
        self._show(key, not bad.all())

    def set_steps(self, key: str, edges, heights, brush: str) -> None:
        """Curve *key* as a histogram: *heights* between consecutive *edges*, filled."""
        item = self.curves[key]
        if edges is None or len(heights) == 0:
            item.setData([], [])
            self._show(key, False)
            return
        colour = pg.mkColor(brush)
        colour.setAlpha(70)
        item.setData(np.asarray(edges), np.asarray(heights), stepMode="center", fillLevel=0, brush=colour)
        self._show(key, True)

    def _show(self, key: str, shown: bool) -> None:
        """Show or hide the curve and its legend entry (the legend is laid out again only when
        an entry comes, goes or is renamed: that costs more than the curve itself)."""
        item = self.curves[key]
        item.setVisible(shown)
        wanted = self._names[key] if shown and key not in self._unlisted else None
        if self._listed.get(key) == wanted:
            return
        if key in self._listed:
            self.legend.removeItem(item)
            del self._listed[key]
        if wanted is not None:
            self.legend.addItem(item, wanted)
            self._listed[key] = wanted

    def shown_curves(self) -> list[str]:
        return [k for k, c in self.curves.items() if c.isVisible()]

    def clear(self) -> None:
        for key in self.curves:
            self.set_curve(key, None, None)
        self.caption.setText("")

    def fit_view(self) -> None:
        self.item.enableAutoRange()

    # --- saving --------------------------------------------------------------------------------
    def save_dialog(self) -> None:
        answer = self.place.ask(
            self,
            self.tr("Save picture"),
            f"gyrosoft-{self.name}.png",
            self.tr("PNG image (*.png);;SVG drawing (*.svg)"),
        )
        if answer is None:
            return
        path, selected = answer
        if path.suffix.lower() not in (".png", ".svg"):
            path = path.with_name(path.name + (".svg" if "svg" in selected.lower() else ".png"))
        try:
            self.save(path)
        except OSError as exc:
            self.caption.setText(
                write_failure_text(exc, fill(self.tr("Could not save {0}: {1}"), path, exc.strerror or exc))
            )

    def save(self, path: Path) -> None:
        """The plot as PNG (twice the size shown) or SVG, chosen by the extension."""
        path = Path(path)
        with atomic_output(path) as tmp:
            if path.suffix.lower() == ".svg":
                size = self.widget.size()
                title = self.title.text().replace("<b>", "").replace("</b>", "")
                Path(tmp).write_text(
                    figure_svg(size.width(), size.height(), self.figure(), title), encoding="utf-8"
                )
            else:
                exporter = pg_exporters.ImageExporter(self.item)
                exporter.parameters()["width"] = max(800, 2 * int(self.widget.width()))
                exporter.export(str(tmp))

    def figure(self) -> list[Panel]:
        """What the plot shows, as data for :func:`figure_svg` (log axes in decades)."""
        vb = self.item.getViewBox()
        area = self.widget.mapFromScene(vb.sceneBoundingRect()).boundingRect()
        (x0, x1), (y0, y1) = vb.viewRange()
        curves = []
        for item in self.curves.values():
            if not item.isVisible():
                continue
            x, y = item.getData()
            if x is not None and len(x) == len(y) + 1:  # a histogram's edges: draw its steps
                x, y = np.repeat(x, 2)[1:-1], np.repeat(y, 2)
            if x is not None and len(x):
                curves.append(Curve(np.asarray(x), np.asarray(y), item.opts["pen"].color().name()))
        return [
            Panel(
                area.left(),
                area.top(),
                area.width(),
                area.height(),
                _axis(self.item.getAxis("bottom"), x0, x1, area.width()),
                _axis(self.item.getAxis("left"), y0, y1, area.height()),
                curves,
            )
        ]


def _axis(axis: pg.AxisItem, lo: float, hi: float, length_px: float) -> Axis:
    levels = axis.tickValues(lo, hi, length_px)
    ticks: list[tuple[float, str]] = []
    if levels:
        spacing, values = levels[0]
        values = [v for v in values if lo <= v <= hi]
        ticks = list(zip(values, axis.tickStrings(values, axis.scale, spacing), strict=True))
    return Axis(lo, hi, ticks, axis.labelText)
