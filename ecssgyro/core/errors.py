"""The error tree: every error says where it happened and how to fix it.

The CLI prints an `EcssGyroError` as one line,
``error: specs/x.yaml:42:7: <what> (hint: <fix>)``, and exits with `exit_code`. An error
that a setting of the call fixes names that setting (`setting`, e.g. ``sample_rate``); the
CLI turns it into the flag of the command that ran, so no layer below it names a flag.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Location:
    """A place in a user's file; line and column are 1-based."""

    file: str
    line: int | None = None
    column: int | None = None

    def __str__(self) -> str:
        parts = [self.file]
        if self.line is not None:
            parts.append(str(self.line))
            if self.column is not None:
                parts.append(str(self.column))
        return ":".join(parts)


class EcssGyroError(Exception):
    """Base of every error ecssgyro raises on bad input."""

    exit_code = 2

    def __init__(
        self,
        message: str,
        *,
        where: Location | None = None,
        hint: str | None = None,
        setting: str | None = None,
    ):
        super().__init__(message)
        self.message = message
        self.where = where
        self.hint = hint
        self.setting = setting

    def __str__(self) -> str:
        text = f"{self.where}: {self.message}" if self.where else self.message
        text = f"{text} (hint: {self.hint})" if self.hint else text
        return shown_safely(text)


#: The longest error message shown; what a hostile file puts in one is cut here.
MAX_MESSAGE = 2000


def shown_safely(text: str) -> str:
    """A message as the terminal may show it: escaped, and cut at MAX_MESSAGE characters."""
    return printable(text[:MAX_MESSAGE]) + ("..." if len(text) > MAX_MESSAGE else "")


def printable(text: str) -> str:
    """Text safe on a terminal: control characters (escape sequences) shown escaped."""
    return "".join(c if c.isprintable() or c in "\n\t" else repr(c)[1:-1] for c in text)


def excerpt(text: object, limit: int = 40) -> str:
    """Text from a user's file quoted in a message: escaped, and at most `limit` characters,
    so a 20 MB column name or a line of a stranger's file is never echoed whole."""
    whole = str(text)
    shown = printable(whole[: limit + 1])
    if len(whole) > limit or len(shown) > limit:
        return f"'{shown[:limit]}...' ({len(whole)} characters)"
    return f"'{shown}'"


class UnitError(EcssGyroError):
    """A quantity without a unit, with an unknown unit or with the wrong dimension."""


class SpecError(EcssGyroError):
    """A procurement spec that cannot be read or does not match the model."""


class RecordError(EcssGyroError):
    """A test record that cannot be read or does not support the analysis asked for."""


class AnalysisError(EcssGyroError):
    """Data that cannot support the estimate asked for (too short, one rate only, ...)."""


class UsageError(EcssGyroError):
    """A command used in a way that cannot work (missing option, file exists, ...)."""


class OutputError(EcssGyroError):
    """A file or folder that cannot be written (exists, folder missing, disk full, ...)."""
