"""The results of a verification: one verdict per requirement and a status per clause.

The results JSON is the one input of every report, so it carries everything a report shows
(values in the spec's own units, limits, margins, justifications, evidence with file hashes,
plot data) and what it traces back to (spec and campaign hashes, tool version). It holds no
time stamp: the same inputs give byte-identical JSON.
"""

from __future__ import annotations

from collections.abc import Collection, Iterable
from pathlib import Path
from typing import Any, ClassVar, Literal

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    SerializerFunctionWrapHandler,
    ValidationError,
    model_serializer,
)

from ecssgyro.core.errors import Location, UsageError
from ecssgyro.spec.compliance_statement import Answer
from ecssgyro.spec.deviations import RequestKind, RequestStatus
from ecssgyro.verify.plot_data import PlotData

Verdict = Literal[
    "compliant",
    "partially-compliant",
    "non-compliant",
    "not-applicable",
    "not-verified",
    "to-be-specified",
    "compliant-with-waiver",
]

#: The verdicts a verification alone gives; "compliant-with-waiver" only comes from an
#: accepted request for waiver in the procurement roll-up (verify/procurement.py).
VERIFICATION_VERDICTS: tuple[str, ...] = (
    "non-compliant",
    "to-be-specified",
    "not-verified",
    "partially-compliant",
    "compliant",
    "not-applicable",
)

#: What the test values of a verdict are: measured on hardware, drawn by the FMM, or both.
EvidenceKind = Literal["measured", "simulated", "measured and simulated"]


def evidence_kind_of(simulated: Collection[bool]) -> EvidenceKind:
    """The kind of a set of units from whether each was drawn by the FMM."""
    if not any(simulated):
        return "measured"
    return "simulated" if all(simulated) else "measured and simulated"


#: The life a value stands for (5.1.2c): beginning of life, or end of life.
Life = Literal["BOL", "EOL"]

#: Short forms used in tables (ECSS-E-ST-10-02 compliance words, plus the open states).
VERDICT_ABBREVIATIONS: dict[str, str] = {
    "compliant": "C",
    "partially-compliant": "PC",
    "non-compliant": "NC",
    "not-applicable": "NA",
    "not-verified": "NV",
    "to-be-specified": "TBS",
    "compliant-with-waiver": "CW",
}

#: Worst first: a clause takes the worst verdict of its requirements. A waived departure is
#: closed, but below a plain compliance: it stays visible in every roll-up.
VERDICT_ORDER: tuple[str, ...] = (
    "non-compliant",
    "to-be-specified",
    "not-verified",
    "partially-compliant",
    "compliant-with-waiver",
    "compliant",
    "not-applicable",
)


def summary_of(verdicts: Iterable[str], *, with_waivers: bool = False) -> dict[str, int]:
    """Requirements per verdict; the waiver count only where a statement of compliance was
    read, so the results of a plain verification keep their form."""
    order = VERDICT_ORDER if with_waivers else VERIFICATION_VERDICTS
    summary = {verdict: 0 for verdict in order}
    for verdict in verdicts:
        summary[verdict] += 1
    return summary


class ResultModel(BaseModel):
    """Frozen, strict; the fields named in `omitted_when_empty` (those the procurement loop
    added) are left out of the JSON while empty, so results without a statement of
    compliance stay byte-identical to those of earlier versions."""

    model_config = ConfigDict(extra="forbid", frozen=True)
    omitted_when_empty: ClassVar[frozenset[str]] = frozenset()

    @model_serializer(mode="wrap")
    def _without_empty_additions(self, handler: SerializerFunctionWrapHandler) -> Any:
        data = handler(self)
        if isinstance(data, dict):
            for name in self.omitted_when_empty:
                if data.get(name) in (None, []):
                    data.pop(name, None)
        return data


class Measured(ResultModel):
    """A value with its uncertainty, in SI and as text in the user's unit."""

    si: float = Field(description="Value in SI units (rad, s, rad/s, ...).")
    text: str = Field(description="Value printed in the unit of the spec's limit.")
    uncertainty_si: float | None = Field(None, description="Standard uncertainty, SI.")
    uncertainty_text: str | None = Field(None, description="Uncertainty in the limit's unit.")


class UnitValue(ResultModel):
    """The value found for one unit of the ensemble."""

    unit: str = Field(description="Unit serial.")
    value: Measured = Field(description="Its value.")
    records: list[str] = Field(default_factory=list, description="Record files used.")
    simulated: bool = Field(False, description="True when the unit was drawn by the FMM.")


class RecordEvidence(ResultModel):
    """A test record that a verdict rests on."""

    file: str = Field(description="Record file, as the campaign names it.")
    sha256: str = Field(description="SHA-256 of the file's bytes.")
    unit: str = Field(description="Unit serial.")
    role: str = Field(description="Campaign role of the record.")
    kernel: str = Field(description="Analysis applied, e.g. 'allan.overlapping + noise_fit'.")
    parameters: dict[str, Any] = Field(
        default_factory=dict, description="Parameters such as T or the tau range, SI."
    )


class Acceptance(ResultModel):
    """The customer's acceptance of a supplier document (who, when)."""

    by: str = Field(description="Who accepted it, for the customer.")
    date: str = Field(description="Date of the acceptance, YYYY-MM-DD.")


class DocumentEvidence(ResultModel):
    """A document a verdict by analysis, review of design or inspection rests on."""

    omitted_when_empty: ClassVar[frozenset[str]] = frozenset({"accepted"})

    document: str = Field(description="Document reference.")
    issue: str = Field(description="Document issue.")
    method: str = Field(description="analysis, review-of-design, inspection or test.")
    responsible: str = Field(description="Responsible entity.")
    declared: str | None = Field(None, description="Declared value or verdict.")
    accepted: Acceptance | None = Field(
        None,
        description="The customer's acceptance, as the statement of compliance records it; "
        "absent while the document awaits acceptance or no statement was read.",
    )


#: How a supplier's declared answer stands against the verified verdict: the same; one step
#: apart (C against PC); contradicting it (C or PC against NC, NC against C, NA against an
#: applicable item); no verdict on evidence yet; or no answer given.
Agreement = Literal["agrees", "differs", "disagrees", "no-evidence", "not-answered"]


class DeclaredCompliance(ResultModel):
    """The supplier's answer to one item in the statement of compliance, beside the verdict."""

    answer: Answer = Field(description="C, PC, NC, NA, or open while not answered.")
    comment: str | None = Field(None, description="The supplier's comment.")
    requests: list[str] = Field(
        default_factory=list, description="Deviations and waivers the answer refers to."
    )
    agreement: Agreement = Field(description="The answer against the verified verdict.")
    note: str = Field(description="The comparison in words, e.g. 'declared C, verified NC'.")


class AppliedRequest(ResultModel):
    """An accepted request for waiver that closes a departure in the roll-up."""

    id: str = Field(description="Request id, RFW-nnn.")
    kind: RequestKind = Field(description="waiver (after the fact) or deviation (before).")
    requested: str = Field(description="The value or text the request asks to accept.")
    decided_by: str = Field(description="Who accepted it.")
    decided_on: str = Field(description="When, YYYY-MM-DD.")


class RequestEntry(ResultModel):
    """One request of the deviation register and what it did in the roll-up."""

    id: str = Field(description="RFD-nnn or RFW-nnn.")
    kind: RequestKind = Field(description="deviation or waiver.")
    requirements: list[str] = Field(default_factory=list, description="Requirements affected.")
    clauses: list[str] = Field(default_factory=list, description="Clauses affected.")
    requested: str = Field(description="The value or text requested.")
    justification: str = Field(description="The supplier's justification.")
    status: RequestStatus = Field(description="proposed, accepted or rejected.")
    decided_by: str | None = Field(None, description="Who decided.")
    decided_on: str | None = Field(None, description="When, YYYY-MM-DD.")
    effect: str = Field(description="What it changed in the roll-up, in words.")


class VerdictStatistics(ResultModel):
    """How a measured verdict's bound was formed (docs/statistics.md)."""

    confidence_level: float = Field(description="Confidence level the verdict used, a fraction.")
    level_source: Literal["requirement", "defaults", "assumed"] = Field(
        description="Where the level comes from: the requirement, the spec defaults, or assumed."
    )
    bound: Measured | None = Field(
        None,
        description="One-sided bound at that level compared with the limit (EOL allowances "
        "included); none when the sample cannot give one.",
    )
    method: str = Field(description="How the bound was formed, in words.")
    assumption: str | None = Field(None, description="What the bound assumes, if anything.")
    samples: int = Field(description="Number of values in the deciding group.")


class VerdictCap(ResultModel):
    """A limit the evidence puts on a verdict, and why."""

    cause: Literal["ensemble", "eol-allowance", "acceptance"] = Field(
        description="ensemble: fewer units than agreed (at most PC); eol-allowance: an EOL "
        "requirement on BOL values without declared allowance (not verified); acceptance: a "
        "verdict on supplier documents the customer has not accepted yet (at most PC)."
    )
    reason: str = Field(description="The reason, as the justification gives it.")


class AxisResult(ResultModel):
    """The verdict on one sensing axis of a requirement that holds for each axis (5.4.1)."""

    axis: str = Field(description="Axis name, as the campaign's records give it.")
    verdict: Verdict = Field(description="Compliance verdict of the axis alone.")
    measured: Measured | None = Field(
        None, description="Value of the axis compared with the limit."
    )
    margin_percent: float | None = Field(
        None, description="Its margin as a percentage of the limit."
    )
    worst_unit: str | None = Field(None, description="Serial of the axis' worst-case unit.")
    justification: str = Field(description="Why this verdict, for this axis.")


class RequirementResult(ResultModel):
    """The verdict on one requirement, with the values and evidence behind it."""

    omitted_when_empty: ClassVar[frozenset[str]] = frozenset(
        {"declared", "waiver", "unwaived_verdict"}
    )

    id: str = Field(description="Requirement id.")
    clause: str = Field(description="Clause it traces to.")
    metric: str = Field(description="Metric.")
    title: str = Field(description="Title (the spec's, or the metric's).")
    methods: list[str] = Field(description="Verification methods asked.")
    verdict: Verdict = Field(description="Compliance verdict.")
    justification: str = Field(description="Why this verdict; required for every non-C one.")
    limit: str | None = Field(None, description="Limit as the spec wrote it.")
    limit_si: float | None = Field(None, description="Limit in SI.")
    bound: Literal["upper", "lower"] = Field("upper", description="Direction of the limit.")
    measured: Measured | None = Field(None, description="Value compared with the limit.")
    margin: Measured | None = Field(
        None, description="Limit minus value for an upper bound, value minus limit for a lower."
    )
    margin_percent: float | None = Field(None, description="Margin as a percentage of the limit.")
    performance_type: str | None = Field(None, description="max, 1-sigma, 95%, ...")
    statistical_interpretation: str | None = Field(None, description="temporal, ensemble, mixed.")
    confidence_level: float | None = Field(None, description="Confidence level, as a fraction.")
    statistics: VerdictStatistics | None = Field(
        None, description="Level, bound and bound method of a verdict on values."
    )
    eol_allowance: Measured | None = Field(None, description="EOL allowances added, if any.")
    life: Life | None = Field(
        None,
        description="Life the measured value stands for: EOL (measured at EOL, or BOL plus the "
        "declared allowances) or BOL (a BOL requirement, or shown for information when an EOL "
        "requirement lacks its allowance).",
    )
    evidence_kind: EvidenceKind | None = Field(
        None, description="Whether the test values were measured, simulated by the FMM, or both."
    )
    ensemble_units: int | None = Field(
        None, description="Number of units whose values entered the verdict."
    )
    caps: list[VerdictCap] = Field(
        default_factory=list,
        description="What holds the verdict below what the values alone give: fewer units "
        "than the agreed ensemble (5.1.2b), an EOL allowance not declared (5.1.2c).",
    )
    uncapped_verdict: Verdict | None = Field(
        None, description="The verdict the values alone give, when a cap lowered it."
    )
    worst_unit: str | None = Field(None, description="Serial of the worst-case unit (5.1.2a).")
    per_unit: list[UnitValue] = Field(
        default_factory=list, description="Value of each unit (its worst over the axes)."
    )
    records: list[RecordEvidence] = Field(default_factory=list, description="Test evidence.")
    documents: list[DocumentEvidence] = Field(
        default_factory=list, description="Evidence by analysis, review or inspection."
    )
    plot: PlotData | None = Field(None, description="Data for the report's plot, SI.")
    per_axis: list[AxisResult] = Field(
        default_factory=list,
        description="The verdict of each sensing axis, where the requirement holds for each axis "
        "and the records cover several: the worst axis gives the verdict.",
    )
    deciding_axis: str | None = Field(
        None, description="The axis of `per_axis` whose verdict and value the requirement takes."
    )
    declared: DeclaredCompliance | None = Field(
        None, description="The supplier's declared answer, when a statement was read."
    )
    waiver: AppliedRequest | None = Field(
        None, description="The accepted waiver that makes the verdict compliant-with-waiver."
    )
    unwaived_verdict: Verdict | None = Field(
        None, description="The verdict before the waiver: what the evidence shows."
    )


class ClauseStatus(ResultModel):
    """How one clause of the standard stands, rolled up from tailoring and requirements."""

    omitted_when_empty: ClassVar[frozenset[str]] = frozenset(
        {"owner", "declared", "documents", "waiver", "unwaived_status"}
    )

    id: str = Field(description="Clause id.")
    title: str = Field(description="Our own title of the clause.")
    actor: str = Field(description="customer, supplier, unit or both.")
    tailoring: Literal["applicable", "modified", "not-applicable"] = Field(
        description="Tailoring of the clause in the spec."
    )
    requirements: list[str] = Field(default_factory=list, description="Requirements tracing here.")
    status: Verdict | Literal["no-requirement"] = Field(
        description="Worst verdict of its requirements; 'no-requirement' when none traces here."
    )
    note: str | None = Field(None, description="Tailoring rationale or why the status.")
    owner: Literal["customer", "supplier"] | None = Field(
        None,
        description="Who has to close the clause (supplier for unit, supplier and joint "
        "clauses), when a statement of compliance was read.",
    )
    declared: DeclaredCompliance | None = Field(
        None, description="The supplier's answer for a clause no requirement covers."
    )
    documents: list[DocumentEvidence] = Field(
        default_factory=list, description="Supplier documents that close the clause."
    )
    waiver: AppliedRequest | None = Field(None, description="The accepted waiver, if any.")
    unwaived_status: Verdict | None = Field(None, description="The status before the waiver.")


class EnsembleStatus(ResultModel):
    """The campaign's units against the statistical ensemble the spec agrees (5.1.2b)."""

    agreed_sensors: int | None = Field(
        None, description="Number of sensors the spec agrees; none when it gives no number."
    )
    description: str | None = Field(None, description="The spec's description of the ensemble.")
    units: list[str] = Field(default_factory=list, description="Serials of the campaign's units.")
    simulated_units: list[str] = Field(
        default_factory=list, description="Serials of the units drawn by the FMM."
    )

    @property
    def shortfall(self) -> bool:
        """Fewer units in the campaign than the spec agrees."""
        return self.agreed_sensors is not None and len(self.units) < self.agreed_sensors

    @property
    def evidence_kind(self) -> EvidenceKind:
        """Whether the campaign's units are hardware, FMM draws, or both."""
        drawn = set(self.simulated_units)
        return evidence_kind_of([unit in drawn for unit in self.units])


class Source(ResultModel):
    """An input file the results trace back to."""

    path: str = Field(description="Path as given.")
    sha256: str = Field(description="SHA-256 of its bytes.")
    id: str | None = Field(None, description="Document id or campaign name.")
    issue: str | None = Field(None, description="Document issue.")
    date: str | None = Field(
        None, description="Date of the document's issue as it gives it (the reports' date)."
    )


class Signature(ResultModel):
    """One sign-off of the results: who prepared, checked or approved them, and when."""

    role: Literal["prepared", "checked", "approved"] = Field(description="What they signed.")
    name: str = Field(description="Name (and organisation) of the signatory.")
    date: str | None = Field(None, description="Date of the signature, YYYY-MM-DD.")


class Baseline(ResultModel):
    """The inputs a sign-off approves, by SHA-256: spec, statement of compliance, campaign."""

    spec: str = Field(description="SHA-256 of the procurement spec.")
    statement: str | None = Field(None, description="SHA-256 of the statement of compliance.")
    deviations: str | None = Field(None, description="SHA-256 of the deviation register.")
    campaign: str = Field(description="SHA-256 of the test campaign file.")


class SignOff(ResultModel):
    """Who prepared, checked and approved the results, and the baseline they approve."""

    signatures: list[Signature] = Field(description="Prepared, checked, approved, in order.")
    baseline: Baseline = Field(description="The inputs the signatures approve.")


class Results(ResultModel):
    """Everything `ecssgyro verify` found, the input of every report."""

    omitted_when_empty: ClassVar[frozenset[str]] = frozenset(
        {"statement", "deviations", "requests", "signoff"}
    )

    format: Literal["ecssgyro-results/1"] = Field(
        "ecssgyro-results/1", description="Version of this format."
    )
    tool: str = Field(description="Tool name and version that made it.")
    standard: str = Field("ECSS-E-ST-60-21C", description="Standard verified against.")
    spec: Source = Field(description="The procurement spec.")
    campaign: Source = Field(description="The test campaign.")
    ensemble: EnsembleStatus | None = Field(
        None,
        description="The campaign's units against the agreed ensemble, and which are simulated "
        "(none in results of versions before it was recorded).",
    )
    summary: dict[str, int] = Field(description="Number of requirements per verdict.")
    requirements: list[RequirementResult] = Field(description="One result per requirement.")
    clauses: list[ClauseStatus] = Field(description="One status per clause of the standard.")
    statement: Source | None = Field(
        None, description="The supplier's statement of compliance the roll-up read."
    )
    deviations: Source | None = Field(None, description="The deviation register it names.")
    requests: list[RequestEntry] = Field(
        default_factory=list, description="Every deviation and waiver of the register."
    )
    signoff: SignOff | None = Field(
        None, description="Who prepared, checked and approved the results, and what."
    )

    def requirement(self, requirement_id: str) -> RequirementResult:
        for result in self.requirements:
            if result.id == requirement_id:
                return result
        raise KeyError(requirement_id)


def read_results(path: Path) -> Results:
    """The results JSON that `verify` wrote; anything else is a UsageError saying where."""
    hint = "give the results JSON that the verify command wrote"
    where = Location(str(path))
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise UsageError(f"results file {path} does not exist", hint=hint) from None
    except UnicodeDecodeError as error:
        raise UsageError(f"not a results file: {error}", where=where, hint=hint) from None
    except OSError as error:
        raise UsageError(
            f"cannot read the results: {error.strerror or error}", where=where, hint=hint
        ) from None
    try:
        return Results.model_validate_json(text)
    except ValidationError as error:
        first = error.errors()[0]
        place = ".".join(str(part) for part in first["loc"]) or "top level"
        raise UsageError(
            f"not an ecssgyro results file ({place}: {first['msg']})", where=where, hint=hint
        ) from None
