"""The live plot: one pyqtgraph plot per channel, drawn from the display ring on a timer.

Each redraw reads only the span in view, reduced to a min/max envelope of about two points per
pixel column (:mod:`gyrosoft.analysis.envelope`), so an hour of data draws as fast as a second
of it. Curves are created once and updated with ``setData``. Gaps are drawn as breaks.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import Signal

from gyrosoft.acquisition.adc import Conversion
from gyrosoft.acquisition.ring import RingBuffer
from gyrosoft.storage.svg_figure import Axis, Curve, Panel

LEFT_AXIS_PX = 72
BOTTOM_AXIS_PX = 26
PALETTE = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2")


@dataclass(frozen=True)
class AxesConfig:
    """How the axes are scaled. X: all data held, follow the latest seconds, or a fixed span."""

    x_mode: str = "all"  # "all" | "follow" | "fixed"
    x_window_s: float = 10.0
    x_min: float = 0.0
    x_max: float = 10.0
    y_auto: bool = True
    y_min: float = -5.0
    y_max: float = 5.0

    def to_dict(self) -> dict[str, object]:
        return dict(vars(self))

    @classmethod
    def from_dict(cls, data: dict[str, object]) -> AxesConfig:
        """Stored values, ignoring any that are missing or of the wrong type."""
        base = cls()
        values = {}
        for name, default in vars(base).items():
            value = data.get(name, default)
            if isinstance(default, bool) and isinstance(value, bool):
                values[name] = value
            elif (
                isinstance(default, float) and isinstance(value, (int, float)) and not isinstance(value, bool)
            ):
                if math.isfinite(value):
                    values[name] = float(value)
            elif isinstance(default, str) and value in ("all", "follow", "fixed"):
                values[name] = value
        config = replace(base, **values)
        return config if config.x_max > config.x_min and config.y_max > config.y_min else base


class LivePlots(pg.GraphicsLayoutWidget):
    """Stacked plots with a shared time axis."""

    #: The user panned or zoomed the time axis by hand (so following the latest data stopped).
    x_moved_by_user = Signal()

    def __init__(self, parent=None) -> None:
        super().__init__(parent)
        self.setBackground("w")
        self.plots: list[pg.PlotItem] = []
        self.curves: list[pg.PlotDataItem] = []
        self.axes = AxesConfig()
        self._ring: RingBuffer | None = None
        self._rate = 1.0
        self._conversion: Conversion | None = None
        self._drawn_key: tuple | None = None
        self._applying_range = False

    # --- layout ------------------------------------------------------------------------------
    def set_source(
        self, ring: RingBuffer | None, rate: float, conversion: Conversion | None, channels: int
    ) -> None:
        """Show *ring* (or nothing yet); rebuilds the plots when the channel count changes."""
        self._ring, self._rate, self._conversion = ring, rate, conversion
        self._drawn_key = None
        for curve in self.curves:
            curve.setData([], [])
        if len(self.plots) != channels:
            self._build(channels)
        self.redraw()

    def _build(self, channels: int) -> None:
        self.clear()
        self.plots, self.curves = [], []
        for c in range(channels):
            plot = self.addPlot(row=c, col=0)
            plot.showGrid(x=True, y=True, alpha=0.25)
            plot.setLabel("left", self.tr("Channel {0}").format(c), units="V")
            plot.getAxis("left").setWidth(LEFT_AXIS_PX)  # equal widths keep the linked time axes aligned
            # A fixed height: else a tick label that grows relayouts the plot, which paints it twice.
            plot.getAxis("bottom").setHeight(BOTTOM_AXIS_PX)
            plot.setMenuEnabled(True)
            if self.plots:
                plot.setXLink(self.plots[0])
            # Clipping to the view and downsampling are done before setData (see redraw), so
            # pyqtgraph's own would only repeat the work on every range change.
            curve = plot.plot(pen=pg.mkPen(PALETTE[c % len(PALETTE)], width=1))
            plot.getViewBox().sigRangeChangedManually.connect(self._on_manual_range)
            plot.getViewBox().sigXRangeChanged.connect(self._on_x_range_changed)
            self.plots.append(plot)
            self.curves.append(curve)
        if self.plots:
            self.plots[-1].setLabel("bottom", self.tr("Time"), units="s")
            self.plots[-1].getAxis("bottom").setHeight(BOTTOM_AXIS_PX + 16)  # room for its label
        self.apply_axes(self.axes)

    # --- axes ----------------------------------------------------------------------------------
    def apply_axes(self, axes: AxesConfig) -> None:
        self.axes = axes
        for plot in self.plots:
            # Both ranges are set by redraw() itself: pyqtgraph's auto-range would recompute them
            # in the next paint and paint everything a second time.
            plot.getViewBox().enableAutoRange(x=False, y=False)
            if not axes.y_auto:
                plot.setYRange(axes.y_min, axes.y_max, padding=0)
        if axes.x_mode == "fixed" and self.plots:
            self._set_x(axes.x_min, axes.x_max)
        self._drawn_key = None
        self.redraw()

    def _on_manual_range(self, mask) -> None:
        if mask[0] is False:  # only the Y axis was moved: nothing to do with following
            return
        if self.axes.x_mode != "fixed":
            x0, x1 = self.plots[0].getViewBox().viewRange()[0]
            self.axes = replace(self.axes, x_mode="fixed", x_min=x0, x_max=x1)
            self.x_moved_by_user.emit()

    def _on_x_range_changed(self, *_args) -> None:
        if not self._applying_range and self.axes.x_mode == "fixed":
            x0, x1 = self.plots[0].getViewBox().viewRange()[0]
            self.axes = replace(self.axes, x_min=x0, x_max=x1)
            self.redraw()

    def _set_x(self, x0: float, x1: float) -> None:
        self._applying_range = True
        try:
            self.plots[0].setXRange(x0, x1, padding=0)
        finally:
            self._applying_range = False

    # --- drawing -------------------------------------------------------------------------------
    def redraw(self) -> bool:
        """Draw what is in view; False if nothing had changed since the last draw."""
        ring, conv = self._ring, self._conversion
        if ring is None or conv is None or not self.plots:
            return False
        start, end = ring.span()
        rate = self._rate
        a = self.axes
        if a.x_mode == "all":
            x0, x1 = start / rate, max(end, start + 1) / rate
        elif a.x_mode == "follow":
            x1 = max(end / rate, a.x_window_s)
            x0 = x1 - a.x_window_s
        else:
            x0, x1 = a.x_min, a.x_max
        width = max(100, int(self.plots[0].getViewBox().width()))
        key = (start, end, x0, x1, width)
        if key == self._drawn_key:
            return False
        self._drawn_key = key
        if a.x_mode != "fixed":
            self._set_x(x0, x1)
        i0, i1 = math.floor(x0 * rate) - 1, math.ceil(x1 * rate) + 1
        runs = ring.envelope(i0, i1, width)
        if not runs:
            for curve in self.curves:
                curve.setData([], [])
            return True
        if len(runs) == 1:
            index, codes = runs[0].index, runs[0].codes
            volts = conv.to_volts(codes)
        else:  # a NaN between runs breaks the line at each gap
            index = np.concatenate([np.append(r.index, np.nan) for r in runs])
            volts = np.concatenate(
                [np.vstack([conv.to_volts(r.codes), np.full((1, r.codes.shape[1]), np.nan)]) for r in runs]
            )
        t = index / rate
        gaps = len(runs) > 1
        for c, curve in enumerate(self.curves):
            curve.setData(t, volts[:, c], connect="finite" if gaps else "all", skipFiniteCheck=not gaps)
        if a.y_auto:
            self._fit_y(volts)
        return True

    def _fit_y(self, volts: np.ndarray) -> None:
        """Each plot's value axis to its data in view, with a margin (what auto-range would do)."""
        lo, hi = np.nanmin(volts, axis=0), np.nanmax(volts, axis=0)
        for plot, a, b in zip(self.plots, lo.tolist(), hi.tolist(), strict=True):
            if not (math.isfinite(a) and math.isfinite(b)):
                continue
            span = b - a if b > a else max(abs(a), 1e-6) * 1e-3
            plot.setYRange(a - 0.05 * span, b + 0.05 * span, padding=0)

    def figure(self) -> list[Panel]:
        """What the plots show, as data for :func:`figure_svg`: geometry, axes, curves."""
        panels = []
        for plot, curve, colour in zip(self.plots, self.curves, PALETTE, strict=False):
            vb = plot.getViewBox()
            area = self.mapFromScene(vb.sceneBoundingRect()).boundingRect()
            (x0, x1), (y0, y1) = vb.viewRange()
            x, y = curve.getData()
            panels.append(
                Panel(
                    area.left(),
                    area.top(),
                    area.width(),
                    area.height(),
                    _axis(plot.getAxis("bottom"), x0, x1, area.width()),
                    _axis(plot.getAxis("left"), y0, y1, area.height()),
                    [] if x is None else [Curve(x, y, colour)],
                )
            )
        return panels

    def points_drawn(self) -> int:
        """How many points the first curve holds now (for tests and benchmarks)."""
        if not self.curves:
            return 0
        x, _ = self.curves[0].getData()
        return 0 if x is None else len(x)


def _axis(axis: pg.AxisItem, lo: float, hi: float, length_px: float) -> Axis:
    """An axis's major ticks and label as pyqtgraph draws them (SI prefixes included)."""
    levels = axis.tickValues(lo, hi, length_px)
    ticks: list[tuple[float, str]] = []
    if levels:
        spacing, values = levels[0]
        values = [v for v in values if lo <= v <= hi]
        strings = axis.tickStrings(values, axis.autoSIPrefixScale * axis.scale, spacing)
        ticks = list(zip(values, strings, strict=True))
    label = ""
    if axis.isVisible() and axis.labelText:
        units = f" ({axis.labelUnitPrefix}{axis.labelUnits})" if axis.labelUnits else ""
        label = axis.labelText + units
    return Axis(lo, hi, ticks, label if axis.label.isVisible() else "")
