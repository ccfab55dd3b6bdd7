"""The statistical ensemble (5.1): each simulated unit draws its own parameter values.

A unit is the model's parameters resolved to SI floats, one set per sensing axis, drawn from
a generator seeded by (seed, unit number), so unit 3 of a run is the same unit whatever the
number of units drawn. With compensation on, the effective errors are the compensated ones,
and the uncompensated thermal sensitivities act on the temperature measurement error.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, replace

import numpy as np

from ecssgyro.sim.parameters import GyroModel, SensitivityVector
from ecssgyro.sim.quantities import Case

Vector = tuple[float, float, float]


@dataclass(frozen=True)
class AxisParameters:
    """One sensing axis of one unit, SI floats (rad, s, rad/s, K, plain ratios)."""

    misalignment_x: float
    misalignment_y: float
    sf_error: float
    sf_non_linearity: float
    sf_asymmetry: float
    sf_temperature_sensitivity: float
    sf_residual_temperature_sensitivity: float  # acting on the temperature error if compensated
    bias: float
    bias_temperature_sensitivity: float
    bias_residual_temperature_sensitivity: float
    bias_gradient_sensitivity: float
    arw: float
    awn: float
    bias_instability: float
    rrw: float
    rate_ramp: float
    warm_up_bias: float
    # drawn after every other parameter, so that adding them changed no earlier draw
    misalignment_temperature_x: float = 0.0  # rad/K
    misalignment_temperature_y: float = 0.0
    # environment terms (5.4.2.2.6) and alignment ageing, drawn after those
    magnetic_sensitivity: tuple[float, float, float] = (0.0, 0.0, 0.0)  # rad/s/T, ref. frame
    g_sensitivity: tuple[float, float, float] = (0.0, 0.0, 0.0)  # rad/s/(m/s^2)
    g_squared_sensitivity: tuple[float, float, float] = (0.0, 0.0, 0.0)  # rad/s/(m/s^2)^2
    microvibration_rectification: float = 0.0  # rad/s/(m/s^2)^2
    ageing_drift_x: float = 0.0  # rad/s of misalignment change
    ageing_drift_y: float = 0.0

    def has_environment_terms(self) -> bool:
        """Whether any bias term of the magnetic field, specific force or vibration is set."""
        return any(
            (
                any(self.magnetic_sensitivity),
                any(self.g_sensitivity),
                any(self.g_squared_sensitivity),
                self.microvibration_rectification,
            )
        )


#: The terms added with the environment sensitivities: the campaign's truth lists them only
#: when drawn non-zero, so a model without them writes the campaign it wrote before.
_LATER_TERMS = (
    "magnetic_sensitivity",
    "g_sensitivity",
    "g_squared_sensitivity",
    "microvibration_rectification",
    "ageing_drift_x",
    "ageing_drift_y",
)


def _truth_of(axis: AxisParameters) -> dict[str, object]:
    values = asdict(axis)
    for name in _LATER_TERMS:
        value = values[name]
        if not (any(value) if isinstance(value, tuple) else value):
            del values[name]
        elif isinstance(value, tuple):
            values[name] = list(value)
    return values


@dataclass(frozen=True)
class UnitParameters:
    """One simulated unit of the ensemble."""

    serial: str
    number: int
    axes: tuple[AxisParameters, ...]
    time_tag_scale_factor_error: float
    temperature_measurement_bias: float

    def truth(self) -> dict[str, object]:
        """The drawn values, for the campaign file (SI floats, by axis)."""
        return {
            "time_tag_scale_factor_error": self.time_tag_scale_factor_error,
            "temperature_measurement_bias": self.temperature_measurement_bias,
            "axes": [_truth_of(axis) for axis in self.axes],
        }


def unit_rng(seed: int, number: int, stream: int) -> np.random.Generator:
    """An independent generator for (seed, unit, stream); streams keep draws apart."""
    return np.random.default_rng(np.random.SeedSequence(entropy=seed, spawn_key=(number, stream)))


def draw_unit(model: GyroModel, number: int, seed: int, case: Case) -> UnitParameters:
    """Unit `number` (1-based) of the ensemble: the model's parameters drawn for it."""
    rng = unit_rng(seed, number, 0)
    compensated = model.compensation.enabled
    axes = []
    for _axis in model.axes:
        a, sf, b, n, su = (
            model.alignment,
            model.scale_factor,
            model.bias,
            model.noise,
            model.start_up,
        )
        mis_x = (a.compensated_misalignment_x if compensated else a.misalignment_x).draw(case, rng)
        mis_y = (a.compensated_misalignment_y if compensated else a.misalignment_y).draw(case, rng)
        sf_raw_t = sf.temperature_sensitivity.draw(case, rng)
        b_raw_t = b.temperature_sensitivity.draw(case, rng)
        axes.append(
            AxisParameters(
                misalignment_x=mis_x,
                misalignment_y=mis_y,
                sf_error=(sf.compensated_error if compensated else sf.error).draw(case, rng),
                sf_non_linearity=sf.non_linearity.draw(case, rng),
                sf_asymmetry=sf.asymmetry.draw(case, rng),
                sf_temperature_sensitivity=(
                    sf.compensated_temperature_sensitivity.draw(case, rng)
                    if compensated
                    else sf_raw_t
                ),
                sf_residual_temperature_sensitivity=sf_raw_t if compensated else 0.0,
                bias=(b.compensated_value if compensated else b.value).draw(case, rng),
                bias_temperature_sensitivity=(
                    b.compensated_temperature_sensitivity.draw(case, rng)
                    if compensated
                    else b_raw_t
                ),
                bias_residual_temperature_sensitivity=b_raw_t if compensated else 0.0,
                bias_gradient_sensitivity=b.temperature_gradient_sensitivity.draw(case, rng),
                arw=n.arw.draw(case, rng),
                awn=n.awn.draw(case, rng),
                bias_instability=n.bias_instability.draw(case, rng),
                rrw=n.rrw.draw(case, rng),
                rate_ramp=n.rate_ramp.draw(case, rng),
                warm_up_bias=su.warm_up_bias_transient.draw(case, rng),
            )
        )
    time_tag_scale_factor_error = model.timing.time_tag_scale_factor_error.draw(case, rng)
    temperature_measurement_bias = model.temperature.measurement_bias.draw(case, rng)
    thermal = model.alignment.temperature_sensitivity_x, model.alignment.temperature_sensitivity_y
    axes = [
        replace(
            axis,
            misalignment_temperature_x=thermal[0].draw(case, rng),
            misalignment_temperature_y=thermal[1].draw(case, rng),
        )
        for axis in axes
    ]
    axes = [_draw_environment(model, axis, case, rng) for axis in axes]
    return UnitParameters(
        serial=f"{model.serial_prefix}-{number:03d}",
        number=number,
        axes=tuple(axes),
        time_tag_scale_factor_error=time_tag_scale_factor_error,
        temperature_measurement_bias=temperature_measurement_bias,
    )


def _draw_environment(
    model: GyroModel, axis: AxisParameters, case: Case, rng: np.random.Generator
) -> AxisParameters:
    """The environment sensitivities and alignment ageing of one axis, drawn last."""
    env, a = model.environment, model.alignment

    def vector(group: SensitivityVector) -> Vector:
        return (group.x.draw(case, rng), group.y.draw(case, rng), group.z.draw(case, rng))

    return replace(
        axis,
        magnetic_sensitivity=vector(env.magnetic_sensitivity),
        g_sensitivity=vector(env.g_sensitivity),
        g_squared_sensitivity=vector(env.g_squared_sensitivity),
        microvibration_rectification=env.microvibration_rectification.draw(case, rng),
        ageing_drift_x=a.ageing_drift_x.draw(case, rng),
        ageing_drift_y=a.ageing_drift_y.draw(case, rng),
    )
