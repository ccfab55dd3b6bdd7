"""Scale factor estimators of clause 5.4.4.3, from motion-table runs at constant rates.

Convention of the standard's error equation (5.4.1): SF * measurement = rate + bias, so the
scale factor is applied rate over measured output (5.4.4.3f) and SF = SF0 (1 + error). A
gyro whose output is already in rad/s has SF0 = 1, and an output that reads 100 ppm low has
a scale factor error of about +100 ppm. A positive rotation about the sensing axis must give
a positive scale factor (4.6.1c).

Each run is timed by the external time reference of the test facility, never by the gyro
time tag (5.4.4.3d-e), and is cut to whole table revolutions so that the Earth rate and the
misalignment seen through the perpendicular axes average out (5.4.4.3 note 2).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from itertools import pairwise

import numpy as np
import numpy.typing as npt

from ecssgyro.analysis.bias import mean_uncertainty
from ecssgyro.analysis.common import (
    NoiseCheck,
    Sensitivity,
    Spread,
    SpreadResult,
    as_array,
    least_squares,
    line_fit,
    noise_check,
    regress_sensitivity,
    same_length,
    spread_of,
    spread_result,
)
from ecssgyro.core.arrays import FloatArray
from ecssgyro.core.errors import AnalysisError

PPM = 1e-6


@dataclass(frozen=True)
class RateRun:
    """One motion-table run at a constant rate.

    `output` holds the gyro rate samples in measurement units per second (rad/s for a gyro
    that outputs rad/s); sample i covers the reference-time interval ending at
    `reference_time[i]`. `table_rate` is the table rate about the sensing axis (rad/s) and
    `earth_rate` the Earth rate on the sensing axis averaged over the run.
    """

    reference_time: FloatArray
    output: FloatArray
    table_rate: float
    earth_rate: float = 0.0
    temperature: float | None = None


def rate_from_increments(reference_time: npt.ArrayLike, increments: npt.ArrayLike) -> FloatArray:
    """Rate samples from angular increments, each divided by its reference-time interval (5.4.4.3d).

    The first increment has no interval and is dropped: the result has one sample less and
    belongs to `reference_time[1:]`.
    """
    t = as_array(reference_time, "reference_time")
    increment = as_array(increments, "increments")
    same_length(reference_time=t, increments=increment)
    intervals = np.diff(t)
    if np.any(intervals <= 0):
        raise AnalysisError("the reference time does not increase strictly")
    return increment[1:] / intervals


def constant_rate_segments(
    applied_rate: npt.ArrayLike, *, min_samples: int = 16, settle: int = 0
) -> list[slice]:
    """Slices of a staircase record where the applied rate holds one value (5.4.4.3h).

    Consecutive samples belong together when their applied rates agree to 1e-9 of the
    largest rate; `settle` samples are dropped at the start of each step (table
    acceleration), and steps left with fewer than `min_samples` are skipped.
    """
    rates = as_array(applied_rate, "applied_rate")
    if len(rates) == 0:
        return []
    tolerance = 1e-9 * float(np.max(np.abs(rates))) + 1e-15
    breaks = np.flatnonzero(np.abs(np.diff(rates)) > tolerance) + 1
    edges = np.concatenate([[0], breaks, [len(rates)]])
    return [
        slice(int(a) + settle, int(b))
        for a, b in pairwise(edges)
        if int(b) - int(a) - settle >= min_samples
    ]


@dataclass(frozen=True)
class RunMean:
    """Mean output of one run over its whole revolutions."""

    applied_rate: float
    measured_rate: float
    uncertainty: float
    duration: float
    revolutions: float
    samples: int
    temperature: float | None


#: Samples a run of whole revolutions may lack and still count as whole (table transitions).
_SHORT_SAMPLES = 2


def _samples_short(revolutions: float, rate: float, intervals: FloatArray) -> str:
    """', N samples short of a whole turn' for a run that stops short of one."""
    missing = (1.0 - revolutions) * 2 * math.pi / rate / float(np.median(intervals))
    return f", {max(1, round(missing))} samples short of a whole turn" if missing > 0 else ""


def run_mean(run: RateRun, *, whole_revolutions: bool = True) -> RunMean:
    """Time-weighted mean output over whole table revolutions (5.4.4.3d, note 2)."""
    t = as_array(run.reference_time, "reference_time")
    output = as_array(run.output, "output")
    same_length(reference_time=t, output=output)
    if len(t) < 3:
        raise AnalysisError("a scale factor run needs at least three samples")
    intervals = np.diff(t)
    if np.any(intervals <= 0):
        raise AnalysisError(
            "the reference time of a run does not increase strictly",
            hint="time the runs with the external reference, never the gyro time tag",
        )
    elapsed = t - t[0]
    rate = abs(run.table_rate)
    revolutions = rate * float(elapsed[-1]) / (2 * math.pi)
    if whole_revolutions:
        # A step of exactly n turns loses a sample or two to the table's start and stop (and
        # the first sample's interval is not timed): that shortfall still counts as n turns.
        shortfall = _SHORT_SAMPLES * float(np.median(intervals)) * rate / (2 * math.pi)
        if rate == 0.0 or revolutions + shortfall < 1.0 - 1e-9:
            missing = "" if rate == 0.0 else _samples_short(revolutions, rate, intervals)
            raise AnalysisError(
                f"the run at {math.degrees(run.table_rate):.6g} deg/s covers "
                f"{revolutions:.4g} revolutions{missing}",
                hint="the test must contain at least one whole table revolution per rate,"
                " or pass whole_revolutions=False for low-rate runs",
            )
        whole = math.floor(revolutions + shortfall + 1e-9)
        keep = elapsed <= whole * 2 * math.pi / rate + 0.5 * float(np.median(intervals))
        t, output, elapsed = t[keep], output[keep], elapsed[keep]
        intervals = np.diff(t)
        revolutions = float(whole)
    weighted = output[1:]
    mean = float(np.sum(weighted * intervals) / np.sum(intervals))
    noise = weighted
    if whole_revolutions:
        # The once- and twice-per-revolution terms (Earth rate and misalignment seen through
        # the turning axes) cancel over whole revolutions: they are not noise of the mean.
        angle = rate * elapsed[1:]
        design = np.column_stack(
            [
                np.ones(len(angle)),
                np.cos(angle),
                np.sin(angle),
                np.cos(2 * angle),
                np.sin(2 * angle),
            ]
        )
        noise = least_squares(design, weighted).residuals
    return RunMean(
        applied_rate=run.table_rate + run.earth_rate,
        measured_rate=mean,
        uncertainty=mean_uncertainty(noise, float(np.median(intervals))),
        duration=float(elapsed[-1]),
        revolutions=revolutions,
        samples=len(weighted),
        temperature=run.temperature,
    )


@dataclass(frozen=True)
class ScaleFactorFit:
    """Least-squares scale factor and bias over a set of rates (5.4.4.3).

    `residual_rates` are the rate errors left by the straight line at each run (rad/s) and
    `nonlinearity` the same divided by the applied rate magnitude (ratio).
    """

    scale_factor: float
    scale_factor_uncertainty: float
    reference_scale_factor: float
    error: float
    error_uncertainty: float
    bias: float
    bias_uncertainty: float
    runs: tuple[RunMean, ...]
    residual_rates: FloatArray
    nonlinearity: FloatArray
    noise: NoiseCheck | None

    @property
    def error_ppm(self) -> float:
        return self.error / PPM

    @property
    def output_gain_error(self) -> float:
        """The same error in the output-over-input sense, SF0 / SF - 1 (about -error).

        For models written as measured = (1 + e) * rate instead of the 5.4.1 equation.
        """
        return self.reference_scale_factor / self.scale_factor - 1.0

    @property
    def positive(self) -> bool:
        """4.6.1c: a positive rotation gives a positive scale factor."""
        return self.scale_factor > 0

    @property
    def applied_rates(self) -> FloatArray:
        return np.array([r.applied_rate for r in self.runs])

    @property
    def measured_rates(self) -> FloatArray:
        return np.array([r.measured_rate for r in self.runs])


def fit_scale_factor(
    runs: Sequence[RateRun] | Sequence[RunMean],
    *,
    reference_scale_factor: float = 1.0,
    whole_revolutions: bool = True,
    criterion: float | None = None,
) -> ScaleFactorFit:
    """Scale factor with bias from runs at positive and negative rates (5.4.4.3b, f).

    The output is fitted as measured = (applied + bias) / SF, weighted by each run's noise.
    `criterion` is the scale factor error test criterion (ratio) for the noise check.
    """
    means = tuple(
        r if isinstance(r, RunMean) else run_mean(r, whole_revolutions=whole_revolutions)
        for r in runs
    )
    applied = np.array([m.applied_rate for m in means])
    measured = np.array([m.measured_rate for m in means])
    sigma = np.array([m.uncertainty for m in means])
    if not (np.any(applied > 0) and np.any(applied < 0)):
        raise AnalysisError(
            "the scale factor needs runs at positive and at negative rates (5.4.4.3b)",
            hint="the test must contain at least one run in each direction of rotation",
        )
    if reference_scale_factor == 0:
        raise AnalysisError("the reference scale factor SF0 must not be zero")
    # measured = gain * applied + offset, gain = 1/SF, offset = bias/SF.
    line = line_fit(applied, measured, sigma, what="the scale factor")
    gain, offset = line.slope, line.intercept
    if gain == 0:
        raise AnalysisError("the output does not respond to the applied rate")
    residuals = line.residuals
    scale_factor = 1.0 / gain
    bias = offset / gain
    var_gain, var_offset = line.slope_uncertainty**2, line.intercept_uncertainty**2
    cov = line.covariance
    sf_uncertainty = math.sqrt(var_gain) / gain**2
    bias_var = var_offset / gain**2 + offset**2 * var_gain / gain**4 - 2 * offset * cov / gain**3
    error_uncertainty = sf_uncertainty / abs(reference_scale_factor)
    residual_rates = scale_factor * residuals
    return ScaleFactorFit(
        scale_factor=float(scale_factor),
        scale_factor_uncertainty=float(sf_uncertainty),
        reference_scale_factor=reference_scale_factor,
        error=float(scale_factor / reference_scale_factor - 1.0),
        error_uncertainty=float(error_uncertainty),
        bias=float(bias),
        bias_uncertainty=math.sqrt(max(float(bias_var), 0.0)),
        runs=means,
        residual_rates=residual_rates,
        nonlinearity=residual_rates / np.abs(applied),
        noise=noise_check(float(error_uncertainty), criterion),
    )


@dataclass(frozen=True)
class NonLinearity:
    """Scale factor non-linearity over a range of rates (5.4.4.2.2b, c).

    `spread.max_abs` is the maximum, `spread.sigma` the 1-sigma and `spread.peak_to_peak` the
    peak to peak of the per-rate non-linearity (ratio of the applied rate).
    """

    low: float
    high: float
    rates: FloatArray
    values: FloatArray
    spread: Spread

    @property
    def estimate(self) -> float:
        return self.spread.max_abs

    @property
    def uncertainty(self) -> float:
        return float(np.max(self.spread.uncertainties))


def nonlinearity_over(fit: ScaleFactorFit, low: float, high: float) -> NonLinearity:
    """Non-linearity of the runs whose |applied rate| lies in [low, high] (rad/s) (5.4.4.2.2b)."""
    rates = fit.applied_rates
    inside = (np.abs(rates) >= low) & (np.abs(rates) <= high)
    if not np.any(inside):
        raise AnalysisError(
            f"no run has a rate magnitude between {math.degrees(low):.4g} and "
            f"{math.degrees(high):.4g} deg/s",
            hint="the test must contain runs across the whole input range (5.4.4.3h)",
        )
    sigma = np.array([r.uncertainty for r in fit.runs]) * abs(fit.scale_factor) / np.abs(rates)
    spread = spread_of(fit.nonlinearity[inside], sigma[inside], what="non-linearity", at_least=1)
    return NonLinearity(
        low=low, high=high, rates=rates[inside], values=fit.nonlinearity[inside], spread=spread
    )


def low_rate_nonlinearity(fit: ScaleFactorFit, deadband_limit: float, high: float) -> NonLinearity:
    """Non-linearity at low rates just outside the deadband (5.4.4.2.2c)."""
    return nonlinearity_over(fit, math.nextafter(deadband_limit, math.inf), high)


@dataclass(frozen=True)
class Asymmetry:
    """Scale factor of positive rates minus that of negative rates, over their mean.

    Both come from one least-squares fit with a slope per sign and a common bias, so the
    asymmetry is not folded into the bias.
    """

    estimate: float
    uncertainty: float
    positive_scale_factor: float
    negative_scale_factor: float
    bias: float


def asymmetry(fit: ScaleFactorFit) -> Asymmetry:
    """Asymmetry of the runs of a scale factor fit; three runs at least, both signs (5.4.4.3)."""
    applied, measured = fit.applied_rates, fit.measured_rates
    if len(applied) < 3:
        raise AnalysisError(
            "the scale factor asymmetry needs three runs at least",
            hint="the test must contain two rates of one sign and one of the other at least",
        )
    sigma = np.array([r.uncertainty for r in fit.runs])
    design = np.column_stack(
        [applied * (applied > 0), applied * (applied < 0), np.ones(len(applied))]
    )
    solution = least_squares(design, measured, sigma)
    gain_plus, gain_minus, offset = solution.parameters
    covariance = solution.covariance
    sf_plus, sf_minus = 1.0 / gain_plus, 1.0 / gain_minus
    mean = 0.5 * (sf_plus + sf_minus)
    # asym = 2 (sf+ - sf-) / (sf+ + sf-) and d sf/d gain = -sf^2, chained.
    total = (sf_plus + sf_minus) ** 2
    d_plus = -4.0 * sf_minus * sf_plus**2 / total
    d_minus = 4.0 * sf_plus * sf_minus**2 / total
    jacobian = np.array([d_plus, d_minus])
    variance = float(jacobian @ covariance[:2, :2] @ jacobian)
    return Asymmetry(
        estimate=float((sf_plus - sf_minus) / mean),
        uncertainty=math.sqrt(max(variance, 0.0)),
        positive_scale_factor=float(sf_plus),
        negative_scale_factor=float(sf_minus),
        bias=float(offset / (0.5 * (gain_plus + gain_minus))),
    )


@dataclass(frozen=True)
class Deadband:
    """Input range where the output moves less than `threshold` of the input (3.2.13).

    `response_ratios[j]` is the output change over the input change between the sorted rates
    j and j+1 (1 for a perfect gyro). `low`/`high` bound the intervals found below the
    threshold; when none is, `width` is 0 and `resolved_step` says how finely it was probed.
    """

    low: float
    high: float
    width: float
    threshold: float
    rates: FloatArray
    response_ratios: FloatArray
    resolved_step: float


def deadband(
    runs: Sequence[RunMean], *, scale_factor: float = 1.0, threshold: float = 0.5
) -> Deadband:
    """Deadband from a staircase of small rates through zero (5.4.4.2.2a, 5.4.4.3i)."""
    if len(runs) < 3:
        raise AnalysisError(
            "the deadband needs at least three rates",
            hint="the test must contain a fine staircase of rates on both sides of zero",
        )
    order = np.argsort([r.applied_rate for r in runs])
    rates = np.array([runs[i].applied_rate for i in order])
    outputs = np.array([runs[i].measured_rate for i in order]) * scale_factor
    steps = np.diff(rates)
    if np.any(steps == 0) or not (rates[0] < 0 < rates[-1] or 0 in (rates[0], rates[-1])):
        raise AnalysisError(
            "the deadband rates must be distinct and reach zero or cross it",
            hint="the test must contain rates on both sides of zero",
        )
    ratios = np.diff(outputs) / steps
    below = np.flatnonzero(ratios < threshold)
    if len(below) == 0:
        return Deadband(0.0, 0.0, 0.0, threshold, rates, ratios, float(np.min(steps)))
    low, high = float(rates[below[0]]), float(rates[below[-1] + 1])
    return Deadband(low, high, high - low, threshold, rates, ratios, float(np.min(steps)))


def _errors(fits: Sequence[ScaleFactorFit]) -> tuple[list[float], list[float]]:
    return [f.error for f in fits], [f.error_uncertainty for f in fits]


def repeatability(
    fits: Sequence[ScaleFactorFit], *, kind: str = "switch-on", criterion: float | None = None
) -> SpreadResult:
    """Scale factor error repeatability from one fit per switch-on or environment (5.4.4.3j, k)."""
    values, sigmas = _errors(fits)
    return spread_result(f"scale factor {kind} repeatability", values, sigmas, criterion=criterion)


def stability(fits: Sequence[ScaleFactorFit], *, criterion: float | None = None) -> SpreadResult:
    """Scale factor error stability from periodic fits over the period (5.4.4.3l)."""
    values, sigmas = _errors(fits)
    return spread_result("scale factor stability", values, sigmas, criterion=criterion)


def thermal_sensitivity(
    temperatures: npt.ArrayLike,
    fits: Sequence[ScaleFactorFit],
    *,
    criterion: float | None = None,
) -> Sensitivity:
    """Scale factor error against temperature (5.4.4.2.5), ratio per K."""
    values, sigmas = _errors(fits)
    return regress_sensitivity(
        temperatures,
        values,
        sigmas,
        quantity="temperature",
        criterion=criterion,
        must_contain="the test must contain scale factor runs at two temperatures at least",
    )
