"""What a Windows checkout and its CI need of the repository: line endings declared (bash scripts
stay LF under core.autocrlf, binaries are never converted), and .ci/run.ps1 doing what .ci/run
does."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
GIT = shutil.which("git")
needs_git = pytest.mark.skipif(
    GIT is None or not (ROOT / ".git").exists(), reason="needs git and a git checkout"
)
EMPTY_SUITE = "pytest collected no tests: a suite that runs nothing checks nothing."


def attributes(*paths: str) -> dict[tuple[str, str], str]:
    done = subprocess.run(
        [GIT, "check-attr", "text", "eol", "binary", "--", *paths],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    )
    found = {}
    for line in done.stdout.splitlines():
        path, name, value = (part.strip() for part in line.rsplit(":", 2))
        found[(path, name)] = value
    return found


@needs_git
def test_bash_scripts_stay_lf_and_binaries_are_binary():
    scripts = [".ci/run", ".ci/system-packages.sh", "packaging/linux/install-desktop-entry.sh"]
    binaries = ["docs/screenshot-main-window.png", "packaging/windows/gyrosoft.ico"]
    binaries += ["resources/translations/gyrosoft_uk.qm", "tests/data/any.xlsx"]  # built, or written
    found = attributes(*scripts, *binaries, "gyrosoft/cli.py")
    for path in scripts:
        assert found[(path, "eol")] == "lf", path
    for path in binaries:
        assert found[(path, "binary")] == "set" and found[(path, "text")] == "unset", path
    assert found[("gyrosoft/cli.py", "text")] == "auto"


@needs_git
def test_no_text_file_is_committed_with_crlf():
    done = subprocess.run([GIT, "ls-files", "--eol"], cwd=ROOT, capture_output=True, text=True, check=True)
    crlf = [
        line.split("\t")[-1] for line in done.stdout.splitlines() if line.split()[0] in ("i/crlf", "i/mixed")
    ]
    assert crlf == []


def test_the_windows_ci_script_runs_the_readme_command_as_run_does():
    run = (ROOT / ".ci" / "run").read_text(encoding="utf-8")
    ps1 = (ROOT / ".ci" / "run.ps1").read_text(encoding="utf-8")
    assert "-m venv .venv" in run and "-m venv .venv" in ps1
    assert (
        ".venv/bin/pip install -q -e '.[test]'" in run
        and '.venv\\Scripts\\pip install -q -e ".[test]"' in ps1
    )
    assert ".venv/bin/python -m pytest" in run and ".venv\\Scripts\\python -m pytest" in ps1
    assert EMPTY_SUITE in run and EMPTY_SUITE in ps1 and "$status -eq 5" in ps1
    assert ps1.count("if ($LASTEXITCODE -ne 0) { exit $LASTEXITCODE }") == 2  # a failed install stops it


@pytest.mark.skipif(shutil.which("pwsh") is None, reason="PowerShell (pwsh) is not installed")
def test_the_windows_ci_script_parses():
    script = ROOT / ".ci" / "run.ps1"
    check = (
        f"$e = $null; [void][System.Management.Automation.Language.Parser]::ParseFile('{script}', "
        "[ref]$null, [ref]$e); if ($e) { $e; exit 1 }"
    )
    done = subprocess.run(["pwsh", "-NoProfile", "-Command", check], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
