"""Procedures: how each metric is verified from a campaign, as clause 5.4 prescribes.

A procedure plans the record analyses a requirement needs (by role and conditions) and then
judges their outcomes into values per unit. When the campaign cannot support it, `plan`
says why in words a test engineer can act on ("no motion-table record with compensated
output"), and the requirement is "not verified" with that reason, never passed in silence.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ecssgyro.analysis.common import noise_check
from ecssgyro.analysis.earth import earth_rate_on_axis
from ecssgyro.analysis.noise_fit import loglog_interpolate
from ecssgyro.analysis.scale_factor import fit_scale_factor, nonlinearity_over
from ecssgyro.data.campaign import Campaign, CampaignRecord
from ecssgyro.errors import EcssGyroError
from ecssgyro.spec.model import Requirement, Spec
from ecssgyro.spec.quantities import Quantity, Range
from ecssgyro.units import from_si
from ecssgyro.verify.analyses import Outcome, RecordTask
from ecssgyro.verify.judging import Judgement, add_value


class NotVerifiable(Exception):
    """The campaign cannot support this requirement; the message says what is missing."""


@dataclass
class Context:
    """What procedures read: the spec, the campaign and where its records are."""

    spec: Spec
    campaign: Campaign
    campaign_path: Path

    @property
    def latitude(self) -> float:
        return self.campaign.site.latitude.si

    def records(
        self,
        role: str,
        *,
        compensated: bool | None = None,
        prefer_raw: bool = True,
        where: Callable[[CampaignRecord], bool] | None = None,
    ) -> list[CampaignRecord]:
        chosen = [
            r
            for r in self.campaign.records
            if r.role == role
            and (compensated is None or r.compensated == compensated)
            and (where is None or where(r))
        ]
        if prefer_raw and any(r.processing == "raw" for r in chosen):
            chosen = [r for r in chosen if r.processing == "raw"]
        return chosen

    def path_of(self, record: CampaignRecord) -> str:
        return str(self.campaign.record_path(record, self.campaign_path))

    def earth_rate(self, record: CampaignRecord) -> float:
        return earth_rate_on_axis(record.orientation.input_axis, self.latitude).estimate


Plan = list[tuple[CampaignRecord, RecordTask]]
Outcomes = Sequence[tuple[CampaignRecord, Outcome]]


class Procedure:
    """Base: plan the analyses, then judge them. Subclasses name their clause."""

    clause = ""
    kernel = ""
    methods: tuple[str, ...] = ("test",)
    """The verification methods it carries out; a requirement verified by none of them is
    decided by the campaign's documents."""

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        raise NotImplementedError

    def judge(
        self,
        requirement: Requirement,
        context: Context,
        outcomes: Sequence[tuple[CampaignRecord, Outcome]],
    ) -> Judgement:
        raise NotImplementedError


def _usable(
    outcomes: Sequence[tuple[CampaignRecord, Outcome]],
) -> list[tuple[CampaignRecord, dict[str, Any]]]:
    good = [(r, o.values) for r, o in outcomes if o.values is not None]
    if not good:
        problems = "; ".join(sorted({o.problem or "" for _, o in outcomes}))
        raise NotVerifiable(f"no record could be analysed: {problems}")
    return good


def bias_tasks(records: list[CampaignRecord], context: Context, window: float) -> Plan:
    """One bias-per-window task for each static record, the Earth rate on its axis removed."""
    return [
        (
            r,
            RecordTask(
                "bias",
                context.path_of(r),
                (("earth_rate", context.earth_rate(r)), ("window", window)),
            ),
        )
        for r in records
    ]


def run_tasks(records: list[CampaignRecord], context: Context, analysis: str = "runs") -> Plan:
    """One motion-table runs task per record, with the Earth rate along the table axis."""
    return [
        (
            r,
            RecordTask(
                analysis, context.path_of(r), (("earth_rate", _table_earth_rate(r, context)),)
            ),
        )
        for r in records
    ]


def _collect(judgement: Judgement, record: CampaignRecord, value: float) -> None:
    judgement.per_unit.setdefault(record.unit, []).append(value)
    judgement.records.setdefault(record.unit, []).append(record.file)


# --- noise (5.4.3) ------------------------------------------------------------------------------

_TERM_OF_METRIC = {
    "noise.quantisation": "Q",
    "noise.arw": "N",
    "noise.bias-instability": "B",
    "noise.rrw": "K",
    "noise.rate-ramp": "R",
    "noise.awn": "Q",
}


class NoiseCoefficient(Procedure):
    """A coefficient of the IEEE 952 model fitted to the Allan variance of static records."""

    clause = "5.4.3.3b"
    kernel = "allan.overlapping + noise_fit (weighted NNLS)"

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        records = context.records("static")
        if not records:
            raise NotVerifiable(
                "no static record in the campaign for the Allan variance (5.4.3.3a)"
            )
        return [(r, RecordTask("noise", context.path_of(r))) for r in records]

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        term = _TERM_OF_METRIC[requirement.metric]
        judgement = Judgement({}, kernel=self.kernel, performance_type="max")
        limit = _limit(requirement)
        hidden: list[str] = []
        hidden_over: list[float] = []
        observed_over = False
        for record, values in _usable(outcomes):
            coefficient = values["coefficients"][term]
            scale = 1.0
            if requirement.metric == "noise.awn":
                fs = requirement.sampling_frequency.si  # type: ignore[attr-defined]
                scale = math.sqrt(fs * values["sample_interval"])
            value = coefficient["value"] * scale
            half_width = (coefficient["high"] - coefficient["low"]) * scale / 2
            add_value(judgement, record.unit, value, half_width)
            judgement.records.setdefault(record.unit, []).append(record.file)
            if coefficient["observable"]:
                observed_over = observed_over or value > limit
                if coefficient["high"] * scale > limit >= value:
                    judgement.inconclusive = True
            else:
                hidden.append(record.file)
                if value > limit:
                    hidden_over.append(value)
            judgement.parameters = {"tau_range_s": values["tau_range"], "level": values["level"]}
        if hidden_over and not observed_over:
            raise NotVerifiable(
                f"{term} is not observable in the static records (too short, or no region of "
                f"its slope): its upper bound {_show(requirement, max(hidden_over))} exceeds the "
                f"limit {requirement.limit}; a longer static record is needed (5.4.3.3c)"
            )
        if hidden:
            judgement.note = (
                f"{term} is not observable in {len(hidden)} record(s): the value is an upper bound"
            )
        return judgement


class AdevTemplate(Procedure):
    """The measured Allan deviation against the template, point by point (5.4.3.2a.2)."""

    clause = "5.4.3.3b"
    kernel = "allan.overlapping, Greenhall-Riley chi-square band"

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        return NoiseCoefficient().plan(requirement, context)

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        points = requirement.points  # type: ignore[attr-defined]
        tau_points = np.array([p.tau.si for p in points])
        adev_points = np.array([p.adev.si for p in points])
        judgement = Judgement(
            {}, kernel=self.kernel, performance_type="max", dimensionless_limit=1.0
        )
        plot: dict[str, Any] = {
            "kind": "adev",
            "template_tau": tau_points.tolist(),
            "template_adev": adev_points.tolist(),
            "curves": [],
        }
        longest = 0.0
        for record, values in _usable(outcomes):
            tau = np.array(values["tau"])
            limit = loglog_interpolate(tau_points, adev_points, tau)
            inside = np.isfinite(limit)
            if not np.any(inside):
                continue
            ratio = np.array(values["adev"])[inside] / limit[inside]
            high_ratio = np.array(values["high"])[inside] / limit[inside]
            add_value(
                judgement, record.unit, float(np.max(ratio)), float(np.max(high_ratio - ratio))
            )
            judgement.records.setdefault(record.unit, []).append(record.file)
            if np.max(high_ratio) > 1.0 >= np.max(ratio):
                judgement.inconclusive = True
            longest = max(longest, float(tau[-1]))
            plot["curves"].append(
                {
                    "unit": record.unit,
                    "file": record.file,
                    "tau": values["tau"],
                    "adev": values["adev"],
                    "low": values["low"],
                    "high": values["high"],
                    "model": values["model"],
                }
            )
        if not judgement.per_unit:
            raise NotVerifiable("no measured tau of the static records lies inside the template")
        if longest < tau_points[-1] * (1 - 1e-6):
            judgement.note = (
                f"the records reach tau = {longest:.4g} s of the template's "
                f"{tau_points[-1]:.4g} s: longer static records are needed for the rest (5.4.3.3c)"
            )
            judgement.inconclusive = True
        judgement.plot = plot
        judgement.parameters = {"ratio": "largest measured / template ADEV"}
        return judgement


# --- bias (5.4.2) -------------------------------------------------------------------------------


class BiasOverT(Procedure):
    """Bias per window of T on static records, Earth rate removed (5.4.2.2.2, 5.4.2.3.1)."""

    clause = "5.4.2.3.1"
    kernel = "bias.bias_per_window"

    def __init__(self, compensated: bool | None):
        self.compensated = compensated

    def _window(self, requirement: Requirement) -> float:
        observation = getattr(requirement, "observation_time", None)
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
        for record, values in _usable(outcomes):
            if not values["estimates"]:
                continue
            for estimate, sigma in zip(values["estimates"], values["uncertainties"], strict=True):
                add_value(judgement, record.unit, float(estimate), float(sigma))
            judgement.records.setdefault(record.unit, []).append(record.file)
            judgement.parameters = {"T_s": values["window"]}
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


_ENVIRONMENT_WORDS = {
    "mechanical": ("vibration", "shock", "mechanical", "sine", "random"),
    "thermal-vacuum": ("thermal vacuum", "thermal-vacuum", "tvac", "tv "),
    "irradiation": ("irradiation", "radiation", "dose"),
}


class BiasRepeatabilityEnvironment(Procedure):
    """Bias change between before and after an environment (5.4.2.3.2e)."""

    clause = "5.4.2.3.2e"
    kernel = "bias.estimate before and after"

    def __init__(self, environment: str):
        self.environment = environment

    def _matches(self, record: CampaignRecord) -> bool:
        label = (record.conditions.environment or "").lower()
        return any(word in label for word in _ENVIRONMENT_WORDS[self.environment])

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
        for record, values in _usable(outcomes):
            key = (record.unit, record.axis, record.conditions.phase or "")
            means.setdefault(key, []).extend(values["estimates"])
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


# --- scale factor (5.4.4) -----------------------------------------------------------------------


class ScaleFactor(Procedure):
    """Least-squares scale factor over runs at positive and negative rates (5.4.4.3)."""

    clause = "5.4.4.3"
    kernel = "scale_factor.fit_scale_factor over whole revolutions"

    def __init__(self, compensated: bool | None, non_linearity: bool = False):
        self.compensated = compensated
        self.non_linearity = non_linearity

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        nominal = getattr(requirement, "nominal", None)
        if isinstance(nominal, Quantity) and nominal.dimension == "scale factor":
            raise NotVerifiable(
                f"the nominal scale factor {nominal} is per LSB, but the records hold "
                "physical rates: give records of the raw counts"
            )
        records = context.records(
            "motion-table", compensated=self.compensated, where=_along_table_axis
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
        nominal = getattr(requirement, "nominal", None)
        sf0 = nominal.si if isinstance(nominal, Quantity) else 1.0
        by_axis: dict[tuple[str, str], list[Any]] = {}
        files: dict[str, list[str]] = {}
        for record, values in _usable(outcomes):
            by_axis.setdefault((record.unit, record.axis), []).extend(values["runs"])
            files.setdefault(record.unit, []).append(record.file)
        judgement = Judgement({}, kernel=self.kernel, records=files)
        plot: dict[str, Any] = {"kind": "non-linearity", "series": []}
        for (unit, axis), runs in by_axis.items():
            try:
                fit = fit_scale_factor(runs, reference_scale_factor=sf0)
            except EcssGyroError as error:
                raise NotVerifiable(f"{unit} axis {axis}: {error}") from None
            if self.non_linearity:
                band = getattr(requirement, "input_range", None)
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
            plot["series"].append(
                {
                    "unit": unit,
                    "axis": axis,
                    "rates": fit.applied_rates.tolist(),
                    "non_linearity": fit.nonlinearity.tolist(),
                }
            )
        judgement.plot = plot
        judgement.parameters = {"sf0": sf0}
        return judgement


def _along_table_axis(record: CampaignRecord) -> bool:
    """The sensing axis parallel to the table axis, as 5.4.4.3 note 2 advises."""
    cosine = float(np.dot(record.orientation.table_axis, record.orientation.input_axis))
    return cosine > math.cos(math.radians(1.0))


def _table_earth_rate(record: CampaignRecord, context: Context) -> float:
    return earth_rate_on_axis(record.orientation.table_axis, context.latitude).estimate * float(
        np.dot(record.orientation.table_axis, record.orientation.input_axis)
    )


# --- bandwidth, health, quantisation --------------------------------------------------------------


def named_output_records(
    requirement: Requirement,
    context: Context,
    role: str,
    where: Callable[[CampaignRecord], bool] | None = None,
) -> list[CampaignRecord]:
    """The records of a role that hold the output the requirement names (its kind and its
    raw or filtered processing, 4.9.1); without a named output, the raw records."""
    outputs = context.spec.outputs if isinstance(context.spec.outputs, list) else []
    named = {o.name: o for o in outputs}.get(getattr(requirement, "output", None) or "")
    if named is None:
        records = context.records(role, where=where)
        if not records:
            raise NotVerifiable(f"no {role} record in the campaign")
        return records
    kind = named.kind.replace("-", "_")
    records = context.records(
        role,
        prefer_raw=False,
        where=lambda r: (
            r.output == kind
            and (named.processing not in ("raw", "filtered") or r.processing == named.processing)
            and (where is None or where(r))
        ),
    )
    if not records:
        raise NotVerifiable(
            f"no {role} record of the {named.kind} {named.processing} output "
            f"'{named.name}' the requirement names"
        )
    return records


class Bandwidth(Procedure):
    """The -3 dB frequency from sine tests, output against applied motion (5.4.9.2)."""

    clause = "5.4.9.2a"
    kernel = "frequency.sine_response + output_bandwidth"

    def _sine_records(self, requirement: Requirement, context: Context) -> list[CampaignRecord]:
        # only an axis along the table sees the sine motion (5.4.9.2a)
        return named_output_records(requirement, context, "sine", _along_table_axis)

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        plans: Plan = []
        for record in self._sine_records(requirement, context):
            sines = [s for s in record.segments if s.kind == "sine" and s.frequency]
            if not sines:
                continue
            # a filtered output is read at one instant per sample, a raw one integrates
            # over the sample like the applied_rate column (record contract)
            parameters: list[tuple[str, float]] = [
                ("segments", float(len(sines))),
                ("instantaneous", 1.0 if record.processing == "filtered" else 0.0),
            ]
            for i, segment in enumerate(sines):
                parameters += [
                    (f"start{i}", segment.start.si),
                    (f"duration{i}", segment.duration.si),
                    (f"frequency{i}", float(str(segment.frequency).split()[0])),
                ]
            plans.append((record, RecordTask("sine", context.path_of(record), tuple(parameters))))
        if not plans:
            raise NotVerifiable("no sine record with sine segments in the campaign (5.4.9.2a)")
        return plans

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        judgement = Judgement({}, kernel=self.kernel, performance_type="max")
        beyond = False
        references: set[str] = set()
        for record, values in _usable(outcomes):
            _collect(judgement, record, values["bandwidth"])
            judgement.uncertainty[record.unit] = values["uncertainty"]
            beyond = beyond or values["beyond_tested_range"]
            references.add(values.get("reference", ""))
        if beyond:
            tested = max(v for values in judgement.per_unit.values() for v in values)
            if tested < _limit(requirement):
                raise NotVerifiable(
                    f"the gain stays above -3 dB up to the highest sine frequency tested, "
                    f"{tested:.3g} Hz: a {requirement.limit} bandwidth needs sine inputs up to "
                    "that frequency (5.4.9.2a)"
                )
            judgement.note = "the gain stays above -3 dB up to the highest frequency tested"
        if "applied rate at the sample instants" in references:
            # 5.4.9.2a: a filtered output is read at one instant per sample
            judgement.note = "; ".join(
                n
                for n in (
                    judgement.note,
                    "filtered output against the table rate at the sample instants: the "
                    "applied-rate column's interval means corrected by sinc(pi f dt) and half "
                    "a sample",
                )
                if n
            )
        return judgement


class FalseAlarms(Procedure):
    """False alarms of the failure detection over records without injected failures (4.8.2b)."""

    clause = "4.8.2b"
    kernel = "output_health.health_statistics"

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        records = context.records("static")
        if not records:
            raise NotVerifiable("no static record to count false alarms on")
        return [(r, RecordTask("health", context.path_of(r))) for r in records]

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        judgement = Judgement({}, kernel=self.kernel, performance_type="max")
        for record, values in _usable(outcomes):
            _collect(judgement, record, values["false_alarm_rate"])
            judgement.uncertainty[record.unit] = (
                values["false_alarm_upper_95"] - values["false_alarm_rate"]
            )
        judgement.note = (
            "false-alarm fraction of the monitored samples (upper 95 % bound as uncertainty)"
        )
        return judgement


class DataQuantisation(Procedure):
    """The LSB read from the output of the named output's records (5.4.11.2a)."""

    clause = "5.4.11.2a"
    kernel = "output_health.data_quantisation"

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        records = named_output_records(requirement, context, "static")
        return [(r, RecordTask("quantisation", context.path_of(r))) for r in records]

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        judgement = Judgement({}, kernel=self.kernel, performance_type="max")
        for record, values in _usable(outcomes):
            _collect(judgement, record, values["lsb"])
        return judgement


def _article(word: str) -> str:
    """'a' or 'an' before a word (environment names: 'an irradiation', 'a mechanical')."""
    return "an" if word[:1].lower() in "aeiou" else "a"


def _show(requirement: Requirement, value: float) -> str:
    """An SI value in the unit the spec wrote the requirement's limit in."""
    if isinstance(requirement.limit, Quantity):
        unit = requirement.limit.text.split(maxsplit=1)[-1]
        try:
            return f"{from_si(value, unit):.3g} {unit}"
        except EcssGyroError:
            pass
    return f"{value:.3g} (SI)"


def _limit(requirement: Requirement) -> float:
    limit = requirement.limit
    return limit.si if isinstance(limit, Quantity) else math.inf
