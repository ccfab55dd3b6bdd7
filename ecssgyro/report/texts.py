"""Spec values as report text: quantities as the user wrote them, limits with their bound.

Shared by every report (data sheet, ReqIF text, compliance matrix), so that a limit reads the
same everywhere: ``≤ 0.003 deg/sqrt(h) (max)``.
"""

from __future__ import annotations

from ecssgyro.spec.model import Requirement, Spec
from ecssgyro.spec.quantities import TBS, Quantity, Range, is_given

NOT_GIVEN = "not given"
NOT_SPECIFIED = "not specified"

#: Labels of the requirement parameters that say under which conditions a value holds.
CONDITION_LABELS: dict[str, str] = {
    "observation_time": "T",
    "period": "over",
    "temperature_range": "temperature",
    "temperature_slope": "slope",
    "magnetic_range": "field",
    "acceleration_range": "specific force",
    "input_range": "input",
    "off_duration": "off",
    "on_duration": "on",
    "environment": "after",
    "sampling_frequency": "at",
    "output": "output",
}


def text_of(value: object) -> str:
    """A spec value as the user wrote it: quantities keep their text, ranges read 'a to b'."""
    if value is None:
        return NOT_GIVEN
    if isinstance(value, Range):
        return f"{value.low.text} to {value.high.text}"
    if isinstance(value, Quantity):
        return value.text
    if isinstance(value, list | tuple):
        return ", ".join(text_of(item) for item in value)
    return str(value)


def specified_text(spec: Spec, requirement: Requirement) -> str:
    """'≤ 0.003 deg/sqrt(h) (max)': the bound, the limit as written and the performance type."""
    limit = requirement.limit
    if limit == TBS:
        return "TBS"
    if limit is None:
        return getattr(requirement, "text", None) or NOT_SPECIFIED
    sign = "≥" if requirement.metric_info.bound == "lower" else "≤"
    performance = spec.resolved(requirement, "performance_type")
    suffix = f" ({performance})" if is_given(performance) else ""
    return f"{sign} {text_of(limit)}{suffix}"


def conditions_text(requirement: Requirement) -> str:
    """The parameters a value holds under, e.g. 'over 24 h; T 1000 s'."""
    metric = requirement.metric_info
    parts = []
    for name in (*metric.required, *metric.optional):
        label = CONDITION_LABELS.get(name)
        value = getattr(requirement, name, None)
        if label is not None and is_given(value):
            parts.append(f"{label} {text_of(value)}")
    return "; ".join(parts)
