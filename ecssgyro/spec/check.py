"""Read a spec the way a reviewer would: schema first, then the rules."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ecssgyro.core.yaml import YamlDocument, read_yaml
from ecssgyro.spec.findings import SEVERITY_ORDER, Finding
from ecssgyro.spec.loader import LoadedSpec, validate_spec
from ecssgyro.spec.model import Spec
from ecssgyro.spec.rules import RULES, Review


@dataclass(frozen=True)
class CheckResult:
    """The findings on one spec, in file order, and the spec when it validated."""

    path: Path
    spec: Spec | None
    findings: tuple[Finding, ...]
    detail: str | None = None
    """What the file holds, for the summary line; the spec's requirements by default."""

    def count(self, severity: str) -> int:
        return sum(1 for finding in self.findings if finding.severity == severity)

    @property
    def ok(self) -> bool:
        return self.count("error") == 0


def check_document(document: YamlDocument, path: Path) -> CheckResult:
    """Validate, then run every rule when the spec validates."""
    spec, findings = validate_spec(document)
    if spec is not None:
        review = Review(LoadedSpec(spec, document.source, path))
        findings = [finding for rule in RULES for finding in rule(review)]
        gaps = {f.line for f in findings if f.code == "COMPLETENESS"}
        findings = [f for f in findings if not (f.code == "TBS" and f.line in gaps)]
    ordered = sorted(
        findings,
        key=lambda f: (f.line or 0, f.column or 0, SEVERITY_ORDER[f.severity], f.code),
    )
    return CheckResult(path, spec, tuple(ordered))


def check_file(path: Path | str) -> CheckResult:
    """Check a spec file; a file that cannot be read or parsed raises SpecError."""
    path = Path(path)
    return check_document(read_yaml(path), path)
