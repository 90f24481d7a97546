"""The binary frame parser and the ASCII line parser: exact recovery, exact loss counts."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gyrosoft.acquisition.ascii_lines import AsciiLineParser
from gyrosoft.acquisition.protocol import (
    SEQ_MODULUS,
    FrameParser,
    LinkCounters,
    SequenceTracker,
    crc16,
    encode_frame,
)


def frame_codes(seed: int, n: int, channels: int, bits: int = 12) -> np.ndarray:
    return np.random.default_rng(seed).integers(0, 1 << bits, (n, channels)).astype(np.uint16)


def feed_in_chunks(parser: FrameParser, data: bytes, cuts: list[int]) -> list:
    frames, last = [], 0
    for cut in sorted(c % (len(data) + 1) for c in cuts):
        frames += parser.feed(data[last:cut])
        last = max(last, cut)
    return frames + parser.feed(data[last:])


def test_crc_check_value():
    assert crc16(b"123456789") == 0x29B1


def test_frame_layout_matches_the_contract():
    codes = np.array([[1, 2], [3, 4], [5, 6]], dtype=np.uint16)
    frame = encode_frame(0x01020304, codes, bits=12, flags=1)
    assert frame[:2] == b"\xa5\x5a"
    assert frame[2:12] == bytes([1, 12, 2, 1, 3, 0, 4, 3, 2, 1])
    assert frame[12:24] == bytes([1, 0, 2, 0, 3, 0, 4, 0, 5, 0, 6, 0])
    assert int.from_bytes(frame[24:26], "little") == crc16(frame[2:24])
    assert len(frame) == 12 + 2 * 2 * 3 + 2


@settings(max_examples=200, suppress_health_check=[HealthCheck.too_slow])
@given(
    garbage=st.lists(st.binary(max_size=40), min_size=5, max_size=5),
    sizes=st.lists(st.tuples(st.integers(1, 40), st.integers(1, 4)), min_size=4, max_size=4),
    cuts=st.lists(st.integers(0, 10_000), max_size=12),
)
def test_valid_frames_in_random_garbage_are_all_recovered(garbage, sizes, cuts):
    seq = 0
    data = garbage[0]
    sent = []
    for i, (n, c) in enumerate(sizes):
        codes = frame_codes(i, n, c)
        data += encode_frame(seq, codes) + garbage[i + 1]
        sent.append((seq, codes))
        seq += n
    parser = FrameParser()
    frames = feed_in_chunks(parser, data, cuts) + parser.feed(b"", final=True)
    got = [(f.seq, f.codes) for f in frames]
    # Garbage can by chance contain a valid frame; every sent frame must be found, in order.
    it = iter(got)
    for s, codes in sent:
        assert any(s == gs and np.array_equal(codes, gc) for gs, gc in it)
    assert parser.counters.frames_accepted == len(frames)
    consumed = sum(12 + 2 * f.codes.size + 2 for f in frames)
    assert parser.pending() == 0
    assert consumed + parser.counters.bytes_discarded == len(data)


@given(data=st.binary(max_size=3000), cuts=st.lists(st.integers(0, 3000), max_size=8))
def test_random_bytes_never_raise(data, cuts):
    parser = FrameParser()
    feed_in_chunks(parser, data, cuts)
    assert parser.pending() <= len(data)
    parser.feed(b"", final=True)
    assert parser.pending() == 0


@settings(max_examples=300)
@given(n=st.integers(1, 30), c=st.integers(1, 4), bit=st.integers(0, 10_000), seed=st.integers(0, 99))
def test_a_single_bit_flip_costs_exactly_that_frame(n, c, bit, seed):
    frames = [encode_frame(i * n, frame_codes(seed + i, n, c)) for i in range(3)]
    middle = bytearray(frames[1])
    position = bit % (8 * len(middle))
    middle[position // 8] ^= 1 << (position % 8)
    parser = FrameParser()
    # A flip in the length field can make the frame look longer than what follows: the parser
    # waits for more bytes, and gives the candidate up when the stream ends.
    got = parser.feed(frames[0] + bytes(middle) + frames[2]) + parser.feed(b"", final=True)
    assert [f.seq for f in got] == [0, 2 * n]
    assert np.array_equal(got[1].codes, frame_codes(seed + 2, n, c))
    assert parser.counters.bytes_discarded == len(middle)
    tracker = SequenceTracker(parser.counters)
    assert [tracker.place(f) for f in got] == [(0, False), (2 * n, False)]
    assert parser.counters.samples_lost == n


def test_truncated_frame_is_discarded_when_the_next_arrives():
    a, b = encode_frame(0, frame_codes(1, 10, 2)), encode_frame(10, frame_codes(2, 10, 2))
    parser = FrameParser()
    assert parser.feed(a[:20]) == []
    assert parser.pending() == 20  # could still be completed
    got = parser.feed(b)
    assert [f.seq for f in got] == [10]
    assert parser.counters.bytes_discarded == 20


def test_codes_above_the_resolution_reject_the_frame():
    bad = encode_frame(0, np.array([[4096]], dtype=np.uint16), bits=12)
    parser = FrameParser()
    assert parser.feed(bad + encode_frame(1, np.array([[7]], dtype=np.uint16))) != []
    assert parser.counters.frames_accepted == 1 and parser.counters.bytes_discarded == len(bad)


def test_sequence_tracker_counts_gaps_wraps_and_restarts():
    counters = LinkCounters()
    tracker = SequenceTracker(counters)

    def frame(seq, n):
        return FrameParser().feed(encode_frame(seq, np.zeros((n, 1), np.uint16)))[0]

    start = SEQ_MODULUS - 20
    assert tracker.place(frame(start, 10)) == (start, False)
    assert tracker.place(frame(start + 10, 10)) == (start + 10, False)
    assert tracker.place(frame(5, 10)) == (SEQ_MODULUS + 5, False)  # wrapped, 5 lost
    assert counters.samples_lost == 5
    assert tracker.place(frame(0, 10)) == (0, True)  # went back: the device restarted
    assert counters.restarts == 1


# --- ASCII lines ------------------------------------------------------------------------------


def test_ascii_lines_in_all_the_separator_styles():
    parser = AsciiLineParser(2)
    data = b"1,2\n3;4\r\n5\t6\n7 8\na:9 b:10\n11,  12\n"
    values = parser.feed(data)
    assert values.tolist() == [[1, 2], [3, 4], [5, 6], [7, 8], [9, 10], [11, 12]]
    assert parser.counters.lines_skipped == 0


def test_bad_ascii_lines_are_skipped_whole_and_counted():
    parser = AsciiLineParser(2)
    values = parser.feed(b"1,2\n3\n4,x\n5,6,7\n8,9\n\nnan,1\n10,11")
    assert values.tolist() == [[1, 2], [8, 9]]
    assert parser.counters.lines_skipped == 4
    assert parser.feed(b"\n").tolist() == [[10, 11]]  # the partial line completed


@given(chunks=st.lists(st.integers(1, 50), max_size=20))
def test_ascii_chunking_does_not_matter(chunks):
    data = b"".join(f"v:{i},{i * 0.5};{-i}\r\n".encode() for i in range(40))
    parser = AsciiLineParser(3)
    out, pos = [], 0
    for size in chunks:
        out.append(parser.feed(data[pos : pos + size]))
        pos += size
    out.append(parser.feed(data[pos:]))
    values = np.concatenate(out)
    assert values.tolist() == [[i, i * 0.5, -i] for i in range(40)]


def test_an_endless_line_is_dropped_not_kept():
    parser = AsciiLineParser(1)
    parser.feed(b"9" * 5000)
    assert parser.counters.lines_skipped == 1 and parser.counters.bytes_discarded == 5000
    assert parser.feed(b"\n1\n").tolist() == [[1.0]]


@pytest.mark.parametrize("channels", [1, 3])
def test_ascii_binary_garbage_never_raises(channels):
    rng = np.random.default_rng(3)
    parser = AsciiLineParser(channels)
    for _ in range(50):
        parser.feed(rng.integers(0, 256, 200, dtype=np.uint8).tobytes())
