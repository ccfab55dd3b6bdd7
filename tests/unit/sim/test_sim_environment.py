"""The environment terms of the bias (5.4.2.2.6) and the alignment ageing, in closed form."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from _sim_helpers import model, profile

from ecssgyro.sim.engine import simulate
from ecssgyro.sim.ensemble import draw_unit

EARTH = 7.292115e-5
LAT = math.radians(45.0)
ARCSEC = math.pi / 180 / 3600
DEG_H = math.pi / 180 / 3600
G0 = 9.80665
MT = 1e-3


def _segment_means(rate: np.ndarray, seconds: list[float], fs: float = 10.0) -> list[float]:
    edges = np.cumsum([0.0, *seconds]) * fs
    return [float(rate[int(a) : int(b)].mean()) for a, b in itertools.pairwise(edges)]


def test_the_magnetic_bias_is_the_dot_product_of_the_field_and_the_sensitivity() -> None:
    m = model(
        environment={
            "magnetic_sensitivity": {"x": "0.1 deg/h/mT", "y": "-0.2 deg/h/mT", "z": "0.3 deg/h/mT"}
        }
    )
    fields = [None, ["1 mT", "0 mT", "0 mT"], ["0 mT", "0.5 mT", "0 mT"], ["1 mT", "1 mT", "2 mT"]]
    p = profile(
        [{"kind": "static", "duration": "100 s", "magnetic_field": f} for f in fields],
    )
    unit = draw_unit(m, 1, 0, "nominal")
    out = {o.path: o for o in simulate(m, p, unit, 0)}["raw"]
    earth = EARTH * math.sin(LAT)
    means = _segment_means(out.rate, [100.0] * 4)
    expected = [0.0, 0.1, -0.1, 0.1 - 0.2 + 0.6]
    for mean, bias in zip(means, expected, strict=True):
        assert mean - earth == pytest.approx(bias * DEG_H, abs=1e-12)


def test_the_specific_force_bias_flips_with_the_position_and_its_square_does_not() -> None:
    """Z up then down: k_g g + k_gg g^2, then -k_g g + k_gg g^2 (Earth rate removed)."""
    m = model(
        environment={
            "g_sensitivity": {"z": "0.05 deg/h/g0"},
            "g_squared_sensitivity": {"z": "0.02 deg/h/g0**2"},
        }
    )
    p = profile(
        [
            {"kind": "static", "duration": "100 s", "orientation": {"x": "east", "z": "up"}},
            {"kind": "static", "duration": "100 s", "orientation": {"x": "west", "z": "down"}},
            {"kind": "static", "duration": "100 s", "orientation": {"x": "up", "z": "west"}},
        ]
    )
    unit = draw_unit(m, 1, 0, "nominal")
    out = {o.path: o for o in simulate(m, p, unit, 0)}["raw"]
    up, down, level = _segment_means(out.rate, [100.0] * 3)
    earth = EARTH * math.sin(LAT)
    assert up - earth == pytest.approx((0.05 + 0.02) * DEG_H, abs=1e-12)
    assert down + earth == pytest.approx((-0.05 + 0.02) * DEG_H, abs=1e-12)
    assert level == pytest.approx(0.0, abs=1e-12)


def test_micro_vibration_rectifies_half_the_squared_amplitudes() -> None:
    """Two lines of 0.01 and 0.02 g0 along Z: <a^2> = (1e-4 + 4e-4)/2 g0^2 = 2.5e-4 g0^2."""
    m = model(
        environment={
            "g_squared_sensitivity": {"z": "2 deg/h/g0**2"},
            "microvibration_rectification": "8 deg/h/g0**2",
        }
    )
    lines = [
        {"frequency": "100 Hz", "amplitude": "0.01 g0"},
        {"frequency": "230 Hz", "amplitude": "0.02 g0"},
    ]
    vibration = {"label": "wheels", "direction": [0, 0, 1], "lines": lines}
    p = profile(
        [
            {"kind": "static", "duration": "100 s", "orientation": {"x": "east", "z": "north"}},
            {"kind": "static", "duration": "100 s", "microvibration": vibration},
        ]
    )
    unit = draw_unit(m, 1, 0, "nominal")
    out = {o.path: o for o in simulate(m, p, unit, 0)}["raw"]
    quiet, shaken = _segment_means(out.rate, [100.0, 100.0])
    assert shaken - quiet == pytest.approx((2 + 8) * 2.5e-4 * DEG_H, rel=1e-9)


def test_the_misalignment_drifts_with_the_record_date() -> None:
    """X axis turning about up at 10 deg/s: 36 arcsec/year on the Y projection (which is up)
    after half a year reads 18 arcsec of the vertical rate."""
    m = model(
        axes=[{"name": "X", "direction": [1, 0, 0]}],
        alignment={"ageing_drift_y": "36 arcsec/year"},
    )
    p = profile(
        [{"kind": "rate", "rate": "10 deg/s", "revolutions": 2}],
        role="motion-table",
        elapsed="0.5 year",
    )
    unit = draw_unit(m, 1, 0, "nominal")
    out = {o.path: o for o in simulate(m, p, unit, 0)}["raw"]
    vertical = math.radians(10.0) + EARTH * math.sin(LAT)
    assert out.rate.mean() == pytest.approx(18 * ARCSEC * vertical, rel=1e-6)


def test_the_environment_draws_leave_the_earlier_ones_unchanged() -> None:
    spread = {"nominal": "0 deg/h/mT", "spread": "0.1 deg/h/mT"}
    plain = model(bias={"value": {"nominal": "0 deg/h", "spread": "1 deg/h"}})
    magnetic = model(
        bias={"value": {"nominal": "0 deg/h", "spread": "1 deg/h"}},
        environment={"magnetic_sensitivity": {"x": spread, "y": spread}},
    )
    a, b = draw_unit(plain, 2, 7, "ensemble"), draw_unit(magnetic, 2, 7, "ensemble")
    assert a.axes[0].bias == b.axes[0].bias
    assert b.axes[0].magnetic_sensitivity[0] != 0.0
    assert "magnetic_sensitivity" not in a.truth()["axes"][0]  # type: ignore[index]
    assert "magnetic_sensitivity" in b.truth()["axes"][0]  # type: ignore[index]
