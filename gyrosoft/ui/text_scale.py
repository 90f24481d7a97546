"""Pixel sizes that grow with the user's text size.

Axis widths and heights are fixed in pixels so that stacked plots stay aligned, but a size chosen
for the default font clips the tick labels once Windows' "Make text bigger" (or a desktop's font
setting) enlarges the font: the sizes are therefore given for the default font and scaled by the
height of a line of the font in use.
"""

from __future__ import annotations

import math

from PySide6.QtGui import QFont, QFontMetrics, QGuiApplication

#: Height in pixels of a line of the default 9-point font at 96 dpi, for which sizes are chosen.
REFERENCE_LINE_PX = 14


def scaled_px(px: int, font: QFont | None = None) -> int:
    """*px*, chosen for the default font, grown in proportion to a line of *font* (by default the
    application's); never smaller than *px*."""
    line = QFontMetrics(font if font is not None else QGuiApplication.font()).height()
    return max(px, math.ceil(px * line / REFERENCE_LINE_PX))
