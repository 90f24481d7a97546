"""Importing tables: Gyrosoft's own exports, the old Gyrosoft's tables, and other tools' text tables.

:func:`import_table` tells the format from the file's content (a zip is an xlsx, an OLE2
compound file an .xls, anything else is read as text) and returns a complete
:class:`ImportedTable`, or raises :class:`FileFormatError` naming the file and the line, row or
cell: nothing is ever half-imported.

- Gyrosoft's own exports (.txt/.tsv/.csv text and .xlsx) come back as their exact ADC codes with
  their conversion (or, for an export of a recording held as volts, as those volts), through
  :mod:`gyrosoft.storage.reading`.
- The old Gyrosoft tables (text with tab or ``;`` separators, ``.`` or ``,`` decimal marks, UTF-8
  or cp1251; .xlsx; real .xls): a title row ``Таблица``, a row of sample indices (its first cell
  empty), then rows ``Канал 0``, ``Канал 1`` … of values in volts; several such blocks one after
  another (the .xls era held 256 columns a row) are joined by sample index. Values are kept
  exactly as written, as float64 volts (:class:`VoltsAsRecorded`). The old tables hold no sample
  rate: it must be given.
- Text tables from other tools: a header row (optional), then a time column in seconds and one
  column per channel, separated by commas, semicolons or tabs (with ``;`` or tabs a ``,``
  decimal mark is read too). The sample rate comes from the times, which must lie on one clock
  (to :data:`TIME_TOLERANCE` of a period beyond the rounding of the times as written); whole
  missing periods are gaps.

Limits: a file larger than :data:`MAX_IMPORT_BYTES` is refused before it is read; an xlsx is
first checked by :func:`gyrosoft.storage.reading.check_xlsx_archive` (zip bomb, XML entities).
A text table takes about three times its size in memory while it is parsed.
"""

from __future__ import annotations

import array
import codecs
import io
import itertools
import math
import os
import re
import warnings
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from gyrosoft.acquisition.adc import Conversion, VoltsAsRecorded
from gyrosoft.i18n import QT_TRANSLATE_NOOP, Message
from gyrosoft.settings import MAX_CHANNELS
from gyrosoft.storage.metadata import FORMAT_NAME, VOLTS_RULE
from gyrosoft.storage.reading import (
    GRID_TOLERANCE,
    METADATA_LACKS,
    NO_SUCH_FILE,
    TOO_MANY_CHANNELS,
    FileFormatError,
    LoadedVolts,
    read_export,
    read_workbook,
    xlsx_failure,
    xlsx_metadata,
)

MAX_IMPORT_BYTES = 256 << 20  # 256 MiB: ~8 million rows of a 2-channel text table
TIME_TOLERANCE = 0.05  # sample periods a time may be off its clock, beyond its written rounding
OLD_TITLE = "Таблица"
OLD_CHANNEL = re.compile(r"Канал\s*(\d+)", re.IGNORECASE)
OLE2_MAGIC = b"\xd0\xcf\x11\xe0\xa1\xb1\x1a\xe1"
ZIP_MAGIC = (b"PK\x03\x04", b"PK\x05\x06")
WORKBOOK_SUFFIXES = {".xlsx": "xlsx", ".xlsm": "xlsx", ".xls": "xls"}
SEPARATOR_NAMES = {"\t": "tab", ";": ";", ",": ","}
_NUMBER = re.compile(r"[+-]?(?:\d+(?:[.,]\d*)?|[.,]\d+)(?:[eE][+-]?\d+)?")
_SPACES_ONLY = re.compile(rb"(?m)^[ \t]+(?=\r?$)")
_LONE_CR = re.compile(rb"\r(?!\n)")
_GYROSOFT_LINE = re.compile(r"#\s*format:\s*" + re.escape(FORMAT_NAME) + r"\s*")


class SampleRateRequired(FileFormatError):
    """The table does not say its sample rate (the old Gyrosoft's tables): call again with one."""


class _NotATextTable(FileFormatError):
    """Not text, or text in none of the known layouts (a workbook's name may then be said)."""


@dataclass(frozen=True)
class ImportedTable:
    name: str  # suggested recording name (the file's stem)
    source: str  # the path read
    # gyrosoft-text | gyrosoft-xlsx | old-gyrosoft-text | old-gyrosoft-xlsx | old-gyrosoft-xls | text-table
    format: str
    sample_rate_hz: float
    index: np.ndarray  # int64 sample index of each row (gaps allowed, strictly increasing)
    values: np.ndarray  # (rows, channels): uint16 codes with a Conversion, float64 volts with VoltsAsRecorded
    conversion: Conversion | VoltsAsRecorded
    metadata: dict[str, Any] = field(default_factory=dict)  # what the file said

    @property
    def channels(self) -> int:
        return int(self.values.shape[1])


def import_table(path: Path | str, sample_rate_hz: float | None = None) -> ImportedTable:
    """Read *path* as a table of samples, whatever of the known formats it is.

    *sample_rate_hz* is needed for the old Gyrosoft tables, which do not say; for files that do
    say (Gyrosoft's exports, tables with a time column) a rate given must agree with theirs.
    """
    path = Path(path)
    if sample_rate_hz is not None:
        sample_rate_hz = float(sample_rate_hz)
        if not (math.isfinite(sample_rate_hz) and sample_rate_hz > 0):
            raise ValueError(f"the sample rate must be a positive number, not {sample_rate_hz!r}")
    try:
        size = path.stat().st_size
        if not path.is_file():
            raise FileFormatError(QT_TRANSLATE_NOOP("Import", "{file}: not a file"), file=path)
        with open(path, "rb") as fh:
            magic = fh.read(8)
    except FileNotFoundError:
        raise FileFormatError(NO_SUCH_FILE, file=path) from None
    except OSError as exc:
        raise FileFormatError(
            QT_TRANSLATE_NOOP("Import", "{file}: cannot be read ({reason})"),
            file=path,
            reason=exc.strerror or exc,
        ) from None
    if size == 0:
        raise FileFormatError(QT_TRANSLATE_NOOP("Import", "{file}: empty file"), file=path.name)
    if size > MAX_IMPORT_BYTES:
        raise FileFormatError(
            QT_TRANSLATE_NOOP(
                "Import",
                "{file}: refused: {size:,} bytes is more than the {limit:,} bytes ({mib} MiB) a file to "
                "import may have",
            ),
            file=path.name,
            size=size,
            limit=MAX_IMPORT_BYTES,
            mib=MAX_IMPORT_BYTES >> 20,
        )
    table = _import(path, magic, sample_rate_hz)
    if table.channels > MAX_CHANNELS:
        raise FileFormatError(TOO_MANY_CHANNELS, file=path.name, channels=table.channels, most=MAX_CHANNELS)
    return table


def _import(path: Path, magic: bytes, sample_rate_hz: float | None) -> ImportedTable:
    if magic.startswith(ZIP_MAGIC):
        return _import_xlsx(path, sample_rate_hz)
    if magic == OLE2_MAGIC:
        return _import_xls(path, sample_rate_hz)
    try:
        return _import_text(path, sample_rate_hz)
    except _NotATextTable as exc:
        kind = WORKBOOK_SUFFIXES.get(path.suffix.lower())
        if kind is None:
            raise
        if kind == "xlsx":
            what = QT_TRANSLATE_NOOP("Import", "not a zip archive, as an xlsx is")
        else:
            what = QT_TRANSLATE_NOOP("Import", "not an Excel 97-2003 (BIFF) file")
        reason = str(exc).removeprefix(f"{path.name}: ")  # the text table's reason, in English
        raise FileFormatError(
            QT_TRANSLATE_NOOP(
                "Import", "{file}: not a readable {kind} workbook: {what}; nor a text table ({reason})"
            ),
            file=path.name,
            kind=kind,
            what=Message("Import", what),
            reason=reason,
        ) from None


# --- shared ---------------------------------------------------------------------------------------


def _read_bytes(path: Path) -> bytes:
    with open(path, "rb") as fh:
        # As much as the file holds (and one byte more, to see it grow): a read of the limit
        # itself would set aside 256 MiB for a file of a few bytes.
        size = os.fstat(fh.fileno()).st_size
        data = fh.read(min(size, MAX_IMPORT_BYTES) + 1)
        if len(data) > size:  # it grew since it was measured: the rest, up to the limit
            data += fh.read(MAX_IMPORT_BYTES + 1 - len(data))
    if len(data) > MAX_IMPORT_BYTES:  # it grew since it was measured
        raise FileFormatError(
            QT_TRANSLATE_NOOP("Import", "{file}: refused: more than {limit:,} bytes"),
            file=path.name,
            limit=MAX_IMPORT_BYTES,
        )
    return data


def _need_rate(name: str, rate: float | None) -> float:
    if rate is None:
        raise SampleRateRequired(
            QT_TRANSLATE_NOOP(
                "Import",
                "{file}: an old Gyrosoft table holds no sample rate: it must be given "
                "(samples/s per channel, e.g. --sample-rate HZ)",
            ),
            file=name,
        )
    return rate


def _check_given_rate(name: str, given: float | None, own: float) -> None:
    if given is not None and not math.isclose(given, own, rel_tol=1e-9):
        raise FileFormatError(
            QT_TRANSLATE_NOOP(
                "Import", "{file}: the file's own sample rate is {own:g} Hz, not the {given:g} Hz given"
            ),
            file=name,
            own=own,
            given=given,
        )


def _import_gyrosoft(path: Path, rate: float | None, kind: str) -> ImportedTable:
    loaded = read_export(path, kind=kind)
    _check_given_rate(path.name, rate, loaded.sample_rate_hz)
    values = loaded.volts if isinstance(loaded, LoadedVolts) else loaded.codes
    return ImportedTable(
        path.stem,
        str(path),
        f"gyrosoft-{kind}",
        loaded.sample_rate_hz,
        loaded.index,
        values,
        loaded.conversion,
        dict(loaded.metadata),
    )


NOT_A_NUMBER = QT_TRANSLATE_NOOP("Import", "{value!r} is not a number")
SHEET_EMPTY = QT_TRANSLATE_NOOP("Import", "{file}: sheet {sheet} is empty")
NOT_AN_XLS = QT_TRANSLATE_NOOP("Import", "{file}: not a readable xls workbook ({kind}: {reason})")


class _Places:
    """How to name a place in the file: ``line 3, column 2`` or ``sheet Data, cell B3``."""

    def __init__(self, sheet: str | None = None) -> None:
        self.sheet = sheet

    def row(self, r: int) -> Message:
        if self.sheet is None:
            return Message("Import", QT_TRANSLATE_NOOP("Import", "line {line}"), {"line": r})
        words = QT_TRANSLATE_NOOP("Import", "sheet {sheet}, row {row}")
        return Message("Import", words, {"sheet": self.sheet, "row": r})

    def cell(self, r: int, c: int) -> Message:
        if self.sheet is None:
            words = QT_TRANSLATE_NOOP("Import", "line {line}, column {column}")
            return Message("Import", words, {"line": r, "column": c + 1})
        from openpyxl.utils import get_column_letter

        words = QT_TRANSLATE_NOOP("Import", "sheet {sheet}, cell {cell}")
        return Message("Import", words, {"sheet": self.sheet, "cell": f"{get_column_letter(c + 1)}{r}"})


class _Cells:
    """Numbers from cells, with one decimal mark for the whole file."""

    def __init__(self, name: str, places: _Places) -> None:
        self.name, self.places = name, places
        self.decimal: str | None = None
        self._decimal_at: Message | None = None

    def error(self, r: int, c: int, text: str, /, **params: Any) -> FileFormatError:
        """The error at a cell: *text* marked in the ``Import`` context, with its fields."""
        return FileFormatError(
            QT_TRANSLATE_NOOP("Import", "{file}: {place}: {problem}"),
            file=self.name,
            place=self.places.cell(r, c),
            problem=Message("Import", text, params),
        )

    def number(self, value: Any, r: int, c: int) -> float:
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            v = float(value)
            if not math.isfinite(v):
                raise self.error(
                    r, c, QT_TRANSLATE_NOOP("Import", "{value!r} is not a finite number"), value=value
                )
            return v
        if value is None or (isinstance(value, str) and not value.strip()):
            raise self.error(r, c, QT_TRANSLATE_NOOP("Import", "an empty cell where a number belongs"))
        if not isinstance(value, str):
            raise self.error(r, c, NOT_A_NUMBER, value=value)
        s = value.strip()
        if _NUMBER.fullmatch(s) is None:
            raise self.error(r, c, NOT_A_NUMBER, value=s)
        mark = "," if "," in s else "." if "." in s else None
        if mark is not None:
            if self.decimal is None:
                self.decimal, self._decimal_at = mark, self.places.cell(r, c)
            elif mark != self.decimal:
                raise self.error(
                    r,
                    c,
                    QT_TRANSLATE_NOOP(
                        "Import", "{value!r} has {mark!r} as its decimal mark, {first} has {had!r}"
                    ),
                    value=s,
                    mark=mark,
                    first=self._decimal_at,
                    had=self.decimal,
                )
        v = float(s.replace(",", "."))
        if not math.isfinite(v):
            raise self.error(r, c, QT_TRANSLATE_NOOP("Import", "{value!r} is too large a number"), value=s)
        return v


def _trim(row: Sequence[Any]) -> list[Any]:
    """The row without its trailing empty cells."""
    end = len(row)
    while end and (row[end - 1] is None or (isinstance(row[end - 1], str) and not row[end - 1].strip())):
        end -= 1
    return list(row[:end])


def _label(value: Any) -> Any:
    return value.strip().lstrip("\ufeff").strip().strip('"') if isinstance(value, str) else value


def _is_title(value: Any) -> bool:
    return isinstance(value, str) and _label(value).casefold() == OLD_TITLE.casefold()


# --- the old Gyrosoft layout ----------------------------------------------------------------------


@dataclass
class _Block:
    row: int
    index: array.array
    channels: dict[str, array.array] = field(default_factory=dict)


@dataclass(frozen=True)
class _OldTable:
    index: np.ndarray
    values: np.ndarray
    labels: list[str]
    blocks: int
    decimal: str | None


def _parse_old(name: str, rows: Iterable[tuple[int, Sequence[Any]]], places: _Places) -> _OldTable:
    """Blocks of (title, sample indices, channel rows), joined by sample index."""
    cells = _Cells(name, places)
    blocks: list[_Block] = []
    current: _Block | None = None
    seen_title = False
    for r, raw in rows:
        row = _trim(raw)
        if not row:
            continue
        label = _label(row[0])
        if _is_title(label):
            if current is not None and not current.channels:
                raise cells.error(
                    r,
                    0,
                    QT_TRANSLATE_NOOP("Import", "a new table begins before any 'Канал' row of the one above"),
                )
            seen_title, current = True, None
            continue
        if label is None or label == "":
            if not seen_title:
                raise cells.error(
                    r, 0, QT_TRANSLATE_NOOP("Import", "expected the title {title!r} first"), title=OLD_TITLE
                )
            if current is not None and not current.channels:
                raise cells.error(
                    r,
                    0,
                    QT_TRANSLATE_NOOP(
                        "Import", "a second row of sample indices, with no 'Канал' row after the first"
                    ),
                )
            current = _Block(r, _indices(cells, row, r))
            blocks.append(current)
            continue
        if isinstance(label, str) and OLD_CHANNEL.fullmatch(label):
            if current is None:
                raise cells.error(
                    r,
                    0,
                    QT_TRANSLATE_NOOP("Import", "{label!r} before any row of sample indices"),
                    label=label,
                )
            if label in current.channels:
                raise cells.error(
                    r,
                    0,
                    QT_TRANSLATE_NOOP("Import", "{label!r} a second time in the table of {place}"),
                    label=label,
                    place=places.row(current.row),
                )
            n, values = len(current.index), row[1:]
            if len(values) < n:
                raise cells.error(
                    r,
                    len(values) + 1,
                    QT_TRANSLATE_NOOP(
                        "Import", "{label} has {k} values, fewer than the {n} sample indices of {place}"
                    ),
                    label=label,
                    k=len(values),
                    n=n,
                    place=places.row(current.row),
                )
            if len(values) > n:
                raise cells.error(
                    r,
                    n + 1,
                    QT_TRANSLATE_NOOP(
                        "Import", "{label} has {k} values, more than the {n} sample indices of {place}"
                    ),
                    label=label,
                    k=len(values),
                    n=n,
                    place=places.row(current.row),
                )
            current.channels[label] = array.array(
                "d", (cells.number(v, r, c) for c, v in enumerate(values, 1))
            )
            continue
        raise cells.error(
            r,
            0,
            QT_TRANSLATE_NOOP(
                "Import", "{label!r}: expected 'Канал N', a row of sample indices or {title!r}"
            ),
            label=label,
            title=OLD_TITLE,
        )
    if not blocks:
        raise FileFormatError(
            QT_TRANSLATE_NOOP("Import", "{file}: an old Gyrosoft table with no row of sample indices"),
            file=name,
        )
    if not blocks[-1].channels:
        raise FileFormatError(
            QT_TRANSLATE_NOOP("Import", "{file}: {place}: sample indices with no 'Канал' row after them"),
            file=name,
            place=places.row(blocks[-1].row),
        )
    labels = list(blocks[0].channels)
    for block in blocks[1:]:
        if list(block.channels) != labels:
            raise FileFormatError(
                QT_TRANSLATE_NOOP(
                    "Import", "{file}: {place}: this table has the channels {these}, the first one {first}"
                ),
                file=name,
                place=places.row(block.row),
                these=list(block.channels),
                first=labels,
            )
    index = np.concatenate([np.frombuffer(b.index, dtype=np.int64) for b in blocks])
    back = np.flatnonzero(np.diff(index) <= 0)
    if back.size:
        k = int(back[0]) + 1
        for block in blocks:
            if k < len(block.index):
                break
            k -= len(block.index)
        raise cells.error(
            block.row,
            k + 1,
            QT_TRANSLATE_NOOP(
                "Import",
                "sample index {index} after {before}: the indices must increase "
                "(tables in order, none repeated)",
            ),
            index=block.index[k],
            before=index[int(back[0])],
        )
    values = np.empty((index.size, len(labels)), dtype=np.float64)
    for ch, label in enumerate(labels):
        values[:, ch] = np.concatenate([np.frombuffer(b.channels[label], dtype=np.float64) for b in blocks])
    return _OldTable(index, values, labels, len(blocks), cells.decimal)


def _indices(cells: _Cells, row: list[Any], r: int) -> array.array:
    out = array.array("q")
    for c, value in enumerate(row[1:], 1):
        v = cells.number(value, r, c)
        if v != math.floor(v) or abs(v) > 2**53:
            raise cells.error(
                r, c, QT_TRANSLATE_NOOP("Import", "{value!r} is not a whole sample index"), value=value
            )
        out.append(int(v))
    if not out:
        raise cells.error(r, 1, QT_TRANSLATE_NOOP("Import", "a row of sample indices with none in it"))
    return out


def _old_result(path: Path, fmt: str, rate: float, table: _OldTable, **extra: Any) -> ImportedTable:
    metadata = {
        "format": fmt,
        **extra,
        # a sheet's number cells have no decimal mark; text cells (and text files) do
        "decimal": table.decimal or ("." if fmt == "old-gyrosoft-text" else None),
        "channel_labels": table.labels,
        "blocks": table.blocks,
        "sample_rate_source": "given",
    }
    return ImportedTable(
        path.stem, str(path), fmt, rate, table.index, table.values, VoltsAsRecorded(), metadata
    )


# --- text -----------------------------------------------------------------------------------------


def _text_bytes(name: str, data: bytes) -> tuple[bytes, str, str]:
    """(bytes to parse, the codec for them, what the file was): UTF-8 (with or without a BOM),
    UTF-16 with a BOM (re-encoded as UTF-8), or else cp1251, the old program's Windows encoding."""
    if data.startswith(codecs.BOM_UTF8):
        data, label = data[len(codecs.BOM_UTF8) :], "utf-8-sig"
    elif data.startswith((codecs.BOM_UTF16_LE, codecs.BOM_UTF16_BE)):
        try:
            return data.decode("utf-16").encode("utf-8"), "utf-8", "utf-16"
        except UnicodeDecodeError as exc:
            raise _NotATextTable(
                QT_TRANSLATE_NOOP("Import", "{file}: not valid UTF-16 text (byte {byte})"),
                file=name,
                byte=exc.start,
            ) from None
    else:
        label = "utf-8"
    if b"\x00" in data:
        raise _NotATextTable(
            QT_TRANSLATE_NOOP("Import", "{file}: not a text table: a binary file (it holds NUL bytes)"),
            file=name,
        )
    if data.isascii():
        return data, "utf-8", label
    try:
        data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        try:
            data.decode("cp1251")
        except UnicodeDecodeError:
            raise _NotATextTable(
                QT_TRANSLATE_NOOP(
                    "Import", "{file}: line {line}: neither UTF-8 nor cp1251 (Russian Windows) text"
                ),
                file=name,
                line=line,
            ) from None
        return data, "cp1251", "cp1251"
    return data, "utf-8", label


def _lines(data: bytes, pos: int, lineno: int) -> Iterator[tuple[int, int, int, bytes]]:
    """(line number, its offset, the offset after it, the line without its end) from *pos* on."""
    n = len(data)
    while pos < n:
        end = data.find(b"\n", pos)
        after = n if end < 0 else end + 1
        line = data[pos : n if end < 0 else end]
        yield lineno, pos, after, line[:-1] if line.endswith(b"\r") else line
        pos, lineno = after, lineno + 1


def _import_text(path: Path, rate: float | None) -> ImportedTable:
    name = path.name
    data, codec, label = _text_bytes(name, _read_bytes(path))
    if b"\r" in data:  # old Mac line ends (CR alone) are line ends too
        data = _LONE_CR.sub(b"\n", data)
    comments: list[str] = []
    first: tuple[int, int, int, str] | None = None
    for lineno, start, after, raw in _lines(data, 0, 1):
        line = raw.decode(codec)
        if line.strip().startswith("#"):
            comments.append(line.strip())
        elif line.strip():
            first = (lineno, start, after, line)
            break
    if any(_GYROSOFT_LINE.fullmatch(c) for c in comments):
        return _import_gyrosoft(path, rate, "text")
    if first is None:
        raise _NotATextTable(
            QT_TRANSLATE_NOOP("Import", "{file}: no table in it (only blank or comment lines)"), file=name
        )
    if _is_title(re.split(r"[\t;,]", first[3].strip(), maxsplit=1)[0]):
        return _import_old_text(path, data.decode(codec), label, first[0], _need_rate(name, rate))
    return _import_generic(path, data, codec, label, first, len(comments), rate)


def _import_old_text(path: Path, text: str, encoding: str, title_line: int, rate: float) -> ImportedTable:
    name = path.name
    lines = [line.removesuffix("\r") for line in text.split("\n")[title_line - 1 :]]
    sep = next((s for line in lines[:8] for s in ("\t", ";") if s in line), None)
    if sep is None:
        raise FileFormatError(
            QT_TRANSLATE_NOOP(
                "Import", "{file}: line {line}: an old Gyrosoft table, but not tab- or ;-separated"
            ),
            file=name,
            line=title_line,
        )
    rows = ((title_line + i, line.split(sep)) for i, line in enumerate(lines))
    table = _parse_old(name, rows, _Places())
    return _old_result(
        path, "old-gyrosoft-text", rate, table, encoding=encoding, separator=SEPARATOR_NAMES[sep]
    )


def _numeric(cells: list[str]) -> bool:
    return all(_NUMBER.fullmatch(c.strip()) for c in cells)


def _split(line: str, sep: str) -> list[str]:
    """A header or first row's cells, a cell's surrounding quotes removed (as spreadsheets write
    them). Plain splitting: no cell of a numeric table holds its separator, and no length limit."""
    return [c.strip().strip('"').strip() for c in line.split(sep)]


def _import_generic(
    path: Path,
    data: bytes,
    codec: str,
    encoding: str,
    first: tuple[int, int, int, str],
    comment_lines: int,
    rate: float | None,
) -> ImportedTable:
    name = path.name
    lineno, start, after, line = first
    following = next(
        ((n, raw.decode(codec)) for n, _, _, raw in _lines(data, after, lineno + 1) if raw.strip()), None
    )
    header: list[str] | None = None
    mismatch: Message | None = None
    for sep in ("\t", ";", ","):
        head = _split(line, sep)
        if len(head) < 2:
            continue
        if _numeric(head):  # no header: the data begin at once
            if following is None or len(following[1].split(sep)) == len(head):
                break
            continue
        if following is None:
            raise FileFormatError(
                QT_TRANSLATE_NOOP("Import", "{file}: no rows of data after the header (line {line})"),
                file=name,
                line=lineno,
            )
        cells = following[1].split(sep)
        if len(cells) >= 2 and _numeric(cells):
            if len(cells) == len(head):
                header = head
                break
            words = QT_TRANSLATE_NOOP("Import", "line {line}: {n} cells, the header (line {header}) has {k}")
            mismatch = mismatch or Message(
                "Import", words, {"line": following[0], "n": len(cells), "header": lineno, "k": len(head)}
            )
    else:
        if mismatch:
            raise FileFormatError(QT_TRANSLATE_NOOP("Import", "{file}: {place}"), file=name, place=mismatch)
        raise _NotATextTable(
            QT_TRANSLATE_NOOP(
                "Import",
                "{file}: line {line}: not a table Gyrosoft knows: expected the old Gyrosoft layout "
                "({title!r} first), a Gyrosoft export, or a header row, then rows of a time in seconds "
                "and one value per channel, separated by commas, semicolons or tabs",
            ),
            file=name,
            line=lineno,
            title=OLD_TITLE,
        )
    columns = len(_split(line, sep))
    data_start, data_line = (after, lineno + 1) if header is not None else (start, lineno)
    if header is not None:
        where = Message("Import", QT_TRANSLATE_NOOP("Import", "the header (line {line})"), {"line": lineno})
    else:
        where = Message("Import", QT_TRANSLATE_NOOP("Import", "line {line}"), {"line": lineno})
    table = _GenericText(name, data, codec, sep, data_start, data_line, columns, where)
    rows = table.parse()
    times, values = rows[:, 0], np.ascontiguousarray(rows[:, 1:])
    sample_rate, index, offset = _clock(name, times, rate, table.line_of_row)
    metadata: dict[str, Any] = {
        "format": "text-table",
        "encoding": encoding,
        "separator": SEPARATOR_NAMES[sep],
        "decimal": table.decimal,
        "columns": header,
        "header_line": lineno if header is not None else None,
        "comment_lines": comment_lines,
        "first_time_s": float(times[0]),
        "time_offset_s": offset,
        "sample_rate_source": "given" if rate is not None else "time column",
    }
    return ImportedTable(
        path.stem, str(path), "text-table", sample_rate, index, values, VoltsAsRecorded(), metadata
    )


class _GenericText:
    """The rows of numbers of a text table, parsed by numpy; on a fault, the place is found."""

    def __init__(
        self,
        name: str,
        data: bytes,
        codec: str,
        sep: str,
        start: int,
        line: int,
        columns: int,
        header: Message,
    ) -> None:
        self.name, self.data, self.codec, self.sep = name, data, codec, sep
        self.start, self.line, self.columns, self.header = start, line, columns, header
        self.decimal = "."

    def parse(self) -> np.ndarray:
        data, start, sep = self.data, self.start, self.sep
        allowed = re.escape(("0123456789eE+-.,\t \r\n" if sep != "," else "0123456789eE+-.\t \r\n") + sep)
        bad = re.compile(b"[^" + allowed.encode() + b"]").search(data, start)
        if bad is not None:
            raise self._fault_at(bad.start(), QT_TRANSLATE_NOOP("Import", "{cell!r} is not a number"))
        if sep != ",":
            comma, dot = data.find(b",", start), data.find(b".", start)
            if comma >= 0 and dot >= 0:
                mark, other = (",", ".") if comma < dot else (".", ",")
                at = self._place(min(comma, dot))
                raise self._fault_at(
                    max(comma, dot),
                    QT_TRANSLATE_NOOP(
                        "Import", "{cell!r} has {other!r} as its decimal mark, {at} has {mark!r}"
                    ),
                    other=other,
                    at=at,
                    mark=mark,
                )
            if comma >= 0:
                self.decimal = ","
                data = data.replace(b",", b".")
        if _SPACES_ONLY.search(data, start):  # numpy would take such a line for a row
            data = data[:start] + _SPACES_ONLY.sub(b"", data[start:])
        fh = io.BytesIO(data)
        fh.seek(start)
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", UserWarning)  # "no data": reported below
                rows = np.loadtxt(
                    fh, delimiter=sep, comments=None, ndmin=2, dtype=np.float64, encoding="latin-1"
                )
        except ValueError as exc:
            raise self._diagnose() or FileFormatError(
                QT_TRANSLATE_NOOP("Import", "{file}: {reason}"), file=self.name, reason=exc
            ) from None
        if rows.shape[0] == 0:
            raise FileFormatError(
                QT_TRANSLATE_NOOP("Import", "{file}: no rows of data after {place}"),
                file=self.name,
                place=self.header,
            )
        if rows.shape[1] != self.columns:
            raise self._diagnose() or FileFormatError(
                QT_TRANSLATE_NOOP("Import", "{file}: {n} columns, {place} has {k}"),
                file=self.name,
                n=rows.shape[1],
                place=self.header,
                k=self.columns,
            )
        if rows.shape[1] < 2:
            raise FileFormatError(
                QT_TRANSLATE_NOOP("Import", "{file}: a time column and at least one channel are needed"),
                file=self.name,
            )
        finite = np.isfinite(rows).all(axis=1)
        if not finite.all():
            k = int(np.flatnonzero(~finite)[0])
            raise FileFormatError(
                QT_TRANSLATE_NOOP("Import", "{file}: line {line}: a number too large for a float"),
                file=self.name,
                line=self.line_of_row(k),
            )
        return rows

    def _place(self, pos: int) -> Message:
        line = self.line + self.data.count(b"\n", self.start, pos)
        begin = self.data.rfind(b"\n", 0, pos) + 1
        column = self.data.count(self.sep.encode(), begin, pos)
        return _Places().cell(line, column)

    def _fault_at(self, pos: int, what: str, /, **params: Any) -> FileFormatError:
        """The error at the cell holding byte *pos*: *what* (marked) says of ``{cell}`` what is wrong."""
        begin = self.data.rfind(b"\n", 0, pos) + 1
        end = self.data.find(b"\n", pos)
        text = self.data[begin : len(self.data) if end < 0 else end].decode(self.codec, "replace")
        column = self.data.count(self.sep.encode(), begin, pos)
        cell = text.rstrip("\r").split(self.sep)[column].strip()
        problem = Message("Import", what, {"cell": cell, **params})
        words = QT_TRANSLATE_NOOP("Import", "{file}: {place}: {problem}")
        return FileFormatError(words, file=self.name, place=self._place(pos), problem=problem)

    def _diagnose(self) -> FileFormatError | None:
        for lineno, _, _, raw in _lines(self.data, self.start, self.line):
            if not raw.strip():
                continue
            cells = raw.decode(self.codec, "replace").split(self.sep)
            if len(cells) != self.columns:
                return FileFormatError(
                    QT_TRANSLATE_NOOP("Import", "{file}: line {line}: {n} cells, {place} has {k}"),
                    file=self.name,
                    line=lineno,
                    n=len(cells),
                    place=self.header,
                    k=self.columns,
                )
            for c, cell in enumerate(cells, 1):
                place = _Places().cell(lineno, c - 1)
                if not cell.strip():
                    return FileFormatError(
                        QT_TRANSLATE_NOOP("Import", "{file}: {place}: an empty cell"),
                        file=self.name,
                        place=place,
                    )
                if _NUMBER.fullmatch(cell.strip()) is None:
                    problem = Message("Import", NOT_A_NUMBER, {"value": cell.strip()})
                    words = QT_TRANSLATE_NOOP("Import", "{file}: {place}: {problem}")
                    return FileFormatError(words, file=self.name, place=place, problem=problem)
        return None

    def line_of_row(self, k: int) -> int:
        """The line number of data row *k* (blank lines are no rows)."""
        rows = (n for n, _, _, raw in _lines(self.data, self.start, self.line) if raw.strip())
        return next(itertools.islice(rows, k, None), self.line)


def _written_resolution(times: np.ndarray) -> float:
    """The rounding of the times as written: 10**-d for the fewest decimals d that hold them all."""
    scale = 1.0
    for _ in range(13):
        x = times * scale
        if np.all(np.abs(x - np.rint(x)) <= 1e-6):
            return 1.0 / scale
        scale *= 10.0
    return 1.0 / scale


def _period(rel: np.ndarray, resolution: float) -> tuple[float, float]:
    """The sample period of times *rel* (from the first), and the span in periods they cover.

    Robust to a few irregular rows: the period is a median of time/steps over ever longer
    prefixes (each estimate good enough to count the steps of the next), then a least-squares
    fit to the rows that lie on that clock.
    """
    diffs = np.diff(rel)
    period = float(np.partition(diffs, (diffs.size - 1) // 2)[(diffs.size - 1) // 2])  # a typical step
    width = 16
    while True:
        part = rel[: min(width, rel.size)]
        steps = np.rint(part / period)
        ok = steps > 0
        if ok.any():
            period = float(np.median(part[ok] / steps[ok]))
        if part.size == rel.size:
            break
        width *= 4
    steps = np.rint(rel / period)
    on_clock = np.abs(rel - steps * period) <= TIME_TOLERANCE * period + resolution / 2
    if np.count_nonzero(steps[on_clock]) >= 1:
        period = float(np.dot(steps[on_clock], rel[on_clock]) / np.dot(steps[on_clock], steps[on_clock]))
    return period, float(steps[-1])


def _clock(name: str, times: np.ndarray, given: float | None, line_of) -> tuple[float, np.ndarray, float]:
    """(rate, sample index of each row, time offset) from a time column; gaps are whole periods."""
    t0 = float(times[0])
    if times.size > 1:
        steps_back = np.flatnonzero(np.diff(times) <= 0)
        if steps_back.size:
            k = int(steps_back[0]) + 1
            raise FileFormatError(
                QT_TRANSLATE_NOOP(
                    "Import", "{file}: line {line}: the time {t!r} s does not come after {before!r} s"
                ),
                file=name,
                line=line_of(k),
                t=float(times[k]),
                before=float(times[k - 1]),
            )
    resolution = _written_resolution(times) + 4 * np.finfo(np.float64).eps * float(np.abs(times).max())
    rel = times - t0
    if given is not None:
        rate = given
    elif times.size == 1:
        raise SampleRateRequired(
            QT_TRANSLATE_NOOP(
                "Import", "{file}: one row: its sample rate cannot be told from its time; give it"
            ),
            file=name,
        )
    else:
        period, span = _period(rel, resolution)
        rate = 1.0 / period
        for digits in range(1, 13):  # the roundest rate that says the same of every time
            nice = float(f"{rate:.{digits}g}")
            if abs(1.0 / nice - period) * span <= resolution:
                rate = nice
                break
    period = 1.0 / rate
    # A written time is off by up to half its last decimal; beyond that TIME_TOLERANCE of a period,
    # and never half a period (the row's sample must be unambiguous).
    allowed = min(TIME_TOLERANCE * period + resolution / 2, 0.49 * period)
    steps = np.rint(rel * rate)
    off = np.abs(rel - steps * period) > allowed
    if steps.size > 1:
        off[1:] |= np.diff(steps) < 1
    if off.any():
        k = int(np.flatnonzero(off)[0])
        raise FileFormatError(
            QT_TRANSLATE_NOOP(
                "Import",
                "{file}: line {line}: the time {t!r} s is not on the {rate:g} Hz sample clock of the other "
                "rows (times must be uniform to {tolerance:g} of a period; missing rows may only skip whole "
                "periods)",
            ),
            file=name,
            line=line_of(k),
            t=float(times[k]),
            rate=rate,
            tolerance=TIME_TOLERANCE,
        )
    first = t0 * rate
    if abs(first - round(first)) * period <= allowed and round(first) >= 0:
        return rate, steps.astype(np.int64) + round(first), 0.0
    return rate, steps.astype(np.int64), t0


# --- workbooks ------------------------------------------------------------------------------------


def _import_xlsx(path: Path, rate: float | None) -> ImportedTable:
    return read_workbook(path, lambda p, wb: _xlsx_table(p, wb, rate))


def _sheet_rows(path: Path, sheet: Any) -> Iterator[tuple[int, Sequence[Any]]]:
    """(row number, values) of an openpyxl sheet; a row openpyxl cannot read is named."""
    rows, r = sheet.iter_rows(values_only=True), 0
    while True:
        try:
            row = next(rows)
        except StopIteration:
            return
        except Exception as exc:
            error = xlsx_failure(path, exc)
            raise FileFormatError(
                QT_TRANSLATE_NOOP("Import", "{error} (sheet {sheet}, row {row})"),
                error=error.message,
                sheet=sheet.title,
                row=r + 1,
            ) from None
        r += 1
        yield r, row


def _first_filled(rows: Iterator[tuple[int, Sequence[Any]]]) -> tuple[int, Sequence[Any]] | None:
    for r, row in rows:
        if _trim(row):
            return r, row
    return None


def _xlsx_table(path: Path, wb: Any, rate: float | None) -> ImportedTable:
    name, sheets = path.name, wb.sheetnames
    sheet = wb["Data"] if "Data" in sheets else wb.worksheets[0]
    rows = _sheet_rows(path, sheet)
    first = _first_filled(rows)
    if first is not None and _is_title(first[1][0]):
        places = _Places(sheet.title)
        meta = xlsx_metadata(wb)
        if meta.get("format") == FORMAT_NAME:
            return _gyrosoft_old_layout(
                path, meta, _parse_old(name, itertools.chain([first], rows), places), rate
            )
        rate = _need_rate(name, rate)
        table = _parse_old(name, itertools.chain([first], rows), places)
        return _old_result(path, "old-gyrosoft-xlsx", rate, table, sheet=sheet.title)
    if "Data" in sheets and "Metadata" in sheets:
        return _import_gyrosoft(path, rate, "xlsx")
    if first is None:
        raise FileFormatError(SHEET_EMPTY, file=name, sheet=sheet.title)
    raise FileFormatError(
        QT_TRANSLATE_NOOP(
            "Import",
            "{file}: {place}: {value!r}: neither the old Gyrosoft layout ({title!r} in the first row) nor a "
            "Gyrosoft export (sheets Data and Metadata)",
        ),
        file=name,
        place=_Places(sheet.title).cell(first[0], 0),
        value=first[1][0],
        title=OLD_TITLE,
    )


def _gyrosoft_old_layout(
    path: Path, meta: dict[str, Any], table: _OldTable, rate: float | None
) -> ImportedTable:
    """Gyrosoft's own export in the old layout: its Metadata gives the rate and the conversion."""
    name = path.name
    try:
        own = float(meta["sample_rate_hz"])
        if not (math.isfinite(own) and own > 0):
            raise ValueError(own)
        if "adc_bits" not in meta and meta.get("conversion") == VOLTS_RULE:
            conv: Conversion | VoltsAsRecorded = VoltsAsRecorded()
        else:
            conv = Conversion(
                int(meta["adc_bits"]),
                float(meta["adc_vmin_v"]),
                float(meta["adc_vmax_v"]),
                float(meta["gain"]),
            )
    except KeyError as exc:
        raise FileFormatError(METADATA_LACKS, file=name, key=exc.args[0]) from None
    except (TypeError, ValueError) as exc:
        raise FileFormatError(
            QT_TRANSLATE_NOOP("Import", "{file}: unusable rate or conversion in the metadata ({reason})"),
            file=name,
            reason=exc,
        ) from None
    _check_given_rate(name, rate, own)
    values: np.ndarray = table.values
    if isinstance(conv, Conversion):
        exact = (values * conv.gain - conv.vmin) / ((conv.vmax - conv.vmin) / conv.levels)
        codes = np.rint(exact)
        off = (np.abs(exact - codes) > GRID_TOLERANCE) | (codes < 0) | (codes > conv.max_code)
        if off.any():
            k, ch = (int(i[0]) for i in np.nonzero(off))
            raise FileFormatError(
                QT_TRANSLATE_NOOP(
                    "Import",
                    "{file}: {label}, sample {index}: not a value of the ADC the metadata describes "
                    "(edited by hand?)",
                ),
                file=name,
                label=table.labels[ch],
                index=table.index[k],
            )
        values = codes.astype(np.uint16)
    return ImportedTable(
        path.stem, str(path), "gyrosoft-xlsx", own, table.index, values, conv, {**meta, "layout": "old"}
    )


def _import_xls(path: Path, rate: float | None) -> ImportedTable:
    import xlrd

    name = path.name
    data = _read_bytes(path)
    try:
        book = xlrd.open_workbook(file_contents=data, logfile=io.StringIO(), on_demand=True)
    except Exception as exc:  # xlrd raises many kinds for a damaged file
        raise FileFormatError(NOT_AN_XLS, file=name, kind=type(exc).__name__, reason=exc) from None
    try:
        if book.nsheets == 0:
            raise FileFormatError(QT_TRANSLATE_NOOP("Import", "{file}: a workbook without sheets"), file=name)
        sheet = book.sheet_by_index(0)
        rows = ((r + 1, [_xls_value(xlrd, cell) for cell in sheet.row(r)]) for r in range(sheet.nrows))
        first = _first_filled(rows)
        if first is None:
            raise FileFormatError(SHEET_EMPTY, file=name, sheet=sheet.name)
        if not _is_title(first[1][0]):
            raise FileFormatError(
                QT_TRANSLATE_NOOP(
                    "Import",
                    "{file}: {place}: {value!r}: not the old Gyrosoft layout ({title!r} in the first row)",
                ),
                file=name,
                place=_Places(sheet.name).cell(first[0], 0),
                value=first[1][0],
                title=OLD_TITLE,
            )
        rate = _need_rate(name, rate)
        table = _parse_old(name, itertools.chain([first], rows), _Places(sheet.name))
    except FileFormatError:
        raise
    except Exception as exc:
        raise FileFormatError(NOT_AN_XLS, file=name, kind=type(exc).__name__, reason=exc) from None
    finally:
        book.release_resources()
    return _old_result(path, "old-gyrosoft-xls", rate, table, sheet=sheet.name)


def _xls_value(xlrd: Any, cell: Any) -> Any:
    kind = cell.ctype
    if kind in (xlrd.XL_CELL_EMPTY, xlrd.XL_CELL_BLANK):
        return None
    if kind in (xlrd.XL_CELL_NUMBER, xlrd.XL_CELL_TEXT):
        return cell.value
    if kind == xlrd.XL_CELL_ERROR:
        return xlrd.error_text_from_code.get(cell.value, "#ERROR")
    if kind == xlrd.XL_CELL_BOOLEAN:
        return bool(cell.value)
    return f"a date ({cell.value})"
