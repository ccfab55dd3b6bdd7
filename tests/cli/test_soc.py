"""`ecssgyro soc init` and `ecssgyro check SPEC --soc SOC`: the statement of compliance and its
deviation register as the supplier and the customer use them."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from ecssgyro.cli.app import main
from ecssgyro.spec.check import check_file
from ecssgyro.spec.compliance_statement import clause_items, load_statement, requirement_items
from ecssgyro.spec.loader import load_spec
from ecssgyro.spec.statement_check import STATEMENT_CODES, check_statement_file
from tests.cli.test_check import expectations
from tests.conftest import ROOT

GEO = ROOT / "specs" / "fog-geo-3axis.yaml"
CASES = Path(__file__).parent / "soc"


def test_each_finding_of_a_broken_statement_is_at_its_line() -> None:
    results = check_statement_file(check_file(GEO), CASES / "broken-soc.yaml")
    assert [r.path.name for r in results] == ["broken-soc.yaml", "broken-register.yaml"]
    covered: set[str] = set()
    for result in results:
        reported: dict[int, set[str]] = {}
        for finding in result.findings:
            reported.setdefault(finding.line or 0, set()).add(finding.code)
        expected = expectations(result.path)
        for line, codes in expected.items():
            assert codes <= reported.get(line, set()), f"{result.path.name}:{line}: {codes}"
            covered |= codes
        unexpected = {
            (line, code)
            for line, codes in reported.items()
            for code in codes
            if code not in expected.get(line, set())
        }
        assert not unexpected, f"{result.path.name}: {unexpected}"
    assert covered == set(STATEMENT_CODES)


def test_missing_answers_are_one_finding_per_section_naming_them() -> None:
    result = check_statement_file(check_file(GEO), CASES / "broken-soc.yaml")[0]
    missing = [f for f in result.findings if f.code == "SOC-NOT-ANSWERED"]
    spec = load_spec(GEO).spec
    answered = {a.id for a in load_statement(CASES / "broken-soc.yaml").statement.requirements}
    expected = len([i for i in requirement_items(spec) if i.id not in answered])
    assert missing[0].message.startswith(f"{expected} requirements of the spec have no answer")
    assert "GYR-BIAS-080" in missing[0].message  # the first one not answered


def test_soc_init_writes_every_item_open_and_check_accepts_it(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    target = tmp_path / "soc.yaml"
    assert main(["soc", "init", str(GEO), "-o", str(target), "--supplier", "EGS"]) == 0
    statement = load_statement(target).statement
    spec = load_spec(GEO).spec
    assert [a.id for a in statement.requirements] == [i.id for i in requirement_items(spec)]
    assert [a.id for a in statement.clauses] == [i.id for i in clause_items(spec)]
    assert {a.compliance for a in (*statement.requirements, *statement.clauses)} == {"open"}
    # every requirement (none of the GEO spec's is tailored out) and the supplier's clauses
    assert len(statement.requirements) == len(spec.requirements)
    capsys.readouterr()
    assert main(["check", str(GEO), "--soc", str(target)]) == 0
    out = capsys.readouterr().out
    codes = set(re.findall(r" (?:error|warning|info) ([A-Z-]+)", out))
    assert codes == {"SOC-OPEN"}
    assert f"{len(statement.requirements) + len(statement.clauses)} open" in out


def test_soc_init_refuses_to_overwrite_and_needs_a_supplier(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    target = tmp_path / "soc.yaml"
    target.write_text("mine\n", encoding="utf-8")
    assert main(["soc", "init", str(GEO), "-o", str(target), "--supplier", "EGS"]) == 2
    assert target.read_text(encoding="utf-8") == "mine\n"
    assert main(["soc", "init", str(GEO), "-o", str(tmp_path / "new.yaml")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1] == (
        f"error: {GEO} names no supplier (document.supplier) "
        "(hint: give the supplier's name with --supplier)"
    )


def test_the_example_statement_checks_clean_but_for_its_rejected_waiver(
    capsys: pytest.CaptureFixture[str],
) -> None:
    soc = ROOT / "specs" / "procurement" / "fog-geo-3axis-soc.yaml"
    assert main(["check", str(GEO), "--soc", str(soc)]) == 0
    out = capsys.readouterr().out
    assert re.findall(r" (?:error|warning|info) ([A-Z-]+)", out) == ["SOC-REQUEST-REJECTED"]


@pytest.mark.parametrize(
    ("name", "text", "message"),
    [
        (
            "soc.yaml",
            "document: {id: S, issue: '1', supplier: X, spec: {id: A, issue: '1'}}\n"
            "requirements:\n  - {id: R, compliance: maybe}\n",
            "soc.yaml:3:",
        ),
        (
            "soc.yaml",
            "document: {id: S, issue: '1', supplier: X, spec: {id: A, issue: '1'},"
            " deviations: ../outside.yaml}\n",
            "is outside the statement's folder",
        ),
        (
            "soc.yaml",
            "document: {id: S, issue: '1', supplier: X, spec: {id: A, issue: '1'},"
            " deviations: rfx.yaml}\n",
            "the register rfx.yaml does not exist",
        ),
    ],
)
def test_a_bad_statement_is_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], name: str, text: str, message: str
) -> None:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    assert main(["check", str(GEO), "--soc", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: ") and message in err[0]


def test_a_decision_without_who_and_when_is_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (tmp_path / "rfx.yaml").write_text(
        "document: {id: R, issue: '1', spec: {id: A, issue: '1'}}\nrequests:\n"
        "  - {id: RFW-001, requirements: [X], requested: '1 ppm', justification: j,\n"
        "     status: accepted}\n",
        encoding="utf-8",
    )
    soc = tmp_path / "soc.yaml"
    soc.write_text(
        "document: {id: S, issue: '1', supplier: X, spec: {id: A, issue: '1'},"
        " deviations: rfx.yaml}\n",
        encoding="utf-8",
    )
    assert main(["check", str(GEO), "--soc", str(soc)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1
    assert "rfx.yaml:3:" in err[0]
    assert "RFW-001 is accepted but does not say who decided and when" in err[0]


def test_soc_needs_exactly_one_spec(capsys: pytest.CaptureFixture[str]) -> None:
    soc = ROOT / "specs" / "procurement" / "fog-geo-3axis-soc.yaml"
    assert (
        main(["check", str(GEO), str(GEO.parent / "mems-leo-smallsat.yaml"), "--soc", str(soc)])
        == 2
    )
    assert "--soc answers one spec, and 2 were given" in capsys.readouterr().err
