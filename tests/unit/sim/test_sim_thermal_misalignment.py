"""The thermal tilt of the sensing axis (5.4.5.2.5) and the record date, in closed form."""

from __future__ import annotations

import math

import pytest
from _sim_helpers import model, profile

from ecssgyro.sim.engine import simulate
from ecssgyro.sim.ensemble import draw_unit

EARTH = 7.292115e-5
LAT = math.radians(45.0)
ARCSEC = math.pi / 180 / 3600


@pytest.mark.parametrize("temperature", [20.0, 30.0, 10.0])
def test_thermal_misalignment_tilts_the_axis_towards_the_table(temperature: float) -> None:
    """X axis, table about up: its SRF's Y is up, so a sensitivity of 100 arcsec/K on the
    Y projection, 10 K above the reference, reads the vertical rate times 1000 arcsec."""
    m = model(
        axes=[{"name": "X", "direction": [1, 0, 0]}],
        alignment={"temperature_sensitivity_y": "100 arcsec/delta_degC"},
    )
    p = profile(
        [{"kind": "rate", "rate": "10 deg/s", "revolutions": 2}],
        role="motion-table",
        temperature=f"{temperature} degC",
    )
    unit = draw_unit(m, 1, 0, "nominal")
    assert unit.axes[0].misalignment_temperature_y == pytest.approx(100 * ARCSEC)
    out = {o.path: o for o in simulate(m, p, unit, 0)}["raw"]
    vertical = math.radians(10.0) + EARTH * math.sin(LAT)
    tilt = 100 * ARCSEC * (temperature - 20.0)
    assert out.rate.mean() == pytest.approx(tilt * vertical, rel=1e-6, abs=1e-15)


def test_the_new_draws_leave_the_earlier_ones_unchanged() -> None:
    plain = model(alignment={"misalignment_x": {"nominal": "0 arcsec", "spread": "60 arcsec"}})
    thermal = model(
        alignment={
            "misalignment_x": {"nominal": "0 arcsec", "spread": "60 arcsec"},
            "temperature_sensitivity_x": {
                "nominal": "0 arcsec/delta_degC",
                "spread": "1 arcsec/delta_degC",
            },
        }
    )
    a, b = draw_unit(plain, 2, 7, "ensemble"), draw_unit(thermal, 2, 7, "ensemble")
    assert a.axes[0].misalignment_x == b.axes[0].misalignment_x
    assert a.axes[0].misalignment_temperature_x == 0.0
    assert b.axes[0].misalignment_temperature_x != 0.0
