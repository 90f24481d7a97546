"""The lab report in Ukrainian and Russian writes units as those languages do (В, мВ, Гц, с,
м/с²; g stays g) and gives the results' notes translated, not in English."""

from __future__ import annotations

import contextlib
import io
import re

import pypdf
import pytest
from report_session import every_procedure

from gyrosoft.cli import main
from gyrosoft.report.sections import note_text
from gyrosoft.report.units import unit
from gyrosoft.ui.language import TRANSLATIONS

# A unit in Latin letters where the report is in Cyrillic: alone (a table's unit column) or
# after a number. g, °C, % and the names of quantities (K0, U1, Ki) are not units to translate.
LATIN_UNIT = re.compile(
    r"(?<![\w.])(?:V/g²?|V·√s|V/√s|V·s|V²/Hz|A/g|m/s²|1/V|1/s|mV²|mV|µV|Hz|ms|mg|rad|dB|V|s)(?![\w])"
)
# Four or more English words in a row: a sentence (the notes), not a name (the device's
# identification on the title page is its own, as is "Kzy, Kxx, Kxy").
ENGLISH = re.compile(r"\b[A-Za-z]{3,}(?:[ ,]+[A-Za-z]{3,}){3,}")


@pytest.fixture(autouse=True)
def english_after():
    """``report --language`` installs the language for the rest of the process: the next test
    starts in English."""
    yield
    TRANSLATIONS.install("en")


@pytest.fixture(scope="module")
def session(tmp_path_factory):
    path = tmp_path_factory.mktemp("languages") / "lab.gyro"
    every_procedure(path)
    return path


def report_text(session, tmp_path, language: str) -> str:
    out = tmp_path / f"report-{language}.pdf"
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()) as err:
        status = main(["report", str(session), "--out", str(out), "--language", language])
    assert status == 0, err.getvalue()
    pages = pypdf.PdfReader(out).pages
    return " ".join(re.sub(r"\s+", " ", p.extract_text()) for p in pages)


@pytest.mark.parametrize(
    ("language", "notes"),
    [
        ("uk", ("Примітка: Неспіввісність не входить у цю модель", "плюс білий шум інтенсивності")),
        ("ru", ("Примечание: Несоосность не входит в эту модель", "плюс белый шум интенсивности")),
    ],
)
def test_units_are_cyrillic_and_notes_translated(session, tmp_path, language, notes):
    text = report_text(session, tmp_path, language)
    assert LATIN_UNIT.findall(text) == []
    assert ENGLISH.findall(text) == []
    for unit_text in ("м/с²", "мg", "В/g", "Гц", "мс", "В·√с", "рад", "дБ"):
        assert unit_text in text, unit_text
    for note in notes:
        assert note in text, note


def test_the_english_report_keeps_its_units_and_notes(session, tmp_path):
    """The same checks see the English report's units and notes (they are not blind)."""
    text = report_text(session, tmp_path, "en")
    assert {"V", "V/g", "Hz", "mg", "m/s²", "rad"} <= set(LATIN_UNIT.findall(text))
    assert "Note: Misalignment is not in this model" in text and len(ENGLISH.findall(text)) > 10
    assert "plus white noise of intensity" in text


UK = {"V": "В", "Hz": "Гц", "s": "с", "m": "м", "mg": "мg", "dB": "дБ"}


def uk(text: str, context: str = "Report") -> str:
    return UK.get(text, text) if context == "Report" else f"[{context}] {text}"


def test_a_unit_is_translated_symbol_by_symbol():
    assert unit(uk, "V/√Hz") == "В/√Гц"
    assert unit(uk, "m/s²·√s") == "м/с²·√с"
    assert unit(uk, "mg") == "мg" and unit(uk, "g") == "g" and unit(uk, "°C") == "°C" and unit(uk, "%") == "%"
    assert unit(uk, "V/g²") == "В/g²" and unit(uk, "furlong") == "furlong"


def test_a_note_is_translated_in_its_context_with_its_parameters():
    stored = {
        "context": "Calibration",
        "text": "Position {n} left out: {why}",
        "params": {"n": 3, "why": {"context": "Import", "text": "no samples", "params": {}}},
        "message": "Position 3 left out: no samples",
    }
    assert note_text(uk, stored) == "[Calibration] Position 3 left out: [Import] no samples"
    assert note_text(uk, "An English sentence stored before notes kept messages") == (
        "An English sentence stored before notes kept messages"
    )
    broken = {"context": "X", "text": "{missing}", "params": {"other": 1}, "message": "the English"}
    assert note_text(lambda text, context="Report": text, broken) == "the English"
