"""Windows' paths without Windows: the URI SQLite opens a session by, network drives, names."""

from __future__ import annotations

import os
import sqlite3
from pathlib import Path, PurePosixPath, PureWindowsPath

import pytest
from fakes import ScriptedDevice, ramp

from gyrosoft import cli
from gyrosoft.acquisition.device import Block, EndOfStream
from gyrosoft.acquisition.engine import Engine
from gyrosoft.files.names import MAX_PATH, MAX_PATH_CHARS, name_problem
from gyrosoft.settings import AcquisitionSettings
from gyrosoft.storage import places
from gyrosoft.storage.atomic import partial_name
from gyrosoft.storage.output_check import OutputError, check_output
from gyrosoft.storage.places import DRIVE_REMOTE, posix_remote, sqlite_uri, windows_remote
from gyrosoft.storage.session import Session, creating_name
from gyrosoft.storage.session_writer import lock_path

DRIVE_FIXED = 3


@pytest.mark.parametrize(
    ("path", "uri"),
    [
        (r"C:\Lab\run 1.gyro", "file:///C:/Lab/run 1.gyro"),
        (r"\\server\share\lab\s.gyro", "file:////server/share/lab/s.gyro"),
        # A mapped drive Z: is what resolve() turns into the share's UNC path.
        (r"\\fileserver\gyro\2026\s.gyro", "file:////fileserver/gyro/2026/s.gyro"),
        (r"\\?\C:\very\long\s.gyro", "file:///C:/very/long/s.gyro"),
        (r"\\?\UNC\server\share\s.gyro", "file:////server/share/s.gyro"),
        (r"C:\a%b\c#d\e?f.gyro", "file:///C:/a%25b/c%23d/e%3ff.gyro"),
        (r"C:\Лаборатория\сессия.gyro", "file:///C:/Лаборатория/сессия.gyro"),
    ],
)
def test_windows_paths_become_uris_sqlite_accepts(path, uri):
    assert sqlite_uri(PureWindowsPath(path)) == uri
    assert "file://server" not in uri  # what Path.as_uri() gives for UNC, and SQLite refuses


def test_sqlite_refuses_an_authority_and_takes_the_four_slash_form(tmp_path):
    """What the URIs above rely on, checked against this SQLite: an authority is refused, an
    empty one with the path after it opens the file (on POSIX ``//tmp/x`` is ``/tmp/x``)."""
    with pytest.raises(sqlite3.OperationalError, match="authority"):
        sqlite3.connect("file://server/share/s.gyro?mode=ro", uri=True)
    odd = tmp_path / "a %25 b#c?d.gyro"
    sqlite3.connect(str(odd)).execute("CREATE TABLE t (x)").connection.close()
    uri = sqlite_uri(PurePosixPath(odd))
    assert uri.startswith("file:///")
    con = sqlite3.connect("file:/" + uri[len("file:") :] + "?mode=ro", uri=True)  # file:////…
    assert con.execute("SELECT name FROM sqlite_master").fetchall() == [("t",)]
    con.close()


def test_a_session_with_uri_characters_in_its_path_opens_read_only(tmp_path):
    folder = tmp_path / "50% #1?"
    folder.mkdir()
    Session.create(folder / "s.gyro").close()
    session = Session.open(folder / "s.gyro", read_only=True)
    assert session.recordings() == []
    session.close()


@pytest.mark.parametrize(
    ("path", "types", "remote"),
    [
        (r"\\server\share\s.gyro", {}, True),
        (r"\\?\UNC\server\share\s.gyro", {}, True),
        (r"Z:\s.gyro", {"Z:\\": DRIVE_REMOTE}, True),
        (r"C:\Users\lab\s.gyro", {"C:\\": DRIVE_FIXED}, False),
        (r"\\?\C:\Users\s.gyro", {"C:\\": DRIVE_FIXED}, False),
        (r"\\?\Z:\s.gyro", {"Z:\\": DRIVE_REMOTE}, True),
    ],
)
def test_network_drives_on_windows(path, types, remote):
    asked = []

    def drive_type(root):
        asked.append(root)
        return types[root]

    assert windows_remote(PureWindowsPath(path), drive_type) is remote
    assert asked == list(types)  # a UNC path needs no question


MOUNTS = """\
/dev/sda1 / ext4 rw,relatime 0 0
//nas/lab /mnt/lab cifs rw,vers=3.0 0 0
nas:/export /mnt/nfs nfs4 rw 0 0
/dev/sdb1 /mnt/lab/local ext4 rw 0 0
//nas/with\\040space /mnt/with\\040space smb3 rw 0 0
"""


@pytest.mark.parametrize(
    ("path", "remote"),
    [
        ("/home/lab/s.gyro", False),
        ("/mnt/lab/s.gyro", True),
        ("/mnt/nfs/a/b.gyro", True),
        ("/mnt/lab/local/s.gyro", False),  # the longest mount point holding it
        ("/mnt/labx/s.gyro", False),
        ("/mnt/with space/s.gyro", True),
    ],
)
def test_network_file_systems_on_linux(path, remote):
    assert posix_remote(PurePosixPath(path), MOUNTS) is remote


@pytest.fixture
def on_a_share(tmp_path, monkeypatch):
    """tmp_path mounted from a CIFS share, as /proc/mounts would say."""
    mounts = tmp_path / "mounts"
    mounts.write_text(f"/dev/sda1 / ext4 rw 0 0\n//nas/lab {tmp_path} cifs rw 0 0\n")
    monkeypatch.setattr(places, "MOUNTS", mounts)
    monkeypatch.setattr(places.sys, "platform", "linux")
    return tmp_path


def test_a_session_on_a_network_drive_records_and_reopens_without_wal(on_a_share):
    path = on_a_share / "shared.gyro"
    session = Session.create(path)
    assert session.journal == "delete"
    assert "network drive" in session.storage_note.english
    writer = session.new_recording("on the share")
    engine = Engine(ScriptedDevice([Block(0, ramp(0, 300)), EndOfStream()]), AcquisitionSettings(), writer)
    engine.start()
    assert engine.wait(30)
    assert not Path(f"{path}-wal").exists() and not Path(f"{path}-shm").exists()
    session.close()
    reopened = Session.open(path)
    assert reopened.journal == "delete"
    [summary] = reopened.recordings()
    assert (summary.name, summary.state, summary.n_samples) == ("on the share", "complete", 300)
    _, codes = reopened.recording(summary.id).rows(0, 300)
    assert codes.tolist() == ramp(0, 300).tolist()
    header = path.read_bytes()[18:20]  # the file format's write and read versions: 1 = rollback
    assert header == b"\x01\x01"
    reopened.close()
    assert Session.open(path, read_only=True).recordings()[0].n_samples == 300


def test_a_session_made_locally_leaves_wal_when_opened_on_a_share(tmp_path, monkeypatch):
    path = tmp_path / "moved.gyro"
    Session.create(path).close()
    assert path.read_bytes()[18:20] == b"\x02\x02"  # WAL
    mounts = tmp_path / "mounts"
    mounts.write_text(f"//nas/lab {tmp_path} cifs rw 0 0\n")
    monkeypatch.setattr(places, "MOUNTS", mounts)
    session = Session.open(path)
    assert session.journal == "delete"
    session.close()
    assert path.read_bytes()[18:20] == b"\x01\x01"


def test_a_local_session_keeps_wal_and_says_nothing(tmp_path):
    session = Session.create(tmp_path / "local.gyro")
    assert session.journal == "wal" and session.storage_note is None


def test_save_as_to_a_share_gives_a_session_without_wal(tmp_path, monkeypatch):
    share = tmp_path / "share"
    share.mkdir()
    mounts = tmp_path / "mounts"
    mounts.write_text(f"//nas/lab {share} cifs rw 0 0\n")
    monkeypatch.setattr(places, "MOUNTS", mounts)
    session = Session.create(tmp_path / "local.gyro")
    engine = Engine(
        ScriptedDevice([Block(0, ramp(0, 50)), EndOfStream()]), AcquisitionSettings(), session.new_recording()
    )
    engine.start()
    assert engine.wait(30)
    session.save_as(share / "copy.gyro")
    copy = Session.open(share / "copy.gyro")
    assert copy.journal == "delete" and copy.recordings()[0].n_samples == 50
    assert sorted(p.name for p in share.iterdir()) == ["copy.gyro"]


# --- names Windows refuses -------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("name", "words"),
    [
        ("CON.xlsx", "CON is a device name Windows reserves"),
        ("nul", "NUL is a device name"),
        ("Com1.csv", "COM1 is a device name"),
        ("lpt9.tar.gz", "LPT9 is a device name"),
        ("AUX .txt", "AUX is a device name"),
        ("a<b>.csv", "Windows does not allow < > in a file name"),
        ("run: 1.xlsx", "Windows does not allow : in a file name"),
        ('say "hi".txt', 'does not allow " in'),
        ("what?.mat", "does not allow ? in"),
        ("a|b*.mat", "does not allow * | in"),
        ("tab\there.csv", "does not allow \\x09 in"),
        ("data.", "Windows drops a trailing dot or space"),
        ("data.csv ", "Windows drops a trailing dot or space"),
    ],
)
def test_names_windows_refuses(name, words):
    problem = name_problem(PureWindowsPath("C:\\Lab") / name, on_windows=True)
    assert words in problem.english and problem.english.startswith(name)
    assert name_problem(PureWindowsPath("C:\\Lab") / name, on_windows=False) is None


@pytest.mark.parametrize(
    "name", ["console.xlsx", "COM10.csv", "LPT.txt", "nul-run.mat", ".hidden", "Прогон 1.csv"]
)
def test_names_windows_takes(name):
    assert name_problem(PureWindowsPath("C:\\Lab") / name, on_windows=True) is None


def test_a_path_too_long_for_windows_is_refused_with_its_length():
    folder = PureWindowsPath("C:\\" + "\\".join(["measurements"] * 18))
    path = folder / "run.xlsx"
    problem = name_problem(path, on_windows=True)
    assert f"{len(str(path))} characters long" in problem.english
    assert f"at most {MAX_PATH_CHARS}" in problem.english
    fits = PureWindowsPath("C:\\" + "x" * (MAX_PATH_CHARS - 9)) / "a.csv"
    assert len(str(fits)) == MAX_PATH_CHARS and name_problem(fits, on_windows=True) is None
    assert name_problem(fits.with_name("ab.csv"), on_windows=True) is not None


@pytest.mark.parametrize("name", ["s.gyro", "session", "run.xlsx"])
def test_every_working_file_beside_a_target_that_fits_fits_too(name):
    """A target the check lets through must not fail later because a file made beside it is
    too long: Save As's copy and its journal, a new session's and its journal, the locks."""
    target = PureWindowsPath("C:\\" + "x" * (MAX_PATH_CHARS - 4 - len(name))) / name
    assert len(str(target)) == MAX_PATH_CHARS and name_problem(target, on_windows=True) is None
    working = [
        partial_name(target),
        f"{partial_name(target)}-journal",
        f"{creating_name(target)}-journal",
        f"{creating_name(target)}-wal",
        lock_path(target, 10**6),
        f"{target}-journal",
        f"{target}-wal",
    ]
    assert max(len(str(path)) for path in working) <= MAX_PATH - 1


def test_check_output_refuses_windows_names_before_any_work(tmp_path, monkeypatch):
    monkeypatch.setattr("gyrosoft.files.names.windows", lambda: True)
    for name in ("CON.xlsx", "run.", "a:b.csv"):
        with pytest.raises(OutputError) as caught:
            check_output(tmp_path / name)
        assert caught.value.message.english == str(caught.value)
    assert os.listdir(tmp_path) == []


def test_on_linux_only_what_fails_is_refused(tmp_path, monkeypatch):
    monkeypatch.setattr("gyrosoft.files.names.sys.platform", "linux")
    for name in ("CON.xlsx", "run.", "a:b.csv"):
        check_output(tmp_path / name)  # Linux takes these names
    with pytest.raises(OutputError, match="too long"):
        check_output(tmp_path / ("x" * 300 + ".csv"))


# --- where sessions are kept ------------------------------------------------------------------------
@pytest.fixture
def on_windows(monkeypatch, tmp_path):
    """sys.platform says Windows; the per-user variables point into tmp_path."""
    monkeypatch.setattr("gyrosoft.settings.sys.platform", "win32")
    monkeypatch.setattr("gyrosoft.files.folders.sys.platform", "win32")
    monkeypatch.delenv("GYROSOFT_DATA_DIR")
    monkeypatch.delenv("GYROSOFT_CONFIG_DIR")
    monkeypatch.setenv("LOCALAPPDATA", str(tmp_path / "AppData" / "Local"))
    monkeypatch.setenv("APPDATA", str(tmp_path / "AppData" / "Roaming"))
    monkeypatch.setenv("USERPROFILE", str(tmp_path / "Users" / "lab"))
    return tmp_path


def test_sessions_live_in_documents_on_windows_not_in_appdata(on_windows, monkeypatch):
    from gyrosoft.files import folders
    from gyrosoft.settings import config_dir, data_dir

    monkeypatch.setattr(folders, "_known_folder", lambda folder: str(on_windows / "OneDrive" / "Документы"))
    assert data_dir() == on_windows / "OneDrive" / "Документы" / "Gyrosoft"
    assert "AppData" not in str(data_dir())  # the Store's Python hides and wipes what is written there
    assert config_dir() == on_windows / "AppData" / "Roaming" / "Gyrosoft"  # settings may stay


def test_documents_falls_back_to_the_profile_when_windows_cannot_say(on_windows, monkeypatch):
    from gyrosoft.files import folders
    from gyrosoft.settings import data_dir

    monkeypatch.setattr(folders, "_known_folder", lambda folder: None)
    assert data_dir() == on_windows / "Users" / "lab" / "Documents" / "Gyrosoft"


def test_the_data_folder_variable_still_wins_on_windows(on_windows, monkeypatch):
    from gyrosoft.settings import data_dir

    monkeypatch.setenv("GYROSOFT_DATA_DIR", str(on_windows / "elsewhere"))
    assert data_dir() == on_windows / "elsewhere"


def test_other_systems_keep_their_data_folder(monkeypatch, tmp_path):
    from gyrosoft.settings import data_dir

    monkeypatch.delenv("GYROSOFT_DATA_DIR")
    monkeypatch.setattr("gyrosoft.settings.sys.platform", "linux")
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "xdg"))
    assert data_dir() == tmp_path / "xdg" / "gyrosoft"


def test_info_says_whether_a_session_is_on_a_network_drive(on_a_share, tmp_path, capsys):
    import json

    from gyrosoft.cli import main

    Session.create(on_a_share / "shared.gyro").close()
    assert main(["info", str(on_a_share / "shared.gyro")]) == 0
    assert json.loads(capsys.readouterr().out)["network_drive"] is True


def test_info_says_a_local_session_is_not_on_a_network_drive(tmp_path, capsys):
    import json

    from gyrosoft.cli import main

    Session.create(tmp_path / "local.gyro").close()
    assert main(["info", str(tmp_path / "local.gyro")]) == 0
    assert json.loads(capsys.readouterr().out)["network_drive"] is False


# --- every command that writes refuses such a name before its work --------------------------------
@pytest.fixture
def recorded(tmp_path, capsys):
    path = tmp_path / "lab.gyro"
    assert cli.main(["record", "--device", "sim:seed=1,pace=fast", "--seconds", "2", "--out", str(path)]) == 0
    capsys.readouterr()
    return path


RECORD = ["record", "--device", "sim:seed=2,pace=fast", "--seconds", "30", "--out"]
# What each command's work begins with: it must not be reached.
WORK = {
    "record": "gyrosoft.commands.record.Engine",
    "export": "gyrosoft.commands.files.load_input",
    "report": "gyrosoft.commands.report.Session.open",
}


@pytest.mark.parametrize(
    ("command", "name"),
    [
        (lambda session, out: [*RECORD, out], "CON.txt"),
        (lambda session, out: [*RECORD, out], "AUX.gyro"),
        (lambda session, out: ["export", session, out], "NUL.csv"),
        (lambda session, out: ["export", session, out], "a:b.xlsx"),
        (lambda session, out: ["report", session, "--out", out], "lpt1.pdf"),
        (lambda session, out: ["report", session, "--out", out], "x" * 240 + ".html"),
    ],
    ids=["record CON.txt", "record AUX.gyro", "export NUL.csv", "export a:b", "report lpt1", "report long"],
)
def test_every_command_that_writes_refuses_a_name_windows_refuses_first(
    recorded, tmp_path, monkeypatch, capsys, command, name
):
    monkeypatch.setattr("gyrosoft.files.names.windows", lambda: True)
    argv = command(str(recorded), str(tmp_path / "out" / name))

    def work(*args, **kwargs):
        raise AssertionError(f"{argv[0]} began its work")

    monkeypatch.setattr(WORK[argv[0]], work)
    folder = tmp_path / "out"
    folder.mkdir()
    status = cli.main(argv)
    err = capsys.readouterr().err.strip().splitlines()
    assert status == 1 and len(err) == 1, err
    assert any(
        words in err[0] for words in ("Windows reserves", "does not allow", "trailing dot", "characters long")
    )
    assert list(folder.iterdir()) == []
