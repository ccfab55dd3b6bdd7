"""`ecssgyro diff` and `ecssgyro compare` as a user runs them: outputs, files, errors."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import openpyxl
import pytest

from ecssgyro.cli.app import main
from tests.conftest import SPECS

OLD = str(SPECS / "fog-geo-3axis-2.0.yaml")
NEW = str(SPECS / "fog-geo-3axis.yaml")
CANDIDATES = [str(p) for p in sorted((SPECS / "candidates").glob("*.yaml"))]
FOG = "Astrix 120-class three-axis FOG (example)"


def _results_of_issue_2_0(tmp_path: Path) -> Path:
    """Results as `verify` writes them on issue 2.0, for three of its requirements."""
    data = {
        "tool": "ecssgyro test",
        "spec": {
            "path": OLD,
            "sha256": hashlib.sha256(Path(OLD).read_bytes()).hexdigest(),
            "id": "GEO-AOCS-GYR-SPEC-0001",
            "issue": "2.0",
        },
        "campaign": {"path": "out/campaign/campaign.yaml", "sha256": "0" * 64},
        "summary": {"compliant": 2, "not-applicable": 1},
        "requirements": [
            {
                "id": rid,
                "clause": "x",
                "metric": "x",
                "title": "x",
                "methods": ["test"],
                "verdict": verdict,
                "justification": "hand-written",
            }
            for rid, verdict in (
                ("GYR-BIAS-010", "compliant"),
                ("GYR-BIAS-020", "compliant"),
                ("GYR-STIM-010", "not-applicable"),
            )
        ],
        "clauses": [],
    }
    path = tmp_path / "results-2.0.json"
    path.write_text(json.dumps(data), encoding="utf-8")
    return path


def test_diff_prints_text_by_default(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["diff", OLD, NEW]) == 0
    out = capsys.readouterr().out
    assert "limit: 0.015 deg/h -> 0.01 deg/h, tightened x 0.667" in out
    assert "limit: 8 Hz -> 10 Hz, tightened x 1.25" in out  # a lower bound raised
    assert "limit: 0.01 % -> 100 ppm, rewritten, same value (editorial)" in out
    assert "added GYR-STIM-020" in out
    assert "status: not-applicable -> applicable" in out
    assert "added GYR-BW-020" in out and "added GYR-BW-030" in out
    assert (
        "To verify again (7): GYR-BIAS-010, GYR-NOISE-050, GYR-BW-010, GYR-BW-020, GYR-BW-030, "
        "GYR-STIM-010" in out
    )


def test_diff_with_results_names_the_verdicts_and_the_command(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    results = _results_of_issue_2_0(tmp_path)
    assert main(["diff", OLD, NEW, "--results", str(results)]) == 0
    out = capsys.readouterr().out
    assert "made on the old issue" in out
    assert "2 verdicts no longer hold, 1 stand" in out
    assert "invalidated GYR-BIAS-010 (C): changed: limit" in out
    assert "invalidated GYR-STIM-010 (NA): changed: tailoring of 5.4.13.1a" in out
    only = " ".join(
        f"--only {r}"
        for r in (
            "GYR-BIAS-010",
            "GYR-NOISE-050",
            "GYR-BW-010",
            "GYR-BW-020",
            "GYR-BW-030",
            "GYR-STIM-010",
            "GYR-STIM-020",
        )
    )
    assert f"ecssgyro verify {NEW} out/campaign/campaign.yaml {only} -o results-2.1.json" in out


def test_diff_json_and_html(tmp_path: Path) -> None:
    target = tmp_path / "diff.json"
    assert main(["diff", OLD, NEW, "-o", str(target)]) == 0
    data = json.loads(target.read_text(encoding="utf-8"))
    bandwidth = next(r for r in data["requirements"] if r["id"] == "GYR-BW-010")
    (limit,) = bandwidth["changes"]
    assert (limit["direction"], limit["shown"], limit["ratio"]) == (
        "tightened",
        "tightened x 1.25",
        1.25,
    )
    assert data["to_verify"][-1] == "GYR-STIM-020"
    page = tmp_path / "diff.html"
    assert main(["diff", OLD, NEW, "-o", str(page)]) == 0
    html = page.read_text(encoding="utf-8")
    assert html.startswith("<!DOCTYPE html>") and "tightened x 0.75" in html


def test_diff_never_overwrites_without_force(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    target = tmp_path / "diff.txt"
    target.write_text("mine", encoding="utf-8")
    assert main(["diff", OLD, NEW, "-o", str(target)]) == 2
    assert target.read_text(encoding="utf-8") == "mine"
    assert "--force" in capsys.readouterr().err


@pytest.mark.parametrize(
    ("argv", "says"),
    [
        (["diff", OLD, CANDIDATES[0]], "document"),
        (["diff", OLD, NEW, "--results", NEW], "not an ecssgyro results file"),
        (["diff", OLD, "missing.yaml"], "no such file"),
        (
            ["compare", NEW, OLD, "-o", "x.html"],
            "is fog-geo-3axis-2.0.yaml a candidate data sheet?",
        ),
        (["compare", NEW, *CANDIDATES, "-o", "-"], "needs its format named"),
    ],
)
def test_bad_input_is_one_line(
    argv: list[str],
    says: str,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.chdir(tmp_path)
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and err.count("\n") == 1, err
    assert says in err


def test_compare_xlsx_keeps_numbers_as_numbers(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    target = tmp_path / "candidates.xlsx"
    assert main(["compare", NEW, *CANDIDATES, "-o", str(target)]) == 0
    out = capsys.readouterr().out
    assert f"{FOG}: 2 meets, 0 fails, 64 unknown, 0 NA" in out
    book = openpyxl.load_workbook(target)
    assert book.sheetnames == ["Comparison", "Counts", "Candidates"]
    sheet = book["Comparison"]
    header = [cell.value for cell in sheet[1]]
    row = next(r for r in sheet.iter_rows(min_row=2) if r[0].value == "GYR-NOISE-050")
    cells = {name: cell for name, cell in zip(header, row, strict=True)}
    assert cells["Unit"].value == "deg/sqrt(h)"
    assert cells[f"{FOG}: outcome"].value == "meets"
    figure, margin = cells[f"{FOG}: figure"], cells[f"{FOG}: margin [%]"]
    assert figure.data_type == "n" and figure.value == pytest.approx(0.002)
    assert cells[f"{FOG}: margin"].value == pytest.approx(0.001)
    assert margin.data_type == "n" and margin.value == pytest.approx(33.3)
    counts = {r[0].value: [c.value for c in r[1:]] for r in book["Counts"].iter_rows(min_row=2)}
    assert counts[FOG] == [2, 0, 64, 0]


def test_compare_html(tmp_path: Path) -> None:
    target = tmp_path / "candidates.html"
    assert main(["compare", NEW, *CANDIDATES, "-o", str(target)]) == 0
    html = target.read_text(encoding="utf-8")
    assert "0.002 deg/sqrt(h) (max, EOL), margin +0.001 deg/sqrt(h) (+33 %)" in html
    assert "the sheet&#39;s EOL is at 5 year, the spec&#39;s at 15.5 year" in html
