"""The manual's models fitted to the measured PSD and ACF (tasks 11–12), and the one to choose.

Every model except ``white`` is fitted together with a white-noise floor ``floor_a`` (one-sided
level 2·floor_a, V²/Hz): a measured signal always carries broadband noise (the ADC's
quantisation, the electronics), and without it no model but ``white`` could describe a real
spectrum. ``exp_cosine_sine`` has ``b`` fixed at 1: only σ²b and σ²c can be told apart by any
data, so σ² is then the variance; it is fitted within the region where it is a valid
correlation function (|c|·ω0 ≤ b·μ, method notes §6).

**To the PSD** (how the model is chosen). The Welch estimate P̂ at each bin is the model's
*expected* Welch estimate E (the sampled model ACF through the window's lag window: leakage and
aliasing included exactly, so a harmonic's line and a sampled Lorentzian are what the estimate
shows) times a χ²_ν/ν variable. The fit maximises that (Whittle) likelihood, each bin weighted
by ``Spectrum.info_per_bin`` (ν/2 over the window's bin correlation). Standard errors are from
its Fisher information; AIC = deviance + 2·(parameters), where a frequency the fit searches
(f0, B) counts 2·ln(bins) instead of 2 — it is found by looking at every bin, and plain AIC
would find a line in any white noise. The chosen model (``best``) has the fewest parameters
among those within 2 of the lowest AIC.

**To the ACF** (the manual's task 11). Least squares on the unbiased ACF at up to 1024 lags;
standard errors are the least-squares sandwich with Bartlett's covariance of ACF estimates
(from the fitted model); AIC = n·ln(RSS/n) + 2p over the lags, for comparing these fits only
(ACF residuals are strongly correlated, so it is no likelihood).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.fft as sfft
from scipy.optimize import least_squares

from gyrosoft.analysis.noise import models
from gyrosoft.analysis.noise.correlation import Autocorrelation
from gyrosoft.analysis.noise.jsonable import num, num_dict, unnum, unnum_dict
from gyrosoft.analysis.noise.problems import problem_from_json
from gyrosoft.analysis.noise.spectrum import Spectrum, window_values
from gyrosoft.i18n import QT_TRANSLATE_NOOP, Message

MAX_ACF_POINTS = 1024
MAX_BARTLETT_LAGS = 1 << 20
PARSIMONY_AIC = 2.0
SEARCHES = 2  # starts refined by least squares, of those tried

# Fitting order: simpler models first, so that their results seed the richer ones.
FIT_ORDER = ("white", "exponential", "harmonic", "exp_cosine", "exp_cosine_sine", "bandlimited_white")


@dataclass(frozen=True)
class Fit:
    model: str
    target: str  # "psd" or "acf"
    params: dict[str, float]
    stderr: dict[str, float]  # NaN where not available (a fixed parameter)
    floor_a: float  # NaN for the white model (it is the floor)
    floor_a_stderr: float
    aic: float
    residual_rms: float  # PSD: dB (10·log10 of estimate over model); ACF: V²
    n_points: int
    n_params: int
    fixed: tuple[str, ...] = ()
    problem: Message | None = None

    @property
    def ok(self) -> bool:
        return self.problem is None and math.isfinite(self.aic)

    def to_json(self) -> dict[str, Any]:
        return {
            "name": self.model,
            "fitted_to": self.target,
            "params": num_dict(self.params),
            "stderr": num_dict(self.stderr),
            "fixed": list(self.fixed),
            "floor_a": num(self.floor_a),
            "floor_a_stderr": num(self.floor_a_stderr),
            "aic": num(self.aic),
            "residual_rms": num(self.residual_rms),
            "residual_unit": "dB" if self.target == "psd" else "V2",
            "points": self.n_points,
            "n_params": self.n_params,
            "problem": self.problem.to_json() if self.problem else None,
        }

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> Fit:
        return cls(
            data["name"],
            data["fitted_to"],
            unnum_dict(data["params"]),
            unnum_dict(data["stderr"]),
            unnum(data["floor_a"]),
            unnum(data["floor_a_stderr"]),
            unnum(data["aic"]),
            unnum(data["residual_rms"]),
            int(data["points"]),
            int(data["n_params"]),
            tuple(data.get("fixed", ())),
            problem_from_json(data["problem"]) if data.get("problem") else None,
        )


@dataclass(frozen=True)
class ModelComparison:
    psd_fits: tuple[Fit, ...]
    acf_fits: tuple[Fit, ...]
    best: str | None

    def psd_fit(self, name: str) -> Fit:
        return next(f for f in self.psd_fits if f.model == name)

    def acf_fit(self, name: str) -> Fit:
        return next(f for f in self.acf_fits if f.model == name)

    def to_json(self) -> dict[str, Any]:
        acf = {f.model: f for f in self.acf_fits}
        rows = []
        for f in self.psd_fits:
            row = f.to_json()
            row["acf_fit"] = acf[f.model].to_json() if f.model in acf else None
            rows.append(row)
        return {"models": rows, "best": self.best, "best_rule": "psd"}

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> ModelComparison:
        psd = tuple(Fit.from_json(r) for r in data["models"])
        acf = tuple(Fit.from_json(r["acf_fit"]) for r in data["models"] if r.get("acf_fit"))
        return cls(psd, acf, data.get("best"))


# --- parametrisation -----------------------------------------------------------------------------
@dataclass(frozen=True)
class _Spec:
    """How a model's manual parameters map to the unconstrained-ish vector θ that is fitted.

    Amplitudes and rates are fitted as logarithms, frequencies as fractions of fs/2, the floor
    as a multiple of a data-derived level, and exp_cosine_sine's c as t·μ/ω0 with |t| ≤ 1.
    """

    name: str
    names: tuple[str, ...]
    lower: tuple[float, ...]
    upper: tuple[float, ...]
    searched: int  # frequency parameters found by searching the spectrum
    floor: bool

    def to_params(self, theta: np.ndarray, fs: float) -> dict[str, float]:
        nyq = fs / 2
        t = theta
        if self.name == "harmonic":
            return {"A": math.exp(t[0]), "f0": t[1] * nyq}
        if self.name == "exponential":
            return {"sigma": math.exp(t[0]), "mu": math.exp(t[1])}
        if self.name == "exp_cosine":
            return {"sigma": math.exp(t[0]), "mu": math.exp(t[1]), "f0": t[2] * nyq}
        if self.name == "exp_cosine_sine":
            mu, f0 = math.exp(t[1]), t[2] * nyq
            return {
                "sigma": math.exp(t[0]),
                "mu": mu,
                "f0": f0,
                "b": 1.0,
                "c": t[3] * mu / (2 * math.pi * f0),
            }
        if self.name == "white":
            return {"a": math.exp(t[0])}
        return {"a": math.exp(t[0]), "B": t[1] * nyq}

    def to_theta(self, p: Mapping[str, float], fs: float) -> list[float]:
        nyq = fs / 2
        if self.name == "harmonic":
            return [math.log(p["A"]), p["f0"] / nyq]
        if self.name == "exponential":
            return [math.log(p["sigma"]), math.log(p["mu"])]
        if self.name == "exp_cosine":
            return [math.log(p["sigma"]), math.log(p["mu"]), p["f0"] / nyq]
        if self.name == "exp_cosine_sine":
            t = p["c"] * 2 * math.pi * p["f0"] / (p["b"] * p["mu"])
            sigma = p["sigma"] * math.sqrt(p["b"])
            return [math.log(sigma), math.log(p["mu"]), p["f0"] / nyq, float(np.clip(t, -1, 1))]
        if self.name == "white":
            return [math.log(p["a"])]
        return [math.log(p["a"]), p["B"] / nyq]


_LOG = (-200.0, 200.0)
SPECS = {
    "harmonic": _Spec("harmonic", ("lnA", "f0/nyq"), (_LOG[0], 1e-9), (_LOG[1], 1.0), 1, True),
    "exponential": _Spec("exponential", ("ln_sigma", "ln_mu"), (_LOG[0],) * 2, (_LOG[1],) * 2, 0, True),
    "exp_cosine": _Spec(
        "exp_cosine",
        ("ln_sigma", "ln_mu", "f0/nyq"),
        (_LOG[0], _LOG[0], 0.0),
        (_LOG[1], _LOG[1], 1.0),
        1,
        True,
    ),
    "exp_cosine_sine": _Spec(
        "exp_cosine_sine",
        ("ln_sigma", "ln_mu", "f0/nyq", "t"),
        (_LOG[0], _LOG[0], 1e-6, -1.0),
        (_LOG[1], _LOG[1], 1.0, 1.0),
        1,
        True,
    ),
    "white": _Spec("white", ("ln_a",), (_LOG[0],), (_LOG[1],), 0, False),
    "bandlimited_white": _Spec(
        "bandlimited_white", ("ln_a", "B/nyq"), (_LOG[0], 1e-6), (_LOG[1], 1.0), 1, True
    ),
}


def sampled_acf(name: str, p: Mapping[str, float], floor_a: float, lags: np.ndarray, fs: float) -> np.ndarray:
    """The model's ACF at integer *lags* (samples), with its white floor at lag 0."""
    k = np.asarray(lags)
    out = models.acf(name, k / fs, p, fs)
    if floor_a > 0:
        out = out + np.where(k == 0, floor_a * fs, 0.0)
    return out


class WelchMap:
    """The expected Welch estimate of a process from its ACF at lags 0 … L−1 (Welch's frames of
    length L, window w): E_k = 2/(fs·Σw²)·Σ_m K(m)·u(m)·e^{−i2πkm/L}, u the window's
    autocorrelation."""

    def __init__(self, spectrum: Spectrum) -> None:
        self.fs = spectrum.sample_rate_hz
        self.length = spectrum.segment_samples
        w = window_values(spectrum.window, self.length)
        u = sfft.irfft(np.abs(sfft.rfft(w, 2 * self.length)) ** 2, 2 * self.length)[: self.length]
        self.u = u
        self.scale = 2.0 / (self.fs * float(np.sum(w * w)))
        self.lags = np.arange(self.length)

    def expected(self, k_values: np.ndarray) -> np.ndarray:
        """One-sided expected estimate on the bins 0 … L/2 (DC and Nyquist doubled too: only the
        bins between them are used)."""
        c = k_values * self.u
        h = c.copy()
        h[1:] += c[1:][::-1]
        return self.scale * sfft.rfft(h).real


def expected_welch(spectrum: Spectrum, name: str, p: Mapping[str, float], floor_a: float = 0.0) -> np.ndarray:
    """What the Welch estimate of *spectrum* would show on average for this model: the curve to
    draw over the estimate (the continuous S(f) is :func:`models.psd`)."""
    wm = WelchMap(spectrum)
    return wm.expected(sampled_acf(name, p, floor_a, wm.lags, wm.fs))


# --- data-derived starting values ------------------------------------------------------------------
@dataclass(frozen=True)
class _Hints:
    fs: float
    variance: float
    floor_a: float
    process_variance: float
    mu: float
    f_peak: float
    peak_power: float
    band_a: float
    band_b: float
    resolution: float


def _hints(spectrum: Spectrum | None, acf: Autocorrelation | None) -> _Hints:
    fs = (spectrum or acf).sample_rate_hz  # type: ignore[union-attr]
    if spectrum is not None:
        f, s = spectrum.frequency_hz, spectrum.psd_v2_per_hz
        nb = s.size
        floor_a = float(np.median(s[nb // 2 :])) / 2
        k = 1 + int(np.argmax(s[1:]))
        df = spectrum.resolution_hz
        around = slice(max(1, k - 2), k + 3)
        peak_power = max(float(np.sum(s[around] - 2 * floor_a)) * df, 1e-3 * spectrum.variance_v2)
        f_peak = float(f[k])
        band_a = float(np.median(s[1 : max(2, nb // 10)]))
        variance = spectrum.variance_v2
    else:
        floor_a = acf.variance_v2 / fs / 10
        f_peak, peak_power, df = fs / 10, acf.variance_v2 / 2, fs / max(acf.max_lag, 2)
        band_a, variance = 2 * acf.variance_v2 / fs, acf.variance_v2
    if acf is not None:
        variance = acf.variance_v2
    process_variance = max(variance - floor_a * fs, 0.05 * variance)
    mu = fs / 10
    if acf is not None and acf.max_lag >= 1:
        below = np.flatnonzero(acf.unbiased_v2[1:] < process_variance / math.e)
        mu = fs / (1 + below[0]) if below.size else fs / acf.max_lag
    band_b = float(np.clip(process_variance / max(band_a, 1e-300), df, fs / 2))
    return _Hints(fs, variance, floor_a, process_variance, mu, f_peak, peak_power, band_a, band_b, df)


def _starts(name: str, h: _Hints, seeds: Sequence[Fit]) -> list[tuple[dict[str, float], float]]:
    """Starting points (manual parameters, floor): from the data, then from fits already made."""
    sigma = math.sqrt(h.process_variance)
    nyq = h.fs / 2
    f_low = min(h.resolution / 2, nyq / 2)
    if name == "white":
        out = [({"a": h.variance / h.fs}, 0.0)]
    elif name == "harmonic":
        out = [({"A": math.sqrt(2 * h.peak_power), "f0": min(h.f_peak, 0.999 * nyq)}, h.floor_a)]
    elif name == "exponential":
        out = [({"sigma": sigma, "mu": h.mu}, h.floor_a), ({"sigma": sigma, "mu": h.mu}, 0.1 * h.floor_a)]
    elif name == "exp_cosine":
        out = [
            ({"sigma": sigma, "mu": h.mu, "f0": h.f_peak}, h.floor_a),
            ({"sigma": sigma, "mu": h.mu, "f0": f_low}, h.floor_a),
        ]
    elif name == "exp_cosine_sine":
        f0 = max(h.f_peak, f_low)
        out = [
            ({"sigma": sigma, "mu": h.mu, "f0": f0, "b": 1.0, "c": t * h.mu / (2 * math.pi * f0)}, h.floor_a)
            for t in (0.0, 0.5, -0.5)
        ]
    else:
        out = [({"a": h.band_a, "B": h.band_b}, 0.1 * h.floor_a)]
    for seed in seeds:
        if not seed.ok:
            continue
        p, floor = dict(seed.params), seed.floor_a if math.isfinite(seed.floor_a) else h.floor_a
        if seed.model == name:
            out.insert(0, (p, floor))
        elif name == "exp_cosine" and seed.model == "exponential":
            out.append(({**p, "f0": f_low}, floor))
        elif name == "exp_cosine" and seed.model == "harmonic":
            out.append(({"sigma": p["A"] / math.sqrt(2), "mu": h.resolution, "f0": p["f0"]}, floor))
        elif name == "exp_cosine_sine" and seed.model == "exp_cosine":
            out.append(({**p, "f0": max(p["f0"], f_low), "b": 1.0, "c": 0.0}, floor))
    return out


def _theta(spec: _Spec, p: Mapping[str, float], floor: float, floor_ref: float, fs: float) -> np.ndarray:
    theta = spec.to_theta(p, fs)
    if spec.floor:
        theta.append(max(floor, 0.0) / floor_ref)
    lo, hi = _bounds(spec)
    return np.clip(np.array(theta, dtype=np.float64), lo, hi)


def _bounds(spec: _Spec) -> tuple[np.ndarray, np.ndarray]:
    lo, hi = list(spec.lower), list(spec.upper)
    if spec.floor:
        lo.append(0.0)
        hi.append(np.inf)
    lo_a, hi_a = np.array(lo), np.array(hi)
    return lo_a, hi_a


def _split(spec: _Spec, theta: np.ndarray, floor_ref: float, fs: float) -> tuple[dict[str, float], float]:
    n = len(spec.names)
    floor = float(theta[n]) * floor_ref if spec.floor else 0.0
    return spec.to_params(theta[:n], fs), floor


def _param_cov(
    spec: _Spec, theta: np.ndarray, cov: np.ndarray, floor_ref: float, fs: float
) -> tuple[dict[str, float], float]:
    """Standard errors of the manual's parameters (and the floor) by the delta method."""

    def flat(t: np.ndarray) -> np.ndarray:
        p, floor = _split(spec, t, floor_ref, fs)
        return np.array([*p.values(), floor])

    base = flat(theta)
    grad = np.zeros((base.size, theta.size))
    for j in range(theta.size):
        step = 1e-6 * max(1.0, abs(theta[j]))
        t = theta.copy()
        t[j] += step
        grad[:, j] = (flat(t) - base) / step
    var = np.einsum("ij,jk,ik->i", grad, cov, grad)
    err = np.sqrt(np.where(var >= 0, var, np.nan))
    names = list(_split(spec, theta, floor_ref, fs)[0])
    stderr = dict(zip(names, err[: len(names)].tolist(), strict=True))
    if spec.name == "exp_cosine_sine":
        stderr["b"] = math.nan
    return stderr, float(err[-1]) if spec.floor else math.nan


def _failed(name: str, target: str, n_points: int, text: str, **params: Any) -> Fit:
    symbols = models.SYMBOLS[name]
    nan = {s: math.nan for s in symbols}
    return Fit(
        name,
        target,
        nan,
        dict(nan),
        math.nan,
        math.nan,
        math.inf,
        math.nan,
        n_points,
        0,
        (),
        Message("Noise", text, params),
    )


def _solve(residuals: Callable[[np.ndarray], np.ndarray], starts: list[np.ndarray], spec: _Spec):
    """Least squares from the most promising starts: every start is scored by one evaluation and
    the best :data:`SEARCHES` are refined."""
    lo, hi = _bounds(spec)
    scored = []
    for x0 in starts:
        if not np.all(np.isfinite(x0)):
            continue
        r = residuals(x0)
        cost = float(np.dot(r, r))
        if np.isfinite(cost):
            scored.append((cost, len(scored), x0))
    best = None
    for _, _, x0 in sorted(scored)[:SEARCHES]:
        try:
            res = least_squares(
                residuals, x0, bounds=(lo, hi), x_scale="jac", method="trf", ftol=1e-8, max_nfev=25 * x0.size
            )
        except (ValueError, np.linalg.LinAlgError):
            continue
        if np.isfinite(res.cost) and (best is None or res.cost < best.cost):
            best = res
    return best


def _inverse(matrix: np.ndarray) -> np.ndarray:
    try:
        return np.linalg.inv(matrix)
    except np.linalg.LinAlgError:
        return np.linalg.pinv(matrix)


# --- fitting to the PSD ----------------------------------------------------------------------------
def _bins(spectrum: Spectrum) -> slice:
    return slice(1, (spectrum.segment_samples + 1) // 2)  # DC and Nyquist left out


def fit_psd(
    spectrum: Spectrum, name: str, acf: Autocorrelation | None = None, seeds: Sequence[Fit] = ()
) -> Fit:
    """Fit *name* (with its floor) to a Welch estimate by the Whittle likelihood."""
    models.check_name(name)
    spec = SPECS[name]
    fs = spectrum.sample_rate_hz
    bins = _bins(spectrum)
    raw = spectrum.psd_v2_per_hz[bins]
    data = np.maximum(raw, 1e-300 + 1e-15 * float(np.max(raw, initial=0.0)))  # a bin of exactly 0 has no log
    n_theta = len(spec.names) + spec.floor
    if data.size < n_theta + 2:
        return _failed(
            name,
            "psd",
            data.size,
            QT_TRANSLATE_NOOP("Noise", "too few spectral bins ({bins}) to fit {params} parameters"),
            bins=data.size,
            params=n_theta,
        )
    hints = _hints(spectrum, acf)
    floor_ref = max(hints.floor_a, 1e-300)
    weight = spectrum.info_per_bin
    wm = WelchMap(spectrum)
    tiny = 1e-300

    def expected(theta: np.ndarray) -> np.ndarray:
        p, floor = _split(spec, theta, floor_ref, fs)
        e = wm.expected(sampled_acf(name, p, floor, wm.lags, fs))[bins]
        return np.maximum(e, tiny + 1e-15 * float(np.max(np.abs(e))))

    def residuals(theta: np.ndarray) -> np.ndarray:
        x = data / expected(theta)
        dev = 2 * (x - 1 - np.log(x))
        return np.sign(x - 1) * np.sqrt(weight * np.maximum(dev, 0.0))

    if name == "white":  # the Whittle estimate of a flat spectrum is its mean: no search needed
        res_x = np.array([math.log(float(np.mean(data)) / 2)])
        cost = 0.5 * float(np.sum(residuals(res_x) ** 2))
    else:
        starts = [_theta(spec, p, floor, floor_ref, fs) for p, floor in _starts(name, hints, seeds)]
        res = _solve(residuals, starts, spec)
        if res is None:
            return _failed(name, "psd", data.size, QT_TRANSLATE_NOOP("Noise", "the fit did not converge"))
        res_x, cost = res.x, float(res.cost)
    e = expected(res_x)
    # Fisher information ω·Σ (∂E/∂θ)(∂E/∂θ)ᵀ/E², from central differences of E.
    jac = np.zeros((e.size, res_x.size))
    lo, hi = _bounds(spec)
    for j in range(res_x.size):
        step = 1e-5 * max(1.0, abs(res_x[j]))
        up, down = res_x.copy(), res_x.copy()
        up[j] = min(hi[j], res_x[j] + step)
        down[j] = max(lo[j], res_x[j] - step)
        jac[:, j] = (expected(up) - expected(down)) / (up[j] - down[j]) / e
    cov = _inverse(weight * jac.T @ jac)
    p, floor = _split(spec, res_x, floor_ref, fs)
    stderr, floor_err = _param_cov(spec, res_x, cov, floor_ref, fs)
    n_free = n_theta
    penalty = 2 * (n_free - spec.searched) + 2 * math.log(data.size) * spec.searched
    return Fit(
        model=name,
        target="psd",
        params=p,
        stderr=stderr,
        floor_a=floor if spec.floor else math.nan,
        floor_a_stderr=floor_err,
        aic=2 * cost + penalty,
        residual_rms=float(np.sqrt(np.mean((10 * np.log10(data / e)) ** 2))),
        n_points=int(data.size),
        n_params=n_free,
        fixed=("b",) if name == "exp_cosine_sine" else (),
    )


# --- fitting to the ACF ----------------------------------------------------------------------------
def fit_lags(acf: Autocorrelation, max_lag: int | None = None) -> np.ndarray:
    """The lags (samples) an ACF fit uses: 0 … max_lag, thinned to at most 1024 points."""
    top = acf.max_lag if max_lag is None else min(max_lag, acf.max_lag)
    stride = max(1, -(-(top + 1) // MAX_ACF_POINTS))
    return np.arange(0, top + 1, stride)


def _poles(name: str, p: Mapping[str, float], fs: float) -> list[tuple[complex, complex]]:
    """The model ACF at integer lags as Σ_j α_j·z_j^|m| (exponential family only)."""
    z = complex(math.exp(-p["mu"] / fs), 0.0)
    if name == "exponential":
        return [(complex(p["sigma"] ** 2), z)]
    z = np.exp(complex(-p["mu"], 2 * math.pi * p["f0"]) / fs)
    b, c = (1.0, 0.0) if name == "exp_cosine" else (p["b"], p["c"])
    alpha = p["sigma"] ** 2 * complex(b, -c) / 2
    return [(alpha, z), (alpha.conjugate(), z.conjugate())]


def _pair_sum(z: complex, w: complex, d: np.ndarray, n: int) -> np.ndarray:
    """Σ_m z^|m|·w^|m+d| over |m| < n (d ≥ 0), in closed form."""
    zw = z * w
    tail = (1 - zw**n) / (1 - zw) if abs(1 - zw) > 1e-15 else complex(n)
    wd, zd = w**d, z**d
    middle = d * zd if abs(w - z) < 1e-15 else z * (wd - zd) / (w - z)
    return wd * tail + middle + zd * zw * tail


def bartlett_c(name: str, p: Mapping[str, float], floor: float, fs: float, n: int, max_d: int) -> np.ndarray:
    """C(d) = Σ_m γ(m)γ(m+d), d = 0 … max_d, for Bartlett's covariance of ACF estimates:
    N·Cov(γ̂_h, γ̂_k) ≈ C(h−k) + C(h+k). In closed form for every model; a harmonic line's own
    square is left out (a fixed-amplitude sine adds no variance of order 1/N), its cross term
    with the noise floor stays. The sums run over |m| < N, the record's length."""
    d = np.arange(max_d + 1)
    white = floor * fs
    if name == "white":
        white += p["a"] * fs
        g = np.zeros(max_d + 1)
    else:
        g = models.acf(name, d / fs, p, fs)
    c = np.where(d == 0, white**2, 0.0) + 2 * white * g  # floor × floor and floor × model
    if name == "bandlimited_white":
        b = min(p["B"], fs / 2)
        c += p["a"] ** 2 * b * fs / 2 * np.sinc(2 * b * d / fs)
    elif name in ("exponential", "exp_cosine", "exp_cosine_sine"):
        poles = _poles(name, p, fs)
        total = np.zeros(max_d + 1, dtype=np.complex128)
        for alpha, z in poles:
            for beta, w in poles:
                total += alpha * beta * _pair_sum(z, w, d, n)
        c += total.real
    return c


def fit_acf(
    acf: Autocorrelation,
    name: str,
    spectrum: Spectrum | None = None,
    seeds: Sequence[Fit] = (),
    max_lag: int | None = None,
) -> Fit:
    """Least-squares fit of *name* (with its floor at lag 0) to the unbiased ACF."""
    models.check_name(name)
    spec = SPECS[name]
    fs = acf.sample_rate_hz
    lags = fit_lags(acf, max_lag)
    data = acf.unbiased_v2[lags]
    n_theta = len(spec.names) + spec.floor
    if data.size < n_theta + 2:
        return _failed(
            name,
            "acf",
            data.size,
            QT_TRANSLATE_NOOP("Noise", "too few lags ({lags}) to fit {params} parameters"),
            lags=data.size,
            params=n_theta,
        )
    hints = _hints(spectrum, acf)
    floor_ref = max(hints.floor_a, 1e-300)
    scale = acf.variance_v2

    def model_values(theta: np.ndarray) -> np.ndarray:
        p, floor = _split(spec, theta, floor_ref, fs)
        return sampled_acf(name, p, floor, lags, fs)

    def residuals(theta: np.ndarray) -> np.ndarray:
        return (data - model_values(theta)) / scale

    starts = [_theta(spec, p, floor, floor_ref, fs) for p, floor in _starts(name, hints, seeds)]
    res = _solve(residuals, starts, spec)
    if res is None:
        return _failed(name, "acf", data.size, QT_TRANSLATE_NOOP("Noise", "the fit did not converge"))
    x = res.x
    fitted = model_values(x)
    jac = np.zeros((lags.size, x.size))
    lo, hi = _bounds(spec)
    for j in range(x.size):
        step = 1e-5 * max(1.0, abs(x[j]))
        up, down = x.copy(), x.copy()
        up[j] = min(hi[j], x[j] + step)
        down[j] = max(lo[j], x[j] - step)
        jac[:, j] = (model_values(up) - model_values(down)) / (up[j] - down[j])
    p, floor = _split(spec, x, floor_ref, fs)
    c = bartlett_c(name, p, floor, fs, acf.n_samples, 2 * int(lags[-1]))
    sigma = (c[np.abs(lags[:, None] - lags[None, :])] + c[lags[:, None] + lags[None, :]]) / acf.n_samples
    bread = _inverse(jac.T @ jac)
    cov = bread @ (jac.T @ sigma @ jac) @ bread
    stderr, floor_err = _param_cov(spec, x, cov, floor_ref, fs)
    rss = float(np.sum((data - fitted) ** 2))
    n = data.size
    return Fit(
        model=name,
        target="acf",
        params=p,
        stderr=stderr,
        floor_a=floor if spec.floor else math.nan,
        floor_a_stderr=floor_err,
        aic=n * math.log(max(rss, 1e-300) / n) + 2 * n_theta,
        residual_rms=math.sqrt(rss / n),
        n_points=int(n),
        n_params=n_theta,
        fixed=("b",) if name == "exp_cosine_sine" else (),
    )


def choose(fits: Sequence[Fit]) -> str | None:
    """The model with the fewest parameters among those within 2 of the lowest AIC."""
    ok = [f for f in fits if f.ok]
    if not ok:
        return None
    lowest = min(f.aic for f in ok)
    near = [f for f in ok if f.aic <= lowest + PARSIMONY_AIC]
    return min(near, key=lambda f: (f.n_params, f.aic)).model


def compare_models(
    spectrum: Spectrum,
    acf: Autocorrelation | None,
    names: Sequence[str] = models.MODEL_NAMES,
    progress: Callable[[float], None] | None = None,
    cancel: Callable[[], bool] | None = None,
    acf_max_lag: int | None = None,
) -> ModelComparison:
    """Fit every model to the PSD (and to the ACF when given) and choose one by the PSD's AIC."""
    order = [n for n in FIT_ORDER if n in names]
    psd_fits: list[Fit] = []
    acf_fits: list[Fit] = []
    for i, name in enumerate(order):
        if cancel is not None and cancel():
            break
        psd_fits.append(fit_psd(spectrum, name, acf, seeds=psd_fits))
        if acf is not None:
            acf_fits.append(
                fit_acf(acf, name, spectrum, seeds=[*acf_fits, psd_fits[-1]], max_lag=acf_max_lag)
            )
        if progress is not None:
            progress((i + 1) / len(order))
    by_name = {f.model: f for f in psd_fits}
    psd_sorted = tuple(by_name[n] for n in models.MODEL_NAMES if n in by_name)
    acf_by = {f.model: f for f in acf_fits}
    acf_sorted = tuple(acf_by[n] for n in models.MODEL_NAMES if n in acf_by)
    return ModelComparison(psd_sorted, acf_sorted, choose(psd_sorted))
