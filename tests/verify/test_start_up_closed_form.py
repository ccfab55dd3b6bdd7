"""Start-up (4.3.1a, 5.4.7) on hand-made switch-ons: the duration is read on the external
reference time (or said to be the gyro's own), and the start-ups are checked against the
operational input range and temperatures the clause covers (5.4.7.3a)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ecssgyro.verify.results import Results
from tests.verify.handmade import DEG_PER_H, HandRecord, white, write_campaign
from tests.verify.simulated import run

DT = 0.1
START_UP = 4.0  # s from switch-on to the first valid sample
SPEC = """\
conditions:
  operational:
    life: BOL
    temperature_range: [-20 degC, 60 degC]
    input_range: 10 deg/s
requirements:
  - {id: SU, metric: start-up.duration, limit: 5 s, conditions: operational}
  - {id: SU-BARE, metric: start-up.duration, limit: 5 s}
"""


def _switch_on(name: str, rate_deg_s: float, celsius: float, reference: bool) -> HandRecord:
    time = np.arange(0.0, 60.0, DT)
    valid = time >= START_UP
    applied = np.full(len(time), math.radians(rate_deg_s))
    rate = (applied + white(len(time), 0.01 * DEG_PER_H, seed=1)) * valid
    return HandRecord(
        name,
        "start-up",
        time,
        rate,
        valid=valid,
        applied_rate=applied,
        temperature=np.full(len(time), celsius + 273.15),
        reference_time=reference,
        start="switch-on",
    )


def _results(folder: Path, records: list[HandRecord]) -> Results:
    return run(folder, SPEC, write_campaign(folder, records))


def test_start_ups_over_the_operational_range_on_the_reference_time(tmp_path: Path) -> None:
    records = [
        _switch_on("cold-fast", 10.0, -20.0, True),
        _switch_on("hot-reverse", -10.0, 60.0, True),
        _switch_on("room-rest", 0.0, 20.0, True),
    ]
    results = _results(tmp_path, records)
    found = results.requirement("SU")
    assert found.measured is not None
    assert found.measured.si == START_UP  # the first valid sample, on the reference time
    assert found.verdict == "compliant"
    assert "timed on the external reference time" in found.justification
    assert (
        "start-ups at table rates up to 10 deg/s of the 10 deg/s input range and unit "
        "temperatures -20.0 to 60.0 degC of -20 to 60 degC" in found.justification
    )
    bare = results.requirement("SU-BARE")
    assert "names no operational input range or temperature range" in bare.justification
    assert bare.verdict == "compliant"


def test_start_ups_at_rest_in_the_lab_do_not_cover_the_clause(tmp_path: Path) -> None:
    results = _results(tmp_path, [_switch_on("room-rest", 0.0, 20.0, False)])
    found = results.requirement("SU")
    assert found.verdict == "partially-compliant"
    assert "table rates up to 0 deg/s of the 10 deg/s input range" in found.justification
    assert "20.0 to 20.0 degC of -20 to 60 degC" in found.justification
    assert "the operational range the clause covers is not shown" in found.justification
    assert "timed on the gyro's own time tags in 1 record(s)" in found.justification
