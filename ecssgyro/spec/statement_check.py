"""A statement of compliance read beside its spec: unknown ids, missing answers, departures
without a request, requests that do not exist or do not cover the item, and the deviation
register's own references.

The findings are those of `ecssgyro check` (spec/findings.py), at the line of the answer or
request they concern, so a supplier fixes the SoC the way a customer fixes the spec.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterator
from pathlib import Path
from typing import get_args

from ecssgyro.spec.check import CheckResult
from ecssgyro.spec.compliance_statement import (
    Answer,
    LoadedStatement,
    clause_items,
    load_statement,
    requirement_items,
)
from ecssgyro.spec.deviations import LoadedRegister, Request, SpecReference, load_register
from ecssgyro.spec.findings import SEVERITY_ORDER, Finding, Severity
from ecssgyro.spec.model import Spec
from ecssgyro.standard import catalogue

#: Codes of the findings on a statement of compliance and its register.
STATEMENT_CODES: tuple[str, ...] = (
    "SOC-SPEC-ISSUE",
    "SOC-UNKNOWN-ID",
    "SOC-NOT-ANSWERED",
    "SOC-OPEN",
    "SOC-NO-REQUEST",
    "SOC-UNKNOWN-REQUEST",
    "SOC-REQUEST-SCOPE",
    "SOC-REQUEST-REJECTED",
    "SOC-NA-APPLICABLE",
    "SOC-DOCUMENT-UNKNOWN-ID",
    "RFX-SPEC-ISSUE",
    "RFX-UNKNOWN-ID",
)


def _finding(
    loaded: LoadedStatement | LoadedRegister,
    path: tuple[str | int, ...],
    severity: Severity,
    code: str,
    message: str,
    hint: str,
    clause: str | None = None,
    *,
    key: bool = False,
) -> Finding:
    location = loaded.document.source.where(path, key=key)
    return Finding(
        severity,
        code,
        message,
        hint=hint,
        clause=clause,
        file=str(loaded.path),
        line=location.line,
        column=location.column,
    )


def _issue_finding(
    loaded: LoadedStatement | LoadedRegister,
    path: tuple[str | int, ...],
    answered: SpecReference,
    spec: Spec,
    code: str,
) -> Iterator[Finding]:
    if (answered.id, answered.issue) != (spec.document.id, spec.document.issue):
        yield _finding(
            loaded,
            path,
            "warning",
            code,
            f"is written against {answered.id} issue {answered.issue}, but the spec is "
            f"{spec.document.id} issue {spec.document.issue}",
            "update the answers to the spec's issue (ecssgyro diff shows what changed), then "
            "the issue named here",
        )


def check_statement(
    loaded: LoadedStatement, spec: Spec, register: LoadedRegister | None
) -> list[Finding]:
    """The findings on a statement of compliance against its spec and its register."""
    statement = loaded.statement
    findings = list(
        _issue_finding(
            loaded, ("document", "spec"), statement.document.spec, spec, "SOC-SPEC-ISSUE"
        )
    )
    requirements = [item.id for item in requirement_items(spec)]
    all_requirements = {r.id for r in spec.requirements}
    book = catalogue()
    clauses = [item.id for item in clause_items(spec)]
    sections = (
        (
            "requirements",
            all_requirements,
            requirements,
            "is not in the spec",
            "answer the spec's requirement ids (ecssgyro soc init lists them)",
            "traces to a clause the spec tailors out",
        ),
        (
            "clauses",
            {clause.id for clause in book},
            clauses,
            f"is not a clause of {book.standard}",
            "write the clause id as the standard numbers it (ecssgyro clauses)",
            "is not one the supplier answers (a customer clause, an option of an either-or "
            "list, or tailored out)",
        ),
    )
    for section, known, answerable, unknown, fix, not_needed in sections:
        kind = section.removesuffix("s")
        answers = statement.requirements if section == "requirements" else statement.clauses
        for index, answer in enumerate(answers):
            if answer.id in answerable:
                continue
            severity: Severity = "error" if answer.id not in known else "info"
            message = unknown if answer.id not in known else not_needed
            findings.append(
                _finding(
                    loaded,
                    (section, index, "id"),
                    severity,
                    "SOC-UNKNOWN-ID",
                    f"{kind} {answer.id} {message}",
                    fix if severity == "error" else "its answer is not needed; remove it",
                    clause=answer.id if section == "clauses" else None,
                )
            )
    findings.extend(_missing(loaded, requirements, "requirements"))
    findings.extend(_missing(loaded, clauses, "clauses"))
    findings.extend(_answers(loaded, register))
    known = all_requirements | {clause.id for clause in book}
    for index, document in enumerate(statement.documents):
        for position, item in enumerate(document.closes):
            if item not in known:
                findings.append(
                    _finding(
                        loaded,
                        ("documents", index, "closes", position),
                        "error",
                        "SOC-DOCUMENT-UNKNOWN-ID",
                        f"document {document.id} closes {item}, which is neither a requirement "
                        "of the spec nor a clause of the standard",
                        "name requirement ids of the spec or clause ids of the standard",
                    )
                )
    return findings


#: How many missing ids one finding names before it counts the rest.
_NAMED = 8


def _missing(loaded: LoadedStatement, expected: list[str], section: str) -> Iterator[Finding]:
    """One finding per section naming the items without an answer (the first few, and how
    many more): they all sit at the section's key, and a long list helps nobody there."""
    statement = loaded.statement
    answers = statement.requirements if section == "requirements" else statement.clauses
    given = {a.id for a in answers}
    missing = [item_id for item_id in expected if item_id not in given]
    if not missing:
        return
    kind = "requirement" if section == "requirements" else "clause"
    named = ", ".join(missing[:_NAMED])
    more = f" and {len(missing) - _NAMED} more" if len(missing) > _NAMED else ""
    plural = "s" if len(missing) > 1 else ""
    whose = "of the spec" if kind == "requirement" else "the supplier meets"
    yield _finding(
        loaded,
        (section,),
        "error",
        "SOC-NOT-ANSWERED",
        f"{len(missing)} {kind}{plural} {whose} {'have' if plural else 'has'} no answer: "
        f"{named}{more}",
        f"add '- {{id: {missing[0]}, compliance: open}}' under {section} for each and answer "
        "it (ecssgyro soc init writes every item)",
        key=True,
    )


def _answers(loaded: LoadedStatement, register: LoadedRegister | None) -> Iterator[Finding]:
    statement = loaded.statement
    for section, answers in (
        ("requirements", statement.requirements),
        ("clauses", statement.clauses),
    ):
        for index, answer in enumerate(answers):
            at = (section, index)
            clause = answer.id if section == "clauses" else None
            if answer.compliance == "open":
                yield _finding(
                    loaded,
                    (*at, "compliance"),
                    "warning",
                    "SOC-OPEN",
                    f"{answer.id} is not answered yet",
                    "answer C, PC, NC or NA",
                    clause,
                )
            if answer.compliance in ("NC", "PC") and not answer.requests:
                severity: Severity = "error" if answer.compliance == "NC" else "warning"
                yield _finding(
                    loaded,
                    (*at, "compliance"),
                    severity,
                    "SOC-NO-REQUEST",
                    f"{answer.id} is declared {answer.compliance} without a request for "
                    "deviation or waiver",
                    "raise an RFD (before the fact) or RFW (after it) in the register and name "
                    "it under requests",
                    clause,
                )
            if answer.compliance == "NA":
                yield _finding(
                    loaded,
                    (*at, "compliance"),
                    "warning",
                    "SOC-NA-APPLICABLE",
                    f"{answer.id} is declared not applicable, but the spec keeps it applicable",
                    "ask the customer to tailor it out, or raise a request for deviation",
                    clause,
                )
            for position, request_id in enumerate(answer.requests):
                yield from _request_reference(
                    loaded, (*at, "requests", position), answer.id, request_id, register, clause
                )


def _request_reference(
    loaded: LoadedStatement,
    at: tuple[str | int, ...],
    item_id: str,
    request_id: str,
    register: LoadedRegister | None,
    clause: str | None,
) -> Iterator[Finding]:
    request: Request | None = None if register is None else register.register.request(request_id)
    if request is None:
        where_to = (
            f"the register {register.path.name}"
            if register is not None
            else "a register (document.deviations names none)"
        )
        yield _finding(
            loaded,
            at,
            "error",
            "SOC-UNKNOWN-REQUEST",
            f"{item_id} refers to {request_id}, which is not in {where_to}",
            "add the request to the deviation register, or correct the id",
            clause,
        )
        return
    if item_id not in (*request.requirements, *request.clauses):
        yield _finding(
            loaded,
            at,
            "warning",
            "SOC-REQUEST-SCOPE",
            f"{request_id} does not name {item_id} among what it departs from",
            f"add {item_id} to the request's requirements or clauses",
            clause,
        )
    if request.status == "rejected":
        yield _finding(
            loaded,
            at,
            "warning",
            "SOC-REQUEST-REJECTED",
            f"{request_id} was rejected by {request.decided_by} on {request.decided_on}: it "
            f"covers no departure of {item_id}",
            "meet the requirement, or raise a new request",
            clause,
        )


def check_register(loaded: LoadedRegister, spec: Spec) -> list[Finding]:
    """The findings on a deviation register against its spec."""
    register = loaded.register
    findings = list(
        _issue_finding(loaded, ("document", "spec"), register.document.spec, spec, "RFX-SPEC-ISSUE")
    )
    requirements = {r.id for r in spec.requirements}
    book = catalogue()
    for index, request in enumerate(register.requests):
        for name, known, what, fix in (
            ("requirements", requirements, "a requirement of the spec", "use the spec's ids"),
            (
                "clauses",
                {c.id for c in book},
                f"a clause of {book.standard}",
                "write the clause id as the standard numbers it (ecssgyro clauses)",
            ),
        ):
            for position, item in enumerate(getattr(request, name)):
                if item not in known:
                    findings.append(
                        _finding(
                            loaded,
                            ("requests", index, name, position),
                            "error",
                            "RFX-UNKNOWN-ID",
                            f"{request.id} departs from {item}, which is not {what}",
                            fix,
                        )
                    )
    return findings


def check_statement_file(spec_result: CheckResult, path: Path) -> list[CheckResult]:
    """A statement of compliance (and the register it names) checked beside a checked spec:
    one result per file. A file that cannot be read raises SpecError at its line."""
    loaded = load_statement(path)
    register_path = loaded.register_path()
    register = load_register(register_path) if register_path is not None else None
    if spec_result.spec is None:
        blocked = Finding(
            "error",
            "SOC-SPEC-ISSUE",
            f"the spec {spec_result.path} does not validate: the statement cannot be checked "
            "against it",
            hint="fix the spec's schema errors first",
            file=str(path),
            line=1,
            column=1,
        )
        return [CheckResult(path, None, (blocked,))]
    statement = loaded.statement
    answers = Counter(a.compliance for a in (*statement.requirements, *statement.clauses))
    counted = ", ".join(f"{answers[a]} {a}" for a in get_args(Answer) if answers[a])
    results = [
        _result(
            path,
            check_statement(loaded, spec_result.spec, register),
            f"statement of compliance: {sum(answers.values())} answers, {counted or 'none'}",
        )
    ]
    if register is not None:
        status = Counter(r.status for r in register.register.requests)
        results.append(
            _result(
                register.path,
                check_register(register, spec_result.spec),
                f"deviation register: {len(register.register.requests)} requests, "
                + ", ".join(f"{n} {s}" for s, n in sorted(status.items())),
            )
        )
    return results


def _result(path: Path, findings: list[Finding], detail: str) -> CheckResult:
    ordered = sorted(
        findings, key=lambda f: (f.line or 0, f.column or 0, SEVERITY_ORDER[f.severity], f.code)
    )
    return CheckResult(path, None, tuple(ordered), detail)
