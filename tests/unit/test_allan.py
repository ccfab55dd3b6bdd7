"""Tau grids, equivalent degrees of freedom and noise identification of the Allan module."""

from __future__ import annotations

import numpy as np
import pytest

from ecssgyro.analysis import _kernels
from ecssgyro.analysis.allan import (
    Variant,
    allan_deviation,
    averaging_factors,
    confidence_band,
    greenhall_edf,
    lag1_noise_alpha,
)
from ecssgyro.analysis.noise_synthesis import synthetic_rate
from ecssgyro.core.errors import AnalysisError


def test_grids() -> None:
    np.testing.assert_array_equal(averaging_factors(101, "octave"), [1, 2, 4, 8, 16, 32])
    np.testing.assert_array_equal(
        averaging_factors(1001, "decade"), [1, 2, 4, 10, 20, 40, 100, 200, 400]
    )
    assert averaging_factors(21, "all").tolist() == list(range(1, 10))
    dense = averaging_factors(100_001, "dense", per_decade=10)
    assert dense[0] == 1 and np.all(np.diff(dense) > 0)
    # 10**(k/10) for k = 0..46 (up to 5e4); 1.26, 2.0 and 3.16 round onto integers already taken.
    assert dense.size == 44
    assert averaging_factors(100_001, "dense", per_decade=5).size < dense.size


def test_default_longest_tau_is_a_ninth_of_the_record() -> None:
    result = allan_deviation(np.random.default_rng(1).normal(size=9000), 0.5)
    assert result.tau[-1] <= 9000 * 0.5 / 9
    assert result.tau[-1] > 9000 * 0.5 / 9 / 1.3
    longer = allan_deviation(np.random.default_rng(1).normal(size=9000), 0.5, max_tau=2000.0)
    assert longer.tau[-1] > result.tau[-1]


def test_too_short_and_bad_factors() -> None:
    with pytest.raises(AnalysisError):
        allan_deviation(np.zeros(2), 1.0)
    with pytest.raises(AnalysisError, match="does not fit"):
        allan_deviation(np.zeros(100), 1.0, factors=np.array([60]))


def test_edf_white_rate_exact_for_m1() -> None:
    # m = 1: terms y[i+1] - y[i] have lag-1 correlation -1/2, so edf = M**2 / (1.5 M - 0.5).
    terms = 1000
    exact = terms**2 / (1.5 * terms - 0.5)
    edf = greenhall_edf(0, 2, 1, terms + 2, overlapping=True, modified=False)
    assert edf == pytest.approx(exact, rel=1e-12)


def test_edf_white_angle_overlapping_closed_form() -> None:
    # Second differences of white angle noise: correlations -2/3 and 1/6, edf -> 18 M / 35.
    n_phase, m = 100_001, 10
    terms = n_phase - 2 * m
    edf = greenhall_edf(2, 2, m, n_phase, overlapping=True, modified=False)
    assert edf == pytest.approx(terms / (35 / 18 - 1 / (terms / m)), rel=1e-12)
    assert edf == pytest.approx(18 * terms / 35, rel=1e-3)


@pytest.mark.parametrize("m", [1, 2, 10, 100, 1000])
def test_edf_white_rate_matches_sp1065_table5(m: int) -> None:
    n = 100_001
    sp1065 = (3 * (n - 1) / (2 * m) - 2 * (n - 2) / n) * 4 * m * m / (4 * m * m + 5)
    edf = greenhall_edf(0, 2, m, n, overlapping=True, modified=False)
    assert edf == pytest.approx(sp1065, rel=0.01)


def test_edf_rate_random_walk_non_overlapping() -> None:
    # Differences of averages of a continuous random walk: lag-1 correlation 1/4 -> 8/9 of M.
    m, terms = 200, 300
    edf = greenhall_edf(-2, 2, m, m * (terms + 1) + 1, overlapping=False, modified=False)
    assert edf == pytest.approx(terms**2 / (terms + 2 * (terms - 1) / 16), rel=1e-6)


def test_edf_variants_are_ordered() -> None:
    n, m = 10_001, 50
    overlapping = greenhall_edf(0, 2, m, n, overlapping=True, modified=False)
    plain = greenhall_edf(0, 2, m, n, overlapping=False, modified=False)
    modified = greenhall_edf(0, 2, m, n, overlapping=True, modified=True)
    hadamard = greenhall_edf(0, 3, m, n, overlapping=True, modified=False)
    assert plain < overlapping
    assert modified > 0
    assert 0 < hadamard < overlapping * 2
    flicker = greenhall_edf(-1, 2, m, n, overlapping=True, modified=False)
    walk = greenhall_edf(-2, 2, m, n, overlapping=True, modified=False)
    assert walk < flicker < overlapping


def test_confidence_band_contains_estimate_and_widens_with_tau() -> None:
    result = allan_deviation(np.random.default_rng(2).normal(size=20_000), 1.0, grid="octave")
    band = confidence_band(result, 0, level=0.95)
    assert np.all(band.low < result.deviation) and np.all(result.deviation < band.high)
    width = band.high / band.low
    assert np.all(np.diff(width) > 0)
    with pytest.raises(AnalysisError):
        confidence_band(result, 0, level=1.5)


@pytest.mark.parametrize(
    ("options", "alpha"),
    [
        ({"quantisation": 1.0}, 2),
        ({"arw": 1.0}, 0),
        ({"bias_instability": 1.0}, -1),
        ({"rrw": 1.0}, -2),
    ],
)
def test_lag1_identification(options: dict[str, float], alpha: int) -> None:
    rate = synthetic_rate(2**15, 1.0, rng=np.random.default_rng(11), **options)
    found = [lag1_noise_alpha(rate, m) for m in (1, 4, 16)]
    assert found.count(alpha) >= 2, found
    assert lag1_noise_alpha(rate, 2**14) is None


def test_hadamard_ignores_a_rate_ramp() -> None:
    rng = np.random.default_rng(3)
    rate = rng.normal(size=5000)
    ramp = rate + 0.01 * np.arange(5000)
    plain = allan_deviation(rate, 1.0, variant=Variant.HADAMARD, grid="octave")
    ramped = allan_deviation(ramp, 1.0, variant=Variant.HADAMARD, grid="octave")
    np.testing.assert_allclose(ramped.deviation, plain.deviation, rtol=1e-6)


@pytest.mark.parametrize("variant", list(Variant))
def test_threads_share_the_taus_without_changing_a_bit(variant: Variant) -> None:
    """Each tau is one compiled sum in one order, whichever thread runs it."""
    rate = np.random.default_rng(11).normal(size=50_001) + 3e-5
    alone = allan_deviation(rate, 0.01, variant=variant, grid="dense", per_decade=20)
    shared = allan_deviation(rate, 0.01, variant=variant, grid="dense", per_decade=20, workers=3)
    np.testing.assert_array_equal(shared.deviation, alone.deviation)
    np.testing.assert_array_equal(shared.terms, alone.terms)


def test_contiguous_sum_spans_block_edges() -> None:
    """The overlapping sum across several 4096-sample blocks equals the plain sum."""
    x = np.cumsum(np.random.default_rng(12).normal(size=3 * 4096 + 17))
    for m in (1, 7, 4095, 4096, 4097):
        d = x[2 * m :] - 2.0 * x[m:-m] + x[: -2 * m]
        expected = float(np.sum(d * d))
        assert _kernels.sum_difference_squared(x, m, 1, 2) == pytest.approx(expected, rel=1e-12)
