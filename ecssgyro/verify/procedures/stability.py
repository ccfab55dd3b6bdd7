"""How errors move over a period, over temperature and over life (5.4.2.2.4, 5.4.4.2.4,
5.4.5.2.4, 5.4.5.2.5).

- Scale factor stability (5.4.4.3l): the scale factor is estimated periodically, one
  least-squares fit per group of consecutive motion-table runs holding both signs of rate,
  in records dated by the campaign (`conditions.elapsed`) that together span the period;
  the values are each estimate's departure from its axis's mean, so that the engine
  applies the requirement's performance type as for the bias stability (5.4.2.3.2f).
- Alignment stability (5.4.5.3d): the misalignment of each axis estimated at every dated
  epoch from records across the table in two orientations (as the alignment family);
  an axis direction is an angle, so the values are each epoch's departure from the mean
  axis (peak to peak: the largest angle between two epochs); the relative stability takes
  each axis pair's angle error at every epoch, less its mean.
- Alignment thermal sensitivity (5.4.5.2.5): the same estimates per temperature level
  (records at constant temperature, `conditions.temperature`), the misalignment vector
  regressed on the gyro's measured temperature; its slope times the width of the required
  range is the value (the relative one from each pair's angle error).
- Maximum bias over life (5.4.2.2.4a): every bias estimated over the stabilised static
  records of the campaign (static, before and after environments, thermal plateaus) over
  the T of the spec's bias value requirement, 100 s without one (5.4.2.3.2f lists 5.4.2.2.4
  among the periods the periodic estimates cover);
  the largest magnitude, plus the EOL allowances the campaign declares for ageing and
  radiation with their analyses (5.1.2c), which the engine adds. Without a declared
  allowance, and on BOL units, the ground measurement says nothing of the life: not
  verified.

"""

from __future__ import annotations

import math

import numpy as np

from ecssgyro.analysis.scale_factor import RunMean, fit_scale_factor
from ecssgyro.core.errors import EcssGyroError
from ecssgyro.core.quantities import Quantity
from ecssgyro.data.campaign import CampaignRecord
from ecssgyro.spec.model import Requirement, WithPeriod
from ecssgyro.verify.analyses.bias import BiasWindows
from ecssgyro.verify.analyses.scale_factor import RateRuns
from ecssgyro.verify.judging import Judgement, add_value, allowances_for
from ecssgyro.verify.procedures.alignment import (
    AlignmentProcedure,
    AxisEstimate,
    angle_between,
    relative_errors,
)
from ecssgyro.verify.procedures.base import (
    Context,
    NotVerifiable,
    Outcomes,
    Plan,
    Procedure,
    ProcedureTable,
    along_table_axis,
    bias_tasks,
    run_tasks,
    show_value,
    usable,
)
from ecssgyro.verify.procedures.bias import BiasOverT
from ecssgyro.verify.procedures.thermal import RangeCoverage, scalar_change, temperature_range


def _period(requirement: Requirement) -> float:
    period = requirement.period if isinstance(requirement, WithPeriod) else None
    return period.si if isinstance(period, Quantity) else 0.0


def _start(record: CampaignRecord) -> float | None:
    return None if record.conditions.elapsed is None else record.conditions.elapsed.si


def _length(record: CampaignRecord) -> float:
    return sum(s.duration.si for s in record.segments)


def covered_span(records: list[CampaignRecord]) -> float:
    """Time the records of one unit axis cover: first start to last end when all are dated,
    else the longest single record (undated records cannot be placed against each other)."""
    starts = [_start(r) for r in records]
    if records and all(s is not None for s in starts):
        ends = [float(s or 0.0) + _length(r) for s, r in zip(starts, records, strict=True)]
        return max(ends) - min(float(s or 0.0) for s in starts)
    return max((_length(r) for r in records), default=0.0)


def _output_key(record: CampaignRecord) -> tuple[str, str, bool]:
    return (record.unit, record.axis, record.compensated)


def _by_output(
    records: list[CampaignRecord],
) -> dict[tuple[str, str, bool], list[CampaignRecord]]:
    """Records of each unit axis and output (compensated or not)."""
    groups: dict[tuple[str, str, bool], list[CampaignRecord]] = {}
    for record in records:
        groups.setdefault(_output_key(record), []).append(record)
    return groups


def require_span(
    role: str, span: float, period: float, records: list[CampaignRecord], clause: str
) -> None:
    """Not verifiable when no series spans the period; undated records are told to be dated."""
    if span >= period:
        return
    dated = all(r.conditions.elapsed is not None for r in records)
    raise NotVerifiable(
        f"the {role} records span {_span_text(span)}, less than the {_span_text(period)} "
        "period of the stability"
        + (
            ""
            if dated
            else "; date the records repeated over the period in the campaign "
            "(records[].conditions.elapsed)"
        )
        + f" ({clause})"
    )


def _span_text(seconds: float) -> str:
    return f"{seconds / 86400:.3g} day" if seconds >= 86400 else f"{seconds:.4g} s"


# --- bias stability (5.4.2.2.4b, 5.4.2.3.2f) ---------------------------------------------


def periodic_series(records: list[CampaignRecord]) -> list[list[CampaignRecord]]:
    """The records whose estimates form one series over time, per unit axis and output: the
    dated records together (they can be placed against each other, days apart), each undated
    record on its own."""
    series: list[list[CampaignRecord]] = []
    for group in _by_output(records).values():
        dated = [r for r in group if r.conditions.elapsed is not None]
        if dated:
            series.append(dated)
        series.extend([r] for r in group if r.conditions.elapsed is None)
    return series


class BiasStability(Procedure):
    """Periodic bias estimates over the whole period, across records and days (5.4.2.3.2f).

    The bias is estimated over every window of T of the stabilised static records; the
    estimates of one unit axis, over all its dated records, are centred on their common
    mean, so a drift from one record to the next stays in the values and the engine applies
    the performance type to them as to any series over time.
    """

    clause = "5.4.2.3.2f"
    kernel = "bias.bias_per_window over every stabilised static record of the period"

    def __init__(self) -> None:
        self.series: list[list[CampaignRecord]] = []
        """The records of each series over time, chosen by `plan`."""

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        records = [r for r in context.records("static") if r.conditions.start == "measurement"]
        if not records:
            raise NotVerifiable(
                "no static record started in measurement mode (a stabilised unit) to estimate "
                "the bias periodically from (5.4.2.3.2f)"
            )
        period = _period(requirement)
        series = periodic_series(records)
        spans = [covered_span(s) for s in series]
        require_span("static", max(spans), period, records, "5.4.2.3.2f")
        chosen = [r for s, span in zip(series, spans, strict=True) if span >= period for r in s]
        self.series = [s for s, span in zip(series, spans, strict=True) if span >= period]
        return bias_tasks(chosen, context, BiasOverT(None)._window(requirement))

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        found = {record.file: values for record, values in usable(outcomes, BiasWindows)}
        judgement = Judgement({}, kernel=self.kernel, interpretation="temporal")
        counts, spans, window = [], [], 0.0
        for series in self.series:
            estimates: list[float] = []
            sigmas: list[float] = []
            for record in series:
                values = found.get(record.file)
                if values is None or not values.estimates:
                    continue
                estimates.extend(values.estimates)
                sigmas.extend(values.uncertainties)
                window = values.window
                judgement.records.setdefault(record.unit, []).append(record.file)
            if len(estimates) < 2:
                continue
            mean = float(np.mean(estimates))
            for estimate, sigma in zip(estimates, sigmas, strict=True):
                add_value(judgement, series[0].unit, float(estimate) - mean, float(sigma))
            counts.append(len(estimates))
            spans.append(covered_span(series))
        if not judgement.per_unit:
            raise NotVerifiable(
                "no unit axis has two bias estimates over the period: the static records are "
                "shorter than two observation times T (5.4.2.3.2f)"
            )
        judgement.parameters = {"T_s": window, "period_s": _period(requirement)}
        # the performance type applies over each unit's time series (5.4.2.3.2f), not
        # across the units at one window (one unit would give a peak to peak of 0)
        judgement.note = (
            f"departures of the bias over each window of T = {window:g} s from the mean of "
            f"all of one axis's estimates, {min(counts)} to {max(counts)} estimates per axis "
            f"over {_span_text(min(spans))} to {_span_text(max(spans))}"
        )
        return judgement


# --- scale factor stability (5.4.4.2.4a, 5.4.4.3l) ---------------------------------------


def periodic_groups(runs: list[RunMean]) -> list[list[RunMean]]:
    """Consecutive runs cut into groups that each hold a positive and a negative rate."""
    groups: list[list[RunMean]] = []
    current: list[RunMean] = []
    for run in runs:
        current.append(run)
        signs = {math.copysign(1.0, r.applied_rate) for r in current}
        if signs == {1.0, -1.0}:
            groups.append(current)
            current = []
    if current and groups:
        groups[-1].extend(current)
    return groups


class ScaleFactorStability(Procedure):
    """Spread of periodic scale factor estimates over the period (5.4.4.2.4a, 5.4.4.3l)."""

    clause = "5.4.4.3l"
    kernel = "scale_factor.fit_scale_factor per group of runs at both signs, over time"

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        records = [
            r for r in context.records("motion-table", where=along_table_axis) if r.applied_rates
        ]
        if not records:
            raise NotVerifiable(
                "no motion-table record with the sensing axis along the table axis (5.4.4.3l)"
            )
        period = _period(requirement)
        # a compensated and an uncompensated output of one axis are two scale factors
        spans = {key: covered_span(group) for key, group in _by_output(records).items()}
        require_span("motion-table", max(spans.values()), period, records, "5.4.4.3l")
        chosen = [r for r in records if spans[_output_key(r)] >= period]
        return run_tasks(chosen, context)

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        runs: dict[tuple[str, str, bool], list[tuple[float, list[RunMean]]]] = {}
        files: dict[str, list[str]] = {}
        for record, values in usable(outcomes, RateRuns):
            runs.setdefault(_output_key(record), []).append((_start(record) or 0.0, values.runs))
            files.setdefault(record.unit, []).append(record.file)
        judgement = Judgement({}, kernel=self.kernel, records=files)
        counts = []
        for (unit, axis, _), dated in sorted(runs.items()):
            estimates, sigmas = [], []
            for _, record_runs in sorted(dated, key=lambda item: item[0]):
                for group in periodic_groups(record_runs):
                    try:
                        fit = fit_scale_factor(group)
                    except EcssGyroError as error:
                        raise NotVerifiable(f"{unit} axis {axis}: {error}") from None
                    estimates.append(fit.error)
                    sigmas.append(fit.error_uncertainty)
            if len(estimates) < 2:
                continue
            counts.append(len(estimates))
            mean = float(np.mean(estimates))
            for estimate, sigma in zip(estimates, sigmas, strict=True):
                add_value(judgement, unit, estimate - mean, sigma)
        if not judgement.per_unit:
            raise NotVerifiable(
                "no unit axis has two scale factor estimates (runs at both signs) over the "
                "period (5.4.4.3l)"
            )
        judgement.parameters = {"period_s": _period(requirement), "estimates": min(counts)}
        judgement.note = (
            "departures of the periodic scale factor estimates from each axis's mean, "
            f"{min(counts)} to {max(counts)} estimates per axis"
        )
        return judgement


class _AlignmentOverLevels(AlignmentProcedure):
    """Alignment estimates keyed by a level (epoch or temperature) instead of the phase."""

    level_name = ""

    def __init__(self, relative: bool):
        self.relative = relative
        self.per_axis = not relative  # the relative form compares the axes

    def _level(self, record: CampaignRecord) -> str:
        raise NotImplementedError

    def _key(self, record: CampaignRecord) -> tuple[str, str, str]:
        return (record.unit, record.axis, self._level(record))

    def by_level(
        self, outcomes: Outcomes
    ) -> tuple[dict[tuple[str, str], dict[str, AxisEstimate]], dict[str, list[str]]]:
        estimates, files = self.estimates(outcomes)
        levels: dict[tuple[str, str], dict[str, AxisEstimate]] = {}
        for (unit, axis, level), estimate in estimates.items():
            levels.setdefault((unit, axis), {})[level] = estimate
        return levels, files

    def relative_by_level(
        self, levels: dict[tuple[str, str], dict[str, AxisEstimate]]
    ) -> dict[tuple[str, str, str], dict[str, tuple[float, float]]]:
        """Angle error of each axis pair of a unit at every level where both are known."""
        by_unit: dict[str, dict[str, dict[str, AxisEstimate]]] = {}
        for (unit, axis), found in levels.items():
            for level, estimate in found.items():
                by_unit.setdefault(unit, {}).setdefault(level, {})[axis] = estimate
        pairs: dict[tuple[str, str, str], dict[str, tuple[float, float]]] = {}
        for unit, per_level in by_unit.items():
            for level, axes in per_level.items():
                names = sorted(axes)
                errors = relative_errors([axes[n] for n in names])
                keys = [(a, b) for i, a in enumerate(names) for b in names[i + 1 :]]
                for (a, b), error in zip(keys, errors, strict=True):
                    pairs.setdefault((unit, a, b), {})[level] = error
        return pairs


def epochs(starts: list[float], tolerance: float) -> dict[float, str]:
    """Sorted start times grouped into epochs: a gap over `tolerance` opens a new one."""
    labels: dict[float, str] = {}
    first = previous = -math.inf
    for start in starts:
        if start - previous > tolerance:
            first = start
        labels[start] = f"epoch from {first:g} s"
        previous = start
    return labels


class AlignmentStability(_AlignmentOverLevels):
    """Spread of the alignment estimated at dated epochs over the period (5.4.5.3d)."""

    clause = "5.4.5.3d"
    kernel = "misalignment.axis_projection per mounting and epoch, spread over the epochs"

    def _select(self, record: CampaignRecord) -> bool:
        return record.conditions.elapsed is not None

    def _missing(self) -> str:
        return " dated by the campaign (records[].conditions.elapsed)"

    #: Records starting closer than this fraction of the period form one epoch (the two
    #: mountings of one alignment measurement are taken hours apart, not at once).
    EPOCH_FRACTION = 0.1

    def __init__(self, relative: bool):
        super().__init__(relative)
        self.epoch_of: dict[float, str] = {}

    def _level(self, record: CampaignRecord) -> str:
        start = _start(record) or 0.0
        return self.epoch_of.get(start, repr(start))

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        period = _period(requirement)
        starts = sorted({s for r in context.campaign.records if (s := _start(r)) is not None})
        self.epoch_of = epochs(starts, self.EPOCH_FRACTION * period)
        plan = super().plan(requirement, context)
        per_unit: dict[str, list[CampaignRecord]] = {}
        for record, _ in plan:
            per_unit.setdefault(record.unit, []).append(record)
        span = max(covered_span(records) for records in per_unit.values())
        if span < period:
            raise NotVerifiable(
                f"the dated alignment measurements span {_span_text(span)}, less than the "
                f"{_span_text(period)} period of the stability (5.4.5.3d)"
            )
        return plan

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        levels, files = self.by_level(outcomes)
        judgement = Judgement({}, kernel=self.kernel, records=files)
        peak = context.spec.effective(requirement).performance_type == "peak-to-peak"
        if self.relative:
            for (unit, _a, _b), found in sorted(self.relative_by_level(levels).items()):
                if len(found) < 2:
                    continue
                mean = float(np.mean([e for e, _ in found.values()]))
                for error, sigma in found.values():
                    add_value(judgement, unit, error - mean, sigma)
            judgement.note = "departures of each axis pair's angle error from its mean over epochs"
        else:
            for (unit, _axis), axis_levels in sorted(levels.items()):
                if len(axis_levels) < 2:
                    continue
                self._absolute(judgement, unit, list(axis_levels.values()), peak)
            judgement.performance_type = "max"
            judgement.note = (
                "largest angle between the axis estimated at two epochs"
                if peak
                else "largest departure of the axis estimated at each epoch from the mean axis"
            )
        if not judgement.per_unit:
            raise NotVerifiable(
                "no unit axis has alignment estimates at two dated epochs (5.4.5.3d)"
            )
        return judgement

    @staticmethod
    def _absolute(judgement: Judgement, unit: str, found: list[AxisEstimate], peak: bool) -> None:
        sigma = max(e.half_cone_uncertainty for e in found) * math.sqrt(2.0)
        if peak:
            for i, first in enumerate(found):
                for second in found[i + 1 :]:
                    add_value(judgement, unit, angle_between(first.axis, second.axis), sigma)
            return
        mean = np.mean([e.vector for e in found], axis=0)
        for estimate in found:
            add_value(judgement, unit, float(np.linalg.norm(estimate.vector - mean)), sigma)


class AlignmentThermalSensitivity(_AlignmentOverLevels):
    """Alignment change across the required temperature range, from levels (5.4.5.2.5)."""

    clause = "5.4.5.2.5a"
    kernel = "misalignment.axis_projection per temperature level, weighted regression"

    def _level(self, record: CampaignRecord) -> str:
        return record.conditions.temperature.text

    def _select(self, record: CampaignRecord) -> bool:
        return record.conditions.thermal == "constant"

    def _missing(self) -> str:
        return " at constant temperature"

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        temperature_range(requirement)
        plan = super().plan(requirement, context)
        levels = {(r.unit, r.axis, r.conditions.temperature.si) for r, _ in plan}
        per_axis: dict[tuple[str, str], int] = {}
        for unit, axis, _ in levels:
            per_axis[(unit, axis)] = per_axis.get((unit, axis), 0) + 1
        if max(per_axis.values()) < 2:
            raise NotVerifiable(
                "the alignment is measured at one temperature only: the thermal sensitivity "
                "needs the two orientations at two temperature levels at least (5.4.5.3e)"
            )
        return plan

    def _temperatures(self, outcomes: Outcomes) -> dict[tuple[str, str, str], float]:
        """Mean gyro temperature of each level's runs (the set temperature if unmeasured)."""
        found: dict[tuple[str, str, str], list[float]] = {}
        for record, values in usable(outcomes, RateRuns):
            measured = [r.temperature for r in values.runs if r.temperature is not None]
            value = float(np.mean(measured)) if measured else record.conditions.temperature.si
            found.setdefault(self._key(record), []).append(value)
        return {key: float(np.mean(v)) for key, v in found.items()}

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        band = temperature_range(requirement)
        levels, files = self.by_level(outcomes)
        temperatures = self._temperatures(outcomes)
        judgement = Judgement({}, kernel=self.kernel, records=files)
        coverage = RangeCoverage(band)
        if self.relative:
            for (unit, a, b), found in sorted(self.relative_by_level(levels).items()):
                if len(found) < 2:
                    continue
                names = list(found)
                temps = [
                    float(np.mean([temperatures[(unit, a, lv)], temperatures[(unit, b, lv)]]))
                    for lv in names
                ]
                inside = coverage.inside(f"{unit} {a}-{b}", temps, "are measured")
                change, sigma = scalar_change(
                    [found[names[i]][0] for i in inside], [found[names[i]][1] for i in inside]
                )
                add_value(judgement, unit, change, sigma)
        else:
            for (unit, axis), axis_levels in sorted(levels.items()):
                if len(axis_levels) < 2:
                    continue
                names = list(axis_levels)
                temps = [temperatures[(unit, axis, lv)] for lv in names]
                inside = coverage.inside(f"{unit} {axis}", temps, "is measured")
                chosen = [axis_levels[names[i]] for i in inside]
                sigma = max(e.half_cone_uncertainty for e in chosen) * math.sqrt(2.0)
                widest = max(
                    angle_between(first.axis, second.axis)
                    for i, first in enumerate(chosen)
                    for second in chosen[i + 1 :]
                )
                add_value(judgement, unit, widest, sigma)
        if not judgement.per_unit:
            raise NotVerifiable(
                "no unit axis has alignment estimates at two temperature levels (5.4.5.3e)"
            )
        judgement.parameters = {"temperature_range_K": band[1] - band[0]}
        judgement.note = (
            "largest change of each axis pair's angle error between two temperature levels "
            "inside the range"
            if self.relative
            else "largest angle between the axis estimated at two temperature levels inside "
            "the range"
        )
        coverage.apply(judgement)
        if not self.relative:
            judgement.performance_type = "max"
        return judgement


# --- maximum bias over life (5.4.2.2.4a) -------------------------------------------------

_LIFE_ROLES = ("static", "environment", "thermal-plateau")


class BiasMaxOverLife(Procedure):
    """Largest bias over the stabilised ground records, plus declared EOL allowances."""

    clause = "5.4.2.2.4a"
    kernel = "bias.bias_per_window over every stabilised static record, maximum magnitude"

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        records = [
            r
            for role in _LIFE_ROLES
            for r in context.records(role)
            if r.segments
            and all(s.kind == "static" for s in r.segments)
            and r.conditions.start == "measurement"
        ]
        if not records:
            raise NotVerifiable(
                "no stabilised static record (static, environment or thermal-plateau role, "
                "started in measurement mode) to take the bias from (5.4.2.3.2f)"
            )
        return bias_tasks(records, context, self._window(context))

    @staticmethod
    def _window(context: Context) -> float:
        """T of the spec's bias value requirement (5.4.2.2.2c), the bias the life bounds;
        100 s when the spec has none."""
        for other in context.spec.requirements:
            if other.metric in ("bias.compensated", "bias.uncompensated"):
                return BiasOverT(None)._window(other)
        return 100.0  # the default T of the bias procedures

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        judgement = Judgement({}, kernel=self.kernel, performance_type="max")
        temperatures = []
        for record, values in usable(outcomes, BiasWindows):
            for estimate, sigma in zip(values.estimates, values.uncertainties, strict=True):
                add_value(judgement, record.unit, float(estimate), float(sigma))
            judgement.records.setdefault(record.unit, []).append(record.file)
            if values.mean_temperature is not None:
                temperatures.append(values.mean_temperature)
            judgement.parameters = {"T_s": values.window}
        if not judgement.per_unit:
            raise NotVerifiable("every static record is shorter than the observation time T")
        life = {u.serial: u.life for u in context.campaign.units}
        declared = allowances_for(requirement.metric, context.campaign.eol_allowances)
        if not declared and any(life.get(unit) != "EOL" for unit in judgement.per_unit):
            largest = max(abs(v) for values in judgement.per_unit.values() for v in values)
            raise NotVerifiable(
                f"the ground records give a largest bias of {show_value(requirement, largest)}, "
                "but the campaign declares no ageing or radiation allowance for the bias and "
                "the units are BOL: the value over life needs them (campaign eol_allowances "
                "with metric 'bias' and the analysis behind each, 5.1.2c)"
            )
        judgement.note = "largest |bias| of every stabilised static window"
        if temperatures:
            low, high = min(temperatures) - 273.15, max(temperatures) - 273.15
            judgement.note += f", gyro temperatures {low:.1f} to {high:.1f} degC"
        return judgement


PROCEDURES: ProcedureTable = {
    "bias.stability": BiasStability,
    "scale-factor.stability": ScaleFactorStability,
    "misalignment.stability.absolute": lambda: AlignmentStability(relative=False),
    "misalignment.stability.relative": lambda: AlignmentStability(relative=True),
    "misalignment.thermal-sensitivity.absolute": lambda: AlignmentThermalSensitivity(False),
    "misalignment.thermal-sensitivity.relative": lambda: AlignmentThermalSensitivity(True),
    "bias.max-over-life": BiasMaxOverLife,
}
