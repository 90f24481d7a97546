# CI on Windows, the equivalent of .ci/run: on a clean clone, run the README's test command.
# .ci/run first installs the system libraries Qt needs on Linux (.ci/system-packages.sh); on
# Windows PySide6's wheels carry all of them, so there is nothing to install but Python itself.
# Run it from any folder: powershell -ExecutionPolicy Bypass -File .ci\run.ps1
$ErrorActionPreference = "Stop"
Set-Location (Join-Path $PSScriptRoot "..")

# Python from python.org installs the py launcher; a CI image may have only python.exe.
$python = if (Get-Command py -ErrorAction SilentlyContinue) { "py" } else { "python" }

# The README's second command, as a user types it on Windows.
& $python -m venv .venv
if ($LASTEXITCODE -ne 0) { exit $LASTEXITCODE }
& .venv\Scripts\pip install -q -e ".[test]"
if ($LASTEXITCODE -ne 0) { exit $LASTEXITCODE }
& .venv\Scripts\python -m pytest
$status = $LASTEXITCODE

if ($status -eq 5) {
    [Console]::Error.WriteLine("pytest collected no tests: a suite that runs nothing checks nothing.")
    exit 1
}
exit $status
