"""The list of command modules; each adds its commands to the app in `register(app)`."""

from __future__ import annotations

from types import ModuleType

from ecssgyro.cli import check, clauses, datasheet, init, reqif, schema

MODULES: list[ModuleType] = [check, clauses, init, schema, datasheet, reqif]
