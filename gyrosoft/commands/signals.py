"""Signals that end a command's work as Ctrl+C does, instead of killing the process outright."""

from __future__ import annotations

import signal
from collections.abc import Callable, Iterator
from contextlib import contextmanager

# Signals that end a run as Ctrl+C does, what was recorded still written, and the stop reason
# each gives. SIGHUP (the terminal closed, a logout) exists on POSIX only, SIGBREAK (Ctrl+Break in
# a console, which Python otherwise lets kill the process) on Windows only. SIGKILL cannot be
# caught (the session file keeps all but the last half second; other outputs, written at the
# end, are lost).
REASONS = {
    "SIGINT": "stopped by the user",
    "SIGTERM": "stopped by SIGTERM",
    "SIGHUP": "stopped by SIGHUP",
    "SIGBREAK": "stopped by Ctrl+Break",
}


def stop_signals() -> dict[int, str]:
    """The signals of REASONS this system has, with their stop reasons."""
    return {getattr(signal, name): reason for name, reason in REASONS.items() if hasattr(signal, name)}


@contextmanager
def stop_on_signals(stop: Callable[[str], None]) -> Iterator[None]:
    """While inside, INT, TERM, HUP and BREAK call *stop(reason)* instead of ending the process."""
    reasons = stop_signals()

    def handler(signum: int, frame: object) -> None:
        stop(reasons.get(signum, "stopped by a signal"))

    previous = {sig: signal.signal(sig, handler) for sig in reasons}
    try:
        yield
    finally:
        for sig, old in previous.items():
            signal.signal(sig, old)
