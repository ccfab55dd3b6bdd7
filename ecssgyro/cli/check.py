"""`ecssgyro check SPEC...`: schema errors, gaps, inconsistencies and wording, at their lines.

Several files and glob patterns (``'specs/**/*.yaml'``, expanded here as well, for shells and
CI steps that do not) are checked in one run; ``--format`` gives the findings as text, JSON,
SARIF or JUnit XML on standard output.
"""

from __future__ import annotations

import glob
from pathlib import Path

import typer

from ecssgyro.core.errors import EcssGyroError, UsageError
from ecssgyro.io.findings import FORMATS

_GLOB_CHARACTERS = set("*?[")


def expand(patterns: list[str]) -> list[Path]:
    """The files named or matched, in the order given, each once."""
    files: dict[Path, None] = {}
    for pattern in patterns:
        if _GLOB_CHARACTERS & set(pattern) and not Path(pattern).exists():
            matches = sorted(glob.glob(pattern, recursive=True))
            if not matches:
                raise UsageError(f"no file matches '{pattern}'", hint="check the pattern")
            files.update((Path(match), None) for match in matches)
        else:
            files[Path(pattern)] = None
    return list(files)


def check(
    specs: list[str] = typer.Argument(..., help="Spec YAML files or glob patterns."),
    format: str = typer.Option("text", "--format", help=f"{', '.join(FORMATS)}."),
    soc: Path | None = typer.Option(
        None,
        "--soc",
        help="A supplier's statement of compliance to check beside the spec (and the "
        "deviation register it names).",
    ),
) -> int:
    """Check procurement specs against ECSS-E-ST-60-21C, and a supplier's statement of
    compliance beside its spec; exit 1 when there is an error."""
    if format not in FORMATS:
        raise typer.BadParameter(f"use one of {', '.join(FORMATS)}", param_hint="--format")
    from ecssgyro.io.findings import render
    from ecssgyro.spec.check import CheckResult, check_file

    files = expand(specs)
    if soc is not None and len(files) != 1:
        raise UsageError(
            f"--soc answers one spec, and {len(files)} were given",
            hint="check the statement beside the one spec it answers",
        )
    results: list[CheckResult] = []
    unreadable: list[EcssGyroError] = []
    for path in files:
        try:
            results.append(check_file(path))
        except EcssGyroError as error:
            if len(files) == 1:
                raise
            unreadable.append(error)
            typer.echo(f"error: {error}", err=True)
    if soc is not None and results:
        from ecssgyro.spec.statement_check import check_statement_file

        results.extend(check_statement_file(results[0], soc))
    if results:
        typer.echo(render(results, format), nl=False)
    if unreadable:
        return 2
    return 0 if all(result.ok for result in results) else 1


def register(app: typer.Typer) -> None:
    app.command("check")(check)
