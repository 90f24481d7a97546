"""File → Lab report…: the report of the open session, built off the window's thread.

The document is built in a job (the noise analyses it may compute take seconds); it reads the
session through its own read-only connection, so a recording going on is not disturbed. Its
text is translated in the context ``Report`` (QCoreApplication.translate is thread-safe). The
PDF is then painted on the GUI thread, as Qt's painting of fonts and SVG is meant to be.
"""

from __future__ import annotations

from pathlib import Path

from PySide6.QtCore import QCoreApplication, QLocale

from gyrosoft.report.build import build_report
from gyrosoft.report.document import Report
from gyrosoft.report.html import write_html
from gyrosoft.report.sections import CONTEXT
from gyrosoft.report.sources import report_data
from gyrosoft.storage.session import Session, SessionError
from gyrosoft.studies.progress import Cancelled
from gyrosoft.ui.jobs import Cancelled as CancelRequested
from gyrosoft.ui.jobs import JobCancelled, JobError, Progress, Work
from gyrosoft.ui.report_pdf import write_report_pdf


def translate(text: str, context: str = CONTEXT) -> str:
    return QCoreApplication.translate(context, text)


def report_work(session_path: Path, out: Path, channel: int = 0) -> Work:
    """The job: the report of the session at *session_path*; HTML is written here too."""

    language = QLocale().bcp47Name()  # read here, on the GUI thread

    def work(progress: Progress, cancelled: CancelRequested) -> Report:
        try:
            session = Session.open(session_path, read_only=True)
        except SessionError as exc:
            raise JobError(exc.message) from None
        try:
            report = build_report(report_data(session, channel, progress, cancelled), translate)
        except Cancelled:
            raise JobCancelled() from None
        finally:
            session.close()
        if out.suffix.lower() != ".pdf":
            write_html(report, out, language)
        return report

    return work


def finish(report: Report, out: Path) -> None:
    """On the GUI thread: the PDF painted (HTML is already written). Raises OSError."""
    if out.suffix.lower() == ".pdf":
        write_report_pdf(report, out)
