"""The catalogue's references point at parts of the spec model and metrics that exist."""

from __future__ import annotations

import typing
from typing import Any

from pydantic import BaseModel

from ecssgyro.spec.model import REQUIREMENT_CLASSES, Defaults, Spec
from ecssgyro.standard import catalogue
from ecssgyro.standard.metrics import METRICS


def _models_in(annotation: Any) -> list[type[BaseModel]]:
    found: list[type[BaseModel]] = []
    stack = [annotation]
    while stack:
        current = stack.pop()
        if isinstance(current, type) and issubclass(current, BaseModel):
            found.append(current)
        stack.extend(typing.get_args(current))
    return found


def field_exists(path: tuple[str, ...]) -> bool:
    models: list[type[BaseModel]] = [Spec]
    for part in path:
        if part == "*":
            continue
        following: list[type[BaseModel]] = []
        hit = False
        for model in models:
            info = model.model_fields.get(part)
            if info is not None:
                hit = True
                following.extend(_models_in(info.annotation))
        if not hit:
            return False
        models = following
    return True


def test_every_field_reference_names_a_spec_field() -> None:
    missing = [
        (clause.id, str(reference))
        for clause in catalogue()
        for reference in clause.fulfilled_by
        if reference.kind == "field" and not field_exists(reference.path)
    ]
    assert not missing


def test_every_metric_reference_matches_a_metric_and_attributes_exist() -> None:
    problems = []
    for clause in catalogue():
        for reference in clause.fulfilled_by:
            if reference.kind == "field":
                continue
            matching = [m for m in METRICS if reference.matches_metric(m.name)]
            if not matching:
                problems.append((clause.id, str(reference), "no metric"))
            if reference.kind == "each":
                attribute = reference.attribute or ""
                for metric in matching:
                    fields = REQUIREMENT_CLASSES[metric.name].model_fields
                    if attribute not in fields and attribute not in Defaults.model_fields:
                        problems.append((clause.id, str(reference), metric.name))
    assert not problems


def test_every_metric_traces_to_clauses_the_catalogue_has() -> None:
    for metric in METRICS:
        for clause_id in filter(None, (metric.clause, *metric.also)):
            assert clause_id in catalogue(), (metric.name, clause_id)


def test_every_customer_clause_can_be_fulfilled() -> None:
    for clause in catalogue().customer_clauses():
        assert clause.fulfilled_by, clause.id
