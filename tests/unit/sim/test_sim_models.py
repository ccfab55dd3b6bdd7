"""Model, profile, campaign and builders: parsing, draws, schemas, example files."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from _sim_helpers import model, profile
from pydantic import BaseModel, ValidationError

from ecssgyro.core.errors import SpecError
from ecssgyro.data.campaign import Campaign, dump_campaign, load_campaign
from ecssgyro.sim.builders import FLICKER_FLOOR, from_datasheet, from_spec
from ecssgyro.sim.ensemble import draw_unit
from ecssgyro.sim.parameters import GyroModel
from ecssgyro.sim.profiles import Orientation, Profile, render, temperature_history
from ecssgyro.sim.quantities import param_type
from ecssgyro.sim.run import load_gyro_model, load_profile
from ecssgyro.sim.schema import schemas
from ecssgyro.spec.loader import load_spec

ROOT = Path(__file__).resolve().parents[3]
RateParam = param_type("angular rate")
FMM = ROOT / "specs" / "fmm"
DEG_H = math.pi / 180 / 3600
EARTH = 7.292115e-5


def test_parameter_bare_value_is_nominal_and_mapping_has_all() -> None:
    bare = RateParam.model_validate("0.01 deg/h")
    assert bare.draw("nominal", np.random.default_rng()) == pytest.approx(0.01 * DEG_H)
    full = RateParam.model_validate(
        {"nominal": "1 deg/h", "worst_case": "3 deg/h", "spread": "0.5 deg/h"}
    )
    rng = np.random.default_rng(0)
    assert full.draw("worst-case", rng) == pytest.approx(3 * DEG_H)
    draws = np.array([full.draw("ensemble", rng) for _ in range(4000)]) / DEG_H
    assert draws.mean() == pytest.approx(1.0, abs=0.03)
    assert draws.std() == pytest.approx(0.5, rel=0.05)
    uniform = RateParam.model_validate(
        {"nominal": "0 deg/h", "spread": "1 deg/h", "distribution": "uniform"}
    )
    u = np.array([uniform.draw("ensemble", rng) for _ in range(4000)]) / DEG_H
    assert u.std() == pytest.approx(1.0, rel=0.05) and np.abs(u).max() <= math.sqrt(3)
    assert bare.draw("worst-case", rng) == bare.draw("nominal", rng)  # falls back


def test_parameter_round_trips_its_text() -> None:
    m = model(bias={"value": {"nominal": "0.5 deg/h", "spread": "0.1 deg/h"}})
    dumped = m.model_dump(mode="json")
    assert dumped["bias"]["value"]["nominal"] == "0.5 deg/h"
    assert GyroModel.model_validate(dumped) == m


@pytest.mark.parametrize(
    ("override", "words"),
    [
        ({"input_range": "10 deg/sqrt(h)"}, "angular rate is expected"),
        ({"output": {"sample_rate": "10 Hz", "typo": 1}}, "typo"),
        ({"anti_aliasing": {"filter_frequency": "6 Hz"}}, "below Fs/2"),
        ({"axes": [{"name": "A", "direction": [0, 0, 0]}]}, "zero vector"),
        ({"start_up": {"start_up_duration": "10 s", "warm_up_duration": "5 s"}}, "shorter"),
    ],
)
def test_model_rejects(override: dict[str, Any], words: str) -> None:
    with pytest.raises(ValidationError, match=words):
        model(**override)


def test_ensemble_units_differ_and_are_stable() -> None:
    m = model(bias={"value": {"nominal": "0 deg/h", "spread": "1 deg/h"}})
    a1, a2 = draw_unit(m, 1, 9, "ensemble"), draw_unit(m, 2, 9, "ensemble")
    assert a1.axes[0].bias != a2.axes[0].bias
    assert draw_unit(m, 2, 9, "ensemble") == a2
    assert a1.serial == "SIM-001"
    assert draw_unit(m, 1, 9, "nominal").axes[0].bias == 0.0


def test_compensation_swaps_in_the_compensated_values() -> None:
    m = model(
        bias={
            "value": "1 deg/h",
            "compensated_value": "0.01 deg/h",
            "temperature_sensitivity": "0.1 deg/h/degC",
        },
        compensation={"enabled": True},
    )
    axis = draw_unit(m, 1, 0, "nominal").axes[0]
    assert axis.bias == pytest.approx(0.01 * DEG_H)
    assert axis.bias_temperature_sensitivity == 0.0
    assert axis.bias_residual_temperature_sensitivity == pytest.approx(0.1 * DEG_H)


def test_orientation_matrix_is_a_rotation() -> None:
    o = Orientation(x="up", z="west")
    r = o.matrix()
    assert r @ r.T == pytest.approx(np.eye(3))
    assert np.linalg.det(r) == pytest.approx(1.0)
    with pytest.raises(ValidationError, match="perpendicular"):
        Orientation(x="up", z="down")


def test_render_whole_revolutions_and_earth_rate() -> None:
    p = profile([{"kind": "rate", "rate": "-15 deg/s", "revolutions": 3}])
    assert p.duration() == pytest.approx(72.0)
    dt = 0.01
    bench = render(p, dt, 7200)
    angle = bench.table_rate.sum() * dt
    assert angle == pytest.approx(-3 * 2 * math.pi)
    # Z up: vertical Earth rate plus the table rate; X, Y average out over whole turns.
    assert bench.omega_ref[2].mean() == pytest.approx(
        math.radians(-15) + EARTH * math.sin(math.pi / 4)
    )
    assert abs(bench.omega_ref[0].mean()) < 1e-9 and abs(bench.omega_ref[1].mean()) < 1e-9
    # the horizontal magnitude is the Earth's horizontal rate at every instant
    horizontal = np.hypot(bench.omega_ref[0], bench.omega_ref[1])
    assert horizontal == pytest.approx(np.full(7200, EARTH * math.cos(math.pi / 4)))


def test_multi_position_static_projections() -> None:
    p = load_profile(FMM / "multi-position.yaml")
    bench = render(p, 1.0, int(p.duration()))
    lat = math.radians(43.56)
    up, north = EARTH * math.sin(lat), EARTH * math.cos(lat)
    # first position z up, second z down, fifth z east
    assert bench.omega_ref[2, 10] == pytest.approx(up)
    assert bench.omega_ref[2, 310] == pytest.approx(-up)
    assert bench.omega_ref[2, 1210] == pytest.approx(0.0, abs=1e-18)
    assert np.linalg.norm(bench.omega_ref[:, 1210]) == pytest.approx(math.hypot(up, north))


def test_temperature_history_plateaus_and_ramps() -> None:
    p = profile(
        [{"kind": "static", "duration": "3000 s"}],
        temperature="20 degC",
        thermal=[
            {"plateau": "20 degC", "duration": "600 s"},
            {"ramp_to": "40 degC", "rate": "1 delta_degC/min"},
            {"plateau": "40 degC", "duration": "600 s"},
        ],
    )
    t = np.array([100.0, 900.0, 1800.0, 2000.0, 2900.0])
    temp, rate = temperature_history(p, t)
    assert (temp - 273.15).tolist() == pytest.approx([20, 25, 40, 40, 40])
    assert rate.tolist() == pytest.approx([0, 1 / 60, 0, 0, 0])


def test_examples_load() -> None:
    models = [load_gyro_model(FMM / name) for name in ("astrix120-fog.yaml", "stim300-mems.yaml")]
    assert models[0].noise.arw.nominal.si == pytest.approx(0.002 * math.pi / 180 / 60)
    assert models[1].scale_factor.error.worst_case is not None
    profiles = [
        load_profile(p) for p in FMM.glob("*.yaml") if "fog" not in p.name and "mems" not in p.name
    ]
    assert {p.role for p in profiles} >= {
        "static",
        "motion-table",
        "switch-on",
        "thermal-ramp",
        "multi-position",
        "sine",
        "failure",
        "environment",
    }


def test_demo_qualification_campaign_matches_the_geo_spec() -> None:
    """`make demo`'s model samples and filters as the spec asks, and its profiles hold the
    records the spec's test procedures need (the demo would show 'not verified' otherwise)."""
    from ecssgyro.sim.engine import make_grid

    spec = load_spec(ROOT / "specs" / "fog-geo-3axis.yaml").spec
    fmm = load_gyro_model(FMM / "geo-fog-qualification.yaml")
    assert spec.timing is not None and spec.anti_aliasing is not None
    assert fmm.output.sample_rate.si == spec.timing.measurement_frequency.si
    assert fmm.filter_frequency == spec.anti_aliasing.filter_frequency.si
    profiles = [load_profile(p) for p in sorted((FMM / "geo-qualification").glob("*.yaml"))]
    assert len({p.site.latitude.si for p in profiles}) == 1
    for p in profiles:
        make_grid(fmm, p)
    roles = {p.role for p in profiles}
    assert roles >= {"static", "motion-table", "switch-on", "thermal-plateau", "environment"}
    assert roles >= {"sine", "failure"}
    static = max(p.duration() for p in profiles if p.role == "static")
    assert static >= 100000.0  # the ADEV template's test duration, and the 24 h stability
    environments = {
        (p.environment.label, p.environment.phase) for p in profiles if p.environment is not None
    }
    for label in ("vibration", "thermal vacuum", "irradiation"):
        assert {(label, "before"), (label, "after")} <= environments
    tables = [p for p in profiles if p.role == "motion-table"]
    # the deadband staircase of constant rates, and mountings at three temperature levels
    assert any(s.kind == "rate" for p in tables for s in p.segments)
    assert len({p.temperature.si for p in tables if not p.thermal}) >= 3
    # the scale factor stability over 30 days needs every motion-table record dated
    starts = [p.elapsed.si for p in tables if p.elapsed is not None]
    assert len(starts) == len(tables) and max(starts) - min(starts) >= 30 * 86400.0


def test_yaml_error_has_file_line_column(tmp_path: Path) -> None:
    bad = tmp_path / "p.yaml"
    bad.write_text(
        "name: p\nrole: static\nsite: {latitude: 45 deg}\nsegments:\n"
        "  - {kind: rate, rate: 1 deg/s}\n",
        encoding="utf-8",
    )
    with pytest.raises(SpecError) as caught:
        load_profile(bad)
    assert f"{bad}:5:" in str(caught.value) and "revolutions or duration" in str(caught.value)


def _descriptions_everywhere(schema: dict[str, Any]) -> list[str]:
    missing = []
    for name, definition in {"(root)": schema, **schema.get("$defs", {})}.items():
        for field, spec in definition.get("properties", {}).items():
            if "description" not in spec:
                missing.append(f"{name}.{field}")
    return missing


@pytest.mark.parametrize("name", sorted(schemas()))
def test_schemas_describe_every_field(name: str) -> None:
    schema = schemas()[name]()
    assert schema["$schema"].startswith("https://json-schema.org/")
    assert _descriptions_everywhere(schema) == []


@pytest.mark.parametrize("cls", [GyroModel, Profile, Campaign])
def test_models_forbid_extra_keys(cls: type[BaseModel]) -> None:
    assert cls.model_config.get("extra") == "forbid"


def test_from_datasheet_stim300_figures() -> None:
    m = from_datasheet(
        "STIM300-class",
        input_range="400 deg/s",
        sample_rate="125 Hz",
        arw="0.15 deg/sqrt(h)",
        bias_instability="0.5 deg/h",
        scale_factor_error="500 ppm",
        non_linearity="50 ppm",
        misalignment="1 mrad",
        technology="MEMS",
    )
    assert m.noise.bias_instability.nominal.si == pytest.approx(0.5 * DEG_H / 0.664, rel=1e-3)
    assert pytest.approx(0.6643, abs=1e-4) == FLICKER_FLOOR
    assert m.scale_factor.error.worst_case is not None
    assert m.scale_factor.error.worst_case.si == pytest.approx(500e-6)
    assert (
        m.scale_factor.error.spread is not None
        and m.scale_factor.error.spread.si == pytest.approx(500e-6 / 3)
    )
    mx = m.alignment.misalignment_x.worst_case
    assert mx is not None and math.hypot(mx.si, mx.si) == pytest.approx(1e-3)
    assert [a.name for a in m.axes] == ["X", "Y", "Z"]


@pytest.mark.parametrize("spec_file", ["fog-geo-3axis.yaml", "mems-leo-smallsat.yaml"])
def test_from_spec_takes_limits_as_worst_case(spec_file: str) -> None:
    spec = load_spec(ROOT / "specs" / spec_file).spec
    m = from_spec(spec)
    limits = {r.metric: r.limit for r in spec.requirements if hasattr(r.limit, "si")}
    assert m.noise.arw.nominal.si == pytest.approx(limits["noise.arw"].si)
    assert m.bias.value.worst_case is not None
    assert m.bias.value.worst_case.si == pytest.approx(limits["bias.uncompensated"].si)
    assert m.compensation.enabled
    assert m.output.sample_rate.si == spec.timing.measurement_frequency.si  # type: ignore[union-attr]
    # and it simulates
    p = profile([{"kind": "static", "duration": "2 s"}])
    from ecssgyro.sim.engine import simulate

    assert simulate(m, p, draw_unit(m, 1, 0, "worst-case"), 0)


def test_campaign_round_trip(tmp_path: Path) -> None:
    campaign = Campaign.model_validate(
        {
            "campaign": "c",
            "site": {"name": "s", "latitude": "45 deg", "earth_rate": "15.041 deg/h"},
            "units": [{"serial": "A-1", "model": "m"}],
            "evidence": [
                {
                    "requirement": "R1",
                    "method": "analysis",
                    "document": "AN-1",
                    "issue": "2",
                    "responsible": "supplier",
                }
            ],
            "eol_allowances": [
                {"metric": "bias", "kind": "ageing", "value": "0.001 deg/h", "analysis": "AN-2"}
            ],
        }
    )
    path = tmp_path / "campaign.yaml"
    path.write_text(dump_campaign(campaign), encoding="utf-8")
    assert load_campaign(path) == campaign


def test_sweep_angle_closed_form_matches_the_running_sum() -> None:
    from ecssgyro.sim.profiles import Sweep, _sweep_angle, _table_rate

    for f0, f1 in ((0.1, 4.0), (4.0, 0.1), (1.0, 1.0)):
        sweep = Sweep.model_validate(
            {
                "kind": "sweep",
                "amplitude": "1 deg/s",
                "f_start": f"{f0} Hz",
                "f_stop": f"{f1} Hz",
                "duration": "60 s",
            }
        )
        dt = 1e-4
        tau = (np.arange(600_000) + 0.5) * dt
        running = np.cumsum(_table_rate(sweep, tau)) * dt
        assert np.max(np.abs(running - _sweep_angle(sweep, tau + dt / 2))) < 1e-9


def test_render_in_pieces_is_render_whole() -> None:
    p = load_profile(FMM / "sine-and-sweep.yaml")
    dt, n = 0.01, int(p.duration() / 0.01)
    whole = render(p, dt, n)
    cut = [render(p, dt, size, first) for first, size in ((0, 777), (777, 5000), (5777, n - 5777))]
    assert np.array_equal(whole.omega_ref, np.concatenate([c.omega_ref for c in cut], axis=1))
    assert np.array_equal(whole.table_rate, np.concatenate([c.table_rate for c in cut]))
    assert np.array_equal(whole.temperature, np.concatenate([c.temperature for c in cut]))
