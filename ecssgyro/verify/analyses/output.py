"""Record analyses of the output family (5.4.11): the output quantisation read from the data."""

from __future__ import annotations

from dataclasses import dataclass

from ecssgyro.analysis.output_health import data_quantisation
from ecssgyro.data.record import Record
from ecssgyro.verify.tasks import Analysis, AnalysisName, RecordTask, Values


@dataclass(frozen=True)
class Quantisation(Values):
    """The output LSB read from the data, in the record's output kind."""

    lsb: float
    uncertainty: float
    kind: str


def _quantisation(record: Record, task: RecordTask) -> Quantisation:
    """The output LSB read from the data (5.4.11.2a)."""
    found = data_quantisation(record.output)
    return Quantisation(found.estimate, found.uncertainty, str(record.kind))


ANALYSES: dict[AnalysisName, Analysis] = {"quantisation": _quantisation}
