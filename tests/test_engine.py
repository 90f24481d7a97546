"""The engine: every sample from the device reaches the recording once, gaps stay gaps."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import record
from fakes import FailingOpenDevice, ScriptedDevice, ramp

from gyrosoft.acquisition.device import Block, DeviceError, EndOfStream, Event
from gyrosoft.acquisition.engine import MEMORY_FULL, Engine, State
from gyrosoft.acquisition.recording import Gap, MemoryRecording
from gyrosoft.acquisition.sim_model import BenchModel, SimParams
from gyrosoft.acquisition.simulator import SimulatorDevice
from gyrosoft.bench import specific_force
from gyrosoft.settings import AcquisitionSettings


def run(device, settings=None, until_rows=None):
    settings = settings or AcquisitionSettings()
    rec = MemoryRecording()
    states = []
    engine = Engine(device, settings, rec, on_state=lambda s, m: states.append(s))
    engine.start()
    if until_rows is not None:
        deadline = 500
        while rec.n_samples < until_rows and deadline and engine.running:
            engine.wait(0.01)
            deadline -= 1
        assert engine.stop(1.0)
    else:
        assert engine.wait(10)
    return engine, rec, states


def test_fast_ten_second_run_loses_and_duplicates_nothing():
    """10 s of 4 × 25 kS/s, compared sample for sample with the model computed in one go."""
    settings = AcquisitionSettings(step_ms=500, points=12_500, channels=4, length_s=10)
    rec = record(settings, seed=2024)
    n = 250_000
    assert rec.n_samples == n and rec.samples_lost == 0 and rec.gaps == []
    index, codes = rec.rows(0, n)
    assert np.array_equal(index, np.arange(n))
    model = BenchModel(SimParams(seed=2024), 4, settings.sample_rate_hz, 2024)
    expected = rec.conversion.to_codes(model.volts(0, n, specific_force(0.0, 0.0)))
    assert np.array_equal(codes, expected)
    assert rec.end.reason == "recording length reached"
    assert rec.counters == {"samples_recorded": n, "samples_lost": 0}


def test_recording_length_is_exact_even_mid_block():
    rec = record(AcquisitionSettings(step_ms=500, points=50, channels=1, length_s=1.234))
    assert rec.n_samples == 123


def test_a_gap_the_device_reports_is_recorded_and_not_closed_up():
    blocks = [Block(0, ramp(0, 100)), Block(100, ramp(100, 50)), Block(180, ramp(180, 20))]
    engine, rec, _ = run(ScriptedDevice(blocks), until_rows=170)
    assert rec.gaps == [Gap(150, 30)]
    assert engine.status().samples_lost == 30
    index, codes = rec.rows(0, rec.n_samples)
    assert index.tolist() == list(range(150)) + list(range(180, 200))
    assert np.array_equal(codes[:, 0], index % 4096)
    start, end = engine.ring.span()
    assert (start, end) == (0, 200)
    assert len(engine.ring.envelope(0, 200, 1000)) == 2  # drawn as two runs with a break


def test_a_device_restart_starts_a_new_segment_after_the_old_one():
    blocks = [Block(0, ramp(0, 100)), Block(0, ramp(0, 40), new_segment=True)]
    _, rec, _ = run(ScriptedDevice(blocks), until_rows=140)
    index, _ = rec.rows(0, rec.n_samples)
    assert np.all(np.diff(index) >= 1)  # never a sample placed twice, time runs forward
    assert index[100] >= 100
    assert [e.kind for e in rec.events] == ["segment"]
    assert rec.events[0].data == {"device_index": 0}


def test_samples_sent_again_without_a_restart_are_kept_once():
    blocks = [Block(0, ramp(0, 100)), Block(50, ramp(50, 100)), Block(150, ramp(150, 10))]
    _, rec, _ = run(ScriptedDevice(blocks), until_rows=160)
    index, codes = rec.rows(0, rec.n_samples)
    assert index.tolist() == list(range(160)) and np.array_equal(codes[:, 0], index % 4096)
    assert rec.events == [Event(100, "overlap", {"samples_dropped": 50})]
    assert rec.samples_lost == 0


def test_the_recording_starts_at_zero_wherever_the_device_count_stands():
    blocks = [Block(5000, ramp(5000, 10), new_segment=True), Block(5010, ramp(5010, 10))]
    _, rec, _ = run(ScriptedDevice(blocks), until_rows=20)
    index, codes = rec.rows(0, 20)
    assert index.tolist() == list(range(20)) and rec.samples_lost == 0 and rec.gaps == []
    assert np.array_equal(codes[:, 0], (5000 + index) % 4096)
    assert rec.events == [Event(0, "start", {"device_index": 5000})]


def test_a_gap_beyond_the_recording_length_is_not_counted_as_lost():
    blocks = [Block(0, ramp(0, 10)), Block(500, ramp(500, 10))]
    _, rec, _ = run(ScriptedDevice(blocks), AcquisitionSettings(step_ms=1000, points=100, length_s=1.0))
    assert rec.n_samples == 10 and rec.samples_lost == 90 and rec.gaps == [Gap(10, 90)]


def test_events_are_moved_to_recording_indices():
    blocks = [Block(0, ramp(0, 10), events=(Event(0, "head", {"h_deg": 0.0, "delta_deg": 90.0}),))]
    _, rec, _ = run(ScriptedDevice(blocks), until_rows=10)
    assert rec.events == [Event(0, "head", {"h_deg": 0.0, "delta_deg": 90.0})]


def test_a_device_error_mid_run_keeps_what_was_recorded():
    device = ScriptedDevice([Block(0, ramp(0, 64)), DeviceError("the board was unplugged")])
    engine, rec, states = run(device)
    assert engine.state is State.FAILED
    assert engine.status().message == "the board was unplugged"
    assert rec.n_samples == 64
    assert rec.end.reason == "device error: the board was unplugged"
    assert states[-1] is State.FAILED
    assert device.calls[-1] == "close"


def test_a_device_that_cannot_open_fails_cleanly():
    engine, rec, states = run(FailingOpenDevice([]))
    assert engine.state is State.FAILED
    assert "ttyUSB9" in engine.status().message
    assert rec.n_samples == 0 and rec.info is None
    assert states == [State.STARTING, State.FAILED]


def test_a_bug_in_a_device_is_reported_not_hung():
    engine, rec, _ = run(ScriptedDevice([Block(0, ramp(0, 5)), ZeroDivisionError("oops")]))
    assert engine.state is State.FAILED
    assert "ZeroDivisionError" in engine.status().message
    assert rec.n_samples == 5


def test_the_recording_follows_the_devices_stream_format():
    blocks = [Block(0, ramp(0, 10, channels=3))]
    engine, rec, _ = run(ScriptedDevice(blocks, channels=3), AcquisitionSettings(channels=2), until_rows=10)
    assert rec.channels == 3 and engine.ring.channels == 3 and engine.status().channels == 3


def test_end_of_stream_ends_the_run_normally():
    engine, rec, _ = run(ScriptedDevice([Block(0, ramp(0, 10)), EndOfStream()]))
    assert engine.state is State.FINISHED and rec.n_samples == 10
    assert rec.end.reason == "end of the device's data"


def test_stop_is_cooperative_and_joins_within_a_second():
    settings = AcquisitionSettings(step_ms=500, points=500, channels=2)
    rec = MemoryRecording()
    engine = Engine(SimulatorDevice(SimParams(seed=1)), settings, rec)
    engine.start()
    while rec.n_samples < 50:
        engine.wait(0.01)
    assert engine.stop(timeout_s=1.0)
    assert engine.state is State.FINISHED
    assert rec.end.reason == "stopped by the user"
    index, _ = rec.rows(0, rec.n_samples)
    assert np.array_equal(index, np.arange(rec.n_samples))


def test_an_engine_runs_once():
    engine, _, _ = run(ScriptedDevice([Block(0, ramp(0, 5))]), until_rows=5)
    with pytest.raises(RuntimeError):
        engine.start()


def test_a_full_recording_stops_the_run_and_keeps_what_it_holds():
    rec = MemoryRecording(max_bytes=2 * 2 * 150)  # room for 150 samples of 2 channels
    blocks = [Block(0, ramp(0, 100)), Block(100, ramp(100, 100))]
    engine = Engine(ScriptedDevice(blocks), AcquisitionSettings(), rec)
    engine.start()
    assert engine.wait(5)
    assert engine.state is State.FINISHED and rec.n_samples == 100
    assert "memory set aside" in rec.end.reason and "export it" in engine.status().message
    assert engine.status().message == MEMORY_FULL
