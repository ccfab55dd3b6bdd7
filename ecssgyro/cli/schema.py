"""`ecssgyro schema`: write the JSON Schemas editors use to complete and validate YAML."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import typer

from ecssgyro.core.jsonschema import finish, render


def schema_makers() -> dict[str, Callable[[], dict[str, Any]]]:
    """File name -> schema maker; one entry per file format the tool reads or writes."""
    from ecssgyro.sim import schema as sim_schema
    from ecssgyro.spec.model import Spec
    from ecssgyro.verify.results import Results

    return {
        "spec.schema.json": lambda: finish(
            Spec.model_json_schema(by_alias=True), "ecssgyro procurement spec (ECSS-E-ST-60-21C)"
        ),
        "results.schema.json": lambda: finish(
            Results.model_json_schema(), "ecssgyro verification results"
        ),
        **sim_schema.schemas(),
    }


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
