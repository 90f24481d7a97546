"""The whole session in one workbook: a summary sheet, then a sheet of samples per recording.

The summary has a row per recording — its name, the head's angles h and δ, the number of
samples, and each channel's mean and standard deviation (in volts, and in the channel's unit
when it has one) — ready for the calibration tab and for the lab's own macros, which read one
table of positions. The statistics are computed from the same rows that are written, in one
pass, so the summary and the sheets cannot disagree.
"""

from __future__ import annotations

import re
import threading
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from openpyxl import Workbook

from gyrosoft.acquisition.recording import RecordingView, head_angles
from gyrosoft.analysis.levels import CodeStats, StatsAccumulator
from gyrosoft.i18n import QT_TRANSLATE_NOOP
from gyrosoft.storage.atomic import atomic_output
from gyrosoft.storage.chunks import ChunkReader, ExportCancelled, ExportError, ExportOptions
from gyrosoft.storage.metadata import as_text
from gyrosoft.storage.xlsx_export import EXCEL_MAX_ROWS, _discard, header

SUMMARY = "Summary"
MAX_SHEET_NAME = 31  # Excel's limit


@dataclass(frozen=True)
class RecordingStats:
    """One row of the summary: a recording's angles and its channels' statistics in volts."""

    name: str
    h_deg: float | None
    delta_deg: float | None
    n: int
    mean_v: tuple[float, ...]
    std_v: tuple[float, ...]


def volts_stats(rec: RecordingView, stats: CodeStats) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """Mean and standard deviation in volts of statistics taken in codes (or volts)."""
    conv = rec.conversion
    lsb = conv.lsb_volts
    mean = conv.to_volts(np.asarray(stats.mean))
    if lsb is None:  # a recording held as volts: its "codes" are volts already
        return tuple(float(v) for v in stats.mean), tuple(float(v) for v in stats.std)
    return tuple(float(v) for v in mean), tuple(float(v) * lsb for v in stats.std)


def write_session_workbook(
    recordings: list[RecordingView],
    path: Path,
    options: ExportOptions = ExportOptions(),
    progress: Callable[[int, int], None] | None = None,
    cancel: threading.Event | None = None,
) -> list[RecordingStats]:
    """Write *recordings* to one workbook at *path*; returns the summary's rows."""
    path = Path(path)
    if not recordings:
        raise ExportError(
            QT_TRANSLATE_NOOP("Export", "{file}: the session holds no recordings"), file=path.name
        )
    if not path.parent.is_dir():
        raise ExportError(
            QT_TRANSLATE_NOOP("Export", "{file}: the folder {folder} does not exist"),
            file=path,
            folder=path.parent,
        )
    total = sum(r.n_samples for r in recordings)
    done = 0
    wb = Workbook(write_only=True)
    summary_sheet = wb.create_sheet(SUMMARY)
    rows: list[RecordingStats] = []
    names: set[str] = {SUMMARY, "Metadata"}
    meta_rows: list[list] = []
    try:
        for number, rec in enumerate(recordings, start=1):
            if rec.info is None or rec.n_samples == 0:
                continue

            def step(d: int, _t: int, base=done) -> None:
                if progress is not None:
                    progress(base + d, total)

            reader = ChunkReader(rec, step, cancel)
            title = _sheet_name(f"{number} {rec.name}".strip(), names)
            stats = _data_sheet(wb, reader, options, title)
            done += reader.total
            angles = head_angles(reader.snapshot.events)
            mean_v, std_v = volts_stats(rec, stats)
            rows.append(RecordingStats(rec.name or title, *(angles or (None, None)), stats.n, mean_v, std_v))
            for key, value in reader.metadata(options):
                number_like = isinstance(value, (int, float)) and not isinstance(value, bool)
                meta_rows.append([title, key, value if number_like else as_text(value)])
        if not rows:
            raise ExportError(
                QT_TRANSLATE_NOOP("Export", "{file}: no recording of the session holds samples"),
                file=path.name,
            )
        _summary(summary_sheet, rows, options)
        meta = wb.create_sheet("Metadata")
        meta.append(["sheet", "key", "value"])
        for row in meta_rows:
            meta.append(row)
    except BaseException:
        _discard(wb)
        raise
    if cancel is not None and cancel.is_set():
        _discard(wb)
        raise ExportCancelled()
    try:
        with atomic_output(path) as tmp:
            wb.save(tmp)
    except OSError as exc:
        raise ExportError(
            QT_TRANSLATE_NOOP("Export", "{file}: {reason}"), file=path, reason=exc.strerror or exc
        ) from exc
    return rows


def _summary(sheet, rows: list[RecordingStats], options: ExportOptions) -> None:
    channels = max(len(r.mean_v) for r in rows)
    specs = options.channels
    head = ["Recording", "h, deg", "δ, deg", "n"]
    for c in range(channels):
        name = specs[c].name if c < len(specs) else f"Channel {c}"
        head += [f"mean {name}, V", f"std {name}, V"]
    units = [(c, s) for c, s in options.unit_channels(channels)]
    for _c, spec in units:
        head += [f"mean {spec.name}, {spec.unit}", f"std {spec.name}, {spec.unit}"]
    sheet.append(head)
    for r in rows:
        line: list = [r.name, r.h_deg, r.delta_deg, r.n]
        for c in range(channels):
            line += [r.mean_v[c], r.std_v[c]] if c < len(r.mean_v) else [None, None]
        for c, spec in units:
            ok = c < len(r.mean_v)
            line += [float(spec.value(r.mean_v[c])), abs(spec.scale) * r.std_v[c]] if ok else [None, None]
        sheet.append([None if isinstance(v, float) and not np.isfinite(v) else v for v in line])


def _data_sheet(wb: Workbook, reader: ChunkReader, options: ExportOptions, title: str) -> CodeStats:
    """The recording's samples on sheet *title* (continued on "title 2" … past Excel's rows);
    returns their statistics, taken from the very rows written."""
    names = header(reader.rec.channels, options)
    units = options.unit_channels(reader.rec.channels)
    sheet, room, part = None, 0, 0
    acc = StatsAccumulator()
    for chunk in reader:
        acc.add(chunk.codes if chunk.codes is not None else chunk.volts)
        values = np.column_stack([chunk.volts, *[s.value(chunk.volts[:, c]) for c, s in units]])
        rows = [[t, *v] for t, v in zip(chunk.times.tolist(), values.tolist(), strict=True)]
        while rows:
            if room == 0:
                part += 1
                sheet = wb.create_sheet(title if part == 1 else _sheet_name(f"{title} {part}", set()))
                sheet.append(names)
                room = EXCEL_MAX_ROWS - 1
            take, rows = rows[:room], rows[room:]
            for row in take:
                sheet.append(row)
            room -= len(take)
    stats = acc.result()
    assert stats is not None  # the caller skips recordings without samples
    return stats


def _sheet_name(wanted: str, taken: set[str]) -> str:
    """A valid, unique sheet name: Excel forbids []:*?/\\ and allows 31 characters."""
    base = re.sub(r"[\[\]:*?/\\]", "_", wanted).strip("'") or "Recording"
    name, k = base[:MAX_SHEET_NAME], 2
    while name in taken:
        suffix = f" ({k})"
        name, k = base[: MAX_SHEET_NAME - len(suffix)] + suffix, k + 1
    taken.add(name)
    return name
