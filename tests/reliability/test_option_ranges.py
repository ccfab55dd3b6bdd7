"""Class 7 of issue 17: options and declarations out of range or of the wrong dimension are
one clean line, checked before any record is read (the record here is never opened)."""

from __future__ import annotations

from pathlib import Path

import pytest

from ecssgyro.cli.app import main

NEVER_READ = "not-a-record.csv"

BAD_OPTIONS = {
    "a temperature as the unit of a bias": (
        ["bias", NEVER_READ, "--latitude", "43.6deg", "--out-unit", "degC"],
        "--out-unit degC",
    ),
    "a rate as the unit of an angle": (
        ["misalignment", f"x:{NEVER_READ}", "--latitude", "43.6deg", "--out-unit", "deg/h"],
        "--out-unit deg/h",
    ),
    "a zero scale factor": (
        ["misalignment", f"x:{NEVER_READ}", "--latitude", "43.6deg", "--scale-factor", "0"],
        "--scale-factor 0",
    ),
    "a NaN scale factor": (
        ["misalignment", f"x:{NEVER_READ}", "--latitude", "43.6deg", "--scale-factor", "nan"],
        "--scale-factor nan",
    ),
    "a NaN SF0": (["scale-factor", NEVER_READ, "--latitude", "43.6deg", "--sf0", "nan"], "--sf0"),
    "an infinite SF0": (
        ["scale-factor", NEVER_READ, "--latitude", "43.6deg", "--sf0", "inf"],
        "--sf0 inf",
    ),
}


@pytest.mark.parametrize("name", sorted(BAD_OPTIONS))
def test_an_option_out_of_range_is_refused_before_any_result(
    name: str, tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    args, words = BAD_OPTIONS[name]
    assert main(args) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1 and words in lines[0] and "not found" not in lines[0]


FILTERS = {
    "order 100000": ("kind: butterworth\n  order: 100000\n  cutoff: 102 Hz", "filter.order"),
    "a: [0]": ("kind: digital\n  b: [1]\n  a: [0]", "starts with 0"),
    "a NaN numerator": ("kind: digital\n  b: [.nan, 1]\n  a: [1, 0.5]", "finite"),
    "an infinite denominator": ("kind: digital\n  b: [1]\n  a: [1, .inf]", "finite"),
    "a NaN gain": ("kind: analog\n  poles: [-10]\n  gain: .nan", "finite"),
    "a thousand coefficients": (f"kind: digital\n  b: [1]\n  a: [1{', 0.1' * 1000}]", "at most"),
}


@pytest.mark.parametrize("name", sorted(FILTERS))
def test_a_filter_no_gyro_can_have_is_refused_at_its_line(
    name: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    body, words = FILTERS[name]
    path = tmp_path / "filter.yaml"
    path.write_text(
        f"sampling_frequency: 1000 Hz\nfilter_frequency: 100 Hz\nfilter:\n  {body}\n",
        encoding="utf-8",
    )
    assert main(["aa-filter", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"error: {path}:") and words in err and "Traceback" not in err
