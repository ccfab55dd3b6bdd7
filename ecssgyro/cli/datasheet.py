"""`ecssgyro datasheet SPEC -o FILE`: the Annex B data sheet of the spec's product, HTML or PDF."""

from __future__ import annotations

from pathlib import Path

import typer

from ecssgyro.cli._output import announce_written, check_writable, output_format, write_output

FORMATS = ("html", "pdf")


def datasheet(
    spec: Path = typer.Argument(..., help="The spec YAML file."),
    output: Path = typer.Option(..., "-o", "--output", help="The file to write; - for stdout."),
    format: str | None = typer.Option(
        None, "--format", help="html or pdf; by default the output file's suffix decides."
    ),
    force: bool = typer.Option(False, "--force", help="Overwrite an existing file."),
    results: Path | None = typer.Option(
        None,
        "--results",
        help="Results JSON of `ecssgyro verify`: measured values beside the specified ones.",
    ),
) -> None:
    """Write the data sheet of Figure B-1: product facts, EOL performance, special features."""
    chosen = output_format(output, format, FORMATS)
    inputs = (spec,) if results is None else (spec, results)
    check_writable(output, force, inputs=inputs)
    from ecssgyro.report.datasheet import datasheet_view
    from ecssgyro.report.html import render_html
    from ecssgyro.report.measured import measured_values
    from ecssgyro.report.pdf import render_pdf
    from ecssgyro.spec.loader import load_spec

    loaded = load_spec(spec)
    measured = None if results is None else measured_values(results, loaded.spec.document.id)
    view = datasheet_view(loaded, measured)
    if chosen == "html":
        write_output(output, render_html("datasheet.html.j2", view))
    else:
        write_output(output, render_pdf("datasheet.typ", view))
    announce_written(output)


def register(app: typer.Typer) -> None:
    app.command("datasheet")(datasheet)
