"""The findings of `ecssgyro check` in the forms people and CI read: text, JSON, SARIF, JUnit.

SARIF 2.1.0 is what code-scanning services annotate pull requests from; JUnit XML is what CI
servers show as a test report (one failed test case per error, the other findings as passed
cases with their text, so the failures match the exit code).
"""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ecssgyro.core.version import __version__

if TYPE_CHECKING:
    from ecssgyro.spec.check import CheckResult
    from ecssgyro.spec.findings import Finding

FORMATS = ("text", "json", "sarif", "junit")
SARIF_SCHEMA = "https://json.schemastore.org/sarif-2.1.0.json"
_SARIF_LEVEL = {"error": "error", "warning": "warning", "info": "note"}


def summary_line(result: CheckResult) -> str:
    counts = {s: result.count(s) for s in ("error", "warning", "info")}
    words = ", ".join(f"{n} {s}{'s' if n != 1 else ''}" for s, n in counts.items())
    verdict = "ok" if result.ok else "not ok"
    requirements = len(result.spec.requirements) if result.spec is not None else 0
    detail = result.detail or f"{requirements} requirements"
    return f"{result.path}: {verdict}: {words} ({detail})"


def as_text(results: Sequence[CheckResult]) -> str:
    lines: list[str] = []
    for result in results:
        lines.extend(str(finding) for finding in result.findings)
        lines.append(summary_line(result))
    return "\n".join(lines) + "\n"


def file_json(result: CheckResult) -> dict[str, object]:
    by_code: dict[str, int] = {}
    for finding in result.findings:
        by_code[finding.code] = by_code.get(finding.code, 0) + 1
    return {
        "findings": [finding.as_json() for finding in result.findings],
        "summary": {
            "file": str(result.path),
            "ok": result.ok,
            "errors": result.count("error"),
            "warnings": result.count("warning"),
            "infos": result.count("info"),
            "requirements": len(result.spec.requirements) if result.spec is not None else 0,
            "by_code": dict(sorted(by_code.items())),
        },
    }


def as_json(results: Sequence[CheckResult]) -> str:
    """One file: its findings and summary; several: ``{"files": [...], "ok": ...}``."""
    if len(results) == 1:
        data: object = file_json(results[0])
    else:
        data = {"files": [file_json(r) for r in results], "ok": all(r.ok for r in results)}
    return json.dumps(data, indent=2) + "\n"


def _uri(path: Path) -> str:
    return path.as_posix() if not path.is_absolute() else path.as_uri()


def _sarif_result(finding: Finding, path: Path) -> dict[str, Any]:
    text = finding.message + (f" (hint: {finding.hint})" if finding.hint else "")
    location: dict[str, Any] = {"artifactLocation": {"uri": _uri(Path(finding.file or path))}}
    if finding.line is not None:
        region = {"startLine": finding.line}
        if finding.column is not None:
            region["startColumn"] = finding.column
        location["region"] = region
    result: dict[str, Any] = {
        "ruleId": finding.code,
        "level": _SARIF_LEVEL[finding.severity],
        "message": {"text": text},
        "locations": [{"physicalLocation": location}],
    }
    if finding.clause:
        result["properties"] = {"clause": finding.clause}
    return result


def as_sarif(results: Sequence[CheckResult]) -> str:
    """A SARIF 2.1.0 log with one run; each finding code is a rule."""
    from ecssgyro.spec.rules import FINDING_CODES
    from ecssgyro.spec.statement_check import STATEMENT_CODES

    used = {f.code for r in results for f in r.findings}
    rules = [
        {"id": code, "shortDescription": {"text": f"ecssgyro check finding {code}"}}
        for code in (*FINDING_CODES, *STATEMENT_CODES)
        if code in used
    ]
    log = {
        "$schema": SARIF_SCHEMA,
        "version": "2.1.0",
        "runs": [
            {
                "tool": {
                    "driver": {
                        "name": "ecssgyro",
                        "version": __version__,
                        "semanticVersion": __version__,
                        "rules": rules,
                    }
                },
                "artifacts": [{"location": {"uri": _uri(r.path)}} for r in results],
                "results": [_sarif_result(f, r.path) for r in results for f in r.findings],
            }
        ],
    }
    return json.dumps(log, indent=2, ensure_ascii=False) + "\n"


def as_junit(results: Sequence[CheckResult]) -> str:
    """JUnit XML: a test suite per file, a test case per finding (a file without any: one)."""
    suites = ET.Element("testsuites", name="ecssgyro check")
    total = failures = 0
    for result in results:
        cases = list(result.findings)
        suite = ET.SubElement(
            suites,
            "testsuite",
            name=str(result.path),
            tests=str(max(len(cases), 1)),
            failures=str(result.count("error")),
            errors="0",
            skipped="0",
        )
        if not cases:
            ET.SubElement(suite, "testcase", classname=str(result.path), name="check")
        for finding in cases:
            where = ":".join(str(p) for p in (finding.line, finding.column) if p is not None)
            case = ET.SubElement(
                suite,
                "testcase",
                classname=str(result.path),
                name=f"{finding.code} at {where}" if where else finding.code,
            )
            if finding.severity == "error":
                failure = ET.SubElement(case, "failure", message=finding.message, type=finding.code)
                failure.text = str(finding)
            else:
                ET.SubElement(case, "system-out").text = str(finding)
        total += max(len(cases), 1)
        failures += result.count("error")
    suites.set("tests", str(total))
    suites.set("failures", str(failures))
    ET.indent(suites, space="  ")
    return (
        '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(suites, encoding="unicode") + "\n"
    )


def render(results: Sequence[CheckResult], format: str) -> str:
    """The findings of every checked file in one of `FORMATS`."""
    writers = {"text": as_text, "json": as_json, "sarif": as_sarif, "junit": as_junit}
    return writers[format](results)
