# Gyrosoft reference firmware for a Raspberry Pi Pico (RP2040, MicroPython v1.22+).
#
# The hardware glue around gyrolink.py: the ADC on GP26/GP27/GP28, the sampling schedule,
# and the USB serial link (the board's USB CDC port, i.e. sys.stdin/sys.stdout).
# Copy this file and gyrolink.py to the board; MicroPython runs main.py at power-up.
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
# sampling alone would fill the loop.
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

import gyrolink

try:
    import machine
except ImportError:  # CPython without a stand-in: only Firmware itself is usable
    machine = None

try:
    import select
except ImportError:
    select = None

ADC_PINS = (26, 27, 28)  # ADC0, ADC1, ADC2
CRC_CHUNK = 16  # CRC bytes computed per step
WRITE_CHUNK = 64  # bytes written per step: one full-speed USB packet
READ_CHUNK = 8  # command bytes read per step
COMMAND_POLL_US = 2000  # while streaming, command bytes are read at least this often
IDLE_WAIT_MS = 10  # not streaming and nothing to do: wait this long for a command byte


def serial_number(uid):
    """The board's unique id (machine.unique_id(), 8 bytes on the RP2040) as hex."""
    return "".join("%02X" % byte for byte in uid)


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
    """

    def __init__(self, adcs, io, clock, serial, ring=None, led=None, collect=gc.collect):
        self.adcs = adcs
        self.io = io
        self._ticks_us = clock.ticks_us
        self._ticks_diff = clock.ticks_diff
        self._ticks_add = clock.ticks_add
        self.handler = gyrolink.CommandHandler(serial)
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
            if ring.crc_step(CRC_CHUNK):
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
        self.collect()  # start with a clean heap; streaming itself allocates nothing
        if self.led is not None:
            self.led.value(1)
        self.due = self._ticks_us()
        self.poll_due = self._ticks_add(self.due, COMMAND_POLL_US)
        self.streaming = True

    def _stop(self):
        # The frame being written, if any, is finished before the OK (nothing is left half
        # sent); frames not yet sent are dropped (the host discards everything up to the OK).
        self.streaming = False
        self.ring.reset()
        self.tx_frame = False  # a frame being written is finished from memory, its slot gone
        self.crc_busy = False
        if self.led is not None:
            self.led.value(0)


def make_firmware(io=None, clock=None, ring=None, collect=gc.collect):
    """The firmware on the board's ADC pins (machine may be a stand-in, for tests)."""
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
    )


def main():
    make_firmware().run()


if __name__ == "__main__" and sys.platform == "rp2":
    main()
