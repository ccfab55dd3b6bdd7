"""YAML in, pydantic model out, with every error pointing at file:line:column.

Reading goes through the spec package's guarded reader (`ecssgyro.spec.loader.read_yaml`:
size, depth and alias-expansion limits, and a source map of every value's position); this
module only maps the first validation error of an FMM model, profile or campaign back to
the position where the offending value was written.
"""

from __future__ import annotations

import difflib
import re
from pathlib import Path
from typing import Any, TypeVar

import pydantic

from ecssgyro.errors import SpecError
from ecssgyro.spec.loader import format_path, read_yaml

ModelT = TypeVar("ModelT", bound=pydantic.BaseModel)

_HINT = re.compile(r"^(.*) \(hint: (.*)\)$", re.S)


def _data_path(loc: tuple[Any, ...], data: Any) -> tuple[str | int, ...]:
    """Pydantic's error location as a path in the data, without union tags."""
    path: list[str | int] = []
    node = data
    for position, part in enumerate(loc):
        last = position == len(loc) - 1
        if (isinstance(node, dict) and part in node) or (
            isinstance(node, list) and isinstance(part, int) and 0 <= part < len(node)
        ):
            path.append(part)
            node = node[part]
        elif isinstance(node, dict) and not last:
            continue  # a discriminator tag or a union member's name
        else:
            path.append(part)
            node = None
    return tuple(path)


def load_model(path: str | Path, model: type[ModelT]) -> ModelT:
    """Read a YAML file into `model`; every failure is a SpecError with file:line:column."""
    document = read_yaml(path)
    if not isinstance(document.data, dict):
        raise SpecError(
            f"expected a YAML mapping for {model.__name__}",
            where=document.source.where(()),
            hint="see the examples in specs/fmm/",
        )
    try:
        return model.model_validate(document.data)
    except pydantic.ValidationError as exc:
        detail = exc.errors(include_url=False)[0]
        data_path = _data_path(tuple(detail["loc"]), document.data)
        message = str(detail["msg"]).removeprefix("Value error, ")
        hint = None
        split = _HINT.match(message)
        if split:
            message, hint = split.group(1), split.group(2)
        context = detail.get("ctx") or {}
        if detail["type"] == "union_tag_invalid":
            message = f"unknown {context.get('discriminator', 'kind')} '{context.get('tag')}'"
            hint = f"write one of: {context.get('expected_tags')}"
            where = document.source.where(data_path)
        elif detail["type"] == "literal_error":
            expected = re.findall(r"'([^']*)'", str(context.get("expected", "")))
            close = difflib.get_close_matches(str(detail.get("input")), expected, n=1)
            message = f"'{detail.get('input')}' is not one of {', '.join(expected)}"
            hint = f"did you mean '{close[0]}'?" if close else None
            where = document.source.where(data_path)
        elif detail["type"] == "extra_forbidden":
            message = f"unknown key '{data_path[-1]}'"
            hint = "check its spelling against the JSON Schema (ecssgyro.sim.schema)"
            where = document.source.where(data_path, key=True)
        elif detail["type"] == "missing":
            message = f"missing '{data_path[-1]}'"
            where = document.source.where(data_path[:-1], key=True)
        else:
            where = document.source.where(data_path)
        raise SpecError(f"{format_path(data_path)}: {message}", where=where, hint=hint) from None
