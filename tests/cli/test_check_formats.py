"""`ecssgyro check` on many files and globs, with findings as JSON, SARIF and JUnit for CI.

The SARIF log is validated by Microsoft's SARIF multitool (npm, tests/clients), the JUnit XML
read by junitparser, as a CI server's report plugin would.
"""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import pytest

from ecssgyro.cli.app import main
from tests.conftest import ROOT, SPECS

CASES = Path(__file__).parent / "check"
MULTITOOL = ROOT / "tests" / "clients" / "node_modules" / ".bin" / "sarif-multitool"
BROKEN = str(CASES / "broken.yaml")
GOOD = str(SPECS / "fog-geo-3axis.yaml")


def test_many_files_and_a_glob_are_checked_once_each(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["check", GOOD, str(SPECS / "*.yaml")]) == 0
    summaries = [line for line in capsys.readouterr().out.splitlines() if ": ok: " in line]
    # GOOD first as named, then the other files of the glob in order, GOOD not again
    others = [str(path) for path in sorted(SPECS.glob("*.yaml")) if str(path) != GOOD]
    assert [line.split(":")[0] for line in summaries] == [GOOD, *others]
    assert len(others) >= 2


def test_one_broken_file_among_many_exits_1(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["check", GOOD, BROKEN, "--format", "json"]) == 1
    data = json.loads(capsys.readouterr().out)
    assert data["ok"] is False
    assert [f["summary"]["ok"] for f in data["files"]] == [True, False]


def test_a_glob_without_match_and_an_unreadable_file_are_one_line_each(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["check", str(tmp_path / "*.yaml")]) == 2
    assert capsys.readouterr().err.startswith("error: no file matches")
    assert main(["check", GOOD, str(tmp_path / "missing.yaml")]) == 2
    captured = capsys.readouterr()
    assert captured.err.count("\n") == 1 and "missing.yaml" in captured.err
    assert ": ok: " in captured.out  # the readable file was still checked


def _sarif(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> tuple[Path, dict[str, object]]:
    assert main(["check", GOOD, BROKEN, "--format", "sarif"]) == 1
    path = tmp_path / "check.sarif"
    path.write_text(capsys.readouterr().out, encoding="utf-8")
    return path, json.loads(path.read_text(encoding="utf-8"))


def test_sarif_names_each_error_at_its_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    _, log = _sarif(tmp_path, capsys)
    (run,) = log["runs"]  # type: ignore[index]
    duplicate = [r for r in run["results"] if r["ruleId"] == "REQ-DUPLICATE-ID"]
    assert duplicate and duplicate[0]["level"] == "error"
    region = duplicate[0]["locations"][0]["physicalLocation"]["region"]
    assert (region["startLine"], region["startColumn"]) == (27, 9)
    assert {rule["id"] for rule in run["tool"]["driver"]["rules"]} == {
        r["ruleId"] for r in run["results"]
    }


def test_sarif_passes_microsofts_validator(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    if shutil.which("node") is None or not MULTITOOL.exists():
        pytest.skip(
            "the SARIF multitool is not installed: install nodejs and npm, then `make test`"
        )
    path, _ = _sarif(tmp_path, capsys)
    report = tmp_path / "validation.sarif"
    done = subprocess.run(
        [str(MULTITOOL), "validate", str(path), "-o", str(report), "--log", "ForceOverwrite"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.returncode == 0, done.stdout + done.stderr
    findings = json.loads(report.read_text(encoding="utf-8"))["runs"][0]["results"]
    assert [f for f in findings if f.get("level") == "error"] == []
    # the one warning left: no informationUri, as ecssgyro has no public home page to name
    assert {f["ruleId"] for f in findings} <= {"SARIF2005"}


def test_junit_has_one_failure_per_error(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    junitparser = pytest.importorskip("junitparser", reason="pip install junitparser")
    assert main(["check", GOOD, BROKEN, "--format", "junit"]) == 1
    path = tmp_path / "check.xml"
    path.write_text(capsys.readouterr().out, encoding="utf-8")
    suites = list(junitparser.JUnitXml.fromfile(str(path)))
    assert [suite.name for suite in suites] == [GOOD, BROKEN]
    good, broken = suites
    assert good.failures == 0 and good.tests == 1
    failed = [case for case in broken if not case.is_passed]
    errors = json.loads(_json_of(BROKEN, capsys))["summary"]["errors"]
    assert broken.failures == len(failed) == errors > 0
    assert any(case.name == "REQ-DUPLICATE-ID at 27:9" for case in failed)


def _json_of(spec: str, capsys: pytest.CaptureFixture[str]) -> str:
    main(["check", spec, "--format", "json"])
    return capsys.readouterr().out
