"""Reading back the files Gyrosoft writes (text and xlsx), exactly.

Values in volts are turned back into the ADC codes they came from, with the conversion the file
itself records; a value that is not within a hundredth of a code of the grid, or a time that is
not on the sample clock, means the file is not what it claims and is refused with the row named.
"""

from __future__ import annotations

import json
import math
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from gyrosoft.acquisition.adc import Conversion

GRID_TOLERANCE = 0.01  # in codes, and in sample periods for times


class FileFormatError(ValueError):
    """A file that cannot be read as a recording; the message names the file and the place."""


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


def read_recording(path: Path | str) -> LoadedRecording:
    path = Path(path)
    if not path.is_file():
        raise FileFormatError(f"{path}: no such file")
    suffix = path.suffix.lower()
    if suffix in (".txt", ".tsv"):
        metadata, header, rows, first_line = _read_text(path)
    elif suffix == ".xlsx":
        metadata, header, rows, first_line = _read_xlsx(path)
    else:
        raise FileFormatError(f"{path.name}: not a Gyrosoft recording (.txt, .tsv or .xlsx)")
    return _to_codes(path, metadata, header, rows, first_line)


def _read_text(path: Path) -> tuple[dict[str, Any], list[str], np.ndarray, int]:
    metadata: dict[str, Any] = {}
    try:
        with open(path, encoding="utf-8") as fh:
            number = 0
            for number, line in enumerate(fh, start=1):  # noqa: B007 - number is used after the loop
                if not line.startswith("#"):
                    header = line.rstrip("\n").split("\t")
                    break
                key, sep, value = line[1:].strip().partition(": ")
                if sep:
                    metadata[key] = _value(value)
            else:
                raise FileFormatError(f"{path.name}: no column header after the metadata")
            try:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore", UserWarning)  # "no data": reported below
                    rows = np.loadtxt(fh, delimiter="\t", ndmin=2, dtype=np.float64)
            except ValueError as exc:
                raise FileFormatError(f"{path.name}: {_loadtxt_place(exc, number)}") from None
    except UnicodeDecodeError:
        raise FileFormatError(f"{path.name}: not a text file in UTF-8") from None
    return metadata, header, rows, number + 1


def _loadtxt_place(exc: ValueError, header_line: int) -> str:
    """numpy's message, with its row number made a line number of the file."""
    text = str(exc)
    marker = "at row "
    at = text.find(marker)
    if at >= 0:
        digits = "".join(ch for ch in text[at + len(marker) :] if ch.isdigit() or ch == ",").split(",")[0]
        if digits.isdigit():
            return f"line {header_line + 1 + int(digits)}: {text}"
    return text


def _read_xlsx(path: Path) -> tuple[dict[str, Any], list[str], np.ndarray, int]:
    from openpyxl import load_workbook

    try:
        wb = load_workbook(path, read_only=True, data_only=True)
    except Exception as exc:  # openpyxl raises many kinds for a damaged file
        raise FileFormatError(f"{path.name}: not a readable xlsx workbook ({exc})") from None
    try:
        if "Metadata" not in wb.sheetnames or "Data" not in wb.sheetnames:
            raise FileFormatError(f"{path.name}: no Data and Metadata sheets: not a Gyrosoft export")
        metadata = {
            str(k): (_value(v) if isinstance(v, str) else v)
            for k, v in wb["Metadata"].iter_rows(min_row=2, values_only=True)
            if k is not None
        }
        more = (f"Data {i}" for i in range(2, len(wb.sheetnames) + 1))
        names = ["Data", *(name for name in more if name in wb.sheetnames)]
        first = next(wb["Data"].iter_rows(max_row=1, values_only=True), ())
        if first[:1] == ("Таблица",):
            raise FileFormatError(
                f"{path.name}: the old program's layout (channels in rows) holds no sample rate or ADC "
                "description: not a Gyrosoft export that can be read back"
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
                where = f"sheet {name}, row {bad + 2}"
                raise FileFormatError(f"{path.name}: {where}: not a row of numbers") from None
    finally:
        wb.close()
    return metadata, header, np.concatenate(parts) if parts else np.zeros((0, len(header))), 2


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
        raise FileFormatError(f"{path.name}: the metadata lacks {missing!r}: not a Gyrosoft export") from None
    except (TypeError, ValueError) as exc:
        raise FileFormatError(f"{path.name}: unusable conversion in the metadata ({exc})") from None
    if not (math.isfinite(rate) and rate > 0):
        raise FileFormatError(f"{path.name}: sample_rate_hz must be a positive number")
    if rows.shape[0] == 0:
        raise FileFormatError(f"{path.name}: no samples")
    if rows.shape[1] < 2 or rows.shape[1] != len(header):
        raise FileFormatError(f"{path.name}: expected a time column and one column per channel")
    if not np.all(np.isfinite(rows)):
        bad = int(np.flatnonzero(~np.all(np.isfinite(rows), axis=1))[0])
        raise FileFormatError(f"{path.name}: row {first_line + bad}: a value that is not a number")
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
            f"{path.name}: row {first_line + bad}: values are not those of the ADC and sample clock "
            "the metadata describes (edited by hand?)"
        )
    return LoadedRecording(metadata, conv, rate, index, codes.astype(np.uint16))
