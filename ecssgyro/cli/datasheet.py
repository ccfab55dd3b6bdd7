"""`ecssgyro datasheet SPEC -o FILE`: the Annex B data sheet of the spec's product, HTML or PDF."""

from __future__ import annotations

from pathlib import Path

import typer

from ecssgyro.cli._output import announce_written, check_writable, write_output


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
    from ecssgyro.io.formats import DATASHEET
    from ecssgyro.report.datasheet import datasheet_view
    from ecssgyro.report.measured import measured_values
    from ecssgyro.spec.loader import load_spec

    chosen = DATASHEET.choose(format, output)
    inputs = (spec,) if results is None else (spec, results)
    check_writable(output, force, inputs=inputs)
    loaded = load_spec(spec)
    found = None if results is None else measured_values(results, loaded.spec.document.id)
    view = datasheet_view(
        loaded,
        found.values if found else None,
        banners=found.banners if found else (),
    )
    write_output(output, chosen.render(view), replace=force)
    announce_written(output)


def register(app: typer.Typer) -> None:
    app.command("datasheet")(datasheet)
