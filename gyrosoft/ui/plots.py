"""The live plot: a plot per shown channel on one shared time axis, or all of them overlaid.

Each redraw reads only the span in view, reduced to a min/max envelope of about two points per
pixel column (:mod:`gyrosoft.analysis.envelope`; for long spans from the levels kept as data
arrives, :mod:`gyrosoft.analysis.levels`), so an hour of data draws as fast as a second of it.
Curves, cursors and markers are created once and updated with ``setData``/``setValue``.

Readability rules: the time axis has its ticks on the bottom plot only; every value axis has one
unit, chosen once by the channel table (no SI prefixes that switch V to mV as the signal moves);
an automatic value range never spans fewer than ``MIN_SPAN_CODES`` ADC codes, so quantisation
noise looks like what it is, and it changes only when the data leaves it (or fills too little of
it), so the axis does not shimmer and is not re-laid out on every frame.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass, replace
from typing import Protocol

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QRectF, Qt, Signal
from PySide6.QtGui import QColor, QFont, QFontMetrics, QImage, QPainter

from gyrosoft.acquisition.adc import Scale
from gyrosoft.analysis.envelope import Run
from gyrosoft.channels import PALETTE, ChannelSpec
from gyrosoft.storage.svg_figure import Axis, Curve, Panel
from gyrosoft.ui.language import localized
from gyrosoft.ui.shown import shown_label, shown_name, shown_unit
from gyrosoft.ui.text_scale import scaled_px

# Axis sizes for the default font (scaled with the font in use: :mod:`.text_scale`).
LEFT_AXIS_PX = 64
BOTTOM_AXIS_PX = 40
MIN_SPAN_CODES = 16
VOLTS_STEP = 1e-6  # the smallest automatic span of values held as volts (no ADC codes)
MAX_MARKER_LABELS = 16
# While recording, "all data" shows this much more time than recorded: 2 % of it, at least 0.5 s
# (so that its time axis moves at most twice a second).
ALL_DATA_AHEAD, ALL_DATA_AHEAD_S = 0.02, 0.5
CURSOR_COLOUR = "#444444"
MARKER_COLOURS = {"head": "#2e7d32", "gap": "#c62828", "restart": "#ef6c00", "note": "#455a64"}


class DrawSource(Protocol):
    def envelope(self, i0: int, i1: int, max_bins: int) -> list[Run]: ...

    def drawable_span(self) -> tuple[int, int]: ...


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
    overlay: bool = False  # all shown channels in one plot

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


@dataclass(frozen=True)
class Marker:
    """A labelled vertical line: a head turn, a gap, a restart."""

    time_s: float
    kind: str
    label: str


class LocalizedAxis(pg.AxisItem):
    """An axis whose tick labels use the interface language's decimal mark (0,5 in Ukrainian)."""

    def tickStrings(self, values, scale, spacing):
        return [localized(text) for text in super().tickStrings(values, scale, spacing)]


class ValueAxis(pg.AxisItem):
    """A value axis in one fixed unit: ticks as plain numbers, never rescaled by an SI prefix, and
    never closer than ``TICK_GAP_LINES`` text lines, so that eight plots on a small screen keep
    their labels apart (pyqtgraph's own spacing puts four labels on a 45-pixel axis)."""

    TICK_GAP_LINES = 1.6

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self.enableAutoSIPrefix(False)

    def tickSpacing(self, minVal: float, maxVal: float, size: float):
        span = abs(maxVal - minVal)
        if span == 0 or not math.isfinite(span) or size <= 0:
            return []
        line = max(8.0, float(QFontMetrics(self.style["tickFont"] or self.font()).height()))
        # At least two labels where they fit at all (a label every 1.2 lines still leaves a gap).
        count = max(min(2.0, size / (1.2 * line)), size / (self.TICK_GAP_LINES * line), 1.0)
        raw = span / count
        power = 10.0 ** math.floor(math.log10(raw))
        major = next(m * power for m in (1.0, 2.0, 2.5, 5.0, 10.0) if m * power >= raw * (1 - 1e-9))
        return [(major, 0.0), (major / 5.0, 0.0)]

    def tickStrings(self, values, scale, spacing):
        """As many decimals as the spacing needs (pyqtgraph's own writes 1.025 as "1.02")."""
        places = next(
            (
                p
                for p in range(10)
                if abs(round(spacing * scale, p) - spacing * scale) < 1e-9 * spacing * scale
            ),
            9,
        )
        return [
            localized(
                f"{v * scale:.{places}f}".replace("-", "−") if v * scale < 0 else f"{v * scale:.{places}f}"
            )
            for v in values
        ]


class ViewCurve(pg.PlotCurveItem):
    """A live curve: a plain curve item (no PlotDataItem's layer of data processing), bounded by
    its view. The data drawn are cut to the span in view, and the view clips what lies beyond,
    so its rectangle bounds all that can show; pyqtgraph's own bound (the data's extremes and
    the pixel size) was recomputed for every curve in every paint."""

    #: While set (during :meth:`show_points`): the left edge of what changed, in data units.
    _repaint_from: float | None = None

    def boundingRect(self) -> QRectF:
        view = self.getViewBox()
        return super().boundingRect() if view is None else view.viewRect()

    def show_points(self, x: np.ndarray, y: np.ndarray, gaps: bool) -> None:
        """Set the points drawn; only the part of the view right of the first point that changed
        is repainted, and nothing when none did. While the view stays put (the time axis of "all
        data" moves in steps), a frame changes the last bins only: repainting the whole plot,
        its grid and its labels for them cost most of a frame at 8 channels. A new view
        transform repaints everything anyway."""
        start = _first_change(self.xData, self.yData, x, y)
        if start is None:
            return
        view = self.getViewBox()
        if start > 0 and view is not None:
            margin = 3 * view.viewPixelSize()[0]  # the pen's width and pixel rounding
            self._repaint_from = float(x[start - 1]) - margin
        try:
            self.setData(x, y, connect="finite" if gaps else "all", skipFiniteCheck=not gaps)
        finally:
            self._repaint_from = None

    def prepareGeometryChange(self) -> None:
        # The bounding rectangle is the view's: it changes only with the view, which repaints.
        if self._repaint_from is None:
            super().prepareGeometryChange()

    def update(self, *args) -> None:
        view = self.getViewBox()
        if args or self._repaint_from is None or view is None:
            super().update(*args)
            return
        rect = view.viewRect()
        left = max(rect.left(), self._repaint_from)
        super().update(QRectF(left, rect.top(), max(0.0, rect.right() - left), rect.height()))


def _first_change(old_x, old_y, x: np.ndarray, y: np.ndarray) -> int | None:
    """Index of the first point that differs between the old and new points (NaNs equal), the
    length of the shorter if one extends the other, or None if they are the same."""
    if old_x is None or old_y is None:
        return 0
    n = min(len(old_x), len(x))
    with np.errstate(invalid="ignore"):
        same = ((old_x[:n] == x[:n]) | (np.isnan(old_x[:n]) & np.isnan(x[:n]))) & (
            (old_y[:n] == y[:n]) | (np.isnan(old_y[:n]) & np.isnan(y[:n]))
        )
    differ = np.flatnonzero(~same)
    if differ.size:
        return int(differ[0])
    return None if len(old_x) == len(x) else n


class LivePlots(pg.GraphicsLayoutWidget):
    """Stacked plots with a shared time axis (or one overlaid plot), cursors and markers."""

    #: The user panned or zoomed the time axis by hand (so following the latest data stopped).
    x_moved_by_user = Signal()
    #: A cursor moved (its times in seconds, or None when the cursors are off).
    cursors_moved = Signal(object)

    def __init__(self, parent=None) -> None:
        super().__init__(parent)
        self.setBackground("w")
        self.ci.layout.setSpacing(2)
        self.ci.setContentsMargins(2, 4, 8, 2)
        self.plots: list[pg.PlotItem] = []
        self.curves: list[ViewCurve] = []
        self.labels: list[pg.TextItem] = []
        self.axes = AxesConfig()
        self.specs: tuple[ChannelSpec, ...] = ()
        self._channels = 0
        self._plot_of: list[int] = []  # plot number of each channel's curve (-1: hidden)
        self._source: DrawSource | None = None
        self._rate = 1.0
        self._conversion: Scale | None = None
        self._drawn_key: tuple | None = None
        self._all_x1: float | None = None  # the right end of "all data" while data keep coming
        self._last_end = -1
        self._applying_range = False
        self._y_ranges: dict[int, tuple[float, float]] = {}
        self._cursor_lines: list[tuple] = []  # the top plot's two lines, then a curve per plot
        self._cursor_y: list[tuple | None] = []
        self.cursors: tuple[float, float] | None = None
        self._markers: list[Marker] = []
        self._marker_lines: list[dict[str, pg.PlotCurveItem]] = []
        self._marker_y: list[tuple[float, float] | None] = []
        self._marker_times: list[float] = []
        self._marker_labels: list[pg.TextItem] = []
        self._marker_key: tuple | None = None

    # --- layout ------------------------------------------------------------------------------
    def set_channels(self, specs: tuple[ChannelSpec, ...]) -> None:
        """Names, units, colours, shown or not, and value ranges of the channels."""
        specs = tuple(specs)
        if specs != self.specs:
            self.specs = specs
            self._build(self._channels)

    def set_source(
        self, source: DrawSource | None, rate: float, conversion: Scale | None, channels: int
    ) -> None:
        """Show *source* (or nothing yet); rebuilds the plots when the channel count changes."""
        self._source, self._rate, self._conversion = source, rate, conversion
        self._drawn_key = None
        self._all_x1, self._last_end = None, -1
        self._y_ranges.clear()
        for curve in self.curves:
            curve.setData([], [])
        if channels != self._channels or not self.plots:
            self._build(channels)
        self.set_markers([])
        self.redraw()

    def spec(self, c: int) -> ChannelSpec:
        if c < len(self.specs):
            return self.specs[c]
        return ChannelSpec(f"Channel {c}", colour=PALETTE[c % len(PALETTE)])

    def _build(self, channels: int) -> None:
        self.clear()
        self._channels = channels
        self.plots, self.curves, self.labels = [], [], []
        self._y_ranges.clear()
        self._cursor_lines = []
        self._marker_lines = []
        self._marker_labels = []
        shown = [c for c in range(channels) if self.spec(c).shown] or list(range(min(1, channels)))
        n_plots = 1 if self.axes.overlay else len(shown)
        for p in range(n_plots):
            # Time in seconds always (no switch to ms as one zooms), and no label re-laid out on
            # every frame: pyqtgraph's SI prefixes redo an axis title at each range change.
            bottom = LocalizedAxis("bottom")
            bottom.enableAutoSIPrefix(False)
            plot = self.addPlot(row=p, col=0, axisItems={"left": ValueAxis("left"), "bottom": bottom})
            plot.showGrid(x=True, y=True, alpha=0.25)
            plot.setMenuEnabled(True)
            plot.hideButtons()
            left = plot.getAxis("left")
            left.setWidth(scaled_px(LEFT_AXIS_PX))  # equal widths keep the linked time axes aligned
            left.setStyle(
                tickTextOffset=3, autoExpandTextSpace=False, hideOverlappingLabels=True, maxTextLevel=0
            )
            if p < n_plots - 1:
                plot.hideAxis("bottom")  # one time axis for all: ticks on the bottom plot only
            else:
                plot.getAxis("bottom").setHeight(scaled_px(BOTTOM_AXIS_PX))
                plot.setLabel("bottom", self.tr("Time"), units=shown_unit("s"))
            if self.plots:
                plot.setXLink(self.plots[0])
            plot.getViewBox().sigRangeChangedManually.connect(self._on_manual_range)
            plot.getViewBox().sigXRangeChanged.connect(self._on_x_range_changed)
            label = pg.TextItem(anchor=(0, 0), color="#202020", fill=pg.mkBrush(255, 255, 255, 200))
            font = QFont()
            font.setPointSizeF(max(7.0, font.pointSizeF() - 1))
            label.setFont(font)
            label.setParentItem(plot.getViewBox())  # fixed in the plot's corner, not in data space
            label.setPos(4, 1)
            self.plots.append(plot)
            self.labels.append(label)
        self._plot_of = [-1] * channels
        for c in range(channels):
            spec = self.spec(c)
            if c not in shown:
                self.curves.append(ViewCurve())
                continue
            p = 0 if self.axes.overlay else shown.index(c)
            self._plot_of[c] = p
            # Clipping to the view and downsampling are done before setData (see redraw), so
            # pyqtgraph's own would only repeat the work on every range change.
            curve = ViewCurve(pen=pg.mkPen(spec.colour, width=1))
            self.plots[p].addItem(curve)
            self.curves.append(curve)
        self._label_plots(shown)
        if self.plots:
            self.plots[-1].getAxis("bottom").setHeight(scaled_px(BOTTOM_AXIS_PX))
        self._make_cursors()
        self._make_markers()
        self.apply_axes(self.axes)

    def _label_plots(self, shown: list[int]) -> None:
        """Each plot's channel name and unit, as the interface language writes them (the
        default names and the units; a name the operator typed is shown as typed)."""
        if self.axes.overlay and self.labels:
            units = {shown_unit(self.spec(c).unit) for c in shown}
            text = " · ".join(shown_name(self.spec(c).name) for c in shown)
            self.labels[0].setText(text + (f"  [{units.pop()}]" if len(units) == 1 else ""))
            return
        for label, c in zip(self.labels, shown, strict=False):
            label.setText(shown_label(self.spec(c)))
            label.setColor(QColor(self.spec(c).colour).darker(130))

    def retranslate(self) -> None:
        """The channels' labels and the time axis's unit in the language just chosen."""
        if not self.plots:
            return
        shown = [c for c, p in enumerate(self._plot_of) if p >= 0]
        self._label_plots(shown)
        self.plots[-1].setLabel("bottom", self.tr("Time"), units=shown_unit("s"))

    # --- axes ----------------------------------------------------------------------------------
    def apply_axes(self, axes: AxesConfig) -> None:
        rebuild = axes.overlay != self.axes.overlay
        self.axes = axes
        if rebuild:
            self._build(self._channels)
            return
        for p, plot in enumerate(self.plots):
            # Both ranges are set by redraw() itself: pyqtgraph's auto-range would recompute them
            # in the next paint and paint everything a second time.
            plot.getViewBox().enableAutoRange(x=False, y=False)
            fixed = self._fixed_range(p)
            if fixed is not None:
                plot.setYRange(*fixed, padding=0)
        if axes.x_mode == "fixed" and self.plots:
            self._set_x(axes.x_min, axes.x_max)
        self._y_ranges.clear()
        self._drawn_key = None
        self.redraw()

    def _fixed_range(self, p: int) -> tuple[float, float] | None:
        """The value range plot *p* keeps: its channel's own, or the axes dialog's; None if auto."""
        channels = [c for c, q in enumerate(self._plot_of) if q == p]
        if len(channels) == 1 and not self.spec(channels[0]).y_auto:
            s = self.spec(channels[0])
            return s.y_min, s.y_max
        if not self.axes.y_auto:
            return self.axes.y_min, self.axes.y_max
        return None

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
        if self.plots[0].getViewBox().viewRange()[0] == [x0, x1]:
            return  # pyqtgraph would redo its bookkeeping of every linked view all the same
        self._applying_range = True
        try:
            self.plots[0].setXRange(x0, x1, padding=0)
        finally:
            self._applying_range = False

    def view_span_s(self) -> tuple[float, float] | None:
        """The span of time in view (None before anything is drawn)."""
        if not self.plots:
            return None
        x0, x1 = self.plots[0].getViewBox().viewRange()[0]
        return (max(0.0, x0), x1) if x1 > max(0.0, x0) else None

    # --- drawing -------------------------------------------------------------------------------
    def redraw(self) -> bool:
        """Draw what is in view; False if nothing had changed since the last draw."""
        source, conv = self._source, self._conversion
        if source is None or conv is None or not self.plots:
            return False
        start, end = source.drawable_span()
        rate = self._rate
        a = self.axes
        growing, self._last_end = end > self._last_end >= 0, end
        if a.x_mode == "all":
            x0, x1 = start / rate, max(end, start + 1) / rate
            if growing:
                # Room ahead for the data to come, taken in steps: between them the time axis,
                # and with it every view's transform, stays put, and a frame only sets the
                # curves. Once the data stop, the view fits them exactly again.
                ahead = max((x1 - x0) * ALL_DATA_AHEAD, ALL_DATA_AHEAD_S)
                if self._all_x1 is None or not x1 <= self._all_x1 <= x1 + 2 * ahead:
                    self._all_x1 = x1 + ahead
                x1 = self._all_x1
            else:
                self._all_x1 = None
        elif a.x_mode == "follow":
            x1 = max(end / rate, a.x_window_s)
            x0 = x1 - a.x_window_s
        else:
            x0, x1 = a.x_min, a.x_max
        width = max(100, int(self.plots[0].getViewBox().width()))
        i0, i1 = math.floor(x0 * rate) - 1, math.ceil(x1 * rate) + 1
        # Data beyond the view changes nothing: a fixed view of old data is not redrawn each tick.
        key = (min(max(end, i0), i1), max(min(start, i1), i0), x0, x1, width)
        if key == self._drawn_key:
            return False
        self._drawn_key = key
        if a.x_mode != "fixed":
            self._set_x(x0, x1)
        runs = source.envelope(i0, i1, width)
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
        values = [None] * self._channels
        for c, curve in enumerate(self.curves):
            if self._plot_of[c] < 0:
                continue
            values[c] = np.asarray(self.spec(c).value(volts[:, c]), dtype=np.float64)
            curve.show_points(t, values[c], gaps)
        self._fit_y(values)
        # The views' new transforms now, not in the next paint: done there, they invalidate the
        # scene again and every frame is painted twice.
        for plot in self.plots:
            plot.getViewBox().prepareForPaint()
        self._label_markers()
        self._place_cursor_curves()
        return True

    def _fit_y(self, values: list[np.ndarray | None]) -> None:
        """Each automatic value axis to its data in view, never narrower than a few ADC codes;
        left alone while the data stays inside and fills at least a third of it."""
        lsb = self._conversion.lsb_volts if self._conversion is not None else None
        for p, plot in enumerate(self.plots):
            if self._fixed_range(p) is not None:
                continue
            channels = [c for c, q in enumerate(self._plot_of) if q == p and values[c] is not None]
            if not channels:
                continue
            lo = min(float(np.nanmin(values[c])) for c in channels)
            hi = max(float(np.nanmax(values[c])) for c in channels)
            if not (math.isfinite(lo) and math.isfinite(hi)):
                continue
            step = max(self.spec(c).step(lsb) or abs(self.spec(c).scale) * VOLTS_STEP for c in channels)
            span = max(hi - lo, MIN_SPAN_CODES * step)
            current = self._y_ranges.get(p)
            if current is not None:
                c0, c1 = current
                if c0 <= lo and hi <= c1 and span >= (c1 - c0) / 3:
                    continue
            mid = (lo + hi) / 2
            half = span / 2 * 1.15
            # Room above the data for the channel's label, so that it never hides a curve.
            height = max(1.0, plot.getViewBox().height())
            label = min(0.35, (self.labels[p].boundingRect().height() + 2) / height)
            new = (mid - half, mid + half + 2 * half * label / (1 - label))
            self._y_ranges[p] = new
            plot.setYRange(*new, padding=0)

    # --- cursors ---------------------------------------------------------------------------
    def _make_cursors(self) -> None:
        """Cursor lines exist only while the cursors are on (hidden ones would still be re-laid
        out on every frame). The top plot's two can be dragged; below, each plot draws both as
        one plain curve, which costs far less to follow a moving view."""
        for plot, items in zip(self.plots, self._cursor_lines, strict=False):
            for item in items:
                plot.removeItem(item)
        self._cursor_lines = []
        if self.cursors is None or not self.plots:
            return
        pair = []
        for k in range(2):
            line = pg.InfiniteLine(
                pos=self.cursors[k],
                angle=90,
                movable=True,
                pen=pg.mkPen(CURSOR_COLOUR, width=1, style=Qt.PenStyle.DashLine),
                hoverPen=pg.mkPen("#000000", width=2),
                label="T1" if k == 0 else "T2",
                labelOpts={"position": 0.96, "color": "#333333", "fill": (255, 255, 255, 200)},
            )
            line.sigPositionChanged.connect(lambda ln, k=k: self._on_cursor_dragged(k, ln.value()))
            self.plots[0].addItem(line, ignoreBounds=True)
            pair.append(line)
        self._cursor_lines.append(tuple(pair))
        for plot in self.plots[1:]:
            curve = pg.PlotCurveItem(pen=pg.mkPen(CURSOR_COLOUR, width=1, style=Qt.PenStyle.DashLine))
            plot.addItem(curve, ignoreBounds=True)
            self._cursor_lines.append((curve,))
        self._cursor_y = [None] * len(self.plots)
        self._place_cursor_curves(force=True)

    def _place_cursor_curves(self, force: bool = False) -> None:
        if self.cursors is None:
            return
        for p, items in enumerate(self._cursor_lines[1:], start=1):
            y0, y1 = self.plots[p].getViewBox().viewRange()[1]
            if force or self._cursor_y[p] != (y0, y1, self.cursors):
                self._cursor_y[p] = (y0, y1, self.cursors)
                reach = (y0, y1)  # exactly the view: a dotted pen is stroked along all its length
                items[0].setData(np.repeat(self.cursors, 2), np.tile(reach, 2), connect="pairs")

    def set_cursors(self, times: tuple[float, float] | None) -> None:
        """Show the two cursors at *times* (seconds), or hide them (None)."""
        if times is not None:
            times = (min(times), max(times))
        self.cursors = times
        self._make_cursors()
        self.cursors_moved.emit(times)

    def cursors_in_view(self) -> tuple[float, float]:
        """Cursor times at a third and two thirds of the span in view."""
        span = self.view_span_s() or (0.0, 1.0)
        width = span[1] - span[0]
        return span[0] + width / 3, span[0] + 2 * width / 3

    def _on_cursor_dragged(self, k: int, value: float) -> None:
        if self.cursors is None:
            return
        times = list(self.cursors)
        times[k] = float(value)
        self.cursors = (times[0], times[1])
        self._place_cursor_curves()
        self.cursors_moved.emit((min(times), max(times)))

    # --- markers ---------------------------------------------------------------------------
    def set_markers(self, markers: list[Marker]) -> None:
        """Labelled vertical lines (head turns, gaps, restarts). All of a kind are one curve per
        plot, and only those in view get a label, so a day of head turns costs what a few do."""
        markers = sorted(markers, key=lambda m: m.time_s)
        if markers == self._markers:
            return
        self._markers = markers
        self._make_markers()

    def markers(self) -> list[Marker]:
        return list(self._markers)

    def _make_markers(self) -> None:
        """A curve per kind of marker and plot, made when that kind first shows and then kept:
        removing and adding scene items at every head turn cost more than the frame drawing."""
        kinds = {m.kind for m in self._markers}
        while len(self._marker_lines) < len(self.plots):
            self._marker_lines.append({})
        for plot, curves in zip(self.plots, self._marker_lines, strict=False):
            for kind, colour in MARKER_COLOURS.items():
                if kind in kinds and kind not in curves:
                    curve = pg.PlotCurveItem(pen=pg.mkPen(colour, width=1, style=Qt.PenStyle.DotLine))
                    plot.addItem(curve, ignoreBounds=True)
                    curves[kind] = curve
        self._marker_y = [None] * len(self.plots)
        self._marker_times = [m.time_s for m in self._markers]
        self._label_markers(force=True)

    def _label_markers(self, force: bool = False) -> None:
        """Marker lines spanning each plot's value range (redone only when that range changes)
        and labels for the markers in view, on the top plot (a few text items, reused)."""
        if not self.plots or (not self._markers and not self._marker_labels):
            return
        for p, (plot, curves) in enumerate(zip(self.plots, self._marker_lines, strict=False)):
            y0, y1 = plot.getViewBox().viewRange()[1]
            if force or self._marker_y[p] != (y0, y1):
                self._marker_y[p] = (y0, y1)
                reach = (y0, y1)  # exactly the view: a dotted pen is stroked along all its length
                for kind, curve in curves.items():
                    times = [m.time_s for m in self._markers if m.kind == kind]
                    curve.setData(np.repeat(times, 2), np.tile(reach, len(times)), connect="pairs")
        (x0, x1), (y0, y1) = self.plots[0].getViewBox().viewRange()
        a, b = bisect.bisect_left(self._marker_times, x0), bisect.bisect_right(self._marker_times, x1)
        shown = self._markers[max(a, b - MAX_MARKER_LABELS) : b]
        key = (tuple(shown), y0, y1)
        if key == self._marker_key and not force:
            return
        self._marker_key = key
        while len(self._marker_labels) < len(shown):
            item = pg.TextItem(anchor=(0, 0))
            self.plots[0].addItem(item, ignoreBounds=True)
            self._marker_labels.append(item)
        top = y1 - (y1 - y0) * 0.12
        for item, marker in zip(self._marker_labels, shown, strict=False):
            item.setText(marker.label, color=MARKER_COLOURS.get(marker.kind, MARKER_COLOURS["note"]))
            item.setPos(marker.time_s, top)
            item.setVisible(True)
        for item in self._marker_labels[len(shown) :]:
            item.setVisible(False)

    # --- pictures and tests ------------------------------------------------------------------
    def figure(self) -> list[Panel]:
        """What the plots show, as data for :func:`figure_svg`: geometry, axes, curves."""
        panels = []
        for p, plot in enumerate(self.plots):
            vb = plot.getViewBox()
            area = self.mapFromScene(vb.sceneBoundingRect()).boundingRect()
            (x0, x1), (y0, y1) = vb.viewRange()
            curves = []
            for c, curve in enumerate(self.curves):
                if self._plot_of[c] != p:
                    continue
                x, y = curve.getData()
                if x is not None:
                    curves.append(Curve(x, y, self.spec(c).colour))
            bottom = plot.getAxis("bottom")
            panels.append(
                Panel(
                    area.left(),
                    area.top(),
                    area.width(),
                    area.height(),
                    _axis(bottom, x0, x1, area.width()) if bottom.isVisible() else Axis(x0, x1, [], ""),
                    _axis(plot.getAxis("left"), y0, y1, area.height(), self.labels[p].toPlainText()),
                    curves,
                )
            )
        return panels

    def points_drawn(self) -> int:
        """How many points the first drawn curve holds now (for tests and benchmarks)."""
        for c, curve in enumerate(self.curves):
            if self._plot_of[c] >= 0:
                x, _ = curve.getData()
                return 0 if x is None else len(x)
        return 0

    def text_boxes(self) -> list[tuple[str, QRectF]]:
        """Every axis text drawn (tick labels, axis titles, channel labels) with its rectangle in
        widget pixels: what must not overlap, for tests."""
        boxes = []
        image = QImage(4, 4, QImage.Format.Format_ARGB32)
        painter = QPainter(image)  # text is measured with a painter that is painting, as Qt does
        try:
            for plot, label in zip(self.plots, self.labels, strict=True):
                for name in ("left", "bottom"):
                    axis = plot.getAxis(name)
                    if not axis.isVisible():
                        continue
                    if axis.style["tickFont"] is not None:
                        painter.setFont(axis.style["tickFont"])
                    specs = axis.generateDrawSpecs(painter)
                    if specs is not None:
                        for rect, _flags, text in specs[2]:
                            boxes.append((text, self._to_widget(axis.mapRectToScene(rect))))
                    if axis.label.isVisible() and axis.labelText:
                        boxes.append((axis.labelText, self._to_widget(axis.label.sceneBoundingRect())))
                boxes.append((label.toPlainText(), self._to_widget(label.sceneBoundingRect())))
        finally:
            painter.end()
        return boxes

    def _to_widget(self, scene_rect: QRectF) -> QRectF:
        return QRectF(self.mapFromScene(scene_rect).boundingRect())


def _axis(axis: pg.AxisItem, lo: float, hi: float, length_px: float, label: str = "") -> Axis:
    """An axis's major ticks and label as pyqtgraph draws them."""
    levels = axis.tickValues(lo, hi, length_px)
    ticks: list[tuple[float, str]] = []
    if levels:
        spacing, values = levels[0]
        values = [v for v in values if lo <= v <= hi]
        strings = axis.tickStrings(values, axis.autoSIPrefixScale * axis.scale, spacing)
        ticks = list(zip(values, strings, strict=True))
    if not label and axis.isVisible() and axis.labelText:
        units = f" ({axis.labelUnitPrefix}{axis.labelUnits})" if axis.labelUnits else ""
        label = axis.labelText + units
    return Axis(lo, hi, ticks, label)
