"""Bandwidth from sine tests (5.4.9.2) and stimulation (5.4.13)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ecssgyro.analysis.frequency import fit_sine, output_bandwidth, sine_response, stimulation
from ecssgyro.core.errors import AnalysisError


def first_order_point(f: float, cutoff: float, noise: float = 0.0, seed: int = 0):  # type: ignore[no-untyped-def]
    fs = 2000.0
    t = np.arange(0.0, 20.0 / f, 1 / fs) if f < 50 else np.arange(0.0, 1.0, 1 / fs)
    h = 1 / (1 + 1j * f / cutoff)
    applied = 0.1 * np.sin(2 * math.pi * f * t)
    rng = np.random.default_rng(seed)
    output = 0.1 * abs(h) * np.sin(2 * math.pi * f * t + np.angle(h)) + noise * rng.standard_normal(
        len(t)
    )
    return sine_response(t, applied, output, f)


def test_sine_fit_exact() -> None:
    t = np.arange(0, 2, 0.001)
    fit = fit_sine(t, 0.3 + 2.0 * np.sin(2 * math.pi * 5 * t - 0.4), 5.0)
    assert fit.amplitude == pytest.approx(2.0, abs=1e-12)
    assert fit.phase == pytest.approx(-0.4, abs=1e-12)
    assert fit.offset == pytest.approx(0.3, abs=1e-12)


def test_gain_and_phase_of_first_order() -> None:
    point = first_order_point(20.0, 20.0)
    assert point.gain_db == pytest.approx(-3.0103, abs=1e-4)
    assert math.degrees(point.phase) == pytest.approx(-45.0, abs=1e-6)


def test_minus_3db_frequency() -> None:
    points = [first_order_point(f, 20.0) for f in (1.0, 5.0, 10.0, 15.0, 19.0, 21.0, 30.0)]
    result = output_bandwidth(points)
    assert not result.beyond_tested_range
    assert result.estimate == pytest.approx(20.0, rel=2e-3)
    noisy = output_bandwidth(
        [
            first_order_point(f, 20.0, noise=1e-3, seed=i)
            for i, f in enumerate((1.0, 5.0, 10.0, 19.0, 21.0, 30.0))
        ]
    )
    assert abs(noisy.estimate - 20.0) < 3 * noisy.uncertainty + 0.05


def test_bandwidth_beyond_tested_range() -> None:
    result = output_bandwidth([first_order_point(f, 200.0) for f in (1.0, 10.0)])
    assert result.beyond_tested_range and result.estimate == 10.0
    with pytest.raises(AnalysisError, match="two frequencies"):
        output_bandwidth([first_order_point(1.0, 20.0)])


def test_stimulation() -> None:
    lsb = 1e-6
    stimulus = np.repeat(np.arange(0, 20) * 5e-7, 50)
    output = np.round(stimulus * 1.01 / lsb) * lsb
    result = stimulation(stimulus, output)
    assert result.scale_factor_error == pytest.approx(0.01, abs=0.03)
    assert result.unresolved_step == pytest.approx(5e-7)  # half an LSB is not always seen
    exact = stimulation(stimulus, stimulus * 1.01 + 2e-7)
    assert exact.scale_factor_error == pytest.approx(0.01, abs=1e-9)
    assert exact.resolution == pytest.approx(5e-7)
    with pytest.raises(AnalysisError, match="staircase"):
        stimulation(np.zeros(10), np.zeros(10))
