"""Analysis results kept in the session file: a calibration, a noise analysis, any kind.

Each row holds what produced the result (its kind, a name, the recordings read, the parameters
and, for a calibration, the positions themselves) and the result as the JSON its CLI command
prints, so that it is shown again when the session is reopened, even after the recordings it
read were deleted.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from datetime import datetime, timezone
from typing import Any

from gyrosoft.i18n import QT_TRANSLATE_NOOP
from gyrosoft.storage.session import Session, SessionError


@dataclass(frozen=True)
class StoredAnalysis:
    id: int
    kind: str  # "calibration", "bandwidth", "noise" …
    name: str
    recording_ids: tuple[int, ...]
    parameters: dict[str, Any]
    result: dict[str, Any]
    created_utc: str


def add_analysis(
    session: Session,
    kind: str,
    name: str,
    recording_ids: Sequence[int],
    parameters: dict[str, Any],
    result: dict[str, Any],
) -> int:
    """Store a result; its id. The JSON must be strict (no NaN): a result's to_json() is.

    Callable from a worker thread (it writes through that thread's own connection): a result
    with long curves takes a noticeable time to write, which the window must not wait for.
    """
    if not name.strip():
        raise ValueError("an analysis needs a name")
    cur = session.reader().execute(
        "INSERT INTO analyses (kind, name, recording_ids, parameters, result, created_utc)"
        " VALUES (?, ?, ?, ?, ?, ?)",
        (
            kind,
            name,
            json.dumps([int(r) for r in recording_ids]),
            json.dumps(parameters, allow_nan=False),
            json.dumps(result, allow_nan=False),
            datetime.now(timezone.utc).isoformat(timespec="milliseconds"),
        ),
    )
    return int(cur.lastrowid)


def _row(row: tuple) -> StoredAnalysis:
    rid, kind, name, recs, params, result, created = row
    return StoredAnalysis(
        rid, kind, name, tuple(json.loads(recs)), json.loads(params), json.loads(result), created
    )


_COLUMNS = "id, kind, name, recording_ids, parameters, result, created_utc"


def analyses(session: Session, kind: str | None = None) -> list[StoredAnalysis]:
    """The stored results (of one kind, or all), oldest first."""
    con = session.reader()
    if kind is None:
        rows = con.execute(f"SELECT {_COLUMNS} FROM analyses ORDER BY id").fetchall()
    else:
        rows = con.execute(f"SELECT {_COLUMNS} FROM analyses WHERE kind = ? ORDER BY id", (kind,)).fetchall()
    return [_row(r) for r in rows]


def analysis(session: Session, analysis_id: int) -> StoredAnalysis:
    row = session.reader().execute(f"SELECT {_COLUMNS} FROM analyses WHERE id = ?", (analysis_id,)).fetchone()
    if row is None:
        raise SessionError(
            QT_TRANSLATE_NOOP("Session", "{file}: no analysis {id}"), file=session.path.name, id=analysis_id
        )
    return _row(row)


def delete_analysis(session: Session, analysis_id: int) -> None:
    session.con.execute("DELETE FROM analyses WHERE id = ?", (analysis_id,))
