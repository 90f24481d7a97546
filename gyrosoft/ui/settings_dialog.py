"""The Settings dialog: Step, Points, Channels, Gain, ADC input range, recording length.

Every edit re-validates the whole set (through :meth:`AcquisitionSettings.validate`), shows the
derived sample rate and period, puts every problem under its own field at once (a field that is
not a number does not hide what is wrong with the others), and keeps OK disabled until there are
none. Both ``.`` and ``,`` are accepted as the decimal mark. What the chosen device does not use
is disabled, with a tooltip saying why: a replayed file brings its own channels and rate.
"""

from __future__ import annotations

from dataclasses import replace

from PySide6.QtCore import QCoreApplication, QTimer
from PySide6.QtWidgets import (
    QComboBox,
    QDialog,
    QDialogButtonBox,
    QFormLayout,
    QGroupBox,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QSpinBox,
    QVBoxLayout,
    QWidget,
)

from gyrosoft.settings import CONTEXT, MAX_CHANNELS, RANGE_PRESETS, AcquisitionSettings, SettingError
from gyrosoft.ui.device_panel import ERROR_STYLE, DevicePanel, error_label, with_error
from gyrosoft.ui.language import fill, localized

__all__ = ["ERROR_STYLE", "FIELD_ERROR_STYLE", "SettingsDialog", "format_period", "format_rate", "translated"]

FIELD_ERROR_STYLE = "border: 1px solid #b00020;"


def translated(error: SettingError) -> str:
    """A validation message in the user's language."""
    return fill(QCoreApplication.translate(CONTEXT, error.text), **error.params)


def format_rate(rate_hz: float) -> str:
    return localized(f"{rate_hz:,.6g}".replace(",", " "))


def format_period(period_s: float) -> str:
    for unit, scale in (("s", 1.0), ("ms", 1e-3), ("µs", 1e-6)):
        if period_s >= scale:
            return f"{localized(f'{period_s / scale:.6g}')} {unit}"
    return f"{localized(f'{period_s / 1e-6:.3g}')} µs"


class SettingsDialog(QDialog):
    def __init__(
        self, settings: AcquisitionSettings, device_spec: str = "sim", parent: QWidget | None = None
    ) -> None:
        super().__init__(parent)
        self.setObjectName("settings_dialog")
        self.setWindowTitle(self.tr("Acquisition settings"))
        self._result = settings
        self.device = DevicePanel(device_spec)

        self.step = self._line("step_ms", f"{settings.step_ms:g}")
        self.points = self._line("points", str(settings.points))
        self.channels = QSpinBox(objectName="channels")
        self.channels.setRange(1, MAX_CHANNELS)
        self.channels.setValue(settings.channels)
        self.channels.valueChanged.connect(self._revalidate)
        self.gain = self._line("gain", f"{settings.gain:g}")
        self.range = QComboBox(objectName="range")
        for vmin, vmax in RANGE_PRESETS:
            self.range.addItem(fill(self.tr("{0:g} … {1:g} V"), vmin, vmax), (vmin, vmax))
        self.range.addItem(self.tr("Custom"), None)
        self.vmin = self._line("vmin", f"{settings.vmin:g}")
        self.vmax = self._line("vmax", f"{settings.vmax:g}")
        # (findData compares tuples by identity, so look the preset up by value)
        chosen = (settings.vmin, settings.vmax)
        preset = RANGE_PRESETS.index(chosen) if chosen in RANGE_PRESETS else self.range.count() - 1
        self.range.setCurrentIndex(preset)
        self.range.currentIndexChanged.connect(self._on_range)
        self.length = self._line("length_s", f"{settings.length_s:g}")
        self.derived = QLabel(objectName="derived")

        self.errors: dict[str, QLabel] = {}
        form = QFormLayout()
        form.addRow(self.tr("Step, ms:"), self._with_error("step_ms", self.step))
        form.addRow(self.tr("Points per step:"), self._with_error("points", self.points))
        form.addRow(self.tr("Sampling:"), self.derived)
        form.addRow(self.tr("Channels:"), self._with_error("channels", self.channels))
        form.addRow(self.tr("Gain:"), self._with_error("gain", self.gain))
        custom = QHBoxLayout()
        custom.addWidget(self.vmin)
        custom.addWidget(QLabel("…"))
        custom.addWidget(self.vmax)
        custom.addWidget(QLabel(self.tr("V")))
        self.custom_range = QWidget()
        self.custom_range.setLayout(custom)
        custom.setContentsMargins(0, 0, 0, 0)
        form.addRow(self.tr("ADC input range:"), self.range)
        form.addRow("", self._with_error("vmin", self.custom_range, also=("vmax",)))
        form.addRow(self.tr("Recording length, s:"), self._with_error("length_s", self.length))
        hint = QLabel(
            self.tr(
                "0 records until Stop. The gain is divided out: values are sensor volts. "
                "A replayed file brings its own channels and rate, and plays to its end."
            )
        )
        hint.setWordWrap(True)
        hint.setStyleSheet("color: palette(mid);")

        self.buttons = QDialogButtonBox(
            QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel
        )
        self.buttons.accepted.connect(self.accept)
        self.buttons.rejected.connect(self.reject)
        device_box = QGroupBox(self.tr("Device"))
        QVBoxLayout(device_box).addWidget(self.device)
        sampling_box = QGroupBox(self.tr("Sampling"))
        sampling = QVBoxLayout(sampling_box)
        sampling.addLayout(form)
        sampling.addWidget(hint)
        layout = QVBoxLayout(self)
        layout.addWidget(device_box)
        layout.addWidget(sampling_box)
        layout.addWidget(self.buttons)
        self._fields = (
            ("step_ms", self.step, float),
            ("points", self.points, int),
            ("gain", self.gain, float),
            ("vmin", self.vmin, float),
            ("vmax", self.vmax, float),
            ("length_s", self.length, float),
        )
        for _, edit, _ in self._fields:
            edit.textChanged.connect(self._revalidate)
        #: What a replayed file decides itself (disabled while Replay is chosen).
        self.sampling_fields: tuple[QWidget, ...] = (
            self.step,
            self.points,
            self.channels,
            self.gain,
            self.range,
            self.custom_range,
            self.length,
        )
        self.device.changed.connect(self._revalidate)
        self._on_range()

    # --- building ------------------------------------------------------------------------------
    def _line(self, name: str, text: str) -> QLineEdit:
        return QLineEdit(text, objectName=name)

    def _with_error(self, name: str, field: QWidget, also: tuple[str, ...] = ()) -> QWidget:
        label = error_label(f"error_{name}")
        for key in (name, *also):
            self.errors[key] = label
        return with_error(field, label)

    def _on_range(self) -> None:
        preset = self.range.currentData()
        if preset is not None:
            self.vmin.setText(f"{preset[0]:g}")
            self.vmax.setText(f"{preset[1]:g}")
        self._revalidate()

    def _apply_device_kind(self) -> bool:
        """Enable what the chosen device uses; True when the sampling fields apply."""
        applies = self.device.device_kind() != "replay"
        why = (
            ""
            if applies
            else self.tr("A replayed file brings its own channels and rate, and plays to its end.")
        )
        for widget in self.sampling_fields:
            widget.setEnabled(applies)
            widget.setToolTip(why)
        self.custom_range.setEnabled(applies and self.range.currentData() is None)
        return applies

    # --- validation ------------------------------------------------------------------------------
    @property
    def ok_button(self):
        return self.buttons.button(QDialogButtonBox.StandardButton.Ok)

    def _revalidate(self) -> None:
        applies = self._apply_device_kind()
        messages: dict[str, list[str]] = {}
        values: dict[str, object] = {"channels": self.channels.value()}
        for name, edit, kind in self._fields:
            text = edit.text().strip().replace(",", ".")
            try:
                values[name] = kind(text)
            except ValueError:
                # A value validate() refuses without a word about the others (NaN fails every
                # range check, and the checks of two fields together need both valid).
                values[name] = -1 if kind is int else float("nan")
                whole = self.tr("a whole number") if kind is int else self.tr("a number")
                messages.setdefault(name, []).append(
                    fill(self.tr("“{0}” is not {1}."), edit.text(), whole)
                    if text
                    else fill(self.tr("Enter {0}."), whole)
                )
        unreadable = set(messages)
        settings = AcquisitionSettings(**values)  # type: ignore[arg-type]
        for error in settings.validate():
            if error.field not in unreadable:
                messages.setdefault(error.field, []).append(translated(error))
        if not applies:
            messages = {}  # a replay takes none of them: the last valid settings stay as they were
        shown: dict[QLabel, list[str]] = {}
        for name, label in self.errors.items():
            shown.setdefault(label, []).extend(messages.get(name, []))
        for label, lines in shown.items():
            label.setText("\n".join(dict.fromkeys(lines)))
            label.setVisible(bool(lines))
        every_label = {**self.errors, **{f"device.{n}": label for n, label in self.device.errors.items()}}
        visible = tuple(sorted((n, label.text()) for n, label in every_label.items() if not label.isHidden()))
        if visible != getattr(self, "_visible_errors", ()):
            self._visible_errors = visible
            QTimer.singleShot(0, self._fit_messages)
        for name, edit, _ in self._fields:
            edit.setStyleSheet(FIELD_ERROR_STYLE if name in messages else "")
        if not applies:
            self.derived.setText(self.tr("As recorded in the file"))
        elif not messages:
            self._result = settings
            self.derived.setText(
                fill(
                    self.tr("{0} samples/s per channel, one every {1}; {2} samples/s in all"),
                    format_rate(settings.sample_rate_hz),
                    format_period(settings.sample_period_s),
                    format_rate(settings.sample_rate_hz * settings.channels),
                )
            )
        else:
            self.derived.setText("—")
        device_problem = self.device.problem()
        self.ok_button.setEnabled(not messages and not device_problem)

    def _fit_messages(self) -> None:
        """Grow (or shrink) to the height the messages take at the present width: adjustSize alone
        sizes word-wrapped labels for one line, and the second would be cut off."""
        layout = self.layout()
        layout.activate()
        width = self.width()
        height = layout.totalHeightForWidth(width) if layout.hasHeightForWidth() else -1
        self.resize(width, max(height, layout.totalMinimumSize().height()))

    def settings(self) -> AcquisitionSettings:
        """The settings as entered (valid whenever OK is enabled). A replay plays the whole file,
        so it takes no recording length (which would count samples at the settings' rate)."""
        if self.device.device_kind() == "replay":
            return replace(self._result, length_s=0.0)
        return self._result

    def device_spec(self) -> str:
        return self.device.spec()
