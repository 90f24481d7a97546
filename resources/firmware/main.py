# Gyrosoft reference firmware for a Raspberry Pi Pico (RP2040, MicroPython v1.22+).
#
# The hardware glue around gyrolink.py: the ADC on GP26/GP27/GP28, the sampling schedule,
# and the USB serial link (the board's USB CDC port, i.e. sys.stdin/sys.stdout).
# Copy this file and gyrolink.py to the board; MicroPython runs main.py at power-up.
#
# Two sampling paths, chosen at power-up:
# - DMA (rp2.DMA exists: MicroPython >= 1.22 on the RP2040): the ADC free-runs in round robin
#   over the channels, its clock divider setting the time of every conversion, and a DMA
#   channel drains its FIFO into a ring in RAM (AdcDma). The loop below only averages the
#   conversions into frames (viper), computes the CRC and writes; if it falls so far behind
#   that the DMA is about to overwrite conversions not yet read, those sample slots are
#   skipped and flagged, counted exactly from the DMA's own transfer count.
# - Fallback (no rp2.DMA): the loop itself calls read_u16 at each sample's time slot (1.).
#
# One cooperative loop, Firmware.step(), does everything in small pieces:
#   1. a sample, when the schedule says one is due (ticks_us, no drift: due += period);
#      if the loop fell a whole period or more behind, the missed sample slots are skipped
#      and reported as lost (seq gap + flags bit 0), never taken late and mislabelled, and
#      one piece of the work below follows in the same step, so that it still gets done;
#   2. the next <= 64 bytes of the line or frame being written;
#   3. a pending answer line;
#   4. command bytes, read without blocking (select.poll);
#   5. the next 16 bytes of the CRC of the oldest complete frame (viper code).
# So sampling waits at most one small piece of other work. Command bytes are also read before
# a due sample once every COMMAND_POLL_US, so that STOP is answered in bounded time even when
# sampling alone would fill the loop. On the DMA path 1. is: the samples the DMA has completed,
# averaged into the frame being filled (at most DRAIN_CONVERSIONS a step), followed by one
# piece of 2.-5. in the same step, and the CRC goes 256 bytes a step.
#
# Why not machine.Timer: on the rp2 port its callback is a scheduled (soft) callback, run
# by the same interpreter loop, so it is no more punctual; and a callback that cannot be
# scheduled is dropped without a trace, while this schedule knows exactly what it missed.
#
# Everything the hardware gives (ADC objects, clock, I/O) is passed in, so that the tests
# run this file under CPython with a stand-in `machine` module and a clock they drive.
#
# ruff: noqa: UP031 -- MicroPython code: "%" formatting on purpose

import gc
import sys
import time
from array import array

import gyrolink

try:
    import machine
except ImportError:  # CPython without a stand-in: only Firmware itself is usable
    machine = None

try:
    import select
except ImportError:
    select = None

try:
    import uctypes  # the DMA ring's address, for its alignment
except ImportError:
    uctypes = None

ADC_PINS = (26, 27, 28)  # ADC0, ADC1, ADC2
CRC_CHUNK = 16  # CRC bytes computed per step
CRC_CHUNK_DMA = 256  # on the DMA path: no sample slot waits for it
DRAIN_CONVERSIONS = 2048  # DMA path: conversions averaged into frames per step, at most
TICKS_MASK = 0x3FFFFFFF  # conversion counts are kept modulo 2**30, as ticks are
TICKS_HALF = 0x20000000
WRITE_CHUNK = 64  # bytes written per step: one full-speed USB packet
READ_CHUNK = 8  # command bytes read per step
COMMAND_POLL_US = 2000  # while streaming, command bytes are read at least this often
IDLE_WAIT_MS = 10  # not streaming and nothing to do: wait this long for a command byte


def serial_number(uid):
    """The board's unique id (machine.unique_id(), 8 bytes on the RP2040) as hex."""
    return "".join("%02X" % byte for byte in uid)


# --- the DMA path on the board: RP2040 datasheet section 4.9 (ADC), 2.5 (DMA) --------------
ADC_BASE = 0x4004C000
ADC_CS = ADC_BASE  # EN 0, START_MANY 3, READY 8, AINSEL 14:12, RROBIN 20:16
ADC_FCS = ADC_BASE + 0x08  # EN 0, DREQ_EN 3, EMPTY 8, UNDER 10, OVER 11 (write 1 clears), THRESH 27:24
ADC_FIFO = ADC_BASE + 0x0C
ADC_DIV = ADC_BASE + 0x10  # conversion every 1 + INT + FRAC/256 cycles: INT 23:8, FRAC 7:0
DMA_CHAN_ABORT = 0x50000444
DREQ_ADC = 36  # the ADC's transfer request (RP2040; RP2350's is 48)
DMA_START_COUNT = 0xC0000000  # 3 * 2**30: modulo 2**30 the transfer count stays continuous
DMA_RING_BYTES = 16384  # 8192 conversions: 16 ms at the ADC's fastest, more at any CONF rate
DMA_RING_BITS = 14
AL1_TRANS_COUNT_TRIG = 7  # register word that reloads the count and restarts the channel


class AdcDma:
    """The RP2040's ADC free-running in round robin, its FIFO drained by DMA into a ring.

    Channel A moves each conversion (16 bits) from the ADC's FIFO into a ring of
    DMA_RING_BYTES, the write address wrapping (the ring is aligned to its size); when its
    count runs out (3 * 2**30 transfers: 1.8 hours at 2 us a conversion) it chains to
    channel B, which writes DMA_START_COUNT into A's count-and-trigger register, so A carries
    on where it was: no CPU, no gap. Conversion j since start() is at ring[j % ring_len].
    The interface Firmware uses (the tests' FakeAdcDma has the same): ring, ring_len,
    start(channels, cycles), written(), stop().
    """

    def __init__(self, rp2, machine_module):
        self.mem32 = machine_module.mem32
        raw = bytearray(2 * DMA_RING_BYTES)  # an aligned window of half of it is the ring
        offset = (-uctypes.addressof(raw)) & (DMA_RING_BYTES - 1)
        self.raw = raw
        self.ring = memoryview(raw)[offset : offset + DMA_RING_BYTES]
        self.ring_len = DMA_RING_BYTES // 2
        self.a = rp2.DMA()
        self.b = rp2.DMA()
        self.regs = self.a.registers
        self.reload = array("I", [DMA_START_COUNT])
        self.b.config(
            read=self.reload,
            write=self.a.registers[AL1_TRANS_COUNT_TRIG : AL1_TRANS_COUNT_TRIG + 1],
            count=1,
            ctrl=self.b.pack_ctrl(size=2, inc_read=False, inc_write=False),
        )
        def ring_ctrl(chain_to):
            return self.a.pack_ctrl(
                size=1,
                inc_read=False,
                inc_write=True,
                ring_size=DMA_RING_BITS,
                ring_sel=True,
                treq_sel=DREQ_ADC,
                chain_to=chain_to,
                high_pri=True,
            )

        self.ctrl = ring_ctrl(self.b.channel)
        # The same, chained to nothing: set before an abort, so that aborting A cannot set off
        # B, which would restart A (the RP2040's errata warn of an abort triggering the chain).
        self.unchained = ring_ctrl(self.a.channel)

    def _idle_adc(self):
        mem32 = self.mem32
        mem32[ADC_CS] = 1  # enabled, one-shot: what machine.ADC.read_u16 expects
        for _ in range(1000):
            if mem32[ADC_CS] & 0x100:  # READY: the conversion in progress has finished
                break
        mem32[ADC_FCS] = 0xC00  # FIFO off, sticky flags cleared
        for _ in range(8):
            if mem32[ADC_FCS] & 0x100:  # EMPTY
                break
            mem32[ADC_FIFO]

    def start(self, channels, cycles):
        """Conversions every cycles/256 ADC cycles, round robin over ADC0..channels-1."""
        self.stop()
        mem32 = self.mem32
        mem32[ADC_FCS] = 1 | 8 | (1 << 24) | 0xC00  # FIFO on, DREQ at 1 entry, flags cleared
        mem32[ADC_DIV] = cycles - 256
        self.a.config(read=ADC_FIFO, write=self.ring, count=DMA_START_COUNT, ctrl=self.ctrl, trigger=True)
        mask = (1 << channels) - 1
        mem32[ADC_CS] = 1 | 8 | (mask << 16)  # EN, START_MANY, RROBIN; AINSEL 0 comes first

    def written(self):
        return gyrolink.dma_transfers(self.regs)

    def stop(self):
        self._idle_adc()
        self.a.ctrl = self.unchained
        self.mem32[DMA_CHAN_ABORT] = (1 << self.a.channel) | (1 << self.b.channel)
        for _ in range(1000):
            if not self.mem32[DMA_CHAN_ABORT]:
                break
        self.mem32[ADC_DIV] = 0


class UsbIO:
    """The USB CDC port: raw bytes both ways, non-blocking reads via select.poll."""

    def __init__(self):
        self._in = sys.stdin.buffer
        self._out = sys.stdout.buffer
        self._poll = select.poll()
        self._poll.register(sys.stdin, select.POLLIN)
        self._byte = bytearray(1)
        self.readable(0)  # ipoll allocates its result tuple on first use: do that now

    def readable(self, timeout_ms=0):
        for _ in self._poll.ipoll(timeout_ms):  # ipoll: allocation-free
            return True
        return False

    def read_byte(self):
        if self._in.readinto(self._byte) == 1:
            return self._byte[0]
        return -1

    def write(self, buf, off, n):
        """Write buf[off:off + n] without slicing (MicroPython's write(buf, off, len))."""
        done = self._out.write(buf, off, n)
        return 0 if done is None else done


class Firmware:
    """The measuring channel: commands in, answers and binary frames out.

    adcs: objects with read_u16() (machine.ADC), one per channel, ADC0 first.
    io: readable(timeout_ms) -> bool, read_byte() -> int (-1: none), write(buf, off, n) -> int.
    clock: ticks_us(), ticks_diff(a, b), ticks_add(t, d) with MicroPython's semantics.
    serial: the serial number *IDN? reports. ring: a gyrolink.FrameRing (the sample buffer).
    led: an object with value(v), lit while streaming, or None. collect: gc.collect.
    source: an AdcDma (the DMA path) or None (the fallback: adcs read at each time slot).
    """

    def __init__(self, adcs, io, clock, serial, ring=None, led=None, collect=gc.collect, source=None):
        self.adcs = adcs
        self.source = source
        self.io = io
        self._ticks_us = clock.ticks_us
        self._ticks_diff = clock.ticks_diff
        self._ticks_add = clock.ticks_add
        self.handler = gyrolink.CommandHandler(serial, dma=source is not None)
        self.lines = gyrolink.LineReader()
        self.ring = ring if ring is not None else gyrolink.FrameRing()
        self.led = led
        self.collect = collect
        self.streaming = False
        self.reads = []
        self.period = gyrolink.DEFAULT_PERIOD_US
        self.oversample = 1
        self.due = 0
        self.poll_due = 0  # while streaming: when command bytes must be read next
        self.tx_buf = None  # what is being written: an answer line or ring.mem
        self.tx_pos = 0
        self.tx_len = 0
        self.tx_frame = False  # the write in progress is a frame (release its slot after)
        self.answer = None  # answer line waiting to be written
        self.crc_busy = False  # ring.begin() done, CRC of the oldest frame in progress
        self.crc_chunk = CRC_CHUNK_DMA if source is not None else CRC_CHUNK
        # The DMA path: conversions read so far (mod 2**30), conversions per sample slot, and
        # mean_codes' parameters, preallocated (the streaming path allocates nothing).
        self.consumed = 0
        self.stride = 1
        self.conversions = 1
        self.batch = 1
        self.params = array("i", [0] * 7)
        if led is not None:
            led.value(0)

    def run(self):
        step = self.step
        io = self.io
        while True:
            if not step() and not self.streaming:
                io.readable(IDLE_WAIT_MS)

    def step(self):
        """Do one small piece of work; False if there was nothing to do (or no progress)."""
        if self.streaming:
            now = self._ticks_us()
            if self.answer is None and self._ticks_diff(now, self.poll_due) >= 0:
                # Commands at least every COMMAND_POLL_US, even when samples come first
                # all the time: STOP is answered in bounded time whatever the load (one
                # answer waits at a time: the next line is read once it has gone out).
                self.poll_due = self._ticks_add(now, COMMAND_POLL_US)
                if self._commands():
                    return True
            if self.source is not None:
                drained = self._drain()  # then one piece of the other work, in this step
                if self._other_work():
                    return True
                return drained
            late = self._ticks_diff(now, self.due)
            if late >= 0:
                period = self.period
                behind = late >= period
                if behind:  # fell behind: skip the slots already past
                    missed = late // period
                    self.ring.skip(missed)
                    self.due = self._ticks_add(self.due, missed * period)
                self._sample()
                self.due = self._ticks_add(self.due, period)
                if not behind:
                    return True
                # Behind: a sample would be due at every step, so one piece of the other work
                # follows each one, or frames and answers would never go out (a livelock).
        return self._other_work()

    def _other_work(self):
        """One piece of the work besides sampling: write, answer, read commands, or CRC."""
        if self.tx_len:
            return self._push()
        if self.answer is not None:
            answer = self.answer
            self.answer = None
            self._send(answer, 0, len(answer), False)
            return True
        if self._commands():
            return True
        if self.streaming and self.ring.ready:
            ring = self.ring
            if not self.crc_busy:
                ring.begin()
                self.crc_busy = True
            if ring.crc_step(self.crc_chunk):
                self.crc_busy = False
                self._send(ring.mem, ring.tx_offset, ring.tx_size, True)
            return True
        return False

    def _sample(self):
        """One sample: oversample conversions per channel, averaged, into the ring."""
        ring = self.ring
        off = ring.claim()
        if off < 0:
            return  # buffer full: this sample is lost (ring counts it, flags the next frame)
        mem = ring.mem
        oversample = self.oversample
        if oversample == 1:
            for read in self.reads:
                code = read() >> 4  # read_u16 scales the 12-bit code to 16 bits
                mem[off] = code & 0xFF
                mem[off + 1] = code >> 8
                off += 2
        else:
            half = oversample >> 1
            for read in self.reads:
                acc = 0
                for _ in range(oversample):
                    acc += read() >> 4
                code = (acc + half) // oversample  # mean, rounded half up
                mem[off] = code & 0xFF
                mem[off + 1] = code >> 8
                off += 2
        ring.commit()

    def _drain(self):
        """DMA path: the sample slots the DMA has completed, averaged into the open frame.

        A slot whose conversions the DMA is about to overwrite (more than 3/4 of the ring
        behind) is skipped and flagged, as is a batch the DMA overtook while it was being read:
        no sample goes out that might mix two laps of the ring. True if anything was done.
        """
        source = self.source
        ring = self.ring
        stride = self.stride
        lag = ((source.written() - self.consumed + TICKS_HALF) & TICKS_MASK) - TICKS_HALF
        limit = source.ring_len - (source.ring_len >> 2)
        skipped = False
        if lag > limit:  # overrun: these slots' conversions are being overwritten
            k = (lag - limit + stride - 1) // stride
            ring.skip(k)
            self.consumed = (self.consumed + k * stride) & TICKS_MASK
            lag -= k * stride
            skipped = True
        if lag < self.conversions:
            return skipped
        avail = (lag - self.conversions) // stride + 1
        off = ring.claim()
        if off < 0:  # the frame buffer is full (the host is not reading): these slots are lost
            if avail > 1:
                ring.skip(avail - 1)  # claim() has counted the first
            self.consumed = (self.consumed + avail * stride) & TICKS_MASK
            return True
        m = ring.n - ring.fill
        if m > avail:
            m = avail
        if m > self.batch:
            m = self.batch
        params = self.params
        start = self.consumed
        params[0] = start & (source.ring_len - 1)
        params[2] = off
        params[3] = m
        gyrolink.mean_codes(source.ring, ring.mem, params)
        self.consumed = (start + m * stride) & TICKS_MASK
        if ((source.written() - start) & TICKS_MASK) > source.ring_len:
            ring.skip(m)  # the DMA overtook the read: these samples may mix two laps
        else:
            ring.commit_many(m)
        return True

    def _send(self, buf, off, n, frame):
        self.tx_buf = buf
        self.tx_pos = off
        self.tx_len = n
        self.tx_frame = frame

    def _push(self):
        n = self.tx_len
        if n > WRITE_CHUNK:
            n = WRITE_CHUNK
        done = self.io.write(self.tx_buf, self.tx_pos, n)
        if not done:
            return False
        self.tx_pos += done
        self.tx_len -= done
        if not self.tx_len:
            self.tx_buf = None
            if self.tx_frame:
                self.tx_frame = False
                self.ring.release()
        return True

    def _commands(self):
        """Read a few command bytes; handle a line once complete. True if any byte came."""
        io = self.io
        count = 0
        while count < READ_CHUNK and io.readable(0):
            byte = io.read_byte()
            if byte < 0:
                break
            count += 1
            line = self.lines.push(byte)
            if line is not None:
                self._handle(line)
                break
        return count > 0

    def _handle(self, line):
        handler = self.handler
        was_streaming = handler.streaming
        text = handler.handle(line)
        if text is None:
            return
        if handler.streaming and not was_streaming:
            self._start()
        elif was_streaming and not handler.streaming:
            self._stop()
        self.answer = (text + "\n").encode()

    def _start(self):
        handler = self.handler
        self.period = handler.period_us
        self.oversample = handler.oversample
        self.ring.setup(handler.channels, gyrolink.frame_samples(self.period))
        self.reads = [adc.read_u16 for adc in self.adcs[: handler.channels]]
        self.crc_busy = False
        source = self.source
        if source is not None:
            conversions = handler.channels * handler.oversample
            cycles, self.stride, _ = gyrolink.dma_plan(self.period, conversions)
            self.conversions = conversions
            self.batch = DRAIN_CONVERSIONS // conversions or 1
            params = self.params
            params[1] = source.ring_len - 1
            params[4] = handler.channels
            params[5] = handler.oversample
            params[6] = self.stride
            self.consumed = 0
        self.collect()  # start with a clean heap; streaming itself allocates nothing
        if self.led is not None:
            self.led.value(1)
        if source is not None:
            source.start(handler.channels, cycles)
        self.due = self._ticks_us()
        self.poll_due = self._ticks_add(self.due, COMMAND_POLL_US)
        self.streaming = True

    def _stop(self):
        # The frame being written, if any, is finished before the OK (nothing is left half
        # sent); frames not yet sent are dropped (the host discards everything up to the OK).
        self.streaming = False
        if self.source is not None:
            self.source.stop()
        self.ring.reset()
        self.tx_frame = False  # a frame being written is finished from memory, its slot gone
        self.crc_busy = False
        if self.led is not None:
            self.led.value(0)


# The board MicroPython runs on, e.g. "Raspberry Pi Pico with RP2040": the DMA path's register
# addresses and DREQ number are the RP2040's (an RP2350's differ), so only an RP2040 takes it.
CHIP = getattr(sys.implementation, "_machine", "")


def dma_source():
    """An AdcDma when this is an RP2040 whose MicroPython has rp2.DMA (1.22 and later) and two
    free DMA channels, else None: the fallback path."""
    if "RP2040" not in CHIP:
        return None
    try:
        import rp2

        rp2.DMA  # noqa: B018 -- the test for the class itself
    except (ImportError, AttributeError):
        return None
    try:
        return AdcDma(rp2, machine)
    except (OSError, ValueError, RuntimeError):  # no free DMA channel
        return None


def make_firmware(io=None, clock=None, ring=None, collect=gc.collect, source=None):
    """The firmware on the board's ADC pins (machine may be a stand-in, for tests); the DMA
    path when *source* is given or dma_source() finds rp2.DMA."""
    adcs = [machine.ADC(machine.Pin(pin)) for pin in ADC_PINS]
    try:
        led = machine.Pin("LED", machine.Pin.OUT)
    except (TypeError, ValueError):
        led = None
    return Firmware(
        adcs,
        io if io is not None else UsbIO(),
        clock if clock is not None else time,
        serial_number(machine.unique_id()),
        ring=ring,
        led=led,
        collect=collect,
        source=source if source is not None else dma_source(),
    )


def main():
    make_firmware().run()


if __name__ == "__main__" and sys.platform == "rp2":
    main()
