"""ecssgyro: ECSS-E-ST-60-21C gyro specifications, verification and reports.

The public API is what ``__all__`` lists; everything else is private to its module:

- `load_spec` reads and validates a procurement spec; `check_file` reviews one;
- `catalogue` and `glossary` give the standard as data;
- `EcssGyroError` is the base of every error on bad input, with `Location` and a hint;
- `verify_campaign` gives a `Results` (one `RequirementResult` per requirement) from a spec
  and a campaign (`load_campaign`, `Campaign`); `noise` gives a record's `NoiseAnalysis`;
  `read_record` reads a test record into a `Record` (docs/api.md shows each).

The names are loaded on first use, so that ``import ecssgyro`` (and every command line
run) does not build the unit registry and the spec model until something needs them.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from ecssgyro.core.errors import EcssGyroError, Location
from ecssgyro.core.version import __version__

if TYPE_CHECKING:
    from ecssgyro.analysis.noise_analysis import NoiseAnalysis
    from ecssgyro.api import noise, verify_campaign
    from ecssgyro.core.units import parse_quantity, ureg
    from ecssgyro.data.campaign import Campaign, load_campaign
    from ecssgyro.data.readers import read_record
    from ecssgyro.data.record import Record
    from ecssgyro.spec.check import CheckResult, check_file
    from ecssgyro.spec.findings import Finding
    from ecssgyro.spec.loader import LoadedSpec, load_spec
    from ecssgyro.spec.model import Spec
    from ecssgyro.standard import catalogue, glossary
    from ecssgyro.verify.results import RequirementResult, Results


#: Name -> module, loaded on first use (the imports above are for type checkers only).
_LAZY = {
    "Campaign": "ecssgyro.data.campaign",
    "load_campaign": "ecssgyro.data.campaign",
    "NoiseAnalysis": "ecssgyro.analysis.noise_analysis",
    "noise": "ecssgyro.api",
    "verify_campaign": "ecssgyro.api",
    "read_record": "ecssgyro.data.readers",
    "Record": "ecssgyro.data.record",
    "RequirementResult": "ecssgyro.verify.results",
    "Results": "ecssgyro.verify.results",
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
    "Campaign",
    "CheckResult",
    "EcssGyroError",
    "Finding",
    "LoadedSpec",
    "Location",
    "NoiseAnalysis",
    "Record",
    "RequirementResult",
    "Results",
    "Spec",
    "__version__",
    "catalogue",
    "check_file",
    "glossary",
    "load_campaign",
    "load_spec",
    "noise",
    "parse_quantity",
    "read_record",
    "ureg",
    "verify_campaign",
]
