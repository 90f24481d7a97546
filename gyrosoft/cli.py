"""The ``gyrosoft`` command: the GUI by default, headless tools as sub-commands.

Exit status: 0 success, 1 the run failed (device error; what was recorded is still written),
2 bad arguments (one line on stderr naming the argument). ``record`` prints a JSON summary on
stdout; its keys are a public interface, documented in docs/cli.md.
"""

from __future__ import annotations

import argparse
import json
import signal
import sys
import threading
from pathlib import Path
from typing import NoReturn

from gyrosoft import __version__
from gyrosoft.acquisition.devices import DeviceSpecError, open_device
from gyrosoft.acquisition.engine import Engine, State
from gyrosoft.acquisition.recording import MemoryRecording
from gyrosoft.settings import AcquisitionSettings
from gyrosoft.storage.export import ExportError, ExportOptions, export_recording, writers
from gyrosoft.storage.xlsx_export import LEGACY_MAX_SAMPLES

DESCRIPTION = """\
Gyrosoft: the lab program for an AT-1104 accelerometer on an optical dividing head.

With no sub-command, opens the window (on the built-in simulator unless --device says
otherwise). The sub-commands work without a display."""

# Settings fields and the record arguments that set them, so that errors name the argument.
ARGUMENT_OF = {
    "step_ms": "--step-ms",
    "points": "--points",
    "channels": "--channels",
    "gain": "--gain",
    "vmin": "--vmin",
    "vmax": "--vmax",
    "length_s": "--seconds",
}


def number(text: str) -> float:
    """A number with ``.`` or ``,`` as the decimal mark (as the window accepts)."""
    try:
        return float(text.replace(",", "."))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None


class Parser(argparse.ArgumentParser):
    """argparse, but a usage error is one line naming the argument, and exit status 2."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def build_parser() -> Parser:
    parser = Parser(
        prog="gyrosoft", description=DESCRIPTION, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--version", action="version", version=f"gyrosoft {__version__}")
    parser.add_argument(
        "--device",
        dest="gui_device",
        metavar="SPEC",
        default=None,
        help="device for the window: sim or sim:seed=3,… (default: the last used)",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=Parser)
    defaults = AcquisitionSettings()
    rec = sub.add_parser(
        "record",
        help="record headlessly and write an .xlsx or .txt file",
        description="Record from a device without the window and write the same files the window exports.",
    )
    rec.add_argument(
        "--device",
        metavar="SPEC",
        default="sim",
        help="device spec (default: sim); sim:pace=fast records as fast as possible",
    )
    rec.add_argument("--seconds", type=number, required=True, metavar="S", help="recording length in seconds")
    rec.add_argument(
        "--step-ms",
        type=number,
        default=defaults.step_ms,
        metavar="MS",
        help=f"Step: duration of one measurement block (default {defaults.step_ms:g})",
    )
    rec.add_argument(
        "--points",
        type=int,
        default=defaults.points,
        metavar="N",
        help=f"Points: samples per step (default {defaults.points})",
    )
    rec.add_argument(
        "--channels",
        type=int,
        default=defaults.channels,
        metavar="N",
        help=f"channels, 1–8 (default {defaults.channels})",
    )
    rec.add_argument(
        "--gain", type=number, default=defaults.gain, help=f"amplifier gain (default {defaults.gain:g})"
    )
    rec.add_argument(
        "--vmin",
        type=number,
        default=defaults.vmin,
        metavar="V",
        help=f"ADC input range, lower end (default {defaults.vmin:g})",
    )
    rec.add_argument(
        "--vmax",
        type=number,
        default=defaults.vmax,
        metavar="V",
        help=f"ADC input range, upper end (default {defaults.vmax:g})",
    )
    rec.add_argument(
        "--legacy-layout", action="store_true", help="xlsx: the old program's layout (channels in rows)"
    )
    rec.add_argument(
        "--out", type=Path, required=True, metavar="FILE", help="output file: .xlsx, .txt or .tsv"
    )
    rec.set_defaults(command_parser=rec)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command is not None and args.gui_device is not None:
        where = f"gyrosoft {args.command} --device SPEC …"
        parser.error(f"argument --device: for {args.command}, give it after the command: {where}")
    if args.command == "record":
        return record(args, args.command_parser)
    from gyrosoft.ui.app import run_gui  # Qt only when the window is wanted

    if args.gui_device is not None:
        try:
            open_device(args.gui_device)
        except DeviceSpecError as exc:
            parser.error(f"argument --device: {exc}")
    return run_gui(args.gui_device)


def record(args: argparse.Namespace, parser: Parser) -> int:
    settings = AcquisitionSettings(
        step_ms=args.step_ms,
        points=args.points,
        channels=args.channels,
        gain=args.gain,
        vmin=args.vmin,
        vmax=args.vmax,
        length_s=args.seconds,
    )
    if not args.seconds > 0:
        parser.error(f"argument --seconds: must be above 0 (got {args.seconds:g})")
    for error in settings.validate():
        parser.error(f"argument {ARGUMENT_OF[error.field]}: {error.message}")
    suffix = args.out.suffix.lower()
    if suffix not in writers():
        known = ", ".join(sorted(writers()))
        what = f"unknown format {args.out.suffix!r}" if args.out.suffix else "the file name has no extension"
        parser.error(f"argument --out: {what}; use {known}")
    if not args.out.parent.resolve().is_dir():
        parser.error(f"argument --out: the folder {args.out.parent} does not exist")
    if args.legacy_layout and suffix != ".xlsx":
        parser.error("argument --legacy-layout: offered for .xlsx output only")
    if args.legacy_layout and (settings.target_samples or 0) > LEGACY_MAX_SAMPLES:
        longest = LEGACY_MAX_SAMPLES / settings.sample_rate_hz
        parser.error(
            f"argument --legacy-layout: the old layout holds at most {LEGACY_MAX_SAMPLES:,} samples per "
            f"channel, {longest:g} s at {settings.sample_rate_hz:g} S/s; --seconds {args.seconds:g} would "
            f"give {settings.target_samples:,}"
        )
    try:
        device = open_device(args.device)
    except DeviceSpecError as exc:
        parser.error(f"argument --device: {exc}")

    recording = MemoryRecording()
    engine = Engine(device, settings, recording)
    interrupted = threading.Event()

    def on_sigint(signum: int, frame: object) -> None:  # Ctrl+C ends the run; the data is still written
        interrupted.set()
        engine.stop(timeout_s=0)

    previous = signal.signal(signal.SIGINT, on_sigint)
    try:
        engine.start()
        while not engine.wait(0.2):
            pass
    finally:
        signal.signal(signal.SIGINT, previous)
    status = engine.status()
    if recording.n_samples == 0:
        print(f"gyrosoft record: {status.message or 'no samples were recorded'}", file=sys.stderr)
        return 1
    try:
        export_recording(recording, args.out, ExportOptions(legacy_layout=args.legacy_layout))
    except ExportError as exc:
        print(f"gyrosoft record: {exc}", file=sys.stderr)
        return 1
    summary = {
        "file": str(args.out),
        "format": suffix.lstrip("."),
        "device": status.device,
        "channels": status.channels,
        "sample_rate_hz": status.sample_rate_hz,
        "samples_per_channel": recording.n_samples,
        "samples_lost": recording.samples_lost,
        "clipped_samples": recording.clipped,
        "duration_s": recording.n_samples / status.sample_rate_hz,
        "stop_reason": recording.end.reason if recording.end else "",
    }
    print(json.dumps(summary))
    if any(recording.clipped):
        print(
            f"gyrosoft record: warning: codes at the ends of the ADC range (clipped) per channel: "
            f"{recording.clipped}; lower --gain or widen --vmin/--vmax",
            file=sys.stderr,
        )
    if status.state is State.FAILED:
        print(
            f"gyrosoft record: {status.message}; the samples recorded before it were written", file=sys.stderr
        )
        return 1
    return 0
