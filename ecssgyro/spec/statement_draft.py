"""A new statement of compliance with every item of a spec present and open.

The items are those `ecssgyro check` asks a statement to answer (spec/compliance_statement.py):
each requirement of the spec whose clause is applicable, and each applicable clause of the
standard the supplier meets. A comment above each names what it is, so the supplier answers
in the file rather than beside the standard.
"""

from __future__ import annotations

import json
from pathlib import Path

from ecssgyro.core.jsonschema import modeline
from ecssgyro.spec.compliance_statement import SCHEMA, Item, clause_items, requirement_items
from ecssgyro.spec.model import Spec
from ecssgyro.standard import catalogue


def _text(value: str) -> str:
    """A YAML scalar that reads back as the same string (a JSON string is valid YAML)."""
    return json.dumps(value, ensure_ascii=False)


def _answers(items: list[Item], heading: str, *, clauses: bool) -> list[str]:
    lines = [f"{heading}:"]
    book = catalogue()
    for item in items:
        if clauses:
            clause = book.get(item.id)
            actor = f" ({clause.actor}, {clause.form})" if clause is not None else ""
            lines.append(f"  # {item.title}{actor}")
        else:
            lines.append(f"  # {item.title} (clause {item.clause})")
        lines.append(f"  - {{id: {_text(item.id)}, compliance: open}}")
    if not items:
        lines[0] += " []"
    return lines


def statement_text(spec: Spec, target: Path, *, supplier: str, statement_id: str) -> str:
    """The YAML of an open statement of compliance against `spec`, to be written at
    `target` (its first line binds it to the schema by a path from there)."""
    document = spec.document
    lines = [
        modeline(target, SCHEMA),
        "#",
        f"# Statement of compliance against {document.id} issue {document.issue}, written by",
        "# `ecssgyro soc init` with every item open. Answer each C, PC, NC or NA, with a comment;",
        "# name under `requests` the request for deviation (RFD-nnn) or waiver (RFW-nnn) that",
        "# covers every NC and PC, in the register `document.deviations` names; list under",
        "# `documents` the analyses, reviews of design and inspections that close items; then",
        "# check it beside the spec (ecssgyro check).",
        "document:",
        f"  id: {_text(statement_id)}",
        '  issue: "1"',
        f"  supplier: {_text(supplier)}",
        f"  spec: {{id: {_text(document.id)}, issue: {_text(document.issue)}}}",
        "  # deviations: deviations.yaml",
        "",
        *_answers(requirement_items(spec), "requirements", clauses=False),
        "",
        *_answers(clause_items(spec), "clauses", clauses=True),
        "",
        "documents: []",
        "",
    ]
    return "\n".join(lines)
