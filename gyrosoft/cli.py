"""The ``gyrosoft`` command: the GUI by default, headless tools as sub-commands.

Exit status: 0 success, 1 the work failed (a device error — what was recorded is still written —
or a file that could not be read or written), 2 bad arguments (one line on stderr naming the
argument). The sub-commands print JSON on stdout; its keys are a public interface, documented in
docs/cli.md. Each sub-command lives in :mod:`gyrosoft.commands`.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import math
import os
import re
import subprocess
import sys
from pathlib import Path
from typing import NoReturn

from gyrosoft import __version__
from gyrosoft.commands.calibration import (
    bandwidth_command,
    calibrate_command,
    factory_command,
    static_command,
)
from gyrosoft.commands.failure import CommandFailed
from gyrosoft.commands.files import export_command, info_command
from gyrosoft.commands.noise import (
    add_allan_arguments,
    add_common_arguments,
    add_noise_arguments,
    allan_command,
    noise_command,
)
from gyrosoft.commands.record import record_command
from gyrosoft.commands.report import add_report_arguments, report_command
from gyrosoft.console import has_output, tell
from gyrosoft.devices import DeviceSpecError, open_device
from gyrosoft.settings import AcquisitionSettings

DESCRIPTION = """\
Gyrosoft: the lab program for an AT-1104 accelerometer on an optical dividing head.

With no sub-command, opens the window (on the built-in simulator unless --device says
otherwise). The sub-commands work without a display."""


# A negative number as a value, not an option: "-5", "-0.5", "-0,5", "-1e-3", "-.5".
NEGATIVE_NUMBER = re.compile(r"^-(\d+([.,]\d*)?|[.,]\d+)([eE][+-]?\d+)?$")
MIN_RATE_HZ, MAX_RATE_HZ = 1e-6, 1e7  # samples/s a table may be read at (as the window asks)


def number(text: str) -> float:
    """A finite number with ``.`` or ``,`` as the decimal mark (as the window accepts); NaN,
    infinities and subnormal numbers (below 2.2e-308, too close to zero to compute with) are
    refused."""
    try:
        value = float(text.replace(",", "."))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"{text!r} is not a finite number")
    if value != 0 and abs(value) < sys.float_info.min:
        raise argparse.ArgumentTypeError(f"{text!r} is too close to zero to compute with")
    return value


def sample_rate(text: str) -> float:
    """A table's sample rate: a number from MIN_RATE_HZ to MAX_RATE_HZ samples per second."""
    value = number(text)
    if not MIN_RATE_HZ <= value <= MAX_RATE_HZ:
        raise argparse.ArgumentTypeError(
            f"must be from {MIN_RATE_HZ:g} to {MAX_RATE_HZ:g} samples/s per channel (got {text})"
        )
    return value


class Parser(argparse.ArgumentParser):
    """argparse, but a usage error is one line naming the argument, and exit status 2; and a
    negative number (``-0,5``, ``-1e-3``) is a value, never taken for an option."""

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = NEGATIVE_NUMBER
        self.commands: dict[str, argparse.ArgumentParser] = {}  # the sub-commands, by name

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
    parser.add_argument(  # hidden: for the installers' smoke test (packaging/README.md)
        "--smoke-test", type=Path, metavar="OUT.xlsx", default=None, help=argparse.SUPPRESS
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=Parser)
    parser.commands = sub.choices  # filled as they are added below
    defaults = AcquisitionSettings()
    rec = sub.add_parser(
        "record",
        help="record headlessly into a session (.gyro) or an .xlsx/.txt/… file",
        description="Record from a device without the window: into a session file (a new recording "
        "in it, the file created if absent), or into the same files the window exports.",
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
        "--out",
        type=Path,
        required=True,
        metavar="FILE",
        help="output: .gyro, .xlsx, .txt, .tsv, .csv or .mat",
    )
    rec.add_argument("--name", help=".gyro: the recording's name (default: Recording N)")
    rec.add_argument("--operator", default="", help=".gyro: who recorded it")
    rec.add_argument(
        "--sensor-serial", default="", metavar="SERIAL", help=".gyro: the sensor's serial number"
    )
    rec.add_argument("--notes", default="", help=".gyro: free notes")
    rec.add_argument(
        "--quiet", action="store_true", help="no progress line on stderr (shown only when it is a terminal)"
    )
    rec.set_defaults(run=record_command, command_parser=rec)

    exp = sub.add_parser(
        "export",
        help="convert between sessions, Gyrosoft's files, old Gyrosoft tables and text tables",
        description="Read IN (a .gyro session, a Gyrosoft export, an old Gyrosoft table, a text table) "
        "and write OUT, the formats chosen by extension. Writing a .gyro adds a recording to it.",
    )
    exp.add_argument("input", type=Path, metavar="IN")
    exp.add_argument("output", type=Path, metavar="OUT")
    exp.add_argument("--recording", metavar="NAME|NUMBER", help="which recording of a session IN (1 = first)")
    exp.add_argument(
        "--from", dest="start_s", type=number, metavar="S", help="export from this time, seconds"
    )
    exp.add_argument("--to", dest="stop_s", type=number, metavar="S", help="export up to this time, seconds")
    exp.add_argument(
        "--sample-rate",
        type=sample_rate,
        metavar="HZ",
        help="samples/s per channel, for tables that do not say",
    )
    exp.add_argument("--legacy-layout", action="store_true", help="xlsx: the old program's layout")
    exp.add_argument(
        "--bom",
        action="store_true",
        help="csv: begin with UTF-8's byte order mark, for Excel (without it Excel garbles Cyrillic)",
    )
    exp.set_defaults(run=export_command, command_parser=exp)

    inf = sub.add_parser(
        "info", help="print a JSON summary of a file", description="Print a JSON summary of FILE."
    )
    inf.add_argument("file", type=Path, metavar="FILE")
    inf.add_argument(
        "--sample-rate", type=sample_rate, metavar="HZ", help="samples/s, for tables that do not say"
    )
    inf.set_defaults(run=info_command, command_parser=inf)
    add_calibration_commands(sub)

    noi = sub.add_parser(
        "noise",
        help="statistics, ACF, PSD, fitted correlation models and shaping filter of one channel",
        description="Analyse the random component of one channel of FILE (a session or any table Gyrosoft "
        "reads): statistics, autocorrelation, Welch PSD, the manual's six correlation models fitted, "
        "the chosen one's shaping filter. A readable summary, or --json.",
    )
    add_common_arguments(noi, number)
    add_noise_arguments(noi, number)
    noi.set_defaults(run=noise_command, command_parser=noi)

    ala = sub.add_parser(
        "allan",
        help="overlapping Allan deviation of one channel, with confidence intervals and noise terms",
        description="Overlapping Allan deviation of one channel of FILE, its confidence interval "
        "(NIST SP 1065 EDF) and the noise terms read from it. A readable summary, or --json.",
    )
    add_common_arguments(ala, number)
    add_allan_arguments(ala, number)
    ala.set_defaults(run=allan_command, command_parser=ala)

    rep = sub.add_parser(
        "report",
        help="the lab report of a session, as PDF or HTML",
        description="The lab report of SESSION: the sensor and bench, then every task its data allow "
        "(results stored by the window or --save, or computed from the recordings), with tables, plots "
        "and the datasheet's pass/fail. --out chooses the format by extension: .pdf or .html (one file); "
        "--language the report's language (en, uk, ru).",
    )
    add_report_arguments(rep)
    rep.set_defaults(
        run=report_command, command_parser=rep, write_pdf=_report_pdf, translator=_report_translator
    )
    return parser


def _window_module():
    """gyrosoft.ui.app, imported only when Qt is wanted: the window, or a report as PDF."""
    import gyrosoft.ui.app as app

    return app


def _report_pdf(report, path: Path) -> None:
    _window_module().report_pdf(report, path)


def _report_translator(code: str):
    return _window_module().report_translator(code)


def _calibration_parser(sub, name: str, help_text: str, description: str, gravity: bool = True) -> Parser:
    cmd = sub.add_parser(name, help=help_text, description=description)
    cmd.add_argument("file", type=Path, metavar="FILE", help="a session (.gyro) or a table (.csv)")
    cmd.add_argument("--json", action="store_true", help="print one JSON object (default: a short table)")
    cmd.add_argument("--channel", type=int, default=0, metavar="N", help="the sensor's channel (default 0)")
    settle = 0.2 if name == "bandwidth" else 1.0
    cmd.add_argument(
        "--settle",
        type=number,
        default=settle,
        metavar="S",
        help=f"seconds left out after each change inside a recording (default {settle:g})",
    )
    cmd.add_argument("--save", metavar="NAME", help="keep the result in the session FILE under NAME")
    if gravity:
        cmd.add_argument("--g", type=number, metavar="MPS2", help="local gravity in m/s² (for m/s² figures)")
        cmd.add_argument("--latitude", type=number, metavar="DEG", help="or: normal gravity at this latitude")
        cmd.add_argument(
            "--height", type=number, metavar="M", help="… and height above sea level (default 0)"
        )
    return cmd


def add_calibration_commands(sub) -> None:
    fac = _calibration_parser(
        sub,
        "factory",
        "the factory four-position method",
        "The factory method on positions 1–4 (h = 0°; δ = 0°, 180°, 90°, 270°) of FILE: Ku, Ki, U0, A0, "
        "H1, H2 with their uncertainties, and the datasheet's pass/fail.",
    )
    fac.add_argument("--resistance", type=number, metavar="OHMS", help="the load resistor R, for Ki = Ku/R")
    fac.set_defaults(run=factory_command, command_parser=fac)
    sta = _calibration_parser(
        sub,
        "static",
        "the static characteristic U(a)",
        "The static characteristic of FILE's positions: line, bias, scale factor, K2, nonlinearity, "
        "residuals, hysteresis; and a full turn's Fourier reduction where the positions are one.",
    )
    sta.set_defaults(run=static_command, command_parser=sta)
    cal = _calibration_parser(
        sub,
        "calibrate",
        "least squares on the manual's model, with what the plan determines",
        "Least squares (SVD) of the manual's model on FILE's positions: rank, condition number, which "
        "parameters are estimable and why not the others, estimates with standard errors and correlations, "
        "residuals and outliers.",
    )
    cal.add_argument(
        "--nominal-k", type=number, metavar="V_PER_G", help="the nominal (passport) scale factor, for δM"
    )
    cal.add_argument("--terms", metavar="LIST", help="IEEE Std 1293 terms to add, e.g. K2,K3,Kzx")
    cal.set_defaults(run=calibrate_command, command_parser=cal)
    bw = _calibration_parser(
        sub,
        "bandwidth",
        "the frequency check: the −3 dB frequency",
        "The sine's amplitude at each generator frequency of FILE's recordings (or a table of f_Hz, "
        "amplitude_V), its ratio to the 20 Hz amplitude, and the −3 dB frequency.",
        gravity=False,
    )
    bw.add_argument(
        "--reference-hz", type=number, default=20.0, metavar="HZ", help="the reference frequency (default 20)"
    )
    bw.set_defaults(run=bandwidth_command, command_parser=bw)


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command is not None and args.gui_device is not None:
        where = f"gyrosoft {args.command} --device SPEC …"
        parser.error(f"argument --device: for {args.command}, give it after the command: {where}")
    if args.command is not None and args.smoke_test is not None:
        parser.error(f"argument --smoke-test: not with a command ({args.command})")
    if args.smoke_test is not None and args.smoke_test.suffix.lower() != ".xlsx":
        parser.error(f"argument --smoke-test: the file must end in .xlsx (got {args.smoke_test})")
    if args.command is not None:
        try:
            code = args.run(args, args.command_parser)
            sys.stdout.flush()
            return code
        except CommandFailed as exc:  # one rule and one style for every command: see docs/cli.md
            print(f"gyrosoft {args.command}: {exc}", file=sys.stderr)
            return 1
        except BrokenPipeError:
            # The reader of the output went away (`… | head`): stop quietly, as a shell tool does;
            # standard output goes to nowhere so that Python's own last flush cannot fail again.
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
            return 1
    if args.gui_device is not None:
        try:
            open_device(args.gui_device)
        except DeviceSpecError as exc:
            parser.error(f"argument --device: {exc}")
    return _window_module().run_gui(args.gui_device, args.smoke_test)


CONSOLE_PROGRAM = "gyrosoft-cli"  # the console program beside the window's (pyproject, gyrosoft.spec)
CONSOLE_OPTIONS = ("-h", "--help", "--version")


def window_main(argv: list[str] | None = None) -> int:
    """The window's program (``gyrosoft``): on Windows a GUI program without a console, so that
    no console window opens with it and closing one cannot end a running acquisition.

    Where it has an output (Linux, a console, the frozen console program) it is :func:`main`.
    Without one, a sub-command, ``--help`` or ``--version`` is not run (nobody would see its
    output or exit status, and the shell would not wait for it): it says, in the console it was
    typed in or a message box, to run them with ``gyrosoft-cli``, and exits 2. Anything else
    opens the window, and what it writes on stderr before failing is shown the same way.
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    if has_output():
        return main(argv)
    commands = build_parser().commands
    asked = [word for word in argv if word in commands or word in CONSOLE_OPTIONS]
    if asked:
        tell(
            f"gyrosoft is the window's program, without a console: run "
            f"“{CONSOLE_PROGRAM} {subprocess.list2cmdline(argv)}” in Command Prompt or PowerShell "
            f"for {asked[0]} (the sub-commands, --help and --version are {CONSOLE_PROGRAM}'s)."
        )
        return 2
    errors = io.StringIO()
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(errors):
        try:
            status = main(argv)
        except SystemExit as exc:  # argparse: a bad option, its message written to stderr
            status = exc.code if isinstance(exc.code, int) else 2
    if status and errors.getvalue().strip():
        tell(errors.getvalue().strip())
    return status
