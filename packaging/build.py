"""Builds Gyrosoft as one folder (dist/gyrosoft/) with PyInstaller, on Windows or Linux.

    python packaging/build.py [--current] [--archive] [--installer] [--smoke]

By default it makes a virtual environment of its own (build/venv) and installs Gyrosoft there
from its wheel with PyInstaller and the community hooks: the spec needs the installed package
(gyrosoft.resources, with the compiled translations the wheel's build makes), not the source tree,
and a clean environment keeps the test tools out of the folder. ``--current`` uses the
environment of the Python that runs this script instead (Gyrosoft must be installed in it).
``--archive`` packs the folder into dist/gyrosoft-VERSION-PLATFORM.zip (Windows) or .tar.gz
(Linux); ``--installer`` (Windows) compiles packaging/windows/gyrosoft.iss with Inno Setup's
ISCC into dist/gyrosoft-VERSION-windows-setup.exe; ``--smoke`` runs packaging/smoke_test.py on
the result. See packaging/README.md.
"""

from __future__ import annotations

import argparse
import os
import platform
import shutil
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
HERE = ROOT / "packaging"
SPEC = HERE / "gyrosoft.spec"
BUILD = ROOT / "build"
DIST = ROOT / "dist"
FOLDER = DIST / "gyrosoft"
WINDOWS = sys.platform == "win32"
TOOLS = ("pyinstaller>=6.10", "pyinstaller-hooks-contrib>=2024.8")
LINUX_FILES = (
    HERE / "linux" / "install-desktop-entry.sh",
    HERE / "linux" / "gyrosoft.desktop.in",
    HERE / "linux" / "org.gyrosoft.Gyrosoft.metainfo.xml",
    ROOT / "resources" / "icons" / "gyrosoft.svg",
)


def run(*command: str | Path, cwd: Path | None = None) -> None:
    print("+", " ".join(map(str, command)), flush=True)
    subprocess.run([str(c) for c in command], check=True, cwd=cwd)


def venv_python(folder: Path) -> Path:
    return folder / ("Scripts/python.exe" if WINDOWS else "bin/python")


def environment(current: bool) -> Path:
    """The Python to build with, with Gyrosoft and PyInstaller installed in its environment."""
    if current:
        python = Path(sys.executable)
        run(python, "-m", "pip", "install", "-q", *TOOLS)
    else:
        folder = BUILD / "venv"
        python = venv_python(folder)
        if not python.exists():
            run(sys.executable, "-m", "venv", folder)
        # A local folder is always built again: the environment gets the code as it is now.
        run(python, "-m", "pip", "install", "-q", "--upgrade", ROOT, *TOOLS)
    return python


def version(python: Path) -> str:
    out = subprocess.run(
        [str(python), "-c", "import gyrosoft; print(gyrosoft.__version__)"],
        cwd=BUILD,  # not the source tree, which would shadow the installed package
        check=True,
        capture_output=True,
        text=True,
    )
    return out.stdout.strip()


def add_linux_files() -> None:
    """The desktop entry, its metadata, the icon and their installer, in gyrosoft/linux/."""
    target = FOLDER / "linux"
    target.mkdir(exist_ok=True)
    for path in LINUX_FILES:
        shutil.copy2(path, target / path.name)
    (target / "install-desktop-entry.sh").chmod(0o755)


def archive(tag: str) -> Path:
    base = DIST / f"gyrosoft-{tag}"
    made = shutil.make_archive(str(base), "zip" if WINDOWS else "gztar", DIST, FOLDER.name)
    return Path(made)


def inno_setup() -> Path | None:
    """Inno Setup's compiler: on PATH, else where its installer puts it."""
    found = shutil.which("iscc")
    if found:
        return Path(found)
    for variable in ("ProgramFiles(x86)", "ProgramFiles"):
        candidate = Path(os.environ.get(variable, "")) / "Inno Setup 6" / "ISCC.exe"
        if candidate.is_file():
            return candidate
    return None


def size_mb(folder: Path) -> float:
    """The folder's size on disk, its symbolic links (PyInstaller links Qt's libraries) once."""
    return sum(p.lstat().st_size for p in folder.rglob("*") if p.is_file() and not p.is_symlink()) / 1e6


def main(argv: list[str] | None = None) -> int:
    try:
        return build(argv)
    except subprocess.CalledProcessError as exc:  # its own output above says why
        print(f"build.py: {' '.join(map(str, exc.cmd[:3]))} … failed (exit {exc.returncode})")
        return 1


def build(argv: list[str] | None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--current", action="store_true", help="build in this Python's environment")
    parser.add_argument("--archive", action="store_true", help="pack the folder into a .zip/.tar.gz")
    parser.add_argument("--installer", action="store_true", help="Windows: an Inno Setup installer too")
    parser.add_argument("--smoke", action="store_true", help="run packaging/smoke_test.py afterwards")
    args = parser.parse_args(argv)
    iscc = inno_setup() if args.installer else None
    if args.installer and (not WINDOWS or iscc is None):
        parser.error("--installer needs Windows and Inno Setup 6 (iscc on PATH or in Program Files)")
    started = time.monotonic()
    BUILD.mkdir(exist_ok=True)
    python = environment(args.current)
    prepared = time.monotonic()
    run(
        python,
        "-m",
        "PyInstaller",
        "--noconfirm",
        "--clean",
        "--log-level",
        "WARN",
        "--distpath",
        DIST,
        "--workpath",
        BUILD / "pyinstaller",
        SPEC,
        cwd=BUILD,
    )
    if not WINDOWS:
        add_linux_files()
    frozen = time.monotonic()
    print(
        f"built {FOLDER}: {size_mb(FOLDER):.0f} MB; environment {prepared - started:.0f} s, "
        f"PyInstaller {frozen - prepared:.0f} s"
    )
    if args.archive:
        system = "windows" if WINDOWS else "linux"
        made = archive(f"{version(python)}-{system}-{platform.machine().lower()}")
        print(f"packed {made}: {made.stat().st_size / 1e6:.0f} MB")
    if iscc is not None:
        run(iscc, f"/DAppVersion={version(python)}", HERE / "windows" / "gyrosoft.iss")
    if args.smoke:
        return subprocess.run([sys.executable, str(HERE / "smoke_test.py"), str(FOLDER)]).returncode
    return 0


if __name__ == "__main__":
    sys.exit(main())
