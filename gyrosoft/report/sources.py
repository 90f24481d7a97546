"""What a session holds for its report: the bench and sensor, and every task's result as JSON.

A result the tabs (or ``--save``) stored is used as stored, the newest of its kind; where none
is, it is computed from the recordings as the headless commands would: the factory method on
the four positions found by their angles, the static characteristic and least squares on every
position, the frequency check on the recordings that carry a generator frequency, and the noise
analyses on the longest other recording. A task the data cannot give is left out.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from gyrosoft.analysis.calibration.common import LAB_GRAVITY_MPS2, CalibrationError
from gyrosoft.analysis.noise.problems import NoiseError
from gyrosoft.analysis.noise.stats import Units
from gyrosoft.storage.analyses import analyses
from gyrosoft.storage.session import Session
from gyrosoft.studies.bandwidth import inputs_from_session, run_bandwidth
from gyrosoft.studies.calibration import FactoryParams, LeastSquaresParams, StaticParams, run
from gyrosoft.studies.noise import NoiseParams, NoiseResult, simulated_component
from gyrosoft.studies.noise import run as run_noise
from gyrosoft.studies.noise_store import stored_noise
from gyrosoft.studies.positions import positions_from_session
from gyrosoft.studies.progress import check
from gyrosoft.studies.store import BANDWIDTH, CALIBRATION

MIN_NOISE_SAMPLES = 256  # fewer give no useful spectrum or Allan deviation


@dataclass(frozen=True)
class Recorded:
    """One recording's line on the title page."""

    name: str
    started_utc: str
    seconds: float
    sample_rate_hz: float
    channels: int


@dataclass(frozen=True)
class Bench:
    serial: str
    operator: str
    date_utc: str  # of the first recording
    local_g_mps2: float
    gain: float | None
    vmin_v: float | None
    vmax_v: float | None
    step_ms: float | None
    points: int | None
    device: str
    identification: dict[str, Any]
    recordings: tuple[Recorded, ...]


@dataclass(frozen=True)
class TaskResult:
    """A result as its command's JSON, and where it came from (``stored`` under *name*, or
    ``computed`` from the recordings)."""

    json: dict[str, Any]
    origin: str
    name: str = ""


@dataclass(frozen=True)
class Simulated:
    """The shaping filter's output overlaid on the measured ACF and PSD."""

    acf_lag_s: np.ndarray
    acf_v2: np.ndarray
    psd_f_hz: np.ndarray
    psd_v2_per_hz: np.ndarray


@dataclass(frozen=True)
class ReportData:
    file_name: str
    bench: Bench
    factory: TaskResult | None = None
    static: TaskResult | None = None
    least_squares: TaskResult | None = None
    bandwidth: TaskResult | None = None
    noise: TaskResult | None = None  # the noise result's JSON with its curves
    simulated: Simulated | None = None
    scale_v_per_g: float | None = None  # for the figures in g and m/s²
    notes: tuple[str, ...] = field(default_factory=tuple)


def _bench(session: Session) -> Bench:
    summaries = session.recordings()
    first = summaries[0] if summaries else None
    gain = vmin = vmax = step = points = None
    device, ident = "", {}
    if first is not None:
        rec = session.recording(first.id)
        s = rec.info.settings
        gain, vmin, vmax, step, points = s.gain, s.vmin, s.vmax, s.step_ms, s.points
        device, ident = rec.info.device.description, dict(rec.info.device.identification)

    def joined(values) -> str:
        return ", ".join(dict.fromkeys(v for v in values if v))

    return Bench(
        serial=joined(s.sensor_serial for s in summaries),
        operator=joined(s.operator for s in summaries),
        date_utc=first.started_utc if first else "",
        local_g_mps2=LAB_GRAVITY_MPS2,
        gain=gain,
        vmin_v=vmin,
        vmax_v=vmax,
        step_ms=step,
        points=points,
        device=device,
        identification=ident,
        recordings=tuple(
            Recorded(s.name, s.started_utc, s.duration_s, s.sample_rate_hz, s.channels) for s in summaries
        ),
    )


def _stored_calibrations(session: Session) -> dict[str, TaskResult]:
    """The newest stored result of each method."""
    out: dict[str, TaskResult] = {}
    for stored in analyses(session, CALIBRATION):
        out[stored.result.get("method", "")] = TaskResult(stored.result, "stored", stored.name)
    return out


def _try(compute: Callable[[], dict[str, Any]]) -> TaskResult | None:
    try:
        return TaskResult(compute(), "computed")
    except CalibrationError:
        return None


def _scale(*results: TaskResult | None) -> float | None:
    """The scale factor, V/g, from the first calibration that gives one."""
    keys = ("Ku_V_per_g", "K1_V_per_g")
    for r in results:
        if r is None:
            continue
        for key in keys:
            if isinstance(r.json.get(key), (int, float)):
                return float(r.json[key])
        k = r.json.get("parameters", {}).get("K", {}).get("value")
        if isinstance(k, (int, float)):
            return float(k)
    return None


def _noise_recording(session: Session, exclude: set[int], channel: int) -> int | None:
    """The longest recording that is not a frequency-check input: the record at one position."""
    candidates = [
        s
        for s in session.recordings()
        if s.id not in exclude and s.channels > channel and s.n_samples >= MIN_NOISE_SAMPLES
    ]
    return max(candidates, key=lambda s: s.n_samples).id if candidates else None


def _simulated(result: NoiseResult) -> Simulated | None:
    try:
        sim = simulated_component(result, seed=0)
    except NoiseError:
        return None
    return Simulated(sim.acf.lags_s, sim.acf.biased_v2, sim.welch.frequency_hz, sim.welch.psd_v2_per_hz)


def report_data(
    session: Session,
    channel: int = 0,
    progress: Callable[[float], None] | None = None,
    cancel: Callable[[], bool] | None = None,
) -> ReportData:
    """Everything the report shows of *session*'s *channel*. Raises Cancelled when cancelled."""
    bench = _bench(session)
    stored = _stored_calibrations(session)
    stored_bw = analyses(session, BANDWIDTH)
    if stored_bw:
        bandwidth = TaskResult(stored_bw[-1].result, "stored", stored_bw[-1].name)
        bw_ids = set(stored_bw[-1].recording_ids)
    else:
        # its notes name every recording without a generator frequency: not news in a report
        inputs, _ = inputs_from_session(session, channel=channel)
        bw_ids = {i.recording_id for i in inputs if i.recording_id is not None}
        bandwidth = _try(lambda: run_bandwidth(inputs).to_json()) if len(inputs) >= 2 else None
    check(cancel)
    if progress:
        progress(0.2)
    ids = [s.id for s in session.recordings() if s.id not in bw_ids]
    missing = [m for m in ("factory", "static", "least_squares") if m not in stored]
    positions = positions_from_session(session, ids, channel=channel).positions if missing and ids else ()
    g = next((r.json["g_mps2"] for r in stored.values() if "g_mps2" in r.json), bench.local_g_mps2)
    params = {
        "factory": FactoryParams(local_g_mps2=g),
        "static": StaticParams(local_g_mps2=g),
        "least_squares": LeastSquaresParams(local_g_mps2=g),
    }
    results = {}
    for method, p in params.items():
        results[method] = stored.get(method) or (
            _try(lambda p=p: run(positions, p).to_json()) if positions else None
        )
    check(cancel)
    if progress:
        progress(0.5)
    scale = _scale(results["factory"], results["static"], results["least_squares"])
    noise, simulated = _noise(session, bw_ids, channel, scale, g)
    if progress:
        progress(1.0)
    return ReportData(
        file_name=session.path.name,
        bench=Bench(**{**bench.__dict__, "local_g_mps2": g}),
        factory=results["factory"],
        static=results["static"],
        least_squares=results["least_squares"],
        bandwidth=bandwidth,
        noise=noise,
        simulated=simulated,
        scale_v_per_g=scale,
    )


def _noise(
    session: Session, exclude: set[int], channel: int, scale: float | None, g: float
) -> tuple[TaskResult | None, Simulated | None]:
    kept = [s for s in stored_noise(session) if s.result is not None]
    if kept:
        last = kept[-1]
        return TaskResult(last.stored.result, "stored", last.stored.name), _simulated(last.result)
    rid = _noise_recording(session, exclude, channel)
    if rid is None:
        return None, None
    units = Units(scale, g) if scale else None
    try:
        result = run_noise(session.recording(rid), channel, params=NoiseParams(units=units))
    except NoiseError:
        return None, None
    return TaskResult(result.to_json(curves=True), "computed"), _simulated(result)
