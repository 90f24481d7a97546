"""Exporting from the window: the dialog, and the worker thread that writes the file.

The writing runs in a QThread (the standard wiring: ``moveToThread``, ``finished → quit →
deleteLater``) with a progress dialog whose Cancel sets a flag the writer checks between
chunks. A cancelled or failed export leaves no file behind (see :mod:`gyrosoft.storage.atomic`).
"""

from __future__ import annotations

import threading
from dataclasses import dataclass
from pathlib import Path

from PySide6.QtCore import QCoreApplication, QObject, Qt, QThread, Signal, Slot
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QDialog,
    QDialogButtonBox,
    QFileDialog,
    QFormLayout,
    QHBoxLayout,
    QLineEdit,
    QProgressDialog,
    QPushButton,
    QVBoxLayout,
    QWidget,
)

from gyrosoft.acquisition.recording import RecordingView
from gyrosoft.i18n import QT_TRANSLATE_NOOP
from gyrosoft.storage.export import ExportCancelled, ExportError, ExportOptions, export_recording


@dataclass(frozen=True)
class ExportRequest:
    path: Path
    options: ExportOptions
    open_after: bool
    rows: tuple[int, int] | None = None  # a span of rows, or None for the whole recording
    span_s: tuple[float, float] | None = None  # the span asked for, in seconds (turned into rows)


TEXT_FORMATS = (
    (".txt", QT_TRANSLATE_NOOP("ExportDialog", "Text, tab-separated (*.txt)")),
    (".csv", QT_TRANSLATE_NOOP("ExportDialog", "CSV, comma-separated (*.csv)")),
    (".mat", QT_TRANSLATE_NOOP("ExportDialog", "MATLAB / Octave (*.mat)")),
)


class ExportDialog(QDialog):
    """Where to export, in which format and layout, all or the span in view, and whether to open
    the file afterwards."""

    def __init__(
        self,
        suffix: str,
        suggested: Path,
        legacy: bool,
        open_after: bool,
        view_span: tuple[float, float] | None = None,
        parent: QWidget | None = None,
    ) -> None:
        super().__init__(parent)
        self.setObjectName("export_dialog")
        self.excel = suffix == ".xlsx"
        self.setWindowTitle(self.tr("Export to Excel") if self.excel else self.tr("Export"))
        self.path = QLineEdit(str(suggested), objectName="export_path")
        self.path.textChanged.connect(self._revalidate)
        browse = QPushButton(self.tr("Browse…"), objectName="export_browse")
        browse.clicked.connect(self._browse)
        row = QHBoxLayout()
        row.addWidget(self.path, 1)
        row.addWidget(browse)
        self.format = QComboBox(objectName="export_format")
        for ext, label in TEXT_FORMATS:
            self.format.addItem(QCoreApplication.translate("ExportDialog", label), ext)
        self.format.setCurrentIndex(max(0, self.format.findData(suffix)))
        self.format.currentIndexChanged.connect(self._on_format)
        self.layout_choice = QComboBox(objectName="export_layout")
        self.layout_choice.addItem(self.tr("Time and one column per channel"), False)
        self.layout_choice.addItem(self.tr("Old Gyrosoft: channels in rows (up to 16,383 samples)"), True)
        self.layout_choice.setCurrentIndex(1 if legacy else 0)
        self.view_span = view_span
        self.only_span = QCheckBox(objectName="export_span")
        if view_span is not None:
            self.only_span.setText(
                self.tr("Only the span shown in the plot: {0:.6g} … {1:.6g} s").format(*view_span)
            )
        self.only_span.setVisible(view_span is not None)
        self.open_after = QCheckBox(self.tr("Open the file when done"), objectName="export_open_after")
        self.open_after.setChecked(open_after)
        form = QFormLayout()
        form.addRow(self.tr("File:"), row)
        if self.excel:
            form.addRow(self.tr("Layout:"), self.layout_choice)
        else:
            form.addRow(self.tr("Format:"), self.format)
        form.addRow("", self.only_span)
        form.addRow("", self.open_after)
        self.buttons = QDialogButtonBox(
            QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel
        )
        self.buttons.button(QDialogButtonBox.StandardButton.Ok).setText(self.tr("Export"))
        self.buttons.accepted.connect(self.accept)
        self.buttons.rejected.connect(self.reject)
        layout = QVBoxLayout(self)
        layout.addLayout(form)
        layout.addWidget(self.buttons)
        self.resize(560, self.sizeHint().height())
        self._revalidate()

    @property
    def suffix(self) -> str:
        return ".xlsx" if self.excel else self.format.currentData()

    def _on_format(self) -> None:
        path = Path(self.path.text().strip())
        if path.name:
            self.path.setText(str(path.with_suffix(self.suffix)))

    def _browse(self) -> None:
        pattern = self.tr("Excel workbook (*.xlsx)") if self.excel else self.format.currentText()
        name, _ = QFileDialog.getSaveFileName(self, self.windowTitle(), self.path.text(), pattern)
        if name:
            self.path.setText(name)

    def _revalidate(self) -> None:
        text = self.path.text().strip()
        ok = bool(text) and Path(text).expanduser().parent.is_dir()
        self.buttons.button(QDialogButtonBox.StandardButton.Ok).setEnabled(ok)
        self.path.setToolTip("" if ok else self.tr("Choose a file in an existing folder."))

    def request(self) -> ExportRequest:
        """What to export; ``span_s`` is set when only the span in view is wanted."""
        path = Path(self.path.text().strip()).expanduser()
        allowed = (".xlsx",) if self.excel else (".txt", ".tsv", ".csv", ".mat")
        if path.suffix.lower() not in allowed:
            path = path.with_name(path.name + self.suffix)
        legacy = self.excel and bool(self.layout_choice.currentData())
        span = self.view_span if self.only_span.isChecked() else None
        return ExportRequest(
            path, ExportOptions(legacy_layout=legacy), self.open_after.isChecked(), span_s=span
        )


class ExportWorker(QObject):
    progress = Signal(int, int)
    finished = Signal(str, str, bool)  # path written ("" if none), error message, cancelled

    def __init__(self, recording: RecordingView, request: ExportRequest) -> None:
        super().__init__()
        self.recording = recording
        self.request = request
        self.cancel = threading.Event()

    @Slot()
    def run(self) -> None:
        try:
            path = export_recording(
                self.recording,
                self.request.path,
                self.request.options,
                self.progress.emit,
                self.cancel,
                rows=self.request.rows,
            )
        except ExportCancelled:
            self.finished.emit("", "", True)
        except ExportError as exc:
            self.finished.emit("", str(exc), False)
        except Exception as exc:  # report, never crash the window over an export
            self.finished.emit("", f"{self.request.path.name}: {exc!r}", False)
        else:
            self.finished.emit(str(path), "", False)


class ExportJob(QObject):
    """One export running in its own thread, with a progress dialog."""

    done = Signal(str, str, bool)  # as ExportWorker.finished

    def __init__(self, recording: RecordingView, request: ExportRequest, parent: QWidget) -> None:
        super().__init__(parent)
        self.request = request
        self.recording = recording
        self._thread = QThread(self)
        self.worker = ExportWorker(recording, request)
        self.worker.moveToThread(self._thread)
        self.dialog = QProgressDialog(
            self.tr("Writing {0}…").format(request.path.name), self.tr("Cancel"), 0, 1000, parent
        )
        self.dialog.setObjectName("export_progress")
        # Not modal: Stop and the dividing head must stay usable while a long export runs.
        self.dialog.setWindowModality(Qt.WindowModality.NonModal)
        self.dialog.setMinimumDuration(300)
        self.dialog.canceled.connect(self.worker.cancel.set)
        self._thread.started.connect(self.worker.run)
        self.worker.progress.connect(self._on_progress)
        self.worker.finished.connect(self._on_finished)
        self.worker.finished.connect(self._thread.quit)
        self.worker.finished.connect(self.worker.deleteLater)
        self._thread.finished.connect(self._thread.deleteLater)

    def start(self) -> None:
        self._thread.start()

    def cancel_and_wait(self) -> None:
        """Used when the window closes: stop writing (the partial file is removed) and wait."""
        self.worker.cancel.set()
        self._thread.wait()

    def _on_progress(self, done: int, total: int) -> None:
        self.dialog.setValue(int(1000 * done / max(1, total)))

    def _on_finished(self, path: str, error: str, cancelled: bool) -> None:
        self.dialog.reset()
        self.dialog.deleteLater()
        self.done.emit(path, error, cancelled)
