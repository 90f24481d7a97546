"""``gyrosoft report SESSION --out report.pdf|report.html [--language uk]``: the lab report
without the window.

The document is built here (:mod:`gyrosoft.report`); HTML is written here too, while PDF is
painted through Qt, which only :mod:`gyrosoft.ui` may load — so the entry point hands this
command the PDF writer (``args.write_pdf``) and, for a language other than English, the
translator (``args.translator``: Qt's, installed on a windowless application), loading Qt only
when one of them is asked for.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from gyrosoft.report.build import build_report
from gyrosoft.report.document import Report, english
from gyrosoft.report.html import write_html
from gyrosoft.report.sources import report_data
from gyrosoft.storage.output_check import OutputError, check_output, reason
from gyrosoft.storage.session import Session, SessionError

FORMATS = (".pdf", ".html", ".htm")
#: The report's languages: the interface's (gyrosoft.ui.language.CODES, which this layer may not
#: import; a test keeps the two equal).
LANGUAGES = ("en", "uk", "ru")


def add_report_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("session", type=Path, metavar="SESSION", help="a session file (.gyro)")
    parser.add_argument(
        "--out", type=Path, required=True, metavar="FILE", help="the report: .pdf or .html (one file)"
    )
    parser.add_argument(
        "--channel", type=int, default=0, metavar="N", help="the sensor's channel (default 0)"
    )
    parser.add_argument(
        "--language", default="en", metavar="CODE", help="the report's language: en, uk or ru (default en)"
    )


def summary(report: Report, session: Path, out: Path) -> dict:
    """The JSON the command prints: what the report holds (docs/cli.md)."""
    return {
        "file": str(session),
        "out": str(out),
        "sections": [s.title for s in report.sections],
        "figures": [f.caption for f in report.figures],
        "absent": list(report.absent),
    }


def report_command(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    out: Path = args.out
    if out.suffix.lower() not in FORMATS:
        what = repr(out.suffix) if out.suffix else "no extension"
        parser.error(f"argument --out: {out.name}: expected .pdf or .html, not {what}")
    if args.channel < 0:
        parser.error(f"argument --channel: must be 0 or more (got {args.channel})")
    if args.language not in LANGUAGES:
        parser.error(f"argument --language: expected en, uk or ru, not {args.language!r}")
    try:
        check_output(out)
    except OutputError as exc:
        print(f"gyrosoft report: {exc}", file=sys.stderr)
        return 1
    try:
        session = Session.open(args.session, read_only=True)
    except SessionError as exc:
        print(f"gyrosoft report: {exc}", file=sys.stderr)
        return 1
    try:
        recordings = session.recordings()
        if not recordings:
            print(f"gyrosoft report: {args.session}: the session holds no recordings", file=sys.stderr)
            return 1
        channels = max(s.channels for s in recordings)
        if args.channel >= channels:
            parser.error(f"argument --channel: the session has {channels} channel(s), 0…{channels - 1}")
        tr = english if args.language == "en" else args.translator(args.language)
        if tr is None:
            print(
                f"gyrosoft report: this installation has no compiled {args.language} translation",
                file=sys.stderr,
            )
            return 1
        report = build_report(report_data(session, channel=args.channel), tr)
    finally:
        session.close()
    try:
        if out.suffix.lower() == ".pdf":
            args.write_pdf(report, out)
        else:
            write_html(report, out, args.language)
    except OSError as exc:
        print(f"gyrosoft report: {out}: cannot be written: {reason(exc)}", file=sys.stderr)
        return 1
    print(json.dumps(summary(report, args.session, out), ensure_ascii=False))
    return 0
