"""Where the output stops following the input, and how far it strays under a failure.

- Deadband (3.2.13, 5.4.4.2.2a, 5.4.4.3i): a staircase of small table rates through zero
  with the sensing axis along the table axis (a horizontal east axis sees no Earth rate).
  Each step's mean output, against its applied rate, gives the response ratio between
  neighbouring steps (output change over input change); an interval belongs to the
  deadband when that ratio is below the requirement's `max_error`, read as the fraction of
  the applied variation of 3.2.13. The value is the largest rate magnitude shown inside
  the deadband; its uncertainty is the step to the next rate outside, so a coarse staircase
  decides nothing (5.4.4.3i asks for resolution). With no interval inside, the value is 0
  within the two steps next to zero; a deadband that reaches the last step is open
  (excursion too small).
- Degraded performance envelope (5.4.12.1b): the envelope the spec text states ("the ARW
  stays below 0.01 deg/sqrt(h) and the bias below 0.1 deg/h") is read for its bounds by
  dimension; inside each degrading failure injected in a static failure record (the
  campaign's events: '200 s: degraded failure for 60 s on X') the bias and the ARW are
  measured on the axes it hits, or, when the text bounds the remaining (other, healthy)
  axes or channels, on the axes it spares. The values are the ratios to the bounds, 1 the
  limit.

"""

from __future__ import annotations

import math
import re

import numpy as np

from ecssgyro.analysis.scale_factor import RunMean, deadband
from ecssgyro.core.errors import EcssGyroError
from ecssgyro.core.quantities import Quantity
from ecssgyro.core.tolerance import normal_quantile
from ecssgyro.core.units import si_value
from ecssgyro.data.campaign import CampaignRecord
from ecssgyro.spec.model import Requirement, WithMaxError, WithText
from ecssgyro.verify.analyses.base import window_parameters
from ecssgyro.verify.analyses.envelope import DegradedWindows, EnvelopeQuantity
from ecssgyro.verify.analyses.scale_factor import RateRuns
from ecssgyro.verify.judging import Judgement, add_value, injected_failures
from ecssgyro.verify.procedures.base import (
    Context,
    NotVerifiable,
    Outcomes,
    Plan,
    Procedure,
    ProcedureTable,
    along_table_axis,
    confidence_level,
    limit_si,
    run_tasks,
    show_value,
    usable,
)
from ecssgyro.verify.tasks import RecordTask


def merged_runs(runs: list[RunMean]) -> list[RunMean]:
    """Runs at the same applied rate (several records) as one, weighted by their noise."""
    groups: dict[float, list[RunMean]] = {}
    for run in runs:
        groups.setdefault(round(run.applied_rate, 15), []).append(run)
    merged = []
    for group in groups.values():
        weights = np.array([1.0 / max(r.uncertainty, 1e-30) ** 2 for r in group])
        mean = float(np.sum(weights * [r.measured_rate for r in group]) / np.sum(weights))
        merged.append(
            RunMean(
                applied_rate=group[0].applied_rate,
                measured_rate=mean,
                uncertainty=float(1.0 / math.sqrt(np.sum(weights))),
                duration=sum(r.duration for r in group),
                revolutions=sum(r.revolutions for r in group),
                samples=sum(r.samples for r in group),
                temperature=group[0].temperature,
            )
        )
    return merged


DeadbandReading = tuple[float, float, bool, bool]


def read_deadband(runs: list[RunMean], threshold: float, z: float = 2.0) -> DeadbandReading:
    """(inner limit, uncertainty, open, near threshold) of the deadband of a staircase.

    The inner limit is the largest |rate| shown inside; the uncertainty the step to the
    next rate outside; `open` when the deadband reaches the first or last rate tested;
    `near` when a response ratio lies within z sigma of the threshold (z at the confidence
    level: a step whose side of the threshold that level does not settle).
    """
    found = deadband(runs, threshold=threshold)
    rates = found.rates
    order = np.argsort([r.applied_rate for r in runs])
    sigmas = np.array([runs[i].uncertainty for i in order])
    ratio_sigma = np.hypot(sigmas[1:], sigmas[:-1]) / np.diff(rates)
    near = bool(np.any(np.abs(found.response_ratios - threshold) < z * ratio_sigma))
    below = np.flatnonzero(found.response_ratios < threshold)
    if len(below) == 0:
        negative, positive = rates[rates < 0], rates[rates > 0]
        closest = [float(-negative.max())] if negative.size else []
        closest += [float(positive.min())] if positive.size else []
        return 0.0, max(closest), False, near
    first, last = int(below[0]), int(below[-1]) + 1
    inner = max(abs(found.low), abs(found.high))
    steps = []
    if first > 0:
        steps.append(abs(rates[first] - rates[first - 1]))
    if last < len(rates) - 1:
        steps.append(abs(rates[last + 1] - rates[last]))
    is_open = first == 0 or last == len(rates) - 1
    return inner, max(steps, default=0.0), is_open, near


class Deadband(Procedure):
    """Deadband limits from a staircase of small rates through zero (5.4.4.2.2a, 5.4.4.3i)."""

    clause = "5.4.4.3i"
    kernel = "scale_factor.deadband on the step means, response ratio against max_error"

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        records = [
            r
            for r in context.records("motion-table", where=along_table_axis)
            if any(s.kind == "rate" for s in r.segments)
        ]
        if not records:
            raise NotVerifiable(
                "no motion-table staircase of constant rates (rate segments) with the sensing "
                "axis along the table axis for the deadband (5.4.4.3i)"
            )
        return run_tasks(records, context, "low_rate_runs")

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        max_error = requirement.max_error if isinstance(requirement, WithMaxError) else None
        threshold = max_error.si if isinstance(max_error, Quantity) else 0.5
        runs: dict[tuple[str, str], list[RunMean]] = {}
        files: dict[str, list[str]] = {}
        for record, values in usable(outcomes, RateRuns):
            runs.setdefault((record.unit, record.axis), []).extend(values.runs)
            files.setdefault(record.unit, []).append(record.file)
        judgement = Judgement({}, kernel=self.kernel, records=files, performance_type="max")
        limit = limit_si(requirement)
        opened, problems = [], []
        z = normal_quantile(confidence_level(requirement, context))
        for (unit, axis), found in sorted(runs.items()):
            try:
                inner, step, is_open, near = read_deadband(merged_runs(found), threshold, z)
            except EcssGyroError as error:
                # an axis turned only one way, or above the Earth rate, shows no deadband
                problems.append(f"{unit} axis {axis}: {error}")
                continue
            if is_open and inner <= limit:
                opened.append(f"{unit} {axis}")
            # the staircase places the deadband's edge within one step: its bound is the
            # next rate outside, whatever the level
            add_value(judgement, unit, inner, step, inner + step)
            judgement.inconclusive = judgement.inconclusive or near
        if not judgement.per_unit:
            raise NotVerifiable("; ".join(problems))
        if opened:
            raise NotVerifiable(
                f"the deadband of {', '.join(opened)} reaches the largest rate tested: a "
                f"staircase reaching past {show_value(requirement, limit)} is needed (5.4.4.3i)"
            )
        judgement.parameters = {"threshold": threshold}
        judgement.note = (
            f"largest |rate| whose response ratio stays under {threshold:.3g}; uncertainty: "
            "the step to the next rate"
        )
        return judgement


_NUMBER_AND_UNIT = re.compile(r"([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s+([^\s,;]+)")

_BOUNDED: dict[str, EnvelopeQuantity] = {"angular random walk": "arw", "angular rate": "bias"}


def envelope_bounds(text: str) -> dict[EnvelopeQuantity, float]:
    """The bounds a free-text envelope states, by what they bound: 'arw' and 'bias' (SI).

    A quantity with the dimension of an ARW bounds the ARW; an angular rate bounds the
    bias; the smallest of each kind holds.
    """
    bounds: dict[EnvelopeQuantity, float] = {}
    for number, unit in _NUMBER_AND_UNIT.findall(text):
        unit = unit.rstrip(".")
        for dimension, name in _BOUNDED.items():
            try:
                value = si_value(f"{number} {unit}", dimension)
            except EcssGyroError:
                continue
            bounds[name] = min(bounds.get(name, math.inf), abs(value))
    return bounds


_REMAINING = re.compile(r"\b(remaining|other|healthy)\s+(axis|axes|channels?)\b", re.IGNORECASE)


def about_remaining_axes(text: str) -> bool:
    """Whether the envelope bounds the axes a failure spares ('the remaining channels')."""
    return _REMAINING.search(text) is not None


def _degraded_windows(record: CampaignRecord, remaining: bool) -> list[tuple[float, float, float]]:
    """The degrading failures that hit the record's axis, or that spare it (`remaining`)."""
    return [
        (f.start, f.duration if math.isfinite(f.duration) else 1e12, 0.0)
        for f in injected_failures(record.conditions.events)
        if f.kind == "degraded"
        and (
            (f.axis is not None and f.axis != record.axis)
            if remaining
            else f.axis in (None, record.axis)
        )
    ]


class DegradedEnvelope(Procedure):
    """Bias and ARW under injected degrading failures against the stated envelope."""

    per_axis = False  # a failure on one axis is judged on the axes it hits or spares

    clause = "5.4.12.1b"
    kernel = "mean and overlapping ADEV at 1 s inside each degraded window"

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        text = (requirement.text if isinstance(requirement, WithText) else None) or ""
        bounds = envelope_bounds(text)
        remaining = about_remaining_axes(text)
        if not bounds:
            raise NotVerifiable(
                "the envelope text states no bound this version measures: write the ARW and "
                "bias bounds with their units, e.g. 'the ARW stays below 0.01 deg/sqrt(h) and "
                "the bias below 0.1 deg/h' (5.4.12.1b)"
            )
        plans: Plan = []
        for record in context.records("failure"):
            windows = _degraded_windows(record, remaining)
            if windows and record.segments and all(s.kind == "static" for s in record.segments):
                parameters = (
                    ("earth_rate", context.earth_rate(record)),
                    *window_parameters("", windows),
                )
                plans.append((record, RecordTask("degraded", context.path_of(record), parameters)))
        if not plans and remaining:
            raise NotVerifiable(
                "the envelope bounds the remaining channels, but no static failure record is "
                "of an axis spared by a degrading failure of another: inject it on one axis "
                "('200 s: degraded failure for 60 s on X') (5.4.12.1b)"
            )
        if not plans:
            raise NotVerifiable(
                "no static failure record with a degrading failure dated in the campaign's "
                "events ('200 s: degraded failure for 60 s on X') (5.4.12.1b)"
            )
        return plans

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        text = (requirement.text if isinstance(requirement, WithText) else None) or ""
        bounds = envelope_bounds(text)
        judgement = Judgement(
            {},
            kernel=self.kernel,
            performance_type="max",
            dimensionless_limit=1.0,
            ratio_of="the envelope",
        )
        worst: dict[str, float] = {}
        for record, values in usable(outcomes, DegradedWindows):
            judgement.records.setdefault(record.unit, []).append(record.file)
            for window in values.windows:
                for name, bound in bounds.items():
                    value, sigma = window.measured(name)
                    ratio = abs(value) / bound
                    add_value(judgement, record.unit, ratio, sigma / bound)
                    worst[name] = max(worst.get(name, 0.0), ratio)
        judgement.parameters = {f"{name}_bound_si": bound for name, bound in bounds.items()}
        judgement.note = (
            ("axes the failure spares" if about_remaining_axes(text) else "axes the failure hits")
            + ", measured over the bound inside each degraded window: "
            + ", ".join(
                f"{name} up to {ratio:.3g} x its bound" for name, ratio in sorted(worst.items())
            )
        )
        return judgement


PROCEDURES: ProcedureTable = {
    "scale-factor.deadband": Deadband,
    "failure-detection.degraded-envelope": DegradedEnvelope,
}
