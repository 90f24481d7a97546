"""Shaping filters: white noise in, the fitted model's random component out (tasks 13–14).

With w(t) white noise of unit intensity (E w(t)w(t+τ) = δ(τ)), method notes §6:

- exponential, 1st order:  ε̇ + μ·ε = σ√(2μ)·w            gives K = σ²e^{−μ|τ|}
- exp_cosine_sine (and exp_cosine, c = 0), 2nd order with a zero:
  ε̈ + 2μ·ε̇ + d²·ε = β1·ẇ + β0·w,   d² = μ² + ω0²  (not the manual's "b² + c²"),
  β1 = σ√(2(bμ − cω0)),  β0 = dσ√(2(bμ + cω0)),
  which exists only while |c|·ω0 ≤ b·μ: otherwise K is no correlation function (its spectrum
  would be negative somewhere) and the filter is refused as invalid. The manual's own
  2nd-order filter, ε̈ + 2μ·ε̇ + d²·ε = 2dσ√μ·w, is the case c = bμ/ω0 (β1 = 0).
- white: ε = √a·w; harmonic and band-limited white noise have no finite-order filter: the
  first is a sine of random phase, the second an ideal low-pass (applied in the frequency
  domain), and both are simulated as such.

Simulation uses the exact discrete equivalent, not Euler steps: the state is advanced by the
matrix exponential of the state matrix, with the noise covariance over one step from Van Loan's
method, starting from the stationary distribution; so the simulated sequence has exactly the
model's ACF at every lag (:func:`discrete_acf`). A fitted white floor is added as white noise.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.fft as sfft
from scipy.linalg import expm, solve_continuous_lyapunov
from scipy.signal import lfilter

from gyrosoft.analysis.noise import models
from gyrosoft.analysis.noise.jsonable import num, num_dict, unnum, unnum_dict
from gyrosoft.analysis.noise.problems import problem_from_json
from gyrosoft.i18n import QT_TRANSLATE_NOOP, Message


@dataclass(frozen=True)
class ShapingFilter:
    model: str
    params: dict[str, float]
    floor_a: float  # white noise added (V²/Hz; NaN or 0: none)
    order: int | None  # 0 (white), 1, 2; None: no finite-order filter
    valid: bool
    numerator: tuple[float, ...]  # H(s) = numerator/denominator, highest power of s first
    denominator: tuple[float, ...]
    equation: str  # in English (the CLI's); equation_message is the same, translatable
    problem: Message | None = None
    equation_message: Message | None = None

    def to_json(self) -> dict[str, Any]:
        return {
            "model": self.model,
            "params": num_dict(self.params),
            "floor_a": num(self.floor_a),
            "order": self.order,
            "valid": self.valid,
            "numerator": [num(v) for v in self.numerator],
            "denominator": [num(v) for v in self.denominator],
            "equation": self.equation,
            "problem": self.problem.to_json() if self.problem else None,
            "equation_message": self.equation_message.to_json() if self.equation_message else None,
        }

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> ShapingFilter:
        return cls(
            data["model"],
            unnum_dict(data["params"]),
            unnum(data["floor_a"]),
            data["order"],
            bool(data["valid"]),
            tuple(unnum(v) for v in data["numerator"]),
            tuple(unnum(v) for v in data["denominator"]),
            data["equation"],
            problem_from_json(data["problem"]) if data.get("problem") else None,
            problem_from_json(data["equation_message"]) if data.get("equation_message") else None,
        )

    @property
    def floor(self) -> float:
        return self.floor_a if math.isfinite(self.floor_a) and self.floor_a > 0 else 0.0


def _g(x: float) -> str:
    return f"{x:.4g}"


def _equation(text: str, floor_a: float, /, **figures: float | str) -> Message:
    """The filter's equation: marked *text* with its *figures* (numbers to 4 significant digits),
    and the white noise floor added to it when there is one."""
    equation = Message("Noise", text, {k: v if isinstance(v, str) else _g(v) for k, v in figures.items()})
    if not (math.isfinite(floor_a) and floor_a > 0):
        return equation
    words = QT_TRANSLATE_NOOP(
        "Noise", "{equation};  plus white noise of intensity {a} V²/Hz (one-sided level {level})"
    )
    return Message("Noise", words, {"equation": equation, "a": _g(floor_a), "level": _g(2 * floor_a)})


def _valid(
    model: str, p: dict[str, float], floor_a: float, order: int | None, num, den, eq: Message
) -> ShapingFilter:
    return ShapingFilter(model, p, floor_a, order, True, tuple(num), tuple(den), eq.english, None, eq)


def _invalid(model: str, p: dict[str, float], floor_a: float, text: str, **params: Any) -> ShapingFilter:
    problem = Message("Noise", text, params)
    return ShapingFilter(model, p, floor_a, None, False, (), (), problem.english, problem)


def shaping_filter(model: str, params: Mapping[str, float], floor_a: float = 0.0) -> ShapingFilter:
    """The shaping filter of *model* with *params* (the manual's symbols), or why there is none."""
    models.check_name(model)
    p = {k: float(v) for k, v in params.items()}
    if model == "harmonic":
        words = QT_TRANSLATE_NOOP(
            "Noise", "ε(t) = {A}·cos(2π·{f0}·t + φ), φ uniform on [0, 2π): a sine, no noise filter"
        )
        return _valid(model, p, floor_a, None, (), (), _equation(words, floor_a, A=p["A"], f0=p["f0"]))
    if model == "white":
        eq = Message("Noise", QT_TRANSLATE_NOOP("Noise", "ε(t) = {k}·w(t)"), {"k": _g(math.sqrt(p["a"]))})
        return _valid(model, p, floor_a, 0, (math.sqrt(p["a"]),), (1.0,), eq)
    if model == "bandlimited_white":
        words = QT_TRANSLATE_NOOP(
            "Noise",
            "ε = w(t) through an ideal low-pass at B = {B} Hz, level a = {a} V²/Hz: no finite-order filter",
        )
        return _valid(model, p, floor_a, None, (), (), _equation(words, floor_a, B=p["B"], a=p["a"]))
    sigma, mu = p["sigma"], p["mu"]
    if not (sigma > 0 and mu > 0):
        return _invalid(
            model,
            p,
            floor_a,
            QT_TRANSLATE_NOOP("Noise", "no shaping filter: σ and μ must be positive (σ = {sigma}, μ = {mu})"),
            sigma=sigma,
            mu=mu,
        )
    if model == "exponential":
        gain = sigma * math.sqrt(2 * mu)
        words = QT_TRANSLATE_NOOP("Noise", "ε̇ + {mu}·ε = {gain}·w(t)   (μ = {mu} 1/s, σ√(2μ) = {gain})")
        return _valid(model, p, floor_a, 1, (gain,), (1.0, mu), _equation(words, floor_a, mu=mu, gain=gain))
    b, c = (1.0, 0.0) if model == "exp_cosine" else (p["b"], p["c"])
    w0 = 2 * math.pi * p["f0"]
    if not (b > 0 and abs(c) * w0 <= b * mu * (1 + 1e-12)):
        return _invalid(
            model,
            p,
            floor_a,
            QT_TRANSLATE_NOOP(
                "Noise",
                "not a valid correlation function: |c|·ω0 = {cw0:.4g} exceeds b·μ = {bmu:.4g} (its spectral "
                "density would be negative), so no shaping filter exists",
            ),
            cw0=abs(c) * w0,
            bmu=b * mu,
        )
    d2 = mu**2 + w0**2
    beta1 = sigma * math.sqrt(max(2 * (b * mu - c * w0), 0.0))
    beta0 = math.sqrt(d2) * sigma * math.sqrt(max(2 * (b * mu + c * w0), 0.0))
    rhs = f"{_g(beta1)}·ẇ(t) + {_g(beta0)}·w(t)" if beta1 > 0 else f"{_g(beta0)}·w(t)"  # no words
    words = QT_TRANSLATE_NOOP(
        "Noise",
        "ε̈ + {two_mu}·ε̇ + {d2}·ε = {rhs}   (d² = μ² + ω0² = {d2} 1/s², β1 = σ√(2(bμ − cω0)) = {beta1}, "
        "β0 = dσ√(2(bμ + cω0)) = {beta0})",
    )
    eq = _equation(words, floor_a, two_mu=2 * mu, d2=d2, rhs=rhs, beta1=beta1, beta0=beta0)
    return _valid(model, p, floor_a, 2, (beta1, beta0), (1.0, 2 * mu, d2), eq)


@dataclass(frozen=True)
class DiscreteModel:
    """x_{k+1} = Φ x_k + v_k, v_k ~ N(0, Q); ε_k = C x_k; stationary covariance P."""

    phi: np.ndarray
    q: np.ndarray
    c: np.ndarray
    p: np.ndarray


def discrete_model(f: ShapingFilter, sample_rate_hz: float) -> DiscreteModel:
    """The exact discrete equivalent of a 1st- or 2nd-order filter (Van Loan's method)."""
    if not f.valid or f.order not in (1, 2):
        raise ValueError(f"{f.model}: no finite-order shaping filter to discretise")
    dt = 1.0 / sample_rate_hz
    if f.order == 1:
        a = np.array([[-f.denominator[1]]])
        b = np.array([[f.numerator[0]]])
        c = np.array([[1.0]])
    else:
        _, two_mu, d2 = f.denominator
        beta1, beta0 = f.numerator
        a = np.array([[0.0, 1.0], [-d2, -two_mu]])
        b = np.array([[0.0], [1.0]])
        c = np.array([[beta0, beta1]])
    n = a.shape[0]
    m = np.zeros((2 * n, 2 * n))
    m[:n, :n] = -a
    m[:n, n:] = b @ b.T
    m[n:, n:] = a.T
    e = expm(m * dt)
    phi = e[n:, n:].T
    q = phi @ e[:n, n:]
    p = solve_continuous_lyapunov(a, -b @ b.T)
    return DiscreteModel(phi, 0.5 * (q + q.T), c, 0.5 * (p + p.T))


def discrete_acf(f: ShapingFilter, lags: np.ndarray, sample_rate_hz: float) -> np.ndarray:
    """The exact ACF of the simulated sequence at integer *lags*: C·Φ^k·P·Cᵀ (+ the floor at 0)."""
    k = np.asarray(lags, dtype=np.int64)
    floor = np.where(k == 0, f.floor * sample_rate_hz, 0.0)
    if f.order == 0:
        return np.where(k == 0, f.params["a"] * sample_rate_hz, 0.0) + floor
    if f.order is None:
        return models.acf(f.model, k / sample_rate_hz, f.params, sample_rate_hz) + floor
    d = discrete_model(f, sample_rate_hz)
    top = int(np.max(np.abs(k))) if k.size else 0
    values = np.empty(top + 1)
    m = d.p @ d.c.T  # Φ^j·P·Cᵀ, advanced one lag at a time (stable for any damping)
    for j in range(top + 1):
        values[j] = float((d.c @ m)[0, 0])
        m = d.phi @ m
    out = values[np.abs(k)]
    return out + floor


def _sqrt_psd(q: np.ndarray) -> np.ndarray:
    vals, vecs = np.linalg.eigh(q)
    return vecs * np.sqrt(np.maximum(vals, 0.0))


def simulate(f: ShapingFilter, n: int, sample_rate_hz: float, rng: np.random.Generator) -> np.ndarray:
    """*n* samples of the model's random component (zero mean), stationary from the first."""
    if not f.valid:
        raise ValueError(f.equation)
    fs = sample_rate_hz
    out = rng.standard_normal(n) * math.sqrt(f.floor * fs) if f.floor else np.zeros(n)
    if f.order == 0:
        return out + rng.standard_normal(n) * math.sqrt(f.params["a"] * fs)
    if f.model == "harmonic":
        t = np.arange(n) / fs
        return out + f.params["A"] * np.cos(2 * np.pi * f.params["f0"] * t + rng.uniform(0, 2 * np.pi))
    if f.model == "bandlimited_white":
        size = sfft.next_fast_len(2 * n, real=True)
        spec = sfft.rfft(rng.standard_normal(size) * math.sqrt(f.params["a"] * fs / 2))
        spec[np.arange(spec.size) * fs / size > f.params["B"]] = 0.0
        return out + sfft.irfft(spec, size)[:n]
    d = discrete_model(f, fs)
    x0 = _sqrt_psd(d.p) @ rng.standard_normal(d.p.shape[0])
    v = _sqrt_psd(d.q) @ rng.standard_normal((d.q.shape[0], n))
    c = d.c[0]
    if f.order == 1:
        phi = d.phi[0, 0]
        # ε_0 = x0; ε_k = φ·ε_{k−1} + v_{k−1}.
        eps = lfilter([0.0, c[0]], [1.0, -phi], v[0])
        eps += c[0] * x0[0] * phi ** np.arange(n)
        return out + eps
    p = d.phi
    den = [1.0, -(p[0, 0] + p[1, 1]), p[0, 0] * p[1, 1] - p[0, 1] * p[1, 0]]
    num1 = [0.0, c[0], c[1] * p[1, 0] - c[0] * p[1, 1]]
    num2 = [0.0, c[1], c[0] * p[0, 1] - c[1] * p[0, 0]]
    eps = lfilter(num1, den, v[0]) + lfilter(num2, den, v[1])
    s0 = float(c @ x0)
    s1 = float(c @ (p @ x0))
    impulse = np.zeros(n)
    impulse[0] = 1.0
    eps += lfilter([s0, s1 + den[1] * s0], den, impulse)  # C·Φ^k·x0, the start decaying
    return out + eps
