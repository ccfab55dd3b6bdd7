"""Command-line conventions: -h, python -m ecssgyro, -o - for stdout, -q for quiet runs."""

from __future__ import annotations

import json
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import yaml

from ecssgyro.cli import simulate
from ecssgyro.cli.app import main
from tests.cli.test_simulate_cli import inputs  # noqa: F401 - the fixture
from tests.conftest import ROOT, SPECS
from tests.unit.matrix_helpers import make_results

MEMS = str(SPECS / "mems-leo-smallsat.yaml")


@pytest.mark.parametrize("argv", [["-h"], ["check", "-h"], ["export", "reqif", "-h"]])
def test_dash_h_is_help(argv: list[str], capsys: pytest.CaptureFixture[str]) -> None:
    assert main(argv) == 0
    assert "Usage:" in capsys.readouterr().out


def test_python_dash_m_runs_the_same_command() -> None:
    done = subprocess.run(
        [sys.executable, "-m", "ecssgyro", "--version"],
        capture_output=True,
        text=True,
        cwd=ROOT,
        check=False,
    )
    assert (done.returncode, done.stdout) == (0, "ecssgyro 0.1.0\n")


def test_init_to_stdout_is_the_spec_alone(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["init", "-o", "-"]) == 0
    out = capsys.readouterr().out
    assert yaml.safe_load(out)["document"]["id"] == "TBS"
    assert out.startswith("# yaml-language-server: $schema=")


def test_export_reqif_to_stdout(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["export", "reqif", MEMS, "-o", "-"]) == 0
    assert ET.fromstring(capsys.readouterr().out.encode()).tag.endswith("REQ-IF")


def test_report_to_stdout_needs_a_format(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    results = tmp_path / "results.json"
    results.write_text(json.dumps(make_results().model_dump(mode="json")), encoding="utf-8")
    assert main(["report", str(results), "-o", "-"]) == 2
    assert "to standard output needs its format named" in capsys.readouterr().err
    assert main(["report", str(results), "-o", "-", "--format", "md"]) == 0
    captured = capsys.readouterr()
    assert captured.out.startswith("#") and "wrote" not in captured.out + captured.err
    assert not (Path.cwd() / "-").exists()


@pytest.mark.parametrize("quiet", [False, True])
def test_simulate_quiet_has_no_progress(
    inputs: tuple[Path, Path],  # noqa: F811
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
    quiet: bool,
) -> None:
    monkeypatch.setattr(simulate._LongJob, "AFTER_SECONDS", 0.0)
    model, profile = inputs
    argv = ["simulate", str(model), "-p", str(profile), "-o", str(tmp_path / "c")]
    assert main(argv + (["-q"] if quiet else [])) == 0
    assert (capsys.readouterr().err == "") is quiet
