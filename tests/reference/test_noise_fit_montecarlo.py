"""Monte Carlo: the fitted Q, N, B, K fall inside their reported intervals at the stated rate.

Synthetic records with known coefficients (the DESIGN.md generators, Kasdin 1/f flicker) are
analysed like a test record: overlapping ADEV on the dense grid to T/9, weighted
non-negative fit. For each term the fraction of records whose true value lies in the reported
interval (or below the reported upper bound when not observable) is compared with the
confidence level, within three binomial standard deviations.

Measured (seeds 0..N-1; intervals at the level, or [0, bound] when not observable):
  fast, 40 records of 2**14 samples, Q N B, 68.3 %: Q 0.65, N 0.78, B 0.88
  fast, 30 records of 2**15 samples, Q N (Q dominant below 0.5 s), 68.3 %: Q 0.60, N 0.53
    (100 records of the same: Q 0.60, N 0.65)
  slow, 400 records of 2**17 samples, Q N B K, 68.3 %: Q 0.657, N 0.720, B 0.723, K 0.693
    (K observable in 43 % of the records, a bound otherwise)
  slow, same at 95 %: Q 0.940, N 0.965, B 0.970, K 1.000 (K observable in 3 %: bounds cover)
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from ecssgyro.analysis.allan import allan_deviation
from ecssgyro.analysis.noise_fit import fit_noise_model
from ecssgyro.analysis.noise_synthesis import synthetic_rate

DT = 0.05


def coverage(
    true: dict[str, float], trials: int, n: int, level: float
) -> tuple[dict[str, float], dict[str, float]]:
    """(fraction of records whose interval holds the true value, fraction observable)."""
    hits = dict.fromkeys(true, 0)
    seen = dict.fromkeys(true, 0)
    for seed in range(trials):
        rate = synthetic_rate(
            n,
            DT,
            quantisation=true.get("Q", 0.0),
            arw=true.get("N", 0.0),
            bias_instability=true.get("B", 0.0),
            rrw=true.get("K", 0.0),
            rng=np.random.default_rng(seed),
        )
        model = fit_noise_model(allan_deviation(rate, DT), level=level)
        for name, value in true.items():
            c = model.coefficients[name]
            assert math.isfinite(c.value) and c.low >= 0.0
            hits[name] += c.low <= value <= c.high
            seen[name] += c.observable
    return (
        {name: count / trials for name, count in hits.items()},
        {name: count / trials for name, count in seen.items()},
    )


def assert_rate(
    rates: tuple[dict[str, float], dict[str, float]], level: float, trials: int
) -> None:
    """Never materially below the level; about the level where the term is observable.

    A term near the detection limit is often reported as [0, upper bound], an interval that
    is wider than a symmetric one, so it may cover more often than the level says.
    """
    covered, observable = rates
    spread = 3.0 * math.sqrt(level * (1.0 - level) / trials)
    for name, rate in covered.items():
        assert rate >= level - spread, f"{name}: {rate:.3f} < {level} - {spread:.3f}"
        if observable[name] >= 0.9:
            assert rate <= level + spread, f"{name}: {rate:.3f} > {level} + {spread:.3f}"


def test_coverage_small() -> None:
    true = {"Q": 2e-6, "N": 1e-5, "B": 3e-6}
    rates = coverage(true, trials=40, n=2**14, level=0.683)
    assert_rate(rates, 0.683, 40)


def test_coverage_when_white_angle_noise_dominates_short_taus() -> None:
    # Q crosses N near 0.5 s: the Q-dominated points all read the same angle samples and
    # correlate strongly; an interval that ignored this was three times too narrow for N.
    true = {"Q": 2e-5, "N": 5e-5}
    rates = coverage(true, trials=30, n=2**15, level=0.683)
    assert_rate(rates, 0.683, 30)


@pytest.mark.slow
@pytest.mark.parametrize("level", [0.683, 0.95])
def test_coverage_large(level: float) -> None:
    true = {"Q": 2e-6, "N": 1e-5, "B": 3e-6, "K": 2e-7}
    rates = coverage(true, trials=400, n=2**17, level=level)
    covered, observable = rates
    print(
        f"level {level}: "
        + ", ".join(f"{k} {v:.3f} (observable {observable[k]:.2f})" for k, v in covered.items())
    )
    assert_rate(rates, level, 400)
