"""Options and record handling shared by the estimate commands (bias, scale-factor,
misalignment): latitude, input axis, output format, and the cut of a record into the
constant-rate runs of a motion-table staircase."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from ecssgyro.core.errors import AnalysisError, UnitError, UsageError

if TYPE_CHECKING:
    from ecssgyro.analysis.scale_factor import RateRun
    from ecssgyro.core.arrays import FloatArray
    from ecssgyro.data.record import Record

FORMATS = ("text", "json")

#: Options every estimate command shares, declared once.
Latitude = Annotated[str, typer.Option("--latitude", help="Site latitude, e.g. 43.6deg.")]
Settle = Annotated[str, typer.Option("--settle", help="Time dropped at each rate step, e.g. 5s.")]
TimeIsReference = Annotated[
    bool, typer.Option("--time-is-reference", help="The time column is the facility clock.")
]
Column = Annotated[str | None, typer.Option("--column", help="Output column.")]
Format = Annotated[str, typer.Option("--format", help="text or json.")]


def check_format(output_format: str) -> None:
    if output_format not in FORMATS:
        raise UsageError(f"unknown format '{output_format}'", hint="use --format text or json")


def latitude(text: str) -> float:
    """The site latitude in rad from e.g. '43.6deg'."""
    from ecssgyro.core.units import si_value

    value = si_value(text, "angle")
    if not -math.pi / 2 <= value <= math.pi / 2:
        raise UsageError(
            f"latitude {text} is outside -90deg..90deg", hint="e.g. --latitude 43.6deg"
        )
    return value


def axis(text: str) -> FloatArray:
    """An ENU axis: a name (up, north, ...), 'E,N,U' components, or 'az=..,el=..'."""
    import numpy as np

    from ecssgyro.analysis.earth import unit_vector
    from ecssgyro.core.units import si_value

    spec = text.strip().lower()
    try:
        if spec.startswith("az"):
            parts = dict(p.split("=", 1) for p in spec.replace(" ", "").split(","))
            az, el = si_value(parts["az"], "angle"), si_value(parts.get("el", "0deg"), "angle")
            return np.array(
                [math.sin(az) * math.cos(el), math.cos(az) * math.cos(el), math.sin(el)]
            )
        if "," in spec:
            return unit_vector([float(v) for v in spec.split(",")])
        return unit_vector(spec)
    except (ValueError, KeyError, AnalysisError) as exc:
        raise UsageError(
            f"cannot read the axis '{text}' ({exc})",
            hint="write up/down/north/south/east/west, 'E,N,U' such as 0,0.7071,0.7071,"
            " or az=30deg,el=10deg",
        ) from None


def load(path: Path, column: str | None, unit: str | None, sample_rate: str | None) -> Record:
    from ecssgyro.data.readers import read_record

    return read_record(path, column=column, unit=unit, sample_rate=sample_rate)


def turning(runs: list[RateRun]) -> list[RateRun]:
    """The runs at a non-zero table rate: static rests cannot be cut to whole revolutions."""
    return [run for run in runs if run.table_rate != 0.0]


def out_unit(text: str, dimension: str) -> str:
    """An --out-unit of the dimension printed: 'degC' for a rate is refused, not -273.15."""
    from ecssgyro.core.units import parse_quantity

    try:
        parse_quantity(f"1 {text}", dimension)
    except UnitError as error:
        raise UsageError(
            f"--out-unit {text}: {error.message}", hint=f"give a unit of {dimension}"
        ) from None
    return text


def finite_nonzero(value: float, option: str) -> float:
    """A plain-number option that divides: finite and not zero."""
    if not math.isfinite(value) or value == 0.0:
        raise UsageError(f"{option} {value}: a finite, non-zero number is needed")
    return value


def in_unit(value: float, unit: str) -> float:
    from ecssgyro.core.units import from_si

    return from_si(value, unit)


def emit(data: dict[str, Any], text: str, output_format: str) -> None:
    typer.echo(json.dumps(data, indent=2) if output_format == "json" else text)
