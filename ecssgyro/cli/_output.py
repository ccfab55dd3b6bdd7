"""The rules for files a command writes: never replace one unless asked; ``-`` is stdout."""

from __future__ import annotations

import sys
from pathlib import Path

import typer

from ecssgyro.core.errors import UsageError

#: The file name that means standard output, as in most command-line tools.
STDOUT = Path("-")


def check_writable(path: Path, force: bool, *, inputs: tuple[Path, ...] = ()) -> None:
    """Refuse to overwrite without --force, and never overwrite one of the command's inputs."""
    if path == STDOUT:
        return
    for source in inputs:
        if path.exists() and source.exists() and path.resolve() == source.resolve():
            raise UsageError(
                f"{path} is also an input of this command; not overwriting it",
                hint="write the output to another file",
            )
    if path.exists() and not force:
        raise UsageError(
            f"{path} exists; not overwriting it",
            hint="choose another file, or add --force to replace it",
        )
    if not path.parent.exists():
        raise UsageError(f"folder {path.parent} does not exist", hint="create it first")


def write_output(path: Path, content: str | bytes) -> None:
    """Write a command's result to `path`, or to standard output when it is ``-``."""
    if path == STDOUT:
        if isinstance(content, bytes):
            sys.stdout.flush()
            sys.stdout.buffer.write(content)
            sys.stdout.buffer.flush()
        else:
            sys.stdout.write(content)
            sys.stdout.flush()
    elif isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content, encoding="utf-8")


def say(text: str, output: Path) -> None:
    """A message about the run: on stderr while stdout carries the output itself."""
    typer.echo(text, err=output == STDOUT)


def announce_written(output: Path, detail: str = "") -> None:
    """'wrote FILE (detail)'; nothing when the output went to stdout, which shows itself."""
    if output != STDOUT:
        typer.echo(f"wrote {output}" + (f" ({detail})" if detail else ""))
