"""``gyrosoft export`` and ``gyrosoft info``: files in, files out, and what a file holds."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from gyrosoft.commands.failure import CommandFailed, print_json
from gyrosoft.commands.signals import stop_on_signals
from gyrosoft.storage.export import ExportError, ExportOptions, export_recording, writers
from gyrosoft.storage.importing import import_table
from gyrosoft.storage.output_check import OutputError, check_output
from gyrosoft.storage.places import is_remote
from gyrosoft.storage.reading import FileFormatError
from gyrosoft.storage.session import Session, SessionError
from gyrosoft.storage.spans import rows_between
from gyrosoft.storage.table_recording import TableRecording, table_info

SESSION_SUFFIX = ".gyro"


def load_input(
    path: Path,
    recording: str | None,
    sample_rate: float | None,
    parser: argparse.ArgumentParser,
    what: str = "IN",
):
    """The recording to convert: from a session (chosen by --recording), opened read-only, or
    a table file."""
    if path.is_dir():
        raise CommandFailed(f"{path}: that is a folder, not a file")
    if not path.is_file():
        raise CommandFailed(f"{path}: no such file")
    if path.suffix.lower() == SESSION_SUFFIX:
        try:
            session = Session.open(path, read_only=True)
        except SessionError as exc:
            raise CommandFailed(str(exc)) from None
        try:
            summaries = session.recordings()
            if recording is None:
                if len(summaries) != 1:
                    names = ", ".join(f"{i}: {s.name}" for i, s in enumerate(summaries, start=1)) or "none"
                    parser.error(
                        f"argument --recording: {path.name} holds {len(summaries)} recordings ({names}); "
                        "say which"
                    )
                return session.recording(summaries[0].id)
            return session.recording(session.find(recording))
        except SessionError as exc:
            parser.error(f"argument --recording: {exc}")
    if recording is not None:
        parser.error("argument --recording: only a session (.gyro) holds several recordings")
    try:
        table = import_table(path, sample_rate)
    except FileFormatError as exc:
        raise CommandFailed(str(exc)) from None
    info = table_info(
        path, table.format, table.sample_rate_hz, table.values.shape[1], table.conversion, table.metadata
    )
    return TableRecording(info, table.index, table.values, name=table.name, metadata=table.metadata)


def export_command(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    out: Path = args.output
    suffix = out.suffix.lower()
    if suffix != SESSION_SUFFIX and suffix not in writers():
        known = ", ".join([SESSION_SUFFIX, *sorted(writers())])
        parser.error(f"argument OUT: unknown format {out.suffix or '(no extension)'!r}; use {known}")
    if out.resolve() == args.input.resolve():
        parser.error("argument OUT: the same file as IN")
    if args.bom and suffix != ".csv":
        parser.error("argument --bom: offered for .csv output only")
    try:
        check_output(out)
    except OutputError as exc:
        raise CommandFailed(str(exc)) from None
    rec = load_input(args.input, args.recording, args.sample_rate, parser)
    r0, r1 = span_rows(rec, args.start_s, args.stop_s, parser)
    with stop_on_signals(interrupt):
        try:
            write_output(args, rec, r0, r1)
        except Interrupted as exc:
            raise CommandFailed(f"{out}: not written: the export was {exc}") from None
    print_json({"file": str(out), "format": suffix.lstrip("."), **recording_summary(rec, r0, r1)})
    return 0


class Interrupted(Exception):
    """A signal (INT, TERM, HUP) ended the export; the partial output is removed on the way out."""


def interrupt(reason: str) -> None:
    raise Interrupted(reason)


def write_output(args: argparse.Namespace, rec, r0: int, r1: int) -> None:
    out: Path = args.output
    if out.suffix.lower() == SESSION_SUFFIX:
        try:
            session = Session.create(out)
            index, values = rec.rows(r0, r1)
            lo, hi = (int(index[0]), int(index[-1])) if index.size else (0, -1)
            end = rec.end
            # A copy of a recording not finished lacks what came after: never labelled complete.
            unfinished = getattr(rec, "state", "complete") in ("recording", "interrupted", "partial")
            session.add_table(
                rec.name,
                rec.info,
                index,
                values,
                source=str(args.input),
                events=[e for e in rec.events if lo <= e.index <= hi],
                annotations=rec.annotations or None,
                counters=rec.counters,
                stop_reason=end.reason if end is not None else "still recording when copied",
                state="partial" if unfinished else "complete",
            )
            session.close()
        except SessionError as exc:
            raise CommandFailed(str(exc)) from None
    else:
        try:
            export_recording(
                rec, out, ExportOptions(legacy_layout=args.legacy_layout, bom=args.bom), rows=(r0, r1)
            )
        except ExportError as exc:
            raise CommandFailed(str(exc)) from None


def span_rows(
    rec, start_s: float | None, stop_s: float | None, parser: argparse.ArgumentParser
) -> tuple[int, int]:
    """Rows whose times lie in [start_s, stop_s)."""
    if start_s is None and stop_s is None:
        return 0, rec.n_samples
    if start_s is not None and stop_s is not None and stop_s <= start_s:
        parser.error(f"argument --to: {stop_s:g} s is not after --from {start_s:g} s")
    r0, r1 = rows_between(rec, start_s, stop_s)
    if r1 <= r0:
        span = f"0…{rec.n_samples / rec.sample_rate_hz:g} s"
        parser.error(f"argument --from/--to: no samples between them (the recording spans {span})")
    return r0, r1


def recording_summary(rec, r0: int = 0, r1: int | None = None) -> dict[str, Any]:
    r1 = rec.n_samples if r1 is None else r1
    snap = rec.snapshot()
    return {
        "name": rec.name,
        "state": rec.state,
        "device": rec.info.device.description,
        "channels": rec.channels,
        "sample_rate_hz": rec.sample_rate_hz,
        "samples_per_channel": r1 - r0,
        "duration_s": (r1 - r0) / rec.sample_rate_hz,
        "samples_lost": snap.samples_lost,
        "started_utc": rec.info.started_utc.isoformat(timespec="milliseconds"),
        "values": "volts" if rec.conversion.max_code is None else "codes",
    }


def info_command(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    path: Path = args.file
    if path.suffix.lower() == SESSION_SUFFIX and path.is_file():
        try:
            session = Session.open(path, read_only=True)  # info changes nothing, adds no file
        except SessionError as exc:
            raise CommandFailed(str(exc)) from None
        recordings = []
        for number, summary in enumerate(session.recordings(), start=1):
            rec = session.recording(summary.id)
            entry = {"number": number, **recording_summary(rec)}
            entry |= {
                "operator": summary.operator,
                "sensor_serial": summary.sensor_serial,
                "notes": summary.notes,
            }
            entry["metadata"] = {"identification": rec.info.device.identification, "counters": rec.counters}
            recordings.append(entry)
        session.close()
        remote = is_remote(path.resolve())  # then written with a rollback journal, not WAL
        facts = {"file": str(path), "format": "gyrosoft-session", "network_drive": remote}
        print_json({**facts, "recordings": recordings})
        interrupted = sum(r["state"] == "interrupted" for r in recordings)
        if interrupted:
            print(
                f"gyrosoft info: {interrupted} recording(s) left by a crash (state interrupted); opening "
                "the session in the window or recording into it marks them recovered",
                file=sys.stderr,
            )
        return 0
    rec = load_input(path, None, args.sample_rate, parser, what="FILE")
    summary = recording_summary(rec)
    summary["metadata"] = rec.metadata  # what the file itself said
    print_json({"file": str(path), "format": rec.info.device.identification.get("format", ""), **summary})
    return 0
