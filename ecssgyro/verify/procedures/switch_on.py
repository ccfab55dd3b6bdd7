"""Switch-on procedures: start-up (4.3, 5.4.7), warm-up (4.4, 5.4.8) and the switch-on to
switch-on repeatabilities of bias and scale factor (5.4.2.3.2d, 5.4.4.3j).

They read the power cycles of switch-on and start-up records, dated by the campaign's
events ('1800 s: power_on', reference time). Full performance, which ends the warm-up, is
read as each measurement-phase performance of the spec that a static record shows (the bias
over T, the ARW) and names those it cannot show (`FullPerformance`); the stabilised
estimates of a cycle are taken after the spec's warm-up duration, and the repeatability
compares the one before each switch-off with the one after the next switch-on.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from itertools import pairwise

from ecssgyro.core.quantities import Quantity, Range
from ecssgyro.core.units import from_si
from ecssgyro.data.campaign import CampaignRecord
from ecssgyro.spec.model import (
    Requirement,
    WithAbsoluteError,
    WithObservationTime,
    WithOffDuration,
    WithOnDuration,
)
from ecssgyro.verify.analyses.switch_on import (
    Cycle,
    SwitchOnCycles,
    cycle_parameters,
    cycle_spans,
)
from ecssgyro.verify.judging import Judgement, add_value, timed_events
from ecssgyro.verify.plot_data import SwitchOnPlot, SwitchOnSeries, WarmUpCycle, WarmUpPlot
from ecssgyro.verify.procedures.base import (
    Context,
    NotVerifiable,
    Outcomes,
    Plan,
    Procedure,
    ProcedureTable,
    along_table_axis,
    table_earth_rate,
    usable,
)
from ecssgyro.verify.procedures.thermal import short_of_range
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


@dataclass(frozen=True)
class FullPerformance:
    """What ends the warm-up (4.4.1a): each measurement-phase performance the spec names
    among those 5.4.8.2b lists, read on the windows of T after a switch-on where a static
    record shows it (the bias over T, the ARW), named where it cannot (scale factor,
    misalignment: they need a turning table or several orientations)."""

    bias_tolerance: float
    window: float
    arw_limit: float = 0.0
    """0 when the spec gives no ARW."""
    unobserved: tuple[str, ...] = ()
    """Requirements on performances the switch-on records cannot follow, as 'id (metric)'."""


_NOT_ON_A_STATIC_RECORD = (
    "scale-factor.compensated",
    "scale-factor.uncompensated",
    "misalignment.absolute",
    "misalignment.relative",
)


def full_performance(context: Context, compensated: bool) -> FullPerformance | None:
    """The full performance from the spec's measurement-phase requirements; None without a
    bias value over T (the one the warm-up is timed on)."""
    bias_metric = "bias.compensated" if compensated else "bias.uncompensated"
    bias: tuple[float, float] | None = None
    arw = 0.0
    unobserved = []
    for requirement in context.spec.requirements:
        if context.spec.effective(requirement).phase not in (None, "measurement"):
            continue
        limit = requirement.limit if isinstance(requirement.limit, Quantity) else None
        observation = (
            requirement.observation_time if isinstance(requirement, WithObservationTime) else None
        )
        if requirement.metric == bias_metric and limit and isinstance(observation, Quantity):
            if bias is None or limit.si < bias[0]:
                bias = (limit.si, observation.si)
        elif requirement.metric == "noise.arw" and limit:
            arw = limit.si if not arw else min(arw, limit.si)
        elif requirement.metric in _NOT_ON_A_STATIC_RECORD and requirement.metric != (
            "scale-factor.uncompensated" if compensated else "scale-factor.compensated"
        ):
            unobserved.append(f"{requirement.id} ({requirement.metric})")
    if bias is None:
        return None
    return FullPerformance(bias[0], bias[1], arw, tuple(unobserved))


def plan_cycles(
    context: Context,
    *,
    minimum_switch_ons: int,
    window: float = 0.0,
    tolerance: float = -1.0,
    settle: float = 0.0,
    scale_factor: bool = False,
    warm_window: float = 0.0,
    noise_limit: float = 0.0,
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
                ("noise_limit", noise_limit),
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


def cycles_of(outcomes: Outcomes) -> list[tuple[CampaignRecord, Cycle]]:
    return [
        (record, cycle)
        for record, values in usable(outcomes, SwitchOnCycles)
        for cycle in values.cycles
    ]


def _operational_ranges(
    requirement: Requirement, context: Context
) -> tuple[float | None, tuple[float, float] | None]:
    """(largest input rate, (low, high) temperature) of the requirement's condition set, in
    SI; None for what the spec does not name."""
    name = context.spec.effective(requirement).conditions
    sets = context.spec.conditions or {}
    conditions = sets.get(name) if isinstance(name, str) else None
    if conditions is None:
        return None, None
    rate = conditions.input_range
    band = conditions.temperature_range
    temperatures = None
    if isinstance(band, Range):
        low, high = sorted((band.low.si, band.high.si))
        temperatures = (low, high)
    return rate.si if isinstance(rate, Quantity) else None, temperatures


def start_up_coverage(
    requirement: Requirement,
    context: Context,
    rates: list[float],
    temperatures: list[float],
) -> tuple[str, bool]:
    """What the start-ups cover of the operational input range and temperatures the clause
    asks (5.4.7.3a), and whether that falls short."""
    input_range, band = _operational_ranges(requirement, context)
    if input_range is None and band is None:
        return (
            "; the spec names no operational input range or temperature range for it, so "
            "the coverage of 5.4.7.3a is not checked",
            False,
        )
    parts, short = [], False
    largest = max((abs(r) for r in rates), default=0.0)
    if input_range is not None:
        covered = largest >= (1 - _RANGE_SLACK) * input_range
        short = short or not covered
        parts.append(
            f"table rates up to {from_si(largest, 'deg/s'):.3g} deg/s of the "
            f"{from_si(input_range, 'deg/s'):.3g} deg/s input range"
        )
    if band is not None:
        if temperatures:
            covered = not short_of_range(temperatures, band)
            parts.append(
                f"unit temperatures {min(temperatures) - 273.15:.1f} to "
                f"{max(temperatures) - 273.15:.1f} degC of {band[0] - 273.15:g} to "
                f"{band[1] - 273.15:g} degC"
            )
        else:
            covered = False
            parts.append("no temperature recorded")
        short = short or not covered
    return (
        "; start-ups at "
        + " and ".join(parts)
        + (": the operational range the clause covers is not shown (5.4.7.3a)" if short else ""),
        short,
    )


#: A tested rate within this fraction of the input range's end covers it.
_RANGE_SLACK = 0.1


class StartUp(Procedure):
    """Switch-on to first valid output, and the rate error then (4.3.1a, 5.4.7.2a), over
    the operational input range and temperatures the spec names (5.4.7.3a)."""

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
        rates, temperatures, on_gyro_time = [], [], set()
        for record, cycle in cycles_of(outcomes):
            found = cycle.start_up
            if found is None:
                continue
            judgement.records.setdefault(record.unit, []).append(record.file)
            rates.append(found.table_rate)
            measured = found.temperature
            temperatures.append(
                measured if measured is not None else record.conditions.temperature.si
            )
            if found.time_base == "gyro":
                on_gyro_time.add(record.file)
            if not self.rate_error:
                add_value(judgement, record.unit, found.duration, found.uncertainty)
                continue
            assert isinstance(absolute, Quantity)
            # Allowed error: the ratio of the input rate, but never less than the absolute
            # error (so that a static switch-on can be judged at all).
            allowed = max(ratio * abs(found.applied_rate), absolute.si)
            add_value(
                judgement,
                record.unit,
                abs(found.rate_error) / allowed,
                found.rate_error_uncertainty / allowed,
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
            judgement.note = "switch-on to first valid sample"
        judgement.note += (
            f", timed on the gyro's own time tags in {len(on_gyro_time)} record(s) without "
            "the external reference time (reference_time column)"
            if on_gyro_time
            else ", timed on the external reference time"
        )
        coverage, short = start_up_coverage(requirement, context, rates, temperatures)
        judgement.note += coverage
        judgement.inconclusive = judgement.inconclusive or short
        return judgement


class WarmUp(Procedure):
    """Switch-on to full performance, and the drift integrated over it (4.4.1a, 5.4.8.2a)."""

    clause = "5.4.8.3a"
    kernel = "timing.warm_up: windows of T settle within the bias (and ARW) limits"

    def __init__(self, drift: bool):
        self.drift = drift
        self.performance = FullPerformance(0.0, 0.0)
        """What ends the warm-up, read from the spec by `plan`."""

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        compensated = all(r.compensated for role in _CYCLE_ROLES for r in context.records(role))
        performance = full_performance(context, compensated)
        if performance is None:
            which = "bias.compensated" if compensated else "bias.uncompensated"
            raise NotVerifiable(
                f"full performance is read as the bias settling within the spec's {which} "
                "limit over its observation time, but the spec has no such requirement"
            )
        self.performance = performance
        return plan_cycles(
            context,
            minimum_switch_ons=1,
            window=performance.window,
            tolerance=performance.bias_tolerance,
            noise_limit=performance.arw_limit,
            what="the warm-up is timed from a switch-on",
        )

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        judgement = Judgement({}, kernel=self.kernel)
        problems = []
        plotted: list[WarmUpCycle] = []
        for record, cycle in cycles_of(outcomes):
            found = cycle.warm_up
            if found is None:
                if cycle.warm_up_problem is not None:
                    problems.append(cycle.warm_up_problem)
                continue
            judgement.records.setdefault(record.unit, []).append(record.file)
            if self.drift:
                value, sigma = found.integrated_drift, found.drift_uncertainty
            else:
                value, sigma = found.duration, found.uncertainty
            add_value(judgement, record.unit, value, sigma)
            plotted.append(WarmUpCycle(unit=record.unit, axis=record.axis, **found.model_dump()))
        if not judgement.per_unit:
            raise NotVerifiable(
                "no switch-on reaches full performance: "
                + ("; ".join(sorted(set(problems))) or "no cycle")
            )
        judgement.plot = WarmUpPlot(cycles=plotted)
        judgement.note = (
            "drift integrated from switch-on to the end of the warm-up, bias included"
            if self.drift
            else "switch-on to the end of the warm-up"
        ) + self._performance_note(plotted)
        judgement.note += _resolution_note(plotted, self.drift)
        if self.performance.unobserved:
            judgement.inconclusive = True
            judgement.note += (
                "; the switch-on records do not follow "
                + ", ".join(self.performance.unobserved)
                + ": whether those reach full performance by then is not shown"
            )
        return judgement

    def _performance_note(self, cycles: list[WarmUpCycle]) -> str:
        """What full performance was read as, and which part of it came last."""
        performance = self.performance
        note = (
            f" (full performance: the bias within {_rate_text(performance.bias_tolerance)} of "
            f"its stabilised value over windows of T = {performance.window:g} s"
        )
        if performance.arw_limit:
            by_noise = sum(1 for c in cycles if c.decided_by == "noise")
            arw = from_si(performance.arw_limit, "deg/sqrt(h)")
            note += (
                f", and the ARW of each window under {arw:.3g} deg/sqrt(h); the noise came "
                f"last in {by_noise} of {len(cycles)} switch-ons"
            )
        return note + ")"


def _resolution_note(cycles: list[WarmUpCycle], drift: bool) -> str:
    """What the window of T resolves (5.4.8.3a): the warm-up ends somewhere in one window,
    reported as its middle with half a window (and the drift's change over that window) as
    uncertainty; a finer window, not a longer test, narrows it. A warm-up that ends in the
    first window is not measured as zero: the values are then upper bounds."""
    window = max(c.window for c in cycles)
    if window <= 0:
        return ""
    note = (
        f"; T = {window:g} s resolves the end of the warm-up to one window (value: its middle;"
        " uncertainty: half a window"
        + (", with the drift's change over it" if drift else "")
        + "): a finer window, not a longer test, decides"
    )
    unresolved = sum(1 for c in cycles if c.settled_in_first_window)
    if unresolved:
        note += (
            f"; {unresolved} of {len(cycles)} switch-ons are within the limit from the first "
            f"window on: a warm-up of at most {window:g} s"
            + (", a drift of at most the value plus its uncertainty" if drift else "")
            + " (an upper bound, not a zero)"
        )
    return note


@dataclass(frozen=True)
class SwitchOff:
    """One switch-off followed by a switch-on: the pair of cycles the repeatability compares."""

    before: int
    """Index of the cycle that ends at the switch-off."""
    on_time: float
    """How long that cycle was on, s (from the record start when it began switched on)."""
    off_time: float
    """From the switch-off to the next switch-on, s."""


def switch_offs(cycles: list[tuple[float, float, bool]]) -> list[SwitchOff]:
    """The switch-offs of a record's cycles (start, end, starts at a switch-on), each one
    followed by the next cycle's switch-on."""
    found = []
    for index, ((start, end, _), (following, _, switched_on)) in enumerate(pairwise(cycles)):
        if switched_on and following > end:
            found.append(SwitchOff(index, end - start, following - end))
    return found


def _durations_text(offs: list[SwitchOff]) -> str:
    on = sorted({round(o.on_time) for o in offs})
    off = sorted({round(o.off_time) for o in offs})
    return f"on {', '.join(f'{v:g}' for v in on)} s and off {', '.join(f'{v:g}' for v in off)} s"


#: A cycle matches the asked on or off duration from this fraction of it on (a table's or a
#: power supply's timing is not exact to the second).
_DURATION_TOLERANCE = 0.01


class SwitchOnRepeatability(Procedure):
    """Change of the stabilised estimate from before a switch-off to after the next switch-on
    (5.4.2.3.2d, 5.4.4.3j): the bias of the last window of T before the switch-off against
    that of the first window of T after the warm-up; the scale factor of the two cycles.

    Only switch-offs whose on and off durations reach the requirement's are compared; the
    note says what the records held when they differ.
    """

    clause = "5.4.2.3.2d"
    kernel = "stabilised estimate before each switch-off and after the next switch-on"

    def __init__(self, kind: str):
        self.kind = kind  # "bias" or "scale_factor"

    @staticmethod
    def _durations(requirement: Requirement) -> tuple[Quantity | None, Quantity | None]:
        """The on and off durations the requirement asks (5.4.2.2.3a note)."""
        on = requirement.on_duration if isinstance(requirement, WithOnDuration) else None
        off = requirement.off_duration if isinstance(requirement, WithOffDuration) else None
        return (
            on if isinstance(on, Quantity) else None,
            off if isinstance(off, Quantity) else None,
        )

    def _asked(self, requirement: Requirement) -> tuple[float, float]:
        on, off = self._durations(requirement)
        return (on.si if on else 0.0, off.si if off else 0.0)

    def _asked_text(self, requirement: Requirement) -> str:
        on, off = self._durations(requirement)
        return f"on {on or 'not given'} and off {off or 'not given'}"

    def _matches(self, requirement: Requirement, off: SwitchOff) -> bool:
        on_asked, off_asked = self._asked(requirement)
        keep = 1.0 - _DURATION_TOLERANCE
        return off.on_time >= keep * on_asked and off.off_time >= keep * off_asked

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        settle_limit = spec_limit(context, "warm-up.duration")
        settle = settle_limit.si if settle_limit is not None else 0.0
        observation = (
            requirement.observation_time if isinstance(requirement, WithObservationTime) else None
        )
        window = observation.si if isinstance(observation, Quantity) else 0.0
        plans = plan_cycles(
            context,
            minimum_switch_ons=1,
            window=window,
            settle=settle,
            scale_factor=self.kind == "scale_factor",
            what="the repeatability compares the estimates before a switch-off and after the "
            "next switch-on",
        )
        offs = [
            o
            for _, task in plans
            for o in switch_offs(cycle_spans(task, math.inf))  # the events alone date them
        ]
        if not offs:
            raise NotVerifiable(
                "no record switches the unit off and on again: the repeatability compares the "
                "estimate before a switch-off with the one after the next switch-on (5.4.2.3.2d)"
            )
        if not any(self._matches(requirement, o) for o in offs):
            raise NotVerifiable(
                f"the records' switch-off cycles are {_durations_text(offs)}, shorter than the "
                f"{self._asked_text(requirement)} the requirement asks (5.4.2.3.2d.2): repeat "
                "the cycles with those durations"
            )
        return plans

    def _estimate(self, cycle: Cycle, after_switch_on: bool) -> tuple[float, float] | None:
        """The cycle's stabilised estimate: the bias of the first window of T after its
        switch-on or of the last before its switch-off; the scale factor of its runs."""
        if self.kind == "bias":
            bias = cycle.bias_after_on if after_switch_on else cycle.bias
            return None if bias is None else (bias.estimate, bias.uncertainty)
        found = cycle.scale_factor
        return None if found is None else (found.error, found.uncertainty)

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        judgement = Judgement({}, kernel=self.kernel)
        series: list[SwitchOnSeries] = []
        compared: list[SwitchOff] = []
        skipped: list[SwitchOff] = []
        for record, values in usable(outcomes, SwitchOnCycles):
            cycles = values.cycles
            spans = [(c.start, c.end, c.switch_on) for c in cycles]
            changes = []
            for off in switch_offs(spans):
                if not self._matches(requirement, off):
                    skipped.append(off)
                    continue
                before = self._estimate(cycles[off.before], after_switch_on=False)
                after = self._estimate(cycles[off.before + 1], after_switch_on=True)
                if before is None or after is None:
                    continue
                change = after[0] - before[0]
                add_value(judgement, record.unit, change, math.hypot(before[1], after[1]))
                changes.append(change)
                compared.append(off)
            if changes:
                judgement.records.setdefault(record.unit, []).append(record.file)
                series.append(SwitchOnSeries(unit=record.unit, axis=record.axis, changes=changes))
        if not judgement.per_unit:
            what = "bias" if self.kind == "bias" else "scale factor (runs at opposite rates)"
            raise NotVerifiable(
                f"no switch-off has a stabilised {what} estimate before it and after the next "
                "switch-on: the cycles are too short after the warm-up, or hold no such runs "
                "(5.4.2.3.2d)"
            )
        judgement.plot = SwitchOnPlot(series=series)
        settle = dict(outcomes[0][1].task.parameters)["settle"]
        what = (
            "bias of the last window before each switch-off against the first window after "
            "the next switch-on's warm-up"
            if self.kind == "bias"
            else "scale factor of the cycle before each switch-off against that of the next"
        )
        judgement.note = (
            f"change of the {what} ({settle:g} s after switch-on"
            + ("" if settle else ", the spec gives no warm-up duration to skip")
            + f"), {len(compared)} switch-off(s) of {_durations_text(compared)}"
            + f" (asked: {self._asked_text(requirement)})"
        )
        if skipped:
            judgement.note += (
                f"; {len(skipped)} switch-off(s) of {_durations_text(skipped)} are shorter "
                "than asked and left out"
            )
        return judgement


PROCEDURES: ProcedureTable = {
    "start-up.duration": lambda: StartUp(rate_error=False),
    "start-up.rate-error": lambda: StartUp(rate_error=True),
    "warm-up.duration": lambda: WarmUp(drift=False),
    "warm-up.integrated-drift": lambda: WarmUp(drift=True),
    "bias.repeatability.switch-on": lambda: SwitchOnRepeatability("bias"),
    "scale-factor.repeatability.switch-on": lambda: SwitchOnRepeatability("scale_factor"),
}


def _rate_text(rate: float) -> str:
    return f"{from_si(rate, 'deg/h'):.3g} deg/h"
