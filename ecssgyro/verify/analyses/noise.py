"""Record analyses of the noise family (5.4.3): IEEE 952 coefficients and ADEV, the rate PSD
against its template, the integrated angle noise.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ecssgyro.analysis.noise_analysis import analyse_noise
from ecssgyro.analysis.noise_fit import TERMS, check_psd_template, integrated_angle_noise
from ecssgyro.analysis.psd import integrated_psd, rate_psd
from ecssgyro.analysis.runs import rate_and_time, valid_mask
from ecssgyro.data.record import Record
from ecssgyro.verify.tasks import Analysis, AnalysisName, RecordTask


def _noise(record: Record, task: RecordTask) -> dict[str, Any]:
    """IEEE 952 coefficients and the ADEV with its band (5.4.3.3b), at the central `level`
    the procedure asks for (68.3 % without one); `sigma` is each observable coefficient's
    standard uncertainty (from the fit's covariance of the squared coefficient)."""
    level = task.parameter("level") if task.parameters else 0.683
    result = analyse_noise(record, level=level)
    coefficients: dict[str, dict[str, Any]] = {}
    for name in TERMS:
        # K and R come from the fit extended by Theo1 when the Allan curve cannot show them
        c, estimator, model = result.decided(name)
        variance = float(model.covariance[TERMS.index(name), TERMS.index(name)])
        coefficients[name] = {
            "value": c.value,
            "low": c.low,
            "high": c.high,
            "observable": c.observable,
            "sigma": math.sqrt(max(variance, 0.0)) / (2.0 * c.value)
            if c.observable and c.value > 0
            else None,
            "estimator": estimator,
        }
    long_tau = result.long_tau
    return {
        "coefficients": coefficients,
        "long_tau_range": None
        if long_tau is None
        else [long_tau.model.tau_min, long_tau.model.tau_max],
        "sample_interval": record.sample_interval,
        "duration": record.duration,
        "tau": result.adev.tau.tolist(),
        "adev": result.adev.deviation.tolist(),
        "low": result.band.low.tolist(),
        "high": result.band.high.tolist(),
        "model": result.model.allan_deviation(result.adev.tau).tolist(),
        "level": level,
        "tau_range": [result.model.tau_min, result.model.tau_max],
    }


#: Log-spaced bands the PSD is averaged into before the template check (about third-octave).
BANDS_PER_DECADE = 10


def _static_rate(record: Record) -> np.ndarray[Any, np.dtype[np.float64]]:
    rate, _ = rate_and_time(record)
    keep = valid_mask(record, len(rate))
    return np.asarray(rate[keep] - np.mean(rate[keep]), dtype=np.float64)


def _psd(record: Record, task: RecordTask) -> dict[str, Any]:
    """PSD in log-spaced bands with the template ratios (largest band mean / template, and the
    largest lower and upper bounds of the bands' joint interval, `check_psd_template`)."""
    values = dict(task.parameters)
    result = rate_psd(_static_rate(record), record.sample_interval)
    out: dict[str, Any] = {
        "edf": result.edf,
        "averages": result.averages,
        "segment_length": result.segment_length,
        "nyquist": 0.5 / record.sample_interval,
    }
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
        out.update(
            ratio=float(check.margin[worst]),
            ratio_frequency=float(check.x[worst]),
            low_ratio=float(np.max(check.low / check.limit)),
            high_ratio=float(np.max(check.high / check.limit)),
            bands=int(check.x.size),
            bands_per_decade=BANDS_PER_DECADE,
            level=check.level,
            point_level=check.point_level,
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
        out.update(
            band_rms=math.sqrt(power), band_rms_uncertainty=0.5 * relative * math.sqrt(power)
        )
    return out


def _integrated(record: Record, task: RecordTask) -> dict[str, Any]:
    """Angle spread over consecutive periods; the RMS of n periods is known to 1/sqrt(2n)."""
    rate = _static_rate(record)
    period = task.parameter("period")
    value = integrated_angle_noise(rate, record.sample_interval, period)
    count = len(rate) // max(1, round(period / record.sample_interval))
    return {"value": value, "uncertainty": value / math.sqrt(2 * count), "periods": count}


ANALYSES: dict[AnalysisName, Analysis] = {"noise": _noise, "psd": _psd, "integrated": _integrated}
