"""Importing tables: the old Gyrosoft's, Gyrosoft's own, other tools'; bad files refused by place."""

from __future__ import annotations

import zipfile
from pathlib import Path

import numpy as np
import openpyxl
import pytest
from openpyxl import Workbook

from gyrosoft.acquisition.adc import Conversion, VoltsAsRecorded
from gyrosoft.acquisition.recording import Gap, MemoryRecording
from gyrosoft.storage import importing, reading
from gyrosoft.storage.export import ExportOptions, export_recording
from gyrosoft.storage.importing import MAX_IMPORT_BYTES, SampleRateRequired, import_table
from gyrosoft.storage.reading import FileFormatError
from gyrosoft.storage.table_recording import TableRecording, table_info

DATA = Path(__file__).parent / "data"

# The lab manual's example (section "Программа для снятия данных"): sample indices 0…14 and Канал 0.
MANUAL_INDEX = list(range(15))
MANUAL_VALUES = [-1.289, -1.289, -1.292, -1.292, -1.289, -1.292, -1.287, -1.287, -1.284, -1.294]
MANUAL_VALUES += [-1.292, -1.294, -1.292, -1.287, -1.277]
MANUAL_TEXT = ["-1.289", "-1.289", "-1.292", "-1.292", "-1.289", "-1.292", "-1.287", "-1.287"]
MANUAL_TEXT += ["-1.284", "-1.294", "-1.292", "-1.294", "-1.292", "-1.287", "-1.277"]


def old_text(sep="\t", decimal=".", blocks=None, newline="\n") -> str:
    """The old program's text table, laid out as in the manual (the title row padded with separators)."""
    blocks = blocks or [(MANUAL_INDEX, {"Канал 0": MANUAL_TEXT})]
    lines = []
    for index, channels in blocks:
        lines.append("Таблица" + sep * len(index))
        lines.append(sep + sep.join(str(i) for i in index))
        for label, values in channels.items():
            lines.append(label + sep + sep.join(v.replace(".", decimal) for v in values))
    return newline.join(lines) + newline


def write(path: Path, content: str | bytes, encoding="utf-8") -> Path:
    path.write_bytes(content if isinstance(content, bytes) else content.encode(encoding))
    return path


def old_xlsx(path: Path, text_cells: bool = False, sheet="Лист1") -> Path:
    wb = Workbook()
    ws = wb.active
    ws.title = sheet
    ws.append(["Таблица"])
    ws.append([None, *MANUAL_INDEX])
    values = [v.replace(".", ",") for v in MANUAL_TEXT] if text_cells else MANUAL_VALUES
    ws.append(["Канал 0", *values])
    wb.save(path)
    return path


def assert_manual(table, fmt: str, rate: float = 100.0) -> None:
    assert table.format == fmt
    assert table.index.dtype == np.int64 and table.index.tolist() == MANUAL_INDEX
    assert table.values.dtype == np.float64 and table.values.shape == (15, 1)
    assert table.values[:, 0].tolist() == MANUAL_VALUES  # float equality: exactly as written
    assert isinstance(table.conversion, VoltsAsRecorded)
    assert table.sample_rate_hz == rate


# --- the old Gyrosoft tables ------------------------------------------------------------------------


@pytest.mark.parametrize("sep", ["\t", ";"])
@pytest.mark.parametrize("decimal", [".", ","])
def test_the_manuals_example_table_as_text_comes_back_exactly(tmp_path, sep, decimal):
    path = write(tmp_path / "manual.txt", old_text(sep, decimal))
    table = import_table(path, sample_rate_hz=100)
    assert_manual(table, "old-gyrosoft-text")
    assert table.name == "manual" and table.source == str(path)
    assert table.metadata["separator"] == {"\t": "tab", ";": ";"}[sep]
    assert table.metadata["decimal"] == decimal and table.metadata["channel_labels"] == ["Канал 0"]


@pytest.mark.parametrize("sep", ["\t", ";"])
def test_cp1251_windows_text_with_crlf_is_read(tmp_path, sep):
    path = write(tmp_path / "old.txt", old_text(sep, ",", newline="\r\n"), encoding="cp1251")
    with pytest.raises(UnicodeDecodeError):
        path.read_bytes().decode("utf-8")  # the test file really is not UTF-8
    table = import_table(path, 50)
    assert_manual(table, "old-gyrosoft-text", 50.0)
    assert table.metadata["encoding"] == "cp1251"


def test_excels_unicode_text_utf16_is_read(tmp_path):
    path = write(tmp_path / "unicode.txt", old_text("\t", ","), encoding="utf-16")
    table = import_table(path, 100)
    assert_manual(table, "old-gyrosoft-text")
    assert table.metadata["encoding"] == "utf-16"


@pytest.mark.parametrize("text_cells", [False, True], ids=["number-cells", "text-cells-comma"])
def test_the_manuals_example_table_as_xlsx_comes_back_exactly(tmp_path, text_cells):
    table = import_table(old_xlsx(tmp_path / "manual.xlsx", text_cells), 100)
    assert_manual(table, "old-gyrosoft-xlsx")
    assert table.metadata["sheet"] == "Лист1"
    assert table.metadata["decimal"] == ("," if text_cells else None)


def blocks_of(samples: int, width: int = 255):
    """Two channels in blocks of *width* columns, as the .xls era wrote long recordings."""
    out = []
    for first in range(0, samples, width):
        index = list(range(first, min(first + width, samples)))
        out.append(
            (
                index,
                {
                    "Канал 0": [f"{-1.289 + 0.001 * ((i * 7) % 23):.3f}" for i in index],
                    "Канал 1": [f"{0.5 - 0.001 * (i % 17):.3f}" for i in index],
                },
            )
        )
    return out


def test_repeated_256_column_blocks_are_joined_by_sample_index(tmp_path):
    blocks = blocks_of(600)
    text = old_text(";", ",", blocks=blocks)
    text = text.replace("\nТаблица", "\n\nТаблица")  # a blank line between blocks, as a user may leave
    table = import_table(write(tmp_path / "long.csv", text), 1000)
    assert table.format == "old-gyrosoft-text" and table.metadata["blocks"] == 3
    assert table.index.tolist() == list(range(600))
    expected = np.array(
        [[float(v) for v in ch] for _, chs in blocks for ch in zip(*chs.values(), strict=True)]
    )
    assert table.values.tolist() == expected.tolist()


def test_blocks_without_a_repeated_title_and_with_a_gap_between_them(tmp_path):
    first, second = (list(range(0, 4)), ["1.5", "2.5", "3.5", "4.5"]), (list(range(10, 12)), ["5.5", "6.5"])
    text = "Таблица\n" + "".join(
        "\t" + "\t".join(map(str, index)) + "\nКанал 0\t" + "\t".join(values) + "\n"
        for index, values in (first, second)
    )
    table = import_table(write(tmp_path / "gap.txt", text), 10)
    assert table.index.tolist() == [0, 1, 2, 3, 10, 11]
    assert table.values[:, 0].tolist() == [1.5, 2.5, 3.5, 4.5, 5.5, 6.5]


@pytest.mark.parametrize(
    ("fixture", "decimal"), [("old_manual.xls", None), ("old_text_cells.xls", ",")], ids=["numbers", "text"]
)
def test_real_xls_files_in_the_old_layout(fixture, decimal):
    table = import_table(DATA / fixture, 100)
    assert_manual(table, "old-gyrosoft-xls")
    assert table.metadata["sheet"] == "Лист1" and table.metadata["decimal"] == decimal


def test_a_long_xls_of_255_column_blocks_is_joined():
    table = import_table(DATA / "old_blocks.xls", 1000)
    assert table.format == "old-gyrosoft-xls" and table.metadata["blocks"] == 3
    i = np.arange(600)
    assert table.index.tolist() == i.tolist()
    assert table.values[:, 0].tolist() == [round(-1.289 + 0.001 * ((k * 7) % 23), 3) for k in i.tolist()]
    assert table.values[:, 1].tolist() == [round(0.5 - 0.001 * (k % 17), 3) for k in i.tolist()]


def test_the_old_layout_needs_the_sample_rate(tmp_path):
    for path in (
        write(tmp_path / "old.txt", old_text()),
        old_xlsx(tmp_path / "old.xlsx"),
        DATA / "old_manual.xls",
    ):
        with pytest.raises(SampleRateRequired, match=rf"{path.name}: .*no sample rate: it must be given"):
            import_table(path)


def test_the_format_is_told_by_content_not_extension(tmp_path):
    assert import_table(write(tmp_path / "old.xls", old_text()), 100).format == "old-gyrosoft-text"
    with pytest.raises(SampleRateRequired):  # the text's own problem, not "not an xls"
        import_table(tmp_path / "old.xls")
    renamed = tmp_path / "workbook.dat"
    renamed.write_bytes(old_xlsx(tmp_path / "w.xlsx").read_bytes())
    assert import_table(renamed, 100).format == "old-gyrosoft-xlsx"
    assert import_table(write(tmp_path / "t.txt", "time,v\n0,1\n0.5,2\n")).format == "text-table"


# --- other tools' text tables ------------------------------------------------------------------------


def test_a_generic_csv_with_a_gap(tmp_path):
    times = [0.000, 0.001, 0.002, 0.003, 0.007, 0.008]  # samples 4…6 missing
    lines = ["time_s,ch0,ch1"] + [f"{t:.3f},{0.1 * k + 0.01},{-k / 3}" for k, t in enumerate(times)]
    table = import_table(write(tmp_path / "other.csv", "\n".join(lines) + "\n"))
    assert table.format == "text-table" and table.sample_rate_hz == 1000.0
    assert table.index.tolist() == [0, 1, 2, 3, 7, 8]
    assert table.values.tolist() == [[0.1 * k + 0.01, -k / 3] for k in range(6)]  # exact floats
    assert isinstance(table.conversion, VoltsAsRecorded)
    assert table.metadata["columns"] == ["time_s", "ch0", "ch1"] and table.metadata["separator"] == ","


@pytest.mark.parametrize("sep", [";", "\t"])
def test_generic_tables_with_a_comma_decimal(tmp_path, sep):
    text = f"Время, с{sep}U, В\n0,00{sep}1,25\n0,02{sep}-0,5\n0,04{sep}2\n"
    table = import_table(write(tmp_path / "ru.txt", text, "cp1251"))
    assert table.sample_rate_hz == 50.0 and table.index.tolist() == [0, 1, 2]
    assert table.values[:, 0].tolist() == [1.25, -0.5, 2.0]
    assert table.metadata["decimal"] == "," and table.metadata["encoding"] == "cp1251"
    assert table.metadata["columns"] == ["Время, с", "U, В"]


def test_a_rate_that_is_no_round_number_and_a_late_start(tmp_path):
    rate = 1024.0
    lines = ["t\tv"] + [f"{12.5 + k / rate:.7f}\t{k}" for k in range(50)]
    table = import_table(write(tmp_path / "late.tsv", "\n".join(lines)))
    assert table.sample_rate_hz == rate and table.index.tolist() == list(range(12800, 12850))
    assert table.metadata["time_offset_s"] == 0.0


def test_a_start_between_clock_ticks_is_kept_as_an_offset(tmp_path):
    lines = ["t,v"] + [f"{0.004 + k * 0.01:.3f},{k}" for k in range(5)]
    table = import_table(write(tmp_path / "offset.csv", "\n".join(lines)))
    assert table.sample_rate_hz == 100.0 and table.index.tolist() == [0, 1, 2, 3, 4]
    assert table.metadata["time_offset_s"] == 0.004 and table.metadata["first_time_s"] == 0.004


def test_a_given_rate_must_agree_with_the_times(tmp_path):
    path = write(tmp_path / "t.csv", "t,v\n0,1\n0.01,2\n0.02,3\n")
    assert import_table(path, 100).sample_rate_hz == 100
    assert import_table(path, 200).index.tolist() == [0, 2, 4]  # on a 200 Hz clock: every other sample lost
    with pytest.raises(FileFormatError, match=r"t.csv: line 3: the time 0.01 s is not on the 150 Hz"):
        import_table(path, 150)


def test_irregular_times_are_refused_naming_the_row(tmp_path):
    lines = ["t;v"] + [f"{k / 100:.3f};1" for k in range(10)] + ["0.105;1", "0.110;1"]
    with pytest.raises(
        FileFormatError, match=r"irregular.csv: line 12: the time 0.105 s is not on the 100 Hz"
    ):
        import_table(write(tmp_path / "irregular.csv", "\n".join(lines)))


# --- Gyrosoft's own files: round trips ----------------------------------------------------------------


def gapped_recording(short_recording) -> MemoryRecording:
    rec = MemoryRecording()
    rec.begin(short_recording.info)
    _, codes = short_recording.rows(0, 300)
    rec.append(0, codes[:200])
    rec.add_gap(Gap(200, 50))
    rec.append(250, codes[200:])
    return rec


@pytest.mark.parametrize(
    ("suffix", "fmt"), [(".txt", "text"), (".tsv", "text"), (".csv", "text"), (".xlsx", "xlsx")]
)
def test_gyrosoft_exports_import_back_to_the_same_codes(tmp_path, short_recording, suffix, fmt):
    rec = gapped_recording(short_recording)
    path = export_recording(rec, tmp_path / f"run{suffix}")
    table = import_table(path)
    index, codes = rec.rows(0, rec.n_samples)
    assert table.format == f"gyrosoft-{fmt}" and table.name == "run"
    assert table.values.dtype == np.uint16 and np.array_equal(table.values, codes)
    assert np.array_equal(table.index, index) and table.index[200] == 250
    assert table.conversion == rec.conversion and table.sample_rate_hz == rec.sample_rate_hz
    assert table.metadata["format"] == "Gyrosoft recording" and table.metadata["samples_lost"] == 50


def test_gyrosofts_own_old_layout_xlsx_gives_codes_from_its_metadata(tmp_path, short_recording):
    from conftest import record

    from gyrosoft.settings import AcquisitionSettings

    rec = record(AcquisitionSettings(step_ms=500, points=50, channels=2, length_s=3))
    path = export_recording(rec, tmp_path / "old.xlsx", ExportOptions(legacy_layout=True))
    table = import_table(path)  # no rate needed: the Metadata sheet has it
    assert table.format == "gyrosoft-xlsx" and table.metadata["layout"] == "old"
    assert table.sample_rate_hz == 100.0 and isinstance(table.conversion, Conversion)
    assert np.array_equal(table.values, rec.rows(0, rec.n_samples)[1])
    with pytest.raises(FileFormatError, match="own sample rate is 100 Hz, not the 250 Hz given"):
        import_table(path, 250)


@pytest.mark.parametrize("suffix", [".txt", ".csv", ".xlsx"])
def test_a_volts_recording_exported_and_imported_is_unchanged(tmp_path, suffix):
    source = import_table(write(tmp_path / "src.txt", old_text(";", ",")), 100)
    info = table_info(Path(source.source), source.format, 100.0, 1, source.conversion, source.metadata)
    path = export_recording(TableRecording(info, source.index, source.values), tmp_path / f"volts{suffix}")
    table = import_table(path)
    assert table.format == ("gyrosoft-xlsx" if suffix == ".xlsx" else "gyrosoft-text")
    assert isinstance(table.conversion, VoltsAsRecorded) and table.values.dtype == np.float64
    assert table.values[:, 0].tolist() == MANUAL_VALUES and table.index.tolist() == MANUAL_INDEX
    assert "adc_bits" not in table.metadata


# --- bad files -----------------------------------------------------------------------------------------

GYRO_HEAD = (
    "# format: Gyrosoft recording\n# sample_rate_hz: 100\n# adc_bits: 12\n# adc_vmin_v: -5\n"
    "# adc_vmax_v: 5\n# gain: 1\ntime_s\tchannel_0_V\n"
)


@pytest.mark.parametrize(
    ("content", "message"),
    [
        (b"", r"bad.txt: empty file"),
        (b"\n\n  \n", r"bad.txt: no table in it"),
        (b"\x00\x01\x02binary", r"bad.txt: not a text table: a binary file"),
        (b"caf\xe9 \x98\n1,2\n", r"bad.txt: line 1: neither UTF-8 nor cp1251"),
        ("just some words\n", r"bad.txt: line 1: not a table Gyrosoft knows"),
        # generic tables
        ("t,a,b\n0,1,2\n1,3\n", r"bad.txt: line 3: 2 cells, the header \(line 1\) has 3"),
        ("t;a\n0;1;2\n", r"bad.txt: line 2: 3 cells, the header \(line 1\) has 2"),
        ("t;a\n0;1\n1;abc\n", r"bad.txt: line 3, column 2: 'abc' is not a number"),
        ("t;a\n0;1\n1;nan\n", r"bad.txt: line 3, column 2: 'nan' is not a number"),
        ("t;a\n0;1\n1;-inf\n", r"bad.txt: line 3, column 2: '-inf' is not a number"),
        ("t;a\n0;1\n1;1e999\n", r"bad.txt: line 3: a number too large"),
        ("t;a\n0;1\n1;\n", r"bad.txt: line 3, column 2: an empty cell"),
        (
            "t;a\n0,5;1\n1.5;2\n",
            r"bad.txt: line 3, column 1: '1.5' has '.' as its decimal mark, line 2, column 1",
        ),
        ("t;a\n0;1\n0;2\n", r"bad.txt: line 3: the time 0.0 s does not come after 0.0 s"),
        ("t;a\n", r"bad.txt: no rows of data after the header \(line 1\)"),
        # old tables
        (
            old_text().replace("-1.277", ""),
            r"bad.txt: line 3, column 16: Канал 0 has 14 values, fewer than the 15",
        ),
        (
            old_text().replace("-1.277", "-1.277\t-1.3"),
            r"line 3, column 17: Канал 0 has 16 values, more than",
        ),
        (old_text().replace("-1.284", "abc"), r"bad.txt: line 3, column 10: 'abc' is not a number"),
        (old_text().replace("-1.284", "NaN"), r"bad.txt: line 3, column 10: 'NaN' is not a number"),
        (old_text().replace("-1.284", "inf"), r"bad.txt: line 3, column 10: 'inf' is not a number"),
        (
            old_text().replace("\t-1.284\t", "\t\t"),
            r"line 3, column 10: an empty cell where a number belongs",
        ),
        (
            old_text().replace("-1.284", "-1,284"),
            r"line 3, column 10: '-1,284' has ',' as its decimal mark, line 3",
        ),
        (old_text().replace("\t7\t", "\t6\t"), r"bad.txt: line 2, column 9: sample index 6 after 6"),
        (
            old_text().replace("\t7\t", "\t7.5\t"),
            r"bad.txt: line 2, column 9: '7.5' is not a whole sample index",
        ),
        (
            old_text().replace("Канал 0", "Channel 0"),
            r"bad.txt: line 3, column 1: 'Channel 0': expected 'Канал N'",
        ),
        ("Таблица\n\t0\t1\n", r"bad.txt: line 2: sample indices with no 'Канал' row"),
        # Gyrosoft's own text
        (GYRO_HEAD + "0\t1.2345\n", r"bad.txt: row 8: values are not those of the ADC"),
        (GYRO_HEAD + "0\tabc\n", r"bad.txt: line 8"),
        ((GYRO_HEAD + "# device: Gerät\n0\t1\n").encode("latin-1"), r"bad.txt: not a text file in UTF-8"),
    ],
)
def test_bad_text_files_are_refused_naming_the_place(tmp_path, content, message):
    path = write(tmp_path / "bad.txt", content)
    before = sorted(tmp_path.iterdir())
    with pytest.raises(FileFormatError, match=message):
        import_table(path, 100)
    assert sorted(tmp_path.iterdir()) == before  # nothing written beside it


def test_one_row_of_a_generic_table_needs_the_rate(tmp_path):
    path = write(tmp_path / "one.csv", "t;a\n5;1\n")
    with pytest.raises(SampleRateRequired, match=r"one.csv: one row: its sample rate cannot be told"):
        import_table(path)
    assert import_table(path, 2).index.tolist() == [10]


def test_a_missing_file_and_a_folder(tmp_path):
    with pytest.raises(FileFormatError, match="no such file"):
        import_table(tmp_path / "absent.txt")
    with pytest.raises(FileFormatError, match="not a file"):
        import_table(tmp_path)


def test_a_huge_file_is_refused_before_it_is_read(tmp_path, monkeypatch):
    path = tmp_path / "huge.txt"
    with open(path, "wb") as fh:  # sparse: no disk used
        fh.truncate(MAX_IMPORT_BYTES + 1)

    def read_all(*args):
        raise AssertionError("the file was read")

    monkeypatch.setattr(importing, "_read_bytes", read_all)
    with pytest.raises(
        FileFormatError, match=r"huge.txt: refused: 268,435,457 bytes is more than .* \(256 MiB\)"
    ):
        import_table(path)


def test_an_xlsx_that_is_not_a_zip(tmp_path):
    path = write(tmp_path / "fake.xlsx", b"PK? no, just text that claims to be a workbook\x00")
    with pytest.raises(FileFormatError, match=r"fake.xlsx: not a readable xlsx workbook: not a zip archive"):
        import_table(path, 100)


def test_an_xls_that_is_neither_excel_nor_text(tmp_path):
    path = write(tmp_path / "fake.xls", b"\x01\x02 binary junk \x00\xff")
    with pytest.raises(
        FileFormatError,
        match=r"fake.xls: not a readable xls workbook: not an Excel 97-2003 \(BIFF\) file; nor a text",
    ):
        import_table(path, 100)


def test_a_truncated_xlsx(tmp_path):
    whole = old_xlsx(tmp_path / "whole.xlsx").read_bytes()
    path = write(tmp_path / "cut.xlsx", whole[: len(whole) // 2])
    with pytest.raises(
        FileFormatError, match=r"cut.xlsx: not a readable xlsx workbook: truncated or damaged"
    ):
        import_table(path, 100)


def test_a_truncated_xls(tmp_path):
    whole = (DATA / "old_manual.xls").read_bytes()
    path = write(tmp_path / "cut.xls", whole[:1536])
    with pytest.raises(FileFormatError, match=r"cut.xls: not a readable xls workbook"):
        import_table(path, 100)


def rewrite_member(
    source: Path, target: Path, member: str, content: bytes, method=zipfile.ZIP_DEFLATED
) -> Path:
    with zipfile.ZipFile(source) as zin, zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as zout:
        for info in zin.infolist():
            data = content if info.filename == member else zin.read(info)
            zout.writestr(info.filename, data, compress_type=method)
    return target


@pytest.fixture
def no_openpyxl(monkeypatch):
    """Fails the test if openpyxl is asked to open the workbook."""

    def refuse(*args, **kwargs):
        raise AssertionError("openpyxl touched the file")

    monkeypatch.setattr(openpyxl, "load_workbook", refuse)
    monkeypatch.setattr("openpyxl.reader.excel.load_workbook", refuse)


def test_a_zip_bomb_is_refused_by_its_compression_ratio_before_openpyxl(tmp_path, no_openpyxl):
    source = tmp_path / "ok.xlsx"
    wb = Workbook()
    wb.active.append(["Таблица"])
    wb.save(source)
    bomb = rewrite_member(source, tmp_path / "bomb.xlsx", "xl/worksheets/sheet1.xml", b"\0" * (20 << 20))
    with pytest.raises(
        FileFormatError, match=r"bomb.xlsx: refused: xl/worksheets/sheet1.xml would unpack .* limit of 100"
    ):
        import_table(bomb, 100)


def test_a_zip_bomb_is_refused_by_its_unpacked_size_before_openpyxl(tmp_path, monkeypatch, no_openpyxl):
    path = old_xlsx(tmp_path / "big.xlsx")
    monkeypatch.setattr(reading, "MAX_XLSX_UNPACKED_BYTES", 4096)
    with pytest.raises(
        FileFormatError, match=r"big.xlsx: refused: it would unpack to .* bytes, more than the limit of 4,096"
    ):
        import_table(path, 100)


BILLION_LAUGHS = b"""<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE lolz [
 <!ENTITY lol "lol">
 <!ENTITY lol2 "&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;">
 <!ENTITY lol3 "&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;">
 <!ENTITY lol4 "&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;">
 <!ENTITY lol5 "&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;">
 <!ENTITY lol6 "&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;">
 <!ENTITY lol7 "&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;">
 <!ENTITY lol8 "&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;">
 <!ENTITY lol9 "&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;">
]>
<worksheet xmlns="http://schemas.openxmlformats.org/spreadsheetml/2006/main"><sheetData>
<row r="1"><c r="A1" t="inlineStr"><is><t>&lol9;</t></is></c></row>
</sheetData></worksheet>
"""


def test_defusedxml_is_installed_and_used_by_openpyxl():
    import defusedxml  # noqa: F401 - a declared dependency

    assert openpyxl.DEFUSEDXML is True


def test_a_billion_laughs_sheet_is_refused_before_openpyxl(tmp_path, no_openpyxl):
    source = old_xlsx(tmp_path / "ok.xlsx")
    path = rewrite_member(source, tmp_path / "laughs.xlsx", "xl/worksheets/sheet1.xml", BILLION_LAUGHS)
    with pytest.raises(
        FileFormatError, match=r"laughs.xlsx: refused: xl/worksheets/sheet1.xml declares a document type"
    ):
        import_table(path, 100)


def test_a_billion_laughs_sheet_past_the_prologue_scan_is_stopped_by_defusedxml(tmp_path):
    """Hidden behind 64 KiB of comment, the declaration escapes the quick scan; defusedxml refuses it."""
    source = old_xlsx(tmp_path / "ok.xlsx")
    padded = BILLION_LAUGHS.replace(b"?>\n", b"?>\n<!--" + b" " * (70 << 10) + b"-->\n", 1)
    path = rewrite_member(source, tmp_path / "laughs.xlsx", "xl/worksheets/sheet1.xml", padded)
    with pytest.raises(
        FileFormatError, match=r"laughs.xlsx: .*refused: its XML declares entities .*Forbidden"
    ):
        import_table(path, 100)


@pytest.mark.parametrize(
    ("cell", "message"),
    [("NaN", r"cell J3: 'NaN' is not a number"), ("#NUM!", r"cell J3: '#NUM!' is not a number")],
    ids=["nan-text", "error-cell"],
)
def test_nan_in_an_xlsx_number_cell(tmp_path, cell, message):
    wb = openpyxl.load_workbook(old_xlsx(tmp_path / "ok.xlsx"))
    wb.active["J3"] = cell  # openpyxl stores "#NUM!" as an error cell, as Excel writes a NaN result
    wb.save(tmp_path / "nan.xlsx")
    with pytest.raises(FileFormatError, match=rf"nan.xlsx: sheet Лист1, {message}"):
        import_table(tmp_path / "nan.xlsx", 100)


def test_a_nan_number_openpyxl_cannot_read_names_the_sheet_and_row(tmp_path):
    source = old_xlsx(tmp_path / "ok.xlsx")
    with zipfile.ZipFile(source) as z:
        sheet = z.read("xl/worksheets/sheet1.xml")
    assert b"<v>-1.284</v>" in sheet
    damaged = sheet.replace(b"<v>-1.284</v>", b"<v>NaN</v>")
    path = rewrite_member(source, tmp_path / "nan.xlsx", "xl/worksheets/sheet1.xml", damaged)
    with pytest.raises(
        FileFormatError, match=r"nan.xlsx: not a readable xlsx workbook .*NaN.* \(sheet Лист1, row 3\)"
    ):
        import_table(path, 100)


def test_bad_cells_in_an_xlsx_name_the_sheet_and_cell(tmp_path):
    wb = Workbook()
    ws = wb.active
    ws.title = "Data"
    ws.append(["Таблица"])
    ws.append([None, 0, 1, 2, 3])
    ws.append(["Канал 0", 1.5, "abc", 2.5, 3.5])
    wb.save(tmp_path / "text.xlsx")
    with pytest.raises(FileFormatError, match=r"text.xlsx: sheet Data, cell C3: 'abc' is not a number"):
        import_table(tmp_path / "text.xlsx", 100)
    ws["C3"], ws["E3"] = 2.0, None
    wb.save(tmp_path / "short.xlsx")
    with pytest.raises(
        FileFormatError, match=r"short.xlsx: sheet Data, cell E3: Канал 0 has 3 values, fewer than the 4"
    ):
        import_table(tmp_path / "short.xlsx", 100)


def test_a_bad_cell_in_an_xls_names_the_sheet_and_cell():
    with pytest.raises(
        FileFormatError, match=r"old_bad_cell.xls: sheet Лист1, cell E3: 'abc' is not a number"
    ):
        import_table(DATA / "old_bad_cell.xls", 100)


def test_an_xlsx_of_another_layout(tmp_path):
    wb = Workbook()
    wb.active.append(["Something", "else"])
    wb.save(tmp_path / "other.xlsx")
    with pytest.raises(
        FileFormatError, match=r"other.xlsx: sheet Sheet, cell A1: 'Something': neither the old"
    ):
        import_table(tmp_path / "other.xlsx", 100)


def test_a_damaged_gyrosoft_xlsx_names_sheet_and_row(tmp_path, short_recording):
    path = export_recording(short_recording, tmp_path / "run.xlsx")
    wb = openpyxl.load_workbook(path)
    wb["Data"]["B5"] = "oops"
    wb.save(path)
    with pytest.raises(FileFormatError, match=r"run.xlsx: sheet Data, row 5: not a row of numbers"):
        import_table(path)


def test_the_sample_rate_given_must_be_a_positive_number(tmp_path):
    path = write(tmp_path / "old.txt", old_text())
    for bad in (0, -5, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="positive"):
            import_table(path, bad)


def test_reading_a_recording_still_refuses_an_imported_volts_export(tmp_path):
    """Replay needs codes: an export of volts says why it cannot be replayed."""
    source = import_table(write(tmp_path / "src.txt", old_text()), 100)
    info = table_info(Path(source.source), source.format, 100.0, 1, source.conversion, source.metadata)
    path = export_recording(TableRecording(info, source.index, source.values), tmp_path / "v.txt")
    with pytest.raises(FileFormatError, match="holds volts as recorded"):
        reading.read_recording(path)
