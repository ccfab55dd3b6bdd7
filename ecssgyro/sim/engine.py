"""The FMM from inertial rate to outputs (5.5, Annex A.2.1<4>a): the stages strung together.

For one unit and one profile, on an internal grid M times finer than the output grid:

1. render the profile: inertial rate in the reference frame, table rate, temperature;
2. run the mode state machine on the profile's commands;
3. per sensing axis: project on the real (misaligned) axis, apply the deadband, the scale
   factor error, the bias, the noise, the stimulation (test mode), the input-range
   saturation and the delay;
4. raw path: integrate over each output interval; filtered path: the anti-aliasing filter,
   read at the end of each interval;
5. cumulate the angle (restarting at each start-up), add angular white noise, quantise the
   cumulated angle, difference it back into increments;
6. failures (frozen, degraded, invalid, health bits), validity, datation, temperature output.

Everything is vectorised numpy; random draws come from generators keyed by
(seed, unit, purpose), so the same seed gives the same records.
"""

from __future__ import annotations

import math
import zlib
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from ecssgyro.errors import UsageError
from ecssgyro.sim import chain, noise
from ecssgyro.sim.ensemble import AxisParameters, UnitParameters, unit_rng
from ecssgyro.sim.modes import (
    INVALIDATING,
    VALID_MODES,
    Health,
    Mode,
    ModeSamples,
    sample,
    timeline,
)
from ecssgyro.sim.parameters import GyroModel
from ecssgyro.sim.profiles import Failure, Profile, Rendered, render

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]
BoolArray = npt.NDArray[np.bool_]


def _stream(seed: int, unit: UnitParameters, *names: str) -> np.random.Generator:
    """The generator of one purpose, e.g. ('arw', profile, axis): every term draws from its
    own stream, so adding a term or a profile never changes another's draws."""
    return unit_rng(seed, unit.number, 1 + zlib.crc32("/".join(names).encode("utf-8")))


@dataclass(frozen=True)
class AxisOutput:
    """The outputs of one sensing axis along one path (raw or filtered), SI units."""

    axis: str
    path: str  # "raw" or "filtered"
    time_tag: FloatArray  # s
    reference_time: FloatArray  # s, the true date of each sample
    increment: FloatArray  # rad over each output interval
    cumulated: FloatArray  # rad since the last start-up
    rate: FloatArray  # rad/s
    valid: npt.NDArray[np.int8]
    health: IntArray
    mode: IntArray
    temperature: FloatArray  # K, as measured by the gyro
    applied_rate: FloatArray  # rad/s, table rate averaged over the interval


@dataclass(frozen=True)
class Grid:
    """Output and internal time grids of a run."""

    sample_rate: float
    oversampling: int
    n_out: int

    @property
    def dt_out(self) -> float:
        return 1.0 / self.sample_rate

    @property
    def dt(self) -> float:
        return self.dt_out / self.oversampling

    @property
    def n(self) -> int:
        return self.n_out * self.oversampling


def make_grid(model: GyroModel, profile: Profile) -> Grid:
    """The grids for a profile: as many whole output samples as its duration holds."""
    fs = model.output.sample_rate.si
    n_out = math.floor(profile.duration() * fs + 1e-9)
    if n_out < 1:
        raise UsageError(
            f"profile '{profile.name}' lasts {profile.duration():g} s, less than one output "
            f"sample at {model.output.sample_rate.text}",
            hint="lengthen its segments",
        )
    return Grid(fs, model.output.oversampling, n_out)


@dataclass(frozen=True)
class _Run:
    """What every axis of one run shares: inputs, grids, modes, temperature, tags."""

    model: GyroModel
    profile: Profile
    unit: UnitParameters
    seed: int
    grid: Grid
    bench: Rendered
    modes_int: ModeSamples
    modes_out: ModeSamples
    cycle: IntArray
    temp_offset: FloatArray
    temp_rate: FloatArray
    warm_up_shape: FloatArray
    on: BoolArray
    t_out: FloatArray
    tags: FloatArray
    temp_meas: FloatArray
    temp_flag: BoolArray
    applied: FloatArray
    segment_start: IntArray


def _windows(
    t: FloatArray, failures: list[Failure], axis: str, kind: str | None = None
) -> list[tuple[Failure, BoolArray]]:
    """Each failure (of a kind, if given) that hits an axis, with its mask on times `t`."""
    masks = []
    for failure in failures:
        if (kind is not None and failure.failure != kind) or failure.axis not in (None, axis):
            continue
        end = np.inf if failure.duration is None else failure.at.si + failure.duration.si
        masks.append((failure, (t >= failure.at.si) & (t < end)))
    return masks


def _segment_start(ids: IntArray) -> IntArray:
    """For each sample, the index of the first sample carrying the same (sorted) id."""
    return np.searchsorted(ids, ids, side="left").astype(np.int64)


def _axis_offsets(
    model: GyroModel, unit: UnitParameters, profile: Profile, axis_index: int, seed: int
) -> tuple[list[tuple[float, float, float, float, float]], FloatArray, FloatArray]:
    """Environment shifts (time, bias, sf, mis_x, mis_y) and switch-on draws (bias, sf)."""
    shifts = []
    labels = []
    if profile.environment is not None and profile.environment.phase == "after":
        labels.append((0.0, profile.environment.label))
    labels += [(step.at.si, step.environment) for step in profile.environment_steps]
    for at, label in labels:
        rng = _stream(seed, unit, "environment", label)
        draws = rng.standard_normal((len(model.axes), 4))[axis_index]
        shifts.append(
            (
                at,
                draws[0] * model.bias.environment_repeatability.si,
                draws[1] * model.scale_factor.environment_repeatability.si,
                draws[2] * model.alignment.environment_repeatability.si,
                draws[3] * model.alignment.environment_repeatability.si,
            )
        )
    rng = _stream(seed, unit, "switch-on", profile.name)
    cycles = rng.standard_normal((64, len(model.axes), 2))[:, axis_index, :]
    switch_bias = cycles[:, 0] * model.bias.switch_on_repeatability.si
    switch_sf = cycles[:, 1] * model.scale_factor.switch_on_repeatability.si
    return shifts, switch_bias, switch_sf


@dataclass(frozen=True)
class _Temperatures:
    """The gyro's temperature on the internal grid and as it reports it on the output grid."""

    offset: FloatArray  # internal temperature minus the reference, K
    rate: FloatArray  # its time derivative, K/s
    measured: FloatArray  # output grid: as measured (bias, noise, quantisation), K
    out_of_range: BoolArray  # output grid: outside the operating range


def _temperatures(
    model: GyroModel,
    profile: Profile,
    unit: UnitParameters,
    seed: int,
    bench: Rendered,
    on: BoolArray,
    grid: Grid,
    tau: float,
) -> _Temperatures:
    """Environment plus self-heating (first-order lag with the warm-up time constant)."""
    m = grid.oversampling
    heat = model.temperature.self_heating.si
    heated_before = heat if profile.start == "measurement" else 0.0
    heating = chain.first_order_lag(heat * on.astype(np.float64), grid.dt, tau, heated_before)
    temp_true = bench.temperature + heating
    temp_rate = bench.temperature_rate
    if heat and grid.n > 1:
        temp_rate = temp_rate + np.gradient(heating, grid.dt)
    rng = _stream(seed, unit, "temperature", profile.name)
    at_samples = temp_true[m - 1 :: m]
    measured = (
        at_samples
        + unit.temperature_measurement_bias
        + rng.standard_normal(grid.n_out) * model.temperature.measurement_noise.si
    )
    quantum = model.temperature.quantisation.si
    if quantum > 0.0:
        measured = np.floor(measured / quantum + 0.5) * quantum
    out_of_range = (at_samples < model.temperature.operating_min.si) | (
        at_samples > model.temperature.operating_max.si
    )
    return _Temperatures(
        temp_true - model.temperature.reference.si, temp_rate, measured, out_of_range
    )


def simulate(
    model: GyroModel, profile: Profile, unit: UnitParameters, seed: int
) -> list[AxisOutput]:
    """Run one unit through one profile: the raw (and filtered) outputs of every axis."""
    grid = make_grid(model, profile)
    dt, m = grid.dt, grid.oversampling
    bench = render(profile, dt, grid.n)
    t_out = (np.arange(grid.n_out, dtype=np.float64) + 1.0) * grid.dt_out

    initial = {"measurement": Mode.MEASUREMENT, "switch-on": Mode.START_UP, "off": Mode.OFF}
    transitions = timeline(
        [(c.at.si, c.command) for c in profile.commands],
        initial=initial[profile.start],
        start_up=model.start_up.start_up_duration.si,
        warm_up=model.start_up.warm_up_duration.si,
        duration=grid.n_out * grid.dt_out,
    )
    modes_int = sample(transitions, bench.t)
    modes_out = sample(transitions, t_out - 1e-9 * grid.dt_out)
    on = modes_int.mode != Mode.OFF
    power_ons = np.array(
        [tr.t for tr in transitions if tr.mode == Mode.START_UP and tr.t == tr.power_on]
    )
    cycle = np.searchsorted(power_ons, bench.t, side="right")
    cycle = np.minimum(cycle, 63)

    warm_up = model.start_up.warm_up_duration.si
    tau = warm_up / 5.0
    temperature = _temperatures(model, profile, unit, seed, bench, on, grid, tau)
    warm_up_shape = np.exp(-modes_int.since_power_on / tau) if tau > 0 else np.zeros(grid.n)

    rng_time = _stream(seed, unit, "timing", profile.name)
    tags = chain.time_tags(
        t_out,
        scale_factor_error=unit.time_tag_scale_factor_error,
        jitter=model.timing.time_tag_jitter.si,
        quantum=model.timing.time_tag_quantisation.si,
        rng=rng_time,
    )
    applied = chain.integrate_and_sample(bench.table_rate, dt, m) / grid.dt_out
    segment_start = _segment_start(modes_out.segment)

    if model.anti_aliasing.enabled:
        cutoff = model.anti_aliasing.cutoff_ratio * model.filter_frequency
        filt = chain.butterworth(model.anti_aliasing.order, cutoff, grid.sample_rate * m)
    run = _Run(
        model,
        profile,
        unit,
        seed,
        grid,
        bench,
        modes_int,
        modes_out,
        cycle,
        temperature.offset,
        temperature.rate,
        warm_up_shape,
        on,
        t_out,
        tags,
        temperature.measured,
        temperature.out_of_range,
        applied,
        segment_start,
    )
    outputs = []
    for index, (axis_model, params) in enumerate(zip(model.axes, unit.axes, strict=True)):
        omega = _sensed_rate(run, index, params)
        omega = omega + _noise(run, params, axis_model.name)
        omega = omega + _stimulation(profile, axis_model.name, bench.t, modes_int.mode)
        omega, over = chain.saturate(omega, model.input_range.si)
        shift = round(model.timing.delay.si / dt)
        omega = chain.delay(omega, shift)
        over = chain.delay(over.astype(np.float64), shift) > 0.5
        saturated = np.asarray(over.reshape(grid.n_out, m).any(axis=1), dtype=np.bool_)

        paths = [("raw", chain.integrate_and_sample(omega, dt, m))]
        if model.anti_aliasing.enabled:
            filtered = chain.anti_alias(omega, *filt)
            paths.append(("filtered", chain.point_sample(filtered, m) * grid.dt_out))
        for path, increments in paths:
            outputs.append(_output(run, axis_model.name, path, increments, params, saturated))
    return outputs


def _sensed_rate(run: _Run, index: int, params: AxisParameters) -> FloatArray:
    """Stages 2-5 for one axis: projection, deadband, scale factor, bias (rad/s)."""
    model, profile, bench = run.model, run.profile, run.bench
    measurement_error = run.unit.temperature_measurement_bias
    shifts, switch_bias, switch_sf = _axis_offsets(model, run.unit, profile, index, run.seed)
    t = bench.t
    nominal = np.array(model.axes[index].direction)
    # Environment shifts are piecewise constant: bias, SF and misalignment change at each step.
    env_bias: FloatArray | float = 0.0
    env_sf: FloatArray | float = 0.0
    mis_x, mis_y = params.misalignment_x, params.misalignment_y
    pieces = [(0, mis_x, mis_y)]  # (first sample, misalignment x, y) of each piece
    for at, d_bias, d_sf, d_x, d_y in sorted(shifts):
        first = int(np.searchsorted(t, at, side="left"))
        step = np.zeros_like(t)
        step[first:] = 1.0
        env_bias = env_bias + d_bias * step
        env_sf = env_sf + d_sf * step
        mis_x, mis_y = mis_x + d_x, mis_y + d_y
        if first <= pieces[-1][0]:
            pieces[-1] = (pieces[-1][0], mis_x, mis_y)
        else:
            pieces.append((first, mis_x, mis_y))
    omega_true = np.empty_like(t)
    ends = [p[0] for p in pieces[1:]] + [t.size]
    for (first, mx, my), end in zip(pieces, ends, strict=True):
        axis = chain.sensing_axis(nominal, mx, my)
        omega_true[first:end] = chain.project(bench.omega_ref[:, first:end], axis)

    omega = chain.deadband(omega_true, model.deadband.width.si, model.deadband.kind)
    eps = chain.scale_factor_error(
        omega,
        error=params.sf_error,
        non_linearity=params.sf_non_linearity,
        asymmetry=params.sf_asymmetry,
        input_range=model.input_range.si,
        thermal=params.sf_temperature_sensitivity * run.temp_offset
        - params.sf_residual_temperature_sensitivity * measurement_error
        + env_sf
        + _per_cycle(switch_sf, run.cycle),
    )
    omega = chain.apply_scale_factor(omega, eps)
    bias = chain.bias_model(
        constant=params.bias - params.bias_residual_temperature_sensitivity * measurement_error,
        temperature_sensitivity=params.bias_temperature_sensitivity,
        temperature_offset=run.temp_offset,
        gradient_sensitivity=params.bias_gradient_sensitivity,
        temperature_rate=run.temp_rate,
        extra=env_bias
        + _per_cycle(switch_bias, run.cycle)
        + params.warm_up_bias * run.warm_up_shape,
    )
    for failure, inside in _windows(t, profile.failures, model.axes[index].name, "degraded"):
        bias = bias + inside * failure.bias_shift.si
    return np.asarray(np.where(run.on, omega + bias, 0.0), dtype=np.float64)


def _per_cycle(values: FloatArray, cycle: IntArray) -> FloatArray | float:
    """The draw of each sample's switch-on cycle (a scalar when there is only one)."""
    if cycle[0] == cycle[-1]:
        return float(values[cycle[0]])
    return np.asarray(values[cycle], dtype=np.float64)


def _noise(run: _Run, params: AxisParameters, axis: str) -> FloatArray:
    """ARW, flicker, RRW and rate ramp on the internal grid; degraded windows scale it."""
    grid, t = run.grid, run.bench.t
    n, dt, m = grid.n, grid.dt, grid.oversampling

    def rng(term: str) -> np.random.Generator:
        return _stream(run.seed, run.unit, term, run.profile.name, axis)

    rate = noise.white_rate(n, dt, abs(params.arw), rng("arw"))
    if params.bias_instability:
        flicker = noise.flicker_rate(grid.n_out, abs(params.bias_instability), rng("flicker"))
        rate += np.repeat(flicker, m)
    rate += noise.random_walk_rate(n, dt, abs(params.rrw), rng("rrw"))
    rate += noise.rate_ramp(t, params.rate_ramp)
    for failure, inside in _windows(t, run.profile.failures, axis, "degraded"):
        rate = np.where(inside, rate * failure.noise_factor, rate)
    return rate


def _stimulation(profile: Profile, axis: str, t: FloatArray, mode: IntArray) -> FloatArray:
    """Stimulation rate (4.12), injected only while the gyro is in test mode."""
    total = np.zeros_like(t)
    for window in profile.stimulation:
        if window.axis not in (None, axis):
            continue
        inside = (t >= window.start.si) & (t < window.start.si + window.duration.si)
        inside &= mode == Mode.TEST
        if window.kind == "sine":
            wave = np.sin(2.0 * math.pi * window.frequency.si * (t - window.start.si))
            total += np.where(inside, window.amplitude.si * wave, 0.0)
        else:
            total += np.where(inside, window.amplitude.si, 0.0)
    return total


def _output(
    run: _Run,
    axis: str,
    path: str,
    increments: FloatArray,
    params: AxisParameters,
    saturated: BoolArray,
) -> AxisOutput:
    """Stages 5-6 for one axis and path: cumulate, quantise, failures, validity."""
    model, grid, modes = run.model, run.grid, run.modes_out
    t_out, segment_start = run.t_out, run.segment_start
    mode = modes.mode
    delivering = np.isin(mode, [int(v) for v in VALID_MODES])
    starting = mode == Mode.START_UP
    if model.start_up.start_up_output == "transient":
        s = modes.since_init / max(model.start_up.start_up_duration.si, 1e-12)
        wobble = model.start_up.start_up_transient.si * np.exp(-3.0 * s) * np.cos(4 * math.pi * s)
        increments = np.where(starting, increments + wobble * grid.dt_out, increments)
        delivering = delivering | starting
    increments = np.where(delivering, increments, 0.0)

    health = np.zeros(grid.n_out, dtype=np.int64)
    health[saturated & delivering] |= int(Health.SATURATION)
    health[run.temp_flag & (mode != Mode.OFF)] |= int(Health.TEMPERATURE)
    frozen = np.zeros(grid.n_out, dtype=bool)
    for failure, window in _windows(t_out - 0.5 * grid.dt_out, run.profile.failures, axis):
        inside = window & (mode != Mode.OFF)
        bits = 0
        if failure.failure == "frozen":
            frozen |= inside
            bits = int(Health.FROZEN)
        elif failure.failure == "degraded":
            bits = int(Health.DEGRADED)
        elif failure.failure == "invalid":
            rng = _stream(run.seed, run.unit, "invalid", run.profile.name, axis, path)
            garbage = rng.uniform(-1.0, 1.0, grid.n_out) * model.input_range.si * grid.dt_out
            increments = np.where(inside, garbage, increments)
            bits = int(Health.INVALID_DATA)
        else:
            bits = sum(int(Health[name]) for name in failure.bits)
        if failure.detected:
            health[inside] |= bits

    cumulated = chain.cumulate(increments, segment_start)
    awn = _stream(run.seed, run.unit, "awn", run.profile.name, axis)  # same for both paths
    cumulated = cumulated + noise.white_angle(grid.n_out, abs(params.awn), awn) * delivering
    lsb = model.output.angle_lsb.si if model.output.angle_lsb is not None else None
    cumulated = noise.quantise_cumulated(cumulated, lsb)
    previous = np.concatenate(([0.0], cumulated[:-1]))
    first = segment_start == np.arange(grid.n_out)
    increments = np.where(first, cumulated, cumulated - previous)
    if frozen.any():
        if model.output.type == "cumulated_increment":
            cumulated = chain.freeze(cumulated, frozen)
            previous = np.concatenate(([0.0], cumulated[:-1]))
            increments = np.where(first, cumulated, cumulated - previous)
        else:
            increments = chain.freeze(increments, frozen)
            cumulated = chain.cumulate(increments, segment_start)
    valid = np.isin(mode, [int(v) for v in VALID_MODES]) & ((health & int(INVALIDATING)) == 0)
    return AxisOutput(
        axis=axis,
        path=path,
        time_tag=run.tags,
        reference_time=t_out,
        increment=increments,
        cumulated=cumulated,
        rate=increments / grid.dt_out,
        valid=valid.astype(np.int8),
        health=health,
        mode=mode.astype(np.int64),
        temperature=run.temp_meas,
        applied_rate=run.applied,
    )
