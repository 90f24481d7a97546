"""The random component of one channel over a span: every analysis of the spectra and noise tab.

:func:`run` reads the channel's volts as of a snapshot taken when it starts (a recording still
being written is analysed as it stood then), split at gaps, and computes what
:class:`NoiseParams` asks for: statistics always; the ACF, Welch PSD, periodogram, model fits
and the chosen model's shaping filter (``spectra``); the Allan deviation (``allan``). Each
part says how much data it used. The result's ``to_json()`` is what ``gyrosoft noise`` and
``gyrosoft allan`` print and what a session stores; ``from_json()`` reads it back.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import asdict, dataclass, field, replace
from typing import Any

import numpy as np

from gyrosoft.acquisition.recording import RecordingView
from gyrosoft.analysis.noise import fitting
from gyrosoft.analysis.noise.allan import DEFAULT_CONFIDENCE, AllanDeviation, allan_deviation
from gyrosoft.analysis.noise.correlation import Autocorrelation, autocorrelation
from gyrosoft.analysis.noise.models import MODEL_NAMES
from gyrosoft.analysis.noise.problems import NoiseError, problem_from_json
from gyrosoft.analysis.noise.shaping import ShapingFilter, shaping_filter, simulate
from gyrosoft.analysis.noise.spectrum import Spectrum, default_segment, periodogram, welch
from gyrosoft.analysis.noise.stats import Statistics, Units, mean_of, statistics
from gyrosoft.i18n import QT_TRANSLATE_NOOP, Message
from gyrosoft.studies.progress import Cancelled
from gyrosoft.studies.segments import channel_segments

FORMAT = "gyrosoft-noise-result"
VERSION = 1


@dataclass(frozen=True)
class NoiseParams:
    spectra: bool = True
    allan: bool = True
    welch_segment: int | None = None  # samples per Welch frame (None: chosen from the data)
    welch_window: str = "hann"
    welch_overlap: float = 0.5
    acf_max_lag_s: float | None = None
    fit_max_lag_s: float | None = None
    models: tuple[str, ...] = MODEL_NAMES
    histogram_bins: int | None = None
    units: Units | None = None
    allan_taus: str = "octave"  # or "dense"
    allan_per_decade: int = 10
    confidence: float = DEFAULT_CONFIDENCE
    periodogram_max_samples: int = 1 << 20

    def to_json(self) -> dict[str, Any]:
        out = asdict(self)
        out["models"] = list(self.models)
        out["units"] = self.units.to_json() if self.units else None
        return out

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> NoiseParams:
        values = dict(data)
        values["models"] = tuple(values.get("models", MODEL_NAMES))
        values["units"] = Units.from_json(values["units"]) if values.get("units") else None
        return cls(**values)


@dataclass(frozen=True)
class DataUsed:
    """What the span held; each analysis says what of it it used."""

    recording: str
    recording_id: int | None  # its id in a session file, None for a file or memory
    channel: int
    sample_rate_hz: float
    span_s: tuple[float, float]
    samples_in_span: int
    samples_lost: int
    segments: int
    longest_segment: int

    def to_json(self) -> dict[str, Any]:
        return {
            "recording": self.recording,
            "recording_id": self.recording_id,
            "channel": self.channel,
            "unit": "V",
            "fs_Hz": self.sample_rate_hz,
            "span_s": list(self.span_s),
            "samples_in_span": self.samples_in_span,
            "samples_lost": self.samples_lost,
            "segments": self.segments,
            "longest_segment": self.longest_segment,
        }

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> DataUsed:
        return cls(
            data["recording"],
            data.get("recording_id"),
            int(data["channel"]),
            float(data["fs_Hz"]),
            (float(data["span_s"][0]), float(data["span_s"][1])),
            int(data["samples_in_span"]),
            int(data["samples_lost"]),
            int(data["segments"]),
            int(data["longest_segment"]),
        )


@dataclass(frozen=True)
class NoiseResult:
    params: NoiseParams
    data: DataUsed
    stats: Statistics
    acf: Autocorrelation | None = None
    welch: Spectrum | None = None
    periodogram: Spectrum | None = None
    fits: fitting.ModelComparison | None = None
    shaping: ShapingFilter | None = None
    allan: AllanDeviation | None = None
    notes: tuple[Message, ...] = field(default_factory=tuple)

    @property
    def best(self) -> str | None:
        return self.fits.best if self.fits else None

    def to_json(self, curves: bool = True) -> dict[str, Any]:
        """One JSON object (docs/cli.md): the keys of ``gyrosoft noise`` and/or ``gyrosoft allan``.
        Without *curves* the long arrays (histogram, ACF, spectra) are left out."""
        out: dict[str, Any] = {"format": FORMAT, "version": VERSION, **self.data.to_json()}
        out |= self.stats.to_json(curves)
        if self.params.spectra:
            out["acf"] = self.acf.to_json(curves) if self.acf else None
            out["psd"] = self.welch.to_json(curves) if self.welch else None
            out["periodogram"] = self.periodogram.to_json(curves) if self.periodogram else None
            out |= self.fits.to_json() if self.fits else {"models": [], "best": None, "best_rule": "psd"}
            out["shaping_filter"] = self.shaping.to_json() if self.shaping else None
        if self.params.allan and self.allan is not None:
            out |= self.allan.to_json()
        out["notes"] = [n.to_json() for n in self.notes]
        out["params"] = self.params.to_json()
        return out

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> NoiseResult:
        if data.get("format") != FORMAT:
            raise ValueError("not a Gyrosoft noise result")
        fs = float(data["fs_Hz"])
        params = NoiseParams.from_json(data["params"])
        spectra = params.spectra
        return cls(
            params=params,
            data=DataUsed.from_json(data),
            stats=Statistics.from_json(data),
            acf=Autocorrelation.from_json(data["acf"], fs) if spectra and data.get("acf") else None,
            welch=Spectrum.from_json(data["psd"], fs) if spectra and data.get("psd") else None,
            periodogram=Spectrum.from_json(data["periodogram"], fs)
            if spectra and data.get("periodogram")
            else None,
            fits=fitting.ModelComparison.from_json(data) if spectra and data.get("models") else None,
            shaping=ShapingFilter.from_json(data["shaping_filter"]) if data.get("shaping_filter") else None,
            allan=AllanDeviation.from_json(data, fs) if "tau_s" in data else None,
            notes=tuple(problem_from_json(n) for n in data.get("notes", [])),
        )


class _Steps:
    """Progress over weighted stages, and Cancel checked between them."""

    def __init__(self, weights: dict[str, float], progress, cancel) -> None:
        total = sum(weights.values())
        self.weights = {k: v / total for k, v in weights.items()}
        self.done = 0.0
        self.progress, self.cancel = progress, cancel

    def within(self, stage: str) -> Callable[[float], None]:
        base, share = self.done, self.weights.get(stage, 0.0)

        def report(fraction: float) -> None:
            if self.progress is not None:
                self.progress(min(1.0, base + share * fraction))

        return report

    def finish(self, stage: str) -> None:
        self.check()
        self.done += self.weights.get(stage, 0.0)
        if self.progress is not None:
            self.progress(min(1.0, self.done))

    def check(self) -> None:
        if self.cancel is not None and self.cancel():
            raise Cancelled()

    def cancelled(self) -> bool:
        return self.cancel is not None and bool(self.cancel())


def run(
    recording: RecordingView,
    channel: int,
    span: tuple[float | None, float | None] = (None, None),
    params: NoiseParams = NoiseParams(),
    progress: Callable[[float], None] | None = None,
    cancel: Callable[[], bool] | None = None,
) -> NoiseResult:
    """Analyse *channel* of *recording* over *span* (seconds; None: its start or end).

    Raises :class:`NoiseError` (with a translatable problem) when the data cannot give a
    result, and :class:`Cancelled` when *cancel* returned true.
    """
    weights = {"read": 2.0, "stats": 0.5}
    if params.spectra:
        weights["spectra"] = 5.5
    if params.allan:
        weights["allan"] = 2.0
    steps = _Steps(weights, progress, cancel)
    snapshot = recording.snapshot()  # first: a growing recording is analysed as it is now
    read = channel_segments(
        recording, channel, span[0], span[1], snapshot, progress=steps.within("read"), cancel=cancel
    )
    steps.finish("read")
    runs = read.arrays
    fs = read.sample_rate_hz
    data = DataUsed(
        recording=recording.name,
        recording_id=recording.recording_id,
        channel=channel,
        sample_rate_hz=fs,
        span_s=read.span_s,
        samples_in_span=read.n_rows,
        samples_lost=read.samples_lost,
        segments=len(runs),
        longest_segment=read.longest,
    )
    stats = statistics(runs, params.histogram_bins, params.units, recording.conversion.lsb_volts)
    steps.finish("stats")
    notes: list[Message] = []
    result = NoiseResult(params, data, stats)
    if params.spectra:
        part = spectra(runs, fs, params, progress=steps.within("spectra"), cancel=cancel)
        steps.finish("spectra")
        notes += part.notes
        result = replace(
            result,
            acf=part.acf,
            welch=part.welch,
            periodogram=part.periodogram,
            fits=part.fits,
            shaping=part.shaping,
        )
    if params.allan:
        result = replace(
            result,
            allan=allan_deviation(
                runs,
                fs,
                taus=params.allan_taus,
                confidence=params.confidence,
                per_decade=params.allan_per_decade,
                units=params.units,
            ),
        )
        if result.allan.n_samples_used < read.n_rows:
            notes.append(
                Message(
                    "Noise",
                    QT_TRANSLATE_NOOP(
                        "Noise", "the Allan deviation used {used} of {total} samples (runs too short for 2τ0)"
                    ),
                    {"used": result.allan.n_samples_used, "total": read.n_rows},
                )
            )
        steps.finish("allan")
    return replace(result, notes=tuple(notes))


def _lags(seconds: float | None, fs: float, default: int, longest: int) -> int:
    lag = default if seconds is None else round(seconds * fs)
    return int(min(max(lag, 1), longest - 1))


@dataclass(frozen=True)
class Spectra:
    """The spectral part of a noise result: ACF, Welch PSD, periodogram, fits, shaping filter."""

    acf: Autocorrelation
    welch: Spectrum
    periodogram: Spectrum | None
    fits: fitting.ModelComparison
    shaping: ShapingFilter | None
    notes: tuple[Message, ...]


def spectra(
    runs: list[np.ndarray],
    fs: float,
    params: NoiseParams = NoiseParams(),
    progress: Callable[[float], None] | None = None,
    cancel: Callable[[], bool] | None = None,
) -> Spectra:
    """ACF, Welch PSD, periodogram, the models fitted and the chosen one's shaping filter, for
    gap-free *runs*. The ACF reaches the Welch frame's length (at least 1024 lags where the
    data allow) unless ``params`` says; the ACF fits use lags up to the frame's length."""
    steps = _Steps({"acf": 1.0, "welch": 1.0, "periodogram": 0.5, "fits": 3.0}, progress, cancel)
    p = params
    notes: list[Message] = []
    mean = mean_of(runs)
    longest = max(r.size for r in runs)
    if longest < 4:
        raise NoiseError(
            QT_TRANSLATE_NOOP("Noise", "too few samples for spectra: the longest gap-free run has {n}"),
            n=longest,
        )
    segment = default_segment(runs) if p.welch_segment is None else p.welch_segment
    max_lag = _lags(p.acf_max_lag_s, fs, max(segment, min(longest // 4, 1024)), longest)
    acf = autocorrelation(runs, fs, max_lag=max_lag, mean=mean, cancel=steps.cancelled)
    steps.finish("acf")
    spec = welch(runs, fs, segment, p.welch_window, p.welch_overlap, mean=mean, cancel=steps.cancelled)
    total = sum(r.size for r in runs)
    if spec.n_samples_used < total:
        notes.append(
            Message(
                "Noise",
                QT_TRANSLATE_NOOP(
                    "Noise",
                    "Welch's estimate used {used} of {total} samples (stretches shorter than a frame)",
                ),
                {"used": spec.n_samples_used, "total": total},
            )
        )
    steps.finish("welch")
    pgram = None
    if total <= p.periodogram_max_samples:
        pgram = periodogram(runs, fs, mean=mean)
    else:
        notes.append(
            Message(
                "Noise",
                QT_TRANSLATE_NOOP(
                    "Noise", "the periodogram is left out: {n} samples are more than {limit} (Welch's stands)"
                ),
                {"n": total, "limit": p.periodogram_max_samples},
            )
        )
    steps.finish("periodogram")
    fit_lag = _lags(p.fit_max_lag_s, fs, min(max_lag, segment), longest)
    fits = fitting.compare_models(
        spec, acf, p.models, progress=steps.within("fits"), cancel=steps.cancelled, acf_max_lag=fit_lag
    )
    steps.finish("fits")
    shaping = None
    if fits.best is not None:
        best = fits.psd_fit(fits.best)
        floor = best.floor_a if math.isfinite(best.floor_a) else 0.0
        shaping = shaping_filter(best.model, best.params, floor)
    return Spectra(acf, spec, pgram, fits, shaping, tuple(notes))


@dataclass(frozen=True)
class SimulatedComponent:
    """The chosen model's random component made by its shaping filter (task 14), with its ACF
    and Welch PSD computed as the measured one's, to be overlaid on them."""

    volts: np.ndarray
    acf: Autocorrelation
    welch: Spectrum


def simulated_component(
    result: NoiseResult, seed: int = 0, n_samples: int | None = None
) -> SimulatedComponent:
    """Simulate the result's shaping filter for as many samples as the longest measured run."""
    if result.shaping is None or not result.shaping.valid or result.acf is None or result.welch is None:
        raise NoiseError(QT_TRANSLATE_NOOP("Noise", "no valid shaping filter to simulate"))
    fs = result.data.sample_rate_hz
    n = result.data.longest_segment if n_samples is None else n_samples
    volts = simulate(result.shaping, n, fs, np.random.default_rng(seed))
    acf = autocorrelation([volts], fs, max_lag=min(result.acf.max_lag, n - 1))
    spec = welch([volts], fs, min(result.welch.segment_samples, n), result.welch.window, result.welch.overlap)
    return SimulatedComponent(volts, acf, spec)
