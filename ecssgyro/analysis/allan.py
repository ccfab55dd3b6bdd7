"""Allan-family deviations of a gyro rate record, with chi-square confidence intervals.

Clause 5.4.3.3b measures the noise terms from the Allan variance of the rate; clause
5.4.3.3c sizes the test by the confidence wanted. This module gives the overlapping Allan
deviation (the estimator of choice), the non-overlapping and modified ones, and the
overlapping Hadamard deviation (insensitive to a rate ramp), on octave, decade, every-tau or
dense log-spaced grids, up to T/9 by default.

Confidence intervals use the chi-square distribution with the equivalent degrees of freedom
of Greenhall and Riley ("Uncertainty of stability variances based on finite differences",
PTTI 2003), for the power-law noise type at each tau. The noise type comes from the fitted
model (`ecssgyro.analysis.noise_fit`) or from the lag-1 autocorrelation identification of
Riley and Greenhall (2004).

Units: rate in rad/s, times in s, deviations in rad/s. SI in, SI out.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from enum import StrEnum

import numpy as np
import numpy.typing as npt
from scipy import special

from ecssgyro.analysis import _kernels
from ecssgyro.analysis.quantiles import chi2_ppf
from ecssgyro.analysis.tau_grid import TauGrid as TauGrid  # re-exported: callers import it here
from ecssgyro.core.arrays import FloatArray
from ecssgyro.core.errors import AnalysisError

IntArray = npt.NDArray[np.int64]
Progress = Callable[[int, int], None]

#: The default longest tau as a fraction of the record length (5.4.3.3c note: 25 % error).
DEFAULT_MAX_TAU_FRACTION = 1.0 / 9.0


class Variant(StrEnum):
    """Which member of the Allan family."""

    OVERLAPPING = "overlapping"
    NON_OVERLAPPING = "non-overlapping"
    MODIFIED = "modified"
    HADAMARD = "hadamard"
    """Overlapping Hadamard deviation."""
    HADAMARD_NON_OVERLAPPING = "hadamard-non-overlapping"


# Differencing order d of the phase (Greenhall-Riley), and whether unmodified/overlapping.
_ORDER = {
    Variant.OVERLAPPING: 2,
    Variant.NON_OVERLAPPING: 2,
    Variant.MODIFIED: 2,
    Variant.HADAMARD: 3,
    Variant.HADAMARD_NON_OVERLAPPING: 3,
}


def _phase_span(variant: Variant) -> int:
    """How many m the estimator spans: 2 for AVAR, 3 for MVAR and HVAR."""
    return 2 if variant in (Variant.OVERLAPPING, Variant.NON_OVERLAPPING) else 3


def averaging_factors(
    n_phase: int,
    grid: TauGrid | str = TauGrid.DENSE,
    *,
    per_decade: int = 10,
    max_factor: int | None = None,
    variant: Variant | str = Variant.OVERLAPPING,
) -> IntArray:
    """The averaging factors m (tau = m * dt) of a grid, for a phase series of n_phase points.

    `max_factor` caps m (the default cap of T/9 is applied by `allan_deviation`); m never
    exceeds what leaves the estimator at least two terms.
    """
    grid = TauGrid(grid)
    variant = Variant(variant)
    limit = (n_phase - 2) // _phase_span(variant)
    if max_factor is not None:
        limit = min(limit, int(max_factor))
    if limit < 1:
        raise AnalysisError(
            f"a record of {n_phase - 1} samples is too short for any averaging time",
            hint="record at least a few tens of samples",
        )
    if grid is TauGrid.ALL:
        return np.arange(1, limit + 1, dtype=np.int64)
    if grid is TauGrid.OCTAVE:
        factors = 2 ** np.arange(0, int(math.log2(limit)) + 1)
    elif grid is TauGrid.DECADE:
        decades = 10 ** np.arange(0, int(math.log10(limit)) + 1)
        factors = np.outer(decades, [1, 2, 4]).ravel()
    else:
        if per_decade < 1:
            raise AnalysisError(f"per_decade must be at least 1, got {per_decade}")
        exponents = np.arange(0, math.floor(math.log10(limit) * per_decade) + 1) / per_decade
        factors = np.round(10.0**exponents)
    factors = np.unique(factors.astype(np.int64))
    return factors[(factors >= 1) & (factors <= limit)]


@dataclass(frozen=True)
class AllanDeviation:
    """A deviation curve: tau (s), deviation (rad/s), and how many terms each point averages."""

    variant: Variant
    tau: FloatArray
    factor: IntArray
    deviation: FloatArray
    terms: IntArray
    sample_interval: float
    n_phase: int

    @property
    def variance(self) -> FloatArray:
        return self.deviation**2

    @property
    def duration(self) -> float:
        """Record length T, s."""
        return (self.n_phase - 1) * self.sample_interval


def rate_to_phase(rate: FloatArray, sample_interval: float) -> FloatArray:
    """The angle series (n + 1 points, leading zero) with the mean rate removed, rad.

    Removing the mean keeps the running sum small, so the second differences lose no digits
    on a gyro that sees the Earth rate; the Allan family is blind to a constant rate anyway.
    """
    values = np.ascontiguousarray(rate, dtype=np.float64)
    return np.asarray(
        _kernels.phase_from_rate(values, float(sample_interval), float(np.mean(values)))
    )


def detrend_angle(angle: FloatArray) -> FloatArray:
    """An angle series less the straight line through its end points (same reason as above).

    Computed in chunks, so a long memory-mapped record costs one output array and no more.
    """
    values = np.asarray(angle)
    first = float(values[0])
    slope = (float(values[-1]) - first) / (values.size - 1)
    out = np.empty(values.size, dtype=np.float64)
    chunk = 1 << 22
    for begin in range(0, values.size, chunk):
        stop = min(begin + chunk, values.size)
        line = first + slope * np.arange(begin, stop, dtype=np.float64)
        np.subtract(values[begin:stop], line, out=out[begin:stop])
    return out


def allan_deviation(
    data: FloatArray,
    sample_interval: float,
    *,
    of: str = "rate",
    variant: Variant | str = Variant.OVERLAPPING,
    grid: TauGrid | str = TauGrid.DENSE,
    per_decade: int = 10,
    max_tau: float | None = None,
    factors: IntArray | None = None,
    progress: Progress | None = None,
    workers: int = 1,
) -> AllanDeviation:
    """The Allan-family deviation (rad/s) of a series sampled every `sample_interval` s.

    `data` is the rate (rad/s) when `of` is ``'rate'``, or the angle (rad, n + 1 points for
    n rates) when `of` is ``'angle'``. `max_tau` defaults to T/9 (T the record length); give a
    larger one to see further with wider confidence intervals. `factors` overrides the grid
    with explicit m values. `workers` threads share the taus (the compiled sums release the
    GIL); each tau is still one sum in one order, so the result does not depend on it.
    """
    if data.shape[0] < 3:
        raise AnalysisError(f"{data.shape[0]} samples are too few for an Allan deviation")
    if of == "rate":
        angle = rate_to_phase(data, sample_interval)
    elif of == "angle":
        angle = data
    else:
        raise AnalysisError(f"unknown series kind '{of}'", hint="use of='rate' or of='angle'")
    variant = Variant(variant)
    x = np.ascontiguousarray(angle, dtype=np.float64)
    n_phase = int(x.shape[0])
    if factors is None:
        duration = (n_phase - 1) * sample_interval
        longest = DEFAULT_MAX_TAU_FRACTION * duration if max_tau is None else max_tau
        cap = max(1, math.floor(longest / sample_interval + 1e-9))
        factors = averaging_factors(
            n_phase, grid, per_decade=per_decade, max_factor=cap, variant=variant
        )
    else:
        factors = np.asarray(factors, dtype=np.int64)
        too_long = factors[(factors < 1) | (_phase_span(variant) * factors > n_phase - 2)]
        if too_long.size:
            raise AnalysisError(
                f"averaging factor {int(too_long[0])} does not fit"
                f" a record of {n_phase - 1} samples",
                hint="choose shorter averaging times",
            )
    deviation = np.empty(factors.size, dtype=np.float64)
    terms = np.empty(factors.size, dtype=np.int64)
    for index, (value, count) in enumerate(
        _each_tau(x, factors.tolist(), float(sample_interval), variant, workers)
    ):
        deviation[index], terms[index] = value, count
        if progress is not None:
            progress(index + 1, factors.size)
    return AllanDeviation(
        variant=variant,
        tau=np.asarray(factors * float(sample_interval), dtype=np.float64),
        factor=factors,
        deviation=deviation,
        terms=terms,
        sample_interval=float(sample_interval),
        n_phase=n_phase,
    )


def _each_tau(
    x: FloatArray, factors: list[int], dt: float, variant: Variant, workers: int
) -> Iterator[tuple[float, int]]:
    """(deviation, terms) of each factor in order, computed by `workers` threads."""
    if workers <= 1 or len(factors) < 2:
        yield from (_one_tau(x, m, dt, variant) for m in factors)
        return
    with ThreadPoolExecutor(min(workers, len(factors))) as pool:
        yield from pool.map(lambda m: _one_tau(x, m, dt, variant), factors)


def _one_tau(x: FloatArray, m: int, dt: float, variant: Variant) -> tuple[float, int]:
    tau = m * dt
    n = x.shape[0]
    if variant is Variant.OVERLAPPING:
        count = n - 2 * m
        return math.sqrt(_kernels.sum_difference_squared(x, m, 1, 2) / (2.0 * count)) / tau, count
    if variant is Variant.NON_OVERLAPPING:
        count = (n - 2 * m - 1) // m + 1
        return math.sqrt(_kernels.sum_difference_squared(x, m, m, 2) / (2.0 * count)) / tau, count
    if variant is Variant.MODIFIED:
        count = n - 3 * m + 1
        return math.sqrt(_kernels.sum_modified_squared(x, m) / (2.0 * m * m * count)) / tau, count
    stride = 1 if variant is Variant.HADAMARD else m
    count = (n - 3 * m - 1) // stride + 1
    return math.sqrt(_kernels.sum_difference_squared(x, m, stride, 3) / (6.0 * count)) / tau, count


# --- equivalent degrees of freedom (Greenhall and Riley 2003) -------------------------------

#: Power-law exponent alpha of the rate PSD, S(f) ~ f**alpha, for each gyro noise term.
ALPHA_OF_TERM = {"Q": 2, "N": 0, "B": -1, "K": -2, "R": -2}


def _sw(t: FloatArray, alpha: int) -> FloatArray:
    """Generalised autocovariance of the power-law phase noise; sign and scale do not matter."""
    a = np.abs(t)
    exponent = 3 - alpha
    if alpha % 2 == 0:
        return np.asarray(a**exponent, dtype=np.float64)
    with np.errstate(divide="ignore", invalid="ignore"):
        value = np.where(a > 0, a**exponent * np.log(np.where(a > 0, a, 1.0)), 0.0)
    return np.asarray(value, dtype=np.float64)


def _sx(t: FloatArray, f: float, alpha: int) -> FloatArray:
    if math.isinf(f):
        return _sw(t, alpha + 2)
    return f * f * (2.0 * _sw(t, alpha) - _sw(t - 1.0 / f, alpha) - _sw(t + 1.0 / f, alpha))


def _sz(t: FloatArray, f: float, alpha: int, d: int) -> FloatArray:
    total = np.zeros_like(t, dtype=np.float64)
    for k in range(-d, d + 1):
        total += (-1) ** abs(k) * special.comb(2 * d, d + k) * _sx(t + k, f, alpha)
    return total


def _basic_sum(j_count: float, m_count: float, s: float, f: float, alpha: int, d: int) -> float:
    j = np.arange(1, int(j_count), dtype=np.float64)
    zero = float(_sz(np.zeros(1), f, alpha, d)[0])
    last = float(_sz(np.array([j_count / s]), f, alpha, d)[0])
    inner = _sz(j / s, f, alpha, d)
    return float(
        zero**2 + (1.0 - j_count / m_count) * last**2 + 2.0 * np.sum((1.0 - j / m_count) * inner**2)
    )


_SUM_TERMS = 2000


def greenhall_edf(
    alpha: int, d: int, m: int, n_phase: int, *, overlapping: bool, modified: bool
) -> float:
    """Equivalent degrees of freedom of a d-th difference variance estimate at factor m.

    alpha is the rate PSD exponent (2 white angle, 0 white rate, -1 flicker rate, -2 rate
    random walk); d = 2 for the Allan variances, 3 for the Hadamard ones; n_phase is the
    number of angle points. For long sums the terms are summed on a coarser grid of the same
    ratio r = M / S, which is the Riemann sum of the same integral (the paper's tables are its
    limits).
    """
    alpha = int(alpha)
    lowest = -2 if d == 2 else -4
    alpha = max(lowest, min(2, alpha))
    f = 1.0 if modified else float(m)
    s = float(m) if overlapping else 1.0
    span = m / f + m * d
    if n_phase < span:
        raise AnalysisError(f"factor {m} does not fit {n_phase} angle points")
    m_count = 1.0 + math.floor(s * (n_phase - span) / m)
    j_count = min(m_count, (d + 1) * s)
    r = m_count / s
    if not modified and alpha == 2 and r > d:
        # White angle noise, unmodified estimator: closed form of the paper (case 4).
        a0 = special.comb(4 * d, 2 * d) / special.comb(2 * d, d) ** 2
        return float(m_count / (a0 - (d / 2.0) / r))
    if not modified and alpha <= 0:
        # Unmodified estimators read the angle at sample instants: the unaveraged limit
        # F -> inf is exact for sampled white and random-walk rate noise at every m.
        f = math.inf
    if j_count > _SUM_TERMS and (math.isinf(f) or modified):
        scale = _SUM_TERMS / j_count
        j_count, m_count, s = float(_SUM_TERMS), m_count * scale, s * scale
    zero = float(_sz(np.zeros(1), f, alpha, d)[0])
    inverse = _basic_sum(j_count, m_count, s, f, alpha, d) / (zero**2 * m_count)
    return 1.0 / inverse


def edf_of(result: AllanDeviation, alphas: IntArray | list[int] | int) -> FloatArray:
    """The Greenhall-Riley EDF of each point of a deviation curve, for the given noise types."""
    alpha_values = np.broadcast_to(np.asarray(alphas, dtype=np.int64), result.factor.shape)
    d = _ORDER[result.variant]
    overlapping = result.variant in (Variant.OVERLAPPING, Variant.MODIFIED, Variant.HADAMARD)
    modified = result.variant is Variant.MODIFIED
    return np.array(
        [
            greenhall_edf(
                int(a), d, int(m), result.n_phase, overlapping=overlapping, modified=modified
            )
            for a, m in zip(alpha_values, result.factor, strict=True)
        ],
        dtype=np.float64,
    )


@dataclass(frozen=True)
class ConfidenceBand:
    """Lower and upper deviation (rad/s) at the stated confidence level, with the EDF used."""

    level: float
    low: FloatArray
    high: FloatArray
    edf: FloatArray
    alpha: IntArray


def confidence_band(
    result: AllanDeviation, alphas: IntArray | list[int] | int, level: float = 0.683
) -> ConfidenceBand:
    """Two-sided chi-square interval of each deviation point (5.4.3.1a confidence level)."""
    if not 0.0 < level < 1.0:
        raise AnalysisError(f"confidence level {level} is not between 0 and 1")
    edf = edf_of(result, alphas)
    tail = (1.0 - level) / 2.0
    low = result.deviation * np.sqrt(edf / chi2_ppf(1.0 - tail, edf))
    high = result.deviation * np.sqrt(edf / chi2_ppf(tail, edf))
    alpha_values = np.broadcast_to(np.asarray(alphas, dtype=np.int64), result.factor.shape).copy()
    return ConfidenceBand(level, low, high, edf, alpha_values)


# --- noise identification (Riley and Greenhall 2004) ----------------------------------------


_ID_POINTS = 100_000  # averaged points used for identification: plenty, and bounded memory


def lag1_noise_alpha(rate: FloatArray, m: int, *, max_differences: int = 2) -> int | None:
    """The power-law exponent alpha of the rate noise at averaging factor m, or None.

    The rate is averaged over m samples, a linear drift removed, and differenced until the
    lag-1 autocorrelation r1 gives delta = r1 / (1 + r1) below 0.25; then
    alpha = -round(2 delta) - 2 d. Needs at least 30 averaged points (None otherwise).
    """
    usable = min(rate.shape[0] // m, _ID_POINTS) * m
    if usable // m < 30:
        return None
    averaged = np.asarray(rate[:usable], dtype=np.float64).reshape(-1, m).mean(axis=1)
    index = np.arange(averaged.size, dtype=np.float64)
    series = averaged - np.polyval(np.polyfit(index, averaged, 1), index)
    differences = 0
    while True:
        centred = series - series.mean()
        denominator = float(np.dot(centred, centred))
        r1 = float(np.dot(centred[:-1], centred[1:]) / denominator) if denominator > 0 else 0.0
        delta = r1 / (1.0 + r1)
        if delta < 0.25 or differences >= max_differences:
            return int(-round(2.0 * delta) - 2 * differences)
        series = np.diff(series)
        differences += 1


def identified_alphas(rate: FloatArray, result: AllanDeviation) -> IntArray:
    """Lag-1 noise identification at every tau of a curve; long taus take the last identified."""
    alphas = np.zeros(result.factor.size, dtype=np.int64)
    last = 0
    for index, m in enumerate(result.factor.tolist()):
        found = lag1_noise_alpha(rate, m)
        if found is not None:
            last = max(-2, min(2, found))
        alphas[index] = last
    return alphas
