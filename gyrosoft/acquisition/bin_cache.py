"""Whole bins of the live envelope, reduced once.

The live view moves by a few pixel columns per frame while its bin size stays the same (bins
are aligned to multiples of the size in absolute sample index, sizes are powers of two). The
samples of a bin that is whole never change, so its minimum and maximum are kept, and each frame
reduces only the bins that came into view: a few thousand samples instead of every sample in
view (a million at 4 channels × 25 kS/s over 10 s), thirty times a second.
"""

from __future__ import annotations

import numpy as np


class BinCache:
    """Min and max of consecutive whole bins ``[first, first + count)`` of one bin size."""

    def __init__(self, channels: int) -> None:
        self.size = 0
        self.first = 0
        self.lo = np.zeros((0, channels), np.uint16)
        self.hi = np.zeros((0, channels), np.uint16)

    def missing(self, k0: int, k1: int, size: int) -> list[tuple[int, int]]:
        """The bin ranges within [k0, k1) that are not held for *size*."""
        c0, c1 = self.first, self.first + self.lo.shape[0]
        if size != self.size or k1 <= c0 or c1 <= k0:
            return [(k0, k1)] if k1 > k0 else []
        return [(a, z) for a, z in ((k0, min(k1, c0)), (max(k0, c1), k1)) if z > a]

    def take(
        self, k0: int, k1: int, size: int, reduced: dict[tuple[int, int], tuple[np.ndarray, np.ndarray]]
    ) -> tuple[np.ndarray, np.ndarray]:
        """Min and max of bins [k0, k1): those held, and *reduced* (the ranges :meth:`missing`
        named, each as (lo, hi)); what is kept from now on is exactly [k0, k1)."""
        pieces_lo, pieces_hi = [], []
        c0, c1 = self.first, self.first + self.lo.shape[0]
        held = (max(k0, c0), min(k1, c1)) if size == self.size else (0, 0)
        for a, z in sorted([*reduced, *([held] if held[1] > held[0] else [])]):
            if (a, z) == held:
                pieces_lo.append(self.lo[a - c0 : z - c0])
                pieces_hi.append(self.hi[a - c0 : z - c0])
            else:
                pieces_lo.append(reduced[a, z][0])
                pieces_hi.append(reduced[a, z][1])
        self.size, self.first = size, k0
        self.lo, self.hi = np.concatenate(pieces_lo), np.concatenate(pieces_hi)
        return self.lo, self.hi

    def clear(self) -> None:
        self.size = 0
        self.lo, self.hi = self.lo[:0], self.hi[:0]


def reduce_bins(parts: list[np.ndarray], size: int) -> tuple[np.ndarray, np.ndarray]:
    """Min and max per bin of *size* consecutive samples, over the contiguous *parts* (one, or
    two across the ring's wrap) that together hold whole bins."""
    values = parts[0] if len(parts) == 1 else np.concatenate(parts)
    channels = values.shape[1]
    # Reduced along the last, contiguous axis: an order of magnitude faster than across channels.
    body = np.ascontiguousarray(values.T).reshape(channels, -1, size)
    return body.min(2).T, body.max(2).T
