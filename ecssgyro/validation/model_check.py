"""Does a campaign's measured behaviour agree with what the FMM predicts (5.5c, 5.5i)?

For every static record of the campaign the noise terms of IEEE 952 (the model's predicted
Allan deviation, term by term) and the bias are measured with the project's analyses and
set beside the model's nominal value. A quantity agrees when the difference is within
z sqrt(u**2 + s**2): u the measurement's standard uncertainty, s the model's own 1-sigma
spread over units (5.1, the `spread` of the parameter), z the two-sided normal quantile at
the confidence level. A term the record cannot show is an upper bound; it agrees when the
model's value minus z s lies under the bound. A model with one parameter wrong by a factor
of three fails on that quantity and no other (tests/validation).

Predicted bias: the nominal bias (the compensated one for a compensated output) plus the
nominal thermal slope times the internal temperature's offset from the reference; its
spread adds the switch-on repeatability, the thermal slope's spread times the offset and,
for a compensated output, the residual slope times the temperature reading's spread.
Only records that start warm, at constant temperature and outside an environment step are
used for the bias (the others carry warm-up and step draws the comparison does not model).
Scale factor and misalignment are not compared yet (`NOT_COMPARED`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

from ecssgyro.analysis.bias import estimate_bias
from ecssgyro.analysis.earth import earth_rate_on_axis
from ecssgyro.analysis.noise_analysis import analyse_noise
from ecssgyro.analysis.runs import rate_and_time, valid_mask
from ecssgyro.core.errors import EcssGyroError
from ecssgyro.core.tolerance import normal_quantile
from ecssgyro.data.campaign import CampaignRecord, load_campaign
from ecssgyro.data.declared import declared_of, read_declared
from ecssgyro.data.record import Record
from ecssgyro.sim.parameters import GyroModel
from ecssgyro.sim.quantities import Parameter

Agreement = Literal["agrees", "disagrees"]
Status = Literal["validated", "not validated", "not checked"]

#: Noise parameter of the model -> IEEE 952 term of the fit.
NOISE_TERMS = {
    "noise.awn": "Q",
    "noise.arw": "N",
    "noise.bias_instability": "B",
    "noise.rrw": "K",
    "noise.rate_ramp": "R",
}
#: What this version does not compare, for the FMM description's open issues.
NOT_COMPARED = (
    "scale factor error (5.4.4) against the rate-table records",
    "misalignment (5.4.5) against the multi-position records",
    "the outputs of dynamic profiles (sine, sweep, steps) against the model's response",
)


@dataclass(frozen=True)
class Comparison:
    """One quantity of one record: the model's value against the measured one, SI."""

    quantity: str
    """The model parameter, e.g. 'noise.arw' or 'bias.value'."""
    unit: str
    axis: str
    record: str
    predicted: float
    spread: float
    """The model's 1-sigma spread of the quantity over units."""
    measured: float
    uncertainty: float
    """Standard uncertainty of the measurement; 0 for an upper bound."""
    bound: bool
    """The measurement is an upper bound: the record cannot show the term."""
    estimator: str
    allowed: float
    """Largest difference that agrees: z sqrt(u**2 + s**2) (for a bound, z s)."""
    agreement: Agreement
    display_unit: str
    """The unit the model file writes the parameter in."""

    @property
    def difference(self) -> float:
        return self.measured - self.predicted


@dataclass(frozen=True)
class ModelValidation:
    """Every comparison of a model against a campaign, at a confidence level."""

    model: str
    campaign: str
    level: float
    comparisons: tuple[Comparison, ...]
    skipped: tuple[str, ...]
    """Records not used, each with the reason."""

    @property
    def disagreeing(self) -> tuple[str, ...]:
        """The quantities that disagree in at least one record, in order of appearance."""
        found: list[str] = []
        for c in self.comparisons:
            if c.agreement == "disagrees" and c.quantity not in found:
                found.append(c.quantity)
        return tuple(found)

    @property
    def status(self) -> Status:
        if not self.comparisons:
            return "not checked"
        return "not validated" if self.disagreeing else "validated"


def _parameter(model: GyroModel, path: str) -> Parameter:
    group, name = path.split(".")
    value = getattr(getattr(model, group), name)
    assert isinstance(value, Parameter)
    return value


def _spread(parameter: Parameter) -> float:
    return 0.0 if parameter.spread is None else abs(parameter.spread.si)


def _unit_text(parameter: Parameter) -> str:
    text = parameter.nominal.text.strip()
    return text.split(" ", 1)[1] if " " in text else ""


def _agreement(
    predicted: float, spread: float, measured: float, uncertainty: float, bound: bool, z: float
) -> tuple[float, Agreement]:
    if bound:
        allowed = z * spread
        return allowed, "agrees" if predicted - allowed <= measured else "disagrees"
    allowed = z * math.hypot(uncertainty, spread)
    return allowed, "agrees" if abs(measured - predicted) <= allowed else "disagrees"


def _noise(
    model: GyroModel, entry: CampaignRecord, record: Record, level: float, z: float
) -> list[Comparison]:
    analysis = analyse_noise(record, level=level)
    found = []
    for path, term in NOISE_TERMS.items():
        parameter = _parameter(model, path)
        predicted = abs(parameter.nominal.si)
        if term == "Q" and model.output.angle_lsb is not None:
            # the record's white angle noise includes the output quantisation (LSB / sqrt 12)
            predicted = math.hypot(predicted, model.output.angle_lsb.si / math.sqrt(12.0))
        coefficient, estimator, _ = analysis.decided(term)
        bound = not coefficient.observable
        uncertainty = 0.0 if bound else (coefficient.high - coefficient.low) / (2.0 * z)
        spread = _spread(parameter)
        allowed, agreement = _agreement(predicted, spread, coefficient.value, uncertainty, bound, z)
        found.append(
            Comparison(
                path,
                entry.unit,
                entry.axis,
                entry.file,
                predicted,
                spread,
                coefficient.value,
                uncertainty,
                bound,
                estimator,
                allowed,
                agreement,
                _unit_text(parameter),
            )
        )
    return found


def _bias_usable(entry: CampaignRecord) -> str | None:
    conditions = entry.conditions
    if conditions.start != "measurement":
        return f"starts in {conditions.start} (warm-up not modelled here)"
    if conditions.thermal != "constant":
        return f"temperature {conditions.thermal}"
    if conditions.environment is not None:
        return f"environment step ({conditions.environment})"
    return None


def _bias(
    model: GyroModel, entry: CampaignRecord, record: Record, latitude: float, z: float
) -> Comparison:
    b = model.bias
    value = b.compensated_value if entry.compensated else b.value
    slope = (
        b.compensated_temperature_sensitivity if entry.compensated else b.temperature_sensitivity
    )
    temperature = model.temperature
    offset = (
        entry.conditions.temperature.si + temperature.self_heating.si - temperature.reference.si
    )
    predicted = value.nominal.si + slope.nominal.si * offset
    parts = [_spread(value), b.switch_on_repeatability.si, _spread(slope) * offset]
    if entry.compensated:
        reading = _spread(temperature.measurement_bias)
        parts.append(b.temperature_sensitivity.nominal.si * reading)
    spread = math.sqrt(sum(p * p for p in parts))
    rate, time = rate_and_time(record)
    keep = valid_mask(record, len(rate))
    earth = earth_rate_on_axis(entry.orientation.input_axis, latitude).estimate
    estimate = estimate_bias(time[keep], rate[keep], earth_rate=earth)
    allowed, agreement = _agreement(
        predicted, spread, estimate.estimate, estimate.uncertainty, False, z
    )
    return Comparison(
        "bias.compensated_value" if entry.compensated else "bias.value",
        entry.unit,
        entry.axis,
        entry.file,
        predicted,
        spread,
        estimate.estimate,
        estimate.uncertainty,
        False,
        "mean less Earth rate",
        allowed,
        agreement,
        _unit_text(value),
    )


def validate_model(model: GyroModel, campaign_path: Path, level: float) -> ModelValidation:
    """Compare the model with every static record of the campaign at `level` (two-sided)."""
    campaign = load_campaign(campaign_path)
    z = normal_quantile(0.5 + level / 2.0)
    latitude = campaign.site.latitude.si
    comparisons: list[Comparison] = []
    skipped: list[str] = []
    for entry in campaign.records:
        if entry.role != "static" or entry.processing != "raw":
            continue
        path = campaign_path.parent / entry.file
        try:
            record, _ = read_declared(str(path), declared_of(entry, campaign_path))
            comparisons.extend(_noise(model, entry, record, level, z))
            reason = _bias_usable(entry)
            if reason is None:
                comparisons.append(_bias(model, entry, record, latitude, z))
            else:
                skipped.append(f"{entry.file}: bias not compared, {reason}")
        except EcssGyroError as error:
            skipped.append(f"{entry.file}: {error.message}")
    if not any(entry.role == "static" for entry in campaign.records):
        skipped.append("the campaign has no static record: nothing to compare")
    return ModelValidation(model.name, campaign.campaign, level, tuple(comparisons), tuple(skipped))
