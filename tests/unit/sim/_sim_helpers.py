"""Test-only helpers for the simulator tests: an overlapping Allan deviation and models.

The ADEV here is written from its textbook definition (IEEE 952 / NIST SP1065), independent
of any estimator in ecssgyro; it serves to check the generators against closed forms.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt

from ecssgyro.sim.parameters import GyroModel
from ecssgyro.sim.profiles import Profile


def oadev(rate: npt.NDArray[np.float64], dt: float, m: int) -> float:
    """Overlapping Allan deviation of a rate series at tau = m dt."""
    theta = np.concatenate(([0.0], np.cumsum(rate) * dt))
    second = theta[2 * m :] - 2.0 * theta[m:-m] + theta[: -2 * m]
    tau = m * dt
    return float(np.sqrt(np.mean(second * second) / (2.0 * tau * tau)))


def model(**overrides: Any) -> GyroModel:
    """A one-axis noiseless gyro on Z at 10 Hz, with overrides merged in (nested dicts)."""
    data: dict[str, Any] = {
        "name": "test gyro",
        "axes": [{"name": "Z", "direction": [0, 0, 1]}],
        "input_range": "100 deg/s",
        "output": {"sample_rate": "10 Hz", "type": "increment"},
        "start_up": {"start_up_duration": "1 s"},
    }
    for key, value in overrides.items():
        if isinstance(value, dict) and isinstance(data.get(key), dict):
            data[key] = {**data[key], **value}
        else:
            data[key] = value
    return GyroModel.model_validate(data)


def profile(segments: list[dict[str, Any]], **fields: Any) -> Profile:
    """A profile at latitude 45 deg with the given motion segments."""
    data: dict[str, Any] = {
        "name": "test",
        "role": "static",
        "site": {"latitude": "45 deg"},
        "segments": segments,
    }
    data.update(fields)
    return Profile.model_validate(data)
