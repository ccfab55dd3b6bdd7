"""`ecssgyro datasheet` as a user runs it: formats, measured values, errors and exit codes."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from ecssgyro.cli.app import main
from ecssgyro.verify.results import Measured, RequirementResult, Results, Source
from tests.conftest import SPECS

FOG = str(SPECS / "fog-geo-3axis.yaml")


@pytest.mark.parametrize("suffix", ["html", "pdf"])
def test_the_suffix_chooses_the_format(
    tmp_path: Path, suffix: str, capsys: pytest.CaptureFixture[str]
) -> None:
    target = tmp_path / f"sheet.{suffix}"
    assert main(["datasheet", FOG, "-o", str(target)]) == 0
    assert f"wrote {target}" in capsys.readouterr().out
    head = target.read_bytes()[:15]
    assert head.startswith(b"%PDF-") if suffix == "pdf" else head.startswith(b"<!DOCTYPE html>")


def test_format_option_overrides_the_suffix(tmp_path: Path) -> None:
    target = tmp_path / "sheet.out"
    assert main(["datasheet", FOG, "--format", "pdf", "-o", str(target)]) == 0
    assert target.read_bytes().startswith(b"%PDF-")


def results_json(spec_id: str = "GEO-AOCS-GYR-SPEC-0001") -> str:
    """A results file as `ecssgyro verify` writes it, with two requirements."""
    source = {"path": "x", "sha256": "0" * 64}
    arw = RequirementResult(
        id="GYR-NOISE-050",
        clause="5.4.3.2b.3",
        metric="noise.arw",
        title="ARW",
        methods=["test"],
        verdict="compliant",
        justification="below the limit",
        measured=Measured(
            si=1e-5, text="0.00213 deg/sqrt(h)", uncertainty_text="2e-05 deg/sqrt(h)"
        ),
    )
    rrw = RequirementResult(
        id="GYR-NOISE-070",
        clause="5.4.3.2b.5",
        metric="noise.rrw",
        title="RRW",
        methods=["test"],
        verdict="not-verified",
        justification="no record long enough",
    )
    results = Results(
        tool="ecssgyro test",
        spec=Source(**source, id=spec_id, issue="2.1"),
        campaign=Source(**source),
        summary={"compliant": 1, "not-verified": 1},
        requirements=[arw, rrw],
        clauses=[],
    )
    return results.model_dump_json()


def test_results_put_measured_values_on_the_sheet(tmp_path: Path) -> None:
    results = tmp_path / "results.json"
    results.write_text(results_json())
    target = tmp_path / "sheet.html"
    assert main(["datasheet", FOG, "--results", str(results), "-o", str(target)]) == 0
    html = target.read_text(encoding="utf-8")
    # the unit once, the uncertainty written out (not 2e-05)
    assert '0.00213 ± 0.00002 deg/sqrt(h) <span class="verdict verdict-C"' in html
    assert '<span class="verdict verdict-NV" title="not verified">NV</span>' in html


def test_existing_output_needs_force(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    target = tmp_path / "sheet.html"
    target.write_text("mine")
    assert main(["datasheet", FOG, "-o", str(target)]) == 2
    assert "not overwriting" in capsys.readouterr().err and target.read_text() == "mine"
    assert main(["datasheet", FOG, "-o", str(target), "--force"]) == 0
    assert target.read_text(encoding="utf-8").startswith("<!DOCTYPE html>")


@pytest.mark.parametrize(
    ("content", "message"),
    [
        ("{not json", "not an ecssgyro results file"),
        (json.dumps({"measured": {"GYR-NOISE-050": "1"}}), "not an ecssgyro results file"),
        (results_json(spec_id="OTHER-SPEC"), "results of spec OTHER-SPEC"),
    ],
)
def test_bad_results_are_unusable_input(
    tmp_path: Path, content: str, message: str, capsys: pytest.CaptureFixture[str]
) -> None:
    results = tmp_path / "results.json"
    results.write_text(content)
    code = main(["datasheet", FOG, "--results", str(results), "-o", str(tmp_path / "s.html")])
    assert code == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and message in err and "hint:" in err
    assert not (tmp_path / "s.html").exists()


def test_unknown_format_and_missing_folder_exit_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["datasheet", FOG, "-o", str(tmp_path / "sheet.docx")]) == 2
    assert "unknown format 'docx'" in capsys.readouterr().err
    assert main(["datasheet", FOG, "-o", str(tmp_path / "no" / "sheet.html")]) == 2
    assert "does not exist" in capsys.readouterr().err


def test_a_broken_spec_is_reported_with_its_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    spec = tmp_path / "spec.yaml"
    spec.write_text("document:\n  id: X\nproduct:\n  name: G\n  power: 10 V\n")
    assert main(["datasheet", str(spec), "-o", str(tmp_path / "s.html")]) == 2
    err = capsys.readouterr().err
    assert f"{spec}:5:" in err and "power" in err
