"""The firmware in a slowed-clock model of the Pico: the fastest sample periods it keeps.

Runs resources/firmware/timing.py (the script a user runs on a real board) under MicroPython's
Unix port (the ``micropython`` command of the test extra), on a clock that runs ``factor`` times
faster than real time, so that the interpreter here is as slow as on a 125 MHz RP2040.

The factor: a pure-Python table CRC costs 7–15 µs per byte on the RP2040 at 125 MHz (issue 12's
review of the rp2 port; an estimate, not a measurement on a board); the same loop is timed here
(the fastest of 15 runs) and the factor is 15 µs divided by its cost per byte, the slow end, so
the model errs on the slow side. What the model leaves out: the USB writes' cost (frames go to a
null link, as in timing.py on the board) and the ADC's 2 µs conversion (the model's read_u16 is
a Python call, itself costlier than the board's C call plus conversion). The machine is shared:
the OS's pre-emptions are cut out of the clock (counted as ``clamped``), the rest makes the model
slower still.

Usage: ``python benchmarks/bench_firmware_model.py [--seconds 2] [--check] [--trials 10]
[--path dma|fallback|both] [--limits US,US] [--factor F]`` (seconds of board time per trial;
``--check``: only the shortest periods CONF accepts, ``--trials`` trials each, streamed that long;
``--path``: the DMA path (ModelDma: the ADC and DMA at the hardware's rate), the fallback
(read_u16 in Python at each slot) or both; ``--limits``: per-sample and per-conversion µs to try
instead of CONF's; ``--factor``: a fixed slow-down factor, since the calibration itself varies
with the load)
"""

from __future__ import annotations

import argparse
import os
import platform
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FIRMWARE = ROOT / "resources" / "firmware"
BOARD_CRC_US_PER_BYTE = 15  # the slow end of issue 12's 7-15 us per byte

CALIBRATION = """
import time, gyrolink
buf = bytearray(1000)
table = gyrolink.CRC_TABLE
def crc(c, b, s, e):
    for i in range(s, e):
        c = ((c << 8) & 0xFFFF) ^ table[(c >> 8) ^ b[i]]
    return c
best = 10**9
for _ in range(15):
    t = time.ticks_us()
    crc(0xFFFF, buf, 0, 1000)
    best = min(best, time.ticks_diff(time.ticks_us(), t))
print(best)
"""


def micropython() -> str:
    beside = Path(sys.executable).with_name("micropython")
    return str(beside) if beside.exists() else "micropython"


def run(script: str, show: bool = False) -> str:
    with tempfile.NamedTemporaryFile("w", suffix=".py", delete=False) as handle:
        handle.write(script)
    try:
        env = {**os.environ, "MICROPYPATH": str(FIRMWARE)}
        command = [micropython(), handle.name]
        done = subprocess.run(command, env=env, capture_output=not show, text=True, check=True)
    finally:
        os.unlink(handle.name)
    return done.stdout


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=2.0)
    parser.add_argument("--check", action="store_true", help="only the shortest periods CONF accepts")
    parser.add_argument("--factor", type=int, help="the slow-down factor, instead of calibrating it here")
    parser.add_argument("--trials", type=int, default=10, help="trials per setting with --check")
    parser.add_argument("--path", choices=("dma", "fallback", "both"), default="both")
    parser.add_argument("--limits", help="with --check: 'US_PER_SAMPLE,US_PER_CONVERSION' instead of CONF's")
    args = parser.parse_args()
    limits = None
    if args.limits:
        try:
            limits = tuple(int(part) for part in args.limits.split(","))
        except ValueError:
            parser.error(f"--limits: two whole numbers of us, e.g. 1600,90 (got {args.limits!r})")
        if len(limits) != 2:
            parser.error(f"--limits: two whole numbers of us, e.g. 1600,90 (got {args.limits!r})")
    us_per_kb = int(run(CALIBRATION))
    factor = args.factor or max(1, round(BOARD_CRC_US_PER_BYTE * 1000 / us_per_kb))
    print(f"machine: {platform.machine()} {platform.processor() or ''}, load {os.getloadavg()[0]:.1f}")
    here = us_per_kb / 1000
    print(f"table CRC here: {here:.3f} us/byte; factor {factor} (board: {BOARD_CRC_US_PER_BYTE} us/byte)")
    duration = int(args.seconds * 1e6)
    sys.stdout.flush()
    paths = {"dma": (True,), "fallback": (False,), "both": (True, False)}[args.path]
    for dma in paths:
        if args.check:
            options = f"what=timing.check, repeat={args.trials}, limits={limits!r}"
        else:
            options = "what=timing.report"
        script = f"import timing\ntiming.model({factor}, duration_us={duration}, dma={dma}, {options})\n"
        run(script, show=True)  # printed as it comes


if __name__ == "__main__":
    main()
