"""The FMM description documents the environment terms of the bias, one row per component."""

from __future__ import annotations

from ecssgyro.report.fmm_doc import ASSUMPTIONS, CHAIN, parameter_groups
from ecssgyro.sim.run import load_gyro_model
from tests.conftest import ROOT


def test_each_component_of_a_sensitivity_vector_is_a_parameter_row() -> None:
    model = load_gyro_model(ROOT / "specs" / "fmm" / "geo-fog-qualification.yaml")
    groups = {group.name: group for group in parameter_groups(model)}
    rows = {row.name: row for row in groups["environment"].rows}
    for axis in "xyz":
        row = rows[f"environment.magnetic_sensitivity.{axis}"]
        assert (row.nominal, row.spread) == ("0 deg/h/mT", "0.002 deg/h/mT (normal)")
        assert row.description.endswith(f"({axis.upper()} component)")
        assert "b = k . B" in row.description
    assert rows["environment.microvibration_rectification"].nominal == "0.5 deg/h/g0**2"
    alignment = {row.name for row in groups["alignment"].rows}
    assert {"alignment.ageing_drift_x", "alignment.ageing_drift_y"} <= alignment


def test_the_text_no_longer_says_the_environment_terms_are_missing() -> None:
    assert not any("magnetic field or micro-vibration is modelled" in a for a in ASSUMPTIONS)
    bias = next(step for step in CHAIN if step[1] == "Bias and its environment dependence")
    assert "magnetic sensitivity vector" in bias[2] and "environment" in bias[3]
