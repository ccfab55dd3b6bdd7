"""Record analyses of the bias family (5.4.2): bias per window of T."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ecssgyro.analysis.bias import bias_per_window
from ecssgyro.analysis.runs import rate_and_time, valid_mask
from ecssgyro.data.record import Record
from ecssgyro.verify.tasks import Analysis, AnalysisName, RecordTask, Values


@dataclass(frozen=True)
class BiasWindows(Values):
    """The bias of each window of T (rad/s) with its standard uncertainty and start time."""

    estimates: list[float]
    uncertainties: list[float]
    start_times: list[float]
    window: float
    mean_temperature: float | None
    """Mean gyro temperature over the record (K), where it is recorded."""


def _bias(record: Record, task: RecordTask) -> BiasWindows:
    """Bias per window of T, Earth rate on the axis removed (5.4.2.3.1)."""
    rate, time = rate_and_time(record)
    keep = valid_mask(record, len(rate))
    windows = bias_per_window(
        time[keep],
        rate[keep],
        task.parameter("window"),
        earth_rate=task.parameter("earth_rate"),
    )
    return BiasWindows(
        estimates=[e.estimate for e in windows.estimates],
        uncertainties=[e.uncertainty for e in windows.estimates],
        start_times=[e.start_time for e in windows.estimates],
        window=windows.window,
        mean_temperature=None if record.temperature is None else float(np.mean(record.temperature)),
    )


ANALYSES: dict[AnalysisName, Analysis] = {"bias": _bias}
