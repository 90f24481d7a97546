"""The hidden ``--smoke-test OUT.xlsx`` flag the installers' smoke test runs the built program
with: the window records one second from the simulator, writes it as .xlsx and quits with 0."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
from openpyxl import load_workbook

from gyrosoft.cli import build_parser, main
from gyrosoft.settings import AcquisitionSettings
from gyrosoft.ui import smoke_run

ROOT = Path(__file__).resolve().parents[1]


def test_one_second_is_recorded_and_written_and_the_status_is_zero(qtbot, tmp_path, capsys):
    target = tmp_path / "smoke.xlsx"
    assert main(["--smoke-test", str(target), "--device", "sim:seed=4"]) == 0
    expected = round(AcquisitionSettings().sample_rate_hz)  # one second at the default settings
    out = capsys.readouterr().out
    assert f"written to {target}" in out and "icon, firmware and" in out
    n = int(out.split("smoke test: ")[1].split()[0])
    assert n >= expected
    sheet = load_workbook(target, read_only=True).worksheets[0]
    numbers = [row for row in sheet.iter_rows(values_only=True) if isinstance(row[0], (int, float))]
    assert len(numbers) == n


def test_an_unwritable_target_fails_with_status_one_before_recording(qtbot, tmp_path, capsys):
    target = tmp_path / "missing" / "smoke.xlsx"
    assert main(["--smoke-test", str(target)]) == 1
    err = capsys.readouterr().err
    assert "smoke test:" in err and str(target) in err and "does not exist" in err
    assert not target.parent.exists()


@pytest.mark.parametrize(
    ("argv", "words"),
    [
        (["--smoke-test", "out.csv"], "must end in .xlsx"),
        (["--smoke-test", "out.xlsx", "info", "x.gyro"], "not with a command"),
    ],
)
def test_bad_smoke_arguments_exit_two_naming_the_flag(argv, words, capsys):
    with pytest.raises(SystemExit) as stop:
        main(argv)
    err = capsys.readouterr().err
    assert stop.value.code == 2 and "--smoke-test" in err and words in err


def test_the_flag_is_hidden_from_help():
    assert "--smoke-test" not in build_parser().format_help()


def test_missing_package_data_fails_before_recording(qtbot, tmp_path, capsys, monkeypatch):
    """A build that lost its icon or firmware (a spec without the package data) says what is
    missing and exits 1; a folder holding them passes, counting its compiled translations."""
    data = tmp_path / "resources"
    (data / "firmware").mkdir(parents=True)
    (data / "firmware" / "main.py").write_text("# board\n", encoding="utf-8")
    monkeypatch.setattr(smoke_run, "files", lambda package: data)
    assert main(["--smoke-test", str(tmp_path / "smoke.xlsx")]) == 1
    err = capsys.readouterr().err
    assert "lacks icons/gyrosoft.svg, firmware/gyrolink.py" in err
    assert not (tmp_path / "smoke.xlsx").exists()
    real = ROOT / "resources"
    shutil.copytree(real / "icons", data / "icons")
    shutil.copy(real / "firmware" / "gyrolink.py", data / "firmware")
    (data / "translations").mkdir()
    for name in ("gyrosoft_uk.qm", "gyrosoft_ru.qm", "gyrosoft_uk.ts"):
        (data / "translations" / name).write_bytes(b"")
    assert smoke_run.missing_resources() == []
    assert smoke_run.translations() == 2


def test_an_svg_qt_cannot_draw_is_named(qtbot, tmp_path, monkeypatch):
    data = tmp_path / "resources"
    (data / "icons").mkdir(parents=True)
    (data / "icons" / "gyrosoft.svg").write_text("not an svg", encoding="utf-8")
    monkeypatch.setattr(smoke_run, "files", lambda package: data)
    assert smoke_run.missing_resources()[0].startswith("Qt's SVG image plugin")
