"""Small helpers the procedures share to fill a `Judgement`."""

from __future__ import annotations

import re

from ecssgyro.verify.procedures import Judgement


def add_value(judgement: Judgement, unit: str, value: float, uncertainty: float) -> None:
    """One more value for a unit; the unit keeps the largest uncertainty of its values."""
    judgement.per_unit.setdefault(unit, []).append(value)
    judgement.uncertainty[unit] = max(judgement.uncertainty.get(unit, 0.0), uncertainty)


_EVENT = re.compile(r"^\s*([-+]?\d+(?:\.\d*)?(?:[eE][-+]?\d+)?)\s*s\s*:\s*(.+?)\s*$")


def timed_events(events: list[str], name: str) -> list[float]:
    """Times (s) of the campaign events called `name`, e.g. '1800 s: power_on'."""
    times = []
    for event in events:
        match = _EVENT.match(event)
        if match and match.group(2) == name:
            times.append(float(match.group(1)))
    return sorted(times)
