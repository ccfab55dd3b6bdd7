"""ecssgyro: ECSS-E-ST-60-21C gyro specifications, verification and reports.

The public API is what ``__all__`` lists; everything else is private to its module:

- `load_spec` reads and validates a procurement spec; `check_file` reviews one;
- `catalogue` and `glossary` give the standard as data;
- `EcssGyroError` is the base of every error on bad input, with `Location` and a hint.

The names are loaded on first use, so that ``import ecssgyro`` (and every command line
run) does not build the unit registry and the spec model until something needs them.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from ecssgyro.core.errors import EcssGyroError, Location

if TYPE_CHECKING:
    from ecssgyro.core.units import parse_quantity, ureg
    from ecssgyro.spec.check import CheckResult, check_file
    from ecssgyro.spec.findings import Finding
    from ecssgyro.spec.loader import LoadedSpec, load_spec
    from ecssgyro.spec.model import Spec
    from ecssgyro.standard import catalogue, glossary

__version__ = "0.1.0"

_LAZY = {
    "CheckResult": "ecssgyro.spec.check",
    "check_file": "ecssgyro.spec.check",
    "Finding": "ecssgyro.spec.findings",
    "LoadedSpec": "ecssgyro.spec.loader",
    "load_spec": "ecssgyro.spec.loader",
    "Spec": "ecssgyro.spec.model",
    "catalogue": "ecssgyro.standard",
    "glossary": "ecssgyro.standard",
    "parse_quantity": "ecssgyro.core.units",
    "ureg": "ecssgyro.core.units",
}


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        value = getattr(importlib.import_module(_LAZY[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'ecssgyro' has no attribute {name!r}")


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
