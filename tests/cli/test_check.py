"""`ecssgyro check`, `init` and `schema` as a user runs them: output, lines and exit codes."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from ecssgyro.cli.app import main
from ecssgyro.spec.check import check_file
from ecssgyro.spec.rules import FINDING_CODES
from ecssgyro.standard import catalogue
from tests.conftest import SPECS

CASES = Path(__file__).parent / "check"
EXPECT = re.compile(r"#\s*expect:\s*(.+)$")


def expectations(path: Path) -> dict[int, set[str]]:
    """Line number -> finding codes the file's `# expect:` comments announce."""
    found: dict[int, set[str]] = {}
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
        match = EXPECT.search(line)
        if match:
            found[number] = {code.strip() for code in match.group(1).split(",")}
    return found


@pytest.mark.parametrize("name", ["broken.yaml", "broken-schema.yaml", "broken-statistics.yaml"])
def test_each_expected_finding_is_reported_at_its_line(name: str) -> None:
    path = CASES / name
    result = check_file(path)
    reported: dict[int, set[str]] = {}
    for finding in result.findings:
        reported.setdefault(finding.line or 0, set()).add(finding.code)
    for line, codes in expectations(path).items():
        assert codes <= reported.get(line, set()), f"line {line}: expected {codes}"
    unexpected = {
        (finding.line, finding.code)
        for finding in result.findings
        if finding.code not in {"COMPLETENESS", "TBS"}
        and finding.code not in expectations(path).get(finding.line or 0, set())
    }
    assert not unexpected


def test_the_broken_specs_cover_every_finding_code() -> None:
    codes = set().union(
        *(
            set().union(*expectations(CASES / n).values())
            for n in ("broken.yaml", "broken-schema.yaml", "broken-statistics.yaml")
        )
    )
    assert codes == set(FINDING_CODES)


@pytest.mark.parametrize("example", sorted(SPECS.glob("*.yaml")), ids=lambda p: p.name)
def test_example_specs_pass_without_findings(
    example: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["check", str(example)]) == 0
    out = capsys.readouterr().out
    spec = check_file(example).spec
    assert spec is not None and out.strip().endswith(f"({len(spec.requirements)} requirements)")
    assert ": ok: 0 errors" in out


def test_broken_spec_exits_1_and_prints_file_line_column(
    capsys: pytest.CaptureFixture[str],
) -> None:
    assert main(["check", str(CASES / "broken.yaml")]) == 1
    out = capsys.readouterr().out
    assert re.search(r"broken\.yaml:27:9: error REQ-DUPLICATE-ID: ", out)
    assert "not ok" in out.splitlines()[-1]


def test_json_output_has_the_documented_shape(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["check", str(CASES / "broken.yaml"), "--format", "json"]) == 1
    data = json.loads(capsys.readouterr().out)
    assert set(data) == {"findings", "summary"}
    first = data["findings"][0]
    assert set(first) == {"severity", "code", "clause", "file", "line", "column", "message", "hint"}
    assert data["summary"]["errors"] == sum(f["severity"] == "error" for f in data["findings"])


def test_unreadable_input_exits_2_with_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("document:\n  id: [unclosed\n", encoding="utf-8")
    assert main(["check", str(bad)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"error: {bad}:") and "hint:" in err[0]
    assert main(["check", str(tmp_path / "missing.yaml")]) == 2


def test_init_writes_a_draft_that_validates_and_lists_what_is_left(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    draft = tmp_path / "draft.yaml"
    assert main(["init", "-o", str(draft)]) == 0
    result = check_file(draft)
    assert result.spec is not None
    assert {finding.code for finding in result.findings} == {"COMPLETENESS", "TBS"}
    open_clauses = {f.clause for f in result.findings if f.code == "COMPLETENESS"}
    customer = {clause.id for clause in catalogue().customer_clauses()}
    assert open_clauses <= customer
    # every clause the customer fills in is present in the draft, waiting for a value
    text = draft.read_text(encoding="utf-8")
    for clause in catalogue().customer_clauses():
        first = clause.fulfilled_by[0]
        if first.kind == "metric":
            assert "metric: " in text and any(
                f"metric: {r.metric}" in text
                for r in result.spec.requirements
                if first.matches_metric(r.metric)
            ), clause.id


def test_init_never_overwrites_without_force(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    target = tmp_path / "spec.yaml"
    target.write_text("mine\n", encoding="utf-8")
    assert main(["init", "-o", str(target)]) == 2
    assert "exists" in capsys.readouterr().err and target.read_text() == "mine\n"
    assert main(["init", "-o", str(target), "--preset", "fog-geo", "--force"]) == 0
    assert check_file(target).ok


def test_init_unknown_preset_names_the_choices(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["init", "-o", str(tmp_path / "x.yaml"), "--preset", "ring-laser"]) == 2
    assert "blank" in capsys.readouterr().err


def test_committed_schemas_are_current(tmp_path: Path, root: Path) -> None:
    assert main(["schema", "-o", str(tmp_path)]) == 0
    for generated in tmp_path.glob("*.json"):
        committed = root / "schemas" / generated.name
        assert committed.exists(), f"run `make schemas`: {generated.name} is missing"
        assert committed.read_text() == generated.read_text(), (
            f"run `make schemas`: {generated.name} is stale"
        )


def test_clauses_lists_metrics_with_their_clause_and_dimension(
    capsys: pytest.CaptureFixture[str],
) -> None:
    assert main(["clauses", "--metrics", "--grep", "noise.arw", "--format", "json"]) == 0
    (metric,) = json.loads(capsys.readouterr().out)["metrics"]
    assert metric["clause"] == "5.4.3.2b.3" and metric["limit"] == ["angular random walk"]
