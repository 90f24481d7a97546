"""The display ring buffer and the min/max envelope, checked against brute force."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gyrosoft.acquisition.recording import MemoryRecording
from gyrosoft.acquisition.ring import RingBuffer
from gyrosoft.analysis.envelope import bin_size_for, minmax_envelope


@given(
    values=st.lists(st.integers(0, 4095), min_size=1, max_size=400),
    first=st.integers(0, 10_000),
    bin_size=st.sampled_from([1, 2, 4, 8, 16, 64]),
)
def test_envelope_holds_every_bins_extremes(values, first, bin_size):
    data = np.array(values, dtype=np.uint16)[:, None]
    x, y = minmax_envelope(data, first, bin_size)
    assert y.min() == data.min() and y.max() == data.max()
    # Every output point sits within its bin and equals that bin's min or max.
    for pos, val in zip(x.tolist(), y[:, 0].tolist(), strict=True):
        start = (int(pos) // bin_size) * bin_size if bin_size > 1 else int(pos)
        lo, hi = max(start, first), min(start + bin_size, first + len(values))
        chunk = data[lo - first : hi - first, 0]
        assert val in (chunk.min(), chunk.max())
    assert len(x) <= 2 * (len(values) // bin_size + 2) or bin_size == 1


def test_bin_size_is_a_power_of_two_that_fits():
    assert bin_size_for(1000, 1000) == 1
    assert bin_size_for(10_000, 1000) == 16
    assert bin_size_for(3_600_000, 1500) == 4096


@settings(max_examples=60)
@given(
    capacity=st.integers(5, 64),
    blocks=st.lists(st.tuples(st.integers(0, 30), st.integers(1, 40)), min_size=1, max_size=25),
)
def test_ring_keeps_the_latest_samples_and_its_gaps(capacity, blocks):
    ring = RingBuffer(capacity, 2)
    truth: dict[int, int] = {}
    index = 0
    for skip, n in blocks:
        index += skip
        codes = np.stack([np.arange(index, index + n) % 4096] * 2, axis=1).astype(np.uint16)
        ring.write(index, codes)
        truth.update({i: i % 4096 for i in range(index, index + n)})
        index += n
    start, end = ring.span()
    assert end == index and end - start <= capacity
    held = {i for i in range(start, end) if i in truth}
    runs = ring.envelope(start, end, max_bins=10_000)
    drawn = {int(p) for r in runs for p in r.index.tolist()}
    assert drawn == held
    for r in runs:
        assert np.array_equal(r.codes[:, 0], r.index.astype(int) % 4096)
    assert ring.overwritten == len(truth) - len(held)


def test_ring_refuses_overlapping_blocks_and_resets_after_a_long_gap():
    ring = RingBuffer(10, 1)
    ring.write(0, np.arange(8, dtype=np.uint16)[:, None])
    with pytest.raises(ValueError):
        ring.write(5, np.zeros((1, 1), np.uint16))
    ring.write(100, np.arange(3, dtype=np.uint16)[:, None])
    assert ring.span() == (100, 103)
    assert ring.overwritten == 8


def test_recording_rows_know_their_indices_across_gaps(short_recording):
    rec = MemoryRecording()
    rec.begin(short_recording.info)
    rec.append(0, np.zeros((5, 2), np.uint16))
    rec.append(5, np.ones((3, 2), np.uint16))
    rec.append(20, np.full((4, 2), 2, np.uint16))
    assert rec.n_samples == 12 and rec.next_index == 24
    index, codes = rec.rows(3, 10)
    assert index.tolist() == [3, 4, 5, 6, 7, 20, 21]
    assert codes[:, 0].tolist() == [0, 0, 1, 1, 1, 2, 2]
    with pytest.raises(ValueError):
        rec.append(22, np.zeros((1, 2), np.uint16))


def test_recording_chunks_join_seamlessly(short_recording, monkeypatch):
    from gyrosoft.acquisition import recording as recording_module

    monkeypatch.setattr(recording_module, "CHUNK_ROWS", 7)
    rec = MemoryRecording()
    rec.begin(short_recording.info)
    expected = []
    for start, n in ((0, 3), (3, 9), (12, 1), (13, 20)):
        block = (np.arange(start, start + n)[:, None] * [1, 2]).astype(np.uint16)
        rec.append(start, block)
        expected.append(block)
    expected = np.concatenate(expected)
    for r0, r1 in ((0, 33), (5, 8), (6, 7), (7, 14), (13, 33), (30, 99)):
        index, codes = rec.rows(r0, r1)
        assert np.array_equal(codes, expected[r0:r1]) and index.tolist() == list(range(r0, min(r1, 33)))
