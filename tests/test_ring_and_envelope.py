"""The display ring buffer and the min/max envelope, checked against brute force."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import gyrosoft.acquisition.ring as ring_module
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


@given(
    capacity=st.integers(64, 600),
    steps=st.lists(
        st.tuples(
            st.integers(0, 3),
            st.integers(1, 90),
            st.integers(0, 400),
            st.integers(1, 500),
            st.integers(2, 40),
        ),
        min_size=1,
        max_size=30,
    ),
)
def test_whole_bins_kept_between_frames_give_the_envelope_of_the_samples(capacity, steps):
    """A view moving as the live display's does (the cache of whole bins reused, extended and
    dropped across the ring's wrap, gaps and bin-size changes) draws exactly the envelope of
    the samples in view, reduced afresh."""
    rng = np.random.default_rng(capacity)
    ring = RingBuffer(capacity, 3)
    truth: dict[int, np.ndarray] = {}
    index = 0
    for gap, n, back, width, bins in steps:
        index += 1 if gap == 0 else 0  # now and then a one-sample gap
        codes = rng.integers(0, 4096, (n, 3), dtype=np.uint16)
        ring.write(index, codes)
        truth.update({index + k: codes[k] for k in range(n)})
        index += n
        start, end = ring.span()
        i1 = max(start + 1, end - back)
        i0 = max(start, i1 - width)
        runs = ring.envelope(i0, i1, max_bins=bins)
        b = bin_size_for(i1 - i0, bins)
        held = [i for i in range(i0, i1) if i in truth]
        expected_runs = []
        for k, i in enumerate(held):  # consecutive stretches of held indices, each reduced anew
            if k == 0 or i != held[k - 1] + 1:
                expected_runs.append([])
            expected_runs[-1].append(i)
        assert len(runs) == len(expected_runs)
        for run, stretch in zip(runs, expected_runs, strict=True):
            x, y = minmax_envelope(np.array([truth[i] for i in stretch]), stretch[0], b)
            assert np.array_equal(run.index, x) and np.array_equal(run.codes, y)


def test_a_following_view_reduces_only_the_bins_that_came_into_view(monkeypatch):
    """The live display follows the latest 4,096 samples in 64 bins: after the first frame each
    frame reduces only the samples written since (the whole bins kept are not read again), and
    still draws exactly the envelope of the samples in view, across the ring's wrap."""
    reduced: list[int] = []
    real = ring_module.reduce_bins
    monkeypatch.setattr(
        ring_module,
        "reduce_bins",
        lambda parts, size: reduced.append(sum(len(p) for p in parts)) or real(parts, size),
    )
    rng = np.random.default_rng(7)
    ring = RingBuffer(10_000, 2)
    data = rng.integers(0, 4096, (60_000, 2), dtype=np.uint16)
    for frame, end in enumerate(range(5_000, 60_000, 300)):
        first = end - 300 if frame else 0
        ring.write(first, data[first:end])
        runs = ring.envelope(end - 4_096, end, max_bins=64)
        x, y = minmax_envelope(data[end - 4_096 : end], end - 4_096, 64)
        assert len(runs) == 1 and np.array_equal(runs[0].index, x) and np.array_equal(runs[0].codes, y)
    assert reduced[0] >= 4_000 and max(reduced[1:]) <= 300 + 64


def test_samples_pushed_out_of_the_ring_are_drawn_from_the_levels():
    """Zoomed in on data the ring no longer holds (recorded long ago), the view drew nothing;
    it draws the levels' finest bins there, and the held samples at full detail."""
    rng = np.random.default_rng(9)
    ring = RingBuffer(10_000, 2)
    data = rng.integers(0, 4096, (100_000, 2), dtype=np.uint16)
    for first in range(0, 100_000, 2_500):
        ring.write(first, data[first : first + 2_500])
    assert ring.span() == (90_000, 100_000)
    base = ring.levels.base
    (old,) = ring.envelope(20_000, 40_000, max_bins=1_000)  # 20 samples a bin wanted
    a, z = 20_000 // base * base, -(-40_000 // base) * base
    x, y = minmax_envelope(data[a:z], a, base)
    assert np.array_equal(old.index, x) and np.array_equal(old.codes, y)
    older, held = ring.envelope(85_000, 95_000, max_bins=1_000)  # across the ring's start
    assert older.index[0] < 85_000 + base and older.index[-1] < 90_000 + base
    b = bin_size_for(10_000, 1_000)
    x, y = minmax_envelope(data[90_000:95_000], 90_000, b)
    assert np.array_equal(held.index, x) and np.array_equal(held.codes, y)


def test_the_rows_found_for_an_index_are_kept_while_the_recording_grows(short_recording):
    """The live readout asks the same indices four times a second; each binary search is a few
    dozen reads (from the file, once the ring has let them go): asked again, none is made, and
    what it gives is still the samples of those indices."""
    from gyrosoft.storage.spans import RowFinder, codes_in

    rec = short_recording
    reads = []
    real_rows = rec.rows

    def counted(r0, r1):
        reads.append((r0, r1))
        return real_rows(r0, r1)

    rec.rows = counted
    finder = RowFinder(rec)
    first = finder.codes_in(100, 160)
    searches = len(reads)
    assert searches > 10  # two binary searches and the read
    reads.clear()
    again = finder.codes_in(100, 160)
    assert len(reads) == 1  # the read alone
    np.testing.assert_array_equal(first, again)
    np.testing.assert_array_equal(again, codes_in(rec, 100, 160))
    beyond = finder.first_row_at(rec.next_index + 10)  # not recorded yet: not kept
    assert beyond == rec.n_samples and rec.next_index + 10 not in finder._rows
