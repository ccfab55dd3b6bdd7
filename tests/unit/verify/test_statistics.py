"""The statistical contract of docs/statistics.md: factors against published tables, the
bound of each performance type, the groups of each interpretation, and the verdict rule."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import stats

from ecssgyro.core.errors import AnalysisError
from ecssgyro.core.tolerance import (
    bound_inflation,
    central_level,
    distribution_free_size,
    order_statistic,
    sigma_factor,
    tolerance_factor,
)
from ecssgyro.verify.statistics import assess, performance_value, verdict

#: One-sided normal tolerance factors k(n, p, gamma) as the published tables of the exact
#: factors print them (Odeh and Owen; ISO 16269-6; the method of NIST/SEMATECH e-Handbook
#: 7.2.6.3), and the values DESIGN.md checked (the n = 3, 4, 2 rows).
PUBLISHED_K = [
    (5, 0.90, 0.95, 3.407),
    (5, 0.95, 0.95, 4.203),
    (5, 0.99, 0.95, 5.741),
    (10, 0.90, 0.95, 2.355),
    (10, 0.95, 0.95, 2.911),
    (10, 0.99, 0.95, 3.981),
    (20, 0.90, 0.95, 1.926),
    (20, 0.95, 0.95, 2.396),
    (20, 0.99, 0.95, 3.295),
    (30, 0.95, 0.95, 2.220),
    (3, 0.95, 0.90, 5.311),
    (4, 0.997, 0.90, 6.369),
    (2, 0.997, 0.95, 43.81),
]


@pytest.mark.parametrize(("n", "p", "gamma", "table"), PUBLISHED_K)
def test_tolerance_factor_matches_the_published_tables(
    n: int, p: float, gamma: float, table: float
) -> None:
    # the tables round to the last digit printed: within half of it (and 2e-4 of slack)
    digits = len(f"{table}".split(".")[1])
    assert tolerance_factor(n, p, gamma) == pytest.approx(table, abs=0.5 * 10**-digits + 2e-4)


def test_tolerance_factor_is_the_exact_one_by_simulation() -> None:
    """mean + k s of n normal values covers the p quantile in gamma of the samples."""
    rng = np.random.default_rng(4)
    n, p, gamma = 6, 0.9, 0.8
    k = tolerance_factor(n, p, gamma)
    samples = rng.standard_normal((40_000, n))
    covered = samples.mean(axis=1) + k * samples.std(axis=1, ddof=1) >= stats.norm.ppf(p)
    assert covered.mean() == pytest.approx(gamma, abs=3 * math.sqrt(gamma * (1 - gamma) / 40_000))


@pytest.mark.parametrize(
    ("p", "gamma", "n"), [(0.95, 0.95, 59), (0.997, 0.95, 998), (0.68, 0.90, 6), (0.9, 0.9, 22)]
)
def test_distribution_free_sample_size(p: float, gamma: float, n: int) -> None:
    # the largest of n values bounds the p quantile with confidence 1 - p^n
    assert distribution_free_size(p, gamma) == n
    assert 1 - p**n >= gamma > 1 - p ** (n - 1)
    assert order_statistic(n, p, gamma) == n
    assert order_statistic(n - 1, p, gamma) is None


def test_sigma_factor_is_the_chi_square_bound() -> None:
    assert sigma_factor(10, 0.95) == pytest.approx(math.sqrt(9 / stats.chi2.ppf(0.05, 9)))
    assert sigma_factor(10, 0.5) == pytest.approx(math.sqrt(9 / 8.342832), rel=1e-6)


def test_central_level_gives_one_sided_ends() -> None:
    assert central_level(0.997) == pytest.approx(0.994)
    assert central_level(0.6827) == pytest.approx(0.3654)
    assert 0 < central_level(0.5) < 1e-5


def test_max_is_the_largest_value_widened_by_its_uncertainty() -> None:
    values = [1.0, -3.0, 2.0]
    found = performance_value(values, "max", confidence=0.95, uncertainty=[0.1, 0.2, 0.5])
    z = stats.norm.ppf(0.95)
    assert found.value == 3.0
    assert found.bound == pytest.approx(max(1.0 + 0.1 * z, 3.0 + 0.2 * z, 2.0 + 0.5 * z))
    assert "Gaussian measurement errors" in found.assumption
    # a bound its analysis computed replaces value + z u
    own = performance_value([1.0, 3.0], "max", confidence=0.95, bounds=[1.5, 3.2])
    assert own.bound == 3.2 and "analyses' intervals" in own.method
    # at 50 % the bound is the value itself; without an uncertainty, too
    assert performance_value(values, "max", confidence=0.5, uncertainty=1.0).bound == 3.0
    bare = performance_value(values, "max", confidence=0.997)
    assert bare.bound == 3.0 and "no measurement uncertainty" in bare.method


def test_peak_to_peak_widens_both_ends() -> None:
    found = performance_value([1.0, -3.0, 2.0], "peak-to-peak", confidence=0.9, uncertainty=0.5)
    z = stats.norm.ppf(0.9)
    assert found.value == 5.0 and found.bound == pytest.approx(5.0 + 2 * 0.5 * z)


def test_one_sigma_bound_and_its_limits() -> None:
    values = [1.0, -3.0, 2.0, 0.5]
    found = performance_value(values, "1-sigma", confidence=0.9)
    s = float(np.std(values, ddof=1))
    assert found.value == pytest.approx(s)
    assert found.bound == pytest.approx(s * math.sqrt(3 / stats.chi2.ppf(0.1, 3)))
    alone = performance_value([1.0], "1-sigma", confidence=0.9)
    assert alone.bound is None and "no spread" in alone.reason


def test_percentiles_distribution_free_when_the_sample_reaches_the_level() -> None:
    values = np.linspace(-1.0, 1.0, 59)
    found = performance_value(values, "95%", confidence=0.95)
    assert found.method.startswith("distribution-free") and found.bound == 1.0
    assert found.assumption == ""
    big = np.random.default_rng(0).standard_normal(20_000)
    assert performance_value(big, "95%", confidence=0.95).bound == pytest.approx(1.96, abs=0.05)


def test_percentiles_fall_back_to_the_normal_bound_and_say_so() -> None:
    values = [1.0, 2.0, 3.0, 4.0, 5.0]
    found = performance_value(values, "95%", confidence=0.95)
    mean, s = 3.0, float(np.std(values, ddof=1))
    assert found.value == pytest.approx(mean + stats.norm.ppf(0.975) * s)
    assert found.bound == pytest.approx(mean + tolerance_factor(5, 0.975, 0.95) * s)
    assert "needs 59" in found.reason and "normally distributed" in found.assumption
    with pytest.raises(AnalysisError, match="needs 59"):
        performance_value(values, "95%", confidence=0.95, method="distribution-free")
    alone = performance_value([2.0], "68%", confidence=0.9)
    assert alone.bound is None and alone.value == 2.0


def test_a_lower_limit_takes_the_smallest_value_and_lower_bounds() -> None:
    found = performance_value([10.0, 8.0], "max", confidence=0.95, uncertainty=1.0, lower=True)
    assert found.value == 8.0
    assert found.bound == pytest.approx(8.0 - stats.norm.ppf(0.95))


def test_worst_case_sensor_decides_temporal() -> None:
    sensors = [[1.0, 1.2, 0.9], [0.5, 3.0, 0.4]]
    result = assess(sensors, "max", "temporal", confidence=0.9)
    assert result.worst_group == 1 and result.value == 3.0
    assert result.decide(2.0) == (1, "non-compliant")


def test_the_worst_verdict_of_all_groups_decides() -> None:
    # unit 0 meets with its bound, unit 1 only by its value: unit 1 decides (PC)
    sensors = [[1.0], [1.8]]
    result = assess(sensors, "max", confidence=0.95, uncertainty=[0.1, 0.5])
    assert result.decide(2.0) == (1, "partially-compliant")
    # a group without a bound is not verified, unless another one fails outright
    spread = assess([[1.0, 1.1], [1.0]], "1-sigma", confidence=0.9)
    assert spread.decide(5.0) == (1, "not-verified")
    assert assess([[1.0, 9.0], [1.0]], "1-sigma", confidence=0.9).decide(5.0)[1] == (
        "non-compliant"
    )


def test_ensemble_and_mixed_groups() -> None:
    sensors = [[1.0, 2.0], [3.0, 2.5]]
    ensemble = assess(sensors, "peak-to-peak", "ensemble")
    assert [g.value for g in ensemble.groups] == [2.0, 0.5]
    mixed = assess(sensors, "peak-to-peak", "mixed")
    assert mixed.value == 2.0 and mixed.decide(3.0)[1] == "compliant"
    with pytest.raises(AnalysisError, match="same observations"):
        assess([[1.0], [1.0, 2.0]], "max", "ensemble")


def test_verdict_rule() -> None:
    assert verdict(1.1, 1.2, 1.0) == "non-compliant"
    assert verdict(0.9, 1.2, 1.0) == "partially-compliant"
    assert verdict(0.9, 0.95, 1.0) == "compliant"
    assert verdict(0.9, 0.95, 1.0, settled=False) == "partially-compliant"
    assert verdict(0.9, None, 1.0) == "not-verified"
    assert verdict(12.0, 11.0, 10.0, lower=True) == "compliant"
    assert verdict(12.0, 9.0, 10.0, lower=True) == "partially-compliant"


def test_bound_inflation_says_which_ensembles_cannot_pass() -> None:
    # 2 sensors at 99.7 %: the bound is typically some 180 times the ensemble's own value
    assert bound_inflation(2, "99.7%", 0.997) == pytest.approx(179.4, rel=1e-3)
    assert bound_inflation(10, "95%", 0.95) == pytest.approx(1.67, abs=0.01)
    assert bound_inflation(4, "max", 0.997) is None
    assert bound_inflation(1, "1-sigma", 0.68) is None


def test_unknown_names() -> None:
    with pytest.raises(AnalysisError, match="performance type"):
        performance_value([1.0], "2-sigma")
    with pytest.raises(AnalysisError, match="interpretation"):
        assess([[1.0]], "max", "spatial")
