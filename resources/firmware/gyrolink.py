# Gyrosoft reference firmware: the protocol side (docs/protocol.md of the project).
#
# Pure logic, no hardware: it runs unchanged under MicroPython (RP2040 port, v1.22+) and
# CPython, so that the project's tests can check it against the host's parser.
#
#   crc16_update / crc16   CRC-16/CCITT-FALSE, table-driven, compiled by MicroPython's viper
#                          emitter to machine code on the board (MicroPython has no crc_hqx)
#   dma_plan               the ADC's clock divider and round count for a sample period (DMA path)
#   dma_transfers          how many conversions the DMA has written (viper: reads its register)
#   mean_codes             conversions from the DMA ring averaged into a frame (viper)
#   encode_frame           one binary frame, version 1, little-endian (reference, tests)
#   FrameRing              the bounded sample buffer: frames filled in place, sequence
#                          numbers, loss accounting, header and CRC computed in steps
#   LineReader             bytes in, command lines out
#   CommandHandler         *IDN?, CONF, START, STOP -> the answer line, and the state
#
# Kept MicroPython-friendly: no typing, no dataclasses, "%" formatting, and nothing in the
# sampling path allocates (FrameRing's producer side and crc16_update); the u32 sequence
# number is kept as two u16 halves so that it never becomes a heap-allocated big integer
# (MicroPython's small integers stop at 2**30).
#
# ruff: noqa: UP031, B905 -- MicroPython code: "%" formatting on purpose, and its zip() has no strict=

import struct
from array import array

try:
    import micropython
    from micropython import const
except ImportError:  # CPython: the same code, interpreted

    def const(value):
        return value

    class micropython:  # stands in for the module of that name
        """The decorators MicroPython's compiler knows by name; here they change nothing."""

        @staticmethod
        def viper(function):
            return function

    def ptr8(buf):  # viper's casts to a raw pointer: plain indexing does the same here
        return buf

    ptr16 = ptr8

    def ptr32(buf):  # 32-bit words over any buffer (viper reads registers this way)
        return memoryview(buf).cast("B").cast("I")


VENDOR = "Gyrosoft"
MODEL = "Pico-ADC"
FW_VERSION = "1.1.0"

# --- the frame format (docs/protocol.md, "Binary frames", version 1) -----------------------
SYNC = b"\xa5\x5a"
VERSION = const(1)
BITS = const(12)  # the RP2040's ADC resolution
FLAG_DEVICE_OVERFLOW = const(0x01)
HEADER_BYTES = const(12)  # sync 2, version 1, bits 1, channels 1, flags 1, N 2, seq 4
CRC_BYTES = const(2)
FRAME_OVERHEAD = const(14)
MAX_FRAME_SAMPLES = const(1024)
FRAME_TARGET_US = const(10000)  # a frame covers about 10 ms of samples

# --- the limits CONF enforces (see README.md, "Limits") ------------------------------------
MAX_CHANNELS = const(3)  # ADC0..ADC2 on GP26..GP28 (ADC3 is the Pico's VSYS/3 divider)
MAX_OVERSAMPLE = const(64)
# The shortest period is SAMPLE_OVERHEAD_US + channels x oversample x CONVERSION_BUDGET_US,
# set so that in the slowed-clock model of the board (benchmarks/bench_firmware_model.py,
# docs/benchmarks.md) the worst of ten trials at that period lost at most 0.03 % of its sample
# slots (the goal is 0.1 %) and answered STOP within 100 ms. Two sampling paths, two limits:
# - the DMA path (rp2.DMA, MicroPython >= 1.22): the ADC's own divider times the conversions,
#   Python only averages, frames and writes them; at least 2 us per conversion (the ADC's 96
#   cycles at 48 MHz);
# - the fallback (no rp2.DMA): Python calls read_u16 at each sample's time slot.
# Modelled, not yet measured on a board: timing.py measures a real one.
CONVERSION_BUDGET_US = const(90)
SAMPLE_OVERHEAD_US = const(1600)  # per sample: schedule, frame buffer, CRC, USB writes
DMA_CONVERSION_BUDGET_US = const(4)
DMA_SAMPLE_OVERHEAD_US = const(100)
MAX_PERIOD_US = const(60000000)  # 60 s; well inside ticks_diff's +-2**29 us

# --- the DMA path: the RP2040's ADC free-running in round robin (datasheet section 4.9) ----
ADC_CYCLES_PER_US = const(48)  # clk_adc: 48 MHz from the USB PLL
ADC_MIN_CYCLES = const(96)  # one conversion
ADC_MAX_CYCLES = const(65536)  # the divider's 16-bit integer part + 1
DEFAULT_PERIOD_US = const(10000)
DEFAULT_CHANNELS = const(2)  # the AT-1104's acceleration and temperature outputs
DEFAULT_OVERSAMPLE = const(1)

MAX_LINE = const(64)  # longest command line accepted


def _make_table():
    table = array("H", [0] * 256)
    for byte in range(256):
        crc = byte << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) if crc & 0x8000 else (crc << 1)
            crc &= 0xFFFF
        table[byte] = crc
    return table


CRC_TABLE = _make_table()


@micropython.viper
def crc16_update(crc: int, buf, start: int, end: int) -> int:
    """CRC-16/CCITT-FALSE state *crc* advanced over buf[start:end] (no allocation).

    Viper, because interpreted this loop costs the board 7-15 us per byte (issue 12's review
    of the rp2 port), a frame's worth of it more than the sample period at the fast settings;
    compiled to Thumb code by viper it is a few instructions per byte. Four arguments at most
    (viper's limit on some architectures); the table is a module global.
    """
    table = ptr16(CRC_TABLE)
    data = ptr8(buf)
    i = start
    while i < end:
        crc = ((crc << 8) & 0xFFFF) ^ table[((crc >> 8) ^ data[i]) & 0xFF]
        i += 1
    return crc


def crc16(data):
    """CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, xorout 0) of *data*."""
    return crc16_update(0xFFFF, data, 0, len(data))


def frame_samples(period_us):
    """Samples per channel in one frame: about FRAME_TARGET_US of data, 1..1024."""
    n = (FRAME_TARGET_US + period_us // 2) // period_us
    if n < 1:
        return 1
    if n > MAX_FRAME_SAMPLES:
        return MAX_FRAME_SAMPLES
    return n


def frame_size(channels, n):
    return FRAME_OVERHEAD + 2 * channels * n


def conversion_budget_us(dma):
    """What CONF counts per ADC conversion and per sample: (us each, us per sample)."""
    if dma:
        return DMA_CONVERSION_BUDGET_US, DMA_SAMPLE_OVERHEAD_US
    return CONVERSION_BUDGET_US, SAMPLE_OVERHEAD_US


def min_period_us(channels, oversample, dma=False):
    """Shortest period CONF accepts for channels x oversample conversions per sample."""
    each, overhead = conversion_budget_us(dma)
    return overhead + channels * oversample * each


def dma_plan(period_us, conversions):
    """The ADC divider and the conversions per sample slot for the DMA path.

    The ADC converts every ``cycles / 256`` clk_adc cycles (its DIV register holds that minus
    256: 1 + INT + FRAC/256), round robin over the channels; a sample slot of *period_us* is
    ``stride`` conversions, of which the first *conversions* (channels x oversample) are the
    sample and the rest (when the divider cannot count a whole slot for one round) are never
    read. The round count is the one whose divider comes closest to the exact period (exact
    whenever 12288 x period / (conversions x rounds) is whole). Returns (cycles, stride,
    error): the divider in 1/256 cycles, conversions per slot, and the slot's error in 1/256
    cycles (the actual slot is period + error / 12288 us); None if the ADC cannot convert that
    fast (under 2 us a conversion).
    """
    total = ADC_CYCLES_PER_US * 256 * period_us
    most = conversions * ADC_MAX_CYCLES * 256
    rounds = (total + most - 1) // most
    best = None
    for k in range(rounds, rounds + 16):
        n = conversions * k
        cycles = (total + n // 2) // n
        if cycles < ADC_MIN_CYCLES * 256:
            break
        error = cycles * n - total
        if best is None or abs(error) < abs(best[2]):
            best = (cycles, n, error)
            if error == 0:
                break
    return best


@micropython.viper
def dma_transfers(regs) -> int:
    """Conversions the DMA channel has written since it started, modulo 2**30.

    *regs*: the channel's registers (rp2.DMA.registers). Its TRANS_COUNT (word 2) counts down
    from main.DMA_START_COUNT, a multiple of 2**30, and is reloaded with it each time it runs out, so
    the count of transfers modulo 2**30 is minus the register's value: a small integer, no
    allocation, and continuous across the reloads.
    """
    r = ptr32(regs)
    return (0 - int(r[2])) & 0x3FFFFFFF


@micropython.viper
def mean_codes(src, dst, params):
    """Samples from the DMA ring *src* (u16 codes, round robin) averaged into *dst* (bytes).

    params (array "i"): [ring position of the first conversion, ring length - 1 (a power of
    two minus one), offset in dst, samples, channels, oversample, conversions per slot]. The
    ring holds channel 0, 1, .., 0, 1, .. in conversion order, so channel c's oversample
    conversions of a sample are at c, c + channels, ..; their mean, rounded half up, is
    written as u16 little-endian, channel 0 first: what the fallback's read_u16 loop gives.
    Viper: a Python loop would cost the board tens of us per conversion.
    """
    s = ptr16(src)
    d = ptr8(dst)
    p = ptr32(params)
    pos = int(p[0])
    mask = int(p[1])
    off = int(p[2])
    samples = int(p[3])
    channels = int(p[4])
    oversample = int(p[5])
    stride = int(p[6])
    half = oversample >> 1
    for _ in range(samples):
        for c in range(channels):
            acc = 0
            i = pos + c
            for _ in range(oversample):
                acc += s[i & mask] & 0xFFF
                i += channels
            code = (acc + half) // oversample
            d[off] = code & 0xFF
            d[off + 1] = code >> 8
            off += 2
        pos = (pos + stride) & mask


def encode_frame(seq, rows, bits=BITS, flags=0):
    """One frame (bytes) for *rows*: a sequence of samples, each a sequence of C codes.

    The reference encoder (tests compare it with the host's encode_frame); the firmware's
    streaming path builds the same bytes in place in FrameRing.
    """
    n = len(rows)
    channels = len(rows[0])
    size = frame_size(channels, n)
    buf = bytearray(size)
    buf[0] = 0xA5
    buf[1] = 0x5A
    struct.pack_into("<BBBBHI", buf, 2, VERSION, bits, channels, flags, n, seq & 0xFFFFFFFF)
    pos = HEADER_BYTES
    for row in rows:
        for code in row:
            struct.pack_into("<H", buf, pos, code)
            pos += 2
    struct.pack_into("<H", buf, pos, crc16_update(0xFFFF, buf, 2, pos))
    return bytes(buf)


class FrameRing:
    """The bounded sample buffer: a ring of frame slots, filled in place.

    Producer (the sampler), once per sample slot of the schedule::

        off = ring.claim()      # where this sample's codes go; -1: buffer full, sample lost
        ...write 2*channels bytes (u16 little-endian codes) at ring.mem[off:]...
        ring.commit()
        ring.skip(k)            # k sample slots that were never taken (the schedule fell behind)

    Consumer (the sender)::

        if ring.ready:          # complete frames waiting
            ring.begin()        # header of the oldest one
            ring.crc_step(16)   # ...until it returns True: CRC done, frame at
                                # ring.mem[ring.tx_offset : ring.tx_offset + ring.tx_size]
            ring.release()      # once it has been written out

    Sequence numbers count sample slots since reset() (START), including lost ones, as u32.
    A lost sample skips its seq and marks the next frame with flags bit 0, so the host sees the
    exact gap. A loss from a full buffer always falls on a frame boundary; a skip() closes the
    frame being filled early (a frame may hold fewer than N samples).
    """

    def __init__(self, nbytes=49152, max_frames=100):
        self.mem = bytearray(nbytes)
        self.max_frames = max_frames
        self.seq_lo = array("H", [0] * max_frames)
        self.seq_hi = array("H", [0] * max_frames)
        self.count = array("H", [0] * max_frames)
        self.flags = bytearray(max_frames)
        self.setup(1, 1)

    def setup(self, channels, n):
        """Lay the buffer out for frames of *n* samples of *channels* codes; empties it."""
        self.channels = channels
        self.n = n
        self.sample_bytes = 2 * channels
        self.size = frame_size(channels, n)
        self.frames = min(self.max_frames, len(self.mem) // self.size)
        if self.frames < 2:
            raise ValueError("frame buffer too small for %d-byte frames" % self.size)
        self.reset()

    def reset(self):
        """Empty, seq back to 0 (START), frames in preparation dropped (STOP)."""
        self.head = 0  # slot of the oldest complete frame
        self.ready = 0  # complete frames, oldest at head (the one being sent included)
        self.open = False  # a frame is being filled, in slot self.wi
        self.wi = 0
        self.wpos = 0
        self.fill = 0
        self.next_lo = 0  # seq of the next sample slot, low and high u16 halves
        self.next_hi = 0
        self.lost = False  # samples lost since the last frame was opened
        self.lost_total = 0  # lost sample slots since reset (diagnostics), mod 2**30
        self.tx_offset = 0
        self.tx_size = 0
        self.crc = 0xFFFF
        self.crc_pos = 0
        self.crc_end = 0

    # --- producer -------------------------------------------------------------------------
    def claim(self):
        if not self.open:
            if self.ready >= self.frames:  # overflow: this sample slot is lost
                self._advance(1)
                self.lost = True
                self.lost_total = (self.lost_total + 1) & 0x3FFFFFFF
                return -1
            i = self.head + self.ready
            if i >= self.frames:
                i -= self.frames
            self.wi = i
            self.seq_lo[i] = self.next_lo
            self.seq_hi[i] = self.next_hi
            self.flags[i] = FLAG_DEVICE_OVERFLOW if self.lost else 0
            self.lost = False
            self.open = True
            self.fill = 0
            self.wpos = i * self.size + HEADER_BYTES
        return self.wpos

    def commit(self):
        self.wpos += self.sample_bytes
        self.fill += 1
        self._advance(1)
        if self.fill == self.n:
            self._close()

    def commit_many(self, k):
        """*k* samples written at once from claim()'s offset on (k <= n - fill: the DMA path)."""
        self.wpos += k * self.sample_bytes
        self.fill += k
        self._advance(k)
        if self.fill == self.n:
            self._close()

    def skip(self, k):
        """*k* sample slots were not taken: close the frame being filled, mark the loss."""
        if self.open:
            if self.fill:
                self._close()
            else:
                self.open = False
        self._advance(k)
        self.lost = True
        self.lost_total = (self.lost_total + k) & 0x3FFFFFFF

    def _close(self):
        self.count[self.wi] = self.fill
        self.ready += 1
        self.open = False

    def _advance(self, k):
        lo = self.next_lo + k
        if lo > 0xFFFF:
            self.next_hi = (self.next_hi + (lo >> 16)) & 0xFFFF
            lo &= 0xFFFF
        self.next_lo = lo

    # --- consumer -------------------------------------------------------------------------
    def begin(self):
        """Write the header of the oldest complete frame and start its CRC."""
        i = self.head
        off = i * self.size
        n = self.count[i]
        mem = self.mem
        mem[off] = 0xA5
        mem[off + 1] = 0x5A
        struct.pack_into(
            "<BBBBHHH",
            mem,
            off + 2,
            VERSION,
            BITS,
            self.channels,
            self.flags[i],
            n,
            self.seq_lo[i],
            self.seq_hi[i],
        )
        self.tx_offset = off
        self.crc_end = off + HEADER_BYTES + n * self.sample_bytes
        self.tx_size = self.crc_end + CRC_BYTES - off
        self.crc = 0xFFFF
        self.crc_pos = off + 2

    def crc_step(self, budget):
        """Advance the CRC by up to *budget* bytes; True once the frame is complete."""
        end = self.crc_pos + budget
        if end > self.crc_end:
            end = self.crc_end
        self.crc = crc16_update(self.crc, self.mem, self.crc_pos, end)
        self.crc_pos = end
        if end < self.crc_end:
            return False
        crc = self.crc
        self.mem[end] = crc & 0xFF
        self.mem[end + 1] = crc >> 8
        return True

    def release(self):
        """The oldest complete frame has been written out: free its slot."""
        self.head += 1
        if self.head >= self.frames:
            self.head = 0
        self.ready -= 1


class LineReader:
    """Command bytes in, one line at a time out (without the "\\n"; a "\\r" before it dropped)."""

    TOO_LONG = b"\x00too long"  # returned instead of a line longer than MAX_LINE

    def __init__(self, limit=MAX_LINE):
        self.buf = bytearray(limit)
        self.n = 0
        self.overlong = False

    def push(self, byte):
        """Feed one byte; a complete line (bytes) when it ends one, else None."""
        if byte == 10:
            if self.overlong:
                line = self.TOO_LONG
            else:
                n = self.n
                if n and self.buf[n - 1] == 13:
                    n -= 1
                line = bytes(self.buf[:n])
            self.n = 0
            self.overlong = False
            return line
        if self.n < len(self.buf):
            self.buf[self.n] = byte
            self.n += 1
        else:
            self.overlong = True
        return None


COMMANDS = "*IDN?, CONF <sample_period_us> <channels> <oversample>, START, STOP"


def _positive_int(text):
    """The value of a string of decimal digits, or None."""
    if not text or not text.isdigit():
        return None
    return int(text)


def check_conf(period, channels, oversample, dma=False):
    """None if CONF period/channels/oversample (ints) can be used, else the error message.

    *dma*: the board samples through the DMA path (its limits are lower).
    """
    if not 1 <= channels <= MAX_CHANNELS:
        return "channels must be 1..%d (ADC0..ADC%d on GP26..GP%d), got %d" % (
            MAX_CHANNELS,
            MAX_CHANNELS - 1,
            25 + MAX_CHANNELS,
            channels,
        )
    if not 1 <= oversample <= MAX_OVERSAMPLE:
        return "oversample must be 1..%d conversions averaged per sample, got %d" % (
            MAX_OVERSAMPLE,
            oversample,
        )
    low = min_period_us(channels, oversample, dma)
    each, overhead = conversion_budget_us(dma)
    allowed = "allowed %d..%d us for %d channel(s) x %d oversample" % (
        low,
        MAX_PERIOD_US,
        channels,
        oversample,
    )
    if period > MAX_PERIOD_US:
        return "sample_period_us %d is too long: %s" % (period, allowed)
    if period < low:
        text = "sample_period_us %d is too short for %d x %d ADC conversions"
        text += " (%d us each + %d us per sample): %s"
        return text % (
            period,
            channels,
            oversample,
            each,
            overhead,
            allowed,
        )
    return None


class CommandHandler:
    """The command side of the protocol: one line in, one answer line out (no "\\n").

    State: the configuration (CONF) and whether the device streams (START .. STOP).
    While streaming, only STOP is accepted; the caller stops the frames before sending its OK.
    *dma*: the board samples through the DMA path, so CONF allows its shorter periods.
    """

    def __init__(self, serial, vendor=VENDOR, model=MODEL, version=FW_VERSION, dma=False):
        self.dma = dma
        self.idn = "OK %s,%s,%s,%s" % (vendor, model, serial, version)
        self.period_us = DEFAULT_PERIOD_US
        self.channels = DEFAULT_CHANNELS
        self.oversample = DEFAULT_OVERSAMPLE
        self.streaming = False

    def handle(self, line):
        """The answer to one command line (bytes), or None for an empty line (ignored)."""
        if line is LineReader.TOO_LONG:
            return "ERR line too long (at most %d characters)" % MAX_LINE
        for byte in line:
            if byte < 32 or byte > 126:
                return "ERR command must be printable ASCII (byte 0x%02X)" % byte
        words = line.decode().split()
        if not words:
            return None
        name = words[0]
        if self.streaming:
            if name == "STOP" and len(words) == 1:
                self.streaming = False
                return "OK"
            return "ERR streaming: only STOP is accepted (got '%s')" % name[:16]
        if name == "*IDN?" and len(words) == 1:
            return self.idn
        if name == "START" and len(words) == 1:
            self.streaming = True
            return "OK"
        if name == "STOP" and len(words) == 1:
            return "OK"  # not streaming: nothing to stop
        if name in ("*IDN?", "START", "STOP"):
            return "ERR %s takes no arguments" % name
        if name == "CONF":
            return self._conf(words[1:])
        return "ERR unknown command '%s' (commands: %s)" % (name[:16], COMMANDS)

    def _conf(self, args):
        usage = "CONF <sample_period_us> <channels> <oversample>"
        if len(args) != 3:
            return "ERR CONF takes 3 whole numbers: %s (got %d)" % (usage, len(args))
        names = ("sample_period_us", "channels", "oversample")
        values = []
        for name, text in zip(names, args):
            value = _positive_int(text)
            if value is None:
                return "ERR %s must be a whole number, digits only (got '%s'): %s" % (
                    name,
                    text[:16],
                    usage,
                )
            values.append(value)
        problem = check_conf(values[0], values[1], values[2], self.dma)
        if problem:
            return "ERR " + problem
        self.period_us, self.channels, self.oversample = values
        return "OK"
