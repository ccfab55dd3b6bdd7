"""The local reference frame of a test site: East, North, Up (ENU)."""

from __future__ import annotations

from typing import Literal

DirectionName = Literal["east", "west", "north", "south", "up", "down"]

#: Unit vectors of the named directions in ENU.
NAMED_DIRECTIONS: dict[str, tuple[float, float, float]] = {
    "east": (1.0, 0.0, 0.0),
    "west": (-1.0, 0.0, 0.0),
    "north": (0.0, 1.0, 0.0),
    "south": (0.0, -1.0, 0.0),
    "up": (0.0, 0.0, 1.0),
    "down": (0.0, 0.0, -1.0),
}
