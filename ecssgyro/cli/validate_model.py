"""`ecssgyro validate-model MODEL.yaml CAMPAIGN.yaml -o FILE`: the FMM against test data."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ecssgyro.cli._output import announce_written, check_writable, say, write_output
from ecssgyro.core.errors import UsageError


def validate_model(
    model: Annotated[Path, typer.Argument(help="The FMM model YAML.")],
    campaign: Annotated[Path, typer.Argument(help="The campaign YAML of the measured records.")],
    output: Annotated[
        Path, typer.Option("-o", "--output", help="The file to write (json or html); - for stdout.")
    ],
    format: Annotated[
        str | None, typer.Option("--format", help="json or html; by default the suffix decides.")
    ] = None,
    level: Annotated[
        float | None,
        typer.Option("--level", help="Two-sided confidence level of the agreement, e.g. 0.9973."),
    ] = None,
    spec: Annotated[
        Path | None,
        typer.Option("--spec", help="Take the level from this spec's defaults (5.1.1)."),
    ] = None,
    force: Annotated[bool, typer.Option("--force", help="Overwrite an existing file.")] = False,
) -> None:
    """Compare the model's noise terms and bias with a campaign's static records (5.5c, 5.5i)."""
    from ecssgyro.io.formats import VALIDATION

    chosen = VALIDATION.choose(format, output)
    if level is not None and spec is not None:
        raise UsageError("--level and --spec both set the level: give one of them")
    check_writable(output, force, inputs=(model, campaign) + ((spec,) if spec else ()))
    if spec is not None:
        level = _spec_level(spec)
    assumed = level is None
    if level is None:
        level = 0.9973
    if not 0.0 < level < 1.0:
        raise UsageError(f"--level {level}: the level is a fraction between 0 and 1, e.g. 0.95")
    from ecssgyro.sim.run import load_gyro_model
    from ecssgyro.validation.model_check import validate_model as run

    validation = run(load_gyro_model(model), campaign, level)
    if assumed:
        say("no --level or --spec: agreement judged at 99.73 % (3 sigma)", output)
    write_output(output, chosen.render(validation), replace=force)
    disagreeing = ", ".join(validation.disagreeing)
    announce_written(output, f"{validation.status}" + (f": {disagreeing}" if disagreeing else ""))


def _spec_level(spec: Path) -> float:
    from ecssgyro.spec.loader import load_spec

    value = load_spec(spec).spec.defaults.confidence_level
    if not isinstance(value, float):
        raise UsageError(
            f"{spec}: the spec's defaults give no confidence level (5.1.1)",
            hint="set defaults.confidence_level in the spec, or give --level",
        )
    return value


def register(app: typer.Typer) -> None:
    app.command("validate-model")(validate_model)
