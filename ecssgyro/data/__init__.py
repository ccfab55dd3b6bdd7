"""Test records (one uniformly sampled channel in SI units, and its readers) and campaigns.

The names load on first use: reading a record needs neither pydantic nor the campaign
model, and ``ecssgyro noise`` should not pay for them.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from ecssgyro.data.campaign import Campaign, load_campaign
    from ecssgyro.data.readers import read_record
    from ecssgyro.data.record import OutputKind, Record, check_time_axis, unwrap_counter

_HOMES = {
    "Campaign": "campaign",
    "load_campaign": "campaign",
    "read_record": "readers",
    "OutputKind": "record",
    "Record": "record",
    "check_time_axis": "record",
    "unwrap_counter": "record",
}

__all__ = [
    "Campaign",
    "OutputKind",
    "Record",
    "check_time_axis",
    "load_campaign",
    "read_record",
    "unwrap_counter",
]


def __getattr__(name: str) -> Any:
    if name not in _HOMES:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f"ecssgyro.data.{_HOMES[name]}"), name)
