"""The view of candidates compared against a spec, and its tables for the workbook.

Built from a `spec.compare.Comparison`: per requirement the limit as the spec writes it, and per
candidate the outcome, the figure as the sheet writes it, the margin in the limit's unit and in
percent, and why a figure does not answer (unknown). The workbook keeps the figure and the
margins as numbers in the limit's unit, so a spreadsheet can sort and compute on them.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from ecssgyro.report.tables import Cell, Column, Table
from ecssgyro.report.texts import margin_percent_text, specified_text
from ecssgyro.report.views import Entry, Header
from ecssgyro.spec.compare import OUTCOMES, Answer, Candidate, Comparison, Row

REPORT_TITLE = "Candidates compared"

#: How each outcome reads, and its badge class (report.css verdict colours).
OUTCOME_WORDS = {
    "meets": ("meets", "verdict verdict-C"),
    "fails": ("fails", "verdict verdict-NC"),
    "unknown": ("unknown", "verdict verdict-NV"),
    "not-applicable": ("NA", "verdict verdict-NA"),
}

#: The comparison's rules, printed with every report of it.
RULES = (
    "A figure answers a requirement when it is of the same metric, of the performance type "
    "the requirement asks (after the spec's defaults), at the life of its condition set (EOL "
    "at no shorter a life than the spec's EOL), at every condition the requirement states, "
    "and at no other confidence level than the requirement's.",
    "It is then compared with the limit in SI: an upper bound (≤) is met by a figure at or "
    "below it, a lower bound (≥) by one at or above it. The margin is limit minus figure for "
    "an upper bound, figure minus limit for a lower one, in the limit's unit and in percent "
    "of the limit.",
    "Anything else is unknown, with the reason: no figure, a figure quoted otherwise, a "
    "template or a statement that no single figure answers. Nothing is assumed.",
)


@dataclass(frozen=True)
class CandidateColumn:
    name: str
    supplier: str
    file: str
    source: str
    life: str
    counts: tuple[tuple[str, str, int], ...]
    """(words, badge class, count) per outcome."""


@dataclass(frozen=True)
class AnswerCell:
    outcome: str
    words: str
    css: str
    figure: str
    margin: str
    reason: str
    source: str
    value: float | None
    margin_value: float | None
    margin_percent: float | None


@dataclass(frozen=True)
class ComparisonRow:
    id: str
    title: str
    clause: str
    limit: str
    unit: str
    answers: tuple[AnswerCell, ...]


@dataclass(frozen=True)
class ComparisonView:
    header: Header
    spec: Entry
    candidates: tuple[CandidateColumn, ...]
    rows: tuple[ComparisonRow, ...]
    rules: tuple[str, ...]


def _figure_text(answer: Answer, life: str | None) -> str:
    figure = answer.figure
    if figure is None:
        return ""
    quoted = [q for q in (figure.performance_type, figure.life or life) if q]
    return f"{figure.value.text} ({', '.join(quoted)})" if quoted else figure.value.text


def _cell(answer: Answer, row: Row, life: str | None) -> AnswerCell:
    words, css = OUTCOME_WORDS[answer.outcome]
    margin = ""
    if answer.margin is not None:
        unit = f" {row.unit}" if row.unit else ""
        margin = f"{answer.margin:+.4g}{unit} ({margin_percent_text(answer.margin_percent)})"
    return AnswerCell(
        outcome=answer.outcome,
        words=words,
        css=css,
        figure=_figure_text(answer, life),
        margin=margin,
        reason=answer.reason,
        source=answer.figure.source if answer.figure is not None else "",
        value=answer.value,
        margin_value=answer.margin,
        margin_percent=answer.margin_percent,
    )


def _life(candidate: Candidate) -> str:
    block = candidate.sheet.performances
    parts = [p for p in (block.life, block.lifetime and str(block.lifetime)) if p]
    text = ", ".join(str(p) for p in parts) or "life not stated"
    return f"{text}: {block.description}" if block.description else text


def _column(comparison: Comparison, index: int) -> CandidateColumn:
    candidate = comparison.candidates[index]
    counts = comparison.counts(index)
    return CandidateColumn(
        name=candidate.name,
        supplier=candidate.sheet.product.supplier or "",
        file=str(candidate.path),
        source=candidate.sheet.source,
        life=_life(candidate),
        counts=tuple((OUTCOME_WORDS[o][0], OUTCOME_WORDS[o][1], counts[o]) for o in OUTCOMES),
    )


def comparison_view(comparison: Comparison) -> ComparisonView:
    spec = comparison.spec
    document = spec.document
    rows = []
    for row in comparison.rows:
        requirement = row.requirement
        rows.append(
            ComparisonRow(
                id=requirement.id,
                title=requirement.title or requirement.metric_info.title,
                clause=requirement.traced_clause,
                limit=specified_text(spec, requirement),
                unit=row.unit,
                answers=tuple(
                    _cell(answer, row, c.sheet.performances.life)
                    for answer, c in zip(row.answers, comparison.candidates, strict=True)
                ),
            )
        )
    return ComparisonView(
        header=Header.of(document, REPORT_TITLE),
        spec=Entry("Spec", (f"{document.id} issue {document.issue}", document.title or "")),
        candidates=tuple(_column(comparison, i) for i in range(len(comparison.candidates))),
        rows=tuple(rows),
        rules=RULES,
    )


# --- the workbook ---------------------------------------------------------------------------------


def comparison_table(view: ComparisonView) -> Table:
    """A row per requirement; per candidate its outcome, figure and margins (numbers in the
    limit's unit, the margin also in percent) and why."""
    columns = [
        Column("Requirement", 15),
        Column("Title", 30, wrap=True),
        Column("Clause", 11),
        Column("Limit", 22, wrap=True),
        Column("Unit", 12),
    ]
    for candidate in view.candidates:
        name = candidate.name
        columns += [
            Column(f"{name}: outcome", 10),
            Column(f"{name}: figure", 12),
            Column(f"{name}: margin", 12),
            Column(f"{name}: margin [%]", 10, number_format="+0.0;-0.0;0.0"),
            Column(f"{name}: why", 40, wrap=True),
        ]
    rows: list[tuple[Cell, ...]] = []
    for row in view.rows:
        cells: list[Cell] = [row.id, row.title, row.clause, row.limit, row.unit]
        for answer in row.answers:
            percent = answer.margin_percent
            cells += [
                answer.words,
                answer.value,
                answer.margin_value,
                None if percent is None else round(percent, 1),
                answer.reason,
            ]
        rows.append(tuple(cells))
    return Table("Comparison", REPORT_TITLE, tuple(columns), tuple(rows))


def counts_table(view: ComparisonView) -> Table:
    outcomes = tuple(Column(words, 10) for words, _, _ in view.candidates[0].counts)
    columns = (Column("Candidate", 40, wrap=True), *outcomes)
    rows: tuple[tuple[Cell, ...], ...] = tuple(
        (c.name, *(count for _, _, count in c.counts)) for c in view.candidates
    )
    return Table("Counts", "Requirements per outcome", columns, rows)


def candidates_table(view: ComparisonView) -> Table:
    columns = (
        Column("Candidate", 36, wrap=True),
        Column("Supplier", 24, wrap=True),
        Column("File", 36, wrap=True),
        Column("Figures quoted at", 30, wrap=True),
        Column("Source", 60, wrap=True),
    )
    rows = tuple((c.name, c.supplier, c.file, c.life, c.source) for c in view.candidates)
    rows += tuple(("Rule", "", "", "", rule) for rule in view.rules)
    return Table("Candidates", "Candidates and rules", columns, rows)


def workbook_tables(view: ComparisonView) -> tuple[Table, ...]:
    text = f"{view.header.document_id} issue {view.header.issue}: {REPORT_TITLE}"
    return tuple(
        dataclasses.replace(t, identification=text)
        for t in (comparison_table(view), counts_table(view), candidates_table(view))
    )
