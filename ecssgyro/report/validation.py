"""The view of a model validation (5.5c, 5.5i): one row per quantity and record, in the
model file's units, and the FMM description's validation status built from it."""

from __future__ import annotations

from dataclasses import dataclass

from ecssgyro.core.tolerance import percent
from ecssgyro.core.units import from_si
from ecssgyro.core.version import __version__
from ecssgyro.report.views import Header
from ecssgyro.validation.model_check import NOT_COMPARED, Comparison, ModelValidation


@dataclass(frozen=True)
class ComparisonRow:
    quantity: str
    unit: str
    axis: str
    record: str
    predicted: str
    measured: str
    allowed: str
    estimator: str
    agreement: str


@dataclass(frozen=True)
class ValidationView:
    header: Header
    model: str
    campaign: str
    level: str
    status: str
    summary: str
    criterion: str
    rows: tuple[ComparisonRow, ...]
    skipped: tuple[str, ...]
    not_compared: tuple[str, ...]


def _shown(value: float, unit: str) -> str:
    return f"{from_si(value, unit):.4g} {unit}" if unit else f"{value:.4g}"


def _row(c: Comparison) -> ComparisonRow:
    unit = c.display_unit
    spread = f" (model spread {_shown(c.spread, unit)})" if c.spread else ""
    measured = (
        f"< {_shown(c.measured, unit)} (bound)"
        if c.bound
        else f"{_shown(c.measured, unit)} ± {_shown(c.uncertainty, unit)}"
    )
    return ComparisonRow(
        c.quantity,
        c.unit,
        c.axis,
        c.record,
        _shown(c.predicted, unit) + spread,
        measured,
        "model value under the bound"
        if c.bound and not c.spread
        else ("± " if not c.bound else "bound + ") + _shown(c.allowed, unit),
        c.estimator,
        c.agreement,
    )


def status_lines(validation: ModelValidation) -> tuple[str, ...]:
    """The validation status and open issues of the FMM description (A.2.1<1>)."""
    count = len(validation.comparisons)
    if validation.status == "not checked":
        head = f"Not validated: the campaign '{validation.campaign}' gave nothing to compare."
    elif validation.status == "validated":
        head = (
            f"Validated against the campaign '{validation.campaign}': all {count} comparisons "
            f"agree at {percent(validation.level)} (5.5c, 5.5i)."
        )
    else:
        wrong = ", ".join(validation.disagreeing)
        head = (
            f"Not validated against the campaign '{validation.campaign}': {wrong} disagree "
            f"with the measured records at {percent(validation.level)}."
        )
    issues = tuple(f"Open issue, not yet compared with test data: {item}." for item in NOT_COMPARED)
    return (head, *issues, *(f"Record left out: {s}" for s in validation.skipped))


def validation_view(validation: ModelValidation) -> ValidationView:
    agreeing = sum(c.agreement == "agrees" for c in validation.comparisons)
    return ValidationView(
        header=Header(
            document_id=f"VAL-{validation.model}",
            issue="1",
            title=validation.model,
            customer="",
            date="",
            report_title="FMM validation (ECSS-E-ST-60-21C 5.5c, 5.5i)",
            generator=f"ecssgyro {__version__}",
        ),
        model=validation.model,
        campaign=validation.campaign,
        level=percent(validation.level),
        status=validation.status,
        summary=status_lines(validation)[0]
        + (
            f" {agreeing} of {len(validation.comparisons)} comparisons agree."
            if validation.status == "not validated"
            else ""
        ),
        criterion=(
            "A measured value agrees with the model when their difference is within z times "
            "the root sum of squares of the measurement's standard uncertainty and the "
            "model's spread over units, z the two-sided normal quantile at the level; a "
            "term the record cannot show is an upper bound, and agrees when the model's "
            "value (less z spreads) lies under it."
        ),
        rows=tuple(_row(c) for c in validation.comparisons),
        skipped=validation.skipped,
        not_compared=NOT_COMPARED,
    )
