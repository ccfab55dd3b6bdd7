"""Read a spec and validate it: schema errors become findings at their file, line and column.

The YAML is read by `core.yaml`; pydantic's errors are walked back through the data to the
positions it recorded, with a did-you-mean for unknown keys, metrics and choices.
"""

from __future__ import annotations

import difflib
import re
import types
import typing
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ValidationError

from ecssgyro.core.errors import Location, SpecError
from ecssgyro.core.yaml import PathKey, SourceMap, YamlDocument, data_path, format_path, read_yaml
from ecssgyro.spec.findings import Finding
from ecssgyro.spec.model import REQUIREMENT_CLASSES, Spec
from ecssgyro.standard.metrics import METRICS_BY_NAME


@dataclass(frozen=True)
class LoadedSpec:
    """A validated spec and where its parts were written."""

    spec: Spec
    source: SourceMap
    path: Path


# --- validating ------------------------------------------------------------------------------


def validate_spec(document: YamlDocument) -> tuple[Spec | None, list[Finding]]:
    """Validate data against the spec model; schema errors become findings with positions."""
    data = document.data
    source = document.source
    if not isinstance(data, dict):
        where = source.where(())
        return None, [
            Finding(
                "error",
                "SCHEMA",
                "a spec is a YAML mapping with a 'document' section",
                hint="start from a draft spec, as the init command writes it",
                file=where.file,
                line=where.line,
                column=where.column,
            )
        ]
    try:
        return Spec.model_validate(data), []
    except ValidationError as errors:
        details = errors.errors()
        paths = [data_path(error["loc"], data) for error in details]
        crowded = {path for path in paths if paths.count(path) > 1}
        findings = [
            _finding_from_error(error, data, source)
            for error, path in zip(details, paths, strict=True)
            if not (_is_tbs_alternative(error) and (path in crowded or _not_text(error)))
        ]
        return None, _unique(findings)


def load_spec(path: Path | str) -> LoadedSpec:
    """Read and validate a spec, raising a SpecError on the first problem (for other commands)."""
    document = read_yaml(path)
    spec, findings = validate_spec(document)
    if spec is None:
        first = findings[0]
        more = (
            f" ({len(findings) - 1} more: run `ecssgyro check {path}`)" if len(findings) > 1 else ""
        )
        raise SpecError(
            first.message + more,
            where=Location(first.file or str(path), first.line, first.column),
            hint=first.hint,
        )
    return LoadedSpec(spec, document.source, Path(path))


def _is_tbs_alternative(error: Any) -> bool:
    """The 'or TBS' branch of a union, failing beside the branch the user meant."""
    expected = str(error.get("ctx", {}).get("expected", ""))
    return error["type"] == "literal_error" and expected == "'TBS'"


def _unique(findings: list[Finding]) -> list[Finding]:
    seen: set[tuple[Any, ...]] = set()
    result = []
    for finding in findings:
        key = (finding.line, finding.column, finding.message)
        if key not in seen:
            seen.add(key)
            result.append(finding)
    return result


_HINT = re.compile(r"^(.*) \(hint: (.*)\)$", re.S)


def _finding_from_error(error: Any, data: Any, source: SourceMap) -> Finding:
    path = data_path(error["loc"], data)
    kind = error["type"]
    message = str(error["msg"]).removeprefix("Value error, ")
    hint: str | None = None
    key_position = False
    if kind == "extra_forbidden":
        key = str(path[-1])
        allowed = _allowed_keys(path[:-1], data)
        close = difflib.get_close_matches(key, allowed, n=1, cutoff=0.6)
        message = f"unknown key '{key}'"
        hint = (
            f"did you mean '{close[0]}'?"
            if close
            else (f"allowed here: {', '.join(sorted(allowed))}" if allowed else "remove it")
        )
        key_position = True
    elif kind == "missing":
        name = str(path[-1])
        description = _field_description(path, data)
        message = f"missing '{name}'" + (f": {description}" if description else "")
        hint = f"add '{name}:' under {format_path(path[:-1])}"
    elif kind == "union_tag_invalid":
        tag = str(error.get("ctx", {}).get("tag", ""))
        close = difflib.get_close_matches(tag, list(METRICS_BY_NAME), n=1, cutoff=0.5)
        message = f"unknown metric '{tag}'"
        hint = f"did you mean '{close[0]}'?" if close else "the clauses command lists the metrics"
        path = (*path, "metric")
    elif kind == "union_tag_not_found":
        message = "requirement without 'metric'"
        hint = "add 'metric:', e.g. 'metric: bias.compensated' (the clauses command lists them)"
    elif kind == "literal_error":
        expected = re.findall(r"'([^']*)'", str(error.get("ctx", {}).get("expected", "")))
        given = error.get("input")
        close = difflib.get_close_matches(str(given), expected, n=1, cutoff=0.5)
        message = f"'{given}' is not one of {', '.join(expected)}"
        hint = f"did you mean '{close[0]}'?" if close else f"write one of: {', '.join(expected)}"
    else:
        match = _HINT.match(message)
        if match:
            message, hint = match.group(1), match.group(2)
    where = source.where(path, key=key_position) if key_position else source.where(path)
    if kind == "missing":
        where = (
            source.where(path[:-1], key=True)
            if path[:-1] in source.keys
            else source.where(path[:-1])
        )
    return Finding(
        "error",
        "SCHEMA",
        f"{format_path(path)}: {message}",
        hint=hint,
        file=where.file,
        line=where.line,
        column=where.column,
        path=format_path(path),
    )


def _inner_model(annotation: Any, node: Any) -> type[BaseModel] | None:
    """Find the BaseModel inside Optional[...], list[...], dict[str, ...] or a requirement union."""
    stack = [annotation]
    while stack:
        current = stack.pop()
        if isinstance(current, type) and issubclass(current, BaseModel):
            if current.__name__.endswith("Requirement") and isinstance(node, dict):
                return REQUIREMENT_CLASSES.get(str(node.get("metric")), current)
            return current
        origin = typing.get_origin(current)
        if origin is typing.Annotated:
            stack.append(typing.get_args(current)[0])
        elif origin in (typing.Union, types.UnionType, list, dict):
            args = typing.get_args(current)
            if any(
                isinstance(a, type) and a.__name__.endswith("Requirement") for a in args
            ) and isinstance(node, dict):
                return REQUIREMENT_CLASSES.get(str(node.get("metric")))
            stack.extend(args)
    return None


def _allowed_keys(path: PathKey, data: Any) -> list[str]:
    model = _model_for_mapping(path, data)
    if model is None:
        return []
    return [info.alias or name for name, info in model.model_fields.items()]


def _model_for_mapping(path: PathKey, data: Any) -> type[BaseModel] | None:
    """The model of the mapping at `path`, walking field annotations from Spec down."""
    model: type[BaseModel] | None = Spec
    node = data
    annotation: Any = None
    pending_container = False
    for part in path:
        if pending_container:
            # inside list[...] or dict[str, ...]: step into the item, keep the item model
            node = node[part] if isinstance(node, list | dict) and _has(node, part) else None  # type: ignore[index]
            pending_container = False
            model = _inner_model(annotation, node)
            continue
        if model is None:
            return None
        info = model.model_fields.get(str(part))
        if info is None:
            return None
        node = node.get(part) if isinstance(node, dict) else None
        annotation = info.annotation
        inner = _inner_model(annotation, node)
        origin_is_container = _is_container(annotation)
        if origin_is_container:
            pending_container = True
            model = None
        else:
            model = inner
    if pending_container:
        return None
    return model


def _has(container: Any, part: Any) -> bool:
    if isinstance(container, list):
        return isinstance(part, int) and 0 <= part < len(container)
    return part in container


def _is_container(annotation: Any) -> bool:
    stack = [annotation]
    while stack:
        current = stack.pop()
        origin = typing.get_origin(current)
        if origin in (list, dict):
            return True
        if origin in (typing.Union, types.UnionType, typing.Annotated):
            stack.extend(
                typing.get_args(current)[:1]
                if origin is typing.Annotated
                else typing.get_args(current)
            )
    return False


def _field_description(path: PathKey, data: Any) -> str | None:
    model = _model_for_mapping(path[:-1], data)
    if model is None:
        return None
    info = model.model_fields.get(str(path[-1]))
    return info.description if info else None


def _not_text(error: Any) -> bool:
    return not isinstance(error.get("input"), str)
