"""Total deviation (TOTDEV) and Theo1 of a gyro record, with their EDFs and chi-square intervals.

The overlapping Allan deviation stops at a fraction of the record (T/9 by default, T/2 at
most) because its last points rest on a handful of differences. Two estimators of the same
Allan variance read further with the data at hand, which is what the long-tau terms of
5.4.3.2b (rate random walk K, rate ramp R) need:

* TOTDEV (Howe 1995, NIST SP 1065 sec. 5.2.11): the overlapping Allan variance of the angle
  series extended at both ends by its point reflection, so that every averaging time up to
  T/2 uses all N - 2 second differences; EDF b T/tau - c (SP 1065 table 8, Stable32 reading
  T/tau as N/m);
* Theo1 (Howe and Peppler 2003, SP 1065 sec. 5.2.14): a weighted sum of pairs of spans
  inside windows of m samples, at tau = 0.75 m dt up to 0.75 T, with its own EDF formulas per
  noise type. Theo1 is biased against the Allan variance by a factor that depends on the noise
  (one for white rate noise): `theo1_unit_variance` gives its exact expected value for each
  IEEE 952 term, so a fit can use the raw estimate without a bias table.

Everything runs on the angle series x (rad, n + 1 points for n rate samples), as the rest of
the Allan family does; the rate is the frequency, the angle the phase of the time-and-
frequency literature. SI in, SI out: s, rad, rad/s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import StrEnum

import numba
import numpy as np
import numpy.typing as npt

from ecssgyro.analysis import _kernels
from ecssgyro.analysis.allan import ConfidenceBand, greenhall_edf
from ecssgyro.analysis.quantiles import chi_square_interval
from ecssgyro.core.arrays import FloatArray
from ecssgyro.core.errors import AnalysisError

IntArray = npt.NDArray[np.int64]

#: Theo1 is defined from m = 10 on (SP 1065): shorter windows hold too few spans.
THEO1_MIN_FACTOR = 10
#: Theo1's cost grows as N m per averaging time; above this many angle points the series is
#: decimated first (reading every d-th angle is averaging the rate over d samples), which the
#: long taus Theo1 is for do not notice.
THEO1_MAX_POINTS = 8192
_FAST = {"reassoc", "nsz", "contract"}


class Estimator(StrEnum):
    """Which long-tau estimator of the Allan variance."""

    TOTDEV = "totdev"
    THEO1 = "theo1"


@dataclass(frozen=True)
class LongTauDeviation:
    """A TOTDEV or Theo1 curve: tau (s), raw deviation (rad/s, no bias correction).

    `factor` is m on the series the estimator read: the angle decimated by `decimation`
    (1 for TOTDEV), whose `n_phase` points are `sample_interval` * `decimation` apart; the EDF
    formulas take that N. For Theo1 tau = 0.75 m * sample_interval * decimation.
    """

    estimator: Estimator
    tau: FloatArray
    factor: IntArray
    deviation: FloatArray
    terms: IntArray
    sample_interval: float
    n_phase: int
    decimation: int = 1

    @property
    def variance(self) -> FloatArray:
        return self.deviation**2

    @property
    def duration(self) -> float:
        """Record length T, s."""
        return (self.n_phase - 1) * self.sample_interval * self.decimation


# --- kernels ---------------------------------------------------------------------------------


@numba.njit(cache=True, fastmath=_FAST, nogil=True)
def _reflected(x: npt.NDArray[np.float64], k: int) -> float:
    """The angle at index k of the series extended by point reflection about both ends."""
    n = x.shape[0]
    if k < 0:
        return float(2.0 * x[0] - x[-k])
    if k >= n:
        return float(2.0 * x[n - 1] - x[2 * (n - 1) - k])
    return float(x[k])


@numba.njit(cache=True, fastmath=_FAST, nogil=True)
def _total_sum(x: npt.NDArray[np.float64], m: int) -> float:
    """sum over i = 1 .. n - 2 of (x*[i - m] - 2 x[i] + x*[i + m])**2, x* reflected."""
    n = x.shape[0]
    total = 0.0
    block = 0.0
    for i in range(1, n - 1):
        d = _reflected(x, i - m) - 2.0 * x[i] + _reflected(x, i + m)
        block += d * d
        if i % 4096 == 0:
            total += block
            block = 0.0
    return total + block


@numba.njit(cache=True, fastmath=_FAST, nogil=True)
def _theo1_sum(x: npt.NDArray[np.float64], m: int) -> float:
    """sum_i sum_delta ((x[i] - x[i + m/2 - delta]) + (x[i + m] - x[i + m/2 + delta]))**2
    / (m/2 - delta), i = 0 .. n - m - 1, delta = 0 .. m/2 - 1 (SP 1065 eq. 30)."""
    n = x.shape[0]
    half = m // 2
    total = 0.0
    for delta in range(half):
        weight = 1.0 / (half - delta)
        block = 0.0
        for i in range(n - m):
            d = x[i] - x[i + half - delta] + x[i + m] - x[i + half + delta]
            block += d * d
        total += weight * block
    return total


def _check_angle(angle: FloatArray) -> npt.NDArray[np.float64]:
    x = np.ascontiguousarray(angle, dtype=np.float64)
    if x.ndim != 1 or x.shape[0] < 3:
        raise AnalysisError(f"{x.shape[0]} angle points are too few for a deviation")
    return x


def total_deviation(
    angle: FloatArray, sample_interval: float, factors: IntArray | list[int]
) -> LongTauDeviation:
    """TOTDEV (rad/s) of an angle series at the averaging factors m (tau = m dt), m < N - 1.

    The variance is the sum of the N - 2 squared second differences of the reflected series
    over 2 tau**2 (N - 2). A straight line in the angle (a constant rate) reflects into itself,
    so, as for the Allan variance, the mean rate does not matter.
    """
    x = _check_angle(angle)
    n = x.shape[0]
    m_values = np.asarray(factors, dtype=np.int64)
    bad = m_values[(m_values < 1) | (m_values > n - 2)]
    if bad.size:
        raise AnalysisError(
            f"averaging factor {int(bad[0])} does not fit {n} angle points for TOTDEV",
            hint="TOTDEV reaches tau = T/2 at most",
        )
    dt = float(sample_interval)
    deviation = np.array(
        [math.sqrt(_total_sum(x, int(m)) / (2.0 * (m * dt) ** 2 * (n - 2))) for m in m_values],
        dtype=np.float64,
    )
    return LongTauDeviation(
        Estimator.TOTDEV,
        np.asarray(m_values * dt, dtype=np.float64),
        m_values,
        deviation,
        np.full(m_values.size, n - 2, dtype=np.int64),
        dt,
        n,
    )


def decimation_for(n_phase: int, max_points: int = THEO1_MAX_POINTS) -> int:
    """The smallest d that leaves at most `max_points` angle points when every d-th is read."""
    return max(1, math.ceil((n_phase - 1) / (max_points - 1)))


def theo1_deviation(
    angle: FloatArray,
    sample_interval: float,
    factors: IntArray | list[int] | None = None,
    *,
    decimation: int = 1,
) -> LongTauDeviation:
    """Theo1 (rad/s, not bias-corrected) at tau = 0.75 m dt for even m, 10 <= m <= N - 1.

    With `decimation` d > 1 the estimator reads every d-th angle point, so m counts steps of
    d dt. Without `factors`, m runs over an octave-spaced grid of even factors to N - 1.
    """
    x = _check_angle(angle)
    if decimation < 1:
        raise AnalysisError(f"decimation {decimation} is not a positive integer")
    if decimation > 1:
        x = np.ascontiguousarray(x[::decimation])
    n = x.shape[0]
    dt = float(sample_interval) * decimation
    if factors is None:
        factors = theo1_factors(n)
    m_values = np.asarray(factors, dtype=np.int64)
    bad = m_values[(m_values < THEO1_MIN_FACTOR) | (m_values > n - 1) | (m_values % 2 == 1)]
    if bad.size:
        raise AnalysisError(
            f"Theo1 factor {int(bad[0])} is not an even number from {THEO1_MIN_FACTOR} "
            f"to {n - 1} (the angle points less one)",
            hint="Theo1 reaches tau = 0.75 T at most",
        )
    deviation = np.array(
        [math.sqrt(_theo1_sum(x, int(m)) / (0.75 * (n - m) * (m * dt) ** 2)) for m in m_values],
        dtype=np.float64,
    )
    return LongTauDeviation(
        Estimator.THEO1,
        np.asarray(0.75 * m_values * dt, dtype=np.float64),
        m_values,
        deviation,
        np.asarray((n - m_values) * (m_values // 2), dtype=np.int64),
        float(sample_interval),
        n,
        decimation,
    )


def theo1_factors(n_phase: int, *, first: int = THEO1_MIN_FACTOR, per_octave: int = 2) -> IntArray:
    """Even Theo1 factors from `first` to N - 1, `per_octave` of them per octave, and N - 1's
    even floor (the longest tau, 0.75 T)."""
    last = (n_phase - 1) // 2 * 2
    if last < first:
        raise AnalysisError(
            f"{n_phase} angle points are too few for Theo1 (at least {first + 1})",
            hint="record a longer static run",
        )
    count = max(2, math.floor(math.log2(last / first) * per_octave) + 1)
    values = np.round(first * 2.0 ** (np.arange(count) / per_octave) / 2.0) * 2
    return np.unique(np.append(values[values <= last], last)).astype(np.int64)


def rate_angle(rate: FloatArray, sample_interval: float) -> FloatArray:
    """The angle series of a rate record, mean rate removed (n + 1 points), rad."""
    values = np.ascontiguousarray(rate, dtype=np.float64)
    return np.asarray(
        _kernels.phase_from_rate(values, float(sample_interval), float(np.mean(values)))
    )


# --- equivalent degrees of freedom and intervals ---------------------------------------------

#: TOTVAR EDF = b N / m - c for the frequency noises (SP 1065 table 8): white, flicker and
#: random-walk rate noise.
_TOTVAR_EDF = {0: (1.50, 0.0), -1: (1.17, 0.22), -2: (0.93, 0.36)}


def totdev_edf(alpha: int, n_phase: int, m: int) -> float:
    """EDF of a TOTVAR point (Howe; SP 1065 table 8), alpha the rate PSD exponent.

    The angle noises (alpha 1, 2) have no TOTVAR formula: TOTVAR equals the overlapping Allan
    variance there, and its Greenhall-Riley EDF is used.
    """
    alpha = int(alpha)
    if alpha in _TOTVAR_EDF:
        b, c = _TOTVAR_EDF[alpha]
        return b * n_phase / m - c
    if alpha in (1, 2):
        return greenhall_edf(alpha, 2, m, n_phase, overlapping=True, modified=False)
    raise AnalysisError(f"no TOTDEV EDF for noise exponent alpha = {alpha}")


def theo1_edf(alpha: int, n_phase: int, m: int) -> float:
    """EDF of a Theo1 point (Howe and Peppler 2003; SP 1065 table 11), r = 0.75 m."""
    n = float(n_phase)
    r = 0.75 * m
    alpha = int(alpha)
    if alpha == 2:
        return (0.86 * (n + 1) * (n - 4 * r / 3) / (n - r)) * (r / (r + 1.14))
    if alpha == 1:
        return ((4.798 * n**2 - 6.374 * n * r + 12.387 * r) / (math.sqrt(r + 36.6) * (n - r))) * (
            r / (r + 0.3)
        )
    if alpha == 0:
        return ((4.1 * n + 0.8) / r - (3.1 * n + 6.5) / n) * (
            r * math.sqrt(r) / (r * math.sqrt(r) + 5.2)
        )
    if alpha == -1:
        return ((2 * n**2 - 1.3 * n * r - 3.5 * r) / (n * r)) * (r**3 / (r**3 + 2.3))
    if alpha == -2:
        return ((4.4 * n - 2) / (2.9 * r)) * (
            ((4.4 * n - 1) ** 2 - 8.6 * r * (4.4 * n - 1) + 11.4 * r**2) / (4.4 * n - 3) ** 2
        )
    raise AnalysisError(f"no Theo1 EDF for noise exponent alpha = {alpha}")


def edf_of(result: LongTauDeviation, alphas: IntArray | list[int] | int) -> FloatArray:
    """The EDF of each point of a TOTDEV or Theo1 curve for the given noise exponents."""
    alpha_values = np.broadcast_to(np.asarray(alphas, dtype=np.int64), result.factor.shape)
    formula = totdev_edf if result.estimator is Estimator.TOTDEV else theo1_edf
    return np.array(
        [
            formula(int(a), result.n_phase, int(m))
            for a, m in zip(alpha_values, result.factor, strict=True)
        ],
        dtype=np.float64,
    )


def chi_square_band(
    deviation: FloatArray, edf: FloatArray, level: float
) -> tuple[FloatArray, FloatArray]:
    """Low and high deviation of the central chi-square interval at `level` for each EDF."""
    if not 0.0 < level < 1.0:
        raise AnalysisError(f"confidence level {level} is not between 0 and 1")
    low, high = chi_square_interval(np.asarray(deviation) ** 2, edf, level)
    return np.sqrt(low), np.sqrt(high)


def confidence_interval(
    result: LongTauDeviation, alphas: IntArray | list[int] | int, level: float = 0.683
) -> ConfidenceBand:
    """The chi-square interval of each point of a TOTDEV or Theo1 curve (5.4.3.1a level)."""
    alpha_values = np.broadcast_to(np.asarray(alphas, dtype=np.int64), result.factor.shape)
    edf = edf_of(result, alpha_values)
    low, high = chi_square_band(result.deviation, edf, level)
    return ConfidenceBand(level, low, high, edf, alpha_values.copy())


#: Bias of TOTVAR against the Allan variance, E[TOTVAR] / AVAR = 1 - a tau / T (Howe, "Total
#: variance explained", 1999): none for white rate noise, a = 1 / (3 ln 2) for flicker and
#: 3/4 for random-walk rate noise.
TOTVAR_BIAS = {0: 0.0, -1: 1.0 / (3.0 * math.log(2.0)), -2: 0.75}


def totvar_bias(alpha: int, tau: FloatArray, duration: float) -> FloatArray:
    """E[TOTVAR] / AVAR at each tau for a rate noise of exponent alpha (1 for the angle noises)."""
    a = TOTVAR_BIAS.get(int(alpha), 0.0)
    return np.asarray(1.0 - a * np.asarray(tau) / duration, dtype=np.float64)


# --- expected Theo1 of each IEEE 952 term ----------------------------------------------------


def _theo1_filters(m: int) -> tuple[FloatArray, npt.NDArray[np.int64], FloatArray]:
    """Theo1's filters at factor m: the weights 1 / (m/2 - delta), and per delta the four
    sample offsets and signs of (x[i] - x[i + m/2 - delta]) + (x[i + m] - x[i + m/2 + delta])."""
    half = m // 2
    delta = np.arange(half, dtype=np.int64)
    offsets = np.column_stack(
        [np.zeros(half, dtype=np.int64), half - delta, np.full(half, m), half + delta]
    )
    signs = np.broadcast_to(np.array([1.0, -1.0, 1.0, -1.0]), offsets.shape)
    return 1.0 / (half - delta), offsets, np.asarray(signs)


def _filter_power(offsets: npt.NDArray[np.int64], signs: FloatArray, term: str) -> FloatArray:
    """E[(sum_k s_k x[o_k])**2] for the angle of a unit term, per row of filters, in units of
    the sample step.

    Generalised autocovariances of the angle, which the filters (zero sum, zero first moment)
    make exact: white angle noise a unit spike; white rate noise -|t|/2; flicker rate noise
    -t**2 ln|t| (to a scale); random-walk rate noise |t|**3 / 12; for the rate ramp the
    deterministic angle t**2 / 2. Only ratios to `_avar_power` of the same term are used, so
    the scales do not matter.
    """
    if term == "R":
        return np.asarray(np.sum(signs * offsets.astype(np.float64) ** 2 / 2.0, axis=-1) ** 2)
    lag = np.abs(offsets[..., :, None] - offsets[..., None, :]).astype(np.float64)
    if term == "Q":
        acv = (lag == 0).astype(np.float64)
    elif term == "N":
        acv = -lag / 2.0
    elif term == "B":
        safe = np.where(lag > 0, lag, 1.0)
        acv = -(lag**2) * np.log(safe)
    elif term == "K":
        acv = lag**3 / 12.0
    else:
        raise AnalysisError(f"unknown noise term '{term}'")
    return np.asarray(np.einsum("...i,...ij,...j->...", signs, acv, signs))


def _avar_power(m: int, term: str) -> float:
    offsets = np.array([[0, m, 2 * m]], dtype=np.int64)
    return float(_filter_power(offsets, np.array([[1.0, -2.0, 1.0]]), term)[0]) / (2.0 * m * m)


def theo1_unit_variance(m: int, term: str, tau: float, avar_unit: float) -> float:
    """Expected Theo1 variance at factor m of a term whose Allan variance at tau = m dt is
    `avar_unit` (the IEEE 952 basis value there).

    The ratio E[Theo1] / E[AVAR] of the same term at the same m is computed from the angle's
    generalised autocovariance, so the scale of each noise cancels; for white rate noise it
    is 4/3 (Theo1 at 0.75 m dt equals the Allan variance there).
    """
    del tau  # the ratio depends on m only; tau is named for the reader
    weights, offsets, signs = _theo1_filters(m)
    theo = float(np.dot(weights, _filter_power(offsets, signs, term))) / (0.75 * m * m)
    return avar_unit * theo / _avar_power(m, term)
