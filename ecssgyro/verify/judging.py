"""Small helpers the procedures share: filling a `Judgement`, reading campaign events."""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from ecssgyro.errors import EcssGyroError
from ecssgyro.units import si_value
from ecssgyro.verify.procedures import Judgement, add_value, allowances_for

__all__ = [
    "InjectedFailure",
    "Judgement",
    "add_value",
    "allowances_for",
    "injected_failures",
    "timed_events",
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
