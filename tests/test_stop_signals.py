"""The signals that stop a command as Ctrl+C does, on POSIX and Windows alike."""

from __future__ import annotations

import signal
import sys

import pytest

from gyrosoft.commands.signals import stop_on_signals, stop_signals


def test_interrupt_and_terminate_stop_the_work_with_their_reasons():
    stopped: list[str] = []
    with stop_on_signals(stopped.append):
        signal.getsignal(signal.SIGINT)(signal.SIGINT, None)
        signal.getsignal(signal.SIGTERM)(signal.SIGTERM, None)
    assert stopped == ["stopped by the user", "stopped by SIGTERM"]


@pytest.mark.skipif(sys.platform == "win32", reason="stands SIGUSR1 in for Windows' SIGBREAK")
def test_ctrl_break_stops_the_work_on_windows(monkeypatch):
    """Windows' SIGBREAK (Ctrl+Break in the console) is caught too: here SIGUSR1 plays it."""
    monkeypatch.setattr(signal, "SIGBREAK", signal.SIGUSR1, raising=False)
    assert stop_signals()[signal.SIGUSR1] == "stopped by Ctrl+Break"
    stopped: list[str] = []
    before = signal.getsignal(signal.SIGUSR1)
    with stop_on_signals(stopped.append):
        handler = signal.getsignal(signal.SIGUSR1)
        assert callable(handler) and handler is not before
        handler(signal.SIGUSR1, None)
    assert stopped == ["stopped by Ctrl+Break"] and signal.getsignal(signal.SIGUSR1) is before
