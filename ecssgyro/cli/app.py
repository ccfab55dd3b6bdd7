"""The `ecssgyro` command: one typer app, one module per command, all of them thin.

Every command raises `EcssGyroError` on bad input; `main` turns it into one line on stderr
and the error's exit code (2 for unusable input). ``--debug`` shows the traceback instead.
"""

from __future__ import annotations

import functools
import sys
from collections.abc import Callable
from typing import Any

import typer

from ecssgyro import __version__
from ecssgyro.errors import EcssGyroError

app = typer.Typer(
    name="ecssgyro",
    help="ECSS-E-ST-60-21C gyro specifications: check, verify, report.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)

_state = {"debug": False}


def _version(value: bool) -> None:
    if value:
        typer.echo(f"ecssgyro {__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    debug: bool = typer.Option(False, "--debug", help="Show the traceback of an error."),
    version: bool = typer.Option(
        False, "--version", callback=_version, is_eager=True, help="Print the version."
    ),
) -> None:
    _state["debug"] = debug


def _register() -> None:
    """Attach each command module; a module exposes `register(app)`."""
    from ecssgyro.cli import commands

    if app.registered_commands:
        return
    for module in commands.MODULES:
        module.register(app)
    for command in app.registered_commands:
        if command.callback is not None:
            command.callback = _exit_code_from_return(command.callback)
    for group in app.registered_groups:
        sub_app = group.typer_instance
        if sub_app is not None:
            for command in sub_app.registered_commands:
                if command.callback is not None:
                    command.callback = _exit_code_from_return(command.callback)


def _exit_code_from_return(callback: Callable[..., Any]) -> Callable[..., Any]:
    """Let a command return its exit code (1 for findings) instead of raising typer.Exit."""

    @functools.wraps(callback)
    def run(*args: Any, **kwargs: Any) -> Any:
        code = callback(*args, **kwargs)
        if isinstance(code, int) and code != 0:
            raise typer.Exit(code)
        return code

    return run


def main(argv: list[str] | None = None) -> int:
    """Entry point of the console script; returns the exit code."""
    _register()
    try:
        app(args=argv, prog_name="ecssgyro")
    except SystemExit as done:
        return done.code if isinstance(done.code, int) else (0 if done.code is None else 2)
    except EcssGyroError as error:
        if _state["debug"]:
            raise
        typer.echo(f"error: {error}", err=True)
        return error.exit_code
    return 0


if __name__ == "__main__":
    sys.exit(main())
