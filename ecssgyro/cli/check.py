"""`ecssgyro check SPEC`: schema errors, gaps, inconsistencies and wording, at their lines."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Literal

import typer

from ecssgyro.spec.check import CheckResult, check_file

OutputFormat = Literal["text", "json"]


def check(
    spec: Path = typer.Argument(..., help="The spec YAML file to check."),
    format: str = typer.Option("text", "--format", help="text or json."),
) -> None:
    """Check a procurement spec against ECSS-E-ST-60-21C; exit 1 when there is an error."""
    if format not in ("text", "json"):
        raise typer.BadParameter("use text or json", param_hint="--format")
    result = check_file(spec)
    if format == "json":
        typer.echo(json.dumps(as_json(result), indent=2))
    else:
        for finding in result.findings:
            typer.echo(str(finding))
        typer.echo(summary_line(result))
    raise typer.Exit(0 if result.ok else 1)


def summary_line(result: CheckResult) -> str:
    counts = {s: result.count(s) for s in ("error", "warning", "info")}
    words = ", ".join(f"{n} {s}{'s' if n != 1 else ''}" for s, n in counts.items())
    verdict = "ok" if result.ok else "not ok"
    requirements = len(result.spec.requirements) if result.spec is not None else 0
    return f"{result.path}: {verdict}: {words} ({requirements} requirements)"


def as_json(result: CheckResult) -> dict[str, object]:
    by_code: dict[str, int] = {}
    for finding in result.findings:
        by_code[finding.code] = by_code.get(finding.code, 0) + 1
    return {
        "findings": [finding.as_json() for finding in result.findings],
        "summary": {
            "file": str(result.path),
            "ok": result.ok,
            "errors": result.count("error"),
            "warnings": result.count("warning"),
            "infos": result.count("info"),
            "requirements": len(result.spec.requirements) if result.spec is not None else 0,
            "by_code": dict(sorted(by_code.items())),
        },
    }


def register(app: typer.Typer) -> None:
    app.command("check")(check)
