"""`ecssgyro export reqif SPEC -o FILE` and `ecssgyro import reqif FILE -o SPEC`.

ReqIF is how requirements travel to and from DOORS and Polarion; `export` and `import` are
sub-apps so that other formats can join them later (`export csv`, ...).
"""

from __future__ import annotations

from pathlib import Path

import typer

from ecssgyro.cli._output import STDOUT, announce_written, check_writable, write_output

export_app = typer.Typer(
    help="Export a spec to another tool's format.", no_args_is_help=True, rich_markup_mode=None
)
import_app = typer.Typer(
    help="Import a spec from another tool's format.", no_args_is_help=True, rich_markup_mode=None
)


@export_app.command("reqif")
def export_reqif_command(
    spec: Path = typer.Argument(..., help="The spec YAML file."),
    output: Path = typer.Option(
        ..., "-o", "--output", help="The .reqif file to write; - for stdout."
    ),
    results: Path | None = typer.Option(
        None, "--results", help="Results JSON of `ecssgyro verify`: fills ECSS.Verdict."
    ),
    force: bool = typer.Option(False, "--force", help="Overwrite an existing file."),
) -> None:
    """Write the spec's requirements as ReqIF 1.0 (stable identifiers between exports)."""
    check_writable(output, force, inputs=(spec,))
    from ecssgyro.io.reqif.export import export_reqif
    from ecssgyro.spec.loader import load_spec

    loaded = load_spec(spec)
    verdicts = None
    if results is not None:
        from ecssgyro.verify.results import read_results

        verdicts = {r.id: r.verdict for r in read_results(results).requirements}
    write_output(output, export_reqif(loaded.spec, verdicts), replace=force)
    announce_written(output, f"{len(loaded.spec.requirements)} requirements")


@import_app.command("reqif")
def import_reqif_command(
    reqif_file: Path = typer.Argument(..., help="The .reqif file (or .reqifz archive) to read."),
    output: Path = typer.Option(
        ..., "-o", "--output", help="The spec YAML file to write; - for stdout."
    ),
    force: bool = typer.Option(False, "--force", help="Overwrite an existing file."),
) -> None:
    """Write a spec skeleton (document and requirements) from a ReqIF file."""
    check_writable(output, force, inputs=(reqif_file,))
    from ecssgyro.io.reqif.importer import read_reqif, skeleton_yaml

    data = read_reqif(reqif_file)
    write_output(output, skeleton_yaml(data, reqif_file), replace=force)
    if output != STDOUT:
        count = len(data["requirements"])
        typer.echo(f"wrote {output} ({count} requirements); next: ecssgyro check {output}")


def register(app: typer.Typer) -> None:
    app.add_typer(export_app, name="export")
    app.add_typer(import_app, name="import")
