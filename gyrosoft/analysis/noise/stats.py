"""Mean, spread and distribution of a signal at one position (manual tasks 6–8).

The "error" is the signal minus its mean. ``std_v`` divides by N − 1 (the sample standard
deviation); ``rms_instability_v`` is the RMS of the error, dividing by N (the manual's
"среднеквадратическая ошибка нестабильности"). Both say how much the reading scatters; for the
few hundred samples of task 5 they differ by a fraction of a percent.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy import stats as sstats

from gyrosoft.analysis.noise.jsonable import array, ints, num, nums, unnum
from gyrosoft.analysis.noise.problems import NoiseError
from gyrosoft.bench import KYIV_HEIGHT_M, KYIV_LATITUDE_DEG, normal_gravity
from gyrosoft.i18n import QT_TRANSLATE_NOOP

KYIV_GRAVITY_M_S2 = normal_gravity(KYIV_LATITUDE_DEG, KYIV_HEIGHT_M)
MIN_NORMALITY_SAMPLES = 20  # D'Agostino's kurtosis test is not valid below this
MAX_BINS = 200


@dataclass(frozen=True)
class Units:
    """How volts become acceleration: a scale factor (from a calibration) and local gravity."""

    scale_v_per_g: float
    local_g_m_s2: float = KYIV_GRAVITY_M_S2

    def __post_init__(self) -> None:
        if not (np.isfinite(self.scale_v_per_g) and self.scale_v_per_g != 0):
            raise ValueError(f"scale factor must be finite and non-zero, got {self.scale_v_per_g}")
        if not (np.isfinite(self.local_g_m_s2) and self.local_g_m_s2 > 0):
            raise ValueError(f"local gravity must be positive, got {self.local_g_m_s2}")

    def factors(self) -> dict[str, float]:
        """Multiply volts by these to get each unit (no bias removed: a voltage divided by K1)."""
        per_g = 1.0 / self.scale_v_per_g
        return {"g": per_g, "mg": 1000.0 * per_g, "m/s2": self.local_g_m_s2 * per_g}

    def to_json(self) -> dict[str, float]:
        return {"scale_v_per_g": self.scale_v_per_g, "local_g_m_s2": self.local_g_m_s2}

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> Units:
        return cls(float(data["scale_v_per_g"]), float(data["local_g_m_s2"]))


@dataclass(frozen=True)
class Histogram:
    """Counts of the error (signal − mean) and the normal density fitted to it (mean 0, std)."""

    edges_v: np.ndarray
    counts: np.ndarray
    density_per_v: np.ndarray
    normal_density_per_v: np.ndarray

    def to_json(self) -> dict[str, Any]:
        return {
            "edges_v": nums(self.edges_v),
            "counts": ints(self.counts),
            "density_per_v": nums(self.density_per_v),
            "normal_density_per_v": nums(self.normal_density_per_v),
        }

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> Histogram:
        return cls(
            array(data["edges_v"]),
            array(data["counts"], np.int64),
            array(data["density_per_v"]),
            array(data["normal_density_per_v"]),
        )


@dataclass(frozen=True)
class NormalityTest:
    """D'Agostino–Pearson K² test of the error. It assumes independent samples: correlated
    noise, and the steps of a 12-bit ADC on a long record, make it reject more readily."""

    test: str
    statistic: float
    p_value: float
    skewness: float
    excess_kurtosis: float
    level: float = 0.05

    @property
    def normal(self) -> bool:
        """Whether normality is not rejected at ``level``."""
        return self.p_value >= self.level

    def to_json(self) -> dict[str, Any]:
        return {
            "test": self.test,
            "statistic": num(self.statistic),
            "p_value": num(self.p_value),
            "skewness": num(self.skewness),
            "excess_kurtosis": num(self.excess_kurtosis),
            "level": self.level,
            "normal": self.normal,
        }

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> NormalityTest:
        return cls(
            data["test"],
            unnum(data["statistic"]),
            unnum(data["p_value"]),
            unnum(data["skewness"]),
            unnum(data["excess_kurtosis"]),
            float(data["level"]),
        )


@dataclass(frozen=True)
class Statistics:
    n_samples: int
    mean_v: float
    std_v: float
    rms_instability_v: float
    min_v: float
    max_v: float
    histogram: Histogram
    normality: NormalityTest | None
    units: Units | None = None

    def values_v(self) -> dict[str, float]:
        return {
            "mean": self.mean_v,
            "std": self.std_v,
            "rms_instability": self.rms_instability_v,
            "min": self.min_v,
            "max": self.max_v,
        }

    def in_units(self) -> dict[str, dict[str, float]]:
        """The same figures in g, mg and m/s² (empty without a scale factor)."""
        if self.units is None:
            return {}
        values = self.values_v()
        return {unit: {k: v * f for k, v in values.items()} for unit, f in self.units.factors().items()}

    def to_json(self, curves: bool = True) -> dict[str, Any]:
        out: dict[str, Any] = {"samples": self.n_samples, **{k: num(v) for k, v in self.values_v().items()}}
        out["normality"] = self.normality.to_json() if self.normality else None
        out["units"] = self.units.to_json() if self.units else None
        out["in_units"] = {u: {k: num(v) for k, v in d.items()} for u, d in self.in_units().items()}
        if curves:
            out["histogram"] = self.histogram.to_json()
        return out

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> Statistics:
        empty = Histogram(np.zeros(0), np.zeros(0, np.int64), np.zeros(0), np.zeros(0))
        return cls(
            int(data["samples"]),
            unnum(data["mean"]),
            unnum(data["std"]),
            unnum(data["rms_instability"]),
            unnum(data["min"]),
            unnum(data["max"]),
            Histogram.from_json(data["histogram"]) if "histogram" in data else empty,
            NormalityTest.from_json(data["normality"]) if data.get("normality") else None,
            Units.from_json(data["units"]) if data.get("units") else None,
        )


def check_samples(segments: Sequence[np.ndarray], minimum: int) -> int:
    """The total number of samples, refusing too few, non-finite or constant data."""
    n = sum(int(s.size) for s in segments)
    if n < minimum:
        raise NoiseError(
            QT_TRANSLATE_NOOP("Noise", "too few samples: {n} (at least {minimum} are needed)"),
            n=n,
            minimum=minimum,
        )
    if not all(np.isfinite(s).all() for s in segments):
        raise NoiseError(QT_TRANSLATE_NOOP("Noise", "the signal holds values that are not finite numbers"))
    lo = min(float(s.min()) for s in segments if s.size)
    hi = max(float(s.max()) for s in segments if s.size)
    if hi == lo:
        raise NoiseError(
            QT_TRANSLATE_NOOP("Noise", "the signal is constant ({value} V): it has no random component"),
            value=lo,
        )
    return n


def mean_of(segments: Sequence[np.ndarray]) -> float:
    n = sum(s.size for s in segments)
    return float(sum(float(np.sum(s, dtype=np.float64)) for s in segments) / n)


def code_edges(error: np.ndarray, step_v: float) -> np.ndarray:
    """Bin edges for a quantised signal: each bin is a whole number of code steps wide and the
    codes sit at bin centres, so every bin holds as many codes as the next (bins finer than a
    code, or straddling codes, make a normal error look like a comb)."""
    lo, hi = float(error.min()), float(error.max())
    levels = round((hi - lo) / step_v) + 1
    per_bin = -(-levels // MAX_BINS)
    n_bins = -(-levels // per_bin)
    return lo - step_v / 2 + per_bin * step_v * np.arange(n_bins + 1)


def statistics(
    segments: Sequence[np.ndarray],
    bins: int | None = None,
    units: Units | None = None,
    step_v: float | None = None,
) -> Statistics:
    """Statistics of all samples of *segments* (gaps do not matter here). *step_v*, the
    quantisation step of the samples (one ADC code), aligns the histogram's bins with the codes
    unless *bins* is given."""
    n = check_samples(segments, 2)
    mean = mean_of(segments)
    ss = sum(float(np.sum((s - mean) ** 2)) for s in segments)
    error = np.concatenate([s - mean for s in segments])
    std = float(np.sqrt(ss / (n - 1)))
    if step_v and not bins:
        edges = code_edges(error, step_v)
    else:
        edges = np.histogram_bin_edges(error, bins=bins if bins else "auto")
    if edges.size - 1 > MAX_BINS and not bins and not step_v:
        edges = np.linspace(edges[0], edges[-1], MAX_BINS + 1)
    counts, edges = np.histogram(error, bins=edges)
    density = counts / (n * np.diff(edges))
    centres = 0.5 * (edges[:-1] + edges[1:])
    normal_density = sstats.norm.pdf(centres, 0.0, std)
    normality = None
    if n >= MIN_NORMALITY_SAMPLES:
        k2, p = sstats.normaltest(error)
        normality = NormalityTest(
            "D'Agostino-Pearson K2",
            float(k2),
            float(p),
            float(sstats.skew(error)),
            float(sstats.kurtosis(error)),
        )
    return Statistics(
        n_samples=n,
        mean_v=mean,
        std_v=std,
        rms_instability_v=float(np.sqrt(ss / n)),
        min_v=float(min(s.min() for s in segments if s.size)),
        max_v=float(max(s.max() for s in segments if s.size)),
        histogram=Histogram(edges, counts.astype(np.int64), density, normal_density),
        normality=normality,
        units=units,
    )
