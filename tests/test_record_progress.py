"""``gyrosoft record`` shows its progress on a terminal, one line redrawn in place, and nothing
when stderr is not a terminal or with --quiet; stdout's JSON is the same either way."""

from __future__ import annotations

import io
import json
import os
import subprocess
import sys

import pytest

try:
    import pty  # POSIX only
except ImportError:
    pty = None

from gyrosoft.commands.progress import ProgressLine, record_progress

RECORD = ("record", "--device", "sim:seed=4,pace=fast", "--seconds", "3")
FINAL = "gyrosoft record: 3.0 of 3 s, 300 samples per channel, 0 lost"


class Clock:
    def __init__(self) -> None:
        self.now = 0.0

    def __call__(self) -> float:
        return self.now


def test_the_line_is_redrawn_in_place_about_twice_a_second():
    stream, clock = io.StringIO(), Clock()
    line = ProgressLine(stream, enabled=True, every_s=0.5, clock=clock)
    line.show("long text here")
    clock.now = 0.2
    line.show("skipped: too soon")
    clock.now = 0.6
    line.show("short")
    line.end("done")
    assert stream.getvalue() == "\rlong text here\rshort         \rdone \n"


def test_a_message_between_two_drawings_starts_on_a_clean_line():
    stream, clock = io.StringIO(), Clock()
    line = ProgressLine(stream, enabled=True, clock=clock)
    line.show("12345")
    line.clear()
    stream.write("gyrosoft record: reconnecting…\n")
    line.show("6")  # drawn at once after a clear, however soon
    line.end()
    assert stream.getvalue() == "\r12345\r     \rgyrosoft record: reconnecting…\n\r6\n"


def test_nothing_is_written_when_not_enabled():
    stream = io.StringIO()
    line = ProgressLine(stream, enabled=False)
    line.show("x")
    line.clear()
    line.end("y")
    assert stream.getvalue() == ""


def test_only_a_terminal_gets_the_line_and_quiet_silences_it():
    class Terminal(io.StringIO):
        def isatty(self) -> bool:
            return True

    assert ProgressLine.for_terminal(Terminal()).enabled
    assert not ProgressLine.for_terminal(Terminal(), quiet=True).enabled
    assert not ProgressLine.for_terminal(io.StringIO()).enabled


def test_the_line_says_time_of_total_samples_and_lost():
    assert record_progress(12.46, 60.0, 1250, 3) == (
        "gyrosoft record: 12.5 of 60 s, 1,250 samples per channel, 3 lost"
    )


def run_on_pty(*args: str) -> tuple[subprocess.CompletedProcess, str]:
    """Run gyrosoft with stderr on a pseudo-terminal; its stdout and what the terminal got."""
    leader, follower = pty.openpty()
    try:
        process = subprocess.Popen(
            [sys.executable, "-m", "gyrosoft", *args],
            stdout=subprocess.PIPE,
            stderr=follower,
            text=True,
        )
        os.close(follower)
        stdout, _ = process.communicate(timeout=120)
        received = b""
        while True:
            try:
                chunk = os.read(leader, 4096)
            except OSError:  # EIO: the other end is closed and everything read
                break
            if not chunk:
                break
            received += chunk
    finally:
        os.close(leader)
    result = subprocess.CompletedProcess(process.args, process.returncode, stdout, "")
    return result, received.decode("utf-8").replace("\r\n", "\n")  # the terminal's own newline


def summary_without_file(stdout: str) -> dict:
    summary = json.loads(stdout)
    summary.pop("file")
    return summary


@pytest.mark.skipif(pty is None, reason="needs a pseudo-terminal (pty), which this system lacks")
def test_record_on_a_terminal_shows_progress_and_prints_the_same_json(tmp_path):
    piped = subprocess.run(
        [sys.executable, "-m", "gyrosoft", *RECORD, "--out", str(tmp_path / "piped.txt")],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert piped.returncode == 0 and piped.stderr == ""  # not a terminal: not a word
    result, terminal = run_on_pty(*RECORD, "--out", str(tmp_path / "tty.txt"))
    assert result.returncode == 0
    assert terminal.startswith("\rgyrosoft record: ") and terminal.endswith(f"\r{FINAL}\n")
    assert terminal.count("\n") == 1  # one line, redrawn in place
    assert summary_without_file(result.stdout) == summary_without_file(piped.stdout)


@pytest.mark.skipif(pty is None, reason="needs a pseudo-terminal (pty), which this system lacks")
def test_quiet_silences_the_progress_on_a_terminal(tmp_path):
    result, terminal = run_on_pty(*RECORD, "--quiet", "--out", str(tmp_path / "quiet.txt"))
    assert result.returncode == 0 and terminal == ""
    assert json.loads(result.stdout)["samples_per_channel"] == 300
