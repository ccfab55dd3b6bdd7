"""Which procedure verifies each metric: the one table the engine looks metrics up in.

Each family module of `procedures/` lists the metrics it verifies; this table imports them
(never the reverse) and refuses a metric claimed by two families.
"""

from __future__ import annotations

from ecssgyro.verify.procedures import (
    alignment,
    bias,
    envelope,
    environment,
    frequency,
    health,
    noise,
    output,
    scale_factor,
    stability,
    switch_on,
    thermal,
    timing,
)
from ecssgyro.verify.procedures.base import ProcedureTable

FAMILIES = (
    noise,
    bias,
    scale_factor,
    switch_on,
    thermal,
    stability,
    timing,
    envelope,
    health,
    frequency,
    alignment,
    output,
    environment,
)


def _merged(tables: list[ProcedureTable]) -> ProcedureTable:
    merged: ProcedureTable = {}
    for table in tables:
        for metric, factory in table.items():
            if metric in merged:
                raise RuntimeError(f"metric {metric} is claimed by two procedure families")
            merged[metric] = factory
    return merged


PROCEDURES: ProcedureTable = _merged([f.PROCEDURES for f in FAMILIES])
