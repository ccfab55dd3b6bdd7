"""A record cut the way the clause 5.4 estimators need it: rate with its time, validity, and
the constant-rate runs of a motion-table staircase timed by the external reference."""

from __future__ import annotations

from typing import Any

import numpy as np

from ecssgyro.analysis.scale_factor import RateRun, constant_rate_segments, rate_from_increments
from ecssgyro.core.arrays import FloatArray
from ecssgyro.core.errors import AnalysisError, RecordError
from ecssgyro.data.record import OutputKind, Record


def rate_and_time(record: Record) -> tuple[FloatArray, FloatArray]:
    """The rate series with the time of each of its samples (cumulated drops the first)."""
    rate = record.rate()
    time = record.time
    if len(rate) == len(time) - 1:
        time = time[1:]
    return rate, time


def valid_mask(record: Record, length: int) -> np.ndarray[Any, np.dtype[np.bool_]]:
    if record.valid is None:
        return np.ones(length, dtype=bool)
    return record.valid[-length:]


def rate_runs(
    record: Record, earth_rate: float, *, time_is_reference: bool, settle: float
) -> list[RateRun]:
    """One run per constant applied-rate step, timed by the external reference.

    The gyro time tag never times a scale factor run (5.4.4.3e): the record must carry a
    reference_time column, or the user states that its time column is the facility's.
    """
    if record.applied_rate is None:
        raise RecordError(
            f"{record.source}: no applied_rate column",
            hint="the test must record the table rate in an applied_rate[deg/s] column",
        )
    if record.reference_time is not None:
        reference = record.reference_time
    elif time_is_reference:
        reference = record.time
    else:
        raise RecordError(
            f"{record.source}: no reference_time column to time the runs (5.4.4.3d-e)",
            hint="add reference_time[s] from the facility clock, or declare the time column the"
            " external reference if it already is",
            setting="time_is_reference",
        )
    if record.kind is OutputKind.RATE:
        output = record.output
    elif record.kind is OutputKind.INCREMENT:
        output = np.concatenate([[0.0], rate_from_increments(reference, record.output)])
    else:
        # A cumulated counter differenced is an increment series (first sample has none).
        increments = np.concatenate([[0.0], np.diff(record.output)])
        output = np.concatenate([[0.0], rate_from_increments(reference, increments)])
    settle_samples = round(settle / record.sample_interval)
    runs = []
    valid = valid_mask(record, record.size)
    for part in constant_rate_segments(record.applied_rate, settle=settle_samples):
        keep = valid[part]
        if np.count_nonzero(keep) < 16:
            continue
        runs.append(
            RateRun(
                reference_time=reference[part][keep],
                output=output[part][keep],
                table_rate=float(record.applied_rate[part][0]),
                earth_rate=earth_rate,
                temperature=None
                if record.temperature is None
                else float(np.mean(record.temperature[part])),
            )
        )
    if not runs:
        raise AnalysisError(
            f"{record.source}: no constant-rate step of 16 valid samples or more",
            hint="the test must hold each table rate for whole revolutions",
        )
    return runs
