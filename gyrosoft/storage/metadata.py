"""The description every export carries: settings, device, times, losses, events.

Keys are stable, machine-readable names (documented in docs/file-formats.md). Values are numbers,
text, or lists and mappings; :func:`as_text` writes the last as JSON so that they parse back.
"""

from __future__ import annotations

import json
from datetime import datetime, timezone
from typing import Any

from gyrosoft import __version__
from gyrosoft.acquisition.adc import Scale, VoltsAsRecorded
from gyrosoft.acquisition.recording import RecordingInfo, Snapshot

FORMAT_NAME = "Gyrosoft recording"
CONVERSION_RULE = "U = (adc_vmin_v + code*(adc_vmax_v - adc_vmin_v)/2**adc_bits)/gain"
VOLTS_RULE = "none: the values are volts as recorded (an imported table, no ADC codes)"


def as_text(value: Any) -> str:
    """Text for a value: strings as they are (unless they hold a line break), the rest as JSON."""
    if isinstance(value, str) and "\n" not in value and "\r" not in value:
        return value
    return json.dumps(value, ensure_ascii=False)


def metadata_rows(
    info: RecordingInfo | None, snap: Snapshot, first_row: int = 0, recording_rows: int | None = None
) -> list[tuple[str, Any]]:
    """(key, value) pairs describing a recording as it stood at *snap* (or a span of its rows,
    from *first_row*, of a recording of *recording_rows* rows)."""
    if info is None:
        raise ValueError("the recording has not begun")
    s, conv = info.settings, info.stream.conversion
    end = snap.end
    return [
        ("format", FORMAT_NAME),
        ("program", f"Gyrosoft {__version__}"),
        ("exported_utc", datetime.now(timezone.utc).isoformat(timespec="seconds")),
        ("device", info.device.description),
        ("device_kind", info.device.kind),
        ("device_identification", info.device.identification),
        ("started_utc", info.started_utc.isoformat(timespec="milliseconds")),
        ("ended_utc", end.ended_utc.isoformat(timespec="milliseconds") if end else ""),
        ("stop_reason", end.reason if end else "still recording"),
        ("step_ms", s.step_ms),
        ("points", s.points),
        ("channels", info.stream.channels),
        ("sample_rate_hz", info.stream.sample_rate_hz),
        ("sample_period_s", 1.0 / info.stream.sample_rate_hz),
        *scale_rows(conv),
        ("recording_length_setting_s", s.length_s),
        ("samples_per_channel", snap.n_samples),
        ("first_row", first_row),
        ("recording_samples_per_channel", snap.n_samples if recording_rows is None else recording_rows),
        ("samples_lost", snap.samples_lost),
        ("counters", snap.counters),
        ("gaps", gap_rows(snap)),
        ("clipped_samples", list(snap.clipped)),
        ("events", event_rows(snap)),
    ]


def scale_rows(conv: Scale) -> list[tuple[str, Any]]:
    """The conversion from codes to volts; a recording held as volts has none (and no adc_* keys)."""
    if isinstance(conv, VoltsAsRecorded):
        return [("conversion", VOLTS_RULE)]
    return [
        ("gain", conv.gain),
        ("adc_bits", conv.bits),
        ("adc_vmin_v", conv.vmin),
        ("adc_vmax_v", conv.vmax),
        ("lsb_v", conv.lsb_volts),
        ("conversion", CONVERSION_RULE),
    ]


def gap_rows(snap: Snapshot) -> list[dict[str, Any]]:
    return [{"index": g.index, "count": g.count, "estimated": g.estimated} for g in snap.gaps]


def event_rows(snap: Snapshot) -> list[dict[str, Any]]:
    return [{"index": e.index, "kind": e.kind, **e.data} for e in snap.events]
