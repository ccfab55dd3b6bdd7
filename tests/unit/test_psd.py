"""Welch rate PSD: levels, batching, two-sided convention, degrees of freedom, band power."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import signal

from ecssgyro.analysis.psd import band_edf, integrated_psd, log_bands, rate_psd, welch_edf
from ecssgyro.core.errors import AnalysisError


def test_white_rate_level_is_two_n_squared() -> None:
    arw, dt = 3e-4, 0.01
    rate = np.random.default_rng(1).normal(0.0, arw / math.sqrt(dt), 2**18)
    result = rate_psd(rate, dt, segment_length=1024)
    assert result.window == "hann" and result.averages == 511 and not result.two_sided
    level = np.mean(result.psd[5:-5])
    assert level == pytest.approx(2 * arw**2, rel=0.01)


def test_batches_equal_one_scipy_call() -> None:
    rate = np.random.default_rng(2).normal(size=300_000)
    ours = rate_psd(rate, 0.5, segment_length=512)
    frequency, reference = signal.welch(rate, fs=2.0, window="hann", nperseg=512, noverlap=256)
    np.testing.assert_allclose(ours.frequency, frequency)
    np.testing.assert_allclose(ours.psd, reference, rtol=1e-12)


def test_two_sided_halves_and_mirrors() -> None:
    rate = np.random.default_rng(3).normal(size=8192)
    one = rate_psd(rate, 1.0, segment_length=256)
    two = rate_psd(rate, 1.0, segment_length=256, two_sided=True)
    assert two.two_sided and two.frequency[0] == pytest.approx(-0.5)
    positive = two.frequency > 0
    np.testing.assert_allclose(two.psd[positive][:-1], one.psd[1:-1] / 2)
    total_one = np.trapezoid(one.psd, one.frequency)
    assert integrated_psd(two, 0.0, 0.5) == pytest.approx(total_one, rel=0.02)


def test_hann_half_overlap_edf() -> None:
    # Percival and Walden: Hann with 50 % overlap has rho(1) = 1/6 -> nu = 36 K**2 / (19 K - 1).
    window = signal.get_window("hann", 4096)
    for k in (2, 10, 100):
        assert welch_edf(window, 2048, k) == pytest.approx(36 * k * k / (19 * k - 1), rel=1e-3)


def test_confidence_interval_brackets_estimate() -> None:
    result = rate_psd(np.random.default_rng(4).normal(size=20_000), 1.0, segment_length=512)
    low, high = result.confidence(0.95)
    assert np.all(low < result.psd) and np.all(result.psd < high)


def test_integrated_psd_of_white_noise_is_level_times_band() -> None:
    arw, dt = 1e-3, 0.01
    rate = np.random.default_rng(5).normal(0.0, arw / math.sqrt(dt), 2**17)
    result = rate_psd(rate, dt, segment_length=2048)
    assert integrated_psd(result, 1.0, 11.0) == pytest.approx(2 * arw**2 * 10.0, rel=0.02)
    angle = integrated_psd(result, 1.0, 11.0, angle=True)
    expected = 2 * arw**2 * (1 / 1.0 - 1 / 11.0) / (2 * math.pi) ** 2
    assert angle == pytest.approx(expected, rel=0.03)
    with pytest.raises(AnalysisError):
        integrated_psd(result, 5.0, 1.0)


def test_segment_must_fit() -> None:
    with pytest.raises(AnalysisError, match="segment length"):
        rate_psd(np.zeros(100), 1.0, segment_length=1000)


def test_log_bands_follow_decade_edges() -> None:
    # edges at 10**(k/2): 1, 3.16, 10, 31.6 Hz; a bin on an edge opens the next band
    f = np.array([1.0, 2.0, 3.0, 3.2, 9.0, 10.0, 20.0, 40.0])
    assert log_bands(f, 2).tolist() == [0, 3, 5, 7, 8]
    # bins sparser than the bands: each is its own band
    assert log_bands(np.array([0.01, 0.02, 0.03]), 10).tolist() == [0, 1, 2, 3]


def test_log_bands_refuse_bad_input() -> None:
    with pytest.raises(AnalysisError):
        log_bands(np.array([1.0, 2.0]), 0)
    with pytest.raises(AnalysisError):
        log_bands(np.array([0.0, 1.0]), 10)


def test_band_edf_of_hann_neighbours() -> None:
    """Two adjacent Hann bins of one segment correlate |(-1/4) / (3/8)|**2 = 4/9, so their
    mean has 2 * 4 / (2 + 2 * 4/9) = 2.77 degrees of freedom instead of 4."""
    psd = rate_psd(np.random.default_rng(0).standard_normal(1024), 1.0, segment_length=1024)
    assert psd.averages == 1
    assert band_edf(psd, np.array([2]))[0] == pytest.approx(8.0 / (2.0 + 8.0 / 9.0), rel=1e-3)
