"""The axes dialog: time axis (all data, follow the latest seconds, or fixed) and value axis."""

from __future__ import annotations

import math
from collections.abc import Callable

from PySide6.QtWidgets import (
    QButtonGroup,
    QCheckBox,
    QDialog,
    QDialogButtonBox,
    QGridLayout,
    QGroupBox,
    QLabel,
    QLineEdit,
    QRadioButton,
    QVBoxLayout,
    QWidget,
)

from gyrosoft.ui.language import fill
from gyrosoft.ui.plots import AxesConfig
from gyrosoft.ui.settings_dialog import ERROR_STYLE


class AxesDialog(QDialog):
    """Edits an :class:`AxesConfig`; Apply shows it at once, OK applies and closes."""

    def __init__(
        self, axes: AxesConfig, apply: Callable[[AxesConfig], None], parent: QWidget | None = None
    ) -> None:
        super().__init__(parent)
        self.setObjectName("axes_dialog")
        self.setWindowTitle(self.tr("Axes"))
        self._apply = apply
        self._result = axes

        self.x_all = QRadioButton(self.tr("All data"), objectName="x_all")
        self.x_follow = QRadioButton(self.tr("Follow the latest"), objectName="x_follow")
        self.x_fixed = QRadioButton(self.tr("Fixed, from"), objectName="x_fixed")
        group = QButtonGroup(self)
        for button in (self.x_all, self.x_follow, self.x_fixed):
            group.addButton(button)
        self.x_window = self._line("x_window", axes.x_window_s)
        self.x_min = self._line("x_min", axes.x_min)
        self.x_max = self._line("x_max", axes.x_max)
        self.y_auto = QCheckBox(self.tr("Scale automatically"), objectName="y_auto")
        self.y_auto.setChecked(axes.y_auto)
        self.y_min = self._line("y_min", axes.y_min)
        self.y_max = self._line("y_max", axes.y_max)
        {"all": self.x_all, "follow": self.x_follow, "fixed": self.x_fixed}[axes.x_mode].setChecked(True)
        self.error = QLabel(objectName="error")
        self.error.setStyleSheet(ERROR_STYLE)
        self.error.setWordWrap(True)

        x_box = QGroupBox(self.tr("Time axis"))
        x = QGridLayout(x_box)
        x.addWidget(self.x_all, 0, 0, 1, 4)
        x.addWidget(self.x_follow, 1, 0)
        x.addWidget(self.x_window, 1, 1)
        x.addWidget(QLabel(self.tr("s")), 1, 2)
        x.addWidget(self.x_fixed, 2, 0)
        x.addWidget(self.x_min, 2, 1)
        x.addWidget(QLabel(self.tr("to")), 2, 2)
        x.addWidget(self.x_max, 2, 3)
        x.addWidget(QLabel(self.tr("s")), 2, 4)
        y_box = QGroupBox(self.tr("Value axis"))
        y = QGridLayout(y_box)
        y.addWidget(self.y_auto, 0, 0, 1, 4)
        y.addWidget(QLabel(self.tr("From")), 1, 0)
        y.addWidget(self.y_min, 1, 1)
        y.addWidget(QLabel(self.tr("to")), 1, 2)
        y.addWidget(self.y_max, 1, 3)
        y.addWidget(QLabel(self.tr("V")), 1, 4)

        Button = QDialogButtonBox.StandardButton
        self.buttons = QDialogButtonBox(Button.Ok | Button.Apply | Button.Cancel)
        self.buttons.accepted.connect(self._ok)
        self.buttons.rejected.connect(self.reject)
        self.buttons.button(Button.Apply).clicked.connect(lambda: self._apply(self._result))
        layout = QVBoxLayout(self)
        layout.addWidget(x_box)
        layout.addWidget(y_box)
        layout.addWidget(self.error)
        layout.addWidget(self.buttons)
        for button in (self.x_all, self.x_follow, self.x_fixed, self.y_auto):
            button.toggled.connect(self._revalidate)
        for edit in (self.x_window, self.x_min, self.x_max, self.y_min, self.y_max):
            edit.textChanged.connect(self._revalidate)
        self._revalidate()

    def _line(self, name: str, value: float) -> QLineEdit:
        return QLineEdit(f"{value:g}", objectName=name)

    def _number(self, edit: QLineEdit, what: str, problems: list[str]) -> float:
        try:
            value = float(edit.text().strip().replace(",", "."))
            if not math.isfinite(value):
                raise ValueError
            return value
        except ValueError:
            problems.append(fill(self.tr("{0}: “{1}” is not a number."), what, edit.text()))
            return math.nan

    def _revalidate(self) -> None:
        problems: list[str] = []
        mode = "all" if self.x_all.isChecked() else "follow" if self.x_follow.isChecked() else "fixed"
        self.x_window.setEnabled(mode == "follow")
        self.x_min.setEnabled(mode == "fixed")
        self.x_max.setEnabled(mode == "fixed")
        self.y_min.setEnabled(not self.y_auto.isChecked())
        self.y_max.setEnabled(not self.y_auto.isChecked())
        window, x_min, x_max = self._result.x_window_s, self._result.x_min, self._result.x_max
        y_min, y_max = self._result.y_min, self._result.y_max
        if mode == "follow":
            window = self._number(self.x_window, self.tr("Follow"), problems)
            if window <= 0:
                problems.append(self.tr("The time window must be longer than 0 s."))
        if mode == "fixed":
            x_min = self._number(self.x_min, self.tr("Time from"), problems)
            x_max = self._number(self.x_max, self.tr("Time to"), problems)
            if x_max <= x_min:
                problems.append(self.tr("The time axis must end after it begins."))
        if not self.y_auto.isChecked():
            y_min = self._number(self.y_min, self.tr("Value from"), problems)
            y_max = self._number(self.y_max, self.tr("Value to"), problems)
            if y_max <= y_min:
                problems.append(self.tr("The value axis must end above where it begins."))
        self.error.setText("\n".join(problems))
        self.error.setVisible(bool(problems))
        for button in (QDialogButtonBox.StandardButton.Ok, QDialogButtonBox.StandardButton.Apply):
            self.buttons.button(button).setEnabled(not problems)
        if not problems:
            self._result = AxesConfig(mode, window, x_min, x_max, self.y_auto.isChecked(), y_min, y_max)

    def _ok(self) -> None:
        self._apply(self._result)
        self.accept()

    def axes(self) -> AxesConfig:
        return self._result
