"""The compliance workbook as a spreadsheet reads it (openpyxl): values, limits and margins as
numeric cells with their unit beside them, a verdict list on every verdict column, row heights
that hold the wrapped text, the document's title and date, the same bytes for the same input;
and the CSV with the same columns and numbers that read back as the same floats."""

from __future__ import annotations

import csv
import datetime as dt
import io
import re
from pathlib import Path
from typing import Any

import openpyxl
import pytest

from ecssgyro.io.formats import COMPLIANCE
from ecssgyro.io.xlsx import text_lines
from ecssgyro.report.matrix import MatrixView, matrix_view
from ecssgyro.verify.results import Measured, RequirementResult, Results, Source
from tests.unit.matrix_helpers import clause_statuses, make_results

LONG = "the bias stays within the limit after the first window, " * 6
VERDICT_LIST = '"C,PC,NC,NA,NV,TBS,CW"'


def _result(identifier: str, clause: str, verdict: str, **fields: Any) -> RequirementResult:
    base: dict[str, Any] = {
        "id": identifier,
        "clause": clause,
        "metric": "noise.arw",
        "title": identifier,
        "methods": ["test"],
        "verdict": verdict,
        "justification": f"{identifier}: {verdict}",
    }
    return RequirementResult(**(base | fields))


def _results(date: str | None) -> Results:
    requirements = [
        _result(
            "R-ARW",
            "5.4.3.2b.3",
            "compliant",
            limit="0.003 deg/sqrt(h)",
            measured=Measured(
                si=5.88e-7,
                text="0.002022 deg/sqrt(h)",
                uncertainty_si=4.4e-9,
                uncertainty_text="1.521e-05 deg/sqrt(h)",
            ),
            margin=Measured(si=2.8e-7, text="0.000978 deg/sqrt(h)"),
            margin_percent=32.6,
            worst_unit="SN-2",
            justification=LONG,
        ),
        _result(
            "R-TPL",
            "5.4.3.2a.2",
            "partially-compliant",
            metric="noise.adev-template",
            limit="template of 5 points",
            measured=Measured(
                si=0.417,
                text="0.417 x template",
                uncertainty_si=0.053,
                uncertainty_text="0.053 x template",
            ),
            margin=Measured(si=0.583, text="0.583 x template"),
            margin_percent=58.3,
        ),
        _result(
            "R-BW",
            "5.4.9.1a",
            "non-compliant",
            metric="output.bandwidth",
            limit="10 Hz",
            bound="lower",
            measured=Measured(si=9.5, text="9.5 Hz"),
            margin=Measured(si=-0.5, text="-0.5 Hz"),
            margin_percent=-5.0,
        ),
        _result("R-NV", "5.4.2.2.2a", "not-verified", limit="1 deg/h"),
        _result("R-TBS", "5.4.3.2b.5", "to-be-specified"),
    ]
    summary = {verdict: 0 for verdict in ("compliant",)}
    return Results(
        tool="ecssgyro 0.1.0",
        spec=Source(path="spec.yaml", sha256="d" * 64, id="DOC-1", issue="2", date=date),
        campaign=Source(path="campaign.yaml", sha256="e" * 64, id="c"),
        summary=summary,
        requirements=requirements,
        clauses=clause_statuses(requirements),
    )


@pytest.fixture(scope="module")
def view() -> MatrixView:
    return matrix_view(_results("2026-12-01"))


@pytest.fixture(scope="module")
def book(view: MatrixView, tmp_path_factory: pytest.TempPathFactory) -> openpyxl.Workbook:
    """The workbook of `view`, rendered and read back once for the tests that only read it."""
    return _book(view, tmp_path_factory.mktemp("book"))


def _book(view: MatrixView, tmp_path: Path) -> openpyxl.Workbook:
    path = tmp_path / "matrix.xlsx"
    path.write_bytes(COMPLIANCE.by_name["xlsx"].render(view))
    return openpyxl.load_workbook(path)


def _rows(sheet: Any) -> dict[str, dict[str, Any]]:
    """The cells of a sheet by requirement id and column heading."""
    header = [cell.value for cell in sheet[1]]
    key = header.index("Requirement")
    return {
        row[key].value: dict(zip(header, row, strict=True))
        for row in sheet.iter_rows(min_row=2)
        if row[key].value
    }


def test_values_limits_and_margins_are_numbers_beside_their_unit(book: openpyxl.Workbook) -> None:
    for name in ("Matrix", "Requirements"):
        rows = _rows(book[name])
        arw = rows["R-ARW"]
        numbers = ("Measured [Unit]", "Uncertainty [Unit]", "Limit [Unit]", "Margin [Unit]")
        assert [arw[n].value for n in numbers] == [0.002022, 1.521e-05, 0.003, 0.000978]
        assert all(arw[n].data_type == "n" for n in (*numbers, "Margin [%]")), name
        assert arw["Unit"].value == "deg/sqrt(h)"
        assert arw["Limit as specified"].value == "≤ 0.003 deg/sqrt(h)"
        assert arw["Measured: what it is"].value == "worst unit SN-2"
        # a ratio to the template is met at 1: that is its limit, in its unit
        template = rows["R-TPL"]
        assert template["Unit"].value == "x template"
        assert [template[n].value for n in numbers] == [0.417, 0.053, 1.0, 0.583]
        assert template["Limit as specified"].value == "≤ template of 5 points"
        # a lower bound: the direction is in the limit as specified, the margin is negative
        bandwidth = rows["R-BW"]
        assert bandwidth["Limit as specified"].value == "≥ 10 Hz"
        assert (bandwidth["Limit [Unit]"].value, bandwidth["Margin [Unit]"].value) == (10, -0.5)
        # no value yet: the limit still a number; nothing at all: empty cells, not text
        assert (rows["R-NV"]["Limit [Unit]"].value, rows["R-NV"]["Unit"].value) == (1, "deg/h")
        assert rows["R-NV"]["Measured [Unit]"].value is None
        assert all(rows["R-TBS"][n].value is None for n in numbers)


def test_every_verdict_column_offers_and_enforces_the_verdict_list(
    book: openpyxl.Workbook,
) -> None:
    for name in ("Matrix", "VCD", "Traceability", "Requirements", "Open items"):
        sheet = book[name]
        header = [cell.value for cell in sheet[1]]
        letter = openpyxl.utils.get_column_letter(header.index("Verdict") + 1)
        (validation,) = [v for v in sheet.data_validations.dataValidation if letter in str(v.sqref)]
        assert validation.type == "list" and validation.formula1 == VERDICT_LIST, name
        assert validation.showErrorMessage and validation.allow_blank
        assert str(validation.sqref) == f"{letter}2:{letter}{sheet.max_row}", name
        listed = set(VERDICT_LIST.strip('"').split(","))
        values = [
            row[header.index("Verdict")].value
            for row in sheet.iter_rows(min_row=2)
            if row[header.index("Verdict")].value
        ]
        assert values and set(values) <= listed, name
    matrix = book["Matrix"]
    header = [cell.value for cell in matrix[1]]
    statuses = [v for v in matrix.data_validations.dataValidation if v.formula1 != VERDICT_LIST]
    assert [v.formula1 for v in statuses] == ['"C,PC,NC,NA,NV,TBS,CW,-"']
    status_column = header.index("Clause status")
    assert {row[status_column].value for row in matrix.iter_rows(min_row=2)} >= {"-", "C"}
    # the summary counts verdicts: its "-" row is not an edit to refuse
    assert not book["Summary"].data_validations.dataValidation


def _font_lines(font: Any, text: str, width: float) -> int:
    """Lines of `text` wrapped at spaces and after hyphens with the font's own glyph widths,
    in a column `width` digits of that font wide (as LibreOffice breaks record paths; the
    reference the estimate must never fall below)."""
    capacity = width * font.getlength("0")
    lines = 0
    for paragraph in text.split("\n"):
        lines += 1
        line = ""
        for index, word in enumerate(paragraph.split(" ")):
            pieces = re.findall(r"[^-]*-|[^-]+", word) or [""]
            for number, piece in enumerate(pieces):
                joiner = " " if number == 0 and index > 0 else ""
                candidate = line + joiner + piece
                if line and font.getlength(candidate) > capacity:
                    lines += 1
                    candidate = piece
                while font.getlength(candidate) > capacity:  # a piece longer than the line
                    cut = next(
                        i
                        for i in range(len(candidate), 0, -1)
                        if font.getlength(candidate[:i]) <= capacity
                    )
                    candidate = candidate[cut:]
                    lines += 1
                line = candidate
    return lines


def test_rows_are_as_high_as_their_wrapped_text(book: openpyxl.Workbook, tmp_path: Path) -> None:
    """Every wrapped cell of every sheet fits its row with DejaVu Sans' own glyph widths (the
    font LibreOffice draws with where Calibri and Carlito are missing; matplotlib ships it)."""
    import matplotlib
    from PIL import ImageFont

    font = ImageFont.truetype(
        str(Path(matplotlib.__file__).parent / "mpl-data/fonts/ttf/DejaVuSans.ttf"), 100
    )
    checked = 0
    for workbook in (book, _book(matrix_view(make_results()), tmp_path)):
        for sheet in workbook.worksheets:
            for row in sheet.iter_rows(min_row=2):
                height = sheet.row_dimensions[row[0].row].height
                for cell in row:
                    if not (isinstance(cell.value, str) and cell.alignment.wrap_text):
                        continue
                    width = sheet.column_dimensions[cell.column_letter].width
                    needed = _font_lines(font, cell.value, width)
                    assert height >= 15.0 * min(needed, 27), (sheet.title, cell.coordinate)
                    checked += 1
    assert checked > 300
    # the long justification takes several lines; a one-line row keeps the default height;
    # the wrapped header gets the height it needs
    sheet = book["Requirements"]
    rows = _rows(sheet)
    assert sheet.row_dimensions[rows["R-ARW"]["Justification"].row].height >= 3 * 15.0
    assert sheet.row_dimensions[rows["R-TBS"]["Requirement"].row].height == 15.0
    assert sheet.row_dimensions[1].height >= 30.0


def test_text_lines_wraps_at_spaces_and_breaks_long_words() -> None:
    assert text_lines("", 10) == 1
    assert text_lines("one two", 10) == 1
    assert text_lines("one two three four", 10) == 2
    assert text_lines("a\nb\n\nc", 10) == 4
    assert text_lines("x" * 95, 10) == 10  # 9.5 characters a line
    assert text_lines("MMMM MMMM", 10) == 2  # capitals are wider than digits


def test_workbook_carries_the_documents_title_and_date(book: openpyxl.Workbook) -> None:
    assert book.properties.title == "DOC-1 issue 2: Compliance matrix"
    assert book.properties.created == dt.datetime(2026, 12, 1)
    assert book.properties.modified == dt.datetime(2026, 12, 1)


def test_without_a_spec_date_the_workbook_is_dated_by_source_date_epoch(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    undated = matrix_view(_results(None))
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1767225600")  # 2026-01-01 00:00 UTC
    book = _book(undated, tmp_path)
    assert book.properties.created == dt.datetime(2026, 1, 1)
    monkeypatch.delenv("SOURCE_DATE_EPOCH")
    today = dt.datetime.now(tz=dt.UTC).date()
    assert _book(undated, tmp_path).properties.created.date() == today


def test_the_same_results_give_the_same_workbook_bytes(view: MatrixView) -> None:
    render = COMPLIANCE.by_name["xlsx"].render
    assert render(view) == render(matrix_view(_results("2026-12-01")))
    assert render(view) != render(matrix_view(_results("2026-12-02")))


def test_csv_has_the_same_columns_and_numbers_that_read_back(view: MatrixView) -> None:
    text = COMPLIANCE.by_name["csv"].render(view).decode("utf-8")
    rows = list(csv.DictReader(io.StringIO(text)))
    arw = next(row for row in rows if row["Requirement"] == "R-ARW")
    assert float(arw["Uncertainty [Unit]"]) == 1.521e-05
    assert (arw["Measured [Unit]"], arw["Limit [Unit]"], arw["Unit"]) == (
        "0.002022",
        "0.003",
        "deg/sqrt(h)",
    )
    tbs = next(row for row in rows if row["Requirement"] == "R-TBS")
    assert tbs["Measured [Unit]"] == tbs["Limit [Unit]"] == tbs["Unit"] == ""
