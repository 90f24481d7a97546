"""The six correlation models fitted to the PSD and to the ACF (tasks 11–12): parameters with
standard errors, the comparison (AIC, residual RMS) and the model drawn, which the user may
change from the one AIC chose.
"""

from __future__ import annotations

import math

from PySide6.QtCore import QCoreApplication, Signal
from PySide6.QtWidgets import QComboBox, QHBoxLayout, QLabel, QVBoxLayout, QWidget

from gyrosoft.analysis.noise import models
from gyrosoft.analysis.noise.fitting import Fit
from gyrosoft.studies.noise import NoiseResult
from gyrosoft.ui.language import fill
from gyrosoft.ui.shown import shown_unit
from gyrosoft.ui.tabs.noise.figure import ExportPlace
from gyrosoft.ui.tabs.noise.tables import TablePanel
from gyrosoft.ui.tabs.noise.text import DASH, pm, problem_text

SYMBOL_TEXT = {"A": "A", "sigma": "σ", "mu": "μ", "f0": "f0", "b": "b", "c": "c", "a": "a", "B": "B"}


def params_text(fit: Fit | None) -> str:
    """ "σ = 1.2e-3 ± 3e-05 V; μ = 0.51 ± 0.02 1/s" in the manual's symbols and units."""
    if fit is None:
        return DASH
    if fit.problem is not None or not math.isfinite(fit.aic):
        return problem_text(fit.problem) if fit.problem else DASH
    parts = []
    for key in models.SYMBOLS[fit.model]:
        value = fit.params.get(key, math.nan)
        unit = models.UNITS[key]
        unit = "" if unit == "1" else f" {shown_unit(unit)}"
        if key in fit.fixed:
            parts.append(
                fill(QCoreApplication.translate("ModelsView", "{0} = {1:g} (fixed)"), SYMBOL_TEXT[key], value)
            )
        else:
            parts.append(f"{SYMBOL_TEXT[key]} = {pm(value, fit.stderr.get(key, math.nan))}{unit}")
    return "; ".join(parts)


class ModelsView(QWidget):
    #: The user chose the model to draw (its name).
    model_chosen = Signal(str)

    def __init__(self, place: ExportPlace, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("view_models")
        self.result: NoiseResult | None = None
        self.chooser = QComboBox(objectName="model_chooser")
        self.chooser.activated.connect(lambda _i: self.model_chosen.emit(self.chooser.currentData()))
        self.best_label = QLabel(objectName="model_best")
        self.table = TablePanel("models", self.tr("Models fitted (tasks 11–12)"), place)
        self.formulas = QLabel(objectName="model_formulas", wordWrap=True)
        self.note = QLabel(
            self.tr(
                "The PSD fits (Whittle likelihood on the Welch estimate, with a white floor) choose the "
                "model: the fewest parameters among those within 2 of the lowest AIC; a searched frequency "
                "counts 2·ln(bins). The ACF fits (least squares on the unbiased ACF) are the manual's task "
                "11; their AIC compares them with one another only."
            ),
            wordWrap=True,
        )
        self.note.setStyleSheet("color: #555;")
        top = QHBoxLayout()
        top.addWidget(QLabel(self.tr("Model drawn:")))
        top.addWidget(self.chooser)
        top.addWidget(self.best_label)
        top.addStretch(1)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(4, 4, 4, 4)
        layout.addLayout(top)
        layout.addWidget(self.table, 1)
        layout.addWidget(self.formulas)
        layout.addWidget(self.note)

    def clear(self) -> None:
        self.result = None
        self.chooser.clear()
        self.best_label.setText("")
        self.table.fill([], [])
        self.formulas.setText("")

    def show_result(self, result: NoiseResult, model: str | None) -> None:
        self.result = result
        fits = result.fits
        self.chooser.clear()
        if fits is None:
            self.table.fill([], [])
            self.best_label.setText(self.tr("No models in this result (spectra were not asked for)."))
            self.formulas.setText("")
            return
        for f in fits.psd_fits:
            if f.ok:
                self.chooser.addItem(f.model, f.model)
        self.best_label.setText(
            fill(self.tr("chosen by AIC: {0}"), fits.best)
            if fits.best
            else self.tr("no model could be fitted")
        )
        acf = {f.model: f for f in fits.acf_fits}
        lowest = min((f.aic for f in fits.psd_fits if f.ok), default=math.nan)
        rows, bold = [], None
        for f in fits.psd_fits:
            a = acf.get(f.model)
            if f.model == fits.best:
                bold = len(rows)
            mark = "  ✓" if f.model == fits.best else ""
            rows.append([f.model + mark, self.tr("PSD"), *_figures(f, f.aic - lowest)])
            if a is not None:
                rows.append(["", self.tr("ACF"), *_figures(a, None)])
        self.table.fill(
            [
                self.tr("Model"),
                self.tr("Fitted to"),
                self.tr("AIC"),
                self.tr("ΔAIC"),
                self.tr("Residual RMS"),
                self.tr("unit"),
                self.tr("White floor a, V²/Hz"),
                self.tr("Parameters ± standard errors"),
            ],
            rows,
            bold,
        )
        self.set_model(model)

    def set_model(self, model: str | None) -> None:
        index = self.chooser.findData(model)
        if index >= 0:
            self.chooser.setCurrentIndex(index)
        if model is None:
            self.formulas.setText("")
            return
        self.formulas.setText(
            fill(self.tr("{0}: {1};  one-sided {2}."), model, models.ACF_TEXT[model], models.PSD_TEXT[model])
        )


def _floor(fit: Fit) -> str:
    return pm(fit.floor_a, fit.floor_a_stderr) if math.isfinite(fit.floor_a) else DASH


def _figures(fit: Fit, delta_aic: float | None) -> list:
    """AIC, ΔAIC, residual RMS and its unit, the floor, the parameters: a row's figures."""
    unit = shown_unit("dB" if fit.target == "psd" else "V²")
    return [fit.aic, delta_aic, fit.residual_rms, unit, _floor(fit), params_text(fit)]
