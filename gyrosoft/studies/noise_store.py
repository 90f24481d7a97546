"""Noise analyses kept in the session, and read back.

A noise result is stored whole — its JSON with every curve (histogram, ACF, spectra, Allan
deviation) — so that it is shown again exactly as computed when the session is reopened, even
after the recording it read was deleted. What produced it (recording, channel, span, the
parameters) is kept beside it. Writing and reading a result of a long record moves megabytes of
JSON: both are meant to run off the window's thread (see :func:`add_analysis`).
"""

from __future__ import annotations

import sqlite3
from dataclasses import dataclass

from gyrosoft.i18n import QT_TRANSLATE_NOOP
from gyrosoft.storage.analyses import StoredAnalysis, add_analysis, analyses
from gyrosoft.storage.session import Session, SessionError
from gyrosoft.studies.noise import NoiseResult

NOISE = "noise"


def save_noise(session: Session, result: NoiseResult, name: str) -> int:
    """Store *result* in *session* under *name*; its id. Raises :class:`SessionError` when the
    file does not take it (opened read-only, disk full …), naming the file and the reason."""
    data = result.data
    parameters = {
        "channel": data.channel,
        "span_s": list(data.span_s),
        "params": result.params.to_json(),
    }
    recordings = [data.recording_id] if data.recording_id is not None else []
    try:
        return add_analysis(session, NOISE, name, recordings, parameters, result.to_json(curves=True))
    except sqlite3.Error as exc:
        raise SessionError(
            QT_TRANSLATE_NOOP("Session", "{file}: the result could not be stored ({reason})"),
            file=session.path.name,
            reason=str(exc),
        ) from None


@dataclass(frozen=True)
class StoredNoise:
    stored: StoredAnalysis  # as saved: name, time, parameters, the result's JSON
    result: NoiseResult | None  # read back (None if the stored JSON is not a result this version reads)


def restore_noise(stored: StoredAnalysis) -> StoredNoise:
    try:
        return StoredNoise(stored, NoiseResult.from_json(stored.result))
    except (KeyError, TypeError, ValueError, IndexError):
        return StoredNoise(stored, None)


def stored_noise(session: Session) -> list[StoredNoise]:
    """The session's noise analyses, oldest first."""
    return [restore_noise(s) for s in analyses(session, NOISE)]
