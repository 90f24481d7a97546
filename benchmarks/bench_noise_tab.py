"""Does the window stay responsive while the Spectra & noise tab analyses 10⁷ samples?

The offscreen main window (1280×800) records ``--samples`` samples (10⁷ by default) of one
channel from the simulator at fast pace into its session, at 100 S/s (27.8 hours of data). Then,
with the Spectra & noise tab shown, a separate 10 ms precise timer notes how late each timeout
arrives against when it was due:

1. idle, for ``IDLE_S`` seconds (the baseline, in the same process);
2. while the tab analyses the whole recording — reading it from the session, statistics, ACF,
   Welch PSD, periodogram (left out at this length), the six models fitted twice, the shaping
   filter, the Allan deviation at octave τ, the result written into the session — and then
   draws it and simulates the chosen model's component (task 14).

Goal: 99th percentile of the lateness ≤ 50 ms while analysing (what a user feels as lag). The
event loop runs under ``app.exec()``. Usage:
``python benchmarks/bench_noise_tab.py [--samples 10000000] [--taus octave|dense]``. Exits 0
even when the goal is missed; the figures are printed as lines and as one JSON line.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import shutil
import sys
import tempfile
import time
from pathlib import Path

os.environ["QT_QPA_PLATFORM"] = "offscreen"
CONFIG_DIR = os.environ["GYROSOFT_CONFIG_DIR"] = tempfile.mkdtemp(prefix="gyrosoft-bench-")
os.environ["GYROSOFT_DATA_DIR"] = CONFIG_DIR  # its scratch session too

import numpy as np
import PySide6
from latency import LatencyProbe, percentiles_ms
from PySide6.QtCore import QTimer, qVersion

from gyrosoft.acquisition.engine import State
from gyrosoft.settings import AcquisitionSettings, SettingsFile
from gyrosoft.ui.app import make_application
from gyrosoft.ui.main_window import MainWindow

RATE_HZ = 100.0
PROBE_MS = 10
IDLE_S = 3.0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=10_000_000)
    parser.add_argument("--taus", choices=("octave", "dense"), default="octave")
    args = parser.parse_args()

    app = make_application([sys.argv[0]])
    window = MainWindow(
        device_spec="sim:seed=1,pace=fast", settings_file=SettingsFile(Path(CONFIG_DIR, "settings.json"))
    )
    window.apply_settings(
        AcquisitionSettings(step_ms=500, points=50, channels=1, length_s=args.samples / RATE_HZ)
    )
    window.resize(1280, 800)
    window.show()
    tab = window.noise_tab
    tab.form.taus.setCurrentIndex(tab.form.taus.findData(args.taus))

    probe = LatencyProbe(PROBE_MS)
    t: dict[str, float] = {}
    idle: list[float] = []
    done = {"result": False, "simulation": False}

    def recorded(state: State, _message: str) -> None:
        if state is State.FINISHED and "recorded" not in t:
            t["recorded"] = time.perf_counter() - t["record_start"]
            window.tabs.setCurrentWidget(tab)
            QTimer.singleShot(500, begin_idle)

    def begin_idle() -> None:
        t["idle_wall"] = time.perf_counter()
        probe.start()
        QTimer.singleShot(round(IDLE_S * 1000), begin)

    def begin() -> None:
        t["idle_wall"] = time.perf_counter() - t["idle_wall"]
        idle.extend(probe.take())
        t["analysis_start"] = time.perf_counter()
        window.workspace.set_span(None)  # the whole recording
        tab.analyse()

    def shown(what: str) -> None:
        if "analysis_start" not in t or done[what]:
            return
        done[what] = True
        t[what] = time.perf_counter() - t["analysis_start"]
        if all(done.values()):
            probe.stop()
            app.exit(0)

    window.acquisition.state_changed.connect(recorded)
    tab.result_shown.connect(lambda _r: shown("result"))
    tab.simulation_shown.connect(lambda: shown("simulation"))
    t["record_start"] = time.perf_counter()
    QTimer.singleShot(300, window.start)
    app.exec()

    r = tab.result
    lateness = probe.take()
    busy, base = percentiles_ms(lateness), percentiles_ms(idle)
    goal = busy["p99"] <= 50
    out = {
        "samples": r.data.samples_in_span,
        "taus": args.taus,
        "record_s": round(t["recorded"], 2),
        "analysis_to_result_s": round(t["result"], 2),
        "analysis_to_simulation_s": round(t["simulation"], 2),
        "latency_ms": busy,
        "probes": len(lateness),
        "idle_latency_ms": base,
        "idle_probes": len(idle),
        "p99_ratio_to_idle": round(busy["p99"] / max(base["p99"], 1e-3), 1),
        "goal_p99<=50ms": goal,
        "best": r.best,
        "platform": platform.platform(),
        "cpu_cores": os.cpu_count(),
        "python": platform.python_version(),
        "pyside6": PySide6.__version__,
        "qt": qVersion(),
        "numpy": np.__version__,
    }
    print(
        f"{out['samples']:,} samples at {RATE_HZ:g} S/s ({args.taus} τ) on {out['platform']}, "
        f"{out['cpu_cores']} cores; Python {out['python']}, PySide6 {out['pyside6']} (Qt {out['qt']})\n"
        f"  recorded into the session in {out['record_s']} s\n"
        f"  analysis: result shown after {out['analysis_to_result_s']} s, simulation (task 14) after "
        f"{out['analysis_to_simulation_s']} s; chosen model {out['best']}\n"
        f"  event-loop lateness while analysing: median {busy['p50']} ms, p99 {busy['p99']} ms, "
        f"max {busy['p100']} ms ({len(lateness)} probes) -> {'goal met' if goal else 'goal MISSED'} "
        f"(p99 ≤ 50 ms)\n"
        f"  idle baseline ({IDLE_S:g} s, same process): median {base['p50']} ms, p99 {base['p99']} ms "
        f"(analysing/idle p99: {out['p99_ratio_to_idle']}×)"
    )
    print(json.dumps(out))
    window.close()
    shutil.rmtree(CONFIG_DIR, ignore_errors=True)


if __name__ == "__main__":
    main()
