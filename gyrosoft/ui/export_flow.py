"""Exporting from the window: the dialog, and the work the job runner does with it.

The writing runs as a job (:mod:`gyrosoft.ui.jobs`) with a progress dialog whose Cancel sets a
flag the writer checks between chunks. A cancelled or failed export leaves no file behind (see
:mod:`gyrosoft.storage.atomic`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path

from PySide6.QtCore import QCoreApplication, QLocale
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QDialog,
    QDialogButtonBox,
    QFileDialog,
    QFormLayout,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QPushButton,
    QVBoxLayout,
    QWidget,
)

from gyrosoft.acquisition.recording import RecordingView
from gyrosoft.i18n import QT_TRANSLATE_NOOP
from gyrosoft.storage.export import ExportCancelled, ExportError, ExportOptions, export_recording
from gyrosoft.storage.output_check import OutputError, check_output
from gyrosoft.storage.session_workbook import write_session_workbook
from gyrosoft.ui.jobs import Cancelled, JobCancelled, JobError, Progress
from gyrosoft.ui.language import fill, translated


@dataclass(frozen=True)
class ExportRequest:
    path: Path
    options: ExportOptions
    open_after: bool
    rows: tuple[int, int] | None = None  # a span of rows, or None for the whole recording
    span_s: tuple[float, float] | None = None  # the span asked for, in seconds (turned into rows)
    whole_session: bool = False  # xlsx: every recording of the session, a sheet each, and a summary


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
        recordings_in_session: int = 1,
        decimal: str | None = None,
        bom: bool | None = None,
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
                fill(self.tr("Only the span shown in the plot: {0:.6g} … {1:.6g} s"), *view_span)
            )
        self.only_span.setVisible(view_span is not None)
        self.what = QComboBox(objectName="export_what")
        self.what.addItem(self.tr("This recording"), False)
        self.what.addItem(
            fill(
                self.tr("The whole session: {0} recordings, a sheet each, and a summary"),
                recordings_in_session,
            ),
            True,
        )
        self.what.currentIndexChanged.connect(self._on_what)
        self.decimal = QComboBox(objectName="export_decimal")
        self.decimal.addItem(self.tr("Point: 0.994 (English Excel, numpy, MATLAB)"), ".")
        self.decimal.addItem(self.tr("Comma: 0,994 (Ukrainian and Russian Excel)"), ",")
        wanted = decimal if decimal in (".", ",") else QLocale().decimalPoint()
        self.decimal.setCurrentIndex(1 if wanted == "," else 0)
        # Excel reads a CSV without a byte order mark as the Windows code page: Cyrillic garbled.
        self.encoding = QComboBox(objectName="export_encoding")
        self.encoding.addItem(self.tr("UTF-8 with BOM (for Excel: Cyrillic reads right)"), True)
        self.encoding.addItem(self.tr("UTF-8 without BOM (for pandas, numpy, MATLAB)"), False)
        self.encoding.setCurrentIndex(0 if bom is None or bom else 1)
        self.problem = QLabel(objectName="export_problem", wordWrap=True)
        self.problem.setStyleSheet("color: #b00020")
        self.problem.hide()
        self.open_after = QCheckBox(self.tr("Open the file when done"), objectName="export_open_after")
        self.open_after.setChecked(open_after)
        form = QFormLayout()
        form.addRow(self.tr("File:"), row)
        if self.excel:
            if recordings_in_session > 1:
                form.addRow(self.tr("What:"), self.what)
            form.addRow(self.tr("Layout:"), self.layout_choice)
        else:
            form.addRow(self.tr("Format:"), self.format)
            form.addRow(self.tr("Decimal mark:"), self.decimal)
            form.addRow(self.tr("Encoding:"), self.encoding)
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
        layout.addWidget(self.problem)
        layout.addWidget(self.buttons)
        self.resize(560, self.sizeHint().height())
        self.encoding.setEnabled(self.suffix == ".csv")
        self._revalidate()

    def accept(self) -> None:
        """Export only to a file that can be written: a name Windows takes, a file no other
        program (Excel) holds open; else say why here, and let the user choose again."""
        try:
            check_output(self.request().path)
        except OutputError as exc:
            self.problem.setText(translated(exc.message) if exc.message is not None else str(exc))
            self.problem.show()
            return
        super().accept()

    def _on_what(self) -> None:
        whole = bool(self.what.currentData())
        self.layout_choice.setEnabled(not whole)
        self.only_span.setEnabled(not whole)
        if whole:
            self.layout_choice.setCurrentIndex(0)
            self.only_span.setChecked(False)

    @property
    def suffix(self) -> str:
        return ".xlsx" if self.excel else self.format.currentData()

    def _on_format(self) -> None:
        self.encoding.setEnabled(self.suffix == ".csv")
        path = Path(self.path.text().strip())
        if path.name:
            self.path.setText(str(path.with_suffix(self.suffix)))

    def _browse(self) -> None:
        pattern = self.tr("Excel workbook (*.xlsx)") if self.excel else self.format.currentText()
        name, _ = QFileDialog.getSaveFileName(self, self.windowTitle(), self.path.text(), pattern)
        if name:
            self.path.setText(name)

    def _revalidate(self) -> None:
        self.problem.hide()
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
        whole = self.excel and bool(self.what.currentData())
        span = self.view_span if self.only_span.isChecked() and not whole else None
        decimal = "." if self.excel else self.decimal.currentData()
        bom = path.suffix.lower() == ".csv" and bool(self.encoding.currentData())
        return ExportRequest(
            path,
            ExportOptions(legacy_layout=legacy and not whole, decimal=decimal, bom=bom),
            self.open_after.isChecked(),
            span_s=span,
            whole_session=whole,
        )


class _Cancel:
    """The writers' cancel flag (an Event's ``is_set``), asked of the job's ``cancelled``."""

    def __init__(self, cancelled: Cancelled) -> None:
        self.is_set = cancelled


def export_work(
    recordings: list[RecordingView], request: ExportRequest, channels: tuple = ()
) -> Callable[[Progress, Cancelled], str]:
    """The job that writes *request*: one recording, or the whole session's workbook."""
    request = replace(request, options=replace(request.options, channels=tuple(channels)))

    def work(progress: Progress, cancelled: Cancelled) -> str:
        def step(done: int, total: int) -> None:
            progress(done / max(1, total))

        try:
            if request.whole_session:
                write_session_workbook(recordings, request.path, request.options, step, _Cancel(cancelled))
            else:
                export_recording(
                    recordings[0], request.path, request.options, step, _Cancel(cancelled), rows=request.rows
                )
        except ExportCancelled:
            raise JobCancelled() from None
        except ExportError as exc:
            raise JobError(exc.message) from None
        return str(request.path)

    return work
