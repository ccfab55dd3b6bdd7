"""Bias estimators (5.4.2.3) on synthetic records with known truth."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ecssgyro.analysis.bias import (
    TemperatureRamp,
    advised_observation_time,
    bias_per_window,
    bias_stability,
    environment_repeatability,
    estimate_bias,
    gradient_sensitivity,
    magnetic_sensitivity,
    maximum_over_life,
    switch_on_repeatability,
    thermal_sensitivity,
)
from ecssgyro.analysis.earth import earth_rate_on_axis
from ecssgyro.core.errors import AnalysisError

DEG_PER_H = math.pi / 180 / 3600
LATITUDE = math.radians(43.6)


def static_record(
    bias: float, seconds: float = 1000.0, rate_hz: float = 10.0, noise: float = 0.0, seed: int = 1
) -> tuple[np.ndarray, np.ndarray]:
    t = np.arange(int(seconds * rate_hz)) / rate_hz
    earth = earth_rate_on_axis("up", LATITUDE).estimate
    rng = np.random.default_rng(seed)
    return t, bias + earth + noise * rng.standard_normal(len(t))


def test_bias_exact_without_noise() -> None:
    t, rate = static_record(0.5 * DEG_PER_H)
    earth = earth_rate_on_axis("up", LATITUDE).estimate
    result = estimate_bias(t, rate, earth_rate=earth)
    assert result.estimate == pytest.approx(0.5 * DEG_PER_H, rel=1e-10)
    assert result.uncertainty == pytest.approx(0.0, abs=1e-18)
    assert result.observation_time == pytest.approx(1000.0)


def test_bias_includes_applied_rate() -> None:
    t, rate = static_record(0.1 * DEG_PER_H)
    earth = earth_rate_on_axis("up", LATITUDE).estimate
    result = estimate_bias(t, rate + 1e-3, applied_rate=1e-3, earth_rate=earth)
    assert result.estimate == pytest.approx(0.1 * DEG_PER_H, rel=1e-8)


def test_bias_with_white_noise_within_uncertainty() -> None:
    # White rate noise, std 10 deg/h at 10 Hz: standard error over 1000 s = 10/sqrt(1e4) deg/h.
    earth = earth_rate_on_axis("up", LATITUDE).estimate
    misses = 0
    for seed in range(20):
        t, rate = static_record(1 * DEG_PER_H, noise=10 * DEG_PER_H, seed=seed)
        result = estimate_bias(t, rate, earth_rate=earth)
        assert result.uncertainty == pytest.approx(0.1 * DEG_PER_H, rel=0.35)
        misses += abs(result.estimate - 1 * DEG_PER_H) > 2 * result.uncertainty
    assert misses <= 4  # about 5 % expected outside 2 sigma


def test_noise_check_third_and_tenth() -> None:
    t, rate = static_record(0.0, noise=10 * DEG_PER_H)
    loose = estimate_bias(t, rate, criterion=5 * DEG_PER_H)
    assert loose.noise is not None and loose.noise.below_third and loose.noise.below_tenth
    tight = estimate_bias(t, rate, criterion=0.5 * DEG_PER_H)
    assert tight.noise is not None and tight.noise.below_third and not tight.noise.below_tenth


def test_windows() -> None:
    t, rate = static_record(0.2 * DEG_PER_H, seconds=1050)
    windows = bias_per_window(
        t, rate, 100.0, earth_rate=earth_rate_on_axis("up", LATITUDE).estimate
    )
    assert len(windows.estimates) == 10
    np.testing.assert_allclose(windows.values, 0.2 * DEG_PER_H, rtol=1e-9)
    assert windows.spread.peak_to_peak == pytest.approx(0.0, abs=1e-15)


def test_advised_time_at_adev_minimum() -> None:
    # White noise plus a rate ramp: ADEV falls as tau^-1/2 then rises as tau; minimum where
    # N^2/tau = R^2 tau^2 / 2 roughly, i.e. tau = (2 N^2 / R^2)^(1/3).
    rng = np.random.default_rng(3)
    fs, n = 1.0, 200_000
    t = np.arange(n) / fs
    arw, ramp = 1e-5, 1e-11
    rate = arw * math.sqrt(fs) * rng.standard_normal(n) + ramp * t
    advised = advised_observation_time(t, rate)
    expected = (2 * arw**2 / ramp**2) ** (1 / 3)  # ~ 5800 s
    assert advised.reached_minimum
    assert expected / 2.5 < advised.observation_time < expected * 2.5


def test_advised_time_on_white_noise_has_no_minimum() -> None:
    rng = np.random.default_rng(4)
    t = np.arange(10_000.0)
    advised = advised_observation_time(t, rng.standard_normal(10_000))
    assert not advised.reached_minimum


def test_repeatability_stability_life() -> None:
    t, _ = static_record(0.0, seconds=10)
    runs = [estimate_bias(t, np.full(len(t), b)) for b in (1e-6, 3e-6, 2e-6)]
    switch_on = switch_on_repeatability(runs)
    assert switch_on.estimate == pytest.approx(2e-6)
    assert switch_on.spread.max_deviation == pytest.approx(1e-6)
    assert switch_on.spread.sigma == pytest.approx(1e-6)
    stability = bias_stability(runs)
    assert stability.estimate == pytest.approx(2e-6)
    change = environment_repeatability(runs[0], runs[1])
    assert change.estimate == pytest.approx(2e-6)
    life = maximum_over_life([*runs, estimate_bias(t, np.full(len(t), -5e-6))])
    assert life.estimate == pytest.approx(5e-6) and life.index == 3


def test_repeatability_needs_two_runs() -> None:
    t, rate = static_record(0.0, seconds=10)
    with pytest.raises(AnalysisError, match="at least 2 estimates"):
        switch_on_repeatability([estimate_bias(t, rate)])


def test_thermal_sensitivity_recovers_slope() -> None:
    slope = 0.01 * DEG_PER_H  # per K
    temperatures = np.array([263.15, 283.15, 303.15, 323.15])
    t = np.arange(1000.0)
    rng = np.random.default_rng(5)
    exact = [estimate_bias(t, np.full(1000, 1e-6 + slope * (k - 293.15))) for k in temperatures]
    result = thermal_sensitivity(temperatures, exact)
    assert result.estimate == pytest.approx(slope, rel=1e-9)
    assert result.variation == pytest.approx(slope * 60, rel=1e-9)
    noisy = [
        estimate_bias(t, 1e-6 + slope * (k - 293.15) + 1e-6 * rng.standard_normal(1000))
        for k in temperatures
    ]
    result = thermal_sensitivity(temperatures, noisy)
    assert abs(result.estimate - slope) < 3 * result.uncertainty


def test_thermal_sensitivity_needs_two_temperatures() -> None:
    t = np.arange(100.0)
    runs = [estimate_bias(t, np.full(100, 1e-6))] * 3
    with pytest.raises(AnalysisError, match="two temperatures"):
        thermal_sensitivity([293.0, 293.0, 293.0], runs)


def test_magnetic_sensitivity() -> None:
    t = np.arange(100.0)
    fields = np.array([-1e-4, 0.0, 1e-4])
    runs = [estimate_bias(t, np.full(100, 2e-6 + 0.05 * b)) for b in fields]
    assert magnetic_sensitivity(fields, runs).estimate == pytest.approx(0.05, rel=1e-9)


def test_gradient_sensitivity_from_both_ramps() -> None:
    k_gradient = 1e-4  # rad/s per K/s
    t = np.arange(0.0, 600.0)
    ramps = []
    for slope in (0.01, -0.01, 0.02):
        temperature = 293.15 + slope * (t - 300.0)
        ramps.append(TemperatureRamp(t, np.full(len(t), 1e-6 + k_gradient * slope), temperature))
    result = gradient_sensitivity(ramps)
    assert result.estimate == pytest.approx(k_gradient, rel=1e-9)
    with pytest.raises(AnalysisError, match="rising and one falling"):
        gradient_sensitivity([ramps[0], ramps[2]])


def test_too_short_record() -> None:
    with pytest.raises(AnalysisError, match="at least 16 samples"):
        estimate_bias(np.arange(5.0), np.zeros(5))
    with pytest.raises(AnalysisError, match="shorter than one window"):
        bias_per_window(np.arange(50.0), np.zeros(50), 100.0)


def thermal_record(seed: int = 0, noise: float = 0.0):  # type: ignore[no-untyped-def]
    """Plateaus at 10, 20, 30 degC joined by +-1 K/min ramps, then back down to 10 degC."""
    rng = np.random.default_rng(seed)
    pieces, level = [], 283.15
    for target in (293.15, 303.15, 283.15):
        pieces.append(np.full(3600, level))
        step = (1 / 60) * np.sign(target - level)
        pieces.append(np.arange(level, target, step))
        level = target
    pieces.append(np.full(3600, level))
    temperature = np.concatenate(pieces)
    t = np.arange(len(temperature), dtype=float)
    k_temp, k_grad = 0.02 * DEG_PER_H, 2.0 * DEG_PER_H * 60  # per K and per K/s
    slope = np.gradient(temperature, t)
    rate = (
        0.3 * DEG_PER_H
        + k_temp * (temperature - 293.15)
        + k_grad * slope
        + noise * rng.standard_normal(len(t))
    )
    return t, rate, temperature, k_temp, k_grad


def test_thermal_sensitivity_from_plateaus_of_a_record() -> None:
    from ecssgyro.analysis.bias import temperature_segments, thermal_sensitivity_from_record

    t, rate, temperature, k_temp, _ = thermal_record()
    segments = temperature_segments(t, temperature, window=60, plateau_slope=1e-4, ramp_slope=1e-3)
    assert len(segments.plateaus) == 4
    assert len(segments.rising) == 2 and len(segments.falling) == 1
    result = thermal_sensitivity_from_record(
        t, rate, temperature, window=60, plateau_slope=1e-4, settle=120
    )
    assert result.estimate == pytest.approx(k_temp, rel=1e-9)
    noisy = thermal_record(seed=3, noise=3 * DEG_PER_H)
    result = thermal_sensitivity_from_record(
        noisy[0], noisy[1], noisy[2], window=60, plateau_slope=1e-4, settle=120
    )
    assert abs(result.estimate - k_temp) < 3 * result.uncertainty


def test_gradient_sensitivity_from_ramps_of_a_record() -> None:
    from ecssgyro.analysis.bias import gradient_sensitivity_from_record

    t, rate, temperature, k_temp, k_grad = thermal_record()
    result = gradient_sensitivity_from_record(
        t, rate, temperature, window=60, ramp_slope=1e-3, thermal_sensitivity=k_temp
    )
    # Ramps are cut at window boundaries, so their ends carry a little plateau: 2 % here.
    assert result.estimate == pytest.approx(k_grad, rel=0.02)


def test_constant_temperature_record_is_refused() -> None:
    from ecssgyro.analysis.bias import thermal_sensitivity_from_record

    t = np.arange(10_000.0)
    with pytest.raises(AnalysisError, match="the test must contain stabilised plateaus"):
        thermal_sensitivity_from_record(
            t, np.zeros(len(t)), np.full(len(t), 293.15), window=60, plateau_slope=1e-4
        )
