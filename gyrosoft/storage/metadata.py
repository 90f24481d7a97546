"""The description every export carries: settings, device, times, losses, events.

Keys are stable, machine-readable names (documented in docs/file-formats.md). Values are numbers,
text, or lists and mappings; :func:`as_text` writes the last as JSON so that they parse back.
"""

from __future__ import annotations

import json
from datetime import datetime, timezone
from typing import Any

from gyrosoft import __version__
from gyrosoft.acquisition.recording import RecordingView

FORMAT_NAME = "Gyrosoft recording"
CONVERSION_RULE = "U = (adc_vmin_v + code*(adc_vmax_v - adc_vmin_v)/2**adc_bits)/gain"


def as_text(value: Any) -> str:
    return value if isinstance(value, str) else json.dumps(value, ensure_ascii=False)


def metadata_rows(
    rec: RecordingView, first_row: int = 0, stop_row: int | None = None
) -> list[tuple[str, Any]]:
    """(key, value) pairs describing *rec*, or the span of rows [first_row, stop_row) of it."""
    info = rec.info
    if info is None:
        raise ValueError("the recording has not begun")
    s, conv = info.settings, info.stream.conversion
    stop_row = rec.n_samples if stop_row is None else stop_row
    rows: list[tuple[str, Any]] = [
        ("format", FORMAT_NAME),
        ("program", f"Gyrosoft {__version__}"),
        ("exported_utc", datetime.now(timezone.utc).isoformat(timespec="seconds")),
        ("device", info.device.description),
        ("device_kind", info.device.kind),
        ("device_identification", info.device.identification),
        ("started_utc", info.started_utc.isoformat(timespec="milliseconds")),
        ("ended_utc", rec.end.ended_utc.isoformat(timespec="milliseconds") if rec.end else ""),
        ("stop_reason", rec.end.reason if rec.end else "still recording"),
        ("step_ms", s.step_ms),
        ("points", s.points),
        ("channels", info.stream.channels),
        ("sample_rate_hz", info.stream.sample_rate_hz),
        ("sample_period_s", 1.0 / info.stream.sample_rate_hz),
        ("gain", conv.gain),
        ("adc_bits", conv.bits),
        ("adc_vmin_v", conv.vmin),
        ("adc_vmax_v", conv.vmax),
        ("lsb_v", conv.lsb_volts),
        ("conversion", CONVERSION_RULE),
        ("recording_length_setting_s", s.length_s),
        ("samples_per_channel", stop_row - first_row),
        ("first_row", first_row),
        ("samples_lost", rec.samples_lost),
        ("counters", rec.counters),
        ("gaps", [{"index": g.index, "count": g.count, "estimated": g.estimated} for g in rec.gaps]),
        ("clipped_samples", rec.clipped),
        ("events", [{"index": e.index, "kind": e.kind, **e.data} for e in rec.events]),
    ]
    return rows
