"""Starting the GUI."""

from __future__ import annotations

import sys

from PySide6.QtWidgets import QApplication

from gyrosoft import __version__
from gyrosoft.ui.icons import app_icon


def make_application(argv: list[str] | None = None) -> QApplication:
    app = QApplication.instance() or QApplication(argv if argv is not None else sys.argv[:1])
    app.setApplicationName("Gyrosoft")
    app.setOrganizationName("Gyrosoft")
    app.setApplicationVersion(__version__)
    app.setWindowIcon(app_icon())
    return app  # type: ignore[return-value]


def run_gui(device_spec: str | None = None) -> int:
    app = make_application()
    from gyrosoft.ui.main_window import MainWindow

    window = MainWindow(device_spec=device_spec)
    window.show()
    return app.exec()
