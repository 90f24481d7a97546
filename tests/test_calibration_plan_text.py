"""A custom plan typed in or read from a CSV, and every way it can be wrong."""

from __future__ import annotations

import pytest

from gyrosoft.analysis.calibration.common import CalibrationError
from gyrosoft.studies.plan_text import parse_plan, read_plan_csv


def test_a_typed_plan_takes_any_separator_and_a_decimal_comma():
    text = "# h δ\n0 0\n0\t90  # position 3\n\n45;180\n30,5 270\n10,360\n"
    assert parse_plan(text) == [(0.0, 0.0), (0.0, 90.0), (45.0, 180.0), (30.5, 270.0), (10.0, 0.0)]


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("0 0\n0 90 180\n", "Line 2: expected two numbers"),
        ("0 zero\n", "Line 1: expected two numbers"),
        ("0 0\n95 0\n", "Line 2: the tilt h must be 0…90° (got 95°)"),
        ("0 nan\n", "Line 1: an angle is not a number"),
        ("# nothing\n\n", "The plan has no positions"),
    ],
)
def test_a_wrong_typed_plan_names_its_line(text, words):
    with pytest.raises(CalibrationError) as caught:
        parse_plan(text)
    assert words in caught.value.message.english


def test_a_positions_csv_serves_as_a_plan(tmp_path):
    path = tmp_path / "plan.csv"
    path.write_text("h_deg;delta_deg;U_V\n0;0;1,0\n0;0;1,01\n0;90;0\n0;0;1\n", encoding="utf-8")
    assert read_plan_csv(path) == [(0.0, 0.0), (0.0, 90.0), (0.0, 0.0)]  # a visit again after others


@pytest.mark.parametrize(
    ("content", "words"),
    [
        ("", "The file is empty"),
        ("h_deg,U_V\n0,1\n", "no column delta_deg"),
        ("h_deg,delta_deg\n0,x\n", "Line 2: h_deg and delta_deg must be numbers"),
        ("h_deg,delta_deg\n0\n", "Line 2: h_deg and delta_deg must be numbers"),
        ("h_deg,delta_deg\n91,0\n", "Line 2: the tilt h must be 0…90°"),
        ("h_deg,delta_deg\n\n", "The plan has no positions"),
    ],
)
def test_a_wrong_plan_csv_says_why(tmp_path, content, words):
    path = tmp_path / "plan.csv"
    path.write_text(content, encoding="utf-8")
    with pytest.raises(CalibrationError) as caught:
        read_plan_csv(path)
    assert words in caught.value.message.english


def test_a_missing_plan_file_is_named_as_unreadable(tmp_path):
    with pytest.raises(CalibrationError) as caught:
        read_plan_csv(tmp_path / "none.csv")
    assert "cannot be read" in caught.value.message.english
