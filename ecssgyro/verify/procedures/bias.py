"""Bias procedures (5.4.2): bias over T, compensated or not, with the noise check of
5.4.2.3.2b note 1, and its repeatability across environments (the stability over a period
is in `stability`, with the other periodic estimates).
"""

from __future__ import annotations

from functools import partial

import numpy as np

from ecssgyro.analysis.common import noise_check
from ecssgyro.core.quantities import Quantity
from ecssgyro.data.campaign import CampaignRecord
from ecssgyro.spec.model import Requirement, WithObservationTime
from ecssgyro.verify.analyses.bias import BiasWindows
from ecssgyro.verify.judging import Judgement, add_value
from ecssgyro.verify.procedures.base import (
    ENVIRONMENT_WORDS,
    Context,
    NotVerifiable,
    Outcomes,
    Plan,
    Procedure,
    ProcedureTable,
    bias_tasks,
    usable,
)
from ecssgyro.verify.procedures.switch_on import cycles_of, plan_cycles, spec_limit


class BiasOverT(Procedure):
    """Bias per window of T on static records, Earth rate removed (5.4.2.2.2, 5.4.2.3.1)."""

    clause = "5.4.2.3.1"
    kernel = "bias.bias_per_window"

    def __init__(self, compensated: bool | None):
        self.compensated = compensated

    def _window(self, requirement: Requirement) -> float:
        observation = (
            requirement.observation_time if isinstance(requirement, WithObservationTime) else None
        )
        if isinstance(observation, Quantity):
            return observation.si
        return 100.0

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        records = context.records("static", compensated=self.compensated)
        if not records:
            which = {True: "compensated", False: "uncompensated", None: "any"}[self.compensated]
            raise NotVerifiable(f"no static record with {which} output in the campaign")
        return bias_tasks(records, context, self._window(requirement))

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        judgement = Judgement({}, kernel=self.kernel)
        for record, values in usable(outcomes, BiasWindows):
            if not values.estimates:
                continue
            for estimate, sigma in zip(values.estimates, values.uncertainties, strict=True):
                add_value(judgement, record.unit, float(estimate), float(sigma))
            judgement.records.setdefault(record.unit, []).append(record.file)
            judgement.parameters = {"T_s": values.window}
        if not judgement.per_unit:
            raise NotVerifiable("every static record is shorter than the observation time T")
        check_bias_noise(judgement, requirement)
        return judgement


def check_bias_noise(judgement: Judgement, requirement: Requirement) -> None:
    """5.4.2.3.2b note 1, with the requirement's limit as the bias test criterion: the noise
    part of the estimates (their largest uncertainty) must be under a third of it, ideally
    a tenth; over a third, the estimates cannot settle the verdict (at best partially
    compliant) and T or the test is to be lengthened."""
    if not isinstance(requirement.limit, Quantity) or not judgement.uncertainty:
        return
    check = noise_check(max(judgement.uncertainty.values()), requirement.limit.si)
    assert check is not None
    ratio = f"{check.ratio:.2g} of the criterion {requirement.limit}"
    if check.below_tenth:
        words = f"noise part of the estimates under a tenth ({ratio}, 5.4.2.3.2b note 1)"
    elif check.below_third:
        words = (
            f"noise part of the estimates under a third but not a tenth ({ratio}, "
            "5.4.2.3.2b note 1: a tenth is the ideal)"
        )
    else:
        judgement.inconclusive = True
        words = (
            f"noise part of the estimates not under a third ({ratio}): 5.4.2.3.2b note 1 "
            "asks at least a third, so the test does not settle the verdict; a longer T "
            "or a quieter test is needed"
        )
    judgement.note = "; ".join(n for n in (judgement.note, words) if n)


class BiasRepeatabilityEnvironment(Procedure):
    """Bias change between before and after an environment (5.4.2.3.2e)."""

    clause = "5.4.2.3.2e"
    kernel = "bias.estimate before and after"

    def __init__(self, environment: str):
        self.environment = environment

    def _matches(self, record: CampaignRecord) -> bool:
        label = (record.conditions.environment or "").lower()
        return any(word in label for word in ENVIRONMENT_WORDS[self.environment])

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        records = context.records("environment", where=self._matches)
        phases = {r.conditions.phase for r in records}
        if not {"before", "after"} <= phases:
            raise NotVerifiable(
                f"the campaign has no {self.environment} environment records both before and "
                "after the environment (5.4.2.3.2e)"
            )
        window = BiasOverT(None)._window(requirement)
        return bias_tasks(records, context, window)

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        means: dict[tuple[str, str, str], list[float]] = {}
        files: dict[str, list[str]] = {}
        for record, values in usable(outcomes, BiasWindows):
            key = (record.unit, record.axis, record.conditions.phase or "")
            means.setdefault(key, []).extend(values.estimates)
            files.setdefault(record.unit, []).append(record.file)
        judgement = Judgement({}, kernel=self.kernel, records=files)
        for (unit, axis, phase), before in means.items():
            if phase != "before" or (unit, axis, "after") not in means:
                continue
            after = means[(unit, axis, "after")]
            judgement.per_unit.setdefault(unit, []).append(float(np.mean(after) - np.mean(before)))
        if not judgement.per_unit:
            raise NotVerifiable("no unit axis has both a before and an after record")
        judgement.note = "change of the mean bias from before to after, per unit and axis"
        return judgement


class PhaseAwareBias(Procedure):
    """Bias over T: in the measurement phase on static records (BiasOverT), in the warm-up
    phase on the windows of T from switch-on to the spec's warm-up duration (5.4.8.2b)."""

    clause = "5.4.8.2b"
    kernel = "bias.bias_per_window over the warm-up phase of each switch-on"

    def __init__(self, compensated: bool):
        self.measurement = BiasOverT(compensated)

    def _warm_up(self, requirement: Requirement, context: Context) -> bool:
        return bool(context.spec.effective(requirement).phase == "warm-up")

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        if context.spec.effective(requirement).phase == "start-up":
            raise NotVerifiable(
                f"this version verifies {requirement.metric} in the measurement and warm-up "
                "phases, not over the start-up phase"
            )
        if not self._warm_up(requirement, context):
            return self.measurement.plan(requirement, context)
        self.kernel = PhaseAwareBias.kernel
        warm_up = spec_limit(context, "warm-up.duration")
        if warm_up is None:
            raise NotVerifiable(
                "the warm-up phase is bounded by the spec's warm-up.duration, which the spec "
                "does not give"
            )
        return plan_cycles(
            context,
            minimum_switch_ons=1,
            settle=warm_up.si,
            warm_window=self.measurement._window(requirement),
            what="the warm-up phase starts at a switch-on",
        )

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        if not self._warm_up(requirement, context):
            return self.measurement.judge(requirement, context, outcomes)
        judgement = Judgement({}, kernel=self.kernel)
        problems = []
        for record, cycle in cycles_of(outcomes):
            found = cycle.warm_up_bias
            if found is None:
                if cycle.warm_up_bias_problem is not None:
                    problems.append(cycle.warm_up_bias_problem)
                continue
            for value, sigma in zip(found.estimates, found.uncertainties, strict=True):
                add_value(judgement, record.unit, value, sigma)
            judgement.records.setdefault(record.unit, []).append(record.file)
        if not judgement.per_unit:
            raise NotVerifiable(
                "no window of T fits in the warm-up phase of the switch-ons: "
                + ("; ".join(sorted(set(problems))) or "no switch-on")
            )
        judgement.note = "bias per window of T from switch-on to the end of the warm-up phase"
        check_bias_noise(judgement, requirement)
        return judgement


PROCEDURES: ProcedureTable = {
    "bias.compensated": lambda: PhaseAwareBias(True),
    "bias.uncompensated": lambda: PhaseAwareBias(False),
    **{
        f"bias.repeatability.{environment}": partial(BiasRepeatabilityEnvironment, environment)
        for environment in ("mechanical", "thermal-vacuum", "irradiation")
    },
}
