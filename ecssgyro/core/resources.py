"""Files shipped beside the code: templates, example specs and JSON Schemas.

In an editable install they are read from the project's top-level folders; in a wheel they
are packaged side by side under ``ecssgyro/_files/`` (pyproject force-include), so that the
example specs' relative ``$schema`` lines resolve there too.
"""

from __future__ import annotations

from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent.parent


def resource_dir(name: str) -> Path:
    """The folder `templates`, `specs` or `schemas`, wherever this installation keeps it."""
    packaged = _PACKAGE / "_files" / name
    if packaged.is_dir():
        return packaged
    return _PACKAGE.parent / name
