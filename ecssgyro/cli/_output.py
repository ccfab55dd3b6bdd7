"""The one rule for files a command writes: never replace an existing file unless asked,
never one of the command's inputs, and always all at once (`core.files.write_atomically`);
``-`` is standard output."""

from __future__ import annotations

import sys
from collections.abc import Iterable
from pathlib import Path

import typer

from ecssgyro.core.errors import UsageError
from ecssgyro.core.files import check_target, same_file, write_atomically

#: The file name that means standard output, as in most command-line tools.
STDOUT = Path("-")


def check_writable(path: Path, force: bool, *, inputs: Iterable[Path] = ()) -> None:
    """Refuse to overwrite without --force, and never overwrite one of the command's inputs
    (the same path, a symbolic link or a hard link to it)."""
    if path == STDOUT:
        return
    for source in inputs:
        if path.exists() and source.exists() and same_file(path, source):
            raise UsageError(
                f"{path} is also an input of this command ({source}); not overwriting it",
                hint="write the output to another file",
            )
    if path.exists() and not path.is_dir() and not force:
        raise UsageError(
            f"{path} exists; not overwriting it",
            hint="choose another file, or add --force to replace it",
        )
    check_target(path, replace=True)


def write_output(path: Path, content: str | bytes, *, replace: bool) -> None:
    """Write a command's result to `path` all at once, or to standard output for ``-``."""
    if path != STDOUT:
        write_atomically(path, content, replace=replace)
    elif isinstance(content, bytes):
        sys.stdout.flush()
        sys.stdout.buffer.write(content)
        sys.stdout.buffer.flush()
    else:
        sys.stdout.write(content)
        sys.stdout.flush()


def say(text: str, output: Path) -> None:
    """A message about the run: on stderr while stdout carries the output itself."""
    typer.echo(text, err=output == STDOUT)


def announce_written(output: Path, detail: str = "") -> None:
    """'wrote FILE (detail)'; nothing when the output went to stdout, which shows itself."""
    if output != STDOUT:
        typer.echo(f"wrote {output}" + (f" ({detail})" if detail else ""))
