"""`ecssgyro init -o FILE`: start a spec with every customer item present and TBS."""

from __future__ import annotations

from pathlib import Path

import typer

from ecssgyro.cli._output import STDOUT, check_writable, write_output
from ecssgyro.core.errors import UsageError


def init(
    output: Path = typer.Option(
        ..., "-o", "--output", help="The spec file to write; - for stdout."
    ),
    preset: str = typer.Option("blank", "--preset", help="blank, fog-geo or mems-leo."),
    force: bool = typer.Option(False, "--force", help="Overwrite an existing file."),
) -> None:
    """Write a new spec: blank (every customer item TBS) or one of the example specs."""
    from ecssgyro.spec.draft import PRESETS, draft_text

    if preset not in PRESETS:
        choices = ", ".join(f"{name} ({what})" for name, what in PRESETS.items())
        raise UsageError(f"unknown preset '{preset}'", hint=f"use one of: {choices}")
    check_writable(output, force)
    text = draft_text(preset, Path("draft.yaml") if output == STDOUT else output)
    write_output(output, text, replace=force)
    if output != STDOUT:
        typer.echo(f"wrote {output} ({PRESETS[preset]}); next: ecssgyro check {output}")


def register(app: typer.Typer) -> None:
    app.command("init")(init)
