"""The JSON Schemas of every file format, in the form the editors' and CI's validators accept.

pydantic writes OpenAPI habits into its schemas: a ``discriminator`` keyword and union types
(``"type": ["string", "number"]``). ajv in strict mode refuses both, and the other clients
ignore the first; `portable` rewrites them into plain draft 2020-12 (``oneOf`` branches that
a ``const`` already tells apart, ``anyOf`` of single types). The files ship in the wheel
(``schema_dir``), so ``# yaml-language-server: $schema=...`` can point at a local file
wherever the tool is installed; `modeline` writes that line for a new file.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

from ecssgyro.core.resources import resource_dir

DRAFT = "https://json-schema.org/draft/2020-12/schema"


def finish(schema: dict[str, Any], title: str) -> dict[str, Any]:
    """A model's schema as shipped: titled, draft 2020-12, and portable."""
    schema = portable(schema)
    schema["$schema"] = DRAFT
    schema["title"] = title
    return schema


def portable(node: Any) -> Any:
    """The schema without the keywords and forms strict draft 2020-12 validators refuse."""
    if isinstance(node, list):
        return [portable(item) for item in node]
    if not isinstance(node, dict):
        return node
    out = {key: portable(value) for key, value in node.items() if key != "discriminator"}
    types = out.get("type")
    if isinstance(types, list):
        del out["type"]
        alternatives = [{"type": kind} for kind in types]
        if "anyOf" in out:
            out = {"allOf": [{"anyOf": alternatives}, out]}
        else:
            out["anyOf"] = alternatives
    return out


def render(schema: dict[str, Any]) -> str:
    """The text of a schema file: stable key order, so a regenerated file diffs cleanly."""
    return json.dumps(schema, indent=1, sort_keys=True, ensure_ascii=False) + "\n"


def schema_dir() -> Path:
    """The folder of the shipped schema files in this installation."""
    return resource_dir("schemas")


def schema_for(target: Path, name: str) -> Path:
    """The schema file a new file at `target` should name: the project's, else the shipped one.

    A ``schemas/NAME`` in the target's folder or any folder above it is the project's own copy
    (``ecssgyro schema -o schemas``) and travels with the repository; otherwise the copy in
    this installation serves.
    """
    folder = target.resolve().parent
    for candidate in (folder, *folder.parents):
        local = candidate / "schemas" / name
        if local.is_file():
            return local
    return schema_dir() / name


def modeline(target: Path, name: str) -> str:
    """The yaml-language-server comment that binds a file written at `target` to its schema.

    The path is relative to the file where one exists (a project copy, or an installation on
    the same drive), so it resolves in the editor wherever the file was written.
    """
    schema = schema_for(target, name)
    try:
        reference = Path(os.path.relpath(schema, target.resolve().parent)).as_posix()
    except ValueError:  # another drive on Windows: no relative path exists
        reference = schema.as_uri()
    return f"# yaml-language-server: $schema={reference}"
