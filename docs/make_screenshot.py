"""Takes docs/screenshot-main-window.png: the main window while acquiring from the simulator.

Run: ``python docs/make_screenshot.py`` (offscreen; no display needed). The operator's scene:
two channels at 100 S/s, the head turned from position 1 (+1 g) to 3 (0 g) to 2 (−1 g).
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

OUT = Path(__file__).resolve().parent / "screenshot-main-window.png"


def run_for(app, seconds: float) -> None:
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        app.processEvents()
        time.sleep(0.005)


def main() -> int:
    app = make_application()
    window = MainWindow(device_spec="sim:seed=2010")
    window.apply_settings(AcquisitionSettings(step_ms=500, points=50, channels=2))
    window.resize(1280, 800)
    window.show()
    window.action_start.trigger()
    for delta in (90.0, 180.0):
        run_for(app, 4.0)
        window.head_panel.set_angles(0.0, delta)
    run_for(app, 4.0)
    window.grab().save(str(OUT))
    window.action_stop.trigger()
    run_for(app, 0.5)
    window.close()
    print(OUT)
    return 0


if __name__ == "__main__":
    sys.exit(main())
