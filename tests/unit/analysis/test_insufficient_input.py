"""Input that cannot support an estimate ends in an AnalysisError that says what the test
must contain (too short, one rate only, no negative rates, constant temperature, one
orientation)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest

from ecssgyro.analysis import bias, frequency, misalignment, scale_factor, timing
from ecssgyro.core.errors import AnalysisError


def run(rate: float, seconds: float = 100.0) -> scale_factor.RateRun:
    t = np.arange(0.0, seconds, 0.01)
    return scale_factor.RateRun(t, np.full(len(t), rate), rate)


def static(n: int) -> bias.BiasEstimate:
    return bias.estimate_bias(np.arange(float(n)), np.zeros(n))


CASES: dict[str, Callable[[], object]] = {
    "too short for a bias": lambda: bias.estimate_bias(np.arange(8.0), np.zeros(8)),
    "shorter than one window": lambda: bias.bias_per_window(np.arange(50.0), np.zeros(50), 100.0),
    "too short for the ADEV minimum": lambda: bias.advised_observation_time(
        np.arange(20.0), np.zeros(20)
    ),
    "one rate only": lambda: scale_factor.fit_scale_factor([run(1.0), run(1.0)]),
    "no negative rates": lambda: scale_factor.fit_scale_factor([run(1.0), run(2.0)]),
    "less than a revolution": lambda: scale_factor.run_mean(run(0.01)),
    "constant temperature (bias)": lambda: bias.thermal_sensitivity(
        [293.0, 293.0], [static(20), static(20)]
    ),
    "constant temperature (scale factor)": lambda: scale_factor.thermal_sensitivity(
        [293.0, 293.0],
        [scale_factor.fit_scale_factor([run(-1.0), run(1.0)])] * 2,
    ),
    "one temperature ramp sign": lambda: bias.gradient_sensitivity(
        [bias.TemperatureRamp(np.arange(100.0), np.zeros(100), 293.0 + 0.01 * np.arange(100.0))]
    ),
    "one orientation": lambda: misalignment.misalignment([run(-1.0), run(1.0)], []),
    "one table rate, bias unknown": lambda: misalignment.axis_projection([run(1.0)]),
    "coplanar positions": lambda: misalignment.multi_axis_alignment(
        [misalignment.Position(np.array([r, 0.0, 0.0]), np.zeros(3)) for r in (1, -1, 2, -2)],
        np.eye(3),
    ),
    "one sine frequency": lambda: frequency.output_bandwidth(
        [frequency.ResponsePoint(1.0, 1.0, 0.0, 0.0, 0.0)]
    ),
    "one stimulus level": lambda: frequency.stimulation(np.zeros(5), np.zeros(5)),
    "time tag too short": lambda: timing.time_tag_scale_factor([0.0, 1.0], [0.0, 1.0]),
    "warm-up not settled": lambda: timing.warm_up(
        np.arange(1000.0), 1e-6 * np.arange(1000.0), tolerance=1e-7, window=10.0
    ),
    "no repeat run": lambda: bias.switch_on_repeatability([static(20)]),
}


@pytest.mark.parametrize("case", list(CASES))
def test_says_what_the_test_must_contain(case: str) -> None:
    with pytest.raises(AnalysisError) as error:
        CASES[case]()
    assert "the test must" in str(error.value), str(error.value)
