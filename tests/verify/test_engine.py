"""The verification engine on a simulated campaign whose truth the FMM knows."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from ecssgyro.cli.app import main
from ecssgyro.data.campaign import load_campaign
from ecssgyro.sim.run import simulate_campaign
from ecssgyro.spec.loader import load_spec
from ecssgyro.verify.engine import verify
from ecssgyro.verify.results import Results
from tests.conftest import ROOT

FMM = ROOT / "specs" / "fmm"

STATIC = """\
name: static-20min
role: static
site: {name: Toulouse, latitude: 43.56 deg}
segments:
  - {kind: static, duration: 1200 s}
"""

SPEC = """\
ecssgyro: 1
document: {id: TEST-VERIFY, issue: "1"}
defaults: {performance_type: max, statistical_interpretation: temporal, verification: [test]}
outputs:
  - {name: increment, kind: increment}
tailoring:
  - {clause: 5.4.13.1a, status: not-applicable, rationale: no stimulation}
requirements:
  - {id: ARW-LOOSE, metric: noise.arw, limit: 0.003 deg/sqrt(h)}
  - {id: ARW-TIGHT, metric: noise.arw, limit: 0.001 deg/sqrt(h)}
  - {id: BIAS, metric: bias.compensated, limit: 0.1 deg/h, observation_time: 100 s}
  - {id: SF, metric: scale-factor.compensated, limit: 300 ppm, nominal: 1}
  - {id: NL, metric: scale-factor.non-linearity, limit: 100 ppm,
     input_range: [-10 deg/s, 10 deg/s]}
  - {id: MIS, metric: misalignment.absolute, limit: 1 mrad}
  - {id: BW, metric: output.bandwidth, limit: 1 Hz, output: increment}
  - {id: OPEN, metric: noise.rrw, limit: TBS}
  - {id: STIM, metric: stimulation.resolution, limit: 0.1 deg/h}
  - {id: DOC, metric: failure-detection.coverage, limit: 90 %, verification: [analysis]}
"""


@pytest.fixture(scope="module")
def campaign(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("campaign")
    static = folder / "static.yaml"
    static.write_text(STATIC, encoding="utf-8")
    simulate_campaign(
        FMM / "astrix120-fog.yaml",
        [static, FMM / "scale-factor-steps.yaml"],
        folder / "out",
        units=2,
        seed=3,
        formats=("npz",),
    )
    return folder / "out" / "campaign.yaml"


@pytest.fixture(scope="module")
def spec_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("spec") / "spec.yaml"
    path.write_text(SPEC, encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def results(spec_file: Path, campaign: Path) -> Results:
    return verify(load_spec(spec_file), campaign)


def test_verdicts_follow_the_data_and_the_spec(results: Results) -> None:
    verdicts = {r.id: r.verdict for r in results.requirements}
    assert verdicts["ARW-LOOSE"] == "compliant"
    assert verdicts["ARW-TIGHT"] == "non-compliant"
    assert verdicts["BIAS"] == "compliant"
    assert verdicts["OPEN"] == "to-be-specified"
    assert verdicts["STIM"] == "not-applicable"
    assert verdicts["DOC"] == "not-verified"


def test_measured_arw_matches_the_simulated_truth(results: Results, campaign: Path) -> None:
    truth = load_campaign(campaign).units
    arw = [axis["arw"] for unit in truth for axis in unit.truth["axes"]]  # type: ignore[index]
    found = results.requirement("ARW-LOOSE")
    assert found.measured is not None
    # the worst of 6 axis estimates of the same N: within 10 % of it
    assert found.measured.si == pytest.approx(max(arw), rel=0.10)


def test_requirements_without_usable_records_say_what_the_test_lacks(results: Results) -> None:
    reasons = {r.id: r.justification for r in results.requirements if r.verdict == "not-verified"}
    assert "two perpendicular orientations" in reasons["MIS"]
    assert "no sine record" in reasons["BW"]
    assert "declares no document" in reasons["DOC"]


def test_every_verdict_has_a_justification_and_evidence_has_hashes(results: Results) -> None:
    for result in results.requirements:
        assert result.justification
        for record in result.records:
            assert len(record.sha256) == 64
    arw = results.requirement("ARW-LOOSE")
    assert arw.records and arw.worst_unit in {u.unit for u in arw.per_unit}


def test_clauses_roll_up_over_the_whole_standard(results: Results) -> None:
    from ecssgyro.standard import catalogue

    statuses = {c.id: c for c in results.clauses}
    assert set(statuses) == set(catalogue().ids)
    assert statuses["5.4.3.2b.3"].status == "non-compliant"  # ARW-TIGHT traces there
    assert statuses["5.4.13.1a"].status == "not-applicable"


def test_same_inputs_give_byte_identical_results_in_parallel(
    spec_file: Path, campaign: Path, results: Results
) -> None:
    again = verify(load_spec(spec_file), campaign, jobs=2)
    assert json.dumps(again.model_dump(mode="json"), sort_keys=True) == json.dumps(
        results.model_dump(mode="json"), sort_keys=True
    )


def test_cli_writes_results_exits_1_and_refuses_to_overwrite(
    spec_file: Path, campaign: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "results.json"
    assert main(["verify", str(spec_file), str(campaign), "-o", str(out), "--quiet"]) == 1
    table = capsys.readouterr().out
    assert "ARW-TIGHT" in table and "NC" in table
    Results.model_validate_json(out.read_text(encoding="utf-8"))
    assert main(["verify", str(spec_file), str(campaign), "-o", str(out)]) == 2
    assert "not overwriting" in capsys.readouterr().err
    code = main(
        ["verify", str(spec_file), str(campaign), "-o", str(tmp_path / "x.json"), "--only", "NOPE"]
    )
    assert code == 2


def test_any_concurrent_futures_executor_runs_the_record_analyses(
    spec_file: Path, campaign: Path, results: Results
) -> None:
    """Dask's Client is a concurrent.futures executor: the engine takes any of them."""
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(max_workers=2) as pool:
        again = verify(load_spec(spec_file), campaign, executor=pool, only=["ARW-LOOSE"])
    assert again.requirement("ARW-LOOSE") == results.requirement("ARW-LOOSE")


def _copy_campaign(campaign: Path, tmp_path: Path, *, hashes: bool = True) -> Path:
    """A copy to damage; without `hashes`, as a measured campaign with no SHA-256 per record,
    so that the reader (not the hash check) meets the damage."""
    import re
    import shutil

    target = tmp_path / "campaign"
    shutil.copytree(campaign.parent, target)
    if not hashes:
        text = (target / "campaign.yaml").read_text(encoding="utf-8")
        text = re.sub(r"\n *sha256: [0-9a-f]{64}", "", text)
        (target / "campaign.yaml").write_text(text, encoding="utf-8")
    return target / "campaign.yaml"


def _snapshot(folder: Path) -> dict[str, bytes]:
    return {str(p): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def test_a_missing_record_file_is_one_clear_error_and_nothing_is_written(
    spec_file: Path, campaign: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    copy = _copy_campaign(campaign, tmp_path, hashes=False)
    victim = sorted((copy.parent / "records").rglob("static*Z_raw.npz"))[0]
    victim.unlink()
    before = _snapshot(copy.parent)
    out = tmp_path / "results.json"
    assert main(["verify", str(spec_file), str(copy), "-o", str(out), "--quiet"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "does not exist" in err[0] and victim.name in err[0]
    assert not out.exists() and _snapshot(copy.parent) == before


def test_an_unreadable_record_is_one_clear_error_naming_the_column(
    spec_file: Path, campaign: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    import numpy as np

    copy = _copy_campaign(campaign, tmp_path, hashes=False)
    victim = sorted((copy.parent / "records").rglob("static*Z_raw.npz"))[0]
    with np.load(victim) as data:
        columns = {k: data[k] for k in data.files}
    output = next(k for k in columns if k.startswith("increment"))
    columns[output.replace("[arcsec]", "[furlong]")] = columns.pop(output)
    np.savez(victim, **columns)
    before = _snapshot(copy.parent)
    out = tmp_path / "results.json"
    assert main(["verify", str(spec_file), str(copy), "-o", str(out), "--quiet"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "furlong" in err[0] and "no results written" in err[0]
    assert not out.exists() and _snapshot(copy.parent) == before


def test_a_campaign_without_negative_rates_cannot_give_a_scale_factor(
    spec_file: Path, tmp_path: Path
) -> None:
    profile = tmp_path / "positive-only.yaml"
    profile.write_text(
        "name: positive-only\nrole: motion-table\nsite: {name: Toulouse, latitude: 43.56 deg}\n"
        "segments:\n  - {kind: static, duration: 30 s}\n"
        "  - {kind: steps, rates: [5 deg/s, 10 deg/s], revolutions: 2, rest: 5 s}\n",
        encoding="utf-8",
    )
    simulate_campaign(
        FMM / "astrix120-fog.yaml", [profile], tmp_path / "out", units=1, seed=2, formats=("npz",)
    )
    found = verify(load_spec(spec_file), tmp_path / "out" / "campaign.yaml", only=["SF"])
    (result,) = found.requirements
    assert result.verdict == "not-verified"
    assert "positive and at negative rates" in result.justification


def test_results_json_validates_against_the_committed_schema(
    spec_file: Path, campaign: Path, tmp_path: Path
) -> None:
    import jsonschema

    out = tmp_path / "results.json"
    main(["verify", str(spec_file), str(campaign), "-o", str(out), "--quiet"])
    schema = json.loads((ROOT / "schemas" / "results.schema.json").read_text(encoding="utf-8"))
    jsonschema.validate(json.loads(out.read_text(encoding="utf-8")), schema)
    broken = json.loads(out.read_text(encoding="utf-8"))
    broken["requirements"][0]["verdict"] = "probably fine"
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(broken, schema)
