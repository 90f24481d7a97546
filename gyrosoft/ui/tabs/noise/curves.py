"""The model curves drawn over the estimates, from a result's fits (numpy only, no Qt).

Over the Welch estimate the model's *expected* Welch estimate is drawn (leakage and aliasing
in it, so a harmonic's line shows as the window's kernel, as in the data); over the ACF the
model's sampled ACF from its fit to the ACF. DC and the Nyquist bin are left out of spectra: a
one-sided density's end bins mean something else, and DC has no place on a log axis.
"""

from __future__ import annotations

import math

import numpy as np

from gyrosoft.analysis.noise import fitting
from gyrosoft.analysis.noise.correlation import Autocorrelation
from gyrosoft.analysis.noise.fitting import Fit
from gyrosoft.analysis.noise.spectrum import Spectrum
from gyrosoft.studies.noise import NoiseResult

MAX_DRAWN = 8192  # bins drawn as they are (a default Welch frame has at most 4097)


def inner_bins(spectrum: Spectrum) -> slice:
    return slice(1, max(1, spectrum.frequency_hz.size - 1))


def floor_of(fit: Fit) -> float:
    return fit.floor_a if math.isfinite(fit.floor_a) else 0.0


def psd_fit(result: NoiseResult, name: str) -> Fit | None:
    if result.fits is None:
        return None
    fit = next((f for f in result.fits.psd_fits if f.model == name), None)
    return fit if fit is not None and fit.ok else None


def acf_fit(result: NoiseResult, name: str) -> Fit | None:
    if result.fits is None:
        return None
    fit = next((f for f in result.fits.acf_fits if f.model == name), None)
    return fit if fit is not None and fit.ok else None


def thinned(f: np.ndarray, y: np.ndarray, max_points: int = MAX_DRAWN) -> tuple[np.ndarray, np.ndarray]:
    """A dense spectrum for a log frequency axis: above *max_points* bins, the bins are grouped
    evenly in log f and each group drawn as its minimum and maximum (the look of every bin, at a
    few thousand points: a periodogram of a long record has hundreds of thousands)."""
    if f.size <= max_points:
        return f, y
    groups = max_points // 2
    starts = np.unique(np.searchsorted(f, np.geomspace(f[0], f[-1], groups, endpoint=False)))
    ends = np.append(starts[1:], f.size)
    centre = np.sqrt(f[starts] * f[ends - 1])
    lo, hi = np.minimum.reduceat(y, starts), np.maximum.reduceat(y, starts)
    return np.repeat(centre, 2), np.column_stack([lo, hi]).ravel()


def spectrum_curve(spectrum: Spectrum, asd: bool) -> tuple[np.ndarray, np.ndarray]:
    k = inner_bins(spectrum)
    y = spectrum.psd_v2_per_hz[k]
    return thinned(spectrum.frequency_hz[k], np.sqrt(y) if asd else y)


def model_spectrum(result: NoiseResult, name: str, asd: bool, spectrum: Spectrum | None = None):
    """The expected Welch estimate of model *name* as fitted to the PSD (None without a fit)."""
    spectrum = spectrum or result.welch
    fit = psd_fit(result, name)
    if fit is None or spectrum is None:
        return None
    expected = fitting.expected_welch(spectrum, name, fit.params, floor_of(fit))
    k = inner_bins(spectrum)
    y = np.maximum(expected[k], 0.0)
    return thinned(spectrum.frequency_hz[k], np.sqrt(y) if asd else y)


def model_acf(result: NoiseResult, name: str, acf: Autocorrelation | None = None):
    """Model *name*'s ACF as fitted to the ACF, at the lags of *acf* (None without a fit)."""
    acf = acf or result.acf
    fit = acf_fit(result, name)
    if fit is None or acf is None:
        return None
    lags = np.arange(acf.biased_v2.size)
    return lags / acf.sample_rate_hz, fitting.sampled_acf(
        name, fit.params, floor_of(fit), lags, acf.sample_rate_hz
    )
