"""The autocorrelation (task 9) and the power spectral density (task 10), each with the chosen
model drawn over it, the data each used, and — for the spectrum — its convention, the Parseval
check and the live curve of the recording being made.
"""

from __future__ import annotations

from PySide6.QtWidgets import QCheckBox, QComboBox, QLabel, QVBoxLayout, QWidget

from gyrosoft.analysis.noise.spectrum import Spectrum
from gyrosoft.studies.noise import NoiseResult
from gyrosoft.ui.language import fill
from gyrosoft.ui.tabs.noise import curves
from gyrosoft.ui.tabs.noise.figure import ExportPlace, PlotPanel
from gyrosoft.ui.tabs.noise.text import count, fmt

MEASURED = "#1f77b4"
PERIODOGRAM = "#a8a8a8"
MODEL = "#d62728"
LIVE = "#ff7f0e"


class CorrelationView(QWidget):
    def __init__(self, place: ExportPlace, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("view_correlation")
        self.result: NoiseResult | None = None
        self.model: str | None = None
        self.plot = PlotPanel(
            "acf", self.tr("Autocorrelation (task 9)"), self.tr("lag, s"), self.tr("K(τ), V²"), place
        )
        self.estimator = QComboBox(objectName="acf_estimator")
        self.estimator.addItem(self.tr("Biased: sums / N"), "biased")
        self.estimator.addItem(self.tr("Unbiased: sums / (N − k)"), "unbiased")
        self.estimator.currentIndexChanged.connect(self._redraw)
        self.plot.options.addWidget(self.estimator)
        self.plot.add_curve("measured", self.tr("measured"), MEASURED)
        self.plot.add_curve("model", self.tr("model"), MODEL, width=2, dash=True)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(self.plot)

    def clear(self) -> None:
        self.result = None
        self.plot.clear()

    def show_result(self, result: NoiseResult, model: str | None) -> None:
        self.result, self.model = result, model
        self._redraw()
        self.plot.fit_view()

    def _redraw(self) -> None:
        r = self.result
        if r is None or r.acf is None:
            self.plot.clear()
            if r is not None:
                self.plot.caption.setText(
                    self.tr("No autocorrelation in this result (spectra were not asked for).")
                )
            return
        acf = r.acf
        values = acf.biased_v2 if self.estimator.currentData() == "biased" else acf.unbiased_v2
        self.plot.set_curve("measured", acf.lags_s, values, self.estimator.currentText())
        drawn = curves.model_acf(r, self.model) if self.model else None
        if drawn is None:
            self.plot.set_curve("model", None, None)
        else:
            self.plot.set_curve("model", *drawn, fill(self.tr("{0}, fitted to the ACF"), self.model))
        self.plot.caption.setText(
            fill(
                self.tr(
                    "Products within each of {0} gap-free segment(s), {1} samples, about their mean {2} V; "
                    "lags 0 … {3} s ({4} lags)."
                ),
                count(acf.n_segments),
                count(acf.n_samples),
                fmt(acf.mean_v, 6),
                fmt(acf.max_lag / acf.sample_rate_hz, 4),
                count(acf.max_lag + 1),
            )
        )


class SpectrumView(QWidget):
    def __init__(self, place: ExportPlace, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("view_spectrum")
        self.result: NoiseResult | None = None
        self.model: str | None = None
        self.live: Spectrum | None = None
        self.plot = PlotPanel(
            "psd",
            self.tr("Power spectral density (task 10)"),
            self.tr("frequency, Hz"),
            self.tr("PSD, V²/Hz"),
            place,
            log_x=True,
            log_y=True,
        )
        self.density = QComboBox(objectName="psd_density")
        self.density.addItem(self.tr("PSD, V²/Hz"), "psd")
        self.density.addItem(self.tr("ASD, V/√Hz"), "asd")
        self.show_welch = QCheckBox(self.tr("Welch"), objectName="show_welch", checked=True)
        self.show_periodogram = QCheckBox(self.tr("Periodogram"), objectName="show_periodogram", checked=True)
        for w in (self.density, self.show_welch, self.show_periodogram):
            self.plot.options.addWidget(w)
        self.density.currentIndexChanged.connect(self._redraw)
        self.show_welch.toggled.connect(self._redraw)
        self.show_periodogram.toggled.connect(self._redraw)
        self.plot.add_curve("periodogram", self.tr("periodogram"), PERIODOGRAM, width=1)
        self.plot.add_curve("welch", self.tr("Welch"), MEASURED)
        self.plot.add_curve("model", self.tr("model"), MODEL, width=2, dash=True)
        self.plot.add_curve("live", self.tr("live"), LIVE)
        self.convention = QLabel(objectName="psd_convention", wordWrap=True)
        self.parseval = QLabel(objectName="psd_parseval", wordWrap=True)
        self.live_label = QLabel(objectName="psd_live", wordWrap=True)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(self.plot, 1)
        for label in (self.convention, self.parseval, self.live_label):
            layout.addWidget(label)
        self._label_axis()

    @property
    def asd(self) -> bool:
        return self.density.currentData() == "asd"

    def clear(self) -> None:
        self.result = None
        for key in ("periodogram", "welch", "model"):
            self.plot.set_curve(key, None, None)
        self.plot.caption.setText("")
        self.parseval.setText("")

    def show_result(self, result: NoiseResult, model: str | None) -> None:
        self.result, self.model = result, model
        self._redraw()
        self.plot.fit_view()

    def show_live(self, spectrum: Spectrum | None, text: str) -> None:
        """The live estimate of the recording being made (None: hide it), and what it used."""
        self.live = spectrum
        self.live_label.setText(text)
        self._draw_live()

    def _label_axis(self) -> None:
        if self.asd:
            self.plot.set_axis_label("left", self.tr("ASD, V/√Hz"))
            self.convention.setText(
                self.tr(
                    "Amplitude spectral density: the square root of the one-sided PSD, in V/√Hz "
                    "(for white noise the Allan deviation at τ = 1 s is ASD/√2)."
                )
            )
        else:
            self.plot.set_axis_label("left", self.tr("PSD, V²/Hz"))
            self.convention.setText(
                self.tr(
                    "One-sided power spectral density in V²/Hz on 0 … fs/2: its integral is the variance "
                    "(the two-sided density is half of it on −fs/2 … fs/2)."
                )
            )

    def _draw_live(self) -> None:
        if self.live is None:
            self.plot.set_curve("live", None, None)
        else:
            self.plot.set_curve("live", *curves.spectrum_curve(self.live, self.asd))

    def _redraw(self) -> None:
        self._label_axis()
        self._draw_live()
        r = self.result
        if r is None or r.welch is None:
            for key in ("periodogram", "welch", "model"):
                self.plot.set_curve(key, None, None)
            if r is not None:
                self.plot.caption.setText(self.tr("No spectrum in this result (spectra were not asked for)."))
            return
        w, p = r.welch, r.periodogram
        shown_p = p is not None and self.show_periodogram.isChecked()
        self.plot.set_curve("periodogram", *(curves.spectrum_curve(p, self.asd) if shown_p else (None, None)))
        shown_w = self.show_welch.isChecked()
        self.plot.set_curve("welch", *(curves.spectrum_curve(w, self.asd) if shown_w else (None, None)))
        drawn = curves.model_spectrum(r, self.model, self.asd) if self.model else None
        self.plot.set_curve(
            "model",
            *(drawn or (None, None)),
            fill(self.tr("{0}, fitted (expected Welch estimate)"), self.model),
        )
        self.plot.caption.setText(self._used(r))
        self.parseval.setText(self._parseval(r))

    def _used(self, r: NoiseResult) -> str:
        w, p = r.welch, r.periodogram
        text = fill(
            self.tr(
                "Welch: {0} frames of {1} samples ({2} window, {3} % overlap) from {4} of {5} samples in {6} "
                "gap-free segment(s); ν ≈ {7} degrees of freedom; resolution {8} Hz."
            ),
            count(w.frames),
            count(w.segment_samples),
            w.window,
            fmt(100 * w.overlap, 3),
            count(w.n_samples_used),
            count(r.stats.n_samples),
            count(w.n_segments_used),
            fmt(w.dof, 4),
            fmt(w.resolution_hz, 4),
        )
        if p is None:
            return text + " " + self.tr("Periodogram: left out for so long a record (Welch's stands).")
        return (
            text
            + " "
            + fill(
                self.tr("Periodogram: {0} samples, pooled over {1} segment(s)."),
                count(p.n_samples_used),
                count(p.n_segments_used),
            )
        )

    def _parseval(self, r: NoiseResult) -> str:
        parts = []
        for label, s in ((self.tr("Welch"), r.welch), (self.tr("periodogram"), r.periodogram)):
            if s is not None:
                parts.append(
                    fill(
                        self.tr("{0}: area {1} V², variance {2} V², ratio {3}"),
                        label,
                        fmt(s.area_v2, 5),
                        fmt(s.variance_v2, 5),
                        fmt(s.parseval_ratio, 5),
                    )
                )
        return self.tr("Parseval check (area = variance): ") + "; ".join(parts) + "."
