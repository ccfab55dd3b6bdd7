"""The view of two spec issues compared, with the verdicts of a results file the change reaches.

Built from a `spec.diff.SpecDiff` (and, when given, the results `verify` wrote on the old
issue): every text the renderers print is ready here. A verdict is invalidated when a change
reaches its requirement (its own limit, statistics, conditions, methods or parameters, its
clause's tailoring to or from not applicable, a section its verification reads) or when the
requirement is gone; the ids of the new issue to verify again are what `verify --only` takes.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Literal

from ecssgyro.core.quantities import TBS, Quantity, Range
from ecssgyro.report.matrix import verdict_css
from ecssgyro.report.texts import point_text, specified_text, text_of
from ecssgyro.report.views import Entry, Header
from ecssgyro.spec.diff import Change, SpecDiff
from ecssgyro.spec.model import AdevPoint, FilterPoint, PsdPoint, Spec
from ecssgyro.standard import catalogue
from ecssgyro.verify.results import VERDICT_ABBREVIATIONS, Results

REPORT_TITLE = "Spec issues compared"

#: How a verdict of the results stands after the change.
Standing = Literal["invalidated", "removed", "stands"]


@dataclass(frozen=True)
class ChangeLine:
    """One change as it reads: what, from, to, which way, and whether a verdict depends on it."""

    aspect: str
    old: str
    new: str
    #: tightened, relaxed, rewritten, specified, opened, widened, narrowed, moved, changed ...
    direction: str
    #: The direction as it reads: 'tightened x 0.667', 'rewritten, same value'.
    shown: str
    affects_verdict: bool
    detail: str
    #: new / old in SI, for a limit or a template point.
    ratio: float | None


@dataclass(frozen=True)
class Count:
    """A number of the summary, what it counts, and a remark."""

    label: str
    count: int
    remark: str = ""


@dataclass(frozen=True)
class RequirementLine:
    id: str
    status: str
    title: str
    metric: str
    #: The requirement's limit as it stands (the new issue's; the old one's when removed).
    limit: str
    changes: tuple[ChangeLine, ...]
    affects_verdict: bool


@dataclass(frozen=True)
class TailoringLine:
    clause: str
    title: str
    changes: tuple[ChangeLine, ...]
    requirements: tuple[str, ...]
    affects_verdict: bool


@dataclass(frozen=True)
class SectionLine:
    path: str
    old: str
    new: str
    reaches: tuple[str, ...]
    why: str


@dataclass(frozen=True)
class VerdictLine:
    """A verdict of the results file and how it stands after the change."""

    id: str
    verdict: str
    css: str
    standing: Standing
    why: str


@dataclass(frozen=True)
class DiffView:
    header: Header
    old: Entry
    new: Entry
    counts: tuple[Count, ...]
    requirements: tuple[RequirementLine, ...]
    tailoring: tuple[TailoringLine, ...]
    sections: tuple[SectionLine, ...]
    coverage: tuple[Entry, ...]
    #: Empty without a results file.
    verdicts: tuple[VerdictLine, ...]
    results: Entry | None
    to_verify: tuple[str, ...]
    verify_command: str
    warnings: tuple[str, ...]


def value_text(aspect: str, value: object) -> str:
    """A changed value as the reader reads it: quantities as written, levels in percent."""
    if value is None:
        return "-"
    if value == TBS:
        return "TBS"
    if aspect == "confidence level" and isinstance(value, float):
        return f"{100 * value:g} %"
    if isinstance(value, AdevPoint | PsdPoint | FilterPoint):
        return point_text(value)
    if isinstance(value, float) and ("gain" in aspect or "overshoot" in aspect):
        return f"{value:g} dB"
    if isinstance(value, list | tuple) and not value:
        return "none"
    if isinstance(value, Quantity | Range | list | tuple):
        return text_of(value)
    return str(value)


def direction_text(change: Change) -> str:
    """'tightened x 0.67' (new / old in SI), 'relaxed x 3600', 'rewritten, same value'."""
    if change.direction == "rewritten":
        return "rewritten, same value"
    if change.ratio is not None and change.direction in ("tightened", "relaxed"):
        return f"{change.direction} x {change.ratio:.3g}"
    return change.direction


def _line(change: Change) -> ChangeLine:
    return ChangeLine(
        aspect=change.aspect,
        old=value_text(change.aspect, change.old),
        new=value_text(change.aspect, change.new),
        direction=change.direction,
        shown=direction_text(change),
        affects_verdict=change.affects_verdict,
        detail=change.detail,
        ratio=change.ratio,
    )


def _document(label: str, spec: Spec, path: Path) -> Entry:
    document = spec.document
    dated = f", {document.date}" if document.date else ""
    return Entry(label, (f"{document.id} issue {document.issue}{dated}", str(path)))


def _coverage(diff: SpecDiff) -> tuple[Entry, ...]:
    cover = diff.coverage
    rows = (
        ("Clauses newly traced by a requirement", cover.traced_gained),
        ("Clauses no requirement traces to any more", cover.traced_lost),
        ("Customer clauses now left to be specified", cover.newly_open),
        ("Customer clauses now specified", cover.newly_specified),
    )
    return tuple(
        Entry(label, tuple(f"{c} {_clause_title(c)}".rstrip() for c in clauses) or ("none",))
        for label, clauses in rows
    )


def _clause_title(clause: str) -> str:
    found = catalogue().get(clause)
    return found.title if found is not None else "(not a clause of the catalogue)"


def _verdicts(diff: SpecDiff, results: Results) -> tuple[VerdictLine, ...]:
    reached = diff.reaching()
    removed = {r.id for r in diff.requirements if r.status == "removed"}
    lines = []
    for result in results.requirements:
        standing: Standing = "stands"
        why = "no change reaches it"
        if result.id in removed:
            standing, why = "removed", "the requirement is not in the new issue"
        elif result.id in reached:
            standing, why = "invalidated", "changed: " + ", ".join(reached[result.id])
        lines.append(
            VerdictLine(
                result.id,
                VERDICT_ABBREVIATIONS[result.verdict],
                verdict_css(result.verdict),
                standing,
                why,
            )
        )
    return tuple(lines)


def _counts(diff: SpecDiff) -> tuple[Count, ...]:
    by_status = {"added": 0, "removed": 0, "changed": 0}
    for entry in diff.requirements:
        by_status[entry.status] += 1
    reaching = sum(1 for r in diff.requirements if r.status == "changed" and r.affects_verdict)
    return (
        Count("Requirements added", by_status["added"]),
        Count("Requirements removed", by_status["removed"]),
        Count(
            "Requirements changed",
            by_status["changed"],
            f"{reaching} in what a verdict depends on",
        ),
        Count("Clauses retailored", len(diff.tailoring)),
        Count("Other values changed", len(diff.sections)),
        Count("Requirements to verify again", len(diff.to_verify())),
    )


def diff_view(
    diff: SpecDiff,
    old_path: Path,
    new_path: Path,
    *,
    old_sha256: str,
    new_sha256: str,
    results: Results | None = None,
    results_path: Path | None = None,
    verify_command: str = "",
) -> DiffView:
    """The view of `diff`; with `results` (made on the old issue), how its verdicts stand.
    `verify_command` is the command line that verifies the ids again, as the CLI words it."""
    warnings = []
    if diff.old.document.id != diff.new.document.id:
        warnings.append(
            f"the two files are different documents ({diff.old.document.id}, "
            f"{diff.new.document.id}): compared all the same"
        )
    results_entry = None
    verdicts: tuple[VerdictLine, ...] = ()
    to_verify = diff.to_verify()
    if results is not None:
        made_from = results.spec.sha256
        origin = "the old issue"
        if made_from == new_sha256 and made_from != old_sha256:
            origin = "the new issue"
            warnings.append(
                "the results were made on the new issue, not the old one: their verdicts "
                "already answer it, and the ones listed as invalidated may not be"
            )
        elif made_from != old_sha256:
            origin = "neither file"
            warnings.append(
                f"the results were made on another file ({results.spec.path}, "
                f"SHA-256 {made_from[:12]}): read as if made on the old issue"
            )
        results_entry = Entry(
            "Results",
            (
                f"{results_path or 'results'}: {len(results.requirements)} verdicts, "
                f"made on {origin} ({results.spec.id or '?'} issue {results.spec.issue or '?'})",
                f"campaign {results.campaign.path}",
            ),
        )
        verdicts = _verdicts(diff, results)
    return DiffView(
        header=Header.of(diff.new.document, REPORT_TITLE),
        old=_document("From", diff.old, old_path),
        new=_document("To", diff.new, new_path),
        counts=_counts(diff),
        requirements=tuple(
            RequirementLine(
                id=entry.id,
                status=entry.status,
                title=entry.title,
                metric=entry.metric,
                limit=specified_text(
                    diff.old if entry.status == "removed" else diff.new, entry.requirement
                ),
                changes=tuple(_line(c) for c in entry.changes),
                affects_verdict=entry.affects_verdict,
            )
            for entry in diff.requirements
        ),
        tailoring=tuple(
            TailoringLine(
                clause=entry.clause,
                title=_clause_title(entry.clause),
                changes=tuple(_line(c) for c in entry.changes),
                requirements=entry.requirements,
                affects_verdict=entry.affects_verdict,
            )
            for entry in diff.tailoring
        ),
        sections=tuple(
            SectionLine(
                s.path, value_text(s.path, s.old), value_text(s.path, s.new), s.reaches, s.why
            )
            for s in diff.sections
        ),
        coverage=_coverage(diff),
        verdicts=verdicts,
        results=results_entry,
        to_verify=to_verify,
        verify_command=verify_command,
        warnings=tuple(warnings),
    )
