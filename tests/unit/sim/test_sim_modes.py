"""The mode state machine: every transition of `next_mode`, and timelines."""

from __future__ import annotations

import numpy as np
import pytest

from ecssgyro.sim.modes import COMMANDS, Mode, next_mode, sample, timeline

M = Mode

# (mode, command, warmed_up) -> expected; every mode x command pair is listed.
TABLE = {
    (M.OFF, "power_on"): M.START_UP,
    (M.OFF, "power_off"): M.OFF,
    (M.OFF, "reset"): M.OFF,
    (M.OFF, "test"): M.OFF,
    (M.OFF, "programmable"): M.OFF,
    (M.OFF, "measurement"): M.OFF,
    (M.START_UP, "power_on"): M.START_UP,
    (M.START_UP, "power_off"): M.OFF,
    (M.START_UP, "reset"): M.START_UP,
    (M.START_UP, "test"): M.START_UP,
    (M.START_UP, "programmable"): M.START_UP,
    (M.START_UP, "measurement"): M.START_UP,
    (M.WARM_UP, "power_on"): M.WARM_UP,
    (M.WARM_UP, "power_off"): M.OFF,
    (M.WARM_UP, "reset"): M.START_UP,
    (M.WARM_UP, "test"): M.TEST,
    (M.WARM_UP, "programmable"): M.PROGRAMMABLE,
    (M.WARM_UP, "measurement"): M.WARM_UP,
    (M.MEASUREMENT, "power_on"): M.MEASUREMENT,
    (M.MEASUREMENT, "power_off"): M.OFF,
    (M.MEASUREMENT, "reset"): M.START_UP,
    (M.MEASUREMENT, "test"): M.TEST,
    (M.MEASUREMENT, "programmable"): M.PROGRAMMABLE,
    (M.MEASUREMENT, "measurement"): M.MEASUREMENT,
    (M.TEST, "power_on"): M.TEST,
    (M.TEST, "power_off"): M.OFF,
    (M.TEST, "reset"): M.START_UP,
    (M.TEST, "test"): M.TEST,
    (M.TEST, "programmable"): M.TEST,
    (M.PROGRAMMABLE, "power_on"): M.PROGRAMMABLE,
    (M.PROGRAMMABLE, "power_off"): M.OFF,
    (M.PROGRAMMABLE, "reset"): M.START_UP,
    (M.PROGRAMMABLE, "test"): M.PROGRAMMABLE,
    (M.PROGRAMMABLE, "programmable"): M.PROGRAMMABLE,
}


def test_table_covers_every_pair() -> None:
    pairs = {(m, c) for m in Mode for c in COMMANDS}
    listed = set(TABLE) | {(M.TEST, "measurement"), (M.PROGRAMMABLE, "measurement")}
    assert pairs == listed


@pytest.mark.parametrize(("mode", "command"), sorted(TABLE, key=lambda k: (k[0], k[1])))
def test_transition(mode: Mode, command: str) -> None:
    assert next_mode(mode, command, warmed_up=True) == TABLE[(mode, command)]


@pytest.mark.parametrize("mode", [M.TEST, M.PROGRAMMABLE])
def test_back_to_measurement_depends_on_warm_up(mode: Mode) -> None:
    assert next_mode(mode, "measurement", warmed_up=True) == M.MEASUREMENT
    assert next_mode(mode, "measurement", warmed_up=False) == M.WARM_UP


def test_power_on_start_up_warm_up_measurement() -> None:
    trs = timeline([], initial=M.START_UP, start_up=5.0, warm_up=60.0, duration=100.0)
    assert [(tr.t, tr.mode) for tr in trs] == [
        (0.0, M.START_UP),
        (5.0, M.WARM_UP),
        (60.0, M.MEASUREMENT),
    ]


def test_no_warm_up_goes_straight_to_measurement() -> None:
    trs = timeline([], initial=M.START_UP, start_up=2.0, warm_up=0.0, duration=10.0)
    assert [(tr.t, tr.mode) for tr in trs] == [(0.0, M.START_UP), (2.0, M.MEASUREMENT)]


def test_power_off_during_start_up_and_on_again() -> None:
    commands = [(2.0, "power_off"), (10.0, "power_on")]
    trs = timeline(commands, initial=M.START_UP, start_up=5.0, warm_up=30.0, duration=100.0)
    assert [(tr.t, tr.mode) for tr in trs] == [
        (0.0, M.START_UP),
        (2.0, M.OFF),
        (10.0, M.START_UP),
        (15.0, M.WARM_UP),
        (40.0, M.MEASUREMENT),
    ]
    assert trs[2].power_on == 10.0


def test_reset_restarts_initialisation_but_not_warm_up() -> None:
    commands = [(20.0, "reset"), (22.0, "reset")]
    trs = timeline(commands, initial=M.START_UP, start_up=5.0, warm_up=60.0, duration=100.0)
    assert [(tr.t, tr.mode) for tr in trs] == [
        (0.0, M.START_UP),
        (5.0, M.WARM_UP),
        (20.0, M.START_UP),
        (22.0, M.START_UP),
        (27.0, M.WARM_UP),
        (60.0, M.MEASUREMENT),
    ]
    assert all(tr.power_on == 0.0 for tr in trs)
    assert trs[4].init == 22.0


def test_reset_after_warm_up_returns_to_measurement() -> None:
    trs = timeline(
        [(100.0, "reset")], initial=M.MEASUREMENT, start_up=5.0, warm_up=60.0, duration=200.0
    )
    assert [(tr.t, tr.mode) for tr in trs] == [
        (0.0, M.MEASUREMENT),
        (100.0, M.START_UP),
        (105.0, M.MEASUREMENT),
    ]


def test_test_mode_during_warm_up_returns_to_warm_up() -> None:
    commands = [
        (10.0, "test"),
        (20.0, "measurement"),
        (30.0, "programmable"),
        (70.0, "measurement"),
    ]
    trs = timeline(commands, initial=M.START_UP, start_up=5.0, warm_up=60.0, duration=100.0)
    assert [(tr.t, tr.mode) for tr in trs] == [
        (0.0, M.START_UP),
        (5.0, M.WARM_UP),
        (10.0, M.TEST),
        (20.0, M.WARM_UP),
        (30.0, M.PROGRAMMABLE),
        (70.0, M.MEASUREMENT),
    ]


def test_off_ignores_everything_but_power_on() -> None:
    commands = [(1.0, "test"), (2.0, "reset"), (3.0, "power_on")]
    trs = timeline(commands, initial=M.OFF, start_up=1.0, warm_up=0.0, duration=10.0)
    assert [(tr.t, tr.mode) for tr in trs] == [
        (0.0, M.OFF),
        (3.0, M.START_UP),
        (4.0, M.MEASUREMENT),
    ]


def test_sample_on_a_grid() -> None:
    trs = timeline(
        [(6.0, "power_off")], initial=M.START_UP, start_up=2.0, warm_up=4.0, duration=10.0
    )
    t = np.arange(10) + 0.5
    samples = sample(trs, t)
    assert samples.mode.tolist() == [1, 1, 2, 2, 3, 3, 0, 0, 0, 0]
    assert samples.since_power_on[:6].tolist() == pytest.approx(t[:6].tolist())
