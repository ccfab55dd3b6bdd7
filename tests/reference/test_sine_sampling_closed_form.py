"""Sine response (5.4.9.2a) of an ideal 2nd-order Butterworth, against the closed form.

The table rate is A sin(2 pi f t); the applied_rate column holds its mean over each output
interval dt, dated at the interval's end: A sinc(pi f dt) sin(2 pi f (t - dt/2)). The
filter's steady-state output is A |H| sin(2 pi f t + arg H), with
H(s) = wc^2 / (s^2 + sqrt(2) wc s + wc^2). A filtered output reads it at the sample
instants; a raw output integrates it over the interval like the applied column. Both must
give |H| and arg H, and the -3 dB frequency wc / 2 pi up to the log-frequency interpolation
between the tested frequencies (12.19 Hz for the tests below, as computed here).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from ecssgyro.analysis.frequency import (
    ResponsePoint,
    applied_rate_at_sample_instants,
    fit_sine,
    output_bandwidth,
    sine_response,
)
from ecssgyro.core.errors import AnalysisError

CUTOFF = 12.24  # Hz, the demo FMM's 1.02 x 12 Hz
SAMPLING = 50.0  # Hz
DT = 1.0 / SAMPLING
FREQUENCIES = (1.0, 5.0, 8.0, 10.0, 12.0, 15.0, 20.0)


def butterworth(f: float) -> complex:
    s, wc = 2j * math.pi * f, 2 * math.pi * CUTOFF
    return wc**2 / (s**2 + math.sqrt(2) * wc * s + wc**2)


def sinc(f: float) -> float:
    x = math.pi * f * DT
    return math.sin(x) / x


def records(f: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:  # type: ignore[type-arg]
    """Time tags, applied interval means, instantaneous and integrated filter outputs."""
    t = np.arange(1, 10 * int(SAMPLING) + 1) * DT
    h = butterworth(f)
    applied = sinc(f) * np.sin(2 * math.pi * f * (t - DT / 2))
    instantaneous = abs(h) * np.sin(2 * math.pi * f * t + np.angle(h))
    integrated = abs(h) * sinc(f) * np.sin(2 * math.pi * f * (t - DT / 2) + np.angle(h))
    return t, applied, instantaneous, integrated


def interpolated_crossing() -> float:
    """The -3 dB point the log-frequency interpolation finds on the exact gains."""
    db = [20 * math.log10(abs(butterworth(f) / butterworth(FREQUENCIES[0]))) for f in FREQUENCIES]
    j = next(i for i, d in enumerate(db) if d <= -3.0)
    f1, f2 = FREQUENCIES[j - 1], FREQUENCIES[j]
    return f1 * (f2 / f1) ** ((-3.0 - db[j - 1]) / (db[j] - db[j - 1]))


def responses(instantaneous: bool) -> list[ResponsePoint]:
    points = []
    for f in FREQUENCIES:
        t, applied, read, integrated = records(f)
        output = read if instantaneous else integrated
        points.append(sine_response(t, applied, output, f, instantaneous_output=instantaneous))
    return points


@pytest.mark.parametrize("instantaneous", [True, False], ids=["filtered", "raw"])
def test_gain_and_phase_are_the_filters(instantaneous: bool) -> None:
    for point in responses(instantaneous):
        h = butterworth(point.frequency)
        assert point.gain == pytest.approx(abs(h), rel=1e-9)
        assert point.phase == pytest.approx(np.angle(h), abs=1e-9)


@pytest.mark.parametrize("instantaneous", [True, False], ids=["filtered", "raw"])
def test_bandwidth_is_the_cutoff(instantaneous: bool) -> None:
    expected = interpolated_crossing()
    assert abs(expected - CUTOFF) < 0.06  # the interpolation's own error
    assert output_bandwidth(responses(instantaneous)).estimate == pytest.approx(expected, rel=1e-6)


def test_uncorrected_comparison_is_biased_by_the_interval_mean() -> None:
    """The bias found on the demo: the instantaneous output over the interval means reads
    the gain high by 1/sinc(pi f dt) (1/0.757 at 20 Hz) and the lag short by pi f dt."""
    for f in (1.0, 20.0):
        t, applied, read, _ = records(f)
        biased = sine_response(t, applied, read, f)
        h = butterworth(f)
        assert biased.gain == pytest.approx(abs(h) / sinc(f), rel=1e-9)
        assert biased.phase == pytest.approx(np.angle(h) + math.pi * f * DT, abs=1e-9)
    assert sinc(20.0) == pytest.approx(0.7568, abs=1e-4)
    points = []
    for f in FREQUENCIES:
        t, applied, read, _ = records(f)
        points.append(sine_response(t, applied, read, f))
    assert output_bandwidth(points).estimate == pytest.approx(13.57, abs=0.01)


def test_instants_from_interval_means() -> None:
    t, applied, _, _ = records(20.0)
    at_instants = applied_rate_at_sample_instants(fit_sine(t, applied, 20.0), DT)
    assert at_instants.amplitude == pytest.approx(1.0, rel=1e-9)
    assert at_instants.phase == pytest.approx(0.0, abs=1e-9)
    with pytest.raises(AnalysisError, match="half the sampling frequency"):
        applied_rate_at_sample_instants(fit_sine(t, applied, 20.0), 1 / 40.0)
