"""Record analyses of switch-on cycles: start-up, warm-up and the stabilised estimates.

A switch-on record holds one or more power cycles; the campaign dates them (its events,
'1800 s: power_on', in the facility's reference time). Each cycle runs from a switch-on
(or the record start) to the next switch-off (or the record end). Per cycle this gives
the start-up duration and rate error (5.4.7, 4.3), the warm-up duration and integrated
drift (5.4.8, 4.4), and the stabilised bias and scale factor after warm-up, the inputs of
the switch-on repeatabilities (5.4.2.3.2d, 5.4.4.3j): the bias both just after the warm-up
and just before the switch-off. Pure function of (record, parameters).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from ecssgyro.analysis.bias import bias_per_window, estimate_bias
from ecssgyro.analysis.runs import rate_and_time, rate_runs, valid_mask
from ecssgyro.analysis.scale_factor import RateRun, fit_scale_factor, run_mean
from ecssgyro.analysis.timing import warm_up
from ecssgyro.core.errors import EcssGyroError
from ecssgyro.data.record import Record
from ecssgyro.verify.plot_data import WarmUpEstimate
from ecssgyro.verify.tasks import Analysis, AnalysisName, RecordTask, Values


@dataclass(frozen=True)
class StartUpFound:
    """Switch-on to first valid sample (s), and the rate error of that sample (rad/s)."""

    duration: float
    uncertainty: float
    rate_error: float
    rate_error_uncertainty: float
    applied_rate: float
    """The rate the first sample should read: table rate plus the Earth rate on the axis."""
    table_rate: float
    temperature: float | None
    time_base: Literal["reference", "gyro"]
    """Which clock timed it: the external reference, or the gyro's own time tags."""


@dataclass(frozen=True)
class WarmUpBias:
    """The bias per window of T over the warm-up phase itself (5.4.8.2b)."""

    estimates: list[float]
    uncertainties: list[float]


@dataclass(frozen=True)
class CycleBias:
    estimate: float
    uncertainty: float


@dataclass(frozen=True)
class CycleScaleFactor:
    """The scale factor error of the runs one cycle holds after its warm-up."""

    error: float
    uncertainty: float
    runs: int


@dataclass(frozen=True)
class Cycle:
    """One power cycle of a record and what it gave; a `..._problem` says why a part is
    missing where the analysis was asked for it and could not make it."""

    start: float
    end: float
    switch_on: bool
    """Whether the cycle begins at a switch-on (not at the start of the record)."""
    start_up: StartUpFound | None = None
    warm_up: WarmUpEstimate | None = None
    warm_up_problem: str | None = None
    warm_up_bias: WarmUpBias | None = None
    warm_up_bias_problem: str | None = None
    bias: CycleBias | None = None
    """The last window of T before the switch-off."""
    bias_after_on: CycleBias | None = None
    """The first window of T once the warm-up is over."""
    bias_problem: str | None = None
    scale_factor: CycleScaleFactor | None = None
    scale_factor_problem: str | None = None


@dataclass(frozen=True)
class SwitchOnCycles(Values):
    cycles: list[Cycle]
    sample_interval: float


def cycle_parameters(
    ons: list[float], offs: list[float], *, on_at_start: bool, switched_on_at_start: bool
) -> tuple[tuple[str, float], ...]:
    """Task parameters for the cycles' switch-on and switch-off times."""
    parameters: list[tuple[str, float]] = [
        ("on_at_start", float(on_at_start)),
        ("switched_on_at_start", float(switched_on_at_start)),
        ("ons", float(len(ons))),
        ("offs", float(len(offs))),
    ]
    parameters += [(f"on{i}", t) for i, t in enumerate(ons)]
    parameters += [(f"off{i}", t) for i, t in enumerate(offs)]
    return tuple(parameters)


def cycle_spans(task: RecordTask, end_of_record: float) -> list[tuple[float, float, bool]]:
    """(start, end, starts at a switch-on) of every cycle of the record."""
    values = dict(task.parameters)
    ons = [values[f"on{i}"] for i in range(int(values["ons"]))]
    offs = [values[f"off{i}"] for i in range(int(values["offs"]))]
    starts = [(0.0, bool(values["switched_on_at_start"]))] if values["on_at_start"] else []
    starts += [(t, True) for t in ons]
    cycles = []
    for start, switch_on in starts:
        later = [t for t in offs if t > start]
        end = min(later[0] if later else end_of_record, end_of_record)
        if end > start:
            cycles.append((start, end, switch_on))
    return cycles


def _cycle_analysis(record: Record, task: RecordTask) -> SwitchOnCycles:
    rate, tags = rate_and_time(record)
    # the campaign dates the switch-ons in reference time; a record without the external
    # reference has only the gyro's own time tags to time them on (said in the results)
    on_reference = record.reference_time is not None
    reference = record.reference_time if record.reference_time is not None else record.time
    temperatures = None if record.temperature is None else record.temperature[-len(rate) :]
    t = reference[-len(rate) :]
    valid = valid_mask(record, len(rate)) & np.isfinite(rate)
    applied = (
        np.zeros(len(rate))
        if record.applied_rate is None
        else np.asarray(record.applied_rate[-len(rate) :], dtype=np.float64)
    )
    earth = task.parameter("earth_rate")
    settle = task.parameter("settle")
    window = task.parameter("window")
    tolerance = task.parameter("tolerance")
    period = record.sample_interval
    runs: list[RateRun] = []
    if task.parameter("scale_factor") and record.applied_rate is not None:
        try:
            runs = [
                run
                for run in rate_runs(
                    record, task.parameter("table_earth_rate"), time_is_reference=False, settle=0.0
                )
                if run.table_rate != 0.0
            ]
        except EcssGyroError:
            runs = []
    cycles = []
    for start, end, switch_on in cycle_spans(task, float(t[-1]) + period):
        inside = (t >= start) & (t < end)
        start_up = warm_up_found = warm_up_bias = scale_factor = None
        warm_up_problem = warm_up_bias_problem = bias_problem = scale_factor_problem = None
        biases: dict[str, CycleBias] = {}
        after = np.flatnonzero(inside & valid)
        if switch_on and len(after):
            first = int(after[0])
            expected = applied[first] + earth
            error = float(rate[first]) - expected
            following = rate[after[:100]] - applied[after[:100]]
            start_up = StartUpFound(
                duration=float(t[first]) - start,
                uncertainty=period,
                rate_error=error,
                rate_error_uncertainty=float(np.std(following, ddof=1))
                if len(following) > 2
                else 0.0,
                applied_rate=float(expected),
                table_rate=float(applied[first]),
                temperature=None if temperatures is None else float(temperatures[first]),
                time_base="reference" if on_reference else "gyro",
            )
        if switch_on and tolerance > 0 and len(after) > 16:
            # the warm-up is read on the static stretch that follows the switch-on: a turning
            # table would add its scale factor error to the bias
            turning = np.flatnonzero(applied[after] != 0.0)
            static = after[: turning[0]] if len(turning) else after
            try:
                found = warm_up(
                    t[static],
                    rate[static],
                    tolerance=tolerance,
                    window=window,
                    earth_rate=earth,
                    noise_limit=dict(task.parameters).get("noise_limit", 0.0),
                )
                warm_up_found = WarmUpEstimate(
                    duration=float(t[after[0]]) - start + found.duration,
                    uncertainty=found.duration_uncertainty,
                    integrated_drift=found.integrated_drift,
                    excess_drift=found.excess_drift,
                    drift_uncertainty=found.drift_uncertainty,
                    stabilised_bias=found.stabilised_bias,
                    window=found.window,
                    drift_resolution=found.drift_resolution,
                    settled_in_first_window=found.settled_in_first_window,
                    decided_by=found.decided_by,
                )
            except EcssGyroError as error:
                warm_up_problem = str(error)
        warm_window = dict(task.parameters).get("warm_window", 0.0)
        if switch_on and warm_window > 0 and settle > 0:
            # the bias over the warm-up phase itself (5.4.8.2b): windows of T up to its end
            warming = np.flatnonzero(inside & valid & (t < start + settle) & (applied == 0.0))
            try:
                windows = bias_per_window(
                    tags[warming], rate[warming], warm_window, earth_rate=earth
                )
                warm_up_bias = WarmUpBias(
                    estimates=[e.estimate for e in windows.estimates],
                    uncertainties=[e.uncertainty for e in windows.estimates],
                )
            except EcssGyroError as error:
                warm_up_bias_problem = str(error)
        # the stabilised bias twice (5.4.2.3.2d): the first window of T once the warm-up is
        # over (the estimate after a switch-on) and the last one before the switch-off (the
        # estimate before it); without T, both are the whole stabilised stretch
        stabilised = np.flatnonzero(inside & valid & (t >= start + settle) & (applied == 0.0))
        per_window = max(1, round(window / period)) if window > 0 else len(stabilised)
        for key, chosen in (
            ("bias", stabilised[-per_window:]),
            ("bias_after_on", stabilised[:per_window]),
        ):
            if len(chosen) < 16:
                continue
            try:
                bias = estimate_bias(tags[chosen], rate[chosen], earth_rate=earth)
                biases[key] = CycleBias(bias.estimate, bias.uncertainty)
            except EcssGyroError as error:
                bias_problem = str(error)
        mine = [
            r for r in runs if start + settle <= r.reference_time[0] and r.reference_time[-1] < end
        ]
        if mine:
            try:
                fit = fit_scale_factor([run_mean(r) for r in mine])
                scale_factor = CycleScaleFactor(fit.error, fit.error_uncertainty, len(mine))
            except EcssGyroError as error:
                scale_factor_problem = str(error)
        cycles.append(
            Cycle(
                start=start,
                end=end,
                switch_on=switch_on,
                start_up=start_up,
                warm_up=warm_up_found,
                warm_up_problem=warm_up_problem,
                warm_up_bias=warm_up_bias,
                warm_up_bias_problem=warm_up_bias_problem,
                bias=biases.get("bias"),
                bias_after_on=biases.get("bias_after_on"),
                bias_problem=bias_problem,
                scale_factor=scale_factor,
                scale_factor_problem=scale_factor_problem,
            )
        )
    return SwitchOnCycles(cycles, period)


ANALYSES: dict[AnalysisName, Analysis] = {"cycles": _cycle_analysis}
