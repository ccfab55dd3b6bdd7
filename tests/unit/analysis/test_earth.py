"""Earth rate projections against hand-computed values (5.2g)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ecssgyro.analysis.earth import (
    direction_from_azimuth_elevation,
    earth_rate_on_axis,
    earth_rate_on_table,
)
from ecssgyro.core.constants import EARTH_RATE
from ecssgyro.core.errors import AnalysisError

DEG = math.pi / 180
DEG_PER_H = DEG / 3600


@pytest.mark.parametrize(
    ("latitude_deg", "axis", "expected_deg_per_h"),
    [
        # 15.041067 deg/h * sin(lat) vertical, * cos(lat) north, by hand.
        (0.0, "up", 0.0),
        (0.0, "north", 15.041067),
        (90.0, "up", 15.041067),
        (43.6, "up", 15.041067 * 0.689620),  # sin 43.6 = 0.689620
        (43.6, "north", 15.041067 * 0.724172),  # cos 43.6 = 0.724172
        (43.6, "down", -15.041067 * 0.689620),
        (-33.9, "up", -15.041067 * 0.557745),  # sin 33.9 = 0.557745
        (52.0, "south", -15.041067 * 0.615661),  # cos 52 = 0.615661
        (52.0, "east", 0.0),
        (52.0, "west", 0.0),
    ],
)
def test_named_axes(latitude_deg: float, axis: str, expected_deg_per_h: float) -> None:
    result = earth_rate_on_axis(axis, latitude_deg * DEG)
    assert result.estimate / DEG_PER_H == pytest.approx(expected_deg_per_h, abs=2e-5)


def test_earth_rate_value_in_deg_per_hour() -> None:
    assert math.isclose(EARTH_RATE / DEG_PER_H, 15.041067, abs_tol=1e-6)


def test_azimuth_elevation_axis() -> None:
    # North-east at 45 deg azimuth, 30 deg up, at 45 deg latitude:
    # u_N = cos45 cos30 = 0.612372, u_U = sin30 = 0.5; (0.612372 + 0.5) * sin45 = 0.786566.
    axis = direction_from_azimuth_elevation(45 * DEG, 30 * DEG)
    result = earth_rate_on_axis(axis, 45 * DEG)
    assert result.estimate / EARTH_RATE == pytest.approx(0.786566, abs=1e-6)


def test_enu_vector_is_normalised() -> None:
    assert earth_rate_on_axis([0, 0, 5], 30 * DEG).estimate == pytest.approx(EARTH_RATE / 2)


def test_pointing_uncertainty_uses_perpendicular_component() -> None:
    result = earth_rate_on_axis("up", 0.0, pointing_uncertainty=1e-3)
    assert result.uncertainty == pytest.approx(EARTH_RATE * 1e-3)


def test_table_axis_up_sensing_horizontal_averages_to_zero() -> None:
    angles = np.linspace(0, 2 * math.pi, 3601)[:-1]
    table = earth_rate_on_table("up", "north", 45 * DEG, angles)
    assert table.mean_over_revolutions == 0.0
    assert float(np.mean(table.on_sensing_axis)) == pytest.approx(0.0, abs=1e-12)
    # At 90 deg (counter-clockwise about up) north turns to west: no Earth rate.
    quarter = earth_rate_on_table("up", "north", 45 * DEG, [0.0, math.pi / 2])
    assert quarter.on_sensing_axis[0] == pytest.approx(EARTH_RATE * math.cos(45 * DEG))
    assert quarter.on_sensing_axis[1] == pytest.approx(0.0, abs=1e-15)
    assert table.along_table_axis == pytest.approx(EARTH_RATE * math.sin(45 * DEG))


def test_bad_inputs() -> None:
    with pytest.raises(AnalysisError, match="unknown direction"):
        earth_rate_on_axis("sideways", 0.0)
    with pytest.raises(AnalysisError, match="latitude"):
        earth_rate_on_axis("up", 2.0)
    with pytest.raises(AnalysisError, match="zero"):
        earth_rate_on_axis([0, 0, 0], 0.0)
