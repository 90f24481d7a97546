"""Stand-ins for the Pico around the firmware, in code both CPython and MicroPython run.

The same clock, ADC and USB link serve the CPython tests and the runs under MicroPython's Unix
port (tests/firmware_scenarios.py), so the two interpreters see exactly the same inputs. Every
method the firmware calls while it streams allocates nothing under MicroPython (small ints,
preallocated buffers, ``for ... in range`` which its compiler turns into a counter), so that the
streaming path can run under ``micropython.heap_lock()``.

Rp2Usb models the rp2 port's USB CDC transmit side as MicroPython (>= 1.24, TinyUSB) has it:
a 256-byte TX FIFO emptied by the host; with DTR set a write that does not fit blocks until the
host has made room or 500 ms have passed (the CDC TX timeout), then returns a short count; with
DTR clear the FIFO overwrites its oldest bytes and every write "succeeds", so data vanish
without the firmware knowing. The blocking is modelled by moving the shared clock on.

FakeAdcDma is the DMA path's hardware: the ADC converting every ``cycles / 256`` cycles of its
48 MHz clock, round robin, and the DMA writing each conversion into a ring and counting down
its transfer count register, all at the rate the clock gives, whatever the firmware does
meanwhile (it catches up each time the firmware looks at the count).
"""

from array import array

TICKS_PERIOD = 1 << 30  # MicroPython's ticks_us wraps here
TICKS_MASK = TICKS_PERIOD - 1
UNIQUE_ID = b"\xe6\x61\x41\x04\x03\x2b\x5c\x2d"
SERIAL = "E6614104032B5C2D"

CDC_TX_FIFO_BYTES = 256  # TinyUSB's CFG_TUD_CDC_TX_BUFSIZE as the rp2 port configures it
CDC_TX_TIMEOUT_US = 500000  # a write that cannot go on gives up after 500 ms


def _readings(count):
    """Scripted read_u16() values (any u16), the same in both interpreters."""
    table = array("H", [0] * count)
    x = 12345
    for i in range(count):
        x = (x * 1103515245 + 12345) & 0x7FFFFFFF
        table[i] = (x >> 8) & 0xFFFF
    return table


READINGS = _readings(997)


def adc_reading(t, channel, k):
    """The k-th conversion of *channel* at tick *t*: what the stand-in ADC's read_u16 gives."""
    return READINGS[(t + 31 * channel + 7 * k) % 997]


def dma_reading(j):
    """The 12-bit code of the j-th conversion since the DMA path's start (any channel)."""
    return READINGS[(13 * j) % 997] >> 4


def expected_dma_code(seq, channel, channels, oversample, stride):
    """What the DMA path must send for sample slot *seq*: the mean of its channel's conversions."""
    total = 0
    for k in range(oversample):
        total += dma_reading(seq * stride + k * channels + channel)
    return (total + oversample // 2) // oversample


def expected_code(t, channel, oversample):
    """What the firmware must send: the mean of the 12-bit codes (read_u16 >> 4), rounded."""
    total = 0
    for k in range(oversample):
        total += adc_reading(t, channel, k) >> 4
    return (total + oversample // 2) // oversample


class FakeClock:
    """time.ticks_us / ticks_diff / ticks_add with MicroPython's semantics, moved by the tests."""

    def __init__(self, start=TICKS_PERIOD - 3000):
        self.now = start

    def ticks_us(self):
        return self.now

    def ticks_add(self, ticks, delta):
        return (ticks + delta) & TICKS_MASK

    def ticks_diff(self, a, b):
        return ((a - b + TICKS_PERIOD // 2) & TICKS_MASK) - TICKS_PERIOD // 2

    def advance(self, us):
        self.now = (self.now + us) & TICKS_MASK


class FakeADC:
    """One channel of the RP2040's ADC: readings depend on the instant and the call count."""

    def __init__(self, clock, channel, calls):
        self.clock = clock
        self.channel = channel
        self.calls = calls  # shared by the channels: array("l") [instant, k0, k1, k2]

    def read_u16(self):
        calls = self.calls
        now = self.clock.now
        if calls[0] != now:
            calls[0] = now
            calls[1] = calls[2] = calls[3] = 0
        k = calls[1 + self.channel]
        calls[1 + self.channel] = k + 1
        return adc_reading(now, self.channel, k)


def make_adcs(clock):
    calls = array("l", [-1, 0, 0, 0])
    return [FakeADC(clock, channel, calls) for channel in range(3)]


class FakeLed:
    def __init__(self):
        self.level = 0

    def value(self, level):
        self.level = level


class FakeIO:
    """The USB link at its simplest: everything written is kept; commands queued by the test."""

    def __init__(self, capacity=1 << 18):
        self.input = bytearray(256)
        self.in_pos = 0
        self.in_len = 0
        self.output = bytearray(capacity)
        self.out_len = 0
        self.blocked = False  # the host does not read: writes make no progress
        self.max_write = 0  # accept at most this many bytes per write call (0: no limit)

    def send(self, data):
        """Queue command bytes (the test side; may allocate)."""
        rest = bytes(self.input[self.in_pos : self.in_len]) + data
        self.input[: len(rest)] = rest
        self.in_pos = 0
        self.in_len = len(rest)

    def readable(self, timeout_ms=0):
        return self.in_pos < self.in_len

    def read_byte(self):
        if self.in_pos < self.in_len:
            byte = self.input[self.in_pos]
            self.in_pos += 1
            return byte
        return -1

    def write(self, buf, off, n):
        if self.blocked:
            return 0
        if self.max_write and n > self.max_write:
            n = self.max_write
        out = self.output
        pos = self.out_len
        for i in range(n):
            out[pos + i] = buf[off + i]
        self.out_len = pos + n
        return n

    def take(self):
        data = bytes(self.output[: self.out_len])
        self.out_len = 0
        return data


class Rp2Usb(FakeIO):
    """The rp2 port's CDC TX path (see the module docstring); the host reads at *host_bytes_per_ms*.

    ``reading``: the host empties the FIFO; ``dtr``: the host has the port open with DTR set.
    Bytes the host has read are in ``output``; ``overwritten`` counts bytes the FIFO lost.
    """

    def __init__(self, clock, host_bytes_per_ms=1000, capacity=1 << 18):
        FakeIO.__init__(self, capacity)
        self.clock = clock
        self.rate = host_bytes_per_ms
        self.reading = True
        self.dtr = True
        self.fifo = bytearray(CDC_TX_FIFO_BYTES)
        self.head = 0  # oldest byte in the FIFO
        self.used = 0
        self.last = clock.now
        self.credit = 0  # host reading capacity not yet used, in bytes x 1000
        self.overwritten = 0
        self.blocked_us = 0  # time writes spent blocked

    def _drain(self):
        """What the host has read since the last look, at its rate (the FIFO's oldest bytes)."""
        now = self.clock.now
        elapsed = self.clock.ticks_diff(now, self.last)
        self.last = now
        if not (self.reading and self.dtr):
            self.credit = 0
            return
        self.credit += elapsed * self.rate
        n = self.credit // 1000
        if n > self.used:
            n = self.used
            self.credit = 0
        else:
            self.credit -= n * 1000
        out = self.output
        pos = self.out_len
        fifo = self.fifo
        head = self.head
        for i in range(n):
            out[pos + i] = fifo[head]
            head += 1
            if head == CDC_TX_FIFO_BYTES:
                head = 0
        self.head = head
        self.used -= n
        self.out_len = pos + n

    def _put(self, buf, off, n):
        fifo = self.fifo
        tail = self.head + self.used
        for i in range(n):
            if tail >= CDC_TX_FIFO_BYTES:
                tail -= CDC_TX_FIFO_BYTES
            fifo[tail] = buf[off + i]
            tail += 1
        self.used += n

    def write(self, buf, off, n):
        self._drain()
        free = CDC_TX_FIFO_BYTES - self.used
        if not self.dtr:  # not connected: the FIFO overwrites itself, the write "succeeds"
            if n > free:
                lose = n - free
                if lose > self.used:
                    lose = self.used
                self.head = (self.head + lose) % CDC_TX_FIFO_BYTES
                self.used -= lose
                self.overwritten += lose
                free = CDC_TX_FIFO_BYTES - self.used
            if n > free:  # even more than the FIFO holds: only its last bytes stay
                self.overwritten += n - free
                off += n - free
                self._put(buf, off, free)
            else:
                self._put(buf, off, n)
            return n
        if n <= free:
            self._put(buf, off, n)
            return n
        # Blocks until the rest fits or the timeout passes; the firmware's clock runs on.
        if self.reading:
            wait = ((n - free) * 1000 + self.rate - 1) // self.rate
            if wait > CDC_TX_TIMEOUT_US:
                wait = CDC_TX_TIMEOUT_US
        else:
            wait = CDC_TX_TIMEOUT_US
        self.clock.advance(wait)
        self.blocked_us += wait
        self._drain()
        free = CDC_TX_FIFO_BYTES - self.used
        if n > free:
            n = free
        self._put(buf, off, n)
        return n

    def flush_to_host(self):
        """The host reads whatever is left (test side)."""
        if self.dtr:
            self.reading = True
            self.clock.advance(CDC_TX_FIFO_BYTES * 1000 // self.rate + 1)
            self._drain()


class FakeAdcDma:
    """The ADC free-running into a DMA ring (main.AdcDma's interface), driven by the clock.

    ``regs`` stands for the DMA channel's registers: word 2, the transfer count, counts down
    from main.DMA_START_COUNT as the board's does, and *transfers* (gyrolink.dma_transfers,
    passed in so that this module needs no firmware on its path) reads it as on the board.
    ``done``: conversions since start(); conversion j is dma_reading(j), at ring[j % ring_len].
    """

    def __init__(self, clock, transfers, ring_len=1024):
        self.clock = clock
        self.transfers = transfers
        self.ring_len = ring_len
        self.ring = array("H", [0] * ring_len)
        self.regs = array("H", [0] * 32)  # 16 words
        self.running = False
        self.channels = 0
        self.cycles = 0
        self.done = 0
        self.acc = 0  # elapsed time not yet a whole conversion, in 1/256 ADC cycles
        self.last = 0
        self.starts = 0
        self._count()

    def start(self, channels, cycles):
        self.channels = channels
        self.cycles = cycles
        self.done = 0
        self.acc = 0
        self.last = self.clock.now
        self.running = True
        self.starts += 1
        self._count()

    def stop(self):
        self._run()
        self.running = False

    def written(self):
        self._run()
        return self.transfers(self.regs)

    def _run(self):
        """The conversions the hardware has made since the last look, written into the ring."""
        clock = self.clock
        elapsed = clock.ticks_diff(clock.now, self.last)
        self.last = clock.now
        if not self.running:
            return
        mask = self.ring_len - 1
        ring = self.ring
        while elapsed > 0:
            step = elapsed if elapsed < 10000 else 10000  # keeps the products small integers
            elapsed -= step
            self.acc += step * 12288  # 48 cycles per us, in 1/256 cycles
            n = self.acc // self.cycles
            self.acc -= n * self.cycles
            new = self.done + n
            first = self.done if n <= self.ring_len else new - self.ring_len
            for j in range(first, new):
                ring[j & mask] = dma_reading(j)
            self.done = new
        self._count()

    def _count(self):
        """TRANS_COUNT = DMA_START_COUNT - done (mod 2**32), as two u16 halves (no big ints)."""
        done = self.done
        low = done & 0xFFFF
        self.regs[4] = (0x10000 - low) & 0xFFFF
        self.regs[5] = (0xC000 - (done >> 16) - (1 if low else 0)) & 0xFFFF
