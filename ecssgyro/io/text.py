"""Plain text of the spec issues compared, for a terminal or a review comment.

The same view as the HTML, laid out as indented lines: what changed in each requirement (which
way a limit moved), the tailoring, the other values and the verdicts they reach, the clause
coverage, and, with a results file, the verdicts that no longer hold and the command that
verifies them again.
"""

from __future__ import annotations

from ecssgyro.report.diff import ChangeLine, DiffView


def _change(change: ChangeLine) -> str:
    mark = "" if change.affects_verdict or change.detail else " (editorial)"
    detail = f"; {change.detail}" if change.detail else ""
    direction = "" if change.direction == "changed" else f", {change.shown}"
    return f"    {change.aspect}: {change.old} -> {change.new}{direction}{mark}{detail}"


def render_diff_text(view: DiffView) -> str:
    """The comparison of two issues as text, one item a line."""
    lines = [f"{view.old.label}: {view.old.lines[0]} ({view.old.lines[1]})"]
    lines.append(f"{view.new.label}: {view.new.lines[0]} ({view.new.lines[1]})")
    lines.extend(f"warning: {warning}" for warning in view.warnings)
    lines.append("")
    lines.extend(
        f"{c.label}: {c.count}" + (f" ({c.remark})" if c.remark else "") for c in view.counts
    )
    if view.requirements:
        lines += ["", "Requirements:"]
    for requirement in view.requirements:
        lines.append(
            f"  {requirement.status} {requirement.id} ({requirement.metric}): {requirement.limit}"
        )
        lines.extend(_change(change) for change in requirement.changes)
    if view.tailoring:
        lines += ["", "Tailoring:"]
    for entry in view.tailoring:
        reaches = ", ".join(entry.requirements) or "no requirement"
        lines.append(f"  {entry.clause} {entry.title} (requirements tracing here: {reaches})")
        lines.extend(_change(change) for change in entry.changes)
    if view.sections:
        lines += ["", "Other values:"]
    for section in view.sections:
        reaches = f": {', '.join(section.reaches)}" if section.reaches else ""
        lines.append(f"  {section.path}: {section.old} -> {section.new} ({section.why}{reaches})")
    lines += ["", "Clause coverage:"]
    for covered in view.coverage:
        lines.append(f"  {covered.label}: {'; '.join(covered.lines)}")
    if view.results is not None:
        lines += ["", f"{view.results.label}: {view.results.lines[0]}"]
        invalid = [v for v in view.verdicts if v.standing != "stands"]
        stands = len(view.verdicts) - len(invalid)
        lines.append(f"  {len(invalid)} verdicts no longer hold, {stands} stand:")
        lines.extend(f"  {v.standing} {v.id} ({v.verdict}): {v.why}" for v in invalid)
    if view.to_verify:
        lines += ["", f"To verify again ({len(view.to_verify)}): {', '.join(view.to_verify)}"]
        if view.verify_command:
            lines.append(f"  {view.verify_command}")
    return "\n".join(lines) + "\n"
