"""A day-long recording: 2 channels × 1,000 samples/s, simulated as fast as possible, into a session.

Records up to ``--samples`` (default 172.8 million: 24 hours) and reports the recording rate, the
session file's size, the peak memory of the process (goal: under 300 MB whatever the length),
the time to reopen the session and draw the whole recording's overview in the (offscreen) plot
(goal: under 2 s), and export times for 1 million samples to xlsx, txt, csv and mat.

Usage: ``python benchmarks/bench_long_recording.py [--samples 172800000] [--folder DIR]``
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import tempfile
import time
from pathlib import Path

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
os.environ["GYROSOFT_CONFIG_DIR"] = tempfile.mkdtemp(prefix="gyrosoft-bench-")
os.environ["GYROSOFT_DATA_DIR"] = os.environ["GYROSOFT_CONFIG_DIR"]

from gyrosoft.acquisition.engine import Engine
from gyrosoft.acquisition.sim_model import SimParams
from gyrosoft.acquisition.simulator import SimulatorDevice
from gyrosoft.settings import AcquisitionSettings
from gyrosoft.storage.export import export_recording
from gyrosoft.storage.session import Session

CHANNELS, RATE = 2, 1000.0


def peak_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def record(path: Path, samples: int) -> dict:
    settings = AcquisitionSettings(
        step_ms=1000, points=int(RATE), channels=CHANNELS, length_s=samples / CHANNELS / RATE
    )
    session = Session.create(path)
    writer = session.new_recording("Day")
    engine = Engine(SimulatorDevice(SimParams(seed=1, pace="fast")), settings, writer)
    start = time.perf_counter()
    engine.start()
    engine.wait()
    seconds = time.perf_counter() - start
    session.close()
    rows = writer.n_samples
    return {
        "samples": rows * CHANNELS,
        "seconds": round(seconds, 1),
        "samples_per_s": round(rows * CHANNELS / seconds),
        "file_mb": round(path.stat().st_size / 1e6, 1),
        "bytes_per_sample": round(path.stat().st_size / (rows * CHANNELS), 3),
        "peak_rss_mb_after_recording": round(peak_mb(), 1),
    }


def reopen_and_draw(path: Path) -> dict:
    from gyrosoft.ui.app import make_application
    from gyrosoft.ui.plots import LivePlots

    app = make_application()
    plots = LivePlots()
    plots.resize(1280, 700)
    plots.show()
    app.processEvents()
    start = time.perf_counter()
    session = Session.open(path)
    rec = session.recording(session.recordings()[0].id)
    plots.set_source(rec, rec.sample_rate_hz, rec.conversion, rec.channels)
    app.processEvents()
    seconds = time.perf_counter() - start
    drawn = plots.points_drawn()
    zoom_start = time.perf_counter()
    plots.plots[0].setXRange(43200.0, 43210.0, padding=0)  # 10 s at noon: raw samples from the file
    plots.redraw()
    app.processEvents()
    zoom = time.perf_counter() - zoom_start
    session.close()
    return {
        "reopen_and_draw_s": round(seconds, 3),
        "points_drawn": drawn,
        "zoom_to_10_s_s": round(zoom, 3),
        "peak_rss_mb_after_drawing": round(peak_mb(), 1),
    }


def exports(folder: Path) -> dict:
    path = folder / "million.gyro"
    record(path, 1_000_000)
    session = Session.open(path)
    rec = session.recording(session.recordings()[0].id)
    times = {}
    for suffix in (".xlsx", ".txt", ".csv", ".mat"):
        start = time.perf_counter()
        out = export_recording(rec, folder / f"million{suffix}")
        times[suffix.lstrip(".")] = {
            "seconds": round(time.perf_counter() - start, 2),
            "mb": round(out.stat().st_size / 1e6, 1),
        }
    session.close()
    return times


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=172_800_000)
    parser.add_argument(
        "--folder", type=Path, default=None, help="where to write (default: a temporary folder)"
    )
    args = parser.parse_args()
    folder = args.folder or Path(tempfile.mkdtemp(prefix="gyrosoft-long-"))
    result = {"platform": platform.platform(), "cores": os.cpu_count(), "folder": str(folder)}
    result["recording"] = record(folder / "day.gyro", args.samples)
    result["reopen"] = reopen_and_draw(folder / "day.gyro")
    result["exports_1m_samples"] = exports(folder)
    r, o = result["recording"], result["reopen"]
    peak = max(r["peak_rss_mb_after_recording"], o["peak_rss_mb_after_drawing"])
    print(
        f"recorded {r['samples']:,} samples in {r['seconds']} s: {r['samples_per_s'] / 1e6:.2f} M samples/s"
    )
    print(f"session file: {r['file_mb']} MB ({r['bytes_per_sample']} bytes a sample)")
    print(f"peak memory: {peak} MB -> {'goal met' if peak < 300 else 'goal MISSED'} (< 300 MB)")
    verdict = "goal met" if o["reopen_and_draw_s"] < 2 else "goal MISSED"
    drawn = f"{o['reopen_and_draw_s']} s ({o['points_drawn']} points)"
    print(f"reopen and draw the overview: {drawn} -> {verdict} (< 2 s)")
    print(f"zoom to 10 s at noon: {o['zoom_to_10_s_s']} s")
    for fmt, e in result["exports_1m_samples"].items():
        print(f"export 1 M samples to {fmt}: {e['seconds']} s, {e['mb']} MB")
    print(json.dumps(result))


if __name__ == "__main__":
    main()
