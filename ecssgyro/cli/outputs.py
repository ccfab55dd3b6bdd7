"""Checks before a command writes a file: the folder exists, and nothing is replaced unasked."""

from __future__ import annotations

from pathlib import Path

from ecssgyro.errors import UsageError


def check_output(output: Path, *, overwrite: bool) -> None:
    """Raise a UsageError when `output` cannot be written, or exists and `overwrite` is False."""
    if output.exists() and not overwrite:
        raise UsageError(f"{output} exists; not overwriting it", hint="add --force to replace it")
    if output.is_dir():
        raise UsageError(f"{output} is a folder", hint="give a file name")
    if not output.parent.is_dir():
        raise UsageError(f"folder {output.parent} does not exist", hint="create it first")
