"""Takes the Spectra & noise tab's pictures for the user guide, offscreen.

Run: ``python docs/make_noise_screenshots.py``. The operator's scene: ten minutes of the
simulated AT-1104 at 100 S/s, channel 0 shown in g, analysed whole. Writes

- ``screenshot-noise-window.png``: the window on the tab's Spectrum page (1280×800);
- ``screenshot-noise-plots.png``: the tab's six pages side by side, two to a row.
"""

from __future__ import annotations

import os
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
os.environ["GYROSOFT_CONFIG_DIR"] = tempfile.mkdtemp(prefix="gyrosoft-shot-")
os.environ["GYROSOFT_DATA_DIR"] = os.environ["GYROSOFT_CONFIG_DIR"]  # its scratch session too

from PySide6.QtCore import QPoint
from PySide6.QtGui import QColor, QPainter, QPixmap

from gyrosoft.channels import in_g
from gyrosoft.settings import AcquisitionSettings
from gyrosoft.ui.app import make_application
from gyrosoft.ui.main_window import MainWindow

HERE = Path(__file__).resolve().parent
PAGE = (1000, 640)  # each page of the tiled picture


def wait_for(app, condition, seconds: float = 60.0) -> None:
    end = time.monotonic() + seconds
    while not condition():
        if time.monotonic() > end:
            raise SystemExit("timed out")
        app.processEvents()
        time.sleep(0.005)


def settle(app, seconds: float = 0.4) -> None:
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        app.processEvents()
        time.sleep(0.005)


def main() -> int:
    app = make_application()
    window = MainWindow(device_spec="sim:seed=2011,pace=fast")
    window.apply_settings(AcquisitionSettings(step_ms=500, points=50, channels=2, length_s=600))
    specs = window.workspace.channels
    window.apply_channels((in_g(specs[0]), *specs[1:]))
    window.resize(1280, 800)
    window.show()
    window.start()
    wait_for(app, lambda: not window.running and not window.workspace.live and window.recording.n_samples)
    tab = window.noise_tab
    window.tabs.setCurrentWidget(tab)
    window.workspace.set_span(None)
    tab.analyse()
    wait_for(app, lambda: tab.result is not None and "simulated" in tab.sim_view.status.text())
    tab.views.setCurrentWidget(tab.psd_view)
    settle(app)
    window.grab().save(str(HERE / "screenshot-noise-window.png"))

    # The pages, each at a comfortable size, tiled.
    views = tab.views
    views.setParent(None)
    views.resize(*PAGE)
    views.show()
    pages = []
    for i in range(views.count()):
        views.setCurrentIndex(i)
        settle(app)
        pages.append(views.grab())
    columns, gap = 2, 8
    rows = -(-len(pages) // columns)
    sheet = QPixmap(columns * PAGE[0] + (columns - 1) * gap, rows * PAGE[1] + (rows - 1) * gap)
    sheet.fill(QColor("#d0d0d0"))
    painter = QPainter(sheet)
    for i, page in enumerate(pages):
        r, c = divmod(i, columns)
        painter.drawPixmap(QPoint(c * (PAGE[0] + gap), r * (PAGE[1] + gap)), page)
    painter.end()
    sheet.save(str(HERE / "screenshot-noise-plots.png"))
    views.close()
    window.close()
    print(HERE / "screenshot-noise-window.png", HERE / "screenshot-noise-plots.png", sep="\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
