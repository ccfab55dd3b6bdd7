"""The list of command modules; each adds its commands to the app in `register(app)`."""

from __future__ import annotations

from types import ModuleType

from ecssgyro.cli import (
    aa_filter,
    bias,
    check,
    clauses,
    init,
    misalignment,
    noise,
    scale_factor,
    schema,
    simulate,
)

MODULES: list[ModuleType] = [
    check,
    clauses,
    init,
    schema,
    simulate,
    noise,
    bias,
    scale_factor,
    misalignment,
    aa_filter,
]
