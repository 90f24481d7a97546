# PyInstaller spec: Gyrosoft as one folder (dist/gyrosoft/), the same file on Windows and Linux.
#
# Build it with packaging/build.py (it makes the environment this spec expects: gyrosoft installed
# from a wheel, not the source tree, so that gyrosoft.resources exists as a package). See
# packaging/README.md.
#
# What goes in besides the code PyInstaller finds from the entry point:
# - gyrosoft.resources' files (icons, firmware, compiled translations *.qm once the build makes
#   them), at gyrosoft/resources/ inside the folder: PyInstaller's frozen importer answers
#   importlib.resources.files(gyrosoft.resources) with that folder, so the program reads them as
#   it does from a wheel. The translation sources (*.ts) stay out.
# - numpy, scipy, numba/llvmlite, pyqtgraph and PySide6 through their hooks (PyInstaller's own and
#   pyinstaller-hooks-contrib). numba caches the Allan sums' machine code of a frozen program in the
#   user's cache folder (keyed to the executable); where that is not writable,
#   gyrosoft/analysis/noise/allan_sums.py compiles them in each process instead.
#
# Windows gets two programs in the one folder: gyrosoft.exe without a console (the window; a
# double-click opens no black box) and gyrosoft-cli.exe with one (the sub-commands, --version:
# a windowed program has no stdout to print to; given one, gyrosoft.exe says to use
# gyrosoft-cli.exe). Linux gets gyrosoft alone: it is both. The names are those of the pip
# install's entry points (pyproject.toml: gui-scripts gyrosoft, scripts gyrosoft-cli).

import sys
from pathlib import Path

from PyInstaller.utils.hooks import collect_data_files

import gyrosoft

HERE = Path(SPECPATH)  # noqa: F821 (PyInstaller defines it)
if Path(gyrosoft.__file__).resolve().parent == (HERE.parent / "gyrosoft").resolve():
    sys.exit(
        f"gyrosoft.spec: gyrosoft is imported from the source tree ({gyrosoft.__file__}), an editable "
        "install (pip install -e) that PyInstaller cannot follow: build without --current (its own "
        "environment), or in an environment where it is installed with pip install ."
    )
WINDOWS = sys.platform == "win32"
ICON = str(HERE / "windows" / "gyrosoft.ico") if WINDOWS else None

datas = collect_data_files(
    "gyrosoft.resources",
    include_py_files=True,  # the firmware is MicroPython for the board: data, not program code
    excludes=["__init__.py", "**/__pycache__", "**/__pycache__/*", "translations/*.ts"],
)

a = Analysis(  # noqa: F821
    [str(HERE / "entry.py")],
    pathex=[],
    binaries=[],
    datas=datas,
    hiddenimports=["gyrosoft.resources"],
    hookspath=[],
    runtime_hooks=[],
    excludes=["tkinter", "IPython", "matplotlib", "PyQt5", "PyQt6", "PySide2"],
    noarchive=False,
)
pyz = PYZ(a.pure)  # noqa: F821


def program(name, console):
    return EXE(  # noqa: F821
        pyz,
        a.scripts,
        [],
        exclude_binaries=True,
        name=name,
        debug=False,
        strip=False,
        upx=False,
        console=console,
        icon=ICON,
    )


programs = [program("gyrosoft", console=not WINDOWS)]
if WINDOWS:
    programs.append(program("gyrosoft-cli", console=True))

coll = COLLECT(  # noqa: F821
    *programs,
    a.binaries,
    a.datas,
    strip=False,
    upx=False,
    name="gyrosoft",
)
