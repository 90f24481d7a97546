"""Starting the GUI."""

from __future__ import annotations

import os
import sys
from pathlib import Path

from PySide6.QtCore import QTimer
from PySide6.QtWidgets import QApplication

from gyrosoft import __version__
from gyrosoft.report.document import Translate
from gyrosoft.ui import report_flow
from gyrosoft.ui.gui_gc import collect_on_gui_thread
from gyrosoft.ui.icons import app_icon
from gyrosoft.ui.language import TRANSLATIONS
from gyrosoft.ui.main_window import MainWindow
from gyrosoft.ui.platform_check import xcb_problem
from gyrosoft.ui.report_pdf import write_report_pdf
from gyrosoft.ui.smoke_run import SmokeRun


def make_application(argv: list[str] | None = None) -> QApplication:
    app = QApplication.instance() or QApplication(argv if argv is not None else sys.argv[:1])
    app.setApplicationName("Gyrosoft")
    app.setOrganizationName("Gyrosoft")
    app.setApplicationVersion(__version__)
    app.setWindowIcon(app_icon())
    collect_on_gui_thread(app)
    return app  # type: ignore[return-value]


def no_display_reason() -> str | None:
    """Why a window cannot be shown here, or None. Qt itself would abort with a cryptic message."""
    platform = os.environ.get("QT_QPA_PLATFORM", "")
    if platform and platform != "xcb":
        return None  # the user chose a platform (offscreen, vnc, wayland …): trust it
    if not sys.platform.startswith("linux"):
        return None  # Windows and macOS: Qt brings what its platform plugin needs
    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        return (
            "gyrosoft: no display (neither DISPLAY nor WAYLAND_DISPLAY is set), so the window cannot open. "
            "Run it on a desktop, over ssh -X, or under xvfb-run; the headless commands work anywhere "
            "(gyrosoft --help)."
        )
    if os.environ.get("DISPLAY"):  # with an X display Qt may take X11 (xcb), GNOME on Wayland included
        return xcb_problem()
    return None


def run_gui(device_spec: str | None = None, smoke_test: Path | None = None) -> int:
    """The window until the operator quits; with *smoke_test*, the built program's self-check
    instead (see :mod:`gyrosoft.ui.smoke_run`), on the simulator unless *device_spec* says."""
    reason = no_display_reason()
    if reason:
        print(reason, file=sys.stderr)
        return 1
    app = make_application()
    if smoke_test is not None:
        window = MainWindow(device_spec=device_spec or "sim")
        window.show()
        run = SmokeRun(window, smoke_test)
        QTimer.singleShot(0, run.start)
        app.exec()
        return 1 if run.exit_code is None else run.exit_code
    window = MainWindow(device_spec=device_spec)
    window.show()
    return app.exec()


def windowless_application() -> None:
    """A windowless Qt (the offscreen platform, unless the user chose one) when none runs yet. It
    is a QApplication, as the window's would be, so that a window may still open in this process."""
    if QApplication.instance() is None:
        os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
        make_application()


def report_pdf(report, path) -> None:
    """``gyrosoft report --out x.pdf``: paint *report* with Qt's PDF writer."""
    windowless_application()
    write_report_pdf(report, path)


def report_translator(code: str) -> Translate | None:
    """``gyrosoft report --language uk``: the report's texts in *code*, through the translators
    the window would install (the application's, for the rest of the process); None when this
    installation lacks the compiled translation."""
    windowless_application()
    return report_flow.translate if TRANSLATIONS.install(code) else None
