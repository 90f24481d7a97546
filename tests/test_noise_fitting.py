"""Fitting the manual's models: synthetic processes of known parameters are recovered within
their reported uncertainty, and AIC (on the PSD) picks the model they were made from."""

from __future__ import annotations

import math

import numpy as np
import pytest
from noise_synthetic import FS, PROCESSES, manual_acf, synthesize

from gyrosoft.analysis.noise import fitting, models
from gyrosoft.analysis.noise.correlation import autocorrelation
from gyrosoft.analysis.noise.spectrum import welch

N = 100_000
TOLERANCE_SE = 3.5  # an honest standard error puts |error| beyond 3.5 se once in 2000


@pytest.fixture(scope="module", params=sorted(PROCESSES))
def fitted(request):
    name = request.param
    x = synthesize(name, N, seed=1)
    spectrum = welch([x], FS)
    acf = autocorrelation([x], FS, max_lag=spectrum.segment_samples)
    return name, fitting.compare_models(spectrum, acf)


def test_aic_picks_the_model_the_process_was_made_from(fitted):
    name, comparison = fitted
    assert comparison.best == PROCESSES[name][0]


@pytest.mark.parametrize("target", ["psd", "acf"])
def test_parameters_are_recovered_within_their_standard_errors(fitted, target):
    name, comparison = fitted
    model, truth, floor = PROCESSES[name]
    fit = comparison.psd_fit(model) if target == "psd" else comparison.acf_fit(model)
    assert fit.ok
    for symbol, value in truth.items():
        if symbol in fit.fixed:
            assert fit.params[symbol] == value and math.isnan(fit.stderr[symbol])
            continue
        se = fit.stderr[symbol]
        # An uncertainty that says something: a fraction of the value, or for c (which may be 0)
        # of its valid range |c| ≤ bμ/ω0. The ACF's least squares are the less precise.
        scale = truth["b"] * truth["mu"] / (2 * math.pi * truth["f0"]) if symbol == "c" else abs(value)
        assert 0 < se < (0.1 if target == "psd" else 0.5) * scale, (symbol, se)
        assert abs(fit.params[symbol] - value) < TOLERANCE_SE * se, (symbol, fit.params[symbol], value, se)
    if floor and target == "psd":
        assert abs(fit.floor_a - floor) < TOLERANCE_SE * fit.floor_a_stderr


def test_standard_errors_match_the_scatter_over_realisations():
    """Over 12 records the spread of the estimates is what the standard errors say."""
    estimates, errors = [], []
    for seed in range(12):
        x = synthesize("gauss_markov", 20_000, seed=100 + seed)
        fit = fitting.fit_psd(welch([x], FS), "exponential")
        estimates.append(fit.params["mu"])
        errors.append(fit.stderr["mu"])
    ratio = np.std(estimates, ddof=1) / np.mean(errors)
    assert 0.6 < ratio < 1.5


def test_white_noise_is_not_mistaken_for_a_line_or_a_band():
    """The frequency a fit searches for costs 2·ln(bins): with plain AIC the largest of a
    thousand noise peaks would pass for a harmonic."""
    for seed in range(3):
        x = synthesize("white", 50_000, seed=20 + seed)
        spectrum = welch([x], FS)
        comparison = fitting.compare_models(spectrum, None)
        assert comparison.best == "white"
        harmonic, white = comparison.psd_fit("harmonic"), comparison.psd_fit("white")
        plain_aic_harmonic = harmonic.aic - 2 * math.log(harmonic.n_points) + 2
        assert plain_aic_harmonic < white.aic  # plain AIC would have chosen a line


def test_the_best_is_the_simplest_within_two_of_the_lowest_aic():
    fits = [
        fitting.Fit("exponential", "psd", {}, {}, 0.0, 0.0, 100.0, 0.0, 10, 3),
        fitting.Fit("exp_cosine", "psd", {}, {}, 0.0, 0.0, 98.5, 0.0, 10, 4),
        fitting.Fit("exp_cosine_sine", "psd", {}, {}, 0.0, 0.0, 101.0, 0.0, 10, 5),
    ]
    assert fitting.choose(fits) == "exponential"
    assert (
        fitting.choose([*fits[:1], fitting.Fit("exp_cosine", "psd", {}, {}, 0, 0, 97.0, 0, 10, 4)])
        == "exp_cosine"
    )


def test_the_expected_welch_estimate_is_the_mean_of_welch_estimates():
    """The model curve the PSD fit uses (leakage and aliasing included) is what Welch's
    estimate averages to: checked on the second-order process over many frames."""
    model, p, _ = PROCESSES["second_order"]
    x = synthesize("second_order", 400_000, seed=3)
    spectrum = welch([x], FS, segment=256)
    expected = fitting.expected_welch(spectrum, model, p)
    bins = slice(1, 128)
    ratio = spectrum.psd_v2_per_hz[bins] / expected[bins]
    # each bin's estimate is χ²_ν/ν around the expectation: ν ≈ 5900 here, so ±4 % at 3σ
    assert np.all(np.abs(ratio - 1) < 4 * math.sqrt(2 / spectrum.dof))
    assert abs(np.mean(ratio) - 1) < 0.01


@pytest.mark.parametrize(
    ("model", "p", "floor"),
    [
        ("exponential", {"sigma": 1.0, "mu": 3.0}, 0.001),
        ("exp_cosine", {"sigma": 1.0, "mu": 3.0, "f0": 2.0}, 0.0),
        ("exp_cosine_sine", {"sigma": 1.0, "mu": 3.0, "f0": 2.0, "b": 1.0, "c": 0.2}, 0.002),
        ("white", {"a": 0.01}, 0.0),
    ],
)
def test_bartlett_sums_in_closed_form_equal_the_direct_sums(model, p, floor):
    lags = np.arange(-20_000, 20_301)
    g = fitting.sampled_acf(model, p, floor, np.abs(lags), FS)
    direct = np.array([np.dot(g[:40_001], g[d : d + 40_001]) for d in range(300)])
    closed = fitting.bartlett_c(model, p, floor, FS, 1_000_000, 299)
    assert np.allclose(closed, direct, rtol=1e-12, atol=1e-12 * direct[0])


def test_a_model_with_too_few_points_says_so():
    x = synthesize("white", 64, seed=1)
    spectrum = welch([x], FS, segment=8)
    fit = fitting.fit_psd(spectrum, "exp_cosine_sine")
    assert not fit.ok and "too few spectral bins" in fit.problem.english
    assert fitting.choose([fit]) is None


def test_fits_survive_a_json_round_trip(fitted):
    _, comparison = fitted
    again = fitting.ModelComparison.from_json(comparison.to_json())
    assert again.to_json() == comparison.to_json()
    assert again.best == comparison.best


@pytest.mark.parametrize(
    ("model", "p"),
    [
        ("exponential", {"sigma": 1e-3, "mu": 0.5}),
        ("exp_cosine", {"sigma": 1e-3, "mu": 0.8, "f0": 2.0}),
        ("exp_cosine_sine", {"sigma": 2.0, "mu": 2.0, "f0": 1.0, "b": 2.0, "c": 0.5}),  # the manual's figure
        ("bandlimited_white", {"a": 2e-8, "B": 12.0}),
    ],
)
def test_the_models_are_the_manuals_formulas(model, p):
    lags = np.arange(0, 500)
    assert np.allclose(models.acf(model, lags / FS, p, FS), manual_acf(model, p, lags), rtol=1e-12, atol=0)
