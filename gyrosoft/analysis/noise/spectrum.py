"""One-sided power spectral density (task 10): Welch's estimate and the periodogram.

Convention, the same everywhere in Gyrosoft: S(f) is one-sided, in V²/Hz, on 0 … fs/2, so that
∫₀^{fs/2} S df is the variance; the amplitude spectral density is √S in V/√Hz. The two-sided
density is S/2 on −fs/2 … fs/2 (for white noise the Allan deviation at τ = 1 s equals √(S/2)).

The mean of all samples is removed once (frames are not detrended one by one, which would
remove real low-frequency power). Welch frames never straddle a gap: each gap-free segment is
cut into its own frames and all frames are averaged; segments shorter than one frame are left
out (``n_samples_used`` says how much was used). The periodogram pools the gap-free segments:
each is transformed on a common grid (zero-padded to the longest) and their |X|² summed, so its
area is exactly the variance of the samples used (Parseval), and its inverse transform is the
biased autocorrelation.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.fft as sfft
from scipy.signal import get_window

from gyrosoft.analysis.noise.jsonable import array, num, nums, unnum
from gyrosoft.analysis.noise.problems import NoiseError
from gyrosoft.analysis.noise.stats import check_samples, mean_of
from gyrosoft.i18n import QT_TRANSLATE_NOOP

CONVENTION = "one-sided: the integral over 0…fs/2 equals the variance; PSD in V²/Hz, ASD in V/√Hz"
MIN_SEGMENT, MAX_DEFAULT_SEGMENT = 16, 8192
FRAMES_PER_BATCH_SAMPLES = 1 << 18  # a batch of frames stays in cache


@dataclass(frozen=True)
class Spectrum:
    method: str  # "welch" or "periodogram"
    sample_rate_hz: float
    frequency_hz: np.ndarray
    psd_v2_per_hz: np.ndarray
    segment_samples: int  # Welch: frame length; periodogram: transform length
    window: str
    overlap: float
    frames: int
    dof: float  # equivalent degrees of freedom of each estimate (χ²_ν/ν)
    info_per_bin: float  # Fisher information weight of one bin in the Whittle likelihood
    n_samples_used: int
    n_segments_used: int
    variance_v2: float  # of the samples used, about the mean removed (divided by N)

    @property
    def resolution_hz(self) -> float:
        return float(self.frequency_hz[1] - self.frequency_hz[0]) if self.frequency_hz.size > 1 else 0.0

    @property
    def asd_v_per_sqrt_hz(self) -> np.ndarray:
        return np.sqrt(self.psd_v2_per_hz)

    @property
    def area_v2(self) -> float:
        """∫ S df over 0 … fs/2: the sum of the bins times their spacing (DC and Nyquist are not
        doubled in a one-sided density, so they need no half-width)."""
        return float(np.sum(self.psd_v2_per_hz) * self.resolution_hz)

    @property
    def parseval_ratio(self) -> float:
        """Area over variance: exactly 1 for the periodogram, 1 ± a few % for Welch."""
        return self.area_v2 / self.variance_v2

    def to_json(self, curves: bool = True) -> dict[str, Any]:
        out: dict[str, Any] = {
            "method": self.method,
            "convention": CONVENTION,
            "segment_samples": self.segment_samples,
            "window": self.window,
            "overlap": self.overlap,
            "frames": self.frames,
            "dof": num(self.dof),
            "resolution_Hz": num(self.resolution_hz),
            "samples_used": self.n_samples_used,
            "segments_used": self.n_segments_used,
            "variance_V2": num(self.variance_v2),
            "area_V2": num(self.area_v2),
            "parseval_ratio": num(self.parseval_ratio),
            "info_per_bin": num(self.info_per_bin),
        }
        if curves:
            out["frequency_Hz"] = nums(self.frequency_hz)
            out["psd_V2_per_Hz"] = nums(self.psd_v2_per_hz)
        return out

    @classmethod
    def from_json(cls, data: dict[str, Any], sample_rate_hz: float) -> Spectrum:
        return cls(
            data["method"],
            sample_rate_hz,
            array(data.get("frequency_Hz", [])),
            array(data.get("psd_V2_per_Hz", [])),
            int(data["segment_samples"]),
            data["window"],
            float(data["overlap"]),
            int(data["frames"]),
            unnum(data["dof"]),
            unnum(data["info_per_bin"]),
            int(data["samples_used"]),
            int(data["segments_used"]),
            unnum(data["variance_V2"]),
        )


def default_segment(segments: Sequence[np.ndarray]) -> int:
    """A power of two near 8·√N (about √N/8 frames), at most 8192 and the longest segment."""
    n = sum(s.size for s in segments)
    longest = max(s.size for s in segments)
    target = 2 ** round(np.log2(max(8 * np.sqrt(n), MIN_SEGMENT)))
    fit = 2 ** int(np.floor(np.log2(max(longest, 1))))
    return int(max(min(target, MAX_DEFAULT_SEGMENT, fit), min(MIN_SEGMENT, fit)))


def window_values(window: str, length: int) -> np.ndarray:
    try:
        return np.asarray(get_window(window, length, fftbins=True), dtype=np.float64)
    except (ValueError, TypeError):
        raise NoiseError(QT_TRANSLATE_NOOP("Noise", "unknown window {window!r}"), window=window) from None


def welch_dof(w: np.ndarray, hop: int, frames_per_segment: Sequence[int]) -> float:
    """Welch's (1967) equivalent degrees of freedom of the averaged estimate: 2 per frame,
    reduced by the correlation of overlapping frames."""
    u = float(np.sum(w * w))
    c = [float(np.sum(w[: w.size - j * hop] * w[j * hop :])) / u for j in range(1, -(-w.size // hop))]
    dof = 0.0
    for k in frames_per_segment:
        if k <= 0:
            continue
        corr = sum(cj * cj * (1 - j / k) for j, cj in enumerate(c, start=1) if j < k)
        dof += 2 * k / (1 + 2 * corr)
    return dof


def bin_correlation(w: np.ndarray) -> float:
    """1 + 2Σ_j |ρ_j|²: how much the window's leakage correlates neighbouring bins (1 for a
    rectangle, 1.94 for Hann); the Whittle information of one bin is divided by it."""
    w2 = w * w
    rho = np.abs(np.fft.rfft(w2)) / np.sum(w2)
    return float(1 + 2 * np.sum(rho[1:] ** 2))


def welch(
    segments: Sequence[np.ndarray],
    sample_rate_hz: float,
    segment: int | None = None,
    window: str = "hann",
    overlap: float = 0.5,
    mean: float | None = None,
    cancel: Callable[[], bool] | None = None,
) -> Spectrum:
    """Welch's averaged, windowed periodogram over the frames of every gap-free segment."""
    check_samples(segments, 2)
    length = default_segment(segments) if segment is None else int(segment)
    if length < 2:
        raise NoiseError(QT_TRANSLATE_NOOP("Noise", "the Welch segment must be at least 2 samples"))
    if not 0.0 <= overlap < 1.0:
        raise NoiseError(
            QT_TRANSLATE_NOOP("Noise", "the overlap must be from 0 up to (not including) 1, got {overlap}"),
            overlap=overlap,
        )
    usable = [s for s in segments if s.size >= length]
    if not usable:
        raise NoiseError(
            QT_TRANSLATE_NOOP(
                "Noise",
                "no gap-free stretch is as long as one Welch segment ({length} samples; the longest "
                "has {longest})",
            ),
            length=length,
            longest=max(s.size for s in segments),
        )
    mean = mean_of(segments) if mean is None else mean
    w = window_values(window, length)
    u = float(np.sum(w * w))
    hop = max(1, round(length * (1 - overlap)))
    acc = np.zeros(length // 2 + 1)
    frames_per_segment = []
    ss, used = 0.0, 0
    per_batch = max(1, FRAMES_PER_BATCH_SAMPLES // length)
    buf = np.empty((per_batch, length))
    for s in usable:
        if cancel is not None and cancel():
            break
        x = s - mean
        ss += float(np.dot(x, x))
        used += x.size
        starts = np.arange(0, x.size - length + 1, hop)
        frames_per_segment.append(starts.size)
        view = np.lib.stride_tricks.sliding_window_view(x, length)
        for b in range(0, starts.size, per_batch):
            rows = starts[b : b + per_batch]
            batch = buf[: rows.size]
            np.multiply(view[rows], w, out=batch)
            spec = sfft.rfft(batch, axis=1)
            acc += np.einsum("ij,ij->j", spec.real, spec.real) + np.einsum("ij,ij->j", spec.imag, spec.imag)
    frames = sum(frames_per_segment)
    psd = acc / (frames * sample_rate_hz * u)
    psd[1 : (length + 1) // 2] *= 2  # one-sided: DC and (even length) Nyquist are not doubled
    dof = welch_dof(w, hop, frames_per_segment)
    return Spectrum(
        method="welch",
        sample_rate_hz=sample_rate_hz,
        frequency_hz=np.arange(length // 2 + 1) * (sample_rate_hz / length),
        psd_v2_per_hz=psd,
        segment_samples=length,
        window=window,
        overlap=float(overlap),
        frames=frames,
        dof=dof,
        info_per_bin=dof / 2 / bin_correlation(w),
        n_samples_used=used,
        n_segments_used=len(frames_per_segment),
        variance_v2=ss / used,
    )


def periodogram(segments: Sequence[np.ndarray], sample_rate_hz: float, mean: float | None = None) -> Spectrum:
    """The plain (rectangular-window) periodogram, pooled over gap-free segments."""
    n = check_samples(segments, 2)
    mean = mean_of(segments) if mean is None else mean
    longest = max(s.size for s in segments)
    nfft = sfft.next_fast_len(longest, real=True)
    acc = np.zeros(nfft // 2 + 1)
    ss = 0.0
    for s in segments:
        if s.size == 0:
            continue
        x = s - mean
        ss += float(np.dot(x, x))
        spec = sfft.rfft(x, n=nfft)
        acc += spec.real**2 + spec.imag**2
    psd = acc / (n * sample_rate_hz)
    psd[1 : (nfft + 1) // 2] *= 2
    used = [s for s in segments if s.size]
    return Spectrum(
        method="periodogram",
        sample_rate_hz=sample_rate_hz,
        frequency_hz=np.arange(nfft // 2 + 1) * (sample_rate_hz / nfft),
        psd_v2_per_hz=psd,
        segment_samples=nfft,
        window="boxcar",
        overlap=0.0,
        frames=len(used),
        dof=2.0 * len(used),
        info_per_bin=1.0,
        n_samples_used=n,
        n_segments_used=len(used),
        variance_v2=ss / n,
    )
