"""`ecssgyro report RESULTS.json -o FILE`: the compliance matrix as HTML, PDF, XLSX, CSV, MD."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ecssgyro.cli._output import announce_written, check_writable, write_output


def report(
    results: Annotated[Path, typer.Argument(help="Results JSON written by `ecssgyro verify`.")],
    output: Annotated[
        Path, typer.Option("-o", "--output", help="The file to write; - for stdout.")
    ],
    format: Annotated[
        str | None,
        typer.Option("--format", help="html, pdf, xlsx, csv or md; by default the suffix decides."),
    ] = None,
    force: Annotated[bool, typer.Option("--force", help="Overwrite an existing file.")] = False,
) -> None:
    """Write the compliance matrix, VCD and traceability of a verification."""
    from ecssgyro.io.formats import COMPLIANCE
    from ecssgyro.report.matrix import matrix_view
    from ecssgyro.verify.results import read_results

    chosen = COMPLIANCE.choose(format, output)
    check_writable(output, force, inputs=(results,))
    write_output(output, chosen.render(matrix_view(read_results(results))), replace=force)
    announce_written(output)


def register(app: typer.Typer) -> None:
    app.command("report")(report)
