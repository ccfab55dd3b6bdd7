"""Misalignment procedures (5.4.5.3) on FMM campaigns whose drawn misalignments are known."""

from __future__ import annotations

import functools
import math
from pathlib import Path

import numpy as np
import pytest

from ecssgyro.sim.chain import sensing_axis
from ecssgyro.sim.engine import _axis_offsets
from ecssgyro.sim.ensemble import draw_unit
from ecssgyro.sim.run import load_gyro_model, load_profile
from ecssgyro.verify.results import Results
from tests.verify.simulated import ARCSEC, FMM, run, simulate, truth

STEPS = "  - {kind: steps, rates: [10 deg/s, -10 deg/s], revolutions: 2}\n"
# Three mountings: the table (up) along the unit's Z, -Y and X; each axis is across the
# table in two of them.
MOUNTS = {"z": "{x: east, z: up}", "y": "{x: east, z: north}", "x": "{x: up, z: east}"}


def _profiles() -> dict[str, str]:
    profiles = {}
    for name, orientation in MOUNTS.items():
        body = f"role: motion-table\norientation: {orientation}\nsegments:\n{STEPS}"
        for phase in ("before", "after"):
            profiles[f"mount-{name}-{phase}"] = (
                body + f"environment: {{label: vibration, phase: {phase}}}\n"
            )
    return profiles


SPEC = """\
requirements:
  - {id: MIS, metric: misalignment.absolute, limit: 12 arcsec}
  - {id: MIS-TIGHT, metric: misalignment.absolute, limit: 8 arcsec}
  - {id: REL, metric: misalignment.relative, limit: 30 arcsec}
  - {id: REP, metric: misalignment.repeatability.absolute.mechanical, limit: 5 arcsec}
  - {id: REPREL, metric: misalignment.repeatability.relative.mechanical, limit: 5 arcsec}
  - {id: SFREP, metric: scale-factor.repeatability.mechanical, limit: 50 ppm}
"""


@pytest.fixture(scope="module")
def campaign(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return simulate(tmp_path_factory.mktemp("alignment"), _profiles(), units=2, seed=11)


@pytest.fixture(scope="module")
def results(campaign: Path) -> Results:
    return run(campaign.parent.parent, SPEC, campaign)


@functools.cache
def _true_axes(campaign: Path, serial: str) -> list[np.ndarray]:
    """The sensing axes the FMM drew (before the environment), in the unit frame."""
    unit = next(u for u in truth(campaign).units if u.serial == serial)
    axes = unit.truth["axes"]  # type: ignore[index]
    return [
        sensing_axis(np.eye(3)[i], a["misalignment_x"], a["misalignment_y"])  # type: ignore[index]
        for i, a in enumerate(axes)  # type: ignore[arg-type]
    ]


def test_half_cone_of_every_axis_matches_the_drawn_misalignment(
    results: Results, campaign: Path
) -> None:
    found = results.requirement("MIS")
    assert found.plot is not None
    plain = [a for a in found.plot.model_dump()["axes"] if a["phase"] == "before"]
    assert len(plain) == 6  # 2 units x 3 axes
    for entry in plain:
        axis = "XYZ".index(entry["axis"])
        true_axis = _true_axes(campaign, entry["unit"])[axis]
        half_cone = math.acos(min(1.0, float(true_axis[axis])))
        # within 3 stated sigmas plus 0.05 arcsec for second-order terms
        tolerance = 3 * entry["half_cone_uncertainty"] + 0.05 * ARCSEC
        assert entry["half_cone"] == pytest.approx(half_cone, abs=tolerance)
        assert entry["half_cone_uncertainty"] < 0.5 * ARCSEC
    worst = max(
        math.acos(min(1.0, float(_true_axes(campaign, u.unit)[i][i])))
        for u in found.per_unit
        for i in range(3)
    )
    # the drawn worst axis (9.7 arcsec for this seed, plus the 2 arcsec repeatability after
    # the environment) decides both verdicts
    assert 8.5 * ARCSEC < worst < 11.5 * ARCSEC
    assert found.verdict == "compliant"
    assert results.requirement("MIS-TIGHT").verdict == "non-compliant"


def test_relative_misalignment_follows_the_true_axes(results: Results, campaign: Path) -> None:
    found = results.requirement("REL")
    for unit in found.per_unit:
        axes = _true_axes(campaign, unit.unit)
        pairs = [
            abs(math.acos(float(axes[i] @ axes[j])) - math.pi / 2)
            for i in range(3)
            for j in range(i + 1, 3)
        ]
        assert unit.value.si >= max(pairs) - 0.4 * ARCSEC  # before and after both count
    assert found.verdict == "compliant"


def test_repeatability_is_the_move_the_environment_applied(
    results: Results, campaign: Path
) -> None:
    model = load_gyro_model(FMM / "astrix120-fog.yaml")
    profile = load_profile(campaign.parent.parent / "mount-z-after.yaml")
    found = results.requirement("REP")
    assert found.verdict == "compliant"
    for unit in found.per_unit:
        number = int(unit.unit.rsplit("-", 1)[1])
        drawn = draw_unit(model, number, 11, "ensemble")
        moves = [
            math.hypot(*_axis_offsets(model, drawn, profile, i, 11)[0][0][3:]) for i in range(3)
        ]
        assert unit.value.si == pytest.approx(max(moves), abs=0.4 * ARCSEC)
    assert results.requirement("REPREL").measured is not None


def test_one_orientation_only_is_not_verified_with_the_reason(tmp_path: Path) -> None:
    body = f"role: motion-table\norientation: {MOUNTS['z']}\nsegments:\n{STEPS}"
    campaign = simulate(tmp_path, {"mount-z": body})
    results = run(tmp_path, SPEC, campaign)
    mis = results.requirement("MIS")
    assert mis.verdict == "not-verified"
    assert "two perpendicular orientations" in mis.justification
    rep = results.requirement("REP")
    assert rep.verdict == "not-verified"
    assert "before and after a mechanical environment" in rep.justification


def test_scale_factor_repeatability_is_the_drawn_environment_shift(
    results: Results, campaign: Path
) -> None:
    model = load_gyro_model(FMM / "astrix120-fog.yaml")
    folder = campaign.parent.parent
    found = results.requirement("SFREP")
    assert found.verdict == "compliant"
    for unit in found.per_unit:
        drawn = draw_unit(model, int(unit.unit.rsplit("-", 1)[1]), 11, "ensemble")
        changes = []
        # X (mount-x) and Z (mount-z) lie along the table
        for axis, mount in ((0, "x"), (2, "z")):
            after = _axis_offsets(
                model, drawn, load_profile(folder / f"mount-{mount}-after.yaml"), axis, 11
            )
            before = _axis_offsets(
                model, drawn, load_profile(folder / f"mount-{mount}-before.yaml"), axis, 11
            )
            # the environment shift, plus each record's own switch-on draw (the FMM powers
            # the unit on for every profile); kernel and FMM share the sign of 5.4.1
            changes.append(after[0][0][2] + after[2][0] - before[2][0])
        assert unit.value.si == pytest.approx(max(abs(c) for c in changes), abs=1.5e-6)
