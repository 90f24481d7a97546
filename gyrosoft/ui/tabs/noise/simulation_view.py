"""The shaping filter of the model drawn (task 13) and a random component simulated by its exact
discrete equivalent (task 14): overlaid on the measured one, their ACFs and PSDs side by side.
"""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QHBoxLayout, QLabel, QPushButton, QSplitter, QVBoxLayout, QWidget

from gyrosoft.analysis.noise.shaping import ShapingFilter
from gyrosoft.studies.noise import NoiseResult, SimulatedComponent
from gyrosoft.ui.language import fill, translated
from gyrosoft.ui.tabs.noise import curves
from gyrosoft.ui.tabs.noise.figure import ExportPlace, PlotPanel
from gyrosoft.ui.tabs.noise.text import count, problem_text

MEASURED = "#1f77b4"
SIMULATED = "#2ca02c"
MODEL = "#d62728"


def equation_text(shaping: ShapingFilter) -> str:
    """The filter's equation in the interface's language (a result stored before equations were
    messages: its English)."""
    return translated(shaping.equation_message) if shaping.equation_message else shaping.equation


class SimulationView(QWidget):
    def __init__(self, place: ExportPlace, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("view_simulation")
        self.equation = QLabel(objectName="shaping_equation", wordWrap=True)
        self.equation.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.again = QPushButton(self.tr("Simulate again"), objectName="simulate_again")
        self.status = QLabel(objectName="simulation_status", wordWrap=True)
        self.time = PlotPanel(
            "simulated_time",
            self.tr("Measured and simulated (task 14)"),
            self.tr("time from the first sample, s"),
            self.tr("signal − mean, V"),
            place,
        )
        self.acf = PlotPanel(
            "simulated_acf", self.tr("Their ACFs"), self.tr("lag, s"), self.tr("K(τ), V²"), place
        )
        self.psd = PlotPanel(
            "simulated_psd",
            self.tr("Their PSDs"),
            self.tr("frequency, Hz"),
            self.tr("PSD, V²/Hz"),
            place,
            log_x=True,
            log_y=True,
        )
        for panel in (self.time, self.acf, self.psd):
            panel.add_curve("measured", self.tr("measured"), MEASURED, width=1)
            panel.add_curve("simulated", self.tr("simulated"), SIMULATED, width=1)
        self.acf.add_curve("model", self.tr("model (exact)"), MODEL, width=2, dash=True)
        self.psd.add_curve("model", self.tr("model (expected Welch)"), MODEL, width=2, dash=True)
        head = QHBoxLayout()
        head.addWidget(self.equation, 1)
        head.addWidget(self.again)
        pair = QSplitter(Qt.Orientation.Horizontal)
        pair.addWidget(self.acf)
        pair.addWidget(self.psd)
        split = QSplitter(Qt.Orientation.Vertical)
        split.addWidget(self.time)
        split.addWidget(pair)
        split.setSizes([400, 500])
        layout = QVBoxLayout(self)
        layout.setContentsMargins(4, 4, 4, 4)
        layout.addLayout(head)
        layout.addWidget(self.status)
        layout.addWidget(split, 1)

    def panels(self) -> list[PlotPanel]:
        return [self.time, self.acf, self.psd]

    def clear(self) -> None:
        self.equation.setText("")
        self.status.setText("")
        self.again.setEnabled(False)
        for panel in self.panels():
            panel.clear()

    def show_filter(self, model: str | None, shaping: ShapingFilter | None) -> None:
        if shaping is None:
            self.equation.setText(self.tr("Shaping filter: no model to shape."))
            self.again.setEnabled(False)
            return
        order = {0: self.tr("no dynamics"), 1: self.tr("first order"), 2: self.tr("second order")}
        if not shaping.valid:
            reason = problem_text(shaping.problem) if shaping.problem else equation_text(shaping)
            self.equation.setText(fill(self.tr("<b>Shaping filter of {0}: invalid.</b> {1}"), model, reason))
        else:
            kind = order.get(shaping.order, self.tr("no finite-order filter"))
            self.equation.setText(
                fill(
                    self.tr("<b>Shaping filter of {0}</b> ({1}; w(t) white noise of unit intensity):<br>{2}"),
                    model,
                    kind,
                    equation_text(shaping),
                )
            )
        self.again.setEnabled(shaping.valid)

    def show_waiting(self, text: str) -> None:
        self.status.setText(text)
        for panel in self.panels():
            for key in panel.curves:
                if key != "measured":
                    panel.set_curve(key, None, None)

    def show_simulation(
        self,
        result: NoiseResult,
        model: str,
        sim: SimulatedComponent,
        measured: np.ndarray | None,
        model_acf: np.ndarray,
        seed: int,
    ) -> None:
        """Draw the simulated component over the *measured* excerpt (signal − mean) and their
        ACFs and Welch PSDs, with the model's exact ACF (*model_acf*, at the measured ACF's lags)
        and expected Welch estimate."""
        fs = result.data.sample_rate_hz
        have = measured is not None and measured.size > 0
        k = min(sim.volts.size, measured.size if have else 2000)
        t = np.arange(k) / fs
        self.time.set_curve("measured", t if have else None, measured[:k] if have else None)
        self.time.set_curve("simulated", t, sim.volts[:k])
        self.acf.set_curve("measured", result.acf.lags_s, result.acf.biased_v2)
        self.acf.set_curve("simulated", sim.acf.lags_s, sim.acf.biased_v2)
        self.acf.set_curve("model", np.arange(model_acf.size) / fs, model_acf)
        self.psd.set_curve("measured", *curves.spectrum_curve(result.welch, False))
        self.psd.set_curve("simulated", *curves.spectrum_curve(sim.welch, False))
        self.psd.set_curve("model", *(curves.model_spectrum(result, model, False) or (None, None)))
        self.status.setText(
            fill(
                self.tr(
                    "{0} samples simulated (seed {1}) by the exact discrete equivalent of the {2} filter; "
                    "ACF and Welch PSD computed as the measured ones (biased ACF; {3}-sample frames)."
                ),
                count(sim.volts.size),
                seed,
                model,
                count(sim.welch.segment_samples),
            )
        )
        self.time.caption.setText(
            fill(self.tr("The first {0} samples of each."), count(k))
            if have
            else fill(
                self.tr("The first {0} simulated samples (the measured recording is not available)."),
                count(k),
            )
        )
        for panel in self.panels():
            panel.fit_view()
