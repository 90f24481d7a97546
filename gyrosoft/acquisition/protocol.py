"""The binary frame format of the acquisition link (docs/protocol.md), and its parser.

Frame, little-endian: sync A5 5A · version 1 · bits · channels C · flags · N (u16) · seq (u32) ·
C·N codes (u16, sample-major) · CRC-16/CCITT-FALSE of everything after the sync.

The parser is pure code: bytes in, frames out, in whatever chunks the bytes arrive. It finds
sync candidates with numpy and checks each candidate frame with one C-level CRC call
(``binascii.crc_hqx`` is exactly CRC-16/CCITT-FALSE with init 0xFFFF), so its cost is per frame,
not per byte. A rejected candidate costs only its two sync bytes: the search resumes at the
byte after them, so one corrupted byte loses at most the frame it sits in.
"""

from __future__ import annotations

import binascii
import struct
from dataclasses import dataclass, field

import numpy as np

SYNC = b"\xa5\x5a"
VERSION = 1
HEADER = struct.Struct("<BBBBHI")  # version, bits, channels, flags, N, seq (after the sync)
HEADER_BYTES = 2 + HEADER.size  # 12
CRC_BYTES = 2
MAX_CHANNELS = 16
MAX_SAMPLES = 1024
FLAG_DEVICE_OVERFLOW = 0x01
SEQ_MODULUS = 1 << 32


def crc16(data: bytes) -> int:
    """CRC-16/CCITT-FALSE: poly 0x1021, init 0xFFFF, no reflection, no final xor."""
    return binascii.crc_hqx(data, 0xFFFF)


def encode_frame(seq: int, codes: np.ndarray, bits: int = 12, flags: int = 0) -> bytes:
    """One frame for codes of shape (N, C): what a device sends (used by tests and emulators)."""
    n, c = codes.shape
    body = HEADER.pack(VERSION, bits, c, flags, n, seq % SEQ_MODULUS) + codes.astype("<u2").tobytes()
    return SYNC + body + struct.pack("<H", crc16(body))


@dataclass(frozen=True)
class Frame:
    seq: int
    codes: np.ndarray  # (N, C) uint16
    bits: int
    flags: int


@dataclass
class LinkCounters:
    """What every link keeps (the protocol's list), shown in the status bar and every export."""

    frames_accepted: int = 0
    bytes_discarded: int = 0
    crc_failures: int = 0
    samples_lost: int = 0
    lines_skipped: int = 0  # ASCII format only: lines that did not parse or had the wrong count
    restarts: int = 0  # the device's count went back: a new segment began

    def to_dict(self) -> dict[str, int]:
        return dict(vars(self))


@dataclass
class FrameParser:
    """Bytes → frames, keeping the link counters. ``feed`` may be called with any chunking."""

    counters: LinkCounters = field(default_factory=LinkCounters)
    _buffer: bytearray = field(default_factory=bytearray)

    def feed(self, data: bytes, final: bool = False) -> list[Frame]:
        """Frames completed by *data*. With *final* (the stream has ended), a candidate that
        cannot be completed is given up, so that valid frames held behind a corrupted length
        field are still delivered."""
        self._buffer += data
        snapshot = memoryview(bytes(self._buffer))  # immutable: frames may view into it
        frames: list[Frame] = []
        view = np.frombuffer(snapshot, dtype=np.uint8)
        candidates = np.flatnonzero((view[:-1] == 0xA5) & (view[1:] == 0x5A)).tolist()
        pos = 0  # bytes before pos are consumed: part of a frame, or counted as discarded
        keep = len(snapshot) - 1 if snapshot[-1:] == SYNC[:1] and not final else len(snapshot)
        for start in candidates:
            if start < pos:
                continue  # inside a frame already taken
            size = self._try_frame(snapshot, start, frames)
            if size is None and not final:  # incomplete: wait for the rest
                keep = start
                break
            if size:
                self.counters.bytes_discarded += start - pos
                pos = start + size
        keep = max(keep, pos)
        self.counters.bytes_discarded += keep - pos
        del self._buffer[:keep]
        return frames

    def _try_frame(self, buf: memoryview, start: int, frames: list[Frame]) -> int | None:
        """Length of a valid frame at *start* (appending it), 0 if invalid, None if incomplete."""
        if len(buf) - start < HEADER_BYTES:
            return None
        version, bits, channels, flags, n, seq = HEADER.unpack_from(buf, start + 2)
        if (
            version != VERSION
            or not 1 <= bits <= 16
            or not 1 <= channels <= MAX_CHANNELS
            or flags & ~FLAG_DEVICE_OVERFLOW
            or not 1 <= n <= MAX_SAMPLES
        ):
            return 0
        size = HEADER_BYTES + 2 * channels * n + CRC_BYTES
        if len(buf) - start < size:
            return None
        end = start + size
        (crc,) = struct.unpack_from("<H", buf, end - CRC_BYTES)
        if crc16(buf[start + 2 : end - CRC_BYTES]) != crc:
            self.counters.crc_failures += 1
            return 0
        codes = np.frombuffer(buf[start + HEADER_BYTES : end - CRC_BYTES], dtype="<u2")
        if bits < 16 and int(codes.max()) >> bits:
            return 0
        frames.append(Frame(seq, codes.reshape(n, channels).astype(np.uint16), bits, flags))
        self.counters.frames_accepted += 1
        return size

    def pending(self) -> int:
        """Bytes held back, waiting for the rest of a frame."""
        return len(self._buffer)


@dataclass
class SequenceTracker:
    """Turns frames' 32-bit seq into 64-bit sample indices, counting losses and restarts.

    A frame later than expected means lost samples (their count is exact); one earlier than
    expected means the device restarted, which starts a new segment counted from that seq.
    """

    counters: LinkCounters
    _expected: int | None = None  # seq expected next (mod 2**32)
    _index: int = 0  # 64-bit index of the expected seq

    def place(self, frame: Frame) -> tuple[int, bool]:
        """(index of the frame's first sample, whether it starts a new segment)."""
        n = frame.codes.shape[0]
        if self._expected is None:
            self._expected, self._index = frame.seq, frame.seq
            new_segment = False
        else:
            ahead = (frame.seq - self._expected) % SEQ_MODULUS
            if ahead < SEQ_MODULUS // 2:
                self.counters.samples_lost += ahead
                self._index += ahead
                new_segment = False
            else:
                self.counters.restarts += 1
                self._index = frame.seq
                new_segment = True
        first = self._index
        self._expected = (frame.seq + n) % SEQ_MODULUS
        self._index += n
        return first, new_segment
