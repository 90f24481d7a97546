"""Icons: the application's own from ``resources/icons``, the rest from the Qt style."""

from __future__ import annotations

from pathlib import Path

from PySide6.QtGui import QIcon
from PySide6.QtWidgets import QApplication, QStyle

RESOURCES = Path(__file__).resolve().parents[2] / "resources"


def app_icon() -> QIcon:
    """The Gyrosoft icon when running from a source tree, else the style's computer icon."""
    svg = RESOURCES / "icons" / "gyrosoft.svg"
    if svg.is_file():
        return QIcon(str(svg))
    return QApplication.style().standardIcon(QStyle.StandardPixmap.SP_ComputerIcon)


def standard(name: str) -> QIcon:
    return QApplication.style().standardIcon(getattr(QStyle.StandardPixmap, name))
