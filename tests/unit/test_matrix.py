"""The compliance matrix: complete (a row per clause, every requirement), traceable both ways,
and hostile text from a spec or a campaign printed as text in every format."""

from __future__ import annotations

import csv
import io
import re
import shutil
import subprocess
from pathlib import Path

import openpyxl
import pytest

from ecssgyro.io.formats import COMPLIANCE
from ecssgyro.io.markdown import markdown_text
from ecssgyro.io.xlsx import csv_cell, is_formula_like
from ecssgyro.report.matrix import MatrixView, group_of, matrix_view
from ecssgyro.report.tables import FLAG_ORPHAN, FLAG_UNCOVERED, matrix_table
from ecssgyro.standard import catalogue
from tests.unit.matrix_helpers import (
    DOC_ID,
    FORMULA,
    FORMULAS,
    ORPHAN_CLAUSE,
    SCRIPT,
    TAILORED_OUT,
    TYPST_READ,
    make_results,
)
from tests.unit.report_helpers import pdf_text


@pytest.fixture(scope="module")
def view() -> MatrixView:
    return matrix_view(make_results())


@pytest.fixture(scope="module")
def hostile() -> MatrixView:
    return matrix_view(make_results(hostile=True))


# --- the view ------------------------------------------------------------------------------------


def test_one_row_per_clause_of_the_standard(view: MatrixView) -> None:
    assert [row.id for row in view.clauses] == list(catalogue().ids)


def test_every_requirement_is_in_the_vcd_and_under_its_clause(view: MatrixView) -> None:
    results = make_results()
    assert [r.id for r in view.requirements] == [r.id for r in results.requirements]
    under_clauses = {r.id for clause in view.clauses for r in clause.requirements}
    orphans = {r.id for r in view.orphans}
    assert under_clauses | orphans == {r.id for r in results.requirements}
    assert orphans == {"R-ORPHAN"}


def test_counts_and_open_items(view: MatrixView) -> None:
    counts = {count.abbreviation: count.count for count in view.counts}
    assert counts == {"C": 4, "PC": 1, "NC": 1, "NA": 1, "NV": 2, "TBS": 1}
    assert sum(counts.values()) == view.total
    assert [r.id for r in view.open_items] == ["R-NL", "R-PC", "R-NV", "R-ORPHAN", "R-TBS"]
    clause_counts = {count.verdict: count.count for count in view.clause_counts}
    assert sum(clause_counts.values()) == len(catalogue())


def test_vcd_words(view: MatrixView) -> None:
    rows = {r.id: r for r in view.requirements}
    assert (rows["R-ARW"].compliance, rows["R-ARW"].close_out) == ("yes", "closed")
    assert (rows["R-PC"].compliance, rows["R-PC"].close_out) == ("partial", "open")
    assert (rows["R-NL"].compliance, rows["R-NL"].close_out) == ("no", "open")
    assert (rows["R-NA"].compliance, rows["R-NA"].close_out) == ("n/a", "closed")
    assert rows["R-NV"].close_out == "open"
    assert rows["R-DOC"].methods_short == "A"


def test_uncovered_customer_clauses_are_those_of_the_catalogue(view: MatrixView) -> None:
    traced = {r.clause for r in make_results().requirements}
    expected = [
        c.id
        for c in catalogue()
        if c.customer_specifies and c.id not in traced and c.id != TAILORED_OUT
    ]
    assert [c.id for c in view.uncovered] == expected
    assert expected, "the example should have customer clauses left open"


def test_orphan_traces_to_no_clause(view: MatrixView) -> None:
    (orphan,) = view.orphans
    assert orphan.clause == ORPHAN_CLAUSE and not orphan.clause_known


def test_evidence_carries_short_hashes(view: MatrixView) -> None:
    arw = next(r for r in view.requirements if r.id == "R-ARW")
    assert [e.reference for e in arw.evidence] == ["a" * 12, "b" * 12]
    doc = next(r for r in view.requirements if r.id == "R-DOC")
    assert doc.evidence[0].name == "FMECA-001" and doc.evidence[0].reference == "issue 2"


def test_clause_groups() -> None:
    assert group_of("5.4.2.2.2") == "5.4.2"
    assert group_of("4.2.1") == "4.2"
    assert group_of("5.3") == "5.3"
    assert group_of("A.2.1<4>") == "A"


def test_figures_only_for_known_and_sound_plot_data(view: MatrixView) -> None:
    assert [f.requirement_id for f in view.figures] == ["R-ARW", "R-NL"]


# --- HTML ----------------------------------------------------------------------------------------


def test_html_has_a_body_per_clause_and_every_requirement(view: MatrixView) -> None:
    html = COMPLIANCE.by_name["html"].render(view).decode("utf-8")
    assert html.count('<tbody class="clause') == len(catalogue())
    for row in view.requirements:
        assert f'id="req-{row.id}"' in html
    assert html.count("<svg") == len(view.figures)
    assert "no requirement traces to this clause" in html
    assert 'id="filters" hidden' in html, "the filter form shows only with JavaScript"


def test_html_prints_hostile_text_as_text(hostile: MatrixView) -> None:
    html = COMPLIANCE.by_name["html"].render(hostile).decode("utf-8")
    assert SCRIPT not in html
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in html
    assert html.count("<script") == 1, "only the report's own filter script"
    assert TYPST_READ.replace('"', "&#34;") in html


def test_html_is_self_contained(view: MatrixView) -> None:
    html = COMPLIANCE.by_name["html"].render(view).decode("utf-8")
    assert not re.search(r"""(src|href)=["']?(https?:)?//""", html)
    assert "<link" not in html


# --- PDF -----------------------------------------------------------------------------------------


def test_pdf_carries_the_document_id_and_hostile_text(hostile: MatrixView, tmp_path: Path) -> None:
    pdf = tmp_path / "matrix.pdf"
    pdf.write_bytes(COMPLIANCE.by_name["pdf"].render(hostile))
    text = pdf_text(pdf)
    if text is None:
        pytest.skip("pdftotext missing: apt-get install poppler-utils")
    flat = " ".join(text.split())
    assert DOC_ID in flat
    assert SCRIPT in flat and TYPST_READ in flat
    assert "root:" not in text
    pages = re.findall(r"Page (\d+) of (\d+)", flat)
    assert pages and pages[0] == ("1", pages[0][1]) and int(pages[0][1]) >= 3
    if shutil.which("pdfinfo"):
        info = subprocess.run(["pdfinfo", str(pdf)], capture_output=True, text=True, check=True)
        counted = re.search(r"^Pages:\s+(\d+)$", info.stdout, re.MULTILINE)
        assert counted is not None and counted.group(1) == pages[0][1]


# --- XLSX ----------------------------------------------------------------------------------------


def _workbook(view: MatrixView, tmp_path: Path) -> openpyxl.Workbook:
    path = tmp_path / "matrix.xlsx"
    path.write_bytes(COMPLIANCE.by_name["xlsx"].render(view))
    return openpyxl.load_workbook(path)


def test_xlsx_sheets_read_back(view: MatrixView, tmp_path: Path) -> None:
    book = _workbook(view, tmp_path)
    assert book.sheetnames[:3] == ["Matrix", "VCD", "Traceability"]
    matrix = book["Matrix"]
    expected_rows = sum(max(1, len(c.requirements)) for c in view.clauses) + len(view.orphans)
    assert matrix.max_row == expected_rows + 1
    assert matrix.freeze_panes == "A2"
    assert matrix.auto_filter.ref == f"A1:R{expected_rows + 1}"
    assert [cell.value for cell in matrix[1]][:5] == [
        "Clause",
        "Clause title",
        "Tailoring",
        "Clause status",
        "Requirement",
    ]
    clauses = {row[0].value for row in matrix.iter_rows(min_row=2)}
    assert set(catalogue().ids) <= clauses
    vcd = book["VCD"]
    assert vcd.max_row == view.total + 1
    assert {row[0].value for row in vcd.iter_rows(min_row=2)} == {r.id for r in view.requirements}
    trace = book["Traceability"]
    flags = [row[-1].value for row in trace.iter_rows(min_row=2)]
    assert flags.count(FLAG_ORPHAN) == 1
    assert flags.count(FLAG_UNCOVERED) == len(view.uncovered)


def test_xlsx_never_holds_a_formula(hostile: MatrixView, tmp_path: Path) -> None:
    book = _workbook(hostile, tmp_path)
    texts = []
    for sheet in book.worksheets:
        for row in sheet.iter_rows():
            for cell in row:
                assert cell.data_type != "f", (sheet.title, cell.coordinate, cell.value)
                if isinstance(cell.value, str):
                    texts.append(cell.value)
    for formula in FORMULAS:
        assert any(formula in text for text in texts), formula
    assert FORMULA in texts, "formula-like text keeps its characters in XLSX"


# --- CSV -----------------------------------------------------------------------------------------


def test_csv_one_row_per_requirement_with_header(view: MatrixView) -> None:
    text = COMPLIANCE.by_name["csv"].render(view).decode("utf-8")
    rows = list(csv.reader(io.StringIO(text)))
    assert rows[0][:3] == ["Requirement", "Title", "Clause"]
    assert [row[0] for row in rows[1:]] == [r.id for r in view.requirements]
    assert all(len(row) == len(rows[0]) for row in rows)


def test_csv_cells_never_start_a_formula(hostile: MatrixView) -> None:
    text = COMPLIANCE.by_name["csv"].render(hostile).decode("utf-8")
    rows = list(csv.reader(io.StringIO(text)))
    cells = [cell for row in rows for cell in row]
    assert not [cell for cell in cells if is_formula_like(cell) and not _is_number(cell)]
    for formula in FORMULAS:
        assert f"'{formula}" in cells or any(f"'{formula}" in c for c in cells), formula
    assert any(SCRIPT in cell for cell in cells), "CSV is plain text: the script stays as written"


def _is_number(text: str) -> bool:
    """A plain number such as -33.3 (the margin in percent) is a value, not a formula."""
    try:
        float(text)
    except ValueError:
        return False
    return True


@pytest.mark.parametrize("start", ["=", "+", "-", "@", "\t", "\r"])
def test_csv_cell_defuses_each_formula_start(start: str) -> None:
    assert csv_cell(f"{start}1+1") == f"'{start}1+1"
    assert csv_cell(f"a{start}1") == f"a{start}1"


# --- Markdown ------------------------------------------------------------------------------------


def test_markdown_has_every_requirement_and_clause(view: MatrixView) -> None:
    text = COMPLIANCE.by_name["md"].render(view).decode("utf-8")
    for row in view.requirements:
        assert f"| {row.id} |" in text
    table = matrix_table(view)
    lines = [line for line in text.splitlines() if line.startswith("| ")]
    assert len(lines) >= len(table.rows)


def test_markdown_escapes_html_and_table_syntax(hostile: MatrixView) -> None:
    text = COMPLIANCE.by_name["md"].render(hostile).decode("utf-8")
    assert "<script" not in text and "&lt;script&gt;" in text
    header = next(line for line in text.splitlines() if line.startswith("| Requirement | Title"))
    columns = header.count(" | ") + 1
    row = next(line for line in text.splitlines() if line.startswith("| R-ARW | "))
    assert len(re.findall(r"(?<!\\)\|", row)) == columns + 1, "a | in the text must not split cells"
    assert "[link](javascript" not in text


def test_markdown_text_round_trip_of_plain_words() -> None:
    assert markdown_text("0.002 deg/sqrt(h)") == "0.002 deg/sqrt(h)"
    assert markdown_text("a\nb") == "a b"
    assert markdown_text("x|y") == "x\\|y"


def test_same_results_give_the_same_html_and_pdf(view: MatrixView) -> None:
    again = matrix_view(make_results())
    assert COMPLIANCE.by_name["html"].render(view) == COMPLIANCE.by_name["html"].render(again)
    assert COMPLIANCE.by_name["pdf"].render(view) == COMPLIANCE.by_name["pdf"].render(again)
