"""The incremental levels equal a direct reduction of the same samples, however they arrive."""

from __future__ import annotations

import numpy as np
import pytest

from gyrosoft.analysis.envelope import minmax_envelope
from gyrosoft.analysis.levels import EnvelopeLevels, code_stats


def blocks(rng, total, channels, gaps=()):
    """Random codes cut into random block sizes, with (index, count) gaps left out."""
    codes = rng.integers(0, 4096, size=(total, channels)).astype(np.uint16)
    present = np.ones(total, bool)
    for at, count in gaps:
        present[at : at + count] = False
    out, i = [], 0
    while i < total:
        n = int(rng.integers(1, 5000))
        seg = np.arange(i, min(total, i + n))
        seg = seg[present[seg]]
        # split at the gaps: consecutive runs only
        if seg.size:
            cuts = np.flatnonzero(np.diff(seg) > 1) + 1
            for run in np.split(seg, cuts):
                out.append((int(run[0]), codes[run]))
        i += n
    return codes, present, out


def assert_stats_of(got, want):
    """*got* are the statistics of the samples *want* (rows of float64 codes)."""
    assert got.n == want.shape[0]
    np.testing.assert_allclose(got.mean, want.mean(0), rtol=1e-12)
    np.testing.assert_allclose(got.std, want.std(0, ddof=1), rtol=1e-9)
    np.testing.assert_array_equal(got.min, want.min(0))
    np.testing.assert_array_equal(got.max, want.max(0))


@pytest.mark.parametrize("channels", [1, 4])
def test_levels_equal_a_direct_envelope_at_every_level(channels):
    rng = np.random.default_rng(5)
    codes, _present, parts = blocks(rng, 300_000, channels)
    levels = EnvelopeLevels(channels, base=256, sum_bin=1024)
    for index, block in parts:
        levels.append(index, block)
    for bin_size in (256, 512, 4096, 65536):
        (run,) = levels.envelope(1000, 250_000, bin_size)
        a = 1000 // bin_size * bin_size
        b = -(-250_000 // bin_size) * bin_size
        x, y = minmax_envelope(codes[a:b], a, bin_size)
        np.testing.assert_array_equal(run.index, x)
        np.testing.assert_array_equal(run.codes, y)


def test_gaps_split_the_runs_and_stats_leave_them_out():
    rng = np.random.default_rng(6)
    codes, present, parts = blocks(rng, 200_000, 2, gaps=[(50_000, 30_000)])
    levels = EnvelopeLevels(2, base=256, sum_bin=1024)
    for index, block in parts:
        levels.append(index, block)
    runs = levels.envelope(0, 200_000, 1024)
    assert len(runs) == 2
    assert runs[0].index[-1] < 50_000 and runs[1].index[0] > 80_000 - 1024

    def raw(i0, i1):
        keep = present[i0:i1]
        return codes[i0:i1][keep]

    for i0, i1 in ((0, 200_000), (12_345, 187_654), (49_000, 81_000), (100, 900), (60_000, 70_000)):
        got = levels.stats(i0, i1, raw)
        want = codes[i0:i1][present[i0:i1]].astype(np.float64)
        if want.size == 0:
            assert got is None
            continue
        assert_stats_of(got, want)


def test_stats_of_a_constant_offset_signal_lose_no_precision():
    """A tiny spread on a large offset: naive float sums would cancel; integer sums do not."""
    values = np.full((2_000_000, 1), 65_000, np.uint16)
    values[::2] += 1
    levels = EnvelopeLevels(1)
    levels.append(0, values)
    got = levels.stats(0, values.shape[0], lambda a, b: values[a:b])
    assert got.mean[0] == pytest.approx(65_000.5, abs=1e-9)
    assert got.std[0] == pytest.approx(values.astype(float).std(ddof=1), rel=1e-12)


def test_code_stats_of_one_sample_has_no_std():
    stats = code_stats(np.array([[7]], np.uint16))
    assert stats.n == 1 and np.isnan(stats.std[0]) and stats.mean[0] == 7


def test_overlapping_samples_are_refused():
    levels = EnvelopeLevels(1)
    levels.append(0, np.zeros((10, 1), np.uint16))
    with pytest.raises(ValueError, match="overlap"):
        levels.append(5, np.zeros((10, 1), np.uint16))


def test_levels_coarsen_instead_of_growing_and_stay_exact():
    """Past ``max_bins`` bins the finest level is dropped: memory stays bounded, and what the
    coarser levels give is still the exact envelope and statistics of every sample."""
    rng = np.random.default_rng(7)
    codes, present, parts = blocks(rng, 400_000, 3, gaps=[(123_456, 7_000)])
    levels = EnvelopeLevels(3, base=256, sum_bin=1024, max_bins=64)
    sizes = []
    for index, block in parts:
        levels.append(index, block)
        sizes.append(levels.nbytes)
    assert levels.base == 8192 and levels.sum_bin == 32768  # 400,000 samples in ≤ 64 bins
    half = len(sizes) // 2
    assert max(sizes) <= 2 * max(sizes[:half])  # bounded, not growing with the samples
    for bin_size in (8192, 16384, 65536):
        runs = levels.envelope(1000, 390_000, bin_size)
        a = 1000 // bin_size * bin_size
        b = -(-390_000 // bin_size) * bin_size
        kept = present[a:b]
        x, y = minmax_envelope(codes[a:b][kept], a, bin_size)  # present samples only
        got_x = np.concatenate([r.index for r in runs])
        got_y = np.concatenate([r.codes for r in runs])
        full_bins = np.unique((np.arange(a, b)[kept]) // bin_size)
        assert got_x.size == 2 * full_bins.size
        direct = [
            codes[k * bin_size : (k + 1) * bin_size][present[k * bin_size : (k + 1) * bin_size]]
            for k in full_bins
        ]
        np.testing.assert_array_equal(got_y[0::2], [d.min(0) for d in direct])
        np.testing.assert_array_equal(got_y[1::2], [d.max(0) for d in direct])
        del x, y
    # A finer size than the levels now hold is read at their finest.
    (fine,) = levels.envelope(0, 100_000, 512)[:1]
    assert np.all(np.diff(fine.index[0::2]) >= 8192)

    def raw(i0, i1):
        return codes[i0:i1][present[i0:i1]]

    for i0, i1 in ((0, 400_000), (12_345, 387_654), (120_000, 131_000), (100, 900)):
        got = levels.stats(i0, i1, raw)
        want = raw(i0, i1).astype(np.float64)
        assert_stats_of(got, want)


def test_statistics_read_while_the_levels_coarsen_are_still_exact():
    """The raw ends of a span are read outside the lock; if the writer coarsens the sums
    meanwhile, the statistics are taken again with the new bins, never mixed."""
    rng = np.random.default_rng(8)
    codes = rng.integers(0, 4096, size=(40_000, 2)).astype(np.uint16)
    levels = EnvelopeLevels(2, base=256, sum_bin=1024, max_bins=64)
    levels.append(0, codes[:16_000])  # 62.5 bins of 256: just under the limit
    calls = []

    def raw(i0, i1):
        if not calls:
            levels.append(16_000, codes[16_000:])  # the writer coarsens the levels meanwhile
        calls.append((i0, i1))
        return codes[i0:i1]

    got = levels.stats(300, 15_900, raw)
    assert levels.sum_bin > 1024
    want = codes[300:15_900].astype(np.float64)
    assert got.n == want.shape[0]
    np.testing.assert_allclose(got.mean, want.mean(0), rtol=1e-12)
    np.testing.assert_allclose(got.std, want.std(0, ddof=1), rtol=1e-9)
