"""Smoke test of the built program (dist/gyrosoft/), outside the regular test suite.

    python packaging/smoke_test.py [dist/gyrosoft]

It runs the frozen executable as a user would, each step in a fresh temporary folder for its
settings, sessions and numba cache (the user's own are never touched), and checks what comes out:

1. ``gyrosoft --version`` prints the version;
2. ``gyrosoft --smoke-test OUT.xlsx`` with QT_QPA_PLATFORM=offscreen: the window opens, records
   one second from the simulator, writes it as .xlsx and exits 0 (gyrosoft/ui/smoke_run.py);
   and again on an X server under xvfb-run, where it is installed (Linux);
3. ``gyrosoft record`` writes a 60 s still record from the simulator;
4. ``gyrosoft allan`` on it, three times: compiling the Allan sums and caching them in the user's
   cache folder, loading them from there, and (Linux) with the cache folder unwritable, where
   the sums are compiled in the process instead — the same JSON each time;
5. ``gyrosoft allan`` on a missing file exits 1 with one line on stderr, not a traceback.

It needs only Python's standard library. Exit status 0 when every step passed.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
WINDOWS = sys.platform == "win32"
STEP_TIMEOUT_S = 300  # the first Allan call compiles for seconds; a hung program fails the step


def project_version() -> str:
    text = (ROOT / "gyrosoft" / "__init__.py").read_text(encoding="utf-8")
    return re.search(r'__version__ = "([^"]+)"', text).group(1)


class Smoke:
    def __init__(self, folder: Path, scratch: Path) -> None:
        # On Windows the window is gyrosoft.exe (no console, so no output); the commands are
        # gyrosoft-cli.exe. On Linux gyrosoft is both.
        self.window_exe = folder / ("gyrosoft.exe" if WINDOWS else "gyrosoft")
        self.cli_exe = folder / ("gyrosoft-cli.exe" if WINDOWS else "gyrosoft")
        self.scratch = scratch
        self.failures: list[str] = []

    def env(self, name: str, cache: Path | None = None) -> dict[str, str]:
        home = self.scratch / name
        env = {
            **os.environ,
            "QT_QPA_PLATFORM": "offscreen",
            "GYROSOFT_CONFIG_DIR": str(home / "config"),
            "GYROSOFT_DATA_DIR": str(home / "data"),
        }
        if cache is not None:  # numba's user-wide cache folder on Linux (XDG); Windows asks the system
            env["XDG_CACHE_HOME"] = str(cache)
        return env

    def run(self, title: str, exe: Path, args: list[str], env: dict[str, str]) -> subprocess.CompletedProcess:
        started = time.monotonic()
        try:
            result = subprocess.run(
                [str(exe), *args],
                env=env,
                cwd=self.scratch,  # numba resolves the frozen module's file name from here (README)
                capture_output=True,
                text=True,
                timeout=STEP_TIMEOUT_S,
            )
        except subprocess.TimeoutExpired:
            result = subprocess.CompletedProcess([str(exe), *args], -1, "", f"timed out ({STEP_TIMEOUT_S} s)")
        result.seconds = time.monotonic() - started
        print(f"\n== {title}: exit {result.returncode} in {result.seconds:.1f} s")
        for stream, text in (("stdout", result.stdout), ("stderr", result.stderr)):
            lines = text.strip().splitlines()
            for line in lines[:6]:
                print(f"   {stream}: {line[:160]}")
            if len(lines) > 6:
                print(f"   {stream}: … ({len(lines) - 6} more lines)")
        return result

    def check(self, condition: bool, what: str) -> None:
        print(f"   {'ok  ' if condition else 'FAIL'} {what}")
        if not condition:
            self.failures.append(what)

    def version(self) -> None:
        result = self.run("version", self.cli_exe, ["--version"], self.env("version"))
        expected = f"gyrosoft {project_version()}"
        self.check(result.returncode == 0 and result.stdout.strip() == expected, f"prints {expected!r}")

    def window(self, xvfb: str | None = None) -> None:
        """The window's self-check offscreen, or with *xvfb* (xvfb-run's path) on an X server:
        Qt's X11 plugin and the xcb libraries the build bundled."""
        name = "x11" if xvfb else "window"
        target = self.scratch / f"{name}.xlsx"
        env = self.env(name)
        exe, args = self.window_exe, ["--smoke-test", str(target)]
        if xvfb:
            del env["QT_QPA_PLATFORM"]
            exe, args = Path(xvfb), ["-a", str(self.window_exe), *args]
        title = "window on X11 (xvfb-run)" if xvfb else "window: record 1 s, write .xlsx"
        result = self.run(title, exe, args, env)
        self.check(result.returncode == 0, "exit status 0")
        found = re.search(r"icon, firmware and (\d+) compiled translations found", result.stdout)
        self.check(bool(found), "its package data found through importlib.resources")
        rows = 0
        if target.is_file() and zipfile.is_zipfile(target):
            with zipfile.ZipFile(target) as book:
                sheets = [n for n in book.namelist() if n.startswith("xl/worksheets/sheet")]
                rows = book.read(sorted(sheets)[0]).count(b"<row ") if sheets else 0
        self.check(rows >= 100, f"{target.name} is a workbook with a second of samples ({rows} rows)")

    def allan(self) -> None:
        record = self.scratch / "still.txt"
        result = self.run(
            "record 60 s from the simulator",
            self.cli_exe,
            ["record", "--device", "sim:seed=4,pace=fast", "--seconds", "60", "--out", str(record)],
            self.env("record"),
        )
        summary = _json(result.stdout)
        self.check(
            result.returncode == 0 and summary.get("samples_per_channel") == 6000, "6000 samples per channel"
        )
        cache = self.scratch / "cache"
        first = self.run(
            "allan: compile and cache",
            self.cli_exe,
            ["allan", str(record), "--json"],
            self.env("allan", cache),
        )
        out = _json(first.stdout)
        taus = out.get("tau_s") or []
        self.check(first.returncode == 0 and len(taus) >= 5, f"{len(taus)} τ of the octave Allan deviation")
        if not WINDOWS:
            cached = sorted(p.name for p in cache.rglob("allan_sums*.nbi"))
            self.check(
                bool(cached), f"compiled sums cached in the user's cache folder ({len(cached)} entries)"
            )
        second = self.run(
            "allan: from the cache", self.cli_exe, ["allan", str(record), "--json"], self.env("allan", cache)
        )
        self.check(second.returncode == 0 and second.stdout == first.stdout, "the same JSON")
        if not WINDOWS:
            blocked = record / "cache"  # under a file: numba cannot make its folder, so caches nothing
            third = self.run(
                "allan: cache folder unwritable",
                self.cli_exe,
                ["allan", str(record), "--json"],
                self.env("allan", blocked),
            )
            self.check(third.returncode == 0 and third.stdout == first.stdout, "the same JSON, compiled")
        missing = self.scratch / "missing.txt"
        bad = self.run(
            "allan: a missing file", self.cli_exe, ["allan", str(missing)], self.env("allan", cache)
        )
        lines = bad.stderr.strip().splitlines()
        self.check(
            bad.returncode == 1
            and len(lines) == 1
            and str(missing) in lines[0]
            and "Traceback" not in bad.stderr,
            "exit status 1, one line naming the file",
        )


def _json(text: str) -> dict:
    try:
        value = json.loads(text)
    except ValueError:
        return {}
    return value if isinstance(value, dict) else {}


def main(argv: list[str] | None = None) -> int:
    args = argv if argv is not None else sys.argv[1:]
    folder = Path(args[0]) if args else ROOT / "dist" / "gyrosoft"
    if not folder.is_dir():
        print(f"smoke_test: {folder}: no built folder (python packaging/build.py makes it)", file=sys.stderr)
        return 1
    with tempfile.TemporaryDirectory(prefix="gyrosoft-smoke-") as scratch:
        smoke = Smoke(folder, Path(scratch))
        print(f"smoke test of {folder.resolve()}")
        smoke.version()
        smoke.window()
        xvfb = shutil.which("xvfb-run") if not WINDOWS else None
        if xvfb:
            smoke.window(xvfb)
        else:
            print("\n== window on X11: skipped (no xvfb-run; Debian/Ubuntu: apt install xvfb)")
        smoke.allan()
    if smoke.failures:
        print(f"\nFAILED: {len(smoke.failures)} check(s): " + "; ".join(smoke.failures))
        return 1
    print("\nall checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
