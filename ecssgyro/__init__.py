"""ecssgyro: ECSS-E-ST-60-21C gyro specifications, verification and reports.

The public API is what ``__all__`` lists; everything else is private to its module:

- `load_spec` reads and validates a procurement spec; `check_file` reviews one;
- `catalogue` and `glossary` give the standard as data;
- `EcssGyroError` is the base of every error on bad input, with `Location` and a hint.
"""

from ecssgyro.errors import EcssGyroError, Location
from ecssgyro.spec.check import CheckResult, check_file
from ecssgyro.spec.findings import Finding
from ecssgyro.spec.loader import LoadedSpec, load_spec
from ecssgyro.spec.model import Spec
from ecssgyro.standard import catalogue, glossary
from ecssgyro.units import parse_quantity, ureg

__version__ = "0.1.0"

__all__ = [
    "CheckResult",
    "EcssGyroError",
    "Finding",
    "LoadedSpec",
    "Location",
    "Spec",
    "__version__",
    "catalogue",
    "check_file",
    "glossary",
    "load_spec",
    "parse_quantity",
    "ureg",
]
