"""The status bar: device, rate, samples recorded and lost, clipped codes, link counters, time.

Fed a :class:`~gyrosoft.acquisition.engine.Status` (the engine's, or one made up for a stored
recording or for the settings before Start); it only formats, so it never waits on anything.
"""

from __future__ import annotations

from PySide6.QtCore import QObject
from PySide6.QtWidgets import QLabel, QStatusBar

from gyrosoft.acquisition.engine import Status
from gyrosoft.ui.language import fill, localized, translated
from gyrosoft.ui.settings_dialog import format_rate
from gyrosoft.ui.shown import shown_device

ALERT_STYLE = "color: #b00020; font-weight: bold;"
WARNING_STYLE = "color: #b35c00; font-weight: bold;"
FIELDS = ("device", "rate", "recorded", "lost", "clipped", "link", "elapsed")


class StatusFields(QObject):
    """The permanent labels of a window's status bar."""

    def __init__(self, bar: QStatusBar) -> None:
        super().__init__(bar)
        self.bar = bar
        self.labels: dict[str, QLabel] = {}
        for name in FIELDS:
            label = QLabel(objectName=f"status_{name}")
            bar.addPermanentWidget(label)
            self.labels[name] = label

    def show(self, st: Status, clipped: list[int], device: str) -> None:
        labels = self.labels
        labels["device"].setText(shown_device(device))
        labels["rate"].setText(fill(self.tr("{0} S/s × {1} ch"), format_rate(st.sample_rate_hz), st.channels))
        labels["recorded"].setText(fill(self.tr("Recorded: {0}"), localized(f"{st.samples_recorded:,}")))
        labels["lost"].setText(fill(self.tr("Lost: {0}"), localized(f"{st.samples_lost:,}")))
        labels["lost"].setStyleSheet(ALERT_STYLE if st.samples_lost else "")
        if any(clipped):
            text = ", ".join(
                fill(self.tr("ch {0}: {1}"), c, localized(f"{n:,}")) for c, n in enumerate(clipped) if n
            )
            labels["clipped"].setText(fill(self.tr("Clipped: {0}"), text))
            labels["clipped"].setStyleSheet(WARNING_STYLE)
            labels["clipped"].setToolTip(
                self.tr("Codes at the ends of the ADC range: lower the gain or widen the range.")
            )
        else:
            labels["clipped"].setText("")
        link = st.link
        if st.note:
            labels["link"].setText(translated(st.note_message) if st.note_message else st.note)
            labels["link"].setStyleSheet(ALERT_STYLE)
        elif link:
            troubles = link["crc_failures"] + link["bytes_discarded"] + link["lines_skipped"]
            text = fill(
                self.tr("Frames {0} · CRC errors {1} · bytes dropped {2} · lines skipped {3}"),
                localized(f"{link['frames_accepted']:,}"),
                localized(f"{link['crc_failures']:,}"),
                localized(f"{link['bytes_discarded']:,}"),
                localized(f"{link['lines_skipped']:,}"),
            )
            if link.get("values_off_grid"):
                text += fill(
                    self.tr(" · values between codes {0}"), localized(f"{link['values_off_grid']:,}")
                )
            labels["link"].setText(text)
            labels["link"].setStyleSheet(WARNING_STYLE if troubles else "")
        else:
            labels["link"].setText("")
        seconds = st.elapsed_s
        labels["elapsed"].setText(
            localized(f"{int(seconds // 3600):02d}:{int(seconds % 3600 // 60):02d}:{seconds % 60:04.1f}")
        )
