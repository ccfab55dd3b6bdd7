"""Scale factor estimators (5.4.4.3) on synthetic motion-table runs with known truth."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ecssgyro.analysis.earth import earth_rate_on_table
from ecssgyro.analysis.scale_factor import (
    RateRun,
    asymmetry,
    deadband,
    fit_scale_factor,
    low_rate_nonlinearity,
    nonlinearity_over,
    rate_from_increments,
    repeatability,
    run_mean,
    stability,
    thermal_sensitivity,
)
from ecssgyro.core.errors import AnalysisError

DEG = math.pi / 180
DEG_PER_H = DEG / 3600
LATITUDE = 43.6 * DEG
EARTH = earth_rate_on_table("up", "up", LATITUDE).mean_over_revolutions


def make_run(
    table_rate_deg_s: float,
    *,
    error_ppm: float = 100.0,
    bias: float = 0.0,
    seconds: float | None = None,
    fs: float = 100.0,
    noise: float = 0.0,
    wobble: float = 0.0,
    seed: int = 0,
    temperature: float | None = None,
) -> RateRun:
    """A gyro reading (rate + bias) / (1 + error): SF * measurement = rate + bias (5.4.1)."""
    w = table_rate_deg_s * DEG
    if seconds is None:
        seconds = 1.3 * 2 * math.pi / abs(w)
    t = np.arange(round(seconds * fs) + 1) / fs
    rng = np.random.default_rng(seed)
    true_rate = w + EARTH + wobble * np.cos(w * t)
    output = (true_rate + bias) / (1 + error_ppm * 1e-6) + noise * rng.standard_normal(len(t))
    return RateRun(t, output, w, EARTH, temperature)


RATES = (-100.0, -30.0, -10.0, 10.0, 30.0, 100.0)


def test_exact_scale_factor_and_bias() -> None:
    runs = [make_run(r, bias=2 * DEG_PER_H, wobble=1e-4) for r in RATES]
    fit = fit_scale_factor(runs)
    assert fit.error_ppm == pytest.approx(100.0, abs=1e-6)
    # The output reads 1/(1 + 100 ppm) of the input: -99.99 ppm in the output-gain sense.
    assert fit.output_gain_error / 1e-6 == pytest.approx(1e6 / (1 + 1e-4) - 1e6, abs=1e-6)
    assert fit.bias == pytest.approx(2 * DEG_PER_H, rel=1e-6)
    assert fit.positive
    np.testing.assert_allclose(fit.nonlinearity, 0.0, atol=1e-12)
    assert all(r.revolutions == 1 for r in fit.runs)


def test_sign_convention_positive_rotation_positive_scale_factor() -> None:
    fit = fit_scale_factor([make_run(r) for r in (-10.0, 10.0)])
    assert fit.scale_factor > 0 and fit.positive
    inverted = [
        RateRun(r.reference_time, -r.output, r.table_rate, r.earth_rate)
        for r in (make_run(-10.0), make_run(10.0))
    ]
    assert not fit_scale_factor(inverted).positive


def test_noisy_scale_factor_within_uncertainty() -> None:
    misses = 0
    for seed in range(10):
        runs = [make_run(r, noise=0.01 * DEG, seed=seed * 10 + i) for i, r in enumerate(RATES)]
        fit = fit_scale_factor(runs)
        misses += abs(fit.error_ppm - 100.0) > 3 * fit.error_uncertainty / 1e-6
    assert misses <= 1


def test_increments_give_same_rate() -> None:
    run = make_run(10.0)
    increments = np.concatenate([[0.0], run.output[1:] * np.diff(run.reference_time)])
    rates = rate_from_increments(run.reference_time, increments)
    np.testing.assert_allclose(rates, run.output[1:])


def test_whole_revolutions_cut() -> None:
    mean = run_mean(make_run(10.0, error_ppm=0.0, wobble=1e-3))
    assert mean.duration == pytest.approx(36.0)
    assert mean.measured_rate == pytest.approx(10 * DEG + EARTH, rel=1e-12)


def test_nonlinearity_matches_independent_polyfit() -> None:
    rates = np.array(RATES) * DEG
    bump = {30.0: 50e-6}  # 50 ppm extra output at +30 deg/s
    runs = []
    for r in RATES:
        run = make_run(r, error_ppm=0.0)
        runs.append(
            RateRun(
                run.reference_time,
                run.output * (1 + bump.get(r, 0.0)),
                run.table_rate,
                run.earth_rate,
            )
        )
    fit = fit_scale_factor(runs)
    applied = rates + EARTH
    measured = applied * np.array([1 + bump.get(r, 0.0) for r in RATES])
    gain, offset = np.polyfit(applied, measured, 1)
    expected = (measured - (gain * applied + offset)) / gain / np.abs(applied)
    np.testing.assert_allclose(fit.nonlinearity, expected, atol=1e-12)
    whole = nonlinearity_over(fit, 0.0, 200 * DEG)
    assert whole.estimate == pytest.approx(float(np.max(np.abs(expected))))
    assert whole.spread.peak_to_peak == pytest.approx(float(np.ptp(expected)))
    low = low_rate_nonlinearity(fit, 5 * DEG, 15 * DEG)
    assert len(low.rates) == 2
    with pytest.raises(AnalysisError, match="whole input range"):
        nonlinearity_over(fit, 200 * DEG, 300 * DEG)


def test_asymmetry() -> None:
    # SF = 1 + 100 ppm for positive rates, 1 - 100 ppm for negative: asymmetry = +200 ppm.
    runs = [make_run(r, error_ppm=100.0 if r > 0 else -100.0) for r in RATES]
    result = asymmetry(fit_scale_factor(runs))
    assert result.estimate / 1e-6 == pytest.approx(200.0, abs=1e-3)
    assert result.bias == pytest.approx(0.0, abs=1e-15)


def test_needs_both_directions() -> None:
    with pytest.raises(AnalysisError, match="positive and at negative"):
        fit_scale_factor([make_run(r) for r in (10.0, 30.0)])
    with pytest.raises(AnalysisError, match="positive and at negative"):
        fit_scale_factor([make_run(10.0), make_run(10.0, seed=1)])


def test_a_turn_short_by_its_transition_samples_counts_as_whole() -> None:
    """Exactly one turn, less the one or two samples the table's start and stop take."""
    for short in (0, 1, 2):  # 10 deg/s at 100 Hz: one turn is 36 s, 3600 intervals
        mean = run_mean(make_run(10.0, error_ppm=0.0, seconds=36.0 - short / 100.0))
        assert mean.revolutions == 1.0
        assert mean.measured_rate == pytest.approx(10 * DEG + EARTH, rel=1e-12)
    with pytest.raises(AnalysisError, match=r"covers 0\.9992 revolutions, 3 samples short"):
        run_mean(make_run(10.0, seconds=36.0 - 3 / 100.0))


def test_needs_a_whole_revolution() -> None:
    with pytest.raises(AnalysisError, match="whole table revolution"):
        run_mean(make_run(1.0, seconds=100.0))
    assert run_mean(make_run(1.0, seconds=100.0), whole_revolutions=False).samples == 10_000


def test_a_run_over_exactly_one_revolution_is_one_whole_revolution() -> None:
    # A table turned over exactly one revolution at 1 deg/s, read at 100 Hz: the samples
    # wholly inside the run span 360 s less one or two intervals. That run used to be
    # refused ('covers 1 revolutions'), so a profile had to ask for more than one.
    for short in (1, 2):
        run = make_run(1.0, seconds=360.0 - short / 100.0, wobble=1e-3)
        mean = run_mean(run)
        assert mean.revolutions == 1.0
        # the once-per-revolution term still cancels: only the scale factor error remains
        assert mean.measured_rate == pytest.approx((DEG + EARTH) / (1 + 100e-6), rel=5e-6)
    with pytest.raises(AnalysisError, match=r"covers 0\.9999 revolutions"):
        run_mean(make_run(1.0, seconds=360.0 - 3 / 100.0))


def test_deadband_staircase() -> None:
    limit = 0.01 * DEG
    runs = []
    for r in np.arange(-0.05, 0.0501, 0.005):
        w = r * DEG
        t = np.arange(1001) / 10.0
        out = np.zeros(len(t)) if abs(w) < limit - 1e-15 else np.full(len(t), w)
        runs.append(run_mean(RateRun(t, out, w), whole_revolutions=False))
    band = deadband(runs)
    assert band.low == pytest.approx(-0.005 * DEG, abs=1e-12)
    assert band.high == pytest.approx(0.005 * DEG, abs=1e-12)
    assert band.resolved_step == pytest.approx(0.005 * DEG)
    linear = [
        run_mean(RateRun(np.arange(101.0), np.full(101, w), w), whole_revolutions=False)
        for w in (-1e-4, 0.0, 1e-4)
    ]
    assert deadband(linear).width == 0.0


def test_repeatability_stability_thermal() -> None:
    fits = [
        fit_scale_factor([make_run(r, error_ppm=e) for r in (-30.0, 30.0)])
        for e in (100.0, 120.0, 140.0)
    ]
    assert repeatability(fits).estimate / 1e-6 == pytest.approx(40.0, abs=1e-6)
    assert stability(fits).spread.sigma / 1e-6 == pytest.approx(20.0, abs=1e-6)
    sens = thermal_sensitivity([273.15, 293.15, 313.15], fits)
    assert sens.estimate / 1e-6 == pytest.approx(1.0, rel=1e-3)  # ppm per K (1/(1+e) ~ e)
    with pytest.raises(AnalysisError, match="two temperatures"):
        thermal_sensitivity([293.15] * 3, fits)


def test_constant_rate_segments() -> None:
    from ecssgyro.analysis.scale_factor import constant_rate_segments

    applied = np.concatenate([np.zeros(30), np.full(50, 0.1), np.full(5, 0.2), np.full(40, -0.1)])
    segments = constant_rate_segments(applied, settle=2)
    assert [(s.start, s.stop) for s in segments] == [(2, 30), (32, 80), (87, 125)]
