"""The serial device as Windows' pyserial behaves: the DTR/RTS lines it sets when it opens a port,
ports open to one program at a time, port entries that say only "USB Serial Device (COM10)", and
the 4 KiB receive buffer. pyserial's Windows objects are faked here from what its serialwin32 and
list_ports_windows do (docs/windows.md says how each was checked)."""

from __future__ import annotations

from typing import ClassVar

import pytest
import serial
import serial.tools.list_ports
from serial.tools.list_ports_common import ListPortInfo

from gyrosoft.acquisition import serial_device
from gyrosoft.acquisition.device import DeviceError
from gyrosoft.acquisition.serial_device import (
    RX_BUFFER_BYTES,
    SerialDevice,
    SerialOptions,
    list_ports,
    port_description,
)
from gyrosoft.devices import serial_options, serial_spec
from gyrosoft.settings import AcquisitionSettings
from gyrosoft.ui import device_panel as device_panel_module
from gyrosoft.ui.settings_dialog import SettingsDialog

# What pyserial raises when CreateFile refuses a port another program holds (WinError 5), in an
# English and a Russian Windows: serialwin32 formats ctypes.WinError() with !r.
ACCESS_DENIED = {
    "en": "could not open port 'COM4': PermissionError(13, 'Access is denied.', None, 5)",
    "ru": "could not open port 'COM4': PermissionError(13, 'Отказано в доступе.', None, 5)",
}
NOT_FOUND = (
    "could not open port 'COM9': FileNotFoundError(2, 'The system cannot find the file specified.', None, 2)"
)


class WindowsPort(serial.SerialBase):
    """pyserial's Windows port as far as opening goes: CreateFile opens a port for one program
    at a time (another's gets "Access is denied"); the DCB written on opening carries DTR and RTS
    from the object's state (fDtrControl ENABLE or DISABLE, never "leave as it is"); and
    set_buffer_size recommends the driver's buffers, which must come after opening."""

    held: ClassVar[dict[str, str]] = {}  # port -> the error its opener gets (another program has it)

    def open(self) -> None:
        if self.port in self.held:
            raise serial.SerialException(self.held[self.port])
        self.dcb = {
            "fDtrControl": "ENABLE" if self._dtr_state else "DISABLE",
            "fRtsControl": "ENABLE" if self._rts_state else "DISABLE",
        }
        self.buffers = (4096, 4096)  # Windows' default
        self.is_open = True

    def set_buffer_size(self, rx_size: int = 4096, tx_size: int | None = None) -> None:
        assert self.is_open, "pyserial: must be called after the port is opened"
        self.buffers = (rx_size, rx_size if tx_size is None else tx_size)

    def close(self) -> None:
        self.is_open = False

    def _reconfigure_port(self) -> None:
        pass

    def _update_dtr_state(self) -> None:
        pass

    def _update_rts_state(self) -> None:
        pass


@pytest.fixture
def windows(monkeypatch):
    monkeypatch.setattr(serial_device, "PLATFORM", "win32")
    monkeypatch.setattr(WindowsPort, "held", {})
    opened: list[WindowsPort] = []

    def open_port(url, do_not_open=False, **kwargs):  # as serial.serial_for_url builds a port
        port = WindowsPort(None, **kwargs)
        port.port = url
        opened.append(port)
        if not do_not_open:
            port.open()
        return port

    return open_port, opened


def test_by_default_both_lines_are_on_as_pyserial_opens_every_port(windows):
    open_port, opened = windows
    SerialDevice(SerialOptions("COM10"), open_port=open_port)._open()
    assert opened[-1].dcb == {"fDtrControl": "ENABLE", "fRtsControl": "ENABLE"}
    SerialDevice(SerialOptions("COM10", dtr=False, rts=False), open_port=open_port)._open()
    assert opened[-1].dcb == {"fDtrControl": "DISABLE", "fRtsControl": "DISABLE"}


def test_the_line_options_say_what_happens(qtbot, monkeypatch):
    """The dialog offers On and Off, On by default, as the port is opened: no "as the driver sets
    it", which pyserial cannot do. A spec that asks for on is the default spec."""
    monkeypatch.setattr(device_panel_module, "list_ports", lambda: [("COM10", "Raspberry Pi Pico")])
    dialog = SettingsDialog(AcquisitionSettings(), "serial:COM10")
    qtbot.addWidget(dialog)
    for box in (dialog.device.dtr, dialog.device.rts):
        assert [box.itemText(i) for i in range(box.count())] == ["On", "Off"]
        assert box.currentData() is True
    assert serial_spec(serial_options("serial:COM10?dtr=1", "COM10?dtr=1")) == "serial:COM10"
    dialog.device.dtr.setCurrentIndex(dialog.device.dtr.findData(False))
    assert dialog.device_spec() == "serial:COM10?dtr=0"


@pytest.mark.parametrize("language", sorted(ACCESS_DENIED))
def test_a_port_another_program_holds_is_said_so_in_one_sentence(windows, language):
    open_port, _ = windows
    WindowsPort.held["COM4"] = ACCESS_DENIED[language]
    with pytest.raises(DeviceError) as failed:
        SerialDevice(SerialOptions("COM4"), open_port=open_port).open()
    message = str(failed.value)
    assert message.startswith("COM4 is in use by another program (close the Arduino IDE, Thonny")
    assert message.count(".") == 1 and message.endswith(").") and "PermissionError" not in message


def test_other_failures_to_open_keep_pyserials_reason(windows, monkeypatch):
    open_port, _ = windows
    WindowsPort.held["COM9"] = NOT_FOUND
    with pytest.raises(DeviceError, match=r"^Cannot open COM9: .*cannot find the file"):
        SerialDevice(SerialOptions("COM9"), open_port=open_port).open()
    # On Linux the same errno is a permission the user lacks (the dialout group), not a holder.
    monkeypatch.setattr(serial_device, "PLATFORM", "linux")
    WindowsPort.held["COM4"] = ACCESS_DENIED["en"]
    with pytest.raises(DeviceError, match=r"^Cannot open COM4: "):
        SerialDevice(SerialOptions("COM4"), open_port=open_port).open()


def test_the_receive_buffer_is_enlarged_after_opening(windows):
    open_port, opened = windows
    SerialDevice(SerialOptions("COM10"), open_port=open_port)._open()
    assert opened[-1].buffers == (RX_BUFFER_BYTES, RX_BUFFER_BYTES) and RX_BUFFER_BYTES > 4096


def test_a_port_without_buffer_sizes_opens_as_before():
    """pyserial's POSIX and URL ports have no set_buffer_size: nothing is asked of them."""
    port = SerialDevice(SerialOptions("loop://"))._open()
    assert port.is_open and not hasattr(port, "set_buffer_size")
    port.close()


def windows_port(device, description, manufacturer=None, vid=None, pid=None) -> ListPortInfo:
    """A port entry as list_ports_windows makes it: the friendly name as description (with the
    port's name in brackets), the driver's maker as manufacturer, the IDs from the hardware ID,
    and never a product string."""
    info = ListPortInfo(device, skip_link_detection=True)
    info.description, info.manufacturer, info.vid, info.pid = description, manufacturer, vid, pid
    if vid is not None:
        info.hwid = f"USB VID:PID={vid:04X}:{pid:04X} SER=E6614103E7 LOCATION=1-4:x.0"
    return info


WINDOWS_PORTS = [
    windows_port("COM10", "USB Serial Device (COM10)", "Microsoft", 0x2E8A, 0x0005),
    windows_port("COM2", "USB Serial Device (COM2)", "Microsoft", 0x2341, 0x0043),
    windows_port("COM11", "USB Serial Device (COM11)", "Microsoft", 0x1234, 0x5678),
    windows_port("COM1", "Communications Port (COM1)", "(Standard port types)"),
    windows_port("COM4", "Silicon Labs CP210x USB to UART Bridge (COM4)", "Silicon Labs", 0x10C4, 0xEA60),
    windows_port("COM3", "USB-SERIAL CH340 (COM3)", "wch.cn", 0x1A86, 0x7523),
]


def test_windows_ports_are_named_by_their_board_and_ids_in_natural_order(monkeypatch):
    monkeypatch.setattr(serial.tools.list_ports, "comports", lambda: list(WINDOWS_PORTS))
    assert list_ports() == [
        ("COM1", "Communications Port"),
        ("COM2", "Arduino USB Serial Device (2341:0043)"),
        ("COM3", "WCH USB-SERIAL CH340 (1A86:7523)"),
        ("COM4", "Silicon Labs CP210x USB to UART Bridge (10C4:EA60)"),
        ("COM10", "Raspberry Pi Pico (2E8A:0005)"),
        ("COM11", "USB Serial Device (1234:5678)"),
    ]


def test_the_ids_follow_a_product_string_where_the_system_gives_one():
    info = windows_port("/dev/ttyACM0", "Board CDC", "MicroPython", 0x2E8A, 0x0005)
    info.product = "Board in FS mode"
    assert port_description(info) == "MicroPython Board in FS mode (2E8A:0005)"


def test_the_dialog_lists_com10_with_its_board_and_ids(qtbot, monkeypatch):
    monkeypatch.setattr(serial.tools.list_ports, "comports", lambda: list(WINDOWS_PORTS))
    dialog = SettingsDialog(AcquisitionSettings(), "serial:COM10")
    qtbot.addWidget(dialog)
    port = dialog.device.port
    assert port.currentText() == "COM10 — Raspberry Pi Pico (2E8A:0005)"
    assert [port.itemData(i) for i in range(port.count())] == [
        "COM1",
        "COM2",
        "COM3",
        "COM4",
        "COM10",
        "COM11",
    ]
    assert dialog.device_spec() == "serial:COM10"
