"""Record analyses for the deadband and the degraded-failure envelope.

- `low_rate_runs`: the mean output of every constant-rate step, zero rate included, without
  cutting to whole revolutions (a run at 0.1 deg/h never turns once); only records whose
  sensing axis lies along the table axis are planned, so the Earth rate on the axis stays
  constant through the run (5.4.4.3i);
- `degraded`: inside each injected degrading-failure window, the bias (mean output minus the
  Earth rate on the axis) and the ARW read from the Allan deviation at 1 s (5.4.12.1b).

"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np

from ecssgyro.analysis.bias import mean_uncertainty
from ecssgyro.analysis.runs import rate_and_time, rate_runs
from ecssgyro.analysis.scale_factor import RunMean, run_mean
from ecssgyro.core.arrays import FloatArray
from ecssgyro.core.errors import AnalysisError
from ecssgyro.data.record import Record
from ecssgyro.verify.analyses.base import windows_of
from ecssgyro.verify.analyses.scale_factor import RateRuns
from ecssgyro.verify.tasks import Analysis, AnalysisName, RecordTask, Values

#: The ARW is read at this averaging time, where white rate noise dominates a FOG's ADEV.
ARW_TAU = 1.0


def _low_rate_runs(record: Record, task: RecordTask) -> RateRuns:
    """Mean output of each constant-rate step, the zero-rate rests included (5.4.4.3i)."""
    runs = rate_runs(record, task.parameter("earth_rate"), time_is_reference=False, settle=0.0)
    means: list[RunMean] = [run_mean(run, whole_revolutions=False) for run in runs]
    return RateRuns(means)


def arw_from_window(rate: FloatArray, sample_interval: float) -> tuple[float, float]:
    """ARW N (rad/sqrt(s)) and its 1-sigma from the overlapping ADEV at tau = 1 s.

    For white rate noise ADEV(tau) = N / sqrt(tau) exactly; the relative 1-sigma of the
    estimate is 1 / sqrt(2 (T / tau - 1)) (IEEE 952 Annex C).
    """
    m = max(1, round(ARW_TAU / sample_interval))
    if len(rate) < 4 * m:
        raise AnalysisError(
            f"a window of {len(rate)} samples is too short for the ADEV at {ARW_TAU:g} s",
            hint="inject degrading failures lasting 4 s or more",
        )
    tau = m * sample_interval
    phase = np.concatenate(([0.0], np.cumsum(rate) * sample_interval))
    second = phase[2 * m :] - 2.0 * phase[m:-m] + phase[: -2 * m]
    adev = math.sqrt(float(np.mean(second**2)) / (2.0 * tau**2))
    n = adev * math.sqrt(tau)
    span = len(rate) * sample_interval
    return n, n / math.sqrt(2.0 * (span / tau - 1.0))


#: What an envelope of degraded performance bounds inside a failure window.
EnvelopeQuantity = Literal["bias", "arw"]


@dataclass(frozen=True)
class DegradedWindow:
    """Bias and ARW inside one injected degrading-failure window, with their 1-sigma."""

    start: float
    duration: float
    bias: float
    bias_uncertainty: float
    arw: float
    arw_uncertainty: float

    def measured(self, quantity: EnvelopeQuantity) -> tuple[float, float]:
        """(value, standard uncertainty) of the bias or the ARW."""
        if quantity == "bias":
            return self.bias, self.bias_uncertainty
        return self.arw, self.arw_uncertainty


@dataclass(frozen=True)
class DegradedWindows(Values):
    windows: list[DegradedWindow]


def _degraded(record: Record, task: RecordTask) -> DegradedWindows:
    """Bias and ARW inside each degrading-failure window (5.4.12.1b)."""
    rate, time = rate_and_time(record)
    if record.reference_time is not None:
        time = record.reference_time[-len(rate) :]
    if record.mode is not None:
        running = record.mode[-len(rate) :] != 0
    else:
        running = np.ones(len(rate), dtype=bool)
    earth = task.parameter("earth_rate")
    windows = []
    for start, duration, _ in windows_of(task, ""):
        inside = (time > start) & (time <= start + duration) & running
        if np.count_nonzero(inside) < 16:
            continue
        part = rate[inside]
        arw, arw_sigma = arw_from_window(part, record.sample_interval)
        windows.append(
            DegradedWindow(
                start=start,
                duration=duration,
                bias=float(np.mean(part)) - earth,
                bias_uncertainty=mean_uncertainty(part, record.sample_interval),
                arw=arw,
                arw_uncertainty=arw_sigma,
            )
        )
    if not windows:
        raise AnalysisError(
            f"{record.source}: no degrading-failure window holds 16 samples of the record",
            hint="the record must cover the injected failures it is listed for",
        )
    return DegradedWindows(windows)


ANALYSES: dict[AnalysisName, Analysis] = {"low_rate_runs": _low_rate_runs, "degraded": _degraded}
