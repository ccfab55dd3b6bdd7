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
(seed, unit, purpose), so the same seed gives the same records. A record is generated in
chunks of output samples (`simulate_chunks`): every stage either depends on each sample's
time alone or carries its state (filters, running sums, delays, held values, generators)
from one chunk to the next, so a record made in chunks equals one made whole; the 1/f
flicker too, from a filter cascade designed for the record's length.
"""

from __future__ import annotations

import math
import zlib
from collections.abc import Iterator
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from ecssgyro.core.arrays import FloatArray
from ecssgyro.core.errors import UsageError
from ecssgyro.sim import chain, environment, noise
from ecssgyro.sim.ensemble import AxisParameters, UnitParameters, unit_rng
from ecssgyro.sim.modes import (
    DELIVERING_MODES,
    INVALIDATING,
    Health,
    Mode,
    ModeSamples,
    sample,
    timeline,
    valid_modes,
)
from ecssgyro.sim.parameters import GyroModel
from ecssgyro.sim.profiles import Failure, Profile, Rendered, render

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
    """The grids for a profile: as many whole output samples as its duration holds.

    Also where a profile is checked against the model (length, axis names).
    """
    fs = model.output.sample_rate.si
    n_out = math.floor(profile.duration() * fs + 1e-9)
    if n_out < 1:
        raise UsageError(
            f"profile '{profile.name}' lasts {profile.duration():g} s, less than one output "
            f"sample at {model.output.sample_rate.text}",
            hint="lengthen its segments",
        )
    names = [axis.name for axis in model.axes]
    named = [f.axis for f in profile.failures] + [s.axis for s in profile.stimulation]
    for axis in named:
        if axis is not None and axis not in names:
            raise UsageError(
                f"profile '{profile.name}' names axis '{axis}', which model "
                f"'{model.name}' does not have",
                hint=f"its axes are {', '.join(names)}",
            )
    return Grid(fs, model.output.oversampling, n_out)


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
class _Chunk:
    """What every axis of one chunk shares: bench, modes, temperature, tags."""

    first: int  # index of the chunk's first output sample in the record
    bench: Rendered
    modes_int: ModeSamples
    modes_out: ModeSamples
    on: BoolArray
    cycle: IntArray
    temp_offset: FloatArray
    temp_rate: FloatArray
    warm_up_shape: FloatArray
    t_out: FloatArray
    tags: FloatArray
    temp_meas: FloatArray
    temp_flag: BoolArray
    applied: FloatArray
    segment_first: IntArray  # record index of the first sample of each sample's segment


@dataclass
class _Carry:
    """A cumulated angle chain's memory: running sums, last value, held value."""

    counter: chain.Counter = field(default_factory=chain.Counter)
    last: float = 0.0  # last cumulated value, for the differences
    held: float | None = None  # last output value, for frozen outputs

    def cumulate(self, increments: FloatArray, segment_first: IntArray, first: int) -> FloatArray:
        return chain.cumulate(increments, segment_first, first, self.counter)

    def difference(self, cumulated: FloatArray, segment_first: IntArray, first: int) -> FloatArray:
        out = chain.difference(cumulated, segment_first, first, self.last)
        self.last = float(cumulated[-1])
        return out

    def freeze(self, values: FloatArray, frozen: BoolArray) -> FloatArray:
        out = chain.freeze(values, frozen, self.held)
        self.held = float(out[-1])
        return out


@dataclass
class _PathState:
    """State of one output path (raw or filtered) of one axis."""

    awn: np.random.Generator
    words: np.random.Generator
    measured: _Carry = field(default_factory=_Carry)  # the gyro's own counter
    delivered: _Carry = field(default_factory=_Carry)  # what a frozen output delivers


@dataclass
class _AxisState:
    """State of one sensing axis: its generators, running sums and filter memories."""

    arw: np.random.Generator
    rrw: np.random.Generator
    flicker: noise.FlickerGenerator | None
    paths: dict[str, _PathState]
    rrw_last: float = 0.0
    filter_state: FloatArray | None = None
    delay_history: FloatArray | None = None
    over_history: BoolArray | None = None


class _Runner:
    """One unit through one profile, chunk after chunk."""

    def __init__(self, model: GyroModel, profile: Profile, unit: UnitParameters, seed: int):
        self.model, self.profile, self.unit, self.seed = model, profile, unit, seed
        self.grid = grid = make_grid(model, profile)
        initial = {"measurement": Mode.MEASUREMENT, "switch-on": Mode.START_UP, "off": Mode.OFF}
        self.transitions = timeline(
            [(c.at.si, c.command) for c in profile.commands],
            initial=initial[profile.start],
            start_up=model.start_up.start_up_duration.si,
            warm_up=model.start_up.warm_up_duration.si,
            duration=grid.n_out * grid.dt_out,
        )
        self.power_ons = np.array(
            [tr.t for tr in self.transitions if tr.mode == Mode.START_UP and tr.t == tr.power_on]
        )
        self.tau = model.start_up.warm_up_duration.si / 5.0
        heat = model.temperature.self_heating.si
        self.heating = heat if profile.start == "measurement" else 0.0
        self.temperature_rng = _stream(seed, unit, "temperature", profile.name)
        self.timing_rng = _stream(seed, unit, "timing", profile.name)
        self.offsets = [
            _axis_offsets(model, unit, profile, index, seed) for index in range(len(model.axes))
        ]
        self.filter = None
        if model.anti_aliasing.enabled:
            cutoff = model.anti_aliasing.cutoff_ratio * model.filter_frequency
            self.filter = chain.butterworth(
                model.anti_aliasing.order, cutoff, grid.sample_rate * grid.oversampling
            )
        self.gravity = environment.needs_gravity(unit)
        self.mounting = environment.mounting_error(
            profile, _stream(seed, unit, "cube", profile.name)
        )
        self.shift = round(model.timing.delay.si / grid.dt)
        paths = ["raw", "filtered"] if self.filter is not None else ["raw"]
        self.axes: list[_AxisState] = []
        for axis, params in zip(model.axes, unit.axes, strict=True):
            names = (profile.name, axis.name)
            flicker = None
            if params.bias_instability:
                flicker = noise.FlickerGenerator.for_record(
                    grid.n_out,
                    abs(params.bias_instability),
                    _stream(seed, unit, "flicker", *names),
                )
            self.axes.append(
                _AxisState(
                    arw=_stream(seed, unit, "arw", *names),
                    rrw=_stream(seed, unit, "rrw", *names),
                    flicker=flicker,
                    paths={
                        path: _PathState(
                            awn=_stream(seed, unit, "awn", *names),  # same for both paths
                            words=_stream(seed, unit, "invalid", *names, path),
                        )
                        for path in paths
                    },
                )
            )
        # record index of the first output sample of each (re)initialisation segment, by the
        # index of the transition that opens it (0 for a record that starts running)
        self.segment_lookup = np.array(
            [
                self._first_output_at(tr.t) if tr.mode == Mode.START_UP else 0
                for tr in self.transitions
            ],
            dtype=np.int64,
        )

    def _first_output_at(self, t: float) -> int:
        """The first output sample whose (slightly early) reading time is at or after t."""
        dt_out = self.grid.dt_out
        k = max(0, math.floor(t / dt_out) - 2)
        while (k + 1.0) * dt_out - 1e-9 * dt_out < t:
            k += 1
        return k

    def chunk(self, first: int, count: int) -> list[AxisOutput]:
        """Output samples first ... first + count - 1 of every axis and path."""
        model, grid = self.model, self.grid
        m, dt = grid.oversampling, grid.dt
        bench = render(self.profile, dt, count * m, first * m, gravity=self.gravity)
        if self.mounting is not None:
            bench = environment.remount(bench, self.mounting)
        t_out = (np.arange(first, first + count, dtype=np.float64) + 1.0) * grid.dt_out
        modes_int = sample(self.transitions, bench.t)
        modes_out = sample(self.transitions, t_out - 1e-9 * grid.dt_out)
        on = modes_int.mode != Mode.OFF
        cycle = np.minimum(np.searchsorted(self.power_ons, bench.t, side="right"), 63)
        offset, rate, measured, flag = self._temperatures(bench, on, count)
        warm_up_shape = (
            np.exp(-modes_int.since_power_on / self.tau) if self.tau > 0 else np.zeros(bench.t.size)
        )
        tags = chain.time_tags(
            t_out,
            scale_factor_error=self.unit.time_tag_scale_factor_error,
            jitter=model.timing.time_tag_jitter.si,
            quantum=model.timing.time_tag_quantisation.si,
            rng=self.timing_rng,
        )
        segment_first = self.segment_lookup[modes_out.segment]
        shared = _Chunk(
            first=first,
            bench=bench,
            modes_int=modes_int,
            modes_out=modes_out,
            on=on,
            cycle=cycle,
            temp_offset=offset,
            temp_rate=rate,
            warm_up_shape=warm_up_shape,
            t_out=t_out,
            tags=tags,
            temp_meas=measured,
            temp_flag=flag,
            applied=chain.integrate_and_sample(bench.table_rate, dt, m) / grid.dt_out,
            segment_first=segment_first,
        )
        outputs = []
        for index, (axis_model, params) in enumerate(zip(model.axes, self.unit.axes, strict=True)):
            state = self.axes[index]
            omega = _sensed_rate(self, shared, index, params)
            omega = omega + self._noise(shared, state, params, axis_model.name)
            omega = omega + _stimulation(self.profile, axis_model.name, bench.t, modes_int.mode)
            omega, over = chain.saturate(omega, model.input_range.si)
            omega, state.delay_history = chain.delay(omega, self.shift, state.delay_history)
            over, state.over_history = chain.delay(over, self.shift, state.over_history)
            saturated = np.asarray(over.reshape(count, m).any(axis=1), dtype=np.bool_)
            paths = [("raw", chain.integrate_and_sample(omega, dt, m))]
            if self.filter is not None:
                filtered, state.filter_state = chain.anti_alias(
                    omega, *self.filter, state.filter_state
                )
                paths.append(("filtered", chain.point_sample(filtered, m) * grid.dt_out))
            for path, increments in paths:
                outputs.append(
                    _output(
                        self,
                        shared,
                        state.paths[path],
                        axis_model.name,
                        path,
                        increments,
                        params,
                        saturated,
                    )
                )
        return outputs

    def _temperatures(
        self, bench: Rendered, on: BoolArray, count: int
    ) -> tuple[FloatArray, FloatArray, FloatArray, BoolArray]:
        """Environment plus self-heating (first-order lag with the warm-up time constant)."""
        model, m = self.model, self.grid.oversampling
        heat = model.temperature.self_heating.si
        target = heat * on.astype(np.float64)
        heating = chain.first_order_lag(target, self.grid.dt, self.tau, self.heating)
        if heating.size:
            self.heating = float(heating[-1])
        temp_true = bench.temperature + heating
        temp_rate = bench.temperature_rate
        if heat and self.tau > 0:
            temp_rate = temp_rate + (target - heating) / self.tau
        at_samples = temp_true[m - 1 :: m]
        measured = (
            at_samples
            + self.unit.temperature_measurement_bias
            + self.temperature_rng.standard_normal(count) * model.temperature.measurement_noise.si
        )
        quantum = model.temperature.quantisation.si
        if quantum > 0.0:
            measured = np.floor(measured / quantum + 0.5) * quantum
        flag = (at_samples < model.temperature.operating_min.si) | (
            at_samples > model.temperature.operating_max.si
        )
        return temp_true - model.temperature.reference.si, temp_rate, measured, flag

    def _noise(
        self, chunk: _Chunk, state: _AxisState, params: AxisParameters, axis: str
    ) -> FloatArray:
        """ARW, flicker, RRW and rate ramp on the internal grid; degraded windows scale it."""
        t, dt, m = chunk.bench.t, self.grid.dt, self.grid.oversampling
        n = t.size
        rate = noise.white_rate(n, dt, abs(params.arw), state.arw)
        if state.flicker is not None:
            rate += np.repeat(state.flicker.next(n // m), m)
        if params.rrw:
            steps = state.rrw.standard_normal(n) * (abs(params.rrw) * math.sqrt(dt))
            walk = np.cumsum(np.concatenate(([state.rrw_last], steps)))[1:]
            state.rrw_last = float(walk[-1])
            rate += walk
        rate += noise.rate_ramp(t, params.rate_ramp)
        for failure, inside in _windows(t, self.profile.failures, axis, "degraded"):
            rate = np.where(inside, rate * failure.noise_factor, rate)
        return rate


def simulate_chunks(
    model: GyroModel,
    profile: Profile,
    unit: UnitParameters,
    seed: int,
    chunk: int = 1 << 18,
) -> Iterator[list[AxisOutput]]:
    """The outputs of every axis and path, `chunk` output samples at a time."""
    if chunk < 1:
        raise UsageError(f"chunk of {chunk} samples", hint="at least one sample per chunk")
    runner = _Runner(model, profile, unit, seed)
    for first in range(0, runner.grid.n_out, chunk):
        yield runner.chunk(first, min(chunk, runner.grid.n_out - first))


def simulate(
    model: GyroModel,
    profile: Profile,
    unit: UnitParameters,
    seed: int,
    chunk: int | None = None,
) -> list[AxisOutput]:
    """Run one unit through one profile: the raw (and filtered) outputs of every axis.

    The record is made in one chunk unless `chunk` (output samples) is given; the result
    does not depend on it.
    """
    size = chunk if chunk is not None else make_grid(model, profile).n_out
    parts = list(simulate_chunks(model, profile, unit, seed, size))
    if len(parts) == 1:
        return parts[0]
    return [join_outputs([part[i] for part in parts]) for i in range(len(parts[0]))]


def join_outputs(parts: list[AxisOutput]) -> AxisOutput:
    """Consecutive chunks of one axis and path as one output."""
    first = parts[0]
    arrays = {
        name: np.concatenate([getattr(part, name) for part in parts])
        for name in (
            "time_tag",
            "reference_time",
            "increment",
            "cumulated",
            "rate",
            "valid",
            "health",
            "mode",
            "temperature",
            "applied_rate",
        )
    }
    return AxisOutput(axis=first.axis, path=first.path, **arrays)


def _sensed_rate(run: _Runner, chunk: _Chunk, index: int, params: AxisParameters) -> FloatArray:
    """Stages 2-5 for one axis: projection, deadband, scale factor, bias (rad/s)."""
    model, profile, bench = run.model, run.profile, chunk.bench
    measurement_error = run.unit.temperature_measurement_bias
    shifts, switch_bias, switch_sf = run.offsets[index]
    t = bench.t
    nominal = np.array(model.axes[index].direction)
    # Environment shifts are piecewise constant: bias, SF and misalignment change at each step.
    env_bias: FloatArray | float = 0.0
    env_sf: FloatArray | float = 0.0
    mis_x, mis_y = environment.aged_misalignment(params, profile)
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

    omega_true = omega_true + _thermal_misalignment(nominal, params, bench.omega_ref, chunk)
    omega = chain.deadband(omega_true, model.deadband.width.si, model.deadband.kind)
    eps = chain.scale_factor_error(
        omega,
        error=params.sf_error,
        non_linearity=params.sf_non_linearity,
        asymmetry=params.sf_asymmetry,
        input_range=model.input_range.si,
        thermal=params.sf_temperature_sensitivity * chunk.temp_offset
        - params.sf_residual_temperature_sensitivity * measurement_error
        + env_sf
        + _per_cycle(switch_sf, chunk.cycle),
    )
    omega = chain.apply_scale_factor(omega, eps)
    bias = chain.bias_model(
        constant=params.bias - params.bias_residual_temperature_sensitivity * measurement_error,
        temperature_sensitivity=params.bias_temperature_sensitivity,
        temperature_offset=chunk.temp_offset,
        gradient_sensitivity=params.bias_gradient_sensitivity,
        temperature_rate=chunk.temp_rate,
        extra=env_bias
        + _per_cycle(switch_bias, chunk.cycle)
        + params.warm_up_bias * chunk.warm_up_shape,
    )
    if params.has_environment_terms():
        bias = bias + environment.environment_bias(params, profile, bench)
    for failure, inside in _windows(t, profile.failures, model.axes[index].name, "degraded"):
        bias = bias + inside * failure.bias_shift.si
    return np.asarray(np.where(chunk.on, omega + bias, 0.0), dtype=np.float64)


def _thermal_misalignment(
    nominal: FloatArray, params: AxisParameters, omega_ref: FloatArray, chunk: _Chunk
) -> FloatArray | float:
    """Rate the thermal tilt of the sensing axis adds (5.4.5.2.5), to first order: the
    projections grow by k (T - Tref), which adds k_x (x . omega) + k_y (y . omega)."""
    kx, ky = params.misalignment_temperature_x, params.misalignment_temperature_y
    if not (kx or ky):
        return 0.0
    x, y = chain.srf_basis(nominal)
    tilt = kx * x + ky * y
    return chain.project(omega_ref, tilt) * chunk.temp_offset


def _per_cycle(values: FloatArray, cycle: IntArray) -> FloatArray | float:
    """The draw of each sample's switch-on cycle (a scalar when there is only one)."""
    if cycle[0] == cycle[-1]:
        return float(values[cycle[0]])
    return np.asarray(values[cycle], dtype=np.float64)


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
    run: _Runner,
    chunk: _Chunk,
    state: _PathState,
    axis: str,
    path: str,
    increments: FloatArray,
    params: AxisParameters,
    saturated: BoolArray,
) -> AxisOutput:
    """Stages 5-6 for one axis and path: cumulate, quantise, failures, validity."""
    model, grid, modes = run.model, run.grid, chunk.modes_out
    t_out, segment_first, first = chunk.t_out, chunk.segment_first, chunk.first
    count = t_out.size
    mode = modes.mode
    delivering = np.isin(mode, [int(v) for v in DELIVERING_MODES])
    starting = mode == Mode.START_UP
    if model.start_up.start_up_output == "transient":
        s = modes.since_init / max(model.start_up.start_up_duration.si, 1e-12)
        wobble = model.start_up.start_up_transient.si * np.exp(-3.0 * s) * np.cos(4 * math.pi * s)
        increments = np.where(starting, increments + wobble * grid.dt_out, increments)
        delivering = delivering | starting
    increments = np.where(delivering, increments, 0.0)

    health = np.zeros(count, dtype=np.int64)
    health[saturated & delivering] |= int(Health.SATURATION)
    health[chunk.temp_flag & (mode != Mode.OFF)] |= int(Health.TEMPERATURE)
    failures = _windows(t_out - 0.5 * grid.dt_out, run.profile.failures, axis)
    kinds = {failure.failure for failure, _ in failures}
    frozen = np.zeros(count, dtype=bool)
    corrupted = np.zeros(count, dtype=bool)
    # corrupted output words; drawn every chunk so that chunks do not change the draws
    words = (
        state.words.uniform(-1.0, 1.0, count) * model.input_range.si * grid.dt_out
        if "invalid" in kinds
        else np.zeros(count)
    )
    for failure, window in failures:
        inside = window & (mode != Mode.OFF)
        bits = 0
        if failure.failure == "frozen":
            frozen |= inside
            bits = int(Health.FROZEN)
        elif failure.failure == "degraded":
            bits = int(Health.DEGRADED)
        elif failure.failure == "invalid":
            corrupted |= inside  # the gyro's internal counter is not affected
            bits = int(Health.INVALID_DATA)
        else:
            bits = sum(int(Health[name]) for name in failure.bits)
        if failure.detected:
            health[inside] |= bits

    cumulated = state.measured.cumulate(increments, segment_first, first)
    awn = noise.white_angle(count, abs(params.awn), state.awn)
    cumulated = cumulated + awn * delivering
    lsb = model.output.angle_lsb.si if model.output.angle_lsb is not None else None
    cumulated = noise.quantise_cumulated(cumulated, lsb)
    increments = state.measured.difference(cumulated, segment_first, first)
    if "frozen" in kinds:
        out = state.delivered
        if model.output.type == "cumulated_increment":
            cumulated = out.freeze(cumulated, frozen)
            increments = out.difference(cumulated, segment_first, first)
        else:
            increments = out.freeze(increments, frozen)
            cumulated = out.cumulate(increments, segment_first, first)
    if "invalid" in kinds:
        increments = np.where(corrupted, words, increments)
        cumulated = np.where(corrupted, cumulated + words, cumulated)
    valid_in = [int(v) for v in valid_modes(model.start_up.test_output_valid)]
    valid = np.isin(mode, valid_in) & ((health & int(INVALIDATING)) == 0)
    return AxisOutput(
        axis=axis,
        path=path,
        time_tag=chunk.tags,
        reference_time=t_out,
        increment=increments,
        cumulated=cumulated,
        rate=increments / grid.dt_out,
        valid=valid.astype(np.int8),
        health=health,
        mode=mode.astype(np.int64),
        temperature=chunk.temp_meas,
        applied_rate=chunk.applied,
    )
