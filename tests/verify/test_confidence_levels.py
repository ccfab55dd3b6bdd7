"""One campaign verified at two confidence levels gives the verdicts the statistics say
(docs/statistics.md): the level widens every bound a verdict uses, the analyses' intervals
included, and the results say which level and which bound method each verdict used."""

from __future__ import annotations

from pathlib import Path

import pytest
from scipy import stats

from ecssgyro.core.tolerance import central_level
from ecssgyro.spec.loader import load_spec
from ecssgyro.verify.engine import verify
from ecssgyro.verify.results import RequirementResult, Results
from tests.verify.simulated import DEG_PER_H, run, simulate

STATIC = {"static": "role: static\nsegments:\n  - {kind: static, duration: 1200 s}\n"}


@pytest.fixture(scope="module")
def campaign(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return simulate(tmp_path_factory.mktemp("levels"), STATIC, units=2, seed=7)


def _spec(level: str, bias_limit: float) -> str:
    return (
        "requirements:\n"
        f"  - {{id: BIAS, metric: bias.compensated, limit: {bias_limit / DEG_PER_H!r} deg/h,"
        f" observation_time: 100 s, confidence_level: {level}}}\n"
        f"  - {{id: ARW, metric: noise.arw, limit: 0.01 deg/sqrt(h), confidence_level: {level}}}\n"
        "  - {id: BIAS-95, metric: bias.compensated, limit: 1 deg/h, observation_time: 100 s,"
        " performance_type: 95%, confidence_level: 95 %}\n"
    )


def _verify(tmp_path: Path, campaign: Path, level: str, bias_limit: float) -> Results:
    folder = tmp_path / level.replace(" ", "").replace("%", "pc")
    folder.mkdir()
    return run(folder, _spec(level, bias_limit), campaign)


def _bound(result: RequirementResult) -> float:
    assert result.statistics is not None and result.statistics.bound is not None
    return result.statistics.bound.si


def test_a_value_near_the_limit_is_c_at_68_and_pc_at_99_7(campaign: Path, tmp_path: Path) -> None:
    # first at 50 %: the bound is the value itself; place the limit 1.5 uncertainties above it
    probe = _verify(tmp_path, campaign, "50 %", 1.0 * DEG_PER_H).requirement("BIAS")
    assert probe.measured is not None and probe.measured.uncertainty_si
    value = probe.measured.si
    assert _bound(probe) == pytest.approx(value)
    # each axis is judged alone (5.4.1): 1.5 of the largest axis uncertainty keeps every axis'
    # noise part under a third of the limit (5.4.2.3.2b note 1), so only the level decides
    sigma = max(axis.measured.uncertainty_si or 0.0 for axis in probe.per_axis if axis.measured)
    limit = value + 1.5 * sigma
    for level, expected in (("68.27 %", "compliant"), ("99.7 %", "partially-compliant")):
        found = _verify(tmp_path, campaign, level, limit).requirement("BIAS")
        gamma = float(level.split()[0]) / 100
        # max of the units' values, widened by z_gamma of the deciding unit's uncertainty
        assert found.measured is not None and found.measured.uncertainty_si is not None
        z = stats.norm.ppf(gamma)
        assert _bound(found) == pytest.approx(found.measured.si + z * found.measured.uncertainty_si)
        assert found.verdict == expected, found.justification
        assert found.statistics is not None
        assert found.statistics.confidence_level == pytest.approx(gamma)
        assert found.statistics.level_source == "requirement"
        assert f"{level} confidence" in found.justification


def test_the_noise_analysis_runs_at_the_requirement_level(campaign: Path, tmp_path: Path) -> None:
    bounds = {}
    for level in ("68.27 %", "99.7 %"):
        arw = _verify(tmp_path, campaign, level, 1.0 * DEG_PER_H).requirement("ARW")
        gamma = float(level.split()[0]) / 100
        levels = [r.parameters["level"] for r in arw.records]
        assert levels and levels == pytest.approx([central_level(gamma)] * len(levels))
        assert arw.statistics is not None and "analyses' intervals" in arw.statistics.method
        bounds[level] = _bound(arw)
        assert arw.measured is not None and bounds[level] > arw.measured.si
    assert bounds["99.7 %"] > bounds["68.27 %"]


def test_a_small_sample_states_the_normal_assumption(campaign: Path, tmp_path: Path) -> None:
    results = _verify(tmp_path, campaign, "95 %", 1.0 * DEG_PER_H)
    found = results.requirement("BIAS-95")
    # each axis alone (5.4.1): 12 windows of 100 s per unit, where a distribution-free 95 %
    # bound at 95 % needs 59
    assert found.statistics is not None and found.statistics.samples == 12
    assert found.statistics.assumption is not None
    assert "normally distributed values" in found.statistics.assumption
    assert "needs 59" in found.justification and "k(12, 97.5 %, 95 %)" in found.justification


def test_a_level_still_to_be_specified_leaves_the_verdict_open(
    campaign: Path, tmp_path: Path
) -> None:
    spec = tmp_path / "spec.yaml"
    spec.write_text(
        'ecssgyro: 1\ndocument: {id: T, issue: "1"}\n'
        "defaults: {performance_type: max, confidence_level: TBS, verification: [test]}\n"
        "requirements:\n"
        "  - {id: OPEN, metric: bias.compensated, limit: 1 deg/h, observation_time: 100 s}\n"
        "  - {id: OWN, metric: bias.compensated, limit: 1 deg/h, observation_time: 100 s,"
        " confidence_level: 90 %}\n",
        encoding="utf-8",
    )
    results = verify(load_spec(spec), campaign)
    assert results.requirement("OPEN").verdict == "to-be-specified"
    assert "confidence_level" in results.requirement("OPEN").justification
    assert results.requirement("OWN").verdict == "compliant"


def test_a_declared_value_is_taken_as_stated_and_says_so(campaign: Path, tmp_path: Path) -> None:
    declared = campaign.with_name("campaign-declared.yaml")
    declared.write_text(
        campaign.read_text(encoding="utf-8").replace(
            "evidence: []\n",
            "evidence:\n  - {requirement: DOC, method: analysis, document: AN-7, issue: '1',"
            " value: 0.004 deg/sqrt(h), responsible: supplier}\n",
        ),
        encoding="utf-8",
    )
    spec = "requirements:\n  - {id: DOC, metric: noise.arw, limit: 0.005 deg/sqrt(h),"
    spec += " verification: [analysis], confidence_level: 99.7 %}\n"
    found = run(tmp_path, spec, declared).requirement("DOC")
    assert found.verdict == "compliant"
    assert found.statistics is not None and found.statistics.confidence_level == 0.997
    assert found.statistics.method.startswith("declared value, taken as stated")
