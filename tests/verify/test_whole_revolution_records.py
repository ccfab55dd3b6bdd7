"""Which motion-table records a whole-revolution procedure asks for (5.4.4.3).

A deadband staircase turns the table at a few deg/h: no step turns a revolution, so a scale
factor or an axis direction cannot be read from it over whole turns. Asking its analysis
would only fail, and since a verdict names every record its procedure asked for and could
not analyse (issue 17), the staircase made the scale factor 'not verified'.
"""

from __future__ import annotations

from typing import Any

import pytest

from ecssgyro.data.campaign import CampaignRecord
from ecssgyro.verify.procedures.base import turns_whole_revolutions


def _record(segments: list[dict[str, Any]]) -> CampaignRecord:
    return CampaignRecord.model_validate(
        {
            "file": "r.npz",
            "format": "npz",
            "unit": "U1",
            "axis": "Z",
            "role": "motion-table",
            "profile": "p",
            "output": "rate",
            "processing": "raw",
            "compensated": True,
            "sample_rate": "100 Hz",
            "orientation": {"input_axis": (0, 0, 1), "table_axis": (0, 0, 1)},
            "conditions": {"temperature": "20 degC"},
            "segments": segments,
        }
    )


def _rate(rate: str, duration: str, start: str = "0 s") -> dict[str, Any]:
    return {
        "kind": "rate",
        "start": start,
        "duration": duration,
        "rates": [rate],
        "input_axis": (0, 0, 1),
    }


def _steps(rates: list[str], duration: str) -> dict[str, Any]:
    return {
        "kind": "steps",
        "start": "0 s",
        "duration": duration,
        "rates": rates,
        "input_axis": (0, 0, 1),
    }


@pytest.mark.parametrize(
    ("segments", "whole"),
    [
        ([_rate("10 deg/s", "36 s")], True),  # exactly one turn
        ([_rate("10 deg/s", "72 s"), _rate("-10 deg/s", "72 s", "80 s")], True),
        ([_rate("10 deg/s", "30 s")], False),  # 300 degrees
        ([_rate("0.01 deg/h", "1800 s"), _rate("0 deg/h", "1800 s", "1800 s")], False),
        ([_rate("0 deg/s", "600 s")], True),  # at rest: no run is read from it
        # steps of 1.02 turns at 5 and 10 deg/s with 10 s rests: 4 x 10 s + 1.02 x 216 s
        ([_steps(["5 deg/s", "-5 deg/s", "10 deg/s", "-10 deg/s"], "260.3 s")], True),
        ([_steps(["5 deg/s", "-5 deg/s", "10 deg/s", "-10 deg/s"], "150 s")], False),
        ([{"kind": "static", "start": "0 s", "duration": "60 s", "input_axis": (0, 0, 1)}], True),
    ],
)
def test_a_record_turns_whole_revolutions_when_every_rate_does(
    segments: list[dict[str, Any]], whole: bool
) -> None:
    assert turns_whole_revolutions(_record(segments)) is whole
