"""The procurement roll-up (verify/procurement.py): declared against verified, the customer's
acceptance of documents, waivers, and the supplier clauses no requirement covers.

The verdicts are written by hand, so each expectation follows from the rule it tests; one
small simulated campaign checks the engine's hook and that results without a statement keep
their form.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import pytest

from ecssgyro.cli.app import main
from ecssgyro.sim.run import simulate_campaign
from ecssgyro.spec.compliance_statement import load_statement
from ecssgyro.spec.deviations import load_register
from ecssgyro.spec.loader import load_spec
from ecssgyro.verify.engine import verify
from ecssgyro.verify.procurement import roll_up
from ecssgyro.verify.results import (
    VERIFICATION_VERDICTS,
    ClauseStatus,
    DocumentEvidence,
    Measured,
    RequirementResult,
    Results,
    Source,
    Verdict,
    summary_of,
)
from tests.conftest import ROOT

SPEC = """\
ecssgyro: 1
document: {id: TEST-SOC, issue: "2"}
defaults: {performance_type: max, statistical_interpretation: temporal, verification: [test]}
tailoring:
  - {clause: 5.4.13.1a, status: not-applicable, rationale: no stimulation}
requirements:
  - {id: ARW, metric: noise.arw, limit: 0.003 deg/sqrt(h)}
  - {id: ARW-TIGHT, metric: noise.arw, limit: 0.001 deg/sqrt(h)}
  - {id: BIAS, metric: bias.compensated, limit: 0.1 deg/h, observation_time: 100 s}
  - {id: SF, metric: scale-factor.compensated, limit: 300 ppm, nominal: 1}
  - {id: DOC, metric: failure-detection.coverage, limit: 90 %, verification: [analysis]}
  - {id: STIM, metric: stimulation.resolution, limit: 0.1 deg/h}
"""

REGISTER = """\
document: {id: RFX-1, issue: "1", spec: {id: TEST-SOC, issue: "2"}}
requests:
  - {id: RFW-001, requirements: [ARW-TIGHT], requested: 0.0025 deg/sqrt(h),
     justification: the AOCS filter absorbs it, status: accepted, decided_by: C. Ustomer,
     decided_on: "2026-12-02"}
  - {id: RFW-002, requirements: [SF], requested: 500 ppm, justification: calibrated in orbit,
     status: rejected, decided_by: C. Ustomer, decided_on: "2026-12-03"}
  - {id: RFW-003, clauses: [4.2.1c], requested: no health-check after initialisation,
     justification: a simple unit, status: accepted, decided_by: C. Ustomer,
     decided_on: "2026-12-04"}
  - {id: RFD-001, requirements: [BIAS], requested: 0.2 deg/h, justification: heritage unit,
     status: proposed}
"""

STATEMENT = """\
document:
  id: SOC-1
  issue: "1"
  supplier: Test Supplier
  spec: {id: TEST-SOC, issue: "2"}
  deviations: register.yaml
requirements:
  - {id: ARW, compliance: C}
  - {id: ARW-TIGHT, compliance: NC, requests: [RFW-001]}
  - {id: BIAS, compliance: C}
  - {id: SF, compliance: NC, requests: [RFW-002]}
  - {id: DOC, compliance: C}
clauses:
  - {id: 4.2.1a, compliance: C}
  - {id: 4.2.1b, compliance: C}
  - {id: 4.2.1c, compliance: NC, requests: [RFW-003]}
documents:
  - {id: AN-1, issue: "2", method: analysis, closes: [DOC, 4.2.1a], value: 95 %}
  - {id: DD-1, issue: "3", method: review-of-design, closes: [4.2.1b],
     accepted: {by: C. Ustomer, date: "2026-12-05"}}
"""


@pytest.fixture
def files(tmp_path: Path) -> tuple[Path, Path]:
    spec = tmp_path / "spec.yaml"
    spec.write_text(SPEC, encoding="utf-8")
    (tmp_path / "register.yaml").write_text(REGISTER, encoding="utf-8")
    statement = tmp_path / "soc.yaml"
    statement.write_text(STATEMENT, encoding="utf-8")
    return spec, statement


def _result(
    rid: str,
    verdict: Verdict,
    *,
    clause: str = "5.4.3.3a",
    value: float | None = None,
    documents: tuple[DocumentEvidence, ...] = (),
) -> RequirementResult:
    measured = None if value is None else Measured(si=value, text=f"{value:g} SI")
    return RequirementResult(
        id=rid,
        clause=clause,
        metric="noise.arw",
        title=rid,
        methods=["test"],
        verdict=verdict,
        justification="as the values say",
        limit="0.001 deg/sqrt(h)" if value is not None else None,
        measured=measured,
        documents=list(documents),
    )


def _clause(
    cid: str, requirements: tuple[str, ...] = (), status: str = "no-requirement"
) -> ClauseStatus:
    return ClauseStatus.model_validate(
        {
            "id": cid,
            "title": cid,
            "actor": "unit",
            "tailoring": "applicable",
            "requirements": list(requirements),
            "status": status,
        }
    )


def _results(requirements: list[RequirementResult], clauses: list[ClauseStatus]) -> Results:
    source = Source(path="x", sha256="0" * 64)
    return Results(
        tool="test",
        spec=source,
        campaign=source,
        summary=summary_of(r.verdict for r in requirements),
        requirements=requirements,
        clauses=clauses,
    )


ARW_PER_SQRT_H = 3.141592653589793 / 180 / 60  # 1 deg/sqrt(h) in rad/sqrt(s)


@pytest.fixture
def rolled(files: tuple[Path, Path]) -> Results:
    spec_path, statement_path = files
    document = DocumentEvidence(
        document="AN-1", issue="2", method="analysis", responsible="Test Supplier"
    )
    requirements = [
        _result("ARW", "non-compliant", value=0.004 * ARW_PER_SQRT_H),
        _result("ARW-TIGHT", "non-compliant", value=0.002 * ARW_PER_SQRT_H),
        _result("BIAS", "partially-compliant", clause="5.4.2.2.2a"),
        _result("SF", "non-compliant", clause="5.4.4.2a"),
        _result("DOC", "compliant", clause="5.4.12.1a", documents=(document,)),
        _result("STIM", "not-applicable", clause="5.4.13.1a"),
    ]
    clauses = [
        _clause("4.2.1a"),
        _clause("4.2.1b"),
        _clause("4.2.1c"),
        _clause("4.2.1d"),
        _clause("5.4.3.3a", ("ARW", "ARW-TIGHT"), "non-compliant"),
    ]
    statement = load_statement(statement_path)
    path = statement.register_path()
    assert path is not None
    return roll_up(
        _results(requirements, clauses), load_spec(spec_path).spec, statement, load_register(path)
    )


def test_declared_answers_stand_beside_the_verdicts(rolled: Results) -> None:
    agreement = {r.id: r.declared.agreement for r in rolled.requirements if r.declared}
    assert agreement["ARW"] == "disagrees"  # declared C, verified NC
    assert agreement["ARW-TIGHT"] == "agrees"  # declared NC with its waiver, verified NC
    assert agreement["BIAS"] == "differs"  # declared C, verified PC
    assert rolled.requirement("ARW").declared is not None
    assert rolled.requirement("ARW").declared.note == "declared C, verified NC"
    # a requirement of a tailored-out clause is not asked for, and has no declared answer
    assert rolled.requirement("STIM").declared is None


def test_an_accepted_waiver_closes_a_departure_it_covers_visibly(rolled: Results) -> None:
    waived = rolled.requirement("ARW-TIGHT")
    assert waived.verdict == "compliant-with-waiver"
    assert waived.unwaived_verdict == "non-compliant"
    assert waived.waiver is not None and waived.waiver.id == "RFW-001"
    assert waived.justification.startswith("compliant with waiver RFW-001 (accepted by C. Ustomer")
    assert "without it NC" in waived.justification
    assert rolled.summary["compliant-with-waiver"] == 1
    # the clause rolls up to the worst of its requirements: ARW is still non-compliant
    status = next(c for c in rolled.clauses if c.id == "5.4.3.3a")
    assert status.status == "non-compliant"


def test_a_rejected_waiver_changes_nothing(rolled: Results) -> None:
    assert rolled.requirement("SF").verdict == "non-compliant"
    assert rolled.requirement("SF").waiver is None
    effects = {r.id: r.effect for r in rolled.requests}
    assert effects["RFW-002"] == "rejected: SF stays NC"
    assert effects["RFD-001"] == "proposed: BIAS stays PC"


def test_a_waiver_does_not_cover_a_value_beyond_what_it_accepts(files: tuple[Path, Path]) -> None:
    spec_path, statement_path = files
    statement = load_statement(statement_path)
    register = load_register(statement_path.parent / "register.yaml")
    found = _result("ARW-TIGHT", "non-compliant", value=0.003 * ARW_PER_SQRT_H)
    rolled = roll_up(_results([found], []), load_spec(spec_path).spec, statement, register)
    result = rolled.requirement("ARW-TIGHT")
    assert result.verdict == "non-compliant"
    assert "waiver RFW-001 does not cover it" in result.justification
    assert "beyond the 0.0025 deg/sqrt(h) it accepts" in result.justification


def test_a_document_awaiting_acceptance_holds_a_compliance_at_pc(rolled: Results) -> None:
    doc = rolled.requirement("DOC")
    assert doc.verdict == "partially-compliant"
    assert doc.uncapped_verdict == "compliant"
    assert [c.cause for c in doc.caps] == ["acceptance"]
    assert "document submitted, awaiting acceptance (AN-1 issue 2)" in doc.justification


def test_supplier_clauses_without_requirement_get_owner_and_status(rolled: Results) -> None:
    by_id = {c.id: c for c in rolled.clauses}
    assert by_id["4.2.1a"].status == "partially-compliant"  # AN-1 awaits acceptance
    assert by_id["4.2.1b"].status == "compliant"  # DD-1 accepted
    assert by_id["4.2.1b"].documents[0].accepted is not None
    assert by_id["4.2.1c"].status == "compliant-with-waiver"
    assert by_id["4.2.1c"].unwaived_status == "non-compliant"
    assert by_id["4.2.1d"].status == "not-verified"  # not answered
    assert {c.owner for c in by_id.values()} == {"supplier"}


STATIC = """\
name: static
role: static
site: {name: Toulouse, latitude: 43.56 deg}
segments:
  - {kind: static, duration: 600 s}
"""


@pytest.fixture(scope="module")
def campaign(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("campaign")
    (folder / "static.yaml").write_text(STATIC, encoding="utf-8")
    simulate_campaign(
        ROOT / "specs" / "fmm" / "astrix120-fog.yaml",
        [folder / "static.yaml"],
        folder / "out",
        units=1,
        seed=5,
        formats=("npz",),
    )
    return folder / "out" / "campaign.yaml"


NEW_KEYS = {
    "statement",
    "deviations",
    "requests",
    "signoff",
    "declared",
    "waiver",
    "unwaived_verdict",
    "owner",
    "unwaived_status",
    "accepted",
}


def _keys(data: object) -> set[str]:
    if isinstance(data, dict):
        return set(data) | {k for v in data.values() for k in _keys(v)}
    if isinstance(data, list):
        return {k for v in data for k in _keys(v)}
    return set()


def test_results_without_a_statement_keep_their_form(
    campaign: Path, files: tuple[Path, Path], tmp_path: Path
) -> None:
    spec_path, statement_path = files
    plain = verify(load_spec(spec_path), campaign)
    data = json.loads(json.dumps(plain.model_dump(mode="json")))
    assert not _keys(data) & NEW_KEYS
    assert set(data["summary"]) == set(VERIFICATION_VERDICTS)
    # the roll-up changes only what it says: the verdicts of unanswered requirements stay
    statement = load_statement(statement_path)
    register = load_register(statement_path.parent / "register.yaml")
    rolled = verify(load_spec(spec_path), campaign, statement=statement, register=register)
    for before, after in zip(plain.requirements, rolled.requirements, strict=True):
        if after.waiver is None and not any(c.cause == "acceptance" for c in after.caps):
            assert after.verdict == before.verdict
    # the SoC's documents served as evidence for DOC, and await acceptance
    assert plain.requirement("DOC").verdict == "not-verified"
    assert rolled.requirement("DOC").verdict == "partially-compliant"
    assert rolled.statement is not None and rolled.statement.id == "SOC-1"


def test_verify_cli_signs_off_the_baseline(
    campaign: Path, files: tuple[Path, Path], tmp_path: Path
) -> None:
    spec_path, statement_path = files
    output = tmp_path / "results.json"
    code = main(
        [
            "verify",
            str(spec_path),
            str(campaign),
            "--soc",
            str(statement_path),
            "-o",
            str(output),
            "--quiet",
            "--prepared-by",
            "A. Engineer (EGS), 2026-12-15",
            "--approved-by",
            "P. Martin",
        ]
    )
    assert code == 1  # ARW-TIGHT and others: not every requirement is closed
    data = json.loads(output.read_text(encoding="utf-8"))
    signoff = data["signoff"]
    assert [s["role"] for s in signoff["signatures"]] == ["prepared", "approved"]
    assert signoff["signatures"][0] == {
        "role": "prepared",
        "name": "A. Engineer (EGS)",
        "date": "2026-12-15",
    }
    assert (
        signoff["baseline"]["statement"] == hashlib.sha256(statement_path.read_bytes()).hexdigest()
    )
    assert signoff["baseline"]["spec"] == hashlib.sha256(spec_path.read_bytes()).hexdigest()
    assert signoff["baseline"]["campaign"] == hashlib.sha256(campaign.read_bytes()).hexdigest()


def test_a_signature_naming_nobody_is_one_line(
    campaign: Path, files: tuple[Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    spec_path, _ = files
    code = main(
        [
            "verify",
            str(spec_path),
            str(campaign),
            "-o",
            str(tmp_path / "r.json"),
            "--checked-by",
            ", 2026-12-01",
        ]
    )
    assert code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [
        "error: --checked-by ', 2026-12-01' names nobody "
        "(hint: write --checked-by 'Name, YYYY-MM-DD')"
    ]


def test_the_matrix_shows_declared_beside_verified_and_the_register(rolled: Results) -> None:
    from ecssgyro.io.html import render_html
    from ecssgyro.report.matrix import matrix_view

    view = matrix_view(rolled)
    rows = {row.id: row for row in view.requirements}
    assert rows["ARW"].declared is not None and rows["ARW"].declared.mark == "DISAGREES"
    assert (rows["ARW-TIGHT"].abbreviation, rows["ARW-TIGHT"].waiver) == ("CW", "RFW-001")
    assert rows["ARW-TIGHT"].close_out == "closed"
    assert view.procurement is not None
    kinds = [(a.item, a.why) for a in view.procurement.attention]
    assert kinds[0] == ("ARW", "disagrees")  # disagreements first
    assert ("ARW-TIGHT", "waiver") in kinds and ("4.2.1c", "waiver") in kinds
    assert ("DOC", "acceptance") in kinds and ("4.2.1a", "acceptance") in kinds
    assert [r.id for r in view.procurement.requests] == ["RFW-001", "RFW-002", "RFW-003", "RFD-001"]
    html = render_html("matrix.html.j2", view)
    assert '<th scope="col">Declared</th>' in html
    assert '<span class="mark mark-disagrees">DISAGREES</span>' in html
    assert '<span class="waiver">RFW-001</span>' in html


def test_a_plain_matrix_has_no_procurement_parts(rolled: Results) -> None:
    from ecssgyro.io.html import render_html
    from ecssgyro.report.matrix import matrix_view

    plain = _results([_result("ARW", "non-compliant")], [_clause("4.2.1a")])
    view = matrix_view(plain)
    assert view.procurement is None and view.signoff == ()
    assert [c.abbreviation for c in view.counts] == ["NC", "TBS", "NV", "PC", "C", "NA"]
    html = render_html("matrix.html.j2", view)
    assert "Declared" not in html and "Sign-off" not in html


def test_a_signoff_on_other_inputs_is_flagged(rolled: Results) -> None:
    from ecssgyro.report.procurement import signoff_entries
    from ecssgyro.verify.results import Signature
    from ecssgyro.verify.signoff import signed

    results = signed(rolled, [Signature(role="approved", name="P. Martin", date="2026-12-17")])
    entries = {e.label: e.lines for e in signoff_entries(results)}
    assert entries["Approved by"] == ("P. Martin, 2026-12-17",)
    assert entries["Baseline approved"][1] == "the baseline of these results"
    other = results.model_copy(
        update={"campaign": results.campaign.model_copy(update={"sha256": "f" * 64})}
    )
    entries = {e.label: e.lines for e in signoff_entries(other)}
    assert entries["Baseline approved"][1].startswith("NOT the baseline of these results")


def test_a_statement_of_another_spec_is_refused_in_one_line(
    campaign: Path, files: tuple[Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    spec_path, statement_path = files
    text = statement_path.read_text(encoding="utf-8").replace("id: TEST-SOC", "id: OTHER")
    statement_path.write_text(text, encoding="utf-8")
    output = tmp_path / "r.json"
    code = main(
        ["verify", str(spec_path), str(campaign), "--soc", str(statement_path), "-o", str(output)]
    )
    assert code == 2 and not output.exists()
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [
        f"error: {statement_path}:5:9: the statement answers OTHER, not the spec TEST-SOC "
        "(hint: give the statement of compliance written against this spec)"
    ]
