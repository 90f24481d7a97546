"""The suite on a Python without termios, tty and pty, as Windows' is (issue 13): the whole of it
collects, and the serial, firmware and record tests pass, skipping only what needs a
pseudo-terminal; the serial emulator serves over socket://127.0.0.1:N instead.

Each check runs pytest in a process of its own with tests/without_pty/ on PYTHONPATH, whose
sitecustomize makes importing termios, tty and pty fail there and in every program those tests
start (pyserial alone keeps its POSIX backend, standing in for its Windows one).
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

TESTS = Path(__file__).resolve().parent
ROOT = TESTS.parent
# The serial device and emulator, the window on a serial board, the firmware, recording, and the
# fault matrix's link faults and signals.
SERIAL_FIRMWARE_RECORD = [
    "tests/test_serial_device.py",
    "tests/test_gui_serial.py",
    "tests/test_serial_busy_board.py",
    "tests/test_serial_windows.py",
    "tests/test_firmware.py",
    "tests/test_firmware_on_pty.py",
    "tests/test_firmware_rp2_usb.py",
    "tests/test_firmware_micropython.py",
    "tests/test_record_progress.py",
    "tests/test_fault_matrix.py",
]
FAULT_MATRIX_PART = "not fault_matrix or port or unplugged or signal"
NEEDS_PTY = "pseudo-terminal"  # every skip reason of a test that needs one says so

pytestmark = pytest.mark.skipif(
    sys.platform == "win32", reason="Windows has no termios of its own: the whole suite is this check there"
)


def without_pty(*argv: str, timeout_s: float = 600) -> subprocess.CompletedProcess:
    env = {**os.environ, "QT_QPA_PLATFORM": "offscreen"}
    env["PYTHONPATH"] = os.pathsep.join(p for p in (str(TESTS / "without_pty"), env.get("PYTHONPATH")) if p)
    return subprocess.run(
        [sys.executable, *argv], cwd=ROOT, env=env, capture_output=True, text=True, timeout=timeout_s
    )


def test_termios_tty_and_pty_cannot_be_imported_there():
    for name in ("termios", "tty", "pty"):
        done = without_pty("-c", f"import {name}")
        assert done.returncode == 1 and "ModuleNotFoundError" in done.stderr, name
    assert without_pty("-c", "import serial, gyrosoft.devices").returncode == 0
    emulator = without_pty(
        "-c", "import sys; sys.path.insert(0, 'tests'); import serial_emulator as e; print(e.HAVE_PTY)"
    )
    assert emulator.stdout.strip() == "False", emulator.stderr  # so its boards serve on sockets


def test_the_whole_suite_collects():
    done = without_pty("-m", "pytest", "--collect-only", "-q", "-p", "no:cacheprovider")
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    assert re.search(r"^\d+ tests collected", done.stdout, re.MULTILINE), done.stdout[-500:]


def test_the_serial_firmware_and_record_tests_pass_skipping_only_what_needs_a_pty():
    done = without_pty(
        "-m",
        "pytest",
        "-q",
        "-rs",
        "-p",
        "no:cacheprovider",
        "-k",
        FAULT_MATRIX_PART,
        *SERIAL_FIRMWARE_RECORD,
    )
    assert done.returncode == 0, done.stdout[-5000:] + done.stderr[-2000:]
    skipped = [line for line in done.stdout.splitlines() if line.startswith("SKIPPED")]
    assert all(NEEDS_PTY in line for line in skipped), skipped
    # The firmware behind a pty, and a terminal's progress line: nothing else needs one.
    assert len(skipped) == 3, skipped
    passed = int(re.search(r"(\d+) passed", done.stdout).group(1))
    assert passed >= 150, done.stdout[-500:]
