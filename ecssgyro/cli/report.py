"""`ecssgyro report RESULTS.json -o FILE`: the compliance matrix as HTML, PDF, XLSX, CSV, MD."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ecssgyro.cli._output import announce_written, check_writable, output_format, write_output
from ecssgyro.report import COMPLIANCE_FORMATS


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
    chosen = output_format(output, format, COMPLIANCE_FORMATS)
    check_writable(output, force, inputs=(results,))
    from ecssgyro.report.compliance import read_results, render_report

    write_output(output, render_report(read_results(results), chosen))
    announce_written(output)


def register(app: typer.Typer) -> None:
    app.command("report")(report)
