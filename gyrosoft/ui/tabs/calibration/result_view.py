"""A calibration's result as the operator reads it: a summary, the notes saying what is not
determined and why, the parameter table, the plots, the residuals and the correlations; every
table exported as CSV and the plots saved as PNG or SVG."""

from __future__ import annotations

from PySide6.QtCore import Qt
from PySide6.QtWidgets import (
    QHBoxLayout,
    QLabel,
    QPushButton,
    QSplitter,
    QTabWidget,
    QVBoxLayout,
    QWidget,
)

from gyrosoft.studies.calibration import CalibrationRun
from gyrosoft.ui.language import write_failure_text
from gyrosoft.ui.tabs.calibration import tables
from gyrosoft.ui.tabs.calibration.result_content import ResultText
from gyrosoft.ui.tabs.calibration.result_plots import CalibrationFigure


class ResultView(QWidget):
    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.text = ResultText(self)
        self.run: CalibrationRun | None = None
        self.summary = QLabel(objectName="result_summary")
        self.summary.setWordWrap(True)
        font = self.summary.font()
        font.setBold(True)
        self.summary.setFont(font)
        self.notes = QLabel(objectName="result_notes")
        self.notes.setWordWrap(True)
        self.parameters = tables.make_table("result_parameters")
        self.figure = CalibrationFigure()
        self.residuals = tables.make_table("result_residuals")
        self.correlation = tables.make_table("result_correlation")
        self.views = QTabWidget(objectName="result_views")
        plots = QWidget()
        column = QVBoxLayout(plots)
        column.setContentsMargins(0, 0, 0, 0)
        column.addWidget(self.figure, 1)
        caption = QLabel(self.figure.caption())
        caption.setWordWrap(True)
        column.addWidget(caption)
        self.views.addTab(plots, self.tr("Plots"))
        self.views.addTab(self.residuals, self.tr("Residuals"))
        self.views.addTab(self.correlation, self.tr("Correlations"))
        split = QSplitter(Qt.Orientation.Vertical)
        split.addWidget(self.parameters)
        split.addWidget(self.views)
        split.setStretchFactor(0, 1)
        split.setStretchFactor(1, 3)
        self.split = split
        self.save_picture = QPushButton(self.tr("Save picture…"), objectName="result_save_picture")
        self.export_parameters = QPushButton(self.tr("Export parameters…"), objectName="result_export")
        self.export_residuals = QPushButton(
            self.tr("Export residuals…"), objectName="result_export_residuals"
        )
        self.save_picture.clicked.connect(self._save_picture)
        self.export_parameters.clicked.connect(
            lambda: self._export(self.parameters, "calibration-parameters")
        )
        self.export_residuals.clicked.connect(lambda: self._export(self.residuals, "calibration-residuals"))
        buttons = QHBoxLayout()
        buttons.addStretch(1)
        for button in (self.save_picture, self.export_parameters, self.export_residuals):
            buttons.addWidget(button)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(self.summary)
        layout.addWidget(self.notes)
        layout.addWidget(split, 1)
        layout.addLayout(buttons)
        self.show_run(None, self.tr("No result yet: measure or load positions."))

    def show_run(self, run: CalibrationRun | None, message: str = "") -> None:
        """Show *run*; or, without one, *message* (why there is no result yet)."""
        self.run = run
        self.figure.show_run(run)
        for button in (self.save_picture, self.export_parameters, self.export_residuals):
            button.setEnabled(run is not None)
        if run is None:
            self.summary.setText(message)
            self.notes.setText("")
            for table in (self.parameters, self.residuals, self.correlation):
                tables.fill(table, [], [])
            return
        self.summary.setText(self.text.summary(run))
        notes = self.text.notes(run)
        self.notes.setText("\n".join(f"• {n}" for n in notes))
        tables.fill(
            self.parameters, self.text.headers(), [row.cells() for row in self.text.rows(run)], units=3
        )
        self._fit_parameters()
        res = self.text.residuals(run)
        tables.fill(self.residuals, list(res.headers), res.rows)
        names, matrix = self.text.correlation(run)
        tables.fill(self.correlation, ["", *names], [[n, *row] for n, row in zip(names, matrix, strict=True)])
        self.views.setTabEnabled(2, bool(names))

    def _fit_parameters(self) -> None:
        """The parameter table as tall as its rows (up to twelve), the plots below taking the rest."""
        table = self.parameters
        rows = min(table.rowCount(), 12)
        height = table.horizontalHeader().height() + rows * table.verticalHeader().defaultSectionSize()
        height += 2 * table.frameWidth() + table.horizontalScrollBar().sizeHint().height()
        total = sum(self.split.sizes())
        if total > height:
            self.split.setSizes([height, total - height])

    def parameter(self, quantity: str) -> list[str] | None:
        """The cells of the parameter row named *quantity*, as the CSV has them (for tests)."""
        _, rows = tables.contents(self.parameters)
        return next((row for row in rows if row and row[0] == quantity), None)

    def _save_picture(self) -> None:
        path = tables.ask_picture(self, "calibration.png")
        if path is not None:
            self.save_figure(path)

    def save_figure(self, path) -> None:
        try:
            self.figure.save(path, self.summary.text())
        except OSError as exc:
            tables.warn(
                self, self.tr("Save picture"), write_failure_text(exc, f"{path}: {exc.strerror or exc}")
            )

    def _export(self, table, suggested: str) -> None:
        path = tables.ask_csv(self, f"{suggested}.csv")
        if path is None:
            return
        try:
            tables.write_csv(path, *tables.contents(table))
        except OSError as exc:
            tables.warn(
                self, self.tr("Export the table"), write_failure_text(exc, f"{path}: {exc.strerror or exc}")
            )
