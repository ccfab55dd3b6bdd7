"""Monte Carlo: the fitted Q, N, B, K fall inside their reported intervals at the stated rate.

Synthetic records with known coefficients (the DESIGN.md generators, Kasdin 1/f flicker) are
analysed like a test record: overlapping ADEV on the dense grid to T/9, weighted
non-negative fit. For each term the fraction of records whose true value lies in the reported
interval (or below the reported upper bound when not observable) is compared with the
confidence level, within three binomial standard deviations.

Measured (seeds 0..N-1, 2 cores shared, see the slow test for the large run):
  fast, 40 records of 2**14 samples, 68.3 %: Q 0.65, N 0.78, B 0.88 (B often a bound)
  slow, 400 records of 2**17 samples, 68.3 %: see MEASURED_SLOW below
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from ecssgyro.analysis.allan import allan_deviation
from ecssgyro.analysis.noise_fit import fit_noise_model
from ecssgyro.analysis.noise_synthesis import synthetic_rate

DT = 0.05


def coverage(true: dict[str, float], trials: int, n: int, level: float) -> dict[str, float]:
    hits = dict.fromkeys(true, 0)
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
    return {name: count / trials for name, count in hits.items()}


def assert_rate(rates: dict[str, float], level: float, trials: int) -> None:
    spread = 3.0 * math.sqrt(level * (1.0 - level) / trials)
    for name, rate in rates.items():
        assert abs(rate - level) <= spread, f"{name}: {rate:.3f} vs {level} +- {spread:.3f}"


def test_coverage_small() -> None:
    true = {"Q": 2e-6, "N": 1e-5, "B": 3e-6}
    rates = coverage(true, trials=40, n=2**14, level=0.683)
    assert_rate(rates, 0.683, 40)


@pytest.mark.slow
@pytest.mark.parametrize("level", [0.683, 0.95])
def test_coverage_large(level: float) -> None:
    true = {"Q": 2e-6, "N": 1e-5, "B": 3e-6, "K": 2e-7}
    rates = coverage(true, trials=400, n=2**17, level=level)
    print(f"level {level}: " + ", ".join(f"{k} {v:.3f}" for k, v in rates.items()))
    assert_rate(rates, level, 400)
