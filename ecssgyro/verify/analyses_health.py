"""Record analyses of failure detection (5.4.12) and stimulation (5.4.13).

`coverage`: the injected failures (windows from the campaign events, passed as parameters)
against the validity flag and health status; `stimulation`: the output on the constant
stimulation windows against the stimulus applied.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ecssgyro.analysis.frequency import stimulation
from ecssgyro.analysis.output_health import health_statistics
from ecssgyro.data.record import Record
from ecssgyro.data.runs import rate_and_time
from ecssgyro.errors import AnalysisError
from ecssgyro.verify.analyses import RecordTask, raise_missing


def _windows(task: RecordTask, prefix: str) -> list[tuple[float, float, float]]:
    values = dict(task.parameters)
    return [
        (
            values[f"{prefix}start{i}"],
            values[f"{prefix}duration{i}"],
            values.get(f"{prefix}level{i}", 0.0),
        )
        for i in range(int(values.get(f"{prefix}count", 0)))
    ]


def window_parameters(
    prefix: str, windows: list[tuple[float, float, float]]
) -> tuple[tuple[str, float], ...]:
    """Task parameters for (start, duration, level) windows."""
    parameters: list[tuple[str, float]] = [(f"{prefix}count", float(len(windows)))]
    for i, (start, duration, level) in enumerate(windows):
        parameters += [
            (f"{prefix}start{i}", start),
            (f"{prefix}duration{i}", duration),
            (f"{prefix}level{i}", level),
        ]
    return tuple(parameters)


def _reference(record: Record) -> np.ndarray[Any, np.dtype[np.float64]]:
    return record.reference_time if record.reference_time is not None else record.time


def _coverage(record: Record, task: RecordTask) -> dict[str, Any]:
    """Detections of the injected failures within their windows (5.4.12.1a)."""
    if record.valid is None:
        raise_missing(record, "valid", "a failure-detection test records the validity flag")
    assert record.valid is not None
    reference = _reference(record)
    half = 0.5 * record.sample_interval
    injected = np.zeros(record.size, dtype=bool)
    for start, duration, _ in _windows(task, ""):
        # a sample belongs to the window when its interval's middle lies inside
        middle = reference - half
        injected |= (middle >= start) & (middle < start + duration)
    found = health_statistics(record.time, record.valid, record.health, injected=injected)
    return {
        "injected": found.injected_failures,
        "detected": found.detected_failures,
        "latencies": found.detection_latencies.tolist(),
    }


def _stimulation(record: Record, task: RecordTask) -> dict[str, Any]:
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
    for start, duration, level in _windows(task, ""):
        inside = (reference > start + edge) & (reference < start + duration - edge)
        stimulus[inside] = level
        used |= inside
    # the zero level: samples outside every window, away from their edges
    outside = np.ones(len(rate), dtype=bool)
    for start, duration, _ in _windows(task, ""):
        outside &= (reference < start - edge) | (reference > start + duration + edge)
    chosen = keep & (used | outside)
    if np.count_nonzero(used & keep) < 2:
        raise AnalysisError(f"{record.source}: no sound sample inside a stimulation window")
    found = stimulation(stimulus[chosen], rate[chosen])
    return {
        "scale_factor_error": found.scale_factor_error,
        "uncertainty": found.scale_factor_error_uncertainty,
        "resolution": found.resolution,
        "unresolved_step": found.unresolved_step,
        "levels": found.levels.tolist(),
        "level_outputs": found.level_outputs.tolist(),
    }


ANALYSES_HEALTH = {"coverage": _coverage, "stimulation": _stimulation}
