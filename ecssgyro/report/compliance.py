"""The compliance report of a verification in each format: read the results, write the file."""

from __future__ import annotations

from pathlib import Path

import pydantic

from ecssgyro.errors import Location, UsageError
from ecssgyro.report import COMPLIANCE_FORMATS
from ecssgyro.report.html import render_html
from ecssgyro.report.markdown import render_markdown
from ecssgyro.report.matrix import MatrixView, matrix_view
from ecssgyro.report.pdf import render_pdf
from ecssgyro.report.spreadsheet import render_csv, render_xlsx
from ecssgyro.report.tables import (
    identified,
    matrix_table,
    open_items_table,
    requirements_table,
    sources_table,
    summary_table,
    traceability_table,
    vcd_table,
)
from ecssgyro.verify.results import Results

FORMATS = COMPLIANCE_FORMATS


def read_results(path: Path) -> Results:
    """The results JSON of `ecssgyro verify`; anything else is a UsageError saying where."""
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise UsageError(
            f"results file {path} does not exist", hint="write it with `ecssgyro verify`"
        ) from None
    except (OSError, UnicodeDecodeError) as error:
        raise UsageError(f"cannot read the results: {error}", where=Location(str(path))) from None
    try:
        return Results.model_validate_json(text)
    except pydantic.ValidationError as error:
        first = error.errors()[0]
        place = ".".join(str(part) for part in first["loc"]) or "top level"
        raise UsageError(
            f"not an ecssgyro results file ({place}: {first['msg']})",
            where=Location(str(path)),
            hint="give the JSON written by `ecssgyro verify ... -o results.json`",
        ) from None


def render(view: MatrixView, chosen: str) -> bytes:
    """The report of `view` in format `chosen` (one of FORMATS), as the bytes of the file."""
    if chosen == "html":
        return render_html("matrix.html.j2", view).encode("utf-8")
    if chosen == "pdf":
        return render_pdf("matrix.typ", view)
    if chosen == "xlsx":
        tables = (
            matrix_table(view),
            vcd_table(view),
            traceability_table(view),
            requirements_table(view),
            summary_table(view),
            open_items_table(view),
            sources_table(view),
        )
        return render_xlsx(identified(view, tables))
    if chosen == "csv":
        return render_csv(requirements_table(view)).encode("utf-8")
    if chosen == "md":
        return render_markdown(view).encode("utf-8")
    raise UsageError(f"unknown report format '{chosen}'", hint="use " + ", ".join(FORMATS))


def render_report(results: Results, chosen: str) -> bytes:
    """The compliance report of `results` in format `chosen`, as the file's bytes."""
    return render(matrix_view(results), chosen)
