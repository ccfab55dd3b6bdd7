"""`ecssgyro schema`: write the JSON Schemas editors use to complete and validate YAML."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

import typer

from ecssgyro.spec.model import Spec


def schemas() -> dict[str, Callable[[], dict[str, Any]]]:
    """File name -> schema maker; one entry per file format the tool reads or writes."""
    from ecssgyro.sim import schema as sim_schema
    from ecssgyro.verify.results import Results

    return {
        "spec.schema.json": lambda: spec_schema(),
        "results.schema.json": lambda: _titled(Results.model_json_schema(), "results"),
        **sim_schema.schemas(),
    }


def _titled(schema: dict[str, Any], name: str) -> dict[str, Any]:
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["$id"] = f"https://ecssgyro.example/schemas/{name}.schema.json"
    return schema


def spec_schema() -> dict[str, Any]:
    schema = Spec.model_json_schema(by_alias=True)
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["$id"] = "https://ecssgyro.example/schemas/spec.schema.json"
    schema["title"] = "ecssgyro procurement spec (ECSS-E-ST-60-21C)"
    return schema


def render(schema: dict[str, Any]) -> str:
    return json.dumps(schema, indent=1, sort_keys=True, ensure_ascii=False) + "\n"


def schema(
    directory: Path = typer.Option(Path("schemas"), "-o", "--output", help="Directory to write."),
) -> None:
    """Write the JSON Schemas (spec, ...) into a directory, `schemas/` by default."""
    directory.mkdir(parents=True, exist_ok=True)
    for name, make in schemas().items():
        target = directory / name
        target.write_text(render(make()), encoding="utf-8")
        typer.echo(f"wrote {target}")


def register(app: typer.Typer) -> None:
    app.command("schema")(schema)
