"""Least squares on the manual's model (task 15), by SVD, saying what the plan can determine.

The plan's analysis (:mod:`.plan`) says which functions of X = [Kz, Kz·δM, Kz·Δa, Kz·μ33, Kz·μ34 …]
are estimable; the fit is the minimum-norm solution X̂ = N⁺U, unique in every estimable function.
The reported parameters are K = Kz(1 + δM), and Δa, μ33, μ34 and the IEEE terms as ratios to K
(first order in the small terms). Uncertainties: σ̂²·N⁺N⁺ᵀ with σ̂² = RSS/(n − rank), propagated
to the ratios to first order.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy import stats

from gyrosoft.analysis.calibration.common import (
    LAB_GRAVITY_MPS2,
    CalibrationError,
    Estimate,
    acceleration_json,
    finite_or_none,
    note,
)
from gyrosoft.analysis.calibration.plan import (
    BASE,
    UNITS,
    PlanCheck,
    check_plan,
    design_matrix,
    parameter_functions,
    svd_of,
)
from gyrosoft.i18n import QT_TRANSLATE_NOOP, Message

OUTLIER_ALPHA = 0.05  # family-wise level of the outlier test (Bonferroni over the positions)


@dataclass(frozen=True)
class ParameterEstimate:
    """One reported parameter; value and std are None where the plan does not determine it."""

    name: str
    unit: str
    value: float | None
    std: float | None
    estimable: bool
    ci95: float | None  # half-width of the 95 % interval (Student's t on the residual dof)

    def to_json(self, local_g_mps2: float) -> dict[str, Any]:
        out: dict[str, Any] = {
            "value": finite_or_none(self.value),
            "std": finite_or_none(self.std),
            "estimable": self.estimable,
            "unit": self.unit,
            "ci95": finite_or_none(self.ci95),
        }
        if self.unit == "g":  # an error term: also in mg and m/s²
            for key, scale in (("mg", 1e3), ("mps2", local_g_mps2)):
                out[f"value_{key}"] = None if self.value is None else finite_or_none(self.value * scale)
                out[f"std_{key}"] = None if self.std is None else finite_or_none(self.std * scale)
        return out


@dataclass(frozen=True)
class Combination:
    """An estimable combination of parameters that are not estimable one by one."""

    name: str
    unit: str
    value: float
    std: float | None
    h_deg: float

    def to_json(self, local_g_mps2: float) -> dict[str, Any]:
        out: dict[str, Any] = {"name": self.name, "unit": self.unit, "h_deg": self.h_deg}
        out |= {"value": finite_or_none(self.value), "std": finite_or_none(self.std)}
        if self.unit == "g":
            out |= {k: v for k, v in acceleration_json(Estimate(self.value, self.std), local_g_mps2).items()}
        return out


@dataclass(frozen=True)
class Residual:
    h_deg: float
    delta_deg: float
    u_v: float
    fitted_v: float
    residual_v: float
    studentized: float | None  # externally studentized; None where the position fixes its own fit
    outlier: bool


@dataclass(frozen=True)
class LeastSquaresResult:
    plan: PlanCheck
    parameters: tuple[ParameterEstimate, ...]  # K, dM, da, mu33, mu34, then the terms
    combinations: tuple[Combination, ...]
    correlation_names: tuple[str, ...]
    correlation: tuple[tuple[float, ...], ...]
    residuals: tuple[Residual, ...]
    residual_rms_v: float
    sigma_v: float | None  # the σ̂ behind every uncertainty
    sigma_source: str | None  # "residuals", "readings" (no spare position) or None (not known)
    nominal_k_v_per_g: float | None
    local_g_mps2: float
    notes: tuple[Message, ...]

    def parameter(self, name: str) -> ParameterEstimate:
        return next(p for p in self.parameters if p.name == name)

    @property
    def outliers(self) -> tuple[int, ...]:
        return tuple(i for i, r in enumerate(self.residuals) if r.outlier)

    def to_json(self) -> dict[str, Any]:
        g = self.local_g_mps2
        return {
            "method": "least_squares",
            "positions": self.plan.n_positions,
            "rank": self.plan.rank,
            "columns": self.plan.n_columns,
            "condition_number": finite_or_none(self.plan.condition_number),
            "residual_dof": self.plan.residual_dof,
            "residual_rms_V": finite_or_none(self.residual_rms_v),
            "sigma_V": finite_or_none(self.sigma_v),
            "sigma_source": self.sigma_source,
            "parameters": {p.name: p.to_json(g) for p in self.parameters},
            "combinations": [c.to_json(g) for c in self.combinations],
            "confounded": [list(grp) for grp in self.plan.confounded],
            "identifiable_terms": list(self.plan.identifiable_terms),
            "correlation": {
                "names": list(self.correlation_names),
                "matrix": [list(r) for r in self.correlation],
            },
            "residuals": [
                {
                    "h_deg": r.h_deg,
                    "delta_deg": r.delta_deg,
                    "U_V": r.u_v,
                    "fitted_V": r.fitted_v,
                    "residual_V": r.residual_v,
                    "studentized": finite_or_none(r.studentized),
                    "outlier": r.outlier,
                }
                for r in self.residuals
            ],
            "outliers": [i + 1 for i in self.outliers],  # numbered from 1, as the residuals
            "nominal_K_V_per_g": self.nominal_k_v_per_g,
            "g_mps2": g,
            "notes": [m.english for m in self.notes],
            "note_messages": [m.to_json() for m in self.notes],
        }


def least_squares(
    h_deg,
    delta_deg,
    u_v,
    *,
    sem_v=None,
    terms: Sequence[str] = (),
    nominal_k_v_per_g: float | None = None,
    local_g_mps2: float = LAB_GRAVITY_MPS2,
) -> LeastSquaresResult:
    """Fit the manual's model (plus *terms*) to one mean output per position.

    *sem_v*, the standard error of each position's mean, is used only when no position is to
    spare (then the residuals cannot say how large the noise is) and to compare the residual
    scatter with the readings' own. Raises CalibrationError when no parameter can be determined.
    """
    h = np.atleast_1d(np.asarray(h_deg, float))
    d = np.atleast_1d(np.asarray(delta_deg, float))
    u = np.atleast_1d(np.asarray(u_v, float))
    if not (h.shape == d.shape == u.shape) or u.size == 0:
        raise CalibrationError(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration", "Least squares needs positions, each with h, δ and a reading."
                )
            )
        )
    if not np.all(np.isfinite(u)):
        raise CalibrationError(note(QT_TRANSLATE_NOOP("Calibration", "A reading is not a finite number.")))
    if nominal_k_v_per_g is not None and not (math.isfinite(nominal_k_v_per_g) and nominal_k_v_per_g != 0):
        raise CalibrationError(
            note(QT_TRANSLATE_NOOP("Calibration", "The nominal scale factor must be a non-zero number."))
        )
    plan = check_plan(h, d, terms, nominal_k_v_per_g)
    if not plan.estimable["K"]:
        raise CalibrationError(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration",
                    "These positions do not determine the scale factor K (cos δ cos h does not vary "
                    "independently of the other columns); no parameter can be given.",
                )
            )
        )
    n = design_matrix(h, d, plan.terms)
    svd = svd_of(n)
    r = svd.rank
    ur, sr, vr = svd.u[:, :r], svd.s[:r], svd.vt[:r].T
    x = vr @ ((ur.T @ u) / sr)  # the minimum-norm solution: unique in every estimable function
    fitted = n @ x
    resid = u - fitted
    dof = plan.residual_dof
    rss = float(resid @ resid)
    notes = list(plan.notes)
    sem = None if sem_v is None else np.atleast_1d(np.asarray(sem_v, float))
    pooled = (
        math.sqrt(float(np.mean(sem**2)))
        if sem is not None and sem.size and np.all(np.isfinite(sem))
        else None
    )
    if dof > 0:
        sigma, source = math.sqrt(rss / dof), "residuals"
        coverage = float(stats.t.ppf(0.975, dof))
        if pooled and dof >= 3 and sigma > 3 * pooled:
            notes.append(
                note(
                    QT_TRANSLATE_NOOP(
                        "Calibration",
                        "The residuals scatter {ratio:.1f} times more than the readings do: the model "
                        "misses something (angle errors, terms not modelled, a disturbed position).",
                    ),
                    ratio=sigma / pooled,
                )
            )
    elif pooled:
        sigma, source, coverage = pooled, "readings", 1.96
        notes.append(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration", "Uncertainties come from the readings' spread, as no position is to spare."
                )
            )
        )
    else:
        sigma, source, coverage = None, None, math.nan
    # Covariance of X (a generalised inverse: right for every estimable function)
    cov_x = (vr / sr**2) @ vr.T * (sigma**2 if sigma is not None else math.nan)

    funcs = parameter_functions((*BASE, *plan.terms), n.shape[1], plan.terms)
    k_vec = funcs["K"]
    k = float(k_vec @ x)
    params: list[ParameterEstimate] = []
    grads: dict[str, np.ndarray] = {}
    values: dict[str, float] = {}
    for name in (*BASE, *plan.terms):
        ok = plan.estimable[name]
        if not ok:
            params.append(ParameterEstimate(name, UNITS[name], None, None, False, None))
            continue
        if name == "K":
            value, grad = k, k_vec
        elif name == "dM":
            assert nominal_k_v_per_g is not None
            value, grad = k / nominal_k_v_per_g - 1.0, k_vec / nominal_k_v_per_g
        else:
            num = float(funcs[name] @ x)
            value, grad = num / k, funcs[name] / k - num / k**2 * k_vec
        std = math.sqrt(max(0.0, float(grad @ cov_x @ grad))) if sigma is not None else None
        params.append(
            ParameterEstimate(name, UNITS[name], value, std, True, None if std is None else coverage * std)
        )
        if name != "dM":
            grads[name], values[name] = grad, value
    names = tuple(grads)
    if sigma is not None and sigma > 0 and names:
        jac = np.array([grads[nm] for nm in names])
        cov = jac @ cov_x @ jac.T
        sd = np.sqrt(np.clip(np.diag(cov), 0, None))
        with np.errstate(invalid="ignore", divide="ignore"):
            corr = cov / np.outer(sd, sd)
        corr_rows = tuple(tuple(finite_or_none(v) for v in row) for row in corr)
    else:
        corr_rows = tuple(tuple(None for _ in names) for _ in names)

    combinations = []
    sin_h = np.unique(np.round(np.sin(np.radians(h)), 9))
    if ("da", "mu34") in plan.confounded and sin_h.size == 1:
        c = funcs["da"] - sin_h[0] * funcs["mu34"]
        num = float(c @ x)
        grad = c / k - num / k**2 * k_vec
        std = math.sqrt(max(0.0, float(grad @ cov_x @ grad))) if sigma is not None else None
        combinations.append(
            Combination("da - mu34*sin(h)", "g", num / k, std, float(np.degrees(np.arcsin(sin_h[0]))))
        )

    residuals = _residuals(h, d, u, fitted, resid, ur, dof, rss)
    if any(res.outlier for res in residuals):
        notes.append(
            note(
                QT_TRANSLATE_NOOP(
                    "Calibration",
                    "Positions at (h, δ) = {positions} stand out from the fit (externally studentized "
                    "residual beyond the 5 % Bonferroni limit): measure them again.",
                ),
                positions=", ".join(f"({r.h_deg:g}°, {r.delta_deg:g}°)" for r in residuals if r.outlier),
            )
        )
    return LeastSquaresResult(
        plan=plan,
        parameters=tuple(params),
        combinations=tuple(combinations),
        correlation_names=names,
        correlation=corr_rows,
        residuals=residuals,
        residual_rms_v=math.sqrt(rss / u.size),
        sigma_v=sigma,
        sigma_source=source,
        nominal_k_v_per_g=nominal_k_v_per_g,
        local_g_mps2=local_g_mps2,
        notes=tuple(notes),
    )


def _residuals(h, d, u, fitted, resid, ur, dof: int, rss: float) -> tuple[Residual, ...]:
    """Residuals with externally studentized values and the outlier test (Bonferroni, t on dof − 1)."""
    leverage = np.sum(ur**2, axis=1)
    limit = float(stats.t.ppf(1 - OUTLIER_ALPHA / (2 * u.size), dof - 1)) if dof >= 2 else math.inf
    out = []
    for i in range(u.size):
        t = None
        if dof >= 2 and leverage[i] < 1 - 1e-9:
            e2 = resid[i] ** 2 / (1 - leverage[i])
            s2 = (rss - e2) / (dof - 1)
            if s2 > 0:
                t = float(resid[i] / math.sqrt(s2 * (1 - leverage[i])))
        out.append(
            Residual(
                float(h[i]),
                float(d[i]),
                float(u[i]),
                float(fitted[i]),
                float(resid[i]),
                t,
                t is not None and abs(t) > limit,
            )
        )
    return tuple(out)
