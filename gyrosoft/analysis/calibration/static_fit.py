"""The static characteristic U(a) (tasks 2–4, method notes §4).

The input at each position is a = cos δ cos h (in g). The best straight line U = K0 + K1·a gives
the bias K0/K1, the scale factor K1, the residuals and their standard deviation (task 4), and the
nonlinearity: the largest deviation from that line over the full-scale output |K1|·max|a| (the
one-sided range, as the factory method's H relates the deviation at 1 g to the output at 1 g).
Where the plan has at least three distinct inputs and a position more than the three
coefficients, U = K0 + K1·a + K2·a² is fitted as well and K2 and K2/K1 are given with their
uncertainties. At h = 0 the cross-axis input sin²δ is 1 − a², so this K2 is IEEE Std 1293's
K2 − Kpp (as the factory method's H is): only a plan that varies the cross axes separates them.
Positions visited twice (a sweep 0…180° and back) give the hysteresis: the difference between
the two visits, largest over full scale.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from gyrosoft.analysis.calibration.common import (
    LAB_GRAVITY_MPS2,
    CalibrationError,
    Estimate,
    acceleration_json,
    angle_key,
    finite_or_none,
    input_axes,
    note,
)
from gyrosoft.i18n import QT_TRANSLATE_NOOP, Message

MIN_DISTINCT_FOR_K2 = 3


@dataclass(frozen=True)
class StaticResidual:
    h_deg: float
    delta_deg: float
    input_g: float
    mean_v: float
    residual_v: float  # from the straight line
    visit: int


@dataclass(frozen=True)
class HysteresisPoint:
    h_deg: float
    delta_deg: float
    input_g: float
    difference_v: float  # second visit minus first


@dataclass(frozen=True)
class StaticResult:
    n_positions: int
    k0_v: Estimate
    k1_v_per_g: Estimate
    bias_g: Estimate
    k2_v_per_g2: Estimate | None  # from the quadratic fit, where the plan identifies it
    k2_over_k1_percent_per_g: Estimate | None
    nonlinearity_percent: float  # of full scale
    full_scale_v: float
    residual_std_v: float | None  # of the straight line (n − 2 degrees of freedom)
    residuals: tuple[StaticResidual, ...]
    hysteresis_percent: float | None  # of full scale, where positions were visited twice
    hysteresis: tuple[HysteresisPoint, ...]
    local_g_mps2: float
    notes: tuple[Message, ...]

    def to_json(self) -> dict[str, Any]:
        bias = acceleration_json(self.bias_g, self.local_g_mps2)
        return {
            "method": "static",
            "positions": self.n_positions,
            "K0_V": finite_or_none(self.k0_v.value),
            "K0_std_V": finite_or_none(self.k0_v.std),
            "K1_V_per_g": finite_or_none(self.k1_v_per_g.value),
            "K1_std_V_per_g": finite_or_none(self.k1_v_per_g.std),
            "bias_g": bias["value"],
            "bias_std_g": bias["std"],
            "bias_mg": bias["value_mg"],
            "bias_std_mg": bias["std_mg"],
            "bias_mps2": bias["value_mps2"],
            "bias_std_mps2": bias["std_mps2"],
            "K2_V_per_g2": None if self.k2_v_per_g2 is None else finite_or_none(self.k2_v_per_g2.value),
            "K2_std_V_per_g2": None if self.k2_v_per_g2 is None else finite_or_none(self.k2_v_per_g2.std),
            "K2_over_K1_percent_per_g": None
            if self.k2_over_k1_percent_per_g is None
            else finite_or_none(self.k2_over_k1_percent_per_g.value),
            "K2_over_K1_std_percent_per_g": None
            if self.k2_over_k1_percent_per_g is None
            else finite_or_none(self.k2_over_k1_percent_per_g.std),
            "nonlinearity_percent": finite_or_none(self.nonlinearity_percent),
            "full_scale_V": finite_or_none(self.full_scale_v),
            "residual_std_V": finite_or_none(self.residual_std_v),
            "hysteresis_percent": finite_or_none(self.hysteresis_percent),
            "residuals": [
                {
                    "h_deg": r.h_deg,
                    "delta_deg": r.delta_deg,
                    "input_g": r.input_g,
                    "U_V": r.mean_v,
                    "residual_V": r.residual_v,
                    "visit": r.visit,
                }
                for r in self.residuals
            ],
            "hysteresis": [
                {
                    "h_deg": p.h_deg,
                    "delta_deg": p.delta_deg,
                    "input_g": p.input_g,
                    "difference_V": p.difference_v,
                }
                for p in self.hysteresis
            ],
            "g_mps2": self.local_g_mps2,
            "notes": [m.english for m in self.notes],
            "note_messages": [m.to_json() for m in self.notes],
        }


def _fit(a: np.ndarray, u: np.ndarray, degree: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, int]:
    """Polynomial least squares (by QR, through lstsq): coefficients, their covariance, residuals, dof."""
    x = np.vander(a, degree + 1, increasing=True)
    coef, *_ = np.linalg.lstsq(x, u, rcond=None)
    resid = u - x @ coef
    dof = a.size - (degree + 1)
    s2 = float(resid @ resid) / dof if dof > 0 else math.nan
    r = np.linalg.qr(x, mode="r")
    rinv = np.linalg.inv(r)
    return coef, s2 * (rinv @ rinv.T), resid, dof


def _std(cov: np.ndarray, i: int) -> float | None:
    v = float(cov[i, i])
    return math.sqrt(v) if math.isfinite(v) else None


def static_characteristic(
    h_deg,
    delta_deg,
    u_v,
    *,
    visit=None,
    local_g_mps2: float = LAB_GRAVITY_MPS2,
) -> StaticResult:
    """The static characteristic from one mean output per position (visit).

    *visit* numbers the visits of the same angles (0 first, 1 the sweep back); None: all first.
    Raises CalibrationError with fewer than three positions or fewer than two distinct inputs.
    """
    h = np.asarray(h_deg, float)
    d = np.asarray(delta_deg, float)
    u = np.asarray(u_v, float)
    visits = np.zeros(u.size, int) if visit is None else np.asarray(visit, int)
    if u.size < 3:
        raise CalibrationError(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration", "The static characteristic needs at least 3 positions (got {n})."
                ),
                n=int(u.size),
            )
        )
    a, _, _ = input_axes(h, d)
    a = np.round(a, 12)  # positions at the same input are the same input, whatever the rounding
    distinct = np.unique(a).size
    if distinct < 2:
        raise CalibrationError(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration",
                    "All positions give the same input ({input:g} g): no characteristic to fit.",
                ),
                input=float(a[0]),
            )
        )
    notes: list[Message] = []
    coef, cov, resid, dof = _fit(a, u, 1)
    k0 = Estimate(float(coef[0]), _std(cov, 0))
    k1 = Estimate(float(coef[1]), _std(cov, 1))
    bias_value = k0.value / k1.value
    bias_std = None
    if k0.std is not None and k1.std is not None:
        grad = np.array([1 / k1.value, -k0.value / k1.value**2])
        bias_std = math.sqrt(float(grad @ cov @ grad))
    full_scale = abs(k1.value) * float(np.max(np.abs(a)))
    residual_std = math.sqrt(float(resid @ resid) / dof) if dof > 0 else None
    if dof == 1 or distinct == 2:
        notes.append(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration",
                    "Only {distinct} distinct inputs: the line's residuals say little about nonlinearity.",
                ),
                distinct=distinct,
            )
        )

    k2 = k2_over_k1 = None
    if distinct >= MIN_DISTINCT_FOR_K2 and u.size > 3:
        qcoef, qcov, _, _ = _fit(a, u, 2)
        k2 = Estimate(float(qcoef[2]), _std(qcov, 2))
        ratio = 100.0 * qcoef[2] / qcoef[1]
        ratio_std = None
        if k2.std is not None:
            grad = np.array([0.0, -ratio / qcoef[1], 100.0 / qcoef[1]])
            ratio_std = math.sqrt(float(grad @ qcov @ grad))
        k2_over_k1 = Estimate(float(ratio), ratio_std)
    else:
        notes.append(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration",
                    "K2 needs at least {needed} distinct inputs and 4 positions; this plan has {distinct} "
                    "and {n}.",
                ),
                needed=MIN_DISTINCT_FOR_K2,
                distinct=distinct,
                n=int(u.size),
            )
        )
    if np.unique(np.round(h, 6)).size > 1 or np.any(np.abs(np.sin(np.radians(d))) > 1e-9):
        notes.append(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration",
                    "Misalignment is not in this model: its share of each reading (−μ33·sin δ cos h − "
                    "μ34·sin h) shows in the residuals, the nonlinearity and K2; the least-squares "
                    "calibration separates it.",
                )
            )
        )

    first: dict[tuple[float, float], list[int]] = {}
    for i in range(u.size):
        first.setdefault(angle_key(h[i], d[i]), []).append(i)
    hysteresis = []
    for rows in first.values():
        by_visit = {int(visits[i]): i for i in rows}
        if len(rows) == 2 and set(by_visit) == {0, 1}:
            i0, i1 = by_visit[0], by_visit[1]
            hysteresis.append(HysteresisPoint(float(h[i0]), float(d[i0]), float(a[i0]), float(u[i1] - u[i0])))
    hysteresis_percent = None
    if len(hysteresis) >= 2:
        hysteresis_percent = 100.0 * max(abs(p.difference_v) for p in hysteresis) / full_scale
    return StaticResult(
        n_positions=int(u.size),
        k0_v=k0,
        k1_v_per_g=k1,
        bias_g=Estimate(bias_value, bias_std),
        k2_v_per_g2=k2,
        k2_over_k1_percent_per_g=k2_over_k1,
        nonlinearity_percent=100.0 * float(np.max(np.abs(resid))) / full_scale,
        full_scale_v=full_scale,
        residual_std_v=residual_std,
        residuals=tuple(
            StaticResidual(
                float(h[i]), float(d[i]), float(a[i]), float(u[i]), float(resid[i]), int(visits[i])
            )
            for i in range(u.size)
        ),
        hysteresis_percent=hysteresis_percent,
        hysteresis=tuple(hysteresis),
        local_g_mps2=local_g_mps2,
        notes=tuple(notes),
    )
