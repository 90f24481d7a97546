"""The local g every error is also given in (m/s² and mg): the lab's site, a value entered, or
normal gravity at a latitude and height."""

from __future__ import annotations

from PySide6.QtCore import Signal
from PySide6.QtWidgets import QButtonGroup, QDoubleSpinBox, QGridLayout, QLabel, QRadioButton, QWidget

from gyrosoft.bench import KYIV_HEIGHT_M, KYIV_LATITUDE_DEG, normal_gravity
from gyrosoft.ui.language import fill


def _box(name: str, low: float, high: float, decimals: int, value: float, suffix: str) -> QDoubleSpinBox:
    box = QDoubleSpinBox(objectName=name)
    box.setRange(low, high)
    box.setDecimals(decimals)
    box.setValue(value)
    box.setSuffix(suffix)
    return box


class LocalGravity(QWidget):
    changed = Signal(float)  # the local g, m/s²

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.site = QRadioButton(self.tr("The lab's site (Kyiv, 50.45° N, 180 m)"), objectName="g_site")
        self.entered = QRadioButton(self.tr("g ="), objectName="g_entered")
        self.place = QRadioButton(self.tr("At latitude"), objectName="g_place")
        self.site.setChecked(True)
        group = QButtonGroup(self)
        for button in (self.site, self.entered, self.place):
            group.addButton(button)
        self.g = _box("g_value", 9.7, 9.9, 5, normal_gravity(KYIV_LATITUDE_DEG, KYIV_HEIGHT_M), " m/s²")
        self.latitude = _box("g_latitude", -90.0, 90.0, 4, KYIV_LATITUDE_DEG, " °")
        self.height = _box("g_height", -500.0, 9000.0, 1, KYIV_HEIGHT_M, " m")
        self.shown = QLabel(objectName="g_shown")
        grid = QGridLayout(self)
        grid.setContentsMargins(0, 0, 0, 0)
        grid.addWidget(self.site, 0, 0, 1, 4)
        grid.addWidget(self.entered, 1, 0)
        grid.addWidget(self.g, 1, 1, 1, 3)
        grid.addWidget(self.place, 2, 0)
        grid.addWidget(self.latitude, 2, 1)
        grid.addWidget(QLabel(self.tr("height")), 2, 2)
        grid.addWidget(self.height, 2, 3)
        grid.addWidget(self.shown, 3, 0, 1, 4)
        for button in (self.site, self.entered, self.place):
            button.toggled.connect(self._update)
        for box in (self.g, self.latitude, self.height):
            box.valueChanged.connect(self._update)
        self._update()

    def value_mps2(self) -> float:
        if self.entered.isChecked():
            return self.g.value()
        if self.place.isChecked():
            return normal_gravity(self.latitude.value(), self.height.value())
        return normal_gravity(KYIV_LATITUDE_DEG, KYIV_HEIGHT_M)

    def set_value(self, g_mps2: float) -> None:
        """Show a stored calibration's g: the site's, or else as entered."""
        if abs(g_mps2 - normal_gravity(KYIV_LATITUDE_DEG, KYIV_HEIGHT_M)) < 1e-9:
            self.site.setChecked(True)
        else:
            self.g.setValue(g_mps2)
            self.entered.setChecked(True)

    def _update(self) -> None:
        self.g.setEnabled(self.entered.isChecked())
        self.latitude.setEnabled(self.place.isChecked())
        self.height.setEnabled(self.place.isChecked())
        g = self.value_mps2()
        self.shown.setText(fill(self.tr("Local g: {0:.5f} m/s²"), g))
        self.changed.emit(g)
