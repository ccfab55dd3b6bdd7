"""The procurement roll-up: the supplier's statement of compliance (SoC) and the deviation
register laid over the verified verdicts.

It runs after the engine, in this order, each step visible in the result it changes:

1. acceptance: a compliant verdict that rests on supplier documents alone is held at
   partially compliant until the customer accepts every one of them ("document submitted,
   awaiting acceptance"), a cap like those of verify/evidence.py;
2. declared against verified: each requirement carries the supplier's answer and how it
   stands against the verdict (agrees, differs, disagrees, no evidence yet, not answered);
3. waivers: an accepted request for waiver that names the requirement (or its clause) turns
   a non-compliant or partially compliant verdict into compliant-with-waiver, the verdict
   before it kept in `unwaived_verdict`; when the request asks for a value and the value
   found exceeds it, the waiver does not cover the departure and the verdict stands. A
   rejected or proposed request changes nothing, and an accepted deviation is a change of
   the requirement for the next issue of the spec, shown but not applied;
4. clauses: the supplier's clauses that no requirement covers take their status from the
   answer and the documents closing them, with the supplier as owner.

Nothing here runs without a statement, so the results of a plain verification keep their
bytes.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from ecssgyro.core.errors import UnitError
from ecssgyro.core.quantities import Quantity
from ecssgyro.core.units import parse_quantity, to_si
from ecssgyro.data.campaign import Campaign, Evidence
from ecssgyro.data.digest import sha256_of
from ecssgyro.spec.compliance_statement import (
    SUPPLIER_ACTORS,
    Answer,
    ItemAnswer,
    LoadedStatement,
    StatementOfCompliance,
    SupplierDocument,
    answers_clause,
    requirement_items,
)
from ecssgyro.spec.deviations import LoadedRegister, Request
from ecssgyro.spec.model import Spec
from ecssgyro.standard import catalogue
from ecssgyro.verify.results import (
    VERDICT_ABBREVIATIONS,
    VERDICT_ORDER,
    Acceptance,
    Agreement,
    AppliedRequest,
    ClauseStatus,
    DeclaredCompliance,
    DocumentEvidence,
    RequestEntry,
    RequirementResult,
    Results,
    Source,
    Verdict,
    VerdictCap,
    summary_of,
)

__all__ = ["roll_up", "with_statement_documents"]

AWAITING = "document submitted, awaiting acceptance"

#: The answer a verdict corresponds to, for comparing declared with verified.
_ANSWER_OF: dict[str, Answer] = {
    "compliant": "C",
    "partially-compliant": "PC",
    "non-compliant": "NC",
    "not-applicable": "NA",
}


def with_statement_documents(
    campaign: Campaign, statement: StatementOfCompliance, spec: Spec
) -> Campaign:
    """The campaign with the SoC's documents added to its evidence, one entry per
    requirement of the spec a document closes, so the engine decides on them as on any
    declared document (a clause id in `closes` is for the clause roll-up, not evidence)."""
    requirements = {requirement.id for requirement in spec.requirements}
    added = [
        Evidence(
            requirement=item,
            method=document.method,
            document=document.id,
            issue=document.issue,
            value=document.value,
            verdict=document.verdict,
            responsible=statement.document.supplier,
        )
        for document in statement.documents
        for item in document.closes
        if item in requirements
    ]
    if not added:
        return campaign
    return campaign.model_copy(update={"evidence": [*campaign.evidence, *added]})


@dataclass(frozen=True)
class _Register:
    """The requests of the register, what each did, and the acceptances of the SoC."""

    requests: tuple[Request, ...]
    accepted: dict[tuple[str, str], Acceptance]

    def waivers_for(self, item: str, clause: str | None) -> list[Request]:
        return [
            r
            for r in self.requests
            if r.kind == "waiver"
            and r.status == "accepted"
            and (item in r.requirements or (clause is not None and clause in r.clauses))
        ]


def roll_up(
    results: Results,
    spec: Spec,
    loaded: LoadedStatement,
    register: LoadedRegister | None,
) -> Results:
    """The results with the SoC's answers, the customer's acceptances and the accepted
    waivers applied, and every supplier clause given an owner and a status."""
    statement = loaded.statement
    accepted = {
        (document.id, document.issue): Acceptance(
            by=document.accepted.by, date=document.accepted.date
        )
        for document in statement.documents
        if document.accepted is not None
    }
    book = _Register(tuple(register.register.requests) if register else (), accepted)
    effects: dict[str, list[str]] = {}
    answerable = {item.id for item in requirement_items(spec)}
    requirements = [
        _requirement(result, spec, statement, book, effects, answerable)
        for result in results.requirements
    ]
    clauses = [
        _clause(status, requirements, spec, statement, book, effects) for status in results.clauses
    ]
    return results.model_copy(
        update={
            "requirements": requirements,
            "clauses": clauses,
            "summary": summary_of((r.verdict for r in requirements), with_waivers=True),
            "statement": Source(
                path=str(loaded.path),
                sha256=sha256_of(loaded.path),
                id=statement.document.id,
                issue=statement.document.issue,
            ),
            "deviations": None
            if register is None
            else Source(
                path=str(register.path),
                sha256=sha256_of(register.path),
                id=register.register.document.id,
                issue=register.register.document.issue,
            ),
            "requests": [_entry(r, effects.get(r.id, [])) for r in book.requests],
        }
    )


# --- requirements ---------------------------------------------------------------------------


def _requirement(
    result: RequirementResult,
    spec: Spec,
    statement: StatementOfCompliance,
    book: _Register,
    effects: dict[str, list[str]],
    answerable: set[str],
) -> RequirementResult:
    result = _with_acceptance(result, book)
    answer = statement.answer(result.id)
    if answer is not None or result.id in answerable:
        result = result.model_copy(update={"declared": _declared(answer, result.verdict)})
    return _waived(result, spec, book, effects)


def _with_acceptance(result: RequirementResult, book: _Register) -> RequirementResult:
    """Documents marked with the customer's acceptance; a compliant verdict on documents
    alone, one of them not accepted, held at partially compliant (the cap 'acceptance')."""
    if not result.documents:
        return result
    documents = [
        d.model_copy(update={"accepted": book.accepted.get((d.document, d.issue))})
        for d in result.documents
    ]
    update: dict[str, object] = {"documents": documents}
    waiting = [d for d in documents if d.accepted is None]
    if waiting and not result.records and result.verdict == "compliant":
        names = ", ".join(f"{d.document} issue {d.issue}" for d in waiting)
        reason = f"{AWAITING} ({names})"
        update.update(
            verdict="partially-compliant",
            uncapped_verdict=result.uncapped_verdict or result.verdict,
            caps=[*result.caps, VerdictCap(cause="acceptance", reason=reason)],
            justification=f"{result.justification}; at most partially compliant: {reason}",
        )
    return result.model_copy(update=update)


def _declared(answer: ItemAnswer | None, verdict: str) -> DeclaredCompliance:
    """The supplier's answer beside the verdict, and how the two stand."""
    if answer is None or answer.compliance == "open":
        return DeclaredCompliance(
            answer="open",
            comment=None if answer is None else answer.comment,
            requests=[] if answer is None else list(answer.requests),
            agreement="not-answered",
            note="not answered in the statement of compliance",
        )
    verified = VERDICT_ABBREVIATIONS[verdict]
    agreement = _agreement(answer.compliance, verdict)
    notes: dict[Agreement, str] = {
        "agrees": f"declared {answer.compliance}, verified {verified}",
        "differs": f"declared {answer.compliance}, verified {verified}",
        "disagrees": f"declared {answer.compliance}, verified {verified}",
        "no-evidence": f"declared {answer.compliance}, no evidence yet ({verified})",
        "not-answered": "not answered",
    }
    return DeclaredCompliance(
        answer=answer.compliance,
        comment=answer.comment,
        requests=list(answer.requests),
        agreement=agreement,
        note=notes[agreement],
    )


def _agreement(declared: Answer, verdict: str) -> Agreement:
    """Same answer: agrees. No verdict on evidence yet: no evidence. C against PC: differs
    (one step). Anything against NC, NC against C or PC, NA against any other: disagrees."""
    found = _ANSWER_OF.get(verdict)
    if found is None:
        return "no-evidence"
    if found == declared:
        return "agrees"
    if {found, declared} == {"C", "PC"}:
        return "differs"
    return "disagrees"


def _waived(
    result: RequirementResult, spec: Spec, book: _Register, effects: dict[str, list[str]]
) -> RequirementResult:
    requests = [
        r for r in book.requests if result.id in r.requirements or result.clause in r.clauses
    ]
    for request in requests:
        if request.status != "accepted":
            effects.setdefault(request.id, []).append(
                f"{request.status}: {result.id} stays {VERDICT_ABBREVIATIONS[result.verdict]}"
            )
        elif request.kind == "deviation":
            effects.setdefault(request.id, []).append(
                f"accepted deviation of {result.id}: a change of the requirement, to carry into "
                f"the next issue of the spec; verified against the issued one "
                f"({VERDICT_ABBREVIATIONS[result.verdict]})"
            )
    for request in book.waivers_for(result.id, result.clause):
        if result.verdict not in ("non-compliant", "partially-compliant"):
            effects.setdefault(request.id, []).append(
                f"{result.id} is {VERDICT_ABBREVIATIONS[result.verdict]}: a waiver covers a "
                "departure found, so it changes nothing here"
            )
            continue
        exceeded = _exceeds(result, request, spec)
        if exceeded is not None:
            effects.setdefault(request.id, []).append(f"does not cover {result.id}: {exceeded}")
            return result.model_copy(
                update={
                    "justification": f"{result.justification}; waiver {request.id} does not "
                    f"cover it: {exceeded}"
                }
            )
        assert request.decided_by is not None and request.decided_on is not None
        effects.setdefault(request.id, []).append(
            f"{result.id}: {VERDICT_ABBREVIATIONS[result.verdict]} -> compliant with waiver"
        )
        return result.model_copy(
            update={
                "verdict": "compliant-with-waiver",
                "unwaived_verdict": result.verdict,
                "waiver": _applied(request),
                "justification": f"compliant with waiver {request.id} (accepted by "
                f"{request.decided_by} on {request.decided_on}: {request.requested}); "
                f"without it {VERDICT_ABBREVIATIONS[result.verdict]}: {result.justification}",
            }
        )
    return result


def _exceeds(result: RequirementResult, request: Request, spec: Spec) -> str | None:
    """Why the value found lies beyond the value a waiver accepts; None when it does not, or
    when the request asks for text rather than a value in the limit's dimension."""
    requirement = next((r for r in spec.requirements if r.id == result.id), None)
    if requirement is None or not isinstance(requirement.limit, Quantity):
        return None
    if result.measured is None or result.limit is None:
        return None
    try:
        accepted = to_si(parse_quantity(request.requested, requirement.limit.dimension))
    except UnitError:
        return None
    found = result.measured.si
    beyond = found < accepted if result.bound == "lower" else abs(found) > accepted
    if not beyond:
        return None
    return f"the value found, {result.measured.text}, is beyond the {request.requested} it accepts"


def _applied(request: Request) -> AppliedRequest:
    assert request.decided_by is not None and request.decided_on is not None
    return AppliedRequest(
        id=request.id,
        kind=request.kind,
        requested=request.requested,
        decided_by=request.decided_by,
        decided_on=request.decided_on,
    )


# --- clauses ---------------------------------------------------------------------------------


def _clause(
    status: ClauseStatus,
    requirements: list[RequirementResult],
    spec: Spec,
    statement: StatementOfCompliance,
    book: _Register,
    effects: dict[str, list[str]],
) -> ClauseStatus:
    clause = catalogue().get(status.id)
    supplier = clause is not None and clause.actor in SUPPLIER_ACTORS
    owner = "supplier" if supplier else "customer"
    answered = clause is not None and answers_clause(clause, spec)
    update: dict[str, object] = {"owner": owner}
    if status.requirements:
        tracing = [r.verdict for r in requirements if r.id in status.requirements]
        if status.status != "not-applicable" and tracing:
            update["status"] = _worst(tracing)
        if answered:
            update["declared"] = _declared(
                statement.answer(status.id, clause=True), str(update.get("status", status.status))
            )
        return status.model_copy(update=update)
    if not answered or status.status != "no-requirement":
        return status.model_copy(update=update)
    answer = statement.answer(status.id, clause=True)
    closing = statement.documents_closing(status.id)
    documents = [_document(d, statement, book) for d in closing]
    verdict, note = _clause_verdict(answer, closing, documents)
    update.update(
        status=verdict,
        note=note,
        documents=documents,
        declared=_declared(answer, verdict),
    )
    result = status.model_copy(update=update)
    for request in book.requests:
        if status.id in request.clauses and request.status != "accepted":
            effects.setdefault(request.id, []).append(
                f"{request.status}: clause {status.id} stays {VERDICT_ABBREVIATIONS[verdict]}"
            )
    for request in book.waivers_for(status.id, status.id):
        if verdict not in ("non-compliant", "partially-compliant"):
            continue
        assert request.decided_by is not None and request.decided_on is not None
        effects.setdefault(request.id, []).append(
            f"clause {status.id}: {VERDICT_ABBREVIATIONS[verdict]} -> compliant with waiver"
        )
        return result.model_copy(
            update={
                "status": "compliant-with-waiver",
                "unwaived_status": verdict,
                "waiver": _applied(request),
                "note": f"compliant with waiver {request.id} (accepted by {request.decided_by} "
                f"on {request.decided_on}); without it {VERDICT_ABBREVIATIONS[verdict]}: {note}",
            }
        )
    return result


def _worst(verdicts: Iterable[Verdict]) -> Verdict:
    return min(verdicts, key=VERDICT_ORDER.index)


def _document(
    document: SupplierDocument, statement: StatementOfCompliance, book: _Register
) -> DocumentEvidence:
    return DocumentEvidence(
        document=document.id,
        issue=document.issue,
        method=document.method,
        responsible=statement.document.supplier,
        declared=document.value or document.verdict,
        accepted=book.accepted.get((document.id, document.issue)),
    )


def _clause_verdict(
    answer: ItemAnswer | None,
    closing: list[SupplierDocument],
    documents: list[DocumentEvidence],
) -> tuple[Verdict, str]:
    """A supplier clause without requirement: the answer, as far as its documents close it."""
    if answer is None or answer.compliance == "open":
        return "not-verified", "not answered in the statement of compliance"
    if answer.compliance == "NA":
        return "not-verified", "declared not applicable, but the spec keeps the clause applicable"
    if answer.compliance == "NC":
        return "non-compliant", "declared non-compliant by the supplier"
    failing = [d.id for d in closing if d.verdict == "non-compliant"]
    if failing:
        return "non-compliant", f"{', '.join(failing)} declares it non-compliant"
    if not documents:
        return "not-verified", f"declared {answer.compliance}; no document closes it yet"
    names = ", ".join(f"{d.document} issue {d.issue}" for d in documents)
    waiting = [f"{d.document} issue {d.issue}" for d in documents if d.accepted is None]
    if waiting:
        return "partially-compliant", f"{AWAITING} ({', '.join(waiting)})"
    if answer.compliance == "PC":
        return "partially-compliant", f"declared partially compliant; closed by {names}"
    accepted = "; ".join(
        f"{d.document} issue {d.issue} accepted by {d.accepted.by} on {d.accepted.date}"
        for d in documents
        if d.accepted is not None
    )
    return "compliant", f"closed by {accepted}"


def _entry(request: Request, effects: list[str]) -> RequestEntry:
    if not effects:
        effects = [
            "awaiting the customer's decision"
            if request.status == "proposed"
            else f"{request.status}: names nothing verified here"
        ]
    return RequestEntry(
        id=request.id,
        kind=request.kind,
        requirements=list(request.requirements),
        clauses=list(request.clauses),
        requested=request.requested,
        justification=request.justification,
        status=request.status,
        decided_by=request.decided_by,
        decided_on=request.decided_on,
        effect="; ".join(effects),
    )
