"""`ecssgyro fmm-doc MODEL.yaml -o FILE`: the Annex A FMM description, HTML or PDF."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ecssgyro.cli._output import announce_written, check_writable, write_output
from ecssgyro.core.errors import UsageError


def fmm_doc(
    model: Annotated[Path, typer.Argument(help="The FMM model YAML.")],
    output: Annotated[
        Path, typer.Option("-o", "--output", help="The file to write; - for stdout.")
    ],
    format: Annotated[
        str | None, typer.Option("--format", help="html or pdf; by default the suffix decides.")
    ] = None,
    profile: Annotated[
        Path | None,
        typer.Option(
            "--profile",
            "-p",
            help="Input profile of the expected outputs; default: one hour static.",
        ),
    ] = None,
    seed: Annotated[int, typer.Option("--seed", help="Seed of the simulated unit.")] = 1,
    document_id: Annotated[
        str | None, typer.Option("--document-id", help="Document id; default FMM-<model name>.")
    ] = None,
    issue: Annotated[str, typer.Option("--issue", help="Document issue.")] = "1",
    validation: Annotated[
        Path | None,
        typer.Option("--validation", help="The JSON of validate-model: the validation status."),
    ] = None,
    force: Annotated[bool, typer.Option("--force", help="Overwrite an existing file.")] = False,
) -> None:
    """Describe an FMM as the DRD of Annex A asks, with its expected outputs simulated."""
    from ecssgyro.io.formats import FMM_DESCRIPTION

    chosen = FMM_DESCRIPTION.choose(format, output)
    if seed < 0:
        raise UsageError(f"--seed {seed}: the seed is a non-negative integer")
    inputs = (model, *(p for p in (profile, validation) if p is not None))
    check_writable(output, force, inputs=inputs)
    from ecssgyro.report.fmm_doc import fmm_doc_view
    from ecssgyro.sim.run import load_gyro_model, load_profile
    from ecssgyro.validation.results import read_validation

    view = fmm_doc_view(
        load_gyro_model(model),
        model,
        profile=load_profile(profile) if profile is not None else None,
        profile_paths=(profile,) if profile is not None else (),
        seed=seed,
        document_id=document_id,
        issue=issue,
        validation=read_validation(validation) if validation is not None else None,
    )
    write_output(output, chosen.render(view), replace=force)
    announce_written(output)


def register(app: typer.Typer) -> None:
    app.command("fmm-doc")(fmm_doc)
