"""Where in a recording the head stood still, and at which angles (for calibration positions).

- head events (the simulator and the window record one at the first sample and at every turn):
  one span per event, a settle time trimmed after every turn inside the recording;
- ``h_deg=…, delta_deg=…`` (or ``h=… δ=…``) in a recording's name or notes: the whole recording;
- still segments of a recording without events (:mod:`gyrosoft.analysis.still`), the angles
  given by the operator.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass, replace

from gyrosoft.acquisition.recording import RecordingView
from gyrosoft.analysis.calibration.common import CalibrationError, angle_key, note
from gyrosoft.analysis.still import still_segments
from gyrosoft.i18n import QT_TRANSLATE_NOOP
from gyrosoft.storage.spans import first_row_at

DEFAULT_SETTLE_S = 1.0

_ANGLE_WORDS = {
    "h": re.compile(r"\bh(?:_deg)?\s*=\s*([-+]?\d+(?:[.,]\d*)?)", re.IGNORECASE),
    "delta": re.compile(r"(?:\bdelta(?:_deg)?|δ)\s*=\s*([-+]?\d+(?:[.,]\d*)?)", re.IGNORECASE),
}


def angles_in_words(*texts: str) -> tuple[float, float] | None:
    """(h, δ) written in a recording's name or notes as ``h_deg=30, delta_deg=60`` (or ``h=30 δ=60``)."""
    for text in texts:
        found = {k: rx.search(text or "") for k, rx in _ANGLE_WORDS.items()}
        if found["h"] and found["delta"]:
            return (
                float(found["h"].group(1).replace(",", ".")),
                float(found["delta"].group(1).replace(",", ".")),
            )
    return None


@dataclass(frozen=True)
class Span:
    """Samples [first_index, stop_index) of a recording where the head stood at (h, δ)."""

    h_deg: float
    delta_deg: float
    first_index: int
    stop_index: int


def head_spans(rec: RecordingView, settle_s: float = DEFAULT_SETTLE_S) -> list[Span]:
    """Where the head stood, from the recording's head events (a turn at sample 0 is the start)."""
    end = next_index(rec)
    events = [e for e in rec.events if e.kind == "head"]
    spans: list[Span] = []
    settle = round(settle_s * rec.sample_rate_hz)
    for i, event in enumerate(events):
        h, d = float(event.data["h_deg"]), float(event.data["delta_deg"]) % 360.0
        stop = events[i + 1].index if i + 1 < len(events) else end
        if spans and angle_key(*_angles(spans[-1])) == angle_key(h, d):
            spans[-1] = replace(spans[-1], stop_index=stop)  # the same angles set again: no turn
            continue
        start = event.index + (settle if event.index > 0 else 0)
        spans.append(Span(h, d, start, stop))
    return [s for s in spans if s.stop_index > s.first_index]


def _angles(span: Span) -> tuple[float, float]:
    return span.h_deg, span.delta_deg


def next_index(rec: RecordingView) -> int:
    """The sample index after the last one recorded."""
    n = rec.n_samples
    if n == 0:
        return 0
    return int(rec.rows(n - 1, n)[0][0]) + 1


def row_at(rec: RecordingView, index: int) -> int:
    """The first row at or after sample *index*: arithmetic where the recording has no gap (rows
    are then consecutive indices), a binary search over the rows where it has."""
    if not rec.gaps and rec.n_samples:
        first = int(rec.rows(0, 1)[0][0])
        return min(max(0, index - first), rec.n_samples)
    return first_row_at(rec, index)


def recording_spans(
    rec: RecordingView, settle_s: float = DEFAULT_SETTLE_S, name: str = "", notes: str = ""
) -> list[Span]:
    """The head's spans in a recording: from its head events, else from angles in its name or
    notes (the whole recording one position), else none."""
    spans = head_spans(rec, settle_s)
    if spans:
        return spans
    angles = angles_in_words(name, notes)
    if angles is None:
        return []
    return [Span(angles[0], angles[1] % 360.0, 0, next_index(rec))]


def still_spans(
    rec: RecordingView,
    angles: Sequence[tuple[float, float]],
    channel: int = 0,
    settle_s: float = DEFAULT_SETTLE_S,
) -> list[Span]:
    """Spans of the still segments of a recording without events, given the angles of each in
    order. Raises CalibrationError when the count of segments found is not the count of angles."""
    index, values = rec.rows(0, rec.n_samples)
    volts = rec.conversion.to_volts(values[:, channel])
    points = max(1, rec.info.settings.points if rec.info is not None else 1)
    window = max(points, 5)
    settle_windows = math.ceil(settle_s * rec.sample_rate_hz / window)
    segments = still_segments(volts, window, settle_windows=settle_windows)
    if len(segments) != len(angles):
        raise CalibrationError(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration",
                    "Found {found} still segments in the recording, but {given} positions' angles given.",
                ),
                found=len(segments),
                given=len(angles),
            )
        )
    return [
        Span(float(h), float(d) % 360.0, int(index[a]), int(index[b - 1]) + 1)
        for (a, b), (h, d) in zip(segments, angles, strict=True)
    ]
