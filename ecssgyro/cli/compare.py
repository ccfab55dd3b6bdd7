"""`ecssgyro compare SPEC.yaml A.yaml B.yaml ... -o FILE`: candidates' sheets against a spec."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ecssgyro.cli._output import announce_written, check_writable, say, write_output


def compare(
    spec: Annotated[Path, typer.Argument(help="The procurement spec YAML.")],
    candidates: Annotated[
        list[Path], typer.Argument(help="Candidate data sheets (YAML, Annex B structure).")
    ],
    output: Annotated[
        Path, typer.Option("-o", "--output", help="The file to write; - for stdout.")
    ],
    format: Annotated[
        str | None,
        typer.Option("--format", help="html or xlsx; by default the output file's suffix decides."),
    ] = None,
    force: Annotated[bool, typer.Option("--force", help="Overwrite an existing file.")] = False,
) -> None:
    """Every requirement against every candidate: meets, fails or unknown, with the figure and
    its margin, and the counts per candidate."""
    from ecssgyro.io.formats import CANDIDATES
    from ecssgyro.report.compare import comparison_view
    from ecssgyro.spec.candidates import load_candidate
    from ecssgyro.spec.compare import Candidate
    from ecssgyro.spec.compare import compare as compare_candidates
    from ecssgyro.spec.loader import load_spec

    chosen = CANDIDATES.choose(format, output)
    check_writable(output, force, inputs=(spec, *candidates))
    loaded = load_spec(spec)
    sheets = [Candidate(path, load_candidate(path)) for path in candidates]
    view = comparison_view(compare_candidates(loaded.spec, sheets))
    write_output(output, chosen.render(view), replace=force)
    for column in view.candidates:
        counts = ", ".join(f"{count} {words}" for words, _, count in column.counts)
        say(f"{column.name}: {counts}", output)
    announce_written(output)


def register(app: typer.Typer) -> None:
    app.command("compare")(compare)
