"""Thermal and datation procedures against the sensitivities and clock errors the FMM drew."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from ecssgyro.verify.results import Results
from tests.verify.simulated import DEG_PER_H, PPM, model_variant, run, simulate, truth

# Thermal terms larger than the data sheet's so that short plateaus resolve them.
VARIANT = {
    "compensated_temperature_sensitivity: {nominal: 0 deg/h/degC, spread: 0.0002 deg/h/degC}": (
        "compensated_temperature_sensitivity: {nominal: 0 deg/h/degC, spread: 0.02 deg/h/degC}"
    ),
    "spread: 0.002 deg/h/(degC/min)}": "spread: 0.2 deg/h/(degC/min)}",
    "compensated_temperature_sensitivity: {nominal: 0 ppm/degC, spread: 0.3 ppm/degC}": (
        "compensated_temperature_sensitivity: {nominal: 0 ppm/degC, spread: 5 ppm/degC}"
    ),
}
THERMAL = """\
role: thermal-ramp
segments:
  - {kind: static, duration: 3000 s}
thermal:
  - {plateau: 20 degC, duration: 600 s}
  - {ramp_to: 40 degC, rate: 2 delta_degC/min}
  - {plateau: 40 degC, duration: 600 s}
  - {ramp_to: 20 degC, rate: 2 delta_degC/min}
"""
# Runs at +-10 deg/s on a 20 degC and a 40 degC plateau.
SF_THERMAL = """\
role: thermal-plateau
segments:
  - {kind: steps, rates: [10 deg/s, -10 deg/s], revolutions: 2}
  - {kind: static, duration: 396 s}
  - {kind: steps, rates: [10 deg/s, -10 deg/s], revolutions: 2}
  - {kind: static, duration: 60 s}
thermal:
  - {plateau: 20 degC, duration: 300 s}
  - {ramp_to: 40 degC, rate: 5 delta_degC/min}
  - {plateau: 40 degC, duration: 600 s}
"""
# The ranges are the unit's own temperature (5.4.2.2.5c): the model's 5 K of self-heating
# put the 20 and 40 degC plateaus at 25 and 45 degC inside the gyro.
SPEC = """\
requirements:
  - {id: BT, metric: bias.thermal-sensitivity, limit: 2 deg/h,
     temperature_range: [25 degC, 45 degC]}
  - {id: BT-WIDE, metric: bias.thermal-sensitivity, limit: 20 deg/h,
     temperature_range: [-40 degC, 60 degC]}
  - {id: BG, metric: bias.thermal-gradient-sensitivity, limit: 1 deg/h/(degC/min),
     temperature_range: [0 degC, 40 degC], temperature_slope: 2 delta_degC/min}
  - {id: ST, metric: scale-factor.thermal-sensitivity, limit: 1000 ppm,
     temperature_range: [25 degC, 45 degC]}
  - {id: DQ, metric: datation.quantisation, limit: 2 us}
  - {id: DQ-TIGHT, metric: datation.quantisation, limit: 0.5 us}
  - {id: DS, metric: datation.scale-factor-error, limit: 30 ppm}
  - {id: DJ, metric: datation.jitter, limit: 20 us}
  - {id: SYNC, metric: synchronisation.delay, limit: 1 ms}
"""
SEED = 13


@pytest.fixture(scope="module")
def campaign(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("thermal")
    model = model_variant(folder, VARIANT)
    return simulate(
        folder, {"thermal": THERMAL, "sf-thermal": SF_THERMAL}, model=model, units=2, seed=SEED
    )


@pytest.fixture(scope="module")
def results(campaign: Path) -> Results:
    return run(campaign.parent.parent, SPEC, campaign)


def _axes(campaign: Path, serial: str) -> list[dict[str, float]]:
    unit = next(u for u in truth(campaign).units if u.serial == serial)
    return unit.truth["axes"]  # type: ignore[index,return-value]


def test_bias_thermal_slope_is_the_drawn_sensitivity(results: Results, campaign: Path) -> None:
    found = results.requirement("BT")
    assert found.plot is not None
    for series in found.plot.model_dump()["series"]:
        drawn = _axes(campaign, series["unit"])["XYZ".index(series["axis"])]
        # 20 K apart, ~0.006 deg/h per plateau: the slope to 0.001 deg/h/K
        assert series["slope"] == pytest.approx(
            drawn["bias_temperature_sensitivity"], abs=0.001 * DEG_PER_H
        )
    # the value: the largest change between the two plateaus, 20 K apart
    for unit in found.per_unit:
        drawn = max(abs(a["bias_temperature_sensitivity"]) for a in _axes(campaign, unit.unit))
        assert unit.value.si == pytest.approx(20 * drawn, abs=0.02 * DEG_PER_H)
    assert found.verdict == "compliant"
    wide = results.requirement("BT-WIDE")
    assert wide.verdict == "partially-compliant"
    assert "the change beyond them is not measured" in wide.justification


def test_gradient_sensitivity_is_the_drawn_one(results: Results, campaign: Path) -> None:
    found = results.requirement("BG")
    for unit in found.per_unit:
        drawn = max(abs(a["bias_gradient_sensitivity"]) for a in _axes(campaign, unit.unit))
        per_k_per_min = DEG_PER_H / (1 / 60)
        assert unit.value.si == pytest.approx(drawn, abs=0.02 * per_k_per_min)
    assert found.verdict == "compliant"


def test_scale_factor_thermal_slope_is_the_drawn_one(results: Results, campaign: Path) -> None:
    found = results.requirement("ST")
    for unit in found.per_unit:
        z = _axes(campaign, unit.unit)[2]  # the axis along the table
        # value: the change between the plateaus 20 K apart; the run means resolve the SF
        # to ~1 ppm per plateau
        assert unit.value.si / 20 == pytest.approx(
            abs(z["sf_temperature_sensitivity"]), abs=0.15 * PPM
        )
    assert found.verdict == "compliant"


def test_datation_follows_the_drawn_clock(results: Results, campaign: Path) -> None:
    quantum = results.requirement("DQ")
    assert quantum.measured is not None
    assert quantum.measured.si == pytest.approx(1e-6, rel=1e-3)  # the model's 1 us
    assert quantum.verdict == "compliant"
    assert results.requirement("DQ-TIGHT").verdict == "non-compliant"
    scale = results.requirement("DS")
    for unit in scale.per_unit:
        drawn = truth(campaign)
        error = next(u for u in drawn.units if u.serial == unit.unit).truth[
            "time_tag_scale_factor_error"
        ]
        assert unit.value.si == pytest.approx(abs(error), abs=0.01 * PPM)  # type: ignore[arg-type]
    jitter = results.requirement("DJ")
    assert jitter.measured is not None
    # uniform +-5 us jitter plus the 1 us quantum: consecutive errors differ by under 11 us
    assert 8e-6 < jitter.measured.si <= 11e-6 + 1e-9
    sync = results.requirement("SYNC")
    assert sync.verdict == "not-verified"
    assert "synchronisation commands" in sync.justification


def test_no_thermal_record_is_not_verified(tmp_path: Path) -> None:
    static = simulate(
        tmp_path, {"s": "role: timing\nsegments:\n  - {kind: static, duration: 30 s}\n"}
    )
    results = run(tmp_path, SPEC, static)
    for requirement in ("BT", "BG", "ST"):
        found = results.requirement(requirement)
        assert found.verdict == "not-verified"
        assert "no thermal-plateau or thermal-ramp record" in found.justification
    assert results.requirement("DQ").verdict == "compliant"
    assert math.isfinite(results.requirement("DS").measured.si)  # type: ignore[union-attr]
