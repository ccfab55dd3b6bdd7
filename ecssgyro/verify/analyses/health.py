"""Record analyses of the health family (4.8, 5.4.12): false alarms, failure coverage and
stimulation windows.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ecssgyro.analysis.frequency import stimulation
from ecssgyro.analysis.output_health import health_statistics
from ecssgyro.analysis.runs import rate_and_time
from ecssgyro.core.errors import AnalysisError
from ecssgyro.data.record import Record
from ecssgyro.verify.analyses.base import raise_missing, windows_of
from ecssgyro.verify.tasks import Analysis, AnalysisName, RecordTask, Values


@dataclass(frozen=True)
class FalseAlarmCounts(Values):
    """Validity and health flags over a record with no injected failure."""

    samples: int
    false_alarm_samples: int
    false_alarm_rate: float
    false_alarm_upper_95: float
    flagged_samples: int


def _health(record: Record, task: RecordTask) -> FalseAlarmCounts:
    """Validity and health status over the record: false alarms (4.8.2b, 5.4.12)."""
    if record.valid is None:
        raise_missing(record, "valid", "a failure-detection test records the validity flag")
    statistics = health_statistics(record.time, record.valid, record.health)  # type: ignore[arg-type]
    return FalseAlarmCounts(
        samples=statistics.samples,
        false_alarm_samples=statistics.false_alarm_samples,
        false_alarm_rate=statistics.false_alarm_rate,
        false_alarm_upper_95=statistics.false_alarm_upper_95,
        flagged_samples=statistics.invalid_samples + statistics.unhealthy_samples,
    )


def _reference(record: Record) -> np.ndarray[Any, np.dtype[np.float64]]:
    return record.reference_time if record.reference_time is not None else record.time


@dataclass(frozen=True)
class FailureCoverage(Values):
    """The injected failures, those detected within their windows, and the latencies (s)."""

    injected: int
    detected: int
    latencies: list[float]


def _coverage(record: Record, task: RecordTask) -> FailureCoverage:
    """Detections of the injected failures within their windows (5.4.12.1a)."""
    if record.valid is None:
        raise_missing(record, "valid", "a failure-detection test records the validity flag")
    assert record.valid is not None
    reference = _reference(record)
    half = 0.5 * record.sample_interval
    injected = np.zeros(record.size, dtype=bool)
    for start, duration, _ in windows_of(task, ""):
        # a sample belongs to the window when its interval's middle lies inside
        middle = reference - half
        injected |= (middle >= start) & (middle < start + duration)
    found = health_statistics(record.time, record.valid, record.health, injected=injected)
    return FailureCoverage(
        injected=found.injected_failures,
        detected=found.detected_failures,
        latencies=found.detection_latencies.tolist(),
    )


@dataclass(frozen=True)
class StimulationResponse(Values):
    """The output against a stimulus of constant levels (built-in test input)."""

    scale_factor_error: float
    uncertainty: float
    resolution: float | None
    unresolved_step: float | None
    levels: list[float]
    level_outputs: list[float]


def _stimulation(record: Record, task: RecordTask) -> StimulationResponse:
    """Output against the stimulus on constant windows, one sample in from each edge."""
    rate, _ = rate_and_time(record)
    reference = _reference(record)[-len(rate) :]
    # A stimulated output is not inertial data: units flag it invalid in test mode, so the
    # health status (not the validity flag) says which samples are sound.
    keep = (
        np.ones(len(rate), dtype=bool)
        if record.health is None
        else np.asarray(record.health[-len(rate) :] == 0, dtype=np.bool_)
    )
    stimulus = np.zeros(len(rate))
    used = np.zeros(len(rate), dtype=bool)
    edge = 1.5 * record.sample_interval
    for start, duration, level in windows_of(task, ""):
        inside = (reference > start + edge) & (reference < start + duration - edge)
        stimulus[inside] = level
        used |= inside
    # the zero level: samples outside every window, away from their edges
    outside = np.ones(len(rate), dtype=bool)
    for start, duration, _ in windows_of(task, ""):
        outside &= (reference < start - edge) | (reference > start + duration + edge)
    chosen = keep & (used | outside)
    if np.count_nonzero(used & keep) < 2:
        raise AnalysisError(f"{record.source}: no sound sample inside a stimulation window")
    found = stimulation(stimulus[chosen], rate[chosen])
    return StimulationResponse(
        scale_factor_error=found.scale_factor_error,
        uncertainty=found.scale_factor_error_uncertainty,
        resolution=found.resolution,
        unresolved_step=found.unresolved_step,
        levels=found.levels.tolist(),
        level_outputs=found.level_outputs.tolist(),
    )


ANALYSES: dict[AnalysisName, Analysis] = {
    "health": _health,
    "coverage": _coverage,
    "stimulation": _stimulation,
}
