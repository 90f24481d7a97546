"""A session that went through every procedure on the simulator, recorded headlessly."""

from __future__ import annotations

import contextlib
import io

from sim_plans import record_plan, two_tilt_plan

from gyrosoft.cli import main

BANDWIDTH_HZ = (20, 50, 100, 150, 200)


def record(path, device: str, seconds: float, name: str, *extra: str) -> None:
    args = ["record", "--device", device, "--seconds", f"{seconds:g}", "--channels", "1", "--name", name]
    with contextlib.redirect_stdout(io.StringIO()):
        assert main([*args, *extra, "--out", str(path)]) == 0


def noise_record(path, seconds: float = 30.0) -> None:
    """A long record at one position (δ = 90°): the noise and Allan sections' data."""
    device = "sim:pace=fast,seed=99,delta_deg=90"
    record(path, device, seconds, "Noise", "--operator", "I. Petrenko", "--sensor-serial", "AT-0042")


def every_procedure(path) -> None:
    """Positions at two tilts every 90° (the factory four among them, a least-squares plan),
    the generator at five frequencies (2000 samples/s), and the noise record."""
    record_plan(path, two_tilt_plan(90.0), seconds=1.0)
    for i, f in enumerate(BANDWIDTH_HZ):
        device = f"sim:pace=fast,seed={50 + i},delta_deg=90,test_hz={f},test_amp_g=0.1"
        record(path, device, 1.0, f"{f} Hz", "--step-ms", "500", "--points", "1000")
    noise_record(path)
