"""``gyrosoft noise`` and ``gyrosoft allan``: the random component of one channel of a recording.

Both open FILE as ``export`` and ``info`` do (a session and its ``--recording``, or any table
Gyrosoft reads), analyse one channel over ``--from``/``--to``, and print a short readable
summary, or with ``--json`` the result's JSON (docs/cli.md). Input that cannot give a result
(too short, constant, …) exits with status 1 and one line naming the file and the reason.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

from gyrosoft.analysis.noise.models import SYMBOLS, UNITS
from gyrosoft.analysis.noise.problems import NoiseError
from gyrosoft.analysis.noise.stats import KYIV_GRAVITY_M_S2, Units
from gyrosoft.commands.files import load_input, span_rows
from gyrosoft.studies.noise import NoiseParams, NoiseResult, run


def add_common_arguments(parser: argparse.ArgumentParser, number) -> None:
    parser.add_argument("file", type=Path, metavar="FILE")
    parser.add_argument("--json", action="store_true", help="print the result as one JSON object")
    parser.add_argument("--channel", type=int, default=0, metavar="N", help="channel, 0 = first (default 0)")
    parser.add_argument("--recording", metavar="NAME|NUMBER", help="which recording of a session (1 = first)")
    parser.add_argument("--from", dest="start_s", type=number, metavar="T0", help="from this time, seconds")
    parser.add_argument("--to", dest="stop_s", type=number, metavar="T1", help="up to this time, seconds")
    parser.add_argument(
        "--sample-rate", type=number, metavar="HZ", help="samples/s per channel, for tables that do not say"
    )
    parser.add_argument(
        "--scale-v-per-g",
        type=number,
        metavar="K",
        help="scale factor (V/g) to give results in g, mg and m/s²",
    )
    parser.add_argument(
        "--local-g",
        type=number,
        default=KYIV_GRAVITY_M_S2,
        metavar="M_S2",
        help=f"local gravity for m/s² (default {KYIV_GRAVITY_M_S2:.5f}, Kyiv)",
    )


def add_noise_arguments(parser: argparse.ArgumentParser, number) -> None:
    parser.add_argument(
        "--segment", type=int, metavar="N", help="Welch frame length, samples (default: from the data)"
    )
    parser.add_argument("--window", default="hann", help="Welch window (default hann)")
    parser.add_argument(
        "--overlap", type=number, default=0.5, metavar="F", help="Welch overlap, 0…<1 (default 0.5)"
    )
    parser.add_argument("--max-lag", type=number, metavar="S", help="longest ACF lag, seconds")
    parser.add_argument(
        "--fit-max-lag", type=number, metavar="S", help="longest lag the ACF fits use, seconds"
    )
    parser.add_argument(
        "--curves", action="store_true", help="--json: include the histogram, ACF and spectra"
    )


def add_allan_arguments(parser: argparse.ArgumentParser, number) -> None:
    parser.add_argument(
        "--confidence",
        type=number,
        default=0.683,
        metavar="P",
        help="confidence of the interval (default 0.683)",
    )
    parser.add_argument(
        "--taus", choices=("octave", "dense"), default="octave", help="τ values (default octave)"
    )
    parser.add_argument(
        "--per-decade", type=int, default=10, metavar="N", help="dense τ per decade (default 10)"
    )


def _check(args: argparse.Namespace, parser: argparse.ArgumentParser, allan: bool) -> Units | None:
    if args.scale_v_per_g is not None and not (math.isfinite(args.scale_v_per_g) and args.scale_v_per_g != 0):
        parser.error(f"argument --scale-v-per-g: must be a non-zero number (got {args.scale_v_per_g:g})")
    if not (math.isfinite(args.local_g) and args.local_g > 0):
        parser.error(f"argument --local-g: must be positive (got {args.local_g:g})")
    if allan:
        if not 0 < args.confidence < 1:
            parser.error(f"argument --confidence: must be between 0 and 1 (got {args.confidence:g})")
        if args.per_decade < 1:
            parser.error(f"argument --per-decade: must be 1 or more (got {args.per_decade})")
    else:
        if args.segment is not None and args.segment < 4:
            parser.error(f"argument --segment: must be at least 4 samples (got {args.segment})")
        if not 0 <= args.overlap < 1:
            parser.error(f"argument --overlap: must be from 0 up to (not including) 1 (got {args.overlap:g})")
        for name in ("max_lag", "fit_max_lag"):
            value = getattr(args, name)
            if value is not None and not value > 0:
                parser.error(f"argument --{name.replace('_', '-')}: must be positive (got {value:g})")
    return None if args.scale_v_per_g is None else Units(args.scale_v_per_g, args.local_g)


def _analyse(args, parser, params: NoiseParams) -> NoiseResult | None:
    rec = load_input(args.file, args.recording, args.sample_rate, parser, what="FILE")
    if not 0 <= args.channel < rec.channels:
        parser.error(
            f"argument --channel: {args.file.name} has {rec.channels} channel(s), 0…{rec.channels - 1} "
            f"(got {args.channel})"
        )
    if rec.n_samples == 0:
        print(f"gyrosoft {args.command}: {args.file}: the recording holds no samples", file=sys.stderr)
        return None
    span_rows(rec, args.start_s, args.stop_s, parser)
    try:
        return run(rec, args.channel, (args.start_s, args.stop_s), params)
    except NoiseError as exc:
        print(f"gyrosoft {args.command}: {args.file}: {exc}", file=sys.stderr)
        return None


def noise_command(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    units = _check(args, parser, allan=False)
    params = NoiseParams(
        spectra=True,
        allan=False,
        welch_segment=args.segment,
        welch_window=args.window,
        welch_overlap=args.overlap,
        acf_max_lag_s=args.max_lag,
        fit_max_lag_s=args.fit_max_lag,
        units=units,
    )
    result = _analyse(args, parser, params)
    if result is None:
        return 1
    if args.json:
        print(json.dumps({"file": str(args.file), **result.to_json(curves=args.curves)}, allow_nan=False))
    else:
        print(noise_summary(args.file, result))
    return 0


def allan_command(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    units = _check(args, parser, allan=True)
    params = NoiseParams(
        spectra=False,
        allan=True,
        units=units,
        allan_taus=args.taus,
        allan_per_decade=args.per_decade,
        confidence=args.confidence,
    )
    result = _analyse(args, parser, params)
    if result is None:
        return 1
    if args.json:
        print(json.dumps({"file": str(args.file), **result.to_json(curves=False)}, allow_nan=False))
    else:
        print(allan_summary(args.file, result))
    return 0


# --- readable summaries ----------------------------------------------------------------------------
def _v(x: float) -> str:
    if not math.isfinite(x):
        return "—"
    for scale, unit in ((1.0, "V"), (1e-3, "mV"), (1e-6, "µV"), (1e-9, "nV")):
        if abs(x) >= scale or scale == 1e-9:
            return f"{x / scale:.4g} {unit}"
    return f"{x:.4g} V"


def _g(x: float) -> str:
    return f"{x:.4g}" if math.isfinite(x) else "—"


def _header(path: Path, r: NoiseResult) -> list[str]:
    d = r.data
    name = f", {d.recording}" if d.recording else ""
    seconds = d.samples_in_span / d.sample_rate_hz
    converted = r.stats.in_units()
    units = []
    if converted:
        k = r.stats.units
        units.append(
            f"with {k.scale_v_per_g:g} V/g and g = {k.local_g_m_s2:g} m/s²: "
            f"std {converted['mg']['std']:.4g} mg = {converted['m/s2']['std']:.4g} m/s², "
            f"mean {converted['g']['mean']:.6g} g (no bias removed)"
        )
    return [
        f"{path.name}{name}, channel {d.channel}: {d.samples_in_span} samples at {d.sample_rate_hz:g} Hz "
        f"({seconds:g} s from {d.span_s[0]:g} s), {d.samples_lost} lost, {d.segments} gap-free segment(s)",
        f"mean {_v(r.stats.mean_v)}, std {_v(r.stats.std_v)}, "
        f"RMS instability {_v(r.stats.rms_instability_v)}, min {_v(r.stats.min_v)}, max {_v(r.stats.max_v)}",
        *units,
    ]


def noise_summary(path: Path, r: NoiseResult) -> str:
    lines = _header(path, r)
    n = r.stats.normality
    if n is not None:
        verdict = "not rejected" if n.normal else "rejected"
        lines.append(f"normality ({n.test}): p = {n.p_value:.3g}, normal distribution {verdict} at 5 %")
    if r.welch is not None:
        w = r.welch
        lines.append(
            f"PSD: Welch, {w.segment_samples}-sample {w.window} frames, {w.overlap:.0%} overlap, "
            f"{w.frames} frames; area {w.area_v2:.4g} V² / variance {w.variance_v2:.4g} V² "
            f"= {w.parseval_ratio:.4f}"
        )
    if r.fits is not None:
        lines.append("models fitted to the PSD (AIC: lower is better):")
        for f in r.fits.psd_fits:
            mark = "  <- best" if f.model == r.fits.best else ""
            values = ", ".join(
                f"{s} = {_g(f.params[s])}"
                + (f" ± {_g(f.stderr[s])}" if s not in f.fixed else " (fixed)")
                + (f" {UNITS[s]}" if UNITS[s] != "1" else "")
                for s in SYMBOLS[f.model]
            )
            aic = f"AIC {f.aic:.1f}" if f.ok else f"not fitted: {f.problem.english if f.problem else ''}"
            lines.append(f"  {f.model:18s} {aic:>12s}   {values}{mark}")
    if r.shaping is not None:
        lines.append(f"shaping filter ({r.shaping.model}): {r.shaping.equation}")
    lines += [f"note: {p.english}" for p in r.notes]
    return "\n".join(lines)


def _converted(term, units: Units | None) -> str:
    if units is None or not math.isfinite(term.value):
        return ""
    f = units.factors()
    return (
        f" ({_g(term.value * f['mg'])} {term.unit.replace('V', 'mg', 1)}, {_g(term.value * f['m/s2'])} "
        + (f"{term.unit.replace('V', 'm/s²', 1)})")
    )


def allan_summary(path: Path, r: NoiseResult) -> str:
    a = r.allan
    assert a is not None
    lines = _header(path, r)
    lines.append(f"overlapping Allan deviation, {a.confidence:.1%} interval from SP 1065 EDF:")
    lines.append(f"  {'tau (s)':>10s} {'adev':>12s} {'low':>12s} {'high':>12s}")
    for t, dev, lo, hi in zip(a.tau_s, a.adev_v, a.adev_low_v, a.adev_high_v, strict=True):
        lines.append(f"  {t:10.4g} {_v(dev):>12s} {_v(lo):>12s} {_v(hi):>12s}")
    for term in a.terms:
        where = ""
        if term.key == "bias_instability" and math.isfinite(term.value):
            bound = " (an upper bound: the curve still falls at the longest τ)" if term.upper_bound else ""
            where = f" at τ = {term.read_at_tau_s:.4g} s{bound}"
        lines.append(f"{term.name}: {_g(term.value)} {term.unit}{where}{_converted(term, a.units)}")
    lines += [f"note: {p.english}" for p in r.notes]
    return "\n".join(lines)
