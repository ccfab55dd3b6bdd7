"""`ecssgyro report RESULTS.json -o FILE`: the compliance matrix as HTML, PDF, XLSX, CSV, MD."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ecssgyro.cli._output import check_writable
from ecssgyro.core.errors import UsageError
from ecssgyro.io.compliance import FORMATS, read_results, write_report


def report(
    results: Annotated[Path, typer.Argument(help="Results JSON written by `ecssgyro verify`.")],
    output: Annotated[Path, typer.Option("-o", "--output", help="The file to write.")],
    format: Annotated[
        str | None,
        typer.Option("--format", help="html, pdf, xlsx, csv or md; by default the suffix decides."),
    ] = None,
    force: Annotated[bool, typer.Option("--force", help="Overwrite an existing file.")] = False,
) -> None:
    """Write the compliance matrix, VCD and traceability of a verification."""
    chosen = (format or output.suffix.lstrip(".")).lower()
    if chosen == "markdown":
        chosen = "md"
    if chosen not in FORMATS:
        raise UsageError(
            f"unknown report format '{chosen}'", hint="use --format " + ", ".join(FORMATS)
        )
    check_writable(output, force, inputs=(results,))
    write_report(read_results(results), chosen, output, replace=force)
    typer.echo(f"wrote {output}")


def register(app: typer.Typer) -> None:
    app.command("report")(report)
