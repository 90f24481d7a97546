"""The guided plan: which positions the head visits (factory, static sweep, least squares, full
turn, custom), how many measurements each and how long the head settles first."""

from __future__ import annotations

import re
from pathlib import Path

from PySide6.QtCore import Signal
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QDoubleSpinBox,
    QFileDialog,
    QFormLayout,
    QLabel,
    QLineEdit,
    QPlainTextEdit,
    QPushButton,
    QSpinBox,
    QVBoxLayout,
    QWidget,
)

from gyrosoft.analysis.calibration.common import CalibrationError
from gyrosoft.analysis.calibration.plans import factory_plan, full_turn_plan, least_squares_plan, static_plan
from gyrosoft.studies.plan_text import Plan, parse_plan, read_plan_csv
from gyrosoft.ui.jobs import plain_message
from gyrosoft.ui.language import fill
from gyrosoft.ui.tabs.calibration.tables import Pages
from gyrosoft.ui.tabs.calibration.texts import translated

KINDS = ("factory", "static", "least_squares", "full_turn", "custom")
#: the method each plan is made for (the operator may choose another)
METHOD_OF_PLAN = {
    "factory": "factory",
    "static": "static",
    "least_squares": "least_squares",
    "full_turn": "fourier",
    "custom": "least_squares",
}
DEFAULT_MEASUREMENTS = 5  # the manual's
DEFAULT_SETTLE_S = 2.0


def _spin(name: str, low: float, high: float, value: float, suffix: str, decimals: int = 2) -> QDoubleSpinBox:
    box = QDoubleSpinBox(objectName=name)
    box.setRange(low, high)
    box.setDecimals(decimals)
    box.setValue(value)
    box.setSuffix(suffix)
    return box


class PlanBox(QWidget):
    changed = Signal()

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.kind = QComboBox(objectName="plan_kind")
        for kind, text in zip(
            KINDS,
            (
                self.tr("Factory: positions 1–4"),
                self.tr("Static: δ 0° → 180° → 0°"),
                self.tr("Least squares: turns at tilts"),
                self.tr("Full turn in N steps"),
                self.tr("Custom plan"),
            ),
            strict=True,
        ):
            self.kind.addItem(text, kind)
        pages = [QLabel(self.tr("h = 0°; δ = 0°, 180°, 90°, 270°"))]

        self.static_step = _spin("plan_static_step", 1.0, 180.0, 15.0, " °")
        self.static_h = _spin("plan_static_h", 0.0, 90.0, 0.0, " °")
        self.static_back = QCheckBox(self.tr("and back (hysteresis)"), objectName="plan_static_back")
        self.static_back.setChecked(True)
        pages.append(
            self._form(
                (self.tr("Step of δ:"), self.static_step),
                (self.tr("Tilt h:"), self.static_h),
                ("", self.static_back),
            )
        )

        self.ls_step = _spin("plan_ls_step", 1.0, 180.0, 30.0, " °")
        self.ls_tilts = QLineEdit("0, 45", objectName="plan_ls_tilts")
        self.ls_tilts.setToolTip(self.tr("At least two tilts of different sin h separate Δa from μ34"))
        pages.append(
            self._form((self.tr("Step of δ:"), self.ls_step), (self.tr("Tilts h (°):"), self.ls_tilts))
        )

        self.turn_n = QSpinBox(objectName="plan_turn_n")
        self.turn_n.setRange(8, 360)
        self.turn_n.setValue(12)
        self.turn_h = _spin("plan_turn_h", 0.0, 90.0, 0.0, " °")
        pages.append(self._form((self.tr("Steps N:"), self.turn_n), (self.tr("Tilt h:"), self.turn_h)))

        self.custom = QPlainTextEdit(objectName="plan_custom")
        self.custom.setPlaceholderText(self.tr("One position a line: h δ (degrees)\n0 0\n0 90\n45 180"))
        self.custom.setPlainText("0 0\n0 90\n0 180\n0 270\n45 0\n45 90\n45 180\n45 270\n")
        self.custom.setMaximumHeight(110)
        load = QPushButton(self.tr("Load a CSV…"), objectName="plan_custom_load")
        load.setToolTip(self.tr("A CSV with the columns h_deg and delta_deg (a positions CSV serves)"))
        load.clicked.connect(self._load_csv)
        custom = QWidget()
        column = QVBoxLayout(custom)
        column.setContentsMargins(0, 0, 0, 0)
        column.addWidget(self.custom)
        column.addWidget(load)
        pages.append(custom)
        self.pages = Pages(*pages)

        self.measurements = QSpinBox(objectName="plan_measurements")
        self.measurements.setRange(1, 1000)
        self.measurements.setValue(DEFAULT_MEASUREMENTS)
        self.measurements.setToolTip(self.tr("One measurement is the mean of one Step of Points samples"))
        self.settle = _spin("plan_settle", 0.0, 600.0, DEFAULT_SETTLE_S, " s", 1)
        self.settle.setToolTip(self.tr("How long the head is left to settle after a turn before recording"))
        self.summary = QLabel(objectName="plan_summary")
        self.summary.setWordWrap(True)

        form = QFormLayout(self)
        form.setContentsMargins(0, 0, 0, 0)
        form.addRow(self.tr("Plan:"), self.kind)
        form.addRow(self.pages)
        form.addRow(self.tr("Measurements per position:"), self.measurements)
        form.addRow(self.tr("Settle after a turn:"), self.settle)
        form.addRow(self.summary)

        self.kind.currentIndexChanged.connect(self.pages.setCurrentIndex)
        for signal in (
            self.kind.currentIndexChanged,
            self.static_step.valueChanged,
            self.static_h.valueChanged,
            self.static_back.toggled,
            self.ls_step.valueChanged,
            self.ls_tilts.textChanged,
            self.turn_n.valueChanged,
            self.turn_h.valueChanged,
            self.custom.textChanged,
        ):
            signal.connect(self._changed)
        self._changed()

    @staticmethod
    def _form(*rows) -> QWidget:
        page = QWidget()
        form = QFormLayout(page)
        form.setContentsMargins(0, 0, 0, 0)
        for label, widget in rows:
            form.addRow(label, widget)
        return page

    def current_kind(self) -> str:
        return self.kind.currentData()

    def set_kind(self, kind: str) -> None:
        self.kind.setCurrentIndex(KINDS.index(kind))

    def plan(self) -> Plan:
        """The angles of the plan as set; raises CalibrationError (or ValueError) saying what is wrong."""
        kind = self.current_kind()
        if kind == "factory":
            return factory_plan()
        if kind == "static":
            return static_plan(self.static_step.value(), self.static_h.value(), self.static_back.isChecked())
        if kind == "least_squares":
            return least_squares_plan(self.ls_step.value(), self._tilts())
        if kind == "full_turn":
            return full_turn_plan(self.turn_n.value(), self.turn_h.value())
        return parse_plan(self.custom.toPlainText())

    def _tilts(self) -> tuple[float, ...]:
        try:
            tilts = tuple(float(t) for t in re.split(r"[,;\s]+", self.ls_tilts.text().strip()) if t)
        except ValueError:
            tilts = ()
        if not tilts or any(not 0.0 <= t <= 90.0 for t in tilts):
            raise ValueError(self.tr("Tilts must be numbers from 0 to 90°, separated by commas: “0, 45”."))
        return tilts

    def _changed(self) -> None:
        try:
            plan = self.plan()
        except CalibrationError as exc:
            self.summary.setText(translated(exc.message))
        except ValueError as exc:
            self.summary.setText(plain_message(exc))
        else:
            self.summary.setText(fill(self.tr("{0} positions"), len(plan)))
        self.changed.emit()

    def _load_csv(self) -> None:
        name, _ = QFileDialog.getOpenFileName(
            self, self.tr("Load a plan"), "", self.tr("CSV files (*.csv *.txt);;All files (*)")
        )
        if name:
            self.load_csv(Path(name))

    def load_csv(self, path: Path) -> None:
        try:
            plan = read_plan_csv(path)
        except CalibrationError as exc:
            self.summary.setText(f"{path.name}: {translated(exc.message)}")
            return
        self.custom.setPlainText("".join(f"{h:g} {d:g}\n" for h, d in plan))
