"""Statistics of the random component (manual tasks 6–8): the figures in every unit, the
histogram of the error with the normal density over it, and the normality test.

The result is in volts; the channel table's unit (value = scale·volts + offset) is shown beside
them when it is not volts, and g, mg and m/s² when the analysis had a scale factor (a channel
in g, or a calibration).
"""

from __future__ import annotations

import numpy as np
from PySide6.QtWidgets import QHBoxLayout, QLabel, QVBoxLayout, QWidget

from gyrosoft.channels import ChannelSpec
from gyrosoft.studies.noise import NoiseResult
from gyrosoft.ui.language import fill
from gyrosoft.ui.shown import shown_unit
from gyrosoft.ui.tabs.noise.figure import ExportPlace, PlotPanel
from gyrosoft.ui.tabs.noise.tables import TablePanel
from gyrosoft.ui.tabs.noise.text import count, fmt, problem_text

MEASURED = "#1f77b4"
MODEL = "#d62728"
UNIT_NAMES = {"g": "g", "mg": "mg", "m/s2": "m/s²"}


def channel_unit_column(spec: ChannelSpec | None) -> bool:
    """Whether the channel's own unit says something the V and g columns do not."""
    return spec is not None and not spec.is_volts and not (spec.unit == "g" and spec.offset == 0.0)


def in_channel_unit(spec: ChannelSpec, values: dict[str, float]) -> dict[str, float]:
    """Mean, min and max through value = scale·V + offset; spreads through |scale| only."""
    lo, hi = sorted((float(spec.value(values["min"])), float(spec.value(values["max"]))))
    return {
        "mean": float(spec.value(values["mean"])),
        "std": abs(spec.scale) * values["std"],
        "rms_instability": abs(spec.scale) * values["rms_instability"],
        "min": lo,
        "max": hi,
    }


class StatsView(QWidget):
    def __init__(self, place: ExportPlace, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("view_statistics")
        self.table = TablePanel("statistics", self.tr("Statistics (tasks 6–8)"), place, compact=True)
        self.details = QLabel(objectName="statistics_details", wordWrap=True)
        self.details.setMinimumWidth(140)
        self.histogram = PlotPanel(
            "histogram",
            self.tr("Histogram of the error (task 8)"),
            self.tr("error (signal − mean), V"),
            self.tr("probability density, 1/V"),
            place,
        )
        self.histogram.add_curve("counts", self.tr("measured"), MEASURED, width=1)
        self.histogram.add_curve("normal", self.tr("normal density"), MODEL, width=2)
        top = QHBoxLayout()
        top.addWidget(self.table, 3)
        top.addWidget(self.details, 2)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addLayout(top)
        layout.addWidget(self.histogram, 1)

    def clear(self) -> None:
        self.table.fill([], [])
        self.details.setText("")
        self.histogram.clear()

    def show_result(self, result: NoiseResult, spec: ChannelSpec | None) -> None:
        s = result.stats
        values = s.values_v()
        columns: list[tuple[str, dict[str, float]]] = [(shown_unit("V"), values)]
        if channel_unit_column(spec):
            columns.append((shown_unit(spec.unit) or self.tr("value"), in_channel_unit(spec, values)))
        for unit, converted in s.in_units().items():
            columns.append((UNIT_NAMES.get(unit, unit), converted))
        labels = {
            "mean": self.tr("Mean"),
            "std": self.tr("Standard deviation (N − 1)"),
            "rms_instability": self.tr("RMS instability (N)"),
            "min": self.tr("Minimum"),
            "max": self.tr("Maximum"),
        }
        rows = [[label, *(c[1][key] for c in columns)] for key, label in labels.items()]
        self.table.fill([self.tr("Figure"), *(c[0] for c in columns)], rows)
        self.details.setText(self._details(result, spec))
        h = s.histogram
        self.histogram.set_steps("counts", h.edges_v, h.density_per_v, MEASURED)
        if h.edges_v.size and s.std_v > 0:
            x = np.linspace(h.edges_v[0], h.edges_v[-1], 400)
            pdf = np.exp(-0.5 * (x / s.std_v) ** 2) / (s.std_v * np.sqrt(2 * np.pi))
            self.histogram.set_curve(
                "normal", x, pdf, fill(self.tr("normal, mean 0, σ = {0} V"), fmt(s.std_v, 4))
            )
        else:
            self.histogram.set_curve("normal", None, None)
        self.histogram.caption.setText(
            fill(self.tr("All {0} samples of the span, {1} bins."), count(s.n_samples), count(h.counts.size))
        )
        self.histogram.fit_view()

    def _details(self, result: NoiseResult, spec: ChannelSpec | None) -> str:
        d, s = result.data, result.stats
        lines = [
            fill(
                self.tr(
                    "{0} samples from {1} s to {2} s at {3} S/s; {4} lost in gaps; {5} gap-free segment(s), "
                    "the longest {6} samples."
                ),
                count(d.samples_in_span),
                fmt(d.span_s[0], 6),
                fmt(d.span_s[1], 6),
                fmt(d.sample_rate_hz, 6),
                count(d.samples_lost),
                count(d.segments),
                count(d.longest_segment),
            )
        ]
        n = s.normality
        if n is None:
            lines.append(self.tr("Normality: not tested (fewer than 20 samples)."))
        else:
            verdict = (
                fill(self.tr("not rejected at the {0} % level"), fmt(100 * n.level, 3))
                if n.normal
                else fill(self.tr("rejected at the {0} % level"), fmt(100 * n.level, 3))
            )
            lines.append(
                fill(
                    self.tr(
                        "Normality ({0}): statistic {1}, p = {2}: {3}; skewness {4}, excess kurtosis {5}. "
                        "The test assumes independent samples: correlated noise and the ADC's steps make it "
                        "reject more readily."
                    ),
                    n.test,
                    fmt(n.statistic, 4),
                    fmt(n.p_value, 3),
                    verdict,
                    fmt(n.skewness, 3),
                    fmt(n.excess_kurtosis, 3),
                )
            )
        if s.units is None:
            lines.append(
                self.tr("g, mg and m/s² need a scale factor: set the channel's unit to g (Channels…).")
            )
        else:
            lines.append(
                fill(
                    self.tr("In g with K = {0} V/g and local g = {1} m/s² (no bias removed)."),
                    fmt(s.units.scale_v_per_g, 6),
                    fmt(s.units.local_g_m_s2, 6),
                )
            )
        lines += [problem_text(p) for p in result.notes]
        return "<br>".join(lines)
