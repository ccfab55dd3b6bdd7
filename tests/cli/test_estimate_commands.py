"""`ecssgyro bias`, `scale-factor` and `misalignment` on CSV records with known truth."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from ecssgyro.cli.app import main

LATITUDE = math.radians(43.6)
EARTH = 7.292115e-5
ALONG = EARTH * math.sin(LATITUDE)
ACROSS = EARTH * math.cos(LATITUDE)
FS = 50.0


def write_static(path: Path, bias_deg_h: float, noise_deg_h: float = 0.0) -> None:
    t = np.arange(0, 1000, 0.1)
    rng = np.random.default_rng(0)
    rate = bias_deg_h + math.degrees(ALONG) * 3600 + noise_deg_h * rng.standard_normal(len(t))
    lines = ["# static", "time[s],rate[deg/h],valid"]
    lines += [f"{a:.1f},{b:.9f},1" for a, b in zip(t, rate, strict=True)]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")


def write_staircase(
    path: Path,
    rates_deg_s: list[float],
    *,
    projection: float | None = None,
    error: float = 100e-6,
    bias: float = 1e-6,
    reference: bool = True,
) -> None:
    rows, t0 = [], 0.0
    for r in rates_deg_s:
        w = math.radians(r)
        n = round((2 * math.pi / abs(w) + 2.0) * FS) if w else round(10 * FS)
        t = t0 + np.arange(n) / FS
        if projection is None:
            out = np.full(n, (w + ALONG + bias) / (1 + error))
        else:
            out = (
                (w + ALONG) * projection
                + bias
                + ACROSS * math.sqrt(1 - projection**2) * np.cos(w * (t - t0) + 0.2)
            )
        rows += [(a, math.degrees(b), r) for a, b in zip(t, out, strict=True)]
        t0 = t[-1] + 1 / FS
    header = (
        "time[s],reference_time[s],rate[deg/s],applied_rate[deg/s]"
        if reference
        else "time[s],rate[deg/s],applied_rate[deg/s]"
    )
    lines = [header]
    for a, b, c in rows:
        lines.append(f"{a:.4f},{a:.4f},{b:.12g},{c:g}" if reference else f"{a:.4f},{b:.12g},{c:g}")
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")


def run_json(args: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, dict]:  # type: ignore[type-arg]
    code = main([*args, "--format", "json"])
    return code, json.loads(capsys.readouterr().out)


def test_bias_json(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    record = tmp_path / "static.csv"
    write_static(record, 0.5)
    code, report = run_json(
        ["bias", str(record), "--latitude", "43.6deg", "--axis", "up", "--window", "100s"], capsys
    )
    assert code == 0
    assert report["bias"] == pytest.approx(0.5, abs=1e-6)
    assert report["earth_rate"] == pytest.approx(15.041067 * math.sin(LATITUDE), abs=1e-5)
    assert len(report["windows"]) == 10


def test_bias_text_and_criterion_finding(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    record = tmp_path / "static.csv"
    write_static(record, 0.5, noise_deg_h=3.0)
    code = main(["bias", str(record), "--latitude", "43.6deg", "--criterion", "0.05deg/h"])
    out = capsys.readouterr().out
    assert code == 1 and "NOT below a third" in out
    assert main(["bias", str(record), "--latitude", "43.6deg", "--criterion", "1deg/h"]) == 0
    assert "below a tenth" in capsys.readouterr().out


def test_bias_bad_latitude(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    record = tmp_path / "static.csv"
    write_static(record, 0.5)
    assert main(["bias", str(record), "--latitude", "43.6"]) == 2
    assert "error:" in capsys.readouterr().err
    assert main(["bias", str(record), "--latitude", "10deg", "--axis", "sideways"]) == 2
    assert "cannot read the axis" in capsys.readouterr().err


def test_scale_factor(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    record = tmp_path / "sf.csv"
    write_staircase(record, [-30.0, -10.0, 10.0, 30.0])
    code, report = run_json(["scale-factor", str(record), "--latitude", "43.6deg"], capsys)
    assert code == 0 and report["positive"]
    assert report["error_ppm"] == pytest.approx(100.0, abs=1e-3)
    assert report["bias_deg_h"] == pytest.approx(math.degrees(1e-6) * 3600, rel=1e-4)
    assert len(report["runs"]) == 4 and all(r["revolutions"] == 1 for r in report["runs"])


def test_scale_factor_needs_reference_time(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    record = tmp_path / "sf.csv"
    write_staircase(record, [-30.0, 30.0], reference=False)
    assert main(["scale-factor", str(record), "--latitude", "43.6deg"]) == 2
    assert "reference_time" in capsys.readouterr().err
    assert main(["scale-factor", str(record), "--latitude", "43.6deg", "--time-is-reference"]) == 0


def test_scale_factor_needs_negative_rates(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    record = tmp_path / "sf.csv"
    write_staircase(record, [10.0, 30.0])
    assert main(["scale-factor", str(record), "--latitude", "43.6deg"]) == 2
    assert "each direction of rotation" in capsys.readouterr().err


def test_misalignment(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    arcsec = math.radians(1 / 3600)
    x, y = tmp_path / "x.csv", tmp_path / "y.csv"
    write_staircase(x, [-20.0, 20.0], projection=math.sin(50 * arcsec))
    write_staircase(y, [-20.0, 20.0], projection=math.sin(-30 * arcsec))
    code, report = run_json(["misalignment", f"x:{x}", f"y:{y}", "--latitude", "43.6deg"], capsys)
    assert code == 0
    assert report["projection_x"]["value"] == pytest.approx(50.0, abs=1e-3)
    assert report["projection_y"]["value"] == pytest.approx(-30.0, abs=1e-3)
    assert report["half_cone"] == pytest.approx(math.hypot(50, 30), abs=1e-3)


def test_misalignment_needs_both_orientations(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    x = tmp_path / "x.csv"
    write_staircase(x, [-20.0, 20.0], projection=1e-4)
    assert main(["misalignment", f"x:{x}", "--latitude", "43.6deg"]) == 2
    assert "both perpendicular orientations" in capsys.readouterr().err
    assert main(["misalignment", str(x), "--latitude", "43.6deg"]) == 2
    assert "orientation" in capsys.readouterr().err


def test_bias_on_bare_npy(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    record = tmp_path / "rate.npy"
    np.save(record, np.full(2000, 0.5 + 15.041067 * math.sin(LATITUDE)))
    code, report = run_json(
        [
            "bias",
            str(record),
            "--latitude",
            "43.6deg",
            "--unit",
            "deg/h",
            "--sample-rate",
            "10Hz",
            "--out-unit",
            "deg/h",
        ],
        capsys,
    )
    assert code == 0 and report["bias"] == pytest.approx(0.5, abs=1e-4)
    assert main(["bias", str(record), "--latitude", "43.6deg"]) == 2
    assert "--unit" in capsys.readouterr().err


def test_scale_factor_skips_static_rests(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    record = tmp_path / "sf.csv"
    write_staircase(record, [0.0, -30.0, 0.0, 30.0, 0.0])
    code, report = run_json(["scale-factor", str(record), "--latitude", "43.6deg"], capsys)
    assert code == 0 and report["static_steps_skipped"] == 3
    assert report["error_ppm"] == pytest.approx(100.0, abs=1e-3)
