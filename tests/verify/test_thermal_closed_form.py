"""Bias variation over a temperature range (5.4.2.2.5a) on a record whose bias follows a
known curve of temperature: the value is the largest change between plateaus inside the
range. The curve rises and falls back, so its fitted slope is nearly zero."""

from __future__ import annotations

import numpy as np
import pytest

from ecssgyro.verify.procedures.thermal import scalar_change, short_of_range
from ecssgyro.verify.results import Results
from tests.verify.handmade import DEG_PER_H, HandRecord, white, write_campaign
from tests.verify.simulated import run

DT = 0.5
PLATEAUS = [-20.0, 0.0, 20.0, 40.0, 60.0]  # degC, 900 s each
HOLD = 900.0
RAMP = 1.0 / 60  # K/s between plateaus
PEAK = 0.05  # deg/h above the ends, at 20 degC
OFFSET = 0.2  # deg/h


def _bias(celsius: np.ndarray) -> np.ndarray:
    """deg/h: a parabola over -20 to 60 degC, 0 at both ends, PEAK at 20 degC."""
    return OFFSET + PEAK * (1 - ((celsius - 20.0) / 40.0) ** 2)


def _temperature_profile() -> np.ndarray:
    pieces = []
    for i, level in enumerate(PLATEAUS):
        pieces.append(np.full(round(HOLD / DT), level))
        if i + 1 < len(PLATEAUS):
            steps = round((PLATEAUS[i + 1] - level) / RAMP / DT)
            pieces.append(level + RAMP * DT * np.arange(steps))
    return np.concatenate(pieces)


SPEC = """\
requirements:
  - {id: FULL, metric: bias.thermal-sensitivity, limit: 0.03 deg/h,
     temperature_range: [-20 degC, 60 degC]}
  - {id: MIDDLE, metric: bias.thermal-sensitivity, limit: 0.03 deg/h,
     temperature_range: [0 degC, 40 degC]}
  - {id: WIDER, metric: bias.thermal-sensitivity, limit: 0.1 deg/h,
     temperature_range: [-40 degC, 60 degC]}
"""


@pytest.fixture(scope="module")
def results(tmp_path_factory: pytest.TempPathFactory) -> Results:
    folder = tmp_path_factory.mktemp("thermal-closed-form")
    celsius = _temperature_profile()
    time = DT * np.arange(len(celsius))
    rate = (_bias(celsius) + white(len(time), 0.01, seed=4)) * DEG_PER_H
    record = HandRecord(
        "plateaus",
        "thermal-plateau",
        time,
        rate,
        temperature=celsius + 273.15,
        thermal="plateaus",
    )
    return run(folder, SPEC, write_campaign(folder, [record]))


def test_a_curve_that_falls_back_has_its_full_change_not_its_slope(results: Results) -> None:
    levels = np.array(PLATEAUS)
    found = results.requirement("FULL")
    assert found.plot is not None
    # the fitted slope of a parabola sampled symmetrically about its top is zero: slope x
    # width, the old value, stays under 0.01 deg/h (1.25e-4 deg/h/K x 80 K) with the noise
    assert found.plot.model_dump()["series"][0]["slope"] == pytest.approx(
        0.0, abs=1.25e-4 * DEG_PER_H
    )
    change = float(np.ptp(_bias(levels)))  # 0.05 deg/h, between 20 degC and either end
    assert found.measured is not None
    # noise 0.01 deg/h per 0.5 s sample: ~4e-4 deg/h on a plateau of 780 s
    assert found.measured.si == pytest.approx(change * DEG_PER_H, abs=2e-3 * DEG_PER_H)
    assert found.verdict == "non-compliant"  # slope x width gave about 0, compliant
    middle = results.requirement("MIDDLE")
    assert middle.measured is not None
    inside = levels[(levels >= 0) & (levels <= 40)]
    assert middle.measured.si == pytest.approx(
        float(np.ptp(_bias(inside))) * DEG_PER_H, abs=2e-3 * DEG_PER_H
    )  # 0.0125 deg/h
    assert middle.verdict == "compliant"


def test_plateaus_short_of_the_range_leave_the_rest_unmeasured(results: Results) -> None:
    found = results.requirement("WIDER")
    assert found.verdict == "partially-compliant"
    assert "stop short of the range -40 degC to 60 degC" in found.justification
    assert "the change beyond them is not measured" in found.justification


def test_largest_change_and_coverage_in_closed_form() -> None:
    change, sigma = scalar_change([1.0, 4.0, -2.0, 3.0], [0.1, 0.3, 0.4, 0.2])
    assert change == 6.0
    assert sigma == pytest.approx(0.5)  # hypot(0.3, 0.4)
    band = (253.15, 333.15)  # 80 K wide: 8 K of slack at each end
    assert not short_of_range([261.0, 290.0, 326.0], band)
    assert short_of_range([262.0, 290.0, 333.0], band)
