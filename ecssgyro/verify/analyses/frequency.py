"""Record analyses of the frequency family (5.4.9): gain and phase of sine segments."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ecssgyro.analysis.frequency import output_bandwidth, sine_response
from ecssgyro.analysis.runs import rate_and_time
from ecssgyro.data.record import Record
from ecssgyro.verify.analyses.base import raise_missing
from ecssgyro.verify.tasks import Analysis, AnalysisName, RecordTask, Values


@dataclass(frozen=True)
class SineResponse(Values):
    """Gain and phase at each sine frequency, and the -3 dB bandwidth they give."""

    points: list[tuple[float, float, float]]
    """(frequency Hz, gain, phase rad) per sine segment."""
    bandwidth: float
    uncertainty: float
    beyond_tested_range: bool
    reference: str
    """What the output was compared with: the applied rate at the sample instants or
    averaged over each sample."""


def _sine(record: Record, task: RecordTask) -> SineResponse:
    """Gain and phase at the sine frequency of each segment (5.4.9.2).

    Parameter `instantaneous` (1.0) marks an output read once per sample (the filtered
    path): its reference is the table rate at the sample instants, not the interval means
    the applied_rate column holds (`frequency.applied_rate_at_sample_instants`)."""
    instantaneous = bool(dict(task.parameters).get("instantaneous", 0.0))
    if record.applied_rate is None:
        raise_missing(record, "applied_rate", "a sine test records the applied rate")
    rate, time = rate_and_time(record)
    applied = record.applied_rate[-len(rate) :]  # type: ignore[index]
    points = []
    for start, duration, frequency in _segments(task):
        inside = (time >= start) & (time < start + duration)
        if np.count_nonzero(inside) >= 16:
            points.append(
                sine_response(
                    time[inside],
                    applied[inside],
                    rate[inside],
                    frequency,
                    instantaneous_output=instantaneous,
                    sample_interval=record.sample_interval,
                )
            )
    bandwidth = output_bandwidth(points)
    return SineResponse(
        points=[(p.frequency, p.gain, p.phase) for p in points],
        bandwidth=bandwidth.estimate,
        uncertainty=bandwidth.uncertainty,
        beyond_tested_range=bandwidth.beyond_tested_range,
        reference="applied rate at the sample instants"
        if instantaneous
        else "applied rate averaged over each sample",
    )


def _segments(task: RecordTask) -> list[tuple[float, float, float]]:
    values = dict(task.parameters)
    count = int(values.get("segments", 0))
    return [
        (values[f"start{i}"], values[f"duration{i}"], values[f"frequency{i}"]) for i in range(count)
    ]


ANALYSES: dict[AnalysisName, Analysis] = {"sine": _sine}
