"""What every export writer reads: a recording's rows in chunks, its options and its errors.

Writers stream the recording in chunks, so memory stays flat whatever its length. Kept apart
from :mod:`gyrosoft.storage.export` (which picks a writer) so that the writers depend on this
module and nothing depends back on them.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Iterator
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from gyrosoft.acquisition.adc import Conversion
from gyrosoft.acquisition.recording import RecordingView, Snapshot
from gyrosoft.channels import ChannelSpec
from gyrosoft.i18n import MessageError
from gyrosoft.storage.metadata import metadata_rows

Progress = Callable[[int, int], None]  # (rows done, rows in all)
CHUNK_ROWS = 65536


class ExportError(MessageError):
    """An export that cannot be done; the message says why and names the file."""

    CONTEXT = "Export"


class ExportCancelled(Exception):
    """The user cancelled; nothing was written."""


@dataclass(frozen=True)
class ExportOptions:
    legacy_layout: bool = False  # xlsx only: the old Gyrosoft's channels-in-rows table
    #: Text and CSV: the decimal mark of the samples ("," for Ukrainian and Russian Excel; a CSV
    #: then separates its columns with ";", as those versions of Excel expect).
    decimal: str = "."
    #: The channel table: channels not in volts get a column in their own unit after the volts
    #: (which always stay, exact to the code), and the table goes into the metadata.
    channels: tuple[ChannelSpec, ...] = ()
    #: CSV only: begin with UTF-8's byte order mark, without which Excel reads the file in the
    #: Windows code page and garbles Cyrillic (the notes, the operator's name).
    bom: bool = False

    def unit_channels(self, count: int) -> list[tuple[int, ChannelSpec]]:
        """(channel, spec) of the channels written in a unit of their own as well."""
        return [(c, spec) for c, spec in enumerate(self.channels[:count]) if not spec.is_volts]


@dataclass(frozen=True)
class Chunk:
    times: np.ndarray  # seconds, shape (n,)
    index: np.ndarray  # sample index, shape (n,)
    volts: np.ndarray  # shape (n, channels)
    codes: np.ndarray | None = None  # uint16, shape (n, channels); None for a recording held as volts


class ChunkReader:
    """Yields a recording's rows (all, or a span of them) as volts, in chunks, reporting progress
    and honouring cancel."""

    def __init__(
        self,
        rec: RecordingView,
        progress: Progress | None = None,
        cancel: threading.Event | None = None,
        chunk_rows: int | None = None,
        rows: tuple[int, int] | None = None,
    ) -> None:
        self.rec = rec
        # One consistent view: rows appended during the export, and their gaps and events, are
        # left out of the file and of its description alike.
        whole = rec.snapshot()
        self.first, stop = rows if rows is not None else (0, whole.n_samples)
        stop = min(stop, whole.n_samples)
        self.total = max(0, stop - self.first)
        self.recording_rows = whole.n_samples
        self._progress = progress
        self._cancel = cancel
        self._chunk_rows = chunk_rows or CHUNK_ROWS
        self.snapshot = whole if (self.first, self.total) == (0, whole.n_samples) else self._span(whole)

    def _span(self, whole: Snapshot) -> Snapshot:
        """The description of a span: its own gaps, events and clipped codes (one reading pass)."""
        if self.total == 0:
            return replace(whole, n_samples=0, gaps=(), events=(), clipped=(0,) * self.rec.channels)
        lo = int(self.rec.rows(self.first, self.first + 1)[0][0])
        hi = int(self.rec.rows(self.first + self.total - 1, self.first + self.total)[0][0])
        clipped = np.zeros(self.rec.channels, np.int64)
        max_code = self.rec.conversion.max_code
        if max_code is not None:
            for r0 in range(self.first, self.first + self.total, self._chunk_rows):
                _, codes = self.rec.rows(r0, min(r0 + self._chunk_rows, self.first + self.total))
                clipped += np.count_nonzero((codes == 0) | (codes == max_code), axis=0)
        return replace(
            whole,
            n_samples=self.total,
            gaps=tuple(g for g in whole.gaps if lo < g.index <= hi),
            events=tuple(e for e in whole.events if lo <= e.index <= hi),
            clipped=tuple(int(c) for c in clipped),
        )

    def metadata(self, options: ExportOptions | None = None) -> list[tuple[str, Any]]:
        rows = metadata_rows(self.rec.info, self.snapshot, self.first, self.recording_rows)
        if options is not None and options.channels:
            rows.append(("channel_table", channel_table(options.channels[: self.rec.channels])))
        if options is not None and options.decimal != ".":
            rows.append(("decimal_mark", options.decimal))
        # A session's recordings carry the operator's words (name, operator, sensor, notes).
        return rows + list(self.rec.annotations.items())

    def __iter__(self) -> Iterator[Chunk]:
        conv = self.rec.conversion
        stop = self.first + self.total
        for r0 in range(self.first, stop, self._chunk_rows):
            self.check_cancel()
            index, codes = self.rec.rows(r0, min(r0 + self._chunk_rows, stop))
            raw = codes if isinstance(conv, Conversion) else None
            yield Chunk(index / self.rec.sample_rate_hz, index, conv.to_volts(codes), raw)
            if self._progress is not None:
                self._progress(min(r0 + self._chunk_rows, stop) - self.first, self.total)
        self.check_cancel()  # a cancel during the last chunk still counts

    def check_cancel(self) -> None:
        if self._cancel is not None and self._cancel.is_set():
            raise ExportCancelled()


def channel_table(specs: tuple[ChannelSpec, ...]) -> list[dict[str, Any]]:
    """The channel table as the metadata records it: value = scale · volts + offset."""
    return [
        {
            "channel": c,
            "name": s.name,
            "unit": s.unit,
            "scale": s.scale,
            "offset": s.offset,
            "source": s.source,
        }
        for c, s in enumerate(specs)
    ]
