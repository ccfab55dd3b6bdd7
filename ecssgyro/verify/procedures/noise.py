"""Spectral and integrated noise procedures (5.4.3.2a.1, 5.4.3.2b notes, 5.4.3.3d).

On the static records: the one-sided Welch rate PSD against the spec's template (bins
averaged into log-spaced bands, their chi-square intervals holding jointly at the level: the
largest lower bound decides, the largest upper bound says whether the test is long enough),
the rate RMS over a band from the integrated PSD, and the spread of the angle accumulated
over a period.

"""

from __future__ import annotations

import math
from typing import TypeVar

import numpy as np

from ecssgyro.analysis.noise_fit import loglog_interpolate
from ecssgyro.core.quantities import Quantity, Range
from ecssgyro.core.tolerance import central_level
from ecssgyro.data.campaign import CampaignRecord
from ecssgyro.spec.model import (
    Requirement,
    WithAdevPoints,
    WithBand,
    WithPeriod,
    WithPsdPoints,
    WithSamplingFrequency,
    with_parameters,
)
from ecssgyro.verify.analyses.noise import (
    BandRms,
    IntegratedAngle,
    NoiseFit,
    RatePsd,
    TemplateCheck,
)
from ecssgyro.verify.judging import Judgement, add_value
from ecssgyro.verify.plot_data import AdevCurve, AdevPlot, PsdCurve, PsdPlot
from ecssgyro.verify.procedures.base import (
    Context,
    NotVerifiable,
    Outcomes,
    Plan,
    Procedure,
    ProcedureTable,
    confidence_level,
    limit_si,
    show_value,
    usable,
)
from ecssgyro.verify.tasks import AnalysisName, RecordTask

TERM_OF_METRIC = {
    "noise.quantisation": "Q",
    "noise.arw": "N",
    "noise.bias-instability": "B",
    "noise.rrw": "K",
    "noise.rate-ramp": "R",
    "noise.awn": "Q",
}


PointT = TypeVar("PointT")


def _sampling_frequency(requirement: Requirement) -> float:
    fs = with_parameters(requirement, WithSamplingFrequency).sampling_frequency
    if not isinstance(fs, Quantity):
        raise NotVerifiable("the requirement gives no sampling frequency")
    return fs.si


def _points(points: list[PointT] | str | None) -> list[PointT]:
    """Template points; the engine judges a template left TBS before any procedure runs."""
    if not isinstance(points, list):
        raise NotVerifiable("the requirement gives no template points")
    return points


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
        level = central_level(confidence_level(requirement, context))
        return [(r, RecordTask("noise", context.path_of(r), (("level", level),))) for r in records]

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        term = TERM_OF_METRIC[requirement.metric]
        judgement = Judgement({}, kernel=self.kernel, performance_type="max")
        limit = limit_si(requirement)
        hidden: list[str] = []
        hidden_over: list[float] = []
        observed_over = False
        reach: list[float] = []  # how far Theo1 took the fit, where it decided the term
        for record, values in usable(outcomes, NoiseFit):
            coefficient = values.coefficients[term]
            if coefficient.estimator != "oadev" and values.long_tau_range is not None:
                reach.append(values.long_tau_range[1])
            scale = 1.0
            if requirement.metric == "noise.awn":
                fs = _sampling_frequency(requirement)
                scale = math.sqrt(fs * values.sample_interval)
            value = coefficient.value * scale
            # the interval's upper end is the bound at the confidence level (central 2 gamma - 1)
            sigma = coefficient.sigma
            half_width = (coefficient.high - coefficient.low) / 2
            add_value(
                judgement,
                record.unit,
                value,
                (half_width if sigma is None else sigma) * scale,
                coefficient.high * scale,
            )
            judgement.records.setdefault(record.unit, []).append(record.file)
            if coefficient.observable:
                observed_over = observed_over or value > limit
                if coefficient.high * scale > limit >= value:
                    judgement.inconclusive = True
            else:
                hidden.append(record.file)
                if value > limit:
                    hidden_over.append(value)
            judgement.parameters = {"tau_range_s": values.tau_range, "level": values.level}
        extended = ""
        if reach:
            judgement.kernel = f"{self.kernel}, extended by total_deviation.theo1"
            judgement.parameters["theo1_tau_max_s"] = min(reach)
            extended = (
                f"the overlapping ADEV alone could not show {term}: the fit is extended by "
                f"Theo1 to tau = {min(reach):.4g} s"
            )
        if hidden_over and not observed_over:
            raise NotVerifiable(
                f"{term} is not observable in the static records (too short, or no region of "
                f"its slope{', even with Theo1 to ' + f'{min(reach):.4g} s' if reach else ''}): "
                f"its upper bound {show_value(requirement, max(hidden_over))} exceeds the "
                f"limit {requirement.limit}; a longer static record is needed (5.4.3.3c)"
            )
        notes = [extended] if extended else []
        if hidden:
            notes.append(
                f"{term} is not observable in {len(hidden)} record(s): the value is an upper bound"
            )
        if notes:
            judgement.note = "; ".join(notes)
        return judgement


class AdevTemplate(Procedure):
    """The measured Allan deviation against the template, point by point (5.4.3.2a.2)."""

    clause = "5.4.3.3b"
    kernel = "allan.overlapping, Greenhall-Riley chi-square band"

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        return NoiseCoefficient().plan(requirement, context)

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        points = _points(with_parameters(requirement, WithAdevPoints).points)
        tau_points = np.array([p.tau.si for p in points])
        adev_points = np.array([p.adev.si for p in points])
        judgement = Judgement(
            {}, kernel=self.kernel, performance_type="max", dimensionless_limit=1.0
        )
        curves: list[AdevCurve] = []
        longest = 0.0
        for record, values in usable(outcomes, NoiseFit):
            tau = np.array(values.tau)
            limit = loglog_interpolate(tau_points, adev_points, tau)
            inside = np.isfinite(limit)
            if not np.any(inside):
                continue
            ratio = np.array(values.adev)[inside] / limit[inside]
            high_ratio = np.array(values.high)[inside] / limit[inside]
            add_value(
                judgement,
                record.unit,
                float(np.max(ratio)),
                float(np.max(high_ratio - ratio)),
                float(np.max(high_ratio)),
            )
            judgement.records.setdefault(record.unit, []).append(record.file)
            if np.max(high_ratio) > 1.0 >= np.max(ratio):
                judgement.inconclusive = True
            longest = max(longest, float(tau[-1]))
            curves.append(
                AdevCurve(
                    unit=record.unit,
                    file=record.file,
                    tau=values.tau,
                    adev=values.adev,
                    low=values.low,
                    high=values.high,
                    model=values.model,
                )
            )
        if not judgement.per_unit:
            raise NotVerifiable("no measured tau of the static records lies inside the template")
        if longest < tau_points[-1] * (1 - 1e-6):
            judgement.note = (
                f"the records reach tau = {longest:.4g} s of the template's "
                f"{tau_points[-1]:.4g} s: longer static records are needed for the rest (5.4.3.3c)"
            )
            judgement.inconclusive = True
        judgement.plot = AdevPlot(
            template_tau=tau_points.tolist(), template_adev=adev_points.tolist(), curves=curves
        )
        judgement.parameters = {"ratio": "largest measured / template ADEV"}
        return judgement


def _static_tasks(
    context: Context, analysis: AnalysisName, parameters: tuple[tuple[str, float], ...]
) -> Plan:
    records = context.records("static")
    if not records:
        raise NotVerifiable(f"no static record in the campaign for the {analysis} (5.4.3.3)")
    return [(r, RecordTask(analysis, context.path_of(r), parameters)) for r in records]


def _per_record(kernel: str, found: list[tuple[CampaignRecord, float, float]]) -> Judgement:
    """One value per record with its uncertainty, gathered per unit."""
    judgement = Judgement({}, kernel=kernel)
    for record, value, uncertainty in found:
        add_value(judgement, record.unit, value, uncertainty)
        judgement.records.setdefault(record.unit, []).append(record.file)
    return judgement


def _template_check(values: RatePsd) -> TemplateCheck:
    if values.template is None:
        raise NotVerifiable("the requirement's template has no points")
    return values.template


def _bands(outcomes: Outcomes) -> list[tuple[CampaignRecord, BandRms]]:
    found = []
    for record, values in usable(outcomes, RatePsd):
        if values.band is None:
            raise NotVerifiable("the requirement gives no frequency band")
        found.append((record, values.band))
    return found


class PsdTemplate(Procedure):
    """The measured one-sided rate PSD under the template at every frequency (5.4.3.2a.1),
    judged in log-spaced bands with a joint confidence level over the bands."""

    clause = "5.4.3.3d"
    kernel = "psd.rate_psd (Welch, Hann, 50 %) + noise_fit.check_psd_template (bands, Sidak)"

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        if context.spec.psd_sidedness == "double-sided":
            raise NotVerifiable(
                "the spec states a double-sided PSD convention, but the template of "
                "5.4.3.2a.1 is one-sided: restate the template"
            )
        points = _points(with_parameters(requirement, WithPsdPoints).points)
        # the bands' intervals hold jointly at the level, so each end bounds at it or better
        parameters: list[tuple[str, float]] = [
            ("points", float(len(points))),
            ("level", confidence_level(requirement, context)),
        ]
        for i, point in enumerate(points):
            parameters += [(f"f{i}", point.frequency.si), (f"psd{i}", point.psd.si)]
        return _static_tasks(context, "psd", tuple(parameters))

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        judgement = Judgement(
            {}, kernel=self.kernel, performance_type="max", dimensionless_limit=1.0
        )
        points = _points(with_parameters(requirement, WithPsdPoints).points)
        curves: list[PsdCurve] = []
        analysed = usable(outcomes, RatePsd)
        checks = [(record, _template_check(values)) for record, values in analysed]
        for record, check in checks:
            # The bins are averaged into log-spaced bands whose intervals hold jointly: the
            # deciding value is the largest lower bound, so "non-compliant" means the PSD is
            # above the template somewhere with the joint confidence (check_psd_template).
            add_value(
                judgement,
                record.unit,
                check.low_ratio,
                check.high_ratio - check.low_ratio,
                check.high_ratio,
            )
            judgement.records.setdefault(record.unit, []).append(record.file)
            if check.high_ratio > 1.0 >= check.low_ratio:
                judgement.inconclusive = True
            curves.append(
                PsdCurve(
                    unit=record.unit,
                    file=record.file,
                    frequency=check.frequency,
                    psd=check.psd,
                    low=check.low,
                    high=check.high,
                )
            )
        judgement.parameters = {"edf": analysed[-1][1].edf, "averages": analysed[-1][1].averages}
        top = max(p.frequency.si for p in points)
        nyquist = min(v.nyquist for _, v in analysed)
        judgement.plot = PsdPlot(
            template_frequency=[p.frequency.si for p in points],
            template_psd=[p.psd.si for p in points],
            curves=curves,
        )
        largest = max((check for _, check in checks), key=lambda c: c.ratio)
        judgement.note = (
            f"largest ratio to the template of the PSD's lower chi-square bound in "
            f"{largest.bands_per_decade} bands per decade, the bands' intervals holding "
            f"jointly at {100 * largest.level:.1f} % ({100 * largest.point_level:.2f} % "
            f"each over "
            f"{largest.bands}); largest band-mean ratio {largest.ratio:.3g} at "
            f"{largest.ratio_frequency:.3g} Hz"
        )
        if nyquist < top * (1 - 1e-6):
            judgement.inconclusive = True
            judgement.note += (
                f"; the records reach {nyquist:.4g} Hz (Nyquist) of the template's {top:.4g} Hz"
            )
        return judgement


class IntegratedPsd(Procedure):
    """Rate RMS over a band, from the one-sided PSD integrated over it (5.4.3.2b note)."""

    clause = "5.4.3.2b"
    kernel = "psd.rate_psd + psd.integrated_psd"

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        band = requirement.band if isinstance(requirement, WithBand) else None
        if not isinstance(band, Range):
            raise NotVerifiable("the requirement gives no frequency band")
        low, high = sorted((band.low.si, band.high.si))
        plans = _static_tasks(context, "psd", (("band_low", low), ("band_high", high)))
        fs = (
            requirement.sampling_frequency
            if isinstance(requirement, WithSamplingFrequency)
            else None
        )
        if isinstance(fs, Quantity):
            rates = {r.sample_rate for r, _ in plans}
            if high > fs.si / 2:
                raise NotVerifiable(f"the band reaches beyond half the {fs} sampling frequency")
            self.note = f"at the records' sampling ({', '.join(sorted(rates))}); the spec's {fs}"
        return plans

    note = ""

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        judgement = _per_record(
            self.kernel,
            [(record, band.rms, band.uncertainty) for record, band in _bands(outcomes)],
        )
        judgement.note = "square root of the one-sided rate PSD integrated over the band"
        if self.note:
            judgement.note += f" ({self.note})"
        return judgement


class IntegratedNoise(Procedure):
    """Spread of the angle accumulated over the period, bias removed (5.4.3.2b note)."""

    clause = "5.4.3.2b"
    kernel = "noise_fit.integrated_angle_noise"

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        period = requirement.period if isinstance(requirement, WithPeriod) else None
        if not isinstance(period, Quantity):
            raise NotVerifiable("the requirement gives no period")
        return _static_tasks(context, "integrated", (("period", period.si),))

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        found = usable(outcomes, IntegratedAngle)
        judgement = _per_record(
            self.kernel, [(record, angle.value, angle.uncertainty) for record, angle in found]
        )
        judgement.parameters = {"periods": found[0][1].periods}
        judgement.note = "RMS of the angle over consecutive periods of the static records"
        return judgement


PROCEDURES: ProcedureTable = {
    **{metric: NoiseCoefficient for metric in TERM_OF_METRIC},
    "noise.adev-template": AdevTemplate,
    "noise.psd-template": PsdTemplate,
    "noise.integrated-psd": IntegratedPsd,
    "noise.integrated": IntegratedNoise,
}
