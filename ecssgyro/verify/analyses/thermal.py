"""Record analyses for thermal tests and time tags, pure functions of (record, parameters).

- `thermal`: the bias on the temperature plateaus and ramps of one record, cut by the
  measured temperature slope (5.4.2.3.2g-h), and the scale factor of the motion-table runs
  it holds with their mean temperature (5.4.4.2.5);
- `datation`: the time tags against the external reference: quantisation, scale factor
  error and jitter (5.4.6.2.1, 5.4.6.3b).

"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ecssgyro.analysis.bias import estimate_bias, temperature_segments
from ecssgyro.analysis.common import line_fit
from ecssgyro.analysis.runs import rate_and_time, rate_runs, valid_mask
from ecssgyro.analysis.scale_factor import RunMean, run_mean
from ecssgyro.core.errors import AnalysisError, EcssGyroError
from ecssgyro.data.record import Record
from ecssgyro.verify.analyses.base import raise_missing
from ecssgyro.verify.plot_data import PlateauBias, RampBias
from ecssgyro.verify.tasks import Analysis, AnalysisName, RecordTask, Values


@dataclass(frozen=True)
class ThermalSegments(Values):
    """What a thermal record gives: the bias per plateau and per ramp, and its table runs."""

    plateaus: list[PlateauBias]
    ramps: list[RampBias]
    runs: list[RunMean]


def _thermal(record: Record, task: RecordTask) -> ThermalSegments:
    """Bias per plateau (mean temperature) and per ramp (mean slope); SF runs by temperature."""
    if record.temperature is None:
        raise_missing(record, "temperature", "a thermal test records the gyro temperature")
    assert record.temperature is not None
    rate, time = rate_and_time(record)
    temperature = record.temperature[-len(rate) :]
    keep = valid_mask(record, len(rate))
    if record.applied_rate is not None:
        keep = keep & (record.applied_rate[-len(rate) :] == 0.0)
    t, omega, temp = time[keep], rate[keep], temperature[keep]
    if len(t) < 32:
        raise AnalysisError(f"{record.source}: too few valid static samples for a thermal test")
    # gaps left by turning runs make the spacing irregular: cut on the sample index instead
    index_time = np.arange(len(t)) * record.sample_interval
    segments = temperature_segments(
        index_time,
        temp,
        window=task.parameter("window"),
        plateau_slope=task.parameter("plateau_slope"),
        ramp_slope=task.parameter("ramp_slope"),
        settle=task.parameter("settle"),
    )
    earth = task.parameter("earth_rate")

    def bias(part: slice) -> PlateauBias:
        found = estimate_bias(index_time[part], omega[part], earth_rate=earth)
        return PlateauBias(
            bias=found.estimate,
            uncertainty=found.uncertainty,
            temperature=float(np.mean(temp[part])),
            start=float(t[part][0]),
            end=float(t[part][-1]),
        )

    plateaus = [bias(part) for part in segments.plateaus]
    ramps = [
        RampBias(
            **bias(part).model_dump(),
            slope=line_fit(t[part], temp[part], what="a temperature ramp").slope,
        )
        for part in (*segments.rising, *segments.falling)
    ]
    runs: list[RunMean] = []
    if record.applied_rate is not None and np.any(record.applied_rate != 0.0):
        try:
            found_runs = rate_runs(
                record, task.parameter("table_earth_rate"), time_is_reference=False, settle=0.0
            )
        except EcssGyroError:
            found_runs = []
        runs = [run_mean(run) for run in found_runs if run.table_rate != 0.0]
    return ThermalSegments(plateaus, ramps, runs)


ANALYSES: dict[AnalysisName, Analysis] = {"thermal": _thermal}
