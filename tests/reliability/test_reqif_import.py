"""Class 9 of issue 17: a ReqIF import is held to the limits of the spec it becomes."""

from __future__ import annotations

from pathlib import Path

import pytest

from ecssgyro.cli.app import main

SMALL_SPEC = (
    'ecssgyro: 1\ndocument: {id: X, issue: "1"}\nrequirements:\n'
    "  - {id: A, metric: bias.compensated, limit: 0.1 deg/h, observation_time: 100 s}\n"
)
PARAMETERS = 'THE-VALUE="{&quot;observation_time&quot;: &quot;100 s&quot;}"'
STATEMENT = "<xhtml:div>Compensated bias over T: ≤ 0.1 deg/h; T 100 s</xhtml:div>"


def _hostile_reqif(tmp_path: Path, old: str, new: str) -> Path:
    spec = tmp_path / "small.yaml"
    spec.write_text(SMALL_SPEC, encoding="utf-8")
    exported = tmp_path / "small.reqif"
    assert main(["export", "reqif", str(spec), "-o", str(exported)]) == 0
    text = exported.read_text(encoding="utf-8")
    assert old in text
    exported.write_text(text.replace(old, new), encoding="utf-8")
    return exported


@pytest.mark.parametrize("depth", [41, 5000, 100_000])
def test_deeply_nested_parameters_are_refused(
    depth: int, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    nested = "[" * depth + "]" * depth
    reqif = _hostile_reqif(
        tmp_path, PARAMETERS, f'THE-VALUE="{{&quot;observation_time&quot;: {nested}}}"'
    )
    out = tmp_path / "imported.yaml"
    assert main(["import", "reqif", str(reqif), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and "Traceback" not in err and not out.exists()


def test_a_9_mb_value_is_refused_before_a_spec_is_written(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    reqif = _hostile_reqif(tmp_path, STATEMENT, f"<xhtml:div>{'x' * 9_000_000}</xhtml:div>")
    out = tmp_path / "imported.yaml"
    assert main(["import", "reqif", str(reqif), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert "at most" in err and len(err) < 1000 and not out.exists()


def test_an_import_within_the_limits_gives_a_spec_that_checks(tmp_path: Path) -> None:
    reqif = _hostile_reqif(tmp_path, STATEMENT, STATEMENT)
    out = tmp_path / "imported.yaml"
    assert main(["import", "reqif", str(reqif), "-o", str(out)]) == 0
    assert main(["check", str(out)]) in (0, 1)  # readable: findings at most, never exit 2
