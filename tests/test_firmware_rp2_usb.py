"""The firmware behind a model of the rp2 port's USB CDC transmit side (firmware_standins.Rp2Usb).

On the Pico a write the host does not read blocks for up to 500 ms and returns a short count (DTR
set), or with DTR clear goes into a FIFO that overwrites itself. Either way no sample may be
mislabelled: with DTR set every loss is one the firmware knows of, flagged and counted exactly as
the host counts it; with DTR clear the firmware cannot know, and the host alone counts the gap,
exactly, from the sequence numbers.
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import firmware_standins as standins
import pytest

from gyrosoft.acquisition.protocol import FLAG_DEVICE_OVERFLOW, FrameParser, SequenceTracker

FIRMWARE = Path(__file__).resolve().parents[1] / "resources" / "firmware"


def load(name: str):
    spec = importlib.util.spec_from_file_location(name, FIRMWARE / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture
def firmware_main(monkeypatch):
    monkeypatch.setitem(sys.modules, "gyrolink", load("gyrolink"))
    return load("main")


class Bench:
    """The firmware, the rp2 USB model and a log of which slot each ADC reading went to."""

    def __init__(self, firmware_main, host_bytes_per_ms: int = 200) -> None:
        self.clock = standins.FakeClock()
        self.usb = standins.Rp2Usb(self.clock, host_bytes_per_ms=host_bytes_per_ms)
        self.instants: dict[int, int] = {}  # seq -> the tick its sample was read at
        adcs = standins.make_adcs(self.clock)
        bench = self

        class LoggedADC(standins.FakeADC):
            def read_u16(self):
                ring = bench.fw.ring
                bench.instants.setdefault(ring.next_lo + (ring.next_hi << 16), self.clock.now)
                return super().read_u16()

        adcs = [LoggedADC(self.clock, a.channel, a.calls) for a in adcs]
        self.fw = firmware_main.Firmware(adcs, self.usb, self.clock, "X", collect=lambda: None)

    def settle(self) -> None:
        for _ in range(1_000_000):
            if not self.fw.step():
                return
        raise AssertionError("the firmware never went idle")

    def command(self, line: bytes) -> None:
        self.usb.send(line + b"\n")
        self.settle()

    def run(self, periods: int, period_us: int) -> None:
        for _ in range(periods):
            self.clock.advance(period_us)
            self.settle()

    def stop_and_decode(self, channels: int, oversample: int):
        self.command(b"STOP")
        self.usb.flush_to_host()
        data = self.usb.take()
        assert data.startswith(b"OK\nOK\n") and data.endswith(b"OK\n")
        parser = FrameParser()
        tracker = SequenceTracker(parser.counters)
        frames = parser.feed(data[6:-3], final=True)
        received = 0
        for frame in frames:
            first, new_segment = tracker.place(frame)
            assert not new_segment
            for j, row in enumerate(frame.codes.tolist()):
                t = self.instants[first + j]
                assert row == [standins.expected_code(t, c, oversample) for c in range(channels)]
                received += 1
        return parser.counters, frames, received


def test_a_host_that_stops_reading_with_dtr_set_costs_flagged_samples_counted_exactly(firmware_main):
    bench = Bench(firmware_main)
    bench.command(b"CONF 2000 2 1")
    bench.command(b"START")
    bench.run(100, 2000)
    bench.usb.reading = False  # the host stops reading: writes block 500 ms, then come back short
    bench.run(1200, 2000)
    assert bench.usb.blocked_us >= 1_000_000
    bench.usb.reading = True
    bench.run(300, 2000)
    lost_on_device = bench.fw.ring.lost_total
    counters, frames, received = bench.stop_and_decode(2, 1)

    assert lost_on_device > 0
    assert counters.samples_lost == lost_on_device  # the host counts exactly what the board lost
    assert counters.crc_failures == 0 and counters.bytes_discarded == 0  # no frame cut
    expected = 0
    for frame in frames:  # the flag is set on the first frame after each loss, and only there
        assert frame.flags == (FLAG_DEVICE_OVERFLOW if frame.seq != expected else 0), frame.seq
        expected = frame.seq + frame.codes.shape[0]
    assert received + counters.samples_lost == expected


def test_with_dtr_clear_frames_vanish_unflagged_and_the_host_counts_the_gap_exactly(firmware_main):
    bench = Bench(firmware_main, host_bytes_per_ms=1000)
    bench.command(b"CONF 2000 2 1")
    bench.command(b"START")
    bench.run(100, 2000)
    bench.usb.dtr = False  # the host dropped DTR: the FIFO overwrites itself, writes "succeed"
    bench.run(500, 2000)
    bench.usb.dtr = True
    bench.run(200, 2000)
    assert bench.usb.overwritten > 0
    assert bench.fw.ring.lost_total == 0  # the board cannot know
    counters, frames, received = bench.stop_and_decode(2, 1)

    end = frames[-1].seq + frames[-1].codes.shape[0]
    assert counters.samples_lost > 0 and received + counters.samples_lost == end
    assert all(frame.flags == 0 for frame in frames)
    assert counters.crc_failures + counters.bytes_discarded > 0  # the frame the FIFO cut in two


def test_the_rp2_model_blocks_for_500_ms_then_returns_a_short_count():
    clock = standins.FakeClock(0)
    usb = standins.Rp2Usb(clock, host_bytes_per_ms=100)
    usb.reading = False
    data = bytes(range(200))
    assert usb.write(data, 0, 200) == 200  # fits the 256-byte FIFO
    assert usb.write(data, 0, 100) == 56 and clock.now == standins.CDC_TX_TIMEOUT_US
    usb.reading = True
    usb.write(data, 0, 0)
    clock.advance(10)  # 10 us at 100 bytes/ms: one byte read
    usb.write(data, 0, 0)
    assert usb.take() == data[:1]


def test_the_rp2_model_overwrites_its_fifo_with_dtr_clear():
    clock = standins.FakeClock(0)
    usb = standins.Rp2Usb(clock)
    usb.dtr = False
    data = bytes(i & 0xFF for i in range(600))
    assert usb.write(data, 0, 600) == 600 and clock.now == 0  # never blocks
    assert usb.overwritten == 600 - standins.CDC_TX_FIFO_BYTES
    usb.dtr = True
    usb.flush_to_host()
    assert usb.take() == data[-standins.CDC_TX_FIFO_BYTES :]  # only the newest bytes survive
