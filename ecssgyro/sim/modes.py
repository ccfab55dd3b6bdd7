"""The gyro's mode state machine (4.2, 4.3, 4.4, 4.10, Figure 4-1) and health bits (4.8).

Modes and the commands that move between them::

    OFF --power_on--> START_UP --(start-up time, health check)--> WARM_UP --(warm-up)--> MEASUREMENT
    WARM_UP, MEASUREMENT --test--> TEST --measurement--> WARM_UP or MEASUREMENT
    WARM_UP, MEASUREMENT --programmable--> PROGRAMMABLE --measurement--> ...
    any mode but OFF --reset--> START_UP (re-initialisation; the thermal warm-up goes on)
    any mode --power_off--> OFF (4.2.1f: at any time)

Warm-up is a phase of valid but not yet nominal output; the timeline reports it as a mode
of its own so that records show when full performance begins. Commands that a mode does not
accept leave it unchanged. `next_mode` is the pure transition function; `timeline` applies
it to a list of timed commands and inserts the automatic transitions.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt


class Mode(enum.IntEnum):
    """Mode codes written in the records' ``mode`` column."""

    OFF = 0
    START_UP = 1
    WARM_UP = 2
    MEASUREMENT = 3
    TEST = 4
    PROGRAMMABLE = 5


class Health(enum.IntFlag):
    """Health status bits (4.2.1d, 4.8); 0 means no failure detected."""

    COMMUNICATION = 1 << 0
    MEMORY = 1 << 1
    PROCESSOR = 1 << 2
    DETECTOR = 1 << 3
    SATURATION = 1 << 4
    TEMPERATURE = 1 << 5
    FROZEN = 1 << 6
    DEGRADED = 1 << 7
    INVALID_DATA = 1 << 8


#: Health bits that invalidate the measurement; the temperature flag alone does not.
INVALIDATING = ~Health.TEMPERATURE & Health(0x1FF)

COMMANDS = ("power_on", "power_off", "reset", "test", "programmable", "measurement")
#: Modes in which the gyro delivers measurement data (test mode: the stimulated output).
DELIVERING_MODES = (Mode.WARM_UP, Mode.MEASUREMENT, Mode.TEST)


def valid_modes(test_output_valid: bool) -> tuple[Mode, ...]:
    """Modes whose data carry the validity flag (test mode only if the model says so)."""
    return DELIVERING_MODES if test_output_valid else (Mode.WARM_UP, Mode.MEASUREMENT)


def next_mode(mode: Mode, command: str, warmed_up: bool) -> Mode:
    """The mode after a command; `warmed_up` says whether the warm-up time has elapsed."""
    if command == "power_off":
        return Mode.OFF
    if mode == Mode.OFF:
        return Mode.START_UP if command == "power_on" else Mode.OFF
    if command == "reset":
        return Mode.START_UP
    running = (Mode.WARM_UP, Mode.MEASUREMENT)
    if command == "test" and mode in running:
        return Mode.TEST
    if command == "programmable" and mode in running:
        return Mode.PROGRAMMABLE
    if command == "measurement" and mode in (Mode.TEST, Mode.PROGRAMMABLE):
        return Mode.MEASUREMENT if warmed_up else Mode.WARM_UP
    return mode


def after_start_up(warmed_up: bool) -> Mode:
    """Where the start-up leads once its duration has elapsed (4.2.1e: autonomously)."""
    return Mode.MEASUREMENT if warmed_up else Mode.WARM_UP


@dataclass(frozen=True)
class Transition:
    """The gyro enters `mode` at time `t`; `power_on` and `init` date the last switch-on
    and the last (re-)initialisation, which drive the warm-up and start-up transients."""

    t: float
    mode: Mode
    power_on: float
    init: float


def timeline(
    commands: list[tuple[float, str]],
    *,
    initial: Mode,
    start_up: float,
    warm_up: float,
    duration: float,
) -> list[Transition]:
    """Every mode change over [0, duration] from timed commands and the two phase timers.

    `initial` is OFF, START_UP (switched on at t = 0) or MEASUREMENT (on and warmed up long
    before the record: its switch-on is dated -inf).
    """
    power_on = 0.0 if initial == Mode.START_UP else -np.inf
    init = power_on
    mode = initial
    out = [Transition(0.0, mode, power_on, init)]
    pending = sorted(commands, key=lambda item: item[0])
    index = 0
    while True:
        # The next automatic transition of the current mode, if any.
        automatic = np.inf
        if mode == Mode.START_UP:
            automatic = init + start_up
        elif mode == Mode.WARM_UP:
            automatic = power_on + warm_up
        next_command = pending[index][0] if index < len(pending) else np.inf
        t = min(automatic, next_command)
        if t > duration or t == np.inf:
            return out
        if automatic <= next_command:
            warmed = automatic >= power_on + warm_up
            mode = after_start_up(warmed) if mode == Mode.START_UP else Mode.MEASUREMENT
        else:
            command = pending[index][1]
            index += 1
            warmed = t >= power_on + warm_up
            new = next_mode(mode, command, warmed)
            restart = command == "reset" and mode != Mode.OFF
            if new == mode and not restart:
                continue
            if new == Mode.START_UP:
                init = t
                if mode == Mode.OFF:
                    power_on = t
            mode = new
        out.append(Transition(float(t), mode, power_on, init))


@dataclass(frozen=True)
class ModeSamples:
    """The timeline read on a time grid."""

    mode: npt.NDArray[np.int64]
    since_power_on: npt.NDArray[np.float64]
    since_init: npt.NDArray[np.float64]
    segment: npt.NDArray[np.int64]  # index of the transition into START_UP each sample follows


def sample(transitions: list[Transition], t: npt.NDArray[np.float64]) -> ModeSamples:
    """Mode, time since switch-on and since initialisation at each time of `t`."""
    starts = np.array([tr.t for tr in transitions])
    # t is sorted: find where each transition falls in it, then repeat (no per-sample search)
    bounds = np.searchsorted(t, starts, side="left")
    bounds[0] = 0
    counts = np.diff(np.append(bounds, t.size))
    modes = np.array([int(tr.mode) for tr in transitions], dtype=np.int64)
    power_on = np.array([tr.power_on for tr in transitions])
    init = np.array([tr.init for tr in transitions])
    inits = np.maximum.accumulate(
        np.where([tr.mode == Mode.START_UP for tr in transitions], np.arange(len(starts)), 0)
    )
    return ModeSamples(
        mode=np.repeat(modes, counts),
        since_power_on=t - np.repeat(power_on, counts),
        since_init=t - np.repeat(init, counts),
        segment=np.repeat(inits.astype(np.int64), counts),
    )
