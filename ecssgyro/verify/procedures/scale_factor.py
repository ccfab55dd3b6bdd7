"""Scale factor repeatability over an environment (5.4.4.3k) from motion-table runs.

The runs of the records taken before and after the environment (campaign conditions: the
environment label and phase), with the sensing axis along the table axis, each give a
least-squares scale factor error per unit axis; the value is after minus before.

"""

from __future__ import annotations

import math
from functools import partial
from typing import Any

from ecssgyro.analysis.scale_factor import fit_scale_factor, nonlinearity_over
from ecssgyro.core.errors import EcssGyroError
from ecssgyro.core.quantities import Quantity, Range
from ecssgyro.data.campaign import CampaignRecord
from ecssgyro.spec.model import Requirement, WithInputRange, WithNominal
from ecssgyro.verify.analyses.scale_factor import RateRuns
from ecssgyro.verify.judging import Judgement, add_value
from ecssgyro.verify.plot_data import NonLinearityPlot, NonLinearitySeries
from ecssgyro.verify.procedures.base import (
    ENVIRONMENT_WORDS,
    Context,
    NotVerifiable,
    Outcomes,
    Plan,
    Procedure,
    ProcedureTable,
    along_table_axis,
    article,
    run_tasks,
    usable,
)


class ScaleFactor(Procedure):
    """Least-squares scale factor over runs at positive and negative rates (5.4.4.3)."""

    clause = "5.4.4.3"
    kernel = "scale_factor.fit_scale_factor over whole revolutions"

    def __init__(self, compensated: bool | None, non_linearity: bool = False):
        self.compensated = compensated
        self.non_linearity = non_linearity

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        nominal = requirement.nominal if isinstance(requirement, WithNominal) else None
        if isinstance(nominal, Quantity) and nominal.dimension == "scale factor":
            raise NotVerifiable(
                f"the nominal scale factor {nominal} is per LSB, but the records hold "
                "physical rates: give records of the raw counts"
            )
        records = context.records(
            "motion-table", compensated=self.compensated, where=along_table_axis
        )
        if not records:
            which = {True: "compensated", False: "uncompensated", None: "any"}[self.compensated]
            raise NotVerifiable(
                f"no motion-table record with {which} output and the sensing axis along the "
                "table axis (5.4.4.3a, note 2)"
            )
        # Over whole revolutions only the Earth rate along the table axis remains (note 2).
        return run_tasks(records, context)

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        nominal = requirement.nominal if isinstance(requirement, WithNominal) else None
        sf0 = nominal.si if isinstance(nominal, Quantity) else 1.0
        by_axis: dict[tuple[str, str], list[Any]] = {}
        files: dict[str, list[str]] = {}
        for record, values in usable(outcomes, RateRuns):
            by_axis.setdefault((record.unit, record.axis), []).extend(values.runs)
            files.setdefault(record.unit, []).append(record.file)
        judgement = Judgement({}, kernel=self.kernel, records=files)
        series: list[NonLinearitySeries] = []
        for (unit, axis), runs in by_axis.items():
            try:
                fit = fit_scale_factor(runs, reference_scale_factor=sf0)
            except EcssGyroError as error:
                raise NotVerifiable(f"{unit} axis {axis}: {error}") from None
            if self.non_linearity:
                band = requirement.input_range if isinstance(requirement, WithInputRange) else None
                low, high = (
                    (abs(band.low.si), abs(band.high.si))
                    if isinstance(band, Range)
                    else (0.0, math.inf)
                )
                low, high = min(low, high), max(low, high)
                if low == high:
                    low = 0.0
                try:
                    found = nonlinearity_over(fit, low if low > 0 else 0.0, high)
                except EcssGyroError as error:
                    raise NotVerifiable(str(error)) from None
                for v in found.values:
                    add_value(judgement, unit, float(v), found.uncertainty)
            else:
                add_value(judgement, unit, fit.error, fit.error_uncertainty)
            series.append(
                NonLinearitySeries(
                    unit=unit,
                    axis=axis,
                    rates=fit.applied_rates.tolist(),
                    non_linearity=fit.nonlinearity.tolist(),
                )
            )
        judgement.plot = NonLinearityPlot(series=series)
        judgement.parameters = {"sf0": sf0}
        return judgement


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
            and any(word in label for word in ENVIRONMENT_WORDS[self.environment])
            and along_table_axis(record)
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
                f"and after {article(self.environment)} {self.environment} environment (5.4.4.3k)"
            )
        return run_tasks(records, context)

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        runs: dict[tuple[str, str, str], list[Any]] = {}
        files: dict[str, list[str]] = {}
        for record, values in usable(outcomes, RateRuns):
            key = (record.unit, record.axis, record.conditions.phase or "")
            runs.setdefault(key, []).extend(values.runs)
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


PROCEDURES: ProcedureTable = {
    "scale-factor.compensated": lambda: ScaleFactor(True),
    "scale-factor.uncompensated": lambda: ScaleFactor(False),
    "scale-factor.non-linearity": lambda: ScaleFactor(None, non_linearity=True),
    "scale-factor.low-rate-non-linearity": lambda: ScaleFactor(None, non_linearity=True),
    **{
        f"scale-factor.repeatability.{environment}": partial(ScaleFactorRepeatability, environment)
        for environment in ("mechanical", "thermal-vacuum", "irradiation")
    },
}
