"""The channel table: what each channel is called, its unit and scale, colour, shown or hidden,
and its value range. Remembered per device kind (the simulator's wiring is not a board's)."""

from __future__ import annotations

import math
from dataclasses import replace

from PySide6.QtCore import QCoreApplication, Qt
from PySide6.QtGui import QColor
from PySide6.QtWidgets import (
    QAbstractItemView,
    QColorDialog,
    QDialog,
    QDialogButtonBox,
    QDoubleSpinBox,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QPushButton,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from gyrosoft.channels import CONTEXT, DEFAULT_LOAD_OHM, ChannelSpec, in_celsius, in_g, in_volts
from gyrosoft.ui.language import fill, localized

COLUMNS = ("shown", "name", "unit", "scale", "offset", "colour", "auto", "min", "max")
CHECKABLE = {"shown", "auto"}


def parse_number(text: str) -> float:
    """A number typed with ``.`` or ``,`` as the decimal mark; NaN if it is none."""
    try:
        return float(text.strip().replace(",", "."))
    except ValueError:
        return math.nan


class ChannelsDialog(QDialog):
    def __init__(self, specs: tuple[ChannelSpec, ...], parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("channels_dialog")
        self.setWindowTitle(self.tr("Channels"))
        self._colours = [s.colour for s in specs]
        self._sources = [s.source for s in specs]
        self.table = QTableWidget(len(specs), len(COLUMNS), objectName="channels_table")
        self.table.setHorizontalHeaderLabels(
            [
                self.tr("Shown"),
                self.tr("Name"),
                self.tr("Unit"),
                self.tr("Scale, unit/V"),
                self.tr("Offset, unit"),
                self.tr("Colour"),
                self.tr("Auto range"),
                self.tr("Range from"),
                self.tr("Range to"),
            ]
        )
        self.table.setVerticalHeaderLabels([str(c) for c in range(len(specs))])
        self.table.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
        self.table.horizontalHeader().setSectionResizeMode(1, QHeaderView.ResizeMode.Stretch)
        for row, spec in enumerate(specs):
            self._fill(row, spec)
        self.table.itemChanged.connect(lambda _item: self._revalidate())
        self.table.cellDoubleClicked.connect(self._on_double_click)
        if specs:
            self.table.selectRow(0)

        self.load = QDoubleSpinBox(objectName="channels_load_ohm")
        self.load.setRange(1.0, 1e7)
        self.load.setDecimals(1)
        self.load.setValue(DEFAULT_LOAD_OHM)
        self.load.setSuffix(" Ω")
        self.load.setToolTip(self.tr("The load resistor that makes the AT-1104's current a voltage"))
        to_g = QPushButton(self.tr("In g (1 mA/g over R)"), objectName="channels_to_g")
        to_g.clicked.connect(lambda: self._convert(lambda s: in_g(s, self.load.value())))
        to_c = QPushButton(self.tr("In °C (temperature output)"), objectName="channels_to_celsius")
        to_c.clicked.connect(lambda: self._convert(in_celsius))
        to_v = QPushButton(self.tr("In volts"), objectName="channels_to_volts")
        to_v.clicked.connect(lambda: self._convert(in_volts))
        presets = QHBoxLayout()
        presets.addWidget(QLabel(self.tr("Selected channel:")))
        presets.addWidget(to_g)
        presets.addWidget(QLabel(self.tr("R =")))
        presets.addWidget(self.load)
        presets.addWidget(to_c)
        presets.addWidget(to_v)
        presets.addStretch(1)

        self.errors = QLabel(objectName="channels_errors")
        self.errors.setStyleSheet("color: #b00020;")
        self.errors.setWordWrap(True)
        self.buttons = QDialogButtonBox(
            QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel
        )
        self.buttons.accepted.connect(self.accept)
        self.buttons.rejected.connect(self.reject)
        layout = QVBoxLayout(self)
        layout.addWidget(
            QLabel(
                self.tr(
                    "value = scale × volts + offset. Codes and volts are always kept; the unit is how "
                    "plots, statistics and exports show them."
                )
            )
        )
        layout.addWidget(self.table)
        layout.addLayout(presets)
        layout.addWidget(self.errors)
        layout.addWidget(self.buttons)
        self.resize(860, 200 + 30 * len(specs))
        self._revalidate()

    def _fill(self, row: int, spec: ChannelSpec) -> None:
        self.table.blockSignals(True)
        values = {
            "name": spec.name,
            "unit": spec.unit,
            "scale": localized(f"{spec.scale:.10g}"),
            "offset": localized(f"{spec.offset:.10g}"),
            "colour": "",
            "min": localized(f"{spec.y_min:.10g}"),
            "max": localized(f"{spec.y_max:.10g}"),
        }
        for col, name in enumerate(COLUMNS):
            item = QTableWidgetItem(values.get(name, ""))
            if name in CHECKABLE:
                item.setFlags(Qt.ItemFlag.ItemIsUserCheckable | Qt.ItemFlag.ItemIsEnabled)
                checked = spec.shown if name == "shown" else spec.y_auto
                item.setCheckState(Qt.CheckState.Checked if checked else Qt.CheckState.Unchecked)
            if name == "colour":
                item.setFlags(Qt.ItemFlag.ItemIsEnabled | Qt.ItemFlag.ItemIsSelectable)
                item.setBackground(QColor(self._colours[row]))
                item.setToolTip(self.tr("Double-click to choose the colour"))
            self.table.setItem(row, col, item)
        self._sources[row] = spec.source
        self.table.blockSignals(False)

    def _on_double_click(self, row: int, col: int) -> None:
        if COLUMNS[col] != "colour":
            return
        colour = QColorDialog.getColor(QColor(self._colours[row]), self, self.tr("Colour"))
        if colour.isValid():
            self._colours[row] = colour.name()
            self.table.item(row, col).setBackground(colour)

    def _row_spec(self, row: int) -> ChannelSpec:
        def text(name: str) -> str:
            return self.table.item(row, COLUMNS.index(name)).text()

        def checked(name: str) -> bool:
            return self.table.item(row, COLUMNS.index(name)).checkState() == Qt.CheckState.Checked

        return ChannelSpec(
            name=text("name").strip(),
            unit=text("unit").strip(),
            scale=parse_number(text("scale")),
            offset=parse_number(text("offset")),
            colour=self._colours[row],
            shown=checked("shown"),
            y_auto=checked("auto"),
            y_min=parse_number(text("min")),
            y_max=parse_number(text("max")),
            source=self._sources[row],
        )

    def _convert(self, change) -> None:
        rows = sorted({i.row() for i in self.table.selectedItems()}) or [0]
        for row in rows:
            self._fill(row, change(self._row_spec(row)))
        self._revalidate()

    def _revalidate(self) -> None:
        """Every problem of every row at once, each naming its channel."""
        problems = []
        for row in range(self.table.rowCount()):
            spec = self._row_spec(row)
            for text in spec.validate():
                problems.append(
                    fill(self.tr("Channel {0}: {1}"), row, QCoreApplication.translate(CONTEXT, text))
                )
        self.errors.setText("\n".join(problems))
        self.buttons.button(QDialogButtonBox.StandardButton.Ok).setEnabled(not problems)

    def channels(self) -> tuple[ChannelSpec, ...]:
        """The table as typed; a scale or offset typed by hand is no longer "nominal"."""
        specs = []
        for row in range(self.table.rowCount()):
            spec = self._row_spec(row)
            specs.append(spec)
        return tuple(specs)

    def set_row(self, row: int, spec: ChannelSpec) -> None:
        """For tests and presets: put *spec* in row *row*."""
        self._colours[row] = spec.colour
        self._fill(row, replace(spec))
        self._revalidate()
