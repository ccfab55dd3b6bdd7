"""Start-up, warm-up and switch-on repeatability procedures against the FMM's draws."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from ecssgyro.sim.engine import _axis_offsets
from ecssgyro.sim.ensemble import draw_unit
from ecssgyro.sim.run import load_gyro_model, load_profile
from ecssgyro.verify.results import Results
from tests.verify.simulated import DEG_PER_H, model_variant, run, simulate, truth

SEED = 7
# Larger switch-on terms and warm-up transient than the data sheet, so that they stand out
# of the noise of short cycles; a 120 s warm-up (time constant 24 s).
VARIANT = {
    "switch_on_repeatability: 0.002 deg/h": "switch_on_repeatability: 0.05 deg/h",
    "switch_on_repeatability: 5 ppm": "switch_on_repeatability: 50 ppm",
    "warm_up_duration: 600 s": "warm_up_duration: 120 s",
    "warm_up_bias_transient: {nominal: 0.05 deg/h, spread: 0.02 deg/h}": (
        "warm_up_bias_transient: {nominal: 1 deg/h, spread: 0.1 deg/h}"
    ),
}
# Three 600 s cycles: static, then two revolutions each way, then rest; 10 s off between.
CYCLE = (
    "  - {kind: static, duration: 400 s}\n"
    "  - {kind: steps, rates: [10 deg/s, -10 deg/s], revolutions: 2}\n"
    "  - {kind: static, duration: 56 s}\n"
)
PROFILE = (
    "role: switch-on\nstart: switch-on\nsegments:\n" + CYCLE * 3 + "commands:\n"
    "  - {at: 590 s, command: power_off}\n  - {at: 600 s, command: power_on}\n"
    "  - {at: 1190 s, command: power_off}\n  - {at: 1200 s, command: power_on}\n"
)
SPEC = """\
requirements:
  - {id: BIAS, metric: bias.compensated, limit: 0.1 deg/h, observation_time: 50 s}
  - {id: BIAS-WARM, metric: bias.compensated, limit: 2 deg/h, observation_time: 50 s,
     phase: warm-up}
  - {id: BIAS-START, metric: bias.compensated, limit: 2 deg/h, observation_time: 50 s,
     phase: start-up}
  - {id: SU, metric: start-up.duration, limit: 10 s}
  - {id: SU-TIGHT, metric: start-up.duration, limit: 2 s}
  - {id: SUE, metric: start-up.rate-error, limit: 1 %, absolute_error: 3 deg/h}
  - {id: WU, metric: warm-up.duration, limit: 150 s}
  - {id: WUD, metric: warm-up.integrated-drift, limit: 60 arcsec, phase: warm-up}
  - {id: BREP, metric: bias.repeatability.switch-on, limit: 0.3 deg/h,
     off_duration: 10 s, on_duration: 590 s}
  - {id: BREP-LONG-OFF, metric: bias.repeatability.switch-on, limit: 0.3 deg/h,
     off_duration: 1 h, on_duration: 590 s}
  - {id: SREP, metric: scale-factor.repeatability.switch-on, limit: 300 ppm,
     off_duration: 10 s, on_duration: 590 s}
"""


@pytest.fixture(scope="module")
def campaign(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("switch-on")
    model = model_variant(folder, VARIANT)
    return simulate(folder, {"cycles": PROFILE}, model=model, units=1, seed=SEED)


@pytest.fixture(scope="module")
def results(campaign: Path) -> Results:
    return run(campaign.parent.parent, SPEC, campaign)


def _draws(campaign: Path) -> list[tuple[np.ndarray, np.ndarray]]:
    """Per axis: the FMM's switch-on draws of bias and scale factor for cycles 1 to 3."""
    folder = campaign.parent.parent
    model = load_gyro_model(folder / "astrix120-fog-variant.yaml")
    profile = load_profile(folder / "cycles.yaml")
    unit = draw_unit(model, 1, SEED, "ensemble")
    out = []
    for axis in range(3):
        _, bias, sf = _axis_offsets(model, unit, profile, axis, SEED)
        out.append((bias[1:4], sf[1:4]))
    return out


def test_start_up_lasts_the_model_s_start_up_time(results: Results) -> None:
    found = results.requirement("SU")
    assert found.measured is not None
    # valid from the first sample after the model's 5 s start-up (0.1 s samples)
    assert 5.0 <= found.measured.si <= 5.0 + 0.1 + 1e-9
    assert found.verdict == "compliant"
    assert results.requirement("SU-TIGHT").verdict == "non-compliant"
    # the first valid rate error of a static switch-on: the warm-up transient (1 deg/h)
    # and one sample of noise (0.4 deg/h), under the 3 deg/h floor of the allowed error
    error = results.requirement("SUE")
    assert error.verdict == "compliant"
    assert error.measured is not None and error.measured.uncertainty_si is not None
    assert error.measured.si * 3 == pytest.approx(1.0, abs=4 * 3 * error.measured.uncertainty_si)


def test_bias_switch_on_changes_are_the_drawn_ones(results: Results, campaign: Path) -> None:
    """The FMM draws one bias per switch-on: each change across a switch-off is the
    difference of two consecutive draws (5.4.2.3.2d)."""
    found = results.requirement("BREP")
    assert found.verdict == "compliant"
    assert found.plot is not None
    plot = found.plot.model_dump()
    for series, (bias, _) in zip(plot["series"], _draws(campaign), strict=True):
        # noise of ~300 s of static data: about 0.01 deg/h on each estimate; draws of 0.05
        assert series["changes"] == pytest.approx(np.diff(bias), abs=0.025 * DEG_PER_H)
    assert found.measured is not None
    assert found.measured.si == pytest.approx(
        max(float(np.max(np.abs(np.diff(b)))) for b, _ in _draws(campaign)),
        abs=0.025 * DEG_PER_H,
    )


def test_scale_factor_switch_on_changes_are_the_drawn_ones(
    results: Results, campaign: Path
) -> None:
    found = results.requirement("SREP")
    assert found.verdict == "compliant"
    assert found.plot is not None
    assert [s["axis"] for s in found.plot.model_dump()["series"]] == [
        "Z"
    ]  # the one along the table
    for series in found.plot.model_dump()["series"]:
        sf = _draws(campaign)[2][1]
        # kernel and FMM both follow 5.4.1 (SF x measurement = rate, SF = 1 + eps)
        assert series["changes"] == pytest.approx(np.diff(sf), abs=4e-6)


def test_warm_up_ends_when_the_transient_is_within_the_bias_limit(
    results: Results, campaign: Path
) -> None:
    axes = truth(campaign).units[0].truth["axes"]  # type: ignore[index]
    tau = 120.0 / 5
    tolerance = 0.1 * DEG_PER_H
    found = results.requirement("WU")
    assert found.plot is not None and found.verdict == "compliant"
    for cycle in found.plot.model_dump()["cycles"]:
        transient = axes["XYZ".index(cycle["axis"])]["warm_up_bias"]  # type: ignore[index]
        crossing = tau * math.log(abs(transient) / tolerance)
        # the end is read to a window of T = 50 s, and the noise moves it by one more window
        assert crossing - 50.0 <= cycle["duration"] <= crossing + 100.0
        assert cycle["uncertainty"] == pytest.approx(25.0)  # half the window: its resolution
        assert not cycle["settled_in_first_window"]
        # drift in excess of the stabilised bias: the transient integrated from first output
        start = 5.1
        excess = transient * tau * (math.exp(-start / tau) - math.exp(-cycle["duration"] / tau))
        sigma = cycle["drift_uncertainty"]
        assert cycle["excess_drift"] == pytest.approx(excess, abs=3 * sigma + 0.1 * abs(excess))
    assert "a finer window, not a longer test, decides" in found.justification
    drift = results.requirement("WUD")
    assert drift.verdict in ("compliant", "partially-compliant")  # phase: warm-up is read


def test_bias_over_the_warm_up_phase_reads_the_transient(results: Results, campaign: Path) -> None:
    found = results.requirement("BIAS-WARM")
    assert found.measured is not None
    axes = truth(campaign).units[0].truth["axes"]  # type: ignore[index]
    # windows of 50 s from switch-on within the 150 s warm-up: the first holds the bias of
    # that cycle plus the mean of the transient w exp(-t / 24 s) over [5.1 s, 55.1 s]
    tau = 24.0
    largest = max(
        abs(
            a["bias"]  # type: ignore[index]
            + switch_on
            + a["warm_up_bias"] * tau * (math.exp(-5.1 / tau) - math.exp(-55.1 / tau)) / 50.0  # type: ignore[index]
        )
        for a, (bias, _) in zip(axes, _draws(campaign), strict=True)  # type: ignore[arg-type]
        for switch_on in bias
    )
    # a window mean of 50 s: about 0.02 deg/h of noise
    assert found.measured.si == pytest.approx(largest, abs=0.03 * DEG_PER_H)
    assert found.verdict == "compliant"
    assert "measurement" in results.requirement("BIAS-START").justification
    assert results.requirement("BIAS-START").verdict == "not-verified"


def test_off_shorter_than_asked_and_missing_records_are_not_verified(
    results: Results, tmp_path: Path
) -> None:
    long_off = results.requirement("BREP-LONG-OFF")
    assert long_off.verdict == "not-verified"
    assert (
        "cycles are on 590 s and off 10 s, shorter than the on 590 s and off 1 h"
        in long_off.justification
    )
    static = simulate(
        tmp_path, {"static": "role: static\nsegments:\n  - {kind: static, duration: 60 s}\n"}
    )
    other = run(tmp_path, SPEC, static)
    for requirement in ("SU", "WU", "BREP", "SREP"):
        result = other.requirement(requirement)
        assert result.verdict == "not-verified"
        assert "no switch-on or start-up record" in result.justification
