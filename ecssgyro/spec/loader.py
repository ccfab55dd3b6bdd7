"""Read a spec and validate it: schema errors become findings at their file, line and column.

The YAML is read by `core.yaml`; pydantic's errors are walked back through the data to the
positions it recorded, with a did-you-mean for unknown keys, metrics and choices.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from ecssgyro.core.errors import Location, SpecError
from ecssgyro.core.yaml import (
    SourceMap,
    TagWords,
    YamlDocument,
    data_path,
    describe_error,
    format_path,
    read_yaml,
)
from ecssgyro.spec.findings import Finding
from ecssgyro.spec.model import Spec


@dataclass(frozen=True)
class LoadedSpec:
    """A validated spec and where its parts were written."""

    spec: Spec
    source: SourceMap
    path: Path


# --- validating ------------------------------------------------------------------------------


def validate_spec(document: YamlDocument) -> tuple[Spec | None, list[Finding]]:
    """Validate data against the spec model; schema errors become findings with positions."""
    data = document.data
    source = document.source
    if not isinstance(data, dict):
        where = source.where(())
        return None, [
            Finding(
                "error",
                "SCHEMA",
                "a spec is a YAML mapping with a 'document' section",
                hint="start from a draft spec, as the init command writes it",
                file=where.file,
                line=where.line,
                column=where.column,
            )
        ]
    try:
        return Spec.model_validate(data), []
    except ValidationError as errors:
        details = errors.errors()
        paths = [data_path(error["loc"], data) for error in details]
        crowded = {path for path in paths if paths.count(path) > 1}
        findings = [
            _finding_from_error(error, data, source)
            for error, path in zip(details, paths, strict=True)
            if not (_is_tbs_alternative(error) and (path in crowded or _not_text(error)))
        ]
        return None, _unique(findings)


def load_spec(path: Path | str) -> LoadedSpec:
    """Read and validate a spec, raising a SpecError on the first problem (for other commands)."""
    document = read_yaml(path)
    spec, findings = validate_spec(document)
    if spec is None:
        first = findings[0]
        more = (
            f" ({len(findings) - 1} more: run `ecssgyro check {path}`)" if len(findings) > 1 else ""
        )
        raise SpecError(
            first.message + more,
            where=Location(first.file or str(path), first.line, first.column),
            hint=first.hint,
        )
    return LoadedSpec(spec, document.source, Path(path))


def _is_tbs_alternative(error: Any) -> bool:
    """The 'or TBS' branch of a union, failing beside the branch the user meant."""
    expected = str(error.get("ctx", {}).get("expected", ""))
    return error["type"] == "literal_error" and expected == "'TBS'"


def _unique(findings: list[Finding]) -> list[Finding]:
    seen: set[tuple[Any, ...]] = set()
    result = []
    for finding in findings:
        key = (finding.line, finding.column, finding.message)
        if key not in seen:
            seen.add(key)
            result.append(finding)
    return result


#: How a spec names what its `metric` tag chooses, for the errors about it.
_METRIC_TAG = TagWords(
    missing="requirement without 'metric'",
    missing_hint="add 'metric:', e.g. 'metric: bias.compensated' (the clauses command lists them)",
    unknown_hint="the clauses command lists the metrics",
)


def _finding_from_error(error: Any, data: Any, source: SourceMap) -> Finding:
    problem = describe_error(error, data, source, Spec, tags={"metric": _METRIC_TAG})
    return Finding(
        "error",
        "SCHEMA",
        f"{format_path(problem.path)}: {problem.message}",
        hint=problem.hint,
        file=problem.where.file,
        line=problem.where.line,
        column=problem.where.column,
        path=format_path(problem.path),
    )


def _not_text(error: Any) -> bool:
    return not isinstance(error.get("input"), str)
