"""Read YAML safely and keep where every value was written.

PyYAML's safe loader alone would accept an alias bomb (a few lines expanding to billions of
nodes), recurse until it crashes on deep nesting, and forget line numbers. Here the event
stream is scanned first (depth, size), the node graph is sized with aliases counted as often
as they expand, and the Python data is built from the nodes with a position for every key
and value, so that every schema error names file, line and column. Every YAML input (spec,
campaign, FMM model, profile, filter) is read here.
"""

from __future__ import annotations

import difflib
import re
import types
import typing
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TypeVar

import yaml
from pydantic import BaseModel, ValidationError

from ecssgyro.core.errors import Location, SpecError

MAX_BYTES = 5_000_000
MAX_DEPTH = 40
MAX_NODES = 200_000

PathKey = tuple[str | int, ...]


@dataclass
class SourceMap:
    """Where each value (and each mapping key) of a YAML document was written."""

    file: str
    values: dict[PathKey, tuple[int, int]] = field(default_factory=dict)
    keys: dict[PathKey, tuple[int, int]] = field(default_factory=dict)

    def where(self, path: PathKey, *, key: bool = False) -> Location:
        """The location of `path`, or of its nearest written parent."""
        table = self.keys if key else self.values
        probe = tuple(path)
        while probe:
            if probe in table:
                line, column = table[probe]
                return Location(self.file, line, column)
            if not key and probe in self.keys:
                line, column = self.keys[probe]
                return Location(self.file, line, column)
            probe = probe[:-1]
        line, column = self.values.get((), (1, 1))
        return Location(self.file, line, column)


@dataclass(frozen=True)
class YamlDocument:
    """Plain data read from YAML together with its source map."""

    data: Any
    source: SourceMap


def literal_choices(expected: str) -> list[str]:
    """The allowed values pydantic lists for a Literal: "'a', 'b' or 'c'" or "1 or 2"."""
    found = re.findall(r"'([^']*)'|([^\s,']+)", expected)
    return [quoted or bare for quoted, bare in found if (quoted or bare) != "or"]


def format_path(path: PathKey) -> str:
    """('requirements', 3, 'limit') -> 'requirements[3].limit'."""
    text = ""
    for part in path:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text or "(document)"


# --- reading ---------------------------------------------------------------------------------


def read_yaml(path: Path | str) -> YamlDocument:
    """Read one YAML document defensively; a SpecError says what is wrong and where."""
    path = Path(path)
    name = str(path)
    try:
        with path.open("rb") as handle:
            raw = handle.read(MAX_BYTES + 1)  # bounded: /dev/zero or a huge file stops here
    except FileNotFoundError:
        raise SpecError(f"no such file: {name}", hint="check the path") from None
    except IsADirectoryError:
        raise SpecError(
            f"{name} is a directory, not a YAML file", hint="give the spec file"
        ) from None
    except OSError as error:
        raise SpecError(
            f"cannot read {name}: {error.strerror}", hint="check the permissions"
        ) from None
    return parse_yaml(raw, name)


def parse_yaml(raw: bytes | str, name: str = "<string>") -> YamlDocument:
    """Parse YAML text (bytes or str) into data and a source map."""
    if len(raw) > MAX_BYTES:
        raise SpecError(
            f"{name} is larger than the limit: an input file is at most {MAX_BYTES} bytes",
            where=Location(name),
            hint="split the file or remove embedded data",
        )
    if isinstance(raw, bytes):
        if b"\x00" in raw:
            offset = raw.index(b"\x00")
            line = raw.count(b"\n", 0, offset) + 1
            raise SpecError(
                "binary data (a NUL byte) in a YAML file",
                where=Location(name, line),
                hint="give a text YAML file",
            )
        try:
            text = raw.decode("utf-8-sig")
        except UnicodeDecodeError as error:
            line = raw.count(b"\n", 0, error.start) + 1
            raise SpecError(
                f"not UTF-8 text (byte 0x{raw[error.start]:02x})",
                where=Location(name, line),
                hint="save the file as UTF-8",
            ) from None
    else:
        text = raw
    try:
        _check_shape(text, name)
        loader = yaml.SafeLoader(text)
        try:
            node = loader.get_single_node()
        finally:
            loader.dispose()
    except yaml.MarkedYAMLError as error:
        mark = error.problem_mark or error.context_mark
        where = Location(name, mark.line + 1, mark.column + 1) if mark else Location(name)
        problem = error.problem or error.context or "invalid YAML"
        raise SpecError(
            f"YAML syntax: {problem}",
            where=where,
            hint="check indentation, colons and quotes on this line",
        ) from None
    except yaml.YAMLError as error:
        raise SpecError(
            f"YAML: {error}", where=Location(name), hint="check the file is YAML"
        ) from None
    except RecursionError:
        raise SpecError(
            "YAML nested too deeply",
            where=Location(name),
            hint=f"ecssgyro reads YAML nested at most {MAX_DEPTH} levels",
        ) from None
    source = SourceMap(name)
    if node is None:
        return YamlDocument(None, source)
    _check_expansion(node, name)
    builder = _Builder(source, name)
    data = builder.build(node, ())
    return YamlDocument(data, source)


def _check_shape(text: str, name: str) -> None:
    """Refuse deep nesting and too many values while scanning, before any recursive or
    slow code sees the document. The scan uses libyaml's parser when PyYAML has it (about
    thirty times faster); where libyaml stops on an error, PyYAML's own parser scans again,
    so the limits and the syntax message are the same either way."""
    try:
        _scan(text, name, _FAST_PARSER)
    except yaml.YAMLError:
        if _FAST_PARSER is yaml.SafeLoader:
            raise
        _scan(text, name, yaml.SafeLoader)


def _scan(text: str, name: str, loader: Any) -> None:
    depth = 0
    values = 0
    for event in yaml.parse(text, Loader=loader):
        if isinstance(event, yaml.CollectionStartEvent):
            depth += 1
            if depth > MAX_DEPTH:
                raise SpecError(
                    f"YAML nested more than {MAX_DEPTH} levels deep (the limit)",
                    where=_event_location(event, name),
                    hint="no ecssgyro file needs such nesting; check for runaway brackets",
                )
        elif isinstance(event, yaml.CollectionEndEvent):
            depth -= 1
        if isinstance(event, yaml.NodeEvent):
            values += 1
            if values > MAX_NODES:
                raise SpecError(
                    f"YAML holds more than {MAX_NODES} values (the limit)",
                    where=_event_location(event, name),
                    hint="an ecssgyro file lists requirements and settings, not data; put "
                    "long series in a record file",
                )


def _event_location(event: yaml.Event, name: str) -> Location:
    mark = event.start_mark
    return Location(name, mark.line + 1, mark.column + 1) if mark else Location(name)


_FAST_PARSER: Any = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def _check_expansion(root: yaml.Node, name: str) -> None:
    """Count nodes as the document expands (an alias counts its whole anchor each time)."""
    sizes: dict[int, int] = {}
    order: list[yaml.Node] = []
    stack: list[tuple[yaml.Node, bool]] = [(root, False)]
    visiting: set[int] = set()
    while stack:
        node, done = stack.pop()
        key = id(node)
        if done:
            visiting.discard(key)
            total = 1 + sum(sizes[id(child)] for child in _children(node))
            sizes[key] = total
            if total > MAX_NODES:
                mark = node.start_mark
                raise SpecError(
                    f"YAML expands to more than {MAX_NODES} values (aliases of aliases?)",
                    where=Location(name, mark.line + 1, mark.column + 1),
                    hint="use fewer nested anchors and aliases",
                )
            order.append(node)
            continue
        if key in sizes:
            continue
        if key in visiting:
            mark = node.start_mark
            raise SpecError(
                "YAML alias refers to itself",
                where=Location(name, mark.line + 1, mark.column + 1),
                hint="remove the recursive alias",
            )
        visiting.add(key)
        stack.append((node, True))
        stack.extend((child, False) for child in _children(node) if id(child) not in sizes)


def _children(node: yaml.Node) -> list[yaml.Node]:
    if isinstance(node, yaml.SequenceNode):
        return list(node.value)
    if isinstance(node, yaml.MappingNode):
        return [part for pair in node.value for part in pair]
    return []


_PLAIN_TAGS = frozenset(
    f"tag:yaml.org,2002:{name}"
    for name in ("str", "int", "float", "bool", "null", "seq", "map", "timestamp", "merge")
)


class _Builder:
    """Turns composed nodes into dicts, lists and scalars, noting positions."""

    def __init__(self, source: SourceMap, name: str):
        self.source = source
        self.name = name
        self.constructor = yaml.SafeLoader("")

    def _where(self, node: yaml.Node) -> Location:
        return Location(self.name, node.start_mark.line + 1, node.start_mark.column + 1)

    def build(self, node: yaml.Node, path: PathKey) -> Any:
        self.source.values.setdefault(path, (node.start_mark.line + 1, node.start_mark.column + 1))
        if node.tag not in _PLAIN_TAGS:
            raise SpecError(
                f"YAML tag '{node.tag}' is not allowed here",
                where=self._where(node),
                hint="remove the tag: ecssgyro files hold plain text, numbers, lists and mappings",
            )
        if isinstance(node, yaml.ScalarNode):
            try:
                return self.constructor.construct_object(node, deep=True)
            except (ValueError, OverflowError, yaml.constructor.ConstructorError) as error:
                raise SpecError(
                    f"cannot read value '{node.value[:40]}': {error}",
                    where=self._where(node),
                    hint="quote it if it is text, or write a plain number",
                ) from None
        if isinstance(node, yaml.SequenceNode):
            return [self.build(child, (*path, i)) for i, child in enumerate(node.value)]
        if isinstance(node, yaml.MappingNode):
            result: dict[str, Any] = {}
            for key_node, value_node in node.value:
                if key_node.tag == "tag:yaml.org,2002:merge":
                    merged = self.build(value_node, path)
                    for item in merged if isinstance(merged, list) else [merged]:
                        if not isinstance(item, dict):
                            raise SpecError(
                                "'<<' merges a mapping",
                                where=self._where(value_node),
                                hint="merge an anchored mapping: <<: *name",
                            )
                        for k, v in item.items():
                            result.setdefault(k, v)
                    continue
                if not isinstance(key_node, yaml.ScalarNode):
                    raise SpecError(
                        "a mapping key is itself a list or mapping",
                        where=self._where(key_node),
                        hint="keys are plain names",
                    )
                key = str(self.build(key_node, (*path, "<key>")))
                if key in result:
                    raise SpecError(
                        f"duplicate key '{key}'",
                        where=self._where(key_node),
                        hint="each key appears once in a mapping; remove or rename one",
                    )
                child_path = (*path, key)
                self.source.keys[child_path] = (
                    key_node.start_mark.line + 1,
                    key_node.start_mark.column + 1,
                )
                result[key] = self.build(value_node, child_path)
            return result
        raise SpecError("unsupported YAML node", where=self._where(node), hint="use plain YAML")


def data_path(loc: tuple[Any, ...], data: Any) -> PathKey:
    """Follow pydantic's error location through the data, dropping union tags and model names."""
    path: list[str | int] = []
    node = data
    for part in loc:
        if (isinstance(node, dict) and isinstance(part, str) and part in node) or (
            isinstance(node, list) and isinstance(part, int) and 0 <= part < len(node)
        ):
            path.append(part)
            node = node[part]  # type: ignore[index]
        elif isinstance(part, str) and (
            part.startswith(("function-", "literal[", "tagged-union", "list[", "dict["))
            or part in {"str", "int", "float", "bool", "list", "dict"}
            or (isinstance(node, dict) and (part in node.values() or part[:1].isupper()))
        ):
            continue  # a union member's tag or a model name, not a key of the data
        else:
            path.append(part)
            node = None
    return tuple(path)


_HINT = re.compile(r"^(.*) \(hint: (.*)\)$", re.S)


@dataclass(frozen=True)
class TagWords:
    """What a file calls the choice a discriminator tag makes, for the errors about it."""

    missing: str
    missing_hint: str
    unknown_hint: str


@dataclass(frozen=True)
class SchemaProblem:
    """One pydantic error walked back to the user's file: the path, what, how to fix, where."""

    kind: str
    path: PathKey
    message: str
    hint: str | None
    where: Location


def describe_error(
    error: Any,
    data: Any,
    source: SourceMap,
    root: type[BaseModel],
    *,
    tags: Mapping[str, TagWords] | None = None,
) -> SchemaProblem:
    """The problem of one pydantic error in `data` (validated as `root`), at its position,
    with a did-you-mean for unknown keys, tags and choices: the one mapper every YAML input
    (spec, campaign, FMM model, profile) goes through."""
    path = data_path(error["loc"], data)
    kind = error["type"]
    message = str(error["msg"]).removeprefix("Value error, ")
    hint: str | None = None
    key_position = False
    if kind == "extra_forbidden":
        key = str(path[-1])
        allowed = _allowed_keys(root, path[:-1], data)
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
        description = _field_description(root, path, data)
        message = f"missing '{name}'" + (f": {description}" if description else "")
        hint = f"add '{name}:' under {format_path(path[:-1])}"
    elif kind == "union_tag_invalid":
        context = error.get("ctx", {})
        tag = str(context.get("tag", ""))
        discriminator = str(context.get("discriminator", "kind")).strip("'")
        expected = re.findall(r"'([^']*)'", str(context.get("expected_tags", "")))
        close = difflib.get_close_matches(tag, expected, n=1, cutoff=0.5)
        words = (tags or {}).get(discriminator)
        message = f"unknown {discriminator} '{tag}'"
        hint = (
            f"did you mean '{close[0]}'?"
            if close
            else (words.unknown_hint if words else f"write one of: {', '.join(expected)}")
        )
        path = (*path, discriminator)
    elif kind == "union_tag_not_found":
        discriminator = str(error.get("ctx", {}).get("discriminator", "kind")).strip("'")
        words = (tags or {}).get(discriminator)
        message = words.missing if words else f"no '{discriminator}'"
        hint = words.missing_hint if words else f"add '{discriminator}:'"
    elif kind == "literal_error":
        expected = literal_choices(str(error.get("ctx", {}).get("expected", "")))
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
    return SchemaProblem(kind, path, message, hint, where)


def _inner_model(annotation: Any, node: Any) -> type[BaseModel] | None:
    """Find the BaseModel inside Optional[...], list[...], dict[str, ...] or a requirement union."""
    stack = [annotation]
    while stack:
        current = stack.pop()
        if isinstance(current, type) and issubclass(current, BaseModel):
            return current
        origin = typing.get_origin(current)
        if origin is typing.Annotated:
            base, *metadata = typing.get_args(current)
            members = [m for meta in metadata for m in getattr(meta, "members", lambda: ())()]
            chosen = _tagged_member(members, node)
            if chosen is not None:
                return chosen
            stack.append(base)
        elif origin in (typing.Union, types.UnionType, list, dict):
            args = typing.get_args(current)
            chosen = _tagged_member([a for a in args if isinstance(a, type)], node)
            if chosen is not None:
                return chosen
            stack.extend(args)
    return None


def _tagged_member(members: list[Any], node: Any) -> type[BaseModel] | None:
    """The member of a discriminated union that `node`'s tag picks (a Literal field whose
    value the node holds), or None where nothing tells them apart."""
    if not isinstance(node, dict):
        return None
    for member in members:
        if not (isinstance(member, type) and issubclass(member, BaseModel)):
            continue
        for name, info in member.model_fields.items():
            literal = typing.get_origin(info.annotation) is typing.Literal
            if literal and node.get(name) in typing.get_args(info.annotation):
                return member
    return None


def _allowed_keys(root: type[BaseModel], path: PathKey, data: Any) -> list[str]:
    model = _model_for_mapping(root, path, data)
    if model is None:
        return []
    return [info.alias or name for name, info in model.model_fields.items()]


def _model_for_mapping(root: type[BaseModel], path: PathKey, data: Any) -> type[BaseModel] | None:
    """The model of the mapping at `path`, walking field annotations from `root` down."""
    model: type[BaseModel] | None = root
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


def _field_description(root: type[BaseModel], path: PathKey, data: Any) -> str | None:
    model = _model_for_mapping(root, path[:-1], data)
    if model is None:
        return None
    info = model.model_fields.get(str(path[-1]))
    return info.description if info else None


ModelT = TypeVar("ModelT", bound=BaseModel)


def load_model(file: str | Path, model: type[ModelT], kind: str, schema: str) -> ModelT:
    """Read a YAML file into `model`; every failure is a SpecError with file:line:column.

    `kind` names the file for the user ("an FMM model") and `schema` its JSON Schema file, both
    for the hints: a file of the wrong kind fails at the top level, and the hint says so.
    """
    return load_model_with_source(file, model, kind, schema)[0]


def load_model_with_source(
    file: str | Path, model: type[ModelT], kind: str, schema: str
) -> tuple[ModelT, YamlDocument]:
    """`load_model`, keeping the document's source map for findings at the lines of values
    (the cross-file checks of a statement of compliance)."""
    document = read_yaml(file)
    return _validated(document, file, model, kind, schema), document


def _validated(
    document: YamlDocument, file: str | Path, model: type[ModelT], kind: str, schema: str
) -> ModelT:
    if not isinstance(document.data, dict):
        raise SpecError(
            f"expected a YAML mapping: the keys of {kind}",
            where=document.source.where(()),
            hint="see the examples in specs/fmm/",
        )
    try:
        return model.model_validate(document.data)
    except ValidationError as exc:
        detail = exc.errors(include_url=False)[0]
        problem = describe_error(detail, document.data, document.source, model)
        hint = problem.hint
        top_level = len(problem.path) == 1 and problem.kind in ("extra_forbidden", "missing")
        if top_level:  # a file of another kind fails at its first keys
            hint = f"is {Path(file).name} {kind}? compare with schemas/{schema}"
        elif problem.kind == "extra_forbidden" and hint in (None, "remove it"):
            hint = f"check its spelling against schemas/{schema} (`ecssgyro schema`)"
        raise SpecError(
            f"{format_path(problem.path)}: {problem.message}", where=problem.where, hint=hint
        ) from None
