"""Excel workbooks, written with openpyxl's write-only mode (constant memory).

Standard layout: sheet ``Data`` with a time column and one column per channel in volts; past
Excel's 1,048,576 rows the data continues on ``Data 2``, ``Data 3`` …, each with its header;
then sheet ``Metadata``. The old program's layout (for macros written for it) puts channels in
rows and sample indices across, like the manual's example table; it is limited by Excel's
16,384 columns.
"""

from __future__ import annotations

import contextlib
import datetime
import zipfile
from pathlib import Path

import numpy as np
from openpyxl import Workbook
from openpyxl.writer.excel import ExcelWriter

from gyrosoft.i18n import QT_TRANSLATE_NOOP
from gyrosoft.storage.atomic import atomic_output
from gyrosoft.storage.chunks import ChunkReader, ExportError, ExportOptions
from gyrosoft.storage.metadata import as_text

EXCEL_MAX_ROWS = 1_048_576
EXCEL_MAX_COLUMNS = 16_384
LEGACY_MAX_SAMPLES = EXCEL_MAX_COLUMNS - 1  # the first column holds the row labels
LEGACY_TITLE = "Таблица"  # the old program's own words, kept as data: macros look for them
LEGACY_CHANNEL = "Канал {}"


def header(channels: int, options: ExportOptions | None = None) -> list[str]:
    units = options.unit_channels(channels) if options is not None else []
    return (
        ["Time, s"] + [f"Channel {c}, V" for c in range(channels)] + [f"{s.name}, {s.unit}" for _, s in units]
    )


def write_xlsx(reader: ChunkReader, path: Path, options: ExportOptions) -> None:
    if options.legacy_layout and reader.total > LEGACY_MAX_SAMPLES:
        raise ExportError(
            QT_TRANSLATE_NOOP(
                "Export",
                "{file}: the old program's layout holds at most {most:,} samples per channel (Excel's limit "
                "is {columns:,} columns); this recording has {n:,}. Use the standard layout, which has no "
                "such limit.",
            ),
            file=path.name,
            most=LEGACY_MAX_SAMPLES,
            columns=EXCEL_MAX_COLUMNS,
            n=reader.total,
        )
    wb = Workbook(write_only=True)
    try:
        if options.legacy_layout:
            _legacy_sheet(wb, reader)
        else:
            _data_sheets(wb, reader, options)
        _metadata_sheets(wb, reader, options)
        reader.check_cancel()
    except BaseException:
        _discard(wb)
        raise
    with atomic_output(path) as tmp:
        _save(wb, tmp)


def _save(wb: Workbook, tmp: Path) -> None:
    """openpyxl's save, but a failure (disk full, read-only medium) leaves nothing behind to
    fail again when collected: the zip forgets its file, the sheets' temporary files go."""
    archive = zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED, allowZip64=True)
    wb.properties.modified = datetime.datetime.now(tz=datetime.timezone.utc).replace(tzinfo=None)
    try:
        ExcelWriter(wb, archive).save()
    except BaseException:
        fp, archive.fp = archive.fp, None  # ZipFile.close (and __del__) then write nothing
        if fp is not None:
            with contextlib.suppress(OSError):
                fp.close()
        _discard(wb)
        raise


def _metadata_sheets(wb: Workbook, reader: ChunkReader, options: ExportOptions) -> None:
    """Sheet Metadata (key, value), and the gaps and events a row each on sheets of their own:
    an Excel cell holds at most 32,767 characters, a long run's event list does not fit."""
    snap = reader.snapshot
    meta = wb.create_sheet("Metadata")
    meta.append(["key", "value"])
    for key, value in reader.metadata(options):
        if key == "gaps":
            value = f"{len(snap.gaps)} (sheet Gaps)"
        elif key == "events":
            value = f"{len(snap.events)} (sheet Events)"
        number = isinstance(value, (int, float)) and not isinstance(value, bool)
        meta.append([key, value if number else as_text(value)])
    gaps = wb.create_sheet("Gaps")
    gaps.append(["index", "count", "estimated"])
    for gap in snap.gaps:
        gaps.append([gap.index, gap.count, gap.estimated])
    events = wb.create_sheet("Events")
    events.append(["index", "time_s", "kind", "data"])
    rate = reader.rec.sample_rate_hz
    for event in snap.events:
        events.append([event.index, event.index / rate, event.kind, as_text(event.data)])


def _discard(wb: Workbook) -> None:
    """Close an unsaved write-only workbook and delete its sheets' temporary files now.

    openpyxl would otherwise keep them (as large as the data) until the program exits.
    """
    for ws in wb.worksheets:
        if not ws.closed:
            with contextlib.suppress(OSError, ValueError):  # its temporary file may be on a full disk
                ws.close()
        writer = getattr(ws, "_writer", None)
        if writer is not None:
            writer.cleanup()


def _data_sheets(wb: Workbook, reader: ChunkReader, options: ExportOptions, title: str = "Data") -> None:
    names = header(reader.rec.channels, options)
    units = options.unit_channels(reader.rec.channels)
    per_sheet = EXCEL_MAX_ROWS - 1
    sheet, room, number = None, 0, 0
    for chunk in reader:
        values = np.column_stack([chunk.volts, *[s.value(chunk.volts[:, c]) for c, s in units]])
        rows = [[t, *v] for t, v in zip(chunk.times.tolist(), values.tolist(), strict=True)]
        while rows:
            if room == 0:
                number += 1
                sheet = wb.create_sheet(title if number == 1 else f"{title} {number}")
                sheet.append(names)
                room = per_sheet
            assert sheet is not None
            take, rows = rows[:room], rows[room:]
            for row in take:
                sheet.append(row)
            room -= len(take)


def _legacy_sheet(wb: Workbook, reader: ChunkReader) -> None:
    chunks = list(reader)
    sheet = wb.create_sheet("Data")
    sheet.append([LEGACY_TITLE])
    sheet.append([None] + [int(i) for c in chunks for i in c.index.tolist()])
    for ch in range(reader.rec.channels):
        sheet.append([LEGACY_CHANNEL.format(ch)] + [v for c in chunks for v in c.volts[:, ch].tolist()])
