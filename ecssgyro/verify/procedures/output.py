"""Output procedures (5.4.11): the data quantisation."""

from __future__ import annotations

from ecssgyro.spec.model import Requirement
from ecssgyro.verify.analyses.output import Quantisation
from ecssgyro.verify.judging import Judgement
from ecssgyro.verify.procedures.base import (
    Context,
    Outcomes,
    Plan,
    Procedure,
    ProcedureTable,
    collect_value,
    named_output_records,
    usable,
)
from ecssgyro.verify.tasks import RecordTask


class DataQuantisation(Procedure):
    """The LSB read from the output of the named output's records (5.4.11.2a)."""

    clause = "5.4.11.2a"
    kernel = "output_health.data_quantisation"

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        records = named_output_records(requirement, context, "static")
        return [(r, RecordTask("quantisation", context.path_of(r))) for r in records]

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        judgement = Judgement({}, kernel=self.kernel, performance_type="max")
        for record, values in usable(outcomes, Quantisation):
            collect_value(judgement, record, values.lsb)
        return judgement


PROCEDURES: ProcedureTable = {"output.quantisation": DataQuantisation}
