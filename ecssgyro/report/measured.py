"""Measured values beside specified ones: the results of `ecssgyro verify`, as report text.

The data sheet view takes a mapping requirement id -> `MeasuredValue`; this module makes it from
the results JSON (format ``ecssgyro-results/1``): the value as the engine printed it in the
limit's unit with its uncertainty to two digits (``0.0021 ± 0.0001 deg/sqrt(h)``) and the
verdict, short (``C``) and in words (``not verified``). Nothing here converts or judges: the
engine did.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ecssgyro.core.errors import Location, UsageError
from ecssgyro.report.evidence import banners, value_basis
from ecssgyro.report.texts import value_with_uncertainty, verdict_words
from ecssgyro.report.views import MeasuredValue
from ecssgyro.verify.results import VERDICT_ABBREVIATIONS, RequirementResult, read_results


def measured_value(result: RequirementResult) -> MeasuredValue:
    """One requirement's measured value and verdict as a report prints them."""
    text = ""
    if result.measured is not None:
        text = value_with_uncertainty(result.measured.text, result.measured.uncertainty_text)
    return MeasuredValue(
        text=text,
        verdict=VERDICT_ABBREVIATIONS[result.verdict],
        verdict_name=verdict_words(result.verdict),
        basis=value_basis(result),
        simulated=result.measured is not None
        and result.evidence_kind in ("simulated", "measured and simulated"),
        per_axis=tuple(
            f"{axis.axis} {axis.measured.text if axis.measured else '-'} "
            f"{VERDICT_ABBREVIATIONS[axis.verdict]}"
            for axis in result.per_axis
        ),
    )


@dataclass(frozen=True)
class Measurements:
    """The results a report puts beside the spec: values by requirement id, and the warnings
    about the evidence they rest on (simulated units, ensemble shortfall, EOL not shown)."""

    values: dict[str, MeasuredValue]
    banners: tuple[str, ...]


def measured_values(path: Path, document_id: str) -> Measurements:
    """Requirement id -> measured value, from results made for the spec `document_id`."""
    results = read_results(path)
    if results.spec.id not in (None, document_id):
        raise UsageError(
            f"{path} holds results of spec {results.spec.id}, not of {document_id}",
            where=Location(str(path)),
            hint="verify this spec first, or give the results that belong to it",
        )
    return Measurements(
        values={result.id: measured_value(result) for result in results.requirements},
        banners=banners(results),
    )
