"""Failure detection coverage (5.4.12.1a) and stimulation (5.4.13) procedures.

Coverage: the campaign's events date the failures injected in failure records ('200 s:
frozen failure for 20 s on X'); a failure counts as detected when the validity flag or the
health status flags a sample inside its window. The coverage of a unit is its detected
over injected failures, all axes pooled, with its one-sided Clopper-Pearson bound at the
requirement's confidence level.

Stimulation: the record's declared stimulus ('constant 10 deg/h from 20 s for 30 s'), kept
where the unit was in test mode (the 'test' command up to the next 'measurement', 'reset'
or 'power_off'), against the output: scale factor error and smallest resolved step.

"""

from __future__ import annotations

import math
import re

from ecssgyro.analysis.output_health import binomial_lower, binomial_upper
from ecssgyro.core.errors import EcssGyroError
from ecssgyro.core.tolerance import ONE_SIGMA
from ecssgyro.core.units import si_value
from ecssgyro.data.campaign import CampaignRecord
from ecssgyro.spec.model import Requirement
from ecssgyro.verify.analyses.base import window_parameters
from ecssgyro.verify.analyses.health import (
    FailureCoverage,
    FalseAlarmCounts,
    StimulationResponse,
)
from ecssgyro.verify.judging import Judgement, add_value, injected_failures, timed_events
from ecssgyro.verify.procedures.base import (
    Context,
    NotVerifiable,
    Outcomes,
    Plan,
    Procedure,
    ProcedureTable,
    confidence_level,
    usable,
)
from ecssgyro.verify.tasks import RecordTask


class FalseAlarms(Procedure):
    """False alarms of the failure detection over records without injected failures (4.8.2b)."""

    per_axis = False  # failure detection is the unit's, over all its channels

    clause = "4.8.2b"
    kernel = "output_health.health_statistics"

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        records = context.records("static")
        if not records:
            raise NotVerifiable("no static record to count false alarms on")
        return [(r, RecordTask("health", context.path_of(r))) for r in records]

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        judgement = Judgement({}, kernel=self.kernel, performance_type="max")
        level = confidence_level(requirement, context)
        for record, values in usable(outcomes, FalseAlarmCounts):
            alarms, samples = values.false_alarm_samples, values.samples
            rate = values.false_alarm_rate
            add_value(
                judgement,
                record.unit,
                rate,
                binomial_upper(alarms, samples, ONE_SIGMA) - rate,
                binomial_upper(alarms, samples, level),
            )
            judgement.records.setdefault(record.unit, []).append(record.file)
        judgement.note = (
            "false-alarm fraction of the monitored samples, with its one-sided Clopper-Pearson "
            "bound at the confidence level"
        )
        return judgement


class Coverage(Procedure):
    """Detected over injected failures per unit (5.4.12.1a)."""

    per_axis = False  # failure detection is the unit's, over all its channels

    clause = "5.4.12.1a"
    kernel = "output_health.health_statistics with the injected windows"

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        plans: Plan = []
        for record in context.records("failure"):
            windows = [
                (f.start, f.duration, 0.0)
                for f in injected_failures(record.conditions.events)
                if f.axis in (None, record.axis)
            ]
            if windows:
                parameters = window_parameters("", windows)
                plans.append((record, RecordTask("coverage", context.path_of(record), parameters)))
        if not plans:
            raise NotVerifiable(
                "no failure record with injected failures dated in the campaign's events "
                "('200 s: frozen failure for 20 s') (5.4.12.1a)"
            )
        return plans

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        counts: dict[str, list[int]] = {}
        files: dict[str, list[str]] = {}
        for record, values in usable(outcomes, FailureCoverage):
            total = counts.setdefault(record.unit, [0, 0])
            total[0] += values.detected
            total[1] += values.injected
            files.setdefault(record.unit, []).append(record.file)
        judgement = Judgement({}, kernel=self.kernel, records=files, performance_type="max")
        level = confidence_level(requirement, context)
        for unit, (detected, injected) in counts.items():
            if not injected:
                continue
            coverage = detected / injected
            # Clopper-Pearson lower bounds: one sigma as the uncertainty, the level's decides
            sigma = coverage - binomial_lower(detected, injected, ONE_SIGMA)
            add_value(judgement, unit, coverage, sigma)
            judgement.bounds[unit] = binomial_lower(detected, injected, level)
            judgement.parameters[f"{unit} detected/injected"] = f"{detected}/{injected}"
        if not judgement.per_unit:
            raise NotVerifiable("no injected failure falls inside the records")
        judgement.note = "failures flagged within their window over those injected, axes pooled"
        return judgement


_STIMULUS = re.compile(
    r"^(?P<kind>constant|sine) (?P<level>.+?) from (?P<start>.+?) for (?P<duration>.+)$"
)


def stimulus_windows(record: CampaignRecord) -> list[tuple[float, float, float]]:
    """Constant stimulation windows of a record, cut to its test-mode periods."""
    windows = []
    for part in (record.stimulus or "").split(";"):
        match = _STIMULUS.match(part.strip())
        if match is None or match.group("kind") != "constant":
            continue
        try:
            level = si_value(match.group("level"), "angular rate")
            start = si_value(match.group("start"), "time")
            duration = si_value(match.group("duration"), "time")
        except EcssGyroError:
            continue
        windows.append((start, duration, level))
    events = record.conditions.events
    tests = timed_events(events, "test")
    if not tests:
        return windows
    ends = sorted(
        timed_events(events, "measurement")
        + timed_events(events, "reset")
        + timed_events(events, "power_off")
    )
    periods = [(t, min((e for e in ends if e > t), default=math.inf)) for t in tests]
    cut = []
    for start, duration, level in windows:
        for low, high in periods:
            a, b = max(start, low), min(start + duration, high)
            if b > a:
                cut.append((a, b - a, level))
    return cut


class Stimulation(Procedure):
    """Stimulation scale factor error or resolution (5.4.13.1a)."""

    clause = "5.4.13.1a"
    kernel = "frequency.stimulation on the constant stimulation windows"

    def __init__(self, resolution: bool):
        self.resolution = resolution

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        plans: Plan = []
        for role in ("stimulation", "failure"):
            for record in context.records(role):
                windows = stimulus_windows(record)
                if len({level for _, _, level in windows}) >= 1 and windows:
                    task = RecordTask(
                        "stimulation", context.path_of(record), window_parameters("", windows)
                    )
                    plans.append((record, task))
        if not plans:
            raise NotVerifiable(
                "no record with constant stimulation windows in test mode (the record's "
                "'stimulus', e.g. 'constant 10 deg/h from 20 s for 30 s') (5.4.13.2)"
            )
        return plans

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        judgement = Judgement({}, kernel=self.kernel, performance_type="max")
        unresolved: list[float] = []
        for record, values in usable(outcomes, StimulationResponse):
            judgement.records.setdefault(record.unit, []).append(record.file)
            if self.resolution:
                if values.resolution is None:
                    continue
                add_value(judgement, record.unit, values.resolution, 0.0)
                if values.unresolved_step is not None:
                    unresolved.append(values.unresolved_step)
            else:
                add_value(
                    judgement, record.unit, abs(values.scale_factor_error), values.uncertainty
                )
        if not judgement.per_unit:
            raise NotVerifiable("no stimulus step moved the output by half of itself")
        judgement.note = (
            "smallest stimulus step that moved the output by half of it or more"
            if self.resolution
            else "slope of the output against the stimulus, minus one"
        )
        if unresolved:
            judgement.note += f"; a step of {max(unresolved):.3g} rad/s was not resolved"
            judgement.inconclusive = True
        return judgement


PROCEDURES: ProcedureTable = {
    "failure-detection.false-alarm": FalseAlarms,
    "failure-detection.coverage": Coverage,
    "stimulation.resolution": lambda: Stimulation(resolution=True),
    "stimulation.scale-factor-error": lambda: Stimulation(resolution=False),
}
