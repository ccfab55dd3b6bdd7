"""The procurement spec: everything ECSS-E-ST-60-21C leaves for the customer to specify.

Sections follow the standard's chapters (configuration and modes of 4.2-4.13, conditions of
5.3, ensemble of 5.1); measurable requirements are a discriminated union on ``metric``, one
class per metric of `ecssgyro.standard.metrics`. Every section is optional so that a draft spec
validates and the checker can say what is still to be specified, rather than the schema
refusing the file.
"""

from __future__ import annotations

import typing
from dataclasses import dataclass
from typing import Annotated, Any, Literal, TypeVar, Union

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    GetCoreSchemaHandler,
    create_model,
    model_validator,
)
from pydantic_core import core_schema

from ecssgyro.core.quantities import (
    Acceleration,
    AngleQ,
    AngularRate,
    ConfidenceLevel,
    Decibels,
    Frequency,
    FrequencyQ,
    FrequencyRange,
    MagneticFluxDensity,
    RatePsdQ,
    RateQ,
    RateRange,
    Ratio,
    ScaleFactor,
    TemperatureRange,
    TemperatureRate,
    Time,
    TimeQ,
    ToBeSpecified,
    quantity,
)
from ecssgyro.spec.product import Product
from ecssgyro.standard.metrics import METRICS, Metric

PerformanceType = Literal["max", "1-sigma", "68%", "95%", "99.7%", "peak-to-peak"]
StatisticalInterpretation = Literal["temporal", "ensemble", "mixed"]
VerificationMethod = Literal["test", "analysis", "review-of-design", "inspection"]
Phase = Literal["measurement", "start-up", "warm-up"]
Text = str


class SpecModel(BaseModel):
    """Base of every spec model: unknown keys are errors, values are immutable."""

    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True)


def _text(description: str) -> Any:
    return Field(None, description=description)


# --- document and defaults ------------------------------------------------------------------


class Document(SpecModel):
    """Identification of the specification document."""

    id: str = Field(description="Document identifier, e.g. 'GYR-SPEC-0001'.")
    issue: str = Field("1", description="Issue or revision of the document.")
    title: str | None = _text("Document title.")
    customer: str | None = _text("Organisation that procures the gyro.")
    supplier: str | None = _text("Gyro supplier, when known.")
    mission: str | None = _text("Mission and orbit the gyro serves, e.g. 'GEO telecom, 15 years'.")
    date: str | None = _text("Date of this issue (ISO 8601).")


ValueT = TypeVar("ValueT")
DefaultT = TypeVar("DefaultT")


def _given_or(own: ValueT | None, default: DefaultT) -> ValueT | DefaultT:
    """The requirement's own value where it gives one (even an empty list), else the default."""
    return default if own is None else own


@dataclass(frozen=True)
class Effective:
    """A requirement's statistics and context after the spec's defaults (`Spec.effective`)."""

    performance_type: PerformanceType | ToBeSpecified | None
    confidence_level: float | ToBeSpecified | None
    statistical_interpretation: StatisticalInterpretation | ToBeSpecified | None
    conditions: str | None
    verification: list[VerificationMethod] | None
    phase: Phase | None
    axes: list[str] | None
    """The sensing axes it applies to; None for every axis the spec declares."""


class Defaults(SpecModel):
    """Values a requirement takes when it does not give its own."""

    performance_type: PerformanceType | ToBeSpecified | None = _text(
        "Default performance type (5.4)."
    )
    confidence_level: ConfidenceLevel | ToBeSpecified | None = _text(
        "Default confidence level (5.1.1)."
    )
    statistical_interpretation: StatisticalInterpretation | ToBeSpecified | None = _text(
        "Default statistical interpretation: temporal, ensemble or mixed."
    )
    conditions: str | None = _text("Name of the default condition set in `conditions`.")
    verification: list[VerificationMethod] | None = _text("Default verification methods.")
    phase: Phase | None = _text("Operating phase requirements apply to by default.")
    axes: list[str] | None = _text(
        "Sensing axes requirements apply to by default, by name; every declared axis if absent."
    )


# --- 5.1 statistical ensemble and EOL -------------------------------------------------------


class EndOfLife(SpecModel):
    """The EOL conditions performances are assessed in (5.1.2c)."""

    lifetime: Time = Field(description="Life at which EOL values apply, e.g. '15 year'.")
    effects: list[str] = Field(
        default_factory=list, description="Effects included at EOL, e.g. ageing, radiation."
    )
    description: str | None = _text("How EOL values are obtained (allowances, analyses).")


class Ensemble(SpecModel):
    """The statistical ensemble performances are assessed over (5.1.2)."""

    description: str | ToBeSpecified = Field(
        description="What populates the ensemble: sensors, observations and conditions."
    )
    sensors: Annotated[int, Field(ge=1)] | ToBeSpecified | None = Field(
        None, description="Number of sensors."
    )
    eol: EndOfLife | ToBeSpecified | None = _text("EOL conditions agreed with the supplier.")


# --- chapter 4: functions -------------------------------------------------------------------


class Configuration(SpecModel):
    """Axes and reference frame (3.2.20, 3.2.29, 4.6)."""

    type: Literal["single-axis", "multiple-axis"] | ToBeSpecified = Field(
        description="Single-axis or multiple-axis configuration."
    )
    axes: int | None = Field(None, ge=1, le=16, description="Number of sensing axes.")
    axis_names: list[str] | None = _text("Names of the axes, e.g. [X, Y, Z].")
    reference_frame: Literal["MRF", "ARF"] | ToBeSpecified | None = _text(
        "Frame of the transformation matrix: mechanical or alignment reference frame (4.6.2d)."
    )
    transformation_matrix: list[list[float]] | Literal["supplier"] | ToBeSpecified | None = _text(
        "Nominal sensing-axis directions (rows) in the reference frame, or 'supplier'."
    )

    @model_validator(mode="after")
    def _axes_agree(self) -> Configuration:
        if self.type == "single-axis" and self.axes not in (None, 1):
            raise ValueError("a single-axis configuration has axes: 1")
        if isinstance(self.transformation_matrix, list):
            for row in self.transformation_matrix:
                if len(row) != 3:
                    raise ValueError("each transformation matrix row is a 3-vector")
            if self.axes is not None and len(self.transformation_matrix) != self.axes:
                raise ValueError("the transformation matrix has one row per axis")
        return self


class ModeTransition(SpecModel):
    """One allowed transition between modes or phases, with its transient (4.2.1g)."""

    source: str = Field(alias="from", description="Mode or phase left, e.g. 'start-up'.")
    target: str = Field(alias="to", description="Mode or phase entered, e.g. 'measurement'.")
    trigger: str = Field(description="What causes it: command, autonomous, time-out, ...")
    transient: str | None = _text("Transient behaviour during the transition.")


class Modes(SpecModel):
    """Operating, test and programmable modes (4.2, 4.10)."""

    transitions: list[ModeTransition] | ToBeSpecified = Field(
        description="Transitions between modes and phases with their transients (4.2.1g)."
    )
    reset: str | ToBeSpecified | None = _text("Reset capability agreed with the supplier (4.2.1i).")
    test_mode_in_flight: str | ToBeSpecified | None = _text(
        "Whether and how the test mode is used in flight (4.10.1b)."
    )
    misuse_protection: str | ToBeSpecified | None = _text(
        "In-flight protection of the test and programmable modes (4.10.1d)."
    )


class TimeTag(SpecModel):
    """How each measurement is dated (4.5.1b-d)."""

    kind: Literal["frame-counter", "time-stamp"] = Field(description="Frame counter or time stamp.")
    counter_bits: int | None = Field(
        None, ge=1, le=128, description="Width of the time-tag counter."
    )
    resolution: Time | None = _text("Least significant bit of the time tag.")
    clock: Literal["internal", "external"] | None = _text("Clock reference of the date.")


class Timing(SpecModel):
    """Sampling, synchronisation and time tagging (4.5)."""

    measurement_frequency: Frequency = Field(
        description="Measurement and validity-check frequency (4.5.1a)."
    )
    housekeeping_frequency: Frequency | None = _text("Housekeeping sampling frequency (4.5.1a).")
    operation: list[Literal["synchronous", "continuous"]] | ToBeSpecified | None = _text(
        "Operation modes the unit offers (4.5.1e)."
    )
    synchronisation_options: list[Literal["data-interface", "pulse"]] | ToBeSpecified | None = (
        _text("Synchronisation signals offered in synchronous mode (4.5.1i).")
    )
    time_tag: TimeTag | ToBeSpecified | None = _text("Time tag of the output (4.5.1d).")


class Output(SpecModel):
    """One measurement output of the unit (4.9.1)."""

    name: str = Field(description="Name requirements refer to, e.g. 'rate-filtered'.")
    kind: Literal["rate", "increment", "cumulated-increment"] = Field(
        description="Angular rate, angular increment or cumulated angular increment."
    )
    processing: Literal["raw", "filtered", "compensated"] = Field(
        "raw", description="Raw, filtered or compensated data (4.9.1c)."
    )
    register_bits: int | None = Field(None, ge=1, le=128, description="Output register width.")
    signed: bool = Field(True, description="Whether the register holds a signed value.")


class AntiAliasing(SpecModel):
    """The anti-aliasing filter (4.11)."""

    filter_frequency: Frequency = Field(description="Filter frequency Fr (4.11.1b).")
    can_be_disabled: bool = Field(
        False, description="Whether the filter can be switched off (4.11.1c)."
    )


class Stimulation(SpecModel):
    """Electrical stimulation for ground tests (4.12)."""

    acquisition_frequency: Frequency = Field(
        description="Customer real-time acquisition frequency (4.12.1c)."
    )
    egse: bool | ToBeSpecified | None = _text(
        "Whether the supplier provides an EGSE for test input (4.12.1d)."
    )


class LifePhase(SpecModel):
    """Duration of a life phase and the operating time within it (4.13.1a-b)."""

    duration: Time = Field(description="Length of the phase, e.g. '5 year'.")
    operating_time: Time = Field(description="Time powered within it, e.g. '2000 h'.")


class OnOffCycles(SpecModel):
    """Switch-on/off cycles per channel (4.13.1c)."""

    ground: int | ToBeSpecified = Field(
        description="ON/OFF cycles during ground storage and tests."
    )
    in_orbit: int | ToBeSpecified = Field(
        description="ON/OFF cycles during transfer and operations."
    )


class Storage(SpecModel):
    """Ground storage, handling and transport (4.13.1e)."""

    temperature_range: TemperatureRange = Field(description="Storage temperature range.")
    humidity: Ratio | None = _text("Largest relative humidity.")
    handling: str | None = _text("Handling and transport conditions, e.g. shock and vibration.")


class Lifetime(SpecModel):
    """Lifetime and duty cycle (4.13)."""

    ground: LifePhase | ToBeSpecified = Field(description="Ground phase (4.13.1a).")
    in_orbit: LifePhase | ToBeSpecified = Field(
        description="Transfer and operational life (4.13.1b)."
    )
    on_off_cycles: OnOffCycles | ToBeSpecified = Field(description="ON/OFF cycles (4.13.1c).")
    storage: Storage | ToBeSpecified = Field(description="Storage conditions (4.13.1e).")


class Interface(SpecModel):
    """Data interface the tests are to represent (4.7)."""

    data_bus: str | ToBeSpecified = Field(
        description="Data bus and protocol, e.g. 'RS-422, 1 Mbit/s'."
    )
    test_connector: str | None = _text("Dedicated test connector for stimulation (4.12.1a).")
    housekeeping_on_request: bool | None = _text("Whether housekeeping can be requested (4.7.1b).")


# --- 5.3 general performance conditions -----------------------------------------------------


class Conditions(SpecModel):
    """A set of general performance conditions (5.3a items 1 to 11)."""

    life: Literal["EOL", "BOL"] = Field(
        "EOL", description="Whether these are EOL or BOL conditions."
    )
    description: str | None = _text("What this condition set represents.")
    temperature_range: TemperatureRange | None = _text("Unit temperature range (5.3a.1).")
    temperature_slope: TemperatureRate | None = _text("Largest temperature slope (5.3a.1).")
    radiation: str | ToBeSpecified | None = _text("Radiation flux and dose envelope (5.3a.1).")
    input_range: AngularRate | None = _text("Largest input rate magnitude (5.3a.2).")
    measurement_ranges: list[AngularRate] | None = _text("Measurement ranges, if several (5.3a.2).")
    max_linear_acceleration: Acceleration | None = _text("Largest linear acceleration (5.3a.3).")
    deadband_limit: AngularRate | None = _text("Deadband limit (5.3a.4).")
    launch_loads: str | ToBeSpecified | None = _text("Launch loads the unit has seen (5.3a.5).")
    gravity_transition: str | ToBeSpecified | None = _text("1 g to 0 g effects (5.3a.6).")
    see: str | ToBeSpecified | None = _text("Single event effects (5.3a.7).")
    warm_up_effect: str | ToBeSpecified | None = _text("Warm-up effect (5.3a.8).")
    power_line_variation: str | ToBeSpecified | None = _text("Power line variation (5.3a.9).")
    ageing: str | ToBeSpecified | None = _text("Ageing effect (5.3a.10).")
    other_environment: str | ToBeSpecified | None = _text(
        "Other environments: micro-vibration, shock, magnetic field (5.3a.11)."
    )


# --- requirements ---------------------------------------------------------------------------


class AdevPoint(SpecModel):
    """One point of an Allan deviation template: the largest ADEV at an averaging time."""

    tau: TimeQ = Field(description="Averaging time tau.")
    adev: RateQ = Field(description="Largest Allan deviation at tau.")


class PsdPoint(SpecModel):
    """One point of a one-sided rate PSD template."""

    frequency: FrequencyQ = Field(description="Fourier frequency.")
    psd: RatePsdQ = Field(description="Largest rate PSD at that frequency.")


#: The forms `_fr_multiple` reads, for the JSON Schema.
_FR_MULTIPLE = r"^\s*(?:0|static|dc|Fr\s*/\s*[0-9.]+|[0-9.]*\s*\*?\s*Fr)\s*$"


def _number_or_fr_text(schema: dict[str, Any]) -> None:
    """`at` is read from a number or a text such as 'Fr/16'; its schema says both."""
    del schema["type"], schema["minimum"]
    schema["anyOf"] = [
        {"type": "number", "minimum": 0},
        {"type": "string", "pattern": _FR_MULTIPLE},
    ]


class FilterPoint(SpecModel):
    """One point of an anti-aliasing template (5.4.10.2), at a multiple of Fr."""

    at: float = Field(
        ge=0,
        description="Frequency as a multiple of Fr: 0 static, 0.0625 or 'Fr/16', '6.25 Fr'.",
        json_schema_extra=lambda schema: _number_or_fr_text(schema),
    )
    min_gain: Decibels | None = _text("Least gain at that frequency, e.g. '-3 dB'.")
    max_gain: Decibels | None = _text("Largest gain at that frequency, e.g. '-14 dB'.")
    max_phase: AngleQ | None = _text("Largest phase lag, e.g. '6 deg'.")

    @model_validator(mode="before")
    @classmethod
    def _read_fr_multiple(cls, data: Any) -> Any:
        if isinstance(data, dict) and isinstance(data.get("at"), str):
            data = {**data, "at": _fr_multiple(data["at"])}
        return data


def _fr_multiple(text: str) -> float:
    """'Fr/16' -> 0.0625, '6.25 Fr' -> 6.25, 'Fr' -> 1, '0' -> 0."""
    compact = text.replace(" ", "").replace("*", "")
    try:
        if compact.lower() in {"0", "static", "dc"}:
            return 0.0
        if compact.startswith("Fr/"):
            return 1.0 / float(compact[3:])
        if compact.endswith("Fr"):
            return float(compact[:-2] or 1)
    except (ValueError, ZeroDivisionError):
        pass
    raise ValueError(
        f"cannot read '{text}' as a multiple of Fr; write e.g. 'Fr/16', 'Fr', '6.25 Fr'"
    )


class Requirement(SpecModel):
    """What every requirement has, whatever its metric."""

    id: str = Field(
        pattern=r"^[A-Za-z][A-Za-z0-9_.\-]*$",
        description="Unique identifier, e.g. 'GYR-BIAS-010' (letters, digits, '-', '_', '.').",
    )
    metric: str = Field(description="What is measured; see `ecssgyro clauses` and metrics.py.")
    clause: str | None = _text("Clause of ECSS-E-ST-60-21C it traces to; defaults to the metric's.")
    title: str | None = _text("Short title.")
    limit: Any = _text("The limit with its unit (upper bound unless the metric says lower).")
    performance_type: PerformanceType | None = _text(
        "max, 1-sigma, 68%, 95%, 99.7% or peak-to-peak."
    )
    confidence_level: ConfidenceLevel | None = _text("Confidence level of the value (5.1.1).")
    statistical_interpretation: StatisticalInterpretation | None = _text(
        "temporal, ensemble or mixed."
    )
    conditions: str | None = _text("Name of the condition set in `conditions` it holds under.")
    verification: list[VerificationMethod] | None = _text("Verification methods.")
    phase: Phase | None = _text("Operating phase it applies in (warm-up values, 5.4.8.2b).")
    axes: list[str] | None = _text(
        "Sensing axes it applies to, by name (configuration.axis_names); every axis if absent."
    )
    rationale: str | None = _text("Why this value.")
    note: str | None = _text("Free-text note (not part of the requirement).")

    def parameter(self, name: str) -> Any:
        """The value of parameter `name` of the metric table, or None for a metric without it.

        For code that walks the table's names (completeness, conditions text); code that knows
        its parameter narrows with ``isinstance(requirement, WithPeriod)`` and reads the field."""
        return dict(self).get(name)

    @property
    def metric_info(self) -> Metric:
        from ecssgyro.standard.metrics import METRICS_BY_NAME

        return METRICS_BY_NAME[self.metric]

    @property
    def traced_clause(self) -> str:
        """The clause written, else the warm-up family's (5.4.8.2b) or the metric's own."""
        return self.clause or default_clause(
            self.metric_info.name, self.metric_info.clause, self.phase
        )


def default_clause(metric: str, metric_clause: str, phase: str | None) -> str:
    """The clause a requirement traces to when it names none: its warm-up family's clause
    of 5.4.8.2b for a warm-up requirement on bias, noise, scale factor or misalignment,
    otherwise the metric's own."""
    if phase == "warm-up":
        family = metric.split(".", 1)[0]
        if family in _WARM_UP_CLAUSES:
            return _WARM_UP_CLAUSES[family]
    return metric_clause


#: Requirements on the warm-up phase trace to the family clauses of 5.4.8.2b.
_WARM_UP_CLAUSES = {
    "bias": "5.4.8.2b.1",
    "noise": "5.4.8.2b.2",
    "scale-factor": "5.4.8.2b.3",
    "misalignment": "5.4.8.2b.4",
}


# --- the parameters a metric takes, one class each ---------------------------------------
#
# A requirement class of one metric inherits the classes of the parameters the metric table
# (`standard.metrics`) lists for it, so mypy sees each field with its type where a procedure
# narrows with `isinstance(requirement, WithPeriod)`, and pydantic sees exactly the metric's
# fields. A test checks the table and these classes against each other.


class WithObservationTime(Requirement):
    observation_time: Time | None = Field(
        None, description="Observation time T of each estimate (5.4.2.2.2c)."
    )


class WithOffDuration(Requirement):
    off_duration: Time | None = Field(
        None, description="Time switched off between the two estimates."
    )


class WithOnDuration(Requirement):
    on_duration: Time | None = Field(None, description="Time switched on before the estimate.")


class WithEnvironment(Requirement):
    environment: str | None = Field(
        None, description="The environment applied between the estimates."
    )


class WithOnOffDuringEnvironment(Requirement):
    on_off_during_environment: Literal["on", "off"] | None = Field(
        None, description="Whether the unit is on during it."
    )


class WithPeriod(Requirement):
    period: Time | None = Field(None, description="Period over which the stability applies.")


class WithTemperatureRange(Requirement):
    temperature_range: TemperatureRange | None = Field(
        None, description="Temperature range it applies over."
    )


class WithTemperatureSlope(Requirement):
    temperature_slope: TemperatureRate | None = Field(
        None, description="Temperature slope applied."
    )


class WithMagneticRange(Requirement):
    magnetic_range: MagneticFluxDensity | None = Field(
        None, description="Largest magnetic flux density applied."
    )


class WithAccelerationRange(Requirement):
    acceleration_range: Acceleration | None = Field(
        None, description="Largest specific force applied."
    )


class WithSamplingFrequency(Requirement):
    sampling_frequency: Frequency | None = Field(
        None, description="Sampling frequency the value refers to."
    )


class WithBand(Requirement):
    band: FrequencyRange | None = Field(
        None, description="Frequency band [low, high] of the integration."
    )


class WithNominal(Requirement):
    nominal: ScaleFactor | None = Field(None, description="Nominal (reference) scale factor SF0.")


class WithMaxError(Requirement):
    max_error: Ratio | None = Field(
        None, description="Largest output error inside the deadband, e.g. '10 %'."
    )


class WithInputRange(Requirement):
    input_range: RateRange | None = Field(
        None, description="Input rate range [low, high] it applies over."
    )


class WithAbsoluteError(Requirement):
    absolute_error: AngularRate | None = Field(None, description="Largest absolute rate error.")


class WithOutput(Requirement):
    output: str | None = Field(None, description="Name of the output in `outputs` it applies to.")


class WithFilterFrequency(Requirement):
    filter_frequency: Frequency | None = Field(
        None, description="Filter frequency Fr the template scales with."
    )


class WithText(Requirement):
    text: str | None = Field(None, description="The requirement as one verifiable sentence.")


class WithTestDuration(Requirement):
    test_duration: Time | None = Field(
        None, description="Length of the test record the value is measured on."
    )


class WithEstimateAccuracy(Requirement):
    estimate_accuracy: Ratio | None = Field(
        None,
        description="Allowed relative error of the Allan deviation at the"
        " longest tau (default 25 %).",
    )


class WithAdevPoints(Requirement):
    points: list[AdevPoint] | ToBeSpecified | None = Field(
        None, description="Template points, each a limit of its own."
    )


class WithPsdPoints(Requirement):
    points: list[PsdPoint] | ToBeSpecified | None = Field(
        None, description="Template points, each a limit of its own."
    )


class WithFilterPoints(Requirement):
    points: list[FilterPoint] | ToBeSpecified | None = Field(
        None, description="Template points, each a limit of its own."
    )


class WithAntiAliasingExtras(Requirement):
    """The template-wide figures of 5.4.10.2 besides its points."""

    static_gain: Decibels | None = Field(None, description="Gain at 0 Hz, e.g. '0 dB'.")
    max_overshoot: Decibels | None = Field(None, description="Largest gain, e.g. '+3 dB'.")


KindT = TypeVar("KindT", bound=Requirement)

#: The class of each parameter a metric can list; `points` depends on the metric.
PARAMETER_CLASSES: dict[str, type[Requirement]] = {
    "observation_time": WithObservationTime,
    "off_duration": WithOffDuration,
    "on_duration": WithOnDuration,
    "environment": WithEnvironment,
    "on_off_during_environment": WithOnOffDuringEnvironment,
    "period": WithPeriod,
    "temperature_range": WithTemperatureRange,
    "temperature_slope": WithTemperatureSlope,
    "magnetic_range": WithMagneticRange,
    "acceleration_range": WithAccelerationRange,
    "sampling_frequency": WithSamplingFrequency,
    "band": WithBand,
    "nominal": WithNominal,
    "max_error": WithMaxError,
    "input_range": WithInputRange,
    "absolute_error": WithAbsoluteError,
    "output": WithOutput,
    "filter_frequency": WithFilterFrequency,
    "text": WithText,
    "test_duration": WithTestDuration,
    "estimate_accuracy": WithEstimateAccuracy,
}

POINTS_CLASSES: dict[str, type[Requirement]] = {
    "noise.adev-template": WithAdevPoints,
    "noise.psd-template": WithPsdPoints,
    "anti-aliasing.template": WithFilterPoints,
}


def with_parameters(requirement: Requirement, kind: type[KindT]) -> KindT:
    """`requirement` seen as having `kind`'s parameters, for a procedure whose metrics all
    take them (the metric table says so and a test checks it); any other is a table error."""
    if not isinstance(requirement, kind):
        raise TypeError(f"metric {requirement.metric} does not take the {kind.__name__} fields")
    return requirement


def parameter_classes(metric: Metric) -> list[type[Requirement]]:
    """The parameter classes of `metric`, in the order the metric table lists them."""
    classes = [
        POINTS_CLASSES[metric.name] if name == "points" else PARAMETER_CLASSES[name]
        for name in metric.required + metric.optional
    ]
    if metric.name == "anti-aliasing.template":
        classes.append(WithAntiAliasingExtras)
    return classes


def _class_name(metric: Metric) -> str:
    words = metric.name.replace(".", "-").split("-")
    return "".join(word.capitalize() for word in words) + "Requirement"


def _required(annotation: Any) -> Any:
    """`X | None` without the None: the type of a parameter the metric requires."""
    members = [arg for arg in typing.get_args(annotation) if arg is not type(None)]
    return Union[tuple(members)] if len(members) > 1 else members[0]  # noqa: UP007


def _requirement_class(metric: Metric) -> type[Requirement]:
    fields: dict[str, Any] = {
        "metric": (Literal[metric.name], Field(description=metric.title)),
    }
    if metric.dimension is not None:
        bound = "Lower bound" if metric.bound == "lower" else "Upper bound"
        fields["limit"] = (
            quantity(*metric.dimensions) | None,
            Field(None, description=f"{bound}: {' or '.join(metric.dimensions)}."),
        )
    else:
        fields["limit"] = (None, Field(None, description="Not used: the points are the limit."))
    bases = parameter_classes(metric)
    for base in bases:
        for name, info in base.model_fields.items():
            if name in metric.required and name not in Requirement.model_fields:
                fields[name] = (_required(info.annotation), Field(description=info.description))
    # Later bases come first in pydantic's field order: reversed, the fields follow the table.
    model = create_model(
        _class_name(metric),
        __base__=tuple(reversed(bases)) or Requirement,
        __doc__=f"{metric.title} ({metric.clause or 'any clause'}).",
        **fields,
    )
    return typing.cast(type[Requirement], model)  # every base is a Requirement


REQUIREMENT_CLASSES: dict[str, type[Requirement]] = {m.name: _requirement_class(m) for m in METRICS}


class _RequirementUnion:
    """`Annotated` metadata: a requirement is validated as the class of its `metric`."""

    def members(self) -> tuple[type[Requirement], ...]:
        """The union's classes, for the error mapper's did-you-mean on a requirement's keys."""
        return tuple(REQUIREMENT_CLASSES.values())

    def __get_pydantic_core_schema__(
        self, source: Any, handler: GetCoreSchemaHandler
    ) -> core_schema.CoreSchema:
        # The union is built at run time from the metric table, so it is typed as a value.
        special: Any = Union
        annotated: Any = Annotated
        union = special[tuple(REQUIREMENT_CLASSES.values())]
        return handler.generate_schema(annotated[union, Field(discriminator="metric")])


#: Any requirement: mypy sees the base class, pydantic the discriminated union on `metric`.
AnyRequirement = Annotated[Requirement, _RequirementUnion()]


class Tailoring(SpecModel):
    """How one clause of the standard applies to this procurement."""

    clause: str = Field(description="Clause id, e.g. '5.4.13.1a'.")
    status: Literal["applicable", "modified", "not-applicable"] = Field(
        description="applicable, modified (with text and rationale) or not-applicable (rationale)."
    )
    text: str | None = _text("The clause as modified, for status 'modified'.")
    rationale: str | None = _text("Why it is modified or not applicable.")

    @model_validator(mode="after")
    def _explained(self) -> Tailoring:
        if self.status == "modified" and not self.text:
            raise ValueError("a modified clause gives its modified text in 'text'")
        if self.status != "applicable" and not self.rationale:
            raise ValueError(f"a clause that is {self.status} gives its 'rationale'")
        return self


class Spec(SpecModel):
    """A gyro procurement specification against ECSS-E-ST-60-21C."""

    ecssgyro: Literal[1] = Field(1, description="Version of the spec format.")
    document: Document = Field(description="Document identification.")
    product: Product | None = _text("The unit as its data sheet presents it (Annex B).")
    defaults: Defaults = Field(default_factory=Defaults, description="Defaults of requirements.")
    ensemble: Ensemble | None = _text("Statistical ensemble and EOL conditions (5.1).")
    configuration: Configuration | None = _text("Axes and reference frame (4.6).")
    modes: Modes | None = _text("Modes and transitions (4.2, 4.10).")
    timing: Timing | None = _text("Sampling, synchronisation and time tag (4.5).")
    outputs: list[Output] | ToBeSpecified | None = _text("Measurement outputs (4.9.1).")
    anti_aliasing: AntiAliasing | None = _text("Anti-aliasing filter (4.11).")
    stimulation: Stimulation | None = _text("Stimulation for ground tests (4.12).")
    lifetime: Lifetime | None = _text("Lifetime and duty cycle (4.13).")
    interface: Interface | None = _text("Data interface (4.7).")
    conditions: dict[str, Conditions] | None = _text("Named sets of performance conditions (5.3a).")
    psd_sidedness: Literal["single-sided", "double-sided"] | ToBeSpecified | None = _text(
        "Whether PSDs are one-sided or two-sided (5.3b)."
    )
    requirements: list[AnyRequirement] = Field(
        default_factory=list, description="The measurable and free-text requirements."
    )
    tailoring: list[Tailoring] = Field(default_factory=list, description="Tailoring per clause.")

    def effective(self, requirement: Requirement) -> Effective:
        """What a requirement means once the spec's defaults fill what it leaves out."""
        own, default = requirement, self.defaults
        return Effective(
            performance_type=_given_or(own.performance_type, default.performance_type),
            confidence_level=_given_or(own.confidence_level, default.confidence_level),
            statistical_interpretation=_given_or(
                own.statistical_interpretation, default.statistical_interpretation
            ),
            conditions=_given_or(own.conditions, default.conditions),
            verification=_given_or(own.verification, default.verification),
            phase=_given_or(own.phase, default.phase),
            axes=_given_or(own.axes, default.axes),
        )

    def attribute_of(self, requirement: Requirement, name: str) -> Any:
        """A requirement's attribute or parameter named by the catalogue (`each:` references),
        the spec default filling a missing one."""
        value = requirement.parameter(name)
        if value is None and name in Defaults.model_fields:
            value = dict(self.defaults)[name]
        return value

    def tailoring_of(self, clause: str) -> Tailoring | None:
        for entry in self.tailoring:
            if entry.clause == clause:
                return entry
        return None
