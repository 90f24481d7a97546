"""Positions: the dividing head's angles and the measurements taken there, whatever their source.

A :class:`Position` is one visit of the head to (h, δ): its measurements (each the mean of one
Step of Points samples, with that step's own spread), and flags the operator should see (codes
at the ends of the ADC range, samples lost, a spread far above the other positions'). Sources:

- the positions CSV (:mod:`.positions_csv`);
- a session's recordings, and the spans of one recording where the head stood still
  (:mod:`.segments`: head events, angles in a name or notes, still segments), each span measured
  here as consecutive Steps of Points samples.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from gyrosoft.acquisition.recording import RecordingView
from gyrosoft.analysis.calibration.common import angle_key, mean_and_sem, note
from gyrosoft.i18n import QT_TRANSLATE_NOOP, Message
from gyrosoft.studies.progress import Cancel, Progress, check
from gyrosoft.studies.still_spans import DEFAULT_SETTLE_S, Span, recording_spans, row_at

SPREAD_FACTOR = 3.0  # a spread this many times the median of the positions' is flagged


@dataclass(frozen=True)
class Measurement:
    mean_v: float
    std_v: float | None = None  # spread of its samples (n − 1); None from a table of means
    samples: int = 0


@dataclass(frozen=True)
class Position:
    h_deg: float
    delta_deg: float
    measurements: tuple[Measurement, ...]
    visit: int = 0  # 0 the first visit at these angles, 1 the next (a sweep back) …
    clipped_samples: int = 0
    lost_samples: int = 0
    high_spread: bool = False
    included: bool = True  # clipped positions are left out unless the operator says otherwise
    source: str = ""
    recording_id: int | None = None
    first_index: int | None = None  # the samples measured: [first_index, stop_index)
    stop_index: int | None = None

    @property
    def readings_v(self) -> tuple[float, ...]:
        return tuple(m.mean_v for m in self.measurements)

    @property
    def mean_v(self) -> float:
        return float(np.mean(self.readings_v))

    @property
    def sem_v(self) -> float:
        """Standard error of the mean: from the measurements' scatter, or with one measurement
        from its own samples' spread (NaN when neither is known)."""
        _, sem = mean_and_sem(self.readings_v)
        if math.isnan(sem) and len(self.measurements) == 1:
            m = self.measurements[0]
            if m.std_v is not None and m.samples > 1:
                return m.std_v / math.sqrt(m.samples)
        return sem

    @property
    def spread_v(self) -> float:
        """How unsteady the position was: the typical spread of its measurements' samples (a
        disturbed table shows there), or for a table of means the scatter of its measurements."""
        stds = [m.std_v for m in self.measurements if m.std_v is not None]
        if stds:
            return float(np.median(stds))
        readings = self.readings_v
        return float(np.std(readings, ddof=1)) if len(readings) >= 2 else math.nan

    @property
    def flags(self) -> tuple[str, ...]:
        return tuple(
            name
            for name, on in (
                ("clipped", self.clipped_samples > 0),
                ("lost_samples", self.lost_samples > 0),
                ("high_spread", self.high_spread),
            )
            if on
        )

    def to_json(self) -> dict[str, Any]:
        return {
            "h_deg": self.h_deg,
            "delta_deg": self.delta_deg,
            "visit": self.visit,
            "measurements": [[m.mean_v, m.std_v, m.samples] for m in self.measurements],
            "clipped_samples": self.clipped_samples,
            "lost_samples": self.lost_samples,
            "high_spread": self.high_spread,
            "included": self.included,
            "source": self.source,
            "recording_id": self.recording_id,
            "first_index": self.first_index,
            "stop_index": self.stop_index,
        }

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> Position:
        return cls(
            h_deg=float(data["h_deg"]),
            delta_deg=float(data["delta_deg"]),
            measurements=tuple(Measurement(float(m), s, int(n)) for m, s, n in data["measurements"]),
            visit=int(data.get("visit", 0)),
            clipped_samples=int(data.get("clipped_samples", 0)),
            lost_samples=int(data.get("lost_samples", 0)),
            high_spread=bool(data.get("high_spread", False)),
            included=bool(data.get("included", True)),
            source=str(data.get("source", "")),
            recording_id=data.get("recording_id"),
            first_index=data.get("first_index"),
            stop_index=data.get("stop_index"),
        )


def flag_spread(positions: Sequence[Position], factor: float = SPREAD_FACTOR) -> tuple[Position, ...]:
    """Flag positions whose spread is more than *factor* times the median of all (3 or more)."""
    spreads = np.array([p.spread_v for p in positions], float)
    known = spreads[np.isfinite(spreads)]
    if known.size < 3:
        return tuple(positions)
    limit = factor * float(np.median(known))
    return tuple(replace(p, high_spread=bool(s > limit)) for p, s in zip(positions, spreads, strict=True))


def number_visits(positions: Sequence[Position]) -> tuple[Position, ...]:
    """Number the visits: the n-th position at some angles is visit n − 1."""
    seen: dict[tuple[float, float], int] = {}
    out = []
    for p in positions:
        key = angle_key(p.h_deg, p.delta_deg)
        out.append(replace(p, visit=seen.get(key, 0)))
        seen[key] = seen.get(key, 0) + 1
    return tuple(out)


def measure_span(
    rec: RecordingView,
    span: Span,
    channel: int = 0,
    measurements: int | None = None,
    source: str = "",
    recording_id: int | None = None,
) -> Position | None:
    """The measurements of one span: consecutive Steps of Points samples (the last, incomplete
    one dropped), each its samples' mean and spread. None if not one whole Step fits."""
    points = max(1, rec.info.settings.points if rec.info is not None else 1)
    whole = (span.stop_index - span.first_index) // points
    if measurements is not None:
        whole = min(whole, measurements)
    if whole < 1:
        return None
    stop = span.first_index + whole * points
    index, values = rec.rows(row_at(rec, span.first_index), row_at(rec, stop))
    if not index.size:
        return None
    codes = values[:, channel]
    volts = rec.conversion.to_volts(codes)
    step = (index - span.first_index) // points
    counts = np.bincount(step, minlength=whole)
    means = np.bincount(step, weights=volts, minlength=whole) / np.maximum(counts, 1)
    dev = volts - means[step]
    squares = np.bincount(step, weights=dev * dev, minlength=whole)
    with np.errstate(invalid="ignore", divide="ignore"):  # a step of one sample has no spread
        stds = np.sqrt(squares / (counts - 1))
    result = [
        Measurement(m, sd if c > 1 else None, c)
        for m, sd, c in zip(means.tolist(), stds.tolist(), counts.tolist(), strict=True)
        if c
    ]
    max_code = rec.conversion.max_code
    clipped = int(np.count_nonzero((codes == 0) | (codes == max_code))) if max_code is not None else 0
    return Position(
        span.h_deg,
        span.delta_deg,
        tuple(result),
        clipped_samples=clipped,
        lost_samples=int(whole * points - index.size),
        included=clipped == 0,
        source=source,
        recording_id=recording_id,
        first_index=span.first_index,
        stop_index=stop,
    )


def positions_of_recording(
    rec: RecordingView,
    spans: Sequence[Span],
    channel: int = 0,
    measurements: int | None = None,
    label: str = "",
    recording_id: int | None = None,
) -> list[Position]:
    out = []
    for span in spans:
        p = measure_span(rec, span, channel, measurements, label, recording_id)
        if p is not None:
            out.append(p)
    return out


@dataclass(frozen=True)
class LoadedPositions:
    positions: tuple[Position, ...]
    notes: tuple[Message, ...]  # recordings that gave no position, and why

    @property
    def recording_ids(self) -> tuple[int, ...]:
        return tuple(dict.fromkeys(p.recording_id for p in self.positions if p.recording_id is not None))


def positions_from_session(
    session,
    recording_ids: Sequence[int] | None = None,
    channel: int = 0,
    settle_s: float = DEFAULT_SETTLE_S,
    measurements: int | None = None,
    progress: Progress | None = None,
    cancel: Cancel | None = None,
) -> LoadedPositions:
    """Positions from a session's recordings (all of them, or those given), in recording order."""
    summaries = {s.id: s for s in session.recordings()}
    ids = list(summaries) if recording_ids is None else list(recording_ids)
    positions: list[Position] = []
    notes: list[Message] = []
    for done, rid in enumerate(ids):
        check(cancel)
        if progress is not None and done:
            progress(done / len(ids))
        summary = summaries[rid]
        rec = session.recording(rid)
        if channel >= rec.channels:
            notes.append(
                note(
                    QT_TRANSLATE_NOOP("Calibration", "Recording {name!r} has no channel {channel}."),
                    name=summary.name,
                    channel=channel,
                )
            )
            continue
        spans = recording_spans(rec, settle_s, summary.name, summary.notes)
        if not spans:
            notes.append(
                note(
                    QT_TRANSLATE_NOOP(
                        "Calibration",
                        "Recording {name!r} says nothing of the head's angles (no head events, no "
                        "h_deg=…, delta_deg=… in its name or notes): left out.",
                    ),
                    name=summary.name,
                )
            )
            continue
        found = positions_of_recording(rec, spans, channel, measurements, summary.name, rid)
        if not found:
            notes.append(
                note(
                    QT_TRANSLATE_NOOP(
                        "Calibration", "Recording {name!r} is shorter than one measurement: left out."
                    ),
                    name=summary.name,
                )
            )
        positions += found
    if progress is not None:
        progress(1.0)
    return LoadedPositions(flag_spread(number_visits(positions)), tuple(notes))
