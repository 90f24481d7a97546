"""The frequency check's inputs: the generator frequency of each recording and its sine's amplitude.

Where a recording's generator frequency comes from, first found first used:
- ``generator`` events (``{"f_hz": …}``): the simulator records one at the first sample when its
  test signal is on, and one whenever it changes; each makes a span of its own, a settle time
  trimmed after a change inside the recording;
- ``f_Hz=50`` in the recording's notes or name;
- a name that is a frequency: ``50 Hz``, ``120.5Hz``.
Or, without recordings, a CSV of ``f_Hz`` and ``amplitude_V`` (amplitudes measured elsewhere).
"""

from __future__ import annotations

import csv
import io
import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from gyrosoft.acquisition.recording import RecordingView
from gyrosoft.analysis.calibration.bandwidth import (
    REFERENCE_HZ,
    REQUIRED_HZ,
    BandwidthResult,
    SineFit,
    bandwidth,
    fit_sine,
)
from gyrosoft.analysis.calibration.common import CalibrationError, note
from gyrosoft.i18n import QT_TRANSLATE_NOOP, Message
from gyrosoft.studies.progress import Cancel, Progress, check
from gyrosoft.studies.still_spans import row_at

DEFAULT_SETTLE_S = 0.2
_NUMBER = r"(\d+(?:[.,]\d*)?)"
_IN_NOTES = re.compile(r"\bf_?hz\s*=\s*" + _NUMBER, re.IGNORECASE)
_AS_NAME = re.compile(r"^\s*" + _NUMBER + r"\s*hz\s*$", re.IGNORECASE)


@dataclass(frozen=True)
class BandwidthInput:
    freq_hz: float
    amplitude_v: float
    amplitude_std_v: float | None = None
    phase_rad: float | None = None
    source: str = ""
    recording_id: int | None = None
    fit: SineFit | None = None  # None for amplitudes read from a table


@dataclass(frozen=True)
class BandwidthRun:
    inputs: tuple[BandwidthInput, ...]
    result: BandwidthResult
    notes: tuple[Message, ...]  # recordings left out, and why

    def to_json(self) -> dict[str, Any]:
        out = self.result.to_json()
        sources = {i.freq_hz: i for i in self.inputs}
        for point in out["points"]:
            found = sources.get(point["f_Hz"])
            if found is not None:
                point["source"] = found.source
                if found.fit is not None:
                    point["f_entered_Hz"] = found.freq_hz
                    point["f_fitted_Hz"] = found.fit.freq_hz
        out["notes"] = [m.english for m in self.notes] + out["notes"]
        out["note_messages"] = [m.to_json() for m in self.notes] + out["note_messages"]
        return out


def frequency_in_words(name: str, notes: str) -> float | None:
    for text in (notes, name):
        found = _IN_NOTES.search(text or "")
        if found:
            return float(found.group(1).replace(",", "."))
    found = _AS_NAME.match(name or "")
    return float(found.group(1).replace(",", ".")) if found else None


def generator_spans(
    rec: RecordingView, name: str = "", notes: str = "", settle_s: float = DEFAULT_SETTLE_S
) -> list[tuple[float, int, int]]:
    """(frequency, first index, stop index) of each span at one generator frequency."""
    n = rec.n_samples
    end = int(rec.rows(n - 1, n)[0][0]) + 1 if n else 0
    events = [e for e in rec.events if e.kind == "generator"]
    if events:
        settle = round(settle_s * rec.sample_rate_hz)
        spans = []
        for i, e in enumerate(events):
            stop = events[i + 1].index if i + 1 < len(events) else end
            start = e.index + (settle if e.index > 0 else 0)
            f = float(e.data.get("f_hz", 0.0))
            if f > 0 and float(e.data.get("amp_g", 1.0)) > 0 and stop > start:
                spans.append((f, start, stop))
        return spans
    f = frequency_in_words(name, notes)
    return [(f, 0, end)] if f else []


def fit_span(rec: RecordingView, channel: int, f: float, start: int, stop: int) -> SineFit:
    r0, r1 = row_at(rec, start), row_at(rec, stop)
    index, values = rec.rows(r0, r1)
    return fit_sine(index - start, rec.conversion.to_volts(values[:, channel]), rec.sample_rate_hz, f)


def inputs_from_session(
    session,
    recording_ids: Sequence[int] | None = None,
    channel: int = 0,
    settle_s: float = DEFAULT_SETTLE_S,
    progress: Progress | None = None,
    cancel: Cancel | None = None,
) -> tuple[tuple[BandwidthInput, ...], tuple[Message, ...]]:
    """One input per generator span of the session's recordings (all, or those given)."""
    summaries = {s.id: s for s in session.recordings()}
    ids = list(summaries) if recording_ids is None else list(recording_ids)
    inputs, notes = [], []
    for done, rid in enumerate(ids):
        check(cancel)
        if progress is not None and done:
            progress(done / len(ids))
        summary = summaries[rid]
        rec = session.recording(rid)
        spans = generator_spans(rec, summary.name, summary.notes, settle_s) if channel < rec.channels else []
        if not spans:
            notes.append(
                note(
                    QT_TRANSLATE_NOOP(
                        "Calibration",
                        "Recording {name!r} does not say its generator frequency (no generator event, "
                        "no f_Hz=… in its notes, its name not “50 Hz”): left out.",
                    ),
                    name=summary.name,
                )
            )
        for f, start, stop in spans:
            try:
                fit = fit_span(rec, channel, f, start, stop)
            except CalibrationError as exc:
                notes.append(
                    note(
                        QT_TRANSLATE_NOOP("Calibration", "Recording {name!r}: {reason} Left out."),
                        name=summary.name,
                        reason=exc.message,  # a Message: the window translates it too
                    )
                )
                continue
            inputs.append(
                BandwidthInput(f, fit.amplitude_v, fit.amplitude_std_v, fit.phase_rad, summary.name, rid, fit)
            )
    if progress is not None:
        progress(1.0)
    return tuple(inputs), tuple(notes)


def inputs_from_csv(path: Path) -> tuple[BandwidthInput, ...]:
    """Amplitudes from a CSV with ``f_Hz`` and ``amplitude_V`` columns (others ignored)."""
    try:
        text = Path(path).read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as exc:
        raise CalibrationError(
            note(
                QT_TRANSLATE_NOOP("Calibration", "It cannot be read ({reason})."),
                reason=getattr(exc, "strerror", exc),
            )
        ) from None
    lines = [line for line in text.splitlines() if line.strip()]
    if not lines:
        raise CalibrationError(note(QT_TRANSLATE_NOOP("Calibration", "The file is empty.")))
    delimiter = max(",;\t", key=lambda d: lines[0].count(d))
    rows = list(csv.reader(io.StringIO("\n".join(lines)), delimiter=delimiter))
    header = [h.strip() for h in rows[0]]
    for column in ("f_Hz", "amplitude_V"):
        if column not in header:
            raise CalibrationError(
                note(
                    QT_TRANSLATE_NOOP(
                        "Calibration",
                        "The header has no column {column} (the frequency table needs f_Hz, amplitude_V).",
                    ),
                    column=column,
                )
            )
    cf, ca = header.index("f_Hz"), header.index("amplitude_V")
    out = []
    for number, row in enumerate(rows[1:], start=2):
        try:
            f = float(row[cf].strip().replace(",", ".") if delimiter != "," else row[cf])
            a = float(row[ca].strip().replace(",", ".") if delimiter != "," else row[ca])
        except (ValueError, IndexError):
            f = a = math.nan
        if not (math.isfinite(f) and math.isfinite(a)):
            raise CalibrationError(
                note(
                    QT_TRANSLATE_NOOP("Calibration", "Row {row}: f_Hz and amplitude_V must be numbers."),
                    row=number,
                )
            )
        out.append(BandwidthInput(f, a, source=f"{Path(path).name}, row {number}"))
    return tuple(out)


def run_bandwidth(
    inputs: Sequence[BandwidthInput],
    reference_hz: float = REFERENCE_HZ,
    required_hz: float = REQUIRED_HZ,
    notes: Sequence[Message] = (),
) -> BandwidthRun:
    """The −3 dB frequency of the inputs. Raises CalibrationError with fewer than two."""
    result = bandwidth(
        [i.freq_hz for i in inputs],
        [i.amplitude_v for i in inputs],
        amplitude_std_v=[i.amplitude_std_v for i in inputs],
        phase_rad=None if any(i.phase_rad is None for i in inputs) else [i.phase_rad for i in inputs],
        reference_hz=reference_hz,
        required_hz=required_hz,
    )
    return BandwidthRun(tuple(inputs), result, tuple(notes))
