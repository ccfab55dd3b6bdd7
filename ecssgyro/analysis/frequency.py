"""Frequency-domain estimators: output bandwidth from sine tests (5.4.9.2), the anti-aliasing
template check (5.4.10.2) and the stimulation function (5.4.13).

Frequencies in Hz, phases in rad, gains as ratios except where a name ends in `_db`. The
gain of a response is output amplitude over input amplitude; the phase is output minus
input, so a lagging filter has a negative phase.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt
from scipy import signal as sps

from ecssgyro.analysis.common import (
    as_array,
    least_squares,
    line_fit,
    same_length,
)
from ecssgyro.core.arrays import FloatArray
from ecssgyro.core.errors import AnalysisError

ComplexArray = npt.NDArray[np.complex128]
DB_PER_NEPER = 20.0 / math.log(10.0)


def to_db(gain: float | FloatArray | ComplexArray) -> FloatArray:
    """Gain ratio in decibels (20 log10)."""
    return np.asarray(20.0 * np.log10(np.abs(gain)), dtype=np.float64)


@dataclass(frozen=True)
class SineFit:
    """offset + amplitude * sin(2 pi f t + phase), fitted by least squares at known f."""

    frequency: float
    amplitude: float
    phase: float
    offset: float
    amplitude_uncertainty: float
    phase_uncertainty: float
    residual_rms: float


def fit_sine(time: npt.ArrayLike, values: npt.ArrayLike, frequency: float) -> SineFit:
    """Fit a sine of known frequency; the record should hold whole periods (5.4.9.2)."""
    t = as_array(time, "time")
    y = as_array(values, "values")
    n = same_length(time=t, values=y)
    if n < 4 or frequency <= 0:
        raise AnalysisError(
            "a sine fit needs at least four samples and a positive frequency",
            hint="the test must contain several periods of the sinusoidal input",
        )
    omega_t = 2 * math.pi * frequency * t
    design = np.column_stack([np.sin(omega_t), np.cos(omega_t), np.ones(n)])
    fit = least_squares(design, y)
    a, b, offset = fit.parameters
    amplitude = math.hypot(a, b)
    if amplitude == 0.0:
        raise AnalysisError(f"no signal at {frequency:g} Hz in the record")
    sigma = math.sqrt(max(float(fit.covariance[0, 0] + fit.covariance[1, 1]) / 2, 0.0))
    return SineFit(
        frequency=frequency,
        amplitude=amplitude,
        phase=math.atan2(b, a),
        offset=float(offset),
        amplitude_uncertainty=sigma,
        phase_uncertainty=sigma / amplitude,
        residual_rms=float(np.sqrt(np.mean(fit.residuals**2))),
    )


@dataclass(frozen=True)
class ResponsePoint:
    """Gain and phase of the output against the applied motion at one frequency."""

    frequency: float
    gain: float
    phase: float
    gain_uncertainty: float
    phase_uncertainty: float

    @property
    def gain_db(self) -> float:
        return float(to_db(self.gain))


def applied_rate_at_sample_instants(mean_fit: SineFit, sample_interval: float) -> SineFit:
    """The sine of the table rate at the sample instants, from the fit of its interval means.

    The `applied_rate` column holds the table rate averaged over each output interval, the
    sample dated at the interval's end (the record contract, as the FMM writes it). The mean
    of a sine over an interval dt ending at t is the sine at t scaled by
    sinc(pi f dt) = sin(pi f dt) / (pi f dt) and delayed by dt / 2. An output read at one
    instant per sample (a filtered output) compares with the table rate at that instant, so
    the reference of its gain and phase (5.4.9.2a) undoes both: amplitude over the sinc,
    phase plus pi f dt. Only below Fs/2, where the sampled sine is not an alias.
    """
    x = math.pi * mean_fit.frequency * sample_interval
    if not (sample_interval > 0 and x < math.pi / 2):
        raise AnalysisError(
            f"a {mean_fit.frequency:g} Hz sine sampled every {sample_interval:g} s is at or "
            "above half the sampling frequency: its interval means cannot give the applied "
            "rate at the sample instants",
            hint="the sine frequencies must stay below half the output sampling frequency",
        )
    gain = math.sin(x) / x
    return SineFit(
        frequency=mean_fit.frequency,
        amplitude=mean_fit.amplitude / gain,
        phase=mean_fit.phase + x,
        offset=mean_fit.offset,
        amplitude_uncertainty=mean_fit.amplitude_uncertainty / gain,
        phase_uncertainty=mean_fit.phase_uncertainty,
        residual_rms=mean_fit.residual_rms / gain,
    )


def sine_response(
    time: npt.ArrayLike,
    applied_rate: npt.ArrayLike,
    output_rate: npt.ArrayLike,
    frequency: float,
    *,
    instantaneous_output: bool = False,
    sample_interval: float | None = None,
) -> ResponsePoint:
    """One sine test: fit the applied and the measured rate and compare (5.4.9.2a).

    `applied_rate` is the table rate averaged over each sample interval. An integrated
    (raw increment) output is a mean over the same interval and compares with it as is; an
    `instantaneous_output` (a filtered output read once per sample) compares with the table
    rate at the sample instants (`applied_rate_at_sample_instants`), the interval being
    `sample_interval` or else the median spacing of `time`.
    """
    applied = fit_sine(time, applied_rate, frequency)
    measured = fit_sine(time, output_rate, frequency)
    if instantaneous_output:
        if sample_interval is None:
            sample_interval = float(np.median(np.diff(as_array(time, "time"))))
        applied = applied_rate_at_sample_instants(applied, sample_interval)
    gain = measured.amplitude / applied.amplitude
    phase = (measured.phase - applied.phase + math.pi) % (2 * math.pi) - math.pi
    return ResponsePoint(
        frequency=frequency,
        gain=gain,
        phase=phase,
        gain_uncertainty=gain
        * math.hypot(
            measured.amplitude_uncertainty / measured.amplitude,
            applied.amplitude_uncertainty / applied.amplitude,
        ),
        phase_uncertainty=math.hypot(measured.phase_uncertainty, applied.phase_uncertainty),
    )


@dataclass(frozen=True)
class Bandwidth:
    """The -3 dB frequency of the measured output (5.4.9), relative to the lowest tested
    frequency's gain. When the gain never falls by 3 dB, `estimate` is the highest tested
    frequency and `beyond_tested_range` is True: the bandwidth is at least that."""

    estimate: float
    uncertainty: float
    beyond_tested_range: bool
    reference_gain: float
    points: tuple[ResponsePoint, ...]


def output_bandwidth(points: Sequence[ResponsePoint]) -> Bandwidth:
    """Interpolate the -3 dB crossing in log frequency between the bracketing tests (5.4.9.2)."""
    ordered = tuple(sorted(points, key=lambda p: p.frequency))
    if len(ordered) < 2:
        raise AnalysisError(
            "the bandwidth needs sine tests at two frequencies at least",
            hint="the test must contain sine inputs from low frequency up to the bandwidth",
        )
    reference = ordered[0].gain
    relative_db = np.array([float(to_db(p.gain / reference)) for p in ordered])
    below = np.flatnonzero(relative_db <= -3.0)
    if len(below) == 0:
        return Bandwidth(ordered[-1].frequency, 0.0, True, reference, ordered)
    j = int(below[0])
    if j == 0:
        raise AnalysisError("the gain is already 3 dB down at the lowest tested frequency")
    f1, f2 = ordered[j - 1].frequency, ordered[j].frequency
    d1, d2 = relative_db[j - 1], relative_db[j]
    fraction = (-3.0 - d1) / (d2 - d1)
    crossing = f1 * (f2 / f1) ** fraction
    u_db = DB_PER_NEPER * max(
        ordered[j - 1].gain_uncertainty / ordered[j - 1].gain,
        ordered[j].gain_uncertainty / ordered[j].gain,
    )
    uncertainty = crossing * math.log(f2 / f1) * u_db / abs(d2 - d1)
    return Bandwidth(crossing, uncertainty, False, reference, ordered)


@dataclass(frozen=True)
class AntiAliasingTemplate:
    """Frequency template of 5.4.10.2; the defaults are the example figures of its note.

    `static_gain_tolerance_db` is ours: the note gives 0 dB without a tolerance.
    """

    filter_frequency: float
    sampling_frequency: float
    static_gain_db: float = 0.0
    static_gain_tolerance_db: float = 0.1
    max_phase: float = math.radians(6.0)
    phase_frequency_ratio: float = 1.0 / 16.0
    max_overshoot_db: float = 3.0
    min_gain_at_filter_frequency_db: float = -3.0
    max_gain_at_stop_db: float = -14.0
    stop_frequency_ratio: float = 6.25

    def __post_init__(self) -> None:
        if not (self.filter_frequency > 0 and self.sampling_frequency > 0):
            raise AnalysisError("the filter and sampling frequencies must be positive")


@dataclass(frozen=True)
class TemplatePoint:
    """One template check: the value found, the limit, the margin (positive = passes)."""

    name: str
    frequency: float
    value: float
    limit: float
    margin: float
    unit: str

    @property
    def passed(self) -> bool:
        return self.margin >= 0.0


@dataclass(frozen=True)
class AntiAliasingCheck:
    """The template checked point by point (5.4.10.2)."""

    template: AntiAliasingTemplate
    points: tuple[TemplatePoint, ...]
    source: str
    notes: tuple[str, ...] = ()

    @property
    def passed(self) -> bool:
        return all(p.passed for p in self.points)

    @property
    def failed(self) -> tuple[TemplatePoint, ...]:
        return tuple(p for p in self.points if not p.passed)


Response = Callable[[FloatArray], ComplexArray]


def check_response(
    response: Response,
    template: AntiAliasingTemplate,
    *,
    source: str = "response",
    overshoot_grid: FloatArray | None = None,
) -> AntiAliasingCheck:
    """Evaluate a complex frequency response H(f) against the template (5.4.10.2)."""
    fr, fs = template.filter_frequency, template.sampling_frequency
    phase_at = fr * template.phase_frequency_ratio
    stop_at = fr * template.stop_frequency_ratio
    grid = (
        overshoot_grid
        if overshoot_grid is not None
        else np.geomspace(fr * 1e-4, max(stop_at, fs / 2), 4000)
    )
    static = float(to_db(response(np.array([fr * 1e-6]))[0]))
    phase = abs(float(np.angle(response(np.array([phase_at]))[0])))
    peak = float(np.max(to_db(response(grid))))
    at_fr = float(to_db(response(np.array([fr]))[0]))
    at_stop = float(to_db(response(np.array([stop_at]))[0]))
    points = (
        TemplatePoint(
            "static gain",
            0.0,
            static,
            template.static_gain_db,
            template.static_gain_tolerance_db - abs(static - template.static_gain_db),
            "dB",
        ),
        TemplatePoint(
            "phase at Fr/16" if template.phase_frequency_ratio == 1 / 16 else "phase",
            phase_at,
            phase,
            template.max_phase,
            template.max_phase - phase,
            "rad",
        ),
        TemplatePoint(
            "overshoot",
            float(grid[int(np.argmax(to_db(response(grid))))]),
            peak,
            template.max_overshoot_db,
            template.max_overshoot_db - peak,
            "dB",
        ),
        TemplatePoint(
            "gain at Fr",
            fr,
            at_fr,
            template.min_gain_at_filter_frequency_db,
            at_fr - template.min_gain_at_filter_frequency_db,
            "dB",
        ),
        TemplatePoint(
            f"gain at {template.stop_frequency_ratio:g} Fr",
            stop_at,
            at_stop,
            template.max_gain_at_stop_db,
            template.max_gain_at_stop_db - at_stop,
            "dB",
        ),
        TemplatePoint("Fr below Fs/2", fr, fr, fs / 2, fs / 2 - fr, "Hz"),
    )
    return AntiAliasingCheck(template=template, points=points, source=source)


@dataclass(frozen=True)
class DigitalFilter:
    """A declared digital filter: transfer function b/a in z at the sampling frequency."""

    b: tuple[float, ...]
    a: tuple[float, ...]
    sampling_frequency: float
    delay: float = 0.0

    def response(self, frequency: FloatArray) -> ComplexArray:
        _, h = sps.freqz(self.b, self.a, worN=frequency, fs=self.sampling_frequency)
        return _delayed(np.asarray(h, dtype=np.complex128), frequency, self.delay)


@dataclass(frozen=True)
class AnalogFilter:
    """A declared analog filter by zeros, poles (rad/s, s-plane) and gain."""

    zeros: tuple[complex, ...]
    poles: tuple[complex, ...]
    gain: float
    delay: float = 0.0
    label: str = field(default="analog zpk")

    @classmethod
    def butterworth(cls, order: int, cutoff: float, delay: float = 0.0) -> AnalogFilter:
        """Butterworth low-pass of `order` with its -3 dB point at `cutoff` Hz."""
        if order < 1 or cutoff <= 0:
            raise AnalysisError("a Butterworth filter needs an order >= 1 and a positive cut-off")
        z, p, k = sps.butter(order, 2 * math.pi * cutoff, analog=True, output="zpk")
        return cls(
            tuple(complex(v) for v in z),
            tuple(complex(v) for v in p),
            float(k),
            delay,
            f"Butterworth order {order}, cut-off {cutoff:g} Hz",
        )

    def response(self, frequency: FloatArray) -> ComplexArray:
        _, h = sps.freqs_zpk(
            np.array(self.zeros, dtype=np.complex128),
            np.array(self.poles, dtype=np.complex128),
            [self.gain],
            worN=2 * math.pi * frequency,
        )
        return _delayed(np.asarray(h, dtype=np.complex128), frequency, self.delay)


def _delayed(h: ComplexArray, frequency: FloatArray, delay: float) -> ComplexArray:
    """A pure delay, e.g. the half sample of an integrate-and-dump increment output."""
    if delay == 0.0:
        return h
    return np.asarray(h * np.exp(-2j * math.pi * frequency * delay), dtype=np.complex128)


def check_declared_filter(
    declared: DigitalFilter | AnalogFilter, template: AntiAliasingTemplate
) -> AntiAliasingCheck:
    """Template check of a filter declared by its coefficients (5.4.10.2)."""
    if isinstance(declared, DigitalFilter):
        if declared.sampling_frequency != template.sampling_frequency:
            raise AnalysisError(
                "the digital filter is declared at another sampling frequency than the template"
            )
        grid = np.linspace(template.filter_frequency * 1e-4, template.sampling_frequency / 2, 4000)
        check = check_response(
            declared.response, template, source="digital b/a", overshoot_grid=grid
        )
        stop = template.filter_frequency * template.stop_frequency_ratio
        fs = template.sampling_frequency
        if stop > fs / 2:
            alias = abs(stop - fs * round(stop / fs))
            note = (
                f"{stop:g} Hz is above Fs/2: a filter running at Fs shows there its response at"
                f" the alias {alias:g} Hz"
            )
            check = AntiAliasingCheck(check.template, check.points, check.source, (note,))
        return check
    return check_response(declared.response, template, source=declared.label)


def check_measured_response(
    frequencies: npt.ArrayLike,
    gains: npt.ArrayLike,
    phases: npt.ArrayLike,
    template: AntiAliasingTemplate,
) -> AntiAliasingCheck:
    """Template check of a measured response, interpolated in log frequency.

    The measurements must reach from below Fr/16 (the lowest stands for the static gain) to
    6.25 Fr.
    """
    f = as_array(frequencies, "frequencies")
    gain = as_array(gains, "gains")
    phase = as_array(phases, "phases")
    same_length(frequencies=f, gains=gain, phases=phase)
    order = np.argsort(f)
    f, gain, phase = f[order], gain[order], np.unwrap(phase[order])
    fr = template.filter_frequency
    low, high = fr * template.phase_frequency_ratio, fr * template.stop_frequency_ratio
    if len(f) < 3 or f[0] > low or f[-1] < high:
        raise AnalysisError(
            f"the measured response covers {f[0]:g}-{f[-1]:g} Hz",
            hint=f"the test must contain frequencies from {low:g} Hz or less to {high:g} Hz",
        )
    log_f = np.log(f)
    gain_db = to_db(gain)

    def response(at: FloatArray) -> ComplexArray:
        at = np.clip(at, f[0], f[-1])
        g = 10 ** (np.interp(np.log(at), log_f, gain_db) / 20.0)
        return np.asarray(g * np.exp(1j * np.interp(np.log(at), log_f, phase)), dtype=np.complex128)

    return check_response(response, template, source="measured response", overshoot_grid=f)


@dataclass(frozen=True)
class Stimulation:
    """Stimulation function (5.4.13): output against the electrical stimulus.

    `scale_factor_error` is output over stimulus minus one. `resolution` is the smallest
    stimulus step that moved the output by at least half of it; `unresolved_step` the
    largest tested step that did not, if any.
    """

    scale_factor_error: float
    scale_factor_error_uncertainty: float
    offset: float
    resolution: float | None
    unresolved_step: float | None
    levels: FloatArray
    level_outputs: FloatArray

    @property
    def estimate(self) -> float:
        return self.scale_factor_error

    @property
    def uncertainty(self) -> float:
        return self.scale_factor_error_uncertainty


def stimulation(stimulus: npt.ArrayLike, output: npt.ArrayLike) -> Stimulation:
    """Fit output = (1 + error) * stimulus + offset and probe the staircase steps (5.4.13.2)."""
    s = as_array(stimulus, "stimulus")
    y = as_array(output, "output")
    same_length(stimulus=s, output=y)
    levels = np.unique(s)
    if len(levels) < 2:
        raise AnalysisError(
            "the stimulation needs two stimulus levels at least",
            hint="the test must contain a staircase of stimulus values",
        )
    fit = line_fit(s, y, what="the stimulation scale factor")
    outputs = np.array([float(np.mean(y[s == level])) for level in levels])
    steps = np.diff(levels)
    moved = np.abs(np.diff(outputs)) >= 0.5 * abs(fit.slope) * steps
    resolved = steps[moved]
    unresolved = steps[~moved]
    return Stimulation(
        scale_factor_error=fit.slope - 1.0,
        scale_factor_error_uncertainty=fit.slope_uncertainty,
        offset=fit.intercept,
        resolution=float(np.min(resolved)) if len(resolved) else None,
        unresolved_step=float(np.max(unresolved)) if len(unresolved) else None,
        levels=levels,
        level_outputs=outputs,
    )
