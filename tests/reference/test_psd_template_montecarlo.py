"""Monte Carlo: the PSD template verdict (5.4.3.2a.1) against the closed form of white noise.

White rate noise of ARW N has the one-sided PSD 2 N**2 at every frequency (DESIGN.md). A flat
template at 2x that level must pass, one at 0.5x must fail, and one exactly at it must fail
(a false "non-compliant") in no more than about (1 - level) of the records: the joint
intervals of `check_psd_template` make that rate (1 - level) / 2 or less. The per-bin
check it replaces (every bin's own 68.3 % interval, the largest lower bound deciding) fails
nearly every record at the true level, which is the defect this guards against.

Measured (seeds fixed, 2**16 samples at 100 Hz, 512-point segments, template 0.5..50 Hz,
68.3 %): see docs/noise-analysis.md for the full table.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import signal

from ecssgyro.analysis.noise_fit import Verdict, check_psd_template
from ecssgyro.analysis.psd import band_edf, rate_psd, welch_edf

DT = 0.01
ARW = 1e-4  # rad/s**0.5
LEVEL = 0.683
TEMPLATE_F = np.array([0.5, 50.0])


def _white(rng: np.random.Generator, n: int) -> np.ndarray:
    """White rate noise of ARW N sampled at DT: standard deviation N / sqrt(DT)."""
    return rng.standard_normal(n) * ARW / math.sqrt(DT)


def _verdict_rates(factor: float, trials: int, **options: object) -> dict[Verdict, float]:
    rng = np.random.default_rng(2026)
    counts = dict.fromkeys(Verdict, 0)
    template = np.full(2, factor * 2.0 * ARW**2)
    for _ in range(trials):
        psd = rate_psd(_white(rng, 2**16), DT, segment_length=512)
        check = check_psd_template(psd, TEMPLATE_F, template, LEVEL, **options)  # type: ignore[arg-type]
        counts[check.verdict] += 1
    return {verdict: count / trials for verdict, count in counts.items()}


def test_band_edf_of_one_bin_is_the_welch_edf() -> None:
    psd = rate_psd(np.random.default_rng(1).standard_normal(2**14), DT, segment_length=256)
    expected = welch_edf(signal.get_window("hann", 256), 128, psd.averages)
    assert band_edf(psd, np.array([1]))[0] == pytest.approx(expected, rel=1e-12)


def test_band_edf_matches_the_spread_of_band_means() -> None:
    """The variance of the mean of M adjacent bins, over records, is 2 mean**2 / EDF."""
    rng = np.random.default_rng(5)
    counts = np.array([2, 10, 50])
    means: dict[int, list[float]] = {int(m): [] for m in counts}
    for _ in range(300):
        psd = rate_psd(rng.standard_normal(2**14), DT, segment_length=256)
        for m in counts:
            means[int(m)].append(float(np.mean(psd.psd[20 : 20 + m])))
    predicted = band_edf(psd, counts)
    independent = psd.edf * counts  # what ignoring the Hann correlation would claim
    for m, edf, naive in zip(counts, predicted, independent, strict=True):
        values = np.array(means[int(m)])
        measured = 2.0 * np.mean(values) ** 2 / np.var(values)
        # 300 records estimate the EDF to about sqrt(2 / 300) = 8 %: allow 3 of those
        assert measured == pytest.approx(edf, rel=0.25)
        if m >= 10:
            assert measured < 0.7 * naive


def test_template_at_twice_the_white_level_passes() -> None:
    rates = _verdict_rates(2.0, 60)
    assert rates[Verdict.FAIL] == 0.0
    assert rates[Verdict.PASS] >= 0.95


def test_template_at_half_the_white_level_fails() -> None:
    assert _verdict_rates(0.5, 60)[Verdict.FAIL] == 1.0


def test_false_non_compliance_at_the_true_level_stays_below_one_minus_level() -> None:
    trials = 200
    rates = _verdict_rates(1.0, trials)
    # expected about (1 - level) / 2 = 0.16; three binomial deviations above 1 - level fail
    limit = (1 - LEVEL) + 3 * math.sqrt(LEVEL * (1 - LEVEL) / trials)
    assert rates[Verdict.FAIL] < limit
    assert rates[Verdict.PASS] == 0.0  # never "compliant" when the PSD touches the template


def test_the_per_bin_check_fails_nearly_every_record_at_the_true_level() -> None:
    """The old reading (each bin's own interval) calls a compliant-at-the-limit unit failed."""
    rates = _verdict_rates(1.0, 40, bands_per_decade=None, joint=False)
    assert rates[Verdict.FAIL] > 0.9
