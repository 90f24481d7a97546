"""A measuring channel on a real pseudo-terminal pair, with faults on demand.

The host opens a symlink (``tmp/ttyEMU``) that points at the pty's slave side, through the
operating system's serial driver path; the emulator speaks the protocol on the master side.
Unplugging closes the master (the host's reads then fail as for a pulled USB cable) and removes
the link; plugging in again makes a new pty behind the same link.

Every sample it sends is remembered (``sent``), and every fault it injects is counted, so tests
can compare what the host recorded and counted with what really happened.
"""

from __future__ import annotations

import os
import select
import threading
import time
import tty
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from gyrosoft.acquisition.protocol import encode_frame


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
    ) -> None:
        self.link = folder / "ttyEMU"
        self.channels = channels
        self.n = frame_samples
        self.rate = rate_hz
        self.commands = commands
        self.fmt = fmt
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
        self._master = -1
        self._slave = -1
        self._plug()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    # --- plugging ---------------------------------------------------------------------------
    def _plug(self) -> None:
        master, slave = os.openpty()
        tty.setraw(slave)
        tty.setraw(master)
        self._master, self._slave = master, slave
        tmp = self.link.with_suffix(".new")
        tmp.unlink(missing_ok=True)
        tmp.symlink_to(os.ttyname(slave))
        os.replace(tmp, self.link)

    def unplug(self) -> None:
        with self._lock:
            self.link.unlink(missing_ok=True)
            for fd in (self._master, self._slave):
                if fd >= 0:
                    os.close(fd)
            self._master = self._slave = -1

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
                master = self._master
            if master < 0:
                time.sleep(0.01)
                continue
            try:
                ready, _, _ = select.select([master], [], [], 0.002)
                if ready:
                    data = os.read(master, 4096)
                    line += data
                    while b"\n" in line:
                        command, line = line.split(b"\n", 1)
                        self._command(master, command.decode("ascii", "replace").strip())
                if self.streaming and time.monotonic() >= next_frame:
                    self._send_frame(master)
                    next_frame += self.n / self.rate
                elif not self.streaming:
                    next_frame = time.monotonic()
            except OSError:
                time.sleep(0.01)  # unplugged under our feet; wait for plug_in

    def _command(self, master: int, command: str) -> None:
        self.received.append(command)
        if not self.commands:
            return  # a listen-only source ignores what it is sent
        if self.streaming:  # as the reference firmware: only STOP, anything else gets ERR
            if command == "STOP":
                self.streaming = False
                os.write(master, b"OK\n")
            else:
                os.write(master, f"ERR streaming: only STOP is accepted (got {command!r})\n".encode())
            return
        if command == "*IDN?":
            os.write(master, b"OK Gyrosoft,Emulator,EMU-0001,1.0\n")
        elif command.startswith("CONF"):
            if self.conf_error:
                os.write(master, f"ERR {self.conf_error}\n".encode())
            else:
                parts = command.split()
                self.channels = int(parts[2])
                os.write(master, b"OK\n")
        elif command == "START":
            self._seq = 0
            os.write(master, b"OK\n")
            self.streaming = True
        else:
            os.write(master, f"ERR unknown command {command!r}\n".encode())

    def _send_frame(self, master: int) -> None:
        f = self.faults
        if f.restart:
            f.restart -= 1
            self._seq = 0
        if f.skip:
            skipped = f.skip.pop(0)
            self._seq += skipped
            self.lost_by_fault += skipped
        codes = ramp_codes(self._seq, self.n, self.channels)
        if self.fmt == "ascii":
            if f.corrupt:  # a garbled line among the good ones: it must be skipped, not half-used
                f.corrupt -= 1
                os.write(master, b"17,4x2\r\n")
                self.bad_lines += 1
            self._write_sent(master, self._ascii(codes), codes)
            self._seq += self.n
            return
        frame = encode_frame(self._seq, codes)
        if f.garbage:
            junk = f.garbage.pop(0)
            os.write(master, junk)
            self.garbage_bytes += len(junk)
        if f.corrupt:
            f.corrupt -= 1
            damaged = bytearray(frame)
            damaged[14] ^= 0x40
            os.write(master, bytes(damaged))
            self.lost_by_fault += self.n
        elif f.truncate:
            f.truncate -= 1
            os.write(master, frame[: len(frame) // 2])
            self.lost_by_fault += self.n
            self.garbage_bytes += len(frame) // 2
        else:
            self._write_sent(master, frame, codes)
        self._seq += self.n

    def _write_sent(self, master: int, data: bytes, codes: np.ndarray) -> None:
        """Noted as sent before it is written: the host may read and record it before this thread
        runs again (on a loaded machine, after the test has unplugged the board and looked)."""
        self.sent.append((self._seq, codes))
        try:
            os.write(master, data)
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
