"""Physical constants, in SI units, in one place."""

from __future__ import annotations

#: The Earth's sidereal rotation rate (IERS), rad/s.
EARTH_RATE = 7.292115e-5
