"""Reading back the files Gyrosoft writes (text, CSV and xlsx), exactly.

Values in volts are turned back into the ADC codes they came from, with the conversion the file
itself records; a value that is not within a hundredth of a code of the grid, or a time that is
not on the sample clock, means the file is not what it claims and is refused with the row named.
A recording that was itself imported as volts (no ADC codes) reads back as volts, unchanged.

Before openpyxl sees an xlsx, :func:`check_xlsx_archive` checks the zip's declared sizes (a zip
bomb is refused) and the XML's prologue (entity definitions are refused; openpyxl also parses
through defusedxml, which must be installed).
"""

from __future__ import annotations

import json
import math
import warnings
import zipfile
import zlib
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TypeVar

import numpy as np

from gyrosoft.acquisition.adc import Conversion, VoltsAsRecorded
from gyrosoft.i18n import QT_TRANSLATE_NOOP, Message, MessageError
from gyrosoft.settings import MAX_CHANNELS
from gyrosoft.storage.metadata import VOLTS_RULE

T = TypeVar("T")

GRID_TOLERANCE = 0.01  # in codes, and in sample periods for times
MIN_RATE_HZ, MAX_RATE_HZ = 1e-6, 1e7  # samples/s per channel a recording can have been taken at

# An xlsx is a zip of XML files. Limits checked on its directory before anything is unpacked
# (zipfile never yields more than a member's declared size, so the declared sizes bind):
MAX_XLSX_UNPACKED_BYTES = 1 << 30  # all members together, unpacked: 1 GiB (≈ 7 million rows)
MAX_ZIP_RATIO = 100  # unpacked/packed, for members above ZIP_RATIO_FROM_BYTES; real sheets: 8…15
ZIP_RATIO_FROM_BYTES = 1 << 20
MAX_ZIP_MEMBERS = 10_000
XML_PROLOGUE_BYTES = 64 << 10  # where a DOCTYPE (and so an entity definition) would have to be
_DTD_MARKERS = tuple(m.encode(enc) for m in ("<!DOCTYPE", "<!ENTITY") for enc in ("ascii", "utf-16-le"))


class FileFormatError(MessageError, ValueError):
    """A file that cannot be read as a recording; the message names the file and the place."""

    CONTEXT = "Import"


NO_SUCH_FILE = QT_TRANSLATE_NOOP("Import", "{file}: no such file")
METADATA_LACKS = QT_TRANSLATE_NOOP("Import", "{file}: the metadata lacks {key!r}: not a Gyrosoft export")
TOO_MANY_CHANNELS = QT_TRANSLATE_NOOP(
    "Import", "{file}: {channels} channels; Gyrosoft handles at most {most}"
)


@dataclass(frozen=True)
class LoadedRecording:
    metadata: dict[str, Any]
    conversion: Conversion
    sample_rate_hz: float
    index: np.ndarray  # int64 sample index of each row
    codes: np.ndarray  # (rows, channels) uint16

    @property
    def channels(self) -> int:
        return int(self.codes.shape[1])


@dataclass(frozen=True)
class LoadedVolts:
    """A Gyrosoft export of a recording that holds volts as recorded (one imported as a table)."""

    metadata: dict[str, Any]
    sample_rate_hz: float
    index: np.ndarray  # int64 sample index of each row
    volts: np.ndarray  # (rows, channels) float64, exactly as written
    conversion: VoltsAsRecorded = field(default_factory=VoltsAsRecorded)

    @property
    def channels(self) -> int:
        return int(self.volts.shape[1])


def read_recording(path: Path | str) -> LoadedRecording:
    """A Gyrosoft export (.txt, .tsv, .csv or .xlsx) back as its exact ADC codes."""
    path = Path(path)
    loaded = read_export(path)
    if isinstance(loaded, LoadedVolts):
        raise FileFormatError(
            QT_TRANSLATE_NOOP(
                "Import",
                "{file}: holds volts as recorded (an imported table), not ADC codes: "
                "it cannot be read back as a device's codes",
            ),
            file=path.name,
        )
    return loaded


def read_export(path: Path | str, kind: str | None = None) -> LoadedRecording | LoadedVolts:
    """A Gyrosoft export as codes, or as volts when it was written from volts.

    *kind* (``"text"`` or ``"xlsx"``) overrides the choice by extension; text files may be
    tab- or comma-separated (the .txt/.tsv and .csv exports).
    """
    path = Path(path)
    if not path.is_file():
        raise FileFormatError(NO_SUCH_FILE, file=path)
    suffix = path.suffix.lower()
    if kind is None:
        kind = {".txt": "text", ".tsv": "text", ".csv": "text", ".xlsx": "xlsx"}.get(suffix)
    if kind == "text":
        metadata, header, rows, first_line = _read_text(path)
    elif kind == "xlsx":
        metadata, header, rows, first_line = _read_xlsx(path)
    else:
        raise FileFormatError(
            QT_TRANSLATE_NOOP("Import", "{file}: not a Gyrosoft recording (.txt, .tsv, .csv or .xlsx)"),
            file=path.name,
        )
    header, rows = _volt_columns(metadata, header, rows)
    if "adc_bits" not in metadata and metadata.get("conversion") == VOLTS_RULE:
        return _to_volts(path, metadata, header, rows, first_line)
    return _to_codes(path, metadata, header, rows, first_line)


def _volt_columns(metadata: dict[str, Any], header: list[str], rows: np.ndarray):
    """The time and volt columns: exports may add each channel in its own unit after them."""
    channels = metadata.get("channels")
    if (
        isinstance(channels, int)
        and channels >= 1
        and 1 + channels < min(len(header), rows.shape[1] or 1 << 30)
    ):
        return header[: 1 + channels], rows[:, : 1 + channels]
    return header, rows


def _read_text(path: Path) -> tuple[dict[str, Any], list[str], np.ndarray, int]:
    metadata: dict[str, Any] = {}
    try:
        with open(path, encoding="utf-8-sig") as fh:
            number = 0
            for number, line in enumerate(fh, start=1):  # noqa: B007 - number is used after the loop
                if not line.startswith("#"):
                    text = line.rstrip("\r\n")
                    delimiter = next((d for d in ("\t", ";", ",") if d in text), "\t")
                    header = text.split(delimiter)
                    break
                key, sep, value = line[1:].strip().partition(": ")
                if sep:
                    metadata[key] = _value(value)
            else:
                raise FileFormatError(
                    QT_TRANSLATE_NOOP("Import", "{file}: no column header after the metadata"), file=path.name
                )
            try:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore", UserWarning)  # "no data": reported below
                    # A file written with a decimal comma (for Ukrainian and Russian Excel) says so.
                    lines = (ln.replace(",", ".") for ln in fh) if metadata.get("decimal_mark") == "," else fh
                    rows = np.loadtxt(lines, delimiter=delimiter, ndmin=2, dtype=np.float64)
            except ValueError as exc:
                raise FileFormatError(
                    QT_TRANSLATE_NOOP("Import", "{file}: {place}"),
                    file=path.name,
                    place=_loadtxt_place(exc, number),
                ) from None
    except UnicodeDecodeError:
        raise FileFormatError(
            QT_TRANSLATE_NOOP("Import", "{file}: not a text file in UTF-8"), file=path.name
        ) from None
    return metadata, header, rows, number + 1


def _loadtxt_place(exc: ValueError, header_line: int) -> Message:
    """numpy's message (its English), with its row number made a line number of the file."""
    text = str(exc)
    marker = "at row "
    at = text.find(marker)
    if at >= 0:
        digits = "".join(ch for ch in text[at + len(marker) :] if ch.isdigit() or ch == ",").split(",")[0]
        if digits.isdigit():
            words = QT_TRANSLATE_NOOP("Import", "line {line}: {text}")
            return Message("Import", words, {"line": header_line + 1 + int(digits), "text": text})
    return Message("Import", text)


def check_xlsx_archive(path: Path) -> None:
    """Refuse, before openpyxl unpacks anything, an xlsx that is no zip, a truncated one, a zip
    bomb, or one whose XML declares a document type (the way to an XML entity attack)."""
    import openpyxl

    if not openpyxl.DEFUSEDXML:
        raise FileFormatError(
            QT_TRANSLATE_NOOP(
                "Import",
                "{file}: reading xlsx needs the defusedxml package (protection against XML entity "
                "attacks); install it",
            ),
            file=path.name,
        )
    with open(path, "rb") as fh:
        magic = fh.read(4)
    if magic not in (b"PK\x03\x04", b"PK\x05\x06"):
        raise FileFormatError(
            QT_TRANSLATE_NOOP(
                "Import", "{file}: not a readable xlsx workbook: not a zip archive, as an xlsx is"
            ),
            file=path.name,
        )
    try:
        with zipfile.ZipFile(path) as zf:
            infos = zf.infolist()
            if len(infos) > MAX_ZIP_MEMBERS:
                raise FileFormatError(
                    QT_TRANSLATE_NOOP(
                        "Import",
                        "{file}: refused: the zip holds {n:,} files, more than the {most:,} an xlsx may have",
                    ),
                    file=path.name,
                    n=len(infos),
                    most=MAX_ZIP_MEMBERS,
                )
            total = sum(i.file_size for i in infos)
            if total > MAX_XLSX_UNPACKED_BYTES:
                raise FileFormatError(
                    QT_TRANSLATE_NOOP(
                        "Import",
                        "{file}: refused: it would unpack to {total:,} bytes, more than the limit of "
                        "{limit:,} bytes ({mib} MiB) for an xlsx (a zip bomb?)",
                    ),
                    file=path.name,
                    total=total,
                    limit=MAX_XLSX_UNPACKED_BYTES,
                    mib=MAX_XLSX_UNPACKED_BYTES >> 20,
                )
            for info in infos:
                ratio = info.file_size / max(info.compress_size, 1)
                if info.file_size > ZIP_RATIO_FROM_BYTES and ratio > MAX_ZIP_RATIO:
                    raise FileFormatError(
                        QT_TRANSLATE_NOOP(
                            "Import",
                            "{file}: refused: {member} would unpack {ratio:,.0f} times its packed size, "
                            "more than the limit of {limit} (a zip bomb?)",
                        ),
                        file=path.name,
                        member=info.filename,
                        ratio=ratio,
                        limit=MAX_ZIP_RATIO,
                    )
            for info in infos:
                if info.filename.lower().endswith((".xml", ".rels", ".vml")):
                    with zf.open(info) as member:
                        head = member.read(XML_PROLOGUE_BYTES)
                    if any(marker in head for marker in _DTD_MARKERS):
                        raise FileFormatError(
                            QT_TRANSLATE_NOOP(
                                "Import",
                                "{file}: refused: {member} declares a document type or entities, which no "
                                "xlsx needs (an XML entity attack?)",
                            ),
                            file=path.name,
                            member=info.filename,
                        )
    except (zipfile.BadZipFile, zlib.error, EOFError, NotImplementedError, ValueError) as exc:
        if isinstance(exc, FileFormatError):
            raise
        raise FileFormatError(
            QT_TRANSLATE_NOOP(
                "Import", "{file}: not a readable xlsx workbook: truncated or damaged ({reason})"
            ),
            file=path.name,
            reason=exc,
        ) from None


def open_xlsx(path: Path) -> Any:
    """An openpyxl read-only workbook, once the archive has passed :func:`check_xlsx_archive`."""
    from openpyxl import load_workbook

    check_xlsx_archive(path)
    # Opened here, not by name: openpyxl would refuse a workbook whose name does not end in .xlsx.
    fh = open(path, "rb")  # noqa: SIM115 - closed with the workbook
    try:
        wb = load_workbook(fh, read_only=True, data_only=True)
    except Exception as exc:  # openpyxl raises many kinds for a damaged file
        fh.close()
        raise xlsx_failure(path, exc) from None
    for sheet in wb.worksheets:
        # A sheet's <dimension> is a claim, not a size: one saying A1:XFD1048576 would have openpyxl
        # pad every row to 16,384 cells and add empty rows to a million. Rows come as they are.
        if hasattr(sheet, "reset_dimensions"):
            sheet.reset_dimensions()
    close = wb.close

    def close_both() -> None:
        try:
            close()
        finally:
            fh.close()

    wb.close = close_both
    return wb


def xlsx_failure(path: Path, exc: BaseException) -> FileFormatError:
    """The error for an exception openpyxl raised, naming an XML entity attack as one."""
    from defusedxml import DefusedXmlException

    cause: BaseException | None = exc
    for _ in range(16):  # along the chain of causes
        if cause is None:
            break
        if isinstance(cause, DefusedXmlException):
            return FileFormatError(
                QT_TRANSLATE_NOOP(
                    "Import",
                    "{file}: not a readable xlsx workbook: refused: its XML declares entities or a "
                    "document type, which no xlsx needs (an XML entity attack?) ({kind})",
                ),
                file=path.name,
                kind=type(cause).__name__,
            )
        cause = cause.__cause__ or cause.__context__
    return FileFormatError(
        QT_TRANSLATE_NOOP("Import", "{file}: not a readable xlsx workbook ({kind}: {reason})"),
        file=path.name,
        kind=type(exc).__name__,
        reason=exc,
    )


def xlsx_metadata(wb: Any) -> dict[str, Any]:
    """Sheet Metadata's key/value rows (empty when there is no such sheet)."""
    if "Metadata" not in wb.sheetnames:
        return {}
    return {
        str(k): (_value(v) if isinstance(v, str) else v)
        for k, v, *_ in wb["Metadata"].iter_rows(min_row=2, max_col=2, values_only=True)
        if k is not None
    }


def read_workbook(path: Path, read: Callable[[Path, Any], T]) -> T:
    """*read(path, workbook)* on the xlsx at *path*, every failure told as a FileFormatError."""
    wb = open_xlsx(path)
    try:
        return read(path, wb)
    except FileFormatError:
        raise
    except Exception as exc:  # a damaged member (bad CRC, bad XML, forbidden entity) is met lazily
        raise xlsx_failure(path, exc) from None
    finally:
        wb.close()


def _read_xlsx(path: Path) -> tuple[dict[str, Any], list[str], np.ndarray, int]:
    return read_workbook(path, _xlsx_rows)


def _xlsx_rows(path: Path, wb: Any) -> tuple[dict[str, Any], list[str], np.ndarray, int]:
    if "Metadata" not in wb.sheetnames or "Data" not in wb.sheetnames:
        raise FileFormatError(
            QT_TRANSLATE_NOOP("Import", "{file}: no Data and Metadata sheets: not a Gyrosoft export"),
            file=path.name,
        )
    metadata = xlsx_metadata(wb) | _listed_sheets(wb)
    more = (f"Data {i}" for i in range(2, len(wb.sheetnames) + 1))
    names = ["Data", *(name for name in more if name in wb.sheetnames)]
    first = next(wb["Data"].iter_rows(max_row=1, values_only=True), ())
    if first[:1] == ("Таблица",):
        raise FileFormatError(
            QT_TRANSLATE_NOOP(
                "Import",
                "{file}: the old program's layout (channels in rows) holds no sample rate or ADC "
                "description: not a Gyrosoft export that can be read back",
            ),
            file=path.name,
        )
    header: list[str] = []
    parts = []
    for name in names:
        sheet_rows = wb[name].iter_rows(values_only=True)
        header = [str(h) for h in next(sheet_rows, ())]
        values = list(sheet_rows)
        try:
            parts.append(np.array(values, dtype=np.float64).reshape(len(values), len(header)))
        except (TypeError, ValueError):
            bad = next(i for i, r in enumerate(values) if not _numbers(r, len(header)))
            raise FileFormatError(
                QT_TRANSLATE_NOOP("Import", "{file}: sheet {sheet}, row {row}: not a row of numbers"),
                file=path.name,
                sheet=name,
                row=bad + 2,
            ) from None
    return metadata, header, np.concatenate(parts) if parts else np.zeros((0, len(header))), 2


def _listed_sheets(wb: Any) -> dict[str, Any]:
    """The gaps and events an xlsx export lists on sheets of their own (its Metadata sheet only
    counts them), in the form a text export gives them, for :func:`check_claims`."""
    listed: dict[str, Any] = {}
    if "Gaps" in wb.sheetnames:
        listed["gaps"] = [
            {"index": i, "count": c, "estimated": e}
            for i, c, e, *_ in (r + (None,) * 3 for r in wb["Gaps"].iter_rows(min_row=2, values_only=True))
        ]
    if "Events" in wb.sheetnames:
        rows = (r + (None,) * 4 for r in wb["Events"].iter_rows(min_row=2, values_only=True))
        listed["events"] = [
            {"index": i, "kind": k, **(d if isinstance(d := _value(data or "{}"), dict) else {"data": d})}
            for i, _t, k, data, *_ in rows
        ]
    return listed


def _numbers(row: tuple, width: int) -> bool:
    return len(row) == width and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in row)


def _value(text: str) -> Any:
    try:
        return json.loads(text)
    except ValueError:
        return text


def _to_codes(
    path: Path, metadata: dict[str, Any], header: list[str], rows: np.ndarray, first_line: int
) -> LoadedRecording:
    try:
        conv = Conversion(
            int(metadata["adc_bits"]),
            float(metadata["adc_vmin_v"]),
            float(metadata["adc_vmax_v"]),
            float(metadata["gain"]),
        )
        rate = float(metadata["sample_rate_hz"])
    except KeyError as exc:
        missing = exc.args[0]
        raise FileFormatError(
            METADATA_LACKS,
            file=path.name,
            key=missing,
        ) from None
    except (TypeError, ValueError) as exc:
        raise FileFormatError(
            QT_TRANSLATE_NOOP("Import", "{file}: unusable conversion in the metadata ({reason})"),
            file=path.name,
            reason=exc,
        ) from None
    _check_rows(path, rate, header, rows, first_line)
    exact_index = rows[:, 0] * rate
    index = np.rint(exact_index).astype(np.int64)
    exact_codes = (rows[:, 1:] * conv.gain - conv.vmin) / ((conv.vmax - conv.vmin) / conv.levels)
    codes = np.rint(exact_codes)
    off = np.abs(exact_codes - codes).max(axis=1) > GRID_TOLERANCE
    off |= np.any((codes < 0) | (codes > conv.max_code), axis=1)
    off |= np.abs(exact_index - index) > GRID_TOLERANCE
    if index.size > 1:
        off[1:] |= np.diff(index) <= 0
    if off.any():
        bad = int(np.flatnonzero(off)[0])
        raise FileFormatError(
            QT_TRANSLATE_NOOP(
                "Import",
                "{file}: row {row}: values are not those of the ADC and sample clock the metadata "
                "describes (edited by hand?)",
            ),
            file=path.name,
            row=first_line + bad,
        )
    check_claims(path, metadata, index, rows.shape[1] - 1)
    return LoadedRecording(metadata, conv, rate, index, codes.astype(np.uint16))


def _check_rows(path: Path, rate: float, header: list[str], rows: np.ndarray, first_line: int) -> None:
    if not (math.isfinite(rate) and MIN_RATE_HZ <= rate <= MAX_RATE_HZ):
        raise FileFormatError(
            QT_TRANSLATE_NOOP(
                "Import", "{file}: sample_rate_hz must be from {low:g} to {high:g} (got {rate!r})"
            ),
            file=path.name,
            low=MIN_RATE_HZ,
            high=MAX_RATE_HZ,
            rate=rate,
        )
    if rows.shape[0] == 0:
        raise FileFormatError(QT_TRANSLATE_NOOP("Import", "{file}: no samples"), file=path.name)
    if rows.shape[1] < 2 or rows.shape[1] != len(header):
        raise FileFormatError(
            QT_TRANSLATE_NOOP("Import", "{file}: expected a time column and one column per channel"),
            file=path.name,
        )
    if rows.shape[1] - 1 > MAX_CHANNELS:
        raise FileFormatError(
            TOO_MANY_CHANNELS, file=path.name, channels=rows.shape[1] - 1, most=MAX_CHANNELS
        )
    if not np.all(np.isfinite(rows)):
        bad = int(np.flatnonzero(~np.all(np.isfinite(rows), axis=1))[0])
        raise FileFormatError(
            QT_TRANSLATE_NOOP("Import", "{file}: row {row}: a value that is not a number"),
            file=path.name,
            row=first_line + bad,
        )


def _to_volts(
    path: Path, metadata: dict[str, Any], header: list[str], rows: np.ndarray, first_line: int
) -> LoadedVolts:
    try:
        rate = float(metadata["sample_rate_hz"])
    except KeyError:
        raise FileFormatError(
            METADATA_LACKS,
            file=path.name,
            key="sample_rate_hz",
        ) from None
    except (TypeError, ValueError) as exc:
        raise FileFormatError(
            QT_TRANSLATE_NOOP("Import", "{file}: unusable sample_rate_hz in the metadata ({reason})"),
            file=path.name,
            reason=exc,
        ) from None
    _check_rows(path, rate, header, rows, first_line)
    exact_index = rows[:, 0] * rate
    index = np.rint(exact_index).astype(np.int64)
    off = np.abs(exact_index - index) > GRID_TOLERANCE
    if index.size > 1:
        off[1:] |= np.diff(index) <= 0
    if off.any():
        bad = int(np.flatnonzero(off)[0])
        raise FileFormatError(
            QT_TRANSLATE_NOOP(
                "Import",
                "{file}: row {row}: the time is not on the sample clock the metadata describes "
                "(edited by hand?)",
            ),
            file=path.name,
            row=first_line + bad,
        )
    check_claims(path, metadata, index, rows.shape[1] - 1)
    return LoadedVolts(metadata, rate, index, np.ascontiguousarray(rows[:, 1:]))


def _whole(value: Any, low: int = 0) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and value >= low


def check_claims(path: Path, metadata: dict[str, Any], index: np.ndarray, channels: int) -> None:
    """Refuse a Gyrosoft export whose metadata says what its rows do not: another number of
    channels or samples, gaps the sample indices do not show, lists of gaps or events that are
    not lists of them (a file edited by hand, or made by something else)."""
    name = path.name

    def lie(text: str, /, **params: Any) -> FileFormatError:
        claim = Message("Import", text, params)
        words = QT_TRANSLATE_NOOP("Import", "{file}: the metadata says {claim} (edited by hand?)")
        return FileFormatError(words, file=name, claim=claim)

    claimed = metadata.get("channels", channels)
    if claimed != channels:
        raise lie(
            QT_TRANSLATE_NOOP("Import", "{claimed!r} channels; the table has {n}"),
            claimed=claimed,
            n=channels,
        )
    claimed = metadata.get("samples_per_channel", index.size)
    if claimed != index.size:
        raise lie(
            QT_TRANSLATE_NOOP("Import", "{claimed!r} samples per channel; the table has {n}"),
            claimed=claimed,
            n=index.size,
        )
    gaps = metadata.get("gaps", [])
    if not isinstance(gaps, list) or not all(
        isinstance(g, dict) and _whole(g.get("index")) and _whole(g.get("count"), 1) for g in gaps
    ):
        raise lie(
            QT_TRANSLATE_NOOP("Import", "gaps: {text!r}, not a list of {{index, count}}"), text=str(gaps)[:60]
        )
    events = metadata.get("events", [])
    if not isinstance(events, list) or not all(
        isinstance(e, dict) and _whole(e.get("index")) and isinstance(e.get("kind"), str) for e in events
    ):
        raise lie(
            QT_TRANSLATE_NOOP("Import", "events: {text!r}, not a list of {{index, kind, …}}"),
            text=str(events)[:60],
        )
    jumps = np.flatnonzero(np.diff(index) != 1)
    described = {(g["index"], g["count"]) for g in gaps}
    for k in jumps.tolist():
        gap = (int(index[k]) + 1, int(index[k + 1] - index[k] - 1))
        if gap not in described:
            raise lie(
                QT_TRANSLATE_NOOP(
                    "Import", "no gap of {n} samples at sample {index}, where the rows have one"
                ),
                n=gap[1],
                index=gap[0],
            )
    lost = metadata.get("samples_lost", sum(g["count"] for g in gaps))
    if lost != sum(g["count"] for g in gaps):
        raise lie(
            QT_TRANSLATE_NOOP("Import", "{lost!r} samples lost; its gaps add up to {n}"),
            lost=lost,
            n=sum(g["count"] for g in gaps),
        )
