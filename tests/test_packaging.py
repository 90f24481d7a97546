"""The Linux desktop entry installs for the user and points at the program."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "packaging" / "linux" / "install-desktop-entry.sh"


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


def test_desktop_entry_refuses_a_missing_program(tmp_path):
    env = {**os.environ, "XDG_DATA_HOME": str(tmp_path / "share")}
    result = subprocess.run(
        ["bash", str(SCRIPT), str(tmp_path / "nope")], env=env, capture_output=True, text=True
    )
    assert result.returncode == 1 and "No gyrosoft program" in result.stderr
    assert not (tmp_path / "share").exists()
