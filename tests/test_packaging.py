"""The Linux desktop entry installs for the user and points at the program; the wheel holds
every module, the package data and both programs' entry points."""

from __future__ import annotations

import configparser
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path
from xml.etree import ElementTree

import pytest

from gyrosoft import __version__

ROOT = Path(__file__).resolve().parents[1]
LINUX = ROOT / "packaging" / "linux"
SCRIPT = LINUX / "install-desktop-entry.sh"
METAINFO = LINUX / "org.gyrosoft.Gyrosoft.metainfo.xml"
# The Linux desktop entry's script is bash: not on Windows (where a bash.exe may be WSL's, in
# another file system) nor where there is none.
NEEDS_BASH = pytest.mark.skipif(
    sys.platform == "win32" or shutil.which("bash") is None,
    reason="the Linux desktop entry's script needs bash",
)
QM_MAGIC = bytes.fromhex("3cb86418caef9c95cd211cbf60a1bddd")  # the first bytes of every Qt .qm file


@NEEDS_BASH
def test_desktop_entry_installs_with_the_programs_path(tmp_path):
    program = tmp_path / "bin" / "gyrosoft"
    program.parent.mkdir()
    program.write_text("#!/bin/sh\n", encoding="utf-8")
    program.chmod(0o755)
    env = {**os.environ, "XDG_DATA_HOME": str(tmp_path / "share")}
    subprocess.run(["bash", str(SCRIPT), str(program)], check=True, env=env, capture_output=True)
    entry = (tmp_path / "share" / "applications" / "gyrosoft.desktop").read_text(encoding="utf-8")
    assert f'Exec="{program}"' in entry and "Icon=gyrosoft" in entry
    assert (tmp_path / "share" / "icons" / "hicolor" / "scalable" / "apps" / "gyrosoft.svg").is_file()
    assert (tmp_path / "share" / "metainfo" / METAINFO.name).read_bytes() == METAINFO.read_bytes()


@NEEDS_BASH
def test_in_the_built_folder_the_entry_points_at_the_program_beside_it(tmp_path):
    """The one-folder build keeps the script, entry, metadata and icon in gyrosoft/linux/ (as
    packaging/build.py lays them out): without an argument it takes that folder's program."""
    folder = tmp_path / "opt" / "gyrosoft"
    (folder / "linux").mkdir(parents=True)
    for name in (SCRIPT.name, "gyrosoft.desktop.in", METAINFO.name):
        shutil.copy(LINUX / name, folder / "linux" / name)
    (folder / "linux" / "gyrosoft.svg").write_text("<svg/>", encoding="utf-8")
    (folder / "gyrosoft").write_text("#!/bin/sh\n", encoding="utf-8")
    (folder / "gyrosoft").chmod(0o755)
    env = {**os.environ, "XDG_DATA_HOME": str(tmp_path / "share")}
    subprocess.run(["bash", str(folder / "linux" / SCRIPT.name)], check=True, env=env, capture_output=True)
    entry = (tmp_path / "share" / "applications" / "gyrosoft.desktop").read_text(encoding="utf-8")
    assert f'Exec="{folder / "gyrosoft"}"' in entry
    icon = tmp_path / "share" / "icons" / "hicolor" / "scalable" / "apps" / "gyrosoft.svg"
    assert icon.read_text(encoding="utf-8") == "<svg/>"


def test_the_appstream_metadata_names_the_entry_the_program_and_this_release():
    root = ElementTree.parse(METAINFO).getroot()
    assert METAINFO.name == f"{root.findtext('id')}.metainfo.xml"
    assert root.findtext("launchable[@type='desktop-id']") == "gyrosoft.desktop"
    assert root.findtext("provides/binary") == "gyrosoft"
    assert root.find("releases/release").get("version") == __version__  # the newest first


@pytest.mark.skipif(shutil.which("appstreamcli") is None, reason="appstreamcli is not installed")
def test_the_appstream_metadata_is_valid():
    result = subprocess.run(
        ["appstreamcli", "validate", "--no-net", str(METAINFO)], capture_output=True, text=True
    )
    assert result.returncode == 0, result.stdout + result.stderr


@NEEDS_BASH
def test_desktop_entry_refuses_a_missing_program(tmp_path):
    env = {**os.environ, "XDG_DATA_HOME": str(tmp_path / "share")}
    result = subprocess.run(
        ["bash", str(SCRIPT), str(tmp_path / "nope")], env=env, capture_output=True, text=True
    )
    assert result.returncode == 1 and "No gyrosoft program" in result.stderr
    assert not (tmp_path / "share").exists()


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    """The wheel, built as a user's pip builds it."""
    folder = tmp_path_factory.mktemp("wheel")
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(folder), str(ROOT)],
        check=True,
        capture_output=True,
    )
    (built,) = folder.glob("gyrosoft-*.whl")
    return built


def test_the_wheel_declares_the_window_and_the_console_program(wheel):
    """gyrosoft a gui-scripts entry point (on Windows: no console), gyrosoft-cli a console one;
    the names of the frozen build's gyrosoft.exe and gyrosoft-cli.exe (gyrosoft.spec)."""
    book = zipfile.ZipFile(wheel)
    [name] = [n for n in book.namelist() if n.endswith(".dist-info/entry_points.txt")]
    points = configparser.ConfigParser()
    points.read_string(book.read(name).decode("utf-8"))
    assert dict(points["gui_scripts"]) == {"gyrosoft": "gyrosoft.cli:window_main"}
    assert dict(points["console_scripts"]) == {"gyrosoft-cli": "gyrosoft.cli:main"}
    spec = (ROOT / "packaging" / "gyrosoft.spec").read_text(encoding="utf-8")
    assert (
        'program("gyrosoft", console=not WINDOWS)' in spec and 'program("gyrosoft-cli", console=True)' in spec
    )
    assert "window_main()" in (ROOT / "packaging" / "entry.py").read_text(encoding="utf-8")


def test_the_wheel_holds_every_module_and_the_package_data(tmp_path, wheel):
    """Built as a user's pip builds it: every module of gyrosoft/ and the resources folder
    (icons, firmware, translations with their compiled .qm) as gyrosoft.resources, found there
    by importlib.resources."""
    names = set(zipfile.ZipFile(wheel).namelist())
    modules = {p.relative_to(ROOT).as_posix() for p in (ROOT / "gyrosoft").rglob("*.py")}
    missing = sorted(modules - names)
    assert not missing, f"not in the wheel (add their packages to pyproject's packages): {missing}"
    for data in ("icons/gyrosoft.svg", "firmware/main.py", "firmware/gyrolink.py", "firmware/README.md"):
        assert f"gyrosoft/resources/{data}" in names
    for lang in ("uk", "ru"):  # compiled by the build (setup.py), beside the sources they came from
        assert f"gyrosoft/resources/translations/gyrosoft_{lang}.ts" in names
        qm = zipfile.ZipFile(wheel).read(f"gyrosoft/resources/translations/gyrosoft_{lang}.qm")
        assert qm[:16] == QM_MAGIC and len(qm) > 50_000
    site = tmp_path / "site"
    zipfile.ZipFile(wheel).extractall(site)
    code = (
        "import importlib.resources as r, gyrosoft.resources as g;"
        "print((r.files(g) / 'icons' / 'gyrosoft.svg').read_text()[:5])"
    )
    out = subprocess.run(
        [sys.executable, "-I", "-c", f"import sys; sys.path.insert(0, {str(site)!r}); {code}"],
        capture_output=True,
        text=True,
        check=True,
    )
    assert out.stdout.strip() == "<svg" or out.stdout.startswith("<?xml")
