"""The reference firmware (resources/firmware/) under CPython, checked by the host's own parser.

The firmware's main.py runs with a stand-in ``machine`` module (ADC, Pin, unique_id) whose ADC
returns scripted 16-bit readings, an I/O object that collects what it writes, and a clock the
tests drive themselves (with MicroPython's 2**30 tick wrap, starting just before it). Nothing
here depends on wall-clock time: a sample is due exactly when the test moves the clock there.
"""

from __future__ import annotations

import importlib.util
import sys
import types
from pathlib import Path

import numpy as np
import pytest

from gyrosoft.acquisition.protocol import (
    FLAG_DEVICE_OVERFLOW,
    FrameParser,
    SequenceTracker,
    crc16,
    encode_frame,
)

FIRMWARE = Path(__file__).resolve().parents[1] / "resources" / "firmware"
UNIQUE_ID = bytes([0xE6, 0x61, 0x41, 0x04, 0x03, 0x2B, 0x5C, 0x2D])
TICKS_PERIOD = 1 << 30  # MicroPython's ticks_us wraps here


def load(name: str, path: Path) -> types.ModuleType:
    spec = importlib.util.spec_from_file_location(name, path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


gyrolink = load("gyrolink", FIRMWARE / "gyrolink.py")


# --- the stand-ins ------------------------------------------------------------------------------
class FakeClock:
    """ticks_us / ticks_diff / ticks_add as MicroPython defines them; ``now`` never wraps."""

    def __init__(self, start: int = TICKS_PERIOD - 3000) -> None:
        self.now = start

    def ticks_us(self) -> int:
        return self.now % TICKS_PERIOD

    @staticmethod
    def ticks_add(ticks: int, delta: int) -> int:
        return (ticks + delta) % TICKS_PERIOD

    @staticmethod
    def ticks_diff(a: int, b: int) -> int:
        return (a - b + TICKS_PERIOD // 2) % TICKS_PERIOD - TICKS_PERIOD // 2

    def advance(self, us: int) -> None:
        self.now += us


def adc_reading(t: int, channel: int, k: int) -> int:
    """The scripted read_u16() value: the k-th conversion of *channel* at time *t* (any u16)."""
    v = (t * 0x9E3779B1 + channel * 0x85EBCA77 + k * 0xC2B2AE3D) & 0xFFFFFFFF
    v ^= v >> 15
    v = (v * 0x2C1B3C6D) & 0xFFFFFFFF
    return v >> 16


def expected_code(t: int, channel: int, oversample: int) -> int:
    """What the firmware must send: the mean of the 12-bit codes (read_u16 >> 4), rounded."""
    total = sum(adc_reading(t, channel, k) >> 4 for k in range(oversample))
    return (total + oversample // 2) // oversample


class Bench:
    """The signal source behind the stand-in ADC: readings depend on the clock and call count."""

    def __init__(self, clock: FakeClock) -> None:
        self.clock = clock
        self.instant: int | None = None
        self.calls = [0, 0, 0]

    def read(self, channel: int) -> int:
        if self.clock.now != self.instant:
            self.instant = self.clock.now
            self.calls = [0, 0, 0]
        k = self.calls[channel]
        self.calls[channel] += 1
        return adc_reading(self.instant, channel, k)


def machine_module(bench: Bench) -> types.ModuleType:
    """The stand-in for MicroPython's ``machine``: what main.py uses of it, no more."""
    machine = types.ModuleType("machine")
    machine.pins = []  # every Pin made, for the tests to look at

    class Pin:
        IN, OUT = 0, 1

        def __init__(self, ident, mode=-1):
            if not (ident == "LED" or ident in range(30)):
                raise ValueError(f"unknown pin {ident!r}")
            self.ident = ident
            self.level = 0
            machine.pins.append(self)

        def value(self, level=None):
            if level is None:
                return self.level
            self.level = int(level)
            return None

    class ADC:
        def __init__(self, source):
            pin = source.ident if isinstance(source, Pin) else source
            assert pin in (26, 27, 28), "the firmware uses GP26..GP28"
            self.channel = pin - 26

        def read_u16(self):
            return bench.read(self.channel)

    machine.Pin = Pin
    machine.ADC = ADC
    machine.unique_id = lambda: UNIQUE_ID
    return machine


class FakeIO:
    """The USB link: commands queued by the test, everything written collected."""

    def __init__(self) -> None:
        self.input = bytearray()
        self.output = bytearray()
        self.blocked = False  # the host does not read: writes make no progress
        self.max_write = None  # accept at most this many bytes per write call

    def readable(self, timeout_ms: int = 0) -> bool:
        return bool(self.input)

    def read_byte(self) -> int:
        return self.input.pop(0) if self.input else -1

    def write(self, buf, off: int, n: int) -> int:
        if self.blocked:
            return 0
        if self.max_write is not None:
            n = min(n, self.max_write)
        self.output += bytes(buf[off : off + n])
        return n

    def take(self) -> bytes:
        data = bytes(self.output)
        self.output.clear()
        return data


class Rig:
    """The firmware on a bench: send commands, move the clock, read what came out."""

    def __init__(self, monkeypatch, ring=None) -> None:
        self.clock = FakeClock()
        self.bench = Bench(self.clock)
        self.machine = machine_module(self.bench)
        monkeypatch.setitem(sys.modules, "machine", self.machine)
        monkeypatch.setitem(sys.modules, "gyrolink", gyrolink)
        self.main = load("gyrosoft_firmware_main", FIRMWARE / "main.py")
        self.io = FakeIO()
        self.fw = self.main.make_firmware(io=self.io, clock=self.clock, ring=ring, collect=lambda: None)
        self.start_time: int | None = None

    def settle(self) -> None:
        """Step until the firmware has nothing left to do at this instant."""
        for _ in range(1_000_000):
            if not self.fw.step():
                return
        raise AssertionError("the firmware never went idle")

    def command(self, line: str) -> bytes:
        self.io.input += line.encode() + b"\n"
        self.settle()
        return self.io.take()

    def start(self) -> None:
        self.io.input += b"START\n"
        self.settle()
        self.start_time = self.clock.now

    def run(self, periods: int, period_us: int) -> None:
        for _ in range(periods):
            self.clock.advance(period_us)
            self.settle()

    def expected(self, seq: int, period_us: int, channels: int, oversample: int) -> list[int]:
        assert self.start_time is not None
        t = self.start_time + seq * period_us
        return [expected_code(t, c, oversample) for c in range(channels)]


@pytest.fixture
def rig(monkeypatch) -> Rig:
    return Rig(monkeypatch)


def decode(frame_bytes: bytes):
    """Frames and their 64-bit sample indices, as the host sees them."""
    parser = FrameParser()
    tracker = SequenceTracker(parser.counters)
    frames = parser.feed(frame_bytes, final=True)
    placed = [tracker.place(frame) for frame in frames]
    return parser.counters, frames, placed


def split_stream(stream: bytes) -> bytes:
    """The bytes between START's OK and STOP's OK: frames only."""
    assert stream.startswith(b"OK\n"), stream[:40]
    assert stream.endswith(b"OK\n"), stream[-40:]
    return stream[3:-3]


def assert_exact_frames(frame_bytes: bytes, frames) -> None:
    """Whole frames, nothing else, and each byte what the host's encode_frame makes of it."""
    assert b"".join(encode_frame(f.seq, f.codes, bits=f.bits, flags=f.flags) for f in frames) == frame_bytes


def assert_codes(rig: Rig, frames, placed, period_us: int, channels: int, oversample: int) -> int:
    """Every decoded sample equals the stand-in ADC's readings at its seq. Returns the count."""
    count = 0
    for frame, (first, new_segment) in zip(frames, placed, strict=True):
        assert not new_segment
        assert frame.bits == 12 and frame.codes.shape[1] == channels
        for j, row in enumerate(frame.codes.tolist()):
            assert row == rig.expected(first + j, period_us, channels, oversample), (first + j, row)
            count += 1
    return count


# --- CRC and frame encoding ---------------------------------------------------------------------
def test_crc_check_value_and_agreement_with_the_host():
    assert gyrolink.crc16(b"123456789") == 0x29B1 == crc16(b"123456789")
    rng = np.random.default_rng(1)
    for size in (0, 1, 2, 7, 64, 255, 1000):
        data = rng.integers(0, 256, size, dtype=np.uint8).tobytes()
        assert gyrolink.crc16(data) == crc16(data)
        # in pieces, as the firmware computes it between samples
        state = 0xFFFF
        for start in range(0, size, 16):
            state = gyrolink.crc16_update(state, data, start, min(size, start + 16))
        assert state == crc16(data)


@pytest.mark.parametrize(
    ("seq", "n", "channels", "flags"),
    [(0, 1, 1, 0), (0x01020304, 3, 2, 1), (2**32 - 1, 51, 3, 0), (12345, 1024, 3, 1), (7, 5, 16, 0)],
)
def test_firmware_encoder_equals_the_hosts(seq, n, channels, flags):
    codes = np.random.default_rng(seq % 1000).integers(0, 4096, (n, channels)).astype(np.uint16)
    ours = gyrolink.encode_frame(seq, codes.tolist(), bits=12, flags=flags)
    assert ours == encode_frame(seq, codes, bits=12, flags=flags)


# --- identification and commands ----------------------------------------------------------------
def test_idn_names_vendor_model_serial_and_version(rig):
    answer = rig.command("*IDN?")
    assert answer == f"OK Gyrosoft,Pico-ADC,{UNIQUE_ID.hex().upper()},{gyrolink.FW_VERSION}\n".encode()


def test_unknown_commands_and_odd_lines(rig):
    answer = rig.command("FOO 1")
    assert answer.startswith(b"ERR unknown command 'FOO'") and b"*IDN?" in answer and b"CONF" in answer
    assert answer.endswith(b"\n") and answer.count(b"\n") == 1
    assert rig.command("start").startswith(b"ERR unknown command 'start'")  # commands are exact
    assert rig.command("") == b""  # an empty line is not a command: no answer
    assert rig.command("START now") == b"ERR START takes no arguments\n"
    assert rig.command("X" * 100) == b"ERR line too long (at most 64 characters)\n"
    assert rig.command("\x01IDN?").startswith(b"ERR command must be printable ASCII")
    rig.io.input += b"*IDN?\r\n"  # CRLF accepted
    rig.settle()
    assert rig.io.take().startswith(b"OK Gyrosoft,")
    assert rig.command("STOP") == b"OK\n"  # not streaming: nothing to stop, still OK
    assert not rig.fw.streaming


def test_two_commands_sent_at_once_get_two_answers_in_order(rig):
    rig.io.input += b"CONF 2000 1 1\n*IDN?\n"
    rig.settle()
    first, second, rest = rig.io.take().split(b"\n")
    assert first == b"OK" and second.startswith(b"OK Gyrosoft,") and rest == b""


def conf_errors():
    lo31 = gyrolink.min_period_us(3, 1)
    return [
        ("CONF", ["CONF takes 3 whole numbers", "CONF <sample_period_us> <channels> <oversample>", "got 0"]),
        ("CONF 1000 2", ["CONF takes 3 whole numbers", "got 2"]),
        ("CONF 1000 2 1 1", ["CONF takes 3 whole numbers", "got 4"]),
        ("CONF 1e3 2 1", ["sample_period_us must be a whole number", "'1e3'"]),
        ("CONF 1000.0 2 1", ["sample_period_us must be a whole number", "'1000.0'"]),
        ("CONF -1000 2 1", ["sample_period_us must be a whole number", "'-1000'"]),
        ("CONF 1000 two 1", ["channels must be a whole number", "'two'"]),
        ("CONF 1000 2 x", ["oversample must be a whole number", "'x'"]),
        ("CONF 1000 0 1", ["channels must be 1..3", "GP26..GP28", "got 0"]),
        ("CONF 1000 4 1", ["channels must be 1..3", "got 4"]),
        ("CONF 1000 2 0", ["oversample must be 1..64", "got 0"]),
        ("CONF 1000 2 65", ["oversample must be 1..64", "got 65"]),
        ("CONF 0 1 1", ["too short", "allowed 1690..60000000 us for 1 channel(s) x 1 oversample"]),
        ("CONF 1000 3 64", ["too short for 3 x 64 ADC conversions", "allowed 18880..60000000 us"]),
        (f"CONF {lo31 - 1} 3 1", ["90 us each + 1600 us per sample", f"allowed {lo31}..60000000 us"]),
        ("CONF 60000001 1 1", ["too long", "allowed 1690..60000000 us"]),
    ]


@pytest.mark.parametrize(("command", "phrases"), conf_errors())
def test_every_bad_conf_is_refused_with_what_is_wrong_and_the_allowed_range(rig, command, phrases):
    assert rig.command("CONF 2000 1 2") == b"OK\n"
    answer = rig.command(command)
    assert answer.startswith(b"ERR ") and answer.endswith(b"\n") and answer.count(b"\n") == 1
    text = answer.decode()
    for phrase in phrases:
        assert phrase in text, (phrase, text)
    handler = rig.fw.handler
    assert (handler.period_us, handler.channels, handler.oversample) == (2000, 1, 2), "config kept"


@pytest.mark.parametrize("channels", [1, 2, 3])
def test_conf_accepts_exactly_from_the_minimum_period(rig, channels):
    for oversample in range(1, 65):
        low = gyrolink.min_period_us(channels, oversample)
        assert rig.command(f"CONF {low} {channels} {oversample}") == b"OK\n"
        assert rig.command(f"CONF {low - 1} {channels} {oversample}").startswith(b"ERR sample_period_us")
    assert rig.command(f"CONF {gyrolink.MAX_PERIOD_US} {channels} 64") == b"OK\n"


def test_the_limits_are_the_modelled_ones_with_the_readmes_figures():
    for channels in (1, 2, 3):
        for oversample in range(1, 65):
            # per sample, then per conversion: above the slowed-clock model's fastest periods
            assert gyrolink.min_period_us(channels, oversample) == 1600 + channels * oversample * 90
            assert gyrolink.min_period_us(channels, oversample, True) == 100 + channels * oversample * 4
    # the fastest configurations, as the README states them: the fallback, then the DMA path
    assert [gyrolink.min_period_us(c, 1) for c in (1, 2, 3)] == [1690, 1780, 1870]
    table = [[gyrolink.min_period_us(c, o) for o in (1, 4, 16, 64)] for c in (1, 2, 3)]
    assert table == [[1690, 1960, 3040, 7360], [1780, 2320, 4480, 13120], [1870, 2680, 5920, 18880]]
    table = [[gyrolink.min_period_us(c, o, True) for o in (1, 4, 16, 64)] for c in (1, 2, 3)]
    assert table == [[104, 116, 164, 356], [108, 132, 228, 612], [112, 148, 292, 868]]


@pytest.mark.parametrize(
    ("period", "n"), [(1475, 7), (1625, 6), (2000, 5), (3333, 3), (10000, 1), (60000, 1)]
)
def test_a_frame_covers_about_10_ms(period, n):
    assert gyrolink.frame_samples(period) == n
    assert 1 <= n <= 1024


# --- streaming ----------------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("period", "channels", "oversample", "periods"),
    [(1690, 1, 1, 60), (2320, 2, 4, 60), (18880, 3, 64, 20), (10000, 3, 1, 25), (1870, 3, 1, 60)],
)
def test_streamed_codes_equal_the_adc_readings_sample_for_sample(rig, period, channels, oversample, periods):
    assert rig.command(f"CONF {period} {channels} {oversample}") == b"OK\n"
    rig.start()
    led = next(pin for pin in rig.machine.pins if pin.ident == "LED")
    assert led.level == 1  # lit while streaming
    rig.run(periods, period)
    rig.io.input += b"STOP\n"
    rig.settle()
    stream = rig.io.take()
    assert led.level == 0

    frame_bytes = split_stream(stream)
    counters, frames, placed = decode(frame_bytes)
    assert_exact_frames(frame_bytes, frames)
    assert counters.bytes_discarded == 0 and counters.crc_failures == 0
    assert counters.samples_lost == 0 and counters.restarts == 0
    n = gyrolink.frame_samples(period)
    assert frames[0].seq == 0
    assert all(f.codes.shape[0] == n and f.flags == 0 for f in frames)
    assert [f.seq for f in frames] == [k * n for k in range(len(frames))]  # seq runs on
    count = assert_codes(rig, frames, placed, period, channels, oversample)
    # samples at START and at each of the periods; only the unfinished last frame is dropped
    assert count == (periods + 1) // n * n


def test_stop_stops_the_frames_then_answers_ok_and_nothing_follows(rig):
    assert rig.command("CONF 2000 2 1") == b"OK\n"
    rig.start()
    rig.run(15, 2000)
    rig.io.input += b"STOP\n"
    rig.settle()
    stream = rig.io.take()
    frame_bytes = split_stream(stream)  # OK is the last thing written
    _, frames, _ = decode(frame_bytes)
    assert_exact_frames(frame_bytes, frames)  # the frames before it are whole
    assert len(frames) == 3
    rig.run(100, 2000)
    assert rig.io.take() == b""  # stopped: not one byte more
    assert not rig.fw.streaming
    assert rig.command("*IDN?").startswith(b"OK Gyrosoft,")  # commands work again


def test_only_stop_is_accepted_while_streaming(rig):
    assert rig.command("CONF 2000 1 1") == b"OK\n"
    rig.start()
    rig.run(15, 2000)
    rig.io.input += b"*IDN?\n"
    rig.settle()
    rig.run(15, 2000)
    rig.io.input += b"CONF 2000 1 1\n"
    rig.settle()
    rig.run(15, 2000)
    rig.io.input += b"STOP\n"
    rig.settle()
    stream = rig.io.take()
    refusals = [b"ERR streaming: only STOP is accepted (got '*IDN?')\n"]
    refusals.append(b"ERR streaming: only STOP is accepted (got 'CONF')\n")
    for refusal in refusals:
        assert stream.count(refusal) == 1
    counters, frames, placed = decode(split_stream(stream))
    assert counters.bytes_discarded == sum(map(len, refusals))  # the two lines, nothing else
    assert counters.samples_lost == 0 and counters.crc_failures == 0
    assert assert_codes(rig, frames, placed, 2000, 1, 1) == 45
    assert rig.fw.handler.period_us == 2000


def test_partial_writes_keep_the_frames_whole(rig):
    rig.io.max_write = 5
    assert rig.command("CONF 2500 3 2") == b"OK\n"
    rig.start()
    rig.run(200, 2500)
    rig.io.input += b"STOP\n"
    rig.settle()
    frame_bytes = split_stream(rig.io.take())
    counters, frames, placed = decode(frame_bytes)
    assert_exact_frames(frame_bytes, frames)
    assert counters.samples_lost == 0
    assert assert_codes(rig, frames, placed, 2500, 3, 2) == 200 // 4 * 4


def test_buffer_overflow_is_an_exact_seq_gap_with_flags_bit_0(monkeypatch):
    frames_in_buffer = 4
    rig = Rig(monkeypatch, ring=gyrolink.FrameRing(nbytes=4096, max_frames=frames_in_buffer))
    period, channels, blocked_periods, after = 2000, 2, 100, 50
    n = gyrolink.frame_samples(period)
    assert rig.command(f"CONF {period} {channels} 1") == b"OK\n"
    rig.start()  # seq 0 is taken at START
    assert rig.io.take() == b"OK\n"
    rig.io.blocked = True  # the host stops reading
    rig.run(blocked_periods, period)  # seq 1 .. blocked_periods
    assert rig.io.output == b""
    rig.io.blocked = False
    rig.run(after, period)
    lost_on_device = rig.fw.ring.lost_total
    rig.io.input += b"STOP\n"
    rig.settle()
    stream = b"OK\n" + rig.io.take()

    # The buffer holds frames_in_buffer frames; the samples after them are lost, and so is the
    # one taken on the first tick after the host reads again (sampling comes before writing).
    gap_start = frames_in_buffer * n
    gap_end = blocked_periods + 2  # first seq after the gap
    lost = gap_end - gap_start
    assert lost_on_device == lost

    frame_bytes = split_stream(stream)
    counters, frames, placed = decode(frame_bytes)
    assert_exact_frames(frame_bytes, frames)
    assert counters.samples_lost == lost  # the host counts exactly what the device lost
    assert counters.restarts == 0 and counters.crc_failures == 0 and counters.bytes_discarded == 0
    seqs = [f.seq for f in frames]
    assert seqs[:frames_in_buffer] == [k * n for k in range(frames_in_buffer)]
    assert seqs[frames_in_buffer] == gap_end
    assert [f.flags for f in frames] == [FLAG_DEVICE_OVERFLOW if s == gap_end else 0 for s in seqs]
    assert placed[frames_in_buffer][0] == gap_end  # the gap stays a gap in the host's indices
    received = assert_codes(rig, frames, placed, period, channels, 1)
    assert received == gap_start + (blocked_periods + after + 1 - gap_end) // n * n


def test_a_late_schedule_skips_the_missed_samples_and_flags_them(rig):
    period = 2000
    assert rig.command(f"CONF {period} 1 1") == b"OK\n"
    rig.start()
    rig.run(25, period)  # seq 0..25: frames 0..20 sent, 25 in the open frame
    rig.clock.advance(5 * period)  # the loop was held up: slots 26..29 are past, 30 is due
    rig.settle()
    rig.run(19, period)  # seq 31..49
    lost_on_device = rig.fw.ring.lost_total
    rig.io.input += b"STOP\n"
    rig.settle()
    frame_bytes = split_stream(rig.io.take())
    counters, frames, placed = decode(frame_bytes)
    assert_exact_frames(frame_bytes, frames)
    assert [(f.seq, f.codes.shape[0], f.flags) for f in frames] == [
        (0, 5, 0),
        (5, 5, 0),
        (10, 5, 0),
        (15, 5, 0),
        (20, 5, 0),
        (25, 1, 0),  # closed early: the next sample does not follow on
        (30, 5, FLAG_DEVICE_OVERFLOW),
        (35, 5, 0),
        (40, 5, 0),
        (45, 5, 0),
    ]
    assert counters.samples_lost == 4 == lost_on_device
    assert assert_codes(rig, frames, placed, period, 1, 1) == 46


def test_seq_wraps_at_2_to_the_32(monkeypatch):
    class NearTheWrap(gyrolink.FrameRing):
        def reset(self):
            super().reset()
            self.next_lo, self.next_hi = 0xFFFF - 24, 0xFFFF  # seq 2**32 - 25

    rig = Rig(monkeypatch, ring=NearTheWrap())
    assert rig.command("CONF 2000 1 1") == b"OK\n"
    rig.start()
    rig.run(60, 2000)
    rig.io.input += b"STOP\n"
    rig.settle()
    counters, frames, _ = decode(split_stream(rig.io.take()))
    first = 2**32 - 25
    assert [f.seq for f in frames] == [(first + 5 * k) % 2**32 for k in range(12)]
    assert counters.samples_lost == 0 and counters.restarts == 0


def test_start_again_counts_from_zero(rig):
    assert rig.command("CONF 2000 1 1") == b"OK\n"
    for _ in range(2):
        rig.clock.advance(12345)
        rig.start()
        rig.run(20, 2000)
        rig.io.input += b"STOP\n"
        rig.settle()
        _, frames, placed = decode(split_stream(rig.io.take()))
        assert [f.seq for f in frames] == [0, 5, 10, 15]
        assert assert_codes(rig, frames, placed, 2000, 1, 1) == 20


def test_stop_is_answered_within_100_ms_even_when_sampling_alone_fills_the_loop(monkeypatch):
    """A board too slow for its period (every look at the clock costs more than a period) still
    reads STOP within the command poll interval, and every slot it missed is counted."""

    class SlowBoard(FakeClock):
        cost_us = 0

        def ticks_us(self) -> int:
            self.now += self.cost_us  # the work since the last look at the clock
            return super().ticks_us()

    rig = Rig(monkeypatch)
    clock = SlowBoard(rig.clock.now)
    rig.fw._ticks_us = clock.ticks_us
    rig.clock = clock
    rig.bench.clock = clock
    assert rig.command("CONF 2000 1 1") == b"OK\n"
    rig.start()
    clock.cost_us = 2500  # each step takes longer than the 2 ms period: a sample is always due
    for _ in range(200):
        rig.fw.step()
    rig.io.input += b"STOP\n"
    asked = clock.now
    for _ in range(1000):
        rig.fw.step()
        if rig.io.output.endswith(b"OK\n") and not rig.fw.streaming:
            break
    assert not rig.fw.streaming and rig.io.output.endswith(b"OK\n")
    assert clock.now - asked <= 100_000, clock.now - asked
    counters, frames, _ = decode(split_stream(bytes(rig.io.output)))
    assert counters.crc_failures == 0 and counters.samples_lost > 0
    assert all(f.flags == FLAG_DEVICE_OVERFLOW for f in frames[1:])  # every frame after a loss


def test_stop_read_in_the_middle_of_a_frame_finishes_it_then_answers(rig):
    """The command poll can fall while a frame is half written: the frame is finished, the
    answers follow in order, one at a time."""
    assert rig.command("CONF 2000 2 1") == b"OK\n"
    rig.start()
    rig.run(33, 2000)  # frames 0..25 sent, samples 30..33 in the open frame
    sent = rig.io.take()
    rig.io.max_write = 3
    rig.clock.advance(2000)
    for _ in range(50):
        rig.fw.step()  # sample 34 closes the frame; its CRC, then its first bytes go out
        if rig.fw.tx_frame and rig.fw.tx_pos > rig.fw.ring.tx_offset:
            break
    assert rig.fw.tx_frame and rig.fw.tx_len > 0  # half written
    rig.io.blocked = True  # the host stops reading for a while
    rig.io.input += b"*IDN?\nSTOP\n"
    rig.clock.advance(2000)  # the command poll is due
    rig.settle()
    assert rig.fw.streaming and rig.fw.answer is not None  # *IDN? read, its refusal waiting
    rig.clock.advance(2000)  # the poll is due again: STOP waits until the refusal has gone out
    rig.settle()
    rig.io.blocked = False
    rig.settle()
    stream = sent + rig.io.take()
    refusal = b"ERR streaming: only STOP is accepted (got '*IDN?')\n"
    assert stream.endswith(refusal + b"OK\n") and not rig.fw.streaming
    counters, frames, _ = decode(split_stream(stream))
    assert counters.crc_failures == 0 and counters.bytes_discarded == len(refusal)
    assert [f.seq for f in frames] == [0, 5, 10, 15, 20, 25, 30]  # the half-written one finished
    assert rig.command("*IDN?").startswith(b"OK Gyrosoft,")
    assert rig.command("START") == b"OK\n" and rig.fw.ring.ready == 0
