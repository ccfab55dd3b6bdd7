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


SF_MODEL = """\
name: closed-loop FOG
serial_prefix: SF
axes: [{name: Z, direction: [0, 0, 1]}]
input_range: 20 deg/s
output: {type: increment, sample_rate: 10 Hz, angle_lsb: 0.01 arcsec}
scale_factor: {error: 300 ppm}
bias: {value: 0.05 deg/h}
noise: {arw: 0.002 deg/sqrt(h), bias_instability: 0.0015 deg/h}
"""

STEPS = """\
name: steps
role: motion-table
site: {name: lab, latitude: 43.56 deg}
segments:
  - kind: steps
    rates: [1 deg/s, -1 deg/s, 5 deg/s, -5 deg/s, 10 deg/s, -10 deg/s]
    revolutions: 2
"""


def test_scale_factor_estimator_reads_the_model_error(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """5.4.1 sign convention end to end: a +300 ppm model error is estimated as +300 ppm."""
    import json

    from ecssgyro.cli.app import main

    model = tmp_path / "model.yaml"
    model.write_text(SF_MODEL, encoding="utf-8")
    profile = tmp_path / "steps.yaml"
    profile.write_text(STEPS, encoding="utf-8")
    simulate_campaign(model, [profile], tmp_path / "out", case="nominal", formats=("npz",))
    record = tmp_path / "out" / "records" / "SF-001" / "steps_Z_raw.npz"
    code = main(["scale-factor", str(record), "--latitude", "43.56deg", "--format", "json"])
    assert code == 0
    report = json.loads(capsys.readouterr().out)
    assert report["error_ppm"] == pytest.approx(
        300.0, abs=3 * report["error_uncertainty_ppm"] + 0.5
    )
    assert report["bias_deg_h"] == pytest.approx(0.05, abs=3 * report["bias_uncertainty_deg_h"])


MIS_MODEL = """\
name: closed-loop misalignment
serial_prefix: M
axes: [{name: Z, direction: [0, 0, 1]}]
input_range: 20 deg/s
output: {type: increment, sample_rate: 10 Hz}
alignment: {misalignment_x: 100 arcsec, misalignment_y: -50 arcsec}
noise: {arw: 0.002 deg/sqrt(h)}
"""

MIS_RUN = """\
name: mis-{axis}
role: motion-table
site: {{name: lab, latitude: 43.56 deg}}
orientation: {orientation}
segments:
  - {{kind: steps, rates: [10 deg/s, -10 deg/s], revolutions: 2}}
"""


def test_misalignment_estimator_reads_the_model_projections(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """5.4.5.3 note 1: sensing axis horizontal, table axis along X_SRF then Y_SRF."""
    import json

    from ecssgyro.cli.app import main

    model = tmp_path / "model.yaml"
    model.write_text(MIS_MODEL, encoding="utf-8")
    profiles = []
    for axis, orientation in (("x", "{x: up, z: east}"), ("y", "{x: east, z: south}")):
        path = tmp_path / f"{axis}.yaml"
        path.write_text(MIS_RUN.format(axis=axis, orientation=orientation), encoding="utf-8")
        profiles.append(path)
    summary = simulate_campaign(model, profiles, tmp_path / "out", case="nominal")
    campaign = yaml.safe_load(summary.campaign_file.read_text(encoding="utf-8"))
    by_profile = {r["profile"]: r for r in campaign["records"] if r["processing"] == "raw"}
    # the campaign says which SRF axis lies along the table axis in each run
    assert by_profile["mis-x"]["orientation"]["srf_x"] == [0.0, 0.0, 1.0]
    assert by_profile["mis-y"]["orientation"]["srf_y"] == [0.0, 0.0, 1.0]
    records = tmp_path / "out" / "records" / "M-001"
    code = main(
        [
            "misalignment",
            f"x:{records / 'mis-x_Z_raw.npz'}",
            f"y:{records / 'mis-y_Z_raw.npz'}",
            "--latitude",
            "43.56deg",
            "--format",
            "json",
        ]
    )
    assert code == 0
    report = json.loads(capsys.readouterr().out)
    assert report["unit"] == "arcsec"
    assert report["projection_x"]["value"] == pytest.approx(100.0, abs=1.0)
    assert report["projection_y"]["value"] == pytest.approx(-50.0, abs=1.0)
    assert report["half_cone"] == pytest.approx(math.hypot(100.0, 50.0), abs=1.0)
