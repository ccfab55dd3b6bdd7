"""The noise analysis of one record (5.4.3.3): Allan deviation, interval, fitted coefficients.

This is the pipeline behind ``ecssgyro noise``: from a `Record` to the overlapping Allan
deviation on the chosen grid, the IEEE 952 model fitted to it, and the chi-square band whose
EDF takes the noise type the model (or the lag-1 identification) gives at each tau. It works
on the angle series directly, so a rate, increment or cumulated-increment record costs one
extra array of the record's length and no more.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ecssgyro.analysis import _kernels
from ecssgyro.analysis.allan import (
    AllanDeviation,
    ConfidenceBand,
    Progress,
    TauGrid,
    Variant,
    allan_deviation,
    confidence_band,
    detrend_angle,
    identified_alphas,
)
from ecssgyro.analysis.noise_fit import NoiseModel, fit_noise_model
from ecssgyro.data.record import FloatArray, OutputKind, Record
from ecssgyro.errors import RecordError


@dataclass(frozen=True)
class NoiseAnalysis:
    """What ``ecssgyro noise`` reports for one record."""

    adev: AllanDeviation
    band: ConfidenceBand
    model: NoiseModel
    noise_identification: str


def _angle_of(record: Record) -> FloatArray:
    """The angle series with its mean slope removed, rad (n + 1 points, or n for cumulated)."""
    values = np.ascontiguousarray(record.output, dtype=np.float64)
    if record.kind is OutputKind.CUMULATED_INCREMENT:
        return detrend_angle(values)
    dt = record.sample_interval if record.kind is OutputKind.RATE else 1.0
    return np.asarray(_kernels.phase_from_rate(values, dt, float(np.mean(values))))


def analyse_noise(
    record: Record,
    *,
    grid: TauGrid | str = TauGrid.DENSE,
    per_decade: int = 10,
    max_tau: float | None = None,
    level: float = 0.683,
    noise_identification: str = "model",
    progress: Progress | None = None,
) -> NoiseAnalysis:
    """Overlapping ADEV, fitted Q N B K R, and the confidence band of one record.

    `noise_identification` is ``'model'`` (noise type of the dominant fitted term at each
    tau) or ``'lag1'`` (lag-1 autocorrelation of the averaged rate). Samples flagged invalid
    stop the analysis: the Allan variance needs one uninterrupted record.
    """
    invalid = record.first_invalid()
    if invalid is not None:
        raise RecordError(
            f"{record.source}: sample {invalid} (t = {float(record.time[invalid]):.9g} s)"
            " is flagged invalid",
            hint="analyse the valid stretch only; ecssgyro never fills gaps",
        )
    angle = _angle_of(record)
    adev = allan_deviation(
        angle,
        record.sample_interval,
        of="angle",
        variant=Variant.OVERLAPPING,
        grid=grid,
        per_decade=per_decade,
        max_tau=max_tau,
        progress=progress,
    )
    del angle
    model = fit_noise_model(adev, level=level)
    if noise_identification == "lag1":
        alphas = identified_alphas(record.rate(), adev)
    elif noise_identification == "model":
        alphas = model.dominant_alpha(adev.tau)
    else:
        raise ValueError(f"unknown noise identification '{noise_identification}'")
    band = confidence_band(adev, alphas, level)
    return NoiseAnalysis(adev, band, model, noise_identification)
