"""What the tab shows of a calibration, method by method: the parameter rows (value, uncertainty,
unit, the same in mg and m/s² for errors, the verdict), a summary line, the residuals per
position and the points and line of the characteristic U(a)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from PySide6.QtCore import QObject

from gyrosoft.analysis.calibration.common import Estimate, angle_key, input_axes
from gyrosoft.analysis.calibration.factory import FactoryResult
from gyrosoft.analysis.calibration.fourier import FourierResult
from gyrosoft.analysis.calibration.least_squares import LeastSquaresResult
from gyrosoft.analysis.calibration.plan import SYMBOLS, PlanCheck
from gyrosoft.analysis.calibration.static_fit import StaticResult
from gyrosoft.studies.calibration import CalibrationRun
from gyrosoft.ui.language import fill
from gyrosoft.ui.tabs.calibration.texts import number, pm, translated, uncertainty, verdict


@dataclass(frozen=True)
class Row:
    quantity: str
    value: str
    std: str
    unit: str
    mg: str = ""
    mps2: str = ""
    status: str = ""

    def cells(self) -> list[str]:
        return [self.quantity, self.value, self.std, self.unit, self.mg, self.mps2, self.status]


@dataclass(frozen=True)
class Residuals:
    position: np.ndarray  # the run's position numbers, from 1
    residual_mv: np.ndarray
    outlier: np.ndarray  # bool
    band_mv: float | None  # ±2σ
    headers: tuple[str, ...]
    rows: list[list[str]]


@dataclass(frozen=True)
class Characteristic:
    input_g: np.ndarray  # measured points
    output_v: np.ndarray
    line_g: np.ndarray  # the fitted line
    line_v: np.ndarray


def _mv(volts: float | None) -> Estimate | None:
    return None if volts is None else Estimate(volts * 1e3, None)


def _maybe(x: float | None) -> Estimate | None:
    return None if x is None else Estimate(x, None)


def _merged(run: CalibrationRun) -> list[tuple[int, float, float, float]]:
    """(first position index, h, δ, mean U) per distinct angles, as the Fourier reduction reads them."""
    groups: dict[tuple[float, float], list] = {}
    for i in run.used:
        p = run.positions[i]
        key = angle_key(p.h_deg, p.delta_deg)
        groups.setdefault(key, [i, []])[1].extend(p.readings_v)
    return [(i, k[0], k[1], float(np.mean(v))) for k, (i, v) in groups.items()]


class ResultText(QObject):
    """The words and tables of a result (a QObject so that its strings are translated as the tab's)."""

    def headers(self) -> list[str]:
        return [
            self.tr("Quantity"),
            self.tr("Value"),
            self.tr("± 1σ"),
            self.tr("Unit"),
            "mg",
            "m/s²",
            self.tr("Verdict / 95 % interval"),
        ]

    def _row(
        self, quantity: str, e: Estimate | None, unit: str, g: float | None = None, status: str = ""
    ) -> Row:
        if e is None or e.value is None or not math.isfinite(e.value):
            return Row(quantity, self.tr("not determined"), "", unit, status=status)
        std = e.std if e.std is not None and math.isfinite(e.std) else None
        mg = mps2 = ""
        if g is not None:  # an error in g: also in mg and m/s²
            mg = pm(e.value * 1e3, None if std is None else std * 1e3)
            mps2 = pm(e.value * g, None if std is None else std * g)
        return Row(quantity, number(e.value, std), uncertainty(e.value, std), unit, mg, mps2, status)

    def rows(self, run: CalibrationRun) -> list[Row]:
        r = run.result
        g = r.local_g_mps2
        if isinstance(r, FactoryResult):
            out = [
                self._row(fill(self.tr("U{0} (δ = {1:g}°)"), i + 1, d), e, "V")
                for i, (e, d) in enumerate(zip(r.u_v, (0, 180, 90, 270), strict=True))
            ]
            out.append(self._row("Ku", r.ku_v_per_g, "V/g"))
            if r.ki_a_per_g is not None:
                ki = r.ki_a_per_g.scaled(1e3)
                out.append(self._row("Ki", ki, "mA/g", status=f"{verdict(r.scale_verdict)} (1 mA/g ± 15 %)"))
            out.append(self._row("U0", r.u0_v, "V"))
            out.append(self._row("A0", r.a0_g, "g", g, f"{verdict(r.bias_verdict)} (≤ 20 mg)"))
            out.append(self._row("H1", r.h1_percent, "%"))
            out.append(self._row("H2", r.h2_percent, "%"))
            out.append(
                self._row("H", r.h_percent, "%", status=f"{verdict(r.nonlinearity_verdict)} (≤ 0.1 %)")
            )
            return out
        if isinstance(r, StaticResult):
            out = [
                self._row("K0", r.k0_v, "V"),
                self._row("K1", r.k1_v_per_g, "V/g"),
                self._row(self.tr("bias K0/K1"), r.bias_g, "g", g),
                self._row("K2", r.k2_v_per_g2, "V/g²"),
                self._row("K2/K1", r.k2_over_k1_percent_per_g, "%/g"),
                self._row(
                    self.tr("nonlinearity"),
                    Estimate(r.nonlinearity_percent, None),
                    self.tr("% of full scale"),
                ),
                self._row(self.tr("residual std"), _mv(r.residual_std_v), "mV"),
                self._row(self.tr("hysteresis"), _maybe(r.hysteresis_percent), self.tr("% of full scale")),
            ]
            return out
        if isinstance(r, FourierResult):
            return [
                self._row("K1", r.k1_v_per_g, "V/g"),
                self._row("K0 + (K2 + Kxx)·cos²h/2", r.dc_g, "g", g),
                self._row("μ33", r.mu33_rad, "rad"),
                self._row("K2 − Kxx", r.k2_minus_kxx_per_g, "1/g"),
                self._row("Kzx", r.kzx_per_g, "1/g"),
                self._row("K3", r.k3_per_g2, "1/g²"),
                self._row(self.tr("residual std"), _mv(r.residual_std_v), "mV"),
            ]
        assert isinstance(r, LeastSquaresResult)
        out = []
        for p in r.parameters:
            name = SYMBOLS.get(p.name, p.name)
            if not p.estimable:
                out.append(Row(name, self.tr("not determined"), "", p.unit, status=self.tr("not estimable")))
                continue
            status = fill(self.tr("95 %: ± {0}"), uncertainty(p.value, p.ci95)) if p.ci95 is not None else ""
            out.append(
                self._row(name, Estimate(p.value, p.std), p.unit, g if p.unit == "g" else None, status)
            )
        for c in r.combinations:
            label = fill(self.tr("Δa − μ34·sin h (h = {0:g}°)"), c.h_deg)
            out.append(self._row(label, Estimate(c.value, c.std), c.unit, g if c.unit == "g" else None))
        return out

    def summary(self, run: CalibrationRun) -> str:
        r = run.result
        n = len(run.used)
        if isinstance(r, FactoryResult):
            return fill(
                self.tr("Factory method on positions 1–4: Ku = {0}; A0 = {1} ({2}); H = {3} ({4})."),
                pm(r.ku_v_per_g.value, r.ku_v_per_g.std, "V/g"),
                pm(r.a0_g.value * 1e3, (r.a0_g.std or 0) * 1e3 or None, "mg"),
                verdict(r.bias_verdict),
                pm(r.h_percent.value, r.h_percent.std, "%"),
                verdict(r.nonlinearity_verdict),
            )
        if isinstance(r, StaticResult):
            return fill(
                self.tr(
                    "Static characteristic, {0} positions: K1 = {1}; bias = {2}; "
                    "nonlinearity {3} % of full scale."
                ),
                n,
                pm(r.k1_v_per_g.value, r.k1_v_per_g.std, "V/g"),
                pm(r.bias_g.value * 1e3, (r.bias_g.std or 0) * 1e3 or None, "mg"),
                number(r.nonlinearity_percent, None),
            )
        if isinstance(r, FourierResult):
            return fill(
                self.tr("Full turn, {0} positions at h = {1:g}°: K1 = {2}; μ33 = {3}."),
                n,
                r.h_deg,
                pm(r.k1_v_per_g.value, r.k1_v_per_g.std, "V/g"),
                pm(r.mu33_rad.value, r.mu33_rad.std, "rad"),
            )
        assert isinstance(r, LeastSquaresResult)
        cond = r.plan.condition_number
        sigma = {
            "residuals": self.tr("from the residuals"),
            "readings": self.tr("from the readings' spread"),
        }.get(r.sigma_source or "", self.tr("unknown"))
        return fill(
            self.tr(
                "Least squares, {0} positions: rank {1} of {2} columns, condition number {3}; "
                "residual rms {4} mV; σ {5}."
            ),
            n,
            r.plan.rank,
            r.plan.n_columns,
            f"{cond:.3g}" if cond is not None else "—",
            f"{r.residual_rms_v * 1e3:.3g}",
            sigma,
        )

    def plan_check(self, check: PlanCheck) -> str:
        """What a plan determines of the manual's model, in sentences (before or after measuring)."""
        names = {**SYMBOLS}
        known = [names.get(k, k) for k, ok in check.estimable.items() if ok]
        unknown = [names.get(k, k) for k, ok in check.estimable.items() if not ok]
        cond = "—" if check.condition_number is None else number(check.condition_number, None)
        lines = [
            fill(
                self.tr("{0} positions: rank {1} of {2} columns, condition number {3}, {4} to spare."),
                check.n_positions,
                check.rank,
                check.n_columns,
                cond,
                max(0, check.residual_dof),
            ),
            fill(self.tr("Determined: {0}."), ", ".join(known) or self.tr("nothing")),
        ]
        if unknown:
            lines.append(fill(self.tr("Not determined: {0}."), ", ".join(unknown)))
        lines += [f"• {translated(m)}" for m in check.notes]
        if check.identifiable_terms:
            lines.append(fill(self.tr("The plan also identifies: {0}."), ", ".join(check.identifiable_terms)))
        return "\n".join(lines)

    def notes(self, run: CalibrationRun) -> list[str]:
        """The run's notes on positions, then the method's (why a parameter is not determined …)."""
        return [translated(m) for m in (*run.notes, *run.result.notes)]

    def correlation(self, run: CalibrationRun) -> tuple[list[str], list[list[str]]]:
        r = run.result
        if not isinstance(r, LeastSquaresResult):
            return [], []
        names = [SYMBOLS.get(n, n) for n in r.correlation_names]
        return names, [["—" if v is None else f"{v:+.3f}" for v in row] for row in r.correlation]

    def residuals(self, run: CalibrationRun) -> Residuals:
        r = run.result
        numbers = np.array([i + 1 for i in run.used], float)
        if isinstance(r, LeastSquaresResult):
            res = np.array([x.residual_v for x in r.residuals]) * 1e3
            out = np.array([x.outlier for x in r.residuals], bool)
            band = None if r.sigma_v is None else 2e3 * r.sigma_v
            head = (
                "#",
                "h, °",
                "δ, °",
                "U, V",
                self.tr("fitted, V"),
                self.tr("residual, mV"),
                self.tr("studentized"),
                self.tr("outlier"),
            )
            table = [
                [
                    f"{int(k)}",
                    f"{x.h_deg:g}",
                    f"{x.delta_deg:g}",
                    f"{x.u_v:.6f}",
                    f"{x.fitted_v:.6f}",
                    f"{x.residual_v * 1e3:.3f}",
                    "—" if x.studentized is None else f"{x.studentized:+.2f}",
                    self.tr("yes") if x.outlier else "",
                ]
                for k, x in zip(numbers, r.residuals, strict=True)
            ]
            return Residuals(numbers, res, out, band, head, table)
        if isinstance(r, StaticResult):
            res = np.array([x.residual_v for x in r.residuals]) * 1e3
            band = None if r.residual_std_v is None else 2e3 * r.residual_std_v
            head = ("#", "h, °", "δ, °", self.tr("a, g"), "U, V", self.tr("residual, mV"), self.tr("visit"))
            table = [
                [
                    f"{int(k)}",
                    f"{x.h_deg:g}",
                    f"{x.delta_deg:g}",
                    f"{x.input_g:.6f}",
                    f"{x.mean_v:.6f}",
                    f"{x.residual_v * 1e3:.3f}",
                    str(x.visit + 1),
                ]
                for k, x in zip(numbers, r.residuals, strict=True)
            ]
            return Residuals(numbers, res, np.zeros(res.size, bool), band, head, table)
        points = _merged(run)
        if isinstance(r, FourierResult):
            res = np.array(r.residuals_v) * 1e3
            band = None if r.residual_std_v is None else 2e3 * r.residual_std_v
            firsts = np.array([k + 1 for k, *_ in points], float)
            head = ("#", "h, °", "δ, °", "U, V", self.tr("residual, mV"))
            table = [
                [f"{k + 1}", f"{h:g}", f"{d:g}", f"{u:.6f}", f"{x:.3f}"]
                for (k, h, d, u), x in zip(points, res, strict=True)
            ]
            return Residuals(firsts, res, np.zeros(res.size, bool), band, head, table)
        assert isinstance(r, FactoryResult)
        a = np.array([1.0, -1.0, 0.0, 0.0])
        u = np.array([e.value for e in r.u_v])
        res = (u - (r.u0_v.value + r.ku_v_per_g.value * a)) * 1e3
        head = (self.tr("position"), "a, g", "U, V", self.tr("from U0 + Ku·a, mV"))
        table = [[str(i + 1), f"{a[i]:g}", f"{u[i]:.6f}", f"{res[i]:.3f}"] for i in range(4)]
        return Residuals(np.arange(1.0, 5.0), res, np.zeros(4, bool), None, head, table)

    def characteristic(self, run: CalibrationRun) -> Characteristic:
        r = run.result
        if isinstance(r, FactoryResult):
            a = np.array([1.0, -1.0, 0.0, 0.0])
            u = np.array([e.value for e in r.u_v])
            offset, scale = r.u0_v.value, r.ku_v_per_g.value
        elif isinstance(r, StaticResult):
            a = np.array([x.input_g for x in r.residuals])
            u = np.array([x.mean_v for x in r.residuals])
            offset, scale = r.k0_v.value, r.k1_v_per_g.value
        elif isinstance(r, FourierResult):
            points = _merged(run)
            a = input_axes(np.array([p[1] for p in points]), np.array([p[2] for p in points]))[0]
            u = np.array([p[3] for p in points])
            scale = r.k1_v_per_g.value
            offset = scale * r.dc_g.value
        else:
            h = np.array([x.h_deg for x in r.residuals])
            d = np.array([x.delta_deg for x in r.residuals])
            a = input_axes(h, d)[0]
            u = np.array([x.u_v for x in r.residuals])
            k, da = r.parameter("K"), r.parameter("da")
            scale = k.value if k.value is not None else math.nan
            bias = da.value if da.value is not None else (r.combinations[0].value if r.combinations else 0.0)
            offset = scale * bias
        span = np.array([min(-1.0, float(np.min(a))), max(1.0, float(np.max(a)))])
        return Characteristic(a, u, span, offset + scale * span)
