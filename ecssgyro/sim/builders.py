"""Build an FMM model from a data sheet's figures or from a procurement spec's limits.

A data sheet (Annex B) quotes a handful of figures: ARW, bias instability (the ADEV floor),
bias, scale factor error, non-linearity, misalignment ... `from_datasheet` turns them into a
model: noise coefficients are taken as the unit's values (the bias instability floor is
converted to the flicker coefficient B = floor / 0.664), and the error figures as worst-case
values of the ensemble with a 1-sigma spread of figure / k (k = 3 by default: a figure read
as a 3-sigma bound).

`from_spec` does the same from a procurement spec: each requirement's limit becomes the
worst case of the matching parameter (5.5g), its spread follows from the performance type
(max or 99.7 %: limit / 3, 95 %: / 2, 1-sigma or 68 %: / 1, peak-to-peak: / 6). Sensitivities
given as a change over a temperature range become a slope over that range. Limits still
'TBS' are left out, and so are metrics the FMM has no parameter for.
"""

from __future__ import annotations

import math
from typing import Any

from ecssgyro.core.errors import SpecError
from ecssgyro.core.quantities import Quantity, Range
from ecssgyro.core.units import si_value
from ecssgyro.sim.parameters import GyroModel
from ecssgyro.spec.model import Requirement, Spec, WithTemperatureRange

#: ADEV floor of true 1/f rate noise over its coefficient B: sqrt(2 ln 2 / pi).
FLICKER_FLOOR = math.sqrt(2.0 * math.log(2.0) / math.pi)

#: Sigma multiple a limit of each performance type stands for (Gaussian reading, 5.1.1).
SIGMAS = {"max": 3.0, "99.7%": 3.0, "95%": 2.0, "68%": 1.0, "1-sigma": 1.0, "peak-to-peak": 6.0}

_AXES = {
    1: [{"name": "Z", "direction": [0, 0, 1]}],
    3: [
        {"name": "X", "direction": [1, 0, 0]},
        {"name": "Y", "direction": [0, 1, 0]},
        {"name": "Z", "direction": [0, 0, 1]},
    ],
}


def _si(si: float, unit: str) -> str:
    """An SI value as text in its SI unit, e.g. '4.8e-08 rad/s'."""
    return f"{si!r} {unit}".strip()


def _spread(worst: float, sigmas: float, unit: str) -> dict[str, str]:
    """A zero-mean error parameter whose worst case is `worst`, 1-sigma worst / sigmas."""
    return {
        "nominal": _si(0.0, unit),
        "worst_case": _si(worst, unit),
        "spread": _si(worst / sigmas, unit),
    }


def from_datasheet(
    name: str,
    *,
    input_range: str,
    sample_rate: str,
    arw: str | None = None,
    bias_instability: str | None = None,
    rrw: str | None = None,
    awn: str | None = None,
    bias: str | None = None,
    bias_repeatability: str | None = None,
    scale_factor_error: str | None = None,
    non_linearity: str | None = None,
    misalignment: str | None = None,
    axes: int = 3,
    technology: str = "other",
    output_type: str = "increment",
    sigmas: float = 3.0,
) -> GyroModel:
    """A model from data-sheet figures (each a quantity with its unit, e.g. '0.15 deg/sqrt(h)')."""
    if axes not in _AXES:
        raise SpecError(
            f"axes: {axes}", hint="1 or 3 (orthogonal); write the model YAML for other layouts"
        )
    data: dict[str, Any] = {
        "name": name,
        "description": f"Built from data-sheet figures; error figures read as {sigmas:g}-sigma.",
        "technology": technology,
        "axes": _AXES[axes],
        "input_range": input_range,
        "output": {"type": output_type, "sample_rate": sample_rate},
        "noise": {},
        "bias": {},
        "scale_factor": {},
        "alignment": {},
    }
    if arw is not None:
        data["noise"]["arw"] = arw
    if bias_instability is not None:
        floor = si_value(bias_instability, "angular rate")
        data["noise"]["bias_instability"] = _si(floor / FLICKER_FLOOR, "rad/s")
    if rrw is not None:
        data["noise"]["rrw"] = rrw
    if awn is not None:
        data["noise"]["awn"] = awn
    if bias is not None:
        data["bias"]["value"] = _spread(si_value(bias, "angular rate"), sigmas, "rad/s")
    if bias_repeatability is not None:
        data["bias"]["switch_on_repeatability"] = _si(
            si_value(bias_repeatability, "angular rate") / sigmas, "rad/s"
        )
    if scale_factor_error is not None:
        data["scale_factor"]["error"] = _spread(si_value(scale_factor_error, "ratio"), sigmas, "")
    if non_linearity is not None:
        data["scale_factor"]["non_linearity"] = _si(si_value(non_linearity, "ratio"), "")
    if misalignment is not None:
        # a half-cone figure: each of the two projections gets 1/sqrt(2) of it
        component = si_value(misalignment, "angle") / math.sqrt(2.0)
        data["alignment"]["misalignment_x"] = _spread(component, sigmas, "rad")
        data["alignment"]["misalignment_y"] = _spread(component, sigmas, "rad")
    return GyroModel.model_validate(data)


def _limit(requirement: Requirement) -> float | None:
    limit = requirement.limit
    return limit.si if isinstance(limit, Quantity) else None


def _span(requirement: Requirement) -> float | None:
    band = requirement.temperature_range if isinstance(requirement, WithTemperatureRange) else None
    if isinstance(band, Range) and band.high.si > band.low.si:
        return band.high.si - band.low.si
    return None


def from_spec(spec: Spec, name: str | None = None) -> GyroModel:
    """A model whose worst-case values are the spec's limits (see the module docstring)."""
    config = spec.configuration
    count = config.axes if config is not None and isinstance(config.axes, int) else 3
    names = (
        config.axis_names
        if config is not None and isinstance(config.axis_names, list)
        else ["X", "Y", "Z"][:count]
        if count <= 3
        else [f"A{i + 1}" for i in range(count)]
    )
    matrix = config.transformation_matrix if config is not None else None
    directions: list[object]
    if isinstance(matrix, list) and len(matrix) == len(names):
        directions = [list(row) for row in matrix]
    elif count <= 3:
        directions = [d["direction"] for d in _AXES[3][:count]]
    else:
        raise SpecError(
            f"{count} axes but no transformation_matrix", hint="give it in configuration"
        )
    fs = spec.timing.measurement_frequency if spec.timing is not None else None
    sample_rate = fs.text if isinstance(fs, Quantity) else "10 Hz"
    conditions = (spec.conditions or {}).get(spec.defaults.conditions or "")
    if conditions is None and spec.conditions:
        conditions = next(iter(spec.conditions.values()))
    input_range = "100 deg/s"
    if conditions is not None and isinstance(conditions.input_range, Quantity):
        input_range = conditions.input_range.text
    data: dict[str, Any] = {
        "name": name or f"FMM at the limits of {spec.document.id}",
        "description": f"Worst cases are the limits of spec {spec.document.id} issue "
        f"{spec.document.issue}; spreads follow the performance types.",
        "axes": [{"name": n, "direction": d} for n, d in zip(names, directions, strict=True)],
        "input_range": input_range,
        "output": {"sample_rate": sample_rate},
        "noise": {},
        "bias": {},
        "scale_factor": {},
        "alignment": {},
        "timing": {},
        "start_up": {},
        "temperature": {},
        "compensation": {"enabled": False},
        "deadband": {},
    }
    if conditions is not None and isinstance(conditions.temperature_range, Range):
        data["temperature"]["operating_min"] = conditions.temperature_range.low.text
        data["temperature"]["operating_max"] = conditions.temperature_range.high.text
    if spec.anti_aliasing is not None and isinstance(spec.anti_aliasing.filter_frequency, Quantity):
        data["anti_aliasing"] = {"filter_frequency": spec.anti_aliasing.filter_frequency.text}
    compensated = False
    for requirement in spec.requirements:
        value = _limit(requirement)
        if value is None:
            continue
        ptype = spec.effective(requirement).performance_type
        k = SIGMAS.get(str(ptype), 3.0)
        metric = requirement.metric
        span = _span(requirement)
        target = _TARGETS.get(metric)
        if metric in _COEFFICIENTS:
            section, key, unit = _COEFFICIENTS[metric]
            if metric == "noise.bias-instability":
                value /= FLICKER_FLOOR
            data[section][key] = _si(value, unit)
        elif target is not None:
            section, key, unit, kind = target
            if kind == "per-range":
                if span is None:
                    continue
                value /= span
            if kind == "sigma":
                data[section][key] = _si(value / k, unit)
            elif kind == "half-cone":
                for axis in ("x", "y"):
                    data[section][f"{key}_{axis}"] = _spread(value / math.sqrt(2.0), k, unit)
            elif kind == "half-cone-sigma":
                data[section][key] = _si(value / k / math.sqrt(2.0), unit)
            elif kind == "value":
                data[section][key] = _si(value, unit)
            else:
                data[section][key] = _spread(value, k, unit)
            compensated |= metric in ("bias.compensated", "scale-factor.compensated")
    data["compensation"]["enabled"] = compensated
    warm = data["start_up"].get("warm_up_duration")
    start = data["start_up"].get("start_up_duration")
    if warm is not None and start is not None and float(warm.split()[0]) < float(start.split()[0]):
        data["start_up"]["warm_up_duration"] = start
    return GyroModel.model_validate(data)


#: Noise coefficients: the limit is the unit's coefficient.
_COEFFICIENTS = {
    "noise.arw": ("noise", "arw", "rad/s**0.5"),
    "noise.rrw": ("noise", "rrw", "rad/s**1.5"),
    "noise.rate-ramp": ("noise", "rate_ramp", "rad/s**2"),
    "noise.bias-instability": ("noise", "bias_instability", "rad/s"),
    "noise.quantisation": ("noise", "awn", "rad"),
}

#: Other limits: (section, key, SI unit, how the limit maps).
_TARGETS = {
    "bias.compensated": ("bias", "compensated_value", "rad/s", "spread"),
    "bias.uncompensated": ("bias", "value", "rad/s", "spread"),
    "bias.repeatability.switch-on": ("bias", "switch_on_repeatability", "rad/s", "sigma"),
    "bias.repeatability.mechanical": ("bias", "environment_repeatability", "rad/s", "sigma"),
    "bias.thermal-sensitivity": ("bias", "temperature_sensitivity", "rad/s/K", "per-range"),
    "bias.thermal-gradient-sensitivity": (
        "bias",
        "temperature_gradient_sensitivity",
        "rad/K",
        "spread",
    ),
    "scale-factor.compensated": ("scale_factor", "compensated_error", "", "spread"),
    "scale-factor.uncompensated": ("scale_factor", "error", "", "spread"),
    "scale-factor.non-linearity": ("scale_factor", "non_linearity", "", "spread"),
    "scale-factor.repeatability.switch-on": (
        "scale_factor",
        "switch_on_repeatability",
        "",
        "sigma",
    ),
    "scale-factor.repeatability.mechanical": (
        "scale_factor",
        "environment_repeatability",
        "",
        "sigma",
    ),
    "scale-factor.thermal-sensitivity": (
        "scale_factor",
        "temperature_sensitivity",
        "1/K",
        "per-range",
    ),
    "scale-factor.deadband": ("deadband", "width", "rad/s", "value"),
    "misalignment.absolute": ("alignment", "misalignment", "rad", "half-cone"),
    "misalignment.repeatability.absolute.mechanical": (
        "alignment",
        "environment_repeatability",
        "rad",
        "half-cone-sigma",
    ),
    "datation.quantisation": ("timing", "time_tag_quantisation", "s", "value"),
    "datation.jitter": ("timing", "time_tag_jitter", "s", "value"),
    "datation.scale-factor-error": ("timing", "time_tag_scale_factor_error", "", "spread"),
    "start-up.duration": ("start_up", "start_up_duration", "s", "value"),
    "warm-up.duration": ("start_up", "warm_up_duration", "s", "value"),
}
