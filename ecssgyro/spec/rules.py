"""The reviewer's rules: what `ecssgyro check` finds in a spec that validates.

Three groups, as a reviewer reads a spec:
- completeness: every clause where the customer has to specify something is specified in the
  spec or tailored out (the catalogue says which spec parts fulfil which clause);
- consistency the standard implies between values (anti-aliasing against sampling and
  bandwidth, Allan test length, register sizes, ...);
- wording of requirements (ECSS-E-ST-10-06 8.2 and 8.3.3): unique ids, a verification method
  and a tolerance per requirement, none of the banned vague terms.
Each rule is a function from a `Review` to findings; `RULES` lists them in reading order.
"""

from __future__ import annotations

import dataclasses
import difflib
import math
import re
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from fnmatch import fnmatchcase
from typing import Any

from pydantic import BaseModel

from ecssgyro.core.quantities import TBS, Quantity, is_given
from ecssgyro.core.tolerance import (
    COVERAGE,
    LOWEST_CONFIDENCE,
    bound_inflation,
    distribution_free_size,
    percent,
)
from ecssgyro.core.yaml import PathKey, format_path
from ecssgyro.spec.findings import Finding, Severity
from ecssgyro.spec.loader import LoadedSpec
from ecssgyro.spec.model import (
    Requirement,
    Spec,
    WithAdevPoints,
    WithEstimateAccuracy,
    WithFilterFrequency,
    WithObservationTime,
    WithOutput,
    WithTestDuration,
    WithText,
    with_parameters,
)
from ecssgyro.standard import Reference, catalogue


@dataclass(frozen=True)
class Review:
    """What the rules look at: the spec, where it was written, and the catalogue."""

    loaded: LoadedSpec

    @property
    def spec(self) -> Spec:
        return self.loaded.spec

    def finding(
        self,
        severity: Severity,
        code: str,
        message: str,
        *,
        path: PathKey = (),
        hint: str | None = None,
        clause: str | None = None,
        key: bool = False,
    ) -> Finding:
        where = self.loaded.source.where(path, key=key)
        return Finding(
            severity,
            code,
            message,
            hint=hint,
            clause=clause,
            file=where.file,
            line=where.line,
            column=where.column,
            path=format_path(path),
        )

    def requirements(self, pattern: str = "*") -> Iterator[tuple[int, Requirement]]:
        for index, requirement in enumerate(self.spec.requirements):
            if fnmatchcase(requirement.metric, pattern):
                yield index, requirement

    def sampling_frequency(self) -> float | None:
        timing = self.spec.timing
        if timing is not None and isinstance(timing.measurement_frequency, Quantity):
            return timing.measurement_frequency.si
        return None


Rule = Callable[[Review], Iterator[Finding]]


def _listed(value: Any) -> list[Any]:
    """A list field's items; nothing while it is TBS or absent."""
    return value if isinstance(value, list) else []


def _si(value: Any) -> float | None:
    return value.si if isinstance(value, Quantity) else None


# --- completeness ----------------------------------------------------------------------------


def completeness(review: Review) -> Iterator[Finding]:
    """Each clause the customer has to fill in: specified, or tailored out with a reason."""
    spec = review.spec
    for clause in catalogue().customer_clauses():
        tailoring = spec.tailoring_of(clause.id)
        if tailoring is not None and tailoring.status != "applicable":
            continue
        if any(_satisfied(reference, spec) for reference in clause.fulfilled_by):
            continue
        wanted = " or ".join(describe(reference) for reference in clause.fulfilled_by)
        severity: Severity = "error" if clause.form == "shall" else "info"
        yield review.finding(
            severity,
            "COMPLETENESS",
            f"to be specified: {clause.title}",
            path=_anchor(clause.fulfilled_by, review),
            clause=clause.id,
            key=True,
            hint=f"give {wanted}, or tailor {clause.id} out with a rationale",
        )


def describe(reference: Reference) -> str:
    """A reference in the words of a spec author."""
    if reference.kind == "field":
        return f"'{reference.target}'"
    if reference.kind == "metric":
        return f"a requirement with metric '{reference.target}'"
    return (
        f"'{reference.attribute}' on every '{reference.target}' requirement "
        f"(or defaults.{reference.attribute})"
    )


def _anchor(references: tuple[Reference, ...], review: Review) -> PathKey:
    """Where a missing item is, or would go: the deepest part of its path the spec has."""
    keys = review.loaded.source.keys
    for reference in references:
        if reference.kind != "field":
            continue
        parts = reference.path
        candidate: PathKey = tuple(parts[: parts.index("*")] if "*" in parts else parts)
        while candidate and candidate not in keys:
            candidate = candidate[:-1]
        if candidate:
            return candidate
        return (parts[0],)
    return ("requirements",)


def _satisfied(reference: Reference, spec: Spec) -> bool:
    if reference.kind == "field":
        return any(is_given(value) for value in _values_at(spec, reference.target))
    matching = [r for r in spec.requirements if fnmatchcase(r.metric, reference.target)]
    if reference.kind == "metric":
        return any(_has_limit(r) for r in matching)
    if reference.kind == "each":
        attribute = reference.attribute or ""
        return bool(matching) and all(is_given(spec.attribute_of(r, attribute)) for r in matching)
    return False


def _has_limit(requirement: Requirement) -> bool:
    info = requirement.metric_info
    if info.dimension is not None:
        return is_given(requirement.limit)
    return all(is_given(requirement.parameter(name)) for name in info.required)


def _values_at(root: Any, path: str) -> Iterator[Any]:
    """Values at a dotted path with '*' wildcards (list items or mapping values)."""
    parts = [p for p in path.replace("[*]", ".*").split(".") if p]
    nodes = [root]
    for part in parts:
        following: list[Any] = []
        for node in nodes:
            if node is None or node == TBS:
                continue
            if part == "*":
                if isinstance(node, dict):
                    following.extend(node.values())
                elif isinstance(node, list):
                    following.extend(node)
            elif isinstance(node, dict):
                following.append(node.get(part))
            else:
                following.append(getattr(node, part, None))
        nodes = following
    return iter(nodes)


def tbs_values(review: Review) -> Iterator[Finding]:
    """Every value still marked TBS, at its line, so none is forgotten."""
    data = review.spec.model_dump(mode="json", by_alias=True, exclude_none=True)
    for path in _tbs_paths(data, ()):
        yield review.finding(
            "warning",
            "TBS",
            f"{format_path(path)} is still to be specified (TBS)",
            path=path,
            hint="replace TBS with the value",
        )


def _tbs_paths(node: Any, path: PathKey) -> Iterator[PathKey]:
    if node == TBS:
        yield path
    elif isinstance(node, dict):
        for key, value in node.items():
            yield from _tbs_paths(value, (*path, key))
    elif isinstance(node, list):
        for index, value in enumerate(node):
            yield from _tbs_paths(value, (*path, index))


# --- tailoring and references ----------------------------------------------------------------


def tailoring_entries(review: Review) -> Iterator[Finding]:
    """Tailoring names clauses that exist, once each."""
    seen: set[str] = set()
    for index, entry in enumerate(review.spec.tailoring):
        path = ("tailoring", index, "clause")
        if catalogue().get(entry.clause) is None:
            yield review.finding(
                "error",
                "TAILORING-UNKNOWN-CLAUSE",
                f"tailoring names clause '{entry.clause}', which the standard does not have",
                path=path,
                hint=_clause_hint(entry.clause),
            )
        if entry.clause in seen:
            yield review.finding(
                "error",
                "TAILORING-DUPLICATE",
                f"clause '{entry.clause}' is tailored twice",
                path=path,
                hint="keep one entry per clause",
            )
        seen.add(entry.clause)


def _clause_hint(clause_id: str) -> str:
    close = difflib.get_close_matches(clause_id, catalogue().ids, n=1, cutoff=0.6)
    return f"did you mean '{close[0]}'?" if close else "list the clauses with `ecssgyro clauses`"


def requirement_identity(review: Review) -> Iterator[Finding]:
    """Unique ids; clauses that exist and fit the metric; references to named parts."""
    seen: dict[str, int] = {}
    spec = review.spec
    condition_names = set(spec.conditions or {})
    output_names = {output.name for output in _listed(spec.outputs)}
    for index, requirement in review.requirements():
        base = ("requirements", index)
        if requirement.id in seen:
            yield review.finding(
                "error",
                "REQ-DUPLICATE-ID",
                f"requirement id '{requirement.id}' is used twice (first at "
                f"requirements[{seen[requirement.id]}])",
                path=(*base, "id"),
                hint="give each requirement its own id",
            )
        seen.setdefault(requirement.id, index)
        clause_id = requirement.traced_clause
        if not clause_id:
            yield review.finding(
                "error",
                "REQ-UNKNOWN-CLAUSE",
                f"{requirement.id} traces to no clause",
                path=base,
                hint="add 'clause:' with the clause of ECSS-E-ST-60-21C it implements",
            )
        elif catalogue().get(clause_id) is None:
            yield review.finding(
                "error",
                "REQ-UNKNOWN-CLAUSE",
                f"{requirement.id} traces to clause '{clause_id}', which the standard lacks",
                path=(*base, "clause"),
                hint=_clause_hint(clause_id),
            )
        elif requirement.clause and not _clause_fits(requirement):
            info = requirement.metric_info
            yield review.finding(
                "warning",
                "REQ-CLAUSE-METRIC",
                f"{requirement.id} measures {info.name} (clause {info.clause}) but traces to "
                f"{requirement.clause}",
                path=(*base, "clause"),
                clause=requirement.clause,
                hint=f"trace it to {info.clause} or choose the metric of {requirement.clause}",
            )
        conditions = spec.effective(requirement).conditions
        if conditions is not None and conditions not in condition_names:
            yield review.finding(
                "error",
                "REQ-UNKNOWN-CONDITIONS",
                f"{requirement.id} holds under conditions '{conditions}', which 'conditions' "
                "does not define",
                path=(*base, "conditions")
                if requirement.conditions
                else ("defaults", "conditions"),
                hint=f"define conditions.{conditions} or use one of: "
                f"{', '.join(sorted(condition_names)) or '(none defined)'}",
            )
        output = requirement.output if isinstance(requirement, WithOutput) else None
        if output is not None and output not in output_names and output != TBS:
            yield review.finding(
                "error",
                "REQ-UNKNOWN-OUTPUT",
                f"{requirement.id} refers to output '{output}', which 'outputs' does not list",
                path=(*base, "output"),
                hint=f"use one of: {', '.join(sorted(output_names)) or '(no outputs listed)'}",
            )


def declared_axes(spec: Spec) -> list[str]:
    """The sensing axes the spec names (configuration.axis_names), in its order."""
    configuration = spec.configuration
    names = configuration.axis_names if configuration is not None else None
    return list(names or [])


def axes_and_outputs(review: Review) -> Iterator[Finding]:
    """Requirements name axes the spec declares; every declared axis and output is covered
    where the standard asks for each of them (5.4.1: each axis; 4.9.1d: each output)."""
    spec = review.spec
    axes = declared_axes(spec)
    default_axes = spec.defaults.axes
    if default_axes is not None:
        yield from _unknown_axes(review, "the defaults", default_axes, axes, ("defaults", "axes"))
    covered: dict[str, set[str]] = {}
    for index, requirement in review.requirements():
        own = requirement.axes
        if own is not None:
            path = ("requirements", index, "axes")
            yield from _unknown_axes(review, requirement.id, own, axes, path)
        chosen = spec.effective(requirement).axes
        if requirement.metric_info.clause.startswith("5.4."):
            covered.setdefault(requirement.metric, set()).update(axes if chosen is None else chosen)
    for metric, named in sorted(covered.items()):
        missing = [axis for axis in axes if axis not in named]
        if missing and named & set(axes):
            first = next(i for i, r in review.requirements(metric))
            yield review.finding(
                "warning",
                "REQ-AXES-UNCOVERED",
                f"{metric} is required on axis {', '.join(sorted(named & set(axes)))} only; "
                f"axis {', '.join(missing)} of the {len(axes)} declared has no requirement",
                path=("requirements", first, "axes"),
                clause="5.4.1",
                hint="the performance metrics apply to each axis: add the missing axes to "
                "'axes:', or a requirement for them",
            )
    yield from _outputs_covered(review)


def _unknown_axes(
    review: Review, who: str, named: list[str], axes: list[str], path: PathKey
) -> Iterator[Finding]:
    unknown = [axis for axis in named if axis not in axes]
    if not unknown:
        return
    yield review.finding(
        "error",
        "REQ-UNKNOWN-AXIS",
        f"{who} names axis {', '.join(unknown)}, which configuration.axis_names does not list",
        path=path,
        hint=f"use the declared axes: {', '.join(axes)}"
        if axes
        else "name the axes in configuration.axis_names",
    )


def _outputs_covered(review: Review) -> Iterator[Finding]:
    """A bandwidth for every declared output (4.9.1d), and raw data beside the filtered or
    compensated data of a unit that processes its measurement (4.9.1c)."""
    outputs = [output for output in _listed(review.spec.outputs) if output.name != TBS]
    if not outputs:
        return
    named = {
        requirement.output
        for _, requirement in review.requirements("output.bandwidth")
        if isinstance(requirement, WithOutput)
    }
    missing = [output.name for output in outputs if output.name not in named]
    if missing:
        yield review.finding(
            "warning",
            "REQ-OUTPUT-BANDWIDTH",
            f"no output.bandwidth requirement for output {', '.join(missing)}: the spec gives a "
            "bandwidth for each output it declares (4.9.1d)",
            path=("outputs",),
            clause="4.9.1d",
            hint="add an output.bandwidth requirement naming each of them in 'output:'",
        )
    processed = [output.name for output in outputs if output.processing != "raw"]
    if processed and all(output.processing != "raw" for output in outputs):
        yield review.finding(
            "warning",
            "REQ-NO-RAW-OUTPUT",
            f"the unit processes its measurement (output {', '.join(processed)}) but the spec "
            "declares no raw output: both raw and processed data are to be provided (4.9.1c)",
            path=("outputs",),
            clause="4.9.1c",
            hint="declare the raw output beside the processed one (processing: raw)",
        )


def _clause_fits(requirement: Requirement) -> bool:
    info = requirement.metric_info
    if not info.clause:
        return True
    wanted = requirement.clause or ""
    allowed = (info.clause, *info.also)
    return any(
        wanted == clause or _section(wanted) == _section(clause) or clause.startswith(wanted)
        for clause in allowed
    )


def _section(clause_id: str) -> str:
    """Both sides of the comparison are catalogue clauses (checked before, and by a test)."""
    return catalogue()[clause_id].section


# --- wording (ECSS-E-ST-10-06) ---------------------------------------------------------------

#: The vague terms of ECSS-E-ST-10-06 8.3.3a, with the inflections engineers write.
BANNED_TERMS: tuple[str, ...] = (
    "and/or",
    "etc",
    "goal",
    "shall be included but not limited to",
    "relevant",
    "necessary",
    "appropriate",
    "as far as possible",
    "optimize",
    "minimize",
    "maximize",
    "typical",
    "rapid",
    "user-friendly",
    "easy",
    "sufficient",
    "enough",
    "suitable",
    "satisfactory",
    "adequate",
    "quick",
    "first rate",
    "best possible",
    "great",
    "small",
    "large",
    "state of the art",
)

_INFLECTIONS = {
    "optimize": r"optimi[sz](?:e|es|ed|ing|ation)",
    "minimize": r"minimi[sz](?:e|es|ed|ing|ation)",
    "maximize": r"maximi[sz](?:e|es|ed|ing|ation)",
    "typical": r"typical(?:ly)?",
    "rapid": r"rapid(?:ly)?",
    "easy": r"eas(?:y|ily|ier)",
    "sufficient": r"sufficient(?:ly)?",
    "suitable": r"suitabl[ey]",
    "adequate": r"adequate(?:ly)?",
    "quick": r"quick(?:ly|er)?",
    "small": r"small(?:er|est)?",
    "large": r"large(?:r|st)?",
    "great": r"great(?:er|est|ly)?",
    "etc": r"etc\.?",
    "goal": r"goals?",
    "appropriate": r"appropriate(?:ly)?",
    "necessary": r"necessar(?:y|ily)",
    "satisfactory": r"satisfactor(?:y|ily)",
}


def _banned_pattern(term: str) -> re.Pattern[str]:
    body = _INFLECTIONS.get(term, re.escape(term).replace(r"\ ", r"\s+"))
    return re.compile(rf"(?<![\w-]){body}(?![\w-])", re.IGNORECASE)


_BANNED = [(term, _banned_pattern(term)) for term in BANNED_TERMS]


def banned_terms_in(text: str) -> list[str]:
    """The banned terms a free-text statement uses, in the order of the list."""
    return [term for term, pattern in _BANNED if pattern.search(text)]


def wording(review: Review) -> Iterator[Finding]:
    """Free-text statements avoid the vague terms; every requirement can be verified."""
    spec = review.spec
    texts: list[tuple[PathKey, str]] = []
    for index, requirement in review.requirements():
        statement = requirement.text if isinstance(requirement, WithText) else None
        for name, value in (("text", statement), ("title", requirement.title)):
            if isinstance(value, str):
                texts.append((("requirements", index, name), value))
    for index, entry in enumerate(spec.tailoring):
        if entry.text:
            texts.append((("tailoring", index, "text"), entry.text))
    for path, text in texts:
        for term in banned_terms_in(text):
            yield review.finding(
                "error" if path[-1] == "text" else "warning",
                "WORDING-BANNED-TERM",
                f"'{term}' is too vague for a requirement (ECSS-E-ST-10-06 8.3.3a)",
                path=path,
                hint="state a verifiable value or condition instead",
            )
    for index, requirement in review.requirements():
        base = ("requirements", index)
        if not spec.effective(requirement).verification:
            yield review.finding(
                "error",
                "REQ-NO-METHOD",
                f"{requirement.id} has no verification method",
                path=base,
                hint="add 'verification: [test]' (or analysis, review-of-design, inspection), "
                "or set defaults.verification",
            )
        info = requirement.metric_info
        if info.dimension is not None and requirement.limit is None:
            yield review.finding(
                "error",
                "REQ-NO-TOLERANCE",
                f"{requirement.id} ({info.name}) gives no limit",
                path=base,
                hint=f"add 'limit:' as {' or '.join(info.dimensions)}, or 'limit: TBS' for now",
            )
        performance = spec.effective(requirement).performance_type
        if info.family in {"bias", "scale-factor", "misalignment"} and not performance:
            yield review.finding(
                "warning",
                "REQ-NO-PERFORMANCE-TYPE",
                f"{requirement.id} does not say whether its limit is a max, a 1-sigma, a "
                "percentile or a peak-to-peak value",
                path=base,
                hint="add 'performance_type:' or set defaults.performance_type",
            )


# --- consistency -----------------------------------------------------------------------------

#: Gaussian confidence of the percentile performance types (5.1.1 notes).
_TYPE_CONFIDENCE = {"1-sigma": 0.6827, "68%": 0.68, "95%": 0.95, "99.7%": 0.997}


def confidence_against_type(review: Review) -> Iterator[Finding]:
    """A percentile performance type and a confidence level that disagree (5.1.1)."""
    spec = review.spec
    for index, requirement in review.requirements():
        kind = spec.effective(requirement).performance_type
        level = spec.effective(requirement).confidence_level
        if kind in _TYPE_CONFIDENCE and isinstance(level, float):
            implied = _TYPE_CONFIDENCE[kind]
            if abs(level - implied) > 0.006:
                yield review.finding(
                    "error",
                    "CONS-CONFIDENCE-TYPE",
                    f"{requirement.id}: performance type {kind} means a {100 * implied:g} % bound, "
                    f"but the confidence level asked is {100 * level:g} %",
                    path=("requirements", index),
                    hint="make the performance type and the confidence level agree (95 % is "
                    "2 sigma, 99.7 % is 3 sigma for a Gaussian)",
                )


#: A bound that typically exceeds the ensemble's own value this many times makes the verdict
#: impossible in practice: no ensemble near its limit can be found compliant.
IMPOSSIBLE_INFLATION = 10.0


def confidence_reachable(review: Review) -> Iterator[Finding]:
    """A confidence level the verdict can reach with the agreed ensemble (5.1.1, 5.1.2b,
    docs/statistics.md): at least 50 %; over the ensemble of sensors, a sample that supports
    a distribution-free bound, or at least a normal one that is not impossibly wide."""
    spec = review.spec
    default = spec.defaults.confidence_level
    if isinstance(default, float) and default <= LOWEST_CONFIDENCE:
        yield _low_confidence(review, default, ("defaults", "confidence_level"), "defaults")
    sensors = spec.ensemble.sensors if spec.ensemble is not None else None
    for index, requirement in review.requirements():
        effective = spec.effective(requirement)
        level = effective.confidence_level
        if not isinstance(level, float):
            continue
        base = ("requirements", index)
        own = requirement.confidence_level
        if isinstance(own, float) and own <= LOWEST_CONFIDENCE:
            yield _low_confidence(review, own, (*base, "confidence_level"), requirement.id)
        kind = effective.performance_type
        if (
            effective.statistical_interpretation != "ensemble"
            or not isinstance(sensors, int)
            or kind not in {"1-sigma", *COVERAGE}
            or level <= LOWEST_CONFIDENCE
        ):
            continue
        yield from _ensemble_size(review, requirement, base, kind, level, sensors)


def _low_confidence(review: Review, level: float, path: PathKey, who: str) -> Finding:
    return review.finding(
        "warning",
        "CONS-CONFIDENCE-LOW",
        f"{who}: a {percent(level)} confidence level bounds nothing (a bound at 50 % is the "
        "estimate itself)" + ("; verdicts use 50 %" if level < LOWEST_CONFIDENCE else ""),
        path=path,
        clause="5.1.1",
        hint="give the confidence the customer needs, e.g. 95 % or 99.7 %",
    )


def _ensemble_size(
    review: Review, requirement: Requirement, base: PathKey, kind: str, level: float, sensors: int
) -> Iterator[Finding]:
    """The sensors of the agreed ensemble against what a bound over them needs."""
    what = f"{requirement.id}: a {kind} value over the ensemble at {percent(level)} confidence"
    inflation = bound_inflation(sensors, kind, level)
    if inflation is None or inflation >= IMPOSSIBLE_INFLATION:
        why = (
            "one sensor shows no spread"
            if inflation is None
            else f"the bound from {sensors} sensors typically exceeds the ensemble's own value "
            f"{inflation:.3g} times, so no ensemble near the limit can be found compliant"
        )
        yield review.finding(
            "error",
            "CONS-ENSEMBLE-SIZE",
            f"{what} cannot be verified in practice: {why}",
            path=base,
            clause="5.1.2b",
            hint="agree a larger ensemble, a lower confidence level, or a temporal or mixed "
            "interpretation whose sample is each sensor's observations",
        )
        return
    if kind not in COVERAGE:
        return
    needed = distribution_free_size(COVERAGE[kind], level)
    if sensors < needed:
        yield review.finding(
            "warning",
            "CONS-DISTRIBUTION-FREE",
            f"{what} needs {needed} sensors for a distribution-free bound; with {sensors} the "
            f"verdict rests on a normal assumption, its bound typically {inflation:.3g} times the "
            "ensemble's own value",
            path=base,
            clause="5.1.2b",
            hint=f"agree an ensemble of {needed} sensors, or accept the normal assumption the "
            "verdict will state",
        )


def anti_aliasing(review: Review) -> Iterator[Finding]:
    """Fr below half the sampling frequency and above the output bandwidth (5.4.10.1)."""
    spec = review.spec
    fs = review.sampling_frequency()
    filter_frequencies: list[tuple[PathKey, float, str]] = []
    if spec.anti_aliasing is not None and isinstance(spec.anti_aliasing.filter_frequency, Quantity):
        filter_frequencies.append(
            (
                ("anti_aliasing", "filter_frequency"),
                spec.anti_aliasing.filter_frequency.si,
                spec.anti_aliasing.filter_frequency.text,
            )
        )
    for index, requirement in review.requirements("anti-aliasing.template"):
        value = with_parameters(requirement, WithFilterFrequency).filter_frequency
        if isinstance(value, Quantity):
            filter_frequencies.append(
                (("requirements", index, "filter_frequency"), value.si, value.text)
            )
    if len({round(f, 9) for _, f, _ in filter_frequencies}) > 1:
        yield review.finding(
            "error",
            "CONS-AA-FREQUENCY",
            "the anti-aliasing filter frequency differs between "
            + " and ".join(format_path(p) for p, _, _ in filter_frequencies),
            path=filter_frequencies[-1][0],
            hint="give one filter frequency Fr",
        )
    for path, fr, text in filter_frequencies:
        if fs is not None and fr >= fs / 2:
            yield review.finding(
                "error",
                "CONS-AA-NYQUIST",
                f"filter frequency {text} is not below half the measurement frequency "
                f"({fs / 2:g} Hz)",
                path=path,
                clause="5.4.10.2a",
                hint="lower Fr or raise timing.measurement_frequency",
            )
    if not filter_frequencies:
        return
    lowest_fr = min(fr for _, fr, _ in filter_frequencies)
    for index, requirement in review.requirements("output.bandwidth"):
        bandwidth = _si(requirement.limit)
        if bandwidth is not None and bandwidth > lowest_fr:
            yield review.finding(
                "error",
                "CONS-AA-BANDWIDTH",
                f"{requirement.id} asks for {requirement.limit} of bandwidth, above the "
                f"anti-aliasing filter frequency {lowest_fr:g} Hz",
                path=("requirements", index, "limit"),
                clause="5.4.10.1a",
                hint="the filter attenuates above Fr: ask for a bandwidth at or below Fr",
            )


def allan_test_duration(review: Review) -> Iterator[Finding]:
    """An Allan template's test long enough for the accuracy asked (5.4.3.3c, IEEE 952 C-22)."""
    for index, requirement in review.requirements("noise.adev-template"):
        template = with_parameters(requirement, WithAdevPoints)
        points = _listed(template.points)
        if not points:
            continue
        longest_tau = max(point.tau.si for point in points)
        asked = _si(with_parameters(requirement, WithEstimateAccuracy).estimate_accuracy)
        accuracy = asked or 0.25
        needed = longest_tau * (1.0 + 1.0 / (2.0 * accuracy**2))
        duration = _si(with_parameters(requirement, WithTestDuration).test_duration)
        path = ("requirements", index)
        if duration is None:
            yield review.finding(
                "info",
                "CONS-ALLAN-DURATION",
                f"{requirement.id}: a test of at least {needed:g} s is needed for "
                f"{100 * accuracy:g} % accuracy at tau = {longest_tau:g} s",
                path=path,
                clause="5.4.3.3c",
                hint="state 'test_duration:' so the test plan is sized",
            )
        elif duration < needed:
            yield review.finding(
                "error",
                "CONS-ALLAN-DURATION",
                f"{requirement.id}: a {duration:g} s test gives "
                f"{100 / math.sqrt(2 * max(duration / longest_tau - 1, 1e-9)):.0f} % accuracy at "
                f"tau = {longest_tau:g} s; {100 * accuracy:g} % needs {needed:g} s",
                path=(*path, "test_duration"),
                clause="5.4.3.3c",
                hint="lengthen the test or shorten the longest tau of the template",
            )


def bias_time_within_allan(review: Review) -> Iterator[Finding]:
    """The bias observation time T within the Allan analysis interval (5.4.2.1 note)."""
    taus = [
        point.tau.si
        for _, requirement in review.requirements("noise.adev-template")
        for point in _listed(with_parameters(requirement, WithAdevPoints).points)
    ]
    if not taus:
        return
    longest = max(taus)
    for index, requirement in review.requirements("bias.*"):
        observation = (
            requirement.observation_time if isinstance(requirement, WithObservationTime) else None
        )
        if isinstance(observation, Quantity) and observation.si > longest:
            yield review.finding(
                "warning",
                "CONS-BIAS-T-TAU",
                f"{requirement.id}: observation time {observation} is beyond the longest Allan "
                f"tau of the noise template ({longest:g} s)",
                path=("requirements", index, "observation_time"),
                clause="5.4.2.1c",
                hint="choose T within the Allan range, ideally at the Allan minimum",
            )


def quantisation(review: Review) -> Iterator[Finding]:
    """The output LSB against the quantisation-noise limit and the register (5.4.11 notes)."""
    spec = review.spec
    fs = review.sampling_frequency()
    outputs = {output.name: output for output in _listed(spec.outputs)}
    q_limits = [
        (index, r) for index, r in review.requirements("noise.quantisation") if _si(r.limit)
    ]
    for index, requirement in review.requirements("output.quantisation"):
        lsb = requirement.limit
        if not isinstance(lsb, Quantity):
            continue
        named = requirement.output if isinstance(requirement, WithOutput) else None
        output = outputs.get(named or "")
        angle_lsb = lsb.si if lsb.dimension == "angle" else (lsb.si / fs if fs else None)
        path = ("requirements", index, "limit")
        for _, q_requirement in q_limits:
            q_max = _si(q_requirement.limit)
            if angle_lsb is not None and q_max is not None and angle_lsb / math.sqrt(12) > q_max:
                yield review.finding(
                    "error",
                    "CONS-QUANTISATION-NOISE",
                    f"{requirement.id}: an LSB of {lsb} alone gives Q = LSB/sqrt(12) = "
                    f"{angle_lsb / math.sqrt(12) * 206264.806:.3g} arcsec, above "
                    f"{q_requirement.id}'s limit {q_requirement.limit}",
                    path=path,
                    clause="5.4.11.1a",
                    hint="make the data quantisation finer or relax the Q limit",
                )
        if output is None or output.register_bits is None:
            continue
        input_range = _input_range(review, requirement)
        rate_lsb = lsb.si if lsb.dimension == "angular rate" else (lsb.si * fs if fs else None)
        if input_range is None or rate_lsb is None:
            continue
        # counts per sample: the rate register holds range/LSB_rate, an increment register
        # range/fs per sample in LSB_angle = LSB_rate/fs: the same number either way.
        counts = input_range / rate_lsb
        capacity = 2 ** (output.register_bits - 1 if output.signed else output.register_bits)
        if counts > capacity:
            needed = math.ceil(math.log2(counts)) + (1 if output.signed else 0)
            yield review.finding(
                "error",
                "CONS-REGISTER-SIZE",
                f"output '{output.name}': the input range needs {counts:.3g} LSB per sample, a "
                f"{output.register_bits}-bit register holds {capacity:g}",
                path=path,
                clause="5.4.11.1a",
                hint=f"use at least {needed} bits, a coarser LSB or a higher sampling frequency",
            )


def _input_range(review: Review, requirement: Requirement) -> float | None:
    spec = review.spec
    sets = spec.conditions or {}
    name = spec.effective(requirement).conditions
    chosen = [sets[name]] if name in sets else list(sets.values())
    ranges = [c.input_range.si for c in chosen if isinstance(c.input_range, Quantity)]
    return max(ranges) if ranges else None


def start_up_within_warm_up(review: Review) -> Iterator[Finding]:
    """Start-up ends before warm-up does (Figure 4-1): both count from switch-on."""
    start_ups = [(i, r) for i, r in review.requirements("start-up.duration") if _si(r.limit)]
    warm_ups = [(i, r) for i, r in review.requirements("warm-up.duration") if _si(r.limit)]
    for index, start_up in start_ups:
        for _, warm_up in warm_ups:
            if (_si(start_up.limit) or 0) > (_si(warm_up.limit) or 0):
                yield review.finding(
                    "error",
                    "CONS-STARTUP-WARMUP",
                    f"start-up duration {start_up.limit} ({start_up.id}) exceeds the warm-up "
                    f"duration {warm_up.limit} ({warm_up.id})",
                    path=("requirements", index, "limit"),
                    clause="4.4.1a",
                    hint="both count from switch-on: start-up ends within warm-up",
                )


# --- values no gyro or test can have -------------------------------------------------------

#: Quantities that are durations or frequencies of a test or of the unit: never zero or less.
_POSITIVE_DIMENSIONS = ("time", "frequency")


def _quantities(node: Any, path: PathKey) -> Iterator[tuple[PathKey, Quantity]]:
    """Every Quantity of a spec with the path its YAML keys give (aliases as written)."""
    if isinstance(node, Quantity):
        yield path, node
    elif isinstance(node, BaseModel):
        for name, info in type(node).model_fields.items():
            yield from _quantities(getattr(node, name), (*path, info.alias or name))
    elif dataclasses.is_dataclass(node) and not isinstance(node, type):
        for item in dataclasses.fields(node):
            yield from _quantities(getattr(node, item.name), (*path, item.name))
    elif isinstance(node, list | tuple):
        for index, item in enumerate(node):
            yield from _quantities(item, (*path, index))
    elif isinstance(node, dict):
        for key, item in node.items():
            yield from _quantities(item, (*path, key))


def _impossible(path: PathKey, quantity: Quantity) -> tuple[str, str] | None:
    """(what is wrong, how to fix it) for a value no unit or test can have, else None."""
    if not math.isfinite(quantity.si):
        return f"'{quantity.text}' is not a finite number", "write a finite value with its unit"
    if quantity.dimension == "temperature" and quantity.si < 0.0:
        return f"{quantity.text} is below absolute zero", "check the value and its unit"
    if path[0] == "requirements" and path[-1] == "limit" and quantity.si <= 0.0:
        return (
            f"a limit of {quantity.text}: the measured magnitude is never below zero, so the "
            "limit can never be met (or is always met)",
            "write the limit as a positive magnitude",
        )
    if quantity.dimension in _POSITIVE_DIMENSIONS and quantity.si <= 0.0:
        return f"{quantity.text} is not a positive {quantity.dimension}", "write a positive value"
    if "deadband" in str(path[-1]) and quantity.si < 0.0:
        return f"a negative deadband ({quantity.text})", "a deadband is a positive width"
    return None


def impossible_values(review: Review) -> Iterator[Finding]:
    """Values no gyro or test can have: non-finite numbers, temperatures below 0 K,
    non-positive limits, durations and frequencies, negative deadbands, and transformation
    matrices with a non-finite entry or a row of zeros (an axis that senses nothing)."""
    for path, quantity in _quantities(review.spec, ()):
        wrong = _impossible(path, quantity)
        if wrong is not None:
            yield review.finding(
                "error",
                "VALUE-IMPOSSIBLE",
                f"{format_path(path)}: {wrong[0]}",
                path=path,
                hint=wrong[1],
            )
    matrix = getattr(review.spec.configuration, "transformation_matrix", None)
    if isinstance(matrix, list):
        for row_index, row in enumerate(matrix):
            if not all(math.isfinite(value) for value in row) or not any(row):
                yield review.finding(
                    "error",
                    "VALUE-IMPOSSIBLE",
                    f"transformation matrix row {row_index + 1} {row} is not a direction",
                    path=("configuration", "transformation_matrix", row_index),
                    hint="each row is the unit vector of one sensing axis",
                )


RULES: tuple[Rule, ...] = (
    completeness,
    tbs_values,
    tailoring_entries,
    requirement_identity,
    axes_and_outputs,
    wording,
    confidence_against_type,
    confidence_reachable,
    anti_aliasing,
    allan_test_duration,
    bias_time_within_allan,
    quantisation,
    start_up_within_warm_up,
    impossible_values,
)

#: Every code a rule can give, for the documentation and the broken-spec test.
FINDING_CODES: tuple[str, ...] = (
    "SCHEMA",
    "COMPLETENESS",
    "TBS",
    "TAILORING-UNKNOWN-CLAUSE",
    "TAILORING-DUPLICATE",
    "REQ-DUPLICATE-ID",
    "REQ-UNKNOWN-CLAUSE",
    "REQ-CLAUSE-METRIC",
    "REQ-UNKNOWN-CONDITIONS",
    "REQ-UNKNOWN-OUTPUT",
    "WORDING-BANNED-TERM",
    "REQ-NO-METHOD",
    "REQ-NO-TOLERANCE",
    "REQ-NO-PERFORMANCE-TYPE",
    "CONS-CONFIDENCE-TYPE",
    "CONS-CONFIDENCE-LOW",
    "CONS-ENSEMBLE-SIZE",
    "CONS-DISTRIBUTION-FREE",
    "CONS-AA-FREQUENCY",
    "CONS-AA-NYQUIST",
    "CONS-AA-BANDWIDTH",
    "CONS-ALLAN-DURATION",
    "CONS-BIAS-T-TAU",
    "CONS-QUANTISATION-NOISE",
    "CONS-REGISTER-SIZE",
    "CONS-STARTUP-WARMUP",
    "VALUE-IMPOSSIBLE",
)
