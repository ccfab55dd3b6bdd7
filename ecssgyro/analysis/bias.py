"""Bias estimators of clause 5.4.2.3: value over an observation time, repeatability,
stability, maximum over life and sensitivities.

A bias estimate is the mean output rate over T minus the rate applied on the sensing axis,
Earth rate included (5.4.2.3.1); the same formula gives the compensated or the uncompensated
bias depending on which output is passed. Rates in rad/s, times in s, temperatures in K.

Uncertainty of a mean over T: the largest of ADEV(tau) * sqrt(tau / T) for tau up to T/8.
For white rate noise every term equals N / sqrt(T), the exact standard error; for flicker or
random walk the long-tau terms dominate, so the figure stays on the safe side.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np
import numpy.typing as npt

from ecssgyro.analysis.common import (
    NoiseCheck,
    Sensitivity,
    Spread,
    SpreadResult,
    as_array,
    broadcast,
    line_fit,
    noise_check,
    regress_sensitivity,
    same_length,
    spread_of,
    spread_result,
)
from ecssgyro.core.arrays import FloatArray
from ecssgyro.core.errors import AnalysisError

#: Fewest samples a bias estimate accepts (its uncertainty needs ADEV up to T/8).
MIN_SAMPLES = 16


def sample_period(time: FloatArray, what: str = "the record") -> float:
    """The median sampling interval of strictly increasing time stamps."""
    if len(time) < 2:
        raise AnalysisError(f"{what} has fewer than two samples")
    steps = np.diff(time)
    if np.any(steps <= 0):
        raise AnalysisError(
            f"time stamps of {what} do not increase strictly",
            hint="sort the record by time and remove repeated samples",
        )
    return float(np.median(steps))


def _overlapping_adev(
    rate: FloatArray, period: float, clusters: npt.NDArray[np.int64]
) -> FloatArray:
    """Overlapping Allan deviation of a rate series at cluster sizes m (private, small).

    Kept local so the bias estimators stand alone; the full ADEV module replaces it.
    """
    phase = np.concatenate([[0.0], np.cumsum(rate) * period])
    out = np.empty(len(clusters))
    for i, m in enumerate(clusters):
        second = phase[2 * m :] - 2.0 * phase[m:-m] + phase[: -2 * m]
        tau = m * period
        out[i] = math.sqrt(float(np.mean(second**2)) / (2.0 * tau**2))
    return out


def _cluster_sizes(samples: int, largest: int) -> npt.NDArray[np.int64]:
    sizes = np.unique(np.round(np.logspace(0, math.log10(max(largest, 1)), 40)).astype(np.int64))
    return sizes[(sizes >= 1) & (sizes <= largest) & (2 * sizes < samples)]


def mean_uncertainty(rate: FloatArray, period: float) -> float:
    """1-sigma uncertainty of the mean of `rate` over the record (see module docstring)."""
    n = len(rate)
    clusters = _cluster_sizes(n, n // 8)
    if len(clusters) == 0:
        return float(np.std(rate, ddof=1) / math.sqrt(n)) if n > 1 else 0.0
    adev = _overlapping_adev(rate - float(np.mean(rate)), period, clusters)
    return float(np.max(adev * np.sqrt(clusters / n)))


@dataclass(frozen=True)
class BiasEstimate:
    """One bias estimate over an observation time (5.4.2.3.1)."""

    estimate: float
    uncertainty: float
    observation_time: float
    start_time: float
    samples: int
    mean_output: float
    mean_applied_rate: float
    earth_rate: float
    compensated: bool
    noise: NoiseCheck | None


def estimate_bias(
    time: npt.ArrayLike,
    rate: npt.ArrayLike,
    *,
    applied_rate: float | npt.ArrayLike = 0.0,
    earth_rate: float = 0.0,
    compensated: bool = False,
    criterion: float | None = None,
) -> BiasEstimate:
    """Mean output minus applied rate minus Earth rate on the axis (5.4.2.3.1).

    `compensated` only labels which output was given. `criterion` is the bias test criterion;
    the result then says whether the noise part is under a third and a tenth of it.
    """
    t = as_array(time, "time")
    omega = as_array(rate, "rate")
    n = same_length(time=t, rate=omega)
    if n < MIN_SAMPLES:
        raise AnalysisError(
            f"a bias estimate needs at least {MIN_SAMPLES} samples, got {n}",
            hint="the test must contain a longer static run",
        )
    period = sample_period(t)
    applied = broadcast(applied_rate, n, "applied_rate")
    error = omega - applied
    uncertainty = mean_uncertainty(error, period)
    return BiasEstimate(
        estimate=float(np.mean(error)) - earth_rate,
        uncertainty=uncertainty,
        observation_time=n * period,
        start_time=float(t[0]),
        samples=n,
        mean_output=float(np.mean(omega)),
        mean_applied_rate=float(np.mean(applied)),
        earth_rate=earth_rate,
        compensated=compensated,
        noise=noise_check(uncertainty, criterion),
    )


@dataclass(frozen=True)
class WindowedBias:
    """Bias over consecutive windows of length T (5.4.2.2.2, 5.4.2.3.2f)."""

    window: float
    estimates: tuple[BiasEstimate, ...]
    spread: Spread

    @property
    def values(self) -> FloatArray:
        return np.array([e.estimate for e in self.estimates])

    @property
    def start_times(self) -> FloatArray:
        return np.array([e.start_time for e in self.estimates])


def bias_per_window(
    time: npt.ArrayLike,
    rate: npt.ArrayLike,
    window: float,
    *,
    applied_rate: float | npt.ArrayLike = 0.0,
    earth_rate: float = 0.0,
    compensated: bool = False,
    criterion: float | None = None,
) -> WindowedBias:
    """One bias estimate per whole window of `window` seconds (5.4.2.2.2, 5.4.2.3.2f).

    A partial tail is dropped.
    """
    t = as_array(time, "time")
    omega = as_array(rate, "rate")
    n = same_length(time=t, rate=omega)
    period = sample_period(t)
    per_window = round(window / period)
    if per_window < MIN_SAMPLES:
        raise AnalysisError(
            f"window {window:g} s holds {per_window} samples, fewer than {MIN_SAMPLES}",
            hint="choose a longer window or sample faster",
        )
    count = n // per_window
    if count < 1:
        raise AnalysisError(
            f"the record ({n * period:g} s) is shorter than one window ({window:g} s)",
            hint="the test must last at least one observation time T",
        )
    applied = broadcast(applied_rate, n, "applied_rate")
    estimates = tuple(
        estimate_bias(
            t[k * per_window : (k + 1) * per_window],
            omega[k * per_window : (k + 1) * per_window],
            applied_rate=applied[k * per_window : (k + 1) * per_window],
            earth_rate=earth_rate,
            compensated=compensated,
            criterion=criterion,
        )
        for k in range(count)
    )
    spread = spread_of(
        [e.estimate for e in estimates], [e.uncertainty for e in estimates], what="", at_least=1
    )
    return WindowedBias(window=per_window * period, estimates=estimates, spread=spread)


@dataclass(frozen=True)
class AdvisedObservationTime:
    """The T at which the Allan deviation is lowest (5.4.2.1 note): the best bias estimate.

    `reached_minimum` is False when the deviation still falls at the longest tau analysed
    (T/9 of the record): then the record is too short to show the minimum and
    `observation_time` is only a lower bound.
    """

    observation_time: float
    minimum_adev: float
    minimum_adev_uncertainty: float
    reached_minimum: bool
    taus: FloatArray
    adevs: FloatArray


def advised_observation_time(time: npt.ArrayLike, rate: npt.ArrayLike) -> AdvisedObservationTime:
    """The ADEV minimum over taus up to a ninth of the record (5.4.2.1 note)."""
    t = as_array(time, "time")
    omega = as_array(rate, "rate")
    n = same_length(time=t, rate=omega)
    period = sample_period(t)
    clusters = _cluster_sizes(n, n // 9)
    if len(clusters) < 3:
        raise AnalysisError(
            f"{n} samples are too few to locate the Allan deviation minimum",
            hint="the test must contain at least 27 samples, far more for a useful T",
        )
    adevs = _overlapping_adev(omega, period, clusters)
    best = int(np.argmin(adevs))
    taus = clusters * period
    relative = 1.0 / math.sqrt(2.0 * (n * period / taus[best] - 1.0))
    return AdvisedObservationTime(
        observation_time=float(taus[best]),
        minimum_adev=float(adevs[best]),
        minimum_adev_uncertainty=float(adevs[best]) * relative,
        reached_minimum=best < len(clusters) - 1,
        taus=taus.astype(np.float64),
        adevs=adevs,
    )


def _spread_result(
    kind: str, estimates: Sequence[BiasEstimate], criterion: float | None
) -> SpreadResult:
    return spread_result(
        kind,
        [e.estimate for e in estimates],
        [e.uncertainty for e in estimates],
        criterion=criterion,
    )


def switch_on_repeatability(
    estimates: Sequence[BiasEstimate], *, criterion: float | None = None
) -> SpreadResult:
    """Switch-on to switch-on repeatability: one stabilised estimate per switch-on (5.4.2.3.2d)."""
    return _spread_result("bias switch-on repeatability", estimates, criterion)


def bias_stability(
    estimates: Sequence[BiasEstimate], *, criterion: float | None = None
) -> SpreadResult:
    """Stability from estimates taken periodically over the specified period (5.4.2.3.2f)."""
    return _spread_result("bias stability", estimates, criterion)


@dataclass(frozen=True)
class BiasChange:
    """Repeatability before/after an environment: the change of bias (5.4.2.3.2e)."""

    estimate: float
    uncertainty: float
    before: BiasEstimate
    after: BiasEstimate
    noise: NoiseCheck | None


def environment_repeatability(
    before: BiasEstimate, after: BiasEstimate, *, criterion: float | None = None
) -> BiasChange:
    """After minus before, both from stabilised runs around the environmental test (5.4.2.3.2e)."""
    uncertainty = math.hypot(before.uncertainty, after.uncertainty)
    return BiasChange(
        estimate=after.estimate - before.estimate,
        uncertainty=uncertainty,
        before=before,
        after=after,
        noise=noise_check(uncertainty, criterion),
    )


@dataclass(frozen=True)
class BiasMaximum:
    """The largest bias magnitude over the life tests (5.4.2.2.4a)."""

    estimate: float
    uncertainty: float
    index: int
    estimates: FloatArray
    noise: NoiseCheck | None


def maximum_over_life(
    estimates: Sequence[BiasEstimate], *, criterion: float | None = None
) -> BiasMaximum:
    """Largest |bias| of every estimate over life, with that estimate's uncertainty (5.4.2.2.4a)."""
    if len(estimates) == 0:
        raise AnalysisError(
            "the maximum over life needs at least one bias estimate",
            hint="the test must contain bias estimates from the life tests",
        )
    values = np.array([e.estimate for e in estimates])
    worst = int(np.argmax(np.abs(values)))
    return BiasMaximum(
        estimate=float(abs(values[worst])),
        uncertainty=estimates[worst].uncertainty,
        index=worst,
        estimates=values,
        noise=noise_check(estimates[worst].uncertainty, criterion),
    )


def sensitivity(
    applied: npt.ArrayLike,
    estimates: Sequence[BiasEstimate],
    *,
    quantity: str,
    criterion: float | None = None,
    must_contain: str = "",
) -> Sensitivity:
    """Bias sensitivity to `quantity` from one bias estimate per applied level (5.4.2.3.2g)."""
    return regress_sensitivity(
        applied,
        [e.estimate for e in estimates],
        [e.uncertainty for e in estimates],
        quantity=quantity,
        criterion=criterion,
        must_contain=must_contain or f"the test must contain plateaus at several {quantity} levels",
    )


def thermal_sensitivity(
    temperatures: npt.ArrayLike,
    estimates: Sequence[BiasEstimate],
    *,
    criterion: float | None = None,
) -> Sensitivity:
    """Bias against plateau temperature (5.4.2.2.5a, 5.4.2.3.2g), rad/s per K."""
    return sensitivity(
        temperatures,
        estimates,
        quantity="temperature",
        criterion=criterion,
        must_contain="the test must contain stabilised plateaus at two temperatures at least",
    )


def magnetic_sensitivity(
    flux_densities: npt.ArrayLike,
    estimates: Sequence[BiasEstimate],
    *,
    criterion: float | None = None,
) -> Sensitivity:
    """Bias against applied magnetic flux density (5.4.2.2.6a), rad/s per T."""
    return sensitivity(
        flux_densities, estimates, quantity="magnetic flux density", criterion=criterion
    )


def specific_force_sensitivity(
    specific_forces: npt.ArrayLike,
    estimates: Sequence[BiasEstimate],
    *,
    criterion: float | None = None,
) -> Sensitivity:
    """Bias against applied specific force (5.4.2.2.6b), rad/s per m/s^2."""
    return sensitivity(specific_forces, estimates, quantity="specific force", criterion=criterion)


def microvibration_sensitivity(
    vibration_levels: npt.ArrayLike,
    estimates: Sequence[BiasEstimate],
    *,
    criterion: float | None = None,
) -> Sensitivity:
    """Bias against micro-vibration level (5.4.2.2.6c), rad/s per unit of the level given."""
    return sensitivity(
        vibration_levels, estimates, quantity="micro-vibration level", criterion=criterion
    )


@dataclass(frozen=True)
class TemperatureRamp:
    """One temperature ramp run: gyro rate and temperature against time."""

    time: FloatArray
    rate: FloatArray
    temperature: FloatArray
    applied_rate: float = 0.0


def gradient_sensitivity(
    ramps: Sequence[TemperatureRamp],
    *,
    earth_rate: float = 0.0,
    thermal_sensitivity: float = 0.0,
    reference_temperature: float | None = None,
    criterion: float | None = None,
) -> Sensitivity:
    """Bias against temperature slope from positive and negative ramps (5.4.2.3.2h).

    Each ramp gives a mean bias and a fitted slope dT/dt; the part due to the mean
    temperature is removed with `thermal_sensitivity` (from plateaus) before the regression
    against the slope, so the result is in rad/s per K/s.
    """
    biases, slopes, temperatures = [], [], []
    for ramp in ramps:
        t = as_array(ramp.time, "time")
        temperature = as_array(ramp.temperature, "temperature")
        same_length(time=t, temperature=temperature)
        estimate = estimate_bias(
            t, ramp.rate, applied_rate=ramp.applied_rate, earth_rate=earth_rate
        )
        biases.append(estimate)
        slopes.append(line_fit(t, temperature, what="a temperature ramp").slope)
        temperatures.append(float(np.mean(temperature)))
    slope_array = np.array(slopes)
    if not (np.any(slope_array > 0) and np.any(slope_array < 0)):
        raise AnalysisError(
            "the thermal gradient sensitivity needs ramps of both signs",
            hint="the test must contain at least one rising and one falling temperature ramp",
        )
    reference = (
        float(np.mean(temperatures)) if reference_temperature is None else reference_temperature
    )
    corrected = [
        replace(b, estimate=b.estimate - thermal_sensitivity * (temp - reference), noise=None)
        for b, temp in zip(biases, temperatures, strict=True)
    ]
    return sensitivity(slope_array, corrected, quantity="temperature rate", criterion=criterion)


@dataclass(frozen=True)
class TemperatureSegments:
    """A thermal test cut into plateaus and ramps by the temperature slope per window.

    Windows with |dT/dt| under `plateau_slope` are plateau, over `ramp_slope` ramp (by
    sign); windows in between are transitions and belong to neither.
    """

    plateaus: tuple[slice, ...]
    rising: tuple[slice, ...]
    falling: tuple[slice, ...]


def temperature_segments(
    time: npt.ArrayLike,
    temperature: npt.ArrayLike,
    *,
    window: float,
    plateau_slope: float,
    ramp_slope: float,
    settle: float = 0.0,
) -> TemperatureSegments:
    """Find the plateaus and ramps of a thermal test record (5.4.2.3.2g, h).

    `settle` seconds are dropped at the start of each plateau so that the gyro is
    internally stabilised before its bias is taken.
    """
    t = as_array(time, "time")
    temp = as_array(temperature, "temperature")
    n = same_length(time=t, temperature=temp)
    period = sample_period(t)
    per_window = max(2, round(window / period))
    windows = n // per_window
    if windows < 1:
        raise AnalysisError(
            f"the record is shorter than one window of {window:g} s",
            hint="the test must contain temperature plateaus or ramps longer than the window",
        )
    tw = t[: windows * per_window].reshape(windows, per_window)
    kw = temp[: windows * per_window].reshape(windows, per_window)
    dt = tw - tw.mean(axis=1, keepdims=True)
    slopes = (dt * (kw - kw.mean(axis=1, keepdims=True))).sum(axis=1) / (dt**2).sum(axis=1)
    kinds = np.where(
        np.abs(slopes) < plateau_slope,
        0,
        np.where(slopes > ramp_slope, 1, np.where(slopes < -ramp_slope, -1, 2)),
    )
    settle_samples = round(settle / period)
    groups: dict[int, list[slice]] = {0: [], 1: [], -1: []}
    start = 0
    for k in range(1, windows + 1):
        if k == windows or kinds[k] != kinds[start]:
            kind = int(kinds[start])
            if kind in groups:
                first = start * per_window + (settle_samples if kind == 0 else 0)
                last = k * per_window
                if last - first >= MIN_SAMPLES:
                    groups[kind].append(slice(first, last))
            start = k
    return TemperatureSegments(tuple(groups[0]), tuple(groups[1]), tuple(groups[-1]))


def _thermal_arrays(
    time: npt.ArrayLike, rate: npt.ArrayLike, temperature: npt.ArrayLike
) -> tuple[FloatArray, FloatArray, FloatArray]:
    t, omega = as_array(time, "time"), as_array(rate, "rate")
    temp = as_array(temperature, "temperature")
    same_length(time=t, rate=omega, temperature=temp)
    return t, omega, temp


def thermal_sensitivity_from_record(
    time: npt.ArrayLike,
    rate: npt.ArrayLike,
    temperature: npt.ArrayLike,
    *,
    window: float,
    plateau_slope: float,
    settle: float = 0.0,
    applied_rate: float = 0.0,
    earth_rate: float = 0.0,
    criterion: float | None = None,
) -> Sensitivity:
    """Bias thermal sensitivity from the plateaus of one thermal test record (5.4.2.3.2g)."""
    t, omega, temp = _thermal_arrays(time, rate, temperature)
    segments = temperature_segments(
        t, temp, window=window, plateau_slope=plateau_slope, ramp_slope=math.inf, settle=settle
    )
    estimates = [
        estimate_bias(t[s], omega[s], applied_rate=applied_rate, earth_rate=earth_rate)
        for s in segments.plateaus
    ]
    levels = [float(np.mean(temp[s])) for s in segments.plateaus]
    return thermal_sensitivity(levels, estimates, criterion=criterion)


def gradient_sensitivity_from_record(
    time: npt.ArrayLike,
    rate: npt.ArrayLike,
    temperature: npt.ArrayLike,
    *,
    window: float,
    ramp_slope: float,
    thermal_sensitivity: float = 0.0,
    applied_rate: float = 0.0,
    earth_rate: float = 0.0,
    criterion: float | None = None,
) -> Sensitivity:
    """Thermal gradient sensitivity from the ramps of one thermal test record (5.4.2.3.2h)."""
    t, omega, temp = _thermal_arrays(time, rate, temperature)
    segments = temperature_segments(
        t, temp, window=window, plateau_slope=0.0, ramp_slope=ramp_slope
    )
    ramps = [
        TemperatureRamp(t[s], omega[s], temp[s], applied_rate)
        for s in (*segments.rising, *segments.falling)
    ]
    return gradient_sensitivity(
        ramps,
        earth_rate=earth_rate,
        thermal_sensitivity=thermal_sensitivity,
        criterion=criterion,
    )
