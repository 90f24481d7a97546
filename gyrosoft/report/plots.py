"""The report's plots as SVG: one panel, linear or logarithmic axes, curves and a legend.

Drawn by :func:`gyrosoft.storage.svg_figure.figure_svg` (the window's picture export), which
knows linear axes only: a logarithmic axis is drawn as the decimal logarithm of its data with
ticks labelled in the data's values.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from xml.sax.saxutils import escape

import numpy as np

from gyrosoft.report.document import Figure
from gyrosoft.storage.svg_figure import FONT, TEXT_COLOUR, Axis, Curve, Panel, figure_svg

WIDTH, HEIGHT = 640, 300
LEFT, TOP, RIGHT, BOTTOM = 82, 14, 18, 48
COLOURS = ("#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b")


@dataclass(frozen=True)
class Series:
    label: str
    x: Sequence[float] | np.ndarray
    y: Sequence[float] | np.ndarray
    line: bool = True
    markers: bool = False
    colour: str | None = None  # None: the next of COLOURS
    dash: bool = False  # a model's line over the data (the Allan deviation's noise terms)


def _nice_step(span: float, target: int = 6) -> float:
    raw = span / target
    power = 10 ** math.floor(math.log10(raw))
    return next(m * power for m in (1, 2, 2.5, 5, 10) if m * power >= raw)


def _label(value: float) -> str:
    return f"{value:.4g}".replace("e-0", "e-").replace("e+0", "e")


def _linear(lo: float, hi: float, label: str) -> Axis:
    if not hi > lo:
        pad = abs(lo) * 0.1 or 1.0
        lo, hi = lo - pad, hi + pad
    step = _nice_step(hi - lo)
    lo, hi = math.floor(lo / step) * step, math.ceil(hi / step) * step
    ticks = [(v, _label(v)) for v in np.arange(lo, hi + step / 2, step)]
    return Axis(lo, hi, [(v, "0" if abs(v) < step * 1e-9 else t) for v, t in ticks], label)


def _logarithmic(lo: float, hi: float, label: str) -> Axis:
    """An axis over log10 of the data: ticks at the powers of ten (or at 1, 2, 5 within a decade)."""
    a, b = math.floor(math.log10(lo)), math.ceil(math.log10(hi))
    if b - a < 1:
        b = a + 1
    step = max(1, math.ceil((b - a) / 7))
    ticks = [(float(k), _label(10.0**k)) for k in range(a, b + 1, step)]
    return Axis(float(a), float(b), ticks, label)


def _finite(values: np.ndarray, log: bool) -> np.ndarray:
    v = values[np.isfinite(values)]
    return v[v > 0] if log else v


def plot(
    caption: str,
    series: Sequence[Series],
    x_label: str,
    y_label: str,
    x_log: bool = False,
    y_log: bool = False,
    legend_at: str = "top right",
) -> Figure:
    """A figure of *series* (each a curve, its label in the legend), axes fitted to the data;
    the legend at the panel's "top right", or "below" the axis where it would cover the curves."""
    xs = [np.asarray(s.x, float) for s in series]
    ys = [np.asarray(s.y, float) for s in series]
    all_x = np.concatenate([_finite(x, x_log) for x in xs])
    all_y = np.concatenate([_finite(y, y_log) for y in ys])
    axes = []
    for values, log, label in ((all_x, x_log, x_label), (all_y, y_log, y_label)):
        lo, hi = (float(values.min()), float(values.max())) if values.size else (1.0, 10.0)
        axes.append(_logarithmic(lo, hi, label) if log else _linear(lo, hi, label))
    curves = []
    colours = [s.colour or COLOURS[i % len(COLOURS)] for i, s in enumerate(series)]
    for s, x, y, colour in zip(series, xs, ys, colours, strict=True):
        with np.errstate(divide="ignore", invalid="ignore"):
            px = np.where(x > 0, np.log10(np.where(x > 0, x, 1.0)), np.nan) if x_log else x
            py = np.where(y > 0, np.log10(np.where(y > 0, y, 1.0)), np.nan) if y_log else y
        curves.append(Curve(px, py, colour, s.line, s.markers, s.dash))
    panel = Panel(LEFT, TOP, WIDTH - LEFT - RIGHT, HEIGHT - TOP - BOTTOM, axes[0], axes[1], curves)
    entries = [(s.label, colour, s.dash) for s, colour in zip(series, colours, strict=True) if s.label]
    height = HEIGHT + (_legend_height(entries) + 4 if entries and legend_at == "below" else 0)
    svg = figure_svg(WIDTH, height, [panel], caption)
    if entries:
        svg = svg.replace("</svg>\n", _legend(entries, legend_at) + "</svg>\n")
    return Figure(caption, svg, WIDTH, height)


def _legend_height(entries: Sequence[tuple[str, str, bool]]) -> int:
    return 16 * len(entries) + 6


def _legend(entries: Sequence[tuple[str, str, bool]], where: str) -> str:
    """The curves' names (label, colour, dashed) at the panel's top right or below the figure,
    each after a stroke of its colour (dashed for a dashed curve)."""
    width = 14 + 7 * max(len(t) for t, _, _ in entries)
    height = _legend_height(entries)
    if where == "below":  # under the axis, covering nothing: for many curves (the Allan terms)
        x0, top = LEFT + 6, HEIGHT
    else:
        x0, top = WIDTH - RIGHT - width - 8, TOP + 4
    parts = [
        f'<rect x="{x0 - 6}" y="{top}" width="{width + 10}" height="{height}" '
        'fill="white" fill-opacity="0.85" stroke="#ccc"/>'
    ]
    for i, (text, colour, dashed) in enumerate(entries):
        y = top + 14 + 16 * i
        stroke = f'stroke="{colour}" stroke-width="2"' + (' stroke-dasharray="4 2"' if dashed else "")
        parts.append(f'<line x1="{x0}" y1="{y - 4}" x2="{x0 + 10}" y2="{y - 4}" {stroke}/>')
        parts.append(f'<text x="{x0 + 14}" y="{y}" fill="{TEXT_COLOUR}" {FONT}>{escape(text)}</text>')
    return "\n".join(parts) + "\n"
