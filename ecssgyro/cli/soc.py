"""`ecssgyro soc init SPEC -o soc.yaml`: a supplier's statement of compliance, every item open."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ecssgyro.cli._output import STDOUT, check_writable, write_output
from ecssgyro.core.errors import UsageError

soc_app = typer.Typer(
    name="soc",
    help="The supplier's statement of compliance against a spec.",
    no_args_is_help=True,
)


@soc_app.command("init")
def init(
    spec: Annotated[Path, typer.Argument(help="The procurement spec YAML answered.")],
    output: Annotated[
        Path, typer.Option("-o", "--output", help="The statement to write; - for stdout.")
    ],
    supplier: Annotated[
        str | None,
        typer.Option("--supplier", help="Supplier name; by default the spec's document.supplier."),
    ] = None,
    statement_id: Annotated[
        str | None, typer.Option("--id", help="Statement id; by default SOC-<spec id>.")
    ] = None,
    force: Annotated[bool, typer.Option("--force", help="Overwrite an existing file.")] = False,
) -> None:
    """Write a statement of compliance with every requirement and supplier clause open."""
    from ecssgyro.spec.loader import load_spec
    from ecssgyro.spec.statement_draft import statement_text

    check_writable(output, force, inputs=(spec,))
    loaded = load_spec(spec).spec
    name = supplier or loaded.document.supplier
    if not name:
        raise UsageError(
            f"{spec} names no supplier (document.supplier)",
            hint="give the supplier's name with --supplier",
        )
    target = Path("soc.yaml") if output == STDOUT else output
    text = statement_text(
        loaded, target, supplier=name, statement_id=statement_id or f"SOC-{loaded.document.id}"
    )
    write_output(output, text, replace=force)
    if output != STDOUT:
        typer.echo(f"wrote {output} (every item open); next: ecssgyro check {spec} --soc {output}")


def register(app: typer.Typer) -> None:
    app.add_typer(soc_app, name="soc")
