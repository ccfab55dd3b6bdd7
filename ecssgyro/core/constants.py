"""Physical constants, in SI units, in one place."""

from __future__ import annotations

#: The Earth's sidereal rotation rate (IERS), rad/s.
EARTH_RATE = 7.292115e-5

#: Standard gravity g0 (CGPM 1901), m/s^2: the specific force of a unit at rest.
STANDARD_GRAVITY = 9.80665
