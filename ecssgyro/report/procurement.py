"""The procurement loop in the compliance matrix: the supplier's declared answer beside each
verified verdict, the deviation register, and the sign-off with the baseline it approves.

Every disagreement (declared C, verified NC), every declared answer with no evidence yet,
every document awaiting the customer's acceptance and every waiver applied is listed, so the
reader never has to scan the matrix for them. Cells are ready-to-print text.
"""

from __future__ import annotations

from dataclasses import dataclass

from ecssgyro.report.views import Entry
from ecssgyro.verify.results import (
    VERDICT_ABBREVIATIONS,
    ClauseStatus,
    DeclaredCompliance,
    RequestEntry,
    Results,
    SignOff,
)

__all__ = [
    "Attention",
    "DeclaredCell",
    "ProcurementView",
    "RequestRow",
    "declared_cell",
    "procurement_view",
    "signoff_entries",
]

#: Answer -> the verdict whose badge colour it takes.
_ANSWER_VERDICT = {
    "C": "compliant",
    "PC": "partially-compliant",
    "NC": "non-compliant",
    "NA": "not-applicable",
}

#: The mark beside a declared answer, by agreement; empty where nothing needs a look.
MARKS = {
    "agrees": "",
    "differs": "differs",
    "disagrees": "DISAGREES",
    "no-evidence": "no evidence yet",
    "not-answered": "not answered",
}


@dataclass(frozen=True)
class DeclaredCell:
    """The supplier's answer in a matrix cell, and how it stands against the verdict."""

    answer: str
    css: str
    agreement: str
    mark: str
    note: str
    comment: str
    requests: str


def declared_cell(declared: DeclaredCompliance | None) -> DeclaredCell | None:
    """The cell of a declared answer; none where no statement was read."""
    if declared is None:
        return None
    verdict = _ANSWER_VERDICT.get(declared.answer)
    abbreviation = VERDICT_ABBREVIATIONS[verdict] if verdict else "none"
    return DeclaredCell(
        answer=declared.answer,
        css=f"verdict verdict-{abbreviation}",
        agreement=declared.agreement,
        mark=MARKS[declared.agreement],
        note=declared.note,
        comment=declared.comment or "",
        requests=", ".join(declared.requests),
    )


@dataclass(frozen=True)
class Attention:
    """An item of the statement that needs a look: what, why, and where it is."""

    item: str
    anchor: str
    kind: str
    note: str
    why: str
    """disagrees, waiver, acceptance, no-evidence or not-answered: the mark's style."""


@dataclass(frozen=True)
class RequestRow:
    """One request of the register as the matrix prints it."""

    id: str
    kind: str
    items: str
    requested: str
    justification: str
    status: str
    decision: str
    effect: str


@dataclass(frozen=True)
class ProcurementView:
    """The statement of compliance and the register, as the matrix shows them."""

    sources: tuple[Entry, ...]
    tallies: tuple[Entry, ...]
    attention: tuple[Attention, ...]
    requests: tuple[RequestRow, ...]


def _request_row(request: RequestEntry) -> RequestRow:
    decision = (
        f"{request.status} by {request.decided_by} on {request.decided_on}"
        if request.decided_by
        else "awaiting the customer's decision"
    )
    return RequestRow(
        id=request.id,
        kind=request.kind,
        items=", ".join([*request.requirements, *request.clauses]),
        requested=request.requested,
        justification=request.justification,
        status=request.status,
        decision=decision,
        effect=request.effect,
    )


#: The marks that need a look, in the order the list shows them.
_LOOK = ("disagrees", "waiver", "acceptance", "no-evidence", "not-answered")


def _attention(results: Results) -> tuple[Attention, ...]:
    """Disagreements first, then waivers, acceptances awaited and answers without evidence."""
    found: list[tuple[str, Attention]] = []

    def add(why: str, item: str, anchor: str, kind: str, note: str) -> None:
        found.append((why, Attention(item, anchor, kind, note, why)))

    for result in results.requirements:
        declared = result.declared
        if declared is not None and declared.agreement in _LOOK:
            add(declared.agreement, result.id, result.id, MARKS[declared.agreement], declared.note)
        if result.waiver is not None and result.unwaived_verdict is not None:
            waiver = result.waiver
            note = (
                f"verified {VERDICT_ABBREVIATIONS[result.unwaived_verdict]}; accepted by "
                f"{waiver.decided_by} on {waiver.decided_on}: {waiver.requested}"
            )
            add("waiver", result.id, result.id, f"compliant with waiver {waiver.id}", note)
        for cap in result.caps:
            if cap.cause == "acceptance":
                add("acceptance", result.id, result.id, "awaiting acceptance", cap.reason)
    for clause in results.clauses:
        if clause.declared is None or clause.requirements:
            continue
        anchor, note = f"clause-{clause.id}", clause.note or ""
        if clause.waiver is not None:
            add("waiver", clause.id, anchor, f"compliant with waiver {clause.waiver.id}", note)
        elif _awaiting(clause):
            add("acceptance", clause.id, anchor, "awaiting acceptance", note)
        elif clause.declared.agreement in _LOOK:
            add(
                clause.declared.agreement, clause.id, anchor, MARKS[clause.declared.agreement], note
            )
    return tuple(item for _, item in sorted(found, key=lambda pair: _LOOK.index(pair[0])))


def _awaiting(clause: ClauseStatus) -> bool:
    """A supplier clause held at PC because a document closing it awaits acceptance."""
    return clause.status == "partially-compliant" and any(
        d.accepted is None for d in clause.documents
    )


def procurement_view(results: Results) -> ProcurementView | None:
    """The procurement part of the matrix; none for results verified without a statement."""
    statement = results.statement
    if statement is None:
        return None
    sources = [
        Entry(
            "Statement of compliance",
            (
                f"{statement.id or statement.path} issue {statement.issue or '-'}",
                f"{statement.path} [{statement.sha256[:12]}]",
            ),
        )
    ]
    if results.deviations is not None:
        register = results.deviations
        sources.append(
            Entry(
                "Deviation register",
                (
                    f"{register.id or register.path} issue {register.issue or '-'}",
                    f"{register.path} [{register.sha256[:12]}]",
                ),
            )
        )
    declared = [r.declared for r in results.requirements if r.declared is not None]
    supplier_clauses = [c for c in results.clauses if c.declared is not None and not c.requirements]
    counts = {a: sum(1 for d in declared if d.agreement == a) for a in MARKS}
    awaiting = sum(1 for r in results.requirements for c in r.caps if c.cause == "acceptance")
    awaiting += sum(1 for c in supplier_clauses if _awaiting(c))
    waived = sum(1 for r in results.requirements if r.waiver is not None)
    waived += sum(1 for c in supplier_clauses if c.waiver is not None)
    tallies = (
        Entry(
            "Requirements, declared against verified",
            (
                f"{counts['agrees']} agree, {counts['differs']} differ by one step (C against "
                f"PC), {counts['disagrees']} disagree, {counts['no-evidence']} have no "
                f"evidence yet, {counts['not-answered']} are not answered",
            ),
        ),
        Entry(
            "Supplier clauses no requirement covers",
            (
                f"{len(supplier_clauses)} clauses, each with its status from the answer and the "
                "documents closing it: "
                + ", ".join(
                    f"{n} {abbreviation}"
                    for abbreviation, n in _status_counts([c.status for c in supplier_clauses])
                ),
            ),
        ),
        Entry("Awaiting the customer's acceptance", (_items(awaiting),)),
        Entry("Closed by an accepted waiver", (_items(waived),)),
    )
    return ProcurementView(
        sources=tuple(sources),
        tallies=tallies,
        attention=_attention(results),
        requests=tuple(_request_row(r) for r in results.requests),
    )


def _items(count: int) -> str:
    return f"{count} item{'' if count == 1 else 's'}"


def _status_counts(statuses: list[str]) -> list[tuple[str, int]]:
    counted: dict[str, int] = {}
    for status in statuses:
        short = VERDICT_ABBREVIATIONS.get(status, status)
        counted[short] = counted.get(short, 0) + 1
    return sorted(counted.items(), key=lambda pair: -pair[1])


def signoff_entries(results: Results) -> tuple[Entry, ...]:
    """Who prepared, checked and approved the results, and whether the baseline they approve
    is the one these results rest on."""
    signoff: SignOff | None = results.signoff
    if signoff is None:
        return (Entry("Sign-off", ("not signed: nobody prepared, checked or approved these",)),)
    entries = [
        Entry(
            f"{signature.role.capitalize()} by",
            (signature.name + (f", {signature.date}" if signature.date else ""),),
        )
        for signature in signoff.signatures
    ]
    baseline = signoff.baseline
    approved = [
        f"spec {baseline.spec[:12]}",
        *([f"SoC {baseline.statement[:12]}"] if baseline.statement else []),
        *([f"register {baseline.deviations[:12]}"] if baseline.deviations else []),
        f"campaign {baseline.campaign[:12]}",
    ]
    actual = (
        results.spec.sha256,
        results.statement.sha256 if results.statement else None,
        results.deviations.sha256 if results.deviations else None,
        results.campaign.sha256,
    )
    matches = (baseline.spec, baseline.statement, baseline.deviations, baseline.campaign) == actual
    check = (
        "the baseline of these results"
        if matches
        else "NOT the baseline of these results: the signatures do not cover them"
    )
    entries.append(Entry("Baseline approved", (", ".join(approved), check)))
    return tuple(entries)
