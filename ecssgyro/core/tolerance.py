"""The factors of a one-sided bound at a confidence level (docs/statistics.md): normal
quantiles, one-sided normal tolerance factors, the chi-square factor of a standard
deviation, the sample sizes and ranks of distribution-free bounds, and the levels the
contract names. Pure mathematics: the checker (spec/) reads what an agreed ensemble can
reach, and verify/statistics.py forms the bounds of a verdict, from this one place.
"""

from __future__ import annotations

import math
from functools import cache
from statistics import NormalDist

import numpy as np

from ecssgyro.core.errors import AnalysisError

#: Coverage of the magnitude that the percentile performance types ask for.
COVERAGE: dict[str, float] = {"68%": 0.68, "95%": 0.95, "99.7%": 0.997}

#: The level a verdict uses when the spec states none (one sigma); the verdict says so.
DEFAULT_CONFIDENCE = 0.6827

#: Below this a "bound" lies under the estimate: the verdict uses this level instead.
LOWEST_CONFIDENCE = 0.5

#: One-sided level of a one-standard-deviation bound, for uncertainties shown as +- 1 sigma.
ONE_SIGMA = NormalDist().cdf(1.0)


def check_level(name: str, value: float) -> None:
    if not 0.0 < value < 1.0:
        raise AnalysisError(f"{name} {value} is not between 0 and 1")


@cache
def normal_quantile(confidence: float) -> float:
    """z such that a Gaussian error stays below z sigma with probability `confidence`."""
    check_level("confidence", confidence)
    return NormalDist().inv_cdf(confidence)


@cache
def tolerance_factor(n: int, p: float, confidence: float) -> float:
    """One-sided normal tolerance factor k(n, p, gamma): mean + k s of n normal values lies
    at or above the population's p quantile with probability gamma (ISO 16269-6; NIST
    e-Handbook 7.2.6.3). Exact, from the noncentral t: k = t'_gamma(n - 1, z_p sqrt(n)) / sqrt(n).
    """
    if n < 2:
        raise AnalysisError("a tolerance factor needs two values at least")
    check_level("coverage", p)
    check_level("confidence", confidence)
    root = math.sqrt(n)
    from scipy import stats  # here, so that `check` on most specs needs no scipy.stats

    return float(stats.nct.ppf(confidence, n - 1, normal_quantile(p) * root) / root)


@cache
def sigma_factor(n: int, confidence: float) -> float:
    """s times this bounds the population standard deviation with `confidence` (chi-square,
    n - 1 degrees of freedom, normal values)."""
    if n < 2:
        raise AnalysisError("a standard deviation needs two values at least")
    check_level("confidence", confidence)
    from scipy import stats

    return math.sqrt((n - 1) / float(stats.chi2.ppf(1.0 - confidence, n - 1)))


@cache
def distribution_free_size(p: float, confidence: float) -> int:
    """Smallest n whose largest value bounds the p quantile with `confidence`: 1 - p^n >= gamma
    (59 for 0.95 and 0.95, 998 for 0.997 and 0.95), for any continuous distribution."""
    check_level("coverage", p)
    check_level("confidence", confidence)
    n = max(1, math.ceil(math.log(1.0 - confidence) / math.log(p) - 1e-9))
    while 1.0 - p**n < confidence:
        n += 1
    return n


@cache
def order_statistic(n: int, p: float, confidence: float) -> int | None:
    """Smallest rank r (1 = smallest) whose value bounds the p quantile with `confidence`:
    P(Binomial(n, p) <= r - 1) >= gamma; None when even the largest of n cannot."""
    ranks = np.arange(1, n + 1)
    from scipy import stats

    reached = stats.binom.cdf(ranks - 1, n, p) >= confidence
    return int(ranks[reached][0]) if np.any(reached) else None


def bound_inflation(n: int, performance_type: str, confidence: float) -> float | None:
    """How many times the bound of n normal values typically (median) exceeds the
    population's own value, for a centred population: k m(n) / z for the percentile types,
    the chi-square factor times m(n) for `1-sigma`, where m(n) = median(s) / sigma. None for
    the types the spread does not bound (`max`, `peak-to-peak`) or when n < 2 (no bound)."""
    if n < 2 or performance_type not in {"1-sigma", *COVERAGE}:
        return None
    from scipy import stats

    typical = math.sqrt(float(stats.chi2.median(n - 1)) / (n - 1))
    if performance_type == "1-sigma":
        return sigma_factor(n, confidence) * typical
    tail = 0.5 * (1.0 + COVERAGE[performance_type])
    return tolerance_factor(n, tail, confidence) * typical / normal_quantile(tail)


def binomial_cdf(events: int, trials: int, p: float) -> float:
    from scipy import stats

    return float(stats.binom.cdf(events, trials, p))


def central_level(confidence: float) -> float:
    """The level of a central two-sided interval whose ends are one-sided bounds at
    `confidence` (2 gamma - 1): what an analysis that reports intervals is asked for."""
    return max(2.0 * confidence - 1.0, 1e-6)


def percent(level: float) -> str:
    """0.997 -> '99.7 %', 0.6827 -> '68.27 %'."""
    return f"{100 * level:.4g} %"
