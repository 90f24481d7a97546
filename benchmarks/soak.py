"""A soak: a long recording with the window open, exports and `info` against it every minute.

4 channels × 25,000 samples/s from the simulator (paced in real time) into the window's session,
the window open (offscreen) and drawing; every ``--every`` seconds a ``gyrosoft export`` of the
last minute to .mat and a ``gyrosoft info`` of the session, each a separate process reading the
file being written, as a user would run them. Printed every minute: samples recorded, samples
lost (the engine's count, the gaps' sum, and what the clock says is due), the window process's
memory (RSS) and where it is (:func:`memory_parts`), and the session file's size; at the end a
JSON summary with the RSS trend (MB per hour, a least-squares slope over the second half) and
whether every export and info succeeded.

Goal (issue 11): nothing lost, memory flat, over 2 hours. Usage:
``python benchmarks/soak.py [--minutes 120] [--every 60]``
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
os.environ["GYROSOFT_CONFIG_DIR"] = tempfile.mkdtemp(prefix="gyrosoft-soak-")
os.environ["GYROSOFT_DATA_DIR"] = os.environ["GYROSOFT_CONFIG_DIR"]

import numpy as np
from PySide6.QtCore import QTimer

from gyrosoft.settings import AcquisitionSettings, SettingsFile
from gyrosoft.ui.app import make_application
from gyrosoft.ui.main_window import MainWindow

CHANNELS, RATE_HZ = 4, 25_000.0
FOLDER = Path(os.environ["GYROSOFT_DATA_DIR"])


def rss_mb() -> float:
    """The process's resident memory now (Linux /proc; elsewhere the peak, from resource)."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    except OSError:
        pass
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def memory_parts(window: MainWindow) -> dict[str, float]:
    """Where the memory is, for tracing a trend: the display's envelope levels, SQLite's own
    allocations (all connections in the process), and the C heap's bytes in use and free (the
    free part is fragmentation the RSS still counts). Linux with glibc; empty elsewhere."""
    parts: dict[str, float] = {}
    ring = window.engine.ring
    if ring is not None:
        parts["levels_mb"] = round(ring.levels.nbytes / 1e6, 2)
    try:
        import _sqlite3
        import ctypes

        used = ctypes.CDLL(_sqlite3.__file__).sqlite3_memory_used
        used.restype = ctypes.c_int64
        parts["sqlite_mb"] = round(used() / 1e6, 2)

        fields = "arena ordblks smblks hblks hblkhd usmblks fsmblks uordblks fordblks keepcost"

        class MallInfo2(ctypes.Structure):
            _fields_ = [(name, ctypes.c_size_t) for name in fields.split(" ")]

        libc = ctypes.CDLL("libc.so.6")
        libc.mallinfo2.restype = MallInfo2
        info = libc.mallinfo2()
        parts["heap_in_use_mb"] = round(info.uordblks / 1e6, 1)
        parts["heap_free_mb"] = round(info.fordblks / 1e6, 1)
        parts["mmapped_mb"] = round(info.hblkhd / 1e6, 1)
    except (OSError, AttributeError):
        pass
    return parts


def gyrosoft(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "gyrosoft", *args], capture_output=True, text=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--minutes", type=float, default=120.0, help="how long to record (default 120)")
    parser.add_argument("--every", type=float, default=60.0, help="seconds between export+info (default 60)")
    options = parser.parse_args()

    app = make_application([sys.argv[0]])
    window = MainWindow(device_spec="sim:seed=1", settings_file=SettingsFile(FOLDER / "settings.json"))
    window.apply_settings(AcquisitionSettings(step_ms=100, points=2_500, channels=CHANNELS, length_s=0))
    assert window.settings.sample_rate_hz == RATE_HZ
    window.resize(1280, 800)
    window.show()
    session_path = window.sessions.session.path
    rows: list[dict] = []
    failures: list[str] = []
    workers: list[threading.Thread] = []
    t0 = [0.0]

    def sample() -> None:
        """Note the counters now; run the export and info beside the window, not in its thread."""
        status, rec = window.engine.status(), window.recording
        row = {
            "minute": round((time.monotonic() - t0[0]) / 60, 2),
            "samples_recorded_per_channel": status.samples_recorded,
            "samples_due_by_clock": round(status.elapsed_s * RATE_HZ),
            "samples_lost": status.samples_lost,
            "gaps_lost": rec.samples_lost,
            "rss_mb": round(rss_mb(), 1),
            "session_mb": round(session_path.stat().st_size / 1e6, 1),
            **memory_parts(window),
        }
        rows.append(row)
        worker = threading.Thread(target=export_and_info, args=(row, status.samples_recorded / RATE_HZ))
        workers.append(worker)
        worker.start()

    def export_and_info(row: dict, elapsed: float) -> None:
        out = FOLDER / f"last-minute-{row['minute']}.mat"
        started = time.monotonic()
        exported = gyrosoft(
            "export", str(session_path), str(out), "--recording", "1",
            "--from", f"{max(0.0, elapsed - options.every):.3f}", "--to", f"{elapsed:.3f}",
        )  # fmt: skip
        info = gyrosoft("info", str(session_path))
        row["export_and_info_s"] = round(time.monotonic() - started, 2)
        for name, result in (("export", exported), ("info", info)):
            if result.returncode != 0:
                failures.append(f"{row['minute']} min: {name}: {result.stderr.strip()}")
        out.unlink(missing_ok=True)
        print(json.dumps(row), flush=True)

    def begin() -> None:
        t0[0] = time.monotonic()
        window.action_start.trigger()
        ticker.start()
        stopper.start()

    def end() -> None:
        ticker.stop()
        sample()
        window.action_stop.trigger()
        window.engine.wait(10.0)
        app.exit(0)

    ticker = QTimer(interval=round(options.every * 1000))
    ticker.timeout.connect(sample)
    stopper = QTimer(singleShot=True, interval=round(options.minutes * 60_000))
    stopper.timeout.connect(end)
    QTimer.singleShot(500, begin)
    app.exec()
    app.processEvents()
    for worker in workers:
        worker.join()
    window.close()

    second_half = rows[len(rows) // 2 :]
    slope = 0.0
    if len(second_half) >= 2:
        hours = np.array([r["minute"] for r in second_half]) / 60
        slope = float(np.polyfit(hours, [r["rss_mb"] for r in second_half], 1)[0])
    last = rows[-1]
    summary = {
        "minutes": options.minutes,
        "channels": CHANNELS,
        "rate_per_channel_hz": RATE_HZ,
        "samples_recorded_per_channel": last["samples_recorded_per_channel"],
        "samples_lost": max(last["samples_lost"], last["gaps_lost"]),
        "rss_mb_first_last": [rows[0]["rss_mb"], last["rss_mb"]],
        "rss_mb_max": max(r["rss_mb"] for r in rows),
        "rss_trend_mb_per_hour_second_half": round(slope, 1),
        "session_mb": last["session_mb"],
        "exports_and_infos": len(rows),
        "failures": failures,
        "cpu_cores": os.cpu_count(),
        "platform": platform.platform(),
    }
    print(json.dumps(summary, indent=1))


if __name__ == "__main__":
    main()
