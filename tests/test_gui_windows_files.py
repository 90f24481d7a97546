"""The window with Windows' file semantics: the export dialog refuses a file Excel holds open and
offers CSV with a byte order mark; a session on a network drive says so; a recording whose
writer's lock Windows frees late is recovered while the browser shows it."""

from __future__ import annotations

from pathlib import Path

import pytest
from fakes import ScriptedDevice, ramp
from PySide6.QtWidgets import QDialog, QDialogButtonBox
from windows_files import held_open_fixture  # noqa: F401  (the fixture held_open)

from gyrosoft.acquisition.device import Block, EndOfStream
from gyrosoft.acquisition.engine import Engine
from gyrosoft.settings import AcquisitionSettings, SettingsFile
from gyrosoft.storage import places
from gyrosoft.storage import session as session_module
from gyrosoft.storage.filelock import FileLock
from gyrosoft.storage.session import Session
from gyrosoft.storage.session_writer import lock_path
from gyrosoft.ui.export_flow import ExportDialog
from gyrosoft.ui.language import TRANSLATIONS
from gyrosoft.ui.recording_browser import RecordingBrowser

IN_USE = "is in use by another program (close it in Excel and try again)"


@pytest.fixture
def english_after():
    yield
    TRANSLATIONS.install("en")


def dialog_for(qtbot, target: Path, suffix=".csv") -> ExportDialog:
    dialog = ExportDialog(suffix, target, legacy=False, open_after=False)
    qtbot.addWidget(dialog)
    dialog.show()
    return dialog


def press_export(dialog):
    dialog.buttons.button(QDialogButtonBox.StandardButton.Ok).click()


def test_the_export_dialog_says_excel_holds_the_file_and_stays_open(qtbot, tmp_path, held_open):
    target = tmp_path / "run.csv"
    target.write_text("open in Excel")
    held_open.hold_as_excel(target)
    dialog = dialog_for(qtbot, target)
    press_export(dialog)
    assert dialog.result() != QDialog.DialogCode.Accepted and dialog.isVisible()
    assert dialog.problem.isVisible() and dialog.problem.text() == f"{target} {IN_USE}"
    held_open.release(target)  # closed in Excel
    press_export(dialog)
    assert dialog.result() == QDialog.DialogCode.Accepted
    assert target.read_text() == "open in Excel"  # the dialog only looked


def test_the_export_dialog_says_it_in_ukrainian(qtbot, tmp_path, held_open, english_after):
    TRANSLATIONS.install("uk")
    target = tmp_path / "run.csv"
    target.write_text("x")
    held_open.hold_as_excel(target)
    dialog = dialog_for(qtbot, target)
    press_export(dialog)
    assert str(target) in dialog.problem.text()
    assert "іншою програмою" in dialog.problem.text() and "Excel" in dialog.problem.text()


def test_the_export_dialog_refuses_a_name_windows_refuses(qtbot, tmp_path, monkeypatch):
    monkeypatch.setattr("gyrosoft.files.names.windows", lambda: True)
    dialog = dialog_for(qtbot, tmp_path / "CON.csv")
    press_export(dialog)
    assert dialog.result() != QDialog.DialogCode.Accepted
    assert "CON is a device name Windows reserves" in dialog.problem.text()
    dialog.path.setText(str(tmp_path / "run.csv"))
    assert not dialog.problem.isVisible()  # said again only when pressed again
    press_export(dialog)
    assert dialog.result() == QDialog.DialogCode.Accepted


def test_csv_for_excel_gets_a_bom_unless_asked_otherwise(qtbot, tmp_path):
    dialog = dialog_for(qtbot, tmp_path / "run.csv")
    assert dialog.encoding.isEnabled() and dialog.request().options.bom is True
    dialog.encoding.setCurrentIndex(1)
    assert dialog.request().options.bom is False
    dialog.encoding.setCurrentIndex(0)
    dialog.format.setCurrentIndex(dialog.format.findData(".txt"))
    assert not dialog.encoding.isEnabled() and dialog.request().options.bom is False
    excel = dialog_for(qtbot, tmp_path / "run.xlsx", ".xlsx")
    assert excel.request().options.bom is False


def test_the_window_exports_csv_for_excel_with_a_bom_and_remembers_the_choice(qtbot, window, tmp_path):
    from test_gui import acquire, when_modal

    acquire(qtbot, window, 30)
    target = tmp_path / "excel.csv"

    def choose(dialog):
        dialog.path.setText(str(target))
        dialog.format.setCurrentIndex(dialog.format.findData(".csv"))
        dialog.encoding.setCurrentIndex(1)  # without
        dialog.buttons.button(QDialogButtonBox.StandardButton.Ok).click()

    when_modal(qtbot, choose)
    window.export_dialog(".csv")
    qtbot.waitUntil(target.exists, timeout=10_000)
    qtbot.waitUntil(lambda: window.export_job is None, timeout=5000)
    assert not target.read_bytes().startswith(b"\xef\xbb\xbf")
    assert window.prefs["export_bom"] is False


def test_an_export_the_file_is_taken_during_says_so_translatably(qtbot, window, tmp_path, held_open):
    from test_gui import acquire

    from gyrosoft.storage.export import ExportOptions
    from gyrosoft.ui.export_flow import ExportRequest

    acquire(qtbot, window, 30)
    target = tmp_path / "taken.xlsx"
    held_open.hold(target)  # taken after the dialog's check: the final replace is refused
    monkey = pytest.MonkeyPatch()
    monkey.setattr("gyrosoft.files.in_use.time.sleep", lambda s: None)
    try:
        window.run_export(ExportRequest(target, ExportOptions(), open_after=False))
        qtbot.waitUntil(lambda: window.export_job is None, timeout=10_000)
    finally:
        monkey.undo()
    box = window.findChild(QDialog, "warning_box")
    assert box is not None and box.text() == f"{target} {IN_USE}"
    assert sorted(p.name for p in tmp_path.iterdir() if "partial" in p.name) == []


# --- the window's other writers: pictures, tables, the lab report ---------------------------------
def warning_text(window) -> str:
    box = window.findChild(QDialog, "warning_box")
    assert box is not None, "no warning shown"
    return box.text()


def test_a_picture_over_a_file_a_viewer_holds_is_refused_in_the_windows_language(
    qtbot, window, tmp_path, held_open, english_after, monkeypatch
):
    monkeypatch.setattr("gyrosoft.files.in_use.time.sleep", lambda s: None)
    TRANSLATIONS.install("uk")
    folder = tmp_path / "pictures"
    folder.mkdir()
    target = folder / "plots.png"
    target.write_bytes(b"shown in Photos")
    held_open.hold_as_excel(target)
    window.save_picture(target)
    text = warning_text(window)
    assert "іншою програмою" in text and str(target) in text and "in use" not in text
    assert text.count(str(target)) == 1  # said once, not "path: path is …"
    assert [p.name for p in folder.iterdir()] == ["plots.png"] and target.read_bytes() == b"shown in Photos"


def test_a_picture_under_a_name_windows_refuses_is_refused(qtbot, window, tmp_path, monkeypatch):
    monkeypatch.setattr("gyrosoft.files.names.windows", lambda: True)
    folder = tmp_path / "pictures"
    folder.mkdir()
    window.save_picture(folder / "CON.png")
    assert warning_text(window).startswith("CON.png: CON is a device name Windows reserves")
    assert list(folder.iterdir()) == []


def test_a_noise_table_over_a_csv_excel_holds_says_so_in_the_windows_language(
    qtbot, tmp_path, held_open, english_after, monkeypatch
):
    from gyrosoft.ui.tabs.noise.figure import ExportPlace
    from gyrosoft.ui.tabs.noise.tables import TablePanel

    monkeypatch.setattr("gyrosoft.files.in_use.time.sleep", lambda s: None)
    TRANSLATIONS.install("ru")
    target = tmp_path / "gyrosoft-stats.csv"
    target.write_text("open in Excel")
    held_open.hold_as_excel(target)
    place = ExportPlace(tmp_path)
    monkeypatch.setattr(place, "ask", lambda *args: (target, ""))  # the file dialog's answer
    table = TablePanel("stats", "Statistics", place)
    qtbot.addWidget(table)
    table.export_dialog()
    assert "другой программой" in table.title.toolTip() and str(target) in table.title.toolTip()
    assert target.read_text() == "open in Excel"


def test_the_lab_report_over_a_pdf_a_reader_holds_is_refused_before_its_work(
    qtbot, window, tmp_path, held_open, monkeypatch
):
    from test_gui import acquire

    monkeypatch.setattr("gyrosoft.files.in_use.time.sleep", lambda s: None)
    acquire(qtbot, window, 30)
    target = tmp_path / "report.pdf"
    target.write_bytes(b"%PDF open in a reader")
    held_open.hold_as_excel(target)
    assert window.write_report(target) is None and window.report_job is None  # nothing was built
    assert warning_text(window) == f"{target} {IN_USE}"
    assert target.read_bytes() == b"%PDF open in a reader"


# --- a session on a network drive ------------------------------------------------------------------
def test_the_window_says_a_session_is_on_a_network_drive(qtbot, tmp_path, config_dir, monkeypatch):
    from gyrosoft.ui.main_window import MainWindow

    mounts = tmp_path / "mounts"
    mounts.write_text(f"//nas/lab {tmp_path / 'data'} cifs rw 0 0\n")
    monkeypatch.setattr(places, "MOUNTS", mounts)
    w = MainWindow(device_spec="sim:seed=5", settings_file=SettingsFile(config_dir / "settings.json"))
    qtbot.addWidget(w)
    w.show()
    assert w.sessions.session.journal == "delete"
    assert "is on a network drive" in w.statusBar().currentMessage()
    assert "only one program at a time" in w.statusBar().currentMessage()


# --- recovery retried while the browser shows the recording ----------------------------------------
def test_the_browser_recovers_a_recording_once_windows_frees_its_lock(
    qtbot, tmp_path, held_open, monkeypatch
):
    import subprocess
    import sys

    path = tmp_path / "crashed.gyro"
    session = Session.create(path)
    engine = Engine(
        ScriptedDevice([Block(0, ramp(0, 30)), EndOfStream()]), AcquisitionSettings(), session.new_recording()
    )
    engine.start()
    assert engine.wait(30)
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    session.con.execute("UPDATE recordings SET state = 'recording', writer_pid = ?", (dead.pid,))
    rid = session.recordings()[0].id
    session.close()
    late = FileLock(lock_path(path, rid))
    assert late.acquire()  # what Windows has not yet freed
    held_open.hold(late.path)
    monkeypatch.setattr(session_module, "_pause", lambda s: None)
    opened = Session.open(path)
    browser = RecordingBrowser()
    qtbot.addWidget(browser)
    browser.set_session(opened)
    assert browser.table.item(0, 5).text() == "recording"
    timer = browser.findChild(type(browser._recovery), "recovery_retry")
    assert timer.isActive()
    late.release(remove=False)
    held_open.release(late.path)
    qtbot.waitUntil(lambda: browser.table.item(0, 5).text() == "recovered after a crash", timeout=10_000)
    assert opened.recovered == [rid] and not timer.isActive()
