"""A calibration drawn: the residual of every position (outliers in red, ±2σ dashed) and the
output against the input a = cos δ cos h with the fitted line; the frequency check's amplitude
ratio against frequency with the 1/√2 line and the −3 dB frequency."""

from __future__ import annotations

import math

import numpy as np

from gyrosoft.analysis.calibration.bandwidth import BandwidthResult
from gyrosoft.studies.calibration import CalibrationRun
from gyrosoft.ui.tabs.calibration.figure import Figure
from gyrosoft.ui.tabs.calibration.result_content import ResultText

POINTS, OUTLIERS, LINE, BAND, MARK = "#1f77b4", "#d62728", "#2ca02c", "#888888", "#9467bd"


class CalibrationFigure(Figure):
    def caption(self) -> str:
        return self.tr("Residuals: dashed ±2σ, outliers in red. Output: the positions and the fitted line.")

    def __init__(self, parent=None) -> None:
        super().__init__(parent)
        self.setObjectName("calibration_plots")
        self.text = ResultText(self)
        residuals = self.tr("Residuals per position")
        self.add_panel(0, 0, residuals, self.tr("Position"), self.tr("Residual, mV"))
        line = self.tr("Output against input")
        self.add_panel(0, 1, line, self.tr("a = cos δ cos h, g"), self.tr("U, V"))
        self.zero = self.add_curve(0, BAND)
        self.band_hi = self.add_curve(0, BAND, dashed=True)
        self.band_lo = self.add_curve(0, BAND, dashed=True)
        self.residuals = self.add_curve(0, POINTS, line=False, markers=True)
        self.outliers = self.add_curve(0, OUTLIERS, line=False, markers=True, size=10)
        self.line = self.add_curve(1, LINE)
        self.points = self.add_curve(1, POINTS, line=False, markers=True)

    def show_run(self, run: CalibrationRun | None) -> None:
        items = (self.zero, self.band_hi, self.band_lo, self.residuals, self.outliers, self.line, self.points)
        if run is None:
            for item in items:
                item.setData([], [])
            return
        res = self.text.residuals(run)
        x = res.position
        span = np.array([x.min() - 0.5, x.max() + 0.5]) if x.size else np.array([0.0, 1.0])
        self.zero.setData(span, np.zeros(2))
        if res.band_mv is not None and math.isfinite(res.band_mv):
            self.band_hi.setData(span, np.full(2, res.band_mv))
            self.band_lo.setData(span, np.full(2, -res.band_mv))
        else:
            self.band_hi.setData([], [])
            self.band_lo.setData([], [])
        self.residuals.setData(x[~res.outlier], res.residual_mv[~res.outlier])
        self.outliers.setData(x[res.outlier], res.residual_mv[res.outlier])
        ch = self.text.characteristic(run)
        self.line.setData(ch.line_g, ch.line_v)
        self.points.setData(ch.input_g, ch.output_v)
        for plot in self.panels:
            plot.enableAutoRange()


class BandwidthFigure(Figure):
    def caption(self) -> str:
        return self.tr("Dashed: the ratio 1/√2 and the required frequency; solid: the −3 dB frequency found.")

    def __init__(self, parent=None) -> None:
        super().__init__(parent)
        self.setObjectName("bandwidth_plot")
        self.add_panel(
            0,
            0,
            self.tr("Amplitude against frequency"),
            self.tr("Frequency, Hz"),
            self.tr("Ratio to the reference"),
        )
        self.half_power = self.add_curve(0, BAND, dashed=True)
        self.required = self.add_curve(0, OUTLIERS, dashed=True)
        self.f3db = self.add_curve(0, MARK)
        self.ratio = self.add_curve(0, POINTS, markers=True)

    def show_result(self, result: BandwidthResult | None) -> None:
        if result is None or not result.points:
            for item in (self.half_power, self.required, self.f3db, self.ratio):
                item.setData([], [])
            return
        f = np.array([p.freq_hz for p in result.points])
        ratio = np.array([p.ratio for p in result.points])
        top = max(1.1, float(np.max(ratio)) * 1.05)
        lo, hi = 0.0, max(float(f.max()), result.required_hz, result.f3db_hz or 0.0) * 1.05
        self.ratio.setData(f, ratio)
        self.half_power.setData([lo, hi], [1 / math.sqrt(2)] * 2)
        self.required.setData([result.required_hz] * 2, [0.0, top])
        if result.f3db_hz is not None:
            self.f3db.setData([result.f3db_hz] * 2, [0.0, top])
        else:
            self.f3db.setData([], [])
        self.panels[0].setRange(xRange=(lo, hi), yRange=(0.0, top), padding=0)
