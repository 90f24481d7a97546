"""The positions CSV, shared by the window and the CLI.

A header containing ``h_deg``, ``delta_deg`` and ``U_V`` (other columns are ignored), one row per
measurement. Consecutive rows at the same angles are one position; the same angles met again
after others (a sweep back) are a second visit of it. Separated by ``,``, ``;`` or tabs; with
``;`` or tabs a decimal comma is accepted.
"""

from __future__ import annotations

import csv
import io
import math
from pathlib import Path

from gyrosoft.analysis.calibration.common import CalibrationError, angle_key, note
from gyrosoft.i18n import QT_TRANSLATE_NOOP
from gyrosoft.studies.positions import Measurement, Position, flag_spread, number_visits

CSV_COLUMNS = ("h_deg", "delta_deg", "U_V")
MAX_CSV_BYTES = 50 * 2**20


def _float(text: str, decimal_comma: bool) -> float:
    text = text.strip()
    if decimal_comma:
        text = text.replace(",", ".")
    return float(text)


def read_csv_rows(path: Path, max_bytes: int) -> tuple[list[list[str]], int, str]:
    """The rows of a small CSV a user made (UTF-8 or the cp1251 of Russian Windows; ``,``, ``;``
    or tab, as its first line uses most) from its first non-empty line, with that line's index
    and the delimiter; refused with one sentence when it is too large, unreadable or empty."""
    path = Path(path)
    try:
        if path.stat().st_size > max_bytes:
            raise CalibrationError(
                note(
                    QT_TRANSLATE_NOOP("Calibration", "The file is larger than {mb} MB."),
                    mb=max_bytes >> 20,
                )
            )
        raw = path.read_bytes()
    except OSError as exc:
        raise CalibrationError(
            note(
                QT_TRANSLATE_NOOP("Calibration", "It cannot be read ({reason})."), reason=exc.strerror or exc
            )
        ) from None
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError:
        text = raw.decode("cp1251")
    lines = text.splitlines()
    first = next((i for i, line in enumerate(lines) if line.strip()), None)
    if first is None:
        raise CalibrationError(note(QT_TRANSLATE_NOOP("Calibration", "The file is empty.")))
    delimiter = max(",;\t", key=lambda d: lines[first].count(d))
    rows = list(csv.reader(io.StringIO("\n".join(lines[first:])), delimiter=delimiter))
    return rows, first, delimiter


def read_positions_csv(path: Path) -> tuple[Position, ...]:
    """Positions from the positions CSV. Raises CalibrationError naming the row that is wrong."""
    rows, first, delimiter = read_csv_rows(path, MAX_CSV_BYTES)
    header = [h.strip() for h in rows[0]]
    missing = [c for c in CSV_COLUMNS if c not in header]
    if missing:
        raise CalibrationError(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration",
                    "The header has no column {column} (a positions CSV needs h_deg, delta_deg, U_V).",
                ),
                column=missing[0],
            )
        )
    cols = [header.index(c) for c in CSV_COLUMNS]
    decimal_comma = delimiter != ","
    values = []
    for number, row in enumerate(rows[1:], start=first + 2):
        if not any(cell.strip() for cell in row):
            continue
        parsed = []
        for name, col in zip(CSV_COLUMNS, cols, strict=True):
            cell = row[col] if col < len(row) else ""
            try:
                x = _float(cell, decimal_comma)
            except ValueError:
                x = math.nan
            if not math.isfinite(x):
                raise CalibrationError(
                    note(
                        QT_TRANSLATE_NOOP("Calibration", "Row {row}: {column} is not a number ({text!r})."),
                        row=number,
                        column=name,
                        text=cell.strip(),
                    )
                )
            parsed.append(x)
        values.append((number, *parsed))
    if not values:
        raise CalibrationError(note(QT_TRANSLATE_NOOP("Calibration", "The file has a header but no rows.")))
    positions: list[Position] = []
    group: list[tuple[int, float, float, float]] = []
    for row in [*values, None]:
        if group and (row is None or angle_key(row[1], row[2]) != angle_key(group[0][1], group[0][2])):
            rows_text = f"{group[0][0]}" if len(group) == 1 else f"{group[0][0]}–{group[-1][0]}"
            positions.append(
                Position(
                    group[0][1],
                    group[0][2] % 360.0,
                    tuple(Measurement(u) for *_, u in group),
                    source=f"{path.name}, rows {rows_text}",
                )
            )
            group = []
        if row is not None:
            group.append(row)
    return flag_spread(number_visits(positions))
