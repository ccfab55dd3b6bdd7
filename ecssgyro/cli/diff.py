"""`ecssgyro diff OLD.yaml NEW.yaml [--results results.json]`: two issues of a spec compared."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ecssgyro.cli._output import STDOUT, announce_written, check_writable, write_output


def diff(
    old: Annotated[Path, typer.Argument(help="The earlier issue of the spec (YAML).")],
    new: Annotated[Path, typer.Argument(help="The later issue of the spec (YAML).")],
    results: Annotated[
        Path | None,
        typer.Option(
            "--results",
            help="Results JSON of `ecssgyro verify` on the earlier issue: which verdicts the "
            "change invalidates.",
        ),
    ] = None,
    output: Annotated[
        Path, typer.Option("-o", "--output", help="The file to write; - (the default) for stdout.")
    ] = STDOUT,
    format: Annotated[
        str | None,
        typer.Option(
            "--format", help="text, json or html; by default the suffix decides (text on stdout)."
        ),
    ] = None,
    force: Annotated[bool, typer.Option("--force", help="Overwrite an existing file.")] = False,
) -> None:
    """Compare two issues of a spec: requirements added, removed and changed (limits tightened
    or relaxed), tailoring, clause coverage, and the requirements to verify again."""
    from ecssgyro.data.digest import sha256_of
    from ecssgyro.io.formats import SPEC_DIFF
    from ecssgyro.report.diff import diff_view
    from ecssgyro.spec.diff import diff_specs
    from ecssgyro.spec.loader import load_spec
    from ecssgyro.verify.results import read_results

    chosen = SPEC_DIFF.choose(format or ("text" if output == STDOUT else None), output)
    inputs = (old, new) if results is None else (old, new, results)
    check_writable(output, force, inputs=inputs)
    before, after = load_spec(old), load_spec(new)
    view = diff_view(
        diff_specs(before, after),
        old,
        new,
        old_sha256=sha256_of(old),
        new_sha256=sha256_of(new),
        results=None if results is None else read_results(results),
        results_path=results,
    )
    write_output(output, chosen.render(view), replace=force)
    announce_written(output)


def register(app: typer.Typer) -> None:
    app.command("diff")(diff)
