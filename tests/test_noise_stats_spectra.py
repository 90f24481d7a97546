"""Statistics, the ACF (against the direct sums) and the PSD (Parseval, and against scipy)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import signal

from gyrosoft.analysis.noise.correlation import autocorrelation, lagged_products
from gyrosoft.analysis.noise.problems import NoiseError
from gyrosoft.analysis.noise.spectrum import periodogram, welch
from gyrosoft.analysis.noise.stats import Statistics, Units, statistics


def test_statistics_of_known_values_in_every_unit():
    x = np.array([1.0, 2.0, 3.0, 4.0])
    s = statistics([x], units=Units(scale_v_per_g=0.5, local_g_m_s2=9.81))
    assert s.mean_v == 2.5 and s.min_v == 1.0 and s.max_v == 4.0
    assert s.std_v == pytest.approx(math.sqrt(5 / 3)) and s.rms_instability_v == pytest.approx(
        math.sqrt(1.25)
    )
    g = s.in_units()
    assert g["g"]["std"] == pytest.approx(2 * s.std_v) and g["mg"]["mean"] == pytest.approx(5000.0)
    assert g["m/s2"]["max"] == pytest.approx(8 * 9.81)
    assert s.normality is None  # too few for the test


def test_the_histogram_and_its_normal_density():
    x = np.random.default_rng(11).normal(3.0, 0.2, 50_000)  # (a 5 % test rejects 1 seed in 20)
    s = statistics([x[:20_000], x[20_000:]])
    h = s.histogram
    assert h.counts.sum() == 50_000
    assert np.sum(h.density_per_v * np.diff(h.edges_v)) == pytest.approx(1.0)
    assert np.max(np.abs(h.density_per_v - h.normal_density_per_v)) < 0.1 * h.normal_density_per_v.max()
    assert s.normality.normal
    skewed = statistics([np.random.default_rng(2).exponential(1.0, 5000)])
    assert not skewed.normality.normal and skewed.normality.skewness > 1


def test_statistics_round_trip():
    s = statistics([np.random.default_rng(3).standard_normal(1000)], units=Units(1.01))
    assert Statistics.from_json(s.to_json()).to_json() == s.to_json()


@pytest.mark.parametrize(
    ("data", "reason"),
    [
        ([np.ones(100)], "constant"),
        ([np.array([1.0])], "too few samples"),
        ([np.array([1.0, np.nan, 2.0])], "not finite"),
    ],
)
def test_data_that_cannot_give_statistics_is_refused(data, reason):
    with pytest.raises(NoiseError, match=reason):
        statistics(data)


def direct_acf(segments, max_lag):
    mean = np.concatenate(segments).mean()
    sums = np.zeros(max_lag + 1)
    pairs = np.zeros(max_lag + 1)
    for s in segments:
        e = s - mean
        for k in range(min(max_lag, s.size - 1) + 1):
            sums[k] += np.sum(e[: s.size - k] * e[k:])
            pairs[k] += s.size - k
    return sums / sum(s.size for s in segments), sums / pairs


@pytest.mark.parametrize("max_lag", [0, 3, 250, 2999])
def test_the_acf_equals_the_direct_sums_within_segments(max_lag):
    rng = np.random.default_rng(4)
    segments = [rng.standard_normal(3000) + 2.0, rng.standard_normal(1700) + 2.0, rng.standard_normal(5)]
    acf = autocorrelation(segments, 50.0, max_lag=max_lag)
    biased, unbiased = direct_acf(segments, max_lag)
    assert np.allclose(acf.biased_v2, biased, rtol=0, atol=1e-12 * biased[0])
    assert np.allclose(acf.unbiased_v2, unbiased, rtol=0, atol=1e-12 * biased[0])
    assert acf.lags_s[-1] == pytest.approx(max_lag / 50.0) and acf.n_segments == 3


def test_blockwise_products_equal_the_direct_sums_across_many_blocks():
    x = np.random.default_rng(5).standard_normal(70_001)
    got = lagged_products(x, 4100)
    for k in (0, 1, 4095, 4096, 4100):
        assert got[k] == pytest.approx(np.dot(x[: x.size - k], x[k:]), abs=1e-9)


def test_the_periodogram_area_is_exactly_the_variance():
    rng = np.random.default_rng(6)
    segments = [rng.standard_normal(10_000) * 0.3 + 1, rng.standard_normal(777) * 0.3 + 1]
    p = periodogram(segments, 100.0)
    x = np.concatenate(segments)
    assert p.area_v2 == pytest.approx(np.var(x), rel=1e-12)
    assert p.parseval_ratio == pytest.approx(1.0, rel=1e-12)


def test_welch_equals_scipy_and_its_area_is_the_variance():
    x = np.random.default_rng(7).standard_normal(20_000) * 2e-3 + 1.0
    w = welch([x], 100.0, segment=1024, window="hann", overlap=0.5)
    f, ref = signal.welch(x - x.mean(), 100.0, window="hann", nperseg=1024, noverlap=512, detrend=False)
    assert np.allclose(w.frequency_hz, f) and np.allclose(w.psd_v2_per_hz, ref, rtol=1e-10)
    assert w.parseval_ratio == pytest.approx(1.0, abs=0.03)
    assert np.allclose(w.asd_v_per_sqrt_hz**2, w.psd_v2_per_hz)


def test_welch_frames_never_straddle_a_gap():
    """Two stretches with a step between them: the estimate is the frame-weighted mean of each
    stretch's own estimate; bridging the gap would add frames across the step."""
    rng = np.random.default_rng(8)
    a, b = rng.standard_normal(4096), rng.standard_normal(4096) + 5.0
    split = welch([a, b], 100.0, segment=512)
    mean = np.concatenate([a, b]).mean()
    each = [welch([s], 100.0, segment=512, mean=mean) for s in (a, b)]
    assert split.frames == 30 and [e.frames for e in each] == [15, 15]
    assert np.allclose(split.psd_v2_per_hz, (each[0].psd_v2_per_hz + each[1].psd_v2_per_hz) / 2, rtol=1e-12)
    bridged = welch([np.concatenate([a, b])], 100.0, segment=512)
    assert bridged.frames == 31 and not np.allclose(bridged.psd_v2_per_hz, split.psd_v2_per_hz, rtol=0.05)


def test_welch_leaves_out_short_stretches_and_says_so():
    rng = np.random.default_rng(9)
    w = welch([rng.standard_normal(2000), rng.standard_normal(100)], 100.0, segment=256)
    assert w.n_samples_used == 2000 and w.n_segments_used == 1
    with pytest.raises(NoiseError, match="no gap-free stretch is as long"):
        welch([rng.standard_normal(100)], 100.0, segment=256)
    with pytest.raises(NoiseError, match="unknown window"):
        welch([rng.standard_normal(1000)], 100.0, segment=256, window="nonsense")


def test_welch_dof_for_hann_half_overlap():
    """Welch (1967): 50 % overlapped Hann frames give ν ≈ 2K/(1 + 2·(1/6)²)·… for K frames."""
    w = welch([np.random.default_rng(10).standard_normal(1024 * 201)], 1.0, segment=2048)
    k = w.frames
    assert w.dof == pytest.approx(2 * k / (1 + 2 * (1 / 6) ** 2 * (1 - 1 / k)), rel=1e-3)


def test_the_histogram_of_a_quantised_signal_has_a_bin_per_code():
    step = 10 / 4096  # one code of a 12-bit ADC on ±5 V
    codes = np.rint(np.random.default_rng(4).normal(0.0, 3.3, 20_000))
    s = statistics([1.0 + codes * step], step_v=step)
    h = s.histogram
    levels, per_level = np.unique(codes, return_counts=True)
    assert h.counts.size == levels.size and np.array_equal(h.counts, per_level)
    centres = 0.5 * (h.edges_v[:-1] + h.edges_v[1:])
    assert np.allclose(centres, levels * step - (s.mean_v - 1.0), atol=1e-12)
    wide = statistics([codes * step * 100], step_v=step)  # 2000+ codes: several to a bin, still whole
    widths = np.diff(wide.histogram.edges_v) / step
    assert wide.histogram.counts.size <= 200 and np.allclose(widths, np.rint(widths[0]))
    assert wide.histogram.counts.sum() == 20_000
