"""What a procedure hands the engine (`Judgement`) and the small helpers procedures share:
filling it, matching EOL allowances, reading campaign events. It imports no procedure, so
any procedure module can import it first."""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from fnmatch import fnmatchcase
from typing import Any

from ecssgyro.core.errors import EcssGyroError
from ecssgyro.core.units import si_value
from ecssgyro.data.campaign import EolAllowance
from ecssgyro.verify.plot_data import PlotData

__all__ = [
    "InjectedFailure",
    "Judgement",
    "add_value",
    "allowances_for",
    "injected_failures",
    "timed_events",
]


@dataclass
class Judgement:
    """Values per unit and what they rest on; the engine turns it into a verdict."""

    per_unit: dict[str, list[float]]
    uncertainty: dict[str, float] = field(default_factory=dict)
    """Standard measurement uncertainty of each unit's values (the largest of them)."""
    bounds: dict[str, float] = field(default_factory=dict)
    """Where the analysis itself computed it at the requirement's confidence level (chi-square
    intervals, Clopper-Pearson counts): the one-sided bound of each unit's worst value. The
    engine forms value + z uncertainty otherwise (docs/statistics.md)."""
    records: dict[str, list[str]] = field(default_factory=dict)
    kernel: str = ""
    parameters: dict[str, Any] = field(default_factory=dict)
    note: str = ""
    plot: PlotData | None = None
    performance_type: str | None = None
    """Overrides the requirement's, where the metric fixes it (a template is a maximum)."""
    interpretation: str | None = None
    """Overrides the requirement's statistical interpretation where the metric fixes it: a
    stability is the variation over time of each unit (temporal), the worst unit deciding."""
    inconclusive: bool = False
    """The values meet the limit but their confidence interval reaches beyond it."""
    dimensionless_limit: float | None = None
    """The limit the values compare with when they are ratios to a template (then 1)."""
    ratio_of: str = "the template"
    """What the ratios are ratios of, for the report: 'the template', 'the allowed error'."""


def add_value(
    judgement: Judgement, unit: str, value: float, uncertainty: float, bound: float | None = None
) -> None:
    """One more value for a unit; the unit keeps the largest uncertainty of its values, and
    the largest of the upper bounds at the confidence level its analyses computed."""
    judgement.per_unit.setdefault(unit, []).append(value)
    judgement.uncertainty[unit] = max(judgement.uncertainty.get(unit, 0.0), uncertainty)
    if bound is not None:
        judgement.bounds[unit] = max(judgement.bounds.get(unit, -math.inf), bound)


def allowances_for(metric: str, allowances: Sequence[EolAllowance]) -> list[EolAllowance]:
    """The declared EOL allowances that add to a metric: its name, a glob or its family."""
    return [
        a
        for a in allowances
        if fnmatchcase(metric, a.metric) or metric == a.metric or metric.startswith(a.metric + ".")
    ]


def _time(text: str) -> float | None:
    try:
        return si_value(text.strip(), "time")
    except EcssGyroError:
        return None


def timed_events(events: list[str], name: str) -> list[float]:
    """Times (s) of the campaign events called `name`, e.g. '1800 s: power_on'."""
    times = []
    for event in events:
        when, _, what = event.partition(":")
        at = _time(when)
        if at is not None and what.strip() == name:
            times.append(at)
    return sorted(times)


@dataclass(frozen=True)
class InjectedFailure:
    """A failure the campaign says was injected: when, how long, on which axis."""

    kind: str
    start: float
    duration: float
    axis: str | None
    flagged_by_design: bool


_FAILURE = re.compile(
    r"^(?P<kind>\w+) failure(?: for (?P<duration>.+?))?(?: on (?P<axis>\S+))?"
    r"(?P<undetected> \(undetected\))?$"
)


def injected_failures(events: list[str]) -> list[InjectedFailure]:
    """The failure injections among the events ('200 s: frozen failure for 20 s on X')."""
    found = []
    for event in events:
        when, _, what = event.partition(":")
        at = _time(when)
        match = _FAILURE.match(what.strip())
        if at is None or match is None:
            continue
        duration = _time(match.group("duration")) if match.group("duration") else math.inf
        found.append(
            InjectedFailure(
                kind=match.group("kind"),
                start=at,
                duration=math.inf if duration is None else duration,
                axis=match.group("axis"),
                flagged_by_design=match.group("undetected") is None,
            )
        )
    return found
