"""Alignment knowledge (5.4.5.2.2) from dated measurements against the reference cube.

Four dated measurements of three mountings each, the bench knowing the cube to 1 arcsec
(1 sigma) per axis. A unit whose axes hold still shows that scatter alone and complies; a unit
whose alignment drifts by 500 arcsec a year moves 38 arcsec over the 28 days, and its
knowledge is non-compliant, at delivery and over the life alike.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from ecssgyro.data.campaign import EolAllowance
from ecssgyro.sim.run import simulate_campaign
from ecssgyro.spec.loader import load_spec
from ecssgyro.verify.engine import verify
from ecssgyro.verify.procedures.alignment import measurements, rayleigh_quantile
from ecssgyro.verify.results import Results
from tests.conftest import ROOT

FMM = ROOT / "specs" / "fmm"
ARCSEC = math.pi / 180 / 3600
DAYS = (1, 10, 20, 29)
MOUNTINGS = {"x": "{x: up, z: east}", "y": "{x: north, z: east}", "z": "{x: east, z: up}"}

SPEC = """\
ecssgyro: 1
document: {id: GOLDEN-KNOW, issue: "1"}
defaults: {performance_type: max, statistical_interpretation: temporal, verification: [test]}
requirements:
  - {id: DELIVERY, metric: misalignment.knowledge.delivery, limit: 10 arcsec}
  - {id: LIFE, metric: misalignment.knowledge.absolute, limit: 12 arcsec}
"""


def test_the_rayleigh_quantile_is_the_closed_form() -> None:
    """P(r <= R) = 1 - exp(-R^2 / (2 sigma^2)): 68.27 % at 1.515 sigma, 99.7 % at 3.41."""
    assert rayleigh_quantile(1.0, 0.6827) == pytest.approx(1.5152, abs=1e-4)
    assert rayleigh_quantile(2.0, 0.997) == pytest.approx(2.0 * 3.4086, abs=1e-3)
    rng = np.random.default_rng(1)
    radii = np.hypot(*rng.standard_normal((2, 200_000)))
    assert np.mean(radii <= rayleigh_quantile(1.0, 0.95)) == pytest.approx(0.95, abs=0.003)


def test_dated_records_hours_apart_are_one_measurement() -> None:
    day = 86400.0
    assert measurements([0.0, 3600.0, 10 * day, 10 * day + 7200.0, 20 * day]) == {
        0.0: 0,
        3600.0: 0,
        10 * day: 1,
        10 * day + 7200.0: 1,
        20 * day: 2,
    }


@pytest.fixture(scope="module")
def campaign(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    folder = tmp_path_factory.mktemp("golden-knowledge")
    profiles = []
    for day in DAYS:
        for axis, orientation in MOUNTINGS.items():
            path = folder / f"cube-day{day:02d}-{axis}.yaml"
            path.write_text(
                f"name: cube-day{day:02d}-{axis}\nrole: alignment\n"
                "site: {name: Toulouse, latitude: 43.56 deg}\n"
                f"orientation: {orientation}\nelapsed: {day} day\n"
                "reference_cube: {measurement_error: 1 arcsec}\n"
                "segments:\n  - {kind: static, duration: 10 s}\n"
                "  - {kind: steps, rates: [10 deg/s, -10 deg/s], revolutions: 1.02, rest: 5 s}\n",
                encoding="utf-8",
            )
            profiles.append(path)
    text = (FMM / "astrix120-fog.yaml").read_text(encoding="utf-8")
    drifting = folder / "drifting.yaml"
    drifting.write_text(
        text.replace(
            "  environment_repeatability: 2 arcsec\n",
            "  environment_repeatability: 2 arcsec\n  ageing_drift_x: 500 arcsec/year\n",
        ),
        encoding="utf-8",
    )
    assert "ageing_drift_x" in drifting.read_text(encoding="utf-8")
    allowance = [
        EolAllowance(
            metric="misalignment.knowledge.*", kind="other", value="1 arcsec", analysis="A"
        )
    ]
    out = folder / "out"
    for model, first in ((FMM / "astrix120-fog.yaml", 1), (drifting, 2)):
        simulate_campaign(
            model,
            profiles,
            out,
            units=1,
            seed=5,
            formats=("npz",),
            eol_allowances=allowance,
            append=first > 1,
            first_unit=first,
        )
    spec = folder / "spec.yaml"
    spec.write_text(SPEC, encoding="utf-8")
    return spec, out / "campaign.yaml"


@pytest.mark.slow
def test_a_still_unit_complies_and_a_drifting_one_does_not(
    campaign: tuple[Path, Path],
) -> None:
    spec, path = campaign
    results: Results = verify(load_spec(spec), path)
    for requirement in results.requirements:
        assert requirement.verdict == "non-compliant", requirement.id
        assert requirement.worst_unit == "A120-002", requirement.id
    delivery = results.requirement("DELIVERY")
    values = {u.unit: u.value.si for u in delivery.per_unit if u.value is not None}
    # the still unit: the cube's 1 arcsec per component (the misalignment noise of 10 deg/s
    # runs is a few hundredths of that), 1.515 sigma at the default 68.27 %; with 6 degrees
    # of freedom per axis the scatter is known to about 30 %
    assert values["A120-001"] == pytest.approx(1.515 * ARCSEC, rel=0.6)
    assert delivery.limit_si is not None and values["A120-001"] < delivery.limit_si
    # the drifting one: its X projection moves 500 arcsec a year; the departures of the
    # dated vectors from their mean over days 1, 10, 20 and 29, 2 (4 - 1) degrees of freedom
    drift = 500 * ARCSEC / (365.25 * 86400) * 86400 * np.array(DAYS, dtype=float)
    closed = 1.515 * math.sqrt(float(np.sum((drift - drift.mean()) ** 2)) / 6)
    assert values["A120-002"] == pytest.approx(closed, rel=0.15)
    life = results.requirement("LIFE")
    assert "declared EOL allowances" in life.justification
