"""The small ADEV helper of the bias estimators against NIST SP1065 NBS14 and allantools."""

from __future__ import annotations

import allantools
import numpy as np
import pytest

from ecssgyro.analysis.bias import _overlapping_adev


def nbs14() -> np.ndarray:
    values, n = [], 1234567890
    for _ in range(1000):  # n0 is the first value
        values.append(n / (2**31 - 1))
        n = (16807 * n) % (2**31 - 1)
    return np.array(values)


def test_nbs14_overlapping_adev() -> None:
    # NIST SP1065 p. 107-108: OADEV at tau = 1, 10, 100.
    result = _overlapping_adev(nbs14(), 1.0, np.array([1, 10, 100]))
    np.testing.assert_allclose(result, [0.2922319, 0.09159953, 0.03241343], rtol=1e-6)


def test_against_allantools() -> None:
    rate = np.random.default_rng(0).standard_normal(20_000)
    m = np.array([1, 3, 10, 30, 100, 300])
    taus, adev, _, _ = allantools.oadev(rate, rate=10.0, data_type="freq", taus=m / 10.0)
    np.testing.assert_allclose(_overlapping_adev(rate, 0.1, m), adev, rtol=1e-9)
    assert taus == pytest.approx(m / 10.0)
