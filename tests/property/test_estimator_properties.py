"""Properties of the clause 5.4 estimators over many generated cases (hypothesis)."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from ecssgyro.analysis.earth import direction_from_azimuth_elevation, earth_rate_on_axis
from ecssgyro.analysis.frequency import AnalogFilter, AntiAliasingTemplate, check_declared_filter
from ecssgyro.analysis.scale_factor import RunMean, fit_scale_factor
from ecssgyro.core.constants import EARTH_RATE
from ecssgyro.verify.statistics import performance_value

latitudes = st.floats(-math.pi / 2, math.pi / 2)
angles = st.floats(-math.pi, math.pi)


@given(latitudes, angles, st.floats(-math.pi / 2, math.pi / 2))
def test_earth_rate_squares_sum_over_orthogonal_axes(lat: float, az: float, el: float) -> None:
    u = direction_from_azimuth_elevation(az, el)
    helper = np.array([1.0, 0.0, 0.0]) if abs(u[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    v = np.cross(u, helper)
    v /= np.linalg.norm(v)
    w = np.cross(u, v)
    total = sum(earth_rate_on_axis(a, lat).estimate ** 2 for a in (u, v, w))
    assert math.isclose(total, EARTH_RATE**2, rel_tol=1e-12)
    assert abs(earth_rate_on_axis(u, lat).estimate) <= EARTH_RATE * (1 + 1e-12)


@given(
    st.floats(-5000.0, 5000.0),  # scale factor error, ppm
    st.floats(-1e-4, 1e-4),  # bias, rad/s
    st.lists(st.floats(0.01, 10.0), min_size=1, max_size=4),  # rate magnitudes, rad/s
)
def test_scale_factor_recovered_exactly(
    error_ppm: float, bias: float, magnitudes: list[float]
) -> None:
    rates = [*magnitudes, *(-m for m in magnitudes)]
    runs = [
        RunMean(w, (w + bias) / (1 + error_ppm * 1e-6), 0.0, 1.0, 1.0, 100, None) for w in rates
    ]
    fit = fit_scale_factor(runs)
    assert math.isclose(fit.error_ppm, error_ppm, abs_tol=1e-5)
    assert math.isclose(fit.bias, bias, abs_tol=1e-12)
    assert fit.positive


@settings(max_examples=30)
@given(st.integers(1, 6), st.floats(0.8, 1.5))
def test_butterworth_gain_at_fr_follows_closed_form(order: int, ratio: float) -> None:
    template = AntiAliasingTemplate(filter_frequency=10.0, sampling_frequency=100.0)
    check = check_declared_filter(AnalogFilter.butterworth(order, ratio * 10.0), template)
    at_fr = next(p for p in check.points if p.name == "gain at Fr")
    expected = -10 * math.log10(1 + ratio ** (-2 * order))
    assert math.isclose(at_fr.value, expected, abs_tol=1e-9)


@given(st.lists(st.floats(-1e3, 1e3), min_size=2, max_size=50))
def test_performance_types_are_ordered(values: list[float]) -> None:
    maximum = performance_value(values, "max").value
    assert performance_value(values, "peak-to-peak").value <= 2 * maximum + 1e-9
    assert performance_value(values, "1-sigma").value <= maximum * math.sqrt(len(values)) + 1e-9
