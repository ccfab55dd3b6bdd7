"""Which module holds each command, in the order of ``ecssgyro --help``.

Each module adds its commands to the app in `register(app)`. Modules are imported only
when their command runs (or for the help), so ``ecssgyro check`` does not pay for scipy,
numba and the report engines it never uses.
"""

from __future__ import annotations

#: Command (or command group) name -> module of `ecssgyro.cli` that registers it.
COMMANDS: dict[str, str] = {
    "check": "check",
    "clauses": "clauses",
    "init": "init",
    "schema": "schema",
    "simulate": "simulate",
    "verify": "verify",
    "datasheet": "datasheet",
    "export": "reqif",
    "import": "reqif",
    "noise": "noise",
    "bias": "bias",
    "scale-factor": "scale_factor",
    "misalignment": "misalignment",
    "aa-filter": "aa_filter",
    "report": "report",
    "diff": "diff",
    "compare": "compare",
    "fmm-doc": "fmm_doc",
    "soc": "soc",
}
