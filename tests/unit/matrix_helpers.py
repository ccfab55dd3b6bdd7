"""A small, hand-made verification result for the compliance-report tests.

Built directly from the results model (no campaign to simulate), with one requirement of each
verdict, plot data of both kinds, document evidence, a requirement that traces to no clause,
a tailored-out clause, and hostile text (HTML, Typst, spreadsheet formulas, Markdown) in the
places a spec or a campaign fills.
"""

from __future__ import annotations

import math
from typing import Any

from ecssgyro.standard import catalogue
from ecssgyro.verify.plot_data import AdevCurve, AdevPlot, NonLinearityPlot, PsdPlot
from ecssgyro.verify.results import (
    VERDICT_ORDER,
    ClauseStatus,
    DocumentEvidence,
    Measured,
    RecordEvidence,
    RequirementResult,
    Results,
    Source,
    UnitValue,
)

SCRIPT = "<script>alert(1)</script>"
TYPST_READ = '#read("/etc/passwd")'
FORMULA = '=HYPERLINK("http://evil.example","x")'
FORMULAS = (FORMULA, "+cmd|' /C calc'!A0", "-2+3", "@SUM(A1:A2)")
MARKDOWN = "a | b *bold* [link](javascript:alert(1)) `code`"
DOC_ID = "TEST-MATRIX-0001"
ORPHAN_CLAUSE = "9.9.9z"
TAILORED_OUT = "5.4.13.1a"
DEG_PER_H = math.pi / 180.0 / 3600.0


def _record(unit: str, name: str, digest: str) -> RecordEvidence:
    return RecordEvidence(
        file=f"records/{unit}/{name}",
        sha256=digest * 64,
        unit=unit,
        role="static",
        kernel="allan.overlapping + noise_fit",
    )


def _measured(si: float, text: str) -> Measured:
    return Measured(si=si, text=text)


def adev_plot(unit: str = "SN-1") -> AdevPlot:
    tau = [0.1 * 2**k for k in range(10)]
    adev = [0.002 * DEG_PER_H / math.sqrt(t / 3600.0) / 60.0 for t in tau]
    return AdevPlot.model_validate(
        {
            "kind": "adev",
            "template_tau": [0.1, 1.0, 100.0],
            "template_adev": [3 * DEG_PER_H, 1 * DEG_PER_H, 0.1 * DEG_PER_H],
            "curves": [
                {
                    "unit": unit,
                    "file": f"records/{unit}/static_X.npz",
                    "tau": tau,
                    "adev": adev,
                    "low": [0.8 * a for a in adev],
                    "high": [1.25 * a for a in adev],
                    "model": adev,
                }
            ],
        }
    )


def non_linearity_plot(unit: str = "SN-1") -> NonLinearityPlot:
    rates = [-0.2, -0.1, 0.1, 0.2]
    return NonLinearityPlot.model_validate(
        {
            "kind": "non-linearity",
            "series": [
                {
                    "unit": unit,
                    "axis": "Z",
                    "rates": rates,
                    "non_linearity": [3e-6, -1e-6, 2e-6, -4e-6],
                }
            ],
        }
    )


#: Plot data the report does not draw: a kind it has no figure for, and a curve without points.
UNDRAWN_PLOT = PsdPlot(template_frequency=[1.0, 2.0], template_psd=[1e-12, 1e-12], curves=[])
EMPTY_ADEV_PLOT = AdevPlot(
    template_tau=[1.0],
    template_adev=[1e-6],
    curves=[AdevCurve(unit="SN-1", file="s.npz", tau=[], adev=[], low=[], high=[], model=[])],
)


def _result(identifier: str, clause: str, verdict: str, **fields: Any) -> RequirementResult:
    base: dict[str, Any] = {
        "id": identifier,
        "clause": clause,
        "metric": "noise.arw",
        "title": f"title of {identifier}",
        "methods": ["test"],
        "verdict": verdict,
        "justification": f"why {identifier} is {verdict}",
        "limit": "0.003 deg/sqrt(h)",
    }
    base.update(fields)
    return RequirementResult(**base)


def requirement_results(hostile: bool = False) -> list[RequirementResult]:
    unit = f"SN-1 {SCRIPT}" if hostile else "SN-1"
    title = f"ARW {SCRIPT} {TYPST_READ} {MARKDOWN}" if hostile else "Angular random walk"
    return [
        _result(
            "R-ARW",
            "5.4.3.2b.3",
            "compliant",
            title=title,
            justification=FORMULA if hostile else "meets the limit",
            measured=_measured(5.8e-7, "0.002 deg/sqrt(h)"),
            margin=_measured(2.9e-7, "0.001 deg/sqrt(h)"),
            margin_percent=33.0,
            worst_unit=unit,
            per_unit=[UnitValue(unit=unit, value=_measured(5.8e-7, "0.002 deg/sqrt(h)"))],
            records=[_record(unit, "static_X.npz", "a"), _record(unit, "static_Y.npz", "b")],
            plot=adev_plot(unit),
        ),
        _result(
            "R-NL",
            "5.4.4.2.2b",
            "non-compliant",
            metric="scale-factor.non-linearity",
            limit="3 ppm",
            limit_si=3e-6,
            measured=_measured(4e-6, "4 ppm"),
            margin=_measured(-1e-6, "-1 ppm"),
            margin_percent=-33.3,
            justification="-1 ppm short" if not hostile else FORMULAS[2],
            records=[_record(unit, "sf_Z.npz", "c")],
            plot=non_linearity_plot(unit),
        ),
        _result(
            "R-PC", "5.4.3.2a.2", "partially-compliant", title=FORMULAS[1] if hostile else "ADEV"
        ),
        _result("R-NV", "5.4.2.2.2a", "not-verified", title=FORMULAS[3] if hostile else "Bias"),
        _result("R-TBS", "5.4.3.2b.5", "to-be-specified", limit=None),
        _result("R-NA", TAILORED_OUT, "not-applicable", justification="tailored out"),
        _result(
            "R-DOC",
            "5.4.12.1a",
            "compliant",
            methods=["analysis"],
            documents=[
                DocumentEvidence(
                    document="FMECA-001",
                    issue="2",
                    method="analysis",
                    responsible="supplier",
                    declared="95 %",
                )
            ],
        ),
        _result("R-ORPHAN", ORPHAN_CLAUSE, "not-verified"),
        _result("R-UNKNOWN-PLOT", "5.4.3.2b.4", "compliant", plot=UNDRAWN_PLOT),
        _result("R-BAD-PLOT", "5.4.3.2b.6", "compliant", plot=EMPTY_ADEV_PLOT),
    ]


def clause_statuses(results: list[RequirementResult]) -> list[ClauseStatus]:
    by_clause: dict[str, list[RequirementResult]] = {}
    for result in results:
        by_clause.setdefault(result.clause, []).append(result)
    statuses = []
    for clause in catalogue():
        tracing = by_clause.get(clause.id, [])
        if clause.id == TAILORED_OUT:
            status, tailoring, note = "not-applicable", "not-applicable", "no stimulation"
        elif tracing:
            status = min((r.verdict for r in tracing), key=VERDICT_ORDER.index)
            tailoring, note = "applicable", None
        else:
            status, tailoring, note = "no-requirement", "applicable", None
        statuses.append(
            ClauseStatus(
                id=clause.id,
                title=clause.title,
                actor=clause.actor,
                tailoring=tailoring,
                requirements=[r.id for r in tracing],
                status=status,
                note=note,
            )
        )
    return statuses


def make_results(hostile: bool = False) -> Results:
    requirements = requirement_results(hostile)
    summary = {verdict: 0 for verdict in VERDICT_ORDER}
    for result in requirements:
        summary[result.verdict] += 1
    return Results(
        tool="ecssgyro 0.1.0",
        spec=Source(path="spec.yaml", sha256="d" * 64, id=DOC_ID, issue="3"),
        campaign=Source(
            path="campaign.yaml", sha256="e" * 64, id=f"campaign {SCRIPT}" if hostile else "c"
        ),
        summary=summary,
        requirements=requirements,
        clauses=clause_statuses(requirements),
    )
