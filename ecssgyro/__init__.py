"""ecssgyro: ECSS-E-ST-60-21C gyro specifications, verification and reports.

The public API is what ``__all__`` lists; everything else is private to its module.
"""

from ecssgyro.errors import EcssGyroError, Location

__version__ = "0.1.0"

__all__ = [
    "EcssGyroError",
    "Location",
    "__version__",
]
