"""The factory method: four positions, the manual's formulas (1)–(6) as method notes §3 fixes them.

Positions: 1 = axis up (+1 g, δ = 0°), 2 = axis down (−1 g, δ = 180°), 3 and 4 = axis
horizontal (δ = 90°, 270°), all at h = 0°. Each U is the mean of several readings; every result
carries the standard uncertainty propagated from the readings' spread (first order, readings of
different positions independent). The derivatives are taken by complex step, exact for these
rational formulas, so that the propagation cannot drift from the formulas themselves.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from gyrosoft.analysis.calibration.common import (
    LAB_GRAVITY_MPS2,
    CalibrationError,
    Estimate,
    acceleration_json,
    finite_or_none,
    mean_and_sem,
    note,
    verdict_at_most,
    verdict_within,
)
from gyrosoft.i18n import QT_TRANSLATE_NOOP, Message

# The AT-1104 datasheet
SCALE_NOMINAL_A_PER_G = 1e-3
SCALE_TOLERANCE = 0.15
BIAS_LIMIT_G = 20e-3
NONLINEARITY_LIMIT_PERCENT = 0.1

#: (h, δ) of positions 1–4
FACTORY_POSITIONS: tuple[tuple[float, float], ...] = ((0.0, 0.0), (0.0, 180.0), (0.0, 90.0), (0.0, 270.0))


@dataclass(frozen=True)
class FactoryResult:
    u_v: tuple[Estimate, Estimate, Estimate, Estimate]  # positions 1–4: mean ± standard error
    readings: tuple[int, int, int, int]
    ku_v_per_g: Estimate
    ki_a_per_g: Estimate | None  # given the load resistor
    resistance_ohm: float | None
    u0_v: Estimate
    a0_g: Estimate
    h1_percent: Estimate
    h2_percent: Estimate
    h_percent: Estimate  # the larger |H| of the two, as the manual reports it
    scale_verdict: str | None  # against 1 mA/g ± 15 % (needs the resistor)
    bias_verdict: str
    nonlinearity_verdict: str
    local_g_mps2: float
    notes: tuple[Message, ...]

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {"method": "factory"}
        for i, u in enumerate(self.u_v, start=1):
            out[f"U{i}_V"], out[f"U{i}_std_V"] = finite_or_none(u.value), finite_or_none(u.std)
        out["readings_per_position"] = list(self.readings)
        out["Ku_V_per_g"], out["Ku_std_V_per_g"] = _pair(self.ku_v_per_g)
        out["Ki_A_per_g"], out["Ki_std_A_per_g"] = _pair(self.ki_a_per_g)
        out["resistance_ohm"] = self.resistance_ohm
        out["U0_V"], out["U0_std_V"] = _pair(self.u0_v)
        a0 = acceleration_json(self.a0_g, self.local_g_mps2)
        out["A0_g"], out["A0_std_g"] = a0["value"], a0["std"]
        out["A0_mg"], out["A0_std_mg"] = a0["value_mg"], a0["std_mg"]
        out["A0_mps2"], out["A0_std_mps2"] = a0["value_mps2"], a0["std_mps2"]
        out["H1_percent"], out["H1_std_percent"] = _pair(self.h1_percent)
        out["H2_percent"], out["H2_std_percent"] = _pair(self.h2_percent)
        out["H_percent"], out["H_std_percent"] = _pair(self.h_percent)
        out["scale_verdict"] = self.scale_verdict
        out["bias_verdict"] = self.bias_verdict
        out["nonlinearity_verdict"] = self.nonlinearity_verdict
        out["g_mps2"] = self.local_g_mps2
        out["notes"] = [m.english for m in self.notes]
        out["note_messages"] = [m.to_json() for m in self.notes]
        return out


def _pair(e: Estimate | None) -> tuple[float | None, float | None]:
    return (None, None) if e is None else (finite_or_none(e.value), finite_or_none(e.std))


def _propagate(f: Callable[[Sequence[complex]], complex], x: np.ndarray, sx: np.ndarray) -> Estimate:
    """f(x) with its first-order standard uncertainty for independent x of uncertainties sx."""
    value = f([complex(v) for v in x]).real
    if not np.all(np.isfinite(sx)):
        return Estimate(value, None)
    step = 1e-30 * max(1.0, float(np.max(np.abs(x))))
    var = 0.0
    for j in range(x.size):
        z = [complex(v) for v in x]
        z[j] += 1j * step
        var += (f(z).imag / step * sx[j]) ** 2
    return Estimate(value, math.sqrt(var))


def _ku(u):
    return (u[0] - u[1]) / 2  # (|U1| + |U2|)/2 whatever the signs, per g


def _u0(u):
    return (u[2] + u[3]) / 2


def factory_method(
    u1_v: Sequence[float],
    u2_v: Sequence[float],
    u3_v: Sequence[float],
    u4_v: Sequence[float],
    *,
    resistance_ohm: float | None = None,
    local_g_mps2: float = LAB_GRAVITY_MPS2,
) -> FactoryResult:
    """The factory method from the readings (volts) at positions 1–4.

    Raises CalibrationError when a position has no readings or positions 1 and 2 read the same.
    """
    groups = (u1_v, u2_v, u3_v, u4_v)
    for i, g in enumerate(groups, start=1):
        if len(g) == 0:
            raise CalibrationError(
                note(QT_TRANSLATE_NOOP("Calibration", "Position {number} has no readings."), number=i)
            )
    stats = [mean_and_sem(g) for g in groups]
    u = np.array([m for m, _ in stats])
    su = np.array([s for _, s in stats])
    if not np.all(np.isfinite(u)):
        raise CalibrationError(note(QT_TRANSLATE_NOOP("Calibration", "A reading is not a finite number.")))
    if u[0] == u[1]:
        raise CalibrationError(
            note(
                QT_TRANSLATE_NOOP("Calibration", "Positions 1 and 2 read the same: the scale factor is zero.")
            )
        )
    notes: list[Message] = []
    single = [i for i, g in enumerate(groups, start=1) if len(g) < 2]
    if single:
        notes.append(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration",
                    "Positions {positions} have a single reading: no spread, so no uncertainties.",
                ),
                positions=", ".join(map(str, single)),
            )
        )
    if _ku(u) < 0:
        notes.append(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration",
                    "U1 is below U2: the sensor reads −g with its axis up (mounted or wired the other "
                    "way round); Ku is negative.",
                )
            )
        )

    def a0(x):
        return _u0(x) / _ku(x)

    def h1(x):
        return ((x[0] - _u0(x)) / _ku(x) - 1) * 100

    def h2(x):
        return ((x[1] - _u0(x)) / _ku(x) + 1) * 100

    ku = _propagate(_ku, u, su)
    a0_g = _propagate(a0, u, su)
    h1_p, h2_p = _propagate(h1, u, su), _propagate(h2, u, su)
    h = h1_p if abs(h1_p.value) >= abs(h2_p.value) else h2_p
    ki = None
    scale_verdict = None
    if resistance_ohm is not None:
        ki = ku.scaled(1.0 / resistance_ohm)
        low, high = (
            SCALE_NOMINAL_A_PER_G * (1 - SCALE_TOLERANCE),
            SCALE_NOMINAL_A_PER_G * (1 + SCALE_TOLERANCE),
        )
        scale_verdict = verdict_within(Estimate(abs(ki.value), ki.std), low, high)
    return FactoryResult(
        u_v=tuple(Estimate(m, None if math.isnan(s) else s) for m, s in stats),  # type: ignore[arg-type]
        readings=tuple(len(g) for g in groups),  # type: ignore[arg-type]
        ku_v_per_g=ku,
        ki_a_per_g=ki,
        resistance_ohm=resistance_ohm,
        u0_v=_propagate(_u0, u, su),
        a0_g=a0_g,
        h1_percent=h1_p,
        h2_percent=h2_p,
        h_percent=h,
        scale_verdict=scale_verdict,
        bias_verdict=verdict_at_most(a0_g, BIAS_LIMIT_G),
        nonlinearity_verdict=verdict_at_most(h, NONLINEARITY_LIMIT_PERCENT),
        local_g_mps2=local_g_mps2,
        notes=tuple(notes),
    )
