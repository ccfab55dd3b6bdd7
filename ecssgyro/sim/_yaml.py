"""YAML in, pydantic model out, with every error pointing at file:line:column.

PyYAML's composed node tree keeps the position of every mapping key and value; a pydantic
error's ``loc`` path is walked down that tree to find where the offending value was written.
This is private to the simulator until the spec package offers a shared loader.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any, TypeVar

import pydantic
import yaml

from ecssgyro.errors import EcssGyroError, Location, UnitError

ModelT = TypeVar("ModelT", bound=pydantic.BaseModel)


def _position(node: yaml.Node, loc: Sequence[int | str]) -> tuple[int, int]:
    """1-based line and column of the deepest node the loc path reaches."""
    for key in loc:
        child: yaml.Node | None = None
        if isinstance(node, yaml.MappingNode):
            for key_node, value_node in node.value:
                if isinstance(key_node, yaml.ScalarNode) and key_node.value == str(key):
                    child = value_node
                    break
        elif (
            isinstance(node, yaml.SequenceNode)
            and isinstance(key, int)
            and 0 <= key < len(node.value)
        ):
            child = node.value[key]
        if child is None:
            break
        node = child
    return node.start_mark.line + 1, node.start_mark.column + 1


def _first_message(
    error: pydantic.ValidationError,
) -> tuple[tuple[int | str, ...], str, str | None]:
    """The first error of a validation failure: its path, message and hint."""
    detail = error.errors(include_url=False)[0]
    loc = tuple(detail["loc"])
    context = detail.get("ctx") or {}
    inner = getattr(context.get("error"), "cause", None)
    path = ".".join(str(part) for part in loc)
    if isinstance(inner, EcssGyroError):
        return loc, f"{path}: {inner.message}" if path else inner.message, inner.hint
    message = str(detail["msg"]).removeprefix("Value error, ")
    hint = None
    if detail["type"] == "extra_forbidden":
        message = f"unknown field '{loc[-1]}'"
        hint = "check the spelling against the schema; every field is listed there"
    elif detail["type"] == "missing":
        message = f"missing field '{loc[-1]}'"
    return loc, f"{path}: {message}" if path else message, hint


def load_model(path: str | Path, model: type[ModelT], error: type[EcssGyroError]) -> ModelT:
    """Read a YAML file into `model`; every failure is an `error` with file:line:column."""
    file = Path(path)
    try:
        text = file.read_text(encoding="utf-8")
    except OSError as exc:
        raise error(f"cannot read {file}: {exc.strerror}", where=Location(str(file))) from None
    try:
        node = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark
        where = Location(str(file), mark.line + 1, mark.column + 1) if mark else Location(str(file))
        raise error(f"not valid YAML: {exc.problem}", where=where) from None
    if node is None:
        raise error(
            "the file is empty", where=Location(str(file)), hint="see the examples in specs/fmm/"
        )
    data: Any = yaml.SafeLoader(text).get_single_data()
    try:
        return model.model_validate(data)
    except pydantic.ValidationError as exc:
        loc, message, hint = _first_message(exc)
        line, column = _position(node, loc)
        raise error(message, where=Location(str(file), line, column), hint=hint) from None
    except UnitError as exc:  # raised outside pydantic's wrapping (should not happen)
        raise error(exc.message, where=Location(str(file)), hint=exc.hint) from None
