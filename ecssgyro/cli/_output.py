"""The one rule for files a command writes: never replace an existing file unless asked,
never one of the command's inputs, and always all at once (`core.files.write_atomically`)."""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

from ecssgyro.core.errors import UsageError
from ecssgyro.core.files import check_target, same_file


def check_writable(path: Path, force: bool, *, inputs: Iterable[Path] = ()) -> None:
    """Refuse to overwrite without --force, and never overwrite one of the command's inputs
    (the same path, a symbolic link or a hard link to it)."""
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
