"""The record analyses, one module per family, and the table the workers look them up in.

The table imports its families, never the reverse: a family imports only `verify.tasks` and
`analyses.base`.
"""

from __future__ import annotations

from ecssgyro.core.errors import EcssGyroError
from ecssgyro.data.declared import Declared, read_declared
from ecssgyro.data.readers import read_record
from ecssgyro.verify.analyses import (
    bias,
    envelope,
    environment,
    frequency,
    health,
    noise,
    output,
    scale_factor,
    switch_on,
    thermal,
    timing,
)
from ecssgyro.verify.tasks import Analysis, AnalysisName, Outcome, RecordTask

FAMILIES = (
    noise,
    bias,
    scale_factor,
    frequency,
    health,
    output,
    switch_on,
    thermal,
    timing,
    envelope,
    environment,
)

ANALYSES: dict[AnalysisName, Analysis] = {
    name: analysis for family in FAMILIES for name, analysis in family.ANALYSES.items()
}


def run_task(task: RecordTask, declared: Declared | None = None) -> Outcome:
    """Run one task; bad data becomes a `problem` string, never an exception in a worker.

    With `declared` (the campaign's entry), the file is first checked against it: bytes,
    output type, sampling rate and length; a mismatch is an unreadable record."""
    digest = None
    try:
        if declared is not None:
            record, digest = read_declared(task.path, declared)
        else:
            record = read_record(task.path)
    except EcssGyroError as error:
        where = f"{error.where}: " if error.where else ""
        return Outcome(task, None, where + error.message, unreadable=True, hint=error.hint)
    try:
        return Outcome(task, ANALYSES[task.analysis](record, task), sha256=digest)
    except EcssGyroError as error:
        return Outcome(task, None, str(error), sha256=digest)
