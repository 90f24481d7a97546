"""The tab's controls: what to analyse (channel, span), how (Welch frame, window, overlap, ACF
lags, Allan τ, confidence), the manual's task recording and the live spectrum.

The form only turns widgets into :class:`NoiseParams` and plain numbers; the tab acts on them.
"""

from __future__ import annotations

from dataclasses import dataclass

from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QDoubleSpinBox,
    QFormLayout,
    QGroupBox,
    QLabel,
    QPushButton,
    QSpinBox,
    QVBoxLayout,
    QWidget,
)

from gyrosoft.analysis.noise.stats import Units
from gyrosoft.studies.noise import NoiseParams

WINDOWS = ("hann", "hamming", "blackman", "blackmanharris", "flattop", "boxcar")
MAX_SEGMENT = 1 << 22
#: The periodogram of a longer span is left out (Welch's stands): its bins, hundreds of thousands
#: of numbers, would make the result kept in the session megabytes of JSON, which cannot be written
#: or read without holding up the window.
PERIODOGRAM_MAX_SAMPLES = 1 << 17


@dataclass(frozen=True)
class TaskPlan:
    """The manual's task recording: its length and sample period."""

    length_s: float = 5.0
    period_ms: float = 10.0


def _form(box: QGroupBox) -> QFormLayout:
    """A form whose fields go under their labels when the column is narrow."""
    form = QFormLayout(box)
    form.setRowWrapPolicy(QFormLayout.RowWrapPolicy.WrapLongRows)
    form.setFieldGrowthPolicy(QFormLayout.FieldGrowthPolicy.AllNonFixedFieldsGrow)
    return form


def _narrow(combo: QComboBox, characters: int = 12) -> QComboBox:
    """A combo box as wide as *characters*, whatever its longest item (a channel's name …)."""
    combo.setSizeAdjustPolicy(QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
    combo.setMinimumContentsLength(characters)
    return combo


def _spin(low: float, high: float, value: float, decimals: int, suffix: str, name: str) -> QDoubleSpinBox:
    box = QDoubleSpinBox(objectName=name, decimals=decimals, suffix=suffix)
    box.setRange(low, high)
    box.setValue(value)
    return box


class NoiseForm(QWidget):
    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("noise_form")
        # --- what ---
        self.channel = _narrow(QComboBox(objectName="noise_channel"))
        self.use_span = QCheckBox(self.tr("Only the span selected"), objectName="noise_use_span")
        self.use_span.setToolTip(
            self.tr("The span selected on the Acquisition tab's plot: between the cursors, or in view")
        )
        self.use_span.setChecked(True)
        self.span_label = QLabel(objectName="noise_span", wordWrap=True)
        self.analyse = QPushButton(self.tr("Analyse"), objectName="noise_analyse")
        self.analyse.setDefault(True)
        self.cancel = QPushButton(self.tr("Cancel"), objectName="noise_cancel", enabled=False)
        self.status = QLabel(objectName="noise_status", wordWrap=True)
        what = QGroupBox(self.tr("Data"))
        form = _form(what)
        form.addRow(self.tr("Channel:"), self.channel)
        form.addRow(self.use_span)
        form.addRow(self.span_label)
        # --- how ---
        self.segment = QSpinBox(objectName="noise_segment", specialValueText=self.tr("automatic"))
        self.segment.setRange(0, MAX_SEGMENT)
        self.segment.setSingleStep(256)
        self.window = QComboBox(objectName="noise_window")
        self.window.addItems(WINDOWS)
        self.overlap = _spin(0, 90, 50, 0, " %", "noise_overlap")
        self.acf_lag = _spin(0, 1e6, 0, 3, " s", "noise_acf_lag")
        self.acf_lag.setSpecialValueText(self.tr("automatic"))
        self.taus = QComboBox(objectName="noise_taus")
        self.taus.addItem(self.tr("octave"), "octave")
        self.taus.addItem(self.tr("dense, 10 a decade"), "dense")
        self.taus.setToolTip(self.tr("Octave: τ of 1, 2, 4 … samples; dense: 10 τ per decade"))
        self.confidence = _spin(50, 99.9, 68.3, 1, " %", "noise_confidence")
        how = QGroupBox(self.tr("Settings"))
        form = _form(how)
        form.addRow(self.tr("Welch frame:"), self.segment)
        form.addRow(self.tr("Window:"), self.window)
        form.addRow(self.tr("Overlap:"), self.overlap)
        form.addRow(self.tr("ACF lags up to:"), self.acf_lag)
        form.addRow(self.tr("Allan τ:"), self.taus)
        form.addRow(self.tr("Confidence:"), self.confidence)
        # --- the manual's task ---
        self.task_length = _spin(0.1, 3600, 5, 1, " s", "task_length")
        self.task_period = _spin(0.01, 1000, 10, 2, " ms", "task_period")
        self.task_record = QPushButton(self.tr("Record and analyse"), objectName="task_record")
        task = QGroupBox(self.tr("Record for the task"))
        form = _form(task)
        form.addRow(self.tr("Length:"), self.task_length)
        form.addRow(self.tr("Sample period:"), self.task_period)
        form.addRow(self.task_record)
        hint = QLabel(
            self.tr("At the head's current position; your acquisition settings come back afterwards."),
            wordWrap=True,
        )
        hint.setStyleSheet("color: #555;")
        form.addRow(hint)
        # --- live ---
        self.live = QCheckBox(self.tr("Follow the recording"), objectName="live_follow")
        self.live.setToolTip(self.tr("Welch's estimate of the last seconds of the recording being made"))
        self.live_seconds = _spin(0.5, 3600, 10, 1, " s", "live_seconds")
        live = QGroupBox(self.tr("Live spectrum"))
        form = _form(live)
        form.addRow(self.live)
        form.addRow(self.tr("The last:"), self.live_seconds)
        # --- stored ---
        self.stored = _narrow(QComboBox(objectName="noise_stored"))
        self.delete = QPushButton(self.tr("Delete"), objectName="noise_delete", enabled=False)
        kept = QGroupBox(self.tr("Kept in the session"))
        form = _form(kept)
        form.addRow(self.stored)
        form.addRow(self.delete)

        layout = QVBoxLayout(self)
        layout.setContentsMargins(4, 4, 4, 4)
        layout.addWidget(what)
        layout.addWidget(how)
        layout.addWidget(self.analyse)
        layout.addWidget(self.cancel)
        layout.addWidget(self.status)
        layout.addWidget(task)
        layout.addWidget(live)
        layout.addWidget(kept)
        layout.addStretch(1)

    def params(self, units: Units | None) -> NoiseParams:
        return NoiseParams(
            welch_segment=self.segment.value() or None,
            welch_window=self.window.currentText(),
            welch_overlap=self.overlap.value() / 100.0,
            acf_max_lag_s=self.acf_lag.value() or None,
            units=units,
            allan_taus=self.taus.currentData(),
            confidence=self.confidence.value() / 100.0,
            periodogram_max_samples=PERIODOGRAM_MAX_SAMPLES,
        )

    def task(self) -> TaskPlan:
        return TaskPlan(self.task_length.value(), self.task_period.value())

    def set_task(self, plan: TaskPlan) -> None:
        self.task_length.setValue(plan.length_s)
        self.task_period.setValue(plan.period_ms)
