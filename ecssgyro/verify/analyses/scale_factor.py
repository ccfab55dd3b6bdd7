"""Record analyses of the scale factor family (5.4.4): constant-rate runs."""

from __future__ import annotations

from typing import Any

from ecssgyro.analysis.runs import rate_runs
from ecssgyro.analysis.scale_factor import RunMean, run_mean
from ecssgyro.data.record import Record
from ecssgyro.verify.tasks import Analysis, AnalysisName, RecordTask


def _runs(record: Record, task: RecordTask) -> dict[str, Any]:
    """Constant-rate runs over whole revolutions, timed by the external reference (5.4.4.3)."""
    runs = rate_runs(record, task.parameter("earth_rate"), time_is_reference=False, settle=0.0)
    means: list[RunMean] = []
    for run in runs:
        if run.table_rate == 0.0:
            continue
        means.append(run_mean(run))
    return {"runs": means}


ANALYSES: dict[AnalysisName, Analysis] = {"runs": _runs}
