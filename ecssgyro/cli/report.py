"""`ecssgyro report RESULTS.json -o FILE`: the compliance matrix as HTML, PDF, XLSX, CSV, MD."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ecssgyro.cli._output import check_writable
from ecssgyro.core.files import write_atomically
from ecssgyro.io.formats import COMPLIANCE
from ecssgyro.report.matrix import matrix_view
from ecssgyro.verify.results import read_results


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
    chosen = COMPLIANCE.choose(format, output)
    check_writable(output, force, inputs=(results,))
    write_atomically(output, chosen.render(matrix_view(read_results(results))), replace=force)
    typer.echo(f"wrote {output}")


def register(app: typer.Typer) -> None:
    app.command("report")(report)
