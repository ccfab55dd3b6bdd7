"""What the evidence under a test verdict can carry (5.1.2): the agreed ensemble, the life the
values stand for, and whether the units were hardware or FMM draws.

Three questions decide it. Did as many units give values as the spec's ensemble agrees
(5.1.2b)? Fewer caps a compliant verdict at partially compliant, with the reason. Does the
requirement hold at EOL (5.1.2c), and are its values EOL values: units at EOL, or BOL values
plus the campaign's declared allowances for the metric? Without an allowance the requirement
is not verified, its BOL value shown as BOL. And were the values measured or simulated?
"""

from __future__ import annotations

from collections.abc import Collection
from dataclasses import dataclass

from ecssgyro.core.errors import UnitError
from ecssgyro.core.quantities import Quantity
from ecssgyro.core.units import parse_quantity, to_si
from ecssgyro.data.campaign import Campaign
from ecssgyro.spec.model import Requirement, Spec
from ecssgyro.verify.judging import allowances_for
from ecssgyro.verify.results import (
    EnsembleStatus,
    EvidenceKind,
    Life,
    RequirementResult,
    VerdictCap,
    evidence_kind_of,
)

__all__ = [
    "LifeBasis",
    "cap_for_ensemble",
    "ensemble_status",
    "evidence_kind",
    "life_basis",
    "requirement_life",
    "weigh_evidence",
]


def ensemble_status(spec: Spec, campaign: Campaign) -> EnsembleStatus:
    """The campaign's units against the ensemble the spec agrees, for the results."""
    ensemble = spec.ensemble
    sensors = ensemble.sensors if ensemble is not None else None
    description = ensemble.description if ensemble is not None else None
    return EnsembleStatus(
        agreed_sensors=sensors if isinstance(sensors, int) else None,
        description=description if description and description != "TBS" else None,
        units=[unit.serial for unit in campaign.units],
        simulated_units=[unit.serial for unit in campaign.units if unit.simulated],
    )


def evidence_kind(campaign: Campaign, units: Collection[str]) -> EvidenceKind:
    """Whether the units that gave a requirement's values are hardware, FMM draws, or both."""
    simulated = {unit.serial for unit in campaign.units if unit.simulated}
    return evidence_kind_of([unit in simulated for unit in units])


def weigh_evidence(
    result: RequirementResult,
    basis: LifeBasis,
    units: Collection[str],
    spec: Spec,
    campaign: Campaign,
) -> RequirementResult:
    """A test verdict as far as its evidence carries it: not verified while an EOL value
    lacks its allowance, capped by an ensemble shortfall, marked measured or simulated."""
    if basis.missing is not None:
        result = result.model_copy(
            update={
                "verdict": "not-verified",
                "uncapped_verdict": result.verdict,
                "caps": [VerdictCap(cause="eol-allowance", reason=basis.missing)],
                "justification": f"{basis.missing}; BOL value for information: "
                f"{result.justification}",
                "margin": None,
                "margin_percent": None,
            }
        )
    simulated = {unit.serial for unit in campaign.units if unit.simulated}
    result = result.model_copy(
        update={
            "life": basis.life,
            "evidence_kind": evidence_kind(campaign, units),
            "per_unit": [
                value.model_copy(update={"simulated": value.unit in simulated})
                for value in result.per_unit
            ],
        }
    )
    return cap_for_ensemble(result, units, ensemble_status(spec, campaign))


def cap_for_ensemble(
    result: RequirementResult, units: Collection[str], ensemble: EnsembleStatus
) -> RequirementResult:
    """A compliant verdict on fewer units than the agreed ensemble becomes partially
    compliant (5.1.2b); every verdict records how many units it rests on."""
    agreed = ensemble.agreed_sensors
    update: dict[str, object] = {"ensemble_units": len(units)}
    if agreed is not None and len(units) < agreed:
        serials = ", ".join(sorted(units))
        reason = (
            f"the spec agrees an ensemble of {agreed} sensors and {len(units)} gave values "
            f"({serials}), 5.1.2b"
        )
        update["caps"] = [*result.caps, VerdictCap(cause="ensemble", reason=reason)]
        if result.verdict == "compliant":
            update["uncapped_verdict"] = result.verdict
            update["verdict"] = "partially-compliant"
            update["justification"] = (
                f"{result.justification}; at most partially compliant: {reason}"
            )
        else:
            update["justification"] = f"{result.justification}; also {reason}"
    return result.model_copy(update=update)


#: Metrics defined over the whole life: they hold at EOL whatever the conditions say.
OVER_THE_LIFE: frozenset[str] = frozenset({"bias.max-over-life", "misalignment.knowledge.absolute"})
#: Metrics defined at delivery: they hold at BOL whatever the conditions say (5.4.5.2.2b).
AT_DELIVERY: frozenset[str] = frozenset({"misalignment.knowledge.delivery"})


def requirement_life(spec: Spec, requirement: Requirement) -> tuple[Life | None, str]:
    """The life a requirement holds at and where the spec says so; none when the spec states
    no life for it (no condition set and no agreed EOL conditions)."""
    if requirement.metric in OVER_THE_LIFE:
        return "EOL", "a value over the life"
    if requirement.metric in AT_DELIVERY:
        return "BOL", "a value at delivery"
    name = spec.effective(requirement).conditions
    conditions = (spec.conditions or {}).get(name) if isinstance(name, str) else None
    if conditions is not None:
        return conditions.life, f"conditions '{name}'"
    if spec.ensemble is not None and spec.ensemble.eol is not None:
        return "EOL", "the spec's agreed EOL conditions"
    return None, "the spec states no EOL conditions for it"


@dataclass(frozen=True)
class LifeBasis:
    """How the values of one requirement reach the life the requirement holds at."""

    life: Life
    """The life the value compared with the limit stands for."""
    allowance: float
    """Declared allowances added to the value, SI (or in the template's ratio); negative for
    a lower limit, whose value the allowances lower."""
    notes: tuple[str, ...]
    """The allowances added, as text for the justification."""
    missing: str | None
    """Why an EOL value cannot be formed (no allowance declared); then the verdict waits."""


def life_basis(
    requirement: Requirement,
    spec: Spec,
    campaign: Campaign,
    units: Collection[str],
    *,
    dimensionless: bool,
) -> LifeBasis:
    """The EOL value of a requirement's test values, or why there is none.

    Units at EOL give EOL values as measured; BOL units need the campaign's declared
    allowances for the metric, in the limit's dimension (a template's ratio for a
    dimensionless judgement)."""
    life, source = requirement_life(spec, requirement)
    at_life = {unit.serial: unit.life for unit in campaign.units}
    bol_units = sorted(unit for unit in units if at_life.get(unit, "BOL") == "BOL")
    if life is None:
        basis: Life = "BOL" if bol_units else "EOL"
        note = f"{basis} values: {source} (5.1.2c)"
        return LifeBasis(basis, 0.0, (note,) if bol_units else (), None)
    if life == "BOL" or not bol_units:
        return LifeBasis(life, 0.0, (), None)
    dimension = _allowance_dimension(requirement, dimensionless)
    declared = allowances_for(requirement.metric, campaign.eol_allowances)
    total, notes, unreadable = 0.0, [], []
    for allowance in declared:
        try:
            total += to_si(parse_quantity(allowance.value, dimension))
        except UnitError:
            unreadable.append(f"{allowance.value} ({allowance.kind})")
            continue
        notes.append(f"EOL: + {allowance.value} {allowance.kind} ({allowance.analysis})")
    if notes:
        # an allowance is a degradation: it lowers a value that has to stay above its limit
        signed = -total if requirement.metric_info.bound == "lower" else total
        return LifeBasis("EOL", signed, tuple(notes), None)
    missing = (
        f"EOL allowance not declared for {requirement.metric}: the requirement holds at EOL "
        f"({source}, 5.1.2c) and unit{'s' if len(bol_units) > 1 else ''} "
        f"{', '.join(bol_units)} {'are' if len(bol_units) > 1 else 'is'} BOL"
    )
    if unreadable:
        missing += (
            f"; the declared {', '.join(unreadable)} cannot add to it: it is not "
            f"{'an' if dimension[0] in 'aeiou' else 'a'} {dimension}"
        )
    return LifeBasis("BOL", 0.0, (), missing)


def _allowance_dimension(requirement: Requirement, dimensionless: bool) -> str:
    if dimensionless or not isinstance(requirement.limit, Quantity):
        return "ratio"
    return requirement.limit.dimension
