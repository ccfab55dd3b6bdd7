"""The noise analysis's own chi-square and normal quantiles are scipy.stats's, to the bit."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import stats

from ecssgyro.analysis.quantiles import chi2_ppf, norm_ppf

#: EDFs from a fraction of one to 1e9, as a long record's short taus give, and bad ones.
DOF = np.concatenate(
    [
        np.random.default_rng(3).uniform(0.05, 20.0, 500),
        10.0 ** np.random.default_rng(4).uniform(0.0, 9.0, 500),
        [0.0, -1.0, np.nan, np.inf],
    ]
)


@pytest.mark.parametrize("p", [0.0, 1e-12, 0.025, 0.1585, 0.5, 0.8415, 0.975, 1.0, -0.1, 1.5])
def test_chi2_quantile_is_scipy_stats(p: float) -> None:
    np.testing.assert_array_equal(chi2_ppf(p, DOF), stats.chi2.ppf(p, DOF))


def test_chi2_quantile_broadcasts_probabilities() -> None:
    p = np.array([0.05, 0.5, 0.95])
    np.testing.assert_array_equal(chi2_ppf(p, 7.5), stats.chi2.ppf(p, 7.5))
    # the table value of a 95 % quantile with 10 degrees of freedom
    assert chi2_ppf(0.95, 10.0) == pytest.approx(18.307, abs=5e-4)


@pytest.mark.parametrize("p", [1e-9, 0.025, 0.5, 0.8415, 0.975])
def test_normal_quantile_is_scipy_stats(p: float) -> None:
    assert norm_ppf(p) == stats.norm.ppf(p)
    assert norm_ppf(0.975) == pytest.approx(1.959964, abs=1e-6)
