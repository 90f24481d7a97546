"""Files another program holds open, with Windows' refusals (tests/windows_files.py): exports,
Save As, the settings file and crash recovery."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest
from fakes import ScriptedDevice, ramp
from windows_files import held_open_fixture  # noqa: F401  (the fixture held_open)

from gyrosoft.acquisition.device import Block, EndOfStream
from gyrosoft.acquisition.engine import Engine
from gyrosoft.files import in_use
from gyrosoft.settings import AcquisitionSettings, SettingsFile
from gyrosoft.storage import session as session_module
from gyrosoft.storage.export import ExportError, export_recording
from gyrosoft.storage.filelock import FileLock
from gyrosoft.storage.session import Session, SessionError
from gyrosoft.storage.session_writer import lock_path

IN_USE = "is in use by another program (close it in Excel and try again)"
FORMATS = [".xlsx", ".csv", ".txt", ".mat"]


@pytest.fixture(autouse=True)
def no_waiting(monkeypatch):
    """The retries' pauses, counted instead of slept (what is tested is how often it tries)."""
    pauses: list[float] = []
    monkeypatch.setattr(in_use.time, "sleep", pauses.append)
    return pauses


def listing(folder):
    return sorted(p.name for p in folder.iterdir())


class Progress:
    def __init__(self):
        self.calls = 0

    def __call__(self, done, total):
        self.calls += 1


@pytest.mark.parametrize("suffix", FORMATS)
def test_an_export_over_a_file_open_in_excel_is_refused_before_its_work(
    short_recording, tmp_path, held_open, suffix
):
    target = tmp_path / f"run{suffix}"
    target.write_bytes(b"what Excel shows")
    held_open.hold_as_excel(target)
    progress = Progress()
    with pytest.raises(ExportError) as caught:
        export_recording(short_recording, target, progress=progress)
    assert str(caught.value) == f"{target} {IN_USE}"
    assert caught.value.message.english == str(caught.value)  # translatable in the window
    assert progress.calls == 0  # not a row was read
    assert listing(tmp_path) == [target.name] and target.read_bytes() == b"what Excel shows"


@pytest.mark.parametrize("suffix", FORMATS)
def test_an_export_whose_target_is_taken_during_the_work_leaves_no_partial(
    short_recording, tmp_path, held_open, no_waiting, suffix
):
    target = tmp_path / f"run{suffix}"
    target.write_bytes(b"old")

    def taken(done, total):  # another program opens the file while the export runs
        held_open.hold(target)

    with pytest.raises(ExportError, match="in use by another program"):
        export_recording(short_recording, target, progress=taken)
    assert listing(tmp_path) == [target.name] and target.read_bytes() == b"old"
    replaces = [op for op, path in held_open.refused if op == "replace" and path == str(target)]
    assert len(replaces) == in_use.TRIES and len(no_waiting) == in_use.TRIES - 1


@pytest.mark.parametrize("suffix", FORMATS)
def test_an_export_waits_out_a_scanner(short_recording, tmp_path, held_open, no_waiting, suffix):
    target = tmp_path / f"run{suffix}"
    target.write_bytes(b"old")
    held_open.scan(target, 3)  # refused three times, then free
    export_recording(short_recording, target)
    assert listing(tmp_path) == [target.name] and target.read_bytes() != b"old"
    assert len(no_waiting) == 3


def test_the_check_before_an_export_waits_out_a_scanner_too(short_recording, tmp_path, held_open, no_waiting):
    target = tmp_path / "run.xlsx"
    target.write_bytes(b"old")
    held_open.scan(target, 2, writes=True)  # denies writing for two looks, then lets go
    export_recording(short_recording, target)
    assert target.read_bytes()[:2] == b"PK" and len(no_waiting) == 2
    assert [op for op, _ in held_open.refused] == ["os.open", "os.open"]


def test_an_excel_hold_outlasts_the_checks_retries(short_recording, tmp_path, held_open, no_waiting):
    target = tmp_path / "run.csv"
    target.write_bytes(b"old")
    held_open.hold_as_excel(target)
    with pytest.raises(ExportError, match="in use by another program"):
        export_recording(short_recording, target)
    assert len(no_waiting) == in_use.TRIES - 1 and target.read_bytes() == b"old"


def test_a_partial_file_a_scanner_holds_is_still_removed(short_recording, tmp_path, held_open, monkeypatch):
    from gyrosoft.storage import atomic

    made = []
    name_of = atomic.partial_name

    def partial(path):
        made.append(name_of(path))
        held_open.scan(made[-1], 2)  # the scanner looks at the new file as it is closed
        return made[-1]

    monkeypatch.setattr(atomic, "partial_name", partial)
    target = tmp_path / "run.csv"
    held_open.hold(target)
    with pytest.raises(ExportError, match="in use"):
        export_recording(short_recording, target)
    assert listing(tmp_path) == [] and made


def test_the_cli_says_in_one_line_that_excel_holds_the_file(short_recording, tmp_path, monkeypatch):
    """A real second process: ``gyrosoft export`` with the target refused as Excel refuses it."""
    source = tmp_path / "in.csv"
    export_recording(short_recording, source)
    target = tmp_path / "out.xlsx"
    target.write_bytes(b"open in Excel")
    run = (
        "import sys, runpy, pytest\n"
        "sys.path.insert(0, 'tests')\n"
        "from windows_files import install\n"
        "state = install(pytest.MonkeyPatch())\n"
        f"state.hold_as_excel({str(target)!r})\n"
        "sys.argv = ['gyrosoft', 'export', *sys.argv[1:]]\n"
        "runpy.run_module('gyrosoft', run_name='__main__')\n"
    )
    proc = subprocess.run(
        [sys.executable, "-c", run, str(source), str(target)],
        capture_output=True,
        text=True,
        cwd=os.path.dirname(os.path.dirname(__file__)),
    )
    assert proc.returncode == 1, proc.stderr
    assert proc.stderr.strip().splitlines() == [f"gyrosoft export: {target} {IN_USE}"]
    assert target.read_bytes() == b"open in Excel" and listing(tmp_path) == ["in.csv", "out.xlsx"]


# --- Save As -------------------------------------------------------------------------------------
def recorded_session(path, rows=40):
    session = Session.create(path)
    engine = Engine(
        ScriptedDevice([Block(0, ramp(0, rows)), EndOfStream()]),
        AcquisitionSettings(),
        session.new_recording(),
    )
    engine.start()
    assert engine.wait(30)
    return session


def test_save_as_over_a_session_another_program_has_open_is_refused_and_leaves_no_copy(tmp_path, held_open):
    old = recorded_session(tmp_path / "old.gyro", 10)
    old.close()
    before = (tmp_path / "old.gyro").read_bytes()
    session = recorded_session(tmp_path / "new.gyro")
    held_open.hold(tmp_path / "old.gyro")  # open in another Gyrosoft, or being backed up
    with pytest.raises(SessionError) as caught:
        session.save_as(tmp_path / "old.gyro")
    assert str(caught.value) == f"{tmp_path / 'old.gyro'} {IN_USE}"
    assert (tmp_path / "old.gyro").read_bytes() == before
    assert not [name for name in listing(tmp_path) if "partial" in name]


def test_save_as_over_a_session_open_in_excels_way_is_refused_before_the_copy(tmp_path, held_open):
    session = recorded_session(tmp_path / "new.gyro")
    target = tmp_path / "target.gyro"
    target.write_bytes(b"held")
    held_open.hold_as_excel(target)
    with pytest.raises(SessionError, match="in use by another program"):
        session.save_as(target)
    assert not [op for op, _ in held_open.refused if op == "replace"]  # refused before copying
    assert target.read_bytes() == b"held" and not [name for name in listing(tmp_path) if "partial" in name]


def test_save_as_is_refused_while_the_old_sessions_log_is_held_so_no_old_page_reaches_the_copy(
    tmp_path, held_open
):
    old = recorded_session(tmp_path / "old.gyro", 10)
    old.close()
    before = (tmp_path / "old.gyro").read_bytes()
    wal = tmp_path / "old.gyro-wal"
    wal.write_bytes(b"pages of the old session")  # its write-ahead log, held by a backup program
    held_open.hold(wal)
    session = recorded_session(tmp_path / "new.gyro")
    with pytest.raises(SessionError, match=r"old\.gyro is in use by another program"):
        session.save_as(tmp_path / "old.gyro")
    assert (tmp_path / "old.gyro").read_bytes() == before and wal.read_bytes() == b"pages of the old session"
    assert not [name for name in listing(tmp_path) if "partial" in name]


def test_save_as_waits_out_a_scanner(tmp_path, held_open, no_waiting):
    session = recorded_session(tmp_path / "new.gyro")
    target = tmp_path / "copy.gyro"
    held_open.scan(target, 2)
    session.save_as(target)
    assert Session.open(target).recordings()[0].n_samples == 40
    assert len(no_waiting) == 2


# --- the settings file -----------------------------------------------------------------------------
def test_settings_that_cannot_be_written_say_so_and_change_nothing(tmp_path, held_open):
    settings = SettingsFile(tmp_path / "settings.json")
    assert settings.update("ui", {"language": "uk"}) is None
    before = settings.path.read_text()
    held_open.hold(settings.path)  # a backup program or an editor holding it
    warning = settings.update("acquisition", AcquisitionSettings().to_dict())
    assert warning.english == f"Settings not saved to {settings.path}: {settings.path} {IN_USE}."
    assert settings.path.read_text() == before and listing(tmp_path) == ["settings.json"]
    held_open.release(settings.path)
    held_open.hold_as_excel(settings.path)  # opened in Excel (it opens JSON too)
    assert "in use by another program" in settings.update("ui", {"language": "ru"}).english
    assert settings.path.read_text() == before and listing(tmp_path) == ["settings.json"]
    held_open.release(settings.path)
    assert settings.update("ui", {"language": "ru"}) is None
    assert json.loads(settings.path.read_text())["ui"] == {"language": "ru"}


def test_settings_windows_would_refuse_are_not_written_and_no_folder_is_made(tmp_path, monkeypatch):
    monkeypatch.setattr("gyrosoft.files.names.windows", lambda: True)
    deep = SettingsFile(
        tmp_path / ("Gyrosoft settings " * 12).strip() / "settings.json"
    )  # %APPDATA% deep down
    warning = deep.write({"ui": {}})
    assert warning.english.startswith(f"Settings not saved to {deep.path}: settings.json: the path is ")
    assert "on Windows it can be at most 232" in warning.english
    reserved = SettingsFile(tmp_path / "config" / "CON" / "settings.json")  # GYROSOFT_CONFIG_DIR=…\CON
    warning = reserved.write({"ui": {}})
    assert "CON is a device name Windows reserves" in warning.english
    assert listing(tmp_path) == []


def test_a_damaged_settings_file_held_open_is_used_as_defaults_without_an_error(tmp_path, held_open):
    settings = SettingsFile(tmp_path / "settings.json")
    settings.path.write_text("{not json")
    held_open.hold(settings.path)
    sections, warning = settings.read()
    assert sections == {} and "cannot be set aside" in warning.english and IN_USE in warning.english
    assert settings.update("ui", {"a": 1}) is not None  # the damaged file is not overwritten blindly
    assert settings.path.read_text() == "{not json"


def test_settings_a_disk_refuses_are_a_message_too(tmp_path):
    folder = tmp_path / "settings.json"
    folder.mkdir()  # a folder where the file should be
    warning = SettingsFile(folder).write({"ui": {}})
    assert warning.english.startswith(f"Settings not saved to {folder}: ")
    assert listing(tmp_path) == ["settings.json"]


# --- crash recovery when Windows frees a dead writer's lock late ---------------------------------------
def dead_pid():
    proc = subprocess.Popen([sys.executable, "-c", "pass"])
    proc.wait()
    return proc.pid


def crashed_session(path):
    """A session with one recording its writer left marked ``recording`` (a kill), and that
    writer's lock file still there."""
    session = recorded_session(path, 25)
    session.con.execute("UPDATE recordings SET state = 'recording', writer_pid = ?", (dead_pid(),))
    rid = session.recordings()[0].id
    session.close()
    lock_path(path, rid).touch()
    return rid


def test_opening_waits_for_a_dead_writers_lock_that_windows_frees_late(tmp_path, held_open, monkeypatch):
    path = tmp_path / "crashed.gyro"
    rid = crashed_session(path)
    late = FileLock(lock_path(path, rid))
    assert late.acquire()  # the lock the dead process still seems to hold
    held_open.hold(late.path)
    pauses = []

    def pause(seconds):
        pauses.append(seconds)
        if len(pauses) == 2:
            late.release(remove=False)  # Windows frees it now
            held_open.release(late.path)

    monkeypatch.setattr(session_module, "_pause", pause)
    session = Session.open(path)
    assert session.recovered == [rid] and session.recordings()[0].state == "recovered"
    assert len(pauses) == 2


def test_a_recovery_that_must_wait_longer_happens_on_refresh(tmp_path, held_open, monkeypatch):
    path = tmp_path / "crashed.gyro"
    rid = crashed_session(path)
    late = FileLock(lock_path(path, rid))
    assert late.acquire()
    held_open.hold(late.path)
    pauses = []
    monkeypatch.setattr(session_module, "_pause", pauses.append)
    session = Session.open(path)
    assert session.recovered == [] and session.recordings()[0].state == "recording"
    assert len(pauses) == session_module.RECOVERY_TRIES
    assert session.recover() == []
    late.release(remove=False)
    held_open.release(late.path)
    assert session.recover() == [rid] and session.recovered == [rid]
    assert session.recordings()[0].state == "recovered"
    assert session.recover() == []


def test_a_live_writer_is_not_waited_for(tmp_path, monkeypatch):
    path = tmp_path / "live.gyro"
    rid = crashed_session(path)
    session = Session.open(path)  # recovered: nobody holds the lock
    assert session.recovered == [rid]
    session.con.execute("UPDATE recordings SET state = 'recording', writer_pid = ?", (os.getpid(),))
    live = FileLock(lock_path(path, rid))
    assert live.acquire()
    pauses = []
    monkeypatch.setattr(session_module, "_pause", pauses.append)
    try:
        again = Session.open(path)
        assert again.recovered == [] and pauses == []  # a recording in progress: opened at once
    finally:
        live.release()
