"""A custom plan: the angles (h, δ) of each position in visiting order, typed in or read from a CSV.

Typed, one position a line: ``h δ`` separated by spaces, a tab, ``;`` or ``,`` (with spaces, a
tab or ``;`` a decimal comma is accepted); blank lines and ``#`` comments are skipped. A CSV needs
the columns ``h_deg`` and ``delta_deg`` (a positions CSV with its ``U_V`` serves, its consecutive
rows at the same angles being one position, as when it is calibrated).
"""

from __future__ import annotations

import math
import re
from pathlib import Path

from gyrosoft.analysis.calibration.common import CalibrationError, angle_key, note
from gyrosoft.i18n import QT_TRANSLATE_NOOP
from gyrosoft.studies.positions_csv import read_csv_rows

Plan = list[tuple[float, float]]
MAX_PLAN_BYTES = 50 * 2**20
_SEPARATORS = re.compile(r"[;\s]+")


def _angles(h: float, delta: float, line: int) -> tuple[float, float]:
    if not (math.isfinite(h) and math.isfinite(delta)):
        raise CalibrationError(
            note(QT_TRANSLATE_NOOP("Calibration", "Line {line}: an angle is not a number."), line=line)
        )
    if not 0.0 <= h <= 90.0:
        raise CalibrationError(
            note(
                QT_TRANSLATE_NOOP("Calibration", "Line {line}: the tilt h must be 0…90° (got {h:g}°)."),
                line=line,
                h=h,
            )
        )
    return float(h), float(delta) % 360.0


def parse_plan(text: str) -> Plan:
    """The positions of a plan typed one a line. Raises CalibrationError naming the wrong line."""
    plan: Plan = []
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        tokens = _SEPARATORS.split(line)
        if len(tokens) == 1:
            tokens = [t.strip() for t in line.split(",")]
        try:
            values = [float(t.replace(",", ".")) for t in tokens if t]
        except ValueError:
            values = []
        if len(values) != 2:
            raise CalibrationError(
                note(
                    QT_TRANSLATE_NOOP(
                        "Calibration", "Line {line}: expected two numbers, h and δ (got {text!r})."
                    ),
                    line=number,
                    text=line,
                )
            )
        plan.append(_angles(values[0], values[1], number))
    if not plan:
        raise CalibrationError(note(QT_TRANSLATE_NOOP("Calibration", "The plan has no positions.")))
    return plan


def read_plan_csv(path: Path) -> Plan:
    """The positions of a plan from a CSV with ``h_deg`` and ``delta_deg`` columns."""
    rows, first, delimiter = read_csv_rows(path, MAX_PLAN_BYTES)
    header = [h.strip() for h in rows[0]]
    for column in ("h_deg", "delta_deg"):
        if column not in header:
            raise CalibrationError(
                note(
                    QT_TRANSLATE_NOOP(
                        "Calibration", "The header has no column {column} (a plan needs h_deg and delta_deg)."
                    ),
                    column=column,
                )
            )
    ch, cd = header.index("h_deg"), header.index("delta_deg")
    plan: Plan = []
    for number, row in enumerate(rows[1:], start=first + 2):
        if not any(cell.strip() for cell in row):
            continue
        try:
            cells = [row[ch], row[cd]]
            h, delta = (float(c.strip().replace(",", ".") if delimiter != "," else c) for c in cells)
        except (ValueError, IndexError):
            raise CalibrationError(
                note(
                    QT_TRANSLATE_NOOP("Calibration", "Line {line}: h_deg and delta_deg must be numbers."),
                    line=number,
                )
            ) from None
        angles = _angles(h, delta, number)
        if not plan or angle_key(*plan[-1]) != angle_key(*angles):
            plan.append(angles)
    if not plan:
        raise CalibrationError(note(QT_TRANSLATE_NOOP("Calibration", "The plan has no positions.")))
    return plan
