"""A measuring channel on a real pseudo-terminal pair or a TCP socket, with faults on demand.

On a pty (POSIX) the host opens a symlink (``tmp/ttyEMU``) that points at the pty's slave side,
through the operating system's serial driver path; the emulator speaks the protocol on the master
side. Where there is no pty (Windows; or ``transport="socket"``) the emulator listens on
127.0.0.1 and the host opens ``socket://127.0.0.1:N``, pyserial's network serial port, through the
same serial device. ``link`` is what the host opens, either way. Unplugging closes the board's end
(the host's reads then fail as for a pulled USB cable); plugging in again makes a new pty behind the
same link, or listens again on the same port.

Every sample it sends is remembered (``sent``), and every fault it injects is counted, so tests
can compare what the host recorded and counted with what really happened.
"""

from __future__ import annotations

import os
import select
import socket
import struct
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from gyrosoft.acquisition.protocol import encode_frame

try:
    import tty  # POSIX only (it needs termios)
except ImportError:
    tty = None

HAVE_PTY = tty is not None and hasattr(os, "openpty")
NEEDS_PTY = "needs a pseudo-terminal (termios/pty), which this system lacks"


class PtyLine:
    """The board's end of a pseudo-terminal pair; the host opens *link*, a symlink to the slave."""

    def __init__(self, link: Path) -> None:
        assert tty is not None, NEEDS_PTY
        self.master, self.slave = os.openpty()
        tty.setraw(self.slave)
        tty.setraw(self.master)
        self.link = link
        tmp = link.with_suffix(".new")
        tmp.unlink(missing_ok=True)
        tmp.symlink_to(os.ttyname(self.slave))
        os.replace(tmp, link)
        self.connected = True  # a pty's far end is always there

    def ready(self, timeout_s: float) -> bool:
        return bool(select.select([self.master], [], [], timeout_s)[0])

    def read(self) -> bytes:
        return os.read(self.master, 4096)

    def write(self, data: bytes) -> None:
        os.write(self.master, data)

    def close(self) -> None:
        self.link.unlink(missing_ok=True)
        for fd in (self.master, self.slave):
            os.close(fd)


class SocketLine:
    """The board's end of a TCP connection on 127.0.0.1: it listens on *port* (0: any free one)
    and takes one host at a time, which opens it as ``socket://127.0.0.1:N``. Until a host has
    connected nothing is sent (as a USB board sends nothing until its port is opened); a host
    closing its port leaves the board waiting for the next."""

    def __init__(self, port: int = 0) -> None:
        self.listener = socket.create_server(("127.0.0.1", port))
        self.port = self.listener.getsockname()[1]
        self.link = f"socket://127.0.0.1:{self.port}"
        self.conn: socket.socket | None = None

    @property
    def connected(self) -> bool:
        return self.conn is not None

    def ready(self, timeout_s: float) -> bool:
        if self.conn is None:
            if select.select([self.listener], [], [], timeout_s)[0]:
                self.conn, _ = self.listener.accept()
            return False
        return bool(select.select([self.conn], [], [], timeout_s)[0])

    def read(self) -> bytes:
        conn = self.conn  # unplugging (another thread) may take it away
        data = conn.recv(4096) if conn is not None else b""
        if not data and conn is not None:  # the host closed its port
            conn.close()
            self.conn = None
        return data

    def write(self, data: bytes) -> None:
        conn = self.conn
        if conn is None:
            raise OSError("no host has the port open")
        conn.sendall(data)

    def close(self) -> None:
        conn, self.conn = self.conn, None  # the board's thread may be dropping it too
        if conn is not None:
            # Reset, not a polite close: as abrupt as a pulled cable, and it leaves no TIME_WAIT
            # that would keep plug_in from listening on the same port again (on any system).
            linger = struct.pack("HH" if os.name == "nt" else "ii", 1, 0)  # struct linger: on, 0 s
            conn.setsockopt(socket.SOL_SOCKET, socket.SO_LINGER, linger)
            conn.close()
        self.listener.close()


def ramp_codes(first: int, n: int, channels: int) -> np.ndarray:
    """Codes that encode their own sample index, per channel offset, so misplacement shows."""
    index = first + np.arange(n)[:, None]
    return ((index * 7 + 100 * np.arange(channels)) % 4096).astype(np.uint16)


@dataclass
class Faults:
    """Faults to apply to upcoming frames (each is used once)."""

    skip: list[int] = field(default_factory=list)  # skip this many samples before a frame (a gap)
    restart: int = 0  # start counting seq from 0 again
    corrupt: int = 0  # flip a payload byte in a frame (CRC failure: its samples are lost)
    garbage: list[bytes] = field(default_factory=list)  # raw bytes between frames
    truncate: int = 0  # send only the first half of a frame


class EmulatedDevice:
    def __init__(
        self,
        folder: Path,
        channels: int = 2,
        frame_samples: int = 20,
        rate_hz: float = 2000.0,
        commands: bool = True,
        fmt: str = "binary",
        ascii_values: str = "codes",
        conf_error: str | None = None,
        streaming_from_open: bool = False,
        transport: str | None = None,
    ) -> None:
        self.folder = folder
        self.transport = transport or ("pty" if HAVE_PTY else "socket")
        self._port_number = 0  # the socket's, kept across unplugging
        self.channels = channels
        self.n = frame_samples
        self.rate = rate_hz
        self.commands = commands
        self.fmt = fmt  # "binary" frames, "ascii" lines, or "noise": random bytes
        self._noise = np.random.default_rng(5)
        self.ascii_values = ascii_values
        self.conf_error = conf_error
        self.faults = Faults()
        self.received: list[str] = []  # command lines, in order
        self.sent: list[tuple[int, np.ndarray]] = []  # (seq, codes) of every intact frame or line
        self.lost_by_fault = 0  # samples that never reached the host intact
        self.garbage_bytes = 0
        self.bad_lines = 0
        self.streaming = streaming_from_open
        self._seq = 0
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._line: PtyLine | SocketLine | None = None
        self._plug()
        self.link: Path | str = self._line.link
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    # --- plugging ---------------------------------------------------------------------------
    def _plug(self) -> None:
        if self.transport == "pty":
            self._line = PtyLine(self.folder / "ttyEMU")
        else:
            self._line = SocketLine(self._port_number)
            self._port_number = self._line.port

    def unplug(self) -> None:
        with self._lock:
            if self._line is not None:
                self._line.close()
            self._line = None

    def plug_in(self) -> None:
        with self._lock:
            self._plug()
            self.streaming = not self.commands  # a listen-only board starts sending on power-up

    def close(self) -> None:
        self._stop.set()
        self._thread.join(2)
        self.unplug()

    # --- the device's loop ------------------------------------------------------------------
    def _run(self) -> None:
        line = b""
        next_frame = time.monotonic()
        while not self._stop.is_set():
            with self._lock:
                port = self._line
            if port is None:
                time.sleep(0.01)
                continue
            try:
                if port.ready(0.002):
                    data = port.read()
                    line += data
                    while b"\n" in line:
                        command, line = line.split(b"\n", 1)
                        self._command(port, command.decode("ascii", "replace").strip())
                if self.streaming and port.connected and time.monotonic() >= next_frame:
                    self._send_frame(port)
                    next_frame += self.n / self.rate
                elif not (self.streaming and port.connected):
                    next_frame = time.monotonic()
            except (OSError, ValueError):
                time.sleep(0.01)  # unplugged under our feet; wait for plug_in

    def _command(self, port: PtyLine | SocketLine, command: str) -> None:
        self.received.append(command)
        if not self.commands:
            return  # a listen-only source ignores what it is sent
        if self.streaming:  # as the reference firmware: only STOP, anything else gets ERR
            if command == "STOP":
                self.streaming = False
                port.write(b"OK\n")
            else:
                port.write(f"ERR streaming: only STOP is accepted (got {command!r})\n".encode())
            return
        if command == "*IDN?":
            port.write(b"OK Gyrosoft,Emulator,EMU-0001,1.0\n")
        elif command.startswith("CONF"):
            if self.conf_error:
                port.write(f"ERR {self.conf_error}\n".encode())
            else:
                parts = command.split()
                self.channels = int(parts[2])
                port.write(b"OK\n")
        elif command == "START":
            self._seq = 0
            port.write(b"OK\n")
            self.streaming = True
        else:
            port.write(f"ERR unknown command {command!r}\n".encode())

    def _send_frame(self, port: PtyLine | SocketLine) -> None:
        f = self.faults
        if f.restart:
            f.restart -= 1
            self._seq = 0
        if f.skip:
            skipped = f.skip.pop(0)
            self._seq += skipped
            self.lost_by_fault += skipped
        if self.fmt == "noise":  # a board at the wrong baud rate: bytes, never a frame
            port.write(self._noise.integers(0, 256, 256, dtype=np.uint8).tobytes())
            return
        codes = ramp_codes(self._seq, self.n, self.channels)
        if self.fmt == "ascii":
            if f.corrupt:  # a garbled line among the good ones: it must be skipped, not half-used
                f.corrupt -= 1
                port.write(b"17,4x2\r\n")
                self.bad_lines += 1
            self._write_sent(port, self._ascii(codes), codes)
            self._seq += self.n
            return
        frame = encode_frame(self._seq, codes)
        if f.garbage:
            junk = f.garbage.pop(0)
            port.write(junk)
            self.garbage_bytes += len(junk)
        if f.corrupt:
            f.corrupt -= 1
            damaged = bytearray(frame)
            damaged[14] ^= 0x40
            port.write(bytes(damaged))
            self.lost_by_fault += self.n
        elif f.truncate:
            f.truncate -= 1
            port.write(frame[: len(frame) // 2])
            self.lost_by_fault += self.n
            self.garbage_bytes += len(frame) // 2
        else:
            self._write_sent(port, frame, codes)
        self._seq += self.n

    def _write_sent(self, port: PtyLine | SocketLine, data: bytes, codes: np.ndarray) -> None:
        """Noted as sent before it is written: the host may read and record it before this thread
        runs again (on a loaded machine, after the test has unplugged the board and looked)."""
        self.sent.append((self._seq, codes))
        try:
            port.write(data)
        except OSError:
            self.sent.pop()  # unplugged: it never went out
            raise

    def _ascii(self, codes: np.ndarray) -> bytes:
        if self.ascii_values == "codes":
            rows = (",".join(str(int(c)) for c in row) for row in codes)
        else:  # volts of a 12-bit ADC on −5…5 V, printed with 5 decimals
            volts = -5.0 + codes * (10.0 / 4096)
            rows = ("\t".join(f"ch{i}:{v:.5f}" for i, v in enumerate(row)) for row in volts)
        return ("\r\n".join(rows) + "\r\n").encode()

    def samples_sent(self) -> int:
        return sum(c.shape[0] for _, c in self.sent)
