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
import numpy.typing as npt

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
from ecssgyro.analysis.long_tau import (
    LONG_TAU_TERMS,
    LongTauFit,
    coarse_angle,
    extend_fit,
    needs_long_tau,
)
from ecssgyro.analysis.noise_fit import Coefficient, NoiseModel, fit_noise_model
from ecssgyro.core.arrays import FloatArray
from ecssgyro.core.errors import RecordError
from ecssgyro.data.record import OutputKind, Record


@dataclass(frozen=True)
class NoiseAnalysis:
    """What ``ecssgyro noise`` reports for one record.

    `first_sample` and `samples` say which stretch was analysed: the whole record, or its
    longest run of valid samples when some are flagged invalid (`left_out` of them).
    """

    adev: AllanDeviation
    band: ConfidenceBand
    model: NoiseModel
    noise_identification: str
    first_sample: int = 0
    samples: int = 0
    left_out: int = 0
    long_tau: LongTauFit | None = None
    """The fit extended by Theo1 past the Allan curve, when the Allan fit leaves K or R
    unobservable (`analysis.long_tau`); it decides those terms."""

    def decided(self, term: str) -> tuple[Coefficient, str, NoiseModel]:
        """A coefficient, the estimator that decided it ('oadev' or 'oadev+theo1'), and the
        model it comes from: the extended fit decides K and R only where the Allan fit
        cannot show them."""
        own = self.model.coefficients[term]
        if self.long_tau is not None and term in LONG_TAU_TERMS and not own.observable:
            return (
                self.long_tau.model.coefficients[term],
                self.long_tau.estimator,
                self.long_tau.model,
            )
        return own, "oadev", self.model


#: Shortest tau of the default fit for a rate output, in samples, when the curve does not
#: show where its filter stops acting: a rate output has passed the anti-aliasing filter
#: (5.4.10), and its quantisation is covered by N and B (5.4.3.2b note 4).
RATE_FIT_START = 10
#: A filter flattens the first taus of the curve (local slope near 0 instead of -1/2 or -1);
#: the fit starts at twice the first tau where the slope is this steep again.
_ROLLED_IN_SLOPE = -0.48


def filter_free_start(adev: AllanDeviation) -> float | None:
    """The first tau free of the output filter's flattening, or None if the curve never shows.

    The curve of white rate or white angle noise falls with slope -1/2 or -1; an output
    filter (anti-aliasing, 5.4.10) lowers the first few taus and makes it flat there. The
    start is the first tau if the curve is steep from the outset, else twice the tau where it
    first gets as steep as -0.48 (the last percent or so of the roll-off).
    """
    if adev.tau.size < 3:
        return None
    slope = np.gradient(np.log(adev.deviation), np.log(adev.tau))
    steep = np.flatnonzero(slope <= _ROLLED_IN_SLOPE)
    if steep.size == 0:
        return None
    first = int(steep[0])
    return float(adev.tau[0]) if first == 0 else 2.0 * float(adev.tau[first])


def longest_valid_run(valid: npt.NDArray[np.bool_]) -> tuple[int, int]:
    """(start, stop) of the longest run of True; (0, 0) when there is none."""
    edges = np.flatnonzero(np.diff(np.concatenate([[0], valid.astype(np.int8), [0]])))
    if edges.size == 0:
        return 0, 0
    starts, stops = edges[0::2], edges[1::2]
    longest = int(np.argmax(stops - starts))
    return int(starts[longest]), int(stops[longest])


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
    fit_range: tuple[float | None, float | None] = (None, None),
    level: float = 0.683,
    noise_identification: str = "model",
    progress: Progress | None = None,
    workers: int = 1,
) -> NoiseAnalysis:
    """Overlapping ADEV, fitted Q N B K R, and the confidence band of one record.

    `noise_identification` is ``'model'`` (noise type of the dominant fitted term at each
    tau) or ``'lag1'`` (lag-1 autocorrelation of the averaged rate). `fit_range` limits the
    taus the coefficients are fitted on (s); by default it starts where the output filter
    stops flattening the curve (`filter_free_start`), or at 10 samples for a rate output
    whose curve does not show it, and ends at the curve's end.
    The Allan variance needs one uninterrupted record: when samples are flagged invalid, the
    longest valid run is analysed (never bridged) and the result says which. `workers`
    threads share the taus (`allan_deviation`); the result does not depend on it.
    """
    whole = record.size
    first, stop = 0, whole
    if record.valid is not None and not bool(np.all(record.valid)):
        first, stop = longest_valid_run(record.valid)
        if stop - first < 3:
            raise RecordError(
                f"{record.source}: no run of valid samples long enough to analyse",
                hint="check the valid column",
            )
        record = record.slice(first, stop)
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
        workers=workers,
    )
    coarse, decimation = coarse_angle(angle)
    del angle
    lowest = fit_range[0]
    if lowest is None:
        lowest = filter_free_start(adev)
    if lowest is None and record.kind is OutputKind.RATE:
        lowest = RATE_FIT_START * record.sample_interval
    if lowest is not None and np.count_nonzero(adev.tau >= lowest) < 3:
        lowest = None  # a record too short for the default start: fit the whole curve
    model = fit_noise_model(adev, tau_min=lowest, tau_max=fit_range[1], level=level)
    if noise_identification == "lag1":
        alphas = identified_alphas(record.rate(), adev)
    elif noise_identification == "model":
        alphas = model.dominant_alpha(adev.tau)
    else:
        raise ValueError(f"unknown noise identification '{noise_identification}'")
    band = confidence_band(adev, alphas, level)
    long_tau = None
    if fit_range[1] is None and needs_long_tau(model):
        long_tau = extend_fit(coarse, decimation, record.sample_interval, adev, model, level)
    return NoiseAnalysis(
        adev,
        band,
        model,
        noise_identification,
        first,
        stop - first,
        whole - (stop - first),
        long_tau,
    )
