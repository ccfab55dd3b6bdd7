"""Scale factor repeatability over an environment (5.4.4.3k) from motion-table runs.

The runs of the records taken before and after the environment (campaign conditions: the
environment label and phase), with the sensing axis along the table axis, each give a
least-squares scale factor error per unit axis; the value is after minus before.
"""

from __future__ import annotations

import math
from typing import Any

from ecssgyro.analysis.scale_factor import fit_scale_factor
from ecssgyro.data.campaign import CampaignRecord
from ecssgyro.errors import EcssGyroError
from ecssgyro.spec.model import Requirement
from ecssgyro.verify.judging import Judgement, add_value
from ecssgyro.verify.procedures import (
    _ENVIRONMENT_WORDS,
    Context,
    NotVerifiable,
    Outcomes,
    Plan,
    Procedure,
    _along_table_axis,
    _article,
    _usable,
    run_tasks,
)


class ScaleFactorRepeatability(Procedure):
    """Change of the scale factor error from before to after an environment (5.4.4.3k)."""

    clause = "5.4.4.3k"
    kernel = "scale_factor.fit_scale_factor before and after"

    def __init__(self, environment: str):
        self.environment = environment

    def _matches(self, record: CampaignRecord) -> bool:
        label = (record.conditions.environment or "").lower()
        return (
            record.conditions.phase is not None
            and any(word in label for word in _ENVIRONMENT_WORDS[self.environment])
            and _along_table_axis(record)
            and bool(record.applied_rates)
        )

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        records = [
            r
            for role in ("motion-table", "environment")
            for r in context.records(role, where=self._matches)
        ]
        if not {r.conditions.phase for r in records} >= {"before", "after"}:
            raise NotVerifiable(
                f"no motion-table runs with the sensing axis along the table axis both before "
                f"and after {_article(self.environment)} {self.environment} environment (5.4.4.3k)"
            )
        return run_tasks(records, context)

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        runs: dict[tuple[str, str, str], list[Any]] = {}
        files: dict[str, list[str]] = {}
        for record, values in _usable(outcomes):
            key = (record.unit, record.axis, record.conditions.phase or "")
            runs.setdefault(key, []).extend(values["runs"])
            files.setdefault(record.unit, []).append(record.file)
        judgement = Judgement({}, kernel=self.kernel, records=files)
        for (unit, axis, phase), before in sorted(runs.items()):
            after = runs.get((unit, axis, "after"))
            if phase != "before" or after is None:
                continue
            try:
                first, second = fit_scale_factor(before), fit_scale_factor(after)
            except EcssGyroError as error:
                raise NotVerifiable(f"{unit} axis {axis}: {error}") from None
            add_value(
                judgement,
                unit,
                second.error - first.error,
                math.hypot(first.error_uncertainty, second.error_uncertainty),
            )
        if not judgement.per_unit:
            raise NotVerifiable("no unit axis has runs both before and after the environment")
        judgement.note = "change of the scale factor error from before to after"
        return judgement


SCALE_FACTOR_PROCEDURES: dict[str, Any] = {
    f"scale-factor.repeatability.{environment}": (lambda e=environment: ScaleFactorRepeatability(e))
    for environment in ("mechanical", "thermal-vacuum", "irradiation")
}
