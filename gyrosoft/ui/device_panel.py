"""The device part of the Settings dialog: simulator, serial port, or a file to replay.

It edits a device spec string (the same the CLI takes, :mod:`gyrosoft.devices`), so
that whatever is chosen here can also be typed as ``gyrosoft --device …``; but it speaks to the
operator in terms of its fields ("Choose the port the board is connected to."), never in spec
syntax, and shows every problem at once, each under its field. The serial port list refreshes
itself while the dialog is open, as boards are plugged in and out, and names each port as the
system knows it ("COM10 — Raspberry Pi Pico (2E8A:0005)"); choosing Serial picks the first port found.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from PySide6.QtCore import Qt, QTimer, Signal
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QFileDialog,
    QFormLayout,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QPushButton,
    QSizePolicy,
    QSpinBox,
    QStackedWidget,
    QVBoxLayout,
    QWidget,
)

from gyrosoft.acquisition.serial_device import SerialOptions, list_ports
from gyrosoft.devices import KINDS, DeviceSpecError, open_device, serial_options, serial_spec
from gyrosoft.ui.language import fill, translated

BAUD_RATES = (9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600, 1000000, 2000000)
MIN_BAUD, MAX_BAUD = 50, 100_000_000  # as SerialOptions.validate accepts
PORT_REFRESH_MS = 2000
ERROR_STYLE = "color: #b00020;"


def error_label(name: str) -> QLabel:
    """A red, word-wrapped message line, hidden until there is something to say."""
    label = QLabel(objectName=name)
    label.setStyleSheet(ERROR_STYLE)
    label.setWordWrap(True)
    label.hide()
    return label


def with_error(field: QWidget | QHBoxLayout, label: QLabel) -> QWidget:
    """*field* with *label* under it, as one form cell."""
    box = QWidget()
    column = QVBoxLayout(box)
    column.setContentsMargins(0, 0, 0, 0)
    column.setSpacing(2)
    if isinstance(field, QWidget):
        column.addWidget(field)
    else:
        column.addLayout(field)
    column.addWidget(label)
    return box


class DevicePanel(QWidget):
    changed = Signal()

    def __init__(self, spec: str, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._serial_rest: SerialOptions | None = None  # options the panel does not show are kept
        self.kind = QComboBox(objectName="device_kind")
        self.kind.addItem(self.tr("Simulator of the bench"), "sim")
        self.kind.addItem(self.tr("Serial port (ADC board)"), "serial")
        self.kind.addItem(self.tr("Replay a recorded file"), "replay")
        self.pages = QStackedWidget()
        #: Each field's message line, by field: "sim_options", "port", "baud", "replay_file", and
        #: "device" for what belongs to no field shown (an option kept from a typed spec).
        self.errors = {
            name: error_label(f"error_{name}") for name in ("sim_options", "port", "baud", "replay_file")
        }

        # Simulator
        self.sim_options = QLineEdit(objectName="sim_options")
        self.sim_options.setPlaceholderText(self.tr("e.g. seed=3, white_v=0.002 (empty: defaults)"))
        sim_page = QWidget()
        sim_form = QFormLayout(sim_page)
        sim_form.addRow(self.tr("Options:"), with_error(self.sim_options, self.errors["sim_options"]))

        # Serial port
        self.port = QComboBox(objectName="serial_port")
        self.port.setEditable(True)
        self.port.setToolTip(self.tr("A port, or any pyserial URL: socket://host:port, rfc2217://…, loop://"))
        refresh = QPushButton(self.tr("Refresh"), objectName="serial_refresh")
        refresh.clicked.connect(self.refresh_ports)
        port_row = QHBoxLayout()
        port_row.addWidget(self.port, 1)
        port_row.addWidget(refresh)
        self.baud = QComboBox(objectName="serial_baud")
        self.baud.setEditable(True)
        for rate in BAUD_RATES:
            self.baud.addItem(str(rate))
        self.dtr = self._line_state("serial_dtr")
        self.rts = self._line_state("serial_rts")
        self.format = QComboBox(objectName="serial_format")
        self.format.addItem(self.tr("Binary frames (every lost sample detected)"), "binary")
        self.format.addItem(self.tr("ASCII lines (cannot detect a lost line)"), "ascii")
        self.values = QComboBox(objectName="serial_values")
        self.values.addItem(self.tr("ADC codes"), "codes")
        self.values.addItem(self.tr("Volts"), "volts")
        self.bits = QSpinBox(objectName="serial_bits")
        self.bits.setRange(1, 16)
        self.reconnect = QCheckBox(self.tr("Reconnect automatically"), objectName="serial_reconnect")
        self.reconnect.setToolTip(self.tr("When the port vanishes, wait for it and resume as a new segment"))
        serial_page = QWidget()
        serial_form = QFormLayout(serial_page)
        serial_form.addRow(self.tr("Port:"), with_error(port_row, self.errors["port"]))
        serial_form.addRow(self.tr("Baud rate:"), with_error(self.baud, self.errors["baud"]))
        serial_form.addRow(self.tr("DTR:"), self.dtr)
        serial_form.addRow(self.tr("RTS:"), self.rts)
        serial_form.addRow(self.tr("Stream:"), self.format)
        serial_form.addRow(self.tr("ASCII values are:"), self.values)
        serial_form.addRow(self.tr("ADC resolution, bits:"), self.bits)
        serial_form.addRow("", self.reconnect)

        # Replay
        self.replay_file = QLineEdit(objectName="replay_file")
        browse = QPushButton(self.tr("Browse…"), objectName="replay_browse")
        browse.clicked.connect(self._browse)
        replay_page = QWidget()
        replay_row = QHBoxLayout()
        replay_row.addWidget(self.replay_file, 1)
        replay_row.addWidget(browse)
        replay_form = QFormLayout(replay_page)
        replay_form.addRow(self.tr("File:"), with_error(replay_row, self.errors["replay_file"]))

        for page in (sim_page, serial_page, replay_page):
            self.pages.addWidget(page)
        self.error = error_label("device_error")
        self.errors["device"] = self.error
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(self.kind)
        layout.addWidget(self.pages)
        layout.addWidget(self.error)

        self._ports_timer = QTimer(self, interval=PORT_REFRESH_MS)
        self._ports_timer.timeout.connect(self.refresh_ports)
        self._ports_timer.start()
        self.refresh_ports()
        self._load(spec)
        self._preselect_port()
        self.kind.currentIndexChanged.connect(self._preselect_port)
        for signal in (
            self.kind.currentIndexChanged,
            self.sim_options.textChanged,
            self.port.currentTextChanged,
            self.baud.currentTextChanged,
            self.dtr.currentIndexChanged,
            self.rts.currentIndexChanged,
            self.format.currentIndexChanged,
            self.values.currentIndexChanged,
            self.bits.valueChanged,
            self.reconnect.toggled,
            self.replay_file.textChanged,
        ):
            signal.connect(self._on_change)
        self._on_change()

    def _line_state(self, name: str) -> QComboBox:
        """On or Off: pyserial turns both lines on when it opens a port, on every system, so
        there is no third state "as the driver sets it" (SerialOptions.dtr)."""
        box = QComboBox(objectName=name)
        box.addItem(self.tr("On"), True)
        box.addItem(self.tr("Off"), False)
        return box

    def _load(self, spec: str) -> None:
        kind, _, rest = spec.partition(":")
        self.kind.setCurrentIndex(KINDS.index(kind) if kind in KINDS else 0)
        if kind == "sim":
            self.sim_options.setText(rest)
        elif kind == "replay":
            self.replay_file.setText(rest)
        o = SerialOptions(url="")  # the serial page shows the defaults until a port is chosen
        if kind == "serial":
            try:
                o = serial_options(spec, rest)
            except DeviceSpecError:
                o = SerialOptions(url=rest)
            self._serial_rest = o
        self._show_port(o.url)
        self.baud.setCurrentText(str(o.baud))
        self.dtr.setCurrentIndex(self.dtr.findData(o.dtr))
        self.rts.setCurrentIndex(self.rts.findData(o.rts))
        self.format.setCurrentIndex(self.format.findData(o.format))
        self.values.setCurrentIndex(self.values.findData(o.values))
        self.bits.setValue(o.bits)
        self.reconnect.setChecked(o.reconnect)

    # --- ports -------------------------------------------------------------------------------------
    def port_url(self) -> str:
        """The port chosen: a listed port's device name (its label carries a description), or
        whatever was typed."""
        text = self.port.currentText().strip()
        index = self.port.findText(text)
        return str(self.port.itemData(index)) if index >= 0 and self.port.itemData(index) else text

    def _show_port(self, url: str) -> None:
        index = self.port.findData(url) if url else -1
        if index >= 0:
            self.port.setCurrentIndex(index)
        else:
            self.port.setEditText(url)

    def _preselect_port(self) -> None:
        """With Serial chosen and no port given, the first port found: usually the only board."""
        if self.kind.currentData() == "serial" and not self.port_url() and self.port.count():
            self.port.setCurrentIndex(0)

    def refresh_ports(self) -> None:
        current = self.port_url()
        ports = list_ports()
        known = [(self.port.itemData(i), self.port.itemText(i)) for i in range(self.port.count())]
        labels = [(device, f"{device} — {text}" if text else device) for device, text in ports]
        if known == labels:
            return
        self.port.blockSignals(True)
        self.port.clear()
        for (device, label), (_, description) in zip(labels, ports, strict=True):
            self.port.addItem(label, device)
            self.port.setItemData(self.port.count() - 1, description or device, Qt.ItemDataRole.ToolTipRole)
        self._show_port(current)
        self.port.blockSignals(False)
        if not current:
            self._preselect_port()  # a board plugged in while the port was still empty

    def _browse(self) -> None:
        name, _ = QFileDialog.getOpenFileName(
            self,
            self.tr("Replay a recording"),
            self.replay_file.text(),
            self.tr("Recordings (*.txt *.tsv *.xlsx)"),
        )
        if name:
            self.replay_file.setText(name)

    # --- the spec ----------------------------------------------------------------------------------
    def device_kind(self) -> str:
        """ "sim", "serial" or "replay"."""
        return str(self.kind.currentData())

    def spec(self) -> str:
        kind = self.kind.currentData()
        if kind == "sim":
            options = self.sim_options.text().strip()
            return f"sim:{options}" if options else "sim"
        if kind == "replay":
            return f"replay:{self.replay_file.text().strip()}"
        base = self._serial_rest or SerialOptions(url="")
        options = replace(
            base,
            url=self.port_url(),
            baud=self._baud() or base.baud,  # a wrong baud is told under its field
            dtr=self.dtr.currentData(),
            rts=self.rts.currentData(),
            format=self.format.currentData(),
            values=self.values.currentData(),
            bits=self.bits.value(),
            reconnect=self.reconnect.isChecked(),
        )
        return serial_spec(options)

    def _baud(self) -> int | None:
        try:
            baud = int(self.baud.currentText().strip().replace(" ", ""))
        except ValueError:
            return None
        return baud if MIN_BAUD <= baud <= MAX_BAUD else None

    # --- problems ----------------------------------------------------------------------------------
    def problems(self) -> dict[str, str]:
        """Why the device as set cannot be used, by field (see :attr:`errors`); empty when it can."""
        kind = self.kind.currentData()
        found: dict[str, str] = {}
        if kind == "replay":
            name = self.replay_file.text().strip()
            if not name:
                found["replay_file"] = self.tr("Choose the file to replay.")
            elif not Path(name).expanduser().is_file():
                found["replay_file"] = fill(
                    self.tr("There is no file “{0}”: choose the file to replay."), name
                )
        if kind == "serial":
            if not self.port_url():
                found["port"] = (
                    self.tr("Choose the port the board is connected to.")
                    if self.port.count()
                    else self.tr(
                        "No serial port was found: connect the board and press Refresh, "
                        "or type the port's name."
                    )
                )
            if self._baud() is None:
                found["baud"] = fill(
                    self.tr(
                        "“{0}” is not a baud rate: choose one from the list, or type a whole number "
                        "from {1} to {2}."
                    ),
                    self.baud.currentText(),
                    MIN_BAUD,
                    MAX_BAUD,
                )
        if found:
            return found
        try:
            open_device(self.spec())
        except DeviceSpecError as exc:
            if kind == "sim":
                found["sim_options"] = fill(
                    self.tr("These simulator options cannot be used: {0}."), translated(exc.detail)
                )
            else:
                found["device"] = fill(
                    self.tr("These port options cannot be used: {0}."), translated(exc.detail)
                )
        return found

    def problem(self) -> str:
        """Every reason the device as set cannot be used, one a line, or ''."""
        return "\n".join(self.problems().values())

    def _on_change(self) -> None:
        self.pages.setCurrentIndex(self.kind.currentIndex())
        for i in range(self.pages.count()):  # the stack takes the height of the page shown only
            policy = (
                QSizePolicy.Policy.Preferred if i == self.pages.currentIndex() else QSizePolicy.Policy.Ignored
            )
            self.pages.widget(i).setSizePolicy(policy, policy)
        serial_ascii = self.format.currentData() == "ascii"
        self.values.setEnabled(serial_ascii)
        self.values.setToolTip(
            "" if serial_ascii else self.tr("Binary frames always carry ADC codes: this is for ASCII lines.")
        )
        found = self.problems()
        for name, label in self.errors.items():
            label.setText(found.get(name, ""))
            label.setVisible(name in found)
        self.changed.emit()
