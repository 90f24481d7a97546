"""The physical model behind the simulator: AT-1104 units and a temperature sensor on the head.

Channel layout: channel 1 is the AT-1104's temperature output; every other channel is an
AT-1104 accelerometer. The first (channel 0) has the parameters of :class:`SimParams`; further
units (channels 2, 3 …) get their own parameters drawn from the datasheet tolerances by the seed,
and are mounted along the table's z, x, y axes in turn (channel 2 along x, 3 along y, 4 along z …).

Every random stream (per channel and per noise kind) has a generator of its own, so that the
samples do not depend on how the run is cut into blocks: the same seed gives the same codes
whether read 10 or 10,000 samples at a time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.signal import lfilter

from gyrosoft.bench import KYIV_HEIGHT_M, KYIV_LATITUDE_DEG, STANDARD_GRAVITY, normal_gravity
from gyrosoft.i18n import QT_TRANSLATE_NOOP, Message

TEMPERATURE_CHANNEL = 1
TEMP_SENSOR_V_AT_20C = -2.7  # datasheet: −2.7 ± 0.5 V at normal conditions
TEMP_SENSOR_V_PER_C = 8e-3  # datasheet: 8 ± 0.5 mV/°C

_AXES = {"z": (2, 0, 1), "x": (0, 1, 2), "y": (1, 2, 0)}  # (input, first, second perpendicular)
_AXIS_CYCLE = ("z", "x", "y")


MUST_BE_POSITIVE = QT_TRANSLATE_NOOP("Device", "{name} must be positive (got {value})")


@dataclass(frozen=True)
class SimParams:
    """Everything the simulated bench is made of; each field can be set as ``sim:name=value``.

    Noise amplitudes are in volts at the sensor output (before the amplifier), per sample.
    """

    seed: int | None = None
    pace: str = "realtime"  # "realtime" (paced by the monotonic clock) or "fast"
    bits: int = 12
    h_deg: float = 0.0
    delta_deg: float = 0.0
    latitude_deg: float = KYIV_LATITUDE_DEG
    height_m: float = KYIV_HEIGHT_M
    # The first accelerometer (channel 0)
    bias_g: float = 4.0e-3
    scale_ma_per_g: float = 1.012
    k2_per_g: float = 3.0e-4
    alpha_rad: float = 1.5e-3
    beta_rad: float = -0.8e-3
    load_ohm: float = 1000.0
    bias_tempco_g_per_c: float = 2.0e-5
    # Temperature of the sensor: starts at temp_c, warms by temp_rise_c with time constant temp_tau_s
    temp_c: float = 22.0
    temp_rise_c: float = 0.8
    temp_tau_s: float = 1800.0
    # Noise
    white_v: float = 1.5e-3
    gm_sigma_v: float = 1.0e-3
    gm_tau_s: float = 2.0
    harm_amp_v: float = 0.8e-3
    harm_freq_hz: float = 1.7
    temp_noise_v: float = 0.3e-3
    # Dynamics of channel 0 (second order) and the generator's test signal fed into it
    natural_hz: float = 150.0
    damping: float = 0.7
    test_hz: float = 0.0
    test_amp_g: float = 0.0

    def validate(self) -> list[Message]:
        """Problems, each naming the parameter (translatable, in the Device context)."""
        problems: list[Message] = []

        def say(text: str, **params: object) -> None:
            problems.append(Message("Device", text, params))

        if self.pace not in ("realtime", "fast"):
            say(
                QT_TRANSLATE_NOOP("Device", "pace must be 'realtime' or 'fast' (got {value!r})"),
                value=self.pace,
            )
        if not 1 <= self.bits <= 16:
            say(QT_TRANSLATE_NOOP("Device", "bits must be 1…16 (got {value})"), value=self.bits)
        if self.seed is not None and self.seed < 0:
            say(QT_TRANSLATE_NOOP("Device", "seed must be 0 or more (got {value})"), value=self.seed)
        if not 0.0 <= self.h_deg <= 90.0:
            say(QT_TRANSLATE_NOOP("Device", "h_deg must be 0…90 (got {value:g})"), value=self.h_deg)
        if not 0.0 <= self.delta_deg < 360.0:
            say(
                QT_TRANSLATE_NOOP("Device", "delta_deg must be 0 or more and below 360 (got {value:g})"),
                value=self.delta_deg,
            )
        if not -90.0 <= self.latitude_deg <= 90.0:
            say(
                QT_TRANSLATE_NOOP("Device", "latitude_deg must be −90…90 (got {value})"),
                value=self.latitude_deg,
            )
        for name in ("scale_ma_per_g", "load_ohm", "gm_tau_s", "temp_tau_s", "natural_hz", "damping"):
            if not getattr(self, name) > 0:
                say(MUST_BE_POSITIVE, name=name, value=getattr(self, name))
        for name in (
            "white_v",
            "gm_sigma_v",
            "harm_amp_v",
            "harm_freq_hz",
            "temp_noise_v",
            "test_hz",
            "test_amp_g",
        ):
            if not getattr(self, name) >= 0:
                say(
                    QT_TRANSLATE_NOOP("Device", "{name} must be 0 or more (got {value})"),
                    name=name,
                    value=getattr(self, name),
                )
        for name, value in vars(self).items():
            if isinstance(value, float) and not math.isfinite(value):
                say(
                    QT_TRANSLATE_NOOP("Device", "{name} must be a finite number (got {value})"),
                    name=name,
                    value=value,
                )
            elif name in PARAM_BOUNDS:
                low, high = PARAM_BOUNDS[name]
                if not low <= value <= high:
                    say(
                        QT_TRANSLATE_NOOP(
                            "Device", "{name} must be from {low:g} to {high:g} (got {value:g})"
                        ),
                        name=name,
                        low=low,
                        high=high,
                        value=value,
                    )
        return problems


# What a bench can be: beyond these the model overflows (white_v=1e308) or means nothing.
PARAM_BOUNDS: dict[str, tuple[float, float]] = {
    "height_m": (-1e4, 1e5),
    "bias_g": (-100.0, 100.0),
    "scale_ma_per_g": (1e-6, 1e3),
    "k2_per_g": (-1.0, 1.0),
    "alpha_rad": (-math.pi, math.pi),
    "beta_rad": (-math.pi, math.pi),
    "load_ohm": (1e-3, 1e9),
    "bias_tempco_g_per_c": (-1.0, 1.0),
    "temp_c": (-273.0, 1000.0),
    "temp_rise_c": (-1000.0, 1000.0),
    "temp_tau_s": (1e-6, 1e9),
    "white_v": (0.0, 100.0),
    "gm_sigma_v": (0.0, 100.0),
    "gm_tau_s": (1e-6, 1e9),
    "harm_amp_v": (0.0, 100.0),
    "harm_freq_hz": (0.0, 1e6),
    "temp_noise_v": (0.0, 100.0),
}


@dataclass(frozen=True)
class UnitParams:
    """One accelerometer: its static model and the axis it is mounted along."""

    axis: str
    bias_g: float
    scale_ma_per_g: float
    k2_per_g: float
    alpha_rad: float
    beta_rad: float

    def input_axis(self) -> np.ndarray:
        """Unit vector of the true input axis in table axes (nominal axis tilted by α, β).

        For a z unit the reading is f_z + α·f_x − β·f_y to first order, the manual's model with
        μ33 ≈ α and μ34 ≈ β.
        """
        i, p1, p2 = _AXES[self.axis]
        e = np.zeros(3)
        e[i], e[p1], e[p2] = 1.0, self.alpha_rad, -self.beta_rad
        return e / np.linalg.norm(e)


@dataclass(frozen=True)
class _TestSignal:
    """The generator: a sine of *freq_hz* and *amp_g* (an equivalent input, in g) whose phase is
    *phase0* at sample *first_index*."""

    freq_hz: float
    amp_g: float
    first_index: int
    phase0: float

    def phase(self, index: int, rate: float) -> float:
        return (self.phase0 + 2 * math.pi * self.freq_hz * (index - self.first_index) / rate) % (2 * math.pi)


class BenchModel:
    """Sensor volts for a span of samples: the deterministic part plus the noise streams."""

    def __init__(self, params: SimParams, channels: int, sample_rate_hz: float, entropy: int) -> None:
        self.params = params
        self.channels = channels
        self.rate = sample_rate_hz
        self.g_ratio = normal_gravity(params.latitude_deg, params.height_m) / STANDARD_GRAVITY
        seeds = np.random.SeedSequence(entropy)
        unit_seed, *stream_seeds = seeds.spawn(1 + 3 * channels)
        self.units = self._units(np.random.default_rng(unit_seed))
        gens = [np.random.default_rng(s) for s in stream_seeds]
        self._white = gens[0::3]
        self._gm = gens[1::3]
        self._phase = [g.uniform(0, 2 * math.pi) for g in gens[2::3]]
        self._phi = math.exp(-1.0 / (params.gm_tau_s * sample_rate_hz))
        # Start each Gauss–Markov stream in its stationary distribution: no start-up transient.
        self._gm_state = [g.standard_normal() * params.gm_sigma_v for g in self._gm]
        self._test = _TestSignal(params.test_hz, params.test_amp_g, 0, 0.0)

    def response(self, freq_hz: float) -> complex:
        """Channel 0's second-order response ωn²/(ωn² − ω² + 2jζωnω) at *freq_hz*."""
        wn, w = 2 * math.pi * self.params.natural_hz, 2 * math.pi * freq_hz
        return wn * wn / complex(wn * wn - w * w, 2 * self.params.damping * wn * w)

    def set_test_signal(self, first_index: int, freq_hz: float, amp_g: float) -> None:
        """Change the generator from sample *first_index* on, its phase continuing."""
        self._test = _TestSignal(freq_hz, amp_g, first_index, self._test.phase(first_index, self.rate))

    def test_signal_volts(self, first_index: int, n: int) -> np.ndarray:
        """Channel 0's output for the test signal: the steady-state response of its dynamics.

        Only the generator's sine goes through the dynamics (the head's slow turns and the noise
        do not), so a recording without a test signal is the same as before dynamics existed.
        """
        sig = self._test
        if not (sig.freq_hz > 0 and sig.amp_g > 0):
            return np.zeros(n)
        unit = self.units[0]
        gain = self.response(sig.freq_hz)
        volts = self.params.load_ohm * unit.scale_ma_per_g * 1e-3 * sig.amp_g * abs(gain)
        phase = (
            sig.phase0
            + 2 * math.pi * sig.freq_hz * (first_index - sig.first_index + np.arange(n)) / self.rate
        )
        return volts * np.sin(phase + np.angle(gain))

    def _units(self, rng: np.random.Generator) -> dict[int, UnitParams]:
        p = self.params
        units = {}
        accel = [c for c in range(self.channels) if c != TEMPERATURE_CHANNEL]
        for j, channel in enumerate(accel):
            axis = _AXIS_CYCLE[j % 3]
            if j == 0:
                units[channel] = UnitParams(
                    axis, p.bias_g, p.scale_ma_per_g, p.k2_per_g, p.alpha_rad, p.beta_rad
                )
            else:  # drawn within the datasheet's tolerances
                units[channel] = UnitParams(
                    axis,
                    bias_g=rng.uniform(-0.01, 0.01),
                    scale_ma_per_g=rng.uniform(0.9, 1.1),
                    k2_per_g=rng.uniform(-5e-4, 5e-4),
                    alpha_rad=rng.uniform(-2e-3, 2e-3),
                    beta_rad=rng.uniform(-2e-3, 2e-3),
                )
        return units

    def temperature_c(self, t: np.ndarray) -> np.ndarray:
        p = self.params
        return p.temp_c + p.temp_rise_c * (1.0 - np.exp(-t / p.temp_tau_s))

    def static_volts(self, channel: int, force: np.ndarray, temperature_c: np.ndarray | float) -> np.ndarray:
        """Noise-free output of an accelerometer channel for a unit specific-force vector."""
        unit = self.units[channel]
        p = self.params
        a_in = float(unit.input_axis() @ force) * self.g_ratio  # in standard g
        bias = unit.bias_g + p.bias_tempco_g_per_c * (np.asarray(temperature_c) - 20.0)
        current_a = unit.scale_ma_per_g * 1e-3 * (bias + a_in + unit.k2_per_g * a_in**2)
        return current_a * p.load_ohm

    def volts(self, first_index: int, n: int, force: np.ndarray) -> np.ndarray:
        """Sensor volts, shape (n, channels), for samples first_index … first_index + n − 1.

        Must be called for consecutive spans: the noise streams carry state from one to the next.
        """
        p = self.params
        t = (first_index + np.arange(n)) / self.rate
        temperature = self.temperature_c(t)
        out = np.empty((n, self.channels))
        for c in range(self.channels):
            if c == TEMPERATURE_CHANNEL:
                out[:, c] = TEMP_SENSOR_V_AT_20C + TEMP_SENSOR_V_PER_C * (temperature - 20.0)
                out[:, c] += p.temp_noise_v * self._white[c].standard_normal(n)
                continue
            out[:, c] = self.static_volts(c, force, temperature)
            if c == 0:
                out[:, c] += self.test_signal_volts(first_index, n)
            out[:, c] += p.white_v * self._white[c].standard_normal(n)
            out[:, c] += self._gauss_markov(c, n)
            if p.harm_amp_v:
                out[:, c] += p.harm_amp_v * np.sin(2 * math.pi * p.harm_freq_hz * t + self._phase[c])
        return out

    def _gauss_markov(self, channel: int, n: int) -> np.ndarray:
        """Exact discrete first-order Gauss–Markov: x[k] = φ·x[k−1] + σ·√(1 − φ²)·w[k]."""
        phi = self._phi
        drive = self.params.gm_sigma_v * math.sqrt(1.0 - phi * phi) * self._gm[channel].standard_normal(n)
        x, _ = lfilter([1.0], [1.0, -phi], drive, zi=[phi * self._gm_state[channel]])
        self._gm_state[channel] = float(x[-1])
        return x
