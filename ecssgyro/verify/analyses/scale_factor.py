"""Record analyses of the scale factor family (5.4.4): constant-rate runs."""

from __future__ import annotations

from dataclasses import dataclass

from ecssgyro.analysis.runs import rate_runs
from ecssgyro.analysis.scale_factor import RunMean, run_mean
from ecssgyro.data.record import Record
from ecssgyro.verify.tasks import Analysis, AnalysisName, RecordTask, Values


@dataclass(frozen=True)
class RateRuns(Values):
    """The mean output of each constant-rate run of a motion-table record."""

    runs: list[RunMean]


def _runs(record: Record, task: RecordTask) -> RateRuns:
    """Constant-rate runs over whole revolutions, timed by the external reference (5.4.4.3)."""
    runs = rate_runs(record, task.parameter("earth_rate"), time_is_reference=False, settle=0.0)
    means: list[RunMean] = []
    for run in runs:
        if run.table_rate == 0.0:
            continue
        means.append(run_mean(run))
    return RateRuns(means)


ANALYSES: dict[AnalysisName, Analysis] = {"runs": _runs}
