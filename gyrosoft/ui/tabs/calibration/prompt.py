"""What to set next, in large type: the head's angles (or the generator's frequency), what the
program is doing, and the operator's buttons — Record here (Enter), Skip, Stop."""

from __future__ import annotations

from PySide6.QtCore import Qt, Signal
from PySide6.QtGui import QKeySequence, QShortcut
from PySide6.QtWidgets import QFrame, QHBoxLayout, QLabel, QPushButton, QSizePolicy, QVBoxLayout, QWidget

from gyrosoft.ui.head_panel import angle_boxes

BIG_FONT_FACTOR = 2.4


class PromptPanel(QFrame):
    confirmed = Signal()
    skipped = Signal()
    stopped = Signal()

    def __init__(self, name: str, with_angles: bool, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName(name)
        self.setFrameShape(QFrame.Shape.StyledPanel)
        self.setSizePolicy(QSizePolicy.Policy.Preferred, QSizePolicy.Policy.Maximum)
        self.title = QLabel(objectName=f"{name}_title")
        self.big = QLabel(objectName=f"{name}_big")
        font = self.big.font()
        font.setPointSizeF(font.pointSizeF() * BIG_FONT_FACTOR)
        font.setBold(True)
        self.big.setFont(font)
        self.big.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.state = QLabel(objectName=f"{name}_state")
        self.state.setWordWrap(True)
        self.confirm_button = QPushButton(self.tr("Record here (Enter)"), objectName=f"{name}_confirm")
        self.confirm_button.setAutoDefault(True)  # Enter on the focused button, too
        self.skip_button = QPushButton(self.tr("Skip"), objectName=f"{name}_skip")
        self.stop_button = QPushButton(self.tr("Stop"), objectName=f"{name}_stop")
        self.confirm_button.clicked.connect(self._confirm)
        self.skip_button.clicked.connect(self.skipped)
        self.stop_button.clicked.connect(self.stopped)

        buttons = QHBoxLayout()
        self.with_angles = with_angles
        self.as_set = QWidget(self)
        self.as_set.setVisible(False)
        if with_angles:  # the operator may correct the angles the head really stands at
            self.h, self.delta = angle_boxes(0.0, 0.0)
            self.h.setObjectName(f"{name}_h")
            self.delta.setObjectName(f"{name}_delta")
            row = QHBoxLayout(self.as_set)
            row.setContentsMargins(0, 0, 0, 0)
            row.addWidget(QLabel(self.tr("As set: h")))
            row.addWidget(self.h)
            row.addWidget(QLabel(self.tr("δ")))
            row.addWidget(self.delta)
            row.addStretch(1)
        buttons.addStretch(1)
        for button in (self.confirm_button, self.skip_button, self.stop_button):
            buttons.addWidget(button)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(8, 4, 8, 4)
        layout.setSpacing(2)
        layout.addWidget(self.title)
        layout.addWidget(self.big)
        layout.addWidget(self.state)
        if with_angles:
            layout.addWidget(self.as_set)
        layout.addLayout(buttons)
        self.shortcuts: list[QShortcut] = []  # see listen_for_enter
        self.idle(self.tr("Nothing to set: start a plan."))

    def listen_for_enter(self, scope: QWidget) -> None:
        """Enter anywhere in *scope* (the page around the panel) confirms, while there is
        something to confirm."""
        for key in (Qt.Key.Key_Return, Qt.Key.Key_Enter):
            context = Qt.ShortcutContext.WidgetWithChildrenShortcut
            shortcut = QShortcut(QKeySequence(key), scope, context=context)
            shortcut.activated.connect(self._confirm)
            shortcut.setEnabled(False)
            self.shortcuts.append(shortcut)

    def _listening(self, on: bool) -> None:
        for shortcut in self.shortcuts:
            shortcut.setEnabled(on)

    def _confirm(self) -> None:
        if self.confirm_button.isEnabled() and self.confirm_button.isVisible():
            self.confirmed.emit()

    def idle(self, text: str, big: str = "—") -> None:
        self.title.setText("")
        self.big.setText(big)
        self.state.setText(text)
        self.as_set.setVisible(False)
        for button in (self.confirm_button, self.skip_button, self.stop_button):
            button.setEnabled(False)
        self._listening(False)

    def ask(self, title: str, big: str, state: str, by_hand: bool) -> None:
        """Show the next setting; *by_hand*: wait for the operator's Enter."""
        self.title.setText(title)
        self.big.setText(big)
        self.state.setText(state)
        self.as_set.setVisible(by_hand and self.with_angles)
        self.confirm_button.setEnabled(by_hand)
        self.skip_button.setEnabled(by_hand)
        self.stop_button.setEnabled(True)
        self._listening(by_hand)
        if by_hand:
            self.confirm_button.setFocus()

    def busy(self, state: str) -> None:
        """Settling or recording: nothing to confirm, only Stop."""
        self.state.setText(state)
        self.confirm_button.setEnabled(False)
        self.skip_button.setEnabled(False)
        self.stop_button.setEnabled(True)
        self._listening(False)

    def set_angles(self, h_deg: float, delta_deg: float) -> None:
        self.h.setValue(h_deg)
        self.delta.setValue(delta_deg % 360.0)

    def angles(self) -> tuple[float, float]:
        return self.h.value(), self.delta.value() % 360.0
