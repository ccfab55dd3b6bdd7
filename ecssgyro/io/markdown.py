"""The compliance matrix as Markdown tables that engineers paste into a wiki.

Wikis render inline HTML and Markdown syntax, so text from a spec is escaped twice: ``<``,
``>`` and ``&`` become entities and the inline Markdown punctuation (emphasis, code, links,
strike-through) gets a backslash. A ``|`` would
split the cell and a line break would end the row: both are escaped too.
"""

from __future__ import annotations

import re

from ecssgyro.report.matrix import MatrixView
from ecssgyro.report.tables import (
    Cell,
    Table,
    matrix_table,
    open_items_table,
    requirements_table,
    summary_table,
    traceability_table,
    vcd_table,
)

_PUNCTUATION = re.compile(r"([\\`*_\[\]|~])")
_ENTITIES = {"&": "&amp;", "<": "&lt;", ">": "&gt;"}


def markdown_text(cell: Cell) -> str:
    """A cell as Markdown text that renders as exactly these characters."""
    if cell is None:
        return ""
    if isinstance(cell, int | float):
        return f"{cell:g}" if isinstance(cell, float) else str(cell)
    text = "".join(_ENTITIES.get(char, char) for char in cell)
    text = _PUNCTUATION.sub(r"\\\1", text)
    return " ".join(text.split())


def markdown_table(table: Table) -> str:
    """A GitHub-flavoured pipe table, with a header row."""
    lines = [
        "| " + " | ".join(markdown_text(name) for name in table.header) + " |",
        "|" + "|".join(" --- " for _ in table.columns) + "|",
    ]
    for row in table.rows:
        lines.append("| " + " | ".join(markdown_text(cell) for cell in row) + " |")
    return "\n".join(lines)


def render_markdown(view: MatrixView) -> str:
    """The whole matrix: sources, summary, open items, requirements, VCD, traceability."""
    header = view.header
    parts = [
        f"# {markdown_text(header.report_title)}: {markdown_text(header.document_id)} "
        f"issue {markdown_text(header.issue)}",
        "",
    ]
    for entry in view.sources:
        parts.append(
            f"- **{markdown_text(entry.label)}**: " + "; ".join(map(markdown_text, entry.lines))
        )
    for banner in view.banners:
        parts += ["", f"> **{markdown_text(banner)}**"]
    parts += [
        "",
        f"## Summary ({view.total} requirements)",
        "",
        markdown_table(summary_table(view)),
    ]
    sections = [
        ("Open items", open_items_table(view)),
        ("Requirements", requirements_table(view)),
        ("Verification control document", vcd_table(view)),
        ("Traceability", traceability_table(view)),
        ("Compliance matrix by clause", matrix_table(view)),
    ]
    for title, table in sections:
        body = markdown_table(table) if table.rows else "None."
        parts += ["", f"## {title}", "", body]
    parts += [
        "",
        *(f"- {markdown_text(e.label)}: {markdown_text(e.lines[0])}" for e in view.legend),
    ]
    return "\n".join(parts) + "\n"
