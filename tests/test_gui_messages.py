"""Messages that come from outside ui/ (files, devices, settings, the engine) are shown in the
interface's language: a sample of each source, with the window in Ukrainian (and one in Russian).
The CLI's English for the same faults is tested where the CLI is (test_cli*.py, test_fault_matrix.py)."""

from __future__ import annotations

import json

import pytest
from PySide6.QtWidgets import QMessageBox
from serial_emulator import EmulatedDevice

from gyrosoft.acquisition.engine import State
from gyrosoft.settings import AcquisitionSettings, SettingsFile
from gyrosoft.storage.chunks import ExportOptions
from gyrosoft.ui.export_flow import ExportRequest
from gyrosoft.ui.language import TRANSLATIONS
from gyrosoft.ui.main_window import MainWindow


@pytest.fixture
def ukrainian(monkeypatch):
    """Windows made in this test speak Ukrainian; the next test starts in English."""
    monkeypatch.setenv("GYROSOFT_LANGUAGE", "uk")
    yield
    TRANSLATIONS.install("en")


def make_window(qtbot, config_dir, spec="sim:seed=5"):
    window = MainWindow(device_spec=spec, settings_file=SettingsFile(config_dir / "settings.json"))
    qtbot.addWidget(window)
    window.show()
    qtbot.waitExposed(window)
    assert TRANSLATIONS.language == window.prefs.get("language", TRANSLATIONS.language)
    return window


def warning_text(qtbot, window) -> str:
    qtbot.waitUntil(lambda: window.findChild(QMessageBox, "warning_box") is not None, timeout=10_000)
    box = window.findChild(QMessageBox, "warning_box")
    text = box.text()
    box.accept()
    return text


def test_an_unreadable_import_is_told_in_ukrainian(qtbot, config_dir, tmp_path, monkeypatch, ukrainian):
    warned: list[str] = []
    monkeypatch.setattr(QMessageBox, "warning", lambda parent, title, text: warned.append(text))
    empty, missing = tmp_path / "empty.csv", tmp_path / "gone.csv"
    empty.write_bytes(b"")
    window = make_window(qtbot, config_dir)
    assert TRANSLATIONS.language == "uk"
    assert window.sessions.import_file(empty, default_rate=100.0) is None
    assert window.sessions.import_file(missing, default_rate=100.0) is None
    assert warned == ["empty.csv: порожній файл", f"{missing}: такого файлу немає"]
    window.close()


def test_a_device_that_fails_to_open_is_told_in_ukrainian(qtbot, config_dir, ukrainian):
    window = make_window(qtbot, config_dir, spec="serial:/dev/does-not-exist-9")
    window.action_start.trigger()
    text = warning_text(qtbot, window)
    assert text.startswith("Не вдається відкрити /dev/does-not-exist-9: "), text
    assert "Cannot open" not in text
    window.close()


@pytest.fixture
def board(tmp_path):
    emu = EmulatedDevice(tmp_path)
    yield emu
    emu.close()


def test_a_serial_link_lost_is_told_in_ukrainian(qtbot, config_dir, board, ukrainian):
    window = make_window(qtbot, config_dir, spec=f"serial:{board.link}")
    window.apply_settings(AcquisitionSettings(step_ms=500, points=1000, channels=2))
    window.action_start.trigger()
    qtbot.waitUntil(lambda: window.recording is not None and window.recording.n_samples > 200, timeout=5000)
    board.unplug()
    text = warning_text(qtbot, window)
    assert text.startswith(f"Втрачено з'єднання з {board.link}: "), text
    assert text.endswith("відліків, записаних до цього, збережено."), text
    assert window.engine.state is State.FAILED
    assert window.statusBar().currentMessage().startswith(f"Зупинено: Втрачено з'єднання з {board.link}: ")
    window.close()


def test_reconnecting_is_told_in_russian(qtbot, config_dir, board, monkeypatch):
    monkeypatch.setenv("GYROSOFT_LANGUAGE", "ru")
    try:
        window = make_window(qtbot, config_dir, spec=f"serial:{board.link}?reconnect=1")
        window.apply_settings(AcquisitionSettings(step_ms=500, points=1000, channels=2))
        window.action_start.trigger()
        started = lambda: window.recording is not None and window.recording.n_samples > 200  # noqa: E731
        qtbot.waitUntil(started, timeout=5000)
        board.unplug()
        link = window.status.labels["link"]
        qtbot.waitUntil(lambda: "переподключение" in link.text(), timeout=3000)
        assert link.text() == f"Соединение с {board.link} потеряно; переподключение…"
        window.engine.stop(2.0)
        window.close()
    finally:
        TRANSLATIONS.install("en")


def test_a_bad_stored_settings_value_is_told_in_ukrainian(qtbot, config_dir, ukrainian):
    config_dir.mkdir(parents=True, exist_ok=True)
    (config_dir / "settings.json").write_text(json.dumps({"acquisition": {"gain": "abc"}}), encoding="utf-8")
    window = make_window(qtbot, config_dir)
    message = window.statusBar().currentMessage()
    assert "gain: очікувалося число, отримано 'abc'" in message, message
    assert "expected" not in message and window.settings == AcquisitionSettings()
    window.close()


def test_an_export_that_cannot_be_written_is_told_in_ukrainian(qtbot, config_dir, tmp_path, ukrainian):
    window = make_window(qtbot, config_dir)
    window.apply_settings(AcquisitionSettings(step_ms=100, points=50, channels=2))
    window.action_start.trigger()
    qtbot.waitUntil(lambda: window.recording is not None and window.recording.n_samples > 100, timeout=5000)
    window.action_stop.trigger()
    qtbot.waitUntil(lambda: not window.running, timeout=5000)
    target = tmp_path / "no such folder" / "run.csv"
    job = window.run_export(ExportRequest(target, ExportOptions(), open_after=False))
    with qtbot.waitSignal(job.done, timeout=10_000):
        pass
    assert warning_text(qtbot, window) == f"{target}: теки {target.parent} не існує"
    assert not target.parent.exists()
    window.close()


def test_a_bad_stored_device_is_told_in_ukrainian(qtbot, config_dir, ukrainian):
    config_dir.mkdir(parents=True, exist_ok=True)
    stored = {"ui": {"device": "sim:bits=99"}}
    (config_dir / "settings.json").write_text(json.dumps(stored), encoding="utf-8")
    window = MainWindow(settings_file=SettingsFile(config_dir / "settings.json"))
    qtbot.addWidget(window)
    message = window.statusBar().currentMessage()
    assert "опис пристрою 'sim:bits=99': bits має бути 1…16 (отримано 99)" in message, message
    assert window.device_spec == "sim"
    window.close()
