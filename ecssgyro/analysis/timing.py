"""Datation, latency, start-up and warm-up estimators (5.4.6, 5.4.7, 5.4.8).

Time tags and the external reference are in seconds; rates in rad/s. The datation error of
a sample is its gyro time tag minus the external reference time of the same measurement.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from ecssgyro.analysis.bias import mean_uncertainty, sample_period
from ecssgyro.analysis.common import (
    as_array,
    broadcast,
    line_fit,
    quantum_of,
    same_length,
)
from ecssgyro.core.arrays import FloatArray
from ecssgyro.core.errors import AnalysisError

PPM = 1e-6


@dataclass(frozen=True)
class TimeTagQuantisation:
    """The smallest step of the time tag (5.4.6.2.1b), seen in the tags themselves."""

    estimate: float
    uncertainty: float
    distinct_tags: int


def time_tag_quantisation(time_tags: npt.ArrayLike) -> TimeTagQuantisation:
    """Largest step of which all tags are multiples; the tags must show some jitter or (5.4.6.2.1b).
    irregular spacing, otherwise only the sampling period is seen."""
    tags = as_array(time_tags, "time_tags")
    quantum, uncertainty = quantum_of(
        tags, what="the time tags", hint="pass the raw time tag in seconds, as the unit counts it"
    )
    return TimeTagQuantisation(quantum, uncertainty, len(np.unique(tags)))


@dataclass(frozen=True)
class TimeTagScaleFactor:
    """Time tag rate against the external reference (5.4.6.2.1c, 5.4.6.3b).

    The tags are fitted as tag = (1 + error) * reference + offset. `datation_errors` are the
    residuals of that fit; the jitter (5.4.6.2.1d, note 2) is the largest change of the
    datation error between two consecutive tags, after removing offset and scale factor.
    """

    error: float
    error_uncertainty: float
    offset: float
    span: float
    datation_errors: FloatArray
    jitter: float

    @property
    def error_ppm(self) -> float:
        return self.error / PPM

    @property
    def estimate(self) -> float:
        return self.error

    @property
    def uncertainty(self) -> float:
        return self.error_uncertainty


def time_tag_scale_factor(
    time_tags: npt.ArrayLike, reference_time: npt.ArrayLike
) -> TimeTagScaleFactor:
    """Time tag scale factor error and jitter over a long record (5.4.6.2.1c-d, 5.4.6.3b)."""
    tags = as_array(time_tags, "time_tags")
    reference = as_array(reference_time, "reference_time")
    n = same_length(time_tags=tags, reference_time=reference)
    if n < 3:
        raise AnalysisError(
            "the time tag scale factor needs at least three tagged samples",
            hint="the test must monitor the time tag over a long period against the reference",
        )
    fit = line_fit(reference, tags, what="the time tag scale factor")
    errors = fit.residuals
    return TimeTagScaleFactor(
        error=fit.slope - 1.0,
        error_uncertainty=fit.slope_uncertainty,
        offset=fit.intercept,
        span=float(np.ptp(reference)),
        datation_errors=errors,
        jitter=float(np.max(np.abs(np.diff(errors)))),
    )


@dataclass(frozen=True)
class Delay:
    """Statistics of delays between paired events (5.4.6.2.2, 5.4.6.2.3)."""

    name: str
    estimate: float
    uncertainty: float
    mean: float
    minimum: float
    maximum: float
    sigma: float
    delays: FloatArray


def delay(start_times: npt.ArrayLike, end_times: npt.ArrayLike, *, name: str) -> Delay:
    """Delays end - start of paired events (5.4.6.2.2, 5.4.6.2.3); the estimate is the worst."""
    start = as_array(start_times, "start_times")
    end = as_array(end_times, "end_times")
    same_length(start_times=start, end_times=end)
    if len(start) == 0:
        raise AnalysisError(f"the {name} needs at least one pair of time stamps")
    delays = end - start
    if np.any(delays < 0):
        first = int(np.flatnonzero(delays < 0)[0])
        raise AnalysisError(
            f"{name}: event {first} ends before it starts ({delays[first]:.6g} s)",
            hint="pair each start time stamp with the end time stamp of the same event",
        )
    sigma = float(np.std(delays, ddof=1)) if len(delays) > 1 else 0.0
    return Delay(
        name=name,
        estimate=float(np.max(delays)),
        uncertainty=sigma / math.sqrt(len(delays)),
        mean=float(np.mean(delays)),
        minimum=float(np.min(delays)),
        maximum=float(np.max(delays)),
        sigma=sigma,
        delays=delays,
    )


def synchronisation_delay(sync_times: npt.ArrayLike, measurement_dates: npt.ArrayLike) -> Delay:
    """From the synchronisation command to the measurement date (5.4.6.2.2)."""
    return delay(sync_times, measurement_dates, name="synchronisation delay")


def measurement_latency(
    measurement_dates: npt.ArrayLike, availability_times: npt.ArrayLike
) -> Delay:
    """From the measurement date to its availability on the data bus (5.4.6.2.3b)."""
    return delay(measurement_dates, availability_times, name="measurement latency")


def request_latency(availability_times: npt.ArrayLike, request_times: npt.ArrayLike) -> Delay:
    """From availability on the data bus to the reception of the TM request (5.4.6.2.3a)."""
    return delay(availability_times, request_times, name="TM request latency")


@dataclass(frozen=True)
class StartUp:
    """Start-up: switch-on to first valid output, and the rate error then (5.4.7).

    `rate_error` is the first valid output minus the applied rate (Earth rate included);
    `relative_error` divides it by the applied rate when that is not zero. Its uncertainty is
    the sample noise of the valid outputs that follow.
    """

    duration: float
    duration_uncertainty: float
    rate_error: float
    rate_error_uncertainty: float
    relative_error: float | None
    first_valid_index: int
    applied_rate: float

    @property
    def estimate(self) -> float:
        return self.duration

    @property
    def uncertainty(self) -> float:
        return self.duration_uncertainty


def start_up(
    time: npt.ArrayLike,
    rate: npt.ArrayLike,
    valid: npt.ArrayLike,
    *,
    switch_on_time: float,
    applied_rate: float = 0.0,
    earth_rate: float = 0.0,
    noise_samples: int = 100,
) -> StartUp:
    """Start-up duration and rate error at its end from a switch-on record (5.4.7.2)."""
    t = as_array(time, "time")
    omega = as_array(rate, "rate")
    flags = as_array(valid, "valid")
    same_length(time=t, rate=omega, valid=flags)
    period = sample_period(t)
    valid_after = np.flatnonzero((flags != 0) & (t >= switch_on_time))
    if len(valid_after) == 0:
        raise AnalysisError(
            "no valid output after switch-on",
            hint="the record must run from switch-on until the output is flagged valid",
        )
    first = int(valid_after[0])
    applied = applied_rate + earth_rate
    error = float(omega[first]) - applied
    following = omega[valid_after[:noise_samples]]
    sigma = float(np.std(following, ddof=1)) if len(following) > 2 else 0.0
    return StartUp(
        duration=float(t[first]) - switch_on_time,
        duration_uncertainty=period,
        rate_error=error,
        rate_error_uncertainty=sigma,
        relative_error=error / applied if applied != 0 else None,
        first_valid_index=first,
        applied_rate=applied,
    )


@dataclass(frozen=True)
class WarmUp:
    """Warm-up: from the first (valid) sample of the record until the bias settles (5.4.8).

    The stabilised bias is the mean error of the last `final_fraction` of the record. Window
    means of T resolve the end of the warm-up to one window: it lies in the last window
    whose mean is off the stabilised bias by more than `tolerance` (the first window when
    none is: a warm-up too short for the window, at most T, never a measured zero).
    `duration` is the middle of that window and `duration_uncertainty` half a window, the
    resolution limit (a finer window, not a longer record, narrows it). `integrated_drift`
    is the integral of the rate error from the start to `duration` (angle), `excess_drift`
    the same minus the stabilised bias times the duration; `drift_uncertainty` combines
    the white noise of that integral with its largest change over the window of the end
    (`drift_resolution`). `settled_in_first_window` flags the unresolved case, where
    duration and drift are read as upper bounds. With a `noise_limit` (an ARW), a window
    whose white noise is above it also keeps the warm-up going; `decided_by` says which
    performance was reached last.
    """

    duration: float
    duration_uncertainty: float
    integrated_drift: float
    excess_drift: float
    drift_uncertainty: float
    stabilised_bias: float
    tolerance: float
    window: float
    drift_resolution: float = 0.0
    settled_in_first_window: bool = False
    decided_by: str = "bias"

    @property
    def estimate(self) -> float:
        return self.duration

    @property
    def uncertainty(self) -> float:
        return self.duration_uncertainty


def warm_up(
    time: npt.ArrayLike,
    rate: npt.ArrayLike,
    *,
    tolerance: float,
    window: float,
    applied_rate: float | npt.ArrayLike = 0.0,
    earth_rate: float = 0.0,
    valid: npt.ArrayLike | None = None,
    final_fraction: float = 0.2,
    noise_limit: float = 0.0,
) -> WarmUp:
    """Warm-up duration and integrated drift from a record that reaches stabilisation (5.4.8.2a).

    `noise_limit` > 0 (rad/sqrt(s)): full performance also needs each window's angle random
    walk, read from the Allan deviation at 1 s of its 1 s means, under that limit by more
    than two of its own standard errors (so that noise alone does not prolong the warm-up).
    """
    t = as_array(time, "time")
    omega = as_array(rate, "rate")
    n = same_length(time=t, rate=omega)
    if valid is not None:
        keep = broadcast(valid, n, "valid") != 0
        t, omega = t[keep], omega[keep]
        applied_all = broadcast(applied_rate, n, "applied_rate")[keep]
    else:
        applied_all = broadcast(applied_rate, n, "applied_rate")
    period = sample_period(t, "the warm-up record")
    error = omega - applied_all - earth_rate
    per_window = max(1, round(window / period))
    windows = len(error) // per_window
    final = max(1, int(windows * final_fraction))
    if windows < final + 2:
        raise AnalysisError(
            f"the warm-up record holds {windows} window{'' if windows == 1 else 's'} of "
            f"{window:g} s, fewer than the {final + 2} needed to see the bias settle",
            hint="the test must run long enough after warm-up to show a stabilised bias",
        )
    means = error[: windows * per_window].reshape(windows, per_window).mean(axis=1)
    stabilised = float(np.mean(means[-final:]))
    outside = np.flatnonzero(np.abs(means - stabilised) > tolerance)
    settled_window = 0 if len(outside) == 0 else int(outside[-1]) + 1
    decided_by = "bias"
    if noise_limit > 0:
        noisy = np.flatnonzero(
            _window_arw(error[: windows * per_window].reshape(windows, per_window), period)
            > noise_limit
        )
        if len(noisy) and int(noisy[-1]) + 1 > settled_window:
            settled_window, decided_by = int(noisy[-1]) + 1, "noise"
    if settled_window >= windows - final:
        raise AnalysisError(
            "the bias does not settle within the tolerance before the end of the record",
            hint="the test must last beyond the warm-up, or the tolerance is too tight",
        )
    # the end lies in samples [first, last] of one window: its middle, half a window either way
    last = max(settled_window, 1) * per_window
    first = last - per_window
    middle = first + per_window // 2
    duration = middle * period
    angle = np.concatenate([[0.0], np.cumsum(error[:last]) * period])
    drift = float(angle[middle])
    excess = angle - stabilised * period * np.arange(last + 1)
    drift_resolution = max(
        float(np.max(np.abs(angle[first : last + 1] - drift))),
        float(np.max(np.abs(excess[first : last + 1] - excess[middle]))),
    )
    stable_part = error[-final * per_window :]
    # White-noise integral over the warm-up: N sqrt(D), N from the stabilised part.
    arw = mean_uncertainty(stable_part, period) * math.sqrt(len(stable_part) * period)
    sigma = arw * math.sqrt(duration)
    return WarmUp(
        duration=duration,
        duration_uncertainty=per_window * period / 2,
        integrated_drift=drift,
        excess_drift=float(excess[middle]),
        drift_uncertainty=math.hypot(sigma, drift_resolution),
        stabilised_bias=stabilised,
        tolerance=tolerance,
        window=per_window * period,
        drift_resolution=drift_resolution,
        settled_in_first_window=settled_window == 0,
        decided_by=decided_by,
    )


def _window_arw(windows: npt.NDArray[np.float64], period: float) -> npt.NDArray[np.float64]:
    """Per window (row): ADEV at 1 s of its 1 s means times sqrt(1 s), the ARW for white rate
    noise, lowered by two of its relative standard errors 1/sqrt(2 (K - 1)) for K means; a
    window shorter than three seconds gives 0 (not judged)."""
    per_second = max(1, round(1.0 / period))
    seconds = windows.shape[1] // per_second
    if seconds < 3:
        return np.zeros(windows.shape[0])
    means = windows[:, : seconds * per_second].reshape(len(windows), seconds, per_second)
    means = means.mean(axis=2)
    adev = np.sqrt(0.5 * np.mean(np.diff(means, axis=1) ** 2, axis=1))
    tau = per_second * period
    return np.asarray(adev * math.sqrt(tau) * (1 - 2 / math.sqrt(2 * (seconds - 1))))
