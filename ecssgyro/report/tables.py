"""The compliance matrix as plain tables (columns and rows of text) for CSV, XLSX and Markdown.

Three tables: the matrix (clause, tailoring, requirement, method, the value, its uncertainty,
the limit and the margin as numbers beside their unit, the limit as specified, verdict,
justification, evidence), the VCD of ECSS-E-ST-10-02 (per requirement: methods,
compliance, close-out) and the traceability (clause -> requirement -> method -> evidence ->
verdict, with the requirements that trace to no clause and the customer-specified clauses
that no requirement covers flagged).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from ecssgyro.report.matrix import ClauseRow, MatrixView, RequirementRow
from ecssgyro.report.views import Header
from ecssgyro.verify.results import VERDICT_ABBREVIATIONS

#: A cell: text, a number (a count, a value in the row's unit, the margin in percent) or empty.
Cell = str | int | float | None

FLAG_ORPHAN = "requirement traces to no clause of the standard"
FLAG_UNCOVERED = "customer-specified clause with no requirement"


@dataclass(frozen=True)
class Column:
    """A column: its heading and a width in characters (a hint for XLSX); `choices` are the
    values a spreadsheet offers and accepts in it (the verdicts), empty for any value."""

    name: str
    width: int = 14
    wrap: bool = False
    number_format: str | None = None
    choices: tuple[str, ...] = ()


@dataclass(frozen=True)
class Table:
    """A named table: the sheet of an XLSX workbook, a CSV file or a Markdown section."""

    name: str
    title: str
    columns: tuple[Column, ...]
    rows: tuple[tuple[Cell, ...], ...]
    #: What printed pages of the sheet carry in their header: the document and the report.
    identification: str = ""

    @property
    def header(self) -> tuple[str, ...]:
        return tuple(column.name for column in self.columns)

    def column_index(self, name: str) -> int:
        return self.header.index(name)


#: The verdicts a verdict cell may hold (the list a spreadsheet offers), compliant first.
VERDICTS = tuple(VERDICT_ABBREVIATIONS.values())
#: A clause's status: a verdict, or "-" when no requirement traces to the clause.
CLAUSE_STATUSES = (*VERDICTS, "-")
#: The heading part that says a number is in the row's unit (the "Unit" column).
IN_UNIT = "[Unit]"


def _value_columns(heading: str) -> tuple[Column, ...]:
    """The values of a requirement, shared by the matrix and the requirement list: the
    limit as the spec wrote it (with its bound), numbers in the row's unit (rows differ in
    unit, so the headings point at the Unit column), the margin in percent, and what the
    value is. The value column is headed as the view says (Measured, Simulated (FMM), ...)."""
    return (
        Column("Method", 16),
        Column("Limit as specified", 18, wrap=True),
        Column(f"{heading} {IN_UNIT}", 12),
        Column(f"Uncertainty {IN_UNIT}", 12),
        Column(f"Limit {IN_UNIT}", 10),
        Column(f"Margin {IN_UNIT}", 11),
        Column("Unit", 14, wrap=True),
        Column("Margin [%]", 10, number_format="+0.0;-0.0;0.0"),
        Column(f"{heading}: what it is", 24, wrap=True),
    )


_VERDICT_COLUMNS = (
    Column("Verdict", 8, choices=VERDICTS),
    Column("Justification", 60, wrap=True),
    Column("Evidence", 72, wrap=True),  # a record path and its hash on one line
)


def matrix_columns(heading: str) -> tuple[Column, ...]:
    """The columns of the matrix by clause."""
    return (
        Column("Clause", 11),
        Column("Clause title", 34, wrap=True),
        Column("Tailoring", 14, wrap=True),
        Column("Clause status", 9, choices=CLAUSE_STATUSES),
        Column("Requirement", 15),
        Column("Requirement title", 34, wrap=True),
        *_value_columns(heading),
        *_VERDICT_COLUMNS,
    )


def requirement_columns(heading: str) -> tuple[Column, ...]:
    """The columns of the requirement list (the CSV export)."""
    return (
        Column("Requirement", 15),
        Column("Title", 34, wrap=True),
        Column("Clause", 11),
        *_value_columns(heading),
        Column("Statistics", 28, wrap=True),
        *_VERDICT_COLUMNS,
    )


VCD_COLUMNS = (
    Column("Requirement", 15),
    Column("Title", 34, wrap=True),
    Column("Clause", 11),
    Column("Test", 6),
    Column("Analysis", 8),
    Column("Review of design", 8),
    Column("Inspection", 8),
    Column("Compliance", 11),
    Column("Close-out", 10),
    Column("Verdict", 8, choices=VERDICTS),
    Column("Evidence", 50, wrap=True),
    Column("Remark", 60, wrap=True),
)

TRACE_COLUMNS = (
    Column("Clause", 11),
    Column("Clause title", 34, wrap=True),
    Column("Customer specifies", 10),
    Column("Requirement", 15),
    Column("Method", 16),
    Column("Evidence", 44, wrap=True),
    Column("Reference", 14),
    Column("Verdict", 8, choices=VERDICTS),
    Column("Flag", 36, wrap=True),
)


def _blank(text: str) -> str:
    """A missing value ("-" in the HTML and PDF) is an empty cell in a spreadsheet."""
    return "" if text == "-" else text


def _value_cells(row: RequirementRow) -> tuple[Cell, ...]:
    """The cells under `_value_columns`, in their order."""
    values = row.values
    return (
        _blank(row.methods),
        _blank(row.limit),
        values.value,
        values.uncertainty,
        values.limit,
        values.margin,
        values.unit,
        None if row.margin_percent is None else round(row.margin_percent, 1),
        values.basis,
    )


def _verdict_cells(row: RequirementRow) -> tuple[Cell, ...]:
    return (row.abbreviation, row.justification, row.evidence_text)


def _requirement_cells(row: RequirementRow) -> tuple[Cell, ...]:
    return (row.id, row.title, *_value_cells(row), *_verdict_cells(row))


def _clause_cells(clause: ClauseRow) -> tuple[Cell, ...]:
    tailoring = clause.tailoring + (f": {clause.note}" if clause.note else "")
    return (clause.id, clause.title, tailoring, clause.abbreviation)


def matrix_table(view: MatrixView) -> Table:
    """One row per clause, repeated for each requirement tracing to it."""
    rows: list[tuple[Cell, ...]] = []
    columns = matrix_columns(view.value_heading)
    empty: tuple[Cell, ...] = (None,) * (len(columns) - 4)
    for clause in view.clauses:
        if not clause.requirements:
            rows.append((*_clause_cells(clause), *empty))
        for requirement in clause.requirements:
            rows.append((*_clause_cells(clause), *_requirement_cells(requirement)))
    for orphan in view.orphans:
        rows.append((orphan.clause, FLAG_ORPHAN, "", "", *_requirement_cells(orphan)))
    return Table("Matrix", "Compliance matrix", columns, tuple(rows))


def requirements_table(view: MatrixView) -> Table:
    """One row per requirement (the CSV export): its clause, values, verdict and evidence."""
    rows = tuple(
        (
            row.id,
            row.title,
            row.clause,
            *_value_cells(row),
            row.statistics,
            *_verdict_cells(row),
        )
        for row in view.requirements
    )
    columns = requirement_columns(view.value_heading)
    return Table("Requirements", "Requirements", columns, rows)


def _mark(row: RequirementRow, method: str) -> str:
    return "x" if method in row.methods.split(", ") else ""


def vcd_table(view: MatrixView) -> Table:
    """The verification control document: methods, compliance and close-out per requirement."""
    rows = tuple(
        (
            row.id,
            row.title,
            row.clause,
            _mark(row, "test"),
            _mark(row, "analysis"),
            _mark(row, "review-of-design"),
            _mark(row, "inspection"),
            row.compliance,
            row.close_out,
            row.abbreviation,
            row.evidence_text,
            row.justification,
        )
        for row in view.requirements
    )
    return Table("VCD", "Verification control document", VCD_COLUMNS, rows)


def traceability_table(view: MatrixView) -> Table:
    """Clause -> requirement -> method -> evidence -> verdict, one row per piece of evidence."""
    rows: list[tuple[Cell, ...]] = []
    for clause in view.clauses:
        customer = "yes" if clause.customer_specifies else ""
        if clause.uncovered:
            rows.append((clause.id, clause.title, customer, "", "", "", "", "", FLAG_UNCOVERED))
        for requirement in clause.requirements:
            rows.extend(_trace_rows(clause.id, clause.title, customer, requirement, ""))
    for orphan in view.orphans:
        rows.extend(_trace_rows(orphan.clause, "", "", orphan, FLAG_ORPHAN))
    return Table("Traceability", "Traceability", TRACE_COLUMNS, tuple(rows))


def _trace_rows(
    clause: str, title: str, customer: str, requirement: RequirementRow, flag: str
) -> list[tuple[Cell, ...]]:
    head = (clause, title, customer, requirement.id, requirement.methods)
    if not requirement.evidence:
        return [(*head, "no evidence", "", requirement.abbreviation, flag)]
    return [
        (*head, item.name, item.reference, requirement.abbreviation, flag)
        for item in requirement.evidence
    ]


def per_axis_table(view: MatrixView) -> Table:
    """One row per axis of each requirement judged axis by axis (5.4.1): the axis' verdict
    and value, and which axis decided."""
    rows = tuple(
        (
            row.id,
            row.title,
            axis.axis,
            axis.abbreviation,
            _blank(axis.measured),
            _blank(axis.margin),
            "yes" if axis.deciding else "",
        )
        for row in view.requirements
        for axis in row.axes
    )
    columns = (
        Column("Requirement", 15),
        Column("Title", 34, wrap=True),
        Column("Axis", 6),
        Column("Verdict", 8, choices=VERDICTS),
        Column("Value (worst unit)", 36, wrap=True),
        Column("Margin", 12),
        Column("Decides", 8),
    )
    return Table("Per axis", "Verdicts per axis", columns, rows)


def summary_table(view: MatrixView) -> Table:
    """Number of requirements and of clauses per verdict."""
    by_clause = {count.verdict: count.count for count in view.clause_counts}
    rows = tuple(
        (count.abbreviation, count.words, count.count, by_clause[count.verdict])
        for count in view.counts
    )
    no_requirement = next(c for c in view.clause_counts if c.verdict == "no-requirement")
    rows += (("-", "no requirement", 0, no_requirement.count),)
    columns = (
        Column("Verdict", 8),
        Column("Meaning", 22),
        Column("Requirements", 13),
        Column("Clauses", 10),
    )
    return Table("Summary", "Summary", columns, rows)


def open_items_table(view: MatrixView) -> Table:
    """The requirements still open (NC, PC, NV, TBS) and why."""
    rows = tuple(
        (row.abbreviation, row.id, row.title, row.clause, row.justification)
        for row in view.open_items
    )
    columns = (
        Column("Verdict", 8, choices=VERDICTS),
        Column("Requirement", 15),
        Column("Title", 34, wrap=True),
        Column("Clause", 11),
        Column("Why", 80, wrap=True),
    )
    return Table("Open items", "Open items", columns, rows)


def sources_table(view: MatrixView) -> Table:
    """What the workbook was made from: the standard, the spec, the campaign and the tools."""
    rows: tuple[tuple[Cell, ...], ...] = tuple(
        (entry.label, "\n".join(entry.lines)) for entry in view.sources
    )
    rows += tuple(("Warning", banner) for banner in view.banners)
    procurement = (*view.procurement.sources, *view.procurement.tallies) if view.procurement else ()
    rows += tuple((entry.label, "\n".join(entry.lines)) for entry in (*procurement, *view.signoff))
    rows += (("Report written by", view.header.generator),)
    columns = (Column("Source", 18), Column("Identification", 80, wrap=True))
    return Table("Sources", "Sources", columns, rows)


def identification(header: Header) -> str:
    """The document and the report, as printed pages and a workbook's title name them."""
    return f"{header.document_id} issue {header.issue}: {header.report_title}"


def identified(view: MatrixView, tables: tuple[Table, ...]) -> tuple[Table, ...]:
    """The tables with the document identification their printed pages carry."""
    text = identification(view.header)
    return tuple(dataclasses.replace(table, identification=text) for table in tables)
