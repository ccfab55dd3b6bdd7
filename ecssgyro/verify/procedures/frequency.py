"""Anti-aliasing template procedure (5.4.10.2): the spec's own template points.

Each point of the template sits at a multiple of Fr and bounds the gain from below or
above or the phase lag; the requirement may add the static gain and the largest overshoot.
A requirement verified by test (5.4.10.3a) is judged on the response its sine records
measure; a filter the campaign declares (`filters`) never stands in for them. The declared
filter serves a requirement verified by analysis: alone when analysis is the only method,
and for the template points beyond the tested frequencies when the requirement lists both
(a sampled output cannot show frequencies above Fs/2). Without it such points are left
unverified and say so.

Every check becomes a ratio that passes at 1 or less: gain over its upper bound, lower
bound over gain (amplitudes), phase lag over its bound, static gain departure over 0.1 dB.

"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import numpy.typing as npt

from ecssgyro.analysis.frequency import AnalogFilter, DigitalFilter, to_db
from ecssgyro.core.errors import EcssGyroError
from ecssgyro.core.quantities import Quantity
from ecssgyro.data.campaign import CampaignRecord, DeclaredFilter
from ecssgyro.spec.model import (
    FilterPoint,
    Requirement,
    WithAntiAliasingExtras,
    WithFilterFrequency,
    WithFilterPoints,
    with_parameters,
)
from ecssgyro.verify.analyses.frequency import SineResponse
from ecssgyro.verify.judging import Judgement, add_value
from ecssgyro.verify.plot_data import AntiAliasingChecks, AntiAliasingPlot
from ecssgyro.verify.procedures.base import (
    Context,
    NotVerifiable,
    Outcomes,
    Plan,
    Procedure,
    ProcedureTable,
    along_table_axis,
    collect_value,
    limit_si,
    named_output_records,
    usable,
)
from ecssgyro.verify.tasks import RecordTask


class Bandwidth(Procedure):
    """The -3 dB frequency from sine tests, output against applied motion (5.4.9.2)."""

    clause = "5.4.9.2a"
    kernel = "frequency.sine_response + output_bandwidth"

    def _sine_records(self, requirement: Requirement, context: Context) -> list[CampaignRecord]:
        # only an axis along the table sees the sine motion (5.4.9.2a)
        return named_output_records(requirement, context, "sine", along_table_axis)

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
        for record, values in usable(outcomes, SineResponse):
            collect_value(judgement, record, values.bandwidth)
            judgement.uncertainty[record.unit] = values.uncertainty
            beyond = beyond or values.beyond_tested_range
            references.add(values.reference)
        if beyond:
            tested = max(v for values in judgement.per_unit.values() for v in values)
            if tested < limit_si(requirement):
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


Complex = npt.NDArray[np.complex128]

Floats = npt.NDArray[np.float64]

Response = Callable[[Floats], Complex]

#: Static gain tolerance when the spec names the static gain (the kernel's default).
STATIC_TOLERANCE_DB = 0.1


def _declared_response(declared: DeclaredFilter) -> Response:
    delay = declared.delay.si if declared.delay is not None else 0.0
    if declared.kind == "butterworth":
        if declared.order is None or declared.cutoff is None:
            raise NotVerifiable(f"{declared.document}: a Butterworth needs order and cutoff")
        return AnalogFilter.butterworth(declared.order, declared.cutoff.si, delay).response
    if not declared.b or not declared.a or declared.sampling_frequency is None:
        raise NotVerifiable(f"{declared.document}: a digital filter needs b, a and its rate")
    return DigitalFilter(
        tuple(declared.b), tuple(declared.a), declared.sampling_frequency.si, delay
    ).response


def _filter_frequency(requirement: Requirement) -> float:
    """Fr in Hz; the engine judges a requirement with it open as TBS before any procedure."""
    fr = with_parameters(requirement, WithFilterFrequency).filter_frequency
    if not isinstance(fr, Quantity):
        raise NotVerifiable("the requirement gives no filter frequency Fr")
    return fr.si


def _listed_points(template: WithFilterPoints) -> list[FilterPoint]:
    if not isinstance(template.points, list):
        raise NotVerifiable("the requirement gives no template points")
    return template.points


def template_ratios(
    requirement: Requirement, response: Response, highest: float, lowest: float = 0.0
) -> tuple[list[tuple[str, float, float]], list[str]]:
    """(check, frequency, ratio) of every template check from `lowest` to `highest` Hz,
    and the checks left out because they lie outside (the static gain is read at the
    lowest frequency)."""
    template = with_parameters(requirement, WithFilterPoints)
    fr = _filter_frequency(requirement)
    checks: list[tuple[str, float, float]] = []
    skipped: list[str] = []

    def at(frequency: float) -> complex:
        return complex(response(np.array([max(frequency, fr * 1e-6)]))[0])

    for point in _listed_points(template):
        frequency = point.at * fr
        if frequency > highest * (1 + 1e-9) or 0.0 < frequency < lowest * (1 - 1e-9):
            skipped.append(f"{point.at:g} Fr ({frequency:g} Hz)")
            continue
        h = at(frequency)
        gain_db = float(to_db(abs(h)))
        if point.min_gain is not None:
            checks.append(
                (f"gain at {point.at:g} Fr", frequency, 10 ** ((point.min_gain - gain_db) / 20))
            )
        if point.max_gain is not None:
            checks.append(
                (f"gain at {point.at:g} Fr", frequency, 10 ** ((gain_db - point.max_gain) / 20))
            )
        if point.max_phase is not None:
            lag = abs(math.atan2(h.imag, h.real))
            checks.append((f"phase at {point.at:g} Fr", frequency, lag / point.max_phase.si))
    extras = with_parameters(requirement, WithAntiAliasingExtras)
    static = extras.static_gain
    if static is not None:
        departure = abs(float(to_db(abs(at(0.0)))) - static)
        checks.append(("static gain", 0.0, departure / STATIC_TOLERANCE_DB))
    overshoot = extras.max_overshoot
    if overshoot is not None:
        grid = np.geomspace(fr * 1e-3, highest, 2000)
        peak = float(np.max(to_db(np.abs(response(grid)))))
        checks.append(("overshoot", float(highest), 10 ** ((peak - overshoot) / 20)))
    return checks, skipped


class AntiAliasingTemplate(Bandwidth):
    """The template checked on the sine-test response (test) or the declared filter
    (analysis), as the requirement's verification methods say."""

    clause = "5.4.10.3a"
    kernel = "frequency response at the template points (sine fits, or the declared filter)"
    methods = ("test", "analysis")

    def __init__(self) -> None:
        self.by_test = True
        self.by_analysis = False

    def _sine_records(self, requirement: Requirement, context: Context) -> list[CampaignRecord]:
        """The filtered output's sine records with the sensing axis along the table axis."""
        records = context.records("sine", prefer_raw=False, where=along_table_axis)
        return [r for r in records if r.processing == "filtered"] or records

    def _declared(self, context: Context) -> list[DeclaredFilter]:
        models = {u.model for u in context.campaign.units}
        return [f for f in context.campaign.filters if f.model is None or f.model in models]

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        methods = context.spec.effective(requirement).verification or ["test"]
        self.by_test = "test" in methods
        self.by_analysis = "analysis" in methods
        declared = self._declared(context)
        if not self.by_test:
            if not declared:
                raise NotVerifiable(
                    "verified by analysis, but the campaign declares no anti-aliasing filter "
                    "(campaign 'filters') to analyse (5.4.10.2)"
                )
            return []
        try:
            return super().plan(requirement, context)
        except NotVerifiable:
            raise NotVerifiable(
                "verified by test, but the campaign has no sine record to measure the response "
                "(5.4.10.3a)"
                + (
                    "; its declared filter serves only a requirement verified by analysis"
                    if declared
                    else ""
                )
            ) from None

    def _analysed(
        self, requirement: Requirement, context: Context, above: float = 0.0
    ) -> list[tuple[str, list[tuple[str, float, float]]]]:
        """(document, checks) of each declared filter, the checks beyond `above` Hz."""
        fr = _filter_frequency(requirement)
        template = with_parameters(requirement, WithFilterPoints)
        highest = max(p.at for p in _listed_points(template)) * fr
        found = []
        for entry in self._declared(context):
            checks, _ = template_ratios(requirement, _declared_response(entry), highest)
            found.append(
                (entry.document, [c for c in checks if c[1] > above * (1 + 1e-9) or not above])
            )
        return found

    def _add_analysed(
        self,
        judgement: Judgement,
        context: Context,
        analysed: list[tuple[str, list[tuple[str, float, float]]]],
    ) -> list[AntiAliasingChecks]:
        """The declared filters' ratios as each unit's values; their checks for the plot."""
        found = []
        for document, checks in analysed:
            entry = next(f for f in self._declared(context) if f.document == document)
            units = [
                u.serial
                for u in context.campaign.units
                if entry.model is None or u.model == entry.model
            ]
            for unit in units:
                for _, _, ratio in checks:
                    add_value(judgement, unit, ratio, 0.0)
            found.append(AntiAliasingChecks(source=document, checks=checks))
        return found

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        judgement = Judgement(
            {}, kernel=self.kernel, performance_type="max", dimensionless_limit=1.0
        )
        plotted: list[AntiAliasingChecks] = []
        if not self.by_test:
            analysed = self._analysed(requirement, context)
            plotted += self._add_analysed(judgement, context, analysed)
            judgement.note = "by analysis of the declared filter: " + ", ".join(
                d for d, _ in analysed
            )
            judgement.plot = AntiAliasingPlot(checks=plotted)
            return judgement
        left_out: set[str] = set()
        tested_highest = 0.0
        for record, values in usable(outcomes, SineResponse):
            points = sorted(values.points)
            if len(points) < 2:
                continue
            f = np.array([p[0] for p in points])
            gain_db = to_db(np.array([p[1] for p in points]))
            phase = np.unwrap(np.array([p[2] for p in points]))

            def measured(
                at: Floats, f: Floats = f, gain_db: Floats = gain_db, phase: Floats = phase
            ) -> Complex:
                x = np.log(np.clip(at, f[0], f[-1]))
                g = 10 ** (np.interp(x, np.log(f), gain_db) / 20)
                return np.asarray(g * np.exp(1j * np.interp(x, np.log(f), phase)), np.complex128)

            try:
                checks, skipped = template_ratios(requirement, measured, float(f[-1]), float(f[0]))
            except EcssGyroError as error:
                raise NotVerifiable(f"{record.file}: {error}") from None
            left_out.update(skipped)
            tested_highest = max(tested_highest, float(f[-1]))
            for _, _, ratio in checks:
                add_value(judgement, record.unit, ratio, 0.0)
            judgement.records.setdefault(record.unit, []).append(record.file)
            plotted.append(AntiAliasingChecks(source=record.file, checks=checks))
        if not judgement.per_unit:
            raise NotVerifiable("no sine record reaches a template point (5.4.10.2)")
        judgement.plot = AntiAliasingPlot(checks=plotted)
        judgement.note = "measured by sine tests, interpolated in log frequency"
        if left_out and self.by_analysis and self._declared(context):
            analysed = self._analysed(requirement, context, above=tested_highest)
            plotted += self._add_analysed(judgement, context, analysed)
            judgement.plot = AntiAliasingPlot(checks=plotted)
            judgement.note += (
                f"; {', '.join(sorted(left_out))}, beyond the sine frequencies tested, by "
                "analysis of the declared filter: " + ", ".join(d for d, _ in analysed)
            )
        elif left_out:
            judgement.inconclusive = True
            judgement.note += (
                f"; not tested: {', '.join(sorted(left_out))}, outside the sine "
                "frequencies tested (a sampled output cannot show frequencies above Fs/2: "
                + (
                    "list analysis among the requirement's verification methods to judge "
                    "them on the declared filter)"
                    if self._declared(context)
                    else "declare the filter in the campaign and verify them by analysis)"
                )
            )
        return judgement


PROCEDURES: ProcedureTable = {
    "output.bandwidth": Bandwidth,
    "anti-aliasing.template": AntiAliasingTemplate,
}
