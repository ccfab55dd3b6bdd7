"""Files shipped beside the code: templates and example specs.

In an editable install they are read from the project's top-level folders; in a wheel they
are packaged under ``ecssgyro/_templates`` and ``ecssgyro/_specs`` (pyproject force-include).
"""

from __future__ import annotations

from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent.parent


def resource_dir(name: str) -> Path:
    """The folder `templates` or `specs`, wherever this installation keeps it."""
    packaged = _PACKAGE / f"_{name}"
    if packaged.is_dir():
        return packaged
    return _PACKAGE.parent / name
