"""Golden campaign of the environment sensitivities (5.4.2.2.6): a unit of the FOG model with
small magnetic, specific-force and micro-vibration terms complies; a unit whose every term
is far past its limit joins it, and each requirement turns non-compliant on that unit."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from ecssgyro.sim.run import simulate_campaign
from ecssgyro.spec.loader import load_spec
from ecssgyro.verify.engine import verify
from ecssgyro.verify.results import Results
from tests.conftest import ROOT

FMM = ROOT / "specs" / "fmm"
SITE = "site: {name: Toulouse, latitude: 43.56 deg}\n"
DEG_H = math.pi / 180 / 3600

PROFILES = {
    "magnetic": "role: magnetic\nsegments:\n"
    + "".join(
        f"  - {{kind: static, duration: 300 s, magnetic_field: [{x} mT, {y} mT, {z} mT]}}\n"
        for x, y, z in [
            (0, 0, 0),
            (1, 0, 0),
            (-1, 0, 0),
            (0, 1, 0),
            (0, -1, 0),
            (0, 0, 1),
            (0, 0, -1),
            (0, 0, 0),
        ]
    ),
    "positions": "role: specific-force\nsegments:\n"
    + "".join(
        f"  - {{kind: static, duration: 300 s, orientation: {{x: {x}, z: {z}}}}}\n"
        for x, z in [
            ("east", "up"),
            ("east", "down"),
            ("up", "east"),
            ("down", "east"),
            ("north", "east"),
            ("north", "west"),
        ]
    ),
    "shaker": "role: micro-vibration\nsegments:\n"
    "  - {kind: static, duration: 400 s}\n"
    "  - &shaken\n    kind: static\n    duration: 400 s\n    microvibration:\n"
    "      label: wheel spectrum\n      direction: [0, 0, 1]\n"
    "      lines: [{frequency: 100 Hz, amplitude: 0.1 g0}]\n"
    "  - {kind: static, duration: 400 s}\n"
    "  - *shaken\n"
    "  - {kind: static, duration: 400 s}\n",
}

SPEC = """\
ecssgyro: 1
document: {id: GOLDEN-ENV, issue: "1"}
defaults: {performance_type: max, statistical_interpretation: temporal, verification: [test]}
requirements:
  - {id: MAG, metric: bias.magnetic-sensitivity, limit: 0.05 deg/h/mT, magnetic_range: 1 mT}
  - {id: G, metric: bias.specific-force-sensitivity, limit: 0.05 deg/h/g0,
     acceleration_range: 1 g0}
  - {id: VIB, metric: bias.microvibration-sensitivity, limit: 0.04 deg/h,
     environment: Wheel  spectrum}
"""


def _environment(magnetic: str, g: str, g2: str, rectification: str) -> str:
    vector = "{{x: {0}, y: {0}, z: {0}}}"
    return (
        "environment:\n"
        f"  magnetic_sensitivity: {vector.format(magnetic)}\n"
        f"  g_sensitivity: {vector.format(g)}\n"
        f"  g_squared_sensitivity: {vector.format(g2)}\n"
        f"  microvibration_rectification: {rectification}\n"
    )


def _model(folder: Path, name: str, environment: str) -> Path:
    text = (FMM / "astrix120-fog.yaml").read_text(encoding="utf-8")
    path = folder / f"{name}.yaml"
    path.write_text(text + environment, encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def campaign(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    """(spec, campaign folder) with one good unit; the bad unit is appended by a test."""
    folder = tmp_path_factory.mktemp("golden-environment")
    profiles = []
    for name, body in PROFILES.items():
        path = folder / f"{name}.yaml"
        path.write_text(f"name: {name}\n{SITE}{body}", encoding="utf-8")
        profiles.append(path)
    good = _model(
        folder,
        "good",
        _environment("0.003 deg/h/mT", "0.003 deg/h/g0", "0.002 deg/h/g0**2", "0.5 deg/h/g0**2"),
    )
    bad = _model(
        folder,
        "bad",
        _environment("0.2 deg/h/mT", "0.3 deg/h/g0", "0.1 deg/h/g0**2", "20 deg/h/g0**2"),
    )
    spec = folder / "spec.yaml"
    spec.write_text(SPEC, encoding="utf-8")
    out = folder / "out"
    simulate_campaign(good, profiles, out, units=1, seed=5, formats=("npz",))
    good_only = verify(load_spec(spec), out / "campaign.yaml")
    simulate_campaign(
        bad, profiles, out, units=1, seed=5, formats=("npz",), append=True, first_unit=2
    )
    (folder / "good.json").write_text(good_only.model_dump_json(), encoding="utf-8")
    return spec, out / "campaign.yaml"


def _good(campaign: tuple[Path, Path]) -> Results:
    return Results.model_validate_json(
        (campaign[1].parent.parent / "good.json").read_text(encoding="utf-8")
    )


@pytest.mark.slow
def test_the_unit_with_small_terms_complies(campaign: tuple[Path, Path]) -> None:
    results = _good(campaign)
    assert {r.id: r.verdict for r in results.requirements} == {
        "MAG": "compliant",
        "G": "compliant",
        "VIB": "compliant",
    }


@pytest.mark.slow
def test_the_unit_past_every_limit_is_non_compliant_and_named(
    campaign: tuple[Path, Path],
) -> None:
    spec, path = campaign
    results = verify(load_spec(spec), path)
    for requirement in results.requirements:
        assert requirement.verdict == "non-compliant", requirement.id
        assert requirement.worst_unit == "A120-002", requirement.id
        values = {u.unit: u.value.si for u in requirement.per_unit if u.value is not None}
        assert requirement.limit_si is not None
        assert values["A120-001"] < requirement.limit_si < values["A120-002"]
    # the bad unit's values read back its drawn terms: sqrt(3) * 0.2 deg/h/mT for the field,
    # sqrt(3) * 0.3 deg/h/g0 for the specific force, (20 + 0.1) * 0.005 g0^2 deg/h for the shaker
    drawn = {
        "MAG": math.sqrt(3) * 0.2 * DEG_H / 1e-3,
        "G": math.sqrt(3) * 0.3 * DEG_H / 9.80665,
        "VIB": 20.1 * 0.005 * DEG_H,
    }
    for requirement in results.requirements:
        bad = next(u for u in requirement.per_unit if u.unit == "A120-002")
        assert bad.value is not None and requirement.measured is not None
        sigma = requirement.measured.uncertainty_si  # the worst unit's: the bad one
        assert sigma is not None and 0.0 < sigma < 0.2 * drawn[requirement.id]
        assert abs(bad.value.si - drawn[requirement.id]) < 3.0 * sigma, requirement.id
