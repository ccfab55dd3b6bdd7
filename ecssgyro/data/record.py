"""One gyro test record: a uniformly sampled time series of one channel, in SI units.

A gyro delivers its output as a rate, as an angular increment per sample, or as a
cumulated angular increment (a counter that wraps around, 4.5.1c). `Record` keeps the
output the way the gyro gave it, with the counter already unwrapped, and hands the
analysis the rate series whatever the kind (`Record.rate`) or the angle series
(`Record.angle`). Everything inside is SI: s, rad, rad/s, K.

The readers in `ecssgyro.data.readers` build records from files and check the time
column; a `Record` built by hand is checked the same way by `Record.__post_init__`
(lengths and kinds), not for gaps: use `check_time_axis` for that.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from enum import StrEnum
from typing import Any

import numpy as np
import numpy.typing as npt

from ecssgyro.core.arrays import FloatArray
from ecssgyro.core.errors import RecordError

IntArray = npt.NDArray[np.int64]
BoolArray = npt.NDArray[np.bool_]


class OutputKind(StrEnum):
    """How the gyro delivers its measurement (4.5.1)."""

    RATE = "rate"
    """Angular rate, rad/s."""
    INCREMENT = "increment"
    """Angular increment over each sample interval, rad."""
    CUMULATED_INCREMENT = "cumulated_increment"
    """Angle accumulated since the start, rad, counter overflow already unwrapped."""


#: The optional per-sample series of a record, besides the output.
_SERIES = (
    "timestamps",
    "temperature",
    "valid",
    "health",
    "applied_rate",
    "mode",
    "reference_time",
)


@dataclass(frozen=True)
class Record:
    """One channel of a gyro test, uniformly sampled, in SI units.

    `output` is in rad/s for a rate and in rad for the two angle kinds. The time axis is
    either given sample by sample (`timestamps`, s) or implied by `start` and
    `sample_interval` (a bare ``.npy`` file); `time` gives it in both cases. The optional
    series have the length of `output` or are None.
    """

    output: FloatArray
    kind: OutputKind
    sample_interval: float
    start: float = 0.0
    timestamps: FloatArray | None = None
    temperature: FloatArray | None = None
    valid: BoolArray | None = None
    health: IntArray | None = None
    applied_rate: FloatArray | None = None
    mode: IntArray | None = None
    reference_time: FloatArray | None = None
    source: str = "<memory>"
    column: str = field(default="")

    def __post_init__(self) -> None:
        # 'rate' from a caller is the enum member: the kernels compare kinds by identity, and a
        # plain string would be read as an increment (an ADEV 1/dt too large).
        try:
            object.__setattr__(self, "kind", OutputKind(self.kind))
        except ValueError:
            kinds = ", ".join(kind.value for kind in OutputKind)
            raise RecordError(
                f"{self.source}: unknown output kind {self.kind!r}", hint=kinds
            ) from None
        if not (math.isfinite(self.sample_interval) and self.sample_interval > 0.0):
            raise RecordError(
                f"{self.source}: sample interval {self.sample_interval!r} s is not positive",
                hint="give the sample rate, e.g. 100Hz",
                setting="sample_rate",
            )
        if self.output.ndim != 1:
            raise RecordError(f"{self.source}: the output must be one-dimensional")
        n = self.output.shape[0]
        for name in _SERIES:
            series = getattr(self, name)
            if series is not None and series.shape != (n,):
                raise RecordError(
                    f"{self.source}: {name} has {series.shape[0]} samples, the output {n}",
                    hint="every column of a record has the same length",
                )

    @property
    def size(self) -> int:
        """Number of samples."""
        return int(self.output.shape[0])

    @property
    def sample_rate(self) -> float:
        """Samples per second, Hz."""
        return 1.0 / self.sample_interval

    @property
    def duration(self) -> float:
        """Record length T = n * dt, s (what the T/9 rule of 5.4.3.3c refers to)."""
        return self.size * self.sample_interval

    @property
    def time(self) -> FloatArray:
        """The time of each sample, s (computed when the file had no time column)."""
        if self.timestamps is not None:
            return self.timestamps
        return self.start + self.sample_interval * np.arange(self.size, dtype=np.float64)

    def rate(self) -> FloatArray:
        """The rate series, rad/s, whatever the output kind.

        A rate output is returned as it is (no copy); an increment is divided by the sample
        interval; a cumulated increment is differenced first, so its rate series has one
        sample fewer than the record.
        """
        if self.kind is OutputKind.RATE:
            return self.output
        if self.kind is OutputKind.INCREMENT:
            return self.output / self.sample_interval
        return np.diff(self.output) / self.sample_interval

    def angle(self) -> FloatArray:
        """The angle accumulated since the first sample, rad (the 'phase' of the Allan variance).

        For a rate or increment output this is the running sum with a leading zero, so it has
        one sample more than the record; a cumulated increment is returned relative to its
        first value.
        """
        if self.kind is OutputKind.CUMULATED_INCREMENT:
            return self.output - float(self.output[0])
        increments = (
            self.output * self.sample_interval if self.kind is OutputKind.RATE else self.output
        )
        angle = np.empty(self.size + 1, dtype=np.float64)
        angle[0] = 0.0
        np.cumsum(increments, out=angle[1:])
        return angle

    def slice(self, start: int, stop: int) -> Record:
        """Samples start..stop-1 as a record of their own (views, no copy)."""
        if not 0 <= start < stop <= self.size:
            raise RecordError(f"{self.source}: samples {start}..{stop} are not in the record")
        series: dict[str, Any] = {
            name: getattr(self, name)[start:stop]
            for name in _SERIES
            if getattr(self, name) is not None
        }
        first = (
            self.start + start * self.sample_interval
            if self.timestamps is None
            else float(self.timestamps[start])
        )
        return replace(self, output=self.output[start:stop], start=first, **series)

    def first_invalid(self) -> int | None:
        """Index of the first sample flagged invalid, or None if all are valid."""
        if self.valid is None:
            return None
        bad = np.flatnonzero(~self.valid)
        return int(bad[0]) if bad.size else None


def unwrap_counter(cumulated: FloatArray, modulus: float | None = None) -> FloatArray:
    """Undo the overflow of a cumulated-increment counter (4.5.1c).

    A counter of finite width drops by its modulus when it overflows (or rises by it when it
    underflows). With the modulus known (e.g. 2**24 LSB in rad) the unwrapping is exact;
    without it the modulus is estimated from the jumps themselves: a jump is a step larger
    than half the value range, and the modulus is the jump minus the step the neighbours show.
    """
    values = np.asarray(cumulated, dtype=np.float64)
    if values.size < 2:
        return values
    steps = np.diff(values)
    span = float(np.max(values) - np.min(values))
    if modulus is None:
        jumps = np.flatnonzero(np.abs(steps) > 0.5 * span) if span > 0 else np.array([], int)
        if jumps.size == 0:
            return values
        typical = (
            float(np.median(steps[np.abs(steps) <= 0.5 * span])) if jumps.size < steps.size else 0.0
        )
        modulus = float(np.median(np.abs(steps[jumps] - typical)))
    if modulus <= 0:
        raise RecordError(f"counter modulus {modulus!r} is not positive")
    wraps = np.round(steps / modulus)
    wraps[np.abs(steps) <= 0.5 * modulus] = 0.0
    if not np.any(wraps):
        return values
    corrected = np.empty_like(values)
    corrected[0] = values[0]
    np.cumsum(steps - wraps * modulus, out=corrected[1:])
    corrected[1:] += values[0]
    return corrected


@dataclass(frozen=True)
class TimeAxisProblem:
    """A place where the time column breaks uniform sampling; `index` is the sample index."""

    kind: str  # "non-monotonic", "gap" or "non-uniform"
    index: int
    step: float
    count: int


def check_time_axis(
    time: FloatArray, *, max_jitter: float = 0.01
) -> tuple[float, TimeAxisProblem | None]:
    """The sample interval of a time column and its first problem, if any.

    Analyses of clause 5.4 assume uniform sampling, so a record whose time goes backwards,
    jumps (a gap: a step over 1.5 nominal intervals) or wanders by more than `max_jitter`
    of the interval is reported, never resampled. Returns (interval, problem).
    """
    if time.size < 2:
        raise RecordError("the record has fewer than two samples", hint="record a longer test")
    steps = np.diff(time)
    backwards = np.flatnonzero(steps <= 0.0)
    if backwards.size:
        first = int(backwards[0])
        return float("nan"), TimeAxisProblem(
            "non-monotonic", first + 1, float(steps[first]), int(backwards.size)
        )
    nominal = float(np.median(steps))
    gaps = np.flatnonzero(steps > 1.5 * nominal)
    if gaps.size:
        first = int(gaps[0])
        return nominal, TimeAxisProblem("gap", first + 1, float(steps[first]), int(gaps.size))
    wander = np.flatnonzero(np.abs(steps - nominal) > max_jitter * nominal)
    if wander.size:
        first = int(wander[0])
        return nominal, TimeAxisProblem(
            "non-uniform", first + 1, float(steps[first]), int(wander.size)
        )
    return float((time[-1] - time[0]) / (time.size - 1)), None
