"""Live acquisition benchmark: does the real GUI keep up with 100,000 samples/s?

The offscreen main window (1280×800) records from the real-time-paced simulator at 4 channels ×
25,000 samples/s (or ``--channels 8``: 8 × 12,500) for ``--seconds`` (30 by default) while its
30 Hz display timer draws, with what an operator has on: the two cursors and their statistics
(updated live), and a marker per head turn (the simulated head is turned every 5 s). We check:

* no data lost: nothing reported lost, every sample the device released is in the recording,
  and the recording's indices run 0 … n−1 without a hole;
* display updates per second (``MainWindow.frames`` / duration), goal ≥ 30;
* GUI event-loop latency: a separate 10 ms precise timer notes how late each timeout arrives
  against when it was due; goal: 99th percentile ≤ 50 ms (what a user feels as lag);
* CPU use of the process (all threads: the worker, the session writer and the window) as a
  percentage of one core; goal ≤ 50 %; and the GUI thread's own CPU time per display update,
  which does not depend on how many updates a loaded machine lets through.

The view is "All data" (the default), or with ``--follow S`` the latest S seconds (the time axis
then moves with every frame).

A baseline of the same figures with the window shown but idle, for ``IDLE_S`` seconds before
the acquisition, in the same process, is printed beside them with the ratio of the two: on a
shared machine the ratio says more than the absolute figure.

The event loop runs under ``app.exec()`` (a busy ``processEvents`` loop would distort the
latency). Usage: ``python benchmarks/bench_acquisition.py [--seconds 30] [--channels 4|8]
[--follow S]``. Exits 0 even when a goal is missed; the result is printed as readable lines and
as one JSON line.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import shutil
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

os.environ["QT_QPA_PLATFORM"] = "offscreen"
CONFIG_DIR = os.environ["GYROSOFT_CONFIG_DIR"] = tempfile.mkdtemp(prefix="gyrosoft-bench-")
os.environ["GYROSOFT_DATA_DIR"] = CONFIG_DIR  # its scratch session too

import numpy as np
import pyqtgraph
import PySide6
from latency import LatencyProbe, percentiles_ms
from PySide6.QtCore import Qt, QTimer, qVersion

from gyrosoft.settings import AcquisitionSettings, SettingsFile
from gyrosoft.ui.app import make_application
from gyrosoft.ui.main_window import MainWindow

TOTAL_RATE_HZ = 100_000.0  # samples/s in all channels together
TURN_EVERY_S = 5.0
PROBE_MS = 10
IDLE_S = 3.0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=30.0, help="how long to record (default 30)")
    parser.add_argument(
        "--channels", type=int, default=4, choices=(4, 8), help="4 × 25 kS/s or 8 × 12.5 kS/s"
    )
    parser.add_argument(
        "--follow",
        type=float,
        default=0.0,
        metavar="S",
        help="follow the latest S seconds (the time axis moves every frame) instead of all data",
    )
    args = parser.parse_args()
    seconds, channels = args.seconds, args.channels
    rate_hz = TOTAL_RATE_HZ / channels

    app = make_application([sys.argv[0]])
    window = MainWindow(
        device_spec="sim:seed=1", settings_file=SettingsFile(Path(CONFIG_DIR, "settings.json"))
    )
    window.apply_settings(
        AcquisitionSettings(step_ms=500, points=round(rate_hz / 2), channels=channels, length_s=0)
    )
    assert window.settings.sample_rate_hz == rate_hz
    if args.follow:
        window.plots.apply_axes(replace(window.plots.axes, x_mode="follow", x_window_s=args.follow))
    window.resize(1280, 800)
    window.show()

    probe = LatencyProbe(PROBE_MS)
    t: dict[str, float] = {}  # wall and CPU seconds, frames drawn, whether the engine ended

    idle: list[float] = []

    def begin_idle() -> None:
        t["idle_wall"], t["idle_cpu"] = time.perf_counter(), time.process_time()
        probe.start()
        QTimer.singleShot(round(IDLE_S * 1000), begin)

    def begin() -> None:
        t["idle_wall"] = time.perf_counter() - t["idle_wall"]
        t["idle_cpu"] = time.process_time() - t["idle_cpu"]
        idle.extend(probe.take())
        stopper.start()
        t["wall"], t["cpu"], t["gui_cpu"] = time.perf_counter(), time.process_time(), time.thread_time()
        window.action_start.trigger()
        turner.start()
        QTimer.singleShot(1000, lambda: window.plots.set_cursors(window.plots.cursors_in_view()))

    turns = [0]

    def turn() -> None:  # the head to the next factory position: a marker each time
        turns[0] += 1
        window.head_panel.set_angles(0.0, (0.0, 180.0, 90.0, 270.0)[turns[0] % 4])

    turner = QTimer(timerType=Qt.TimerType.PreciseTimer, interval=round(TURN_EVERY_S * 1000))
    turner.timeout.connect(turn)

    def end() -> None:
        try:
            t["wall"], t["cpu"] = time.perf_counter() - t["wall"], time.process_time() - t["cpu"]
            t["gui_cpu"] = time.thread_time() - t["gui_cpu"]
            t["rss_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024  # before the checks
            t["frames"] = window.frames
            t["markers"] = len(window.plots.markers())
            t["readout_n"] = window.readout.stats.n if window.readout.stats is not None else 0
            turner.stop()
            probe.stop()
            window.action_stop.trigger()
            t["ended"] = window.engine is not None and window.engine.wait(10.0)
        finally:
            app.exit(0)  # not quit(): in Qt 6 that also closes the window, asking to discard

    # A precise timer: a coarse one may be 5 % off, 1.5 s in 30 s.
    stopper = QTimer(timerType=Qt.TimerType.PreciseTimer, singleShot=True, interval=round(seconds * 1000))
    stopper.timeout.connect(end)
    QTimer.singleShot(500, begin_idle)  # let the window lay itself out first
    app.exec()
    app.processEvents()  # deliver the engine's final state change

    engine, rec = window.engine, window.recording
    assert engine is not None and rec is not None and t["ended"], "the engine did not finish"
    status, n = engine.status(), rec.n_samples
    released = engine.device._next  # samples the simulator handed out (private: the ground truth)
    # Checked a million rows at a time: reading 15 M rows at once would itself take 600 MB.
    contiguous = all(
        np.array_equal(rec.rows(a, min(a + 1_000_000, n))[0], np.arange(a, min(a + 1_000_000, n)))
        for a in range(0, n, 1_000_000)
    )
    lost = max(status.samples_lost, rec.samples_lost)
    lateness = probe.take()
    p50, p99, pmax = percentiles_ms(lateness).values()
    fps = round(t["frames"] / t["wall"], 2)
    i50, i99 = percentiles_ms(idle, (50, 99)).values()
    idle_cpu = round(100 * t["idle_cpu"] / t["idle_wall"], 1)
    goals = {
        "no_loss": lost == 0 and contiguous and n == released == status.samples_recorded,
        "frames_per_s>=30": fps >= 30,
        "latency_p99<=50ms": p99 <= 50,
        "cpu<=50%": 100 * t["cpu"] / t["wall"] <= 50,
    }
    v = {k: "goal met" if ok else "goal MISSED" for k, ok in goals.items()}
    r = dict(seconds=round(t["wall"], 3), channels=channels, rate_per_channel_hz=rate_hz)
    r |= dict(view=f"follow {args.follow:g} s" if args.follow else "all data")
    r |= dict(samples_recorded_per_channel=n, samples_released_by_device=released)
    r |= dict(samples_due_by_clock=round(status.elapsed_s * rate_hz), samples_lost=lost)
    r |= dict(indices_contiguous=contiguous, frames=int(t["frames"]), frames_per_s=fps)
    r |= dict(markers=t["markers"], head_turns=turns[0], readout_samples=t["readout_n"])
    r |= dict(latency_ms={"p50": p50, "p99": p99, "max": pmax}, latency_probes=len(lateness))
    r |= dict(idle_latency_ms={"p50": i50, "p99": i99}, idle_cpu_percent_of_one_core=idle_cpu)
    r |= dict(latency_p99_ratio_to_idle=round(p99 / max(i99, 1e-3), 1))
    r |= dict(cpu_percent_of_one_core=round(100 * t["cpu"] / t["wall"], 1), cpu_cores=os.cpu_count())
    r |= dict(gui_thread_cpu_ms_per_update=round(1000 * t["gui_cpu"] / max(1, t["frames"]), 2))
    r |= dict(max_rss_mb=round(t["rss_mb"], 1))
    r |= dict(python=platform.python_version(), pyside6=PySide6.__version__, qt=qVersion())
    r |= dict(pyqtgraph=pyqtgraph.__version__, numpy=np.__version__, platform=platform.platform())
    r |= dict(goals_met=goals)
    print(
        f"{r['seconds']} s at {channels} ch × {rate_hz:,.0f} S/s ({r['view']}) on {r['platform']}, "
        f"{r['cpu_cores']} cores\n"
        f"  Python {r['python']}, PySide6 {r['pyside6']} (Qt {r['qt']}), pyqtgraph {r['pyqtgraph']}, "
        f"numpy {r['numpy']}\n"
        f"  samples per channel: {n:,} recorded, {released:,} released by the device, "
        f"{r['samples_due_by_clock']:,} due by the clock; lost {lost:,}; indices contiguous 0…n−1: "
        f"{contiguous} -> {v['no_loss']} (no loss)\n"
        f"  display updates: {r['frames']} = {fps:.2f}/s -> {v['frames_per_s>=30']} (≥ 30/s)\n"
        f"  event-loop latency: median {p50:.2f} ms, p99 {p99:.2f} ms, max {pmax:.2f} ms "
        f"({len(lateness)} probes) -> {v['latency_p99<=50ms']} (p99 ≤ 50 ms)\n"
        f"  idle baseline ({IDLE_S:g} s, same process): latency median {i50:.2f} ms, p99 {i99:.2f} ms "
        f"(acquiring/idle p99: {r['latency_p99_ratio_to_idle']}×); CPU {idle_cpu}% of one core\n"
        f"  with cursors and live statistics ({r['readout_samples']:,} samples between them at the end), "
        f"{r['markers']} markers for {turns[0]} head turns\n"
        f"  CPU: {r['cpu_percent_of_one_core']}% of one core -> {v['cpu<=50%']} (≤ 50 %); "
        f"peak RSS during the run {r['max_rss_mb']} MB\n"
        f"  GUI thread: {r['gui_thread_cpu_ms_per_update']} ms of CPU per display update (all its work: "
        f"drawing, table, statistics, status)"
    )
    print(json.dumps(r))
    window.close()
    shutil.rmtree(CONFIG_DIR, ignore_errors=True)


if __name__ == "__main__":
    main()
