"""Output health estimators: data quantisation (5.4.11), frozen outputs (3.2.15) and the
statistics of the validity flag and health status (4.8.2b, 5.4.12).

Values are SI floats (rad/s for a rate, rad for an increment); flags are 0/1; the health
status is an integer bit field where 0 means healthy.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
from scipy.stats import beta

from ecssgyro.analysis.common import as_array, quantum_of, same_length
from ecssgyro.core.arrays import FloatArray
from ecssgyro.core.errors import AnalysisError

IntArray = npt.NDArray[np.int64]


@dataclass(frozen=True)
class DataQuantisation:
    """The output LSB seen in the data (5.4.11.2): the step every output is a multiple of."""

    estimate: float
    uncertainty: float
    distinct_values: int
    samples: int


#: Round-off an increment output carries relative to its largest value. Increments are the
#: differences of an angle counter, so they carry the counter's round-off: after a day at
#: Earth rate the counter holds about 5 rad, and 0.01 arcsec steps of 0.2 arcsec increments
#: then sit 1e-11 off their grid. A real LSB is far above this (24 bits of a full-scale
#: increment is 6e-8 of it).
COUNTER_ROUND_OFF = 1e-9


def data_quantisation(output: npt.ArrayLike) -> DataQuantisation:
    """Estimate the LSB from the distinct output values; needs changes of a few LSB (5.4.11.2)."""
    values = as_array(output, "output")
    quantum, uncertainty = quantum_of(
        values,
        what="the output values",
        hint="pass the raw output as the unit sends it, not a filtered or rescaled one",
        relative_tolerance=COUNTER_ROUND_OFF,
    )
    return DataQuantisation(quantum, uncertainty, len(np.unique(values)), len(values))


@dataclass(frozen=True)
class FrozenEpisode:
    """Consecutive identical outputs while the input varied (3.2.15)."""

    start_index: int
    length: int
    start_time: float
    duration: float
    input_variation: float


@dataclass(frozen=True)
class FrozenOutputs:
    """Every frozen episode of a record; `estimate` is their count."""

    episodes: tuple[FrozenEpisode, ...]
    min_repeats: int
    frozen_fraction: float

    @property
    def estimate(self) -> int:
        return len(self.episodes)

    @property
    def longest(self) -> float:
        return max((e.duration for e in self.episodes), default=0.0)


def _runs_of_equal(values: FloatArray) -> tuple[IntArray, IntArray]:
    """Start index and length of every run of identical consecutive values."""
    change = np.flatnonzero(np.diff(values) != 0) + 1
    starts = np.concatenate([[0], change]).astype(np.int64)
    lengths = np.diff(np.concatenate([starts, [len(values)]])).astype(np.int64)
    return starts, lengths


def frozen_outputs(
    time: npt.ArrayLike,
    output: npt.ArrayLike,
    *,
    min_repeats: int,
    applied_rate: npt.ArrayLike | None = None,
    min_input_variation: float = 0.0,
) -> FrozenOutputs:
    """Find runs of at least `min_repeats` identical outputs (3.2.15).

    With `applied_rate`, a run counts only if the applied rate moved by more than
    `min_input_variation` during it; without it, any such run counts (choose `min_repeats`
    above what quantisation alone produces on a quiet input).
    """
    t = as_array(time, "time")
    values = as_array(output, "output")
    n = same_length(time=t, output=values)
    if min_repeats < 2:
        raise AnalysisError("min_repeats must be at least 2")
    applied = None if applied_rate is None else as_array(applied_rate, "applied_rate")
    if applied is not None:
        same_length(time=t, applied_rate=applied)
    starts, lengths = _runs_of_equal(values)
    episodes = []
    for start, length in zip(starts, lengths, strict=True):
        if length < min_repeats:
            continue
        stop = start + length
        variation = 0.0 if applied is None else float(np.ptp(applied[start:stop]))
        if applied is not None and variation <= min_input_variation:
            continue
        episodes.append(
            FrozenEpisode(
                start_index=int(start),
                length=int(length),
                start_time=float(t[start]),
                duration=float(t[stop - 1] - t[start]),
                input_variation=variation,
            )
        )
    frozen = sum(e.length for e in episodes)
    return FrozenOutputs(tuple(episodes), min_repeats, frozen / n if n else 0.0)


@dataclass(frozen=True)
class HealthStatistics:
    """Validity and health monitoring over a record (4.8.2b, 5.4.12).

    A sample is flagged when it is invalid or its health status is not zero. Without
    injected failures, every flagged sample is a false alarm. With `injected` (True where a
    failure was injected), a failure episode is detected when a flag rises inside it or
    within `detection_window` samples after its start; flags outside episodes are false
    alarms. `false_alarm_upper_95` is a 95 % upper bound of the false-alarm probability
    per sample (Clopper-Pearson; about 3/n when none was seen).
    """

    samples: int
    invalid_samples: int
    unhealthy_samples: int
    false_alarm_samples: int
    false_alarm_episodes: int
    false_alarm_rate: float
    false_alarm_upper_95: float
    injected_failures: int
    detected_failures: int
    coverage: float | None
    coverage_lower_95: float | None
    detection_latencies: FloatArray
    bit_counts: dict[int, int]

    @property
    def estimate(self) -> float:
        return self.false_alarm_rate

    @property
    def uncertainty(self) -> float:
        return self.false_alarm_upper_95 - self.false_alarm_rate


def _episodes(mask: npt.NDArray[np.bool_]) -> list[tuple[int, int]]:
    """(start, stop) of every run of True."""
    padded = np.concatenate([[False], mask, [False]])
    edges = np.flatnonzero(np.diff(padded.astype(np.int8)))
    return [(int(a), int(b)) for a, b in zip(edges[::2], edges[1::2], strict=True)]


def binomial_upper(successes: int, trials: int, confidence: float = 0.95) -> float:
    """One-sided Clopper-Pearson upper bound of a proportion."""
    if successes >= trials:
        return 1.0
    return float(beta.ppf(confidence, successes + 1, trials - successes))


def binomial_lower(successes: int, trials: int, confidence: float = 0.95) -> float:
    """One-sided Clopper-Pearson lower bound of a proportion."""
    if successes == 0:
        return 0.0
    return float(beta.ppf(1 - confidence, successes, trials - successes + 1))


def health_statistics(
    time: npt.ArrayLike,
    valid: npt.ArrayLike,
    health: npt.ArrayLike | None = None,
    *,
    injected: npt.ArrayLike | None = None,
    detection_window: int = 0,
) -> HealthStatistics:
    """False alarms and detections of injected failures over a record (4.8.2b, 5.4.12)."""
    t = as_array(time, "time")
    valid_flags = as_array(valid, "valid") != 0
    n = same_length(time=t, valid=valid_flags.astype(np.float64))
    if n == 0:
        raise AnalysisError("the record is empty")
    status = np.zeros(n, dtype=np.int64) if health is None else np.asarray(health, dtype=np.int64)
    if len(status) != n:
        raise AnalysisError(f"health has {len(status)} values for {n} samples")
    flagged = (~valid_flags) | (status != 0)
    failure = np.zeros(n, dtype=bool) if injected is None else np.asarray(injected, dtype=bool)
    if len(failure) != n:
        raise AnalysisError(f"injected has {len(failure)} values for {n} samples")
    failure_episodes = _episodes(failure)
    detected, latencies = 0, []
    covered = failure.copy()
    for start, stop in failure_episodes:
        end = min(n, max(stop, start + detection_window + 1))
        covered[start:end] = True
        hits = np.flatnonzero(flagged[start:end])
        if len(hits):
            detected += 1
            latencies.append(float(t[start + int(hits[0])] - t[start]))
    false_alarm = flagged & ~covered
    bits: dict[int, int] = {}
    for bit in range(63):
        count = int(np.count_nonzero(status & (1 << bit)))
        if count:
            bits[bit] = count
    injected_count = len(failure_episodes)
    false_count = int(np.count_nonzero(false_alarm))
    clean = int(np.count_nonzero(~covered))
    return HealthStatistics(
        samples=n,
        invalid_samples=int(np.count_nonzero(~valid_flags)),
        unhealthy_samples=int(np.count_nonzero(status != 0)),
        false_alarm_samples=false_count,
        false_alarm_episodes=len(_episodes(false_alarm)),
        false_alarm_rate=false_count / clean if clean else math.nan,
        false_alarm_upper_95=binomial_upper(false_count, clean) if clean else math.nan,
        injected_failures=injected_count,
        detected_failures=detected,
        coverage=detected / injected_count if injected_count else None,
        coverage_lower_95=binomial_lower(detected, injected_count) if injected_count else None,
        detection_latencies=np.array(latencies, dtype=np.float64),
        bit_counts=bits,
    )
