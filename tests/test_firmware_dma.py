"""The firmware's DMA sampling path (main.AdcDma on the board) under CPython.

The hardware is firmware_standins.FakeAdcDma: the ADC converting at the rate its divider gives,
round robin, the DMA writing every conversion into a ring and counting its transfers, driven by
the test's clock, whatever the firmware does meanwhile. Every sample the host decodes must be
the mean of exactly the conversions of its slot; every slot the firmware could not send (the
ring lapped, the frame buffer full, a read the DMA overtook) must be a flagged gap that the host
counts exactly. The same scenarios also run under MicroPython (tests/firmware_scenarios.py).
"""

from __future__ import annotations

import importlib.util
import sys
import types
from pathlib import Path

import firmware_standins as standins
import pytest

from gyrosoft.acquisition.protocol import FLAG_DEVICE_OVERFLOW, FrameParser, SequenceTracker

FIRMWARE = Path(__file__).resolve().parents[1] / "resources" / "firmware"


def load(name: str) -> types.ModuleType:
    spec = importlib.util.spec_from_file_location(name, FIRMWARE / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


gyrolink = load("gyrolink")


@pytest.fixture
def firmware_main(monkeypatch):
    monkeypatch.setitem(sys.modules, "gyrolink", gyrolink)
    return load("main")


class Bench:
    """The firmware on the DMA path, a link that keeps what it is given, the test's clock."""

    def __init__(self, firmware_main, source=None, ring=None, io=None, clock=None) -> None:
        self.clock = clock if clock is not None else standins.FakeClock()
        self.io = io if io is not None else standins.FakeIO()
        self.source = (
            source if source is not None else standins.FakeAdcDma(self.clock, gyrolink.dma_transfers)
        )
        adcs = standins.make_adcs(self.clock)
        self.fw = firmware_main.Firmware(
            adcs, self.io, self.clock, "X", ring=ring, collect=lambda: None, source=self.source
        )

    def settle(self) -> None:
        before = self.clock.now
        for _ in range(1_000_000):
            if not self.fw.step() or self.clock.now != before:
                return
        raise AssertionError("the firmware never went idle")

    def command(self, line: bytes) -> None:
        self.io.send(line + b"\n")
        self.settle()

    def run(self, periods: int, period_us: int) -> None:
        for _ in range(periods):
            self.clock.advance(period_us)
            self.settle()

    def stop_and_decode(self, channels: int, oversample: int, period_us: int):
        """STOP; the frames, and the count of samples whose codes are checked against their slot."""
        self.command(b"STOP")
        if isinstance(self.io, standins.Rp2Usb):
            self.io.flush_to_host()
        data = self.io.take()
        assert data.startswith(b"OK\nOK\n") and data.endswith(b"OK\n"), data[:40]
        parser = FrameParser()
        tracker = SequenceTracker(parser.counters)
        frames = parser.feed(data[6:-3], final=True)
        _, stride, _ = gyrolink.dma_plan(period_us, channels * oversample)
        received = 0
        for frame in frames:
            tracker.place(frame)
            for i, row in enumerate(frame.codes.tolist()):
                seq = frame.seq + i
                want = [
                    standins.expected_dma_code(seq, c, channels, oversample, stride) for c in range(channels)
                ]
                assert row == want, seq
                received += 1
        return parser.counters, frames, received


def assert_flags_follow_the_gaps(frames) -> int:
    """Flags bit 0 on the first frame after each gap and only there; the seq after the last frame."""
    expected = 0
    for frame in frames:
        assert frame.flags == (FLAG_DEVICE_OVERFLOW if frame.seq != expected else 0), frame.seq
        expected = frame.seq + frame.codes.shape[0]
    return expected


# --- the divider ----------------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("period", "conversions", "cycles", "stride"),
    [
        (104, 1, 104 * 48 * 256, 1),  # one conversion a slot: the divider counts the whole period
        (2000, 8, 2000 * 48 * 256 // 8, 8),
        (10000, 2, 60000 * 256, 8),  # 240000 cycles a conversion is too long: 4 rounds a slot
        (1_000_000, 3, 64000 * 256, 750),  # 250 rounds of 3, 1333 us a conversion
    ],
)
def test_the_divider_times_each_slot_exactly_when_it_can(period, conversions, cycles, stride):
    got_cycles, got_stride, error = gyrolink.dma_plan(period, conversions)
    assert (got_cycles, got_stride) == (cycles, stride)
    assert error == 0 and got_cycles * got_stride == 12288 * period
    assert 96 * 256 <= got_cycles <= 65536 * 256


@pytest.mark.parametrize(
    ("period", "conversions"), [(7000, 15), (131, 3), (4999, 7), (60_000_000, 1), (59_999_999, 192)]
)
def test_an_inexact_divider_errs_by_at_most_20_ppm(period, conversions):
    cycles, stride, error = gyrolink.dma_plan(period, conversions)
    assert stride % conversions == 0 and 96 * 256 <= cycles <= 65536 * 256
    assert cycles * stride - 12288 * period == error
    assert abs(error) * 1_000_000 <= 20 * 12288 * period


def test_the_adc_cannot_convert_faster_than_2_us():
    assert gyrolink.dma_plan(5, 3) is None  # 1.67 us a conversion
    assert gyrolink.dma_plan(6, 3)[0] == 96 * 256


def test_the_transfer_count_is_continuous_modulo_2_to_the_30_across_the_reloads():
    regs = memoryview(bytearray(64)).cast("I")
    counts = []
    for remaining in (0xC0000000, 0xC0000000 - 5, 3, 1, 0xC0000000, 0xC0000000 - 2):
        regs[2] = remaining
        counts.append(gyrolink.dma_transfers(regs))
    assert counts[:4] == [0, 5, 2**30 - 3, 2**30 - 1]
    assert counts[4:] == [0, 2]  # the reload: 0xC0000000 transfers later, the same count mod 2**30


# --- streaming ----------------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("period", "channels", "oversample", "periods"),
    [
        (104, 1, 1, 2000),
        (112, 3, 1, 2000),
        (2000, 2, 4, 100),
        (7000, 3, 5, 60),
        (10000, 2, 1, 40),
        (868, 3, 64, 200),
    ],
)
def test_every_sample_is_the_mean_of_its_slots_conversions(
    firmware_main, period, channels, oversample, periods
):
    bench = Bench(firmware_main)
    bench.command(b"CONF %d %d %d" % (period, channels, oversample))
    bench.command(b"START")
    assert bench.source.running
    bench.run(periods, period)
    counters, frames, received = bench.stop_and_decode(channels, oversample, period)
    assert not bench.source.running  # STOP stops the ADC and the DMA
    assert counters.samples_lost == 0 and counters.crc_failures == 0
    assert received >= periods - gyrolink.frame_samples(period) - 1  # all but the frame STOP dropped
    assert all(frame.flags == 0 for frame in frames)


def test_a_lapped_ring_skips_exactly_the_overwritten_slots_flagged(firmware_main):
    bench = Bench(firmware_main)
    bench.command(b"CONF 200 2 1")  # 100 us a conversion; the ring's 1024 conversions: 102 ms
    bench.command(b"START")
    bench.run(300, 200)
    consumed = bench.fw.consumed
    bench.clock.advance(200_000)  # the firmware does not look for 200 ms
    bench.settle()
    lag = bench.source.done - consumed
    limit = 1024 - 256  # the firmware reads no slot that lies more than 3/4 of the ring back
    lapped = (lag - limit + 1) // 2
    assert bench.fw.ring.lost_total == lapped > 0
    bench.run(300, 200)
    counters, frames, received = bench.stop_and_decode(2, 1, 200)
    assert counters.samples_lost == lapped  # the host counts exactly what the board skipped
    end = assert_flags_follow_the_gaps(frames)
    assert received + lapped == end


def test_a_full_frame_buffer_loses_whole_frames_flagged_and_counted(firmware_main):
    bench = Bench(firmware_main, ring=gyrolink.FrameRing(nbytes=4096, max_frames=4))
    bench.command(b"CONF 200 3 2")
    bench.command(b"START")
    bench.run(200, 200)
    bench.io.blocked = True  # the host stops reading
    bench.run(400, 200)
    bench.io.blocked = False
    bench.run(200, 200)
    lost = bench.fw.ring.lost_total
    counters, frames, received = bench.stop_and_decode(3, 2, 200)
    assert lost > 0 and counters.samples_lost == lost
    assert counters.crc_failures == 0 and counters.bytes_discarded == 0
    assert received + lost == assert_flags_follow_the_gaps(frames)


def test_a_read_the_dma_overtook_is_dropped_not_sent(firmware_main):
    """Between reading the count and averaging, the DMA laps the ring (the board was held up
    inside the step): those samples may mix two laps of the ring, so they are a flagged gap."""
    clock = standins.FakeClock()

    class HeldUp(standins.FakeAdcDma):
        hold_up = False
        calls = 0

        def written(self):
            self.calls += 1
            if self.hold_up and self.calls % 2 == 0:  # the check after the read
                self.clock.advance(150_000)  # 1500 conversions: more than the ring holds
            return super().written()

    source = HeldUp(clock, gyrolink.dma_transfers)
    bench = Bench(firmware_main, source=source, clock=clock)
    bench.command(b"CONF 200 2 1")
    bench.command(b"START")
    bench.run(100, 200)
    source.calls = 0  # the next call (the count before the read) is 1, the check after it 2
    source.hold_up = True
    bench.clock.advance(2000)
    bench.fw.step()  # reads 10 slots; the DMA overtakes them meanwhile
    source.hold_up = False
    assert source.calls == 2 and bench.fw.ring.lost_total == 10
    bench.run(100, 200)
    lost = bench.fw.ring.lost_total
    counters, frames, received = bench.stop_and_decode(2, 1, 200)  # every code checked
    assert counters.samples_lost == lost
    assert received + counters.samples_lost == assert_flags_follow_the_gaps(frames)


def test_a_stalled_rp2_host_costs_flagged_slots_counted_exactly_and_stop_is_answered(firmware_main):
    clock = standins.FakeClock()
    usb = standins.Rp2Usb(clock, host_bytes_per_ms=200)
    bench = Bench(firmware_main, io=usb, clock=clock)
    bench.command(b"CONF 2000 2 4")
    bench.command(b"START")
    bench.run(100, 2000)
    usb.reading = False  # each write blocks 500 ms: the DMA laps its ring meanwhile
    bench.run(600, 2000)
    assert usb.blocked_us >= 1_000_000
    usb.reading = True
    bench.run(300, 2000)
    lost = bench.fw.ring.lost_total
    usb.send(b"STOP\n")
    asked = clock.now
    for _ in range(10_000):
        bench.fw.step()
        if not bench.fw.streaming and not bench.fw.tx_len and bench.fw.answer is None:
            break
    assert clock.now - asked <= 100_000
    usb.flush_to_host()
    data = usb.take()
    assert data.startswith(b"OK\nOK\n") and data.endswith(b"OK\n")
    parser = FrameParser()
    tracker = SequenceTracker(parser.counters)
    frames = parser.feed(data[6:-3], final=True)
    for frame in frames:
        tracker.place(frame)
    assert lost > 0 and parser.counters.samples_lost == lost
    assert parser.counters.crc_failures == 0


def test_commands_are_answered_while_the_dma_streams(firmware_main):
    bench = Bench(firmware_main)
    bench.command(b"CONF 500 1 1")
    bench.command(b"START")
    bench.run(50, 500)
    bench.command(b"*IDN?")
    bench.run(50, 500)
    data = bench.io.take()
    assert b"ERR streaming: only STOP is accepted (got '*IDN?')\n" in data


# --- CONF on the DMA path, and choosing the path ----------------------------------------------------
@pytest.mark.parametrize("channels", [1, 2, 3])
@pytest.mark.parametrize("oversample", [1, 4, 64])
def test_conf_accepts_the_dma_paths_shorter_periods_from_its_minimum(channels, oversample):
    handler = gyrolink.CommandHandler("X", dma=True)
    low = gyrolink.min_period_us(channels, oversample, True)
    assert low < gyrolink.min_period_us(channels, oversample)
    assert gyrolink.dma_plan(low, channels * oversample) is not None  # the ADC can do it
    assert handler.handle(b"CONF %d %d %d" % (low, channels, oversample)) == "OK"
    answer = handler.handle(b"CONF %d %d %d" % (low - 1, channels, oversample))
    each, overhead = gyrolink.conversion_budget_us(True)
    assert answer == (
        f"ERR sample_period_us {low - 1} is too short for {channels} x {oversample} ADC conversions "
        f"({each} us each + {overhead} us per sample): allowed {low}..60000000 us for "
        f"{channels} channel(s) x {oversample} oversample"
    )


class FakeMem32:
    """machine.mem32 as the AdcDma programs it: a log of register writes; reads of READY and
    EMPTY say the ADC is idle and its FIFO empty, and CHAN_ABORT reads back as done."""

    def __init__(self) -> None:
        self.writes: list[tuple[int, int]] = []
        self.values: dict[int, int] = {}

    def __getitem__(self, address: int) -> int:
        if address == 0x4004C000:
            return 0x100  # READY
        if address == 0x4004C008:
            return 0x100  # EMPTY
        return 0

    def __setitem__(self, address: int, value: int) -> None:
        self.writes.append((address, value))
        self.values[address] = value


def fake_rp2(fail: bool = False) -> types.ModuleType:
    rp2 = types.ModuleType("rp2")
    rp2.channels = []

    class DMA:
        def __init__(self) -> None:
            if fail:
                raise OSError("no free DMA channel")
            self.channel = len(rp2.channels)
            self.registers = memoryview(bytearray(64)).cast("I")
            self.configs: list[dict] = []
            rp2.channels.append(self)

        def config(self, **kwargs) -> None:
            self.configs.append(kwargs)

        @staticmethod
        def pack_ctrl(**kwargs):
            return kwargs  # kept readable: the test compares the fields

    rp2.DMA = DMA
    return rp2


def board_modules(monkeypatch, rp2):
    machine = types.ModuleType("machine")

    class Pin:
        OUT = 1

        def __init__(self, ident, mode=-1) -> None:
            self.ident = ident

        def value(self, level) -> None:
            pass

    class ADC:
        def __init__(self, pin) -> None:
            pass

        def read_u16(self) -> int:
            return 0

    machine.Pin, machine.ADC = Pin, ADC
    machine.unique_id = lambda: b"\x01\x02"
    machine.mem32 = FakeMem32()
    uctypes = types.ModuleType("uctypes")
    uctypes.addressof = lambda buf: 0x20001234
    monkeypatch.setitem(sys.modules, "machine", machine)
    monkeypatch.setitem(sys.modules, "uctypes", uctypes)
    if rp2 is not None:
        monkeypatch.setitem(sys.modules, "rp2", rp2)
    else:
        monkeypatch.delitem(sys.modules, "rp2", raising=False)
    monkeypatch.setitem(sys.modules, "gyrolink", gyrolink)
    return machine


def test_with_rp2_dma_the_board_programs_the_adc_and_two_chained_channels(monkeypatch):
    rp2 = fake_rp2()
    machine = board_modules(monkeypatch, rp2)
    main = load("main")
    main.CHIP = "Raspberry Pi Pico with RP2040"
    fw = main.make_firmware(io=standins.FakeIO(), clock=standins.FakeClock(), collect=lambda: None)
    assert isinstance(fw.source, main.AdcDma) and fw.handler.dma
    a, b = rp2.channels
    ring = fw.source.ring
    assert len(ring) == 16384 and fw.source.ring_len == 8192
    assert ring.obj is fw.source.raw  # an aligned window of a buffer twice its size
    offset = (-0x20001234) & 16383
    assert ring.tobytes() == bytes(fw.source.raw[offset : offset + 16384])
    # B reloads A's count through A's AL1_TRANS_COUNT_TRIG (word 7) when A runs out
    (b_config,) = b.configs
    assert b_config["count"] == 1 and list(b_config["read"]) == [0xC0000000]
    assert b_config["ctrl"] == {"size": 2, "inc_read": False, "inc_write": False}
    assert b_config["write"].tolist() == a.registers[7:8].tolist()
    assert fw.source.ctrl == {
        "size": 1,
        "inc_read": False,
        "inc_write": True,
        "ring_size": 14,
        "ring_sel": True,
        "treq_sel": 36,
        "chain_to": b.channel,
        "high_pri": True,
    }
    fw.io.send(b"CONF 2000 3 4\nSTART\n")
    for _ in range(100):
        fw.step()
    mem = machine.mem32.values
    (a_config,) = a.configs
    assert a_config["read"] == 0x4004C00C and a_config["write"] is ring and a_config["trigger"]
    assert a_config["count"] == 0xC0000000
    assert mem[0x4004C010] == 2000 * 12288 // 12 - 256  # DIV: 8000 cycles a conversion
    assert mem[0x4004C008] == 1 | 8 | (1 << 24) | 0xC00  # FIFO, DREQ at 1, flags cleared
    assert mem[0x4004C000] == 1 | 8 | (0b111 << 16)  # EN, START_MANY, round robin ADC0..2
    fw.io.send(b"STOP\n")
    for _ in range(100):
        fw.step()
    assert mem[0x4004C000] == 1 and mem[0x4004C010] == 0  # one-shot again, for read_u16
    assert mem[0x50000444] == (1 << a.channel) | (1 << b.channel)  # both channels aborted
    assert a.ctrl == {**fw.source.ctrl, "chain_to": a.channel}  # unchained first: B stays still


@pytest.mark.parametrize(
    ("rp2", "chip"),
    [
        (None, "Raspberry Pi Pico with RP2040"),  # a MicroPython before 1.22
        ("no channel", "Raspberry Pi Pico with RP2040"),  # both DMA channels taken
        ("ok", "Raspberry Pi Pico 2 with RP2350"),  # rp2.DMA, but not the RP2040's registers
    ],
)
def test_without_rp2_dma_on_an_rp2040_the_firmware_takes_the_fallback_path(monkeypatch, rp2, chip):
    board_modules(monkeypatch, {None: None, "no channel": fake_rp2(fail=True), "ok": fake_rp2()}[rp2])
    main = load("main")
    main.CHIP = chip
    fw = main.make_firmware(io=standins.FakeIO(), clock=standins.FakeClock(), collect=lambda: None)
    assert fw.source is None and not fw.handler.dma
