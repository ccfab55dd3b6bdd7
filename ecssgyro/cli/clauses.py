"""`ecssgyro clauses`: list the clause catalogue, search it, or count it."""

from __future__ import annotations

import json
from collections import Counter
from enum import StrEnum
from typing import TYPE_CHECKING, Annotated, Any

import typer

if TYPE_CHECKING:
    from ecssgyro.standard import Catalogue, Clause
    from ecssgyro.standard.metrics import Metric


class OutputFormat(StrEnum):
    text = "text"
    json = "json"


def _clause_json(clause: Clause) -> dict[str, Any]:
    return {
        "id": clause.id,
        "section": clause.section,
        "heading": clause.heading,
        "title": clause.title,
        "summary": clause.summary,
        "kind": clause.kind,
        "form": clause.form,
        "actor": clause.actor,
        "verification": list(clause.verification),
        "fulfilled_by": [str(reference) for reference in clause.fulfilled_by],
        "alternative": clause.alternative,
        "customer_specifies": clause.customer_specifies,
    }


def summary(book: Catalogue, clauses: tuple[Clause, ...]) -> dict[str, Any]:
    """Counts of the clauses per chapter, kind, actor and form (the demo prints them)."""

    def counts(values: list[str], order: tuple[str, ...]) -> dict[str, int]:
        counted = Counter(values)
        return {key: counted[key] for key in order if counted[key]}

    chapters = tuple(dict.fromkeys(c.chapter for c in book.clauses))
    return {
        "clauses": len(clauses),
        "customer_specifies": sum(c.customer_specifies for c in clauses),
        "chapter": counts([c.chapter for c in clauses], chapters),
        "kind": counts(
            [c.kind for c in clauses],
            ("functional", "performance", "verification", "general", "DRD"),
        ),
        "actor": counts([c.actor for c in clauses], ("customer", "supplier", "unit", "both")),
        "form": counts([c.form for c in clauses], ("shall", "should", "may")),
    }


def _print_summary(book: Catalogue, counts: dict[str, Any]) -> None:
    typer.echo(f"{book.standard} ({book.title}, {book.date})")
    typer.echo(f"{counts['clauses']} clauses, {counts['customer_specifies']} for the spec to give")
    rows = {
        group: [
            (f"{key}  {book.heading(key)}" if group == "chapter" else key, number)
            for key, number in counts[group].items()
        ]
        for group in ("chapter", "kind", "actor", "form")
    }
    width = max(len(label) for group in rows.values() for label, _ in group)
    for group, lines in rows.items():
        typer.echo(f"\nby {group}")
        for label, number in lines:
            typer.echo(f"  {label:<{width}}  {number:>4}")


def _print_list(clauses: tuple[Clause, ...]) -> None:
    width = max(len(c.id) for c in clauses)
    section = None
    for clause in clauses:
        if clause.section != section:
            section = clause.section
            typer.echo(f"{section} {clause.heading}")
        spec = "spec" if clause.customer_specifies else ""
        typer.echo(
            f"  {clause.id:<{width}}  {clause.actor:<8}  {clause.form:<6}  {spec:<4}  "
            f"{clause.title}"
        )
    given = sum(c.customer_specifies for c in clauses)
    noun = "clause" if len(clauses) == 1 else "clauses"
    typer.echo(f"{len(clauses)} {noun}; 'spec' marks the {given} a procurement spec has to give")


def _metric_json(metric: Metric) -> dict[str, Any]:
    return {
        "metric": metric.name,
        "clause": metric.clause,
        "also": list(metric.also),
        "title": metric.title,
        "limit": list(metric.dimensions),
        "bound": metric.bound,
        "required": list(metric.required),
        "optional": list(metric.optional),
    }


def _print_metrics(grep: str | None, output: OutputFormat) -> None:
    from ecssgyro.standard.metrics import METRICS

    needle = (grep or "").lower()
    chosen = [m for m in METRICS if needle in f"{m.name} {m.clause} {m.title}".lower()]
    if output is OutputFormat.json:
        typer.echo(json.dumps({"metrics": [_metric_json(m) for m in chosen]}, indent=2))
        return
    width = max((len(m.name) for m in chosen), default=0)
    for metric in chosen:
        limit = " or ".join(metric.dimensions) or "points/text"
        extra = ", ".join((*metric.required, *(f"[{o}]" for o in metric.optional)))
        typer.echo(f"  {metric.name:<{width}}  {metric.clause or '-':<11}  {metric.title}")
        typer.echo(
            f"  {'':<{width}}  {'':<11}  limit: {limit} ({metric.bound} bound)"
            + (f"; with {extra}" if extra else "")
        )
    typer.echo(f"{len(chosen)} metrics")


def clauses_command(
    grep: Annotated[
        str | None,
        typer.Option(
            "--grep",
            metavar="TEXT",
            help="Only clauses whose id, heading, title, summary or references contain TEXT.",
        ),
    ] = None,
    output: Annotated[OutputFormat, typer.Option("--format", help="text or json.")] = (
        OutputFormat.text
    ),
    show_summary: Annotated[
        bool, typer.Option("--summary", help="Count the clauses per chapter, kind, actor and form.")
    ] = False,
    show_metrics: Annotated[
        bool,
        typer.Option(
            "--metrics", help="List the requirement metrics a spec can use, with their clauses."
        ),
    ] = False,
) -> None:
    """List the clauses of ECSS-E-ST-60-21C: id, who acts, verbal form and our own title."""
    from ecssgyro.standard import catalogue

    if show_metrics:
        _print_metrics(grep, output)
        return
    book = catalogue()
    selected = book.grep(grep) if grep else book.clauses
    if output is OutputFormat.json:
        document: dict[str, Any] = {"standard": book.standard, "grep": grep}
        if show_summary:
            document["summary"] = summary(book, selected)
        else:
            document["clauses"] = [_clause_json(c) for c in selected]
        typer.echo(json.dumps(document, indent=2, ensure_ascii=False))
        return
    if not selected:
        typer.echo(f"no clause matches {grep!r}", err=True)
        return
    if show_summary:
        _print_summary(book, summary(book, selected))
    else:
        _print_list(selected)


def register(app: typer.Typer) -> None:
    app.command("clauses")(clauses_command)
