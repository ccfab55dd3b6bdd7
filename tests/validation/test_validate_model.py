"""validate-model: a campaign simulated with the model agrees with it; a model with one
parameter three times off disagrees on exactly that parameter."""

from __future__ import annotations

from pathlib import Path

import pytest

from ecssgyro.sim.run import load_gyro_model
from ecssgyro.validation.model_check import NOISE_TERMS, ModelValidation, validate_model
from tests.verify.simulated import FMM, model_variant, simulate

STATIC = "role: static\nsegments:\n  - {kind: static, duration: 1200 s}\n"
LEVEL = 0.9973
ARW = "arw: {nominal: 0.002 deg/sqrt(h), worst_case: 0.003 deg/sqrt(h)}"
BIAS = "compensated_value: {nominal: 0 deg/h, spread: 0.002 deg/h, worst_case: 0.006 deg/h}"


@pytest.fixture(scope="module")
def campaign(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return simulate(tmp_path_factory.mktemp("validate"), {"static": STATIC}, units=2, seed=17)


def _validate(campaign: Path, model: Path) -> ModelValidation:
    return validate_model(load_gyro_model(model), campaign, LEVEL)


def test_the_model_agrees_with_its_own_campaign(campaign: Path) -> None:
    result = _validate(campaign, FMM / "astrix120-fog.yaml")
    assert result.status == "validated"
    # 2 units x 3 axes, each the five noise terms and the bias
    assert len(result.comparisons) == 2 * 3 * (len(NOISE_TERMS) + 1)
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
