"""Switch-on repeatability (5.4.2.3.2d) on records whose bias per cycle is known: the value
is the change from the estimate before each switch-off to the one after the next switch-on."""

from __future__ import annotations

import numpy as np
import pytest

from ecssgyro.verify.results import Results
from tests.verify.handmade import DEG_PER_H, HandRecord, white, write_campaign
from tests.verify.simulated import run

DT = 0.1
ON = [0.0, 700.0, 1400.0]  # switch-ons; the unit is off from 600 to 700 s and 1300 to 1400 s
OFF = [600.0, 1300.0]
END = 2000.0
START_UP = 5.0  # no valid output for 5 s after each switch-on
SETTLE = 50.0  # the spec's warm-up duration, skipped before the after-on estimate
T = 100.0
BIAS = [0.10, 0.16, 0.07]  # deg/h at each switch-on
SLOPE = [0.02 / 600, -0.03 / 600, 0.01 / 600]  # deg/h per s, within each cycle
NOISE = 0.01  # deg/h per sample


def _bias_at(cycle: int, since_on: float) -> float:
    return BIAS[cycle] + SLOPE[cycle] * since_on


def _expected_changes() -> list[float]:
    """Window means of a linear bias are its value at the window's middle sample: the last
    window of T before a switch-off ends one sample before it; the first window after the
    next switch-on starts at the warm-up's end."""
    changes = []
    for cycle, off in enumerate(OFF):
        before = _bias_at(cycle, off - ON[cycle] - T / 2 - DT / 2)
        after = _bias_at(cycle + 1, SETTLE + T / 2 - DT / 2)
        changes.append(after - before)
    return changes


SPEC = """\
requirements:
  - {id: WU, metric: warm-up.duration, limit: 50 s}
  - {id: REP, metric: bias.repeatability.switch-on, limit: 0.2 deg/h, observation_time: 100 s,
     on_duration: 600 s, off_duration: 100 s}
  - {id: REP-LONG-OFF, metric: bias.repeatability.switch-on, limit: 0.2 deg/h,
     observation_time: 100 s, on_duration: 600 s, off_duration: 1 h}
  - {id: REP-LONG-ON, metric: bias.repeatability.switch-on, limit: 0.2 deg/h,
     observation_time: 100 s, on_duration: 650 s, off_duration: 100 s}
"""


@pytest.fixture(scope="module")
def results(tmp_path_factory: pytest.TempPathFactory) -> Results:
    folder = tmp_path_factory.mktemp("switch-on-closed-form")
    time = np.arange(0.0, END, DT)
    rate = np.zeros_like(time)
    valid = np.zeros(len(time), dtype=bool)
    for cycle, on in enumerate(ON):
        end = OFF[cycle] if cycle < len(OFF) else END
        inside = (time >= on + START_UP) & (time < end)
        rate[inside] = [_bias_at(cycle, t - on) * DEG_PER_H for t in time[inside]]
        valid |= inside
    rate += white(len(time), NOISE * DEG_PER_H, seed=3) * valid
    events = [f"{t:g} s: power_on" for t in ON[1:]] + [f"{t:g} s: power_off" for t in OFF]
    record = HandRecord(
        "cycles", "switch-on", time, rate, valid=valid, start="switch-on", events=events
    )
    return run(folder, SPEC, write_campaign(folder, [record]))


def test_the_value_is_the_largest_change_across_a_switch_off(results: Results) -> None:
    found = results.requirement("REP")
    changes = _expected_changes()
    assert found.plot is not None
    measured = [c / DEG_PER_H for c in found.plot.model_dump()["series"][0]["changes"]]
    # a mean of 1000 samples of 0.01 deg/h noise: 3e-4 deg/h; a change holds two
    assert measured == pytest.approx(changes, abs=2e-3)
    assert found.measured is not None
    largest = max(map(abs, changes))
    assert found.measured.si == pytest.approx(largest * DEG_PER_H, abs=2e-3 * DEG_PER_H)
    assert "2 switch-off(s) of on 600 s and off 100 s" in found.justification
    # the old reading, each cycle's estimate less the mean of the three, is far smaller
    last_windows = [_bias_at(c, ([*OFF, END])[c] - ON[c] - T / 2) for c in range(3)]
    deviations = np.abs(np.array(last_windows) - np.mean(last_windows))
    assert max(map(abs, changes)) > 1.5 * deviations.max()


def test_durations_shorter_than_asked_are_said_plainly(results: Results) -> None:
    off = results.requirement("REP-LONG-OFF")
    assert off.verdict == "not-verified"
    assert "on 600 s and off 100 s, shorter than the on 600 s and off 1 h" in off.justification
    on = results.requirement("REP-LONG-ON")
    assert on.verdict == "not-verified"
    assert "on 600 s and off 100 s, shorter than the on 650 s and off 100 s" in on.justification
