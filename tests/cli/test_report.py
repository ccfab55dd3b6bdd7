"""`ecssgyro report`: every format from a results file, clear errors for bad input."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from ecssgyro.cli.app import main
from tests.unit.matrix_helpers import DOC_ID, make_results


@pytest.fixture
def results_file(tmp_path: Path) -> Path:
    path = tmp_path / "results.json"
    path.write_text(json.dumps(make_results().model_dump(mode="json")), encoding="utf-8")
    return path


@pytest.mark.parametrize("suffix", ["html", "xlsx", "csv", "md"])
def test_each_format_from_the_suffix(
    results_file: Path, tmp_path: Path, suffix: str, capsys: pytest.CaptureFixture[str]
) -> None:
    output = tmp_path / f"matrix.{suffix}"
    assert main(["report", str(results_file), "-o", str(output)]) == 0
    assert output.stat().st_size > 0
    assert f"wrote {output}" in capsys.readouterr().out
    if suffix in ("html", "md"):
        assert DOC_ID in output.read_text(encoding="utf-8")


def test_format_option_wins_over_the_suffix(results_file: Path, tmp_path: Path) -> None:
    output = tmp_path / "matrix.txt"
    assert main(["report", str(results_file), "--format", "md", "-o", str(output)]) == 0
    assert output.read_text(encoding="utf-8").startswith("# Compliance matrix")


def test_unknown_format(
    results_file: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["report", str(results_file), "-o", str(tmp_path / "m.docx")]) == 2
    assert "unknown format 'docx'" in capsys.readouterr().err


def test_a_file_that_is_not_results(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "spec.json"
    bad.write_text('{"ecssgyro": 1}', encoding="utf-8")
    assert main(["report", str(bad), "-o", str(tmp_path / "m.html")]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"error: {bad}: not an ecssgyro results file") and "Traceback" not in err


def test_missing_results_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["report", str(tmp_path / "none.json"), "-o", str(tmp_path / "m.html")]) == 2
    assert "does not exist" in capsys.readouterr().err
