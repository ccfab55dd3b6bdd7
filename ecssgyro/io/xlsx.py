"""CSV and XLSX writers of the matrix tables, safe against spreadsheet formula injection.

Text from a spec or a campaign that starts with ``=``, ``+``, ``-``, ``@`` (or a tab or a
carriage return) would run as a formula when the file is opened in a spreadsheet. In CSV,
which carries no cell types, such text gets a leading apostrophe (the OWASP advice); in XLSX
the cell is stored as a string with the quote-prefix style, so it shows the text unchanged
and never evaluates.
"""

from __future__ import annotations

import csv
import datetime as dt
import io
import re
import zipfile
from collections.abc import Sequence
from typing import Any

from openpyxl import Workbook
from openpyxl.styles import Alignment, Font, PatternFill
from openpyxl.utils import get_column_letter

from ecssgyro.report.tables import Cell, Table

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
WORKBOOK_DATE = dt.datetime(2000, 1, 1)


def is_formula_like(text: str) -> bool:
    """Whether a spreadsheet would take this text for a formula."""
    return text.startswith(FORMULA_STARTS)


def csv_cell(cell: Cell) -> str:
    """A cell as CSV text: numbers as written, formula-like text behind an apostrophe."""
    if cell is None:
        return ""
    if isinstance(cell, int | float):
        return f"{cell:g}" if isinstance(cell, float) else str(cell)
    return f"'{cell}" if is_formula_like(cell) else cell


def render_csv(table: Table) -> str:
    """The table as CSV (comma separated, quoted where needed, a header row), one string."""
    buffer = io.StringIO(newline="")
    writer = csv.writer(buffer, lineterminator="\r\n")
    writer.writerow([csv_cell(name) for name in table.header])
    for row in table.rows:
        writer.writerow([csv_cell(cell) for cell in row])
    return buffer.getvalue()


def render_xlsx(tables: Sequence[Table]) -> bytes:
    """A workbook with one sheet per table: bold frozen header, autofilter, verdict colours."""
    workbook = Workbook()
    workbook.remove(workbook.active)
    workbook.properties.creator = "ecssgyro"
    workbook.properties.created = WORKBOOK_DATE
    workbook.properties.modified = WORKBOOK_DATE
    for table in tables:
        _write_sheet(workbook, table)
    buffer = io.BytesIO()
    workbook.save(buffer)
    return _pinned(buffer.getvalue())


_ZIP_DATE = (1980, 1, 1, 0, 0, 0)
_MODIFIED = re.compile(rb"(<dcterms:modified[^>]*>)[^<]*(</dcterms:modified>)")


def _pinned(package: bytes) -> bytes:
    """The workbook with its clock readings fixed: openpyxl stamps docProps `modified` and
    every zip entry with the time of saving, whatever the properties say, so the same results
    would give a different file each run. Entries keep their order and compression."""
    stamp = WORKBOOK_DATE.strftime("%Y-%m-%dT%H:%M:%SZ").encode()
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


def _write_sheet(workbook: Workbook, table: Table) -> None:
    sheet = workbook.create_sheet(title=table.name[:31])
    header_font = Font(bold=True, color="FFFFFF")
    header_fill = PatternFill("solid", fgColor=HEADER_FILL)
    for column, spec in enumerate(table.columns, start=1):
        cell = sheet.cell(row=1, column=column)
        _set_text(cell, spec.name)
        cell.font = header_font
        cell.fill = header_fill
        cell.alignment = Alignment(wrap_text=True, vertical="top")
        sheet.column_dimensions[get_column_letter(column)].width = spec.width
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
    sheet.freeze_panes = "A2"
    last = get_column_letter(len(table.columns))
    sheet.auto_filter.ref = f"A1:{last}{max(1, len(table.rows) + 1)}"
    _set_printing(sheet, table)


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
