"""Files shipped beside the code: templates, example specs and JSON Schemas.

In an editable install they are read from the project's top-level folders; in a wheel they
are packaged side by side under ``ecssgyro/_files/`` (pyproject force-include), so that the
example specs' relative ``$schema`` lines resolve there too.

The FMM examples (models, input profiles, declared EOL allowances under ``specs/fmm/``) can
be named instead of given as a path (``astrix120-fog``, ``static-1h``,
``geo-qualification/static-28h``): from an installed wheel the user has no path to them.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

from ecssgyro.core.errors import UsageError

_PACKAGE = Path(__file__).resolve().parent.parent

#: What an FMM example file is: a gyro model, an input profile, or declared EOL allowances.
ExampleKind = Literal["model", "profile", "eol-allowances"]
KIND_WORDS: dict[ExampleKind, str] = {
    "model": "FMM model",
    "profile": "input profile",
    "eol-allowances": "EOL allowance declaration",
}
#: The top-level key that tells each kind apart in the shipped files.
_KIND_KEYS: tuple[tuple[str, ExampleKind], ...] = (
    ("axes", "model"),
    ("segments", "profile"),
    ("eol_allowances", "eol-allowances"),
)
_TOP_KEY = re.compile(r"^([A-Za-z_][\w-]*):", re.MULTILINE)


def resource_dir(name: str) -> Path:
    """The folder `templates`, `specs` or `schemas`, wherever this installation keeps it."""
    packaged = _PACKAGE / "_files" / name
    if packaged.is_dir():
        return packaged
    return _PACKAGE.parent / name


@dataclass(frozen=True)
class Example:
    """A shipped FMM example: its name (path under specs/fmm without .yaml) and file."""

    name: str
    kind: ExampleKind
    path: Path


def _kind_of(path: Path) -> ExampleKind | None:
    """The kind of a shipped example from its top-level keys (the files are ours)."""
    keys = set(_TOP_KEY.findall(path.read_text(encoding="utf-8")))
    return next((kind for key, kind in _KIND_KEYS if key in keys), None)


def examples(kind: ExampleKind) -> tuple[Example, ...]:
    """The shipped examples of one kind, top folder first, then by name."""
    root = resource_dir("specs") / "fmm"
    found = []
    for path in sorted(root.rglob("*.yaml"), key=lambda p: (len(p.relative_to(root).parts), p)):
        if _kind_of(path) == kind:
            name = path.relative_to(root).with_suffix("").as_posix()
            found.append(Example(name, kind, path))
    return tuple(found)


def _names_text(found: tuple[Example, ...]) -> str:
    """The names as one line: those of the top folder, then each subfolder by its count."""
    top = [example.name for example in found if "/" not in example.name]
    folders: dict[str, int] = {}
    for example in found:
        if "/" in example.name:
            folder = example.name.rsplit("/", 1)[0]
            folders[folder] = folders.get(folder, 0) + 1
    parts = [", ".join(top)] if top else []
    parts += [f"{folder}/NAME ({count} of them)" for folder, count in folders.items()]
    return "; ".join(parts)


def example_path(given: Path, kind: ExampleKind) -> Path:
    """`given` when it is a file; else the shipped example of that name (with or without
    .yaml); else a UsageError that lists the names there are."""
    if given.is_file():
        return given
    name = given.as_posix().removesuffix(".yaml")
    found = examples(kind)
    for example in found:
        if example.name == name:
            return example.path
    words = KIND_WORDS[kind]
    raise UsageError(
        f"{given}: no such file, and no packaged {words} of that name",
        hint=f"give a file, or one of the packaged {words}s: {_names_text(found)}",
    )
