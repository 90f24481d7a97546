"""The frequency check (the factory method's step 4): −3 dB frequency from sine amplitudes.

At each generator frequency the operator enters, the sine's amplitude and phase are fitted to
the recording by linear least squares (offset + cos + sin at that frequency, with the frequency
refined within ±2 % where the dial is not exact). Amplitudes are divided by the one at the
reference frequency (20 Hz, as the manual says; the lowest measured if there is none), and the
−3 dB point is interpolated between the two measured frequencies that bracket a ratio of 1/√2,
linearly in dB against log f (a smooth roll-off is nearly straight there). Pass: at least 100 Hz.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.optimize import minimize_scalar

from gyrosoft.analysis.calibration.common import (
    FAIL,
    INCONCLUSIVE,
    PASS,
    CalibrationError,
    finite_or_none,
    note,
)
from gyrosoft.i18n import QT_TRANSLATE_NOOP, Message

REFERENCE_HZ = 20.0
REQUIRED_HZ = 100.0
HALF_POWER = 1 / math.sqrt(2)
REFINE = 0.02  # the frequency is searched within ±2 % of the one entered
MIN_CYCLES = 3


@dataclass(frozen=True)
class SineFit:
    freq_hz: float  # as fitted (refined from the one entered)
    amplitude_v: float
    amplitude_std_v: float | None
    phase_rad: float  # of A·sin(2πft + φ), t = 0 at the first sample
    offset_v: float
    residual_std_v: float
    n_samples: int


def _linear(t: np.ndarray, y: np.ndarray, f: float) -> tuple[np.ndarray, np.ndarray, float]:
    w = 2 * math.pi * f * t
    x = np.column_stack([np.ones_like(t), np.sin(w), np.cos(w)])
    coef, *_ = np.linalg.lstsq(x, y, rcond=None)
    resid = y - x @ coef
    return coef, x, float(resid @ resid)


def fit_sine(
    index: np.ndarray, volts: np.ndarray, sample_rate_hz: float, freq_hz: float, refine: bool = True
) -> SineFit:
    """Fit y = c + A·sin(2πft + φ) to samples at sample indices *index* (gaps allowed)."""
    t = np.asarray(index, float) / sample_rate_hz
    y = np.asarray(volts, float)
    if not 0 < freq_hz < sample_rate_hz / 2:
        raise CalibrationError(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration",
                    "{f:g} Hz cannot be measured at {rate:g} samples/s: the frequency must be below half "
                    "the sample rate.",
                ),
                f=freq_hz,
                rate=sample_rate_hz,
            )
        )
    span = (t[-1] - t[0]) if t.size else 0.0
    if span * freq_hz < MIN_CYCLES:
        raise CalibrationError(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration", "The recording at {f:g} Hz holds fewer than {cycles} cycles of the sine."
                ),
                f=freq_hz,
                cycles=MIN_CYCLES,
            )
        )
    f = freq_hz
    if refine:
        # Within ±2 % the residual has one minimum at the true frequency when the record holds
        # many cycles; the bounded search starts from the frequency entered.
        best = minimize_scalar(
            lambda q: _linear(t, y, q)[2],
            bounds=(f * (1 - REFINE), f * (1 + REFINE)),
            method="bounded",
            options={"xatol": f * 1e-7},
        )
        if best.fun < _linear(t, y, f)[2]:
            f = float(best.x)
    coef, x, rss = _linear(t, y, f)
    c, a, b = coef
    amplitude = math.hypot(a, b)
    dof = y.size - 3
    s2 = rss / dof if dof > 0 else math.nan
    cov = s2 * np.linalg.inv(x.T @ x)
    amp_std = None
    if amplitude > 0 and math.isfinite(s2):
        g = np.array([0.0, a / amplitude, b / amplitude])
        amp_std = math.sqrt(float(g @ cov @ g))
    return SineFit(
        f, amplitude, amp_std, math.atan2(b, a), float(c), math.sqrt(s2) if dof > 0 else 0.0, y.size
    )


@dataclass(frozen=True)
class BandwidthPoint:
    freq_hz: float
    amplitude_v: float
    amplitude_std_v: float | None
    ratio: float
    ratio_db: float
    phase_deg: float | None  # of the fitted sine at the recording's first sample


@dataclass(frozen=True)
class BandwidthResult:
    points: tuple[BandwidthPoint, ...]  # by frequency
    reference_hz: float
    f3db_hz: float | None  # None: the ratio did not fall to 1/√2 within the frequencies measured
    required_hz: float
    verdict: str
    notes: tuple[Message, ...]

    def to_json(self) -> dict[str, Any]:
        return {
            "method": "bandwidth",
            "f3dB_Hz": finite_or_none(self.f3db_hz),
            "reference_Hz": self.reference_hz,
            "required_Hz": self.required_hz,
            "verdict": self.verdict,
            "points": [
                {
                    "f_Hz": p.freq_hz,
                    "amplitude_V": p.amplitude_v,
                    "amplitude_std_V": finite_or_none(p.amplitude_std_v),
                    "ratio": p.ratio,
                    "ratio_dB": p.ratio_db,
                    "phase_deg": finite_or_none(p.phase_deg),
                }
                for p in self.points
            ],
            "notes": [m.english for m in self.notes],
            "note_messages": [m.to_json() for m in self.notes],
        }


def bandwidth(
    freq_hz: Sequence[float],
    amplitude_v: Sequence[float],
    *,
    amplitude_std_v: Sequence[float | None] | None = None,
    phase_rad: Sequence[float] | None = None,
    reference_hz: float = REFERENCE_HZ,
    required_hz: float = REQUIRED_HZ,
) -> BandwidthResult:
    """The amplitude ratio against frequency and its −3 dB point."""
    f = np.asarray(freq_hz, float)
    amp = np.asarray(amplitude_v, float)
    if f.size < 2 or f.shape != amp.shape:
        raise CalibrationError(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration",
                    "The frequency check needs amplitudes at two frequencies at least (got {n}).",
                ),
                n=int(f.size),
            )
        )
    if np.unique(f).size != f.size:
        raise CalibrationError(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration", "Two recordings are at the same frequency; keep one of them."
                )
            )
        )
    if not (np.all(np.isfinite(amp)) and np.all(amp > 0) and np.all(f > 0)):
        raise CalibrationError(
            note(QT_TRANSLATE_NOOP("Calibration", "Frequencies and amplitudes must be positive numbers."))
        )
    order = np.argsort(f)
    f, amp = f[order], amp[order]
    stds = [None] * f.size if amplitude_std_v is None else [amplitude_std_v[i] for i in order]
    phases = None if phase_rad is None else np.asarray(phase_rad, float)[order]
    notes: list[Message] = []
    near = np.flatnonzero(np.abs(f - reference_hz) <= 0.02 * reference_hz)
    ref = int(near[0]) if near.size else 0
    if not near.size:
        notes.append(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration",
                    "No amplitude at {ref:g} Hz: ratios are to the lowest frequency, {low:g} Hz.",
                ),
                ref=reference_hz,
                low=float(f[0]),
            )
        )
    ratio = amp / amp[ref]
    db = 20 * np.log10(ratio)
    f3 = None
    below = [i for i in range(ref + 1, f.size) if ratio[i] < HALF_POWER]
    if below:
        i = below[0]
        target = 20 * math.log10(HALF_POWER)
        lf0, lf1 = math.log(f[i - 1]), math.log(f[i])
        f3 = math.exp(lf0 + (target - db[i - 1]) * (lf1 - lf0) / (db[i] - db[i - 1]))
        verdict = PASS if f3 >= required_hz else FAIL
    else:
        verdict = PASS if f[-1] >= required_hz else INCONCLUSIVE
        notes.append(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration",
                    "The amplitude did not fall by 3 dB up to {high:g} Hz: the −3 dB frequency is higher.",
                ),
                high=float(f[-1]),
            )
        )
    points = tuple(
        BandwidthPoint(
            float(f[i]),
            float(amp[i]),
            stds[i],
            float(ratio[i]),
            float(db[i]),
            None if phases is None else float(np.degrees(phases[i])),
        )
        for i in range(f.size)
    )
    return BandwidthResult(points, float(f[ref]), f3, required_hz, verdict, tuple(notes))
