"""Min/max envelopes: how millions of samples are drawn in a few thousand points.

A plot of n samples on a w-pixel-wide axis needs, per pixel column, only the smallest and
largest value there; drawing both keeps every spike visible, unlike plain subsampling. Bins are
aligned to multiples of the bin size in absolute sample index, so the picture does not shimmer
as new data scrolls in.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Run:
    """Envelope of one gap-free stretch: positions in sample-index units, values per channel."""

    index: np.ndarray
    codes: np.ndarray


def bin_size_for(n_samples: int, max_bins: int) -> int:
    """The smallest power of two that puts *n_samples* into at most *max_bins* bins."""
    if n_samples <= 2 * max_bins:
        return 1
    return 1 << int(np.ceil(np.log2(n_samples / max_bins)))


def minmax_envelope(values: np.ndarray, first_index: int, bin_size: int) -> tuple[np.ndarray, np.ndarray]:
    """Envelope of consecutive samples *values* (shape (n, channels)).

    Returns sample positions (float, in sample-index units) and values (shape (m, channels)):
    the samples themselves when bin_size is 1, otherwise each bin's minimum then maximum, both
    placed at the bin's centre.
    """
    n = values.shape[0]
    if bin_size <= 1 or n == 0:
        return first_index + np.arange(n, dtype=np.float64), values
    b = bin_size
    head = min(n, (-first_index) % b)
    full = (n - head) // b
    pieces_x: list[np.ndarray] = []
    pieces_y: list[np.ndarray] = []

    def add(starts: np.ndarray, widths: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> None:
        centre = starts + (widths - 1) / 2.0
        pieces_x.append(np.repeat(centre, 2))
        y = np.empty((2 * lo.shape[0], values.shape[1]), dtype=values.dtype)
        y[0::2], y[1::2] = lo, hi
        pieces_y.append(y)

    if head:
        part = values[:head]
        add(
            np.array([first_index], float),
            np.array([head], float),
            part.min(0, keepdims=True),
            part.max(0, keepdims=True),
        )
    if full:
        # Reduce along the last, contiguous axis: numpy is an order of magnitude faster so
        # than across a short channel axis.
        body = np.ascontiguousarray(values[head : head + full * b].T).reshape(values.shape[1], full, b)
        starts = first_index + head + b * np.arange(full, dtype=np.float64)
        add(starts, np.full(full, float(b)), body.min(2).T, body.max(2).T)
    tail = n - head - full * b
    if tail:
        part = values[n - tail :]
        add(
            np.array([first_index + n - tail], float),
            np.array([tail], float),
            part.min(0, keepdims=True),
            part.max(0, keepdims=True),
        )
    return np.concatenate(pieces_x), np.concatenate(pieces_y)


def coarsen_envelope(index: np.ndarray, values: np.ndarray, bin_size: int) -> tuple[np.ndarray, np.ndarray]:
    """An envelope (from :func:`minmax_envelope` with a smaller, dividing bin size) in coarser bins.

    Every point lies inside its fine bin, and fine bins nest in coarse ones, so grouping the
    points by coarse bin and keeping each group's smallest and largest value is exact.
    """
    if index.size == 0:
        return index, values
    group = np.floor(index / bin_size).astype(np.int64)
    starts = np.flatnonzero(np.r_[True, group[1:] != group[:-1]])
    lo = np.minimum.reduceat(values, starts, axis=0)
    hi = np.maximum.reduceat(values, starts, axis=0)
    first = index[starts]
    last = index[np.r_[starts[1:] - 1, index.size - 1]]
    centre = (first + last) / 2.0
    y = np.empty((2 * lo.shape[0], values.shape[1]), dtype=values.dtype)
    y[0::2], y[1::2] = lo, hi
    return np.repeat(centre, 2), y
