"""Closed loop: records the FMM writes, read by the record readers, analysed by the kernels.

The truth is the model's parameters; the noise fit of the noise issue and the record readers
are independent of the simulator, so agreement checks both ends of the contract.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from ecssgyro.analysis.allan import allan_deviation
from ecssgyro.analysis.noise_fit import fit_noise_model
from ecssgyro.data.readers import read_record
from ecssgyro.data.record import OutputKind
from ecssgyro.sim.run import simulate_campaign

DEG_H = math.pi / 180 / 3600
ARW = 0.15 * math.pi / 180 / 60  # 0.15 deg/sqrt(h)
B = 0.75 * DEG_H

MODEL = """\
name: closed-loop MEMS
serial_prefix: CL
axes: [{name: Z, direction: [0, 0, 1]}]
input_range: 400 deg/s
output: {type: %s, sample_rate: 10 Hz, angle_lsb: 0.001 deg}
timing: {time_tag_jitter: 20 us, time_tag_quantisation: 1 us}
noise: {arw: 0.15 deg/sqrt(h), bias_instability: 0.75 deg/h}
bias: {value: 3 deg/h}
temperature: {measurement_noise: 0.05 delta_degC, quantisation: 0.01 delta_degC}
"""

PROFILE = """\
name: static
role: static
site: {name: lab, latitude: 48.8 deg}
segments: [{kind: static, duration: 20000 s}]
"""


def _campaign(tmp_path: Path, output_type: str) -> tuple[Path, dict[str, object]]:
    model = tmp_path / "model.yaml"
    model.write_text(MODEL % output_type, encoding="utf-8")
    profile = tmp_path / "profile.yaml"
    profile.write_text(PROFILE, encoding="utf-8")
    out = tmp_path / output_type
    summary = simulate_campaign(model, [profile], out, seed=2, case="nominal")
    campaign = yaml.safe_load(summary.campaign_file.read_text(encoding="utf-8"))
    return out, campaign


@pytest.mark.parametrize(
    ("output_type", "kind"),
    [
        ("rate", OutputKind.RATE),
        ("increment", OutputKind.INCREMENT),
        ("cumulated_increment", OutputKind.CUMULATED_INCREMENT),
    ],
)
def test_readers_load_every_output_kind(tmp_path: Path, output_type: str, kind: OutputKind) -> None:
    out, campaign = _campaign(tmp_path, output_type)
    expected = 7.292115e-5 * math.sin(math.radians(48.8)) + 3 * DEG_H
    for entry in campaign["records"]:  # type: ignore[attr-defined]
        csv, npz = (read_record(out / f) for f in [entry["file"], *entry["alternates"]])
        for record in (csv, npz):
            assert record.kind is kind
            assert record.sample_interval == pytest.approx(0.1, rel=1e-6)
            assert record.size == 200_000
            assert record.valid is not None and record.valid.all()
            assert record.health is not None and not record.health.any()
            assert record.reference_time is not None and record.temperature is not None
            assert record.temperature.mean() == pytest.approx(293.15, abs=0.01)
            # vertical Earth rate plus bias, give or take the flicker's wander (B = 0.75 deg/h)
            assert abs(record.rate().mean() - expected) < 2 * B
        assert np.allclose(csv.output, npz.output, rtol=1e-13, atol=0.0)
        assert np.array_equal(csv.valid, npz.valid)  # type: ignore[arg-type]


def test_noise_fit_recovers_arw_and_flicker(tmp_path: Path) -> None:
    out, campaign = _campaign(tmp_path, "increment")
    raw = next(r for r in campaign["records"] if r["processing"] == "raw")  # type: ignore[attr-defined]
    record = read_record(out / raw["alternates"][0])
    curve = allan_deviation(record.rate(), record.sample_interval)
    fit = fit_noise_model(curve, tau_min=10 * record.sample_interval, level=0.95)
    n, b = fit.coefficients["N"], fit.coefficients["B"]
    assert n.observable and b.observable
    # within the fit's 95 % interval, widened by 10 % for the fit's own bias on synthetic data
    assert 0.9 * n.low <= ARW <= 1.1 * n.high, (n.low, n.value, n.high)
    assert 0.9 * b.low <= B <= 1.1 * b.high, (b.low, b.value, b.high)
    assert n.value == pytest.approx(ARW, rel=0.1)
    assert b.value == pytest.approx(B, rel=0.3)
    adev = np.interp(1.0, curve.tau, curve.deviation)
    assert adev == pytest.approx(ARW, rel=0.1)  # ARW read at tau = 1 s
