"""The one rule for files a command writes: never replace an existing file unless asked."""

from __future__ import annotations

from pathlib import Path

from ecssgyro.core.errors import UsageError


def check_writable(path: Path, force: bool, *, inputs: tuple[Path, ...] = ()) -> None:
    """Refuse to overwrite without --force, and never overwrite one of the command's inputs."""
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
