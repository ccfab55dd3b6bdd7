"""Measured values beside specified ones: the small interface the data sheet reads.

Until the verification engine's results format is settled, the data sheet takes measured
values as a JSON object ``{"measured": {"<requirement id>": "<measured value as text>"}}``,
e.g. ``{"measured": {"GYR-NOISE-050": "0.0021 deg/sqrt(h)"}}``. The text is printed as
given; nothing here converts or judges it.
"""

from __future__ import annotations

import json
from pathlib import Path

from ecssgyro.errors import Location, UsageError

SHAPE_HINT = 'write {"measured": {"<requirement id>": "<value with unit>", ...}}'


def read_measured(path: Path) -> dict[str, str]:
    """Requirement id -> measured text, from a JSON file of the documented shape."""
    where = Location(str(path))
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise UsageError(f"{path} does not exist", hint="give the results JSON file") from None
    except (UnicodeDecodeError, json.JSONDecodeError) as error:
        raise UsageError(f"not JSON: {error}", where=where, hint=SHAPE_HINT) from None
    measured = data.get("measured") if isinstance(data, dict) else None
    if not isinstance(measured, dict) or not all(
        isinstance(key, str) and isinstance(value, str) for key, value in measured.items()
    ):
        raise UsageError(
            "expected an object 'measured' of requirement ids to text", where=where, hint=SHAPE_HINT
        )
    return dict(measured)
