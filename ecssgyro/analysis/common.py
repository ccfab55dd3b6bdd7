"""Pieces shared by the clause 5.4 estimators: input checks, weighted line fits, the spread of
a set of estimates (repeatability, stability) and the noise-contribution check of 5.4.2.3.2b.

Everything here is plain numpy on SI floats.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from ecssgyro.core.arrays import FloatArray
from ecssgyro.core.errors import AnalysisError


def as_array(values: npt.ArrayLike, name: str) -> FloatArray:
    """A 1-D float array of finite values, or an AnalysisError naming the input."""
    array = np.asarray(values, dtype=np.float64)
    if array.ndim == 0:
        array = array.reshape(1)
    if array.ndim != 1:
        raise AnalysisError(f"{name} must be one-dimensional, got shape {array.shape}")
    if not np.all(np.isfinite(array)):
        raise AnalysisError(
            f"{name} contains NaN or infinite values", hint="remove or interpolate the bad samples"
        )
    return array


def same_length(**arrays: FloatArray) -> int:
    """The common length of the arrays, or an AnalysisError listing the lengths."""
    lengths = {name: len(a) for name, a in arrays.items()}
    if len(set(lengths.values())) > 1:
        listed = ", ".join(f"{k}={v}" for k, v in lengths.items())
        raise AnalysisError(f"inputs differ in length ({listed})", hint="pass one value per sample")
    return next(iter(lengths.values()))


def broadcast(value: float | npt.ArrayLike, length: int, name: str) -> FloatArray:
    """A scalar repeated to `length`, or an array of that length."""
    array = as_array(value, name)
    if len(array) == 1:
        return np.full(length, float(array[0]))
    if len(array) != length:
        raise AnalysisError(f"{name} has {len(array)} values for {length} samples")
    return array


@dataclass(frozen=True)
class LeastSquares:
    """Weighted linear least squares y = design @ parameters, with the parameter covariance.

    With stated uncertainties the covariance is inflated by the Birge ratio chi2/dof when the
    scatter is larger than stated (never shrunk); without them the scatter sets it.
    """

    parameters: FloatArray
    covariance: npt.NDArray[np.float64]
    residuals: FloatArray


def least_squares(
    design: npt.NDArray[np.float64], y: FloatArray, sigma: FloatArray | None = None
) -> LeastSquares:
    """Solve the weighted normal equations; `sigma` are the 1-sigma errors of y."""
    n, unknowns = design.shape
    if sigma is None or float(np.max(sigma)) <= 1e-12 * float(np.max(np.abs(y))):
        # No stated noise (or only round-off): every point weighs the same.
        weights, stated = np.ones(n), False
    else:
        weights, stated = 1.0 / np.maximum(sigma, float(np.max(sigma)) * 1e-6) ** 2, True
    normal = design.T @ (design * weights[:, None])
    if np.linalg.matrix_rank(normal) < unknowns:
        raise AnalysisError("the test positions do not determine every unknown of the fit")
    covariance = np.linalg.inv(normal)
    parameters = covariance @ (design.T @ (weights * y))
    residuals = y - design @ parameters
    dof = n - unknowns
    birge = float(np.sum(weights * residuals**2)) / dof if dof > 0 else 0.0
    scale = max(1.0, birge) if stated else birge
    return LeastSquares(parameters, covariance * scale, residuals)


@dataclass(frozen=True)
class LineFit:
    """y = slope * x + intercept by weighted least squares, with 1-sigma uncertainties."""

    slope: float
    intercept: float
    slope_uncertainty: float
    intercept_uncertainty: float
    covariance: float
    residuals: FloatArray
    points: int


def line_fit(
    x: FloatArray, y: FloatArray, sigma: FloatArray | None = None, *, what: str = "the fit"
) -> LineFit:
    """Weighted straight-line fit; needs two distinct x values."""
    n = same_length(x=x, y=y)
    if n < 2 or float(np.ptp(x)) == 0.0:
        raise AnalysisError(f"{what} needs at least two distinct values of the applied quantity")
    fit = least_squares(np.column_stack([x, np.ones(n)]), y, sigma)
    covariance = fit.covariance
    return LineFit(
        slope=float(fit.parameters[0]),
        intercept=float(fit.parameters[1]),
        slope_uncertainty=math.sqrt(max(covariance[0, 0], 0.0)),
        intercept_uncertainty=math.sqrt(max(covariance[1, 1], 0.0)),
        covariance=float(covariance[0, 1]),
        residuals=fit.residuals,
        points=n,
    )


@dataclass(frozen=True)
class Spread:
    """How a set of estimates of one quantity varies: repeatability and stability.

    The standard leaves the performance type to the customer (maximum, 1 sigma, 68 %,
    peak to peak), so every form is given: `max_deviation` is the largest departure from the
    mean, `sigma` the sample standard deviation, `peak_to_peak` the full excursion. The
    uncertainty of the peak to peak is that of the difference of its two extreme estimates.
    """

    estimates: FloatArray
    uncertainties: FloatArray
    mean: float
    max_deviation: float
    sigma: float
    peak_to_peak: float
    peak_to_peak_uncertainty: float
    max_abs: float

    @property
    def count(self) -> int:
        return len(self.estimates)


def spread_of(
    estimates: Sequence[float] | FloatArray,
    uncertainties: Sequence[float] | FloatArray | None = None,
    *,
    what: str,
    at_least: int = 2,
) -> Spread:
    """The spread of `estimates`; `what` names the test for the error message."""
    values = as_array(estimates, "estimates")
    if len(values) < at_least:
        raise AnalysisError(
            f"{what} needs at least {at_least} estimates, got {len(values)}",
            hint="the test must contain one estimate per run (switch-on, period, environment)",
        )
    sigmas = np.zeros_like(values) if uncertainties is None else as_array(uncertainties, "u")
    same_length(estimates=values, uncertainties=sigmas)
    mean = float(np.mean(values))
    high, low = int(np.argmax(values)), int(np.argmin(values))
    return Spread(
        estimates=values,
        uncertainties=sigmas,
        mean=mean,
        max_deviation=float(np.max(np.abs(values - mean))),
        sigma=float(np.std(values, ddof=1)) if len(values) > 1 else 0.0,
        peak_to_peak=float(values[high] - values[low]),
        peak_to_peak_uncertainty=math.hypot(float(sigmas[high]), float(sigmas[low])),
        max_abs=float(np.max(np.abs(values))),
    )


@dataclass(frozen=True)
class NoiseCheck:
    """5.4.2.3.2b note 1: the noise part of an estimate against the test criterion.

    It must at least be under a third of the criterion and ideally under a tenth.
    """

    noise: float
    criterion: float
    below_third: bool
    below_tenth: bool

    @property
    def ratio(self) -> float:
        return self.noise / self.criterion


def noise_check(noise: float, criterion: float | None) -> NoiseCheck | None:
    """Compare an estimate's noise uncertainty with the criterion, if one was given."""
    if criterion is None:
        return None
    if not criterion > 0:
        raise AnalysisError(f"the test criterion must be positive, got {criterion}")
    return NoiseCheck(
        noise=noise,
        criterion=criterion,
        below_third=noise < criterion / 3.0,
        below_tenth=noise < criterion / 10.0,
    )


def approximate_quantum(values: FloatArray, *, relative_tolerance: float = 1e-12) -> float:
    """The largest step q of which every distinct value is an integer multiple (plus offset).

    A float greatest common divisor of the gaps between distinct sorted values: used for the
    data LSB (5.4.11) and the time-tag quantisation (5.4.6.2.1b). Returns 0.0 when the values
    show no quantisation above the tolerance.
    """
    distinct = np.unique(values)
    if len(distinct) < 2:
        raise AnalysisError(
            "the quantum cannot be seen in a constant output",
            hint="the test must contain an output that changes by at least one step",
        )
    scale = float(np.max(np.abs(distinct)))
    tolerance = max(relative_tolerance * scale, float(np.finfo(np.float64).eps) * 16 * scale)
    # Values one count apart that differ by float round-off only (a difference of two
    # quantised counters, converted to the file's unit) are one level, not a tiny step.
    gaps = np.diff(distinct)
    distinct = distinct[np.concatenate(([True], gaps > tolerance))]
    if len(distinct) < 2:
        return 0.0
    gaps = np.diff(distinct)
    quantum = float(np.min(gaps))
    if quantum <= tolerance:
        return 0.0
    for gap in np.unique(gaps)[:256]:
        quantum = _float_gcd(quantum, float(gap), tolerance * 4)
        if quantum <= tolerance * 4:
            return 0.0
    # Check: every gap is a near-integer multiple of the quantum.
    multiples = gaps / quantum
    if np.max(np.abs(multiples - np.round(multiples))) > 0.01:
        return 0.0
    return quantum


def quantum_of(
    values: FloatArray, *, what: str, hint: str, relative_tolerance: float = 1e-12
) -> tuple[float, float]:
    """`approximate_quantum` with its uncertainty, or an AnalysisError when none is seen."""
    quantum = approximate_quantum(values, relative_tolerance=relative_tolerance)
    if quantum == 0.0:
        raise AnalysisError(f"{what} show no quantisation step", hint=hint)
    return quantum, 1e-12 * float(np.max(np.abs(values)))


def _float_gcd(a: float, b: float, tolerance: float) -> float:
    a, b = max(a, b), min(a, b)
    while b > tolerance:
        remainder = math.fmod(a, b)
        if b - remainder <= tolerance:
            remainder = 0.0
        a, b = b, remainder
    return a


@dataclass(frozen=True)
class SpreadResult:
    """Repeatability or stability from a set of estimates (5.4.2.3.2d-f, 5.4.4.3j-l, 5.4.5.3c-d).

    `estimate` is the peak to peak with its uncertainty; `spread` also gives the maximum
    deviation from the mean and the 1-sigma, for the performance type the spec names.
    """

    kind: str
    estimate: float
    uncertainty: float
    spread: Spread
    noise: NoiseCheck | None


def spread_result(
    kind: str,
    estimates: Sequence[float] | FloatArray,
    uncertainties: Sequence[float] | FloatArray,
    *,
    criterion: float | None = None,
) -> SpreadResult:
    """Peak to peak of `estimates` as the headline, with the full spread alongside."""
    spread = spread_of(estimates, uncertainties, what=kind)
    return SpreadResult(
        kind=kind,
        estimate=spread.peak_to_peak,
        uncertainty=spread.peak_to_peak_uncertainty,
        spread=spread,
        noise=noise_check(spread.peak_to_peak_uncertainty, criterion),
    )


@dataclass(frozen=True)
class Sensitivity:
    """Slope of an error against an applied quantity, by weighted regression.

    `variation` is the change of the error the slope predicts across the tested range.
    """

    quantity: str
    estimate: float
    uncertainty: float
    intercept: float
    applied: FloatArray
    values: FloatArray
    value_uncertainties: FloatArray
    residuals: FloatArray
    variation: float
    noise: NoiseCheck | None


def regress_sensitivity(
    applied: npt.ArrayLike,
    values: Sequence[float] | FloatArray,
    uncertainties: Sequence[float] | FloatArray,
    *,
    quantity: str,
    must_contain: str,
    criterion: float | None = None,
) -> Sensitivity:
    """Sensitivity to `quantity` from one estimate per applied level; two levels at least."""
    x = as_array(applied, quantity)
    y = as_array(values, "estimates")
    sigmas = as_array(uncertainties, "uncertainties")
    same_length(applied=x, estimates=y, uncertainties=sigmas)
    if len(x) < 2 or float(np.ptp(x)) == 0.0:
        raise AnalysisError(
            f"the {quantity} sensitivity needs estimates at two different {quantity} levels"
            " at least",
            hint=must_contain,
        )
    fit = line_fit(x, y, sigmas, what=f"the {quantity} sensitivity")
    return Sensitivity(
        quantity=quantity,
        estimate=fit.slope,
        uncertainty=fit.slope_uncertainty,
        intercept=fit.intercept,
        applied=x,
        values=y,
        value_uncertainties=sigmas,
        residuals=fit.residuals,
        variation=abs(fit.slope) * float(np.ptp(x)),
        noise=noise_check(fit.slope_uncertainty, criterion),
    )
