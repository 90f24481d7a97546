"""Everything recorded, summarised as it arrives: min/max levels for drawing, sums for statistics.

A live plot of "all data" after an hour must not reduce an hour of samples on every frame. These
levels are kept incrementally instead: level k holds, per bin of ``base·2^k`` samples (aligned to
absolute sample indices), the smallest and largest code of each channel and how many samples
fell in it; a new block updates the bins it touches on every level, a few array slices each. A
picture of any span then reads the one level whose bin fits its pixel columns, already reduced.

Alongside, per bin of ``sum_bin`` samples, the exact integer sum and sum of squares of the codes:
the mean and standard deviation of any span are these sums over its whole bins plus the samples
of its two partial bins, read raw — exact, and as cheap after a day as after a minute.

Empty bins (a gap the device reported) have a count of 0 and are never drawn as data.

Memory is bounded: once level 0 would need more than ``max_bins`` bins, it is dropped — level 1
becomes level 0, the base and the sum bin double (the sums of each pair of bins added), and a
new top level is built — so a recording of a day holds as much as one of an hour, only in
coarser bins. Readers ask for a bin size and get the finest level at least that coarse.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from gyrosoft.analysis.envelope import Run

#: Codes of samples with indices in [i0, i1), shape (n, channels) (for the ends of a span).
RawReader = Callable[[int, int], np.ndarray]


@dataclass(frozen=True)
class CodeStats:
    """Statistics of a span, per channel, in ADC codes (a channel's unit follows linearly)."""

    n: int
    mean: np.ndarray
    std: np.ndarray  # sample standard deviation (n − 1); NaN for a single sample
    min: np.ndarray
    max: np.ndarray

    @property
    def peak_to_peak(self) -> np.ndarray:
        return self.max - self.min


def code_stats(codes: np.ndarray) -> CodeStats | None:
    """Exact statistics of a block of integer codes (float codes are summed in float64)."""
    n = codes.shape[0]
    if n == 0:
        return None
    s1, s2 = _sums(codes)
    return _stats_from(n, s1, s2, codes.min(0).astype(np.float64), codes.max(0).astype(np.float64))


def _sums(codes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    wide = codes.astype(np.int64) if np.issubdtype(codes.dtype, np.integer) else codes.astype(np.float64)
    return wide.sum(0), (wide * wide).sum(0)


def _stats_from(n: int, s1: np.ndarray, s2: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> CodeStats:
    # With integer sums, n·Σx² − (Σx)² is exact in Python's integers: no cancellation, however
    # long the span or large the offset.
    mean = np.array([int(a) / n if isinstance(a, np.integer) else float(a) / n for a in s1])
    if n > 1:
        var = [
            (n * int(b) - int(a) * int(a)) / (n * (n - 1))
            if isinstance(a, np.integer)
            else max(0.0, (float(b) - float(a) * float(a) / n) / (n - 1))
            for a, b in zip(s1, s2, strict=True)
        ]
        std = np.sqrt(np.maximum(np.array(var, dtype=np.float64), 0.0))
    else:
        std = np.full(len(s1), np.nan)
    return CodeStats(n, mean, std, lo, hi)


class StatsAccumulator:
    """Exact statistics of codes given block by block (as an export streams them)."""

    def __init__(self) -> None:
        self.n = 0
        self._s1 = self._s2 = self._lo = self._hi = None

    def add(self, codes: np.ndarray) -> None:
        if codes.shape[0] == 0:
            return
        a, b = _sums(codes)
        lo, hi = codes.min(0).astype(np.float64), codes.max(0).astype(np.float64)
        if self._s1 is None:
            self._s1, self._s2, self._lo, self._hi = a, b, lo, hi
        else:
            self._s1, self._s2 = self._s1 + a, self._s2 + b
            self._lo, self._hi = np.minimum(self._lo, lo), np.maximum(self._hi, hi)
        self.n += codes.shape[0]

    def result(self) -> CodeStats | None:
        if not self.n:
            return None
        return _stats_from(self.n, self._s1, self._s2, self._lo, self._hi)


#: Bins of level 0 at most (when reached, the levels coarsen): 64 k bins of 1,024 samples hold
#: 67 M samples (45 minutes at 25 kS/s) in 3 MB at 4 channels, and later ones in coarser bins.
MAX_BINS = 1 << 16
_COARSENED = object()


class _Grow:
    """A 2-D array that grows by doubling (amortised O(1) per appended bin)."""

    def __init__(self, channels: int, dtype, fill) -> None:
        self.fill = fill
        self.data = np.full((1024, channels) if channels else (1024,), fill, dtype=dtype)

    def ensure(self, rows: int) -> None:
        if rows > self.data.shape[0]:
            size = max(rows, 2 * self.data.shape[0])
            bigger = np.full((size, *self.data.shape[1:]), self.fill, dtype=self.data.dtype)
            bigger[: self.data.shape[0]] = self.data
            self.data = bigger


class EnvelopeLevels:
    """Min/max levels and sums of a growing recording; appended from one thread, read from any."""

    def __init__(
        self,
        channels: int,
        base: int = 1024,
        levels: int = 20,
        sum_bin: int = 4096,
        dtype=np.uint16,
        max_bins: int = MAX_BINS,
    ) -> None:
        if base < 1 or base & (base - 1) or sum_bin % base:
            raise ValueError("base must be a power of two that divides sum_bin")
        if max_bins < 2 * (sum_bin // base):
            raise ValueError("max_bins must hold at least two sum bins")
        self.channels, self.base, self.sum_bin, self.max_bins = channels, base, sum_bin, max_bins
        self.dtype = np.dtype(dtype)
        info = np.iinfo(self.dtype) if np.issubdtype(self.dtype, np.integer) else np.finfo(self.dtype)
        self._lo = [_Grow(channels, self.dtype, info.max) for _ in range(levels)]
        self._hi = [_Grow(channels, self.dtype, info.min) for _ in range(levels)]
        self._count = [_Grow(0, np.int64, 0) for _ in range(levels)]
        wide = np.int64 if np.issubdtype(self.dtype, np.integer) else np.float64
        self._s1 = _Grow(channels, wide, 0)
        self._s2 = _Grow(channels, wide, 0)
        self._bins = [0] * levels  # bins in use per level (one past the last touched)
        self._end = 0  # index one past the last sample
        self._first = 0  # index of the first sample
        self._lock = threading.Lock()

    @property
    def levels(self) -> int:
        return len(self._lo)

    @property
    def nbytes(self) -> int:
        """Memory held by the levels and sums (bounded by ``max_bins``, however long the run)."""
        with self._lock:
            stores = [*self._lo, *self._hi, *self._count, self._s1, self._s2]
            return sum(store.data.nbytes for store in stores)

    def append(self, first_index: int, codes: np.ndarray) -> None:
        """Take in consecutive samples from *first_index* on (never before the last one)."""
        n = codes.shape[0]
        if n == 0:
            return
        if first_index < self._end:
            raise ValueError(f"samples at {first_index} overlap those up to {self._end}")
        if (first_index + n - 1) // self.base >= self.max_bins:
            with self._lock:
                while (first_index + n - 1) // self.base >= self.max_bins:
                    self._coarsen()
        lo, hi, count, bins = _reduce(codes, first_index, self.base)
        s_bins, s1, s2 = _sum_bins(codes, first_index, self.sum_bin)
        with self._lock:
            if not self._end:
                self._first = first_index
            self._merge(0, bins, lo, hi, count)
            self._s1.ensure(s_bins[-1] + 1)
            self._s2.ensure(s_bins[-1] + 1)
            self._s1.data[s_bins] += s1
            self._s2.data[s_bins] += s2
            a, b = int(bins[0]), int(bins[-1])
            for k in range(1, self.levels):
                a, b = a >> 1, b >> 1
                self._rebuild(k, a, b)
            self._end = first_index + n

    def _merge(self, k: int, bins: np.ndarray, lo, hi, count) -> None:
        top = int(bins[-1]) + 1
        for store in (self._lo[k], self._hi[k], self._count[k]):
            store.ensure(top)
        self._lo[k].data[bins] = np.minimum(self._lo[k].data[bins], lo)
        self._hi[k].data[bins] = np.maximum(self._hi[k].data[bins], hi)
        self._count[k].data[bins] += count
        self._bins[k] = max(self._bins[k], top)

    def _rebuild(self, k: int, a: int, b: int) -> None:
        """Bins a … b of level k from their two children on level k − 1."""
        child = 2 * b + 2
        for store in (self._lo[k - 1], self._hi[k - 1], self._count[k - 1]):
            store.ensure(child)
        for store in (self._lo[k], self._hi[k], self._count[k]):
            store.ensure(b + 1)
        lo, hi, cnt = self._lo[k - 1].data, self._hi[k - 1].data, self._count[k - 1].data
        self._lo[k].data[a : b + 1] = np.minimum(lo[2 * a : child : 2], lo[2 * a + 1 : child : 2])
        self._hi[k].data[a : b + 1] = np.maximum(hi[2 * a : child : 2], hi[2 * a + 1 : child : 2])
        self._count[k].data[a : b + 1] = cnt[2 * a : child : 2] + cnt[2 * a + 1 : child : 2]
        self._bins[k] = max(self._bins[k], b + 1)

    def _coarsen(self) -> None:
        """Drop level 0 (level 1 takes its place), pair the sum bins, add a coarser top level."""
        for stores in (self._lo, self._hi, self._count):
            del stores[0]
        del self._bins[0]
        info = np.iinfo(self.dtype) if np.issubdtype(self.dtype, np.integer) else np.finfo(self.dtype)
        self._lo.append(_Grow(self.channels, self.dtype, info.max))
        self._hi.append(_Grow(self.channels, self.dtype, info.min))
        self._count.append(_Grow(0, np.int64, 0))
        self._bins.append(0)
        top = self.levels - 1
        if self._bins[top - 1]:
            self._rebuild(top, 0, (self._bins[top - 1] - 1) >> 1)
        pairs = -(-(self._end // self.sum_bin + 1) // 2)
        for sums in (self._s1, self._s2):
            sums.ensure(2 * pairs)
            paired = sums.data[0 : 2 * pairs : 2] + sums.data[1 : 2 * pairs : 2]
            sums.data[:pairs] = paired
            sums.data[pairs:] = 0
        self.base *= 2
        self.sum_bin *= 2

    def span(self) -> tuple[int, int]:
        """[first, end) of the indices covered (first: the start of the first sample's bin)."""
        with self._lock:
            if not self._end:
                return 0, 0
            return self._first // self.base * self.base, self._end

    def envelope(self, i0: int, i1: int, bin_size: int) -> list[Run]:
        """Min/max of [i0, i1) in bins of *bin_size* (a power of two; a size finer than ``base``,
        which grows as the recording does, is read at ``base``), as runs split at empty bins, in
        the format of :func:`~gyrosoft.analysis.envelope.minmax_envelope`."""
        if bin_size < 1 or bin_size & (bin_size - 1):
            raise ValueError(f"no level with bins of {bin_size} samples")
        with self._lock:
            bin_size = max(bin_size, self.base)
            k = (bin_size // self.base).bit_length() - 1
            if k >= self.levels:
                raise ValueError(f"no level with bins of {bin_size} samples")
            a = max(0, i0 // bin_size)
            b = min(self._bins[k], -(-i1 // bin_size))
            if b <= a:
                return []
            lo = self._lo[k].data[a:b].copy()
            hi = self._hi[k].data[a:b].copy()
            cnt = self._count[k].data[a:b].copy()
        full = cnt > 0
        runs = []
        edges = np.flatnonzero(np.diff(np.r_[0, full.astype(np.int8), 0]))
        for s, e in zip(edges[0::2], edges[1::2], strict=True):
            centre = (a + np.arange(s, e)) * float(bin_size) + (bin_size - 1) / 2.0
            y = np.empty((2 * (e - s), self.channels), dtype=self.dtype)
            y[0::2], y[1::2] = lo[s:e], hi[s:e]
            runs.append(Run(np.repeat(centre, 2), y))
        return runs

    def stats(self, i0: int, i1: int, read_raw: RawReader) -> CodeStats | None:
        """Exact statistics of the samples with indices in [i0, i1): whole ``sum_bin`` bins from
        the sums, the partial bins at either end from *read_raw*."""
        i0, i1 = max(0, i0), min(i1, self._end)
        if i1 <= i0:
            return None
        while True:
            b = self.sum_bin
            a_full, b_full = -(-i0 // b), i1 // b  # whole bins a_full … b_full − 1
            if b_full <= a_full:
                raw = read_raw(i0, i1)
                return code_stats(raw) if raw.size else None
            parts = [read_raw(i0, a_full * b), read_raw(b_full * b, i1)]
            result = self._stats_of_bins(b, a_full, b_full, parts)
            if result is not _COARSENED:
                return result

    def _stats_of_bins(self, b: int, a_full: int, b_full: int, parts: list[np.ndarray]):
        """The sums of whole bins a_full … b_full − 1 of *b* samples with the raw *parts* at the
        ends; ``_COARSENED`` if the bins were coarsened since *b* was read (the caller retries)."""
        with self._lock:
            if self.sum_bin != b:
                return _COARSENED
            s1 = self._s1.data[a_full:b_full].sum(0)
            s2 = self._s2.data[a_full:b_full].sum(0)
            base_a, base_b = a_full * (b // self.base), b_full * (b // self.base)
            n = int(self._count[0].data[base_a:base_b].sum())
            lo = self._lo[0].data[base_a:base_b][self._count[0].data[base_a:base_b] > 0]
            hi = self._hi[0].data[base_a:base_b][self._count[0].data[base_a:base_b] > 0]
            lo = lo.min(0).astype(np.float64) if lo.size else np.full(self.channels, np.inf)
            hi = hi.max(0).astype(np.float64) if hi.size else np.full(self.channels, -np.inf)
        for raw in parts:
            if raw.size:
                r1, r2 = _sums(raw)
                s1, s2, n = s1 + r1, s2 + r2, n + raw.shape[0]
                lo = np.minimum(lo, raw.min(0))
                hi = np.maximum(hi, raw.max(0))
        return _stats_from(n, s1, s2, lo, hi) if n else None


def _bin_starts(first_index: int, n: int, size: int) -> tuple[np.ndarray, np.ndarray]:
    """Offsets into a block where each bin of *size* begins, and those bins' numbers."""
    lead = (-first_index) % size
    offsets = np.arange(lead, n, size)
    if lead:
        offsets = np.r_[0, offsets]
    return offsets, (first_index + offsets) // size


def _reduce(codes: np.ndarray, first_index: int, size: int):
    offsets, bins = _bin_starts(first_index, codes.shape[0], size)
    lo = np.minimum.reduceat(codes, offsets, axis=0)
    hi = np.maximum.reduceat(codes, offsets, axis=0)
    count = np.diff(np.r_[offsets, codes.shape[0]])
    return lo, hi, count, bins


def _sum_bins(codes: np.ndarray, first_index: int, size: int):
    offsets, bins = _bin_starts(first_index, codes.shape[0], size)
    wide = codes.astype(np.int64) if np.issubdtype(codes.dtype, np.integer) else codes.astype(np.float64)
    return bins, np.add.reduceat(wide, offsets, axis=0), np.add.reduceat(wide * wide, offsets, axis=0)
