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
from gyrosoft.i18n import Message
from gyrosoft.storage.chunks import ChunkReader, ExportCancelled, ExportError, ExportOptions, Progress
from gyrosoft.storage.csv_export import write_csv
from gyrosoft.storage.mat_export import write_mat
from gyrosoft.storage.output_check import OutputError, check_output, reason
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
            f"{path.name}: unknown export format {path.suffix or '(no extension)'!r}; "
            f"use one of {', '.join(sorted(writers()))}"
        )
    if rec.info is None or rec.n_samples == 0:
        raise ExportError(f"{path.name}: the recording holds no samples yet")
    try:
        check_output(path)
    except OutputError as exc:
        raise _carrying(ExportError(str(exc)), exc.message) from None
    if options.legacy_layout and path.suffix.lower() != ".xlsx":
        raise ExportError(f"{path.name}: the old program's layout is offered for .xlsx only")
    if options.bom and path.suffix.lower() != ".csv":
        raise ExportError(f"{path.name}: a byte order mark is offered for .csv only")
    reader = ChunkReader(rec, progress, cancel, rows=rows)
    if reader.total == 0:
        raise ExportError(f"{path.name}: the span chosen holds no samples")
    try:
        writer(reader, path, options)
    except FileInUseError as exc:  # taken by another program during the export
        raise _carrying(ExportError(str(exc)), exc.message) from None
    except OSError as exc:
        raise ExportError(f"{path}: cannot be written: {reason(exc)}") from None
    return path


def _carrying(error: ExportError, message: Message | None) -> ExportError:
    """*error* with the translatable sentence it was made from, for the window."""
    if message is not None:
        error.message = message
    return error
