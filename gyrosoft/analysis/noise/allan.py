"""Overlapping Allan deviation, its confidence intervals, and the noise terms read from it.

For samples y_i (volts) at τ0 = 1/fs, with averaging factor m and τ = m·τ0:

    σ²(τ) = Σ_i (ȳ_{i+m} − ȳ_i)² / (2·n),   n = N − 2m + 1,

ȳ_i being the mean of y_i … y_{i+m−1} (NIST SP 1065 eq. 11 in frequency-data form; the same as
``allantools.oadev(y, data_type="freq")``). Several gap-free runs are pooled: their squared
differences and their counts n are summed; no difference spans a gap.

Speed: every value is the exact sum (no decimation), by the compiled loops of
:mod:`gyrosoft.analysis.noise.allan_sums`. Dense τ (≥ 10 per decade) above 8·M have their m rounded
to a multiple of M (M = 4096, so by less than 6 %), which lets those sums run over blocks of
columns that stay in the cache too.

Confidence intervals: the χ² interval with the equivalent degrees of freedom of NIST SP 1065
Table 5 (its simple formulas for the overlapping Allan variance) for the noise type found at each
τ by the lag-1 autocorrelation method (SP 1065 §5.6, Riley and Greenhall), summed over runs.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.stats import chi2

from gyrosoft.analysis.noise.allan_sums import COARSE_M, allan_sums
from gyrosoft.analysis.noise.jsonable import array, ints, num, nums, unnum
from gyrosoft.analysis.noise.problems import NoiseError
from gyrosoft.analysis.noise.stats import Units, check_samples
from gyrosoft.i18n import QT_TRANSLATE_NOOP

DEFAULT_CONFIDENCE = 0.683
SMALL_DOT = 8192
MIN_NOISE_ID_POINTS = 30  # SP 1065: the lag-1 ACF method needs about 30 averages
NOISE_ID_POINTS = 1 << 17
BI_FACTOR = 0.664  # bias instability = flat minimum / 0.664 (IEEE 952)


def _sq(v: np.ndarray) -> float:
    """Σ v² of a 1-D array: BLAS's dot while it runs on one thread (up to 10,000 elements in
    OpenBLAS; its quickest call), numpy's own loop above that — waking BLAS's threads for a
    cache-sized piece costs more than it saves (on a busy machine, far more)."""
    return float(np.dot(v, v)) if v.size <= SMALL_DOT else float(np.einsum("i,i->", v, v))


# --- τ lists ---------------------------------------------------------------------------------------
def octave_factors(longest: int, max_m: int | None = None) -> np.ndarray:
    top = max(1, longest // 4) if max_m is None else max_m
    return 2 ** np.arange(int(np.floor(np.log2(max(top, 1)))) + 1)


def dense_factors(longest: int, per_decade: int = 10, max_m: int | None = None) -> np.ndarray:
    """About *per_decade* factors per decade, log-spaced; above 8·M rounded to multiples of M."""
    top = max(1, longest // 4) if max_m is None else max_m
    k = np.arange(int(np.floor(per_decade * np.log10(top))) + 1)
    m = np.round(10 ** (k / per_decade)).astype(np.int64)
    coarse = m >= 8 * COARSE_M
    m[coarse] = np.round(m[coarse] / COARSE_M).astype(np.int64) * COARSE_M
    return np.unique(m[(m >= 1) & (m <= top)])


# --- confidence ------------------------------------------------------------------------------------
def edf_sp1065(alpha: int, n_phase: float, m: float) -> float:
    """NIST SP 1065 Table 5: equivalent degrees of freedom of the overlapping Allan variance for
    power-law noise S_y ∝ f^alpha, *n_phase* phase points (samples + 1), averaging factor m."""
    n = float(n_phase)
    if alpha == 2:
        return (n + 1) * (n - 2 * m) / (2 * (n - m))
    if alpha == 1:
        return math.exp(math.sqrt(math.log((n - 1) / (2 * m)) * math.log((2 * m + 1) * (n - 1) / 4)))
    if alpha == 0:
        return (3 * (n - 1) / (2 * m) - 2 * (n - 2) / n) * 4 * m**2 / (4 * m**2 + 5)
    if alpha == -1:
        return 2 * (n - 2) / (2.3 * n - 4.9) if m == 1 else 5 * n**2 / (4 * m * (n + 3 * m))
    if alpha == -2:
        if n == 3:  # two samples, one difference (χ² with one degree of freedom): the formula's pole
            return 1.0
        return (n - 2) / (m * (n - 3) ** 2) * ((n - 1) ** 2 - 3 * m * (n - 1) + 4 * m**2)
    raise ValueError(f"noise exponent must be −2 … 2, got {alpha}")


def confidence_bounds(dev: np.ndarray, edf: np.ndarray, confidence: float) -> tuple[np.ndarray, np.ndarray]:
    """The χ² interval of SP 1065 eq. (45): σ²·edf/χ²(1 − p/2) … σ²·edf/χ²(p/2), p = 1 − conf."""
    p = 1 - confidence
    ok = np.isfinite(edf) & (edf > 0)
    lo = np.full(dev.shape, np.nan)
    hi = np.full(dev.shape, np.nan)
    e = edf[ok]
    lo[ok] = dev[ok] * np.sqrt(e / chi2.ppf(1 - p / 2, e))
    hi[ok] = dev[ok] * np.sqrt(e / chi2.ppf(p / 2, e))
    return lo, hi


def _lag1(parts: list[np.ndarray]) -> float:
    num_, den = 0.0, 0.0
    for z in parts:
        if z.size < 2:
            continue
        z = z - z.mean()
        num_ += float(np.einsum("i,i->", z[:-1], z[1:]))
        den += _sq(z)
    return num_ / den if den > 0 else 0.0


def _detrend(z: np.ndarray) -> np.ndarray:
    """*z* less its least-squares straight line (frequency drift), in closed form."""
    t = np.arange(z.size, dtype=np.float64) - (z.size - 1) / 2
    zc = z - z.mean()
    tt = _sq(t)
    return zc - t * (float(np.einsum("i,i->", t, zc)) / tt) if tt > 0 else zc


def identify_noise(averages: list[np.ndarray], dmax: int = 2) -> tuple[int, float]:
    """Lag-1 autocorrelation noise identification of frequency data (Riley & Greenhall): the
    integer exponent α of S_y ∝ f^α and its estimate, from the m-averages of every run."""
    parts = [_detrend(z) for z in averages]
    d = 0
    while True:
        r1 = _lag1(parts)
        rho = r1 / (1 + r1) if r1 > -1 + 1e-12 else -1e12  # r1 = −1: a pure alternation, α = 2
        if rho < 0.25 or d >= dmax:
            alpha = -2 * (rho + d)
            return int(np.clip(-round(2 * rho) - 2 * d, -2, 2)), alpha
        parts = [np.diff(z) for z in parts]
        d += 1


def noise_exponents(runs: Sequence[np.ndarray], ms: np.ndarray) -> np.ndarray:
    """α at each factor: identified at the octave factors with ≥ 30 averages (from at most
    :data:`NOISE_ID_POINTS` averages of each run: plenty for an integer exponent), the nearest
    of those in log τ used for the others; beyond the last, the last one found."""
    found: list[tuple[int, int]] = []
    averages = [np.asarray(r, dtype=np.float64) for r in runs]
    m = 1
    while sum(z.size for z in averages) >= MIN_NOISE_ID_POINTS and m <= ms[-1]:
        found.append((m, identify_noise([z[:NOISE_ID_POINTS] for z in averages if z.size >= 3])[0]))
        averages = [(z[: z.size // 2 * 2 : 2] + z[1 : z.size // 2 * 2 : 2]) / 2 for z in averages]
        averages = [z for z in averages if z.size]
        m *= 2
    if not found:
        return np.zeros(ms.size, dtype=np.int64)
    known_m = np.log(np.array([f[0] for f in found], dtype=np.float64))
    known_a = np.array([f[1] for f in found])
    nearest = np.abs(np.log(ms.astype(np.float64))[:, None] - known_m[None, :]).argmin(axis=1)
    return known_a[nearest].astype(np.int64)


# --- noise terms -----------------------------------------------------------------------------------
@dataclass(frozen=True)
class NoiseTerm:
    """One term read off the Allan deviation, in the recording's unit (volts)."""

    key: str  # vrw, bias_instability, acceleration_random_walk, quantisation
    name: str
    value: float  # NaN when the curve shows no region of that slope
    unit: str
    slope: float
    read_at_tau_s: float  # where the line is read (1 s, 3 s) or the minimum's τ
    tau_range_s: tuple[float, float]  # the points used
    points: int
    upper_bound: bool = False  # bias instability: the curve still falls at the longest τ

    def to_json(self, units: Units | None = None) -> dict[str, Any]:
        out = {
            "key": self.key,
            "name": self.name,
            "value": num(self.value),
            "unit": self.unit,
            "slope": self.slope,
            "read_at_tau_s": num(self.read_at_tau_s),
            "tau_range_s": [num(t) for t in self.tau_range_s],
            "points": self.points,
            "upper_bound": self.upper_bound,
        }
        if units is not None:
            out["in_units"] = {
                self.unit.replace("V", u, 1): num(self.value * f) for u, f in units.factors().items()
            }
        return out

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> NoiseTerm:
        return cls(
            data["key"],
            data["name"],
            unnum(data["value"]),
            data["unit"],
            float(data["slope"]),
            unnum(data["read_at_tau_s"]),
            (unnum(data["tau_range_s"][0]), unnum(data["tau_range_s"][1])),
            int(data["points"]),
            bool(data["upper_bound"]),
        )


LINE_REACH = 4.0  # a term's line is drawn this factor beyond the points it was read from


def term_line(term: NoiseTerm, tau: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    """σ(τ) of the term's line over the τ it was read from (widened by LINE_REACH, within *tau*),
    for drawing over the curve (the window's noise tab and the lab report); None if not found."""
    tau = np.asarray(tau, float)
    if not math.isfinite(term.value) or tau.size == 0:
        return None
    lo, hi = term.tau_range_s
    if term.key == "bias_instability":
        lo, hi = term.read_at_tau_s, term.read_at_tau_s
    lo = max(float(tau.min()), lo / LINE_REACH)
    hi = min(float(tau.max()), hi * LINE_REACH)
    t = np.geomspace(lo, hi, 32) if hi > lo else np.array([lo])
    if term.key == "quantisation":
        s = math.sqrt(3) * term.value / t
    elif term.key == "vrw":
        s = term.value / np.sqrt(t)
    elif term.key == "acceleration_random_walk":
        s = term.value * np.sqrt(t / 3)
    else:
        s = np.full_like(t, BI_FACTOR * term.value)
    return t, s


def local_slopes(tau: np.ndarray, adev: np.ndarray) -> np.ndarray:
    """d log σ / d log τ at each point, fitted over the points within a factor 2 either side."""
    lt, ls = np.log(tau), np.log(adev)
    out = np.full(tau.size, np.nan)
    for i in range(tau.size):
        near = np.abs(lt - lt[i]) <= math.log(2) + 1e-9
        if near.sum() >= 2 and np.all(np.isfinite(ls[near])):
            out[i] = np.polyfit(lt[near], ls[near], 1)[0]
    return out


_TERMS = (
    # key, name, slope, unit, value from σ(τ), where it is read
    ("quantisation", "quantisation noise", -1.0, "V·s", lambda s, t: s * t / math.sqrt(3), None),
    ("vrw", "velocity random walk", -0.5, "V·√s", lambda s, t: s * np.sqrt(t), 1.0),
    (
        "acceleration_random_walk",
        "acceleration random walk",
        0.5,
        "V/√s",
        lambda s, t: s * np.sqrt(3 / t),
        3.0,
    ),
)
SLOPE_TOLERANCE = 0.15
MIN_TERM_EDF = 10.0


def noise_terms(tau: np.ndarray, adev: np.ndarray, edf: np.ndarray) -> tuple[NoiseTerm, ...]:
    """The IEEE 952 terms: each line of slope −1, −1/2, +1/2 fitted (EDF-weighted, in log σ)
    through the points whose local slope is within ±0.15 of it; bias instability from the flat
    minimum. A term whose slope the curve never shows is NaN, and so is the τ it is read at."""
    good = np.isfinite(adev) & (adev > 0) & np.isfinite(edf) & (edf >= MIN_TERM_EDF)
    slopes = local_slopes(tau, adev)
    terms = []
    for key, name, slope, unit, value, read_at in _TERMS:
        pick = good & (np.abs(slopes - slope) <= SLOPE_TOLERANCE)
        if pick.any():
            logs = np.log(value(adev[pick], tau[pick]))
            v = float(np.exp(np.average(logs, weights=edf[pick])))
            span = (float(tau[pick].min()), float(tau[pick].max()))
        else:  # not found: no value, and no τ it was read at
            v, span, read_at = math.nan, (math.nan, math.nan), None
        terms.append(NoiseTerm(key, name, v, unit, slope, read_at or math.nan, span, int(pick.sum())))
    usable = np.isfinite(adev) & (adev > 0)
    if usable.any():
        i = int(np.flatnonzero(usable)[np.argmin(adev[usable])])
        last = i == int(np.flatnonzero(usable)[-1])
        bi = NoiseTerm(
            "bias_instability",
            "bias instability",
            float(adev[i] / BI_FACTOR),
            "V",
            0.0,
            float(tau[i]),
            (float(tau[i]), float(tau[i])),
            1,
            upper_bound=last,
        )
    else:
        bi = NoiseTerm(
            "bias_instability", "bias instability", math.nan, "V", 0.0, math.nan, (math.nan,) * 2, 0
        )
    terms.insert(2, bi)
    return tuple(terms)


# --- the result ------------------------------------------------------------------------------------
@dataclass(frozen=True)
class AllanDeviation:
    sample_rate_hz: float
    taus: str  # "octave", "dense" or "custom"
    m: np.ndarray
    adev_v: np.ndarray
    n_terms: np.ndarray  # overlapping differences summed
    edf: np.ndarray
    alpha: np.ndarray  # noise type used for the EDF (S_y ∝ f^α)
    adev_low_v: np.ndarray
    adev_high_v: np.ndarray
    confidence: float
    n_samples_used: int
    n_runs_used: int
    terms: tuple[NoiseTerm, ...]
    units: Units | None = None

    @property
    def tau_s(self) -> np.ndarray:
        return self.m / self.sample_rate_hz

    def term(self, key: str) -> NoiseTerm:
        return next(t for t in self.terms if t.key == key)

    def to_json(self) -> dict[str, Any]:
        bi = self.term("bias_instability")
        return {
            "taus": self.taus,
            "confidence": self.confidence,
            "tau_s": nums(self.tau_s),
            "m": ints(self.m),
            "adev": nums(self.adev_v),
            "adev_low": nums(self.adev_low_v),
            "adev_high": nums(self.adev_high_v),
            "edf": nums(self.edf),
            "noise_alpha": ints(self.alpha),
            "n_terms": ints(self.n_terms),
            "allan_samples_used": self.n_samples_used,
            "allan_runs_used": self.n_runs_used,
            "vrw": num(self.term("vrw").value),
            "bias_instability": num(bi.value),
            "bias_instability_tau_s": num(bi.read_at_tau_s),
            "bias_instability_upper_bound": bi.upper_bound,
            "acceleration_random_walk": num(self.term("acceleration_random_walk").value),
            "quantisation": num(self.term("quantisation").value),
            "noise_terms": [t.to_json(self.units) for t in self.terms],
            "allan_units": self.units.to_json() if self.units else None,
        }

    @classmethod
    def from_json(cls, data: dict[str, Any], sample_rate_hz: float) -> AllanDeviation:
        return cls(
            sample_rate_hz,
            data["taus"],
            array(data["m"], np.int64),
            array(data["adev"]),
            array(data["n_terms"], np.int64),
            array(data["edf"]),
            array(data["noise_alpha"], np.int64),
            array(data["adev_low"]),
            array(data["adev_high"]),
            float(data["confidence"]),
            int(data["allan_samples_used"]),
            int(data["allan_runs_used"]),
            tuple(NoiseTerm.from_json(t) for t in data["noise_terms"]),
            Units.from_json(data["allan_units"]) if data.get("allan_units") else None,
        )


def allan_deviation(
    runs: Sequence[np.ndarray],
    sample_rate_hz: float,
    taus: str | Sequence[int] = "octave",
    confidence: float = DEFAULT_CONFIDENCE,
    per_decade: int = 10,
    max_m: int | None = None,
    alpha: int | None = None,
    units: Units | None = None,
) -> AllanDeviation:
    """Overlapping Allan deviation of gap-free *runs* at octave, dense or given factors m.

    *alpha* forces one noise type for the EDF instead of identifying it at each τ.
    """
    if not 0 < confidence < 1:
        raise NoiseError(
            QT_TRANSLATE_NOOP("Noise", "the confidence must be between 0 and 1, got {confidence}"),
            confidence=confidence,
        )
    check_samples(runs, 3)
    longest = max(r.size for r in runs)
    runs = [np.asarray(r, dtype=np.float64) for r in runs if r.size >= 2]
    if isinstance(taus, str):
        if taus == "octave":
            ms = octave_factors(longest, max_m)
        elif taus == "dense":
            ms = dense_factors(longest, per_decade, max_m)
        else:
            raise ValueError(f"taus must be 'octave', 'dense' or a list of factors, got {taus!r}")
        kind = taus
    else:
        ms = np.unique(np.asarray(taus, dtype=np.int64))
        kind = "custom"
    ms = ms[(ms >= 1) & (2 * ms <= longest)]
    if ms.size == 0:
        raise NoiseError(
            QT_TRANSLATE_NOOP(
                "Noise", "too few samples for an Allan deviation: the longest gap-free run has {n}"
            ),
            n=longest,
        )
    octave = bool(np.all(ms & (ms - 1) == 0))
    sums, counts = allan_sums(runs, ms, octave)
    with np.errstate(invalid="ignore", divide="ignore"):
        adev = np.sqrt(sums / (2.0 * ms.astype(np.float64) ** 2 * counts))
    exponents = np.full(ms.size, alpha, dtype=np.int64) if alpha is not None else noise_exponents(runs, ms)
    edf = np.zeros(ms.size)
    for j, (m, a) in enumerate(zip(ms.tolist(), exponents.tolist(), strict=True)):
        edf[j] = sum(edf_sp1065(int(a), r.size + 1, m) for r in runs if r.size >= 2 * m)
    low, high = confidence_bounds(adev, edf, confidence)
    tau = ms / sample_rate_hz
    return AllanDeviation(
        sample_rate_hz=sample_rate_hz,
        taus=kind,
        m=ms,
        adev_v=adev,
        n_terms=counts,
        edf=edf,
        alpha=exponents,
        adev_low_v=low,
        adev_high_v=high,
        confidence=confidence,
        n_samples_used=sum(r.size for r in runs if r.size >= 2 * ms[0]),
        n_runs_used=sum(1 for r in runs if r.size >= 2 * ms[0]),
        terms=noise_terms(tau, adev, edf),
        units=units,
    )
