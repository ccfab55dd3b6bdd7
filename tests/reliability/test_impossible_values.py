"""Class 6 of issue 17: values no gyro or test can have are errors of `check`, at their line,
and a non-positive limit is never judged."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ecssgyro.cli.app import main
from ecssgyro.spec.check import check_file
from ecssgyro.spec.loader import load_spec
from ecssgyro.verify.engine import verify
from tests.conftest import ROOT

EXAMPLE = ROOT / "specs" / "fog-geo-3axis.yaml"

#: (what the example says, what the damaged copy says)
IMPOSSIBLE = {
    "a negative limit": (
        "    limit: 0.01 deg/h\n    observation_time: 1000 s",
        "    limit: -0.01 deg/h\n    observation_time: 1000 s",
    ),
    "a zero limit": (
        "    limit: 1 deg/h\n    observation_time: 1000 s",
        "    limit: 0 deg/h\n    observation_time: 1000 s",
    ),
    "a zero observation time": ("    observation_time: 100 s", "    observation_time: 0 s"),
    "a negative observation time": ("    observation_time: 100 s", "    observation_time: -5 s"),
    "below absolute zero": (
        "temperature_range: [-20 degC, 60 degC]",
        "temperature_range: [-300 degC, 60 degC]",
    ),
    "a NaN in the matrix": ("    - [0.0, 1.0, 0.0]", "    - [.nan, 1.0, 0.0]"),
    "a zero row in the matrix": ("    - [0.0, 1.0, 0.0]", "    - [0.0, 0.0, 0.0]"),
    "a negative deadband": ("deadband_limit: 0.01 deg/h", "deadband_limit: -0.01 deg/h"),
    "an infinite limit": (
        "    limit: 1 deg/h\n    observation_time: 1000 s",
        "    limit: .inf deg/h\n    observation_time: 1000 s",
    ),
}


def _damaged(tmp_path: Path, old: str, new: str) -> tuple[Path, int]:
    text = EXAMPLE.read_text(encoding="utf-8")
    assert old in text, old
    line = text.count("\n", 0, text.index(old)) + 1  # the first line changed
    path = tmp_path / "spec.yaml"
    path.write_text(text.replace(old, new, 1), encoding="utf-8")
    return path, line


@pytest.mark.parametrize("name", sorted(IMPOSSIBLE))
def test_check_finds_the_impossible_value_at_its_line(name: str, tmp_path: Path) -> None:
    path, line = _damaged(tmp_path, *IMPOSSIBLE[name])
    findings = check_file(path).findings
    errors = [f for f in findings if f.severity == "error"]
    assert errors, f"{name}: ok: 0 errors"
    assert all(f.code in ("VALUE-IMPOSSIBLE", "SCHEMA") for f in errors), errors
    assert any(f.line == line for f in errors), (line, errors)


def test_the_examples_have_no_impossible_value() -> None:
    for spec in sorted((ROOT / "specs").glob("*.yaml")):
        assert not [f for f in check_file(spec).findings if f.code == "VALUE-IMPOSSIBLE"], spec


@settings(max_examples=40, deadline=None)
@given(value=st.floats(allow_nan=False, allow_infinity=False, max_value=0.0, min_value=-1e6))
def test_any_non_positive_limit_is_an_error(value: float) -> None:
    import tempfile

    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "spec.yaml"
        path.write_text(
            'ecssgyro: 1\ndocument: {id: X, issue: "1"}\nrequirements:\n'
            f"  - {{id: A, metric: noise.arw, limit: {value!r} deg/sqrt(h)}}\n",
            encoding="utf-8",
        )
        codes = {f.code for f in check_file(path).findings if f.severity == "error"}
    assert "VALUE-IMPOSSIBLE" in codes


def test_a_negative_limit_is_not_verified_rather_than_non_compliant(
    tmp_path: Path, pristine: Path, spec_file: Path
) -> None:
    negative = tmp_path / "spec.yaml"
    negative.write_text(
        spec_file.read_text(encoding="utf-8").replace("0.01 deg/sqrt(h)", "-0.01 deg/sqrt(h)"),
        encoding="utf-8",
    )
    result = verify(load_spec(negative), pristine).requirement("ARW")
    assert result.verdict == "not-verified" and result.margin_percent is None
    assert "VALUE-IMPOSSIBLE" in result.justification


def test_an_unknown_format_version_names_the_versions_there_are(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "spec.yaml"
    path.write_text('ecssgyro: 2\ndocument: {id: X, issue: "1"}\n', encoding="utf-8")
    assert main(["check", str(path)]) == 1
    out = capsys.readouterr().out
    assert re.search(r"'2' is not one of 1\b", out), out
