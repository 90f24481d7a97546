"""The firmware's scenarios, run alike by CPython and by MicroPython's Unix port.

Run as a script (with resources/firmware and tests on the module path: PYTHONPATH or
MICROPYPATH), it plays each scenario against the stand-ins of firmware_standins.py and prints
one line per scenario, ``<name> <hex of every byte the firmware wrote>``. Under MicroPython the
streaming stretches run inside ``micropython.heap_lock()``: a single allocation there raises
MemoryError and the script prints ``ALLOC <name>`` and exits 1. tests/test_firmware_micropython.py
compares the two interpreters' lines and decodes them with the host's parser.
"""

# ruff: noqa: UP031 -- runs under MicroPython too: "%" formatting

import sys
from binascii import hexlify

import firmware_standins as standins
import gyrolink
import main as firmware_main

try:
    from micropython import heap_lock, heap_unlock
except ImportError:  # CPython: nothing to lock

    def heap_lock():
        pass

    def heap_unlock():
        pass


class Rig:
    def __init__(self, io=None, ring=None, clock=None, dma=False):
        self.clock = clock if clock is not None else standins.FakeClock()
        self.io = io if io is not None else standins.FakeIO()
        self.led = standins.FakeLed()
        self.source = standins.FakeAdcDma(self.clock, gyrolink.dma_transfers) if dma else None
        self.fw = firmware_main.Firmware(
            standins.make_adcs(self.clock),
            self.io,
            self.clock,
            standins.SERIAL,
            ring=ring,
            led=self.led,
            collect=lambda: None,
            source=self.source,
        )

    def settle(self):
        """Step until the firmware has nothing to do, or a blocking write moved the clock (the
        DMA path then has new conversions at every step: the next period goes on instead)."""
        fw = self.fw  # fw.step(), not a bound method kept in a name: that would allocate
        clock = self.clock
        before = clock.now
        for _ in range(1000000):
            if not fw.step() or clock.now != before:
                return
        raise AssertionError("the firmware never went idle")

    def command(self, line):
        self.io.send(line + b"\n")
        self.settle()

    def run(self, periods, period_us):
        """Advance period by period, the heap locked (streaming must not allocate)."""
        heap_lock()
        try:
            for _ in range(periods):
                self.clock.advance(period_us)
                self.settle()
        finally:
            heap_unlock()


def commands(dma=False):
    rig = Rig(dma=dma)
    for line in (
        b"*IDN?",
        b"FOO 1",
        b"start",
        b"",
        b"START now",
        b"X" * 100,
        b"\x01IDN?",
        b"*IDN?\r",
        b"STOP",
        b"CONF",
        b"CONF 1000 2",
        b"CONF 1e3 2 1",
        b"CONF -1000 2 1",
        b"CONF 1000 4 1",
        b"CONF 1000 2 65",
        b"CONF 0 1 1",
        b"CONF 1000 3 64",
        b"CONF 60000001 1 1",
        b"CONF 2000 1 2",
    ):
        rig.command(line)
    for channels in (1, 2, 3):
        low = gyrolink.min_period_us(channels, 1, dma)
        rig.command(b"CONF %d %d 1" % (low - 1, channels))
        rig.command(b"CONF %d %d 1" % (low, channels))
    return rig.io.take()


def stream(period, channels, oversample, periods, io=None, ring=None, dma=False):
    rig = Rig(io=io, ring=ring, dma=dma)
    rig.command(b"CONF %d %d %d" % (period, channels, oversample))
    rig.command(b"START")
    rig.run(periods, period)
    rig.command(b"STOP")
    return rig.io.take()


def refusals_while_streaming():
    rig = Rig()
    rig.command(b"CONF 2000 1 1")
    rig.command(b"START")
    rig.run(15, 2000)
    rig.command(b"*IDN?")
    rig.run(15, 2000)
    rig.command(b"CONF 2000 1 1")
    rig.run(15, 2000)
    rig.command(b"STOP")
    return rig.io.take()


def overflow():
    rig = Rig(ring=gyrolink.FrameRing(nbytes=4096, max_frames=4))
    rig.command(b"CONF 2000 2 1")
    rig.command(b"START")
    rig.io.blocked = True
    rig.run(100, 2000)
    rig.io.blocked = False
    rig.run(50, 2000)
    rig.command(b"STOP")
    return rig.io.take()


def late_schedule():
    rig = Rig()
    rig.command(b"CONF 2000 1 1")
    rig.command(b"START")
    rig.run(25, 2000)
    rig.clock.advance(10000)
    rig.settle()
    rig.run(19, 2000)
    rig.command(b"STOP")
    return rig.io.take()


def partial_writes():
    io = standins.FakeIO()
    io.max_write = 5
    return stream(2200, 3, 2, 200, io=io)


def stalled_rp2_host():
    """The rp2 CDC model: the host stops reading for 1.2 s with DTR set, then reads again."""
    clock = standins.FakeClock()
    usb = standins.Rp2Usb(clock, host_bytes_per_ms=200)
    rig = Rig(io=usb, clock=clock)
    rig.command(b"CONF 2000 2 1")
    rig.command(b"START")
    rig.run(100, 2000)
    usb.reading = False
    rig.run(1200, 2000)
    usb.reading = True
    rig.run(300, 2000)
    rig.command(b"STOP")
    usb.flush_to_host()
    return usb.take()


def dma_overrun():
    """The DMA path, the firmware not looking for 200 ms: the ring (1024 conversions, 102 ms at
    this rate) is lapped; then the frame buffer fills while the host does not read."""
    rig = Rig(ring=gyrolink.FrameRing(nbytes=4096, max_frames=4), dma=True)
    rig.command(b"CONF 200 2 1")
    rig.command(b"START")
    rig.run(300, 200)
    rig.clock.advance(200000)
    rig.settle()
    rig.run(300, 200)
    rig.io.blocked = True
    rig.run(600, 200)
    rig.io.blocked = False
    rig.run(300, 200)
    rig.command(b"STOP")
    return rig.io.take()


def dma_stalled_rp2_host():
    """The DMA path behind the rp2 CDC model: a host that stops reading for 1.2 s, DTR set."""
    clock = standins.FakeClock()
    usb = standins.Rp2Usb(clock, host_bytes_per_ms=200)
    rig = Rig(io=usb, clock=clock, dma=True)
    rig.command(b"CONF 2000 2 4")
    rig.command(b"START")
    rig.run(100, 2000)
    usb.reading = False
    rig.run(600, 2000)
    usb.reading = True
    rig.run(300, 2000)
    rig.command(b"STOP")
    usb.flush_to_host()
    return usb.take()


SCENARIOS = (
    ("commands", commands),
    ("stream_2400_2_4", lambda: stream(2400, 2, 4, 120)),
    ("stream_fastest_1", lambda: stream(gyrolink.min_period_us(1, 1), 1, 1, 400)),
    ("stream_fastest_3", lambda: stream(gyrolink.min_period_us(3, 1), 3, 1, 300)),
    ("stream_fastest_3_64", lambda: stream(gyrolink.min_period_us(3, 64), 3, 64, 40)),
    ("refusals_while_streaming", refusals_while_streaming),
    ("overflow", overflow),
    ("late_schedule", late_schedule),
    ("partial_writes", partial_writes),
    ("stalled_rp2_host", stalled_rp2_host),
    ("dma_commands", lambda: commands(dma=True)),
    ("dma_stream_2000_2_4", lambda: stream(2000, 2, 4, 120, dma=True)),
    ("dma_stream_fastest_1", lambda: stream(gyrolink.min_period_us(1, 1, True), 1, 1, 3000, dma=True)),
    ("dma_stream_fastest_3", lambda: stream(gyrolink.min_period_us(3, 1, True), 3, 1, 3000, dma=True)),
    ("dma_stream_fastest_3_64", lambda: stream(gyrolink.min_period_us(3, 64, True), 3, 64, 300, dma=True)),
    ("dma_stream_odd_7000_3_5", lambda: stream(7000, 3, 5, 100, dma=True)),
    ("dma_stream_slow_60000_1_1", lambda: stream(60000, 1, 1, 30, dma=True)),
    ("dma_overrun", dma_overrun),
    ("dma_stalled_rp2_host", dma_stalled_rp2_host),
)


def main():
    for name, scenario in SCENARIOS:
        try:
            data = scenario()
        except MemoryError as exc:
            print("ALLOC %s %r" % (name, exc))
            sys.exit(1)
        print("%s %s" % (name, hexlify(data).decode() or "-"))


main()
