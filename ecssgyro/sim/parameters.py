"""The FMM parameters (5.5d, 5.5g, 5.5h): one YAML file describes a gyro model.

Naming convention (5.5h)
------------------------
*Parameters* are the YAML keys: lower snake case, grouped by the chain stage they feed
(``noise.arw``, ``bias.temperature_sensitivity``, ``timing.time_tag_jitter``). A parameter
that varies from unit to unit is written either as a bare quantity (its nominal value) or as
``{nominal, worst_case, spread, distribution}`` (5.5g); ``spread`` is the 1-sigma spread over
the statistical ensemble (5.1) from which a simulation draws its units. Every quantity carries
its unit; inside the package values are SI floats.

*Variables* are the signals of the chain (`ecssgyro.sim.chain`). Their names are built from a
symbol, then qualifiers:

======== =============================== ======
symbol   meaning                         SI
======== =============================== ======
omega    angular rate                    rad/s
theta    angle (increment or cumulated)  rad
t        time                            s
temp     temperature                     K
eps      scale factor error (ratio)      1
b        bias                            rad/s
======== =============================== ======

qualifiers: ``_ref`` in the reference frame (MRF or ARF), ``_enu`` in the local East-North-Up
frame, ``_s`` along one sensing axis, ``_true`` the physical value, ``_meas`` as measured by
the gyro, ``_int`` on the internal (oversampled) grid, ``_k`` on the output grid,
``_raw`` / ``_filt`` unfiltered / anti-aliasing-filtered output. `VARIABLES` lists them.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from typing import Annotated, Any, Literal

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    GetCoreSchemaHandler,
    create_model,
    field_validator,
    model_validator,
)
from pydantic_core import core_schema

from ecssgyro.core.quantities import (
    AngleQ,
    FrequencyQ,
    RateQ,
    RatioQ,
    TempDiffQ,
    TemperatureQ,
    TimeQ,
)
from ecssgyro.sim.quantities import (
    AngleParam,
    AnglePerTempParam,
    ArwParam,
    Parameter,
    ParameterOf,
    RampParam,
    RateParam,
    RatePerAccelSquaredParam,
    RatePerTempParam,
    RatePerTempRateParam,
    RatioParam,
    RatioPerTempParam,
    RrwParam,
    TempDiffParam,
    qdef,
    zero,
)

#: The chain's variables (5.5h): name, unit, meaning. Used by the FMM description.
VARIABLES: tuple[tuple[str, str, str], ...] = (
    ("omega_ref_true", "rad/s", "true inertial rate in the reference frame (3 components)"),
    ("omega_s_true", "rad/s", "true rate projected on one real (misaligned) sensing axis"),
    ("omega_s_stim", "rad/s", "stimulation rate injected in test mode (4.12)"),
    ("omega_s_db", "rad/s", "rate after the measurement deadband"),
    ("eps_s", "1", "scale factor error: constant, non-linear, thermal"),
    ("b_s", "rad/s", "bias: constant, thermal, switch-on, environment, warm-up"),
    ("b_s_env", "rad/s", "bias from magnetic field, specific force and micro-vibration"),
    ("B_ref", "T", "magnetic flux density applied, in the reference frame (3 components)"),
    ("f_ref", "m/s^2", "specific force (gravity reaction), in the reference frame"),
    ("omega_s_meas_int", "rad/s", "measured rate on the internal grid, with noise, saturated"),
    ("omega_s_filt_int", "rad/s", "the same after the anti-aliasing filter"),
    ("theta_k_raw", "rad", "cumulated angle at output sample k, unfiltered, quantised"),
    ("theta_k_filt", "rad", "cumulated angle at output sample k, filtered, quantised"),
    ("t_k_true", "s", "true date of output sample k (end of its integration interval)"),
    ("t_k_tag", "s", "time tag of sample k: scale factor error, jitter, quantisation"),
    ("temp_true", "K", "gyro internal temperature: environment plus self-heating"),
    ("temp_meas", "K", "temperature as measured by the gyro: bias, noise, quantisation"),
)


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


def unit_vector(value: tuple[float, float, float], what: str) -> tuple[float, float, float]:
    """A direction read from YAML, normalised; the zero vector is refused."""
    norm = math.sqrt(sum(c * c for c in value))
    if norm == 0.0:
        raise ValueError(f"{what} is the zero vector")
    return (value[0] / norm, value[1] / norm, value[2] / norm)


class Axis(_Strict):
    """One sensing axis: its name and nominal direction in the reference frame (4.6)."""

    name: str = Field(description="Axis name used in record file names, e.g. X.")
    direction: tuple[float, float, float] = Field(
        description="Nominal sensing axis (Z of its SRF) as a vector in the reference frame; "
        "normalised on reading. The rows of the transformation matrix."
    )

    @field_validator("direction")
    @classmethod
    def _normalise(cls, value: tuple[float, float, float]) -> tuple[float, float, float]:
        return unit_vector(value, "the sensing axis direction")


class Alignment(_Strict):
    """Misalignment of each real sensing axis w.r.t. its nominal direction (5.4.5)."""

    misalignment_x: AngleParam = Field(
        default_factory=zero("angle", "arcsec"),
        description="Projection of the real sensing axis on X of its SRF (3.2.27 note 3).",
    )
    misalignment_y: AngleParam = Field(
        default_factory=zero("angle", "arcsec"),
        description="Projection of the real sensing axis on Y of its SRF.",
    )
    compensated_misalignment_x: AngleParam = Field(
        default_factory=zero("angle", "arcsec"),
        description="Residual X projection once the gyro compensates its misalignment.",
    )
    compensated_misalignment_y: AngleParam = Field(
        default_factory=zero("angle", "arcsec"),
        description="Residual Y projection once the gyro compensates its misalignment.",
    )
    environment_repeatability: AngleQ = Field(
        default_factory=qdef("angle", "0 arcsec"),
        description="1-sigma change of each projection at an environment step (5.4.5.2.3).",
    )
    temperature_sensitivity_x: AnglePerTempParam = Field(
        default_factory=zero("angle per temperature", "arcsec/delta_degC"),
        description="Change of the X projection per kelvin away from the reference "
        "temperature (5.4.5.2.5), to first order in the projection.",
    )
    temperature_sensitivity_y: AnglePerTempParam = Field(
        default_factory=zero("angle per temperature", "arcsec/delta_degC"),
        description="Change of the Y projection per kelvin away from the reference temperature.",
    )
    ageing_drift_x: RateParam = Field(
        default_factory=zero("angular rate", "arcsec/year"),
        description="Drift of the X projection with the time since the campaign start "
        "(ageing, 5.4.5.2.2): the record's `elapsed` date times this rate.",
    )
    ageing_drift_y: RateParam = Field(
        default_factory=zero("angular rate", "arcsec/year"),
        description="Drift of the Y projection with the time since the campaign start.",
    )


class Output(_Strict):
    """What the gyro delivers and how often (4.5, 4.9, 5.4.11)."""

    type: Literal["rate", "increment", "cumulated_increment"] = Field(
        "increment", description="Measurement output (4.9.1a1)."
    )
    sample_rate: FrequencyQ = Field(description="Output sampling frequency Fs (4.5.1a).")
    oversampling: int = Field(
        4,
        ge=1,
        le=64,
        description="Internal samples per output sample: the grid on which the deadband, "
        "filter and integration run, so that motion above Fs/2 aliases as in a real unit.",
    )
    angle_lsb: AngleQ | None = Field(
        None, description="Angle quantum of the cumulated angle counter (5.4.11); none: exact."
    )
    rate_unit: str = Field("deg/h", description="Unit of the rate column in the records.")
    angle_unit: str = Field("arcsec", description="Unit of increment columns in the records.")


class AntiAliasing(_Strict):
    """The anti-aliasing filter (4.11, 5.4.10); a Butterworth low-pass by default."""

    enabled: bool = Field(True, description="A filtered output exists beside the raw one.")
    filter_frequency: FrequencyQ | None = Field(
        None, description="Template frequency Fr (5.4.10.2); default Fs/4, below Fs/2."
    )
    order: int = Field(2, ge=1, le=8, description="Butterworth order.")
    cutoff_ratio: float = Field(
        1.02,
        gt=0.0,
        description="Butterworth -3 dB cut-off over Fr; 1.02 with order 2 meets the "
        "5.4.10.2 example template.",
    )


class Deadband(_Strict):
    """Measurement deadband (3.2.13, 5.4.4.3i) applied to the sensed rate."""

    width: RateQ = Field(
        default_factory=qdef("angular rate", "0 deg/h"),
        description="Half-width D: inputs with |rate| < D give no output variation.",
    )
    kind: Literal["dead-zone", "lock-in"] = Field(
        "dead-zone",
        description="dead-zone: zero inside, identity outside; lock-in: zero inside, "
        "sign(w) sqrt(w^2 - D^2) outside (ring laser lock-in).",
    )


class Timing(_Strict):
    """Datation error (5.4.6.2.1) and delays (5.4.6.2.2, 5.4.6.2.3)."""

    time_tag_quantisation: TimeQ = Field(
        default_factory=qdef("time", "0 s"),
        description="Quantum of the time tag counter; 0: exact.",
    )
    time_tag_scale_factor_error: RatioParam = Field(
        default_factory=zero("ratio", "ppm"),
        description="Relative error of the gyro clock rate.",
    )
    time_tag_jitter: TimeQ = Field(
        default_factory=qdef("time", "0 s"),
        description="Largest change of the datation error between consecutive tags "
        "(5.4.6.2.1d note 2); drawn uniform in +-jitter/2.",
    )
    delay: TimeQ = Field(
        default_factory=qdef("time", "0 s"),
        description="Delay between the physical motion and the date the sample is tagged "
        "with, rounded to the internal grid.",
    )


class ScaleFactor(_Strict):
    """Scale factor error (5.4.4): constant, non-linear, asymmetric and thermal parts.

    The error eps is the one of 5.4.1: SF = SF0 (1 + eps) and SF x measurement = rate, so a
    positive error makes the output smaller than the applied rate.
    """

    error: RatioParam = Field(
        default_factory=zero("ratio", "ppm"), description="Uncompensated SF error."
    )
    non_linearity: RatioParam = Field(
        default_factory=zero("ratio", "ppm"),
        description="SF error added at full input range, growing as |rate|/range.",
    )
    asymmetry: RatioParam = Field(
        default_factory=zero("ratio", "ppm"),
        description="Difference of SF error between positive and negative rates.",
    )
    temperature_sensitivity: RatioPerTempParam = Field(
        default_factory=zero("ratio per temperature", "ppm/degC"),
        description="SF error per kelvin away from the reference temperature.",
    )
    compensated_error: RatioParam = Field(
        default_factory=zero("ratio", "ppm"), description="SF error left by compensation."
    )
    compensated_temperature_sensitivity: RatioPerTempParam = Field(
        default_factory=zero("ratio per temperature", "ppm/degC"),
        description="Thermal SF sensitivity left by compensation.",
    )
    switch_on_repeatability: RatioQ = Field(
        default_factory=qdef("ratio", "0 ppm"),
        description="1-sigma change of SF error at each switch-on (5.4.4.2).",
    )
    environment_repeatability: RatioQ = Field(
        default_factory=qdef("ratio", "0 ppm"),
        description="1-sigma change of SF error at an environment step.",
    )


class Bias(_Strict):
    """Bias (5.4.2): constant, thermal, thermal-gradient, switch-on and environment parts."""

    value: RateParam = Field(
        default_factory=zero("angular rate", "deg/h"), description="Uncompensated bias."
    )
    temperature_sensitivity: RatePerTempParam = Field(
        default_factory=zero("rate per temperature", "deg/h/degC"),
        description="Bias per kelvin away from the reference temperature.",
    )
    temperature_gradient_sensitivity: RatePerTempRateParam = Field(
        default_factory=zero("rate per temperature rate", "deg/h/(degC/min)"),
        description="Bias per unit rate of change of temperature (5.4.2.2.5b).",
    )
    compensated_value: RateParam = Field(
        default_factory=zero("angular rate", "deg/h"), description="Bias left by compensation."
    )
    compensated_temperature_sensitivity: RatePerTempParam = Field(
        default_factory=zero("rate per temperature", "deg/h/degC"),
        description="Thermal bias sensitivity left by compensation.",
    )
    switch_on_repeatability: RateQ = Field(
        default_factory=qdef("angular rate", "0 deg/h"),
        description="1-sigma change of bias at each switch-on (5.4.2.2.3a).",
    )
    environment_repeatability: RateQ = Field(
        default_factory=qdef("angular rate", "0 deg/h"),
        description="1-sigma change of bias at an environment step (5.4.2.2.3b-d).",
    )


class SensitivityVector(_Strict):
    """A bias sensitivity as a vector in the reference frame: one parameter per component,
    each drawn per sensing axis (5.5g)."""

    x: Parameter
    y: Parameter
    z: Parameter


@cache
def vector_type(dimension: str, unit: str) -> type[SensitivityVector]:
    """The vector model of one dimension, its components zero by default."""
    kind = ParameterOf(dimension)
    name = "".join(part.capitalize() for part in dimension.split()) + "Vector"
    fields: dict[str, Any] = {
        axis: (
            Annotated[Parameter, kind],
            Field(
                default_factory=zero(dimension, unit),
                description=f"Component along the reference frame's {axis.upper()}.",
            ),
        )
        for axis in "xyz"
    }
    model: type[SensitivityVector] = create_model(
        name,
        __base__=SensitivityVector,
        __doc__=f"A vector of {dimension} in the reference frame, one parameter per axis.",
        **fields,
    )
    return model


@dataclass(frozen=True)
class VectorOf:
    """`Annotated` metadata: a `SensitivityVector` of one dimension (as `ParameterOf`)."""

    dimension: str
    unit: str

    def __get_pydantic_core_schema__(
        self, source: Any, handler: GetCoreSchemaHandler
    ) -> core_schema.CoreSchema:
        return handler.generate_schema(vector_type(self.dimension, self.unit))

    def zero(self) -> Callable[[], SensitivityVector]:
        return lambda: vector_type(self.dimension, self.unit).model_validate({})


_MAGNETIC = VectorOf("rate per flux density", "deg/h/mT")
_G = VectorOf("rate per acceleration", "deg/h/g0")
_G_SQUARED = VectorOf("rate per acceleration squared", "deg/h/g0**2")


class Environment(_Strict):
    """Bias dependency on the magnetic field, the specific force and micro-vibration
    (5.4.2.2.6, 5.5f10), each drawn per sensing axis; none of them is compensated."""

    magnetic_sensitivity: Annotated[SensitivityVector, _MAGNETIC] = Field(
        default_factory=_MAGNETIC.zero(),
        description="Bias per flux density, a vector in the reference frame: b = k . B.",
    )
    g_sensitivity: Annotated[SensitivityVector, _G] = Field(
        default_factory=_G.zero(),
        description="Bias per specific force, a vector in the reference frame: b = k . f.",
    )
    g_squared_sensitivity: Annotated[SensitivityVector, _G_SQUARED] = Field(
        default_factory=_G_SQUARED.zero(),
        description="Bias per squared specific force component: b = sum k_i f_i^2; it "
        "cancels between opposite positions and rectifies micro-vibration.",
    )
    microvibration_rectification: RatePerAccelSquaredParam = Field(
        default_factory=zero("rate per acceleration squared", "deg/h/g0**2"),
        description="Bias per mean square micro-vibration acceleration, whatever its "
        "direction (vibration rectification, 5.4.2.2.6c).",
    )


class Compensation(_Strict):
    """Whether the gyro compensates its errors with its own temperature measurement."""

    enabled: bool = Field(
        False,
        description="Compensated output: the compensated_* values apply, and the thermal "
        "sensitivities act on the temperature measurement error instead (5.5f8-11).",
    )


class Noise(_Strict):
    """Noise terms (5.4.3, IEEE 952 coefficients)."""

    arw: ArwParam = Field(
        default_factory=zero("angular random walk", "deg/sqrt(h)"),
        description="Angular random walk N.",
    )
    awn: AngleParam = Field(
        default_factory=zero("angle", "arcsec"),
        description="Angular white noise Q: white angle error of this standard deviation.",
    )
    bias_instability: RateParam = Field(
        default_factory=zero("angular rate", "deg/h"),
        description="Rate flicker coefficient B (true 1/f); the ADEV floor is 0.664 B.",
    )
    rrw: RrwParam = Field(
        default_factory=zero("rate random walk", "deg/h/sqrt(h)"), description="Rate random walk K."
    )
    rate_ramp: RampParam = Field(
        default_factory=zero("rate ramp", "deg/h/h"), description="Rate ramp R."
    )


class Temperature(_Strict):
    """Environmental temperature and its measurement by the gyro (4.9.1b, 5.5d)."""

    reference: TemperatureQ = Field(
        default_factory=qdef("temperature", "20 degC"),
        description="Temperature at which the thermal sensitivities are zero.",
    )
    self_heating: TempDiffQ = Field(
        default_factory=qdef("temperature difference", "0 delta_degC"),
        description="Internal rise above the environment once warmed up.",
    )
    measurement_bias: TempDiffParam = Field(
        default_factory=zero("temperature difference", "delta_degC"),
        description="Error of the gyro's temperature measurement.",
    )
    measurement_noise: TempDiffQ = Field(
        default_factory=qdef("temperature difference", "0 delta_degC"),
        description="1-sigma white noise of the temperature measurement.",
    )
    quantisation: TempDiffQ = Field(
        default_factory=qdef("temperature difference", "0 delta_degC"),
        description="Quantum of the temperature output; 0: exact.",
    )
    operating_min: TemperatureQ = Field(
        default_factory=qdef("temperature", "-40 degC"),
        description="Below this the health status flags the temperature.",
    )
    operating_max: TemperatureQ = Field(
        default_factory=qdef("temperature", "85 degC"),
        description="Above this the health status flags the temperature.",
    )


class StartUp(_Strict):
    """Start-up and warm-up phases (4.3, 4.4, Figure 4-1), reset (4.2.1i) and test mode."""

    start_up_duration: TimeQ = Field(
        default_factory=qdef("time", "1 s"),
        description="Switch-on (or reset) to the first valid output.",
    )
    warm_up_duration: TimeQ = Field(
        default_factory=qdef("time", "0 s"),
        description="Switch-on to full performance; the warm-up transient has decayed "
        "to exp(-5) of its start by then.",
    )
    warm_up_bias_transient: RateParam = Field(
        default_factory=zero("angular rate", "deg/h"),
        description="Extra bias at switch-on, decaying exponentially over the warm-up.",
    )
    start_up_output: Literal["zero", "transient"] = Field(
        "zero",
        description="What the output shows during start-up: zero, or the measured rate "
        "with a decaying oscillation (Figure 4-1); invalid either way.",
    )
    test_output_valid: bool = Field(
        False,
        description="Whether the validity flag stays set in test mode, where the output "
        "carries the stimulation (4.10, 4.12); by default it is cleared.",
    )
    start_up_transient: RateQ = Field(
        default_factory=qdef("angular rate", "0 deg/s"),
        description="Amplitude of the start-up oscillation when start_up_output is transient.",
    )


class GyroModel(_Strict):
    """A gyro's functional and performance mathematical model (5.5, Annex A)."""

    name: str = Field(description="Model name, e.g. 'Astrix-120-class FOG'.")
    description: str = Field("", description="Purpose, assumptions, limitations (A.2.1<1>).")
    technology: Literal["FOG", "RLG", "HRG", "MEMS", "DTG", "other"] = Field(
        "other", description="Gyro technology."
    )
    serial_prefix: str = Field("SIM", description="Simulated units are SERIAL_PREFIX-001, ...")
    reference_frame: Literal["MRF", "ARF"] = Field(
        "MRF", description="Frame of the transformation matrix (4.6.2d)."
    )
    axes: list[Axis] = Field(min_length=1, description="Sensing axes (1 to 6).", max_length=6)
    input_range: RateQ = Field(description="Input range: saturation beyond +-this (3.2.18).")
    output: Output = Field(description="Outputs and sampling.")
    anti_aliasing: AntiAliasing = Field(
        default_factory=AntiAliasing, description="Anti-aliasing filter."
    )
    deadband: Deadband = Field(default_factory=Deadband, description="Measurement deadband.")
    timing: Timing = Field(default_factory=Timing, description="Datation error and delays.")
    alignment: Alignment = Field(default_factory=Alignment, description="Misalignment.")
    scale_factor: ScaleFactor = Field(
        default_factory=ScaleFactor, description="Scale factor error."
    )
    bias: Bias = Field(default_factory=Bias, description="Bias.")
    environment: Environment = Field(
        default_factory=Environment,
        description="Bias sensitivity to magnetic field, specific force, micro-vibration.",
    )
    compensation: Compensation = Field(
        default_factory=Compensation, description="Compensation on or off."
    )
    noise: Noise = Field(default_factory=Noise, description="Noise terms.")
    temperature: Temperature = Field(
        default_factory=Temperature, description="Temperature and its measurement."
    )
    start_up: StartUp = Field(default_factory=StartUp, description="Start-up and warm-up.")

    @model_validator(mode="after")
    def _consistent(self) -> GyroModel:
        names = [axis.name for axis in self.axes]
        if len(set(names)) != len(names):
            raise ValueError(f"axis names repeat: {names}")
        fs = self.output.sample_rate.si
        if fs <= 0.0:
            raise ValueError("output.sample_rate must be positive")
        fr = self.anti_aliasing.filter_frequency
        if fr is not None and not 0.0 < fr.si < fs / 2.0:
            raise ValueError(
                f"anti_aliasing.filter_frequency {fr.text} is not below Fs/2 (5.4.10.2)"
            )
        if self.input_range.si <= 0.0:
            raise ValueError("input_range must be positive")
        if self.start_up.warm_up_duration.si and (
            self.start_up.warm_up_duration.si < self.start_up.start_up_duration.si
        ):
            raise ValueError("start_up.warm_up_duration is shorter than start_up_duration")
        return self

    @property
    def filter_frequency(self) -> float:
        """Fr in Hz: the given one, or Fs/4."""
        fr = self.anti_aliasing.filter_frequency
        return fr.si if fr is not None else self.output.sample_rate.si / 4.0
