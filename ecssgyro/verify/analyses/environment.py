"""Record analyses of the environment sensitivities (5.4.2.2.6): the bias of each window of
a record in which the bench holds one environment level (a field step of the Helmholtz coil,
a static position, the shaker on or off)."""

from __future__ import annotations

from dataclasses import dataclass

from ecssgyro.analysis.bias import estimate_bias
from ecssgyro.analysis.runs import rate_and_time, valid_mask
from ecssgyro.core.errors import AnalysisError
from ecssgyro.data.record import Record
from ecssgyro.verify.analyses.base import windows_of
from ecssgyro.verify.tasks import Analysis, AnalysisName, RecordTask, Values


@dataclass(frozen=True)
class SegmentBiases(Values):
    """The bias of each window (rad/s), Earth rate on the axis in that window removed, with
    its standard uncertainty; in the order of the task's windows."""

    estimates: tuple[float, ...]
    uncertainties: tuple[float, ...]
    starts: tuple[float, ...]
    """Start of each window's averaging, after the settling time (s)."""


def _segment_bias(record: Record, task: RecordTask) -> SegmentBiases:
    """The bias of each window: valid samples from its start plus the settling time to its
    end, less the Earth rate its `level` gives (5.4.2.3.1)."""
    rate, time = rate_and_time(record)
    keep = valid_mask(record, len(rate))
    settle = task.parameter("settle")
    estimates, uncertainties, starts = [], [], []
    for start, duration, earth in windows_of(task, ""):
        inside = keep & (time >= start + settle) & (time < start + duration)
        if not inside.any():
            raise AnalysisError(
                f"{record.source}: no valid sample from {start + settle:g} s to "
                f"{start + duration:g} s",
                hint="every window of the test needs valid output after its settling time",
            )
        found = estimate_bias(time[inside], rate[inside], earth_rate=earth)
        estimates.append(found.estimate)
        uncertainties.append(found.uncertainty)
        starts.append(found.start_time)
    return SegmentBiases(tuple(estimates), tuple(uncertainties), tuple(starts))


ANALYSES: dict[AnalysisName, Analysis] = {"segment_bias": _segment_bias}
