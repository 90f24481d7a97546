"""Rows of a recording between two times: for exporting (or analysing) a chosen span."""

from __future__ import annotations

import numpy as np

from gyrosoft.acquisition.recording import RecordingView


def first_row_at(rec: RecordingView, index: float) -> int:
    """The first row whose sample index is at or after *index* (a binary search, a row at a time,
    so it costs a few dozen reads whatever the recording's length)."""
    lo, hi = 0, rec.n_samples
    while lo < hi:
        mid = (lo + hi) // 2
        if rec.rows(mid, mid + 1)[0][0] < index:
            lo = mid + 1
        else:
            hi = mid
    return lo


def rows_between(rec: RecordingView, start_s: float | None, stop_s: float | None) -> tuple[int, int]:
    """Rows r0 … r1 − 1 whose times lie in [start_s, stop_s); None means the recording's end."""
    rate = rec.sample_rate_hz
    r0 = first_row_at(rec, start_s * rate) if start_s is not None else 0
    r1 = first_row_at(rec, stop_s * rate) if stop_s is not None else rec.n_samples
    return r0, max(r0, r1)


def codes_in(rec: RecordingView, i0: int, i1: int) -> np.ndarray:
    """Codes (or volts, for a recording held as volts) of the samples with indices in [i0, i1)."""
    r0, r1 = first_row_at(rec, i0), first_row_at(rec, i1)
    return rec.rows(r0, r1)[1] if r1 > r0 else np.zeros((0, rec.channels), np.uint16)


class RowFinder:
    """:func:`first_row_at` and :func:`codes_in` of one recording, the rows found kept.

    A recording only grows at its end, so the first row at or after an index it already holds
    never changes. The live readout asks for the same few indices (the cursors, the ends of
    their span) four times a second; each is a binary search of a few dozen reads, from the
    file once the display ring has let those samples go: 8 channels over 10 minutes made that
    the longest pause of the window."""

    MAX_KEPT = 256

    def __init__(self, rec: RecordingView) -> None:
        self.rec = rec
        self._rows: dict[int, int] = {}

    def first_row_at(self, index: int) -> int:
        row = self._rows.get(index)
        if row is None:
            row = first_row_at(self.rec, index)
            if row < self.rec.n_samples:  # a row at or after it exists: final
                if len(self._rows) >= self.MAX_KEPT:
                    self._rows.clear()
                self._rows[index] = row
        return row

    def codes_in(self, i0: int, i1: int) -> np.ndarray:
        r0, r1 = self.first_row_at(i0), self.first_row_at(i1)
        return self.rec.rows(r0, r1)[1] if r1 > r0 else np.zeros((0, self.rec.channels), np.uint16)


def rows_of_indices(rec: RecordingView, i0: int, i1: int) -> tuple[int, int]:
    """Rows r0 … r1 − 1 of the samples with indices in [i0, i1)."""
    return first_row_at(rec, i0), first_row_at(rec, i1)
