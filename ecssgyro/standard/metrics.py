"""The metrics a requirement can measure: one table for the model, the checker and the catalogue.

Each `Metric` names the clause that asks for it, the dimension of its limit, whether the limit
is an upper or a lower bound, and the extra parameters the standard says go with it (an
observation time for a bias value, on/off durations for a switch-on repeatability, ...).
The requirement model builds one pydantic class per metric from this table, so the JSON Schema
gives an editor exactly the fields of the metric it is editing.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

Bound = Literal["upper", "lower"]


@dataclass(frozen=True)
class Metric:
    """One kind of measurable requirement."""

    name: str
    clause: str
    title: str
    dimension: str | tuple[str, ...] | None
    bound: Bound = "upper"
    required: tuple[str, ...] = ()
    optional: tuple[str, ...] = ()
    #: Clauses other than `clause` that a requirement of this metric may trace to.
    also: tuple[str, ...] = ()

    @property
    def family(self) -> str:
        """The metric group: bias, noise, scale-factor, misalignment, ..."""
        return self.name.split(".", 1)[0]

    @property
    def dimensions(self) -> tuple[str, ...]:
        if self.dimension is None:
            return ()
        return (self.dimension,) if isinstance(self.dimension, str) else self.dimension


_ENV = ("environment", "on_off_during_environment")
_SWITCH = ("off_duration", "on_duration")

METRICS: tuple[Metric, ...] = (
    # 5.4.2 bias
    Metric(
        "bias.compensated",
        "5.4.2.2.2a",
        "Compensated bias over T",
        "angular rate",
        required=("observation_time",),
        also=("5.4.2.2.2c",),
    ),
    Metric(
        "bias.uncompensated",
        "5.4.2.2.2b",
        "Uncompensated bias over T",
        "angular rate",
        required=("observation_time",),
        also=("5.4.2.2.2c",),
    ),
    Metric(
        "bias.repeatability.switch-on",
        "5.4.2.2.3a",
        "Bias switch-on to switch-on repeatability",
        "angular rate",
        required=_SWITCH,
        optional=("observation_time",),
    ),
    Metric(
        "bias.repeatability.mechanical",
        "5.4.2.2.3b",
        "Bias repeatability over mechanical environment",
        "angular rate",
        optional=(*_ENV, "observation_time"),
    ),
    Metric(
        "bias.repeatability.thermal-vacuum",
        "5.4.2.2.3c",
        "Bias repeatability over thermal vacuum cycling",
        "angular rate",
        optional=(*_ENV, "observation_time"),
    ),
    Metric(
        "bias.repeatability.irradiation",
        "5.4.2.2.3d",
        "Bias repeatability over irradiation",
        "angular rate",
        optional=(*_ENV, "observation_time"),
    ),
    Metric("bias.max-over-life", "5.4.2.2.4a", "Largest bias over the life", "angular rate"),
    Metric(
        "bias.stability",
        "5.4.2.2.4b",
        "Bias stability over a period",
        "angular rate",
        required=("period",),
        optional=("observation_time",),
    ),
    Metric(
        "bias.thermal-sensitivity",
        "5.4.2.2.5a",
        "Bias change over a temperature range",
        "angular rate",
        required=("temperature_range",),
        also=("5.4.2.2.5c",),
    ),
    Metric(
        "bias.thermal-gradient-sensitivity",
        "5.4.2.2.5b",
        "Bias sensitivity to a temperature slope",
        "rate per temperature rate",
        required=("temperature_range", "temperature_slope"),
        also=("5.4.2.2.5c",),
    ),
    Metric(
        "bias.magnetic-sensitivity",
        "5.4.2.2.6a",
        "Bias sensitivity to magnetic flux density",
        "rate per flux density",
        required=("magnetic_range",),
    ),
    Metric(
        "bias.specific-force-sensitivity",
        "5.4.2.2.6b",
        "Bias sensitivity to specific force",
        "rate per acceleration",
        required=("acceleration_range",),
    ),
    Metric(
        "bias.microvibration-sensitivity",
        "5.4.2.2.6c",
        "Bias change under micro-vibration",
        "angular rate",
        required=("environment",),
    ),
    # 5.4.3 noise
    Metric(
        "noise.psd-template",
        "5.4.3.2a.1",
        "One-sided rate PSD template",
        None,
        required=("points",),
        also=("5.4.3.2a", "5.3b"),
    ),
    Metric(
        "noise.adev-template",
        "5.4.3.2a.2",
        "Allan deviation template",
        None,
        required=("points",),
        optional=("test_duration", "estimate_accuracy"),
        also=("5.4.3.2a", "5.4.3.3c"),
    ),
    Metric(
        "noise.awn",
        "5.4.3.2b.1",
        "Angular white noise at a sampling frequency",
        "angle",
        required=("sampling_frequency",),
    ),
    Metric("noise.quantisation", "5.4.3.2b.2", "Angle quantisation noise Q", "angle"),
    Metric("noise.arw", "5.4.3.2b.3", "Angular random walk N", "angular random walk"),
    Metric(
        "noise.bias-instability", "5.4.3.2b.4", "Bias instability (rate flicker) B", "angular rate"
    ),
    Metric("noise.rrw", "5.4.3.2b.5", "Rate random walk K", "rate random walk"),
    Metric("noise.rate-ramp", "5.4.3.2b.6", "Rate ramp R", "rate ramp"),
    Metric(
        "noise.integrated",
        "5.4.3.2b",
        "Integrated angle noise over a period",
        "angle",
        required=("period",),
    ),
    Metric(
        "noise.integrated-psd",
        "5.4.3.2b",
        "Integrated one-sided rate PSD over a band",
        "angular rate",
        required=("band",),
        optional=("sampling_frequency",),
    ),
    # 5.4.4 scale factor
    Metric(
        "scale-factor.compensated",
        "5.4.4.2.1a",
        "Compensated scale factor initial value accuracy",
        "ratio",
        required=("nominal",),
        also=("5.4.4.2.1c",),
    ),
    Metric(
        "scale-factor.uncompensated",
        "5.4.4.2.1b",
        "Uncompensated scale factor initial value accuracy",
        "ratio",
        required=("nominal",),
        also=("5.4.4.2.1c",),
    ),
    Metric(
        "scale-factor.deadband",
        "5.4.4.2.2a",
        "Measurement deadband limits and largest error",
        "angular rate",
        required=("max_error",),
    ),
    Metric(
        "scale-factor.non-linearity",
        "5.4.4.2.2b",
        "Scale factor non-linearity over an input range",
        "ratio",
        required=("input_range",),
    ),
    Metric(
        "scale-factor.low-rate-non-linearity",
        "5.4.4.2.2c",
        "Scale factor non-linearity at low rates",
        "ratio",
        required=("input_range",),
    ),
    Metric(
        "scale-factor.repeatability.switch-on",
        "5.4.4.2.3a",
        "Scale factor switch-on to switch-on repeatability",
        "ratio",
        required=_SWITCH,
        also=("5.4.4.2.3b",),
    ),
    Metric(
        "scale-factor.repeatability.mechanical",
        "5.4.4.2.3c",
        "Scale factor repeatability over mechanical environment",
        "ratio",
        optional=_ENV,
    ),
    Metric(
        "scale-factor.repeatability.thermal-vacuum",
        "5.4.4.2.3d",
        "Scale factor repeatability over thermal vacuum cycling",
        "ratio",
        optional=_ENV,
    ),
    Metric(
        "scale-factor.repeatability.irradiation",
        "5.4.4.2.3e",
        "Scale factor repeatability over irradiation",
        "ratio",
        optional=_ENV,
    ),
    Metric(
        "scale-factor.stability",
        "5.4.4.2.4a",
        "Scale factor stability over a period",
        "ratio",
        required=("period",),
    ),
    Metric(
        "scale-factor.thermal-sensitivity",
        "5.4.4.2.5a",
        "Scale factor change over a temperature range",
        "ratio",
        required=("temperature_range",),
        also=("5.4.4.2.5b", "5.4.4.2.5c"),
    ),
    # 5.4.5 misalignment (half-cone values, 5.4.5.1b)
    Metric(
        "misalignment.absolute", "5.4.5.2.1a", "Sensing axis alignment error to the MRF", "angle"
    ),
    Metric(
        "misalignment.relative", "5.4.5.2.1b", "Alignment error of the axes to one another", "angle"
    ),
    Metric(
        "misalignment.knowledge.absolute", "5.4.5.2.2a", "Alignment knowledge to the MRF", "angle"
    ),
    Metric(
        "misalignment.knowledge.delivery",
        "5.4.5.2.2b",
        "Alignment knowledge to the ARF at delivery",
        "angle",
    ),
    Metric(
        "misalignment.repeatability.absolute.mechanical",
        "5.4.5.2.3a",
        "Absolute alignment repeatability over mechanical environment",
        "angle",
        optional=_ENV,
    ),
    Metric(
        "misalignment.repeatability.absolute.thermal-vacuum",
        "5.4.5.2.3b",
        "Absolute alignment repeatability over thermal vacuum cycling",
        "angle",
        optional=_ENV,
    ),
    Metric(
        "misalignment.repeatability.relative.mechanical",
        "5.4.5.2.3c",
        "Relative alignment repeatability over mechanical environment",
        "angle",
        optional=_ENV,
    ),
    Metric(
        "misalignment.repeatability.relative.thermal-vacuum",
        "5.4.5.2.3d",
        "Relative alignment repeatability over thermal vacuum cycling",
        "angle",
        optional=_ENV,
    ),
    Metric(
        "misalignment.stability.absolute",
        "5.4.5.2.4a",
        "Absolute alignment stability over a period",
        "angle",
        required=("period",),
    ),
    Metric(
        "misalignment.stability.relative",
        "5.4.5.2.4b",
        "Relative alignment stability over a period",
        "angle",
        required=("period",),
    ),
    Metric(
        "misalignment.thermal-sensitivity.absolute",
        "5.4.5.2.5a",
        "Absolute alignment change over a temperature range",
        "angle",
        required=("temperature_range",),
        also=("5.4.5.2.5c", "5.4.5.2.5e"),
    ),
    Metric(
        "misalignment.thermal-sensitivity.relative",
        "5.4.5.2.5b",
        "Relative alignment change over a temperature range",
        "angle",
        required=("temperature_range",),
        also=("5.4.5.2.5d", "5.4.5.2.5e"),
    ),
    # 5.4.6 datation, synchronisation, latency
    Metric("datation.quantisation", "5.4.6.2.1b", "Time tag quantisation", "time"),
    Metric(
        "datation.scale-factor-error",
        "5.4.6.2.1c",
        "Time tag scale factor error",
        "ratio",
        optional=("period", "temperature_range"),
    ),
    Metric("datation.jitter", "5.4.6.2.1d", "Time tag jitter", "time"),
    Metric(
        "synchronisation.delay",
        "5.4.6.2.2a",
        "Delay from synchronisation command to measurement date",
        "time",
    ),
    Metric(
        "latency.tm-request",
        "5.4.6.2.3a",
        "Latency between data availability and the TM request",
        "time",
    ),
    Metric(
        "latency.availability",
        "5.4.6.2.3b",
        "Latency from measurement date to availability on the bus",
        "time",
    ),
    # 4.3, 4.4, 5.4.7, 5.4.8 start-up and warm-up
    Metric(
        "start-up.duration",
        "4.3.1a",
        "Longest time from switch-on to valid output",
        "time",
        also=("4.3.1b",),
    ),
    Metric(
        "start-up.rate-error",
        "5.4.7.2a",
        "Rate error at the end of start-up",
        "ratio",
        required=("absolute_error",),
    ),
    Metric("warm-up.duration", "4.4.1a", "Longest time from switch-on to full performance", "time"),
    Metric(
        "warm-up.integrated-drift", "5.4.8.2a", "Largest integrated drift over warm-up", "angle"
    ),
    # 5.4.9 to 5.4.13
    Metric(
        "output.bandwidth",
        "5.4.9.1a",
        "Measured output bandwidth",
        "frequency",
        bound="lower",
        required=("output",),
        also=("4.9.1d",),
    ),
    Metric(
        "anti-aliasing.template",
        "5.4.10.2a",
        "Anti-aliasing filter frequency template",
        None,
        required=("filter_frequency", "points"),
    ),
    Metric(
        "output.quantisation",
        "5.4.11.1a",
        "Data quantisation (one LSB)",
        ("angle", "angular rate"),
        required=("output",),
    ),
    Metric(
        "failure-detection.coverage",
        "5.4.12.1a",
        "Failure detection coverage",
        "ratio",
        bound="lower",
    ),
    Metric(
        "failure-detection.degraded-envelope",
        "5.4.12.1b",
        "Performance envelope under a degrading failure",
        None,
        required=("text",),
    ),
    Metric(
        "failure-detection.false-alarm",
        "5.4.12.1c",
        "Risk of false alarm of failure detection",
        "ratio",
    ),
    Metric("stimulation.resolution", "5.4.13.1a", "Stimulation resolution", "angular rate"),
    Metric(
        "stimulation.scale-factor-error", "5.4.13.1a", "Stimulation scale factor error", "ratio"
    ),
    # a free-text requirement for what no metric covers (functional needs, agreements)
    Metric("statement", "", "Free-text requirement", None, required=("text",)),
)

METRICS_BY_NAME: dict[str, Metric] = {metric.name: metric for metric in METRICS}


def metrics_matching(pattern: str) -> list[Metric]:
    """Metrics whose name matches ``bias.*`` style globs (the catalogue's references use them)."""
    from fnmatch import fnmatchcase

    return [metric for metric in METRICS if fnmatchcase(metric.name, pattern)]
