"""The expected outputs of a model (Annex A, A.2.1<4>f): what the FMM description shows.

The nominal unit of the model is simulated through a profile (by default an hour static on
the bench) and the Allan deviation of each axis's raw rate is set beside the closed form of
the nominal noise terms (IEEE 952 Annex C). The report lays these numbers out; it does not
run the simulator itself.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ecssgyro.analysis.allan import allan_deviation, confidence_band, identified_alphas
from ecssgyro.core.arrays import FloatArray
from ecssgyro.sim.engine import simulate
from ecssgyro.sim.ensemble import draw_unit
from ecssgyro.sim.parameters import GyroModel
from ecssgyro.sim.profiles import Profile


@dataclass(frozen=True)
class ExpectedAxis:
    """The Allan deviation of one axis's raw rate, with its 68 % band, SI (s, rad/s)."""

    axis: str
    tau: FloatArray
    adev: FloatArray
    low: FloatArray
    high: FloatArray


def static_profile(duration_s: float = 3600.0, latitude_deg: float = 45.0) -> Profile:
    """A static record at a bench site: the profile of the expected outputs (A.2.1<4>f)."""
    return Profile.model_validate(
        {
            "name": "static",
            "role": "static",
            "description": "static on the bench, axes along East, North, Up",
            "site": {"name": "bench", "latitude": f"{latitude_deg} deg"},
            "segments": [{"kind": "static", "duration": f"{duration_s:g} s"}],
        }
    )


def adev_closed_form(model: GyroModel, tau: FloatArray) -> list[float]:
    """The closed-form ADEV (rad/s) of the nominal noise terms (IEEE 952 Annex C sum)."""
    noise = model.noise
    q2 = noise.awn.nominal.si**2
    lsb = model.output.angle_lsb
    if lsb is not None:
        q2 += lsb.si**2 / 12.0
    n = noise.arw.nominal.si
    b = noise.bias_instability.nominal.si
    k = noise.rrw.nominal.si
    r = noise.rate_ramp.nominal.si
    variance = (
        3.0 * q2 / tau**2
        + n**2 / tau
        + 2.0 * math.log(2.0) / math.pi * b**2
        + k**2 * tau / 3.0
        + r**2 * tau**2 / 2.0
    )
    return [float(v) for v in np.sqrt(variance)]


def expected_outputs(model: GyroModel, profile: Profile, seed: int) -> list[ExpectedAxis]:
    """Simulate the nominal unit through `profile`: the ADEV of each axis's raw rate."""
    unit = draw_unit(model, 1, seed, "nominal")
    outputs = [o for o in simulate(model, profile, unit, seed) if o.path == "raw"]
    dt = 1.0 / model.output.sample_rate.si
    found = []
    for output in outputs:
        rate = output.rate[output.valid.astype(bool)]
        result = allan_deviation(rate, dt)
        band = confidence_band(result, identified_alphas(rate, result))
        found.append(ExpectedAxis(output.axis, result.tau, result.deviation, band.low, band.high))
    return found
