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
        raw = path.read_bytes()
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
            f"{name} is {len(raw)} bytes; an input file is at most {MAX_BYTES} bytes",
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
    """Refuse deep nesting before any recursive code sees it."""
    depth = 0
    for event in yaml.parse(text, Loader=yaml.SafeLoader):
        if isinstance(event, yaml.CollectionStartEvent):
            depth += 1
            if depth > MAX_DEPTH:
                mark = event.start_mark
                raise SpecError(
                    f"YAML nested more than {MAX_DEPTH} levels deep",
                    where=Location(name, mark.line + 1, mark.column + 1)
                    if mark
                    else Location(name),
                    hint="no ecssgyro file needs such nesting; check for runaway brackets",
                )
        elif isinstance(event, yaml.CollectionEndEvent):
            depth -= 1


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
ModelT = TypeVar("ModelT", bound=BaseModel)


def load_model(file: str | Path, model: type[ModelT], kind: str, schema: str) -> ModelT:
    """Read a YAML file into `model`; every failure is a SpecError with file:line:column.

    `kind` names the file for the user ("an FMM model") and `schema` its JSON Schema file, both
    for the hints: a file of the wrong kind fails at the top level, and the hint says so.
    """
    document = read_yaml(file)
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
        path = data_path(tuple(detail["loc"]), document.data)
        message = str(detail["msg"]).removeprefix("Value error, ")
        hint = None
        split = _HINT.match(message)
        if split:
            message, hint = split.group(1), split.group(2)
        context = detail.get("ctx") or {}
        if detail["type"] == "union_tag_invalid":
            message = f"unknown {context.get('discriminator', 'kind')} '{context.get('tag')}'"
            hint = f"write one of: {context.get('expected_tags')}"
            where = document.source.where(path)
        elif detail["type"] == "literal_error":
            expected = re.findall(r"'([^']*)'", str(context.get("expected", "")))
            close = difflib.get_close_matches(str(detail.get("input")), expected, n=1)
            message = f"'{detail.get('input')}' is not one of {', '.join(expected)}"
            hint = f"did you mean '{close[0]}'?" if close else None
            where = document.source.where(path)
        elif detail["type"] == "extra_forbidden":
            message = f"unknown key '{path[-1]}'"
            hint = f"check its spelling against schemas/{schema} (`ecssgyro schema`)"
            if len(path) == 1:
                hint = f"is {Path(file).name} {kind}? compare with schemas/{schema}"
            where = document.source.where(path, key=True)
        elif detail["type"] == "missing":
            message = f"missing '{path[-1]}'"
            if len(path) == 1:
                hint = f"is {Path(file).name} {kind}? compare with schemas/{schema}"
            where = document.source.where(path[:-1], key=True)
        else:
            where = document.source.where(path)
        raise SpecError(f"{format_path(path)}: {message}", where=where, hint=hint) from None
