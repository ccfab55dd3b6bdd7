"""The spec loader: every schema error names file, line, column and a fix."""

from __future__ import annotations

import textwrap

import pytest

from ecssgyro.core.errors import SpecError
from ecssgyro.core.yaml import parse_yaml
from ecssgyro.spec.loader import validate_spec


def findings_of(text: str) -> list[str]:
    document = parse_yaml(textwrap.dedent(text).encode(), "spec.yaml")
    spec, findings = validate_spec(document)
    assert spec is None
    return [str(finding) for finding in findings]


def test_unknown_key_gets_did_you_mean_at_its_line() -> None:
    (finding,) = findings_of(
        """\
        document:
          id: X
          isue: 2
        """
    )
    assert finding.startswith("spec.yaml:3:3: error SCHEMA: document.isue: unknown key 'isue'")
    assert "did you mean 'issue'?" in finding


def test_unknown_key_inside_a_requirement_uses_its_metric_fields() -> None:
    (finding,) = findings_of(
        """\
        document: {id: X}
        requirements:
          - id: N1
            metric: noise.arw
            limt: 0.005 deg/sqrt(h)
        """
    )
    assert "spec.yaml:5:5:" in finding and "did you mean 'limit'?" in finding


def test_wrong_dimension_names_expected_dimension_and_example() -> None:
    (finding,) = findings_of(
        """\
        document: {id: X}
        requirements:
          - {id: N1, metric: noise.arw, limit: 0.005 deg/h}
        """
    )
    assert "spec.yaml:3:40:" in finding
    assert "is an angular rate, but an angular random walk is expected" in finding
    assert "write e.g. '0.005 deg/sqrt(h)'" in finding


def test_unknown_metric_suggests_the_closest() -> None:
    (finding,) = findings_of(
        """\
        document: {id: X}
        requirements:
          - {id: B1, metric: bias.compnsated, limit: 1 deg/h}
        """
    )
    assert "unknown metric 'bias.compnsated'" in finding and "'bias.compensated'" in finding


def test_missing_required_parameter_is_reported_at_the_requirement() -> None:
    (finding,) = findings_of(
        """\
        document: {id: X}
        requirements:
          - id: B1
            metric: bias.compensated
            limit: 0.01 deg/h
        """
    )
    assert "spec.yaml:3:" in finding and "missing 'observation_time'" in finding


def test_literal_choice_suggests_the_closest() -> None:
    (finding,) = findings_of(
        """\
        document: {id: X}
        defaults: {performance_type: peak2peak}
        """
    )
    assert "did you mean 'peak-to-peak'?" in finding


def test_duplicate_keys_are_an_error_not_a_silent_override() -> None:
    with pytest.raises(SpecError, match="duplicate key 'id'") as caught:
        parse_yaml(b"document:\n  id: A\n  id: B\n", "spec.yaml")
    assert str(caught.value.where) == "spec.yaml:3:3"


def test_yaml_syntax_error_has_line_and_hint() -> None:
    with pytest.raises(SpecError) as caught:
        parse_yaml(b"document:\n  id: [A\n", "spec.yaml")
    assert caught.value.where is not None and caught.value.where.line is not None
    assert caught.value.hint


def test_python_tags_are_refused_by_safe_loading() -> None:
    with pytest.raises(SpecError):
        parse_yaml(b"document: !!python/object/apply:os.system ['true']\n", "spec.yaml")
