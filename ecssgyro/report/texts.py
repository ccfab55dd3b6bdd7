"""Spec values as report text: quantities as the user wrote them, limits with their bound.

Shared by every report (data sheet, ReqIF text, compliance matrix), so that a limit reads the
same everywhere: ``≤ 0.003 deg/sqrt(h) (max)``.
"""

from __future__ import annotations

import re
from decimal import Decimal, InvalidOperation

from ecssgyro.core.quantities import TBS, Quantity, Range, is_given
from ecssgyro.spec.model import AdevPoint, FilterPoint, PsdPoint, Requirement, Spec, WithText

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


#: A number in a report text: sign, digits, decimals and an optional exponent.
_NUMBER = re.compile(r"(?<![\w.])[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?(?![\w.])")
_VALUE_AND_UNIT = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*$")

#: Exponents of ten that read better written out (0.000015) than in e-notation (1.5e-05).
POSITIONAL_EXPONENTS = range(-6, 7)


def plain_number(text: str) -> str:
    """Every e-notation number of `text` written out, keeping its significant digits:
    ``1.521e-05 deg/sqrt(h)`` -> ``0.00001521 deg/sqrt(h)``. Numbers far from one (below
    1e-6, from 1e7) keep their exponent."""

    def written_out(match: re.Match[str]) -> str:
        token = match.group(0)
        if "e" not in token.lower():
            return token
        try:
            number = Decimal(token)
        except InvalidOperation:
            return token
        if number == 0:
            return "0"
        if number.adjusted() not in POSITIONAL_EXPONENTS:
            return token
        return format(number, "f")

    return _NUMBER.sub(written_out, text)


def two_significant(value: float, *, always_written_out: bool = False) -> str:
    """An uncertainty to two significant digits, written out: 1.521e-05 -> ``0.000015``
    (beside a value written out, however small: 9.8e-07 -> ``0.00000098``)."""
    text = f"{value:.2g}"
    return format(Decimal(text), "f") if always_written_out else plain_number(text)


def number_and_unit(text: str) -> tuple[float, str] | None:
    """A printed value split into its number and unit: ``-0.00085 deg/h`` -> (-0.00085,
    'deg/h'); None for text that does not start with a number (``template of 5 points``)."""
    match = _VALUE_AND_UNIT.match(text)
    if match is None:
        return None
    return float(match.group(1)), match.group(2)


def value_with_uncertainty(text: str, uncertainty: str | None) -> str:
    """``0.002022 ± 0.000015 deg/sqrt(h)``: the value as the engine printed it, the standard
    uncertainty to two significant digits, the unit once. Texts in different units (or that
    are not a number and a unit) are joined as they are."""
    if not uncertainty:
        return plain_number(text)
    value_match = _VALUE_AND_UNIT.match(text)
    uncertainty_match = _VALUE_AND_UNIT.match(uncertainty)
    if value_match is None or uncertainty_match is None:
        return f"{plain_number(text)} ± {plain_number(uncertainty)}"
    value, unit = value_match.groups()
    spread, spread_unit = uncertainty_match.groups()
    if unit != spread_unit:
        return f"{plain_number(text)} ± {plain_number(uncertainty)}"
    if float(spread) == 0.0:
        return plain_number(text)
    shown = plain_number(value)
    spread_text = two_significant(abs(float(spread)), always_written_out="e" not in shown.lower())
    joined = f"{shown} ± {spread_text}"
    return f"{joined} {unit}" if unit else joined


def performance_label(performance: str, bound: str) -> str:
    """The performance type as it reads beside a limit: the worst case of a lower limit
    (a bandwidth, a detection coverage) is its minimum, so ``max`` reads ``min`` there."""
    return "min" if bound == "lower" and performance == "max" else performance


def verdict_words(status: str) -> str:
    """A verdict as a reader says it: ``not-verified`` -> ``not verified``; ``non-compliant``
    keeps its hyphen, as in ECSS-E-ST-10-02."""
    return status if status == "non-compliant" else status.replace("-", " ")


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
        statement = requirement.text if isinstance(requirement, WithText) else None
        return statement or template_text(requirement) or NOT_SPECIFIED
    bound = requirement.metric_info.bound
    sign = "≥" if bound == "lower" else "≤"
    performance = spec.effective(requirement).performance_type
    suffix = f" ({performance_label(str(performance), bound)})" if is_given(performance) else ""
    return f"{sign} {text_of(limit)}{suffix}"


def _fr_text(multiple: float) -> str:
    """A frequency as the spec writes it against Fr: 'Fr/16', 'Fr', '6.25 Fr', '0 Hz'."""
    if multiple == 0.0:
        return "0 Hz"
    if multiple == 1.0:
        return "Fr"
    if multiple < 1.0 and abs(1.0 / multiple - round(1.0 / multiple)) < 1e-9:
        return f"Fr/{round(1.0 / multiple)}"
    return f"{multiple:g} Fr"


def template_text(requirement: Requirement) -> str | None:
    """A template requirement's points as one line ('ADEV ≤ 0.01 deg/h at 1 s; ...'), or
    None for a requirement with no points (or points still TBS)."""
    points = requirement.parameter("points")
    if not isinstance(points, list) or not points:
        return None
    return "; ".join(filter(None, (point_text(point) for point in points))) or None


def point_text(point: object) -> str:
    """One template point: 'ADEV ≤ 0.01 deg/h at 1 s', 'at Fr: gain ≥ -3 dB'; '' otherwise."""
    if isinstance(point, AdevPoint):
        return f"ADEV ≤ {point.adev} at {point.tau}"
    if isinstance(point, PsdPoint):
        return f"PSD ≤ {point.psd} at {point.frequency}"
    if isinstance(point, FilterPoint):
        checks = [f"gain ≥ {point.min_gain:g} dB"] if point.min_gain is not None else []
        if point.max_gain is not None:
            checks.append(f"gain ≤ {point.max_gain:g} dB")
        if point.max_phase is not None:
            checks.append(f"phase lag ≤ {point.max_phase}")
        return f"at {_fr_text(point.at)}: {', '.join(checks)}"
    return ""


def conditions_text(requirement: Requirement) -> str:
    """The parameters a value holds under, e.g. 'over 24 h; T 1000 s'."""
    metric = requirement.metric_info
    parts = []
    for name in (*metric.required, *metric.optional):
        label = CONDITION_LABELS.get(name)
        value = requirement.parameter(name)
        if label is not None and is_given(value):
            parts.append(f"{label} {text_of(value)}")
    return "; ".join(parts)


def margin_percent_text(percent: float | None) -> str:
    """A margin in percent of the limit, for the verify table and every report: whole
    percent, except that a margin short of 100 % or above 0 never rounds onto them (a
    value at 99.7 % of the way to zero is not 'all margin', one just inside is not 'none')."""
    if percent is None:
        return "-"
    if 99.5 <= percent < 100.0:
        return f"+{min(percent, 99.99):.2f} %"
    if 0.0 < abs(percent) < 0.5:
        return f"{percent:+.2g} %"
    return f"{percent:+.0f} %"
