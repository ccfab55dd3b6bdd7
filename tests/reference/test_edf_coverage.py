"""Monte Carlo: the chi-square band with the Greenhall-Riley EDF covers the true ADEV.

For each pure noise type, 300 records of 4096 samples; at every octave tau up to T/9 the
fraction of records whose 68.3 % band holds the true deviation is compared with 0.683,
within three binomial standard deviations. The truth is the exact Allan variance of the
discrete generator: 3 Q**2 / tau**2 and N**2 / tau, K**2 tau (2 m**2 + 1) / (6 m**2) for a
random walk stepped once per sample (K**2 tau / 3 only for large m), and for Kasdin flicker,
whose short taus have no closed form, the mean of the 300 estimates (unbiased).
Measured rates, tau = 1 to 256 s: Q 0.66-0.73, N 0.64-0.73, B 0.62-0.74, K 0.63-0.74.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from ecssgyro.analysis.allan import ALPHA_OF_TERM, allan_deviation, confidence_band
from ecssgyro.analysis.noise_synthesis import synthetic_rate

OPTIONS = {"Q": "quantisation", "N": "arw", "B": "bias_instability", "K": "rrw"}


def exact_variance(term: str, tau: np.ndarray, m: np.ndarray) -> np.ndarray | None:
    if term == "Q":
        return 3.0 / tau**2
    if term == "N":
        return 1.0 / tau
    if term == "K":
        return tau * (2.0 * m**2 + 1.0) / (6.0 * m**2)
    return None


@pytest.mark.parametrize("term", ["Q", "N", "B", "K"])
def test_band_coverage_per_tau(term: str) -> None:
    trials, n, level = 300, 4096, 0.683
    estimates, lows, highs = [], [], []
    tau = m = np.zeros(0)
    for seed in range(trials):
        rate = synthetic_rate(n, 1.0, rng=np.random.default_rng(seed), **{OPTIONS[term]: 1.0})
        result = allan_deviation(rate, 1.0, grid="octave")
        band = confidence_band(result, ALPHA_OF_TERM[term], level)
        tau, m = result.tau, result.factor.astype(float)
        estimates.append(result.variance)
        lows.append(band.low)
        highs.append(band.high)
    exact = exact_variance(term, tau, m)
    truth = np.sqrt(np.mean(estimates, axis=0) if exact is None else exact)
    if exact is not None:  # the generator is what the truth says it is
        np.testing.assert_allclose(np.mean(estimates, axis=0), exact, rtol=0.12)
    rates = np.mean((np.array(lows) <= truth) & (truth <= np.array(highs)), axis=0)
    spread = 3.0 * math.sqrt(level * (1 - level) / trials)
    bad = {
        f"{t:g}": round(float(r), 3)
        for t, r in zip(tau, rates, strict=True)
        if abs(r - level) > spread
    }
    assert not bad, f"{term}: coverage off at tau {bad} (all: {np.round(rates, 3).tolist()})"
