"""``gyrosoft factory | static | calibrate | bandwidth``: the calibration methods without the window.

Each reads a session (``.gyro``: positions from its recordings' angles) or a table (``.csv``),
runs the method through :mod:`gyrosoft.studies`, and prints one JSON object (``--json``) or a
short table for a person. Exit status 1 with one line naming the file for input that cannot give
a result; 2 for bad arguments.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import Any

from gyrosoft.analysis.calibration.common import CalibrationError
from gyrosoft.analysis.calibration.plan import TERMS
from gyrosoft.bench import normal_gravity
from gyrosoft.commands.calibration_text import bandwidth_text, calibration_text
from gyrosoft.storage.session import Session, SessionError
from gyrosoft.studies.bandwidth import inputs_from_csv, inputs_from_session, run_bandwidth
from gyrosoft.studies.calibration import (
    FactoryParams,
    FourierParams,
    LeastSquaresParams,
    Params,
    StaticParams,
    run,
)
from gyrosoft.studies.positions import LoadedPositions, positions_from_session
from gyrosoft.studies.positions_csv import read_positions_csv
from gyrosoft.studies.store import save_bandwidth, save_calibration

SUFFIXES = (".gyro", ".csv")


class Failed(Exception):
    """Input that cannot give a result: the one line to print (exit status 1)."""


def local_g(args: argparse.Namespace, parser: argparse.ArgumentParser) -> float:
    """The local g: entered, or normal gravity at --latitude/--height, or the lab's site."""
    if args.g is not None:
        if args.latitude is not None or args.height is not None:
            parser.error("argument --g: give either --g or --latitude/--height, not both")
        if not 9.7 <= args.g <= 9.9:
            parser.error(f"argument --g: {args.g:g} m/s² is not a gravity on the Earth's surface (9.7…9.9)")
        return args.g
    if args.height is not None and args.latitude is None:
        parser.error("argument --height: give --latitude too")
    if args.latitude is not None:
        if not -90 <= args.latitude <= 90:
            parser.error(f"argument --latitude: must be −90…90 (got {args.latitude:g})")
        height = args.height or 0.0
        if not -500 <= height <= 9000:
            parser.error(f"argument --height: must be −500…9000 m (got {height:g})")
        return normal_gravity(args.latitude, height)
    return FactoryParams().local_g_mps2


def _check_file(args: argparse.Namespace, parser: argparse.ArgumentParser, suffixes=SUFFIXES) -> Path:
    path: Path = args.file
    if not path.is_file():
        parser.error(f"argument FILE: {path}: no such file")
    if path.suffix.lower() not in suffixes:
        what = repr(path.suffix) if path.suffix else "no extension"
        parser.error(f"argument FILE: {path.name}: expected a session (.gyro) or a table (.csv), not {what}")
    if getattr(args, "save", None) is not None and path.suffix.lower() != ".gyro":
        parser.error("argument --save: only a session (.gyro) keeps results")
    if args.channel < 0:
        parser.error(f"argument --channel: must be 0 or more (got {args.channel})")
    if not args.settle >= 0:
        parser.error(f"argument --settle: must be 0 or more seconds (got {args.settle:g})")
    return path


def _open_session(path: Path) -> Session:
    try:
        return Session.open(path)
    except SessionError as exc:
        raise Failed(str(exc)) from None


def load_positions(path: Path, args: argparse.Namespace) -> tuple[LoadedPositions, Session | None]:
    if path.suffix.lower() == ".csv":
        try:
            return LoadedPositions(read_positions_csv(path), ()), None
        except CalibrationError as exc:
            raise Failed(f"{path}: {exc.message.english}") from None
    session = _open_session(path)
    loaded = positions_from_session(session, channel=args.channel, settle_s=args.settle)
    if not loaded.positions:
        session.close()
        why = loaded.notes[0].english if loaded.notes else "it holds no recordings"
        raise Failed(f"{path}: no positions ({why})")
    return loaded, session


def _emit(out: dict[str, Any], args: argparse.Namespace, text: str) -> None:
    if args.json:
        print(json.dumps(out, allow_nan=False, ensure_ascii=False))
    else:
        print(text)


def _calibration(args: argparse.Namespace, parser: argparse.ArgumentParser, params: Params) -> int:
    path = _check_file(args, parser)
    session = None
    try:
        loaded, session = load_positions(path, args)
        try:
            result = run(loaded.positions, params)
        except CalibrationError as exc:
            raise Failed(f"{path}: {exc.message.english}") from None
        out: dict[str, Any] = {"file": str(path), **result.to_json()}
        out["notes"] = [m.english for m in loaded.notes] + out["notes"]
        out["note_messages"] = [m.to_json() for m in loaded.notes] + out["note_messages"]
        if isinstance(params, StaticParams):
            try:
                out["fourier"] = run(loaded.positions, FourierParams(params.local_g_mps2)).result.to_json()
            except CalibrationError:
                out["fourier"] = None
        if session is not None and args.save is not None:
            out["saved_id"] = save_calibration(session, result, args.save)
    except Failed as exc:
        print(f"gyrosoft {args.command}: {exc}", file=sys.stderr)
        return 1
    finally:
        if session is not None:
            session.close()  # its result committed, the -wal folded back into the file
    _emit(out, args, calibration_text(out))
    return 0


def factory_command(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    if args.resistance is not None and not (math.isfinite(args.resistance) and args.resistance > 0):
        parser.error(f"argument --resistance: must be above 0 ohms (got {args.resistance:g})")
    return _calibration(args, parser, FactoryParams(args.resistance, local_g(args, parser)))


def static_command(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    return _calibration(args, parser, StaticParams(local_g(args, parser)))


def calibrate_command(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    if args.nominal_k is not None and not (math.isfinite(args.nominal_k) and args.nominal_k != 0):
        parser.error(f"argument --nominal-k: must be a non-zero number of V/g (got {args.nominal_k:g})")
    terms = tuple(t.strip() for t in (args.terms or "").split(",") if t.strip())
    unknown = [t for t in terms if t not in TERMS]
    if unknown:
        parser.error(f"argument --terms: unknown term {unknown[0]!r} (known: {', '.join(TERMS)})")
    return _calibration(args, parser, LeastSquaresParams(terms, args.nominal_k, local_g(args, parser)))


def bandwidth_command(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    path = _check_file(args, parser)
    if not args.reference_hz > 0:
        parser.error(f"argument --reference-hz: must be above 0 (got {args.reference_hz:g})")
    session = None
    try:
        if path.suffix.lower() == ".csv":
            try:
                inputs, notes = inputs_from_csv(path), ()
            except CalibrationError as exc:
                raise Failed(f"{path}: {exc.message.english}") from None
        else:
            session = _open_session(path)
            inputs, notes = inputs_from_session(session, channel=args.channel, settle_s=args.settle)
        try:
            check = run_bandwidth(inputs, reference_hz=args.reference_hz, notes=notes)
        except CalibrationError as exc:
            why = f" ({notes[0].english})" if notes and not inputs else ""
            raise Failed(f"{path}: {exc.message.english}{why}") from None
        out = {"file": str(path), **check.to_json()}
        if session is not None and args.save is not None:
            out["saved_id"] = save_bandwidth(session, check, args.save)
    except Failed as exc:
        print(f"gyrosoft bandwidth: {exc}", file=sys.stderr)
        return 1
    finally:
        if session is not None:
            session.close()
    _emit(out, args, bandwidth_text(out))
    return 0
