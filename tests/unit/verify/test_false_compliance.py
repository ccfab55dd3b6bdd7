"""Monte Carlo of the verdict chain (values per unit with their uncertainty -> groups ->
bound at the level -> verdict): a population that exactly meets its limit is found compliant
in 1 - gamma of the campaigns where the bound is exact, and in at most that where the contract
says it is conservative (docs/statistics.md)."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import pytest
from scipy import stats

from ecssgyro.verify.statistics import assess

TRIALS = 3000


def _compliant_rate(
    draw: Callable[[np.random.Generator], list[list[float]]], **how: object
) -> float:
    rng = np.random.default_rng(20261217)
    limit = float(how.pop("limit"))  # type: ignore[arg-type]
    found = 0
    for _ in range(TRIALS):
        _, verdict = assess(draw(rng), **how).decide(limit)  # type: ignore[arg-type]
        found += verdict == "compliant"
    return found / TRIALS


def _binomial_error(rate: float) -> float:
    """Three standard deviations of a rate measured over TRIALS campaigns."""
    return 3 * math.sqrt(rate * (1 - rate) / TRIALS)


@pytest.mark.parametrize(("units", "gamma"), [(3, 0.9), (5, 0.6827)])
def test_max_over_units_with_measurement_uncertainty(units: int, gamma: float) -> None:
    # one unit's true value is the limit, the others are far below; each measured with u = 1
    truth = [10.0] + [4.0] * (units - 1)

    def draw(rng: np.random.Generator) -> list[list[float]]:
        return [[t + rng.normal()] for t in truth]

    rate = _compliant_rate(
        draw, limit=10.0, performance_type="max", confidence=gamma, uncertainty=[1.0] * units
    )
    assert rate == pytest.approx(1 - gamma, abs=_binomial_error(1 - gamma))


@pytest.mark.parametrize(("n", "gamma"), [(5, 0.9), (20, 0.6827)])
def test_one_sigma_over_time(n: int, gamma: float) -> None:
    # a unit whose values spread with a standard deviation equal to the limit
    rate = _compliant_rate(
        lambda rng: [list(rng.normal(0.3, 1.0, n))],
        limit=1.0,
        performance_type="1-sigma",
        confidence=gamma,
    )
    assert rate == pytest.approx(1 - gamma, abs=_binomial_error(1 - gamma))


@pytest.mark.parametrize(
    ("kind", "p", "n", "gamma"), [("68%", 0.68, 6, 0.9), ("95%", 0.95, 59, 0.95)]
)
def test_distribution_free_over_the_ensemble(kind: str, p: float, n: int, gamma: float) -> None:
    # n units of a skewed population (exponential magnitudes): its p quantile is the limit,
    # the largest of the n bounds it with confidence 1 - p^n (at or just above gamma)
    limit = float(stats.expon.ppf(p))
    rate = _compliant_rate(
        lambda rng: [[v] for v in rng.exponential(1.0, n)],
        limit=limit,
        performance_type=kind,
        interpretation="ensemble",
        confidence=gamma,
    )
    assert p**n <= 1 - gamma
    assert rate == pytest.approx(p**n, abs=_binomial_error(p**n))


@pytest.mark.parametrize(("mean", "n", "gamma"), [(0.0, 4, 0.95), (5.0, 10, 0.6827)])
def test_normal_tolerance_bound_is_at_most_one_minus_gamma(
    mean: float, n: int, gamma: float
) -> None:
    # a normal population whose 95 % magnitude quantile is the limit, too few values for a
    # distribution-free bound: the normal bound |mean| + k s is conservative
    limit = float(
        stats.norm.ppf(0.975) if mean == 0.0 else mean + stats.norm.ppf(0.95)
    )  # centred: two tails; offset by 5 sigma: one tail
    rate = _compliant_rate(
        lambda rng: [list(rng.normal(mean, 1.0, n))],
        limit=limit,
        performance_type="95%",
        confidence=gamma,
    )
    assert rate <= 1 - gamma + _binomial_error(1 - gamma)
    assert rate > 0.0
