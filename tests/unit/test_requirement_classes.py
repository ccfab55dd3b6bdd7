"""The requirement classes against the metric table: the table stays data, the classes typed.

Each metric's class inherits one class per parameter the table lists for it, so a procedure
narrows with `isinstance(requirement, WithPeriod)` and mypy sees `requirement.period`.
"""

from __future__ import annotations

import pytest

from ecssgyro.spec.model import (
    PARAMETER_CLASSES,
    POINTS_CLASSES,
    REQUIREMENT_CLASSES,
    Requirement,
    WithAntiAliasingExtras,
    WithObservationTime,
    WithPeriod,
    with_parameters,
)
from ecssgyro.standard.metrics import METRICS

BASE = list(Requirement.model_fields)


def test_each_parameter_class_declares_its_one_field() -> None:
    for name, kind in PARAMETER_CLASSES.items():
        assert [f for f in kind.model_fields if f not in BASE] == [name]
    for kind in POINTS_CLASSES.values():
        assert [f for f in kind.model_fields if f not in BASE] == ["points"]


@pytest.mark.parametrize("metric", METRICS, ids=lambda m: m.name)
def test_a_metric_class_has_exactly_the_table_fields_in_order(metric: object) -> None:
    from ecssgyro.standard.metrics import Metric

    assert isinstance(metric, Metric)
    model = REQUIREMENT_CLASSES[metric.name]
    extras = ["static_gain", "max_overshoot"] if metric.name == "anti-aliasing.template" else []
    assert list(model.model_fields) == BASE + list(metric.required + metric.optional) + extras
    for name in metric.required:
        assert model.model_fields[name].is_required(), f"{metric.name}.{name}"
    for name in metric.optional:
        assert not model.model_fields[name].is_required(), f"{metric.name}.{name}"


def test_a_requirement_narrows_to_its_parameters() -> None:
    stability = REQUIREMENT_CLASSES["bias.stability"].model_validate(
        {"id": "B-1", "metric": "bias.stability", "limit": "0.01 deg/h", "period": "30 d"}
    )
    assert isinstance(stability, WithPeriod)
    assert with_parameters(stability, WithPeriod).period is not None
    assert not isinstance(stability, WithAntiAliasingExtras)
    with pytest.raises(TypeError, match="does not take the WithAntiAliasingExtras fields"):
        with_parameters(stability, WithAntiAliasingExtras)


def test_a_parameter_outside_the_metric_is_an_unknown_key() -> None:
    import pydantic

    with pytest.raises(pydantic.ValidationError, match="Extra inputs are not permitted"):
        REQUIREMENT_CLASSES["noise.arw"].model_validate(
            {"id": "N-1", "metric": "noise.arw", "limit": "0.002 deg/sqrt(h)", "period": "1 h"}
        )
    assert "observation_time" in WithObservationTime.model_fields
