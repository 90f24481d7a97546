"""A bounded circular buffer of raw codes that feeds the live display.

The worker thread writes blocks; the GUI's display timer reads envelopes of whatever span is in
view. The buffer holds the latest ``capacity`` sample slots and counts the samples it has pushed
out (they remain in the recording, which keeps everything). Gaps the device reported stay gaps:
they are tracked by index and never drawn as data.

Beside the latest samples it keeps :class:`EnvelopeLevels` of everything written, so that a
picture of the whole run, or statistics over it, cost as much after an hour as after a minute.
"""

from __future__ import annotations

import threading

import numpy as np

from gyrosoft.acquisition.bin_cache import BinCache, reduce_bins
from gyrosoft.analysis.envelope import Run, bin_size_for, minmax_envelope
from gyrosoft.analysis.levels import CodeStats, EnvelopeLevels, RawReader


class RingBuffer:
    def __init__(self, capacity: int, channels: int) -> None:
        if capacity < 1 or channels < 1:
            raise ValueError("capacity and channels must be positive")
        self.capacity = capacity
        self.channels = channels
        self._data = np.zeros((capacity, channels), dtype=np.uint16)
        self._start = 0  # absolute index of the oldest slot held
        self._end = 0  # absolute index one past the newest slot
        self._gaps: list[tuple[int, int]] = []  # [start, stop) spans with no data, inside the span
        self._written = 0
        self._lock = threading.Lock()
        self._bins = BinCache(channels)
        self._bins_lock = threading.Lock()
        self.levels = EnvelopeLevels(channels)

    def write(self, first_index: int, codes: np.ndarray) -> None:
        """Append a block that starts at or after the end of what is held."""
        n = codes.shape[0]
        if codes.ndim != 2 or codes.shape[1] != self.channels:
            raise ValueError(f"expected codes of shape (n, {self.channels}), got {codes.shape}")
        with self._lock:
            if first_index < self._end:
                raise ValueError(f"block at {first_index} overlaps data up to {self._end}")
            if first_index - self._end >= self.capacity:
                self._start = self._end = first_index
                self._gaps.clear()
            elif first_index > self._end:
                self._gaps.append((self._end, first_index))
            new_end = first_index + n
            keep = codes[-self.capacity :] if n > self.capacity else codes
            self._put(new_end - keep.shape[0], keep)
            self._end = new_end
            self._start = max(self._start, self._end - self.capacity)
            self._gaps = [(max(a, self._start), b) for a, b in self._gaps if b > self._start]
            self._written += n
        self.levels.append(first_index, codes)

    def _put(self, index: int, codes: np.ndarray) -> None:
        pos = index % self.capacity
        first = min(codes.shape[0], self.capacity - pos)
        self._data[pos : pos + first] = codes[:first]
        self._data[: codes.shape[0] - first] = codes[first:]

    def span(self) -> tuple[int, int]:
        """Absolute [start, end) of the slots held (gaps included)."""
        with self._lock:
            return self._start, self._end

    @property
    def overwritten(self) -> int:
        """Samples pushed out of the buffer by newer ones (still safe in the recording)."""
        with self._lock:
            held = self._end - self._start - sum(b - a for a, b in self._gaps)
            return self._written - held

    def drawable_span(self) -> tuple[int, int]:
        """[start, end) of everything written, not only of what is held."""
        return self.levels.span()

    def envelope(self, i0: int, i1: int, max_bins: int) -> list[Run]:
        """Min/max envelopes of [i0, i1), one per gap-free run.

        Bins of at least the levels' base size are read from the levels (everything written);
        finer ones are reduced from the held samples, whole bins once (:mod:`.bin_cache`). The
        reduction runs outside the lock, so the worker never waits on the display. The writer
        only overwrites the oldest slots: if it pushed the start past i0 meanwhile, the points of
        bins that may hold overwritten samples are dropped.
        """
        first, last = self.levels.span()
        i0, i1 = max(i0, first), min(i1, last)
        b = bin_size_for(i1 - i0, max_bins)
        if b >= self.levels.base:
            return self.levels.envelope(i0, i1, b)
        with self._lock:
            start = self._start
        if i0 >= start:
            return self._held_envelope(i0, i1, b)
        # Samples pushed out of the buffer are drawn from the levels' finest bins (coarser than
        # asked for: the recording still holds every sample), the rest from the buffer.
        older = self.levels.envelope(i0, min(i1, start), b)
        return older + (self._held_envelope(start, i1, b) if i1 > start else [])

    def _held_envelope(self, i0: int, i1: int, b: int) -> list[Run]:
        """Min/max envelopes of the held samples of [i0, i1) in bins of *b*."""
        with self._bins_lock:  # one reader at a time uses the cache of whole bins
            with self._lock:
                i0, i1 = max(i0, self._start), min(i1, self._end)
                if i1 <= i0:
                    return []
                spans = list(self._valid_spans(i0, i1))
                if len(spans) == 1:
                    i0, i1 = spans[0]
                k0, k1 = -(-i0 // b), i1 // b
                if b > 1 and len(spans) == 1 and k1 > k0:
                    todo = {
                        (a, z): [v for _, v in self._views(a * b, z * b)]
                        for a, z in self._bins.missing(k0, k1, b)
                    }
                    edges = [list(self._views(a, z)) for a, z in ((i0, k0 * b), (k1 * b, i1)) if z > a]
                else:
                    todo = None
                    views = [list(self._views(a, z)) for a, z in spans]
            if todo is not None:
                reduced = {key: reduce_bins(parts, b) for key, parts in todo.items()}
                lo, hi = self._bins.take(k0, k1, b, reduced)
                runs = [self._whole_bins_run(k0, b, lo, hi, edges)]
            else:
                # A run across the ring's wrap is joined first, so that no bin is split in two.
                joined = [
                    (p[0][0], p[0][1] if len(p) == 1 else np.concatenate([v for _, v in p])) for p in views
                ]
                runs = [Run(*minmax_envelope(values, start, b)) for start, values in joined]
            with self._lock:
                start_now = self._start
            if start_now > i0:
                self._bins.clear()
                keep = [r.index >= start_now + b for r in runs]  # a bin's centre lies within b of its start
                runs = [Run(r.index[k], r.codes[k]) for r, k in zip(runs, keep, strict=True) if k.any()]
        return runs

    @staticmethod
    def _whole_bins_run(k0: int, b: int, lo: np.ndarray, hi: np.ndarray, edges: list[list]) -> Run:
        """Whole bins k0… (each its min then its max at the bin's centre), with the part-bins at
        the view's edges before and after them, as :func:`minmax_envelope` lays them out."""
        index = np.repeat((k0 + np.arange(lo.shape[0])) * float(b) + (b - 1) / 2.0, 2)
        codes = np.empty((2 * lo.shape[0], lo.shape[1]), lo.dtype)
        codes[0::2], codes[1::2] = lo, hi
        for parts in edges:
            start, width = parts[0][0], sum(v.shape[0] for _, v in parts)
            part = np.concatenate([v for _, v in parts])
            centre = np.full(2, start + (width - 1) / 2.0)
            pair = np.vstack([part.min(0), part.max(0)])
            if start < k0 * b:
                index, codes = np.concatenate([centre, index]), np.vstack([pair, codes])
            else:
                index, codes = np.concatenate([index, centre]), np.vstack([codes, pair])
        return Run(index, codes)

    def raw(self, i0: int, i1: int) -> np.ndarray | None:
        """A copy of the held codes with indices in [i0, i1) (gaps left out), or None when part of
        that span is no longer held."""
        with self._lock:
            if i0 < self._start:
                return None
            i1 = min(i1, self._end)
            if i1 <= i0:
                return np.zeros((0, self.channels), np.uint16)
            parts = [v.copy() for a, z in self._valid_spans(i0, i1) for _, v in self._views(a, z)]
        return np.concatenate(parts) if parts else np.zeros((0, self.channels), np.uint16)

    def stats(self, i0: int, i1: int, older: RawReader) -> CodeStats | None:
        """Exact statistics of [i0, i1) over everything written; the few raw samples needed at the
        span's ends come from the buffer, or from *older* (the recording) once pushed out."""

        def read(a: int, z: int) -> np.ndarray:
            held = self.raw(a, z)
            return held if held is not None else older(a, z)

        return self.levels.stats(i0, i1, read)

    def _valid_spans(self, i0: int, i1: int):
        cursor = i0
        for a, b in self._gaps:
            if b <= cursor or a >= i1:
                continue
            if a > cursor:
                yield cursor, a
            cursor = max(cursor, b)
        if cursor < i1:
            yield cursor, i1

    def _views(self, i0: int, i1: int):
        """Contiguous views of the storage for [i0, i1): one, or two across the wrap."""
        pos = i0 % self.capacity
        n = i1 - i0
        first = min(n, self.capacity - pos)
        yield i0, self._data[pos : pos + first]
        if n > first:
            yield i0 + first, self._data[: n - first]
