"""Datation, latency, start-up and warm-up estimators (5.4.6-5.4.8)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ecssgyro.analysis.timing import (
    delay,
    measurement_latency,
    start_up,
    synchronisation_delay,
    time_tag_quantisation,
    time_tag_scale_factor,
    warm_up,
)
from ecssgyro.core.errors import AnalysisError

DEG_PER_H = math.pi / 180 / 3600


def test_time_tag_quantisation() -> None:
    rng = np.random.default_rng(0)
    quantum = 2.0**-16  # 15.26 us counter
    reference = np.arange(10_000) * 0.01 + 1000.0
    tags = np.round((reference + 3e-5 * rng.standard_normal(len(reference))) / quantum) * quantum
    result = time_tag_quantisation(tags)
    assert result.estimate == pytest.approx(quantum, rel=1e-9)


def test_time_tag_scale_factor_and_jitter() -> None:
    reference = np.arange(0.0, 3600.0, 0.1)
    error_ppm = 25.0
    jitter = np.zeros(len(reference))
    jitter[500] = 4e-6  # one tag late by 4 us
    tags = (1 + error_ppm * 1e-6) * reference + 0.002 + jitter
    result = time_tag_scale_factor(tags, reference)
    assert result.error_ppm == pytest.approx(25.0, abs=1e-6)
    # Consecutive change of datation error: 4 us in and 4 us out (less the tiny fit share).
    assert result.jitter == pytest.approx(4e-6, rel=1e-3)
    rng = np.random.default_rng(1)
    noisy = tags + 1e-5 * rng.standard_normal(len(tags))
    fit = time_tag_scale_factor(noisy, reference)
    assert abs(fit.error_ppm - 25.0) < 3 * fit.error_uncertainty / 1e-6


def test_time_tag_scale_factor_too_short() -> None:
    with pytest.raises(AnalysisError, match="at least three"):
        time_tag_scale_factor([0.0, 1.0], [0.0, 1.0])


def test_delays() -> None:
    sync = np.arange(0.0, 10.0, 0.1)
    dates = sync + 1e-4 + np.tile([0.0, 2e-5], 50)
    result = synchronisation_delay(sync, dates)
    assert result.maximum == pytest.approx(1.2e-4)
    assert result.minimum == pytest.approx(1e-4)
    assert result.mean == pytest.approx(1.1e-4)
    assert measurement_latency(dates, dates + 5e-3).estimate == pytest.approx(5e-3)
    with pytest.raises(AnalysisError, match="ends before it starts"):
        delay([1.0], [0.5], name="latency")


def test_start_up() -> None:
    t = np.arange(0.0, 10.0, 0.01)
    valid = (t >= 1.23).astype(float)
    applied = 1e-2
    rate = np.where(valid > 0, applied * 1.001, 0.0)
    result = start_up(t, rate, valid, switch_on_time=0.2, applied_rate=applied)
    assert result.duration == pytest.approx(1.03, abs=1e-9)
    assert result.relative_error == pytest.approx(1e-3, rel=1e-6)
    with pytest.raises(AnalysisError, match="no valid output"):
        start_up(t, rate, np.zeros(len(t)), switch_on_time=0.0)


def test_warm_up_exponential_settling() -> None:
    tau, amplitude, final = 300.0, 10 * DEG_PER_H, 0.5 * DEG_PER_H
    t = np.arange(0.0, 6000.0, 1.0)
    rate = final + amplitude * np.exp(-t / tau)
    tolerance = 0.1 * DEG_PER_H
    result = warm_up(t, rate, tolerance=tolerance, window=10.0)
    # Settles when amplitude exp(-t/tau) < tolerance: t = tau ln(100) = 1381.6 s (window 10 s).
    assert abs(result.duration - tau * math.log(amplitude / tolerance)) <= 20.0
    expected_excess = amplitude * tau * (1 - math.exp(-result.duration / tau))
    assert result.excess_drift == pytest.approx(expected_excess, rel=1e-2)
    assert result.stabilised_bias == pytest.approx(final, rel=1e-6)


def test_warm_up_never_settles() -> None:
    t = np.arange(0.0, 1000.0, 1.0)
    with pytest.raises(AnalysisError, match="does not settle"):
        warm_up(t, 1e-6 * t, tolerance=1e-7, window=10.0)


@pytest.mark.parametrize("true_end", [0.0, 3.0, 130.0, 250.0, 470.0])
def test_warm_up_is_resolved_to_one_window(true_end: float) -> None:
    """A bias step 2 deg/h above the stabilised 0.5 deg/h until `true_end`, windows of
    100 s: the end and the drift integrated to it lie within the value and its uncertainty,
    the resolution limit of the window, and a warm-up shorter than the resolution is
    reported as a bound of one window, not as zero. (A step shorter than tolerance/step of a
    window, 5 s here, moves no window mean past the tolerance: it is not seen.)"""
    t = np.arange(0.0, 5000.0, 1.0)
    final = 0.5 * DEG_PER_H
    rate = final + np.where(t < true_end, 2.0 * DEG_PER_H, 0.0)
    result = warm_up(t, rate, tolerance=0.1 * DEG_PER_H, window=100.0)
    assert result.duration_uncertainty == pytest.approx(50.0)
    assert abs(result.duration - true_end) <= result.duration_uncertainty
    true_drift = final * true_end + 2.0 * DEG_PER_H * true_end
    assert abs(result.integrated_drift - true_drift) <= result.drift_uncertainty * (1 + 1e-9)
    assert result.settled_in_first_window == (true_end <= 100.0 * 0.05)
    if result.settled_in_first_window:
        # the first window is already within the tolerance: a warm-up of at most 100 s,
        # whose drift is at most the bias over that window
        assert result.duration == pytest.approx(50.0)
        assert result.integrated_drift > 0.0
        assert result.integrated_drift + result.drift_uncertainty >= final * 100.0 * (1 - 1e-9)
