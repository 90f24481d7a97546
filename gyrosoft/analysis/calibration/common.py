"""What every calibration method shares: its errors, estimates with uncertainty, units, angles.

Units: an acceleration "in g" here is in units of the *local* gravity the dividing head applies
(the manual's g: position 1 of the factory method is exactly +1 g), so scale factors are in V
per local g. A local g in m/s² (entered, or normal gravity at a latitude and height) converts
errors to m/s²; mg is 10⁻³ of the same g.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from gyrosoft.bench import KYIV_HEIGHT_M, KYIV_LATITUDE_DEG, normal_gravity
from gyrosoft.i18n import Message, MessageError

CONTEXT = "Calibration"
LAB_GRAVITY_MPS2 = normal_gravity(KYIV_LATITUDE_DEG, KYIV_HEIGHT_M)
ANGLE_DECIMALS = 6  # angles equal to 10⁻⁶° are the same position (the head sets them to 10″)


class CalibrationError(MessageError):
    """Input that cannot give a result; :attr:`message` says why, translatably."""

    CONTEXT = CONTEXT


def note(text: str, /, **params: Any) -> Message:
    """A message of the calibration context (*text* already marked with QT_TRANSLATE_NOOP)."""
    return Message(CONTEXT, text, params)


def finite_or_none(x: float | None) -> float | None:
    """JSON has no NaN or Infinity: a value that is not a finite number becomes null."""
    if x is None:
        return None
    x = float(x)
    return x if math.isfinite(x) else None


@dataclass(frozen=True)
class Estimate:
    """A value with its standard uncertainty (1σ); ``std`` is None where it cannot be known."""

    value: float
    std: float | None

    def scaled(self, factor: float) -> Estimate:
        return Estimate(self.value * factor, None if self.std is None else self.std * abs(factor))

    def to_json(self) -> dict[str, float | None]:
        return {"value": finite_or_none(self.value), "std": finite_or_none(self.std)}


def acceleration_json(estimate: Estimate | None, local_g_mps2: float) -> dict[str, float | None]:
    """An acceleration in g, with the same in mg and m/s² (the local g): for every error term."""
    if estimate is None:
        keys = ("value", "std", "value_mg", "std_mg", "value_mps2", "std_mps2")
        return dict.fromkeys(keys)
    mg, mps2 = estimate.scaled(1e3), estimate.scaled(local_g_mps2)
    return {
        **estimate.to_json(),
        "value_mg": finite_or_none(mg.value),
        "std_mg": finite_or_none(mg.std),
        "value_mps2": finite_or_none(mps2.value),
        "std_mps2": finite_or_none(mps2.std),
    }


def mean_and_sem(readings: Sequence[float]) -> tuple[float, float]:
    """The mean of a position's readings and its standard error (NaN with fewer than two)."""
    x = np.asarray(readings, dtype=np.float64)
    if x.size == 0:
        return math.nan, math.nan
    if x.size < 2:
        return float(x[0]), math.nan
    return float(x.mean()), float(x.std(ddof=1) / math.sqrt(x.size))


def angle_key(h_deg: float, delta_deg: float) -> tuple[float, float]:
    """The angles that identify a position: δ taken modulo 360°, both rounded to 10⁻⁶°."""
    return (round(float(h_deg), ANGLE_DECIMALS), round(float(delta_deg) % 360.0, ANGLE_DECIMALS) % 360.0)


def input_axes(h_deg: np.ndarray, delta_deg: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Specific force along the table's z (the input axis), x and y, in g (see gyrosoft.bench).

    Rounding residue (cos 90° is 6·10⁻¹⁷) is set to zero: a column of such residue would look,
    once scaled, like a real one.
    """
    h, d = np.radians(np.asarray(h_deg, float)), np.radians(np.asarray(delta_deg, float))
    axes = (np.cos(d) * np.cos(h), -np.sin(d) * np.cos(h), np.sin(h) + 0 * d)
    return tuple(np.where(np.abs(v) < 1e-12, 0.0, v) for v in axes)  # type: ignore[return-value]


# Verdicts against a datasheet limit, honest about the uncertainty: "pass" only when the value is
# inside the limit by more than COVERAGE standard uncertainties, "fail" only when it is outside by
# as much, "inconclusive" in between (or when no uncertainty is known and the value is on the line).
PASS, FAIL, INCONCLUSIVE = "pass", "fail", "inconclusive"
COVERAGE = 2.0


def verdict_within(estimate: Estimate, low: float, high: float) -> str:
    """Whether *estimate* lies in [low, high], allowing for its uncertainty."""
    margin = COVERAGE * (estimate.std or 0.0)
    if low + margin <= estimate.value <= high - margin:
        return PASS
    if estimate.value < low - margin or estimate.value > high + margin:
        return FAIL
    return INCONCLUSIVE


def verdict_at_most(estimate: Estimate, limit: float) -> str:
    """Whether |*estimate*| is at most *limit*, allowing for its uncertainty."""
    return verdict_within(estimate, -limit, limit)
