"""Two issues of a spec compared: what changed, in which direction, and which verdicts it reaches.

A limit is compared in SI along its metric's bound, so ``1 deg/h`` -> ``3600 deg/h`` is relaxed
for an upper bound and tightened for a lower one, and ``100 ppm`` -> ``0.01 %`` is the same
limit rewritten. A requirement is compared with its defaults applied (a default performance
type that changed changes every requirement that takes it). Changes a verdict depends on
(limit, statistics, conditions, methods, parameters, tailoring to or from not applicable)
are told apart from the editorial ones (title, rationale, a value rewritten in other units),
so that the ids to verify again are exactly the ones whose verdict may differ.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from typing import Any, Literal

from pydantic import BaseModel

from ecssgyro.core.quantities import TBS, Quantity, Range
from ecssgyro.spec.loader import LoadedSpec
from ecssgyro.spec.model import (
    AdevPoint,
    FilterPoint,
    PsdPoint,
    Requirement,
    Spec,
    Tailoring,
)
from ecssgyro.spec.rules import Review, completeness

#: How a value moved: along the bound for limits, in extent for ranges, else just changed.
Direction = Literal[
    "tightened",
    "relaxed",
    "rewritten",
    "specified",
    "opened",
    "added",
    "removed",
    "widened",
    "narrowed",
    "moved",
    "changed",
]

#: A spec value as the model holds it: a quantity, a range, text, a number, a list of them.
Value = Any

#: Relative difference under which two SI values are the same number written differently.
SAME_SI = 1e-9

#: The requirement fields that do not change what is asked: wording around the requirement.
EDITORIAL = ("title", "rationale", "note")


@dataclass(frozen=True)
class Change:
    """One difference in a requirement (or in a section of the spec)."""

    aspect: str
    old: Value
    new: Value
    direction: Direction
    #: Whether a verdict given under the old value may not hold under the new one.
    affects_verdict: bool
    #: new / old in SI for a limit or a template point, when both are numbers.
    ratio: float | None = None
    detail: str = ""


RequirementStatus = Literal["added", "removed", "changed"]


@dataclass(frozen=True)
class RequirementDiff:
    """A requirement added, removed or changed between the issues."""

    id: str
    status: RequirementStatus
    metric: str
    title: str
    #: The requirement as it stands: the new one, or the old one when removed.
    requirement: Requirement
    changes: tuple[Change, ...] = ()

    @property
    def affects_verdict(self) -> bool:
        return self.status != "changed" or any(c.affects_verdict for c in self.changes)


@dataclass(frozen=True)
class TailoringDiff:
    """The tailoring of one clause in each issue (absent = applicable as written)."""

    clause: str
    old: Tailoring | None
    new: Tailoring | None
    changes: tuple[Change, ...]
    #: Requirements (of either issue) tracing to the clause.
    requirements: tuple[str, ...]

    @property
    def affects_verdict(self) -> bool:
        return any(c.affects_verdict for c in self.changes)


@dataclass(frozen=True)
class SectionChange:
    """A value outside the requirements that changed, and the verdicts that read it."""

    path: str
    old: Value
    new: Value
    #: Requirements whose verdict reads this value, and why.
    reaches: tuple[str, ...]
    why: str


@dataclass(frozen=True)
class Coverage:
    """Clauses of the standard covered by a requirement, and those left to be specified."""

    traced_gained: tuple[str, ...]
    traced_lost: tuple[str, ...]
    #: Customer clauses the new issue leaves to be specified that the old one specified.
    newly_open: tuple[str, ...]
    #: Customer clauses the new issue specifies that the old one left open.
    newly_specified: tuple[str, ...]


@dataclass(frozen=True)
class SpecDiff:
    """Everything that differs between two issues of a spec."""

    old: Spec
    new: Spec
    requirements: tuple[RequirementDiff, ...]
    tailoring: tuple[TailoringDiff, ...]
    sections: tuple[SectionChange, ...]
    coverage: Coverage

    @property
    def unchanged(self) -> bool:
        return not (self.requirements or self.tailoring or self.sections) and self.coverage == (
            Coverage((), (), (), ())
        )

    def reaching(self) -> dict[str, list[str]]:
        """Requirement id -> why its verdict may not hold any more, for every id of either
        issue that a change reaches (its own, its clause's tailoring, a section it reads)."""
        reasons: dict[str, list[str]] = {}
        for entry in self.requirements:
            if entry.affects_verdict:
                why = [c.aspect for c in entry.changes if c.affects_verdict] or [entry.status]
                reasons.setdefault(entry.id, []).extend(why)
        for tailoring in self.tailoring:
            if tailoring.affects_verdict:
                for rid in tailoring.requirements:
                    reasons.setdefault(rid, []).append(f"tailoring of {tailoring.clause}")
        for section in self.sections:
            for rid in section.reaches:
                reasons.setdefault(rid, []).append(section.path)
        return {rid: list(dict.fromkeys(why)) for rid, why in reasons.items()}

    def to_verify(self) -> tuple[str, ...]:
        """Ids of the new issue to verify again: added, or reached by a change; in spec order."""
        reached = self.reaching()
        return tuple(r.id for r in self.new.requirements if r.id in reached)


# --- values -------------------------------------------------------------------------------------


def same_value(a: Value, b: Value) -> bool:
    """Equal as the spec means them: quantities and ranges by their SI values."""
    if isinstance(a, Quantity) and isinstance(b, Quantity):
        return a.dimension == b.dimension and _close(a.si, b.si)
    if isinstance(a, Range) and isinstance(b, Range):
        return same_value(a.low, b.low) and same_value(a.high, b.high)
    if isinstance(a, list | tuple) and isinstance(b, list | tuple):
        return len(a) == len(b) and all(same_value(x, y) for x, y in zip(a, b, strict=True))
    if isinstance(a, float) and isinstance(b, float):
        return _close(a, b)
    return bool(a == b)


def _close(a: float, b: float) -> bool:
    return math.isclose(a, b, rel_tol=SAME_SI, abs_tol=0.0)


def _written(value: Value) -> Value:
    """What the user wrote, to tell a rewritten value from an unchanged one."""
    if isinstance(value, Quantity):
        return value.text
    if isinstance(value, Range):
        return (value.low.text, value.high.text)
    if isinstance(value, list | tuple):
        return tuple(_written(item) for item in value)
    return value


def along_bound(old: Value, new: Value, bound: str) -> tuple[Direction, float | None]:
    """How a limit moved along its bound: an upper bound is tightened when it falls, a lower
    one when it rises; compared in SI. TBS -> value is 'specified', value -> TBS 'opened'."""
    if isinstance(old, Quantity) and isinstance(new, Quantity):
        if same_value(old, new):
            return "rewritten", 1.0
        ratio = new.si / old.si if old.si != 0.0 else None
        lower = new.si < old.si
        tighter = lower if bound == "upper" else not lower
        return ("tightened" if tighter else "relaxed"), ratio
    if old is None and new is not None:
        return ("specified" if new != TBS else "opened"), None
    if old == TBS and new not in (None, TBS):
        return "specified", None
    if new in (None, TBS):
        return ("opened" if new == TBS else "removed"), None
    return "changed", None


def range_direction(old: Range, new: Range) -> Direction:
    """A range widened (contains the old one), narrowed (inside it) or moved."""
    if same_value(old, new):
        return "rewritten"
    if new.low.si <= old.low.si and new.high.si >= old.high.si:
        return "widened"
    if new.low.si >= old.low.si and new.high.si <= old.high.si:
        return "narrowed"
    return "moved"


def _value_change(aspect: str, old: Value, new: Value, affects: bool = True) -> Change | None:
    """A parameter's change, or None when it is the same value written the same way."""
    if same_value(old, new):
        if _written(old) == _written(new):
            return None
        return Change(aspect, old, new, "rewritten", affects_verdict=False)
    if isinstance(old, Range) and isinstance(new, Range):
        return Change(aspect, old, new, range_direction(old, new), affects)
    if old is None or old == TBS or new is None or new == TBS:
        direction, _ = along_bound(old, new, "upper")
        return Change(aspect, old, new, direction, affects)
    return Change(aspect, old, new, "changed", affects)


# --- template points ------------------------------------------------------------------------------


def _point_key(point: Any) -> tuple[float, str]:
    """Where a template point sits: its tau, Fourier frequency or multiple of Fr."""
    if isinstance(point, AdevPoint):
        return point.tau.si, point.tau.text
    if isinstance(point, PsdPoint):
        return point.frequency.si, point.frequency.text
    if isinstance(point, FilterPoint):
        return point.at, f"{point.at:g} Fr"
    raise TypeError(f"not a template point: {point!r}")


#: The checks of a template point, each with its bound: (field, upper or lower).
_POINT_CHECKS: dict[type, tuple[tuple[str, str], ...]] = {
    AdevPoint: (("adev", "upper"),),
    PsdPoint: (("psd", "upper"),),
    FilterPoint: (("min_gain", "lower"), ("max_gain", "upper"), ("max_phase", "upper")),
}


def _point_changes(old: Any, new: Any) -> Iterator[Change]:
    """Template points matched by abscissa: a check tightened or relaxed along its own bound,
    a point added (a new constraint: tightened) or removed (relaxed)."""
    old_points = {_point_key(p)[0]: p for p in (old if isinstance(old, list) else [])}
    new_points = {_point_key(p)[0]: p for p in (new if isinstance(new, list) else [])}
    if not isinstance(old, list) or not isinstance(new, list):
        if not same_value(old, new):
            direction, _ = along_bound(old if old else None, new if new else None, "upper")
            yield Change("points", old, new, direction, affects_verdict=True)
        return
    keys = sorted({*old_points, *new_points})
    for key in keys:
        before, after = old_points.get(key), new_points.get(key)
        where = _point_key(after if after is not None else before)[1]
        if before is None:
            yield Change(f"point at {where}", None, after, "tightened", True, detail="added")
            continue
        if after is None:
            yield Change(f"point at {where}", before, None, "relaxed", True, detail="removed")
            continue
        for name, bound in _POINT_CHECKS[type(before)]:
            a, b = getattr(before, name), getattr(after, name)
            if a is None and b is None:
                continue
            label = f"point at {where}: {name.replace('_', ' ')}"
            if isinstance(a, float | int) and isinstance(b, float | int):  # decibels
                if a == b:
                    continue
                tighter = (b < a) if bound == "upper" else (b > a)
                yield Change(label, a, b, "tightened" if tighter else "relaxed", True)
                continue
            if a is None or b is None:
                yield Change(label, a, b, "tightened" if a is None else "relaxed", True)
                continue
            direction, ratio = along_bound(a, b, bound)
            if direction == "rewritten" and _written(a) == _written(b):
                continue
            yield Change(label, a, b, direction, direction != "rewritten", ratio)


# --- requirements ---------------------------------------------------------------------------------


def _parameter_names(requirement: Requirement) -> tuple[str, ...]:
    """The fields of a requirement's own metric besides its limit (points included)."""
    names = set(type(requirement).model_fields) - set(Requirement.model_fields)
    return tuple(sorted(names))


def requirement_changes(
    old_spec: Spec, old: Requirement, new_spec: Spec, new: Requirement
) -> tuple[Change, ...]:
    """Every difference between two issues of one requirement, its defaults applied."""
    changes: list[Change] = []
    if old.metric != new.metric:
        changes.append(Change("metric", old.metric, new.metric, "changed", True))
    if not (same_value(old.limit, new.limit) and _written(old.limit) == _written(new.limit)):
        direction, ratio = along_bound(old.limit, new.limit, new.metric_info.bound)
        if old.metric_info.dimension != new.metric_info.dimension:
            direction, ratio = "changed", None
        changes.append(
            Change("limit", old.limit, new.limit, direction, direction != "rewritten", ratio)
        )
    before, after = old_spec.effective(old), new_spec.effective(new)
    for aspect, a, b in (
        ("performance type", before.performance_type, after.performance_type),
        ("confidence level", before.confidence_level, after.confidence_level),
        (
            "statistical interpretation",
            before.statistical_interpretation,
            after.statistical_interpretation,
        ),
        ("conditions", before.conditions, after.conditions),
        ("verification", sorted(before.verification or []), sorted(after.verification or [])),
        ("phase", before.phase, after.phase),
        ("clause", old.traced_clause, new.traced_clause),
    ):
        change = _value_change(aspect, a, b)
        if change is not None and aspect == "confidence level":
            # a higher level asks more of the same value: tightened
            change = _ordered(aspect, a, b, higher_is_tighter=True) or change
        if change is not None:
            changes.append(change)
    if before.conditions == after.conditions and isinstance(after.conditions, str):
        changed = _changed_fields(
            (old_spec.conditions or {}).get(after.conditions),
            (new_spec.conditions or {}).get(after.conditions),
        )
        if changed:
            changes.append(
                Change(
                    "conditions",
                    after.conditions,
                    after.conditions,
                    "changed",
                    True,
                    detail=f"set '{after.conditions}' changed: {', '.join(changed)}",
                )
            )
    old_fields, new_fields = dict(old), dict(new)
    names = dict.fromkeys((*_parameter_names(old), *_parameter_names(new)))
    for name in names:
        a, b = old_fields.get(name), new_fields.get(name)
        if name == "points":
            changes.extend(_point_changes(a, b))
            continue
        change = _value_change(name.replace("_", " "), a, b)
        if change is not None and name == "max_overshoot":
            change = _ordered(change.aspect, a, b, higher_is_tighter=False) or change
        if change is not None:
            changes.append(change)
    for name in EDITORIAL:
        change = _value_change(name, old_fields.get(name), new_fields.get(name), affects=False)
        if change is not None:
            changes.append(change)
    return tuple(changes)


def _ordered(aspect: str, a: Value, b: Value, *, higher_is_tighter: bool) -> Change | None:
    """The change of a plain number whose direction is known (a confidence level, an
    overshoot in dB); None unless both are numbers and differ."""
    if isinstance(a, float) and isinstance(b, float) and a != b:
        tighter = b > a if higher_is_tighter else b < a
        return Change(aspect, a, b, "tightened" if tighter else "relaxed", True)
    return None


def _changed_fields(old: Any, new: Any) -> list[str]:
    """The fields of two pydantic models (or None) that hold different values."""
    if old is None or new is None:
        return [] if old is new else ["(whole set)"]
    names = dict.fromkeys((*type(old).model_fields, *type(new).model_fields))
    return [n for n in names if not same_value(getattr(old, n, None), getattr(new, n, None))]


def _requirement_diffs(old: Spec, new: Spec) -> Iterator[RequirementDiff]:
    old_by_id = {r.id: r for r in old.requirements}
    new_ids = {r.id for r in new.requirements}
    for requirement in new.requirements:
        title = requirement.title or requirement.metric_info.title
        before = old_by_id.get(requirement.id)
        if before is None:
            yield RequirementDiff(requirement.id, "added", requirement.metric, title, requirement)
            continue
        changes = requirement_changes(old, before, new, requirement)
        if changes:
            yield RequirementDiff(
                requirement.id, "changed", requirement.metric, title, requirement, changes
            )
    for requirement in old.requirements:
        if requirement.id not in new_ids:
            title = requirement.title or requirement.metric_info.title
            yield RequirementDiff(requirement.id, "removed", requirement.metric, title, requirement)


# --- tailoring ------------------------------------------------------------------------------------


def _tailoring_diffs(old: Spec, new: Spec) -> Iterator[TailoringDiff]:
    clauses = dict.fromkeys([t.clause for t in old.tailoring] + [t.clause for t in new.tailoring])
    for clause in clauses:
        before, after = old.tailoring_of(clause), new.tailoring_of(clause)
        status_before = before.status if before else "applicable"
        status_after = after.status if after else "applicable"
        changes: list[Change] = []
        if status_before != status_after:
            reaches_na = "not-applicable" in (status_before, status_after)
            changes.append(Change("status", status_before, status_after, "changed", reaches_na))
        for name in ("text", "rationale"):
            a = getattr(before, name) if before else None
            b = getattr(after, name) if after else None
            if a != b:
                why = "no verdict reads it; review the requirements tracing here"
                changes.append(Change(name, a, b, "changed", False, detail=why))
        if changes:
            tracing = [
                r.id for r in (*new.requirements, *old.requirements) if r.traced_clause == clause
            ]
            yield TailoringDiff(
                clause, before, after, tuple(changes), tuple(dict.fromkeys(tracing))
            )


# --- sections -------------------------------------------------------------------------------------

#: The sections compared elsewhere: the requirements and tailoring have their own diffs.
_OWN_DIFFS = ("requirements", "tailoring")


def _leaves(value: Any, path: str) -> Iterator[tuple[str, Any]]:
    """(dotted path, value) of every leaf of a model, mapping or list."""
    if isinstance(value, BaseModel):
        for name in type(value).model_fields:
            yield from _leaves(getattr(value, name), f"{path}.{name}" if path else name)
    elif isinstance(value, dict):
        for key, item in value.items():
            yield from _leaves(item, f"{path}.{key}")
    elif isinstance(value, list) and any(isinstance(item, BaseModel) for item in value):
        for index, item in enumerate(value):
            yield from _leaves(item, f"{path}[{index}]")
    else:
        yield path, value


def _section_changes(old: Spec, new: Spec) -> Iterator[SectionChange]:
    before: dict[str, Any] = {}
    after: dict[str, Any] = {}
    for name in Spec.model_fields:
        if name in _OWN_DIFFS:
            continue
        before.update(_leaves(getattr(old, name), name))
        after.update(_leaves(getattr(new, name), name))
    for path in dict.fromkeys((*before, *after)):
        a, b = before.get(path), after.get(path)
        if same_value(a, b) and _written(a) == _written(b):
            continue
        reaches, why = _readers(path, old, new)
        yield SectionChange(path, a, b, reaches, why)


def _readers(path: str, old: Spec, new: Spec) -> tuple[tuple[str, ...], str]:
    """The requirements whose verdict reads the value at `path`, and why (the verification
    engine reads the defaults, the condition sets, the ensemble, the outputs and the PSD
    convention; nothing else outside the requirements)."""
    both = (*new.requirements, *old.requirements)
    section, _, rest = path.partition(".")
    section = section.split("[", 1)[0]
    chosen: Iterable[Requirement] = ()
    why = "no verdict reads it"
    if section == "defaults":
        name = rest.split(".", 1)[0]
        chosen = [r for r in both if getattr(r, name, None) is None]
        why = f"the requirements that take the default {name}"
    elif section == "conditions":
        name = rest.split(".", 1)[0]
        chosen = [r for r, spec in _with_spec(old, new) if spec.effective(r).conditions == name]
        why = f"the requirements under condition set '{name}'"
    elif section == "ensemble":
        chosen = [
            r
            for r, spec in _with_spec(old, new)
            if "test" in (spec.effective(r).verification or [])
        ]
        why = "every verdict on test values (ensemble size and EOL, 5.1.2)"
    elif section == "outputs":
        chosen = [r for r in both if r.parameter("output") is not None]
        why = "the requirements on a named output"
    elif section == "psd_sidedness":
        chosen = [r for r in both if r.metric == "noise.psd-template"]
        why = "the PSD templates (one-sided, 5.4.3.2a.1)"
    ids = tuple(dict.fromkeys(r.id for r in chosen))
    return ids, why


def _with_spec(old: Spec, new: Spec) -> Iterator[tuple[Requirement, Spec]]:
    yield from ((r, new) for r in new.requirements)
    yield from ((r, old) for r in old.requirements)


# --- coverage -------------------------------------------------------------------------------------


def _open_clauses(loaded: LoadedSpec) -> set[str]:
    return {f.clause for f in completeness(Review(loaded)) if f.clause}


def _coverage(old: LoadedSpec, new: LoadedSpec) -> Coverage:
    traced_old = {r.traced_clause for r in old.spec.requirements}
    traced_new = {r.traced_clause for r in new.spec.requirements}
    open_old, open_new = _open_clauses(old), _open_clauses(new)
    return Coverage(
        traced_gained=tuple(sorted(traced_new - traced_old, key=_clause_order)),
        traced_lost=tuple(sorted(traced_old - traced_new, key=_clause_order)),
        newly_open=tuple(sorted(open_new - open_old, key=_clause_order)),
        newly_specified=tuple(sorted(open_old - open_new, key=_clause_order)),
    )


def _clause_order(clause: str) -> tuple[Any, ...]:
    """'5.4.10.2a' after '5.4.9.1a': numbers compare as numbers."""
    return tuple(int(p) if p.isdigit() else p for p in re.findall(r"\d+|[A-Za-z]+", clause))


def diff_specs(old: LoadedSpec, new: LoadedSpec) -> SpecDiff:
    """What changed from issue `old` to issue `new` of a spec."""
    return SpecDiff(
        old=old.spec,
        new=new.spec,
        requirements=tuple(_requirement_diffs(old.spec, new.spec)),
        tailoring=tuple(_tailoring_diffs(old.spec, new.spec)),
        sections=tuple(_section_changes(old.spec, new.spec)),
        coverage=_coverage(old, new),
    )
