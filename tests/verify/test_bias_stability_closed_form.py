"""Bias stability over a period (5.4.2.3.2f) from dated records: a slow linear drift over
30 days stays in the values, since every estimate of the axis is centred on one mean."""

from __future__ import annotations

import numpy as np
import pytest

from ecssgyro.verify.results import Results
from tests.verify.handmade import DEG_PER_H, HandRecord, white, write_campaign
from tests.verify.simulated import run

DAY = 86400.0
DT = 0.1
LENGTH = 2000.0  # s per record
DAYS = range(0, 31, 3)  # one record every third day, 11 in all
T = 500.0
DRIFT = 0.02 / (30 * DAY)  # deg/h per s: 0.02 deg/h over the 30 days
BIAS0 = 0.3  # deg/h

SPEC = """\
requirements:
  - {id: MAX, metric: bias.stability, limit: 0.015 deg/h, period: 30 day,
     observation_time: 500 s}
  - {id: P2P, metric: bias.stability, limit: 0.015 deg/h, period: 30 day,
     observation_time: 500 s, performance_type: peak-to-peak}
  - {id: LONGER, metric: bias.stability, limit: 0.015 deg/h, period: 40 day,
     observation_time: 500 s}
"""


def _window_middles() -> np.ndarray:
    """Dates of the windows' middle samples: windows of T from each record start."""
    starts = np.arange(0.0, LENGTH, T)
    return np.array([d * DAY + s + T / 2 - DT / 2 for d in DAYS for s in starts])


@pytest.fixture(scope="module")
def results(tmp_path_factory: pytest.TempPathFactory) -> Results:
    folder = tmp_path_factory.mktemp("bias-stability")
    time = np.arange(0.0, LENGTH, DT)
    records = [
        HandRecord(
            f"static-day{day}",
            "static",
            time,
            ((BIAS0 + DRIFT * (day * DAY + time)) + white(len(time), 0.01, seed=day)) * DEG_PER_H,
            elapsed=day * DAY,
        )
        for day in DAYS
    ]
    return run(folder, SPEC, write_campaign(folder, records))


def test_a_drift_across_dated_records_is_the_stability(results: Results) -> None:
    # a window's mean of a linear bias is its value at the window's middle sample
    biases = BIAS0 + DRIFT * _window_middles()
    departure = float(np.max(np.abs(biases - biases.mean())))  # 0.01 deg/h
    spread = float(np.ptp(biases))  # 0.02 deg/h
    # noise: 0.01 deg/h per sample, 1.4e-4 deg/h on a window of 5000 samples
    found = results.requirement("MAX")
    assert found.measured is not None
    assert found.measured.si == pytest.approx(departure * DEG_PER_H, abs=6e-4 * DEG_PER_H)
    assert found.verdict == "compliant"
    assert "44 to 44 estimates per axis over 30 day" in found.justification
    p2p = results.requirement("P2P")
    assert p2p.measured is not None
    assert p2p.measured.si == pytest.approx(spread * DEG_PER_H, abs=6e-4 * DEG_PER_H)
    assert p2p.verdict == "non-compliant"


def test_records_spanning_less_than_the_period_are_not_verified(results: Results) -> None:
    found = results.requirement("LONGER")
    assert found.verdict == "not-verified"
    assert "the static records span 30 day, less than the 40 day period" in found.justification
