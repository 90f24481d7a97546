"""Shaping filters (method notes §6): the general 2nd-order form, validity, exact simulation."""

from __future__ import annotations

import math

import numpy as np
import pytest
from noise_synthetic import FS, manual_acf

from gyrosoft.analysis.noise.correlation import autocorrelation
from gyrosoft.analysis.noise.fitting import bartlett_c, sampled_acf
from gyrosoft.analysis.noise.shaping import ShapingFilter, discrete_acf, shaping_filter, simulate

MU, F0 = 0.7, 1.3
W0 = 2 * math.pi * F0
FILTERS = [
    ("exponential", {"sigma": 2.0, "mu": 2.0}),
    ("exp_cosine", {"sigma": 2.0, "mu": 2.0, "f0": 1.0}),
    ("exp_cosine_sine", {"sigma": 2.0, "mu": 2.0, "f0": 1.0, "b": 2.0, "c": 0.5}),  # the manual's figure
    ("exp_cosine_sine", {"sigma": 1.0, "mu": MU, "f0": F0, "b": 1.0, "c": MU / W0}),  # the manual's filter
    ("exp_cosine_sine", {"sigma": 1.0, "mu": MU, "f0": F0, "b": 1.0, "c": -0.9 * MU / W0}),
]


@pytest.mark.parametrize(("model", "p"), FILTERS)
def test_the_exact_discrete_filter_has_the_models_acf_at_every_lag(model, p):
    f = shaping_filter(model, p)
    assert f.valid
    lags = np.arange(0, 2000)
    assert np.allclose(
        discrete_acf(f, lags, FS), manual_acf(model, p, lags), rtol=0, atol=1e-12 * p["sigma"] ** 2
    )


@pytest.mark.parametrize(("model", "p"), FILTERS)
def test_the_simulated_component_has_the_models_acf(model, p):
    f = shaping_filter(model, p)
    n = 200_000
    x = simulate(f, n, FS, np.random.default_rng(5))
    acf = autocorrelation([x], FS, max_lag=400)
    truth = manual_acf(model, p, np.arange(401))
    # Bartlett: the standard error of each ACF value, from the model itself
    c = bartlett_c(model, p, 0.0, FS, n, 800)
    se = np.sqrt((c[0] + c[2 * np.arange(401)]) / n)
    assert np.all(np.abs(acf.unbiased_v2 - truth) < 5 * se)


def test_the_second_order_filter_follows_the_method_notes_not_the_manuals_d():
    p = {"sigma": 1.5, "mu": MU, "f0": F0, "b": 1.0, "c": MU / W0}
    f = shaping_filter("exp_cosine_sine", p)
    d2 = MU**2 + W0**2
    assert f.order == 2 and f.denominator == pytest.approx((1.0, 2 * MU, d2))
    # the manual's own filter: ε̈ + 2μ ε̇ + d² ε = 2dσ√μ·w, no ẇ term
    assert f.numerator == pytest.approx((0.0, 2 * math.sqrt(d2) * 1.5 * math.sqrt(MU)))
    assert "ẇ" not in f.equation and f"{d2:.4g}" in f.equation
    # "d² = b² + c²" would give a process of another variance altogether
    wrong = ShapingFilter(
        "exp_cosine_sine", p, 0.0, 2, True, f.numerator, (1.0, 2 * MU, 1.0 + (MU / W0) ** 2), ""
    )
    assert discrete_acf(wrong, np.array([0]), FS)[0] > 10 * p["sigma"] ** 2


def test_a_general_second_order_model_needs_a_zero():
    p = {"sigma": 1.0, "mu": MU, "f0": F0, "b": 1.0, "c": 0.0}
    f = shaping_filter("exp_cosine_sine", p)
    beta1, beta0 = f.numerator
    assert beta1 == pytest.approx(math.sqrt(2 * MU)) and beta0 == pytest.approx(
        math.sqrt(MU**2 + W0**2) * math.sqrt(2 * MU)
    )
    assert "ẇ" in f.equation


def test_an_invalid_correlation_function_has_no_filter():
    f = shaping_filter("exp_cosine_sine", {"sigma": 1.0, "mu": MU, "f0": F0, "b": 1.0, "c": 2 * MU / W0})
    assert not f.valid and f.order is None and "not a valid correlation function" in f.problem.english
    with pytest.raises(ValueError):
        simulate(f, 10, FS, np.random.default_rng(1))
    assert not shaping_filter("exponential", {"sigma": 1.0, "mu": -1.0}).valid


def test_models_without_a_finite_order_filter_are_simulated_as_what_they_are():
    rng = np.random.default_rng(2)
    h = shaping_filter("harmonic", {"A": 2.0, "f0": 5.0}, floor_a=0.0)
    assert h.order is None and h.valid and "no noise filter" in h.equation
    x = simulate(h, 10_000, FS, rng)
    assert np.var(x) == pytest.approx(2.0, rel=0.01) and np.max(np.abs(x)) <= 2.0
    b = shaping_filter("bandlimited_white", {"a": 0.02, "B": 10.0})
    y = simulate(b, 200_000, FS, rng)
    acf = autocorrelation([y], FS, max_lag=50).unbiased_v2
    truth = sampled_acf("bandlimited_white", b.params, 0.0, np.arange(51), FS)
    assert np.max(np.abs(acf - truth)) < 0.03 * truth[0]
    w = shaping_filter("white", {"a": 1e-4}, floor_a=0.0)
    assert w.order == 0 and np.var(simulate(w, 100_000, FS, rng)) == pytest.approx(1e-4 * FS, rel=0.02)


def test_a_fitted_floor_is_simulated_as_white_noise():
    f = shaping_filter("exponential", {"sigma": 1.0, "mu": 1.0}, floor_a=0.01)
    assert "white noise of intensity" in f.equation
    assert discrete_acf(f, np.array([0, 1]), FS)[0] == pytest.approx(1.0 + 0.01 * FS)
    x = simulate(f, 200_000, FS, np.random.default_rng(3))
    assert np.var(x) == pytest.approx(2.0, rel=0.05)


def test_filters_survive_a_json_round_trip():
    for model, p in FILTERS:
        f = shaping_filter(model, p, 0.001)
        assert ShapingFilter.from_json(f.to_json()) == f
