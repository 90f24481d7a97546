"""From positions to a calibration result: one entry point for the tab, the CLI and the report.

``run(positions, params)`` picks the method by the type of *params*, chooses the positions that
method reads (the factory method its four; the others every included position), and returns a
:class:`CalibrationRun` with the result and notes on the positions left out or flagged. It is
quick (the loading of positions is the slow part), but honours *progress* and *cancel* like all
long work, so the window can run it in its job runner as positions arrive.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict, dataclass
from typing import Any

from gyrosoft.analysis.calibration.common import (
    LAB_GRAVITY_MPS2,
    CalibrationError,
    angle_key,
    note,
)
from gyrosoft.analysis.calibration.factory import FACTORY_POSITIONS, FactoryResult, factory_method
from gyrosoft.analysis.calibration.fourier import FourierResult, fourier_reduction
from gyrosoft.analysis.calibration.least_squares import LeastSquaresResult, least_squares
from gyrosoft.analysis.calibration.static_fit import StaticResult, static_characteristic
from gyrosoft.i18n import QT_TRANSLATE_NOOP, Message
from gyrosoft.studies.positions import Position
from gyrosoft.studies.progress import Cancel, Progress, check


@dataclass(frozen=True)
class FactoryParams:
    resistance_ohm: float | None = None
    local_g_mps2: float = LAB_GRAVITY_MPS2


@dataclass(frozen=True)
class StaticParams:
    local_g_mps2: float = LAB_GRAVITY_MPS2


@dataclass(frozen=True)
class LeastSquaresParams:
    terms: tuple[str, ...] = ()
    nominal_k_v_per_g: float | None = None
    local_g_mps2: float = LAB_GRAVITY_MPS2


@dataclass(frozen=True)
class FourierParams:
    local_g_mps2: float = LAB_GRAVITY_MPS2


Params = FactoryParams | StaticParams | LeastSquaresParams | FourierParams
Result = FactoryResult | StaticResult | LeastSquaresResult | FourierResult
METHODS: dict[type, str] = {
    FactoryParams: "factory",
    StaticParams: "static",
    LeastSquaresParams: "least_squares",
    FourierParams: "fourier",
}
PARAMS_OF = {name: cls for cls, name in METHODS.items()}


def params_to_json(params: Params) -> dict[str, Any]:
    data = asdict(params)
    if "terms" in data:
        data["terms"] = list(data["terms"])
    return {"method": METHODS[type(params)], **data}


def params_from_json(data: dict[str, Any]) -> Params:
    fields = {k: v for k, v in data.items() if k != "method"}
    if "terms" in fields:
        fields["terms"] = tuple(fields["terms"])
    return PARAMS_OF[data["method"]](**fields)


@dataclass(frozen=True)
class CalibrationRun:
    method: str
    params: Params
    positions: tuple[Position, ...]  # as given, in order
    used: tuple[int, ...]  # which of them the method read
    result: Result
    notes: tuple[Message, ...]  # about the positions: left out, flagged

    def to_json(self) -> dict[str, Any]:
        out = self.result.to_json()
        out["positions_used"] = [i + 1 for i in self.used]
        if "outliers" in out:  # the fit numbers the positions it read; the run, those it was given
            out["outliers"] = [self.used[i - 1] + 1 for i in out["outliers"]]
        out["positions_flagged"] = [
            {"position": i + 1, "h_deg": p.h_deg, "delta_deg": p.delta_deg, "flags": list(p.flags)}
            for i, p in enumerate(self.positions)
            if p.flags
        ]
        out["notes"] = [m.english for m in self.notes] + out["notes"]
        out["note_messages"] = [m.to_json() for m in self.notes] + out["note_messages"]
        return out


def _position_notes(positions: Sequence[Position], used: Sequence[int]) -> list[Message]:
    notes = []
    for i, p in enumerate(positions):
        where = {"number": i + 1, "h": p.h_deg, "delta": p.delta_deg}
        if not p.included:
            reason = (
                note(
                    QT_TRANSLATE_NOOP(
                        "Calibration",
                        "Position {number} (h = {h:g}°, δ = {delta:g}°): codes clipped, left out.",
                    ),
                    **where,
                )
                if p.clipped_samples
                else note(
                    QT_TRANSLATE_NOOP(
                        "Calibration", "Position {number} (h = {h:g}°, δ = {delta:g}°): left out."
                    ),
                    **where,
                )
            )
            notes.append(reason)
            continue
        if i not in used:
            continue
        if p.lost_samples:
            notes.append(
                note(
                    QT_TRANSLATE_NOOP(
                        "Calibration",
                        "Position {number} (h = {h:g}°, δ = {delta:g}°): {lost} samples were lost.",
                    ),
                    lost=p.lost_samples,
                    **where,
                )
            )
        if p.high_spread:
            notes.append(
                note(
                    QT_TRANSLATE_NOOP(
                        "Calibration",
                        "Position {number} (h = {h:g}°, δ = {delta:g}°): its spread is far above the "
                        "others'; measure it again.",
                    ),
                    **where,
                )
            )
    return notes


def _need(used: Sequence[int], minimum: int) -> None:
    if len(used) < minimum:
        raise CalibrationError(
            note(
                QT_TRANSLATE_NOOP("Calibration", "Too few positions: {n} usable, at least {needed} needed."),
                n=len(used),
                needed=minimum,
            )
        )


def _merged_by_angle(
    positions: Sequence[Position], used: Sequence[int]
) -> dict[tuple[float, float], list[float]]:
    readings: dict[tuple[float, float], list[float]] = {}
    for i in used:
        p = positions[i]
        readings.setdefault(angle_key(p.h_deg, p.delta_deg), []).extend(p.readings_v)
    return readings


def run(
    positions: Sequence[Position],
    params: Params,
    progress: Progress | None = None,
    cancel: Cancel | None = None,
) -> CalibrationRun:
    """The calibration of *params*' method on *positions*. Raises CalibrationError (with a
    translatable message) for input that cannot give a result, Cancelled when cancelled."""
    check(cancel)
    positions = tuple(positions)
    included = [i for i, p in enumerate(positions) if p.included]
    method = METHODS[type(params)]
    if isinstance(params, FactoryParams):
        keys = [angle_key(*a) for a in FACTORY_POSITIONS]
        used = [i for i in included if angle_key(positions[i].h_deg, positions[i].delta_deg) in keys]
        readings = _merged_by_angle(positions, used)
        missing = [n for n, k in enumerate(keys, start=1) if k not in readings]
        if missing:
            raise CalibrationError(
                note(
                    QT_TRANSLATE_NOOP(
                        "Calibration",
                        "The factory method needs positions 1–4 (h = 0°; δ = 0°, 180°, 90°, 270°); "
                        "missing: {missing}.",
                    ),
                    missing=", ".join(map(str, missing)),
                )
            )
        result: Result = factory_method(
            *(readings[k] for k in keys),
            resistance_ohm=params.resistance_ohm,
            local_g_mps2=params.local_g_mps2,
        )
    elif isinstance(params, FourierParams):
        used = included
        _need(used, 8)
        readings = _merged_by_angle(positions, used)
        tilts = {k[0] for k in readings}
        if len(tilts) > 1:
            raise CalibrationError(
                note(
                    QT_TRANSLATE_NOOP(
                        "Calibration", "The Fourier reduction needs every position at one tilt h."
                    )
                )
            )
        keys = list(readings)
        result = fourier_reduction(
            [k[1] for k in keys],
            [sum(v) / len(v) for v in readings.values()],
            h_deg=keys[0][0],
            local_g_mps2=params.local_g_mps2,
        )
    else:
        used = included
        chosen = [positions[i] for i in used]
        h = [p.h_deg for p in chosen]
        d = [p.delta_deg for p in chosen]
        u = [p.mean_v for p in chosen]
        if isinstance(params, StaticParams):
            result = static_characteristic(
                h, d, u, visit=[p.visit for p in chosen], local_g_mps2=params.local_g_mps2
            )
        else:
            _need(used, 2)
            if len({angle_key(a, b) for a, b in zip(h, d, strict=True)}) < 2:
                raise CalibrationError(
                    note(
                        QT_TRANSLATE_NOOP(
                            "Calibration",
                            "All positions are at the same angles: there is nothing to calibrate by.",
                        )
                    )
                )
            result = least_squares(
                h,
                d,
                u,
                sem_v=[p.sem_v for p in chosen],
                terms=params.terms,
                nominal_k_v_per_g=params.nominal_k_v_per_g,
                local_g_mps2=params.local_g_mps2,
            )
    if progress is not None:
        progress(1.0)
    return CalibrationRun(
        method, params, positions, tuple(used), result, tuple(_position_notes(positions, used))
    )
