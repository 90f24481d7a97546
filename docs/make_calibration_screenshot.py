"""Takes docs/screenshot-calibration.png: the calibration tab after a least-squares plan.

Run: ``python docs/make_calibration_screenshot.py`` (offscreen; no display needed). The plan: δ
every 30° at the tilts 0° and 45° on the simulator (fast pace, so it records in seconds), five
measurements of one Step (100 ms of 100 points) per position; the tab shows what the plan
determines, the estimates, the residual of every position and U against a.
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

from gyrosoft.settings import AcquisitionSettings
from gyrosoft.ui.app import make_application
from gyrosoft.ui.main_window import MainWindow

OUT = Path(__file__).resolve().parent / "screenshot-calibration.png"
SIZE = (1600, 1080)


def run_until(app, done, seconds: float) -> None:
    end = time.monotonic() + seconds
    while not done() and time.monotonic() < end:
        app.processEvents()
        time.sleep(0.005)


def main() -> int:
    app = make_application()
    # No seed: each position's recording gets noise of its own (a seed repeats one noise record).
    window = MainWindow(device_spec="sim:pace=fast")
    window.apply_settings(AcquisitionSettings(step_ms=100, points=100, channels=2))
    window.resize(*SIZE)
    window.show()
    window.tabs.setCurrentWidget(window.calibration_tab)
    page = window.calibration_tab.positions
    page.plan_box.set_kind("least_squares")
    page.plan_box.settle.setValue(0.0)
    page.start_plan()
    run_until(app, lambda: not page.sequencer.active and page.stored_box.count() > 0, 60.0)
    page.table.selectRow(len(page.positions) - 1)
    run_until(app, lambda: False, 1.0)  # the plots settle their ranges
    window.grab().save(str(OUT))
    window.close()
    print(OUT)
    return 0


if __name__ == "__main__":
    sys.exit(main())
