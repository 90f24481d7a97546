"""Plots as SVG, written from their data: stacked panels with axes, ticks, grid and curves.

The window's picture export describes what it shows (panel geometry, axis ranges and ticks,
curve points) and this module writes it. SVG text built from data is exact and portable, where
painting the widgets through Qt's SVG generator loses clipping and pyqtgraph's exporter cannot
parse the paths recent Qt versions write.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from xml.sax.saxutils import escape

import numpy as np

FONT = 'font-family="DejaVu Sans, Arial, sans-serif" font-size="11"'
TEXT_COLOUR = "#555"
AXIS_COLOUR = "#888"
GRID_COLOUR = "#e3e3e3"


@dataclass(frozen=True)
class Axis:
    lo: float
    hi: float
    ticks: list[tuple[float, str]]
    label: str = ""


@dataclass(frozen=True)
class Curve:
    x: np.ndarray
    y: np.ndarray
    colour: str
    line: bool = True  # joined by a line
    markers: bool = False  # a dot at every point (measured points, as against a fitted curve)
    dash: bool = False  # a dashed line: a model's line drawn over the data (Allan noise terms)


@dataclass(frozen=True)
class Panel:
    """One plot: its data area in pixels (left, top, width, height), its axes and curves."""

    left: float
    top: float
    width: float
    height: float
    x: Axis
    y: Axis
    curves: list[Curve] = field(default_factory=list)


def figure_svg(width: int, height: int, panels: list[Panel], title: str = "") -> str:
    parts = [
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
        f'viewBox="0 0 {width} {height}">',
        f"<title>{escape(title)}</title>",
        f'<rect width="{width}" height="{height}" fill="white"/>',
    ]
    for number, panel in enumerate(panels):
        parts.extend(_panel(number, panel))
    parts.append("</svg>")
    return "\n".join(parts) + "\n"


def _panel(number: int, p: Panel) -> list[str]:
    def px(x: float) -> float:
        return p.left + (x - p.x.lo) / (p.x.hi - p.x.lo) * p.width

    def py(y: float) -> float:
        return p.top + (p.y.hi - y) / (p.y.hi - p.y.lo) * p.height

    right, bottom = p.left + p.width, p.top + p.height
    out = [
        f'<clipPath id="panel{number}"><rect x="{p.left:.2f}" y="{p.top:.2f}" '
        f'width="{p.width:.2f}" height="{p.height:.2f}"/></clipPath>',
        '<g stroke-width="1">',
    ]
    for value, text in p.x.ticks:
        x = px(value)
        out.append(_line(x, p.top, x, bottom, GRID_COLOUR))
        out.append(_line(x, bottom, x, bottom + 5, AXIS_COLOUR))
        out.append(_text(x, bottom + 17, "middle", text))
    for value, text in p.y.ticks:
        y = py(value)
        out.append(_line(p.left, y, right, y, GRID_COLOUR))
        out.append(_line(p.left - 5, y, p.left, y, AXIS_COLOUR))
        out.append(_text(p.left - 8, y + 4, "end", text))
    out.append(
        f'<polyline points="{p.left:.2f},{p.top:.2f} {p.left:.2f},{bottom:.2f} {right:.2f},{bottom:.2f}" '
        f'fill="none" stroke="{AXIS_COLOUR}"/>'
    )
    if p.y.label:
        cx, cy = p.left - 62, p.top + p.height / 2
        out.append(
            f'<text transform="translate({cx:.2f},{cy:.2f}) rotate(-90)" text-anchor="middle" '
            f'fill="{TEXT_COLOUR}" {FONT}>{escape(p.y.label)}</text>'
        )
    if p.x.label:
        out.append(_text(p.left + p.width / 2, bottom + 34, "middle", p.x.label))
    out.append("</g>")
    out.append(f'<g clip-path="url(#panel{number})" fill="none" stroke-width="1" stroke-linejoin="round">')
    for curve in p.curves:
        for run in _finite_runs(curve.x, curve.y):
            if curve.line:
                points = " ".join(f"{px(x):.2f},{py(y):.2f}" for x, y in run)
                dash = ' stroke-dasharray="6 4" stroke-width="1.5"' if curve.dash else ""
                out.append(f'<polyline points="{points}" stroke="{curve.colour}"{dash}/>')
            if curve.markers:
                out.extend(
                    f'<circle cx="{px(x):.2f}" cy="{py(y):.2f}" r="3" fill="{curve.colour}" stroke="none"/>'
                    for x, y in run
                )
    out.append("</g>")
    return out


def _line(x1: float, y1: float, x2: float, y2: float, colour: str) -> str:
    return f'<line x1="{x1:.2f}" y1="{y1:.2f}" x2="{x2:.2f}" y2="{y2:.2f}" stroke="{colour}"/>'


def _text(x: float, y: float, anchor: str, text: str) -> str:
    attributes = f'x="{x:.2f}" y="{y:.2f}" text-anchor="{anchor}" fill="{TEXT_COLOUR}" {FONT}'
    return f"<text {attributes}>{escape(text)}</text>"


def _finite_runs(x: np.ndarray, y: np.ndarray) -> list[list[tuple[float, float]]]:
    """The curve split where it has NaN (a gap): each stretch becomes its own line."""
    runs: list[list[tuple[float, float]]] = [[]]
    for a, b in zip(np.asarray(x, float).tolist(), np.asarray(y, float).tolist(), strict=True):
        if math.isfinite(a) and math.isfinite(b):
            runs[-1].append((a, b))
        elif runs[-1]:
            runs.append([])
    return [r for r in runs if r]
