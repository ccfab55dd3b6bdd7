"""Parameter fields for the FMM's YAML models, built on the spec package's `Quantity`.

Plain quantity fields (``RateQ`` and the like, in `ecssgyro.core.quantities`) take text with
a unit and give ``.si`` to the numerics, so specs, models and campaigns share one type.

`Param` is a model parameter in the sense of 5.5g: a nominal value, optionally a worst-case
value and a 1-sigma spread over the statistical ensemble of units (5.1), from which each
simulated unit draws its own value.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    GetCoreSchemaHandler,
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


class Parameter(BaseModel):
    """A model parameter (5.5g): nominal value, worst case and spread over the ensemble.

    Fields are typed here for mypy and the report; `param_type` builds the validating model
    of one dimension on this base, and `ParameterOf` puts it behind an `Annotated` type."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    nominal: Quantity
    worst_case: Quantity | None = None
    spread: Quantity | None = None
    distribution: Distribution = "normal"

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
        nominal, worst, spread = self.nominal, self.worst_case, self.spread
        if case == "nominal":
            return nominal.si
        if case == "worst-case":
            return worst.si if worst is not None else nominal.si
        if spread is None or spread.si == 0.0:
            return nominal.si
        if self.distribution == "uniform":
            return nominal.si + spread.si * float(rng.uniform(-np.sqrt(3.0), np.sqrt(3.0)))
        return nominal.si + spread.si * float(rng.standard_normal())


@cache
def param_type(dimension: str) -> type[Parameter]:
    """The parameter model of one dimension (5.5g): a bare quantity is its nominal value."""
    name = "".join(part.capitalize() for part in dimension.split()) + "Parameter"
    qt = q_type(dimension)
    model: type[Parameter] = create_model(
        name,
        __base__=Parameter,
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


@dataclass(frozen=True)
class ParameterOf:
    """`Annotated` metadata: a `Parameter` field of one dimension,
    ``Annotated[Parameter, ParameterOf("angular rate")]``."""

    dimension: str

    def __get_pydantic_core_schema__(
        self, source: Any, handler: GetCoreSchemaHandler
    ) -> core_schema.CoreSchema:
        return handler.generate_schema(param_type(self.dimension))


RateParam = Annotated[Parameter, ParameterOf("angular rate")]
AngleParam = Annotated[Parameter, ParameterOf("angle")]
RatioParam = Annotated[Parameter, ParameterOf("ratio")]
ArwParam = Annotated[Parameter, ParameterOf("angular random walk")]
RrwParam = Annotated[Parameter, ParameterOf("rate random walk")]
RampParam = Annotated[Parameter, ParameterOf("rate ramp")]
TimeParam = Annotated[Parameter, ParameterOf("time")]
TempDiffParam = Annotated[Parameter, ParameterOf("temperature difference")]
RatePerTempParam = Annotated[Parameter, ParameterOf("rate per temperature")]
RatePerTempRateParam = Annotated[Parameter, ParameterOf("rate per temperature rate")]
RatioPerTempParam = Annotated[Parameter, ParameterOf("ratio per temperature")]
AnglePerTempParam = Annotated[Parameter, ParameterOf("angle per temperature")]
RatePerFluxParam = Annotated[Parameter, ParameterOf("rate per flux density")]
RatePerAccelParam = Annotated[Parameter, ParameterOf("rate per acceleration")]
RatePerAccelSquaredParam = Annotated[Parameter, ParameterOf("rate per acceleration squared")]


def zero(dimension: str, unit: str) -> Callable[[], Parameter]:
    """A default factory: the parameter of `dimension` with nominal value zero in `unit`."""
    return lambda: param_type(dimension).model_validate(f"0 {unit}")


def qdef(dimension: str, text: str) -> Callable[[], Quantity]:
    """A default factory for a quantity field: ``qdef("time", "0 s")``."""
    value: Quantity = TypeAdapter(q_type(dimension)).validate_python(text)
    return lambda: value
