"""The command line: record headlessly; bad arguments exit 2 with one line naming the argument."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
from openpyxl import load_workbook

from gyrosoft.cli import main


def gyrosoft(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "gyrosoft", *args], capture_output=True, text=True, cwd=cwd, timeout=120
    )


def test_record_to_text(tmp_path):
    out = tmp_path / "r.txt"
    result = gyrosoft(
        "record", "--device", "sim:seed=4,pace=fast", "--seconds", "5", "--step-ms", "10", "--points", "1",
        "--channels", "2", "--out", str(out),
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    summary = json.loads(result.stdout)
    assert summary == {
        "file": str(out),
        "format": "txt",
        "device": "Simulator (seed 4)",
        "channels": 2,
        "sample_rate_hz": 100.0,
        "samples_per_channel": 500,
        "samples_lost": 0,
        "clipped_samples": [0, 0],
        "duration_s": 5.0,
        "stop_reason": "recording length reached",
    }
    lines = [line for line in out.read_text(encoding="utf-8").splitlines() if not line.startswith("#")]
    assert lines[0] == "time_s\tchannel_0_V\tchannel_1_V" and len(lines) == 501


def test_record_to_xlsx_in_process(tmp_path, capsys):
    out = tmp_path / "r.xlsx"
    code = main(
        [
            "record",
            "--device",
            "sim:pace=fast",
            "--seconds",
            "2",
            "--channels",
            "3",
            "--gain",
            "2",
            "--out",
            str(out),
        ]
    )
    assert code == 0
    assert json.loads(capsys.readouterr().out)["samples_per_channel"] == 200
    wb = load_workbook(out, read_only=True)
    rows = list(wb["Data"].iter_rows(values_only=True))
    assert rows[0] == ("Time, s", "Channel 0, V", "Channel 1, V", "Channel 2, V") and len(rows) == 201
    meta = dict(wb["Metadata"].iter_rows(min_row=2, values_only=True))
    assert meta["gain"] == 2.0 and meta["channels"] == 3


def test_realtime_record_takes_its_time(tmp_path):
    out = tmp_path / "rt.txt"
    assert main(["record", "--seconds", "0.3", "--step-ms", "100", "--points", "100", "--out", str(out)]) == 0
    assert "# samples_per_channel: 300" in out.read_text(encoding="utf-8")


@pytest.mark.parametrize(
    ("args", "named"),
    [
        (["--seconds", "x"], "--seconds"),
        (["--seconds", "0"], "--seconds"),
        (["--seconds", "1", "--channels", "9"], "--channels"),
        (["--seconds", "1", "--points", "0"], "--points"),
        (["--seconds", "1", "--step-ms", "1", "--points", "1000"], "--points"),
        (["--seconds", "1", "--gain", "-1"], "--gain"),
        (["--seconds", "1", "--vmin", "5", "--vmax", "1"], "--vmax"),
        (["--seconds", "1", "--device", "sim:seed=abc"], "--device"),
        (["--seconds", "1", "--device", "serial9"], "--device"),
        (["--seconds", "1", "--device", "sim:colour=red"], "--device"),
        (["--seconds", "1", "--out", "OUT.doc"], "--out"),
        (["--seconds", "1", "--out", "OUT"], "--out"),
        (["--seconds", "1", "--legacy-layout", "--out", "OUT.txt"], "--legacy-layout"),
        (["--out", "OUT.txt"], "--seconds"),
        (["--seconds", "200", "--legacy-layout", "--out", "OUT.xlsx"], "--legacy-layout"),
        (["--seconds", "1", "--name", "Position 1", "--out", "OUT.txt"], "--name"),
    ],
)
def test_bad_arguments_exit_2_with_one_line_naming_it(tmp_path, args, named):
    default_out = ["--out", str(tmp_path / "x.txt")] if "--out" not in args else []
    args = [a.replace("OUT", str(tmp_path / "x")) for a in args]
    result = gyrosoft("record", *args, *default_out)
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    assert named in lines[0] and "Traceback" not in result.stderr
    assert result.stdout == ""
    assert not (tmp_path / "x.txt").exists()


def test_a_window_device_given_to_record_is_refused_not_ignored(tmp_path):
    result = gyrosoft("--device", "sim:seed=3", "record", "--seconds", "1", "--out", str(tmp_path / "x.txt"))
    assert result.returncode == 2 and "after the command" in result.stderr


def test_gui_device_spec_is_checked_before_opening_a_window():
    result = gyrosoft("--device", "sim:seed=-3")
    assert result.returncode == 2
    assert "--device" in result.stderr and "seed" in result.stderr


def test_help_explains_gui_and_sub_commands():
    result = gyrosoft("--help")
    assert result.returncode == 0
    assert "opens the window" in result.stdout and "record" in result.stdout
    assert "--seconds" in gyrosoft("record", "--help").stdout


def test_comma_decimals_and_a_clipping_warning(tmp_path, capsys):
    out = tmp_path / "c.txt"
    code = main(
        ["record", "--device", "sim:pace=fast", "--seconds", "0,5", "--gain", "10", "--out", str(out)]
    )
    assert code == 0
    captured = capsys.readouterr()
    assert json.loads(captured.out)["clipped_samples"] == [50, 50]
    assert "clipped" in captured.err and "--gain" in captured.err


def test_a_reader_that_stops_early_ends_the_command_quietly(tmp_path):
    """`gyrosoft info … | head` printed a BrokenPipeError traceback when head had gone."""
    out = tmp_path / "s.gyro"
    assert (
        gyrosoft("record", "--device", "sim:pace=fast", "--seconds", "1", "--out", str(out)).returncode == 0
    )
    child = subprocess.Popen(
        [sys.executable, "-m", "gyrosoft", "info", str(out)], stdout=subprocess.PIPE, stderr=subprocess.PIPE
    )
    child.stdout.close()  # the reader is gone before the command writes (its start takes a second)
    stderr = child.stderr.read().decode()
    assert child.wait(timeout=120) == 1
    assert stderr == ""
