"""The simulator's statistics match its physical model."""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import record

from gyrosoft.acquisition import simulator as simulator_module
from gyrosoft.bench import STANDARD_GRAVITY, normal_gravity, specific_force
from gyrosoft.settings import AcquisitionSettings

RATE_100 = {"step_ms": 500, "points": 50}  # 100 S/s per channel


def volts(rec, channel):
    _, codes = rec.rows(0, rec.n_samples)
    return rec.conversion.to_volts(codes[:, channel])


def expected_channel0(h_deg, delta_deg, bias=4e-3, k1_ma=1.012, k2=3e-4, alpha=1.5e-3, beta=-0.8e-3):
    """The AT-1104 model written out independently of the simulator's code."""
    e = np.array([alpha, -beta, 1.0])
    e /= np.linalg.norm(e)
    a = float(e @ specific_force(h_deg, delta_deg)) * normal_gravity(50.45, 180.0) / STANDARD_GRAVITY
    temperature_bias = 2e-5 * (22.0 - 20.0)
    return 1000.0 * k1_ma * 1e-3 * (bias + temperature_bias + a + k2 * a * a)


def test_local_gravity_and_head_geometry():
    assert normal_gravity(50.45, 180.0) == pytest.approx(9.8105, abs=2e-4)
    assert normal_gravity(0.0) == pytest.approx(9.7803253359)
    assert specific_force(0, 0) == pytest.approx([0, 0, 1])
    assert specific_force(0, 180) == pytest.approx([0, 0, -1])
    assert specific_force(0, 90) == pytest.approx([-1, 0, 0])
    assert specific_force(90, 0) == pytest.approx([0, 1, 0])


@pytest.mark.parametrize("delta", [0.0, 90.0, 180.0, 270.0])
def test_mean_at_each_factory_position(delta):
    seconds = 120
    rec = record(
        AcquisitionSettings(**RATE_100, channels=1, length_s=seconds), seed=11, delta_deg=delta, temp_rise_c=0
    )
    n = rec.n_samples
    assert n == 100 * seconds
    # Standard error of the mean: white noise averages as 1/n, Gauss–Markov as 2τ/T.
    sem = math.sqrt(1.5e-3**2 / n + 1.0e-3**2 * 2 * 2.0 / seconds)
    assert abs(volts(rec, 0).mean() - expected_channel0(0.0, delta)) < 5 * sem


def test_white_noise_variance_includes_quantisation():
    rec = record(
        AcquisitionSettings(**RATE_100, channels=1, length_s=300),
        seed=3,
        white_v=5e-3,
        gm_sigma_v=0,
        harm_amp_v=0,
        temp_rise_c=0,
    )
    v = volts(rec, 0)
    q = rec.conversion.lsb_volts
    expected = 5e-3**2 + q * q / 12
    assert v.var(ddof=1) == pytest.approx(expected, rel=5 * math.sqrt(2 / v.size))


def test_codes_are_whole_lsb_steps_and_noise_free_input_is_one_code():
    rec = record(
        AcquisitionSettings(**RATE_100, channels=1, length_s=20), white_v=4e-3, gm_sigma_v=0, harm_amp_v=0
    )
    levels = np.unique(volts(rec, 0))
    steps = np.diff(levels) / rec.conversion.lsb_volts
    assert len(levels) > 5
    assert np.allclose(steps, np.round(steps), atol=1e-6)
    assert steps.min() == pytest.approx(1.0)

    quiet = record(
        AcquisitionSettings(**RATE_100, channels=1, length_s=5),
        white_v=0,
        gm_sigma_v=0,
        harm_amp_v=0,
        bias_tempco_g_per_c=0,
    )
    v = volts(quiet, 0)
    assert np.unique(v).size == 1
    assert abs(v[0] - expected_channel0(0.0, 0.0)) <= quiet.conversion.lsb_volts / 2


def test_gauss_markov_noise_has_its_variance_and_correlation_time():
    sigma, tau = 5e-3, 0.5
    rec = record(
        AcquisitionSettings(**RATE_100, channels=1, length_s=1000),
        seed=5,
        white_v=0,
        harm_amp_v=0,
        gm_sigma_v=sigma,
        gm_tau_s=tau,
        temp_rise_c=0,
    )
    v = volts(rec, 0)
    x = v - v.mean()
    q = rec.conversion.lsb_volts
    assert x.var() == pytest.approx(sigma**2 + q * q / 12, rel=0.12)
    lag = 10  # 0.1 s
    r = np.dot(x[:-lag], x[lag:]) / np.dot(x, x)
    assert r == pytest.approx(math.exp(-0.1 / tau) * sigma**2 / (sigma**2 + q * q / 12), abs=0.03)


def test_harmonic_component_amplitude_and_frequency():
    rec = record(
        # At 0 g with gain 10 the LSB (0.24 mV) is far below the amplitude, so quantisation
        # does not distort the sine.
        AcquisitionSettings(**RATE_100, channels=1, gain=10.0, length_s=100),
        delta_deg=90.0,
        white_v=0.5e-3,
        gm_sigma_v=0,
        harm_amp_v=6e-3,
        harm_freq_hz=1.7,
    )
    v = volts(rec, 0)
    t = np.arange(v.size) / 100.0
    design = np.column_stack([np.sin(2 * np.pi * 1.7 * t), np.cos(2 * np.pi * 1.7 * t), np.ones_like(t)])
    (s, c, _), *_ = np.linalg.lstsq(design, v, rcond=None)
    assert math.hypot(s, c) == pytest.approx(6e-3, rel=0.02)
    spectrum = np.abs(np.fft.rfft(v - v.mean()))
    assert np.fft.rfftfreq(v.size, 0.01)[spectrum.argmax()] == pytest.approx(1.7, abs=0.01)


def test_temperature_channel_follows_the_datasheet():
    rec = record(AcquisitionSettings(**RATE_100, channels=2, length_s=10), temp_c=35.0, temp_rise_c=0)
    expected = -2.7 + 8e-3 * (35.0 - 20.0)
    assert volts(rec, 1).mean() == pytest.approx(expected, abs=rec.conversion.lsb_volts)


def test_temperature_drifts_slowly_upward():
    rec = record(
        AcquisitionSettings(step_ms=1000, points=1, channels=2, length_s=3600),
        temp_rise_c=5.0,
        temp_tau_s=600.0,
        temp_noise_v=0,
    )
    v = volts(rec, 1)
    assert v[-60:].mean() - v[:60].mean() == pytest.approx(8e-3 * 5.0 * (1 - math.exp(-6)), abs=3e-3)


def test_further_accelerometers_are_mounted_along_x_and_y():
    rec = record(AcquisitionSettings(**RATE_100, channels=4, length_s=5), delta_deg=90.0)
    # δ = 90°, h = 0: the specific force points along −x; channel 2 is the x unit.
    assert volts(rec, 2).mean() == pytest.approx(-1.0, abs=0.15)
    assert abs(volts(rec, 3).mean()) < 0.05
    assert abs(volts(rec, 0).mean()) < 0.05


def test_clipping_at_the_range_ends_is_counted():
    rec = record(AcquisitionSettings(**RATE_100, channels=2, gain=10.0, length_s=2))
    # 1 g · 1 V/g · 10 is beyond +5 V; the temperature channel, −2.7 V · 10, beyond −5 V.
    _, codes = rec.rows(0, rec.n_samples)
    assert set(codes[:, 0].tolist()) == {4095}
    assert set(codes[:, 1].tolist()) == {0}
    assert rec.clipped == [200, 200]


def test_same_seed_same_codes_whatever_the_block_size(monkeypatch):
    settings = AcquisitionSettings(**RATE_100, channels=3, length_s=30)
    a = record(settings, seed=42)
    monkeypatch.setattr(simulator_module, "FAST_BLOCK_SAMPLES", 7)
    b = record(settings, seed=42)
    assert np.array_equal(a.rows(0, a.n_samples)[1], b.rows(0, b.n_samples)[1])
    c = record(settings, seed=43)
    assert not np.array_equal(a.rows(0, a.n_samples)[1], c.rows(0, c.n_samples)[1])


def test_realtime_pace_gives_the_same_samples_as_fast():
    settings = AcquisitionSettings(step_ms=100, points=100, channels=2, length_s=0.5)
    fast = record(settings, seed=9)
    paced = record(settings, seed=9, pace="realtime")
    assert paced.n_samples == fast.n_samples == 500
    assert np.array_equal(fast.rows(0, 500)[1], paced.rows(0, 500)[1])


def test_realtime_pacing_does_not_drift_with_sleep_errors():
    """Every sleep oversleeps by 0–7 ms; after 5 minutes of reads the count still matches the clock."""
    rng = np.random.default_rng(0)
    now = [0.0]

    def sleep(seconds):
        now[0] += seconds + rng.uniform(0, 0.007)

    device = simulator_module.SimulatorDevice(
        simulator_module.SimParams(seed=1), clock=lambda: now[0], sleep=sleep
    )
    device.configure(AcquisitionSettings(step_ms=500, points=500, channels=1))  # 1 kS/s
    device.start()
    released = 0
    sizes = []
    while now[0] < 300:
        block = device.read_block(0.1)
        if block is not None:
            assert block.first_index == released
            released += block.n
            sizes.append(block.n)
    due = math.floor(now[0] * 1000)
    assert due - 200 <= released <= due  # never ahead of the clock, behind by at most one block
    assert min(sizes) >= 10 and max(sizes) <= 200  # blocks of 10 ms … 200 ms
