"""The Allan deviation: log-log with its confidence band, the slope lines of the noise terms
read off it, and the terms and values as tables.
"""

from __future__ import annotations

import math

import pyqtgraph as pg
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QSplitter, QVBoxLayout, QWidget

from gyrosoft.analysis.noise.allan import AllanDeviation, NoiseTerm, term_line
from gyrosoft.studies.noise import NoiseResult
from gyrosoft.ui.language import fill
from gyrosoft.ui.shown import shown_unit
from gyrosoft.ui.tabs.noise.figure import ExportPlace, PlotPanel
from gyrosoft.ui.tabs.noise.tables import TablePanel
from gyrosoft.ui.tabs.noise.text import DASH, count, fmt

MEASURED = "#1f77b4"
TERM_COLOURS = {
    "quantisation": "#9467bd",
    "vrw": "#d62728",
    "bias_instability": "#2ca02c",
    "acceleration_random_walk": "#ff7f0e",
}
UNIT_NAMES = {"g": "g", "mg": "mg", "m/s2": "m/s²"}


class AllanView(QWidget):
    def __init__(self, place: ExportPlace, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("view_allan")
        self.plot = PlotPanel(
            "allan",
            self.tr("Allan deviation (overlapping)"),
            self.tr("τ, s"),
            self.tr("σ(τ), V"),
            place,
            log_x=True,
            log_y=True,
            legend_at="bottom left",
        )
        self.plot.add_curve("low", self.tr("confidence interval"), "#9ecae1", width=1)
        self.plot.add_curve("high", "", "#9ecae1", width=1, legend=False)
        self.band = pg.FillBetweenItem(
            self.plot.curves["low"], self.plot.curves["high"], brush=(158, 202, 225, 90)
        )
        self.plot.item.addItem(self.band)
        self.plot.add_curve("adev", self.tr("σ(τ)"), MEASURED, width=2, symbol="o")
        for key, colour in TERM_COLOURS.items():
            self.plot.add_curve(key, key, colour, width=1.5, dash=True)
        self.terms = TablePanel("allan_terms", self.tr("Noise terms read off (IEEE 952)"), place)
        self.values = TablePanel("allan_values", self.tr("Allan deviation values"), place)
        tables = QSplitter(Qt.Orientation.Horizontal)
        tables.addWidget(self.terms)
        tables.addWidget(self.values)
        tables.setSizes([600, 400])
        split = QSplitter(Qt.Orientation.Vertical)
        split.addWidget(self.plot)
        split.addWidget(tables)
        split.setSizes([600, 300])
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(split)

    def clear(self) -> None:
        self.plot.clear()
        self.terms.fill([], [])
        self.values.fill([], [])

    def show_result(self, result: NoiseResult) -> None:
        a = result.allan
        if a is None:
            self.clear()
            self.plot.caption.setText(self.tr("No Allan deviation in this result (it was not asked for)."))
            return
        tau = a.tau_s
        self.plot.set_curve("adev", tau, a.adev_v)
        self.plot.set_curve(
            "low", tau, a.adev_low_v, fill(self.tr("{0} % confidence interval"), fmt(100 * a.confidence, 3))
        )
        self.plot.set_curve("high", tau, a.adev_high_v)
        for term in a.terms:
            line = term_line(term, tau)
            self.plot.set_curve(term.key, *(line or (None, None)), self._term_name(term))
        self.plot.caption.setText(
            fill(
                self.tr(
                    "{0} of {1} samples in {2} gap-free run(s) (no difference spans a gap); {3} τ; "
                    "intervals from the equivalent degrees of freedom of NIST SP 1065 for the noise type "
                    "found at each τ."
                ),
                count(a.n_samples_used),
                count(result.stats.n_samples),
                count(a.n_runs_used),
                self.tr("octave")
                if a.taus == "octave"
                else self.tr("dense")
                if a.taus == "dense"
                else a.taus,
            )
        )
        self.plot.fit_view()
        self._fill_terms(a)
        self._fill_values(a)

    def _term_name(self, term: NoiseTerm) -> str:
        names = {
            "quantisation": self.tr("quantisation Q"),
            "vrw": self.tr("velocity random walk N"),
            "bias_instability": self.tr("bias instability B"),
            "acceleration_random_walk": self.tr("acceleration random walk K"),
        }
        relation = "≤" if term.upper_bound else "="
        return f"{names.get(term.key, term.name)} {relation} {fmt(term.value, 4)} {shown_unit(term.unit)}"

    def _table_name(self, term: NoiseTerm) -> str:
        names = {
            "quantisation": self.tr("quantisation noise"),
            "vrw": self.tr("velocity random walk"),
            "bias_instability": self.tr("bias instability"),
            "acceleration_random_walk": self.tr("acceleration random walk"),
        }
        return names.get(term.key, term.name)

    def _fill_terms(self, a: AllanDeviation) -> None:
        factors = a.units.factors() if a.units is not None else {}
        headers = [self.tr("Term"), self.tr("Value"), self.tr("Unit")]
        headers += [fill(self.tr("in {0}"), UNIT_NAMES.get(u, u)) for u in factors]
        headers += [
            self.tr("Slope"),
            self.tr("Read at τ, s"),
            self.tr("From τ, s"),
            self.tr("To τ, s"),
            self.tr("Points"),
        ]
        rows = []
        for t in a.terms:
            value = ("≤ " if t.upper_bound else "") + fmt(t.value, 5) if math.isfinite(t.value) else DASH
            converted = [
                f"{fmt(t.value * f, 5)} {shown_unit(t.unit.replace('V', UNIT_NAMES.get(u, u), 1))}"
                if math.isfinite(t.value)
                else DASH
                for u, f in factors.items()
            ]
            rows.append(
                [
                    self._table_name(t),
                    value,
                    shown_unit(t.unit),
                    *converted,
                    t.slope,
                    t.read_at_tau_s if math.isfinite(t.value) else DASH,  # not found: read nowhere
                    t.tau_range_s[0],
                    t.tau_range_s[1],
                    t.points,
                ]
            )
        self.terms.fill(headers, rows)

    def _fill_values(self, a: AllanDeviation) -> None:
        rows = [
            [float(t), int(m), float(s), float(lo), float(hi), float(e), int(al), int(n)]
            for t, m, s, lo, hi, e, al, n in zip(
                a.tau_s, a.m, a.adev_v, a.adev_low_v, a.adev_high_v, a.edf, a.alpha, a.n_terms, strict=True
            )
        ]
        self.values.fill(
            [
                self.tr("τ, s"),
                self.tr("m"),
                self.tr("σ, V"),
                self.tr("low, V"),
                self.tr("high, V"),
                self.tr("EDF"),
                self.tr("noise α"),
                self.tr("differences"),
            ],
            rows,
        )
