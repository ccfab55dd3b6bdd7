"""Every requirement of a spec against the figures of each candidate's data sheet.

A figure answers a requirement only when it is the same metric quoted the same way: the
performance type the requirement asks (after the spec's defaults), the life of its condition
set (EOL at no shorter a life than the spec's), every condition the requirement states (the
same observation time, period, range, ...), and a confidence level that does not differ. Then
the figure and the limit are compared in SI along the metric's bound: an upper bound is met by
a figure at or below it, a lower bound by one at or above. Anything else is "unknown" with the
reason; nothing is assumed in the candidate's favour or against it.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

from ecssgyro.core.quantities import Quantity, is_given
from ecssgyro.core.units import from_si
from ecssgyro.spec.candidates import CandidateSheet, Figure
from ecssgyro.spec.diff import same_value
from ecssgyro.spec.model import Requirement, Spec

Outcome = Literal["meets", "fails", "unknown", "not-applicable"]
OUTCOMES: tuple[Outcome, ...] = ("meets", "fails", "unknown", "not-applicable")

_UNIT = re.compile(r"^\s*[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?\s*(.*?)\s*$")


def unit_of(value: Quantity) -> str:
    """The unit a quantity was written in ('deg/h' of '0.01 deg/h'); '' for a bare number."""
    match = _UNIT.match(value.text)
    return match.group(1) if match else ""


def in_unit(value_si: float, unit: str) -> float:
    """An SI value in `unit` (a bare ratio stays a fraction), to 12 significant digits so that
    100 ppm read back is 100, not 99.99999999999999."""
    return float(f"{from_si(value_si, unit) if unit else value_si:.12g}")


def _in_sentence(title: str) -> str:
    """A metric title inside a sentence: 'Bias stability' -> 'bias stability', but an
    acronym or a symbol keeps its case ('Angular random walk N', 'to the MRF')."""
    return title[:1].lower() + title[1:] if title[1:2].islower() else title


@dataclass(frozen=True)
class Candidate:
    """A data sheet and the file it was read from."""

    path: Path
    sheet: CandidateSheet

    @property
    def name(self) -> str:
        return self.sheet.product.name


@dataclass(frozen=True)
class Answer:
    """How one candidate answers one requirement."""

    outcome: Outcome
    reason: str
    figure: Figure | None = None
    #: The figure and the margin in the limit's unit (numbers for a spreadsheet), and the
    #: margin in percent of the limit: positive inside the limit, negative outside.
    value: float | None = None
    margin: float | None = None
    margin_percent: float | None = None


@dataclass(frozen=True)
class Row:
    """One requirement and every candidate's answer, in the candidates' order."""

    requirement: Requirement
    limit: Quantity | None
    bound: Literal["upper", "lower"]
    performance_type: str | None
    answers: tuple[Answer, ...]

    @property
    def unit(self) -> str:
        return unit_of(self.limit) if self.limit is not None else ""


@dataclass(frozen=True)
class Comparison:
    """The spec, the candidates and one row per requirement."""

    spec: Spec
    candidates: tuple[Candidate, ...]
    rows: tuple[Row, ...]

    def counts(self, index: int) -> dict[Outcome, int]:
        """How many requirements candidate `index` meets, fails, leaves unknown, or are NA."""
        counts: dict[Outcome, int] = dict.fromkeys(OUTCOMES, 0)
        for row in self.rows:
            counts[row.answers[index].outcome] += 1
        return counts


def _life(spec: Spec, requirement: Requirement) -> str | None:
    """EOL or BOL from the requirement's condition set; None when the spec names no set."""
    name = spec.effective(requirement).conditions
    conditions = (spec.conditions or {}).get(name) if isinstance(name, str) else None
    return conditions.life if conditions is not None else None


def _mismatch(
    spec: Spec, requirement: Requirement, sheet: CandidateSheet, figure: Figure
) -> str | None:
    """Why `figure` does not answer `requirement` as quoted, or None when it does."""
    limit = requirement.limit
    assert isinstance(limit, Quantity)
    if figure.value.dimension != limit.dimension:
        return f"the figure is {figure.value.dimension}, the limit {limit.dimension}"
    effective = spec.effective(requirement)
    asked = effective.performance_type
    if not is_given(asked):
        return "the requirement states no performance type (nor do the spec's defaults)"
    if figure.performance_type != asked:
        given = figure.performance_type or "no performance type"
        return f"the sheet gives {given}, the requirement asks {asked}"
    level = effective.confidence_level
    if (
        figure.confidence_level is not None
        and isinstance(level, float)
        and abs(figure.confidence_level - level) > 1e-9
    ):
        return (
            f"the sheet states {100 * figure.confidence_level:g} % confidence, "
            f"the requirement {100 * level:g} %"
        )
    life = _life(spec, requirement)
    figure_life = sheet.life_of(figure)
    if life is not None and figure_life != life:
        quoted_life = f"at {figure_life}" if figure_life else "does not say EOL or BOL"
        return f"the requirement is at {life}, the sheet {quoted_life}"
    eol = spec.ensemble.eol if spec.ensemble is not None else None
    asked_life = eol.lifetime if eol is not None and not isinstance(eol, str) else None
    if life == "EOL" and isinstance(asked_life, Quantity):
        quoted = sheet.performances.lifetime
        if not isinstance(quoted, Quantity):
            return f"the sheet's EOL is of no stated life; the spec's EOL is at {asked_life}"
        if quoted.si < asked_life.si * (1 - 1e-9):
            return f"the sheet's EOL is at {quoted}, the spec's at {asked_life}"
    metric = requirement.metric_info
    for name in (*metric.required, *metric.optional):
        wanted = requirement.parameter(name)
        if name in ("points", "text") or not is_given(wanted):
            continue
        quoted_at = figure.parameter(name)
        label = name.replace("_", " ")
        if quoted_at is None:
            return f"the sheet does not state the {label} (the requirement: {_text(wanted)})"
        if not same_value(quoted_at, wanted):
            return (
                f"the sheet quotes it at {label} {_text(quoted_at)}, "
                f"the requirement at {_text(wanted)}"
            )
    return None


def _text(value: object) -> str:
    if isinstance(value, Quantity):
        return value.text
    low, high = getattr(value, "low", None), getattr(value, "high", None)
    if isinstance(low, Quantity) and isinstance(high, Quantity):
        return f"{low.text} to {high.text}"
    return str(value)


def answer(spec: Spec, requirement: Requirement, sheet: CandidateSheet) -> Answer:
    """One candidate's answer to one requirement (see the module's rules)."""
    tailoring = spec.tailoring_of(requirement.traced_clause)
    if tailoring is not None and tailoring.status == "not-applicable":
        return Answer("not-applicable", f"clause {tailoring.clause} is tailored out")
    metric = requirement.metric_info
    if metric.dimension is None:
        kind = "a template" if requirement.parameter("points") is not None else "a statement"
        return Answer("unknown", f"{kind}: no single data sheet figure answers it")
    limit = requirement.limit
    if not isinstance(limit, Quantity):
        return Answer("unknown", "the spec still has the limit to be specified")
    figures = [f for f in sheet.figures if f.metric == requirement.metric]
    if not figures:
        return Answer("unknown", f"the sheet gives no figure of {_in_sentence(metric.title)}")
    fitting = [f for f in figures if _mismatch(spec, requirement, sheet, f) is None]
    if not fitting:
        reason = _mismatch(spec, requirement, sheet, figures[0])
        return Answer("unknown", reason or "", figure=figures[0])
    upper = metric.bound == "upper"
    # several figures of the same quoting (one per axis, say): the worst one decides
    figure = max(fitting, key=lambda f: f.value.si if upper else -f.value.si)
    value = figure.value.si
    margin = limit.si - value if upper else value - limit.si
    unit = unit_of(limit)
    meets = margin >= 0.0
    sign = "≤" if upper else "≥"
    return Answer(
        "meets" if meets else "fails",
        f"{figure.value.text} {'meets' if meets else 'misses'} {sign} {limit.text}",
        figure=figure,
        value=in_unit(value, unit),
        margin=in_unit(margin, unit),
        margin_percent=100.0 * margin / limit.si if limit.si else None,
    )


def compare(spec: Spec, candidates: Sequence[Candidate]) -> Comparison:
    """Every requirement of `spec` against every candidate, in the spec's order."""
    rows = []
    for requirement in spec.requirements:
        limit = requirement.limit if isinstance(requirement.limit, Quantity) else None
        performance = spec.effective(requirement).performance_type
        rows.append(
            Row(
                requirement=requirement,
                limit=limit,
                bound=requirement.metric_info.bound,
                performance_type=performance if is_given(performance) else None,
                answers=tuple(answer(spec, requirement, c.sheet) for c in candidates),
            )
        )
    return Comparison(spec, tuple(candidates), tuple(rows))
