"""Campaigns written by hand from arrays, for tests whose true answer is a closed form.

The FMM draws its errors at random; these records hold exactly the bias, temperature and
power cycles a test states, plus seeded white noise, so the expected value is computed
from the test's own numbers. The sensing axis points east: it sees no Earth rate. Verify
them with `tests.verify.simulated.run`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import numpy.typing as npt
import yaml

DEG_PER_H = math.pi / 180 / 3600
EAST = (1.0, 0.0, 0.0)
UP = (0.0, 0.0, 1.0)
Floats = npt.NDArray[np.float64]


@dataclass
class HandRecord:
    """One record: the rate (rad/s) at the sample times of `time` (s, also the reference)."""

    name: str
    role: str
    time: Floats
    rate: Floats
    unit: str = "U1"
    axis: str = "X"
    valid: npt.NDArray[np.bool_] | None = None
    temperature: Floats | None = None
    """Gyro temperature, K; without it the record has no temperature column."""
    applied_rate: Floats | None = None
    reference_time: bool = True
    """Write the time column also as the external reference time."""
    start: str = "measurement"
    events: list[str] = field(default_factory=list)
    elapsed: float | None = None
    """Date of the record start in the campaign, s."""
    set_temperature: str = "20 degC"
    thermal: str = "constant"


def write_campaign(folder: Path, records: list[HandRecord], units: int = 1) -> Path:
    """Write the records (npz) and a campaign file naming them; return the campaign path."""
    folder.mkdir(parents=True, exist_ok=True)
    entries = []
    for record in records:
        dt = float(record.time[1] - record.time[0])
        columns: dict[str, Floats | npt.NDArray[np.int8]] = {
            "time[s]": record.time,
            "rate[rad/s]": record.rate,
        }
        if record.reference_time:
            columns["reference_time[s]"] = record.time
        if record.valid is not None:
            columns["valid"] = record.valid.astype(np.int8)
        if record.temperature is not None:
            columns["temperature[K]"] = record.temperature
        if record.applied_rate is not None:
            columns["applied_rate[rad/s]"] = record.applied_rate
        np.savez(folder / f"{record.name}.npz", **columns)  # type: ignore[arg-type]
        duration = float(record.time[-1] - record.time[0]) + dt
        conditions: dict[str, object] = {
            "temperature": record.set_temperature,
            "thermal": record.thermal,
            "start": record.start,
            "events": record.events,
        }
        if record.elapsed is not None:
            conditions["elapsed"] = f"{record.elapsed} s"
        entries.append(
            {
                "file": f"{record.name}.npz",
                "format": "npz",
                "unit": record.unit,
                "axis": record.axis,
                "role": record.role,
                "profile": record.name,
                "output": "rate",
                "processing": "raw",
                "compensated": True,
                "sample_rate": f"{1 / dt:g} Hz",
                "orientation": {"input_axis": list(EAST), "table_axis": list(UP)},
                "segments": [
                    {
                        "kind": "static",
                        "start": f"{record.time[0]} s",
                        "duration": f"{duration} s",
                        "input_axis": list(EAST),
                    }
                ],
                "conditions": conditions,
            }
        )
    serials = sorted({r.unit for r in records} | {f"U{i + 1}" for i in range(units)})
    campaign = {
        "campaign": "hand-made",
        "site": {"name": "Toulouse", "latitude": "43.56 deg", "earth_rate": "7.292115e-05 rad/s"},
        "units": [{"serial": s, "model": "hand-made"} for s in serials],
        "records": entries,
    }
    path = folder / "campaign.yaml"
    path.write_text(yaml.safe_dump(campaign, sort_keys=False), encoding="utf-8")
    return path


def white(n: int, sigma: float, seed: int) -> Floats:
    """Seeded white noise of standard deviation `sigma`."""
    return np.random.default_rng(seed).normal(0.0, sigma, n)
