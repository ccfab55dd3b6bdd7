"""``ecssgyro noise`` end to end on CSV, NPY and HDF5 records."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from ecssgyro.analysis.noise_synthesis import synthetic_rate
from ecssgyro.cli.app import main

DEG_H = math.pi / 180 / 3600
ARW = 0.01 * DEG_H * 60  # 0.01 deg/sqrt(h) in rad/sqrt(s)
DT = 0.01


@pytest.fixture(scope="module")
def rate() -> np.ndarray:
    return synthetic_rate(2**15, DT, arw=ARW, bias=15.0 * DEG_H, rng=np.random.default_rng(5))


def run(args: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    code = main(args)
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_npy_json_has_the_documented_shape(
    tmp_path: Path, rate: np.ndarray, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "r.npy"
    np.save(path, rate / DEG_H)
    code, out, _ = run(
        ["noise", str(path), "--sample-rate", "100Hz", "--unit", "deg/h", "--format", "json"],
        capsys,
    )
    assert code == 0
    document = json.loads(out)
    assert set(document) == {"tau_s", "adev", "adev_low", "adev_high", "unit", "coefficients"}
    assert document["unit"] == "deg/h"
    assert set(document["coefficients"]) == {"Q", "N", "B", "K", "R"}
    n = document["coefficients"]["N"]
    assert set(n) == {"value", "unit", "low", "high", "observable"}
    assert n["unit"] == "deg/h**0.5" and n["observable"] is True
    assert n["low"] <= 0.01 <= n["high"] or abs(n["value"] / 0.01 - 1) < 0.05
    sizes = {len(document[k]) for k in ("tau_s", "adev", "adev_low", "adev_high")}
    assert len(sizes) == 1
    assert all(
        lo < a < hi
        for lo, a, hi in zip(
            document["adev_low"], document["adev"], document["adev_high"], strict=True
        )
    )
    # At tau = 1 s an ARW of 0.01 deg/sqrt(h) gives 0.6 deg/h.
    one = document["tau_s"].index(1.0)
    assert document["adev"][one] == pytest.approx(0.6, rel=0.05)


def test_csv_text_and_plot(
    tmp_path: Path, rate: np.ndarray, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "r.csv"
    time = np.arange(rate.size) * DT
    np.savetxt(
        path,
        np.column_stack([time, rate / DEG_H]),
        delimiter=",",
        header="time[s],rate[deg/h]",
        comments="",
        fmt="%.10g",
    )
    plot = tmp_path / "adev.png"
    code, out, _ = run(["noise", str(path), "--taus", "octave", "--plot", str(plot)], capsys)
    assert code == 0
    assert "angular random walk" in out and "deg/sqrt(h)" in out and "not observable" in out
    assert plot.stat().st_size > 10_000
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_hdf5_and_svg(tmp_path: Path, rate: np.ndarray, capsys: pytest.CaptureFixture[str]) -> None:
    h5py = pytest.importorskip("h5py")
    path = tmp_path / "r.h5"
    with h5py.File(path, "w") as handle:
        handle["time[s]"] = np.arange(rate.size) * DT
        handle["rate[deg/h]"] = rate / DEG_H
    plot = tmp_path / "adev.svg"
    code, out, _ = run(
        ["noise", str(path), "--per-decade", "5", "--plot", str(plot), "--awn-at", "10Hz"], capsys
    )
    assert code == 0 and "AWN at 10 Hz" in out
    assert plot.read_text().lstrip().startswith("<?xml")


def test_template_failure_exits_1(
    tmp_path: Path, rate: np.ndarray, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "r.npy"
    np.save(path, rate / DEG_H)
    base = ["noise", str(path), "--sample-rate", "100Hz", "--unit", "deg/h", "--taus", "octave"]
    code, out, _ = run([*base, "--adev-template", "0.01s=0.1deg/h,10s=0.001deg/h"], capsys)
    assert code == 1 and "ADEV template: FAIL" in out
    code, out, _ = run([*base, "--adev-template", "0.01s=100deg/h,10s=10deg/h"], capsys)
    assert code == 0 and "ADEV template: PASS" in out


def test_unusable_input_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "r.npy"
    np.save(path, np.ones(100))
    code, _, err = run(["noise", str(path), "--unit", "deg/h"], capsys)
    assert code == 2 and "sample rate" in err and "Traceback" not in err
    code, _, err = run(
        ["noise", str(path), "--unit", "deg/h", "--sample-rate", "10Hz", "--plot", "x.pdf"], capsys
    )
    assert code == 2 and "FILE.png" in err
    code, _, err = run(["noise", str(path), "--unit", "deg/h", "--sample-rate", "10"], capsys)
    assert code == 2 and "unit" in err


def test_longest_valid_run_is_analysed_and_said(
    tmp_path: Path, rate: np.ndarray, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "r.csv"
    valid = np.ones(4000, dtype=int)
    valid[:100] = 0  # warm-up
    valid[3000] = 0  # one bad sample: the run after it is shorter
    time = np.arange(4000) * DT
    np.savetxt(
        path,
        np.column_stack([time, rate[:4000] / DEG_H, valid]),
        delimiter=",",
        header="time[s],rate[deg/h],valid",
        comments="",
        fmt=["%.10g", "%.10g", "%d"],
    )
    code, out, _ = run(["noise", str(path)], capsys)
    assert code == 0
    assert "samples 100..2999 analysed" in out and "1100 samples left out" in out
    code, _, err = run(["noise", str(path), "--format", "json"], capsys)
    assert code == 0 and "note: samples 100..2999" in err


def test_increment_record_and_progress_lines(
    tmp_path: Path, rate: np.ndarray, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "inc.npz"
    increments = rate * DT / (math.pi / 180 / 3600)  # arcsec per sample
    np.savez(path, **{"time[s]": np.arange(rate.size) * DT, "increment[arcsec]": increments})
    code, out, _ = run(["noise", str(path), "--format", "json", "--taus", "decade"], capsys)
    assert code == 0
    from_increments = json.loads(out)
    npy = tmp_path / "r.npy"
    np.save(npy, rate / DEG_H)
    code, out, _ = run(
        [
            "noise",
            str(npy),
            "--sample-rate",
            "100Hz",
            "--unit",
            "deg/h",
            "--format",
            "json",
            "--taus",
            "decade",
        ],
        capsys,
    )
    from_rate = json.loads(out)
    np.testing.assert_allclose(from_increments["adev"], from_rate["adev"], rtol=1e-9)


def test_progress_reports_on_a_stream() -> None:
    import io

    from ecssgyro.cli._progress import Progress

    stream = io.StringIO()
    progress = Progress(stream, "Allan deviation", "taus")
    for done in range(1, 41):
        progress(done, 40)
    lines = stream.getvalue().splitlines()
    assert lines[0].startswith("Allan deviation: 1/40") and "(100 %)" in lines[-1]
    assert len(lines) == 5


def test_fit_range_option(
    tmp_path: Path, rate: np.ndarray, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "r.npy"
    np.save(path, rate / DEG_H)
    base = ["noise", str(path), "--sample-rate", "100Hz", "--unit", "deg/h"]
    code, out, _ = run([*base, "--fit-min", "0.1s", "--fit-max", "30s"], capsys)
    assert code == 0 and "fit over 0.1..25.12 s" in out
    code, _, err = run([*base, "--fit-min", "5s", "--fit-max", "6s"], capsys)
    assert code == 2 and "widen the fit range" in err


def test_plot_is_not_overwritten_without_force(
    tmp_path: Path, rate: np.ndarray, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "r.npy"
    np.save(path, rate[:4000] / DEG_H)
    plot = tmp_path / "adev.png"
    plot.write_bytes(b"old")
    base = ["noise", str(path), "--sample-rate", "100Hz", "--unit", "deg/h", "--plot", str(plot)]
    code, _, err = run(base, capsys)
    assert code == 2 and "--force" in err and plot.read_bytes() == b"old"
    code, _, _ = run([*base, "--force"], capsys)
    assert code == 0 and plot.read_bytes()[:4] == b"\x89PNG"


def test_all_taus_refused_on_a_long_record(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "long.npy"
    np.save(path, np.random.default_rng(1).normal(size=300_000))
    code, _, err = run(
        ["noise", str(path), "--sample-rate", "1kHz", "--unit", "deg/h", "--taus", "all"], capsys
    )
    assert code == 2 and "--taus dense" in err
