"""Record analyses of the timing family (5.4.6): datation of the time tags."""

from __future__ import annotations

from dataclasses import dataclass

from ecssgyro.analysis.runs import valid_mask
from ecssgyro.analysis.timing import time_tag_quantisation, time_tag_scale_factor
from ecssgyro.data.record import Record
from ecssgyro.verify.analyses.base import raise_missing
from ecssgyro.verify.tasks import Analysis, AnalysisName, RecordTask, Values

_QUANTUM_TAGS = 2000


@dataclass(frozen=True)
class TimeTagErrors(Values):
    """The time tags against the external reference (seconds, and a ratio for the scale
    factor error), with standard uncertainties."""

    quantum: float
    quantum_uncertainty: float
    scale_factor_error: float
    scale_factor_uncertainty: float
    jitter: float
    span: float


def _datation(record: Record, task: RecordTask) -> TimeTagErrors:
    """Time tags against the reference: quantum, scale factor error and jitter (5.4.6.2.1)."""
    if record.reference_time is None:
        raise_missing(
            record, "reference_time", "the time tags are compared with the external reference"
        )
    assert record.reference_time is not None
    tags = record.time
    keep = valid_mask(record, len(tags))
    # The float GCD of common.approximate_quantum drifts over long records (tags of
    # thousands of seconds): the quantum is read on the first tags, where it is exact.
    quantum = time_tag_quantisation(tags[keep][:_QUANTUM_TAGS])
    scale = time_tag_scale_factor(tags[keep], record.reference_time[keep])
    return TimeTagErrors(
        quantum=quantum.estimate,
        quantum_uncertainty=quantum.uncertainty,
        scale_factor_error=scale.error,
        scale_factor_uncertainty=scale.error_uncertainty,
        jitter=scale.jitter,
        span=scale.span,
    )


ANALYSES: dict[AnalysisName, Analysis] = {"datation": _datation}
