"""The record analyses, one module per family, and the table the workers look them up in.

The table imports its families, never the reverse: a family imports only `verify.tasks` and
`analyses.base`.
"""

from __future__ import annotations

from pathlib import Path

from ecssgyro.core.errors import EcssGyroError
from ecssgyro.data.declared import Declared, check_bytes, check_contents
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
            digest = check_bytes(Path(task.path), declared)
        record = read_record(task.path)
        if declared is not None:
            check_contents(record, declared)
    except EcssGyroError as error:
        where = f"{error.where}: " if error.where else ""
        return Outcome(task, None, where + error.message, unreadable=True, hint=error.hint)
    try:
        return Outcome(task, ANALYSES[task.analysis](record, task), sha256=digest)
    except EcssGyroError as error:
        return Outcome(task, None, str(error), sha256=digest)
