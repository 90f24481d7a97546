"""Ending the gyrosoft processes tests start, on POSIX and on Windows alike.

Windows has no signals between processes: Popen.kill and Popen.terminate are both
TerminateProcess (SIGKILL's case), Popen.send_signal takes only CTRL_C_EVENT and CTRL_BREAK_EVENT,
and CTRL_C_EVENT reaches every process on the console, pytest's too.
"""

from __future__ import annotations

import signal
import subprocess
import sys

import pytest

WINDOWS = sys.platform == "win32"
#: The exit status of a process ended with Popen.kill(): minus SIGKILL on POSIX; on Windows
#: TerminateProcess's, to which Popen.kill gives 1.
KILLED = 1 if WINDOWS else -signal.SIGKILL
POSIX_SIGNALS = pytest.mark.skipif(
    WINDOWS, reason="sends SIGINT, SIGTERM or SIGHUP to another process, which Windows cannot"
)


def send(proc: subprocess.Popen, name: str) -> None:
    """Signal *name* to *proc*; SIGKILL as Popen.kill(), which Windows has too."""
    if name == "SIGKILL":
        proc.kill()
    else:
        proc.send_signal(getattr(signal, name))


def stop_recorder(proc: subprocess.Popen, timeout_s: float) -> None:
    """Ends a ``gyrosoft record`` as Ctrl+C does (what was recorded written, exit status 0):
    SIGINT on POSIX; on Windows, which has no such signal for one process, by waiting for the
    end of its --seconds (within *timeout_s*)."""
    if not WINDOWS:
        proc.send_signal(signal.SIGINT)
    proc.communicate(timeout=timeout_s)
