"""Only the CLI names flags: a lower layer names the setting, the command that ran its flag."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import pytest
import typer

from ecssgyro.cli.app import flags_of, main, name_the_flag
from ecssgyro.core.errors import RecordError


def test_a_command_names_its_own_flag(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    record = tmp_path / "r.csv"
    record.write_text("rate[deg/h]\n1\n2\n3\n")
    assert main(["noise", str(record)]) == 2
    err = capsys.readouterr().err
    assert "no sample rate was given" in err
    assert err.rstrip().endswith("give the sample rate; use --sample-rate)")


def test_a_flag_the_command_lacks_is_not_offered() -> None:
    """`verify` has no --time-is-reference: the hint stays in the domain's words."""
    error = RecordError(
        "no reference time", hint="declare the time column", setting="time_is_reference"
    )
    name_the_flag(error, frozenset({"--only", "--jobs", "-o", "--output"}))
    assert error.hint == "declare the time column"
    name_the_flag(error, frozenset({"--time-is-reference"}))
    assert error.hint == "declare the time column; use --time-is-reference"


def test_flags_are_read_from_defaults_and_annotations() -> None:

    import typer

    def command(
        record: Path = typer.Argument(...),
        sample_rate: Annotated[str | None, typer.Option("--sample-rate")] = None,
        out: Path = typer.Option(..., "-o", "--output"),
        quiet: bool = typer.Option(False),
    ) -> None:
        """A command with options declared both ways."""

    assert flags_of(command) == {"--sample-rate", "-o", "--output", "--quiet"}


def test_no_layer_below_the_cli_names_a_flag() -> None:
    """Hints and messages below `cli/` speak the domain (docstrings may name commands)."""
    import ast
    import re

    flag = re.compile(r"(?<![\w-])--[a-z][a-z-]+")
    package = Path(__file__).resolve().parents[2] / "ecssgyro"
    offenders = []
    for path in package.rglob("*.py"):
        if "cli" in path.relative_to(package).parts:
            continue
        tree = ast.parse(path.read_text())
        docstrings = {
            id(node.body[0].value)
            for node in ast.walk(tree)
            if isinstance(node, ast.Module | ast.ClassDef | ast.FunctionDef)
            and node.body
            and isinstance(node.body[0], ast.Expr)
            and isinstance(node.body[0].value, ast.Constant)
        }
        for node in ast.walk(tree):
            if (
                isinstance(node, ast.Constant)
                and isinstance(node.value, str)
                and id(node) not in docstrings
                and flag.search(node.value)
            ):
                offenders.append(f"{path.relative_to(package)}:{node.lineno}: {node.value[:60]}")
    assert offenders == []
