"""Noise analysis on a long record: Allan deviation against allantools, dense τ, spectra and fits.

On the same 10⁷ samples (white noise, a Gauss–Markov process and a slow random walk, seeded),
in one run, each figure the median of ``--runs`` repetitions:

1. overlapping Allan deviation at octave τ: Gyrosoft's sums against ``allantools.oadev`` side by
   side (goal: the same values to 1e-9 relative, at least 10× faster — 15× in the median of
   three runs, for headroom on slower lab PCs), and Gyrosoft's whole result (confidence
   intervals and noise terms too); the process's first Allan calls are timed apart (numba
   loading its compiled code, or compiling it);
2. dense τ (10 per decade), the whole result (goal: under 3 s);
3. ACF + Welch PSD + all six model fits (to the PSD and to the ACF) and the shaping filter, as
   the noise study runs them (goal: under 3 s).

Usage: ``python benchmarks/bench_noise.py [--samples 10000000] [--runs 3]`` (allantools comes with
the ``test`` extra).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import time

import allantools
import numpy as np
import scipy
import scipy.signal

from gyrosoft.analysis.noise.allan import allan_deviation, octave_factors
from gyrosoft.analysis.noise.allan_sums import allan_sums
from gyrosoft.studies.noise import NoiseParams, spectra

FS = 100.0


def record(n: int) -> np.ndarray:
    rng = np.random.default_rng(2026)
    phi = np.exp(-0.5 / FS)
    gm = scipy.signal.lfilter([np.sqrt(1 - phi**2) * 1e-3], [1, -phi], rng.standard_normal(n))
    walk = np.cumsum(rng.standard_normal(n)) * 2e-7
    return 1.0 + 1.5e-3 * rng.standard_normal(n) + gm + walk


def timed(fn):
    start = time.perf_counter()
    out = fn()
    return time.perf_counter() - start, out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=10_000_000)
    parser.add_argument("--runs", type=int, default=3)
    args = parser.parse_args()
    y = record(args.samples)
    ms = octave_factors(y.size)
    taus = ms / FS
    times: dict[str, list[float]] = {
        k: [] for k in ("allantools", "octave", "octave_full", "dense", "spectra")
    }
    # The process's first calls: numba loads the compiled loops from its disk cache (or compiles
    # them, the first time on a machine); timed apart so that no repetition below includes it.
    first, _ = timed(
        lambda: (allan_sums([y[:20_000]], ms[:12], True), allan_sums([y[:20_000]], ms[:3] + 2, False))
    )
    worst = 0.0
    for _ in range(args.runs):
        t, theirs = timed(lambda: allantools.oadev(y, rate=FS, data_type="freq", taus=taus))
        times["allantools"].append(t)
        t, (sums, counts) = timed(lambda: allan_sums([y], ms, octave=True))
        times["octave"].append(t)
        ours = np.sqrt(sums / (2.0 * ms.astype(np.float64) ** 2 * counts))
        assert np.allclose(theirs[0], taus)
        worst = max(worst, float(np.max(np.abs(ours / theirs[1] - 1))))
        times["octave_full"].append(timed(lambda: allan_deviation([y], FS, taus="octave"))[0])
        t, dense = timed(lambda: allan_deviation([y], FS, taus="dense"))
        times["dense"].append(t)

        t, part = timed(lambda: spectra([y], FS, NoiseParams(periodogram_max_samples=0)))
        times["spectra"].append(t)
    med = {k: statistics.median(v) for k, v in times.items()}
    ratio = med["allantools"] / med["octave"]
    cpu = platform.processor() or platform.machine()
    print(f"machine: {platform.platform()}, {cpu}, {os.cpu_count()} cores")
    print(f"python {platform.python_version()}, numpy {np.__version__}, scipy {scipy.__version__}")
    print(f"samples: {y.size:,}, octave τ: {ms.size}, dense τ: {dense.m.size}, runs: {args.runs} (medians)")
    print(f"first Allan calls in the process: {first:.3f} s  (numba's cache loaded, or the loops compiled)")
    print(f"allantools.oadev, octave:        {med['allantools']:.3f} s")
    print(f"Gyrosoft Allan sums, octave:     {med['octave']:.3f} s  ({ratio:.1f}×; goal ≥ 10×, 15× headroom)")
    print(f"  largest relative difference:   {worst:.2e}  (goal ≤ 1e-9)")
    print(
        f"Gyrosoft whole result, octave:   {med['octave_full']:.3f} s  (with EDF intervals and noise terms)"
    )
    print(f"Gyrosoft whole result, dense:    {med['dense']:.3f} s  (goal < 3 s)")
    print(f"ACF + Welch + six model fits:    {med['spectra']:.3f} s  (goal < 3 s; chosen: {part.fits.best})")
    print(
        json.dumps(
            {
                "samples": y.size,
                "runs": args.runs,
                "first_call_s": first,
                "median_s": med,
                "speedup": ratio,
                "max_rel_diff": worst,
            }
        )
    )


if __name__ == "__main__":
    main()
