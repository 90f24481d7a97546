"""Words and numbers for the calibration tab: the core's messages translated, values given to
the digits their uncertainty supports."""

from __future__ import annotations

import math

from PySide6.QtCore import QCoreApplication

from gyrosoft.ui.language import fill, localized
from gyrosoft.ui.language import translated as translated  # the tab's modules take it from here
from gyrosoft.ui.shown import shown_unit

CONTEXT = "CalibrationTab"


def decimals_for(value: float | None, std: float | None) -> int | None:
    """Decimals that the uncertainty supports (two significant digits of it, at most seven of the
    value), or None when no uncertainty is known."""
    if std is None or not math.isfinite(std) or std <= 0:
        return None
    decimals = max(0, 1 - math.floor(math.log10(std)))
    if value:
        decimals = min(decimals, max(0, 6 - math.floor(math.log10(abs(value)))))
    return decimals


def number(value: float | None, std: float | None = None) -> str:
    """*value* as its uncertainty *std* supports ("—" for none)."""
    if value is None or not math.isfinite(value):
        return "—"
    decimals = decimals_for(value, std)
    if decimals is None:
        return localized(f"{value:.6g}")
    return localized(f"{round(value, decimals) + 0.0:.{decimals}f}")


def uncertainty(value: float | None, std: float | None) -> str:
    """*std* to the same decimals as :func:`number` gives *value* ("" when unknown)."""
    decimals = decimals_for(value, std)
    if value is None or decimals is None or std is None:
        return ""
    return localized(f"{std:.{decimals}f}")


def pm(value: float | None, std: float | None, unit: str = "") -> str:
    """``value ± std unit``, the unit in the language's symbols (``1,0119 ± 0,0005 В/g``)."""
    if value is None or not math.isfinite(value):
        return QCoreApplication.translate("CalibrationTab", "not determined")
    unit = f" {shown_unit(unit)}" if unit else ""
    spread = uncertainty(value, std)
    return f"{number(value, std)} ± {spread}{unit}" if spread else f"{number(value, std)}{unit}"


def verdict(word: str | None) -> str:
    words = {
        "pass": QCoreApplication.translate("CalibrationTab", "pass"),
        "fail": QCoreApplication.translate("CalibrationTab", "fail"),
        "inconclusive": QCoreApplication.translate("CalibrationTab", "inconclusive"),
    }
    return words.get(word or "", word or "")


def angles(h_deg: float, delta_deg: float) -> str:
    return fill(QCoreApplication.translate("CalibrationTab", "h = {0:g}°, δ = {1:g}°"), h_deg, delta_deg)
