"""Spectral and integrated noise procedures (5.4.3.2a.1, 5.4.3.2b notes, 5.4.3.3d).

On the static records: the one-sided Welch rate PSD against the spec's template (bins
averaged into log-spaced bands, their chi-square intervals holding jointly at the level: the
largest lower bound decides, the largest upper bound says whether the test is long enough),
the rate RMS over a band from the integrated PSD, and the spread of the angle accumulated
over a period.
"""

from __future__ import annotations

from typing import Any

from ecssgyro.spec.model import Requirement
from ecssgyro.spec.quantities import Quantity, Range
from ecssgyro.verify.analyses import RecordTask
from ecssgyro.verify.judging import Judgement, add_value
from ecssgyro.verify.procedures import (
    Context,
    NotVerifiable,
    Outcomes,
    Plan,
    Procedure,
    _confidence,
    _usable,
)


def _static_tasks(
    context: Context, analysis: str, parameters: tuple[tuple[str, float], ...]
) -> Plan:
    records = context.records("static")
    if not records:
        raise NotVerifiable(f"no static record in the campaign for the {analysis} (5.4.3.3)")
    return [(r, RecordTask(analysis, context.path_of(r), parameters)) for r in records]


def _per_record(kernel: str, outcomes: Outcomes, value: str, uncertainty: str) -> Judgement:
    """One value per record with its uncertainty, gathered per unit."""
    judgement = Judgement({}, kernel=kernel)
    for record, values in _usable(outcomes):
        add_value(judgement, record.unit, values[value], values[uncertainty])
        judgement.records.setdefault(record.unit, []).append(record.file)
    return judgement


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
        points = requirement.points  # type: ignore[attr-defined]
        # the bands' intervals hold jointly at the level, so each end bounds at it or better
        parameters: list[tuple[str, float]] = [
            ("points", float(len(points))),
            ("level", _confidence(requirement, context)),
        ]
        for i, point in enumerate(points):
            parameters += [(f"f{i}", point.frequency.si), (f"psd{i}", point.psd.si)]
        return _static_tasks(context, "psd", tuple(parameters))

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        judgement = Judgement(
            {}, kernel=self.kernel, performance_type="max", dimensionless_limit=1.0
        )
        points = requirement.points  # type: ignore[attr-defined]
        plot: dict[str, Any] = {
            "kind": "psd",
            "template_frequency": [p.frequency.si for p in points],
            "template_psd": [p.psd.si for p in points],
            "curves": [],
        }
        for record, values in _usable(outcomes):
            # The bins are averaged into log-spaced bands whose intervals hold jointly: the
            # deciding value is the largest lower bound, so "non-compliant" means the PSD is
            # above the template somewhere with the joint confidence (check_psd_template).
            add_value(
                judgement,
                record.unit,
                values["low_ratio"],
                values["high_ratio"] - values["low_ratio"],
                values["high_ratio"],
            )
            judgement.records.setdefault(record.unit, []).append(record.file)
            if values["high_ratio"] > 1.0 >= values["low_ratio"]:
                judgement.inconclusive = True
            plot["curves"].append(
                {
                    "unit": record.unit,
                    "file": record.file,
                    **{k: values[k] for k in ("frequency", "psd", "low", "high")},
                }
            )
            judgement.parameters = {"edf": values["edf"], "averages": values["averages"]}
        top = max(p.frequency.si for p in points)
        nyquist = min(v["nyquist"] for _, v in _usable(outcomes))
        judgement.plot = plot
        usable = [v for _, v in _usable(outcomes)]
        largest = max(usable, key=lambda v: v["ratio"])
        judgement.note = (
            f"largest ratio to the template of the PSD's lower chi-square bound in "
            f"{largest['bands_per_decade']} bands per decade, the bands' intervals holding "
            f"jointly at {100 * largest['level']:.1f} % ({100 * largest['point_level']:.2f} % "
            f"each over "
            f"{largest['bands']}); largest band-mean ratio {largest['ratio']:.3g} at "
            f"{largest['ratio_frequency']:.3g} Hz"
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
        band = getattr(requirement, "band", None)
        if not isinstance(band, Range):
            raise NotVerifiable("the requirement gives no frequency band")
        low, high = sorted((band.low.si, band.high.si))
        plans = _static_tasks(context, "psd", (("band_low", low), ("band_high", high)))
        fs = getattr(requirement, "sampling_frequency", None)
        if isinstance(fs, Quantity):
            rates = {r.sample_rate for r, _ in plans}
            if high > fs.si / 2:
                raise NotVerifiable(f"the band reaches beyond half the {fs} sampling frequency")
            self.note = f"at the records' sampling ({', '.join(sorted(rates))}); the spec's {fs}"
        return plans

    note = ""

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        judgement = _per_record(self.kernel, outcomes, "band_rms", "band_rms_uncertainty")
        judgement.note = "square root of the one-sided rate PSD integrated over the band"
        if self.note:
            judgement.note += f" ({self.note})"
        return judgement


class IntegratedNoise(Procedure):
    """Spread of the angle accumulated over the period, bias removed (5.4.3.2b note)."""

    clause = "5.4.3.2b"
    kernel = "noise_fit.integrated_angle_noise"

    def plan(self, requirement: Requirement, context: Context) -> Plan:
        period = getattr(requirement, "period", None)
        if not isinstance(period, Quantity):
            raise NotVerifiable("the requirement gives no period")
        return _static_tasks(context, "integrated", (("period", period.si),))

    def judge(self, requirement: Requirement, context: Context, outcomes: Outcomes) -> Judgement:
        judgement = _per_record(self.kernel, outcomes, "value", "uncertainty")
        judgement.parameters = {"periods": _usable(outcomes)[0][1]["periods"]}
        judgement.note = "RMS of the angle over consecutive periods of the static records"
        return judgement


NOISE_PROCEDURES: dict[str, Any] = {
    "noise.psd-template": PsdTemplate,
    "noise.integrated-psd": IntegratedPsd,
    "noise.integrated": IntegratedNoise,
}
