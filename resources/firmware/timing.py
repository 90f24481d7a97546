# How fast this firmware can sample, measured: run it on the board with
#
#     mpremote connect /dev/ttyACM0 cp gyrolink.py main.py : + run timing.py
#
# It runs the firmware's own loop (main.Firmware) on the real ADC with a link that throws the
# frames away (the USB writes' own cost is not in these figures), on both sampling paths: the
# DMA path (when this MicroPython has rp2.DMA) and the fallback. For each it first checks the
# shortest periods CONF accepts (check(): ten trials each, the median and worst share of slots
# lost, STOP's answer time), then prints for each channel count and oversampling the fastest
# period at which the loop lost under 0.1 % of its sample slots and answered STOP within
# 100 ms (report()). About 30 minutes.
# Send the printed table to the Gyrosoft maintainers: it replaces the README's modelled figures.
#
# The project's benchmark (benchmarks/bench_firmware_model.py) runs the same code under
# MicroPython's Unix port with a clock slowed down to the board's speed (model(factor)).
#
# ruff: noqa: UP031 -- MicroPython code: "%" formatting on purpose

import gc
import sys
import time

import gyrolink
import main as firmware

LOSS_LIMIT_PPM = 1000  # 0.1 % of the slots
STOP_LIMIT_US = 100000  # STOP answered within 100 ms
TRIAL_US = 2000000  # each trial streams this long (board time)
CONFIGS = tuple((channels, oversample) for oversample in (1, 4, 16, 64) for channels in (1, 2, 3))


class NullLink:
    """The USB link for a timing run: writes are counted and dropped, commands injected."""

    def __init__(self):
        self.input = bytearray(16)
        self.pos = 0
        self.len = 0
        self.written = 0

    def push(self, data):
        self.input[: len(data)] = data
        self.pos = 0
        self.len = len(data)

    def readable(self, timeout_ms=0):
        return self.pos < self.len

    def read_byte(self):
        if self.pos < self.len:
            self.pos += 1
            return self.input[self.pos - 1]
        return -1

    def write(self, buf, off, n):
        self.written += n
        return n


class SlowedClock:
    """The board's ticks_us in the model: real microseconds times *factor*.

    ticks_diff and ticks_add are MicroPython's own (C, as on the board); ticks_us is Python
    here, so its own measured cost is taken off each reading (on the board it is a C call).
    The model's ticks never wrap: on the Unix port ticks_diff and ticks_add work modulo 2**62,
    not the board's 2**30, so a model clock wrapping at 2**30 (as it once did, every 18 minutes
    of board time, across the trials of one run) would jump back by 2**30 us in their eyes.
    A gap between two readings longer than *clamp_us* real microseconds is the host's OS
    pre-empting the model (trial() sets it above what one step costs): it counts as long as
    the gap before it, and is counted in ``clamped``.
    """

    def __init__(self, factor, clamp_us=10):
        self.factor = factor
        self.clamp = clamp_us
        self.ticks_diff = time.ticks_diff
        self.ticks_add = time.ticks_add
        self.now = 0
        self.clamped = 0
        self.own = 0
        self.rest = 0  # ns carried between readings
        self.previous = 0  # the last gap that was not clamped, in real us
        self.last = time.ticks_us()
        best = 1 << 30  # ns per call: the fastest of 20 batches, so that a pre-emption of
        for _ in range(20):  # the calibration does not inflate it (that would make the model fast)
            start = time.ticks_us()
            for _ in range(500):
                self.ticks_us()
            best = min(best, time.ticks_diff(time.ticks_us(), start) * 1000 // 500)
        self.own = best
        self.now = 0
        self.clamped = 0
        self.rest = 0

    def ticks_us(self):
        real = time.ticks_us()
        delta = time.ticks_diff(real, self.last)
        self.last = real
        if delta > self.clamp:  # pre-empted: take it that this step cost what the last one did
            self.clamped += 1
            delta = self.previous
        self.previous = delta
        rest = self.rest + delta * 1000 - self.own
        if rest < 0:
            self.rest = rest
            return self.now
        self.rest = rest % 1000
        self.now += (rest // 1000) * self.factor
        return self.now


class ModelDma:
    """The DMA path's hardware in the model: conversions every cycles/256 ADC cycles of board
    time, whatever the interpreter does meanwhile (main.AdcDma's interface). The ring's
    contents stay zero: what the model measures is the loop's time, not the codes. written()
    reads the model clock's last reading rather than taking a new one (on the board it is one
    register read in viper, cheaper than a Python clock reading here), so it sees the DMA's
    progress up to one step late: tens of us of board time, against the 3/4 of a ring (12 ms at
    the ADC's fastest) a slot may fall behind before it is lost.
    """

    def __init__(self, clock, ring_len=8192):
        self.clock = clock
        self.ring_len = ring_len
        self.ring = bytearray(2 * ring_len)
        self.cycles = 256
        self.t0 = 0

    def start(self, channels, cycles):
        self.cycles = cycles
        self.t0 = self.clock.now

    def written(self):
        elapsed = self.clock.now - self.t0  # the model's ticks never wrap (SlowedClock)
        return (elapsed * 12288 // self.cycles) & 0x3FFFFFFF

    def stop(self):
        pass


class ModelADC:
    """The ADC in the model: read_u16 is a C function taking no argument, as the board's bound
    C method is (gc.isenabled, whose True reads as code 0). The board's 2 us conversion is not
    in the model: gyrolink's CONVERSION_BUDGET_US adds it."""

    def __init__(self):
        self.read_u16 = gc.isenabled


def trial(clock, adcs, period, channels, oversample, duration_us=TRIAL_US, source=None):
    """Stream for *duration_us* at this setting: (slots, lost slots, STOP's answer time in us).

    *source*: the DMA path's hardware (main.AdcDma, or ModelDma), or None: the fallback."""
    link = NullLink()
    if hasattr(clock, "clamp"):  # the model: a step's legitimate cost grows with the conversions
        clock.clamp = 20 if source is not None else 10 + channels * oversample // 2
    fw = firmware.Firmware(adcs, link, clock, "TIMING", collect=gc.collect, source=source)
    handler = fw.handler
    handler.period_us, handler.channels, handler.oversample = period, channels, oversample
    link.push(b"START\n")
    start = clock.ticks_us()
    while clock.ticks_diff(clock.ticks_us(), start) < duration_us:
        for _ in range(32):  # the harness's own clock readings kept rare
            fw.step()
    ring = fw.ring
    slots = ring.next_lo + (ring.next_hi << 16)
    lost = ring.lost_total
    link.push(b"STOP\n")
    asked = clock.ticks_us()
    while fw.streaming or fw.answer is not None or fw.tx_len:
        fw.step()
    return slots, lost, clock.ticks_diff(clock.ticks_us(), asked)


def fastest(clock, adcs, channels, oversample, duration_us=TRIAL_US, source=None):
    """The shortest period losing under 0.1 % of slots with STOP answered within 100 ms.

    Steps of 25 % up to the first period that passes, then 3 % steps from the one below it.
    """

    def passes(period):
        slots, lost, stop_us = trial(clock, adcs, period, channels, oversample, duration_us, source)
        if lost * 1000000 < LOSS_LIMIT_PPM * slots and stop_us < STOP_LIMIT_US:
            return period, slots, lost, stop_us
        return None

    period = 50 + 5 * channels * oversample
    if source is not None:  # the ADC's own limit: 2 us a conversion
        period = 10 + 2 * channels * oversample
    below = period
    while period < 100000 and passes(period) is None:
        below = period
        period += period // 4 + 1
    period = below
    while period < 100000:
        found = passes(period)
        if found is not None:
            return found
        period += period * 3 // 100 + 1
    return None


def path_name(source):
    return "fallback" if source is None else "dma"


def report(clock, adcs, configs=CONFIGS, duration_us=TRIAL_US, source=None):
    print("path channels oversample fastest_us slots lost stop_ms")
    name = path_name(source)
    for channels, oversample in configs:
        found = fastest(clock, adcs, channels, oversample, duration_us, source)
        if found is None:
            print("%s %d %d none" % (name, channels, oversample))
        else:
            period, slots, lost, stop_us = found
            row = (name, channels, oversample, period, slots, lost, stop_us / 1000)
            print("%s %d %d %d %d %d %.1f" % row)


def check(clock, adcs, configs=CONFIGS, duration_us=2 * TRIAL_US, source=None, repeat=10, limits=None):
    """At the shortest period CONF accepts, for each setting, *repeat* trials: the median and the
    largest share of slots lost, and the longest time STOP took to be answered.

    *limits*: (us per sample, us per conversion) to try instead of CONF's (the benchmark's
    --limits, for choosing them)."""
    print("path channels oversample min_period_us slots lost_pct_median lost_pct_max stop_ms_max")
    name = path_name(source)
    for channels, oversample in configs:
        if limits is None:
            period = gyrolink.min_period_us(channels, oversample, source is not None)
        else:
            period = limits[0] + channels * oversample * limits[1]
        shares = []
        stop_max = 0
        for _ in range(repeat):
            slots, lost, stop_us = trial(clock, adcs, period, channels, oversample, duration_us, source)
            shares.append(lost * 100.0 / slots)
            stop_max = max(stop_max, stop_us)
        shares.sort()
        median = shares[len(shares) // 2]
        row = (name, channels, oversample, period, slots, median, shares[-1], stop_max / 1000)
        print("%s %d %d %d %d %.3f %.3f %.1f" % row)


def model(factor, configs=CONFIGS, duration_us=TRIAL_US, what=report, dma=False, **options):
    """The slowed-clock model (MicroPython's Unix port): *what* (report or check) on a clock
    *factor* times slower than this machine's, on the DMA path (ModelDma) or the fallback."""
    clock = SlowedClock(factor)
    source = ModelDma(clock) if dma else None
    what(clock, [ModelADC() for _ in range(3)], configs, duration_us, source, **options)
    print("clamped %d, ticks_us's own cost %d ns" % (clock.clamped, clock.own))


def board():
    import machine

    adcs = [machine.ADC(machine.Pin(pin)) for pin in firmware.ADC_PINS]
    print("Gyrosoft firmware %s, timing on %s" % (gyrolink.FW_VERSION, sys.platform))
    source = firmware.dma_source()
    if source is None:
        print("the fallback path only: no rp2.DMA in this MicroPython (1.22 and later have it), no free")
        print("DMA channel, or not an RP2040 (%s)" % firmware.CHIP)
    else:
        check(time, adcs, source=source)
        report(time, adcs, source=source)
    check(time, adcs)
    report(time, adcs)


if sys.platform == "rp2":
    board()
