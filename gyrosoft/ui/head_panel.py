"""The dividing-head panel: the angles h and δ, also while recording.

With the simulator it moves the simulated head. On the real bench the operator turns the ODG-10
by hand: the panel stays enabled and records the angles the operator says were set, pretending
to move nothing. Either way every change is recorded as an event at the sample where it took
effect, and the position workflow names recordings from it.
"""

from __future__ import annotations

from PySide6.QtCore import Signal
from PySide6.QtWidgets import (
    QDialog,
    QDialogButtonBox,
    QDoubleSpinBox,
    QFormLayout,
    QGridLayout,
    QLabel,
    QPushButton,
    QVBoxLayout,
    QWidget,
)

from gyrosoft.ui.language import fill

#: The factory method's four positions, in order: (label, δ in degrees) with h = 0.
POSITIONS = (("1: +1 g", 0.0), ("2: −1 g", 180.0), ("3: 0 g", 90.0), ("4: 0 g", 270.0))


def next_position(h_deg: float, delta_deg: float) -> tuple[float, float]:
    """The factory position after (h, δ): 1 → 2 → 3 → 4 → 1; from elsewhere, position 1."""
    deltas = [d for _, d in POSITIONS]
    if abs(h_deg) < 1e-9:
        for i, d in enumerate(deltas):
            if abs((delta_deg - d + 180.0) % 360.0 - 180.0) < 1e-6:
                return 0.0, deltas[(i + 1) % len(deltas)]
    return 0.0, deltas[0]


class HeadPanel(QWidget):
    head_changed = Signal(float, float)  # h, δ in degrees

    def __init__(self, h_deg: float = 0.0, delta_deg: float = 0.0, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("head_panel")
        self.h, self.delta = angle_boxes(h_deg, delta_deg)
        self.set_button = QPushButton(self.tr("Set"), objectName="head_set")
        self.set_button.clicked.connect(self._emit)
        self.note = QLabel(objectName="head_note")
        self.controllable = True  # the head turns itself (a simulator); the window says which
        # Where the head stands: the angles last set (or recorded by hand), which showing a stored
        # recording's angles in the boxes does not change.
        self._standing = (h_deg, delta_deg % 360.0)
        self.note.setWordWrap(True)

        form = QFormLayout()
        form.addRow(self.tr("Tilt h:"), self.h)
        form.addRow(self.tr("Rotation δ:"), self.delta)
        grid = QGridLayout()
        for i, (label, delta) in enumerate(POSITIONS):
            button = QPushButton(fill(self.tr("Position {0}"), label), objectName=f"head_position_{i + 1}")
            button.setToolTip(fill(self.tr("h = 0°, δ = {0:g}°"), delta))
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

    def standing(self) -> tuple[float, float]:
        """(h, δ) where the head stands: the angles last set, not those of a recording shown."""
        return self._standing

    def show_angles(self, h_deg: float, delta_deg: float) -> None:
        """Show a stored recording's angles without setting anything (the head stays where it is)."""
        for box, value in ((self.h, h_deg), (self.delta, delta_deg % 360.0)):
            box.blockSignals(True)
            box.setValue(value)
            box.blockSignals(False)

    def set_controllable(self, controllable: bool) -> None:
        """Say whether the panel moves a simulated head or records what the operator set by hand."""
        self.controllable = controllable
        self.set_button.setText(self.tr("Set") if controllable else self.tr("Record these angles"))
        self.note.setText(
            ""
            if controllable
            else self.tr(
                "Turn the dividing head by hand, then enter the angles it was set to: they are "
                "recorded with the data (nothing is moved)."
            )
        )

    def _emit(self) -> None:
        self._standing = self.angles()
        self.head_changed.emit(*self._standing)


def angle_boxes(h_deg: float, delta_deg: float) -> tuple[QDoubleSpinBox, QDoubleSpinBox]:
    h = QDoubleSpinBox(objectName="head_h")
    h.setRange(0.0, 90.0)
    h.setDecimals(4)
    h.setSuffix(" °")
    h.setValue(h_deg)
    delta = QDoubleSpinBox(objectName="head_delta")
    delta.setRange(0.0, 360.0)
    delta.setDecimals(4)
    delta.setWrapping(True)
    delta.setSuffix(" °")
    delta.setValue(delta_deg % 360.0)
    return h, delta


class PositionDialog(QDialog):
    """ "Turn the head to …, then press Enter": the next position on a real bench."""

    def __init__(self, h_deg: float, delta_deg: float, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("position_dialog")
        self.setWindowTitle(self.tr("Next position"))
        big = QLabel(fill(self.tr("Turn the dividing head to\nh = {0:g}°,  δ = {1:g}°"), h_deg, delta_deg))
        font = big.font()
        font.setPointSizeF(font.pointSizeF() * 1.8)
        font.setBold(True)
        big.setFont(font)
        self.h, self.delta = angle_boxes(h_deg, delta_deg)
        form = QFormLayout()
        form.addRow(self.tr("Tilt h as set:"), self.h)
        form.addRow(self.tr("Rotation δ as set:"), self.delta)
        buttons = QDialogButtonBox(
            QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel
        )
        buttons.button(QDialogButtonBox.StandardButton.Ok).setText(self.tr("Record here"))
        buttons.button(QDialogButtonBox.StandardButton.Ok).setDefault(True)
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        layout = QVBoxLayout(self)
        layout.addWidget(big)
        layout.addWidget(
            QLabel(self.tr("then press Enter. Correct the angles if the head stands elsewhere."))
        )
        layout.addLayout(form)
        layout.addWidget(buttons)

    def angles(self) -> tuple[float, float]:
        return self.h.value(), self.delta.value() % 360.0
