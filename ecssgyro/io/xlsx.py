"""CSV and XLSX writers of the matrix tables, safe against spreadsheet formula injection.

Text from a spec or a campaign that starts with ``=``, ``+``, ``-``, ``@`` (or a tab or a
carriage return) would run as a formula when the file is opened in a spreadsheet. In CSV,
which carries no cell types, such text gets a leading apostrophe (the OWASP advice); in XLSX
the cell is stored as a string with the quote-prefix style, so it shows the text unchanged
and never evaluates.
"""

from __future__ import annotations

import csv
import io
import math
import re
import zipfile
from collections.abc import Sequence
from typing import Any

from openpyxl import Workbook
from openpyxl.styles import Alignment, Font, PatternFill
from openpyxl.utils import get_column_letter
from openpyxl.worksheet.datavalidation import DataValidation

from ecssgyro.core.dates import document_moment
from ecssgyro.report.tables import Cell, Column, Table

FORMULA_STARTS = ("=", "+", "-", "@", "\t", "\r")

#: Fill colours of the verdict cells (light, so that black text stays legible in print).
VERDICT_FILLS = {
    "C": "C6EFCE",
    "PC": "FFE699",
    "NC": "F4B6B6",
    "NA": "E7E6E6",
    "NV": "DDEBF7",
    "TBS": "E4D7F5",
}
HEADER_FILL = "1F4E79"
#: Columns whose cells hold a verdict abbreviation and get its colour.
VERDICT_COLUMNS = ("Verdict", "Clause status")
#: Height of one line of text in points: the default 11 pt font's row (Excel's 15 pt).
LINE_HEIGHT = 15.0
#: Bold text (the header row) is about this much wider than regular text.
BOLD_WIDTH = 1.1
#: The highest row a spreadsheet allows, in points (Excel's limit; LibreOffice's is higher).
MAX_ROW_HEIGHT = 409.0


def is_formula_like(text: str) -> bool:
    """Whether a spreadsheet would take this text for a formula."""
    return text.startswith(FORMULA_STARTS)


def csv_cell(cell: Cell) -> str:
    """A cell as CSV text: numbers as written, formula-like text behind an apostrophe."""
    if cell is None:
        return ""
    if isinstance(cell, float):
        text = repr(cell)  # the shortest text that reads back as the same number
        return text.removesuffix(".0")
    if isinstance(cell, int):
        return str(cell)
    return f"'{cell}" if is_formula_like(cell) else cell


def render_csv(table: Table) -> str:
    """The table as CSV (comma separated, quoted where needed, a header row), one string."""
    buffer = io.StringIO(newline="")
    writer = csv.writer(buffer, lineterminator="\r\n")
    writer.writerow([csv_cell(name) for name in table.header])
    for row in table.rows:
        writer.writerow([csv_cell(cell) for cell in row])
    return buffer.getvalue()


def render_xlsx(tables: Sequence[Table], *, title: str, date: str | None) -> bytes:
    """A workbook with one sheet per table: bold frozen header, autofilter, numbers as
    numbers, a verdict list on the verdict columns, rows as high as their wrapped text, the
    document's title, and its date (`core.dates`: the spec's, else SOURCE_DATE_EPOCH, else
    today) as creation and modification time, so the same inputs give the same bytes."""
    moment = document_moment(date).replace(tzinfo=None)
    workbook = Workbook()
    workbook.remove(workbook.active)
    workbook.properties.creator = "ecssgyro"
    workbook.properties.title = title
    workbook.properties.created = moment
    workbook.properties.modified = moment
    for table in tables:
        _write_sheet(workbook, table)
    buffer = io.BytesIO()
    workbook.save(buffer)
    return _pinned(buffer.getvalue(), moment.strftime("%Y-%m-%dT%H:%M:%SZ"))


_ZIP_DATE = (1980, 1, 1, 0, 0, 0)
_MODIFIED = re.compile(rb"(<dcterms:modified[^>]*>)[^<]*(</dcterms:modified>)")


def _pinned(package: bytes, modified: str) -> bytes:
    """The workbook with its clock readings fixed: openpyxl stamps docProps `modified` and
    every zip entry with the time of saving, whatever the properties say, so the same results
    would give a different file each run. `modified` is the document's date; the zip entries
    get the earliest date a zip can hold. Entries keep their order and compression."""
    stamp = modified.encode()
    source = zipfile.ZipFile(io.BytesIO(package))
    output = io.BytesIO()
    with zipfile.ZipFile(output, "w") as target:
        for entry in source.infolist():
            data = source.read(entry)
            if entry.filename == "docProps/core.xml":
                data = _MODIFIED.sub(rb"\g<1>" + stamp + rb"\g<2>", data)
            pinned = zipfile.ZipInfo(entry.filename, date_time=_ZIP_DATE)
            pinned.compress_type = entry.compress_type
            pinned.external_attr = entry.external_attr
            target.writestr(pinned, data)
    return output.getvalue()


#: Width of characters relative to a digit (the unit of a column's width), the larger of
#: Calibri's (Excel) and DejaVu Sans' (LibreOffice where Calibri and Carlito are missing).
_NARROW = dict.fromkeys(" .,:;'!|iljI", 0.5)
_SLIM = dict.fromkeys("rtf()[]-/{}", 0.8)
_WIDE = dict.fromkeys("mw%", 1.6)
_WIDEST = dict.fromkeys("MW@", 1.8)
CHARACTER_WIDTHS = {**_NARROW, **_SLIM, **dict.fromkeys("sczJ", 0.9), **_WIDE, **_WIDEST}
#: An upper-case letter not listed is this wide; anything else as wide as a digit.
CAPITAL_WIDTH = 1.25


def text_width(text: str) -> float:
    """The width of `text` in digits of the font it is shown in."""
    return sum(
        CHARACTER_WIDTHS.get(char, CAPITAL_WIDTH if char.isupper() else 1.0) for char in text
    )


#: Where a line may break inside a word: after a hyphen (record paths break there).
_PIECES = re.compile(r"[^-]*-|[^-]+")


def text_lines(text: str, width: float) -> int:
    """How many lines `text` takes wrapped in a column `width` digits wide, as a spreadsheet
    wraps it: at spaces and after hyphens, an over-long piece broken where it reaches the edge.

    An estimate on the safe side (a row a little high is better than wrapped lines drawn over
    the next row): characters are as wide as in the wider of the usual fonts, and a line
    holds half a digit less than the width (the cell's padding).
    """
    capacity = max(1.0, width - 0.5)
    space = text_width(" ")
    lines = 0
    for paragraph in text.split("\n"):
        lines += 1
        used = 0.0
        for word in paragraph.split(" "):
            gap = space if used else 0.0
            for piece in _PIECES.findall(word) or [""]:
                size = text_width(piece)
                if used + gap + size <= capacity:
                    used += gap + size
                else:
                    if used:
                        lines += 1
                    extra = max(0, math.ceil(size / capacity) - 1)
                    lines += extra
                    used = size - extra * capacity
                gap = 0.0
    return lines


def row_height(cells: Sequence[Cell], columns: Sequence[Column], *, bold: bool = False) -> float:
    """The height in points that shows every wrapped cell of a row whole."""
    factor = BOLD_WIDTH if bold else 1.0
    lines = max(
        (
            text_lines(cell, column.width / factor)
            for cell, column in zip(cells, columns, strict=True)
            if isinstance(cell, str) and (column.wrap or bold)
        ),
        default=1,
    )
    return min(lines * LINE_HEIGHT, MAX_ROW_HEIGHT)


def _write_sheet(workbook: Workbook, table: Table) -> None:
    sheet = workbook.create_sheet(title=table.name[:31])
    header_font = Font(name="Calibri", size=11, bold=True, color="FFFFFF")
    header_fill = PatternFill("solid", fgColor=HEADER_FILL)
    for column, spec in enumerate(table.columns, start=1):
        cell = sheet.cell(row=1, column=column)
        _set_text(cell, spec.name)
        cell.font = header_font
        cell.fill = header_fill
        cell.alignment = Alignment(wrap_text=True, vertical="top")
        sheet.column_dimensions[get_column_letter(column)].width = spec.width
    sheet.row_dimensions[1].height = row_height(table.header, table.columns, bold=True)
    coloured = [i for i, name in enumerate(table.header) if name in VERDICT_COLUMNS]
    for row_number, row in enumerate(table.rows, start=2):
        for column, value in enumerate(row, start=1):
            cell = sheet.cell(row=row_number, column=column)
            if isinstance(value, str):
                _set_text(cell, value)
            elif value is not None:
                cell.value = value
                number_format = table.columns[column - 1].number_format
                if number_format is not None:
                    cell.number_format = number_format
            cell.alignment = Alignment(wrap_text=table.columns[column - 1].wrap, vertical="top")
        for index in coloured:
            verdict = row[index]
            fill = VERDICT_FILLS.get(verdict) if isinstance(verdict, str) else None
            if fill is not None:
                sheet.cell(row=row_number, column=index + 1).fill = PatternFill(
                    "solid", fgColor=fill
                )
        sheet.row_dimensions[row_number].height = row_height(row, table.columns)
    sheet.freeze_panes = "A2"
    last = get_column_letter(len(table.columns))
    sheet.auto_filter.ref = f"A1:{last}{max(1, len(table.rows) + 1)}"
    _add_choices(sheet, table)
    _set_printing(sheet, table)


def _add_choices(sheet: Any, table: Table) -> None:
    """A drop-down list on each column with choices (the verdicts), refusing other values,
    so a reviewer who edits a verdict in the sheet can only write one the matrix knows."""
    if not table.rows:
        return
    for index, column in enumerate(table.columns, start=1):
        if not column.choices:
            continue
        listed = ", ".join(column.choices)
        validation = DataValidation(
            type="list",
            formula1='"' + ",".join(column.choices) + '"',
            allow_blank=True,
            showErrorMessage=True,
            errorTitle=f"Not a {column.name.lower()}",
            error=f"{column.name} is one of {listed}.",
            promptTitle=column.name,
            prompt=listed,
        )
        letter = get_column_letter(index)
        validation.add(f"{letter}2:{letter}{len(table.rows) + 1}")
        sheet.add_data_validation(validation)


def _set_printing(sheet: Any, table: Table) -> None:
    """Printed, a sheet is A4 landscape, one page wide, with its header row on every page,
    the document in the page header and 'Page n of N' in the footer."""
    sheet.page_setup.orientation = "landscape"
    sheet.page_setup.paperSize = sheet.PAPERSIZE_A4
    sheet.page_setup.fitToWidth = 1
    sheet.page_setup.fitToHeight = 0
    sheet.sheet_properties.pageSetUpPr.fitToPage = True
    sheet.print_title_rows = "1:1"
    # "&" starts a field code in a header or footer: a literal one is written "&&"
    if table.identification:
        sheet.oddHeader.left.text = table.identification.replace("&", "&&")
    sheet.oddHeader.right.text = table.title.replace("&", "&&")
    sheet.oddFooter.right.text = "Page &P of &N"


def _set_text(cell: Any, text: str) -> None:
    """Store text as a string cell; formula-like text keeps its characters and never runs."""
    cell.value = text
    cell.data_type = "s"
    if is_formula_like(text):
        cell.quotePrefix = True
