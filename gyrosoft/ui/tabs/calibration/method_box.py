"""Which method reduces the positions, and its parameters: the load resistor of the factory
method, the least squares' extra terms and nominal scale factor, the local g of every method."""

from __future__ import annotations

from PySide6.QtCore import Signal
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QDoubleSpinBox,
    QFormLayout,
    QGridLayout,
    QHBoxLayout,
    QLabel,
    QWidget,
)

from gyrosoft.analysis.calibration.plan import TERMS
from gyrosoft.channels import DEFAULT_LOAD_OHM
from gyrosoft.studies.calibration import (
    FactoryParams,
    FourierParams,
    LeastSquaresParams,
    Params,
    StaticParams,
)
from gyrosoft.ui.tabs.calibration.gravity import LocalGravity

METHODS = ("factory", "static", "least_squares", "fourier")


class MethodBox(QWidget):
    changed = Signal()

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.method = QComboBox(objectName="method")
        self.method.setSizeAdjustPolicy(QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
        self.method.setMinimumContentsLength(12)
        for method, text in zip(
            METHODS,
            (
                self.tr("Factory method"),
                self.tr("Static characteristic"),
                self.tr("Least squares on the manual's model"),
                self.tr("Full turn by Fourier coefficients"),
            ),
            strict=True,
        ):
            self.method.addItem(text, method)
        self.use_resistance = QCheckBox(self.tr("Load resistor R:"), objectName="method_use_r")
        self.use_resistance.setChecked(True)
        self.resistance = QDoubleSpinBox(objectName="method_r")
        self.resistance.setRange(1.0, 1e7)
        self.resistance.setDecimals(1)
        self.resistance.setValue(DEFAULT_LOAD_OHM)
        self.resistance.setSuffix(" Ω")
        self.resistance.setToolTip(self.tr("Gives Ki = Ku/R, judged against the datasheet's 1 mA/g ± 15 %"))
        self.use_nominal = QCheckBox(self.tr("Nominal K:"), objectName="method_use_nominal")
        self.nominal = QDoubleSpinBox(objectName="method_nominal")
        self.nominal.setRange(1e-6, 1e4)
        self.nominal.setDecimals(6)
        self.nominal.setValue(1.0)
        self.nominal.setSuffix(" V/g")
        self.nominal.setToolTip(self.tr("The passport scale factor: δM = K/K_nominal − 1"))
        self.terms = {name: QCheckBox(name, objectName=f"method_term_{name}") for name in TERMS}
        terms = QGridLayout()
        for i, box in enumerate(self.terms.values()):
            box.setToolTip(self.tr("IEEE Std 1293 term: offered where the plan identifies it"))
            terms.addWidget(box, i // 4, i % 4)
        self.gravity = LocalGravity()

        resistance = QHBoxLayout()
        resistance.addWidget(self.use_resistance)
        resistance.addWidget(self.resistance, 1)
        nominal = QHBoxLayout()
        nominal.addWidget(self.use_nominal)
        nominal.addWidget(self.nominal, 1)
        self.form = QFormLayout(self)
        self.form.setContentsMargins(0, 0, 0, 0)
        self.form.addRow(self.tr("Method:"), self.method)
        self.form.addRow(resistance)
        self.form.addRow(nominal)
        self.terms_label = QLabel(self.tr("Extra terms:"))
        self.form.addRow(self.terms_label, terms)
        self.form.addRow(self.gravity)

        self.method.currentIndexChanged.connect(self._changed)
        self.use_resistance.toggled.connect(self._changed)
        self.resistance.valueChanged.connect(self._changed)
        self.use_nominal.toggled.connect(self._changed)
        self.nominal.valueChanged.connect(self._changed)
        for box in self.terms.values():
            box.toggled.connect(self._changed)
        self.gravity.changed.connect(self._changed)
        self._sync()

    def current_method(self) -> str:
        return self.method.currentData()

    def set_method(self, method: str) -> None:
        self.method.setCurrentIndex(METHODS.index(method))

    def chosen_terms(self) -> tuple[str, ...]:
        return tuple(name for name, box in self.terms.items() if box.isChecked() and box.isEnabled())

    def nominal_k(self) -> float | None:
        return self.nominal.value() if self.use_nominal.isChecked() else None

    def params(self) -> Params:
        g = self.gravity.value_mps2()
        method = self.current_method()
        if method == "factory":
            return FactoryParams(self.resistance.value() if self.use_resistance.isChecked() else None, g)
        if method == "static":
            return StaticParams(g)
        if method == "fourier":
            return FourierParams(g)
        return LeastSquaresParams(self.chosen_terms(), self.nominal_k(), g)

    def set_params(self, params: Params) -> None:
        """Show the parameters a stored calibration was made with."""
        self.blockSignals(True)
        try:
            if isinstance(params, FactoryParams):
                self.set_method("factory")
                self.use_resistance.setChecked(params.resistance_ohm is not None)
                if params.resistance_ohm is not None:
                    self.resistance.setValue(params.resistance_ohm)
            elif isinstance(params, StaticParams):
                self.set_method("static")
            elif isinstance(params, FourierParams):
                self.set_method("fourier")
            else:
                self.set_method("least_squares")
                self.use_nominal.setChecked(params.nominal_k_v_per_g is not None)
                if params.nominal_k_v_per_g is not None:
                    self.nominal.setValue(params.nominal_k_v_per_g)
                for name, box in self.terms.items():
                    box.setEnabled(True)
                    box.setChecked(name in params.terms)
            self.gravity.set_value(params.local_g_mps2)
        finally:
            self.blockSignals(False)
        self._sync()

    def offer_terms(self, identifiable: tuple[str, ...]) -> None:
        """Enable the terms the plan would identify (and those chosen already)."""
        for name, box in self.terms.items():
            box.setEnabled(name in identifiable or box.isChecked())

    def _sync(self) -> None:
        method = self.current_method()
        for widget in (self.use_resistance, self.resistance):
            widget.setVisible(method == "factory")
        self.resistance.setEnabled(self.use_resistance.isChecked())
        for widget in (self.use_nominal, self.nominal, self.terms_label, *self.terms.values()):
            widget.setVisible(method == "least_squares")
        self.nominal.setEnabled(self.use_nominal.isChecked())

    def _changed(self) -> None:
        self._sync()
        self.changed.emit()
