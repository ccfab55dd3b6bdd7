"""The spacing of Allan-variance averaging times, apart from the kernels that compute them.

A module of its own so that a command can offer the choice (``noise --help``) without
loading scipy and numba.
"""

from __future__ import annotations

from enum import StrEnum


class TauGrid(StrEnum):
    """How the averaging times are spread."""

    OCTAVE = "octave"
    """m = 1, 2, 4, 8, ..."""
    DECADE = "decade"
    """m = 1, 2, 4, 10, 20, 40, ... (the 1-2-4 decade grid of the time and frequency tools)."""
    ALL = "all"
    """Every m from 1 up."""
    DENSE = "dense"
    """Log-spaced, `per_decade` points per decade, rounded to distinct integers."""
