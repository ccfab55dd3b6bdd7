"""Monte Carlo: the fit extended by Theo1 shows K on records half as long, at its level.

Records of white rate noise (N = 1e-3 rad/s**0.5) and a rate random walk (K = 2e-5
rad/s**1.5) sampled at 20 Hz; the truth is the generator's K. For each record the Allan fit
to T/9 and the fit extended by Theo1 (`analysis.long_tau`) are compared.

Measured (seeds 0..N-1):
  2**16 samples (55 min), 100 records, 68.3 %: K observable in 38 % (ADEV alone) and 77 %
    (extended) of the records; coverage of the extended interval 0.72 (ADEV alone 0.75)
  2**16 samples, 100 records, 95 %: observable 0 % and 25 %; coverage 0.99 (before the
    bound took the term's own spread at the bound: 0.85)
  2**17 samples (110 min), 60 records, 68.3 %: ADEV alone observable in 92 %
so the extended fit on 55 min shows K about as often as the ADEV alone on twice the record.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from ecssgyro.analysis.allan import allan_deviation
from ecssgyro.analysis.long_tau import coarse_angle, extend_fit
from ecssgyro.analysis.noise_fit import fit_noise_model
from ecssgyro.analysis.noise_synthesis import synthetic_rate
from ecssgyro.analysis.total_deviation import rate_angle

DT = 0.05
K = 2e-5


def trial(seed: int, n: int, level: float) -> tuple[bool, bool, bool]:
    """(ADEV alone observes K, extended fit observes K, extended interval holds K)."""
    rate = synthetic_rate(n, DT, arw=1e-3, rrw=K, rng=np.random.default_rng(seed))
    adev = allan_deviation(rate, DT)
    model = fit_noise_model(adev, level=level)
    coarse, decimation = coarse_angle(rate_angle(rate, DT))
    extended = extend_fit(coarse, decimation, DT, adev, model, level)
    assert extended is not None
    k = extended.model.coefficients["K"]
    return model.coefficients["K"].observable, k.observable, k.low <= K <= k.high


@pytest.mark.slow
@pytest.mark.parametrize("level", [0.683, 0.95])
def test_extended_fit_shows_k_earlier_and_covers_at_its_level(level: float) -> None:
    trials = 100
    results = np.array([trial(seed, 2**16, level) for seed in range(trials)])
    adev_seen, extended_seen, covered = results.mean(axis=0)
    print(f"level {level}: observable {adev_seen:.2f} -> {extended_seen:.2f}, cover {covered}")
    spread = 3.0 * math.sqrt(level * (1.0 - level) / trials)
    assert covered >= level - spread
    if level < 0.9:
        assert covered <= level + spread
        assert extended_seen >= 1.5 * adev_seen and extended_seen >= 0.6
    else:
        assert extended_seen > adev_seen


@pytest.mark.slow
def test_the_adev_alone_needs_about_twice_the_record() -> None:
    results = np.array([trial(seed, 2**17, 0.683) for seed in range(60)])
    assert results[:, 0].mean() >= 0.77  # what the extended fit reaches on half the record
