"""Record analyses of the noise family (5.4.3): IEEE 952 coefficients and ADEV, the rate PSD
against its template, the integrated angle noise.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from ecssgyro.analysis.noise_analysis import analyse_noise
from ecssgyro.analysis.noise_fit import TERMS, check_psd_template, integrated_angle_noise
from ecssgyro.analysis.psd import integrated_psd, rate_psd
from ecssgyro.analysis.runs import rate_and_time, valid_mask
from ecssgyro.data.record import Record
from ecssgyro.verify.tasks import Analysis, AnalysisName, RecordTask, Values


@dataclass(frozen=True)
class FittedCoefficient:
    """One IEEE 952 coefficient of the fit, with its interval at the analysis' level."""

    value: float
    low: float
    high: float
    observable: bool
    """False where the records hold no region of its slope: `value` is then an upper bound."""
    sigma: float | None
    """Standard uncertainty of an observable coefficient, from the fit's covariance."""


@dataclass(frozen=True)
class NoiseFit(Values):
    """The IEEE 952 fit of one static record and the ADEV it was fitted to, with its band."""

    coefficients: dict[str, FittedCoefficient]
    """By term: Q, N, B, K, R (`noise_fit.TERMS`)."""
    sample_interval: float
    duration: float
    tau: list[float]
    adev: list[float]
    low: list[float]
    high: list[float]
    model: list[float]
    """The fitted model's ADEV at each tau."""
    level: float
    tau_range: list[float]
    """The tau span the fit used, [min, max]."""


def _noise(record: Record, task: RecordTask) -> NoiseFit:
    """IEEE 952 coefficients and the ADEV with its band (5.4.3.3b), at the central `level`
    the procedure asks for (68.3 % without one); `sigma` is each observable coefficient's
    standard uncertainty (from the fit's covariance of the squared coefficient)."""
    level = task.parameter("level") if task.parameters else 0.683
    result = analyse_noise(record, level=level)
    variances = dict(zip(TERMS, np.diag(result.model.covariance), strict=True))
    return NoiseFit(
        coefficients={
            name: FittedCoefficient(
                value=c.value,
                low=c.low,
                high=c.high,
                observable=c.observable,
                sigma=math.sqrt(max(float(variances[name]), 0.0)) / (2.0 * c.value)
                if c.observable and c.value > 0
                else None,
            )
            for name, c in result.model.coefficients.items()
        },
        sample_interval=record.sample_interval,
        duration=record.duration,
        tau=result.adev.tau.tolist(),
        adev=result.adev.deviation.tolist(),
        low=result.band.low.tolist(),
        high=result.band.high.tolist(),
        model=result.model.allan_deviation(result.adev.tau).tolist(),
        level=level,
        tau_range=[result.model.tau_min, result.model.tau_max],
    )


#: Log-spaced bands the PSD is averaged into before the template check (about third-octave).
BANDS_PER_DECADE = 10


def _static_rate(record: Record) -> np.ndarray[Any, np.dtype[np.float64]]:
    rate, _ = rate_and_time(record)
    keep = valid_mask(record, len(rate))
    return np.asarray(rate[keep] - np.mean(rate[keep]), dtype=np.float64)


@dataclass(frozen=True)
class TemplateCheck:
    """The PSD in log-spaced bands against the template, the bands' intervals joint at
    `level` (each at `point_level`)."""

    ratio: float
    """Largest band mean over the template, at `ratio_frequency` (Hz)."""
    ratio_frequency: float
    low_ratio: float
    """Largest lower bound over the template: above 1, the PSD exceeds it at the level."""
    high_ratio: float
    bands: int
    bands_per_decade: int
    level: float
    point_level: float
    frequency: list[float]
    psd: list[float]
    low: list[float]
    high: list[float]
    reached: float
    """The highest band frequency the record reaches."""


@dataclass(frozen=True)
class BandRms:
    """Rate RMS over a frequency band, from the PSD integrated over it."""

    rms: float
    uncertainty: float


@dataclass(frozen=True)
class RatePsd(Values):
    """The one-sided rate PSD of a static record and what the task asked of it."""

    edf: float
    averages: int
    segment_length: int
    nyquist: float
    template: TemplateCheck | None
    """With template points among the task's parameters."""
    band: BandRms | None
    """With a band among the task's parameters."""


def _psd(record: Record, task: RecordTask) -> RatePsd:
    """PSD in log-spaced bands with the template ratios (largest band mean / template, and the
    largest lower and upper bounds of the bands' joint interval, `check_psd_template`)."""
    values = dict(task.parameters)
    result = rate_psd(_static_rate(record), record.sample_interval)
    template = None
    band = None
    points = int(values.get("points", 0))
    if points:
        template_f = np.array([values[f"f{i}"] for i in range(points)])
        template_psd = np.array([values[f"psd{i}"] for i in range(points)])
        check = check_psd_template(
            result,
            template_f,
            template_psd,
            bands_per_decade=BANDS_PER_DECADE,
            level=values.get("level", 0.683),
        )
        worst = int(np.argmax(check.margin))
        template = TemplateCheck(
            ratio=float(check.margin[worst]),
            ratio_frequency=float(check.x[worst]),
            low_ratio=float(np.max(check.low / check.limit)),
            high_ratio=float(np.max(check.high / check.limit)),
            bands=int(check.x.size),
            bands_per_decade=BANDS_PER_DECADE,
            level=check.level,
            # a check that is not joint holds each band at the level itself
            point_level=check.level if check.point_level is None else check.point_level,
            frequency=check.x.tolist(),
            psd=check.measured.tolist(),
            low=check.low.tolist(),
            high=check.high.tolist(),
            reached=float(check.x[-1]),
        )
    if "band_low" in values:
        power = integrated_psd(result, values["band_low"], values["band_high"])
        # each PSD value has `edf` degrees of freedom and the band holds about n of them
        inside = (result.frequency >= values["band_low"]) & (
            result.frequency <= values["band_high"]
        )
        relative = math.sqrt(2.0 / (result.edf * max(int(np.count_nonzero(inside)), 1)))
        band = BandRms(math.sqrt(power), 0.5 * relative * math.sqrt(power))
    return RatePsd(
        edf=result.edf,
        averages=result.averages,
        segment_length=result.segment_length,
        nyquist=0.5 / record.sample_interval,
        template=template,
        band=band,
    )


@dataclass(frozen=True)
class IntegratedAngle(Values):
    """RMS of the angle accumulated over consecutive periods, bias removed."""

    value: float
    uncertainty: float
    periods: int


def _integrated(record: Record, task: RecordTask) -> IntegratedAngle:
    """Angle spread over consecutive periods; the RMS of n periods is known to 1/sqrt(2n)."""
    rate = _static_rate(record)
    period = task.parameter("period")
    value = integrated_angle_noise(rate, record.sample_interval, period)
    count = len(rate) // max(1, round(period / record.sample_interval))
    return IntegratedAngle(value, value / math.sqrt(2 * count), count)


ANALYSES: dict[AnalysisName, Analysis] = {"noise": _noise, "psd": _psd, "integrated": _integrated}
