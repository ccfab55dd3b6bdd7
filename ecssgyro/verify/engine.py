"""The verification engine: spec x campaign -> one verdict per requirement, with evidence.

For each requirement the engine chooses how it can be verified (tailored out, still TBS,
by a test procedure on the campaign's records, or by the campaign's documents), runs every
record analysis once however many requirements share it, evaluates the values by
performance type, statistical interpretation and worst-case unit (5.1.2a), adds declared
EOL allowances, and rolls the verdicts up to every clause of the standard.
"""

from __future__ import annotations

import dataclasses
import math
import re
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import Executor, ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np

from ecssgyro.core.errors import AnalysisError, EcssGyroError, RecordError, UnitError
from ecssgyro.core.quantities import TBS, Quantity
from ecssgyro.core.units import from_si, parse_quantity, to_si
from ecssgyro.core.version import __version__
from ecssgyro.data.campaign import CampaignRecord, load_campaign
from ecssgyro.data.declared import Declared, declared_of
from ecssgyro.data.digest import record_sha256, sha256_of
from ecssgyro.data.remote import is_url
from ecssgyro.spec.compliance_statement import LoadedStatement
from ecssgyro.spec.deviations import LoadedRegister
from ecssgyro.spec.loader import LoadedSpec
from ecssgyro.spec.model import Requirement
from ecssgyro.standard import catalogue
from ecssgyro.verify.analyses import run_task
from ecssgyro.verify.evidence import ensemble_status, life_basis, weigh_evidence
from ecssgyro.verify.judging import Judgement
from ecssgyro.verify.plot_data import PlotData
from ecssgyro.verify.procedures.base import Context, NotVerifiable, Procedure
from ecssgyro.verify.procurement import roll_up, with_statement_documents
from ecssgyro.verify.registry import PROCEDURES
from ecssgyro.verify.results import (
    VERDICT_ORDER,
    AxisResult,
    ClauseStatus,
    DocumentEvidence,
    Measured,
    RecordEvidence,
    RequirementResult,
    Results,
    Source,
    UnitValue,
    Verdict,
    VerdictStatistics,
    summary_of,
)
from ecssgyro.verify.statistics import Bound, Confidence, assess, confidence_of
from ecssgyro.verify.statistics import verdict as decide_verdict
from ecssgyro.verify.tasks import Outcome, RecordTask

Progress = Callable[[int, int, RecordTask, Outcome], None]

#: Metrics whose procedure reads the start-up or warm-up phase itself.
_PHASE_AWARE: frozenset[str] = frozenset(
    {
        "start-up.duration",
        "start-up.rate-error",
        "warm-up.duration",
        "warm-up.integrated-drift",
        "bias.compensated",
        "bias.uncompensated",
    }
)


@dataclass
class _Pending:
    """A requirement waiting for its record analyses."""

    requirement: Requirement
    procedure: Procedure
    plan: list[tuple[CampaignRecord, RecordTask]]


def verify(
    loaded: LoadedSpec,
    campaign_path: Path | str,
    *,
    only: Sequence[str] = (),
    jobs: int = 1,
    executor: Executor | None = None,
    progress: Progress | None = None,
    statement: LoadedStatement | None = None,
    register: LoadedRegister | None = None,
) -> Results:
    """Verify every requirement of a spec (or those in `only`) against a campaign; with a
    supplier's statement of compliance, roll its answers, documents and the register's
    waivers up over the verdicts (verify/procurement.py)."""
    campaign_path = Path(campaign_path)
    campaign = load_campaign(campaign_path)
    if statement is not None:
        campaign = with_statement_documents(campaign, statement.statement, loaded.spec)
    context = Context(loaded.spec, campaign, campaign_path)
    spec = loaded.spec
    unknown = [i for i in only if i not in {r.id for r in spec.requirements}]
    if unknown:
        raise EcssGyroError(
            f"requirements asked for that the spec does not have: {', '.join(unknown)}",
            hint="give ids from the spec's requirements list",
        )
    chosen = [r for r in spec.requirements if not only or r.id in only]
    results: dict[str, RequirementResult] = {}
    pending: list[_Pending] = []
    for requirement in chosen:
        early = _without_records(requirement, context)
        if early is not None:
            results[requirement.id] = early
            continue
        make = PROCEDURES[requirement.metric]
        procedure = make()
        try:
            plan = procedure.plan(requirement, _for_axes(requirement, context))
        except NotVerifiable as reason:
            results[requirement.id] = _by_documents(requirement, context, str(reason), tested=True)
            continue
        pending.append(_Pending(requirement, procedure, plan))
    _check_files_exist(pending, campaign_path)
    declared = {
        task: declared_of(record, campaign_path) for item in pending for record, task in item.plan
    }
    outcomes = _run(declared, jobs, executor, progress)
    _check_readable(outcomes)
    hashes: dict[str, str] = {}
    for item in pending:
        pairs = [(record, outcomes[task]) for record, task in item.plan]
        try:
            judgement = item.procedure.judge(item.requirement, context, pairs)
        except NotVerifiable as reason:
            results[item.requirement.id] = _by_documents(
                item.requirement, context, str(reason), tested=True
            )
            continue
        result = _evaluate(item, judgement, context, pairs, hashes)
        if item.procedure.per_axis and len({record.axis for record, _ in pairs}) > 1:
            result = _worst_axis(item, result, context, pairs, hashes)
        results[item.requirement.id] = _with_missing_evidence(result, pairs)
    ordered = [results[r.id] for r in chosen]
    verified = Results(
        tool=f"ecssgyro {__version__}",
        spec=Source(
            path=str(loaded.path),
            sha256=sha256_of(loaded.path),
            id=spec.document.id,
            issue=spec.document.issue,
            date=spec.document.date,
        ),
        campaign=Source(
            path=str(campaign_path), sha256=sha256_of(campaign_path), id=campaign.campaign
        ),
        ensemble=ensemble_status(spec, campaign),
        summary=summary_of(r.verdict for r in ordered),
        requirements=ordered,
        clauses=_clause_statuses(loaded, ordered),
    )
    if statement is None:
        return verified
    return roll_up(verified, spec, statement, register)


def _for_axes(requirement: Requirement, context: Context) -> Context:
    """The context a requirement is planned in: the campaign's records of its axes only."""
    axes = context.spec.effective(requirement).axes
    return context if axes is None else dataclasses.replace(context, axes=frozenset(axes))


def _worst_axis(
    item: _Pending,
    pooled: RequirementResult,
    context: Context,
    pairs: Sequence[tuple[CampaignRecord, Outcome]],
    hashes: dict[str, str],
) -> RequirementResult:
    """Each sensing axis judged on its own records (5.4.1: the error equation holds for each
    axis), the worst deciding: values of different axes are never pooled into one sample.
    The evidence, the plot and each unit's value (its worst over the axes) stay those of
    every axis."""
    per_axis: list[tuple[AxisResult, RequirementResult]] = []
    for axis in sorted({record.axis for record, _ in pairs}):
        mine = [(record, outcome) for record, outcome in pairs if record.axis == axis]
        try:
            judgement = item.procedure.judge(item.requirement, context, mine)
        except NotVerifiable as reason:
            result = _by_documents(item.requirement, context, str(reason), tested=True)
        else:
            result = _evaluate(item, judgement, context, mine, hashes)
        result = _with_missing_evidence(result, mine)
        summary = AxisResult(
            axis=axis,
            verdict=result.verdict,
            measured=result.measured,
            margin_percent=result.margin_percent,
            worst_unit=result.worst_unit,
            justification=result.justification,
        )
        per_axis.append((summary, result))
    lower = item.requirement.metric_info.bound == "lower"
    summary, deciding = min(per_axis, key=lambda pair: _severity(pair[0], lower))
    axes = ", ".join(s.axis for s, _ in per_axis)
    return deciding.model_copy(
        update={
            "justification": f"axis {summary.axis} decides (the worst of {axes}, each judged "
            f"on its own records, 5.4.1): {deciding.justification}",
            "records": pooled.records,
            "plot": pooled.plot,
            "per_unit": pooled.per_unit,
            "per_axis": [s for s, _ in per_axis],
            "deciding_axis": summary.axis,
        }
    )


def _severity(result: AxisResult, lower: bool) -> tuple[int, float, float]:
    """Worst first: the verdict's rank, then the smaller margin, then the value furthest
    beyond the limit's side (the largest for an upper bound, the smallest for a lower); an
    axis without a value comes last among those of its verdict."""
    margin = math.inf if result.margin_percent is None else result.margin_percent
    if result.measured is None or not math.isfinite(result.measured.si):
        value = math.inf
    else:
        value = result.measured.si if lower else -abs(result.measured.si)
    return VERDICT_ORDER.index(result.verdict), margin, value


def _check_files_exist(pending: list[_Pending], campaign_path: Path) -> None:
    """Every record the plan needs is there, before any analysis starts."""
    missing = sorted(
        {
            record.file
            for item in pending
            for record, task in item.plan
            if not is_url(task.path) and not Path(task.path).is_file()
        }
    )
    if missing:
        more = f" (and {len(missing) - 1} more)" if len(missing) > 1 else ""
        raise RecordError(
            f"{campaign_path}: record file {missing[0]} does not exist{more}",
            hint="restore the file or remove its entry from the campaign; nothing was written",
        )


def _check_readable(outcomes: dict[RecordTask, Outcome]) -> None:
    """A record that cannot be read is an input error, not a verdict."""
    broken = sorted({(o.problem or "", o.hint) for o in outcomes.values() if o.unreadable}, key=str)
    if broken:
        message, hint = broken[0]
        more = f"; {len(broken) - 1} more records cannot be read" if len(broken) > 1 else ""
        raise RecordError(
            f"{message}{more}; no results written",
            hint=hint or "fix the record or remove it from the campaign",
        )


def _run(
    tasks: dict[RecordTask, Declared],
    jobs: int,
    executor: Executor | None,
    progress: Progress | None,
) -> dict[RecordTask, Outcome]:
    """Each distinct task once, its file checked against its campaign entry first, in
    parallel when asked; results keyed by task."""
    unique = list(tasks)
    claims = [tasks[task] for task in unique]
    done: dict[RecordTask, Outcome] = {}
    if executor is None and jobs > 1 and len(unique) > 1:
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            return _collect(pool.map(run_task, unique, claims), unique, progress)
    if executor is not None:
        return _collect(executor.map(run_task, unique, claims), unique, progress)
    for index, task in enumerate(unique, start=1):
        done[task] = run_task(task, tasks[task])
        if progress is not None:
            progress(index, len(unique), task, done[task])
    return done


def _collect(
    outcomes: Iterable[Outcome], tasks: list[RecordTask], progress: Progress | None
) -> dict[RecordTask, Outcome]:
    done: dict[RecordTask, Outcome] = {}
    for index, (task, outcome) in enumerate(zip(tasks, outcomes, strict=True), start=1):
        done[task] = outcome
        if progress is not None:
            progress(index, len(tasks), task, outcome)
    return done


# --- requirements decided without records --------------------------------------------------


@dataclass(frozen=True)
class _Identity:
    """What every verdict on a requirement states about it, whatever decided it."""

    id: str
    clause: str
    metric: str
    title: str
    methods: list[str]
    limit: str | None
    limit_si: float | None
    bound: Literal["upper", "lower"]
    performance_type: str | None
    statistical_interpretation: str | None
    confidence_level: float | None

    def result(self, verdict: Verdict, justification: str, **found: Any) -> RequirementResult:
        """The result of this requirement: its identity, the verdict and what was found."""
        return RequirementResult(
            id=self.id,
            clause=self.clause,
            metric=self.metric,
            title=self.title,
            methods=self.methods,
            limit=self.limit,
            limit_si=self.limit_si,
            bound=self.bound,
            performance_type=self.performance_type,
            statistical_interpretation=self.statistical_interpretation,
            confidence_level=self.confidence_level,
            verdict=verdict,
            justification=justification,
            **found,
        )


def _identity(requirement: Requirement, context: Context) -> _Identity:
    effective = context.spec.effective(requirement)
    level = effective.confidence_level
    return _Identity(
        id=requirement.id,
        clause=requirement.traced_clause,
        metric=requirement.metric,
        title=requirement.title or requirement.metric_info.title,
        methods=list(effective.verification or ["test"]),
        limit=_limit_text(requirement),
        limit_si=requirement.limit.si if isinstance(requirement.limit, Quantity) else None,
        bound=requirement.metric_info.bound,
        performance_type=_text_or_none(effective.performance_type),
        statistical_interpretation=_text_or_none(effective.statistical_interpretation),
        confidence_level=level if isinstance(level, float) else None,
    )


def _text_or_none(value: Any) -> str | None:
    return value if isinstance(value, str) and value != TBS else None


def _has_limit(requirement: Requirement) -> bool:
    """A limit the values are compared with: a quantity or a template of points."""
    return requirement.metric_info.dimension is not None or _limit_text(requirement) is not None


def _limit_text(requirement: Requirement) -> str | None:
    if isinstance(requirement.limit, Quantity):
        return requirement.limit.text
    points = requirement.parameter("points")
    if isinstance(points, list):
        return f"template of {len(points)} points"
    return None


def _without_records(requirement: Requirement, context: Context) -> RequirementResult | None:
    spec = context.spec
    base = _identity(requirement, context)
    tailoring = spec.tailoring_of(requirement.traced_clause)
    if tailoring is not None and tailoring.status == "not-applicable":
        return base.result(
            verdict="not-applicable",
            justification=f"clause {tailoring.clause} is tailored out: {tailoring.rationale}",
        )
    open_items = [
        name
        for name in ("limit", *requirement.metric_info.required)
        if requirement.parameter(name) == TBS
    ]
    if confidence_of(spec, requirement) is None and _has_limit(requirement):
        open_items.append("confidence_level")
    if open_items:
        return base.result(
            verdict="to-be-specified",
            justification=f"the spec still has {', '.join(open_items)} to be specified",
        )
    limit = requirement.limit
    if isinstance(limit, Quantity) and not (math.isfinite(limit.si) and limit.si > 0.0):
        return base.result(
            verdict="not-verified",
            justification=f"a limit of {limit.text} cannot be met or missed by a magnitude; "
            "`ecssgyro check` lists it (VALUE-IMPOSSIBLE)",
        )
    phase = spec.effective(requirement).phase
    if phase in ("warm-up", "start-up") and requirement.metric not in _PHASE_AWARE:
        return _by_documents(
            requirement,
            context,
            f"this version verifies {requirement.metric} in the measurement phase only, not "
            f"over the {phase} phase",
        )
    if requirement.metric not in PROCEDURES or not set(base.methods) & set(
        PROCEDURES[requirement.metric]().methods
    ):
        reason = (
            "verified by " + " and ".join(base.methods) + ", which needs a report"
            if requirement.metric in PROCEDURES
            else "no test procedure in this version for "
            f"{_lower_first(requirement.metric_info.title)} ({requirement.metric})"
        )
        return _by_documents(requirement, context, reason)
    return None


def _by_documents(
    requirement: Requirement, context: Context, reason: str, *, tested: bool = False
) -> RequirementResult:
    """The campaign's declared evidence decides; without any, the requirement is not verified.

    `tested`: the reason is what the test records lack, which says all; otherwise it adds
    that no document was declared either.
    """
    base = _identity(requirement, context)
    entries = [e for e in context.campaign.evidence if e.requirement == requirement.id]
    if not entries:
        return base.result(
            verdict="not-verified",
            justification=reason
            if tested
            else f"{reason}, and the campaign declares no document for it",
        )
    documents = [
        DocumentEvidence(
            document=e.document,
            issue=e.issue,
            method=e.method,
            responsible=e.responsible,
            declared=e.value or e.verdict,
        )
        for e in entries
    ]
    declared = [e for e in entries if e.value]
    if declared and isinstance(requirement.limit, Quantity):
        worst: float | None = None
        for entry in declared:
            try:
                value = to_si(parse_quantity(entry.value or "", requirement.limit.dimension))
            except UnitError as error:
                return base.result(
                    verdict="not-verified",
                    justification=f"declared value of {entry.document} unreadable: {error}",
                    documents=documents,
                )
            worst = value if worst is None else _worse(worst, value, requirement)
        assert worst is not None
        return _verdict_result(
            requirement,
            context,
            base,
            worst,
            None,
            False,
            f"declared by {', '.join(d.document for d in documents)}",
            documents=documents,
        )
    verdicts = {str(e.verdict).lower() for e in entries if e.verdict}
    verdict: Verdict
    if verdicts and verdicts <= {"compliant", "c", "pass", "passed"}:
        verdict, why = "compliant", "declared compliant"
    elif verdicts & {"non-compliant", "nc", "fail", "failed"}:
        verdict, why = "non-compliant", "declared non-compliant"
    else:
        verdict, why = "not-verified", "the evidence declares neither a value nor a verdict"
    return base.result(
        verdict=verdict,
        justification=f"{why} by " + ", ".join(f"{d.document} issue {d.issue}" for d in documents),
        documents=documents,
    )


def _with_missing_evidence(
    result: RequirementResult, pairs: Sequence[tuple[CampaignRecord, Outcome]]
) -> RequirementResult:
    """A verdict rests on every record its procedure asked for, or says which it lacks.

    A non-compliance shown by the records analysed stands (more records cannot undo it); a
    compliant or partially compliant verdict on part of the records becomes not verified,
    naming each record that gave no analysis and why."""
    missing = sorted(
        {
            (record.file, outcome.problem or "")
            for record, outcome in pairs
            if outcome.values is None
        }
    )
    if not missing:
        return result
    lacking = "; ".join(f"{file}: {problem}" for file, problem in missing)
    count = len({record.file for record, _ in pairs})
    if result.verdict == "non-compliant":
        return result.model_copy(
            update={"justification": f"{result.justification}; not analysed: {lacking}"}
        )
    return result.model_copy(
        update={
            "verdict": "not-verified",
            "justification": f"{len(missing)} of the {count} records the procedure needs gave no "
            f"analysis ({lacking}); on the others alone: {result.justification}",
        }
    )


def _worse(a: float, b: float, requirement: Requirement) -> float:
    return min(a, b) if requirement.metric_info.bound == "lower" else max(abs(a), abs(b))


# --- evaluation ----------------------------------------------------------------------------


def _evaluate(
    item: _Pending,
    judgement: Judgement,
    context: Context,
    pairs: Sequence[tuple[CampaignRecord, Outcome]],
    hashes: dict[str, str],
) -> RequirementResult:
    requirement = item.requirement
    base = _identity(requirement, context)
    kind = judgement.performance_type or base.performance_type or "max"
    interpretation = judgement.interpretation or base.statistical_interpretation or "temporal"
    units = sorted(judgement.per_unit)
    series: list[np.ndarray[Any, np.dtype[np.float64]]] = []
    for unit in units:
        values = np.asarray(judgement.per_unit[unit], dtype=np.float64)
        series.append(values)
    notes = [judgement.note] if judgement.note else []
    confidence = confidence_of(context.spec, requirement)
    assert confidence is not None  # a TBS level is decided in _without_records
    lower = requirement.metric_info.bound == "lower"
    spread: dict[str, Any] = {
        "confidence": confidence.level,
        "uncertainty": [judgement.uncertainty.get(u, 0.0) for u in units],
        "bounds": [judgement.bounds.get(u) for u in units],
        "lower": lower,
    }
    try:
        assessment = assess(series, kind, interpretation, **spread)
    except AnalysisError as error:
        notes.append(f"{error}; the {'smallest' if lower else 'largest'} value decides")
        assessment = assess(series, "max", "temporal", **spread)
        kind, interpretation = "max", "temporal"
    if not lower:
        notes.append(_statistics_note(kind, interpretation))
    basis = life_basis(
        requirement,
        context.spec,
        context.campaign,
        units,
        dimensionless=judgement.dimensionless_limit is not None,
    )
    notes.extend(basis.notes)
    limit = (
        judgement.dimensionless_limit
        if judgement.dimensionless_limit is not None
        else base.limit_si
    )
    assert limit is not None
    # the EOL allowances shift value and bound alike, before the deciding group is chosen
    group, _ = assessment.decide(limit, offset=basis.allowance, settled=not judgement.inconclusive)
    deciding = assessment.groups[group]
    worst_unit = units[_unit_of_group(series, group, assessment.interpretation, lower)]
    uncertainty = judgement.uncertainty.get(worst_unit)
    evidence = _record_evidence(item, pairs, judgement, context, hashes)
    result = _verdict_result(
        requirement,
        context,
        dataclasses.replace(base, performance_type=kind),
        deciding.value + basis.allowance,
        uncertainty,
        judgement.inconclusive,
        "; ".join(notes),
        bounded=deciding,
        confidence=confidence,
        offset=basis.allowance,
        worst_unit=worst_unit,
        records=evidence,
        plot=judgement.plot,
        eol=basis.allowance if basis.life == "EOL" and basis.notes else None,
        dimensionless=judgement.dimensionless_limit,
        ratio_of=judgement.ratio_of,
        per_unit=[
            UnitValue(
                unit=unit,
                value=_measured(
                    float(np.max(np.abs(s))) if len(s) else math.nan,
                    None,
                    requirement,
                    judgement.dimensionless_limit,
                    judgement.ratio_of,
                ),
                records=sorted(set(judgement.records.get(unit, []))),
            )
            for unit, s in zip(units, series, strict=True)
        ],
    )
    return weigh_evidence(result, basis, units, context.spec, context.campaign)


def _unit_of_group(
    series: Sequence[np.ndarray[Any, np.dtype[np.float64]]],
    group: int,
    interpretation: str,
    lower: bool,
) -> int:
    """The unit a deciding group points at: the group's own unit over time; otherwise the
    unit holding its worst value (at that observation, or of all)."""
    if interpretation == "temporal":
        return group
    if interpretation == "ensemble":
        column = [float(s[group]) for s in series]
    else:
        column = [float(np.min(s)) if lower else float(np.max(np.abs(s))) for s in series]
    pick = np.argmin if lower else np.argmax
    return int(pick(column if lower else np.abs(column)))


def _verdict_result(
    requirement: Requirement,
    context: Context,
    base: _Identity,
    value: float,
    uncertainty: float | None,
    inconclusive: bool,
    note: str,
    *,
    bounded: Bound | None = None,
    confidence: Confidence | None = None,
    offset: float = 0.0,
    worst_unit: str | None = None,
    records: list[RecordEvidence] | None = None,
    documents: list[DocumentEvidence] | None = None,
    plot: PlotData | None = None,
    eol: float | None = None,
    dimensionless: float | None = None,
    ratio_of: str = "the template",
    per_unit: list[UnitValue] | None = None,
) -> RequirementResult:
    """The verdict of docs/statistics.md: `bounded` is the deciding group's value and bound
    at the `confidence` level (`offset` added, the EOL allowances). Without it (a declared
    value) the value is taken as stated and compared with the limit alone. The evidence caps
    (verify/evidence.py) apply afterwards, to the verdict this gives."""
    limit = dimensionless if dimensionless is not None else base.limit_si
    assert limit is not None
    lower = base.bound == "lower"
    margin = value - limit if lower else limit - value
    if bounded is None:
        bound: float | None = value
    else:
        bound = None if bounded.bound is None else bounded.bound + offset
    verdict = decide_verdict(value, bound, limit, lower=lower, settled=not inconclusive)
    measured = _measured(value, uncertainty, requirement, dimensionless, ratio_of)
    limit_text = ratio_of if dimensionless is not None else base.limit
    limit_text = f"{'at least ' if lower else ''}{limit_text}"
    who = f"worst unit {worst_unit}: " if worst_unit else ""
    statistics = None
    if bounded is None:
        relation = "does not meet" if verdict == "non-compliant" else "meets"
        justification = f"{who}{measured.text} {relation} {limit_text}"
        level = confidence or confidence_of(context.spec, requirement)
        if level is not None:
            statistics = VerdictStatistics(
                confidence_level=level.level,
                level_source=level.source,
                bound=measured,
                method="declared value, taken as stated (no uncertainty declared)",
                samples=1,
            )
    else:
        assert confidence is not None
        shown = (
            None if bound is None else _measured(bound, None, requirement, dimensionless, ratio_of)
        )
        bound_meets = bound is not None and (bound >= limit if lower else bound <= limit)
        justification, how = _bound_sentence(
            verdict, f"{who}{measured.text}", limit_text, shown, bound_meets, bounded, confidence
        )
        note = f"{note}; bound: {how}" if note else f"bound: {how}"
        statistics = VerdictStatistics(
            confidence_level=confidence.level,
            level_source=confidence.source,
            bound=shown,
            method=bounded.method,
            assumption=bounded.assumption or None,
            samples=bounded.samples,
        )
    if note:
        justification += f" ({note})"
    return base.result(
        verdict=verdict,
        justification=justification,
        measured=measured,
        margin=_measured(margin, None, requirement, dimensionless, ratio_of),
        margin_percent=100.0 * margin / limit if limit else None,
        statistics=statistics,
        eol_allowance=None
        if eol is None
        else _measured(eol, None, requirement, dimensionless, ratio_of),
        worst_unit=worst_unit,
        per_unit=per_unit or [],
        records=records or [],
        documents=documents or [],
        plot=plot,
    )


def _bound_sentence(
    verdict: str,
    found: str,
    limit: str,
    bound: Measured | None,
    bound_meets: bool,
    bounded: Bound,
    confidence: Confidence,
) -> tuple[str, str]:
    """The verdict in words (the value against the limit, the bound at the level), and how
    the bound was formed with what it assumes (docs/statistics.md)."""
    level = confidence.words
    how = bounded.method
    if bounded.assumption:
        how += f", assuming {bounded.assumption}"
    if confidence.note:
        how += f"; {confidence.note}"
    if bound is None:
        head = (
            f"{found} does not meet {limit}"
            if verdict == "non-compliant"
            else f"{found} meets {limit}, but no bound at {level} can be formed"
        )
        return f"{head}: {bounded.reason}", how
    if verdict == "non-compliant":
        text = f"{found} does not meet {limit}; its bound at {level} is {bound.text}"
    elif verdict == "compliant":
        text = f"{found} meets {limit} with {level}: its bound at that level is {bound.text}"
    elif not bound_meets:
        text = (
            f"{found} meets {limit}, but not with {level}: its bound at that level, "
            f"{bound.text}, reaches past the limit"
        )
    else:
        text = (
            f"{found} meets {limit} with {level} (bound {bound.text}), but the test does not "
            "settle it"
        )
    return text, how


_UNIT_OF_TEXT = re.compile(r"^\s*[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?\s*(.*)$")


def _display_unit(requirement: Requirement) -> str:
    if isinstance(requirement.limit, Quantity):
        match = _UNIT_OF_TEXT.match(requirement.limit.text)
        if match and match.group(1):
            return match.group(1)
    return ""


def _apart_from(value: float, limit: float) -> str:
    """`value` to 3 significant digits, or as many more (up to 6) as it takes not to print
    the limit itself: 1.0024 x the template is '1.002', not '1', beside 'does not meet'."""
    for digits in range(3, 7):
        text = f"{value:.{digits}g}"
        if value == limit or float(text) != limit:
            return text
    return text


def _measured(
    value: float,
    uncertainty: float | None,
    requirement: Requirement,
    dimensionless: float | None,
    ratio_of: str = "the template",
) -> Measured:
    if dimensionless is not None:
        return Measured(
            si=value,
            text=f"{_apart_from(value, dimensionless)} x {ratio_of.removeprefix('the ')}",
            uncertainty_si=uncertainty,
            uncertainty_text=None
            if uncertainty is None
            else f"{uncertainty:.2g} x {ratio_of.removeprefix('the ')}",
        )
    unit = _display_unit(requirement)

    def show(x: float) -> str:
        return f"{from_si(x, unit):.4g} {unit}" if unit else f"{x:.4g}"

    return Measured(
        si=value,
        text=show(value),
        uncertainty_si=uncertainty,
        uncertainty_text=None if uncertainty is None else show(uncertainty),
    )


def _lower_first(title: str) -> str:
    """A title inside a sentence: 'Bias magnetic sensitivity' -> 'bias magnetic ...' (not ARW)."""
    return title[:1].lower() + title[1:] if title[1:2].islower() else title


_KIND_WORDS = {"max": "largest value", "peak-to-peak": "peak to peak", "1-sigma": "1-sigma"}
_OVER = {"ensemble": "over the units", "temporal": "over time", "mixed": "over units and time"}


def _statistics_note(kind: str, interpretation: str) -> str:
    """'largest value over the units', '95% bound over time'."""
    words = _KIND_WORDS.get(kind, f"{kind} bound")
    return f"{words} {_OVER.get(interpretation, interpretation)}"


def _record_evidence(
    item: _Pending,
    pairs: Sequence[tuple[CampaignRecord, Outcome]],
    judgement: Judgement,
    context: Context,
    hashes: dict[str, str],
) -> list[RecordEvidence]:
    evidence = []
    for record, outcome in pairs:
        if outcome.values is None:
            continue  # not evidence: the verdict names it as missing
        path = context.campaign.record_path(record, context.campaign_path)
        key = str(path)
        if outcome.sha256 is not None:
            hashes[key] = outcome.sha256
        elif key not in hashes:
            hashes[key] = record_sha256(key)
        parameters: dict[str, Any] = dict(outcome.task.parameters)
        parameters.update(judgement.parameters)
        evidence.append(
            RecordEvidence(
                file=record.file,
                sha256=hashes[key],
                unit=record.unit,
                role=record.role,
                kernel=judgement.kernel or item.procedure.kernel,
                parameters=parameters,
            )
        )
    return evidence


# --- clauses ------------------------------------------------------------------------------------


def _clause_statuses(loaded: LoadedSpec, results: list[RequirementResult]) -> list[ClauseStatus]:
    """Every clause of the standard with its tailoring and the worst verdict tracing to it."""
    spec = loaded.spec
    by_clause: dict[str, list[RequirementResult]] = {}
    for result in results:
        by_clause.setdefault(result.clause, []).append(result)
    statuses = []
    for clause in catalogue():
        tailoring = spec.tailoring_of(clause.id)
        tracing = by_clause.get(clause.id, [])
        status: str
        if tailoring is not None and tailoring.status == "not-applicable":
            status, note = "not-applicable", tailoring.rationale
        elif tracing:
            status = min((r.verdict for r in tracing), key=VERDICT_ORDER.index)
            note = tailoring.rationale if tailoring is not None else None
        else:
            status, note = "no-requirement", None
        statuses.append(
            ClauseStatus(
                id=clause.id,
                title=clause.title,
                actor=clause.actor,
                tailoring=tailoring.status if tailoring is not None else "applicable",
                requirements=[r.id for r in tracing],
                status=status,
                note=note,
            )
        )
    return statuses
