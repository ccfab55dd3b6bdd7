"""`ecssgyro simulate`: records and campaign written, reproducible, refusals and errors."""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np
import pytest
import yaml

from ecssgyro.cli.app import main

ROOT = Path(__file__).resolve().parents[2]
FMM = ROOT / "specs" / "fmm"

SMALL_MODEL = """\
name: small gyro
serial_prefix: T
axes:
  - {name: X, direction: [1, 0, 0]}
  - {name: Z, direction: [0, 0, 1]}
input_range: 10 deg/s
output: {sample_rate: 10 Hz, angle_lsb: 0.01 arcsec}
noise: {arw: 0.01 deg/sqrt(h), bias_instability: 0.01 deg/h}
bias:
  value: {nominal: 0 deg/h, spread: 0.1 deg/h}
"""

SMALL_PROFILE = """\
name: short
role: static
site: {name: here, latitude: 45 deg}
segments:
  - {kind: static, duration: 20 s}
"""


@pytest.fixture
def inputs(tmp_path: Path) -> tuple[Path, Path]:
    model = tmp_path / "model.yaml"
    model.write_text(SMALL_MODEL, encoding="utf-8")
    profile = tmp_path / "profile.yaml"
    profile.write_text(SMALL_PROFILE, encoding="utf-8")
    return model, profile


def _digest(folder: Path) -> dict[str, str]:
    return {
        p.relative_to(folder).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(folder.rglob("*"))
        if p.is_file()
    }


def test_simulate_writes_records_and_campaign(
    inputs: tuple[Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    model, profile = inputs
    out = tmp_path / "out"
    code = main(
        [
            "simulate",
            str(model),
            "--profile",
            str(profile),
            "--units",
            "2",
            "--seed",
            "5",
            "-o",
            str(out),
        ]
    )
    assert code == 0
    assert "2 unit(s)" in capsys.readouterr().out
    campaign = yaml.safe_load((out / "campaign.yaml").read_text(encoding="utf-8"))
    assert campaign["site"]["latitude"] == "45 deg"
    assert [u["serial"] for u in campaign["units"]] == ["T-001", "T-002"]
    # 2 units x 2 axes x (raw, filtered)
    assert len(campaign["records"]) == 8
    record = campaign["records"][0]
    assert record["role"] == "static" and record["output"] == "increment"
    assert record["orientation"]["input_axis"] == [1.0, 0.0, 0.0]
    csv = out / record["file"]
    npz = out / record["alternates"][0]
    lines = csv.read_text(encoding="utf-8").splitlines()
    assert lines[0].startswith("#")
    assert lines[1] == (
        "time[s],increment[arcsec],temperature[degC],valid,health,mode,"
        "applied_rate[deg/s],reference_time[s]"
    )
    assert len(lines) == 2 + 200
    with np.load(npz) as arrays:
        assert sorted(arrays.files) == sorted(lines[1].split(","))
        from_csv = np.loadtxt(csv, delimiter=",", skiprows=2)
        assert np.allclose(from_csv[:, 1], arrays["increment[arcsec]"], rtol=1e-13, atol=0)
        assert arrays["valid"].dtype.kind == "i"


def test_same_seed_gives_byte_identical_files(inputs: tuple[Path, Path], tmp_path: Path) -> None:
    model, profile = inputs
    args = ["simulate", str(model), "-p", str(profile), "--units", "2", "--seed", "11"]
    assert main([*args, "-o", str(tmp_path / "a")]) == 0
    assert main([*args, "-o", str(tmp_path / "b")]) == 0
    assert _digest(tmp_path / "a") == _digest(tmp_path / "b")
    assert main([*args[:-1], "12", "-o", str(tmp_path / "c")]) == 0
    assert _digest(tmp_path / "a") != _digest(tmp_path / "c")


def test_unit_draws_do_not_depend_on_the_number_of_units(
    inputs: tuple[Path, Path], tmp_path: Path
) -> None:
    model, profile = inputs
    assert (
        main(["simulate", str(model), "-p", str(profile), "-n", "1", "-o", str(tmp_path / "one")])
        == 0
    )
    assert (
        main(["simulate", str(model), "-p", str(profile), "-n", "3", "-o", str(tmp_path / "three")])
        == 0
    )
    one, three = _digest(tmp_path / "one"), _digest(tmp_path / "three")
    assert all(three[name] == digest for name, digest in one.items() if name.startswith("records"))


def test_refuses_non_empty_folder_without_force(
    inputs: tuple[Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    model, profile = inputs
    out = tmp_path / "out"
    out.mkdir()
    (out / "keep.txt").write_text("mine", encoding="utf-8")
    assert main(["simulate", str(model), "-p", str(profile), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "not empty" in err and "--force" in err
    assert sorted(p.name for p in out.iterdir()) == ["keep.txt"]
    assert main(["simulate", str(model), "-p", str(profile), "-o", str(out), "--force"]) == 0
    assert (out / "keep.txt").read_text(encoding="utf-8") == "mine"
    assert (out / "campaign.yaml").is_file()


@pytest.mark.parametrize(
    ("text", "line", "words"),
    [
        (SMALL_MODEL.replace("10 deg/s", "10 deg/sqrt(h)"), 6, "angular rate is expected"),
        (SMALL_MODEL.replace("angle_lsb", "angle_lbs"), 7, "unknown key 'angle_lbs'"),
        (SMALL_MODEL.replace("name: small gyro\n", ""), None, "missing 'name'"),
        (SMALL_MODEL + "  - [oops\n", 11, "YAML"),
    ],
)
def test_bad_model_yaml_one_line_error_with_position(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], text: str, line: int | None, words: str
) -> None:
    model = tmp_path / "bad.yaml"
    model.write_text(text, encoding="utf-8")
    profile = tmp_path / "profile.yaml"
    profile.write_text(SMALL_PROFILE, encoding="utf-8")
    code = main(["simulate", str(model), "-p", str(profile), "-o", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert code == 2
    assert err.startswith(f"error: {model}:") and err.count("\n") == 1, err
    if line is not None:
        assert f"{model}:{line}:" in err
    assert words in err
    assert "Traceback" not in err
    assert not (tmp_path / "out").exists()


def test_bad_profile_yaml_points_at_the_segment(
    inputs: tuple[Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    model, _ = inputs
    profile = tmp_path / "p.yaml"
    profile.write_text(SMALL_PROFILE.replace("kind: static", "kind: statik"), encoding="utf-8")
    assert main(["simulate", str(model), "-p", str(profile), "-o", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert f"{profile}:5:" in err and "statik" in err and "'static'" in err


@pytest.mark.parametrize(
    "extra", [["--units", "0"], ["--case", "best"], ["--format", "xlsx"], ["--seed", "-1"]]
)
def test_bad_options_are_usage_errors(
    inputs: tuple[Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str], extra: list[str]
) -> None:
    model, profile = inputs
    assert (
        main(["simulate", str(model), "-p", str(profile), "-o", str(tmp_path / "o"), *extra]) == 2
    )
    assert capsys.readouterr().err.startswith("error:")


@pytest.mark.slow
def test_examples_simulate(tmp_path: Path) -> None:
    profiles = sorted(p for p in FMM.glob("*.yaml") if "fog" not in p.name and "mems" not in p.name)
    for model in ("astrix120-fog.yaml", "stim300-mems.yaml"):
        args = ["simulate", str(FMM / model), "-o", str(tmp_path / model), "--format", "npz"]
        for profile in profiles:
            args += ["-p", str(profile)]
        assert main(args) == 0


def test_append_mixes_models_in_one_campaign(
    inputs: tuple[Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    model, profile = inputs
    out = tmp_path / "out"
    assert main(["simulate", str(model), "-p", str(profile), "-n", "2", "-o", str(out)]) == 0
    before = _digest(out)
    bad = tmp_path / "bad.yaml"
    bad.write_text(
        SMALL_MODEL.replace("serial_prefix: T", "serial_prefix: BAD")
        + "alignment: {misalignment_x: 3 mrad}\n",
        encoding="utf-8",
    )
    args = ["simulate", str(bad), "-p", str(profile), "-o", str(out), "--append"]
    assert main([*args, "--first-unit", "3"]) == 0
    campaign = yaml.safe_load((out / "campaign.yaml").read_text(encoding="utf-8"))
    assert [u["serial"] for u in campaign["units"]] == ["T-001", "T-002", "BAD-003"]
    assert {r["unit"] for r in campaign["records"]} == {"T-001", "T-002", "BAD-003"}
    assert campaign["units"][2]["truth"]["axes"][0]["misalignment_x"] == pytest.approx(3e-3)
    after = _digest(out)
    assert all(after[name] == digest for name, digest in before.items() if name != "campaign.yaml")
    capsys.readouterr()
    # the same serial twice is refused, and nothing is written
    assert main([*args, "--first-unit", "3"]) == 2
    assert "already in" in capsys.readouterr().err
    assert _digest(out) == after


def test_append_needs_a_campaign_of_the_same_site(
    inputs: tuple[Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    model, profile = inputs
    empty = tmp_path / "empty"
    assert main(["simulate", str(model), "-p", str(profile), "-o", str(empty), "--append"]) == 2
    assert "no " in capsys.readouterr().err
    out = tmp_path / "out"
    assert main(["simulate", str(model), "-p", str(profile), "-o", str(out)]) == 0
    elsewhere = tmp_path / "elsewhere.yaml"
    elsewhere.write_text(SMALL_PROFILE.replace("45 deg", "10 deg"), encoding="utf-8")
    code = main(
        [
            "simulate",
            str(model),
            "-p",
            str(elsewhere),
            "-o",
            str(out),
            "--append",
            "--first-unit",
            "2",
        ]
    )
    assert code == 2 and "latitude" in capsys.readouterr().err


def test_a_file_of_the_wrong_kind_is_named_in_the_hint(
    inputs: tuple[Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """A spec given as the FMM model, or a model given as the profile, says which is which."""
    model, profile = inputs
    spec = ROOT / "specs" / "fog-geo-3axis.yaml"
    assert main(["simulate", str(spec), "-p", str(profile), "-o", str(tmp_path / "a")]) == 2
    err = capsys.readouterr().err
    assert "is fog-geo-3axis.yaml an FMM model? compare with schemas/fmm-model.schema.json" in err
    assert main(["simulate", str(model), "-p", str(model), "-o", str(tmp_path / "b")]) == 2
    err = capsys.readouterr().err
    assert f"is {model.name} an FMM test profile?" in err
    assert len(err.strip().splitlines()) == 1


def test_progress_counts_every_output_sample(inputs: tuple[Path, Path], tmp_path: Path) -> None:
    from ecssgyro.sim.run import simulate_campaign

    model, profile = inputs
    calls: list[tuple[int, int]] = []
    summary = simulate_campaign(
        model,
        [profile],
        tmp_path / "out",
        units=2,
        formats=("npz",),
        chunk=64,
        progress=lambda done, total: calls.append((done, total)),
    )
    done = [d for d, _ in calls]
    assert len(calls) > 2 and done == sorted(done)
    assert calls[-1] == (summary.samples, summary.samples)
