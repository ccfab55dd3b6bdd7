"""TOTDEV and Theo1 against Stable32's tables and allantools, and Theo1's expected value per term.

Stable32 prints five significant digits: deviations are compared to 1e-4 relative. Its
intervals come from its own chi-square approximation (allantoolkit's notes on CICS3.c), so the
interval ends are compared to 5e-4; the measured differences are below 4e-4. The interval
ratios low / value and high / value depend on the EDF alone, which lets the Sr87 table (whose
phase data is not needed) check the flicker-rate Theo1 EDF.
"""

from __future__ import annotations

from pathlib import Path

import allantools
import numpy as np
import pytest

from ecssgyro.analysis.total_deviation import (
    Estimator,
    chi_square_band,
    confidence_interval,
    decimation_for,
    rate_angle,
    theo1_deviation,
    theo1_edf,
    theo1_factors,
    theo1_unit_variance,
    total_deviation,
    totdev_edf,
)
from ecssgyro.core.errors import AnalysisError

HERE = Path(__file__).parent / "stable32"
VALUE_TOLERANCE = 1e-4
INTERVAL_TOLERANCE = 5e-4


def phase_dat() -> np.ndarray:
    return np.loadtxt(HERE / "PHASE.DAT")


def table(name: str) -> np.ndarray:
    """Columns: m, tau, terms, alpha, low, deviation, high."""
    return np.loadtxt(HERE / name)


@pytest.mark.parametrize("name", ["phase_dat_totdev.txt", "phase_dat_totdev_octave.txt"])
def test_totdev_matches_stable32(name: str) -> None:
    rows = table(name)
    result = total_deviation(phase_dat(), 1.0, rows[:, 0].astype(int))
    assert result.estimator is Estimator.TOTDEV
    np.testing.assert_allclose(result.tau, rows[:, 1])
    np.testing.assert_allclose(result.deviation, rows[:, 5], rtol=VALUE_TOLERANCE)
    np.testing.assert_array_equal(result.terms, rows[:, 2])


def test_totdev_interval_matches_stable32_white_rate() -> None:
    rows = table("phase_dat_totdev_octave.txt")
    result = total_deviation(phase_dat(), 1.0, rows[:, 0].astype(int))
    interval = confidence_interval(result, rows[:, 3].astype(int), 0.683)
    np.testing.assert_allclose(interval.low, rows[:, 4], rtol=INTERVAL_TOLERANCE)
    np.testing.assert_allclose(interval.high, rows[:, 6], rtol=INTERVAL_TOLERANCE)
    # SP 1065 table 8 for white frequency noise: 1.5 N / m
    np.testing.assert_allclose(interval.edf, 1.5 * 1001 / rows[:, 0])


@pytest.mark.parametrize(
    "name", ["phase_dat_theo1_alpha0.txt", "phase_dat_theo1_alpha0_decade.txt"]
)
def test_theo1_matches_stable32(name: str) -> None:
    """Stable32 with alpha = 0 applies no bias correction: the raw Theo1."""
    rows = table(name)
    result = theo1_deviation(phase_dat(), 1.0, rows[:, 0].astype(int))
    np.testing.assert_allclose(result.tau, rows[:, 1])
    np.testing.assert_allclose(result.deviation, rows[:, 5], rtol=VALUE_TOLERANCE)
    np.testing.assert_allclose(result.terms, rows[:, 2], rtol=VALUE_TOLERANCE)


@pytest.mark.parametrize(
    ("name", "n_phase"),
    [("phase_dat_theo1_alpha1_octave.txt", 1001), ("sr87_theo1_alpha-1_decade.txt", 1253)],
)
def test_theo1_interval_matches_stable32(name: str, n_phase: int) -> None:
    rows = table(name)
    edf = np.array([theo1_edf(int(a), n_phase, int(m)) for m, a in rows[:, [0, 3]]])
    low, high = chi_square_band(rows[:, 5], edf, 0.683)
    np.testing.assert_allclose(low, rows[:, 4], rtol=INTERVAL_TOLERANCE)
    np.testing.assert_allclose(high, rows[:, 6], rtol=INTERVAL_TOLERANCE)


def test_against_allantools_on_random_rate() -> None:
    rng = np.random.default_rng(20261217)
    rate = 2.0 + rng.normal(size=3000) + np.cumsum(rng.normal(scale=0.02, size=3000))
    angle = rate_angle(rate, 0.5)
    factors = [1, 3, 10, 100, 1000, 1499]
    ours = total_deviation(angle, 0.5, factors)
    _, theirs, _, _ = allantools.totdev(rate, rate=2.0, data_type="freq", taus=ours.tau)
    np.testing.assert_allclose(ours.deviation, theirs, rtol=1e-9)
    even = [10, 64, 500, 2000, 2998]
    ours = theo1_deviation(angle, 0.5, even)
    _, theirs, _, _ = allantools.theo1(rate, rate=2.0, data_type="freq", taus=np.array(even) * 0.5)
    np.testing.assert_allclose(ours.deviation, theirs, rtol=1e-9)


def test_decimated_theo1_is_theo1_of_every_dth_point() -> None:
    rng = np.random.default_rng(3)
    angle = np.cumsum(rng.normal(size=4001))
    decimated = theo1_deviation(angle, 0.1, [10, 40, 200], decimation=5)
    direct = theo1_deviation(angle[::5], 0.5, [10, 40, 200])
    np.testing.assert_allclose(decimated.deviation, direct.deviation, rtol=1e-12)
    np.testing.assert_allclose(decimated.tau, 0.75 * np.array([10, 40, 200]) * 0.5)
    assert decimated.duration == pytest.approx(400.0)
    assert decimation_for(4001, 1000) == 5
    assert decimation_for(800, 1000) == 1


def test_theo1_of_white_rate_noise_equals_the_allan_variance_at_its_tau() -> None:
    """Theo1 was built so: E[Theo1(0.75 m dt)] = AVAR(0.75 m dt) = (4/3) AVAR(m dt)."""
    for m in (10, 64, 1000):
        assert theo1_unit_variance(m, "N", m * 1.0, 1.0) == pytest.approx(4.0 / 3.0, rel=1e-12)


def test_theo1_of_a_rate_ramp_is_its_closed_form() -> None:
    """A pure ramp is deterministic: Theo1 is exactly the predicted value at every m."""
    ramp, dt = 1e-6, 0.5
    n = 2001
    t = np.arange(n) * dt
    angle = np.asarray(ramp * t**2 / 2.0, dtype=np.float64)
    factors = [10, 100, 1000, 2000]
    result = theo1_deviation(angle, dt, factors)
    expected = [theo1_unit_variance(m, "R", m * dt, (m * dt) ** 2 / 2.0) * ramp**2 for m in factors]
    np.testing.assert_allclose(result.variance, expected, rtol=1e-9)
    # the large-m limit worked out by hand: Theo1 = (11/81) R**2 tau**2 at tau = 0.75 m dt
    assert result.variance[-1] / (ramp * result.tau[-1]) ** 2 == pytest.approx(11 / 81, rel=2e-3)


@pytest.mark.parametrize("term", ["Q", "K"])
def test_theo1_expected_value_of_random_terms_by_monte_carlo(term: str) -> None:
    """Mean Theo1 of 200 records of white angle or random-walk rate noise against the
    expected value (four standard errors of the mean)."""
    rng = np.random.default_rng(11 if term == "Q" else 12)
    n, factors = 1000, [10, 100, 500]
    estimates = []
    for _ in range(200):
        if term == "Q":
            angle = rng.normal(size=n + 1)
        else:
            rate = np.cumsum(rng.normal(size=n))
            angle = rate_angle(rate, 1.0)
        estimates.append(theo1_deviation(angle, 1.0, factors).variance)
    values = np.array(estimates)
    # IEEE 952 basis at tau = m: 3 / tau**2 and tau / 3 (a walk stepped once per sample
    # differs from the continuous one by under 1 % from m = 10 on: inside the tolerance)
    expected = np.array(
        [theo1_unit_variance(m, term, m, 3.0 / m**2 if term == "Q" else m / 3.0) for m in factors]
    )
    standard_error = values.std(axis=0) / np.sqrt(values.shape[0])
    assert np.all(np.abs(values.mean(axis=0) - expected) < 4 * standard_error + 0.01 * expected)


def test_edf_formulas_and_refusals() -> None:
    # white rate: TOTVAR's 1.5 N / m; angle noises fall back to the overlapping Allan EDF
    assert totdev_edf(0, 1001, 10) == pytest.approx(150.15)
    assert totdev_edf(-2, 1001, 100) == pytest.approx(0.93 * 10.01 - 0.36)
    assert totdev_edf(2, 1001, 10) > 0
    with pytest.raises(AnalysisError):
        totdev_edf(-3, 1001, 10)
    with pytest.raises(AnalysisError):
        theo1_edf(-3, 1001, 10)
    with pytest.raises(AnalysisError, match="even number"):
        theo1_deviation(phase_dat(), 1.0, [11])
    with pytest.raises(AnalysisError, match="does not fit"):
        total_deviation(phase_dat(), 1.0, [1000])
    with pytest.raises(AnalysisError, match="too few"):
        theo1_factors(8)
    factors = theo1_factors(1001)
    assert factors[0] == 10 and factors[-1] == 1000 and np.all(factors % 2 == 0)
