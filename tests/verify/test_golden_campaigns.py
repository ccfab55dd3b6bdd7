"""Golden campaigns: good units and one bad unit drawn by the FMM give exactly the verdicts.

The bad unit is the same FOG model with one term made worse (its ARW, or its bias shift over
the vibration test); it joins the campaign with `append`, so the worst-case unit rule
(5.1.2a) must find it among good ones.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from ecssgyro.sim.run import simulate_campaign
from ecssgyro.spec.loader import load_spec
from ecssgyro.verify.engine import verify
from ecssgyro.verify.results import Results
from tests.conftest import ROOT

FMM = ROOT / "specs" / "fmm"

PROFILES = {
    "static.yaml": "name: static\nrole: static\nsite: {name: Toulouse, latitude: 43.56 deg}\n"
    "segments:\n  - {kind: static, duration: 1800 s}\n",
    "before.yaml": "name: before\nrole: environment\nsite: {name: Toulouse, latitude: 43.56 deg}\n"
    "environment: {label: vibration, phase: before}\nsegments:\n"
    "  - {kind: static, duration: 600 s}\n",
    "after.yaml": "name: after\nrole: environment\nsite: {name: Toulouse, latitude: 43.56 deg}\n"
    "environment: {label: vibration, phase: after}\nsegments:\n"
    "  - {kind: static, duration: 600 s}\n",
}

SPEC = """\
ecssgyro: 1
document: {id: GOLDEN, issue: "1"}
defaults: {performance_type: max, statistical_interpretation: temporal, verification: [test]}
requirements:
  - id: ADEV
    metric: noise.adev-template
    points:
      - {tau: 1 s, adev: 0.2 deg/h}
      - {tau: 100 s, adev: 0.02 deg/h}
  - {id: REP, metric: bias.repeatability.mechanical, limit: 0.05 deg/h,
     observation_time: 100 s}
"""


def _campaign(folder: Path, bad: dict[str, str] | None) -> Path:
    """Two good units, plus one unit of a model edited by `bad` (text replacements)."""
    profiles = []
    for name, text in PROFILES.items():
        (folder / name).write_text(text, encoding="utf-8")
        profiles.append(folder / name)
    out = folder / "out"
    simulate_campaign(FMM / "astrix120-fog.yaml", profiles, out, units=2, seed=5, formats=("npz",))
    if bad is not None:
        text = (FMM / "astrix120-fog.yaml").read_text(encoding="utf-8")
        for old, new in bad.items():
            assert old in text
            text = text.replace(old, new)
        model = folder / "bad-model.yaml"
        model.write_text(text, encoding="utf-8")
        simulate_campaign(
            model, profiles, out, units=1, seed=5, formats=("npz",), append=True, first_unit=3
        )
    return out / "campaign.yaml"


@pytest.fixture(scope="module")
def spec(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("golden-spec") / "spec.yaml"
    path.write_text(SPEC, encoding="utf-8")
    return path


def _verify(spec: Path, folder: Path, bad: dict[str, str] | None) -> Results:
    return verify(load_spec(spec), _campaign(folder, bad))


def test_good_units_comply(spec: Path, tmp_path: Path) -> None:
    results = _verify(spec, tmp_path, None)
    assert {r.id: r.verdict for r in results.requirements} == {
        "ADEV": "compliant",
        "REP": "compliant",
    }


def test_one_noisy_unit_fails_the_allan_template(spec: Path, tmp_path: Path) -> None:
    noisy = {
        "arw: {nominal: 0.002 deg/sqrt(h), worst_case: 0.003 deg/sqrt(h)}": (
            "arw: {nominal: 0.006 deg/sqrt(h), worst_case: 0.006 deg/sqrt(h)}"
        )
    }
    results = _verify(spec, tmp_path, noisy)
    adev = results.requirement("ADEV")
    assert adev.verdict == "non-compliant"
    assert adev.worst_unit == "A120-003"
    assert results.requirement("REP").verdict == "compliant"


def test_one_unit_shifting_over_vibration_fails_the_bias_repeatability(
    spec: Path, tmp_path: Path
) -> None:
    shifty = {"environment_repeatability: 0.003 deg/h": "environment_repeatability: 0.3 deg/h"}
    results = _verify(spec, tmp_path, shifty)
    repeatability = results.requirement("REP")
    assert repeatability.verdict == "non-compliant"
    assert repeatability.worst_unit == "A120-003"
    assert results.requirement("ADEV").verdict == "compliant"
