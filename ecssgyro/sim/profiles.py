"""Input profiles (YAML): what the test bench does to the gyro during one record.

A profile is a sequence of motion segments (static positions, motion-table rates over whole
revolutions, rate steps, sinusoids, sweeps), an environmental temperature history (plateaus
and ramps), timed commands (switch-on/off, reset, test and programmable modes), failure
injections, environment steps (before/after vibration, thermal vacuum ...) and stimulation
windows (4.12). `render` turns it into SI arrays on the simulator's internal time grid.

Orientation: the gyro reference frame (MRF or ARF) is mounted on the motion table; at table
angle zero the table frame is the local East-North-Up frame, and ``orientation`` says where
the reference frame's X and Z axes point then (``east``, ``north``, ``up``, their opposites,
or a vector in ENU). The table turns about ``table_axis`` (default ``up``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Annotated, Literal

import numpy as np
import numpy.typing as npt
import scipy.special
from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from ecssgyro.core.arrays import FloatArray
from ecssgyro.core.constants import EARTH_RATE, STANDARD_GRAVITY
from ecssgyro.core.frames import NAMED_DIRECTIONS, DirectionName
from ecssgyro.core.quantities import (
    AccelQ,
    AngleQ,
    Dimension,
    FrequencyQ,
    Quantity,
    RateQ,
    TemperatureQ,
    TempRateQ,
    TimeQ,
)
from ecssgyro.data.campaign import Role
from ecssgyro.sim.chain import earth_rate_enu, rotate_about, transform
from ecssgyro.sim.modes import Health
from ecssgyro.sim.parameters import unit_vector
from ecssgyro.sim.quantities import Q, qdef

Direction = DirectionName | tuple[float, float, float]
FluxQ = Annotated[Quantity, Dimension("magnetic flux density")]
SpecificForceQ = Annotated[Quantity, Dimension("acceleration")]


def direction_vector(direction: Direction) -> FloatArray:
    """A named direction or a vector in ENU, as a unit vector."""
    vector = np.array(
        NAMED_DIRECTIONS[direction] if isinstance(direction, str) else direction, float
    )
    norm = float(np.linalg.norm(vector))
    if norm == 0.0:
        raise ValueError("a direction is the zero vector")
    return vector / norm


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, validate_default=True)


class Orientation(_Strict):
    """Where the reference frame's X and Z axes point in ENU at table angle zero."""

    x: Direction = Field("east", description="Direction of the reference frame's X axis.")
    z: Direction = Field("up", description="Direction of the reference frame's Z axis.")

    @model_validator(mode="after")
    def _orthogonal(self) -> Orientation:
        if abs(float(direction_vector(self.x) @ direction_vector(self.z))) > 1e-6:
            raise ValueError("orientation: x and z are not perpendicular")
        return self

    def matrix(self) -> FloatArray:
        """Columns: the reference frame's X, Y, Z axes in ENU (reference -> ENU)."""
        x, z = direction_vector(self.x), direction_vector(self.z)
        return np.column_stack((x, np.cross(z, x), z))


class VibrationLine(_Strict):
    """One line of a micro-vibration spectrum: a sinusoidal acceleration."""

    frequency: FrequencyQ = Field(description="Frequency of the line.")
    amplitude: SpecificForceQ = Field(description="Acceleration amplitude (peak).")


class MicroVibration(_Strict):
    """A micro-vibration environment (5.4.2.2.6c): spectral lines of linear acceleration
    along one direction of the reference frame, as a reaction wheel's harmonics are."""

    label: str = Field(description="Name of the environment, as the requirement names it.")
    direction: tuple[float, float, float] = Field(
        description="Direction of the acceleration in the reference frame; normalised."
    )
    lines: list[VibrationLine] = Field(min_length=1, description="The spectral lines.")

    @field_validator("direction")
    @classmethod
    def _unit(cls, value: tuple[float, float, float]) -> tuple[float, float, float]:
        return unit_vector(value, "the micro-vibration direction")

    def mean_square(self) -> float:
        """Mean square acceleration, (m/s^2)^2: half the squared amplitude of each line."""
        return sum(0.5 * line.amplitude.si**2 for line in self.lines)

    def rms(self) -> float:
        """Root mean square acceleration, m/s^2."""
        return math.sqrt(self.mean_square())


class _Segment(_Strict):
    orientation: Orientation | None = Field(
        None, description="Mounting for this segment; default: the previous segment's."
    )
    table_axis: Direction = Field("up", description="Motion table rotation axis in ENU.")
    magnetic_field: tuple[FluxQ, FluxQ, FluxQ] | None = Field(
        None,
        description="Flux density a Helmholtz coil applies during the segment, along the "
        "reference frame's X, Y and Z (e.g. [0.5 mT, 0 mT, 0 mT]); none: no field.",
    )
    microvibration: MicroVibration | None = Field(
        None, description="Micro-vibration applied during the segment; none: quiet."
    )

    @field_validator("magnetic_field", mode="before")
    @classmethod
    def _three_components(cls, value: object) -> object:
        if isinstance(value, list | tuple) and len(value) != 3:
            raise ValueError(
                f"magnetic_field has {len(value)} component(s); give X, Y and Z of the "
                "reference frame, e.g. [1 mT, 0 mT, 0 mT]"
            )
        return value


class Static(_Segment):
    """The table at rest for a duration (static test at the site, with Earth rate only)."""

    kind: Literal["static"] = Field(description="Segment kind.")
    duration: TimeQ = Field(description="How long.")


class ConstantRate(_Segment):
    """A constant table rate over whole revolutions, or for a duration."""

    kind: Literal["rate"] = Field(description="Segment kind.")
    rate: RateQ = Field(description="Table rate, positive about table_axis.")
    revolutions: float | None = Field(None, gt=0, description="Whole revolutions to turn.")
    duration: TimeQ | None = Field(None, description="Duration, when not in revolutions.")

    @model_validator(mode="after")
    def _one_length(self) -> ConstantRate:
        if (self.revolutions is None) == (self.duration is None):
            raise ValueError("give either revolutions or duration")
        if self.revolutions is not None and self.rate.si == 0.0:
            raise ValueError("revolutions need a non-zero rate")
        return self

    def length(self) -> float:
        if self.duration is not None:
            return self.duration.si
        assert self.revolutions is not None
        return self.revolutions * 2.0 * math.pi / abs(self.rate.si)


class Steps(_Segment):
    """Rate steps, each over whole revolutions, optionally with rests between them."""

    kind: Literal["steps"] = Field(description="Segment kind.")
    rates: list[RateQ] = Field(min_length=1, description="Table rates, in order.")
    revolutions: float = Field(1.0, gt=0, description="Whole revolutions at each rate.")
    rest: TimeQ = Field(
        default_factory=qdef("time", "0 s"), description="Rest at zero rate after each step."
    )

    @field_validator("rates")
    @classmethod
    def _nonzero(cls, rates: list[Q]) -> list[Q]:
        if any(rate.si == 0.0 for rate in rates):
            raise ValueError("a step rate is zero; use a static segment for rest")
        return rates


class Sine(_Segment):
    """A sinusoidal table rate: amplitude sin(2 pi f t), t from the segment start."""

    kind: Literal["sine"] = Field(description="Segment kind.")
    amplitude: RateQ = Field(description="Rate amplitude.")
    frequency: FrequencyQ = Field(description="Frequency.")
    duration: TimeQ = Field(description="How long.")


class Sweep(_Segment):
    """A linear frequency sweep of the table rate from f_start to f_stop."""

    kind: Literal["sweep"] = Field(description="Segment kind.")
    amplitude: RateQ = Field(description="Rate amplitude.")
    f_start: FrequencyQ = Field(description="Start frequency.")
    f_stop: FrequencyQ = Field(description="Stop frequency.")
    duration: TimeQ = Field(description="How long.")


class Ramp(_Segment):
    """A rate ramp: constant angular acceleration from rate_start for a duration."""

    kind: Literal["ramp"] = Field(description="Segment kind.")
    rate_start: RateQ = Field(description="Rate at the start.")
    acceleration: AccelQ = Field(description="Angular acceleration.")
    duration: TimeQ = Field(description="How long.")


Segment = Annotated[
    Static | ConstantRate | Steps | Sine | Sweep | Ramp, Field(discriminator="kind")
]


class Plateau(_Strict):
    """Hold a temperature for a duration."""

    plateau: TemperatureQ = Field(description="Temperature to hold (reached at once).")
    duration: TimeQ = Field(description="How long.")


class ThermalRamp(_Strict):
    """Ramp the temperature at a constant rate up or down to a target."""

    ramp_to: TemperatureQ = Field(description="Target temperature.")
    rate: TempRateQ = Field(description="Rate of change, its sign ignored.")


class Command(_Strict):
    """A timed command to the gyro (4.2)."""

    at: TimeQ = Field(description="Time from the record start.")
    command: Literal["power_on", "power_off", "reset", "test", "programmable", "measurement"] = (
        Field(description="The command.")
    )


class Failure(_Strict):
    """A functional failure injected at a time (5.5f14, 4.8)."""

    at: TimeQ = Field(description="Start time.")
    failure: Literal["frozen", "degraded", "invalid", "health"] = Field(
        description="frozen outputs, degraded performance, invalid data or a health bit."
    )
    duration: TimeQ | None = Field(None, description="How long; default: to the end.")
    axis: str | None = Field(None, description="Axis affected; default: all.")
    detected: bool = Field(True, description="Whether the health status reports it.")
    noise_factor: float = Field(10.0, ge=0, description="degraded: multiplier of the noise.")
    bias_shift: RateQ = Field(
        default_factory=qdef("angular rate", "0 deg/h"), description="degraded: bias jump."
    )
    bits: list[str] = Field(
        default_factory=lambda: ["DETECTOR"],
        description="health: names of the health bits set (see ecssgyro.sim.modes.Health).",
    )

    @field_validator("bits")
    @classmethod
    def _known_bits(cls, bits: list[str]) -> list[str]:
        known = [flag.name for flag in Health]
        for bit in bits:
            if bit not in known:
                raise ValueError(f"unknown health bit '{bit}'; known: {', '.join(map(str, known))}")
        return bits


class EnvironmentStep(_Strict):
    """An environmental exposure (vibration, shock, thermal vacuum, irradiation) at a time."""

    at: TimeQ = Field(description="Time of the step.")
    environment: str = Field(description="Label, e.g. 'vibration'.")


class Stimulation(_Strict):
    """Electrical stimulation (4.12): a rate profile injected while in test mode."""

    start: TimeQ = Field(description="Start time.")
    duration: TimeQ = Field(description="How long.")
    kind: Literal["constant", "sine"] = Field("constant", description="Waveform.")
    amplitude: RateQ = Field(description="Injected rate (amplitude for a sine).")
    frequency: FrequencyQ = Field(
        default_factory=qdef("frequency", "1 Hz"), description="Sine frequency."
    )
    axis: str | None = Field(None, description="Axis stimulated; default: all.")


class Site(_Strict):
    """The test site (5.2g)."""

    name: str = Field("test site", description="Site name.")
    latitude: AngleQ = Field(description="Geodetic latitude.")
    earth_rate: RateQ = Field(
        default_factory=qdef("angular rate", f"{EARTH_RATE} rad/s"), description="Earth rate."
    )


class EnvironmentPhase(_Strict):
    """Whether this record is before or after an environmental test (5.4.2.2.3)."""

    label: str = Field(description="Environment label, e.g. 'vibration'.")
    phase: Literal["before", "after"] = Field(description="Before or after the exposure.")


class ReferenceCube(_Strict):
    """How well the bench knows the unit's mounting: the alignment measurement sights the
    unit's reference cube (theodolite or autocollimator) to give the frame the campaign
    declares, with an error of its own (5.4.5.2.2)."""

    measurement_error: AngleQ = Field(
        description="1-sigma error of the cube measurement about each axis: the true mounting "
        "differs from the declared one by a small rotation drawn for each record."
    )


class Profile(_Strict):
    """One record's test conditions."""

    name: str = Field(description="Profile name; used in record file names.")
    role: Role = Field(description="What the record serves to verify (its campaign role).")
    description: str = Field("", description="Free text.")
    site: Site = Field(description="Test site.")
    start: Literal["measurement", "switch-on", "off"] = Field(
        "measurement",
        description="measurement: on and warmed up before the record; switch-on: powered "
        "at t = 0; off: off until a power_on command.",
    )
    orientation: Orientation = Field(
        default_factory=Orientation, description="Initial mounting on the table."
    )
    segments: list[Segment] = Field(min_length=1, description="Motion, in order.")
    temperature: TemperatureQ = Field(
        default_factory=qdef("temperature", "20 degC"), description="Initial temperature."
    )
    thermal: list[Plateau | ThermalRamp] = Field(
        default_factory=list, description="Temperature history after the start; then held."
    )
    commands: list[Command] = Field(default_factory=list, description="Timed commands.")
    failures: list[Failure] = Field(default_factory=list, description="Failure injections.")
    environment_steps: list[EnvironmentStep] = Field(
        default_factory=list, description="Environment exposures during the record."
    )
    environment: EnvironmentPhase | None = Field(
        None, description="Before/after an environmental test; 'after' applies its shifts."
    )
    stimulation: list[Stimulation] = Field(
        default_factory=list, description="Stimulation windows (active in test mode only)."
    )
    elapsed: TimeQ | None = Field(
        None,
        description="When the record starts, counted from the campaign start (e.g. '30 day'): "
        "dates the estimates of a stability over a period (5.4.2.3.2f, 5.4.4.3l, 5.4.5.3d).",
    )
    reference_cube: ReferenceCube | None = Field(
        None,
        description="The mounting is measured on the unit's reference cube, with an error; "
        "none: the declared mounting is exact.",
    )

    def duration(self) -> float:
        """Total length of the motion segments, s."""
        return sum(segment_length(segment) for segment in self.segments)


def segment_length(segment: Static | ConstantRate | Steps | Sine | Sweep | Ramp) -> float:
    """Length of one motion segment in seconds."""
    if isinstance(segment, ConstantRate):
        return segment.length()
    if isinstance(segment, Steps):
        turn = 2.0 * math.pi * segment.revolutions
        return sum(turn / abs(rate.si) + segment.rest.si for rate in segment.rates)
    return segment.duration.si


@dataclass(frozen=True)
class Rendered:
    """A profile on a time grid: what the bench applies, in SI units."""

    t: FloatArray  # sample mid-times, s
    omega_ref: FloatArray  # (3, n) inertial rate in the reference frame, rad/s
    table_rate: FloatArray  # table rate about its axis, rad/s
    temperature: FloatArray  # environment temperature, K
    temperature_rate: FloatArray  # its time derivative, K/s
    segment_index: npt.NDArray[np.int64]  # motion segment of each sample
    specific_force: FloatArray | None = None  # (3, n) gravity reaction in the reference frame


def _table_rate(
    segment: Static | ConstantRate | Steps | Sine | Sweep | Ramp, tau: FloatArray
) -> FloatArray:
    """Table rate at times `tau` from the segment start."""
    if isinstance(segment, Static):
        return np.zeros_like(tau)
    if isinstance(segment, ConstantRate):
        return np.full_like(tau, segment.rate.si)
    if isinstance(segment, Steps):
        rate = np.zeros_like(tau)
        start = 0.0
        for step in segment.rates:
            turning = 2.0 * math.pi * segment.revolutions / abs(step.si)
            rate[(tau >= start) & (tau < start + turning)] = step.si
            start += turning + segment.rest.si
        return rate
    if isinstance(segment, Sine):
        return segment.amplitude.si * np.sin(2.0 * math.pi * segment.frequency.si * tau)
    if isinstance(segment, Sweep):
        f0, f1, length = segment.f_start.si, segment.f_stop.si, segment.duration.si
        phase = 2.0 * math.pi * (f0 * tau + 0.5 * (f1 - f0) * tau * tau / length)
        return segment.amplitude.si * np.sin(phase)
    return segment.rate_start.si + segment.acceleration.si * tau


def temperature_history(profile: Profile, t: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Environment temperature and its rate at times `t`: plateaus and ramps, then held."""
    knots_t, knots_T = [0.0], [profile.temperature.si]
    for step in profile.thermal:
        if isinstance(step, Plateau):
            knots_t += [knots_t[-1], knots_t[-1] + step.duration.si]
            knots_T += [step.plateau.si, step.plateau.si]
        else:
            rate = abs(step.rate.si)
            if rate == 0.0:
                raise ValueError("a thermal ramp has a zero rate")
            knots_t.append(knots_t[-1] + abs(step.ramp_to.si - knots_T[-1]) / rate)
            knots_T.append(step.ramp_to.si)
    kt, kT = np.array(knots_t), np.array(knots_T)
    temperature = np.interp(t, kt, kT)
    slopes = np.zeros(kt.size + 1)
    span = np.diff(kt)
    with np.errstate(divide="ignore", invalid="ignore"):
        slopes[1:-1] = np.where(span > 0, np.diff(kT) / np.where(span > 0, span, 1.0), 0.0)
    return temperature, slopes[np.searchsorted(kt, t, side="right")]


def _table_angle(
    segment: Static | ConstantRate | Steps | Sine | Sweep | Ramp, tau: FloatArray
) -> FloatArray:
    """Angle the table has turned at times `tau` from the segment start, in closed form.

    Closed forms (no running sum) make every sample's angle independent of how the record
    is cut into chunks.
    """
    if isinstance(segment, Static):
        return np.zeros_like(tau)
    if isinstance(segment, ConstantRate):
        return segment.rate.si * tau
    if isinstance(segment, Steps):
        angle = np.zeros_like(tau)
        start = 0.0
        for step in segment.rates:
            turning = 2.0 * math.pi * segment.revolutions / abs(step.si)
            angle += step.si * np.clip(tau - start, 0.0, turning)
            start += turning + segment.rest.si
        return angle
    if isinstance(segment, Sine):
        w = 2.0 * math.pi * segment.frequency.si
        return segment.amplitude.si / w * (1.0 - np.cos(w * tau))
    if isinstance(segment, Sweep):
        return _sweep_angle(segment, tau)
    return segment.rate_start.si * tau + 0.5 * segment.acceleration.si * tau * tau


def _sweep_angle(segment: Sweep, tau: FloatArray) -> FloatArray:
    """Integral of A sin(2 pi (f0 s + k s^2 / 2)) from 0 to tau, by Fresnel integrals."""
    f0, f1, length = segment.f_start.si, segment.f_stop.si, segment.duration.si
    amplitude = segment.amplitude.si
    k = (f1 - f0) / length
    if abs(k) * length < 1e-12 * max(f0, 1e-300):  # no sweep: a plain sine
        w = 2.0 * math.pi * f0
        return amplitude / w * (1.0 - np.cos(w * tau))
    # phase = pi k (s + f0/k)^2 - c with c = pi f0^2 / k; v = (s + f0/k) sqrt(2 |k|)
    c = math.pi * f0 * f0 / k
    scale = math.sqrt(2.0 * abs(k))
    s_hi, c_hi = scipy.special.fresnel((tau + f0 / k) * scale)
    s_lo, c_lo = scipy.special.fresnel(np.array([f0 / k * scale]))
    s_int, c_int = s_hi - s_lo[0], c_hi - c_lo[0]
    if k > 0:
        integral = (math.cos(c) * s_int - math.sin(c) * c_int) / scale
    else:
        integral = -(math.cos(c) * s_int + math.sin(c) * c_int) / scale
    return np.asarray(amplitude * integral, dtype=np.float64)


def render(
    profile: Profile, dt: float, n: int, first: int = 0, *, gravity: bool = False
) -> Rendered:
    """The profile on samples first ... first + n - 1 of the grid t_i = (i + 1/2) dt.

    Each sample depends on its time only, so a record rendered in chunks is the same as one
    rendered whole. With `gravity`, also the specific force of the gravity reaction (up, g0)
    in the reference frame, for the g-sensitivity of the bias; the centripetal force of the
    table is left out (a unit near the axis at a few deg/s feels micro-g).
    """
    t = (np.arange(first, first + n, dtype=np.float64) + 0.5) * dt
    earth_enu = earth_rate_enu(profile.site.latitude.si, profile.site.earth_rate.si)
    omega_ref = np.empty((3, n))
    force_ref = np.empty((3, n)) if gravity else None
    up_g = np.array([0.0, 0.0, STANDARD_GRAVITY])
    table_rate = np.zeros(n)
    segment_index = np.zeros(n, dtype=np.int64)
    orientation = profile.orientation
    start, table_angle = 0.0, 0.0
    for number, segment in enumerate(profile.segments):
        length = segment_length(segment)
        lo = int(np.searchsorted(t, start, side="left"))
        hi = (
            n
            if number == len(profile.segments) - 1
            else int(np.searchsorted(t, start + length, side="left"))
        )
        if segment.orientation is not None:
            orientation = segment.orientation
        if hi > lo:
            axis = direction_vector(segment.table_axis)
            enu_to_ref = orientation.matrix().T
            if isinstance(segment, Static):  # the table holds its angle: one vector for all
                earth = rotate_about(axis, np.array([-table_angle]), earth_enu)[:, 0]
                omega_ref[:, lo:hi] = (enu_to_ref @ earth)[:, None]
                if force_ref is not None:
                    up = rotate_about(axis, np.array([-table_angle]), up_g)[:, 0]
                    force_ref[:, lo:hi] = (enu_to_ref @ up)[:, None]
            else:
                tau = t[lo:hi] - start
                rate = _table_rate(segment, tau)
                angle = table_angle + _table_angle(segment, tau)
                earth_in_table = rotate_about(axis, -angle, earth_enu)  # Earth rate on the table
                omega_ref[:, lo:hi] = transform(enu_to_ref, earth_in_table + axis[:, None] * rate)
                if force_ref is not None:
                    force_ref[:, lo:hi] = transform(enu_to_ref, rotate_about(axis, -angle, up_g))
                table_rate[lo:hi] = rate
            segment_index[lo:hi] = number
        table_angle += float(_table_angle(segment, np.array([length]))[0])
        start += length
    temperature, temperature_rate = temperature_history(profile, t)
    return Rendered(
        t, omega_ref, table_rate, temperature, temperature_rate, segment_index, force_ref
    )
