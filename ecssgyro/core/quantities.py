"""Reusable pydantic types for quantities with units, ranges, decibels and "to be specified".

A spec writes every quantity with its unit (``0.005 deg/sqrt(h)``); the model keeps what was
written (for reports in the user's units) and the SI value (for computation). ``TBS`` marks a
value the customer still has to specify: it validates, and the checker reports it.
"""

from __future__ import annotations

import re
import typing
from dataclasses import dataclass
from typing import Annotated, Any, Literal

from pydantic import GetCoreSchemaHandler, PlainSerializer, PlainValidator, WithJsonSchema
from pydantic_core import core_schema

from ecssgyro.core.errors import UnitError
from ecssgyro.core.units import DIMENSIONS, parse_quantity, to_si, unit_pattern

#: The marker of a value the customer has not specified yet.
TBS: Literal["TBS"] = "TBS"
ToBeSpecified = Literal["TBS"]


@dataclass(frozen=True)
class Quantity:
    """A value as the user wrote it, with its SI equivalent."""

    text: str
    si: float
    dimension: str

    def __str__(self) -> str:
        return self.text


def _is_tbs(value: object) -> bool:
    return isinstance(value, str) and value.strip().upper() in {"TBS", "TBD"}


def _reader(dimensions: tuple[str, ...], allow_tbs: bool) -> Any:
    def read(value: object) -> Quantity | str:
        if isinstance(value, Quantity):
            if value.dimension in dimensions:
                return value
            raise ValueError(f"expected {' or '.join(dimensions)}, got {value.dimension}")
        if allow_tbs and _is_tbs(value):
            return TBS
        if not isinstance(value, str | int | float) or isinstance(value, bool):
            raise ValueError(
                f"expected a quantity with a unit such as '{DIMENSIONS[dimensions[0]].example}'"
            )
        errors: list[str] = []
        for dimension in dimensions:
            try:
                quantity = parse_quantity(value, dimension)
            except UnitError as error:
                errors.append(str(error))
                continue
            text = value if isinstance(value, str) else repr(value)
            return Quantity(text=" ".join(text.split()), si=to_si(quantity), dimension=dimension)
        raise ValueError(errors[0] if len(errors) == 1 else "; or ".join(errors))

    return read


def _serialise(value: Quantity | str) -> str:
    return value.text if isinstance(value, Quantity) else value


@dataclass(frozen=True)
class _QuantitySchema:
    """The JSON Schema of a quantity field, built when a schema is asked for, not at import.

    The unit patterns scan pint's registry; `ecssgyro check` never needs them.
    """

    dimensions: tuple[str, ...]
    allow_tbs: bool

    def __get_pydantic_json_schema__(self, _core: Any, _handler: Any) -> dict[str, Any]:
        return quantity_json_schema(self.dimensions, self.allow_tbs)


def quantity_json_schema(dimensions: tuple[str, ...], allow_tbs: bool) -> dict[str, Any]:
    """A number and a unit of one of `dimensions` (a bare number for a ratio), or TBS."""
    text = " or ".join(f"{d} (e.g. '{DIMENSIONS[d].example}')" for d in dimensions)
    description = f"A {text}: a number and a unit." + (
        " 'TBS' while to be specified." if allow_tbs else ""
    )
    alternatives: list[dict[str, Any]] = [
        {"type": "string", "pattern": unit_pattern(d), "examples": [DIMENSIONS[d].example]}
        for d in dimensions
    ]
    if "ratio" in dimensions:
        alternatives.append({"type": "number"})
    if allow_tbs:
        alternatives.append({"const": "TBS"})
    if len(alternatives) == 1:
        return {**alternatives[0], "description": description}
    return {"anyOf": alternatives, "description": description}


def quantity(*dimensions: str, tbs: bool = True) -> Any:
    """The Annotated type of a quantity of one of `dimensions` (``quantity('angular rate')``)."""
    for dimension in dimensions:
        if dimension not in DIMENSIONS:
            raise KeyError(f"unknown dimension {dimension!r}")
    value_type = (Quantity | ToBeSpecified) if tbs else Quantity
    return Annotated[
        value_type,
        PlainValidator(_reader(dimensions, tbs)),
        PlainSerializer(_serialise, return_type=str),
        _QuantitySchema(tuple(dimensions), tbs),
    ]


@dataclass(frozen=True)
class Range:
    """A closed interval of one dimension, e.g. an operating temperature range."""

    low: Quantity
    high: Quantity

    def __str__(self) -> str:
        return f"{self.low} .. {self.high}"


def _range_reader(dimension: str, allow_tbs: bool) -> Any:
    read_one = _reader((dimension,), allow_tbs=False)

    def read(value: object) -> Range | str:
        if isinstance(value, Range):
            return value
        if allow_tbs and _is_tbs(value):
            return TBS
        if isinstance(value, str) and ".." in value:
            value = value.split("..", 1)
        if not isinstance(value, list | tuple) or len(value) != 2:
            example = DIMENSIONS[dimension].example
            raise ValueError(
                f"expected a range as two values [low, high], e.g. ['-{example}', '{example}']"
            )
        low, high = (read_one(v.strip() if isinstance(v, str) else v) for v in value)
        assert isinstance(low, Quantity) and isinstance(high, Quantity)
        if low.si > high.si:
            raise ValueError(f"range low end {low} is above its high end {high}")
        return Range(low, high)

    return read


def quantity_range(dimension: str, tbs: bool = True) -> Any:
    """The Annotated type of a [low, high] range of `dimension`."""
    value_type = (Range | ToBeSpecified) if tbs else Range
    return Annotated[
        value_type,
        PlainValidator(_range_reader(dimension, tbs)),
        PlainSerializer(lambda r: r if isinstance(r, str) else [r.low.text, r.high.text]),
        _RangeSchema(dimension, tbs),
    ]


@dataclass(frozen=True)
class _RangeSchema:
    """The JSON Schema of a [low, high] range, built when asked for (see `_QuantitySchema`)."""

    dimension: str
    allow_tbs: bool

    def __get_pydantic_json_schema__(self, _core: Any, _handler: Any) -> dict[str, Any]:
        example = DIMENSIONS[self.dimension].example
        item = quantity_json_schema((self.dimension,), allow_tbs=False)
        return {
            "description": f"A {self.dimension} range [low, high], "
            f"e.g. ['-{example}', '{example}'], or the text 'low .. high'",
            "anyOf": [
                {"type": "array", "items": item, "minItems": 2, "maxItems": 2},
                {"type": "string", "pattern": r"^.+\.\..+$"},
                *([{"const": "TBS"}] if self.allow_tbs else []),
            ],
        }


_DECIBEL = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*dB\s*$")


def _read_decibels(value: object) -> float:
    if isinstance(value, str):
        match = _DECIBEL.match(value)
        if match:
            return float(match.group(1))
    raise ValueError(f"expected a gain in decibels such as '-3 dB', got {value!r}")


Decibels = Annotated[
    float,
    PlainValidator(_read_decibels),
    PlainSerializer(lambda v: f"{v:g} dB", return_type=str),
    WithJsonSchema(
        {"type": "string", "pattern": r"^\s*[-+]?[0-9.eE+-]+\s*dB\s*$", "examples": ["-3 dB"]}
    ),
]


def _read_fraction(value: object) -> float:
    if isinstance(value, bool):
        raise ValueError("expected a percentage such as '95 %'")
    if isinstance(value, int | float):
        fraction = float(value)
    elif isinstance(value, str):
        try:
            fraction = to_si(parse_quantity(value, "ratio"))
        except UnitError as error:
            raise ValueError(str(error)) from None
    else:
        raise ValueError("expected a percentage such as '95 %'")
    if not 0.0 < fraction < 1.0:
        raise ValueError(f"a confidence level lies strictly between 0 and 100 %, got {value!r}")
    return fraction


ConfidenceLevel = Annotated[
    float,
    PlainValidator(_read_fraction),
    PlainSerializer(lambda v: f"{100 * v:g} %", return_type=str),
    WithJsonSchema(
        {
            "type": ["string", "number"],
            "examples": ["95 %", "99.7 %"],
            "description": "A confidence level as a percentage ('95 %') or a fraction (0.95).",
        }
    ),
]


def is_given(value: object) -> bool:
    """True when a spec value is present and not marked to be specified."""
    if value is None or value == TBS:
        return False
    return not (isinstance(value, list | tuple | dict | str) and len(value) == 0)


@dataclass(frozen=True, init=False)
class Dimension:
    """`Annotated` metadata naming the dimension(s) a `Quantity` or `Range` field accepts, as
    pydantic's `UuidVersion` does for UUIDs: ``Annotated[Quantity, Dimension("time")]``.

    mypy sees the plain value type; pydantic validates the text against the dimension, keeps
    it as written and serialises it back. A type that admits `ToBeSpecified` also takes
    'TBS'; a `Range` type takes [low, high] of the (first) dimension."""

    names: tuple[str, ...]

    def __init__(self, *names: str) -> None:
        for name in names:
            if name not in DIMENSIONS:
                raise KeyError(f"unknown dimension {name!r}")
        object.__setattr__(self, "names", names)

    def __get_pydantic_core_schema__(
        self, source: Any, handler: GetCoreSchemaHandler
    ) -> core_schema.CoreSchema:
        members = typing.get_args(source) or (source,)
        tbs = ToBeSpecified in members
        if Range in members:
            return handler.generate_schema(quantity_range(self.names[0], tbs=tbs))
        return handler.generate_schema(quantity(*self.names, tbs=tbs))


# Named types for the model (with 'TBS' where a customer may leave the value open).
Angle = Annotated[Quantity | ToBeSpecified, Dimension("angle")]
AngularRate = Annotated[Quantity | ToBeSpecified, Dimension("angular rate")]
Time = Annotated[Quantity | ToBeSpecified, Dimension("time")]
Frequency = Annotated[Quantity | ToBeSpecified, Dimension("frequency")]
Ratio = Annotated[Quantity | ToBeSpecified, Dimension("ratio")]
Temperature = Annotated[Quantity | ToBeSpecified, Dimension("temperature")]
TemperatureRate = Annotated[Quantity | ToBeSpecified, Dimension("temperature rate")]
Acceleration = Annotated[Quantity | ToBeSpecified, Dimension("acceleration")]
MagneticFluxDensity = Annotated[Quantity | ToBeSpecified, Dimension("magnetic flux density")]
ScaleFactor = Annotated[Quantity | ToBeSpecified, Dimension("scale factor", "ratio")]
TemperatureRange = Annotated[Range | ToBeSpecified, Dimension("temperature")]
RateRange = Annotated[Range | ToBeSpecified, Dimension("angular rate")]
FrequencyRange = Annotated[Range | ToBeSpecified, Dimension("frequency")]

# Quantity fields that must be given (no 'TBS'): template points, FMM models, profiles and
# campaigns.
RateQ = Annotated[Quantity, Dimension("angular rate")]
AngleQ = Annotated[Quantity, Dimension("angle")]
RatioQ = Annotated[Quantity, Dimension("ratio")]
TimeQ = Annotated[Quantity, Dimension("time")]
FrequencyQ = Annotated[Quantity, Dimension("frequency")]
TemperatureQ = Annotated[Quantity, Dimension("temperature")]
TempDiffQ = Annotated[Quantity, Dimension("temperature difference")]
TempRateQ = Annotated[Quantity, Dimension("temperature rate")]
AccelQ = Annotated[Quantity, Dimension("angular acceleration")]
RatePsdQ = Annotated[Quantity, Dimension("rate PSD")]
