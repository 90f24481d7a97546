"""The hidden ``--smoke-test OUT.xlsx`` flag the installers' smoke test runs the built program
with: the window records one second from the simulator, writes it as .xlsx and quits with 0."""

from __future__ import annotations

import pytest
from openpyxl import load_workbook

from gyrosoft.cli import build_parser, main
from gyrosoft.settings import AcquisitionSettings


def test_one_second_is_recorded_and_written_and_the_status_is_zero(qtbot, tmp_path, capsys):
    target = tmp_path / "smoke.xlsx"
    assert main(["--smoke-test", str(target), "--device", "sim:seed=4"]) == 0
    expected = round(AcquisitionSettings().sample_rate_hz)  # one second at the default settings
    out = capsys.readouterr().out
    assert f"written to {target}" in out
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
