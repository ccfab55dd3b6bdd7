"""The `ecssgyro` command: one typer app, one module per command, all of them thin.

Every command raises `EcssGyroError` on bad input; `main` turns it into one line on stderr
and the error's exit code (2 for unusable input). ``--debug`` shows the traceback instead.
"""

from __future__ import annotations

import functools
import importlib
import inspect
import sys
import typing
from collections.abc import Callable
from typing import Any

import typer
from typer.models import OptionInfo

from ecssgyro.core.errors import EcssGyroError
from ecssgyro.core.version import __version__

app = typer.Typer(
    name="ecssgyro",
    help="ECSS-E-ST-60-21C gyro specifications: check, verify, report.",
    no_args_is_help=True,
    add_completion=True,
    pretty_exceptions_enable=False,
    context_settings={"help_option_names": ["-h", "--help"]},
    # Plain help: rich's formatter costs a quarter of a second to import on every --help.
    rich_markup_mode=None,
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


_registered: set[str] = set()


def _register(argv: list[str]) -> None:
    """Attach the module of the command in `argv`, or every module when none is named.

    A module exposes `register(app)`; each is attached once per process, and the commands
    keep the order of `commands.COMMANDS` in the help whatever order they came in.
    """
    from ecssgyro.cli.commands import COMMANDS

    named = next((word for word in argv if not word.startswith("-")), None)
    if named in COMMANDS:
        wanted = [COMMANDS[named]]
    elif named is None and "--version" in argv:
        wanted = []  # answered by the root callback before any command is looked up
    else:
        wanted = list(dict.fromkeys(COMMANDS.values()))  # the help lists them all
    for name in wanted:
        if name in _registered:
            continue
        importlib.import_module(f"ecssgyro.cli.{name}").register(app)
        _registered.add(name)
    infos = [*app.registered_commands]
    for group in app.registered_groups:
        if group.typer_instance is not None:
            infos += group.typer_instance.registered_commands
    for info in infos:
        if info.callback is not None and not hasattr(info.callback, "exit_code_wrapped"):
            info.callback = _exit_code_from_return(info.callback)
    order = list(COMMANDS)
    app.registered_commands.sort(key=lambda info: order.index(info.name or ""))
    app.registered_groups.sort(key=lambda info: order.index(info.name or ""))


def _exit_code_from_return(callback: Callable[..., Any]) -> Callable[..., Any]:
    """Let a command return its exit code (1 for findings) instead of raising typer.Exit."""

    @functools.wraps(callback)
    def run(*args: Any, **kwargs: Any) -> Any:
        try:
            code = callback(*args, **kwargs)
        except EcssGyroError as error:
            if error.setting is not None:  # read the flags only when an error needs one
                name_the_flag(error, flags_of(callback))
            raise
        if isinstance(code, int) and code != 0:
            raise typer.Exit(code)
        return code

    run.exit_code_wrapped = True  # type: ignore[attr-defined]
    return run


def flags_of(callback: Callable[..., Any]) -> frozenset[str]:
    """The option flags a command declares (``--sample-rate``, ``-o``), read from its
    signature: typer options as defaults or as `Annotated` metadata."""
    flags: set[str] = set()
    hints: dict[str, Any] = {}
    parameters = inspect.signature(callback).parameters.values()
    if any(isinstance(p.annotation, str) for p in parameters):  # postponed annotations
        try:
            hints = typing.get_type_hints(callback, include_extras=True)
        except NameError:  # a name imported for type checkers only: defaults still tell
            hints = {}
    for parameter in parameters:
        declared = [parameter.default, *getattr(parameter.annotation, "__metadata__", ())]
        declared += list(getattr(hints.get(parameter.name), "__metadata__", ()))
        for info in declared:
            if isinstance(info, OptionInfo):
                flags.update(info.param_decls or ("--" + parameter.name.replace("_", "-"),))
    return frozenset(flags)


def name_the_flag(error: EcssGyroError, flags: frozenset[str]) -> None:
    """Point the hint at the option of this command that sets what the error names.

    Lower layers name a setting in the domain's words (`sample_rate`); its flag is the same
    name in kebab case (`--sample-rate`), shown only when the command that ran has it."""
    if error.setting is None:
        return
    flag = "--" + error.setting.replace("_", "-")
    if flag not in flags:
        return
    error.hint = f"{error.hint}; use {flag}" if error.hint else f"set {flag}"


def main(argv: list[str] | None = None) -> int:
    """Entry point of the console script; returns the exit code."""
    _register(sys.argv[1:] if argv is None else argv)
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
