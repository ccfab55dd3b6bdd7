"""`ecssgyro diff OLD.yaml NEW.yaml [--results results.json]`: two issues of a spec compared."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from ecssgyro.cli._output import STDOUT, announce_written, check_writable, write_output

if TYPE_CHECKING:
    from ecssgyro.verify.results import Results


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
    changes = diff_specs(before, after)
    verdicts = None if results is None else read_results(results)
    view = diff_view(
        changes,
        old,
        new,
        old_sha256=sha256_of(old),
        new_sha256=sha256_of(new),
        results=verdicts,
        results_path=results,
        verify_command=_verify_again(new, changes.to_verify(), verdicts, after.spec.document.issue),
    )
    write_output(output, chosen.render(view), replace=force)
    announce_written(output)


def _verify_again(spec: Path, ids: tuple[str, ...], results: Results | None, issue: str) -> str:
    """The `verify` command line for the ids to verify again, on the campaign of the results
    (`--only` takes ids of the spec verified: the new issue's)."""
    if results is None or not ids:
        return ""
    only = " ".join(f"--only {rid}" for rid in ids)
    return f"ecssgyro verify {spec} {results.campaign.path} {only} -o results-{issue}.json"


def register(app: typer.Typer) -> None:
    app.command("diff")(diff)
