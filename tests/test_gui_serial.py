"""The window with a serial board (emulated on a real pty): choosing it, watching the link, losing it."""

from __future__ import annotations

import pytest
from PySide6.QtWidgets import QDialogButtonBox, QMessageBox
from serial_emulator import EmulatedDevice

from gyrosoft.acquisition.engine import State
from gyrosoft.settings import AcquisitionSettings, SettingsFile
from gyrosoft.ui import device_panel as device_panel_module
from gyrosoft.ui.main_window import MainWindow
from gyrosoft.ui.settings_dialog import SettingsDialog

SETTINGS = AcquisitionSettings(step_ms=500, points=1000, channels=2)


@pytest.fixture
def board(tmp_path):
    emu = EmulatedDevice(tmp_path)
    yield emu
    emu.close()


@pytest.fixture
def window(qtbot, config_dir):
    w = MainWindow(device_spec="sim", settings_file=SettingsFile(config_dir / "settings.json"))
    w.apply_settings(SETTINGS)
    w.show()
    qtbot.waitExposed(w)
    yield w
    if w.engine is not None:
        w.engine.stop(2.0)
    w.close()


def test_the_settings_dialog_builds_a_serial_device_spec(qtbot, monkeypatch):
    ports = [[("/dev/ttyACM0", "Pico")]]
    monkeypatch.setattr(device_panel_module, "list_ports", lambda: ports[0])
    dialog = SettingsDialog(SETTINGS, "sim")
    qtbot.addWidget(dialog)
    d = dialog.device
    d.kind.setCurrentIndex(1)
    assert d.port.itemText(0) == "/dev/ttyACM0 — Pico" and d.port_url() == "/dev/ttyACM0"
    d.baud.setCurrentText("115200")
    d.format.setCurrentIndex(1)
    d.values.setCurrentIndex(1)
    d.dtr.setCurrentIndex(d.dtr.findData(False))
    d.reconnect.setChecked(True)
    assert dialog.device_spec() == (
        "serial:/dev/ttyACM0?baud=115200&format=ascii&values=volts&dtr=0&reconnect=1"
    )
    assert dialog.ok_button.isEnabled()
    ports[0] = [("/dev/ttyACM0", "Pico"), ("/dev/ttyUSB0", "FTDI")]  # a board plugged in
    d.refresh_ports()
    assert [d.port.itemData(i) for i in range(d.port.count())] == ["/dev/ttyACM0", "/dev/ttyUSB0"]
    assert d.port_url() == "/dev/ttyACM0"
    d.baud.setCurrentText("fast")
    assert not dialog.ok_button.isEnabled() and "baud rate" in d.errors["baud"].text()


def test_a_stored_serial_spec_opens_in_the_dialog_as_it_was(qtbot):
    spec = "serial:socket://lab:7000?logging=debug&baud=57600&format=ascii&rts=0&oversample=4"
    dialog = SettingsDialog(SETTINGS, spec)
    qtbot.addWidget(dialog)
    assert dialog.device_spec() == spec


def test_replay_needs_a_file(qtbot, tmp_path):
    dialog = SettingsDialog(SETTINGS, "replay:")
    qtbot.addWidget(dialog)
    assert not dialog.ok_button.isEnabled()
    assert dialog.device.errors["replay_file"].text() == "Choose the file to replay."


def test_recording_from_the_board_shows_the_link_and_an_unplug(qtbot, window, board):
    window.apply_device(f"serial:{board.link}")
    # A real head is turned by hand: the panel records the angles the operator says were set.
    assert window.head_panel.h.isEnabled() and "Record" in window.head_panel.set_button.text()
    window.action_start.trigger()
    qtbot.waitUntil(lambda: window.recording is not None and window.recording.n_samples > 400, timeout=5000)
    head = [e for e in window.recording.snapshot().events if e.kind == "head"]
    assert head and head[0].index == 0 and head[0].data["source"] == "operator"
    qtbot.waitUntil(lambda: "Frames" in window.status.labels["link"].text(), timeout=2000)
    assert "CRC errors 0" in window.status.labels["link"].text()
    assert "Emulator" in window.status.labels["device"].text()
    recorded = window.recording.n_samples
    board.unplug()
    qtbot.waitUntil(lambda: window.findChild(QMessageBox, "warning_box") is not None, timeout=5000)
    box = window.findChild(QMessageBox, "warning_box")
    assert f"Lost the connection to {board.link}" in box.text() and "are kept" in box.text()
    assert window.engine.state is State.FAILED and window.recording.n_samples >= recorded
    assert window.action_export_excel.isEnabled() and window.action_start.isEnabled()
    box.accept()


def test_reconnecting_is_shown_and_recording_resumes(qtbot, window, board):
    window.apply_device(f"serial:{board.link}?reconnect=1")
    window.action_start.trigger()
    qtbot.waitUntil(lambda: window.recording is not None and window.recording.n_samples > 200, timeout=5000)
    board.unplug()
    qtbot.waitUntil(lambda: "reconnecting" in window.status.labels["link"].text(), timeout=3000)
    before = window.recording.n_samples
    board.plug_in()
    qtbot.waitUntil(lambda: window.recording.n_samples > before + 200, timeout=5000)
    # The status bar follows at 5 Hz: its next update says the link is back.
    qtbot.waitUntil(lambda: "Frames" in window.status.labels["link"].text(), timeout=2000)
    assert window.running and [e.kind for e in window.recording.events] == ["head", "segment"]


def test_the_dialog_ok_applies_the_device(qtbot, window, board, monkeypatch):
    from PySide6.QtCore import QTimer
    from PySide6.QtWidgets import QApplication

    def choose(dialog):
        dialog.device.kind.setCurrentIndex(1)
        dialog.device.port.setCurrentText(str(board.link))
        dialog.buttons.button(QDialogButtonBox.StandardButton.Ok).click()

    def poll():
        dialog = QApplication.activeModalWidget()
        if dialog is None:
            QTimer.singleShot(20, poll)
        else:
            choose(dialog)

    QTimer.singleShot(0, poll)
    window.action_settings.trigger()
    assert window.device_spec == f"serial:{board.link}"
    assert window.settings_file.read()[0]["ui"]["device"] == f"serial:{board.link}"
