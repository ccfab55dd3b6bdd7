"""The list of command modules; each adds its commands to the app in `register(app)`."""

from __future__ import annotations

from types import ModuleType

from ecssgyro.cli import check, schema, simulate

MODULES: list[ModuleType] = [check, schema, simulate]
