"""What travels between the engine and its workers: one record analysis and what it gave.

A task is a pure function of (record file, SI parameters): hashable, picklable, run once per
campaign however many requirements read it.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

from ecssgyro.data.record import Record

#: The record analyses the families of `verify.analyses` provide; a test checks the table
#: against this list, so a task can only name an analysis that exists.
AnalysisName = Literal[
    "noise",
    "psd",
    "integrated",
    "bias",
    "runs",
    "sine",
    "health",
    "coverage",
    "stimulation",
    "quantisation",
    "cycles",
    "thermal",
    "datation",
    "low_rate_runs",
    "degraded",
    "segment_bias",
]


@dataclass(frozen=True)
class RecordTask:
    """One analysis of one record file, with its parameters (SI floats)."""

    analysis: AnalysisName
    path: str
    parameters: tuple[tuple[str, float], ...] = ()

    def parameter(self, name: str) -> float:
        return dict(self.parameters)[name]


@dataclass(frozen=True)
class Values:
    """What one record analysis gives, in SI. Each analysis returns its own frozen subclass,
    defined beside it in its family module, so a procedure reads fields mypy checks and a
    worker sends back a small picklable object."""


@dataclass(frozen=True)
class Outcome:
    """What a task gave: its values, or why the record could not give them."""

    task: RecordTask
    values: Values | None
    problem: str | None = None
    unreadable: bool = False
    """The record file itself cannot be read (missing column, bad cell, unknown unit), or is
    not the record its campaign entry describes."""
    hint: str | None = None
    sha256: str | None = None
    """SHA-256 of the bytes analysed, when the task was checked against its campaign entry."""


#: A record analysis: the record and its task's parameters in, its typed SI values out.
Analysis = Callable[[Record, RecordTask], Values]
