"""A full turn in N equal steps reduced by its Fourier coefficients (method notes §4).

Turning the table through θ = δ at one tilt h, the input axis sees a_z = c·cos θ and the cross
axis x sees a_x = −c·sin θ (c = cos h; the y axis a constant sin h). With U = K1·(K0 + a_z + K2·a_z²
+ K3·a_z³ + μ33·a_x + Kzx·a_z·a_x + Kxx·a_x² …) the harmonics of U(θ) are

    DC: K1·(K0 + (K2 + Kxx)·c²/2)       cos θ: K1·c·(1 + 3·K3·c²/4)      sin θ: −K1·μ33·c
    cos 2θ: K1·(K2 − Kxx)·c²/2          sin 2θ: −K1·Kzx·c²/2             cos 3θ: K1·K3·c³/4

(the method notes' table in the bench's axes: a_p there is −a_x here). One turn cannot separate
K0, K2 and Kxx: it gives K0 + (K2 + Kxx)c²/2 and K2 − Kxx. Equal steps make the harmonics
orthogonal, so the coefficients are the discrete Fourier sums; their uncertainties come from what
is left after harmonics 0…3 (N − 7 degrees of freedom), or from the readings when N = 7.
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
    finite_or_none,
    note,
)
from gyrosoft.i18n import QT_TRANSLATE_NOOP, Message

MIN_STEPS = 8  # the third harmonic needs 7 positions; 8 leave one to check the fit by
STEP_TOL_DEG = 1e-3
HARMONICS = ("C0", "C1", "S1", "C2", "S2", "C3", "S3")


@dataclass(frozen=True)
class FourierResult:
    n_positions: int
    h_deg: float
    coefficients_v: dict[str, Estimate]  # C0, C1, S1, C2, S2, C3, S3
    k1_v_per_g: Estimate
    dc_g: Estimate  # K0 + (K2 + Kxx)·c²/2
    mu33_rad: Estimate
    k2_minus_kxx_per_g: Estimate
    kzx_per_g: Estimate
    k3_per_g2: Estimate
    residual_std_v: float | None  # after harmonics 0…3
    residuals_v: tuple[float, ...]
    local_g_mps2: float
    notes: tuple[Message, ...]

    def to_json(self) -> dict[str, Any]:
        def pair(e: Estimate) -> dict[str, float | None]:
            return e.to_json()

        return {
            "method": "fourier",
            "positions": self.n_positions,
            "h_deg": self.h_deg,
            "coefficients_V": {k: pair(v) for k, v in self.coefficients_v.items()},
            "K1_V_per_g": pair(self.k1_v_per_g),
            "dc_g": acceleration_json(self.dc_g, self.local_g_mps2),
            "mu33_rad": pair(self.mu33_rad),
            "K2_minus_Kxx_per_g": pair(self.k2_minus_kxx_per_g),
            "Kzx_per_g": pair(self.kzx_per_g),
            "K3_per_g2": pair(self.k3_per_g2),
            "residual_std_V": finite_or_none(self.residual_std_v),
            "residuals_V": list(self.residuals_v),
            "g_mps2": self.local_g_mps2,
            "notes": [m.english for m in self.notes],
            "note_messages": [m.to_json() for m in self.notes],
        }


def _equal_steps(delta_deg: np.ndarray) -> np.ndarray:
    """θ of each position if the positions are N equal steps of a full turn, else raise."""
    n = delta_deg.size
    theta = np.mod(delta_deg, 360.0)
    ordered = np.sort(theta)
    steps = np.diff(np.append(ordered, ordered[0] + 360.0))
    if np.max(np.abs(steps - 360.0 / n)) > STEP_TOL_DEG:
        raise CalibrationError(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration",
                    "The Fourier reduction needs a full turn in equal steps: {n} positions should be "
                    "{step:g}° apart.",
                ),
                n=n,
                step=360.0 / n,
            )
        )
    return np.radians(theta)


def fourier_reduction(
    delta_deg, u_v, *, h_deg: float = 0.0, sem_v=None, local_g_mps2: float = LAB_GRAVITY_MPS2
) -> FourierResult:
    """Reduce one reading per position of a full turn (N ≥ 8 equal steps of δ at one tilt)."""
    d = np.atleast_1d(np.asarray(delta_deg, float))
    u = np.atleast_1d(np.asarray(u_v, float))
    if d.size < MIN_STEPS:
        raise CalibrationError(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration",
                    "The Fourier reduction needs at least {needed} positions of a full turn (got {n}).",
                ),
                needed=MIN_STEPS,
                n=int(d.size),
            )
        )
    theta = _equal_steps(d)
    c = math.cos(math.radians(h_deg))
    if c < 1e-6:
        raise CalibrationError(
            note(QT_TRANSLATE_NOOP("Calibration", "At h = 90° turning the table does not change the input."))
        )
    n = u.size
    x = np.column_stack(
        [np.ones(n)] + [f(k * theta) for k in (1, 2, 3) for f in (np.cos, np.sin)]
    )  # columns in HARMONICS order
    coef = (x.T @ u) / np.array([n] + [n / 2] * 6)  # orthogonal: the Fourier sums
    resid = u - x @ coef
    dof = n - 7
    notes: list[Message] = []
    if dof > 0:
        sigma = math.sqrt(float(resid @ resid) / dof)
    else:
        sem = None if sem_v is None else np.asarray(sem_v, float)
        sigma = (
            math.sqrt(float(np.mean(sem**2))) if sem is not None and np.all(np.isfinite(sem)) else math.nan
        )
    cov = np.diag([sigma**2 / n] + [2 * sigma**2 / n] * 6)
    coefficients = {
        name: Estimate(float(coef[i]), finite_or_none(math.sqrt(cov[i, i])))
        for i, name in enumerate(HARMONICS)
    }
    c0, c1, s1, c2, s2, c3, _ = coef
    k1 = (c1 - 3 * c3) / c

    def derived(value: float, grad: list[float]) -> Estimate:
        g = np.array(grad)
        return Estimate(float(value), finite_or_none(math.sqrt(float(g @ cov @ g))))

    # gradients with respect to (C0, C1, S1, C2, S2, C3, S3); K1 = (C1 − 3C3)/c
    dk1 = np.array([0, 1, 0, 0, 0, -3, 0]) / c

    def ratio(num: float, dnum: list[float], scale: float) -> Estimate:
        value = num / (k1 * scale)
        grad = np.array(dnum) / (k1 * scale) - value / k1 * dk1
        return derived(value, list(grad))

    if abs(k1) < 1e-12:
        raise CalibrationError(
            note(QT_TRANSLATE_NOOP("Calibration", "The output does not follow the turn: K1 is zero."))
        )
    if h_deg != 0:
        notes.append(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration",
                    "At h = {h:g}° the constant input sin h on the y axis adds its own terms to the "
                    "DC coefficient (and Kzy·sin h to the first harmonic).",
                ),
                h=h_deg,
            )
        )
    notes.append(
        note(
            QT_TRANSLATE_NOOP(
                "Calibration", "One turn gives K0 + (K2 + Kxx)·c²/2 and K2 − Kxx, not K0, K2 and Kxx apart."
            )
        )
    )
    return FourierResult(
        n_positions=n,
        h_deg=float(h_deg),
        coefficients_v=coefficients,
        k1_v_per_g=derived(k1, list(dk1)),
        dc_g=ratio(c0, [1, 0, 0, 0, 0, 0, 0], 1.0),
        mu33_rad=ratio(-s1, [0, 0, -1, 0, 0, 0, 0], c),
        k2_minus_kxx_per_g=ratio(2 * c2, [0, 0, 0, 2, 0, 0, 0], c * c),
        kzx_per_g=ratio(-2 * s2, [0, 0, 0, 0, -2, 0, 0], c * c),
        k3_per_g2=ratio(4 * c3, [0, 0, 0, 0, 0, 4, 0], c**3),
        residual_std_v=sigma if dof > 0 else None,
        residuals_v=tuple(float(r) for r in resid),
        local_g_mps2=local_g_mps2,
        notes=tuple(notes),
    )
