"""The dividing-head panel: set the simulated head's angles h and δ, also while recording.

On the real bench the operator turns the ODG-10 by hand and this panel says nothing to the
device; with the simulator it moves the simulated head. Every change is recorded as an event at
the sample where it took effect.
"""

from __future__ import annotations

from PySide6.QtCore import Signal
from PySide6.QtWidgets import (
    QDoubleSpinBox,
    QFormLayout,
    QGridLayout,
    QLabel,
    QPushButton,
    QVBoxLayout,
    QWidget,
)

#: The factory method's four positions: (label, δ in degrees) with h = 0.
POSITIONS = (("1: +1 g", 0.0), ("3: 0 g", 90.0), ("2: −1 g", 180.0), ("4: 0 g", 270.0))


class HeadPanel(QWidget):
    head_changed = Signal(float, float)  # h, δ in degrees

    def __init__(self, h_deg: float = 0.0, delta_deg: float = 0.0, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("head_panel")
        self.h = QDoubleSpinBox(objectName="head_h")
        self.h.setRange(0.0, 90.0)
        self.h.setDecimals(4)
        self.h.setSuffix(" °")
        self.h.setValue(h_deg)
        self.delta = QDoubleSpinBox(objectName="head_delta")
        self.delta.setRange(0.0, 360.0)
        self.delta.setDecimals(4)
        self.delta.setWrapping(True)
        self.delta.setSuffix(" °")
        self.delta.setValue(delta_deg)
        self.set_button = QPushButton(self.tr("Set"), objectName="head_set")
        self.set_button.clicked.connect(self._emit)
        self.note = QLabel(objectName="head_note")
        self.note.setWordWrap(True)

        form = QFormLayout()
        form.addRow(self.tr("Tilt h:"), self.h)
        form.addRow(self.tr("Rotation δ:"), self.delta)
        grid = QGridLayout()
        for i, (label, delta) in enumerate(POSITIONS):
            button = QPushButton(self.tr("Position {0}").format(label), objectName=f"head_position_{i + 1}")
            button.setToolTip(self.tr("h = 0°, δ = {0:g}°").format(delta))
            button.clicked.connect(lambda _=False, d=delta: self.set_angles(0.0, d))
            grid.addWidget(button, i // 2, i % 2)
        layout = QVBoxLayout(self)
        layout.addLayout(form)
        layout.addWidget(self.set_button)
        layout.addLayout(grid)
        layout.addWidget(self.note)
        layout.addStretch(1)

    def set_angles(self, h_deg: float, delta_deg: float) -> None:
        self.h.setValue(h_deg)
        self.delta.setValue(delta_deg % 360.0)
        self._emit()

    def angles(self) -> tuple[float, float]:
        return self.h.value(), self.delta.value() % 360.0

    def set_controllable(self, controllable: bool) -> None:
        """Enable the controls for a device with a simulated head; explain otherwise."""
        for widget in [*self.findChildren(QPushButton), self.h, self.delta]:
            widget.setEnabled(controllable)
        self.note.setText(
            ""
            if controllable
            else self.tr("This device has no simulated head: turn the dividing head by hand.")
        )

    def _emit(self) -> None:
        self.head_changed.emit(*self.angles())
