"""How every report marks the evidence under a value: simulated or measured, BOL or EOL, and
the ensemble the verdicts rest on (5.1.2). One wording for the compliance matrix, the data
sheet and the table `ecssgyro verify` prints, so a simulated value never reads like a
measurement anywhere."""

from __future__ import annotations

from ecssgyro.verify.results import RequirementResult, Results

__all__ = ["banners", "life_text", "value_basis", "value_heading"]


def life_text(result: RequirementResult) -> str:
    """'EOL = BOL + allowances', 'EOL' (units at EOL) or 'BOL'; empty without a life."""
    if result.life == "EOL":
        return "EOL = BOL + allowances" if result.eol_allowance is not None else "EOL"
    return result.life or ""


def value_basis(result: RequirementResult) -> str:
    """What a test value is: 'simulated, EOL = BOL + allowances', 'measured, BOL'; empty for a
    result without test value (documents, TBS, NA)."""
    if result.measured is None or result.evidence_kind is None:
        return ""
    life = life_text(result)
    return f"{result.evidence_kind}, {life}" if life else result.evidence_kind


def value_heading(simulated: list[bool]) -> str:
    """The heading of a value column, from whether each value shown is simulated: 'Measured'
    for hardware values only, so a simulated value never sits under that word."""
    if simulated and all(simulated):
        return "Simulated (FMM)"
    return "Measured or simulated" if any(simulated) else "Measured"


def banners(results: Results) -> tuple[str, ...]:
    """The warnings a report shows above its values: simulated units, an ensemble shortfall,
    EOL requirements left unverified for want of declared allowances."""
    ensemble = results.ensemble
    if ensemble is None:
        return (
            "EVIDENCE NOT RECORDED: these results predate the record of the ensemble and of "
            "simulated units; verify again to see what the values rest on.",
        )
    lines = []
    if ensemble.evidence_kind == "simulated":
        lines.append(
            f"SIMULATED EVIDENCE: every test value comes from units drawn by the FMM "
            f"({', '.join(ensemble.simulated_units)}), not from measurements of hardware; the "
            "verdicts say what the model predicts, and each value is marked 'simulated'."
        )
    elif ensemble.evidence_kind == "measured and simulated":
        lines.append(
            f"PARTLY SIMULATED EVIDENCE: units {', '.join(ensemble.simulated_units)} were drawn "
            "by the FMM; values that rest on them are marked 'simulated'."
        )
    lowered = sum(
        1
        for r in results.requirements
        if r.uncapped_verdict == "compliant"
        and r.verdict == "partially-compliant"
        and any(cap.cause == "ensemble" for cap in r.caps)
    )
    held = (
        f"{lowered} requirement{_s(lowered)} that the values alone make compliant "
        f"{'are' if lowered != 1 else 'is'} held at partially compliant"
    )
    if ensemble.shortfall:
        lines.append(
            f"ENSEMBLE SHORTFALL: the spec agrees an ensemble of {ensemble.agreed_sensors} "
            f"sensors (5.1.2b), the campaign has {len(ensemble.units)} "
            f"({', '.join(ensemble.units)}); {held}."
        )
    elif _count(results, "ensemble"):
        lines.append(
            f"ENSEMBLE: some verdicts rest on fewer units than the {ensemble.agreed_sensors} "
            f"agreed (5.1.2b); {held}."
        )
    missing = _count(results, "eol-allowance")
    if missing:
        lines.append(
            f"EOL NOT SHOWN: {missing} requirement{_s(missing)} at EOL conditions "
            f"{'are' if missing > 1 else 'is'} not verified: the campaign declares no EOL "
            "allowance for the metric and the units are BOL (5.1.2c); their BOL values are "
            "shown for information, marked BOL."
        )
    return tuple(lines)


def _count(results: Results, cause: str) -> int:
    return sum(1 for r in results.requirements if any(cap.cause == cause for cap in r.caps))


def _s(count: int) -> str:
    return "" if count == 1 else "s"
