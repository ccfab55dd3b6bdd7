"""Switch-on procedures: start-up (4.3, 5.4.7), warm-up (4.4, 5.4.8) and the switch-on to
switch-on repeatabilities of bias and scale factor (5.4.2.3.2d, 5.4.4.3j).

They read the power cycles of switch-on and start-up records, dated by the campaign's
events ('1800 s: power_on', reference time). Full performance, which ends the warm-up, is
read as the bias settling within the spec's bias limit over its observation time T; the
stabilised estimates of a cycle are taken after the spec's warm-up duration.

"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ecssgyro.core.quantities import Quantity
from ecssgyro.data.campaign import CampaignRecord
from ecssgyro.spec.model import Requirement, WithAbsoluteError, WithObservationTime, WithOffDuration
from ecssgyro.verify.analyses.switch_on import cycle_parameters
from ecssgyro.verify.judging import Judgement, add_value, timed_events
from ecssgyro.verify.procedures.base import (
    Context,
    NotVerifiable,
    Outcomes,
    Plan,
    Procedure,
    along_table_axis,
    table_earth_rate,
    usable,
)
from ecssgyro.verify.tasks import RecordTask

_CYCLE_ROLES = ("switch-on", "start-up")


def _switch_ons(record: CampaignRecord) -> tuple[list[float], list[float], bool, bool]:
    ons = timed_events(record.conditions.events, "power_on")
    offs = timed_events(record.conditions.events, "power_off")
    start = record.conditions.start
    return ons, offs, start in ("measurement", "switch-on"), start == "switch-on"


def spec_limit(context: Context, metric: str) -> Quantity | None:
    for requirement in context.spec.requirements:
        if requirement.metric == metric and isinstance(requirement.limit, Quantity):
            return requirement.limit
    return None


def full_performance(context: Context, compensated: bool) -> tuple[float, float] | None:
    """(bias tolerance, window T) that define full performance, from the spec's bias limit."""
    metric = "bias.compensated" if compensated else "bias.uncompensated"
    for requirement in context.spec.requirements:
        observation = (
            requirement.observation_time
            if isinstance(requirement, WithObservationTime)
            else None
        )
        if (
            requirement.metric == metric
            and isinstance(requirement.limit, Quantity)
            and isinstance(observation, Quantity)
        ):
            return requirement.limit.si, observation.si
    return None


def plan_cycles(
    context: Context,
    *,
    minimum_switch_ons: int,
    window: float = 0.0,
    tolerance: float = -1.0,
    settle: float = 0.0,
    scale_factor: bool = False,
    warm_window: float = 0.0,
    what: str,
) -> Plan:
    """A 'cycles' task for every switch-on or start-up record with enough switch-ons."""
    plans: Plan = []
    for role in _CYCLE_ROLES:
        for record in context.records(role):
            if scale_factor and not along_table_axis(record):
                continue  # the scale factor needs the sensing axis along the table axis
            ons, offs, on_at_start, switched = _switch_ons(record)
            if len(ons) + int(switched) < minimum_switch_ons:
                continue
            parameters = (
                ("earth_rate", context.earth_rate(record)),
                ("table_earth_rate", table_earth_rate(record, context)),
                ("settle", settle),
                ("window", window),
                ("tolerance", tolerance),
                ("scale_factor", float(scale_factor)),
                ("warm_window", warm_window),
                *cycle_parameters(
                    ons, offs, on_at_start=on_at_start, switched_on_at_start=switched
                ),
            )
            plans.append((record, RecordTask("cycles", context.path_of(record), parameters)))
    if not plans:
        along = " and the sensing axis along the table axis" if scale_factor else ""
        raise NotVerifiable(
            f"no switch-on or start-up record with {minimum_switch_ons} switch-on(s) dated by "
            f"the campaign's events (e.g. '1800 s: power_on'){along}: {what}"
        )
    return plans


def cycles_of(outcomes: Outcomes) -> list[tuple[CampaignRecord, dict[str, Any]]]:
    return [(record, cycle) for record, values in usable(outcomes) for cycle in values["cycles"]]


class StartUp(Procedure):
    """Switch-on to first valid output, and the rate error then (4.3.1a, 5.4.7.2a)."""

    clause = "5.4.7.3a"
    kernel = "first valid sample after each switch-on (timing.start_up)"

    def __init__(self, rate_error: bool):
        self.rate_error = rate_error

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        return plan_cycles(
            context, minimum_switch_ons=1, what="the start-up is timed from a switch-on"
        )

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        judgement = Judgement({}, kernel=self.kernel)
        absolute = (
            requirement.absolute_error if isinstance(requirement, WithAbsoluteError) else None
        )
        ratio = requirement.limit.si if isinstance(requirement.limit, Quantity) else math.inf
        for record, cycle in cycles_of(outcomes):
            found = cycle.get("start_up")
            if found is None:
                continue
            judgement.records.setdefault(record.unit, []).append(record.file)
            if not self.rate_error:
                add_value(judgement, record.unit, found["duration"], found["uncertainty"])
                continue
            assert isinstance(absolute, Quantity)
            # Allowed error: the ratio of the input rate, but never less than the absolute
            # error (so that a static switch-on can be judged at all).
            allowed = max(ratio * abs(found["applied_rate"]), absolute.si)
            add_value(
                judgement,
                record.unit,
                abs(found["rate_error"]) / allowed,
                found["rate_error_uncertainty"] / allowed,
            )
        if not judgement.per_unit:
            raise NotVerifiable("no valid output follows any switch-on of the records")
        if self.rate_error:
            judgement.dimensionless_limit = 1.0
            judgement.ratio_of = "the allowed error"
            judgement.note = (
                "first valid rate error over the allowed error, max(ratio x input rate, "
                "absolute error)"
            )
        else:
            judgement.note = "switch-on to first valid sample, reference time"
        return judgement


class WarmUp(Procedure):
    """Switch-on to full performance, and the drift integrated over it (4.4.1a, 5.4.8.2a)."""

    clause = "5.4.8.3a"
    kernel = "timing.warm_up: window means of T settle within the bias limit"

    def __init__(self, drift: bool):
        self.drift = drift

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        compensated = all(r.compensated for role in _CYCLE_ROLES for r in context.records(role))
        performance = full_performance(context, compensated)
        if performance is None:
            which = "bias.compensated" if compensated else "bias.uncompensated"
            raise NotVerifiable(
                f"full performance is read as the bias settling within the spec's {which} "
                "limit over its observation time, but the spec has no such requirement"
            )
        tolerance, window = performance
        return plan_cycles(
            context,
            minimum_switch_ons=1,
            window=window,
            tolerance=tolerance,
            what="the warm-up is timed from a switch-on",
        )

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        judgement = Judgement({}, kernel=self.kernel)
        problems = []
        plot: dict[str, Any] = {"kind": "warm-up", "cycles": []}
        for record, cycle in cycles_of(outcomes):
            found = cycle.get("warm_up")
            if found is None:
                if "warm_up_problem" in cycle:
                    problems.append(cycle["warm_up_problem"])
                continue
            judgement.records.setdefault(record.unit, []).append(record.file)
            if self.drift:
                value, sigma = found["integrated_drift"], found["drift_uncertainty"]
            else:
                value, sigma = found["duration"], found["uncertainty"]
            add_value(judgement, record.unit, value, sigma)
            plot["cycles"].append({"unit": record.unit, "axis": record.axis, **found})
        if not judgement.per_unit:
            raise NotVerifiable(
                "no switch-on reaches full performance: "
                + ("; ".join(sorted(set(problems))) or "no cycle")
            )
        judgement.plot = plot
        judgement.note = (
            "drift integrated from switch-on to the end of the warm-up, bias included"
            if self.drift
            else "switch-on to the first window after which the bias stays within the limit"
        ) + _resolution_note(plot["cycles"], self.drift)
        return judgement


def _resolution_note(cycles: list[dict[str, Any]], drift: bool) -> str:
    """What the window of T resolves (5.4.8.3a): the warm-up ends somewhere in one window,
    reported as its middle with half a window (and the drift's change over that window) as
    uncertainty; a finer window, not a longer test, narrows it. A warm-up that ends in the
    first window is not measured as zero: the values are then upper bounds."""
    window = max(float(c.get("window", 0.0)) for c in cycles)
    if window <= 0:
        return ""
    note = (
        f"; T = {window:g} s resolves the end of the warm-up to one window (value: its middle;"
        " uncertainty: half a window"
        + (", with the drift's change over it" if drift else "")
        + "): a finer window, not a longer test, decides"
    )
    unresolved = sum(1 for c in cycles if c.get("settled_in_first_window"))
    if unresolved:
        note += (
            f"; {unresolved} of {len(cycles)} switch-ons are within the limit from the first "
            f"window on: a warm-up of at most {window:g} s"
            + (", a drift of at most the value plus its uncertainty" if drift else "")
            + " (an upper bound, not a zero)"
        )
    return note


class SwitchOnRepeatability(Procedure):
    """Spread of the stabilised estimates from one switch-on to the next (5.4.2.3.2d, 5.4.4.3j).

    Each axis's estimates are centred on that axis's mean, so pooling the axes of a unit
    compares like with like; a peak-to-peak over the pooled deviations is conservative.
    """

    clause = "5.4.2.3.2d"
    kernel = "stabilised estimate per switch-on cycle, after the warm-up"

    def __init__(self, kind: str):
        self.kind = kind  # "bias" or "scale_factor"

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        settle_limit = spec_limit(context, "warm-up.duration")
        settle = settle_limit.si if settle_limit is not None else 0.0
        observation = (
            requirement.observation_time
            if isinstance(requirement, WithObservationTime)
            else None
        )
        window = observation.si if isinstance(observation, Quantity) else 0.0
        plans = plan_cycles(
            context,
            minimum_switch_ons=2 if self.kind == "bias" else 1,
            window=window,
            settle=settle,
            scale_factor=self.kind == "scale_factor",
            what="the repeatability compares estimates from two switch-ons at least",
        )
        off = requirement.off_duration if isinstance(requirement, WithOffDuration) else None
        if isinstance(off, Quantity):
            longest = 0.0
            for record, _ in plans:
                ons, offs, _, _ = _switch_ons(record)
                gaps = [min((t for t in ons if t > o), default=math.inf) - o for o in offs]
                longest = max([longest, *[g for g in gaps if math.isfinite(g)]])
            if longest < off.si:
                raise NotVerifiable(
                    f"the records switch the unit off for {longest:g} s at most, shorter than "
                    f"the {off} off duration the requirement asks (5.4.2.3.2d.2)"
                )
        return plans

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        estimates: dict[tuple[str, str], list[tuple[float, float]]] = {}
        files: dict[str, list[str]] = {}
        for record, cycle in cycles_of(outcomes):
            found = cycle.get(self.kind)
            if found is None:
                continue
            value = found["estimate"] if self.kind == "bias" else found["error"]
            estimates.setdefault((record.unit, record.axis), []).append(
                (value, found["uncertainty"])
            )
            files.setdefault(record.unit, []).append(record.file)
        judgement = Judgement({}, kernel=self.kernel, records=files)
        plot: dict[str, Any] = {"kind": "switch-on", "series": []}
        for (unit, axis), pairs in sorted(estimates.items()):
            if len(pairs) < 2:
                continue
            values = np.array([v for v, _ in pairs])
            sigmas = np.array([s for _, s in pairs])
            for deviation, sigma in zip(values - values.mean(), sigmas, strict=True):
                add_value(judgement, unit, float(deviation), float(sigma))
            plot["series"].append({"unit": unit, "axis": axis, "estimates": values.tolist()})
        if not judgement.per_unit:
            what = "bias" if self.kind == "bias" else "scale factor (runs at opposite rates)"
            raise NotVerifiable(
                f"no unit axis has a stabilised {what} estimate after two switch-ons: the "
                "cycles are too short after the warm-up, or hold no such runs (5.4.2.3.2d)"
            )
        judgement.plot = plot
        settle = dict(outcomes[0][1].task.parameters)["settle"]
        judgement.note = (
            f"deviation of each switch-on's estimate from the axis mean, {settle:g} s after "
            "switch-on" + ("" if settle else " (the spec gives no warm-up duration to skip)")
        )
        return judgement


PROCEDURES: dict[str, Any] = {
    "start-up.duration": lambda: StartUp(rate_error=False),
    "start-up.rate-error": lambda: StartUp(rate_error=True),
    "warm-up.duration": lambda: WarmUp(drift=False),
    "warm-up.integrated-drift": lambda: WarmUp(drift=True),
    "bias.repeatability.switch-on": lambda: SwitchOnRepeatability("bias"),
    "scale-factor.repeatability.switch-on": lambda: SwitchOnRepeatability("scale_factor"),
}
