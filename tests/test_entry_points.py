"""The two programs: ``gyrosoft``, the window (a gui-scripts entry point: on Windows a GUI program
with no console), and ``gyrosoft-cli``, the console program for the sub-commands. The window's
program, run without a console, answers a sub-command by saying where to run it."""

from __future__ import annotations

import importlib.metadata
import io
import os
import re
import subprocess
import sys
import sysconfig
from pathlib import Path

import pytest

from gyrosoft import __version__, cli, console

ROOT = Path(__file__).resolve().parents[1]
SCRIPTS = Path(sysconfig.get_path("scripts"))
EXE = ".exe" if sys.platform == "win32" else ""


def test_the_installed_metadata_declares_the_window_and_the_console_program():
    found = importlib.metadata.entry_points()
    [window] = [e for e in found.select(group="gui_scripts") if e.name == "gyrosoft"]
    [console_program] = [e for e in found.select(group="console_scripts") if e.name == "gyrosoft-cli"]
    assert window.load() is cli.window_main and console_program.load() is cli.main
    assert not [e for e in found.select(group="console_scripts") if e.name == "gyrosoft"]


def test_the_console_program_runs_the_sub_commands(tmp_path):
    out = tmp_path / "run.txt"
    done = subprocess.run(
        [str(SCRIPTS / f"gyrosoft-cli{EXE}"), "record", "--device", "sim:seed=1,pace=fast", "--seconds",
         "0.5", "--step-ms", "100", "--points", "10", "--out", str(out)],
        capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    assert '"samples_per_channel": 50' in done.stdout and out.is_file()


def test_the_window_program_opens_the_window(tmp_path):
    """Its hidden smoke flag: the window opens, records a second, writes it and quits with 0."""
    target = tmp_path / "smoke.xlsx"
    env = {
        **os.environ,
        "QT_QPA_PLATFORM": "offscreen",
        "GYROSOFT_CONFIG_DIR": str(tmp_path / "config"),
        "GYROSOFT_DATA_DIR": str(tmp_path / "data"),
    }
    done = subprocess.run(
        [str(SCRIPTS / f"gyrosoft{EXE}"), "--smoke-test", str(target), "--device", "sim:seed=2"],
        capture_output=True,
        text=True,
        env=env,
        timeout=180,
    )
    assert done.returncode == 0, done.stderr
    assert f"written to {target}" in done.stdout and target.stat().st_size > 0


@pytest.fixture
def without_console(monkeypatch):
    """A Windows GUI process: no stdout, no stderr (pytest's capture puts its own back at each
    phase, so has_output is told). What it tells is kept."""
    monkeypatch.setattr(cli, "has_output", lambda: False)
    told: list[str] = []
    monkeypatch.setattr(cli, "tell", told.append)
    return told


@pytest.mark.parametrize(
    ("argv", "asked"),
    [
        (["record", "--seconds", "1", "--out", "run 1.txt"], "record"),
        (["--device", "sim", "info", "lab.gyro"], "info"),
        (["--version"], "--version"),
        (["-h"], "-h"),
    ],
)
def test_without_a_console_a_sub_command_is_sent_to_the_console_program(
    without_console, tmp_path, monkeypatch, argv, asked
):
    monkeypatch.chdir(tmp_path)  # were it run, its file would land here
    assert cli.window_main(argv) == 2
    [message] = without_console
    assert f"“gyrosoft-cli {subprocess.list2cmdline(argv)}”" in message and f"for {asked} " in message
    assert ". " not in message and message.endswith(").")  # one sentence


def test_without_a_console_nothing_is_run_for_a_sub_command(without_console, tmp_path):
    out = tmp_path / "run.txt"
    assert (
        cli.window_main(["record", "--device", "sim:pace=fast", "--seconds", "0.2", "--out", str(out)]) == 2
    )
    assert not out.exists()


def test_without_a_console_a_bad_option_is_told(without_console):
    assert cli.window_main(["--bogus"]) == 2
    [message] = without_console
    assert "unrecognized arguments: --bogus" in message


def test_without_a_console_no_arguments_open_the_window(without_console, monkeypatch):
    opened = []

    class Window:
        @staticmethod
        def run_gui(device, smoke_test):
            opened.append((device, smoke_test))
            print("nobody reads this")  # stdout is not there: must not fail
            return 0

    monkeypatch.setattr(cli, "_window_module", lambda: Window)
    assert cli.window_main([]) == 0 and cli.window_main(["--device", "sim:seed=3"]) == 0
    assert opened == [(None, None), ("sim:seed=3", None)] and without_console == []


def test_with_a_console_the_window_program_is_the_command(capsys):
    with pytest.raises(SystemExit) as stop:
        cli.window_main(["--version"])
    assert stop.value.code == 0 and capsys.readouterr().out.strip() == f"gyrosoft {__version__}"


class Windll:
    """ctypes.windll's two calls console.tell makes, as a GUI process started from a console
    (*attached*) or from a shortcut or pip's launcher (no console to attach to) gets them."""

    def __init__(self, attached: bool) -> None:
        self.boxes: list[tuple[str, str]] = []
        self.kernel32 = type("kernel32", (), {"AttachConsole": staticmethod(lambda pid: int(attached))})
        self.user32 = type(
            "user32",
            (),
            {"MessageBoxW": staticmethod(lambda hwnd, text, title, flags: self.boxes.append((text, title)))},
        )


class Console(io.StringIO):
    def close(self) -> None:  # kept readable after the with block
        pass


def test_told_in_the_console_it_was_typed_in_when_it_can_attach():
    windll, written = Windll(attached=True), Console()
    assert console.tell("use gyrosoft-cli", "win32", windll, lambda: written) == "console"
    assert written.getvalue() == "\nuse gyrosoft-cli\n" and windll.boxes == []


def test_told_in_a_message_box_without_a_console():
    windll = Windll(attached=False)
    assert console.tell("use gyrosoft-cli", "win32", windll) == "box"
    assert windll.boxes == [("use gyrosoft-cli", "Gyrosoft")]


def test_told_in_a_message_box_when_the_console_cannot_be_opened():
    def refused():
        raise OSError("CONOUT$ refused")

    windll = Windll(attached=True)
    assert console.tell("use gyrosoft-cli", "win32", windll, refused) == "box"
    assert windll.boxes == [("use gyrosoft-cli", "Gyrosoft")]


def test_elsewhere_told_on_the_original_stderr(capfd):
    assert console.tell("use gyrosoft-cli", "linux") == "stderr"
    assert "use gyrosoft-cli" in capfd.readouterr().err


def test_a_gui_process_has_no_output(monkeypatch):
    assert console.has_output()
    monkeypatch.setattr(sys, "stdout", None)
    no_output = not console.has_output()
    monkeypatch.undo()
    assert no_output


def test_the_windows_pages_type_the_commands_as_on_windows():
    """docs/windows-files.md is read on a lab PC: a command typed there as ``gyrosoft export`` would
    only be told to use gyrosoft-cli. docs/windows.md names ``gyrosoft record`` once, to say so."""
    commands = "|".join(sorted(cli.build_parser().commands))
    typed = re.compile(rf"`gyrosoft (?:{commands})\b")
    assert typed.findall((ROOT / "docs" / "windows-files.md").read_text(encoding="utf-8")) == []
    windows = (ROOT / "docs" / "windows.md").read_text(encoding="utf-8")
    assert typed.findall(windows) == ["`gyrosoft record"]
    assert "so `gyrosoft record …` in the other docs works as written" in windows
