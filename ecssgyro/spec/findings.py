"""A finding: one thing a reviewer would tell the spec's author, at the line it concerns."""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any, Literal

from ecssgyro.core.errors import shown_safely

Severity = Literal["error", "warning", "info"]
SEVERITY_ORDER: dict[str, int] = {"error": 0, "warning": 1, "info": 2}


@dataclass(frozen=True)
class Finding:
    """One result of reading a spec: a schema error, a gap, an inconsistency or a wording issue."""

    severity: Severity
    code: str
    message: str
    hint: str | None = None
    clause: str | None = None
    file: str | None = None
    line: int | None = None
    column: int | None = None
    path: str | None = None

    def as_json(self) -> dict[str, Any]:
        data = asdict(self)
        data.pop("path")
        return data

    def __str__(self) -> str:
        where = ":".join(str(p) for p in (self.file, self.line, self.column) if p is not None)
        clause = f" [{self.clause}]" if self.clause else ""
        hint = f" (hint: {self.hint})" if self.hint else ""
        return shown_safely(f"{where}: {self.severity} {self.code}{clause}: {self.message}{hint}")
