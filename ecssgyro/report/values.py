"""A requirement's value, uncertainty, limit and margin as numbers in one unit, for tables.

The HTML and PDF print a value as one text (``0.002 ± 0.0001 deg/h (worst unit A)``); a
spreadsheet needs each number in a cell of its own, so that it sorts, filters and computes,
and the unit beside them. The numbers are the ones the engine printed (its significant
digits), so a spreadsheet shows the value the HTML shows. A ratio (``0.417 x template``,
``2.2 x allowed error``) is a multiple of what the limit allows: its limit is 1 by definition.
"""

from __future__ import annotations

from dataclasses import dataclass

from ecssgyro.report.evidence import value_basis
from ecssgyro.report.texts import number_and_unit
from ecssgyro.verify.results import Measured, RequirementResult

#: How a ratio's unit starts: the value is that many times what the limit allows.
RATIO_PREFIX = "x "


@dataclass(frozen=True)
class ValueCells:
    """The numbers of one requirement row, all in `unit`; None where there is no number."""

    unit: str
    value: float | None
    uncertainty: float | None
    limit: float | None
    margin: float | None
    #: What the value is: the worst unit and its basis ('worst unit A; simulated, BOL').
    basis: str


def _in_unit(measured: Measured | None, unit: str, *, uncertainty: bool = False) -> float | None:
    """The printed number of `measured` (or of its uncertainty), when printed in `unit`."""
    if measured is None:
        return None
    text = measured.uncertainty_text if uncertainty else measured.text
    split = number_and_unit(text) if text else None
    if split is None or split[1] != unit:
        return None
    return split[0]


def value_cells(result: RequirementResult) -> ValueCells:
    """The row's numbers: the unit is the value's, else the limit's as the spec wrote it."""
    measured = number_and_unit(result.measured.text) if result.measured is not None else None
    written = number_and_unit(result.limit) if result.limit else None
    unit = measured[1] if measured is not None else written[1] if written is not None else ""
    if unit.startswith(RATIO_PREFIX):
        limit: float | None = 1.0
    else:
        limit = written[0] if written is not None and written[1] == unit else None
    basis = [f"worst unit {result.worst_unit}"] if result.worst_unit else []
    basis += [value_basis(result)] if value_basis(result) else []
    return ValueCells(
        unit=unit,
        value=measured[0] if measured is not None else None,
        uncertainty=_in_unit(result.measured, unit, uncertainty=True),
        limit=limit,
        margin=_in_unit(result.margin, unit),
        basis="; ".join(basis),
    )
