"""Classes 1 and 2 of issue 17: a verdict rests on every record asked for, and what a campaign
says about a record is checked against the file before any verdict."""

from __future__ import annotations

import re
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
import yaml

from ecssgyro.cli.app import main
from ecssgyro.spec.loader import load_spec
from ecssgyro.verify.engine import verify
from tests.reliability.conftest import Copier, rewrite_npz, snapshot


def _record(campaign: Path, pattern: str) -> Path:
    return sorted((campaign.parent / "records").rglob(pattern))[0]


def _run_cli(spec: Path, campaign: Path, out: Path, capsys: pytest.CaptureFixture[str]) -> str:
    code = main(["verify", str(spec), str(campaign), "-o", str(out), "--quiet"])
    err = capsys.readouterr().err
    assert code == 2, err
    assert not out.exists()
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ") and "Traceback" not in err
    return lines[0]


# --- class 1: partial evidence --------------------------------------------------------------


def _invalidate_all(columns: dict[str, np.ndarray]) -> None:
    columns["valid"] = np.zeros_like(columns["valid"])


def test_a_record_without_analysis_makes_the_verdict_not_verified_and_names_it(
    spec_file: Path, damaged: Copier
) -> None:
    campaign = damaged(hashes=False)
    victim = _record(campaign, "static_Y_raw.npz")
    rewrite_npz(victim, _invalidate_all)
    result = verify(load_spec(spec_file), campaign).requirement("ARW")
    assert result.verdict == "not-verified"
    assert "static_Y_raw.npz" in result.justification
    assert "valid" in result.justification
    files = [r.file for r in result.records]
    assert files and not any(f.endswith("static_Y_raw.npz") for f in files)
    assert all("problem" not in r.parameters for r in result.records)


def test_a_non_compliance_on_the_records_analysed_stands_and_names_the_missing_one(
    spec_file: Path, damaged: Copier, tmp_path: Path
) -> None:
    campaign = damaged(hashes=False)
    rewrite_npz(_record(campaign, "static_Z_raw.npz"), _invalidate_all)
    tight = tmp_path / "tight.yaml"
    tight.write_text(
        spec_file.read_text(encoding="utf-8").replace("0.01 deg/sqrt(h)", "0.00001 deg/sqrt(h)"),
        encoding="utf-8",
    )
    result = verify(load_spec(tight), campaign).requirement("ARW")
    assert result.verdict == "non-compliant"
    assert "not analysed" in result.justification and "static_Z_raw.npz" in result.justification


def test_the_intact_campaign_is_compliant_on_every_record(spec_file: Path, pristine: Path) -> None:
    result = verify(load_spec(spec_file), pristine).requirement("ARW")
    assert result.verdict == "compliant"
    assert len(result.records) == 3  # X, Y and Z raw: the test could fail if one were dropped


# --- class 2: the campaign's claims against the files ---------------------------------------


def _edit_campaign(campaign: Path, old: str, new: str, count: int = 1) -> None:
    text = campaign.read_text(encoding="utf-8")
    assert old in text, old
    campaign.write_text(text.replace(old, new, count), encoding="utf-8")


def _halve(columns: dict[str, np.ndarray]) -> None:
    for name in columns:
        columns[name] = columns[name][: len(columns[name]) // 2]


def _flip_one_byte(campaign: Path) -> None:
    victim = _record(campaign, "static_X_raw.npz")
    data = bytearray(victim.read_bytes())
    data[len(data) // 2] ^= 0x01
    victim.write_bytes(bytes(data))


Damage = Callable[[Path], None]

DAMAGES: dict[str, tuple[bool, Damage, str]] = {
    # name: (keep the hashes, damage, words the one-line error must hold)
    "a changed byte": (True, _flip_one_byte, "SHA-256"),
    "a record cut to half": (
        False,
        lambda c: rewrite_npz(_record(c, "static_X_raw.npz"), _halve),
        "3000 samples",
    ),
    "ten times the declared length": (
        False,
        lambda c: _edit_campaign(c, "duration: 600 s", "duration: 60 s"),
        "declares 60 s",
    ),
    "100 Hz declared on a 10 Hz file": (
        False,
        lambda c: _edit_campaign(c, "sample_rate: 10 Hz", "sample_rate: 100 Hz"),
        "100 Hz",
    ),
    "a rate output declared on increments": (
        False,
        lambda c: _edit_campaign(c, "output: increment", "output: rate"),
        "rate output",
    ),
    "sample_rate: abc": (
        True,
        lambda c: _edit_campaign(c, "sample_rate: 10 Hz", "sample_rate: abc"),
        "sample_rate",
    ),
    "a unit not among the units": (
        True,
        lambda c: _edit_campaign(c, "unit: A120-001", "unit: A120-999"),
        "not among the units",
    ),
}


@pytest.mark.parametrize("name", sorted(DAMAGES))
def test_a_record_that_is_not_what_the_campaign_says_is_refused(
    name: str,
    spec_file: Path,
    damaged: Copier,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
) -> None:
    keep_hashes, damage, words = DAMAGES[name]
    campaign = damaged(hashes=keep_hashes)
    damage(campaign)
    before = snapshot(campaign.parent)
    line = _run_cli(spec_file, campaign, tmp_path / "results.json", capsys)
    assert words in line, line
    assert snapshot(campaign.parent) == before


def test_one_units_records_listed_again_as_a_second_unit_are_refused(
    spec_file: Path, damaged: Copier, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    campaign = damaged()
    data = yaml.safe_load(campaign.read_text(encoding="utf-8"))
    twin = {**data["units"][0], "serial": "A120-002"}
    data["units"].append(twin)
    data["records"] += [{**r, "unit": "A120-002"} for r in data["records"]]
    campaign.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    line = _run_cli(spec_file, campaign, tmp_path / "results.json", capsys)
    assert "same file" in line and "A120-002" in line and "A120-001" in line


def test_simulate_writes_a_hash_and_a_length_for_every_record(pristine: Path) -> None:
    text = pristine.read_text(encoding="utf-8")
    records = text.count("\n- file: ")
    assert records == 6  # three axes, raw and filtered
    assert len(re.findall(r"sha256: [0-9a-f]{64}", text)) == records
    assert text.count("duration: 600 s") == records
