"""The reference firmware, run under CPython behind a real pty, read by the serial device.

The firmware's own loop (resources/firmware/main.py) talks through the pty's master side with
real time as its clock; Gyrosoft opens the slave side as it would open the board's USB port.
What the stand-in ADC returned must be what the recording holds, sample for sample.
"""

from __future__ import annotations

import importlib.util
import os
import select
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest
from serial_emulator import HAVE_PTY, NEEDS_PTY, tty

from gyrosoft.acquisition.engine import Engine, State
from gyrosoft.acquisition.recording import MemoryRecording
from gyrosoft.devices import open_device
from gyrosoft.settings import AcquisitionSettings

pytestmark = pytest.mark.skipif(not HAVE_PTY, reason=f"the firmware on a real serial line {NEEDS_PTY}")

FIRMWARE = Path(__file__).resolve().parents[1] / "resources" / "firmware"
TICKS_PERIOD = 1 << 30  # MicroPython's ticks wrap here


def load(name):
    spec = importlib.util.spec_from_file_location(name, FIRMWARE / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


class RealClock:
    """time.ticks_* of MicroPython, on the monotonic clock."""

    @staticmethod
    def ticks_us():
        return (time.monotonic_ns() // 1000) % TICKS_PERIOD

    @staticmethod
    def ticks_diff(a, b):
        d = (a - b) % TICKS_PERIOD
        return d - TICKS_PERIOD if d >= TICKS_PERIOD // 2 else d

    @staticmethod
    def ticks_add(t, d):
        return (t + d) % TICKS_PERIOD


class PtyIO:
    def __init__(self, fd):
        self.fd = fd

    def readable(self, timeout_ms=0):
        return bool(select.select([self.fd], [], [], timeout_ms / 1000)[0])

    def read_byte(self):
        data = os.read(self.fd, 1) if self.readable(0) else b""
        return data[0] if data else -1

    def write(self, buf, off, n):
        return os.write(self.fd, memoryview(buf)[off : off + n])


class RampADC:
    """An ADC input whose readings follow a ramp; every reading is remembered."""

    def __init__(self, channel, log):
        self.channel, self.log, self.count = channel, log, 0

    def read_u16(self):
        code = (self.count * 13 + 700 * self.channel) % 4096
        self.count += 1
        self.log[self.channel].append(code)
        return code << 4  # read_u16 scales 12 bits to 16


@pytest.fixture
def board(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "machine", None)  # the firmware runs without one here
    load("gyrolink")
    main = load("main")
    master, slave = os.openpty()
    tty.setraw(master)
    tty.setraw(slave)
    link = tmp_path / "ttyPICO"
    link.symlink_to(os.ttyname(slave))
    log = {0: [], 1: [], 2: []}
    firmware = main.Firmware([RampADC(c, log) for c in range(3)], PtyIO(master), RealClock, "E6614103E7")
    stop = threading.Event()

    def run():
        while not stop.is_set():
            if not firmware.step() and not firmware.streaming:
                firmware.io.readable(5)

    thread = threading.Thread(target=run, daemon=True)
    thread.start()
    yield link, log
    stop.set()
    thread.join(2)
    os.close(master)
    os.close(slave)


def test_the_firmware_and_the_host_agree_sample_for_sample(board):
    link, log = board
    settings = AcquisitionSettings(step_ms=100, points=50, channels=2)  # 500 S/s per channel
    rec = MemoryRecording()
    engine = Engine(open_device(f"serial:{link}"), settings, rec)
    engine.start()
    deadline = time.monotonic() + 10
    while rec.n_samples < 750 and time.monotonic() < deadline and engine.running:
        engine.wait(0.01)
    stopping = time.monotonic()
    assert engine.stop(3.0)
    assert time.monotonic() - stopping < 1.0  # STOP's OK was recognised, not waited out
    assert engine.state is State.FINISHED, engine.status().message
    ident = rec.info.device.identification
    assert ident["vendor"] == "Gyrosoft" and ident["serial"] == "E6614103E7" and ident["mode"] == "commands"
    index, codes = rec.rows(0, rec.n_samples)
    assert rec.n_samples >= 750
    lost = rec.samples_lost
    # Under CPython the firmware may now and then miss a sample slot: it flags and counts it
    # exactly, and the host shows it as a gap. Before the first gap, every sample is the ADC's.
    first_gap = rec.gaps[0].index if rec.gaps else rec.n_samples
    readings = np.column_stack([log[0][:first_gap], log[1][:first_gap]])
    assert np.array_equal(index[:first_gap], np.arange(first_gap))
    assert np.array_equal(codes[:first_gap], readings)
    assert int(index[-1]) + 1 == rec.n_samples + lost  # every slot is a sample or a counted loss
    assert rec.counters["samples_lost"] == lost
    assert rec.counters["crc_failures"] == 0 and rec.counters["bytes_discarded"] == 0
