"""Datation procedures (5.4.6): the time tags against the external time reference.

Every record that carries both the gyro time tag and the facility's reference time can
show the tag quantum (5.4.6.2.1b), the tag scale factor error over the record (5.4.6.3b)
and the jitter, the largest change of the datation error between consecutive tags
(5.4.6.2.1d, note 2). Timing records are used when the campaign has them, static ones
otherwise, and any raw record as a last resort. The synchronisation delay and the
latencies need event dates that the test records do not carry; their procedures say what
is missing.

"""

from __future__ import annotations

from ecssgyro.spec.model import Requirement
from ecssgyro.verify.analyses.timing import TimeTagErrors
from ecssgyro.verify.judging import Judgement, add_value
from ecssgyro.verify.procedures.base import (
    Context,
    NotVerifiable,
    Outcomes,
    Plan,
    Procedure,
    ProcedureTable,
    usable,
)
from ecssgyro.verify.tasks import RecordTask


class Datation(Procedure):
    """Tag quantum, tag scale factor error or jitter from tags against the reference."""

    clause = "5.4.6.3b"
    kernel = "timing.time_tag_quantisation / time_tag_scale_factor against reference_time"

    def __init__(self, quantity: str):
        self.quantity = quantity  # "quantum", "scale_factor_error" or "jitter"

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        records = context.records("timing") or context.records("static")
        if not records:  # any record has time tags; take the raw ones
            every = context.campaign.records
            records = [r for r in every if r.processing == "raw"] or list(every)
        if not records:
            raise NotVerifiable(
                "no record to compare the time tags with the external reference (5.4.6.3b)"
            )
        return [(r, RecordTask("datation", context.path_of(r))) for r in records]

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        judgement = Judgement({}, kernel=self.kernel, performance_type="max")
        for record, values in usable(outcomes, TimeTagErrors):
            # the jitter is read to the tag quantum
            value, sigma = {
                "quantum": (values.quantum, values.quantum_uncertainty),
                "scale_factor_error": (values.scale_factor_error, values.scale_factor_uncertainty),
                "jitter": (values.jitter, values.quantum),
            }[self.quantity]
            add_value(judgement, record.unit, abs(value), sigma)
            judgement.records.setdefault(record.unit, []).append(record.file)
            judgement.parameters = {"span_s": values.span}
        judgement.note = {
            "quantum": "largest step of which every time tag is a multiple",
            "scale_factor_error": "slope of the tags against the reference time, minus one",
            "jitter": "largest change of the datation error between consecutive tags "
            "(one tag quantum as uncertainty)",
        }[self.quantity]
        return judgement


class EventDelay(Procedure):
    """Delays between dated events (5.4.6.2.2, 5.4.6.2.3): the records carry no such dates."""

    clause = "5.4.6.2.2a"

    def __init__(self, events: str):
        self.events = events

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        raise NotVerifiable(
            f"the test records carry no {self.events}: this delay is measured on the data "
            "interface with a bus analyser, or verified by analysis (5.4.6.3a)"
        )

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        raise NotImplementedError


PROCEDURES: ProcedureTable = {
    "datation.quantisation": lambda: Datation("quantum"),
    "datation.scale-factor-error": lambda: Datation("scale_factor_error"),
    "datation.jitter": lambda: Datation("jitter"),
    "synchronisation.delay": lambda: EventDelay(
        "dates of the synchronisation commands (pulse or bus message)"
    ),
    "latency.tm-request": lambda: EventDelay(
        "dates of data availability on the bus and of the TM requests"
    ),
    "latency.availability": lambda: EventDelay("dates of data availability on the bus"),
}
