"""The analysis of one record: a pure function of (record file, parameters).

The engine plans `RecordTask`s, runs them in local processes (`--jobs`) or any
`concurrent.futures` executor (Dask's Client is one), and caches each result, so a static
record analysed once for noise serves every noise requirement. Results are plain data:
SI floats, lists and the estimators' frozen dataclasses, all picklable.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np

from ecssgyro.analysis.bias import bias_per_window
from ecssgyro.analysis.frequency import output_bandwidth, sine_response
from ecssgyro.analysis.noise_analysis import analyse_noise
from ecssgyro.analysis.output_health import data_quantisation, health_statistics
from ecssgyro.analysis.scale_factor import RunMean, run_mean
from ecssgyro.data.declared import Declared, check_bytes, check_contents
from ecssgyro.data.readers import read_record
from ecssgyro.data.record import Record
from ecssgyro.data.runs import rate_and_time, rate_runs, valid_mask
from ecssgyro.errors import EcssGyroError


@dataclass(frozen=True)
class RecordTask:
    """One analysis of one record file, with its parameters (SI floats)."""

    analysis: str
    path: str
    parameters: tuple[tuple[str, float], ...] = ()

    def parameter(self, name: str) -> float:
        return dict(self.parameters)[name]


@dataclass(frozen=True)
class Outcome:
    """What a task gave: its values, or why the record could not give them."""

    task: RecordTask
    values: dict[str, Any] | None
    problem: str | None = None
    unreadable: bool = False
    """The record file itself cannot be read (missing column, bad cell, unknown unit), or is
    not the record its campaign entry describes."""
    hint: str | None = None
    sha256: str | None = None
    """SHA-256 of the bytes analysed, when the task was checked against its campaign entry."""


def run_task(task: RecordTask, declared: Declared | None = None) -> Outcome:
    """Run one task; bad data becomes a `problem` string, never an exception in a worker.

    With `declared` (the campaign's entry), the file is first checked against it: bytes,
    output type, sampling rate and length; a mismatch is an unreadable record."""
    digest = None
    try:
        if declared is not None:
            digest = check_bytes(Path(task.path), declared)
        record = read_record(task.path)
        if declared is not None:
            check_contents(record, declared)
    except EcssGyroError as error:
        where = f"{error.where}: " if error.where else ""
        return Outcome(task, None, where + error.message, unreadable=True, hint=error.hint)
    try:
        return Outcome(task, analyses_by_name()[task.analysis](record, task), sha256=digest)
    except EcssGyroError as error:
        return Outcome(task, None, str(error), sha256=digest)


def _noise(record: Record, task: RecordTask) -> dict[str, Any]:
    """IEEE 952 coefficients and the ADEV with its 68.3 % band (5.4.3.3b)."""
    level = task.parameter("level") if task.parameters else 0.683
    result = analyse_noise(record, level=level)
    return {
        "coefficients": {
            name: {
                "value": c.value,
                "low": c.low,
                "high": c.high,
                "observable": c.observable,
            }
            for name, c in result.model.coefficients.items()
        },
        "sample_interval": record.sample_interval,
        "duration": record.duration,
        "tau": result.adev.tau.tolist(),
        "adev": result.adev.deviation.tolist(),
        "low": result.band.low.tolist(),
        "high": result.band.high.tolist(),
        "model": result.model.allan_deviation(result.adev.tau).tolist(),
        "level": level,
        "tau_range": [result.model.tau_min, result.model.tau_max],
    }


def _bias(record: Record, task: RecordTask) -> dict[str, Any]:
    """Bias per window of T, Earth rate on the axis removed (5.4.2.3.1)."""
    rate, time = rate_and_time(record)
    keep = valid_mask(record, len(rate))
    windows = bias_per_window(
        time[keep],
        rate[keep],
        task.parameter("window"),
        earth_rate=task.parameter("earth_rate"),
    )
    return {
        "estimates": [e.estimate for e in windows.estimates],
        "uncertainties": [e.uncertainty for e in windows.estimates],
        "start_times": [e.start_time for e in windows.estimates],
        "window": windows.window,
        "mean_temperature": None
        if record.temperature is None
        else float(np.mean(record.temperature)),
    }


def _runs(record: Record, task: RecordTask) -> dict[str, Any]:
    """Constant-rate runs over whole revolutions, timed by the external reference (5.4.4.3)."""
    runs = rate_runs(record, task.parameter("earth_rate"), time_is_reference=False, settle=0.0)
    means: list[RunMean] = []
    for run in runs:
        if run.table_rate == 0.0:
            continue
        means.append(run_mean(run))
    return {"runs": means}


def _sine(record: Record, task: RecordTask) -> dict[str, Any]:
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
    return {
        "points": [(p.frequency, p.gain, p.phase) for p in points],
        "bandwidth": bandwidth.estimate,
        "uncertainty": bandwidth.uncertainty,
        "beyond_tested_range": bandwidth.beyond_tested_range,
        "reference": "applied rate at the sample instants"
        if instantaneous
        else "applied rate averaged over each sample",
    }


def _segments(task: RecordTask) -> list[tuple[float, float, float]]:
    values = dict(task.parameters)
    count = int(values.get("segments", 0))
    return [
        (values[f"start{i}"], values[f"duration{i}"], values[f"frequency{i}"]) for i in range(count)
    ]


def _health(record: Record, task: RecordTask) -> dict[str, Any]:
    """Validity and health status over the record: false alarms (4.8.2b, 5.4.12)."""
    if record.valid is None:
        raise_missing(record, "valid", "a failure-detection test records the validity flag")
    statistics = health_statistics(record.time, record.valid, record.health)  # type: ignore[arg-type]
    return {
        "samples": statistics.samples,
        "false_alarm_samples": statistics.false_alarm_samples,
        "false_alarm_rate": statistics.false_alarm_rate,
        "false_alarm_upper_95": statistics.false_alarm_upper_95,
        "flagged_samples": statistics.invalid_samples + statistics.unhealthy_samples,
    }


def _quantisation(record: Record, task: RecordTask) -> dict[str, Any]:
    """The output LSB read from the data (5.4.11.2a)."""
    found = data_quantisation(record.output)
    return {"lsb": found.estimate, "uncertainty": found.uncertainty, "kind": str(record.kind)}


def raise_missing(record: Record, column: str, why: str) -> None:
    from ecssgyro.errors import RecordError

    raise RecordError(f"{record.source}: no {column} column", hint=why)


@cache
def analyses_by_name() -> dict[str, Callable[[Record, RecordTask], dict[str, Any]]]:
    """Every analysis by name. Built on first use, so that the family modules, which import
    this one, can themselves be imported first."""
    from ecssgyro.verify.analyses_cycles import ANALYSES_CYCLES
    from ecssgyro.verify.analyses_health import ANALYSES_HEALTH
    from ecssgyro.verify.analyses_noise import ANALYSES_NOISE
    from ecssgyro.verify.analyses_stability import ANALYSES_STABILITY
    from ecssgyro.verify.analyses_thermal import ANALYSES_THERMAL

    return {
        "noise": _noise,
        "bias": _bias,
        "runs": _runs,
        "sine": _sine,
        "health": _health,
        "quantisation": _quantisation,
        **ANALYSES_CYCLES,
        **ANALYSES_THERMAL,
        **ANALYSES_NOISE,
        **ANALYSES_HEALTH,
        **ANALYSES_STABILITY,
    }
