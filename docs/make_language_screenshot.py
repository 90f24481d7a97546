"""Takes the main window's screenshot in Ukrainian, while acquiring from the simulator.

Run: ``python docs/make_language_screenshot.py`` (offscreen; no display needed). Another
language: ``python docs/make_language_screenshot.py ru``.

- ``screenshot-main-window-uk.png`` (1280×800): the operator's scene of
  ``make_screenshot.py`` — two channels at 100 S/s (the AT-1104 in g, its temperature in °C),
  the head turned from position 1 to 3 to 2, the cursors on the last position and its
  statistics below — with every menu, tab, dock and number in Ukrainian (decimal comma).
"""

from __future__ import annotations

import os
import sys
import tempfile
import time
from pathlib import Path

LANGUAGE = sys.argv[1] if len(sys.argv) > 1 else "uk"
os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
os.environ["GYROSOFT_CONFIG_DIR"] = tempfile.mkdtemp(prefix="gyrosoft-shot-")
os.environ["GYROSOFT_DATA_DIR"] = os.environ["GYROSOFT_CONFIG_DIR"]  # its scratch session too
os.environ["GYROSOFT_LANGUAGE"] = LANGUAGE  # a fresh settings file: the window starts in it

from gyrosoft.channels import in_celsius, in_g
from gyrosoft.settings import AcquisitionSettings
from gyrosoft.ui.app import make_application
from gyrosoft.ui.main_window import MainWindow

DOCS = Path(__file__).resolve().parent


def run_for(app, seconds: float) -> None:
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        app.processEvents()
        time.sleep(0.005)


def operator_scene(app) -> Path:
    window = MainWindow(device_spec="sim:seed=2010")
    window.apply_settings(AcquisitionSettings(step_ms=500, points=50, channels=2))
    specs = window.workspace.channels
    window.apply_channels((in_g(specs[0]), in_celsius(specs[1])))
    window.resize(1280, 800)
    window.show()
    window.action_start.trigger()
    for delta in (90.0, 180.0):
        run_for(app, 4.0)
        window.head_panel.set_angles(0.0, delta)
    run_for(app, 4.0)
    t_end = window.recording.n_samples / window.recording.sample_rate_hz
    window.plots.set_cursors((t_end - 3.0, t_end - 0.2))
    window.action_cursors.setChecked(True)
    run_for(app, 0.6)
    out = DOCS / f"screenshot-main-window-{LANGUAGE}.png"
    window.grab().save(str(out))
    window.action_stop.trigger()
    run_for(app, 0.5)
    window.close()
    return out


def main() -> int:
    print(operator_scene(make_application()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
