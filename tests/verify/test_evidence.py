"""The evidence under a verdict (5.1.2): the agreed ensemble, EOL values, simulated units.

The reference of every value is the same requirement verified at BOL conditions on the same
records: an EOL value is that value plus the declared allowance, an ensemble shortfall leaves
the value alone and caps the verdict.
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from ecssgyro.data.campaign import EolAllowance, dump_campaign, load_campaign
from ecssgyro.sim.run import simulate_campaign
from ecssgyro.spec.loader import load_spec
from ecssgyro.verify.engine import verify
from ecssgyro.verify.results import Results
from tests.conftest import ROOT

FMM = ROOT / "specs" / "fmm"
DEG_PER_H = math.pi / 180 / 3600

STATIC = """\
name: static-20min
role: static
site: {name: Toulouse, latitude: 43.56 deg}
segments:
  - {kind: static, duration: 1200 s}
"""


def spec_text(*, life: str = "EOL", sensors: int | None = None) -> str:
    ensemble = (
        "" if sensors is None else f"ensemble: {{description: flight lot, sensors: {sensors}}}\n"
    )
    return (
        'ecssgyro: 1\ndocument: {id: TEST-EVIDENCE, issue: "1"}\n'
        "defaults: {performance_type: max, statistical_interpretation: temporal,"
        " verification: [test], conditions: ops}\n"
        f"conditions:\n  ops: {{life: {life}}}\n"
        f"{ensemble}"
        "requirements:\n"
        "  - {id: ARW-LOOSE, metric: noise.arw, limit: 0.003 deg/sqrt(h)}\n"
        "  - {id: ARW-TIGHT, metric: noise.arw, limit: 0.001 deg/sqrt(h)}\n"
        "  - {id: BIAS, metric: bias.compensated, limit: 0.1 deg/h, observation_time: 100 s}\n"
    )


@pytest.fixture(scope="module")
def campaign(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("evidence")
    static = folder / "static.yaml"
    static.write_text(STATIC, encoding="utf-8")
    simulate_campaign(
        FMM / "astrix120-fog.yaml", [static], folder / "out", units=2, seed=3, formats=("npz",)
    )
    return folder / "out" / "campaign.yaml"


def _verify(tmp_path: Path, text: str, campaign: Path, name: str = "spec.yaml") -> Results:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return verify(load_spec(path), campaign)


def _variant(campaign: Path, name: str, **changes: object) -> Path:
    """The campaign with some fields changed, beside the original (its records resolve)."""
    loaded = load_campaign(campaign)
    changed = loaded.model_copy(update=changes)
    path = campaign.with_name(name)
    path.write_text(dump_campaign(changed), encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def bol(tmp_path_factory: pytest.TempPathFactory, campaign: Path) -> Results:
    """The reference: the requirements at BOL conditions, judged on the BOL records."""
    return _verify(tmp_path_factory.mktemp("bol"), spec_text(life="BOL"), campaign)


def test_an_eol_requirement_without_allowance_is_not_verified_and_shows_its_bol_value(
    tmp_path: Path, campaign: Path, bol: Results
) -> None:
    results = _verify(tmp_path, spec_text(), campaign)
    for rid in ("ARW-LOOSE", "ARW-TIGHT", "BIAS"):
        found, reference = results.requirement(rid), bol.requirement(rid)
        assert found.verdict == "not-verified"
        # the deciding axis' justification, after the axis that decides (5.4.1)
        assert found.justification.startswith("axis ")
        assert f"5.4.1): EOL allowance not declared for {found.metric}" in found.justification
        assert found.life == "BOL"
        assert [cap.cause for cap in found.caps] == ["eol-allowance"]
        assert found.uncapped_verdict == reference.verdict
        assert found.margin is None and found.margin_percent is None
        assert found.measured is not None and reference.measured is not None
        assert found.measured.si == reference.measured.si
    assert bol.requirement("BIAS").life == "BOL"
    assert bol.requirement("BIAS").verdict == "compliant"


def test_a_declared_allowance_makes_the_eol_value_bol_plus_allowance(
    tmp_path: Path, campaign: Path, bol: Results
) -> None:
    aged = _variant(
        campaign,
        "campaign-aged.yaml",
        eol_allowances=[
            EolAllowance(metric="bias", kind="ageing", value="0.02 deg/h", analysis="AN-001"),
            EolAllowance(metric="bias.*", kind="radiation", value="0.01 deg/h", analysis="AN-002"),
        ],
    )
    results = _verify(tmp_path, spec_text(), aged)
    found, reference = results.requirement("BIAS"), bol.requirement("BIAS")
    assert found.measured is not None and reference.measured is not None
    assert found.measured.si == pytest.approx(reference.measured.si + 0.03 * DEG_PER_H, rel=1e-9)
    assert found.eol_allowance is not None
    assert found.eol_allowance.si == pytest.approx(0.03 * DEG_PER_H, rel=1e-12)
    assert found.life == "EOL"
    assert "AN-001" in found.justification and "AN-002" in found.justification
    # the bias allowances do not reach the ARW: still no EOL value there
    assert results.requirement("ARW-LOOSE").verdict == "not-verified"


def test_an_allowance_in_another_dimension_does_not_count_and_says_why(
    tmp_path: Path, campaign: Path
) -> None:
    wrong = _variant(
        campaign,
        "campaign-wrong.yaml",
        eol_allowances=[
            EolAllowance(metric="noise.arw", kind="radiation", value="0.01 deg/h", analysis="AN")
        ],
    )
    found = _verify(tmp_path, spec_text(), wrong).requirement("ARW-LOOSE")
    assert found.verdict == "not-verified"
    assert (
        "0.01 deg/h (radiation) cannot add to it: it is not an angular random walk"
        in found.justification
    )


def test_units_measured_at_eol_need_no_allowance(
    tmp_path: Path, campaign: Path, bol: Results
) -> None:
    loaded = load_campaign(campaign)
    at_eol = _variant(
        campaign,
        "campaign-eol-units.yaml",
        units=[unit.model_copy(update={"life": "EOL"}) for unit in loaded.units],
    )
    results = _verify(tmp_path, spec_text(), at_eol)
    found, reference = results.requirement("BIAS"), bol.requirement("BIAS")
    assert found.verdict == reference.verdict == "compliant"
    assert found.life == "EOL" and found.eol_allowance is None
    assert found.measured == reference.measured


def test_a_spec_without_eol_conditions_gets_values_labelled_bol(
    tmp_path: Path, campaign: Path, bol: Results
) -> None:
    text = (
        spec_text()
        .replace(", conditions: ops}", "}")
        .replace("conditions:\n  ops: {life: EOL}\n", "")
    )
    found = _verify(tmp_path, text, campaign).requirement("BIAS")
    assert found.verdict == "compliant" and found.life == "BOL"
    assert "BOL values: the spec states no EOL conditions" in found.justification
    assert found.measured == bol.requirement("BIAS").measured


def test_fewer_units_than_the_agreed_ensemble_cap_a_compliant_verdict(
    tmp_path: Path, campaign: Path, bol: Results
) -> None:
    results = _verify(tmp_path, spec_text(life="BOL", sensors=4), campaign)
    assert results.ensemble.agreed_sensors == 4 and results.ensemble.shortfall
    assert results.ensemble.units == sorted(u.serial for u in load_campaign(campaign).units)
    loose, reference = results.requirement("ARW-LOOSE"), bol.requirement("ARW-LOOSE")
    assert reference.verdict == "compliant"
    assert loose.verdict == "partially-compliant" and loose.uncapped_verdict == "compliant"
    assert loose.ensemble_units == 2
    assert [cap.cause for cap in loose.caps] == ["ensemble"]
    assert "ensemble of 4 sensors and 2 gave values" in loose.caps[0].reason
    assert "at most partially compliant" in loose.justification
    assert loose.measured == reference.measured and loose.margin == reference.margin
    tight = results.requirement("ARW-TIGHT")
    assert tight.verdict == "non-compliant" and tight.uncapped_verdict is None
    assert results.summary["partially-compliant"] == bol.summary["partially-compliant"] + 2


def test_an_ensemble_as_large_as_agreed_leaves_the_verdict(
    tmp_path: Path, campaign: Path, bol: Results
) -> None:
    results = _verify(tmp_path, spec_text(life="BOL", sensors=2), campaign)
    assert not results.ensemble.shortfall
    found = results.requirement("ARW-LOOSE")
    assert found.verdict == "compliant" and not found.caps
    assert found.ensemble_units == 2


def test_simulated_units_mark_the_results_and_measured_ones_do_not(
    tmp_path: Path, campaign: Path, bol: Results
) -> None:
    assert bol.ensemble.evidence_kind == "simulated"
    found = bol.requirement("BIAS")
    assert found.evidence_kind == "simulated"
    assert found.per_unit and all(value.simulated for value in found.per_unit)
    loaded = load_campaign(campaign)
    hardware = _variant(
        campaign,
        "campaign-hardware.yaml",
        units=[
            loaded.units[0].model_copy(update={"simulated": False, "truth": None}),
            loaded.units[1],
        ],
    )
    mixed = _verify(tmp_path, spec_text(life="BOL"), hardware)
    assert mixed.ensemble.evidence_kind == "measured and simulated"
    assert mixed.ensemble.simulated_units == [loaded.units[1].serial]
    found = mixed.requirement("BIAS")
    assert found.evidence_kind == "measured and simulated"
    assert [v.simulated for v in found.per_unit] == [
        v.unit == loaded.units[1].serial for v in found.per_unit
    ]


def test_an_allowance_lowers_the_value_of_a_lower_limit(tmp_path: Path, campaign: Path) -> None:
    """A bandwidth degrades downwards: its allowance is subtracted (no records needed)."""
    from ecssgyro.verify.evidence import life_basis

    spec = tmp_path / "bandwidth.yaml"
    spec.write_text(
        spec_text().split("requirements:")[0]
        + "outputs:\n  - {name: increment, kind: increment}\n"
        + "requirements:\n"
        + "  - {id: BW, metric: output.bandwidth, limit: 10 Hz, output: increment}\n",
        encoding="utf-8",
    )
    loaded = load_spec(spec).spec
    declared = load_campaign(campaign).model_copy(
        update={
            "eol_allowances": [
                EolAllowance(metric="output.bandwidth", kind="ageing", value="0.5 Hz", analysis="A")
            ]
        }
    )
    units = [unit.serial for unit in declared.units]
    basis = life_basis(loaded.requirements[0], loaded, declared, units, dimensionless=False)
    assert basis.life == "EOL" and basis.allowance == pytest.approx(-0.5)
