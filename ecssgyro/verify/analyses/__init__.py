"""The record analyses, one module per family, and the table the workers look them up in.

The table imports its families, never the reverse: a family imports only `verify.tasks` and
`analyses.base`.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from ecssgyro.core.errors import EcssGyroError
from ecssgyro.data.readers import read_record
from ecssgyro.data.record import Record
from ecssgyro.verify.analyses import (
    bias,
    envelope,
    frequency,
    health,
    noise,
    output,
    scale_factor,
    switch_on,
    thermal,
    timing,
)
from ecssgyro.verify.tasks import Outcome, RecordTask

Analysis = Callable[[Record, RecordTask], dict[str, Any]]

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
)

ANALYSES: dict[str, Analysis] = {
    name: analysis for family in FAMILIES for name, analysis in family.ANALYSES.items()
}


def run_task(task: RecordTask) -> Outcome:
    """Run one task; bad data becomes a `problem` string, never an exception in a worker."""
    try:
        record = read_record(task.path)
    except EcssGyroError as error:
        where = f"{error.where}: " if error.where else ""
        return Outcome(task, None, where + error.message, unreadable=True, hint=error.hint)
    try:
        return Outcome(task, ANALYSES[task.analysis](record, task))
    except EcssGyroError as error:
        return Outcome(task, None, str(error))
