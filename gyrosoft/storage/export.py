"""Exporting a recording: choose the writer by extension, report progress, allow cancel.

Writers stream the recording in chunks (:mod:`gyrosoft.storage.chunks`) and write through
:func:`atomic_output`, so a failed or cancelled export leaves nothing under the final name (and
an existing file there untouched).
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from pathlib import Path

from gyrosoft.acquisition.recording import RecordingView
from gyrosoft.files.in_use import FileInUseError
from gyrosoft.i18n import QT_TRANSLATE_NOOP
from gyrosoft.storage.chunks import ChunkReader, ExportCancelled, ExportError, ExportOptions, Progress
from gyrosoft.storage.csv_export import write_csv
from gyrosoft.storage.mat_export import write_mat
from gyrosoft.storage.output_check import CANNOT_WRITE, OutputError, check_output, reason_message
from gyrosoft.storage.text_export import write_text
from gyrosoft.storage.xlsx_export import write_xlsx

__all__ = ["ExportCancelled", "ExportError", "ExportOptions", "export_recording", "writers"]

WRITERS: dict[str, Callable[..., None]] = {
    ".xlsx": write_xlsx,
    ".txt": write_text,
    ".tsv": write_text,
    ".csv": write_csv,
    ".mat": write_mat,
}


def writers() -> dict[str, Callable[..., None]]:
    return dict(WRITERS)


def export_recording(
    rec: RecordingView,
    path: Path | str,
    options: ExportOptions = ExportOptions(),
    progress: Progress | None = None,
    cancel: threading.Event | None = None,
    rows: tuple[int, int] | None = None,
) -> Path:
    """Write *rec* (or its rows r0 … r1 − 1) to *path*, the format chosen by its extension."""
    path = Path(path)
    writer = writers().get(path.suffix.lower())
    if writer is None:
        raise ExportError(
            QT_TRANSLATE_NOOP("Export", "{file}: unknown export format {suffix!r}; use one of {known}"),
            file=path.name,
            suffix=path.suffix or "(no extension)",
            known=", ".join(sorted(writers())),
        )
    if rec.info is None or rec.n_samples == 0:
        raise ExportError(
            QT_TRANSLATE_NOOP("Export", "{file}: the recording holds no samples yet"), file=path.name
        )
    try:
        check_output(path)
    except OutputError as exc:
        raise ExportError(exc.message) from None
    if options.legacy_layout and path.suffix.lower() != ".xlsx":
        raise ExportError(
            QT_TRANSLATE_NOOP("Export", "{file}: the old program's layout is offered for .xlsx only"),
            file=path.name,
        )
    if options.bom and path.suffix.lower() != ".csv":
        raise ExportError(
            QT_TRANSLATE_NOOP("Export", "{file}: a byte order mark is offered for .csv only"), file=path.name
        )
    reader = ChunkReader(rec, progress, cancel, rows=rows)
    if reader.total == 0:
        raise ExportError(
            QT_TRANSLATE_NOOP("Export", "{file}: the span chosen holds no samples"), file=path.name
        )
    try:
        writer(reader, path, options)
    except FileInUseError as exc:  # taken by another program during the export
        raise ExportError(exc.message) from None
    except OSError as exc:
        raise ExportError(CANNOT_WRITE, file=path, reason=reason_message(exc)) from None
    return path
