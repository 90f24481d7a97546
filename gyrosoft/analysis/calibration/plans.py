"""The guided plans: the angles (h, δ) of each position, in the order the head visits them."""

from __future__ import annotations

from gyrosoft.analysis.calibration.common import CalibrationError, note
from gyrosoft.analysis.calibration.factory import FACTORY_POSITIONS
from gyrosoft.analysis.calibration.fourier import MIN_STEPS
from gyrosoft.i18n import QT_TRANSLATE_NOOP

Plan = list[tuple[float, float]]


def factory_plan() -> Plan:
    """Positions 1–4 of the factory method."""
    return list(FACTORY_POSITIONS)


def _step_divides(step_deg: float, span: float) -> int:
    steps = span / step_deg if step_deg > 0 else 0
    if not (step_deg > 0 and abs(steps - round(steps)) < 1e-9 and round(steps) >= 1):
        raise CalibrationError(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration", "The step must divide {span:g}° into whole steps (got {step:g}°)."
                ),
                span=span,
                step=step_deg,
            )
        )
    return round(steps)


def static_plan(step_deg: float = 15.0, h_deg: float = 0.0, back: bool = True) -> Plan:
    """δ from 0° to 180° in *step_deg* steps at tilt *h_deg*, and back to 0° if *back* (for the
    hysteresis; the turn-around at 180° is measured once)."""
    n = _step_divides(step_deg, 180.0)
    there = [(h_deg, k * step_deg) for k in range(n + 1)]
    return there + there[-2::-1] if back else there


def full_turn_plan(n: int = 12, h_deg: float = 0.0) -> Plan:
    """A full turn in *n* equal steps (n ≥ 8, for the Fourier reduction)."""
    if n < MIN_STEPS:
        raise CalibrationError(
            note(
                QT_TRANSLATE_NOOP("Calibration", "A full turn needs at least {needed} steps (got {n})."),
                needed=MIN_STEPS,
                n=n,
            )
        )
    return [(h_deg, k * 360.0 / n) for k in range(n)]


def least_squares_plan(step_deg: float = 30.0, tilts_deg: tuple[float, ...] = (0.0, 45.0)) -> Plan:
    """A full turn in *step_deg* steps at each tilt: with two tilts of different sin h it
    determines K, Δa, μ33 and μ34 (check it with :func:`.plan.check_plan`)."""
    n = _step_divides(step_deg, 360.0)
    return [(h, k * step_deg) for h in tilts_deg for k in range(n)]
