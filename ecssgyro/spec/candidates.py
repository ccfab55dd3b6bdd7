"""A candidate unit's data sheet in the structure of Annex B, for comparing suppliers.

The header and the special features are the spec's `Product`; the performance block is a list
of figures, each on one metric of `standard.metrics` with the conditions it is quoted at (the
same parameter names a requirement of that metric takes), its performance type, its life and
where the figure comes from. A figure says only what the sheet says: a field it leaves out
is unknown, never a default, so the comparison can refuse to compare what the sheet does not
state.
"""

from __future__ import annotations

import typing
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, create_model

from ecssgyro.core.quantities import (
    ConfidenceLevel,
    Dimension,
    Quantity,
    Range,
    Time,
    quantity,
)
from ecssgyro.core.yaml import load_model
from ecssgyro.spec.model import PARAMETER_CLASSES, PerformanceType
from ecssgyro.spec.product import Product
from ecssgyro.standard.metrics import METRICS, Metric

#: What a data sheet may call its figures: the spec's performance types, and 'typical',
#: which sheets often print and which no requirement asks for.
FigurePerformance = PerformanceType | Literal["typical"]
#: In the order of `verify.results.Life`: Literals of the same values in another order are equal
#: and hash alike, so pydantic's schema cache would give results.schema.json this order.
Life = Literal["BOL", "EOL"]

SCHEMA_FILE = "candidate.schema.json"


class _SheetModel(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Figure(_SheetModel):
    """One performance figure of the sheet; the per-metric classes add its value and the
    conditions it is quoted at."""

    metric: str = Field(description="The metric the figure is, as in `ecssgyro clauses`.")
    value: Any = Field(description="The figure with its unit.")
    performance_type: FigurePerformance | None = Field(
        None, description="max, 1-sigma, 68%, 95%, 99.7%, peak-to-peak or typical, as printed."
    )
    confidence_level: ConfidenceLevel | None = Field(
        None, description="Confidence level the sheet states for it, if any."
    )
    life: Life | None = Field(
        None, description="EOL or BOL; by default the life of the sheet's performance block."
    )
    source: str = Field(
        description="Where the figure comes from: document, issue, page or table, URL."
    )
    note: str | None = Field(None, description="Free text, not compared.")

    def parameter(self, name: str) -> Any:
        """A condition the figure is quoted at (`observation_time`, ...), None when not stated."""
        return dict(self).get(name)


class Performances(_SheetModel):
    """The header of the performance block (Annex B: 'EOL performances ... quoted at')."""

    life: Life | None = Field(
        None, description="Life all figures are quoted at unless one says otherwise."
    )
    lifetime: Time | None = Field(None, description="Life the EOL figures hold at, e.g. '15 year'.")
    description: str | None = Field(None, description="e.g. '15 years in GEO'.")
    temperature: str | None = Field(
        None, description="Temperature the figures are quoted at: specified or worst case."
    )


def _given(annotation: Any) -> Any:
    """A parameter's type without 'TBS': a data sheet states a value or leaves it out."""
    members = [a for a in typing.get_args(annotation) if a is not type(None)] or [annotation]
    inner = members[0]
    metadata = getattr(inner, "__metadata__", ())
    dimension = next((m for m in metadata if isinstance(m, Dimension)), None)
    if dimension is None:
        return annotation
    value_type = Range if Range in typing.get_args(typing.get_args(inner)[0]) else Quantity
    return Annotated[value_type, Dimension(*dimension.names)] | None


def _figure_class(metric: Metric) -> type[Figure]:
    fields: dict[str, Any] = {
        "metric": (Literal[metric.name], Field(description=metric.title)),
        "value": (
            quantity(*metric.dimensions, tbs=False),
            Field(description=f"The figure: {' or '.join(metric.dimensions)}."),
        ),
    }
    for name in (*metric.required, *metric.optional):
        if name not in PARAMETER_CLASSES or name == "text":
            continue
        info = PARAMETER_CLASSES[name].model_fields[name]
        fields[name] = (_given(info.annotation), Field(None, description=info.description))
    words = metric.name.replace(".", "-").split("-")
    model = create_model(
        "".join(w.capitalize() for w in words) + "Figure",
        __base__=Figure,
        __doc__=f"A figure of {metric.title.lower()} ({metric.clause}).",
        **fields,
    )
    return typing.cast(type[Figure], model)


#: One class per metric with a single limit (templates and free text have no one figure).
FIGURE_CLASSES: dict[str, type[Figure]] = {
    m.name: _figure_class(m) for m in METRICS if m.dimension is not None
}


class _FigureUnion:
    """`Annotated` metadata: a figure is validated as the class of its `metric`."""

    def members(self) -> tuple[type[Figure], ...]:
        return tuple(FIGURE_CLASSES.values())

    def __get_pydantic_core_schema__(self, source: Any, handler: Any) -> Any:
        special: Any = typing.Union
        annotated: Any = Annotated
        union = special[tuple(FIGURE_CLASSES.values())]
        return handler.generate_schema(annotated[union, Field(discriminator="metric")])


AnyFigure = Annotated[Figure, _FigureUnion()]


class CandidateSheet(_SheetModel):
    """A supplier's data sheet of a candidate unit (Annex B, Figure B-1)."""

    ecssgyro_datasheet: Literal[1] = Field(
        description="Version of the candidate data sheet format."
    )
    product: Product = Field(description="Header and special features of the sheet.")
    source: str = Field(description="The sheet the figures come from, as a reference.")
    performances: Performances = Field(
        default_factory=Performances, description="Life and temperature of the figures."
    )
    figures: list[AnyFigure] = Field(
        default_factory=list, description="The performance figures, one per metric and condition."
    )

    def life_of(self, figure: Figure) -> Life | None:
        return figure.life or self.performances.life


def load_candidate(path: Path | str) -> CandidateSheet:
    """Read a candidate data sheet; a bad file is one SpecError at its file:line:column."""
    return load_model(path, CandidateSheet, "a candidate data sheet", SCHEMA_FILE)
