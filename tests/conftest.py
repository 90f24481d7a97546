"""Shared test setup: Qt offscreen, settings in a temporary folder, seeded data."""

from __future__ import annotations

import os

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

import pytest

from gyrosoft.acquisition.engine import Engine
from gyrosoft.acquisition.recording import MemoryRecording
from gyrosoft.acquisition.sim_model import SimParams
from gyrosoft.acquisition.simulator import SimulatorDevice
from gyrosoft.settings import AcquisitionSettings


@pytest.fixture(autouse=True)
def config_dir(tmp_path, monkeypatch):
    """Every test gets its own settings folder; none touches the user's."""
    folder = tmp_path / "config"
    monkeypatch.setenv("GYROSOFT_CONFIG_DIR", str(folder))
    monkeypatch.setenv("GYROSOFT_DATA_DIR", str(tmp_path / "data"))
    monkeypatch.setenv("GYROSOFT_LANGUAGE", "en")  # the tests read English, whatever the machine's locale
    return folder


@pytest.fixture(autouse=True)
def garbage_on_the_gui_thread(request):
    """In window tests, Python's cycle collector must not run in a worker thread (it would free
    Qt objects there and deadlock: see gyrosoft/ui/gui_gc.py): off during the test, and run here,
    on the GUI thread, once the test's windows are deleted."""
    if "qtbot" not in request.fixturenames:
        yield
        return
    import gc

    from PySide6.QtCore import QCoreApplication, QEvent

    gc.disable()
    yield
    QCoreApplication.sendPostedEvents(None, QEvent.Type.DeferredDelete)
    gc.collect()
    gc.enable()


@pytest.fixture(autouse=True)
def no_questions(monkeypatch, request):
    """In window tests, a modal question nobody answers would hang the run: fail instead.
    Information boxes are collected (the list returned) instead of shown."""
    told: list[str] = []
    if "qtbot" not in request.fixturenames:
        return told
    from PySide6.QtWidgets import QMessageBox

    def question(parent, title, text, *args, **kwargs):
        raise AssertionError(f"unexpected question: {title}: {text}")

    monkeypatch.setattr(QMessageBox, "question", question)
    monkeypatch.setattr(QMessageBox, "information", lambda parent, title, text: told.append(text))
    return told


def record(settings: AcquisitionSettings, **params) -> MemoryRecording:
    """A finished recording from the simulator at fast pace (seed 1 unless given)."""
    params.setdefault("seed", 1)
    params.setdefault("pace", "fast")
    rec = MemoryRecording()
    engine = Engine(SimulatorDevice(SimParams(**params)), settings, rec)
    engine.start()
    assert engine.wait(60), "the engine did not finish"
    assert engine.status().message in ("recording length reached", "stopped by the user"), engine.status()
    return rec


@pytest.fixture
def short_recording() -> MemoryRecording:
    """2 channels, 100 S/s, 20 s."""
    return record(AcquisitionSettings(step_ms=500, points=50, channels=2, length_s=20))


def wait_for_rows(path, rows, seconds=30):
    """Poll a session another process is writing until its first recording has *rows* samples."""
    import time

    from gyrosoft.storage.session import Session, SessionError

    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if path.exists():
            try:
                session = Session.open(path)
            except SessionError:  # still being created by the writer
                session = None
            if session is not None:
                summaries = session.recordings()
                if summaries and summaries[0].n_samples >= rows:
                    return session, summaries[0]
                session.close()
        time.sleep(0.05)
    raise AssertionError(f"{path} did not reach {rows} samples in {seconds} s")


@pytest.fixture
def window(qtbot, config_dir):
    """The main window on a seeded simulator, shown offscreen, with its own settings file."""
    from gyrosoft.settings import SettingsFile
    from gyrosoft.ui.main_window import MainWindow  # Qt only for the tests that ask for a window

    w = MainWindow(device_spec="sim:seed=5", settings_file=SettingsFile(config_dir / "settings.json"))
    w.show()
    qtbot.waitExposed(w)
    yield w
    w.close()
    w.deleteLater()
