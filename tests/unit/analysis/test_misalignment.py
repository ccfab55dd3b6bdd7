"""Misalignment estimators (5.4.5.3) on synthetic motion-table runs with known truth."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ecssgyro.analysis.misalignment import (
    Position,
    alignment_change,
    alignment_spread,
    alignment_thermal_sensitivity,
    axis_projection,
    misalignment,
    multi_axis_alignment,
)
from ecssgyro.analysis.scale_factor import RateRun
from ecssgyro.core.constants import EARTH_RATE
from ecssgyro.core.errors import AnalysisError

DEG = math.pi / 180
LATITUDE = 43.6 * DEG
ALONG_TABLE = EARTH_RATE * math.sin(LATITUDE)  # table axis vertical
ACROSS_TABLE = EARTH_RATE * math.cos(LATITUDE)


def true_axis(mx: float, my: float) -> np.ndarray:
    vector = np.array([mx, my, 1.0])
    return vector / np.linalg.norm(vector)


def perpendicular_run(
    axis: np.ndarray,
    table_along: int,
    rate_deg_s: float,
    *,
    bias: float = 1e-6,
    noise: float = 0.0,
    seed: int = 0,
) -> RateRun:
    """Table axis along X_SRF (table_along=0) or Y_SRF (1), table vertical."""
    w = rate_deg_s * DEG
    t = np.arange(0.0, 2 * 2 * math.pi / abs(w) + 0.5, 0.01)
    projection = axis[table_along]
    across = math.sqrt(1 - projection**2)
    rng = np.random.default_rng(seed)
    output = (
        (w + ALONG_TABLE) * projection
        + ACROSS_TABLE * across * np.cos(w * t + 0.3)
        + bias
        + noise * rng.standard_normal(len(t))
    )
    return RateRun(t, output, w, ALONG_TABLE)


def test_half_cone_exact() -> None:
    axis = true_axis(1e-3, -5e-4)
    x_runs = [perpendicular_run(axis, 0, r) for r in (-20.0, 20.0)]
    y_runs = [perpendicular_run(axis, 1, r) for r in (-20.0, 20.0)]
    result = misalignment(x_runs, y_runs)
    assert result.projection_x.estimate == pytest.approx(math.asin(axis[0]), abs=1e-12)
    assert result.projection_y.estimate == pytest.approx(math.asin(axis[1]), abs=1e-12)
    assert result.half_cone == pytest.approx(math.hypot(math.asin(axis[0]), math.asin(axis[1])))


def test_half_cone_with_noise_within_uncertainty() -> None:
    axis = true_axis(2e-4, 3e-4)
    misses = 0
    for seed in range(10):
        x_runs = [
            perpendicular_run(axis, 0, r, noise=1e-4, seed=seed + 10 * i)
            for i, r in enumerate((-20.0, 20.0, -40.0, 40.0))
        ]
        estimate = axis_projection(x_runs)
        misses += abs(estimate.estimate - math.asin(axis[0])) > 3 * estimate.uncertainty
    assert misses <= 1


def test_one_rate_with_known_bias() -> None:
    axis = true_axis(1e-3, 0.0)
    run = perpendicular_run(axis, 0, 20.0, bias=2e-6)
    estimate = axis_projection([run], bias=2e-6)
    assert estimate.estimate == pytest.approx(math.asin(axis[0]), abs=1e-12)
    with pytest.raises(AnalysisError, match="two distinct table rates"):
        axis_projection([run])


def test_needs_both_orientations() -> None:
    axis = true_axis(1e-3, 0.0)
    x_runs = [perpendicular_run(axis, 0, r) for r in (-20.0, 20.0)]
    with pytest.raises(AnalysisError, match="both perpendicular orientations"):
        misalignment(x_runs, [])


def rotation(vector: np.ndarray) -> np.ndarray:
    angle = float(np.linalg.norm(vector))
    k = vector / angle
    skew = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(angle) * skew + (1 - math.cos(angle)) * skew @ skew


def test_multi_axis_transformation_matrix() -> None:
    true = rotation(np.array([1e-3, -2e-3, 5e-4])) @ np.array([[1, 0, 0], [0, 1, 0], [3e-4, 0, 1]])
    true = true / np.linalg.norm(true, axis=1, keepdims=True)  # rows: sensing axes
    scale = np.array([1.0001, 0.9998, 1.0])
    bias = np.array([1e-6, -2e-6, 5e-7])
    earth = np.array([0.0, ACROSS_TABLE, ALONG_TABLE])
    positions = []
    for axis in np.vstack([np.eye(3), -np.eye(3)]):
        omega = 10 * DEG * axis + earth
        positions.append(Position(omega, (true @ omega + bias) / scale))
    result = multi_axis_alignment(positions, np.eye(3))
    np.testing.assert_allclose(result.sensing_axes, true, atol=1e-12)
    np.testing.assert_allclose(result.scale_factors, scale, rtol=1e-10)
    np.testing.assert_allclose(result.biases, bias, atol=1e-15)
    expected = np.arccos(np.clip(np.diag(true), -1, 1))
    np.testing.assert_allclose(result.absolute_errors, expected, atol=1e-9)
    np.testing.assert_allclose(result.transformation @ true, np.eye(3), atol=1e-12)
    xz = math.acos(float(true[0] @ true[2])) - math.pi / 2
    assert result.relative_errors[0, 2] == pytest.approx(xz, abs=1e-9)


def test_multi_axis_needs_three_dimensions() -> None:
    positions = [Position(np.array([r, 0.0, 0.0]), np.array([r, 0, 0])) for r in (-1, 1, -2, 2)]
    with pytest.raises(AnalysisError, match="non-coplanar"):
        multi_axis_alignment(positions, np.eye(3))


def test_change_spread_and_thermal() -> None:
    estimates = []
    for mx, my in ((1e-3, 0.0), (1.1e-3, 0.0), (1.2e-3, 1e-4)):
        axis = true_axis(mx, my)
        estimates.append(
            misalignment(
                [perpendicular_run(axis, 0, r) for r in (-20.0, 20.0)],
                [perpendicular_run(axis, 1, r) for r in (-20.0, 20.0)],
            )
        )
    change = alignment_change(estimates[0], estimates[1])
    assert change.estimate == pytest.approx(1e-4, rel=1e-3)
    spread = alignment_spread(estimates)
    assert spread.x.peak_to_peak == pytest.approx(2e-4, rel=1e-3)
    thermal = alignment_thermal_sensitivity([273.15, 293.15, 313.15], estimates)
    # 0.1 mrad per 20 K on X (small-angle asin/normalisation effects well under 1 %).
    assert thermal.x.estimate == pytest.approx(1e-4 / 20.0, rel=0.01)
    with pytest.raises(AnalysisError, match="two temperatures"):
        alignment_thermal_sensitivity([293.15] * 3, estimates)
