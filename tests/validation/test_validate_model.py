"""validate-model: a campaign simulated with the model agrees with it; a model with one
parameter three times off disagrees on exactly that parameter."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from ecssgyro.cli.app import main
from ecssgyro.sim.run import load_gyro_model
from ecssgyro.validation.model_check import NOISE_TERMS, ModelValidation, validate_model
from ecssgyro.validation.results import read_validation
from tests.verify.simulated import FMM, SITE, model_variant, simulate

STATIC = "role: static\nsegments:\n  - {kind: static, duration: 1200 s}\n"
LEVEL = 0.9973
ARW = "arw: {nominal: 0.002 deg/sqrt(h), worst_case: 0.003 deg/sqrt(h)}"
BIAS = "compensated_value: {nominal: 0 deg/h, spread: 0.002 deg/h, worst_case: 0.006 deg/h}"


@pytest.fixture(scope="module")
def campaign(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return simulate(tmp_path_factory.mktemp("validate"), {"static": STATIC}, units=1, seed=17)


def _validate(campaign: Path, model: Path) -> ModelValidation:
    return validate_model(load_gyro_model(model), campaign, LEVEL)


def test_the_model_agrees_with_its_own_campaign(campaign: Path) -> None:
    result = _validate(campaign, FMM / "astrix120-fog.yaml")
    assert result.status == "validated"
    # 3 axes, each the five noise terms and the bias
    assert len(result.comparisons) == 3 * (len(NOISE_TERMS) + 1)
    assert result.skipped == ()
    arw = [c for c in result.comparisons if c.quantity == "noise.arw"]
    assert all(not c.bound and c.estimator == "oadev" for c in arw)
    # K and R are bounds that Theo1 decides on 20 minutes
    rrw = [c for c in result.comparisons if c.quantity == "noise.rrw"]
    assert all(c.bound and c.estimator == "oadev+theo1" for c in rrw)


@pytest.mark.parametrize(
    ("old", "new", "quantity"),
    [
        (ARW, ARW.replace("0.002", "0.006").replace("0.003", "0.009"), "noise.arw"),
        (ARW, ARW.replace("0.002", "0.00067"), "noise.arw"),
        ("awn: 0.005 arcsec", "awn: 0.015 arcsec", "noise.awn"),
        # a zero bias has no factor of three: ten spreads off instead
        (BIAS, BIAS.replace("nominal: 0 deg/h", "nominal: 0.02 deg/h"), "bias.compensated_value"),
    ],
)
def test_one_parameter_off_fails_on_that_quantity_alone(
    campaign: Path, tmp_path: Path, old: str, new: str, quantity: str
) -> None:
    wrong = model_variant(tmp_path, {old: new})
    result = _validate(campaign, wrong)
    assert result.status == "not validated"
    assert result.disagreeing == (quantity,)


def run_cli(args: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    code = main(args)
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_cli_writes_json_and_html_and_fmm_doc_reads_the_status(
    campaign: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    model = str(FMM / "astrix120-fog.yaml")
    out = tmp_path / "validation.json"
    code, said, _ = run_cli(["validate-model", model, str(campaign), "-o", str(out)], capsys)
    assert code == 0 and "(validated)" in said and "99.73 %" in said
    written = read_validation(out)
    assert written == _validate(campaign, FMM / "astrix120-fog.yaml")
    document = json.loads(out.read_text(encoding="utf-8"))
    assert document["status"] == "validated" and document["disagreeing"] == []
    # nothing the user wrote is overwritten without --force
    code, _, err = run_cli(["validate-model", model, str(campaign), "-o", str(out)], capsys)
    assert code == 2 and "--force" in err
    html = tmp_path / "validation.html"
    code, _, _ = run_cli(
        ["validate-model", model, str(campaign), "-o", str(html), "--level", "0.95"], capsys
    )
    assert code == 0 and "noise.rrw" in html.read_text(encoding="utf-8")
    described = tmp_path / "fmm.html"
    profile = tmp_path / "short.yaml"  # a short expected-output profile keeps the test quick
    profile.write_text(f"name: short\n{SITE}{STATIC.replace('1200 s', '120 s')}", "utf-8")
    code, _, _ = run_cli(
        ["fmm-doc", model, "--validation", str(out), "-o", str(described), "-p", str(profile)],
        capsys,
    )
    text = described.read_text(encoding="utf-8")
    assert code == 0 and "Validated against the campaign" in text and "Open issue" in text


def test_cli_refuses_a_level_in_percent_and_a_file_of_the_wrong_kind(
    campaign: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    model = str(FMM / "astrix120-fog.yaml")
    code, _, err = run_cli(
        ["validate-model", model, str(campaign), "-o", str(tmp_path / "v.json"), "--level", "95"],
        capsys,
    )
    assert code == 2 and "between 0 and 1" in err and "Traceback" not in err
    code, _, err = run_cli(
        ["fmm-doc", model, "--validation", model, "-o", str(tmp_path / "f.html")], capsys
    )
    assert code == 2 and "not a validation file" in err
