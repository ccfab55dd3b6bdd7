"""`ecssgyro schema`: write the JSON Schemas editors use to complete and validate YAML."""

from __future__ import annotations

from pathlib import Path

import typer

from ecssgyro.schemas import render, schema_makers


def schema(
    directory: Path = typer.Option(Path("schemas"), "-o", "--output", help="Directory to write."),
) -> None:
    """Write the JSON Schemas (spec, ...) into a directory, `schemas/` by default."""
    directory.mkdir(parents=True, exist_ok=True)
    for name, make in schema_makers().items():
        target = directory / name
        target.write_text(render(make()), encoding="utf-8")
        typer.echo(f"wrote {target}")


def register(app: typer.Typer) -> None:
    app.command("schema")(schema)
