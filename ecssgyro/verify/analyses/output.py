"""Record analyses of the output family (5.4.11): the output quantisation read from the data."""

from __future__ import annotations

from typing import Any

from ecssgyro.analysis.output_health import data_quantisation
from ecssgyro.data.record import Record
from ecssgyro.verify.tasks import Analysis, AnalysisName, RecordTask


def _quantisation(record: Record, task: RecordTask) -> dict[str, Any]:
    """The output LSB read from the data (5.4.11.2a)."""
    found = data_quantisation(record.output)
    return {"lsb": found.estimate, "uncertainty": found.uncertainty, "kind": str(record.kind)}


ANALYSES: dict[AnalysisName, Analysis] = {"quantisation": _quantisation}
