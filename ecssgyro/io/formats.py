"""The file formats of each document, as objects: one table per document, one entry per name.

A command asks its document's table for the format the user named, or the one the output
file's suffix implies, and gets a `Format` that turns the document's view into the bytes of
the file. So the names a command accepts and the renderers it runs are one list.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Generic, TypeVar

from ecssgyro.core.errors import UsageError
from ecssgyro.io.html import render_html
from ecssgyro.io.markdown import render_markdown
from ecssgyro.io.pdf import render_pdf
from ecssgyro.io.text import render_diff_text
from ecssgyro.io.xlsx import render_csv, render_xlsx
from ecssgyro.report.compare import ComparisonView, workbook_tables
from ecssgyro.report.datasheet import DatasheetView
from ecssgyro.report.diff import DiffView
from ecssgyro.report.fmm_doc import FmmDocView
from ecssgyro.report.matrix import MatrixView
from ecssgyro.report.tables import (
    Table,
    identification,
    identified,
    matrix_table,
    open_items_table,
    per_axis_table,
    requirements_table,
    sources_table,
    summary_table,
    traceability_table,
    vcd_table,
)
from ecssgyro.report.validation import validation_view
from ecssgyro.report.views import Header, plain_data
from ecssgyro.validation.model_check import ModelValidation
from ecssgyro.validation.results import validation_json

View = TypeVar("View")


@dataclass(frozen=True)
class Format(Generic[View]):
    """One way to write a document: its name, other names it answers to, its renderer."""

    name: str
    render: Callable[[View], bytes]
    aliases: tuple[str, ...] = ()


class Formats(Generic[View]):
    """The formats of one document, looked up by name or by the output file's suffix."""

    def __init__(self, document: str, *formats: Format[View]) -> None:
        self.document = document
        self.by_name = {name: f for f in formats for name in (f.name, *f.aliases)}
        self.names = tuple(f.name for f in formats)

    def choose(self, name: str | None, output: Path) -> Format[View]:
        """The format named, else the one of the output's suffix; a UsageError otherwise.

        Standard output (``-``) has no suffix, so its format has to be named.
        """
        if name is None and output == Path("-"):
            raise UsageError(
                f"writing the {self.document} to standard output needs its format named",
                hint="name one of " + ", ".join(self.names),
                setting="format",
            )
        chosen = (name or output.suffix.lstrip(".")).lower()
        if chosen not in self.by_name:
            raise UsageError(
                f"unknown format '{chosen}' for the {self.document}",
                hint="name one of " + ", ".join(self.names),
                setting="format",
            )
        return self.by_name[chosen]


def _html(template: str) -> Callable[[object], bytes]:
    return lambda view: render_html(template, view).encode("utf-8")


def _pdf(template: str) -> Callable[[object], bytes]:
    return lambda view: render_pdf(template, view)


def _workbook(view: MatrixView) -> bytes:
    tables = (
        matrix_table(view),
        vcd_table(view),
        traceability_table(view),
        requirements_table(view),
        per_axis_table(view),
        summary_table(view),
        open_items_table(view),
        sources_table(view),
    )
    return _workbook_of(identified(view, tables), view.header)


def _workbook_of(tables: tuple[Table, ...], header: Header) -> bytes:
    """The workbook titled and dated as the document its header names."""
    return render_xlsx(tables, title=identification(header), date=header.date or None)


COMPLIANCE: Formats[MatrixView] = Formats(
    "compliance report",
    Format("html", _html("matrix.html.j2")),
    Format("pdf", _pdf("matrix.typ")),
    Format("xlsx", _workbook),
    Format("csv", lambda view: render_csv(requirements_table(view)).encode("utf-8")),
    Format("md", lambda view: render_markdown(view).encode("utf-8"), aliases=("markdown",)),
)

DATASHEET: Formats[DatasheetView] = Formats(
    "data sheet", Format("html", _html("datasheet.html.j2")), Format("pdf", _pdf("datasheet.typ"))
)

FMM_DESCRIPTION: Formats[FmmDocView] = Formats(
    "FMM description", Format("html", _html("fmm.html.j2")), Format("pdf", _pdf("fmm.typ"))
)

VALIDATION: Formats[ModelValidation] = Formats(
    "model validation",
    Format("json", lambda validation: validation_json(validation).encode("utf-8")),
    Format(
        "html",
        lambda validation: render_html("validation.html.j2", validation_view(validation)).encode(
            "utf-8"
        ),
    ),
)
"""A validation as its JSON (the data, which fmm-doc reads) or as HTML (its view)."""


def _json(view: object) -> bytes:
    return (json.dumps(plain_data(view), indent=1, ensure_ascii=False) + "\n").encode("utf-8")


SPEC_DIFF: Formats[DiffView] = Formats(
    "comparison of spec issues",
    Format("text", lambda view: render_diff_text(view).encode("utf-8"), aliases=("txt",)),
    Format("json", _json),
    Format("html", _html("diff.html.j2"), aliases=("htm",)),
)

CANDIDATES: Formats[ComparisonView] = Formats(
    "comparison of candidates",
    Format("html", _html("compare.html.j2"), aliases=("htm",)),
    Format("xlsx", lambda view: _workbook_of(workbook_tables(view), view.header)),
)
