"""Each sensing axis is judged on its own records (5.4.1), the worst axis deciding, and a
requirement's `axes:` chooses the records it is verified on."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from ecssgyro.spec.check import check_file
from tests.verify.handmade import DEG_PER_H, HandRecord, white, write_campaign
from tests.verify.simulated import run

DT = 0.1
T = 100.0
BIASES = {"X": 0.02, "Y": 0.5, "Z": 0.03}  # deg/h, exactly, in every window
SPEC = """\
requirements:
  - {id: ALL, metric: bias.compensated, limit: 0.2 deg/h, observation_time: 100 s}
  - {id: X-ONLY, metric: bias.compensated, limit: 0.2 deg/h, observation_time: 100 s, axes: [X]}
"""


def _records() -> list[HandRecord]:
    time = np.arange(0.0, 3 * T, DT)
    records = []
    for seed, (axis, bias) in enumerate(BIASES.items()):
        noise = white(len(time), 0.05, seed=seed).reshape(3, -1)
        noise -= noise.mean(axis=1, keepdims=True)  # every window's mean is the bias exactly
        rate = (bias + noise.ravel()) * DEG_PER_H
        records.append(HandRecord(f"static-{axis}", "static", time, rate, axis=axis))
    return records


def test_the_worst_axis_decides_and_each_axis_has_its_verdict(tmp_path: Path) -> None:
    results = run(tmp_path, SPEC, write_campaign(tmp_path, _records()))
    every = results.requirement("ALL")
    assert every.verdict == "non-compliant"
    assert every.deciding_axis == "Y"
    assert every.justification.startswith("axis Y decides (the worst of X, Y, Z")
    by_axis = {axis.axis: axis for axis in every.per_axis}
    assert [by_axis[a].verdict for a in "XYZ"] == ["compliant", "non-compliant", "compliant"]
    for axis, bias in BIASES.items():
        measured = by_axis[axis].measured
        assert measured is not None
        assert measured.si == pytest.approx(bias * DEG_PER_H, rel=1e-6)
    # the value is the deciding axis', the evidence every axis' record
    assert every.measured is not None
    assert every.measured.si == pytest.approx(BIASES["Y"] * DEG_PER_H, rel=1e-6)
    assert sorted(r.file for r in every.records) == [f"static-{a}.npz" for a in "XYZ"]


def test_a_requirement_on_named_axes_rests_on_their_records_only(tmp_path: Path) -> None:
    results = run(tmp_path, SPEC, write_campaign(tmp_path, _records()))
    x_only = results.requirement("X-ONLY")
    assert x_only.verdict == "compliant"
    assert [r.file for r in x_only.records] == ["static-X.npz"]
    assert x_only.per_axis == [] and x_only.deciding_axis is None


def _findings(tmp_path: Path, text: str) -> dict[str, str]:
    path = tmp_path / "spec.yaml"
    path.write_text(
        'ecssgyro: 1\ndocument: {id: T, issue: "1"}\n'
        "configuration: {type: multiple-axis, axes: 3, axis_names: [X, Y, Z]}\n" + text,
        encoding="utf-8",
    )
    return {f.code: f.message for f in check_file(path).findings}


def test_check_refuses_an_axis_the_spec_does_not_declare(tmp_path: Path) -> None:
    found = _findings(
        tmp_path,
        "requirements:\n"
        "  - {id: B, metric: bias.compensated, limit: 1 deg/h, observation_time: 100 s,"
        " axes: [X, W]}\n",
    )
    assert found["REQ-UNKNOWN-AXIS"] == (
        "B names axis W, which configuration.axis_names does not list"
    )


def test_check_flags_a_metric_required_on_some_axes_only(tmp_path: Path) -> None:
    found = _findings(
        tmp_path,
        "requirements:\n"
        "  - {id: B1, metric: bias.compensated, limit: 1 deg/h, observation_time: 100 s,"
        " axes: [X]}\n"
        "  - {id: B2, metric: bias.compensated, limit: 2 deg/h, observation_time: 100 s,"
        " axes: [Z]}\n"
        "  - {id: N, metric: noise.arw, limit: 0.01 deg/sqrt(h)}\n",
    )
    assert found["REQ-AXES-UNCOVERED"].startswith(
        "bias.compensated is required on axis X, Z only; axis Y of the 3 declared"
    )
    assert "noise.arw" not in " ".join(found.values())


def test_check_asks_a_bandwidth_per_output_and_raw_data_beside_processed(
    tmp_path: Path,
) -> None:
    found = _findings(
        tmp_path,
        "outputs:\n"
        "  - {name: rate, kind: rate, processing: compensated}\n"
        "  - {name: increment, kind: increment, processing: filtered}\n"
        "requirements:\n"
        "  - {id: BW, metric: output.bandwidth, limit: 10 Hz, output: rate}\n",
    )
    assert "for output increment:" in found["REQ-OUTPUT-BANDWIDTH"]
    assert "declares no raw output" in found["REQ-NO-RAW-OUTPUT"]
