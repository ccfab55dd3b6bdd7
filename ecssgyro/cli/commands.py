"""The list of command modules; each adds its commands to the app in `register(app)`."""

from __future__ import annotations

from types import ModuleType

from ecssgyro.cli import (
    aa_filter,
    bias,
    check,
    clauses,
    datasheet,
    fmm_doc,
    init,
    misalignment,
    noise,
    report,
    reqif,
    scale_factor,
    schema,
    simulate,
    verify,
)

MODULES: list[ModuleType] = [
    check,
    clauses,
    init,
    schema,
    simulate,
    verify,
    datasheet,
    reqif,
    noise,
    bias,
    scale_factor,
    misalignment,
    aa_filter,
    report,
    fmm_doc,
]
