"""Parameter fields for the FMM's YAML models, built on the spec package's `Quantity`.

Plain quantity fields (``RateQ`` and the like, in `ecssgyro.core.quantities`) take text with
a unit and give ``.si`` to the numerics, so specs, models and campaigns share one type.

`Param` is a model parameter in the sense of 5.5g: a nominal value, optionally a worst-case
value and a 1-sigma spread over the statistical ensemble of units (5.1), from which each
simulated unit draws its own value.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import cache
from typing import TYPE_CHECKING, Any, Literal, TypeAlias

import numpy as np
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    GetJsonSchemaHandler,
    TypeAdapter,
    create_model,
    model_validator,
)
from pydantic_core import core_schema

from ecssgyro.core.quantities import Quantity, quantity

#: The quantity type shared with the spec: the text as written and its SI value.
Q = Quantity


def q_type(dimension: str) -> Any:
    """The pydantic type of a quantity field of one dimension (no 'TBS' in an FMM)."""
    return quantity(dimension, tbs=False)


Case = Literal["nominal", "worst-case", "ensemble"]
Distribution = Literal["normal", "uniform"]


class _ParamBase(BaseModel):
    """Shared behaviour of the per-dimension parameter models built by `param_type`."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    @model_validator(mode="before")
    @classmethod
    def _bare_value_is_nominal(cls, data: Any) -> Any:
        if isinstance(data, str | int | float) and not isinstance(data, bool):
            return {"nominal": data}
        return data

    @classmethod
    def __get_pydantic_json_schema__(
        cls, schema: core_schema.CoreSchema, handler: GetJsonSchemaHandler
    ) -> dict[str, Any]:
        full = handler(schema)
        bare = {"type": "string", "description": "the nominal value alone, with its unit"}
        return {"anyOf": [bare, full]}

    def draw(self, case: Case, rng: np.random.Generator) -> float:
        """This parameter's SI value for one unit: nominal, worst case or an ensemble draw."""
        nominal: Q = getattr(self, "nominal")  # noqa: B009 - fields come from create_model
        worst: Q | None = getattr(self, "worst_case")  # noqa: B009
        spread: Q | None = getattr(self, "spread")  # noqa: B009
        distribution: str = getattr(self, "distribution")  # noqa: B009
        if case == "nominal":
            return nominal.si
        if case == "worst-case":
            return worst.si if worst is not None else nominal.si
        if spread is None or spread.si == 0.0:
            return nominal.si
        if distribution == "uniform":
            return nominal.si + spread.si * float(rng.uniform(-np.sqrt(3.0), np.sqrt(3.0)))
        return nominal.si + spread.si * float(rng.standard_normal())


@cache
def param_type(dimension: str) -> type[_ParamBase]:
    """The parameter model of one dimension (5.5g): a bare quantity is its nominal value."""
    name = "".join(part.capitalize() for part in dimension.split()) + "Parameter"
    qt = q_type(dimension)
    model: type[_ParamBase] = create_model(
        name,
        __base__=_ParamBase,
        __doc__=f"A model parameter of dimension {dimension}: nominal, worst case, spread.",
        nominal=(qt, Field(description="Value of the nominal unit.")),
        worst_case=(
            qt | None,
            Field(None, description="Worst-case value (5.5g), used to simulate the worst case."),
        ),
        spread=(
            qt | None,
            Field(None, description="1-sigma spread over the statistical ensemble of units (5.1)."),
        ),
        distribution=(
            Distribution,
            Field("normal", description="Distribution of the ensemble draw around nominal."),
        ),
    )
    return model


# Typed names for the model's fields; mypy sees the shared base, pydantic the real models.
if TYPE_CHECKING:
    RateParam: TypeAlias = _ParamBase
    AngleParam: TypeAlias = _ParamBase
    RatioParam: TypeAlias = _ParamBase
    ArwParam: TypeAlias = _ParamBase
    RrwParam: TypeAlias = _ParamBase
    RampParam: TypeAlias = _ParamBase
    TimeParam: TypeAlias = _ParamBase
    TempDiffParam: TypeAlias = _ParamBase
    RatePerTempParam: TypeAlias = _ParamBase
    RatePerTempRateParam: TypeAlias = _ParamBase
    RatioPerTempParam: TypeAlias = _ParamBase
    AnglePerTempParam: TypeAlias = _ParamBase
else:
    RateParam = param_type("angular rate")
    AngleParam = param_type("angle")
    RatioParam = param_type("ratio")
    ArwParam = param_type("angular random walk")
    RrwParam = param_type("rate random walk")
    RampParam = param_type("rate ramp")
    TimeParam = param_type("time")
    TempDiffParam = param_type("temperature difference")
    RatePerTempParam = param_type("rate per temperature")
    RatePerTempRateParam = param_type("rate per temperature rate")
    RatioPerTempParam = param_type("ratio per temperature")
    AnglePerTempParam = param_type("angle per temperature")


def zero(param: type[_ParamBase], unit: str) -> Any:
    """A default factory: the parameter with nominal value zero in `unit`."""
    return lambda: param.model_validate(f"0 {unit}")


def qdef(dimension: str, text: str) -> Callable[[], Quantity]:
    """A default factory for a quantity field: ``qdef("time", "0 s")``."""
    value: Quantity = TypeAdapter(q_type(dimension)).validate_python(text)
    return lambda: value
