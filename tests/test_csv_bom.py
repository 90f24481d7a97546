"""A CSV for Excel begins with UTF-8's byte order mark (Excel reads one without it in the Windows
code page, and garbles Cyrillic); Gyrosoft reads its CSVs back with or without it."""

from __future__ import annotations

import codecs
import json

import numpy as np
import pytest

from gyrosoft.cli import main
from gyrosoft.storage.export import ExportError, ExportOptions, export_recording
from gyrosoft.storage.importing import import_table
from gyrosoft.storage.session import Session

NOTES = {"recording_name": "Прогін 1", "operator": "Петренко", "sensor_serial": "117", "notes": "стенд А"}


@pytest.fixture
def annotated(short_recording, tmp_path):
    """The recording in a session, with the operator's words in Cyrillic."""
    index, values = short_recording.rows(0, short_recording.n_samples)
    session = Session.create(tmp_path / "lab.gyro")
    rid = session.add_table("Прогін 1", short_recording.info, index, values, annotations=NOTES)
    return session.recording(rid)


@pytest.mark.parametrize("decimal", [".", ","])
def test_a_csv_with_a_bom_reads_back_to_the_same_samples_and_words(annotated, tmp_path, decimal):
    plain = export_recording(annotated, tmp_path / "plain.csv", ExportOptions(decimal=decimal))
    marked = export_recording(annotated, tmp_path / "excel.csv", ExportOptions(decimal=decimal, bom=True))
    assert not plain.read_bytes().startswith(codecs.BOM_UTF8)
    assert marked.read_bytes() == codecs.BOM_UTF8 + plain.read_bytes()
    assert "# operator: Петренко" in marked.read_text(encoding="utf-8-sig")
    a, b = import_table(plain), import_table(marked)
    assert np.array_equal(a.values, b.values) and np.array_equal(a.index, b.index)
    assert np.array_equal(b.values, annotated.rows(0, annotated.n_samples)[1])
    assert b.metadata["operator"] == "Петренко" and b.metadata["recording_name"] == "Прогін 1"


def test_a_bom_is_offered_for_csv_only(short_recording, tmp_path):
    for name in ("run.txt", "run.xlsx", "run.mat"):
        with pytest.raises(ExportError, match=r"byte order mark is offered for \.csv only"):
            export_recording(short_recording, tmp_path / name, ExportOptions(bom=True))
    assert list(tmp_path.iterdir()) == []


def test_the_cli_writes_a_bom_when_asked(annotated, tmp_path, capsys):
    source = export_recording(annotated, tmp_path / "in.txt")
    assert main(["export", str(source), str(tmp_path / "excel.csv"), "--bom"]) == 0
    assert json.loads(capsys.readouterr().out)["format"] == "csv"
    assert (tmp_path / "excel.csv").read_bytes().startswith(codecs.BOM_UTF8)
    assert main(["export", str(source), str(tmp_path / "plain.csv")]) == 0
    assert not (tmp_path / "plain.csv").read_bytes().startswith(codecs.BOM_UTF8)
    assert main(["info", str(tmp_path / "excel.csv")]) == 0  # read back, BOM and all
    assert json.loads(capsys.readouterr().out.splitlines()[-1])["samples_per_channel"] == 2000


def test_the_cli_refuses_a_bom_for_other_formats(short_recording, tmp_path, capsys):
    source = export_recording(short_recording, tmp_path / "in.txt")
    with pytest.raises(SystemExit) as caught:
        main(["export", str(source), str(tmp_path / "out.xlsx"), "--bom"])
    assert caught.value.code == 2
    [line] = capsys.readouterr().err.strip().splitlines()
    assert "argument --bom: offered for .csv output only" in line
