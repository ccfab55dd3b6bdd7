"""`ecssgyro aa-filter`: declared filters against the 5.4.10.2 template."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
from scipy import signal

from ecssgyro.cli.app import main


def write(tmp_path: Path, text: str) -> str:
    path = tmp_path / "filter.yaml"
    path.write_text(text, encoding="utf-8")
    return str(path)


BUTTERWORTH = """\
sampling_frequency: 1 kHz
filter_frequency: 100 Hz
filter:
  kind: butterworth
  order: {order}
  cutoff: {cutoff} Hz
"""


def test_second_order_passes_text(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["aa-filter", write(tmp_path, BUTTERWORTH.format(order=2, cutoff=102))])
    out = capsys.readouterr().out
    assert code == 0
    assert "verdict: PASS (all 6 points)" in out
    assert "4.971 deg" in out and "-2.842 dB" in out and "-31.494 dB" in out


def test_third_order_fails_phase_json(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = write(tmp_path, BUTTERWORTH.format(order=3, cutoff=102))
    code = main(["aa-filter", path, "--format", "json"])
    report = json.loads(capsys.readouterr().out)
    assert code == 1 and report["passed"] is False
    phase = next(p for p in report["points"] if p["name"] == "phase at Fr/16")
    assert phase["unit"] == "deg" and phase["value"] == pytest.approx(7.0, abs=0.05)
    assert [p["name"] for p in report["points"] if not p["passed"]] == ["phase at Fr/16"]


def test_at_exactly_fr_misses_by_0_01_db(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code = main(
        ["aa-filter", write(tmp_path, BUTTERWORTH.format(order=2, cutoff=100)), "--format", "json"]
    )
    report = json.loads(capsys.readouterr().out)
    at_fr = next(p for p in report["points"] if p["name"] == "gain at Fr")
    assert code == 1 and at_fr["margin"] == pytest.approx(-0.01, abs=0.001)


def test_digital_coefficients(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    b, a = signal.butter(2, 102.0, fs=1000.0)
    text = (
        "sampling_frequency: 1000 Hz\nfilter_frequency: 100 Hz\nfilter:\n  kind: digital\n"
        f"  b: {[float(v) for v in b]}\n  a: {[float(v) for v in a]}\n"
    )
    code = main(["aa-filter", write(tmp_path, text), "--format", "json"])
    report = json.loads(capsys.readouterr().out)
    assert report["filter"] == "digital b/a"
    at_fr = next(p for p in report["points"] if p["name"] == "gain at Fr")
    # The bilinear transform pre-warps the cut-off: at Fr the gain stays near -2.84 dB.
    assert at_fr["value"] == pytest.approx(-2.84, abs=0.2)
    assert code in (0, 1)


def test_analog_zpk_in_hz_matches_butterworth(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    fc = 102.0
    poles = [fc * complex(math.cos(a), math.sin(a)) for a in (3 * math.pi / 4, -3 * math.pi / 4)]
    text = (
        "sampling_frequency: 1000 Hz\nfilter_frequency: 100 Hz\ndelay: 0 s\n"
        "filter:\n  kind: analog\n"
        "  unit: Hz\n  zeros: []\n"
        f"  poles: [[{poles[0].real}, {poles[0].imag}], '{poles[1].real}{poles[1].imag:+}j']\n"
        f"  gain: {fc**2}\n"
    )
    code = main(["aa-filter", write(tmp_path, text), "--format", "json"])
    report = json.loads(capsys.readouterr().out)
    phase = next(p for p in report["points"] if p["name"] == "phase at Fr/16")
    assert code == 0 and phase["value"] == pytest.approx(4.97, abs=0.005)


def test_template_override(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    text = BUTTERWORTH.format(order=3, cutoff=102) + "template:\n  max_phase: 8 deg\n"
    assert main(["aa-filter", write(tmp_path, text)]) == 0
    assert "<= 8 deg" in capsys.readouterr().out


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (
            "sampling_frequency: 1000\nfilter_frequency: 100 Hz\nfilter: {kind: butterworth}\n",
            ":1:",
        ),
        ("sampling_frequency: 1000 deg\nfilter_frequency: 100 Hz\n", "frequency is expected"),
        (
            "sampling_frequency: 1 kHz\nfilter_frequency: 100 Hz\nfilter:\n  kind: fir\n",
            ":4:9: unknown filter kind",
        ),
        ("sampling_frequency: 1 kHz\n", "'filter_frequency' is missing"),
        ("- 1\n- 2\n", "is a mapping"),
        ("a: [1, 2\n", "YAML syntax"),
    ],
)
def test_bad_declarations_exit_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], text: str, message: str
) -> None:
    assert main(["aa-filter", write(tmp_path, text)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and message in err and "Traceback" not in err


def test_missing_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["aa-filter", str(tmp_path / "none.yaml")]) == 2
    assert "no such file" in capsys.readouterr().err
