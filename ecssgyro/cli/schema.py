"""`ecssgyro schema`: write the JSON Schemas editors use to complete and validate YAML."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import typer

from ecssgyro.core.errors import UsageError
from ecssgyro.core.files import write_atomically
from ecssgyro.core.jsonschema import finish, render


def schema_makers() -> dict[str, Callable[[], dict[str, Any]]]:
    """File name -> schema maker; one entry per file format the tool reads or writes."""
    from ecssgyro.sim import schema as sim_schema
    from ecssgyro.spec.candidates import SCHEMA_FILE, CandidateSheet
    from ecssgyro.spec.compliance_statement import SCHEMA as SOC_SCHEMA
    from ecssgyro.spec.compliance_statement import StatementOfCompliance
    from ecssgyro.spec.deviations import SCHEMA as DEVIATIONS_SCHEMA
    from ecssgyro.spec.deviations import DeviationRegister
    from ecssgyro.spec.model import Spec
    from ecssgyro.verify.results import Results

    return {
        "spec.schema.json": lambda: finish(
            Spec.model_json_schema(by_alias=True), "ecssgyro procurement spec (ECSS-E-ST-60-21C)"
        ),
        "results.schema.json": lambda: finish(
            Results.model_json_schema(), "ecssgyro verification results"
        ),
        SOC_SCHEMA: lambda: finish(
            StatementOfCompliance.model_json_schema(), "ecssgyro statement of compliance"
        ),
        DEVIATIONS_SCHEMA: lambda: finish(
            DeviationRegister.model_json_schema(), "ecssgyro deviation and waiver register"
        ),
        SCHEMA_FILE: lambda: finish(
            CandidateSheet.model_json_schema(), "ecssgyro candidate data sheet (Annex B)"
        ),
        **sim_schema.schemas(),
    }


def schema(
    directory: Path = typer.Option(Path("schemas"), "-o", "--output", help="Directory to write."),
    force: bool = typer.Option(False, "--force", help="Replace schema files that differ."),
) -> None:
    """Write the JSON Schemas (spec, ...) into a directory, `schemas/` by default."""
    if directory.exists() and not directory.is_dir():
        raise UsageError(f"{directory} is a file, not a folder", hint="give -o a folder")
    texts = {directory / name: render(make()) for name, make in schema_makers().items()}
    stale = [t for t, text in texts.items() if t.exists() and t.read_bytes() != text.encode()]
    if stale and not force:
        raise UsageError(
            f"{stale[0]} exists with other content; not overwriting it"
            + (f" (and {len(stale) - 1} more)" if len(stale) > 1 else ""),
            hint="add --force to replace the schema files, or choose another -o folder",
        )
    try:
        directory.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise UsageError(f"cannot create folder {directory}: {error.strerror}") from None
    for target, text in texts.items():
        if target.exists() and target.read_bytes() == text.encode():
            typer.echo(f"unchanged {target}")
            continue
        write_atomically(target, text, replace=True)
        typer.echo(f"wrote {target}")


def register(app: typer.Typer) -> None:
    app.command("schema")(schema)
