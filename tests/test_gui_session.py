"""The window on a session file: where recordings go, the browser, New/Open/Save As, imports."""

from __future__ import annotations

import subprocess
import sys
from datetime import datetime, timezone
from pathlib import Path

import numpy as np
import pytest
from conftest import wait_for_rows
from fakes import ramp
from PySide6.QtCore import QMimeData, QPointF, Qt, QUrl
from PySide6.QtGui import QDropEvent
from PySide6.QtWidgets import QMessageBox

from gyrosoft.acquisition.adc import Conversion
from gyrosoft.acquisition.device import DeviceInfo, StreamFormat
from gyrosoft.acquisition.recording import RecordingInfo
from gyrosoft.settings import AcquisitionSettings, SettingsFile
from gyrosoft.storage.export import export_recording
from gyrosoft.storage.session import Session
from gyrosoft.storage.spans import rows_between
from gyrosoft.ui.export_flow import ExportRequest
from gyrosoft.ui.main_window import MainWindow
from gyrosoft.ui.session_manager import SessionManager


@pytest.fixture
def make_window(qtbot, config_dir):
    windows = []

    def make():
        w = MainWindow(device_spec="sim:seed=5", settings_file=SettingsFile(config_dir / "settings.json"))
        w.apply_settings(AcquisitionSettings(step_ms=100, points=100, channels=2))
        w.show()
        qtbot.waitExposed(w)
        windows.append(w)
        return w

    yield make
    for w in windows:
        w.close()


def acquire(qtbot, window, samples):
    window.action_start.trigger()
    qtbot.waitUntil(
        lambda: window.recording is not None and window.recording.n_samples >= samples, timeout=10_000
    )
    window.action_stop.trigger()
    qtbot.waitUntil(lambda: finished(window), timeout=3000)


def finished(window) -> bool:
    """The run is over and the window has taken note of it (its display timer stopped)."""
    return not window.running and not window.timer.isActive() and window.action_start.isEnabled()


def stored_table(session, rows, channels=2, rate=100.0):
    info = RecordingInfo(
        AcquisitionSettings(step_ms=1000 / rate, points=1, channels=channels),
        StreamFormat(channels, rate, Conversion(12, -5, 5, 1)),
        DeviceInfo("test", "Test table"),
        datetime.now(timezone.utc),
    )
    return session.add_table("Long run", info, np.arange(rows), ramp(0, rows, channels))


def test_a_new_window_works_in_the_scratch_session(qtbot, make_window):
    window = make_window()
    assert window.sessions.session.path == SessionManager.scratch_path()
    assert window.windowTitle() == "Scratch session — Gyrosoft"
    acquire(qtbot, window, 150)
    [summary] = window.sessions.session.recordings()
    assert summary.state == "complete" and summary.n_samples >= 150
    assert window.browser.table.item(0, 0).text() == "h 0°, δ 0°"
    # The recording is on disk: another connection sees every sample the window shows.
    on_disk = Session.open(window.sessions.session.path)
    rec = on_disk.recording(summary.id)
    assert np.array_equal(rec.rows(0, summary.n_samples)[1], window.recording.rows(0, summary.n_samples)[1])


def test_the_browser_renames_annotates_and_deletes(qtbot, make_window, monkeypatch):
    window = make_window()
    acquire(qtbot, window, 50)
    acquire(qtbot, window, 50)
    browser = window.browser
    browser.table.item(0, 0).setText("Position 1, +1 g")
    browser.select(window.sessions.session.recordings()[0].id)
    browser.operator.setText("Kovalenko")
    browser.operator.editingFinished.emit()
    browser.notes.setPlainText("h = 0°, δ = 0°")
    browser.notes.finished.emit()
    first = window.sessions.session.recordings()[0]
    assert (first.name, first.operator, first.notes) == ("Position 1, +1 g", "Kovalenko", "h = 0°, δ = 0°")
    monkeypatch.setattr(browser, "confirm", lambda title, text: "Position 1, +1 g" in text)
    browser.delete_selected()
    assert [s.name for s in window.sessions.session.recordings()] == ["h 0°, δ 0° (2)"]
    assert browser.table.rowCount() == 1


def test_selecting_a_long_recording_draws_its_overview_and_pages_its_table(qtbot, make_window):
    window = make_window()
    rid = stored_table(window.sessions.session, 3_000_000)
    window.browser.refresh(select=rid)
    assert window.recording.n_samples == 3_000_000
    qtbot.waitUntil(lambda: window.plots.points_drawn() > 0, timeout=2000)
    assert window.plots.points_drawn() <= 4 * window.plots.width()
    assert window.table_model.rowCount() == 3_000_000
    assert window.table_model.sample(2_999_999)[0] == 2_999_999
    assert "3,000,000" in window.status.labels["recorded"].text()


def test_save_as_carries_on_in_the_copy_and_lists_it_as_recent(qtbot, make_window, tmp_path):
    window = make_window()
    acquire(qtbot, window, 30)
    target = tmp_path / "Lab 3 calibration.gyro"
    assert window.sessions.save_as(target)
    assert window.sessions.session.path == target and window.windowTitle() == "Lab 3 calibration — Gyrosoft"
    assert len(window.sessions.session.recordings()) == 1
    assert window.sessions.recent()[0] == str(target)
    window.sessions.new()
    assert window.sessions.session.recordings() == [] and window.browser.table.rowCount() == 0
    again = make_window()  # the next start opens the session used last
    assert again.sessions.session.path == window.sessions.session.path


def test_opening_a_session_left_by_a_crash_says_what_was_recovered(
    qtbot, make_window, tmp_path, no_questions
):
    path = tmp_path / "crashed.gyro"
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "gyrosoft",
            "record",
            "--device",
            "sim:seed=1",
            "--seconds",
            "30",
            "--out",
            str(path),
        ]
    )
    wait_for_rows(path, 100)[0].close()
    proc.kill()  # SIGKILL; TerminateProcess on Windows
    proc.wait()
    window = make_window()
    assert window.sessions.open(path)
    assert "were left unfinished" in no_questions[-1]
    assert window.browser.table.item(0, 5).text() == "recovered after a crash"


def test_dropping_a_file_imports_it_and_a_session_opens_it(qtbot, make_window, short_recording, tmp_path):
    window = make_window()
    exported = export_recording(short_recording, tmp_path / "old run.txt")

    def drop(path: Path) -> None:
        mime = QMimeData()
        mime.setUrls([QUrl.fromLocalFile(str(path))])
        event = QDropEvent(
            QPointF(10, 10),
            Qt.DropAction.CopyAction,
            mime,
            Qt.MouseButton.LeftButton,
            Qt.KeyboardModifier.NoModifier,
        )
        window.dropEvent(event)

    drop(exported)
    [summary] = window.sessions.session.recordings()
    assert summary.name == "old run" and summary.n_samples == 2000 and summary.source == str(exported)
    rec = window.sessions.session.recording(summary.id)
    assert np.array_equal(rec.rows(0, 2000)[1], short_recording.rows(0, 2000)[1])
    other = tmp_path / "other.gyro"
    Session.create(other).close()
    drop(other)
    assert window.sessions.session.path == other


def test_exporting_the_span_in_view(qtbot, make_window, tmp_path):
    window = make_window()
    rid = stored_table(window.sessions.session, 10_000)
    window.browser.refresh(select=rid)

    rows = rows_between(window.recording, 20.0, 30.0)
    job = window.run_export(
        ExportRequest(
            tmp_path / "span.txt",
            __import__("gyrosoft.storage.export").storage.export.ExportOptions(),
            False,
            rows=rows,
        )
    )
    with qtbot.waitSignal(job.done, timeout=10_000):
        pass
    lines = [
        ln
        for ln in (tmp_path / "span.txt").read_text(encoding="utf-8").splitlines()
        if not ln.startswith("#")
    ]
    assert len(lines) == 1 + 1000 and lines[1].startswith("20.0000000")
    text = (tmp_path / "span.txt").read_text(encoding="utf-8")
    assert "# first_row: 2000" in text and "# recording_name: Long run" in text


def test_an_old_gyrosoft_table_imports_as_volts_and_shows(qtbot, make_window, tmp_path, monkeypatch):
    from PySide6.QtWidgets import QInputDialog

    old = tmp_path / "old program.txt"
    values = [-1.289, -1.289, -1.292, -1.292, -1.289]
    old.write_text(
        "Таблица\n\t0\t1\t2\t3\t4\nКанал 0\t" + "\t".join(map(str, values)) + "\n", encoding="utf-8"
    )
    monkeypatch.setattr(
        QInputDialog, "getDouble", lambda *args, **kwargs: (100.0, True)
    )  # the rate asked for
    window = make_window()
    rid = window.sessions.import_file(old, default_rate=50.0)
    assert rid is not None and window.browser.current_id() == rid
    rec = window.recording
    assert rec.sample_rate_hz == 100.0 and rec.rows(0, 5)[1][:, 0].tolist() == values
    assert window.table_model.data(window.table_model.index(2, 1)) == "-1.2920000"  # µV resolution
    qtbot.waitUntil(lambda: window.plots.points_drawn() == 5, timeout=2000)


def test_a_bad_file_is_refused_and_the_session_left_as_it_was(qtbot, make_window, tmp_path, monkeypatch):
    warned = []
    monkeypatch.setattr(QMessageBox, "warning", lambda parent, title, text: warned.append(text))
    bad = tmp_path / "broken.xlsx"
    bad.write_bytes(b"PK\x03\x04 not really a zip")
    window = make_window()
    assert window.sessions.import_file(bad, default_rate=100.0) is None
    assert "broken.xlsx" in warned[0] and window.sessions.session.recordings() == []


def test_notes_typed_while_recording_are_kept(qtbot, make_window):
    window = make_window()
    window.action_start.trigger()
    qtbot.waitUntil(lambda: window.running and window.browser.current_id() is not None, timeout=5000)
    window.browser.notes.setPlainText("typed during the run")  # not yet saved: the field has focus
    window.action_stop.trigger()
    qtbot.waitUntil(lambda: finished(window), timeout=3000)
    assert window.sessions.session.recordings()[0].notes == "typed during the run"
    assert window.action_open_session.isEnabled()  # the session may change again after the run


def test_the_session_cannot_change_under_a_running_recording(qtbot, make_window):
    window = make_window()
    window.action_start.trigger()
    qtbot.waitUntil(lambda: window.running, timeout=5000)
    for name in ("action_new_session", "action_open_session", "action_save_session_as", "action_import"):
        assert not getattr(window, name).isEnabled(), name
    window.action_stop.trigger()
    qtbot.waitUntil(lambda: finished(window), timeout=3000)
