"""The noise study on recordings: segments at gaps, snapshot, progress, cancel, round trip."""

from __future__ import annotations

import json

import numpy as np
import pytest
from conftest import record
from noise_recordings import quantised, with_gaps

from gyrosoft.analysis.noise.allan import allan_deviation
from gyrosoft.analysis.noise.correlation import autocorrelation
from gyrosoft.analysis.noise.problems import NoiseError
from gyrosoft.analysis.noise.spectrum import welch
from gyrosoft.analysis.noise.stats import Units
from gyrosoft.settings import AcquisitionSettings
from gyrosoft.studies.noise import Cancelled, NoiseParams, NoiseResult, run, simulated_component
from gyrosoft.studies.segments import channel_segments, split_runs


def two_runs(offset: float = 0.5):
    rng = np.random.default_rng(1)
    a = 1.0 + 2e-3 * rng.standard_normal((6000, 2))
    b = 1.0 + offset + 2e-3 * rng.standard_normal((4000, 2))
    return with_gaps([(0, a), (6500, b)]), quantised(a[:, 0]), quantised(b[:, 0])


def test_segments_split_at_gaps_and_keep_their_sample_indices():
    rec, a, b = two_runs()
    read = channel_segments(rec, 0)
    assert [s.first_index for s in read.segments] == [0, 6500]
    assert np.array_equal(read.segments[0].volts, a) and np.array_equal(read.segments[1].volts, b)
    assert read.samples_lost == 500 and read.n_gaps == 1 and read.span_s == (0.0, 105.0)
    span = channel_segments(rec, 0, 50.0, 70.0)  # times in [50 s, 70 s): across the gap
    assert [(s.first_index, s.n_samples) for s in span.segments] == [(5000, 1000), (6500, 500)]
    small_chunks = channel_segments(rec, 0, chunk_rows=777)
    assert [s.n_samples for s in small_chunks.segments] == [6000, 4000]
    with pytest.raises(ValueError, match="channel 2 does not exist"):
        channel_segments(rec, 2)
    assert split_runs(np.array([3, 4, 5, 9, 10])) == [(0, 3), (3, 5)]


def test_gaps_are_never_bridged():
    """Every analysis equals the one of the two runs kept apart, and differs from the bridged one
    (the step between them would enter the ACF, the spectrum and the Allan deviation)."""
    rec, a, b = two_runs()
    result = run(rec, 0, params=NoiseParams(welch_segment=512, acf_max_lag_s=5.0))
    assert result.data.segments == 2 and result.data.samples_lost == 500
    apart = autocorrelation([a, b], 100.0, max_lag=500)
    bridged = autocorrelation([np.concatenate([a, b])], 100.0, max_lag=500)
    assert np.allclose(result.acf.biased_v2, apart.biased_v2, rtol=1e-12)
    assert result.acf.pairs[500] == 9000 and bridged.pairs[500] == 9500  # no product across the gap
    assert np.max(np.abs(bridged.biased_v2 / result.acf.biased_v2 - 1)) > 0.03
    assert np.allclose(result.welch.psd_v2_per_hz, welch([a, b], 100.0, 512).psd_v2_per_hz, rtol=1e-12)
    adev = run(rec, 0, params=NoiseParams(spectra=False)).allan
    assert np.allclose(adev.adev_v, allan_deviation([a, b], 100.0).adev_v, rtol=1e-12)
    bridged_adev = allan_deviation([np.concatenate([a, b])], 100.0, taus=adev.m.tolist())
    assert np.all(bridged_adev.adev_v[4:] > 3 * adev.adev_v[4:])
    assert result.welch.n_samples_used == 10_000 and adev.n_samples_used == 10_000


def test_a_simulator_recording_is_analysed_whole():
    rec = record(AcquisitionSettings(step_ms=500, points=50, channels=2, length_s=60))
    progress: list[float] = []
    result = run(rec, 0, params=NoiseParams(units=Units(1.0)), progress=progress.append)
    assert progress == sorted(progress) and progress[-1] == pytest.approx(1.0)
    assert result.data.samples_in_span == 6000 and result.stats.n_samples == 6000
    assert result.best in {f.model for f in result.fits.psd_fits} and result.shaping is not None
    assert result.allan.tau_s[0] == pytest.approx(0.01)
    assert result.stats.in_units()["mg"]["std"] == pytest.approx(1000 * result.stats.std_v)
    text = json.dumps(result.to_json(), allow_nan=False)
    again = NoiseResult.from_json(json.loads(text))
    assert again.to_json() == result.to_json()
    assert np.array_equal(again.welch.psd_v2_per_hz, result.welch.psd_v2_per_hz)
    assert again.fits.best == result.best and again.allan.term("vrw") == result.allan.term("vrw")
    simulated = simulated_component(result, seed=2)
    assert simulated.volts.size == 6000 and simulated.welch.segment_samples == result.welch.segment_samples


def test_a_recording_still_being_written_is_analysed_as_of_the_start():
    rng = np.random.default_rng(2)
    rec = with_gaps([(0, 1.0 + 2e-3 * rng.standard_normal((3000, 1)))], finish=False)

    def grow(_fraction: float) -> None:  # the engine keeps appending while the job runs
        rec.append(rec.next_index, np.full((100, 1), 40000, dtype=np.uint16))

    result = run(rec, 0, params=NoiseParams(spectra=False), progress=grow)
    assert rec.n_samples > 3000 and result.data.samples_in_span == 3000
    assert result.stats.max_v < 1.1  # none of the appended samples (2.2 V) came in


def test_cancel_stops_between_stages():
    rec, _, _ = two_runs()
    calls = []

    def cancel() -> bool:
        calls.append(1)
        return len(calls) > 3

    with pytest.raises(Cancelled):
        run(rec, 0, cancel=cancel)


def test_the_notes_say_how_much_data_each_part_used():
    rng = np.random.default_rng(3)
    rec = with_gaps(
        [(0, 1 + 1e-3 * rng.standard_normal((3000, 1))), (3100, 1 + 1e-3 * rng.standard_normal((50, 1)))]
    )
    result = run(rec, 0, params=NoiseParams(welch_segment=256, periodogram_max_samples=1000))
    messages = [n.english for n in result.notes]
    assert any("Welch's estimate used 3000 of 3050 samples" in m for m in messages)
    assert any("periodogram is left out" in m for m in messages)
    assert result.periodogram is None


def test_input_that_cannot_give_a_result_says_why():
    rec = with_gaps([(0, np.full((500, 1), 1.25))])
    with pytest.raises(NoiseError, match="constant"):
        run(rec, 0)
    rec = with_gaps([(0, np.random.default_rng(4).standard_normal((2, 1)))])
    with pytest.raises(NoiseError, match="too few samples"):
        run(rec, 0, params=NoiseParams(spectra=False))
    with pytest.raises(NoiseError, match="too few samples for spectra"):
        run(rec, 0, params=NoiseParams(allan=False))
