"""Helpers every family of record analyses shares."""

from __future__ import annotations

from ecssgyro.data.record import Record
from ecssgyro.verify.tasks import RecordTask


def raise_missing(record: Record, column: str, why: str) -> None:
    from ecssgyro.core.errors import RecordError

    raise RecordError(f"{record.source}: no {column} column", hint=why)


def windows_of(task: RecordTask, prefix: str) -> list[tuple[float, float, float]]:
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
