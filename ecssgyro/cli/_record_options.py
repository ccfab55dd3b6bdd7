"""Options and record handling shared by the estimate commands (bias, scale-factor,
misalignment): latitude, input axis, output format, and the cut of a record into the
constant-rate runs of a motion-table staircase."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Annotated, Any

import numpy as np
import typer

from ecssgyro.analysis.common import FloatArray
from ecssgyro.analysis.earth import unit_vector
from ecssgyro.analysis.scale_factor import RateRun, constant_rate_segments, rate_from_increments
from ecssgyro.data.readers import read_record
from ecssgyro.data.record import OutputKind, Record
from ecssgyro.errors import AnalysisError, RecordError, UsageError
from ecssgyro.units import from_si, si_value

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
    value = si_value(text, "angle")
    if not -math.pi / 2 <= value <= math.pi / 2:
        raise UsageError(
            f"latitude {text} is outside -90deg..90deg", hint="e.g. --latitude 43.6deg"
        )
    return value


def axis(text: str) -> FloatArray:
    """An ENU axis: a name (up, north, ...), 'E,N,U' components, or 'az=..,el=..'."""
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
    return read_record(path, column=column, unit=unit, sample_rate=sample_rate)


def rate_and_time(record: Record) -> tuple[FloatArray, FloatArray]:
    """The rate series with the time of each of its samples (cumulated drops the first)."""
    rate = record.rate()
    time = record.time
    if len(rate) == len(time) - 1:
        time = time[1:]
    return rate, time


def valid_mask(record: Record, length: int) -> np.ndarray[Any, np.dtype[np.bool_]]:
    if record.valid is None:
        return np.ones(length, dtype=bool)
    return record.valid[-length:]


def rate_runs(
    record: Record, earth_rate: float, *, time_is_reference: bool, settle: float
) -> list[RateRun]:
    """One run per constant applied-rate step, timed by the external reference.

    The gyro time tag never times a scale factor run (5.4.4.3e): the record must carry a
    reference_time column, or the user states that its time column is the facility's.
    """
    if record.applied_rate is None:
        raise RecordError(
            f"{record.source}: no applied_rate column",
            hint="the test must record the table rate in an applied_rate[deg/s] column",
        )
    if record.reference_time is not None:
        reference = record.reference_time
    elif time_is_reference:
        reference = record.time
    else:
        raise RecordError(
            f"{record.source}: no reference_time column to time the runs (5.4.4.3d-e)",
            hint="add reference_time[s] from the facility clock, or pass --time-is-reference"
            " if the time column is already the external reference",
        )
    if record.kind is OutputKind.RATE:
        output = record.output
    elif record.kind is OutputKind.INCREMENT:
        output = np.concatenate([[0.0], rate_from_increments(reference, record.output)])
    else:
        # A cumulated counter differenced is an increment series (first sample has none).
        increments = np.concatenate([[0.0], np.diff(record.output)])
        output = np.concatenate([[0.0], rate_from_increments(reference, increments)])
    settle_samples = round(settle / record.sample_interval)
    runs = []
    valid = valid_mask(record, record.size)
    for part in constant_rate_segments(record.applied_rate, settle=settle_samples):
        keep = valid[part]
        if np.count_nonzero(keep) < 16:
            continue
        runs.append(
            RateRun(
                reference_time=reference[part][keep],
                output=output[part][keep],
                table_rate=float(record.applied_rate[part][0]),
                earth_rate=earth_rate,
                temperature=None
                if record.temperature is None
                else float(np.mean(record.temperature[part])),
            )
        )
    if not runs:
        raise AnalysisError(
            f"{record.source}: no constant-rate step of 16 valid samples or more",
            hint="the test must hold each table rate for whole revolutions",
        )
    return runs


def in_unit(value: float, unit: str) -> float:
    return from_si(value, unit)


def emit(data: dict[str, Any], text: str, output_format: str) -> None:
    typer.echo(json.dumps(data, indent=2) if output_format == "json" else text)
