"""`ecssgyro simulate --eol-allowances`: the supplier's declared EOL allowances (5.1.2c) carried
into the simulated campaign, and a clear error for a file that is not one."""

from __future__ import annotations

from pathlib import Path

import pytest

from ecssgyro.cli.app import main
from ecssgyro.data.campaign import load_campaign
from tests.cli.test_simulate_cli import SMALL_MODEL, SMALL_PROFILE

ALLOWANCES = """\
eol_allowances:
  - {metric: bias, kind: ageing, value: 0.002 deg/h, analysis: AN-1 section 3}
  - {metric: noise.arw, kind: radiation, value: 0.0001 deg/sqrt(h), analysis: AN-1 section 4}
"""


def _inputs(tmp_path: Path) -> list[str]:
    model, profile = tmp_path / "model.yaml", tmp_path / "profile.yaml"
    model.write_text(SMALL_MODEL, encoding="utf-8")
    profile.write_text(SMALL_PROFILE, encoding="utf-8")
    return [str(model), "-p", str(profile), "-o", str(tmp_path / "out"), "--format", "npz"]


def test_declared_allowances_reach_the_campaign(tmp_path: Path) -> None:
    declared = tmp_path / "allowances.yaml"
    declared.write_text(ALLOWANCES, encoding="utf-8")
    assert main(["simulate", *_inputs(tmp_path), "--eol-allowances", str(declared)]) == 0
    campaign = load_campaign(tmp_path / "out" / "campaign.yaml")
    assert [(a.metric, a.kind, a.value, a.analysis) for a in campaign.eol_allowances] == [
        ("bias", "ageing", "0.002 deg/h", "AN-1 section 3"),
        ("noise.arw", "radiation", "0.0001 deg/sqrt(h)", "AN-1 section 4"),
    ]
    assert all(unit.simulated and unit.life == "BOL" for unit in campaign.units)


def test_an_allowance_file_with_a_wrong_key_is_one_clear_error(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    declared = tmp_path / "allowances.yaml"
    declared.write_text(ALLOWANCES.replace("kind: ageing", "kind: agenig"), encoding="utf-8")
    assert main(["simulate", *_inputs(tmp_path), "--eol-allowances", str(declared)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"error: {declared}:2:")
    assert "Traceback" not in err and "ageing" in err
