"""The environment sensitivity kernels (5.4.2.2.6) against closed forms."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ecssgyro.analysis.environment import bias_change, vector_sensitivity
from ecssgyro.core.errors import AnalysisError

#: Field steps of a Helmholtz test: zero, then +-B along X, Y and Z (T).
B = 1e-3
STEPS = np.array(
    [
        [0, 0, 0],
        [B, 0, 0],
        [-B, 0, 0],
        [0, 0, 0],
        [0, B, 0],
        [0, -B, 0],
        [0, 0, 0],
        [0, 0, B],
        [0, 0, -B],
        [0, 0, 0],
    ],
    dtype=float,
)


def test_noiseless_steps_give_the_sensitivity_vector_exactly() -> None:
    k = np.array([2e-3, -1e-3, 4e-3])
    bias = 1e-6 + STEPS @ k
    fit = vector_sensitivity(STEPS, bias, np.full(10, 1e-9), quantity="field", must_contain="")
    assert fit.sensitivity == pytest.approx(tuple(k), rel=1e-9)
    assert fit.intercept == pytest.approx(1e-6, rel=1e-9)
    assert fit.magnitude == pytest.approx(math.sqrt(4 + 1 + 16) * 1e-3, rel=1e-9)
    assert fit.largest_applied == pytest.approx(B)


def test_the_standard_error_is_the_closed_form_of_the_design() -> None:
    """Each component is read from its +-B pair only (the design is orthogonal to the others
    and to the intercept): sigma_k = sigma / (B sqrt 2). With noise drawn at the stated sigma,
    the fit states that error, and its estimates scatter by it over many trials."""
    sigma = 1e-7
    rng = np.random.default_rng(3)
    k = np.array([5e-4, 0.0, -2e-4])
    estimates = []
    for _ in range(2000):
        bias = STEPS @ k + rng.normal(0.0, sigma, 10)
        fit = vector_sensitivity(STEPS, bias, np.full(10, sigma), quantity="f", must_contain="")
        estimates.append(fit.sensitivity)
    closed = sigma / (B * math.sqrt(2.0))
    # the stated error: never below the closed form (the Birge ratio only inflates)
    assert min(fit.uncertainties) >= closed * (1 - 1e-12)
    scatter = np.std(np.array(estimates), axis=0, ddof=1)
    assert scatter == pytest.approx([closed] * 3, rel=0.05)
    mean = np.mean(np.array(estimates), axis=0)
    assert mean == pytest.approx(k, abs=4 * closed / math.sqrt(2000))


def test_the_magnitude_uncertainty_projects_the_covariance_on_the_direction() -> None:
    """k along X alone: the magnitude's error is the X component's, sigma / (B sqrt 2)."""
    sigma = 2e-8
    bias = STEPS @ np.array([1e-2, 0.0, 0.0])
    fit = vector_sensitivity(STEPS, bias, np.full(10, sigma), quantity="f", must_contain="")
    assert fit.magnitude_uncertainty == pytest.approx(sigma / (B * math.sqrt(2.0)), rel=1e-6)


def test_a_direction_never_stepped_is_refused_by_name() -> None:
    flat = STEPS.copy()
    flat[:, 1] = 0.0
    with pytest.raises(AnalysisError, match="never varied along Y"):
        vector_sensitivity(flat, np.zeros(10), np.ones(10), quantity="field", must_contain="")


def test_the_change_under_vibration_is_the_difference_of_weighted_means() -> None:
    """Quiet windows of sigma 1 and 2, shaken windows of sigma 1: weighted means and the
    root sum of their variances, 1 / sum(1 / sigma^2) each."""
    estimates = [1.0, 3.0, 1.2, 2.0, 3.4]
    sigmas = [1.0, 1.0, 2.0, 1.0, 1.0]
    shaken = [False, True, False, False, True]
    found = bias_change(estimates, sigmas, shaken, what="test")
    quiet_weights = np.array([1.0, 0.25, 1.0])
    quiet = float(np.sum(quiet_weights * np.array([1.0, 1.2, 2.0])) / quiet_weights.sum())
    assert found.change == pytest.approx(3.2 - quiet, rel=1e-12)
    # scatter within the groups is larger than stated: the Birge ratio inflates the error
    residuals = np.array([1.0, 1.2, 2.0]) - quiet
    chi2 = float(np.sum(quiet_weights * residuals**2) + 0.2**2 * 2)
    stated = math.sqrt(1 / quiet_weights.sum() + 1 / 2.0)
    assert found.uncertainty == pytest.approx(stated * math.sqrt(max(1.0, chi2 / 3)), rel=1e-9)
    assert (found.on, found.off) == (2, 3)


def test_the_change_needs_quiet_and_shaken_windows() -> None:
    with pytest.raises(AnalysisError, match="both with and without"):
        bias_change([1.0, 2.0], [1.0, 1.0], [True, True], what="unit X")
