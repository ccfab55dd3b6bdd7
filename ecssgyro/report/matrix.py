"""The compliance matrix as a view: one row per clause, the VCD, traceability, open items.

Built from the results JSON alone (it carries the spec's and the campaign's identities), so a
supplier can hand the matrix on without the test data. Every cell is ready-to-print text: the
renderers (HTML, PDF, XLSX, CSV, Markdown) only lay it out.

The VCD view follows ECSS-E-ST-10-02: per requirement the verification methods, whether it
complies (yes, partial, no) and whether its close-out is open or closed.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass
from urllib.parse import quote

from ecssgyro.core.version import __version__
from ecssgyro.report.evidence import banners, life_text, value_basis, value_heading
from ecssgyro.report.plots import Figure, figures_of
from ecssgyro.report.procurement import (
    DeclaredCell,
    ProcurementView,
    declared_cell,
    procurement_view,
    signoff_entries,
)
from ecssgyro.report.texts import (
    margin_percent_text,
    performance_label,
    plain_number,
    value_with_uncertainty,
    verdict_words,
)
from ecssgyro.report.values import ValueCells, value_cells
from ecssgyro.report.views import Entry, Header
from ecssgyro.standard import catalogue
from ecssgyro.standard.model import Catalogue
from ecssgyro.verify.results import (
    VERDICT_ABBREVIATIONS,
    VERDICT_ORDER,
    VERIFICATION_VERDICTS,
    ClauseStatus,
    DocumentEvidence,
    Measured,
    RequirementResult,
    Results,
)

#: Verdicts that leave something to do: the open items of the summary.
OPEN_VERDICTS = ("non-compliant", "partially-compliant", "not-verified", "to-be-specified")

#: ECSS-E-ST-10-02 compliance word of each verdict ("-" while there is no verdict yet).
COMPLIANCE = {
    "compliant": "yes",
    "partially-compliant": "partial",
    "non-compliant": "no",
    "not-applicable": "n/a",
    "not-verified": "-",
    "to-be-specified": "-",
    "compliant-with-waiver": "yes, with waiver",
}

#: Verdicts that close a requirement in the VCD.
CLOSED = ("compliant", "not-applicable", "compliant-with-waiver")

NO_REQUIREMENT = "no-requirement"
NO_REQUIREMENT_ABBREVIATION = "-"

TAILORING_TEXT = {
    "applicable": "applicable",
    "modified": "applicable with modification",
    "not-applicable": "not applicable",
}

METHOD_TEXT = {
    "test": "T",
    "analysis": "A",
    "review-of-design": "R",
    "inspection": "I",
}


def verdict_abbreviation(status: str) -> str:
    """``compliant`` -> ``C``; a clause with no requirement prints ``-``."""
    return VERDICT_ABBREVIATIONS.get(status, NO_REQUIREMENT_ABBREVIATION)


def verdict_css(status: str) -> str:
    """The CSS classes of a verdict badge, shared with the data sheet (report.css):
    ``verdict verdict-NC``; a clause with no requirement gets ``verdict verdict-none``."""
    abbreviation = VERDICT_ABBREVIATIONS.get(status, "none")
    return f"verdict verdict-{abbreviation}"


def short_sha(digest: str) -> str:
    """The first 12 hex digits of a SHA-256: enough to tell files apart, short enough to read."""
    return digest[:12]


def short_path(path: str) -> str:
    """The last two parts of a record path (unit folder and file), for narrow cells."""
    return "/".join(path.replace("\\", "/").split("/")[-2:])


def group_of(section: str) -> str:
    """The clause group a section belongs to in the filters: ``5.4.2.2.2`` -> ``5.4.2``.

    Chapter 4 and the first sections of 5 group by two levels, the metrics of 5.4 by three,
    and Annex A is one group.
    """
    if section.startswith("A"):
        return "A"
    parts = section.split(".")
    depth = 3 if parts[:2] == ["5", "4"] else 2
    return ".".join(parts[:depth])


@dataclass(frozen=True)
class Evidence:
    """A record (file and short SHA-256) or a document (reference and issue) behind a verdict."""

    kind: str
    name: str
    short_name: str
    reference: str
    detail: str

    @property
    def text(self) -> str:
        return f"{self.name} [{self.reference}]"


@dataclass(frozen=True)
class AxisRow:
    """The verdict and value of one sensing axis of a requirement judged axis by axis."""

    axis: str
    verdict: str
    abbreviation: str
    css: str
    measured: str
    margin: str
    deciding: bool
    """The axis whose verdict the requirement takes (the worst)."""


@dataclass(frozen=True)
class RequirementRow:
    """One requirement with its verdict, values and evidence, as text."""

    id: str
    title: str
    clause: str
    clause_title: str
    clause_known: bool
    metric: str
    methods: str
    methods_short: str
    verdict: str
    abbreviation: str
    css: str
    measured: str
    basis: str
    simulated: bool
    limit: str
    margin: str
    margin_percent: float | None
    statistics: str
    justification: str
    evidence: tuple[Evidence, ...]
    compliance: str
    close_out: str
    #: The value, uncertainty, limit and margin as numbers, for the spreadsheets.
    values: ValueCells
    declared: DeclaredCell | None = None
    """The supplier's answer, when the results read a statement of compliance."""
    waiver: str = ""
    """The accepted waiver behind a compliant-with-waiver verdict, e.g. 'RFW-001'."""
    axes: tuple[AxisRow, ...] = ()

    @property
    def evidence_text(self) -> str:
        return "; ".join(item.text for item in self.evidence)

    @property
    def measured_with_basis(self) -> str:
        """The value and what it is, in one cell: '0.002 deg/h (worst unit A); simulated, BOL'."""
        return f"{self.measured}; {self.basis}" if self.basis else self.measured

    @property
    def verdict_words(self) -> str:
        return verdict_words(self.verdict)


@dataclass(frozen=True)
class ClauseRow:
    """One clause of the standard with its tailoring, status and the requirements tracing to it."""

    id: str
    group: str
    title: str
    actor: str
    tailoring: str
    note: str
    status: str
    abbreviation: str
    css: str
    customer_specifies: bool
    uncovered: bool
    requirements: tuple[RequirementRow, ...]
    owner: str = ""
    """Who closes the clause, when the results read a statement of compliance."""
    declared: DeclaredCell | None = None
    evidence: tuple[Evidence, ...] = ()
    """Supplier documents that close a clause no requirement covers."""
    waiver: str = ""

    @property
    def status_words(self) -> str:
        return verdict_words(self.status)

    @property
    def verdicts(self) -> str:
        """Every verdict shown in the row (for the HTML filter), space separated."""
        shown = {self.abbreviation, *(r.abbreviation for r in self.requirements)}
        return " ".join(sorted(shown))


@dataclass(frozen=True)
class Group:
    """A clause group of the filter: ``5.4.3`` Noise."""

    key: str
    heading: str
    clauses: int


@dataclass(frozen=True)
class Count:
    """How many requirements (or clauses) have one verdict."""

    verdict: str
    words: str
    abbreviation: str
    css: str
    count: int


@dataclass(frozen=True)
class MatrixView:
    """Everything the compliance matrix shows, in the order it shows it."""

    header: Header
    sources: tuple[Entry, ...]
    banners: tuple[str, ...]
    value_heading: str
    counts: tuple[Count, ...]
    clause_counts: tuple[Count, ...]
    open_items: tuple[RequirementRow, ...]
    clauses: tuple[ClauseRow, ...]
    groups: tuple[Group, ...]
    requirements: tuple[RequirementRow, ...]
    orphans: tuple[RequirementRow, ...]
    uncovered: tuple[ClauseRow, ...]
    figures: tuple[Figure, ...]
    legend: tuple[Entry, ...]
    procurement: ProcurementView | None = None
    """The statement of compliance and the register; none for a plain verification."""
    signoff: tuple[Entry, ...] = ()

    @property
    def total(self) -> int:
        return len(self.requirements)

    def in_matrix(self, requirement_id: str) -> bool:
        """Whether the requirement has a row in the matrix by clause (an orphan has not)."""
        return all(row.id != requirement_id for row in self.orphans)

    def anchor(self, requirement_id: str) -> str:
        """The HTML id a link to a requirement goes to: its matrix row (values, justification),
        or its VCD row when its clause is not in the catalogue."""
        prefix = "m-" if self.in_matrix(requirement_id) else "req-"
        return prefix + quote(requirement_id, safe="/")


def _measured_text(result: RequirementResult) -> str:
    return _value_text(result.measured, result.worst_unit, "worst unit ")


def _value_text(measured: Measured | None, worst_unit: str | None, label: str) -> str:
    """'0.0021 ± 0.0001 deg/h (worst unit A)', or '-' without a value."""
    if measured is None:
        return "-"
    text = value_with_uncertainty(measured.text, measured.uncertainty_text)
    return f"{text} ({label}{worst_unit})" if worst_unit else text


def _limit_text(result: RequirementResult) -> str:
    if result.limit is None:
        return "-"
    sign = "≥" if result.bound == "lower" else "≤"
    return f"{sign} {result.limit}"


def _margin_text(result: RequirementResult) -> str:
    if result.margin is None:
        return "-"
    if result.margin_percent is None:
        return plain_number(result.margin.text)
    return f"{plain_number(result.margin.text)} ({margin_percent_text(result.margin_percent)})"


def _statistics_text(result: RequirementResult) -> str:
    performance = result.performance_type
    parts = [
        performance_label(performance, result.bound) if performance else None,
        result.statistical_interpretation,
    ]
    if result.confidence_level is not None:
        parts.append(f"{100 * result.confidence_level:g} % confidence")
    if result.measured is not None and result.life is not None:
        parts.append(f"{life_text(result)} value")
    if result.ensemble_units is not None:
        parts.append(f"{result.ensemble_units} unit{'' if result.ensemble_units == 1 else 's'}")
    if result.eol_allowance is not None:
        parts.append(f"EOL allowance {result.eol_allowance.text}")
    return ", ".join(part for part in parts if part)


def _evidence(result: RequirementResult) -> tuple[Evidence, ...]:
    records = [
        Evidence(
            kind="record",
            name=record.file,
            short_name=short_path(record.file),
            reference=short_sha(record.sha256),
            detail=f"{record.unit}, {record.role}: {record.kernel}",
        )
        for record in result.records
    ]
    return (*records, *_documents(result.documents))


def _documents(documents: list[DocumentEvidence]) -> tuple[Evidence, ...]:
    return tuple(
        Evidence(
            kind="document",
            name=document.document,
            short_name=document.document,
            reference=f"issue {document.issue}" + _acceptance(document),
            detail=f"{document.method} by {document.responsible}"
            + (f": {document.declared}" if document.declared else ""),
        )
        for document in documents
    )


def _acceptance(document: DocumentEvidence) -> str:
    """', accepted 2026-12-12' once the customer accepted it (who, in the justification)."""
    if document.accepted is not None:
        return f", accepted {document.accepted.date}"
    return ""


def requirement_row(result: RequirementResult, standard: Catalogue) -> RequirementRow:
    """The text of one requirement result."""
    clause = standard.get(result.clause)
    return RequirementRow(
        id=result.id,
        title=result.title,
        clause=result.clause,
        clause_title=clause.title if clause is not None else "not a clause of the standard",
        clause_known=clause is not None,
        metric=result.metric,
        methods=", ".join(result.methods) or "-",
        methods_short="/".join(METHOD_TEXT.get(m, m) for m in result.methods) or "-",
        verdict=result.verdict,
        abbreviation=verdict_abbreviation(result.verdict),
        css=verdict_css(result.verdict),
        measured=_measured_text(result),
        basis=value_basis(result),
        simulated=result.evidence_kind in ("simulated", "measured and simulated"),
        limit=_limit_text(result),
        margin=_margin_text(result),
        margin_percent=result.margin_percent,
        statistics=_statistics_text(result),
        justification=result.justification,
        evidence=_evidence(result),
        compliance=COMPLIANCE[result.verdict],
        close_out="closed" if result.verdict in CLOSED else "open",
        values=value_cells(result),
        declared=declared_cell(result.declared),
        waiver=result.waiver.id if result.waiver is not None else "",
        axes=_axis_rows(result),
    )


def _axis_rows(result: RequirementResult) -> tuple[AxisRow, ...]:
    """One row per axis, the deciding one marked."""
    rows = []
    for axis in result.per_axis:
        measured = _value_text(axis.measured, axis.worst_unit, "")
        rows.append(
            AxisRow(
                axis=axis.axis,
                verdict=axis.verdict,
                abbreviation=verdict_abbreviation(axis.verdict),
                css=verdict_css(axis.verdict),
                measured=measured,
                margin="-"
                if axis.margin_percent is None
                else margin_percent_text(axis.margin_percent),
                deciding=axis.axis == result.deciding_axis,
            )
        )
    return tuple(rows)


def _clause_row(
    status: ClauseStatus, rows: dict[str, RequirementRow], standard: Catalogue
) -> ClauseRow:
    clause = standard.get(status.id)
    customer = clause.customer_specifies if clause is not None else False
    section = clause.section if clause is not None else status.id
    tracing = tuple(rows[r] for r in status.requirements if r in rows)
    return ClauseRow(
        id=status.id,
        group=group_of(section),
        title=status.title,
        actor=status.actor,
        tailoring=TAILORING_TEXT[status.tailoring],
        note=status.note or "",
        status=status.status,
        abbreviation=verdict_abbreviation(status.status),
        css=verdict_css(status.status),
        customer_specifies=customer,
        uncovered=customer and not tracing and status.tailoring != "not-applicable",
        requirements=tracing,
        owner=status.owner or "",
        declared=declared_cell(status.declared),
        evidence=_documents(status.documents),
        waiver=status.waiver.id if status.waiver is not None else "",
    )


def _counts(verdicts: list[str], order: tuple[str, ...]) -> tuple[Count, ...]:
    counted = Counter(verdicts)
    return tuple(
        Count(
            verdict,
            verdict_words(verdict),
            verdict_abbreviation(verdict),
            verdict_css(verdict),
            counted[verdict],
        )
        for verdict in order
    )


def _groups(clauses: tuple[ClauseRow, ...], standard: Catalogue) -> tuple[Group, ...]:
    counted = Counter(row.group for row in clauses)
    groups = []
    for key in dict.fromkeys(row.group for row in clauses):
        try:
            heading = standard.heading(key)
        except KeyError:
            heading = key
        groups.append(Group(key, heading, counted[key]))
    return tuple(groups)


def _header(results: Results) -> Header:
    return Header(
        document_id=results.spec.id or results.spec.path,
        issue=results.spec.issue or "-",
        title=f"campaign {results.campaign.id or results.campaign.path}",
        customer="",
        date=results.spec.date or "",
        report_title="Compliance matrix",
        generator=f"ecssgyro {__version__}",
    )


def _sources(results: Results) -> tuple[Entry, ...]:
    spec, campaign = results.spec, results.campaign
    return (
        Entry("Standard", (results.standard,)),
        Entry(
            "Specification",
            (
                f"{spec.id or spec.path} issue {spec.issue or '-'}",
                f"{spec.path} [{short_sha(spec.sha256)}]",
            ),
        ),
        Entry(
            "Test campaign",
            (campaign.id or campaign.path, f"{campaign.path} [{short_sha(campaign.sha256)}]"),
        ),
        _ensemble_entry(results),
        Entry("Verified by", (results.tool,)),
    )


def _ensemble_entry(results: Results) -> Entry:
    """The agreed ensemble beside the campaign's units (5.1.2b), and what they are."""
    ensemble = results.ensemble
    if ensemble is None:
        return Entry("Ensemble", ("not recorded in these results",))
    if ensemble.agreed_sensors is not None:
        agreed = f"agreed: {ensemble.agreed_sensors} sensors"
    else:
        agreed = "agreed: no number of sensors in the spec"
    if ensemble.description:
        agreed += f" ({ensemble.description})"
    units = ", ".join(ensemble.units) or "none"
    tested = f"in the campaign: {len(ensemble.units)} units ({units}), {ensemble.evidence_kind}"
    return Entry("Ensemble", (agreed, tested))


LEGEND: tuple[Entry, ...] = (
    Entry(
        "Verdicts",
        (
            "C compliant, PC partially compliant, NC non-compliant, NA not applicable "
            "(tailored out), NV not verified (no evidence yet), TBS to be specified "
            "(a customer value left open), - no requirement traces to the clause",
        ),
    ),
    Entry("Methods", ("T test, A analysis, R review of design, I inspection (ECSS-E-ST-10-02)",)),
    Entry(
        "Evidence",
        ("record files with the first 12 hex digits of their SHA-256; documents with issue",),
    ),
    Entry(
        "Values",
        (
            "each test value says what it is: measured (hardware) or simulated (FMM units), "
            "and BOL, EOL (units at EOL) or EOL = BOL + declared allowances (5.1.2c)",
        ),
    ),
)


#: The legend of the procurement columns, for results that read a statement of compliance.
PROCUREMENT_LEGEND = Entry(
    "Declared",
    (
        "the supplier's answer in the statement of compliance beside the verified verdict: "
        "DISAGREES where they contradict (declared C, verified NC), differs where they are "
        "one step apart (C against PC), no evidence yet where nothing verified it; CW "
        "compliant with waiver: a non-compliance closed by an accepted request for waiver, "
        "the verdict without it kept beside it",
    ),
)


def matrix_view(results: Results, standard: Catalogue | None = None) -> MatrixView:
    """The compliance matrix of a verification."""
    standard = standard or catalogue()
    with_statement = results.statement is not None
    order = VERDICT_ORDER if with_statement else VERIFICATION_VERDICTS
    rows = {r.id: requirement_row(r, standard) for r in results.requirements}
    requirements = tuple(rows.values())
    clauses = tuple(_clause_row(status, rows, standard) for status in results.clauses)
    known = {row.id for row in clauses}
    orphans = tuple(r for r in requirements if r.clause not in known or not r.clause_known)
    return MatrixView(
        header=_header(results),
        sources=_sources(results),
        banners=banners(results),
        value_heading=value_heading([r.simulated for r in requirements if r.basis]),
        counts=_counts([r.verdict for r in results.requirements], order),
        clause_counts=_counts([c.status for c in results.clauses], (*order, NO_REQUIREMENT)),
        open_items=tuple(
            sorted(
                (r for r in requirements if r.verdict in OPEN_VERDICTS),
                key=lambda r: OPEN_VERDICTS.index(r.verdict),
            )
        ),
        clauses=clauses,
        groups=_groups(clauses, standard),
        requirements=requirements,
        orphans=orphans,
        uncovered=tuple(c for c in clauses if c.uncovered),
        figures=figures_of(results),
        legend=(*LEGEND, PROCUREMENT_LEGEND) if with_statement else LEGEND,
        procurement=procurement_view(results),
        signoff=signoff_entries(results) if results.signoff or with_statement else (),
    )
