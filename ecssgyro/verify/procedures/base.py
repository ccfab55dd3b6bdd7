"""The base of every procedure: what it reads (`Context`), how it says a campaign cannot
support a requirement (`NotVerifiable`), and the helpers the families share.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TypeVar

import numpy as np

from ecssgyro.analysis.earth import earth_rate_on_axis
from ecssgyro.core.errors import EcssGyroError
from ecssgyro.core.quantities import Quantity
from ecssgyro.core.tolerance import DEFAULT_CONFIDENCE
from ecssgyro.core.units import from_si
from ecssgyro.data.campaign import Campaign, CampaignRecord
from ecssgyro.spec.model import Requirement, Spec, WithOutput
from ecssgyro.verify.judging import Judgement
from ecssgyro.verify.statistics import confidence_of
from ecssgyro.verify.tasks import AnalysisName, Outcome, RecordTask, Values

V = TypeVar("V", bound=Values)


class NotVerifiable(Exception):
    """The campaign cannot support this requirement; the message says what is missing."""


@dataclass
class Context:
    """What procedures read: the spec, the campaign and where its records are."""

    spec: Spec
    campaign: Campaign
    campaign_path: Path
    axes: frozenset[str] | None = None
    """The sensing axes the requirement being planned applies to; None for every axis."""

    @property
    def latitude(self) -> float:
        return self.campaign.site.latitude.si

    def records(
        self,
        role: str,
        *,
        compensated: bool | None = None,
        prefer_raw: bool = True,
        where: Callable[[CampaignRecord], bool] | None = None,
    ) -> list[CampaignRecord]:
        chosen = [
            r
            for r in self.campaign.records
            if r.role == role
            and (self.axes is None or r.axis in self.axes)
            and (compensated is None or r.compensated == compensated)
            and (where is None or where(r))
        ]
        if prefer_raw and any(r.processing == "raw" for r in chosen):
            chosen = [r for r in chosen if r.processing == "raw"]
        return chosen

    def path_of(self, record: CampaignRecord) -> str:
        return str(self.campaign.record_path(record, self.campaign_path))

    def earth_rate(self, record: CampaignRecord) -> float:
        return earth_rate_on_axis(record.orientation.input_axis, self.latitude).estimate


Plan = list[tuple[CampaignRecord, RecordTask]]

#: A family's procedures by metric: a class or a factory making one per requirement.
ProcedureTable = dict[str, Callable[[], "Procedure"]]

Outcomes = Sequence[tuple[CampaignRecord, Outcome]]


class Procedure:
    """Base: plan the analyses, then judge them. Subclasses name their clause."""

    clause = ""
    kernel = ""
    per_axis = True
    """Whether each sensing axis is a requirement of its own (5.4.1: the error equation holds
    for each axis), judged on its records alone with the worst axis deciding; False where
    the metric compares axes (relative misalignment) or is the unit's (failure detection)."""
    methods: tuple[str, ...] = ("test",)
    """The verification methods it carries out; a requirement verified by none of them is
    decided by the campaign's documents."""

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        raise NotImplementedError

    def judge(
        self,
        requirement: Requirement,
        context: Context,
        outcomes: Sequence[tuple[CampaignRecord, Outcome]],
    ) -> Judgement:
        raise NotImplementedError


def usable(
    outcomes: Sequence[tuple[CampaignRecord, Outcome]], kind: type[V]
) -> list[tuple[CampaignRecord, V]]:
    """The records that gave values, with the values of the analysis the procedure planned
    (`kind`); none at all means the campaign cannot support the requirement."""
    good: list[tuple[CampaignRecord, V]] = []
    for record, outcome in outcomes:
        if outcome.values is None:
            continue
        if not isinstance(outcome.values, kind):
            raise TypeError(
                f"{outcome.task.analysis} of {record.file} gave "
                f"{type(outcome.values).__name__}, not the {kind.__name__} planned"
            )
        good.append((record, outcome.values))
    if not good:
        problems = "; ".join(sorted({o.problem or "" for _, o in outcomes}))
        raise NotVerifiable(f"no record could be analysed: {problems}")
    return good


def bias_tasks(records: list[CampaignRecord], context: Context, window: float) -> Plan:
    """One bias-per-window task for each static record, the Earth rate on its axis removed."""
    return [
        (
            r,
            RecordTask(
                "bias",
                context.path_of(r),
                (("earth_rate", context.earth_rate(r)), ("window", window)),
            ),
        )
        for r in records
    ]


def turns_whole_revolutions(record: CampaignRecord) -> bool:
    """Whether every constant table rate the campaign declares for the record turns at least
    one revolution: the runs a scale factor or an axis direction is read from (5.4.4.3).
    A deadband staircase of a few deg/h turns a fraction of a degree; it is not such a
    record, and asking its analysis for whole turns would only fail."""
    for segment in record.segments:
        if segment.kind not in ("rate", "steps"):
            continue
        rates = [abs(rate.si) for rate in segment.rates if rate.si != 0.0]
        if not rates:
            continue
        # A steps segment gives each rate the same number of turns (plus rests): it turns
        # whole revolutions when its length holds one turn at every rate.
        one_turn_each = sum(2.0 * math.pi / rate for rate in rates)
        if segment.duration.si < 0.99 * one_turn_each:
            return False
    return True


def run_tasks(
    records: list[CampaignRecord], context: Context, analysis: AnalysisName = "runs"
) -> Plan:
    """One motion-table runs task per record, with the Earth rate along the table axis;
    the whole-revolution `runs` only on records that turn whole revolutions."""
    if analysis == "runs":
        records = [r for r in records if turns_whole_revolutions(r)]
    return [
        (
            r,
            RecordTask(
                analysis, context.path_of(r), (("earth_rate", table_earth_rate(r, context)),)
            ),
        )
        for r in records
    ]


def confidence_level(requirement: Requirement, context: Context) -> float:
    """The confidence level the requirement's verdict uses, for the analyses' intervals
    (docs/statistics.md); a TBS level never reaches a procedure (the engine decides it)."""
    found = confidence_of(context.spec, requirement)
    return DEFAULT_CONFIDENCE if found is None else found.level


def collect_value(judgement: Judgement, record: CampaignRecord, value: float) -> None:
    judgement.per_unit.setdefault(record.unit, []).append(value)
    judgement.records.setdefault(record.unit, []).append(record.file)


ENVIRONMENT_WORDS = {
    "mechanical": ("vibration", "shock", "mechanical", "sine", "random"),
    "thermal-vacuum": ("thermal vacuum", "thermal-vacuum", "tvac", "tv "),
    "irradiation": ("irradiation", "radiation", "dose"),
}


def along_table_axis(record: CampaignRecord) -> bool:
    """The sensing axis parallel to the table axis, as 5.4.4.3 note 2 advises."""
    cosine = float(np.dot(record.orientation.table_axis, record.orientation.input_axis))
    return cosine > math.cos(math.radians(1.0))


def table_earth_rate(record: CampaignRecord, context: Context) -> float:
    return earth_rate_on_axis(record.orientation.table_axis, context.latitude).estimate * float(
        np.dot(record.orientation.table_axis, record.orientation.input_axis)
    )


def named_output_records(
    requirement: Requirement,
    context: Context,
    role: str,
    where: Callable[[CampaignRecord], bool] | None = None,
) -> list[CampaignRecord]:
    """The records of a role that hold the output the requirement names (its kind and its
    raw or filtered processing, 4.9.1); without a named output, the raw records."""
    outputs = context.spec.outputs if isinstance(context.spec.outputs, list) else []
    output = requirement.output if isinstance(requirement, WithOutput) else None
    named = {o.name: o for o in outputs}.get(output or "")
    if named is None:
        records = context.records(role, where=where)
        if not records:
            raise NotVerifiable(f"no {role} record in the campaign")
        return records
    kind = named.kind.replace("-", "_")
    records = context.records(
        role,
        prefer_raw=False,
        where=lambda r: (
            r.output == kind
            and (named.processing not in ("raw", "filtered") or r.processing == named.processing)
            and (where is None or where(r))
        ),
    )
    if not records:
        raise NotVerifiable(
            f"no {role} record of the {named.kind} {named.processing} output "
            f"'{named.name}' the requirement names"
        )
    return records


def article(word: str) -> str:
    """'a' or 'an' before a word (environment names: 'an irradiation', 'a mechanical')."""
    return "an" if word[:1].lower() in "aeiou" else "a"


def show_value(requirement: Requirement, value: float) -> str:
    """An SI value in the unit the spec wrote the requirement's limit in."""
    if isinstance(requirement.limit, Quantity):
        unit = requirement.limit.text.split(maxsplit=1)[-1]
        try:
            return f"{from_si(value, unit):.3g} {unit}"
        except EcssGyroError:
            pass
    return f"{value:.3g} (SI)"


def limit_si(requirement: Requirement) -> float:
    limit = requirement.limit
    return limit.si if isinstance(limit, Quantity) else math.inf
