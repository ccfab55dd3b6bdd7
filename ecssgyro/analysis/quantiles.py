"""The chi-square and normal quantiles of the noise analysis, without importing scipy.stats.

`scipy.stats` builds its hundred-odd distribution objects on import, about half a second of
every ``ecssgyro noise`` run; each quantile the analysis needs is one special function, the
very one `scipy.stats` evaluates, so the values are the same to the last bit.
"""

from __future__ import annotations

import numpy as np
from scipy import special

from ecssgyro.core.arrays import FloatArray


def chi2_ppf(probability: float | FloatArray, dof: float | FloatArray) -> FloatArray:
    """The `probability` quantile of the chi-square law with `dof` degrees of freedom.

    As `scipy.stats.chi2.ppf`: 2 P^-1(dof / 2, p) inside 0 < p < 1 and dof > 0, 0 and inf
    at p = 0 and 1, NaN outside.
    """
    p = np.asarray(probability, dtype=np.float64)
    k = np.asarray(dof, dtype=np.float64)
    p, k = np.broadcast_arrays(p, k)
    usable = k > 0
    inside = usable & (p > 0) & (p < 1)
    out = np.full(p.shape, np.nan)
    out[usable & (p == 0)] = 0.0
    out[usable & (p == 1)] = np.inf
    out[inside] = 2 * special.gammaincinv(k[inside] / 2, p[inside])
    return out


def norm_ppf(probability: float) -> float:
    """The `probability` quantile of the standard normal law (`scipy.stats.norm.ppf`)."""
    return float(special.ndtri(probability))


def chi_square_interval(
    estimate: FloatArray, edf: FloatArray, level: float
) -> tuple[FloatArray, FloatArray]:
    """Two-sided interval of a power estimate distributed as chi-square with `edf` degrees."""
    tail = (1.0 - level) / 2.0
    low = estimate * edf / chi2_ppf(1.0 - tail, edf)
    high = estimate * edf / chi2_ppf(tail, edf)
    return np.asarray(low, dtype=np.float64), np.asarray(high, dtype=np.float64)
