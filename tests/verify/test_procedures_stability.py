"""Golden campaigns for the stability, deadband, life and envelope procedures.

Two good units of the FOG model and, where a defect is tested, a third unit of the same
model with one term made worse (appended as A120-003): the exact verdicts are asserted, and
the measured values against what the FMM drew.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from ecssgyro.data.campaign import EolAllowance, dump_campaign, load_campaign
from ecssgyro.sim.run import simulate_campaign
from ecssgyro.verify.results import Results
from tests.verify.simulated import ARCSEC, DEG_PER_H, PPM, model_variant, run, simulate

BAD = "A120-003"


def _campaign(
    folder: Path, profiles: dict[str, str], bad: dict[str, str] | None, *, seed: int = 5
) -> Path:
    """Two good units, plus unit 3 of the model edited by `bad`, through the profiles."""
    campaign = simulate(folder, profiles, units=2, seed=seed)
    if bad is not None:
        paths = [folder / f"{name}.yaml" for name in profiles]
        simulate_campaign(
            model_variant(folder, bad),
            paths,
            campaign.parent,
            units=1,
            seed=seed,
            formats=("npz",),
            append=True,
            first_unit=3,
        )
    return campaign


def _verdicts(results: Results) -> dict[str, str]:
    return {r.id: r.verdict for r in results.requirements}


# --- deadband -----------------------------------------------------------------------------

# X along east and the table about east: no Earth rate on the axis. 300 s per step.
STAIRCASE_RATES = (-2.0, -1.0, -0.5, -0.25, 0.0, 0.25, 0.5, 1.0, 2.0)
DEADBAND = "role: motion-table\norientation: {x: east, z: up}\nsegments:\n" + "".join(
    f"  - {{kind: rate, rate: {r} deg/h, duration: 300 s, table_axis: east}}\n"
    for r in STAIRCASE_RATES
)
DEADBAND_SPEC = """\
requirements:
  - {id: DB, metric: scale-factor.deadband, limit: 0.5 deg/h, max_error: 10 %}
  - {id: DB-LOOSE, metric: scale-factor.deadband, limit: 1.2 deg/h, max_error: 10 %}
"""
WIDE_DEADBAND = {"technology: FOG\n": "technology: FOG\ndeadband: {width: 1.5 deg/h}\n"}


@pytest.fixture(scope="module")
def deadband_results(tmp_path_factory: pytest.TempPathFactory) -> Results:
    folder = tmp_path_factory.mktemp("deadband")
    campaign = _campaign(folder, {"staircase": DEADBAND}, WIDE_DEADBAND)
    return run(folder, DEADBAND_SPEC, campaign)


def test_deadband_good_units_comply_and_the_wide_one_does_not(deadband_results: Results) -> None:
    assert _verdicts(deadband_results) == {"DB": "non-compliant", "DB-LOOSE": "partially-compliant"}
    found = deadband_results.requirement("DB")
    assert found.worst_unit == BAD
    values = {u.unit: u.value.si for u in found.per_unit}
    # FOGs without a deadband: 0 within the 0.25 deg/h steps next to zero
    assert values["A120-001"] == 0.0 and values["A120-002"] == 0.0
    # the 1.5 deg/h dead zone: 1 deg/h still reads zero, 2 deg/h does not
    assert values[BAD] == pytest.approx(1.0 * DEG_PER_H)
    assert found.measured is not None and found.measured.uncertainty_si == pytest.approx(
        1.0 * DEG_PER_H
    )
    # 1.2 deg/h lies inside [1, 2): the staircase is too coarse to decide
    assert "reaches past the limit" in deadband_results.requirement("DB-LOOSE").justification


def test_deadband_of_good_units_alone_complies(tmp_path: Path) -> None:
    campaign = _campaign(tmp_path, {"staircase": DEADBAND}, None)
    assert _verdicts(run(tmp_path, DEADBAND_SPEC, campaign)) == {
        "DB": "compliant",
        "DB-LOOSE": "compliant",
    }


# --- scale factor stability ------------------------------------------------------------------

SF_STEPS = "  - {kind: steps, rates: [10 deg/s, -10 deg/s], revolutions: 2}\n"
SF_DAYS = (0, 10, 20, 30)
SF_PROFILES = {
    f"sf-day{day}": f"role: motion-table\nelapsed: {day} day\nsegments:\n{SF_STEPS}"
    for day in SF_DAYS
}
SF_SPEC = """\
requirements:
  - {id: SFS, metric: scale-factor.stability, limit: 30 ppm, period: 30 day}
  - {id: SFS-P2P, metric: scale-factor.stability, limit: 60 ppm, period: 30 day,
     performance_type: peak-to-peak}
"""
SF_UNSTABLE = {"switch_on_repeatability: 5 ppm": "switch_on_repeatability: 200 ppm"}


@pytest.fixture(scope="module")
def sf_results(tmp_path_factory: pytest.TempPathFactory) -> Results:
    folder = tmp_path_factory.mktemp("sf-stability")
    return run(folder, SF_SPEC, _campaign(folder, SF_PROFILES, SF_UNSTABLE))


def test_scale_factor_stability_finds_the_unit_whose_scale_factor_moves(
    sf_results: Results,
) -> None:
    assert _verdicts(sf_results) == {"SFS": "non-compliant", "SFS-P2P": "non-compliant"}
    found = sf_results.requirement("SFS")
    assert found.worst_unit == BAD
    values = {u.unit: u.value.si for u in found.per_unit}
    # good units: each record a switch-on draw of 5 ppm (1 sigma), fits to 1e-9
    assert values["A120-001"] < 15 * PPM and values["A120-002"] < 15 * PPM
    assert values[BAD] > 60 * PPM
    assert "4 to 4 estimates per axis" in found.justification


def test_scale_factor_stability_of_good_units_complies(tmp_path: Path) -> None:
    results = run(tmp_path, SF_SPEC, _campaign(tmp_path, SF_PROFILES, None))
    assert _verdicts(results) == {"SFS": "compliant", "SFS-P2P": "compliant"}


def test_one_long_record_gives_periodic_estimates_over_a_short_period(tmp_path: Path) -> None:
    """Six pairs of runs at +-10 deg/s, two turns each, in one record of 864 s: six estimates,
    one switch-on draw, so the departures are the fit noise only (about 0.5 ppm a fit)."""
    steps = "[" + ", ".join(["10 deg/s, -10 deg/s"] * 6) + "]"
    body = f"role: motion-table\nsegments:\n  - {{kind: steps, rates: {steps}, revolutions: 2}}\n"
    spec = (
        "requirements:\n"
        "  - {id: SFS, metric: scale-factor.stability, limit: 3 ppm, period: 800 s}\n"
    )
    found = run(tmp_path, spec, _campaign(tmp_path, {"sf-long": body}, None)).requirement("SFS")
    assert found.verdict == "compliant"
    assert "6 to 6 estimates per axis" in found.justification
    assert found.measured is not None and found.measured.si < 2 * PPM


def test_undated_records_do_not_verify_a_stability_over_a_month(tmp_path: Path) -> None:
    body = f"role: motion-table\nsegments:\n{SF_STEPS}"
    results = run(tmp_path, SF_SPEC, _campaign(tmp_path, {"sf": body}, None))
    found = results.requirement("SFS")
    assert found.verdict == "not-verified"
    assert "records[].conditions.elapsed" in found.justification
    assert "30 day period" in found.justification


# --- alignment stability and thermal sensitivity ---------------------------------------------

STEPS = "  - {kind: steps, rates: [10 deg/s, -10 deg/s], revolutions: 2}\n"
MOUNTS = {"z": "{x: east, z: up}", "y": "{x: east, z: north}", "x": "{x: up, z: east}"}


def _mounts(extra: str, suffix: str, day: float | None = None) -> dict[str, str]:
    """The three mountings; dated `day` plus 0, 2 and 4 hours when a day is given."""
    return {
        f"mount-{name}-{suffix}": f"role: motion-table\norientation: {o}\n{extra}"
        + ("" if day is None else f"elapsed: {day * 24 + 2 * hour} h\n")
        + f"segments:\n{STEPS}"
        for hour, (name, o) in enumerate(MOUNTS.items())
    }


EPOCHS = {
    **_mounts("", "day0", 0),
    **_mounts("environment: {label: storage 1, phase: after}\n", "day180", 180),
    **_mounts("environment: {label: storage 2, phase: after}\n", "year1", 365.25),
}
ALIGNMENT_SPEC = """\
requirements:
  - {id: MS, metric: misalignment.stability.absolute, limit: 10 arcsec, period: 1 year}
  - {id: MS-REL, metric: misalignment.stability.relative, limit: 10 arcsec, period: 1 year}
  - {id: MS-P2P, metric: misalignment.stability.absolute, limit: 10 arcsec, period: 1 year,
     performance_type: peak-to-peak}
"""
ALIGNMENT_UNSTABLE = {"environment_repeatability: 2 arcsec": "environment_repeatability: 40 arcsec"}


@pytest.fixture(scope="module")
def alignment_results(tmp_path_factory: pytest.TempPathFactory) -> Results:
    folder = tmp_path_factory.mktemp("alignment-stability")
    return run(folder, ALIGNMENT_SPEC, _campaign(folder, EPOCHS, ALIGNMENT_UNSTABLE, seed=11))


def test_alignment_stability_finds_the_unit_whose_axes_move_in_storage(
    alignment_results: Results,
) -> None:
    assert _verdicts(alignment_results) == {
        "MS": "non-compliant",
        "MS-REL": "non-compliant",
        "MS-P2P": "non-compliant",
    }
    found = alignment_results.requirement("MS")
    assert found.worst_unit == BAD
    values = {u.unit: u.value.si for u in found.per_unit}
    # good units move by the 2 arcsec (1 sigma per projection) storage draws only
    assert values["A120-001"] < 8 * ARCSEC and values["A120-002"] < 8 * ARCSEC
    assert values[BAD] > 15 * ARCSEC
    # of three epochs, the farthest from their mean lies within 2/3 of the widest pair
    widest = {u.unit: u.value.si for u in alignment_results.requirement("MS-P2P").per_unit}
    for unit, departure in values.items():
        assert widest[unit] >= 1.5 * departure * (1 - 1e-9)


def test_alignment_stability_of_good_units_complies(tmp_path: Path) -> None:
    results = run(tmp_path, ALIGNMENT_SPEC, _campaign(tmp_path, EPOCHS, None, seed=11))
    assert _verdicts(results) == {"MS": "compliant", "MS-REL": "compliant", "MS-P2P": "compliant"}


def test_alignment_stability_over_a_shorter_span_is_not_verified(tmp_path: Path) -> None:
    first = {k: v for k, v in EPOCHS.items() if not k.endswith("year1")}
    results = run(tmp_path, ALIGNMENT_SPEC, _campaign(tmp_path, first, None, seed=11))
    found = results.requirement("MS")
    assert found.verdict == "not-verified"
    assert "span 180 day" in found.justification


LEVELS = {
    **_mounts("temperature: -10 degC\n", "cold"),
    **_mounts("temperature: 20 degC\n", "room"),
    **_mounts("temperature: 50 degC\n", "hot"),
}
THERMAL_SPEC = """\
requirements:
  - {id: MT, metric: misalignment.thermal-sensitivity.absolute, limit: 5 arcsec,
     temperature_range: [-5 degC, 55 degC]}
  - {id: MT-REL, metric: misalignment.thermal-sensitivity.relative, limit: 5 arcsec,
     temperature_range: [-5 degC, 55 degC]}
"""
# 0.2 arcsec/K on every axis's X projection: 12 arcsec between the levels at -10 and 50 degC,
# -5 and 55 degC inside the unit (5 K of self-heating), the ends of the 60 K range
THERMAL_TILT = {
    "  environment_repeatability: 2 arcsec\n": (
        "  environment_repeatability: 2 arcsec\n"
        "  temperature_sensitivity_x: 0.2 arcsec/delta_degC\n"
    )
}


@pytest.fixture(scope="module")
def thermal_results(tmp_path_factory: pytest.TempPathFactory) -> Results:
    folder = tmp_path_factory.mktemp("alignment-thermal")
    return run(folder, THERMAL_SPEC, _campaign(folder, LEVELS, THERMAL_TILT, seed=11))


def test_alignment_thermal_sensitivity_reads_the_drawn_tilt(thermal_results: Results) -> None:
    assert _verdicts(thermal_results) == {"MT": "non-compliant", "MT-REL": "non-compliant"}
    found = thermal_results.requirement("MT")
    assert found.worst_unit == BAD
    values = {u.unit: u.value.si for u in found.per_unit}
    assert values["A120-001"] < 1 * ARCSEC and values["A120-002"] < 1 * ARCSEC
    # 0.2 arcsec/K x 60 K, within the stated uncertainty and 0.3 arcsec of second order
    assert found.measured is not None and found.measured.uncertainty_si is not None
    tolerance = 3 * found.measured.uncertainty_si + 0.3 * ARCSEC
    assert values[BAD] == pytest.approx(12 * ARCSEC, abs=tolerance)


def test_alignment_thermal_sensitivity_of_good_units_complies(tmp_path: Path) -> None:
    results = run(tmp_path, THERMAL_SPEC, _campaign(tmp_path, LEVELS, None, seed=11))
    assert _verdicts(results) == {"MT": "compliant", "MT-REL": "compliant"}


# --- maximum bias over life ------------------------------------------------------------------

LIFE_PROFILES = {
    "static": "role: static\nsegments:\n  - {kind: static, duration: 600 s}\n",
    "before": "role: environment\nenvironment: {label: vibration, phase: before}\n"
    "segments:\n  - {kind: static, duration: 300 s}\n",
    "after": "role: environment\nenvironment: {label: vibration, phase: after}\n"
    "segments:\n  - {kind: static, duration: 300 s}\n",
}
LIFE_SPEC = "requirements:\n  - {id: LIFE, metric: bias.max-over-life, limit: 0.1 deg/h}\n"
BIASED = {
    "compensated_value: {nominal: 0 deg/h, spread: 0.002 deg/h, worst_case: 0.006 deg/h}": (
        "compensated_value: {nominal: 0.15 deg/h, spread: 0.002 deg/h, worst_case: 0.2 deg/h}"
    )
}


def _with_allowance(campaign: Path, value: str) -> Path:
    loaded = load_campaign(campaign)
    allowance = EolAllowance(metric="bias", kind="ageing", value=value, analysis="AN-LIFE-1")
    campaign.write_text(
        dump_campaign(loaded.model_copy(update={"eol_allowances": [allowance]})), "utf-8"
    )
    return campaign


def test_bias_over_life_is_the_largest_measured_bias_plus_the_ageing_allowance(
    tmp_path: Path,
) -> None:
    campaign = _with_allowance(_campaign(tmp_path, LIFE_PROFILES, BIASED), "0.02 deg/h")
    found = run(tmp_path, LIFE_SPEC, campaign).requirement("LIFE")
    assert found.verdict == "non-compliant"
    assert found.worst_unit == BAD
    assert found.eol_allowance is not None
    assert found.eol_allowance.si == pytest.approx(0.02 * DEG_PER_H)
    values = {u.unit: u.value.si for u in found.per_unit}
    # 0.15 deg/h drawn, 100 s windows of a 0.002 deg/sqrt(h) ARW: 0.012 deg/h each
    assert values[BAD] == pytest.approx(0.15 * DEG_PER_H, abs=0.05 * DEG_PER_H)
    assert found.measured is not None
    assert found.measured.si == pytest.approx(values[BAD] + 0.02 * DEG_PER_H)
    assert "AN-LIFE-1" in found.justification


def test_bias_over_life_of_good_units_complies(tmp_path: Path) -> None:
    campaign = _with_allowance(_campaign(tmp_path, LIFE_PROFILES, None), "0.02 deg/h")
    found = run(tmp_path, LIFE_SPEC, campaign).requirement("LIFE")
    assert found.verdict == "compliant"
    assert found.measured is not None and found.measured.si < 0.07 * DEG_PER_H
    assert {round(r.parameters["T_s"], 6) for r in found.records} == {100.0}
    # the windows take the T of the spec's bias value requirement
    with_value = LIFE_SPEC + (
        "  - {id: BIAS, metric: bias.compensated, limit: 0.01 deg/h, observation_time: 300 s}\n"
    )
    found = run(tmp_path, with_value, campaign).requirement("LIFE")
    assert {round(r.parameters["T_s"], 6) for r in found.records} == {300.0}


def test_bias_over_life_without_allowance_is_not_verified_on_bol_units(tmp_path: Path) -> None:
    campaign = _campaign(tmp_path, LIFE_PROFILES, None)
    found = run(tmp_path, LIFE_SPEC, campaign).requirement("LIFE")
    assert found.verdict == "not-verified"
    assert "declares no ageing or radiation allowance" in found.justification
    assert "deg/h" in found.justification
    # units measured at their end of life need no allowance
    loaded = load_campaign(campaign)
    old = [u.model_copy(update={"life": "EOL"}) for u in loaded.units]
    campaign.write_text(dump_campaign(loaded.model_copy(update={"units": old})), "utf-8")
    found = run(tmp_path, LIFE_SPEC, campaign).requirement("LIFE")
    assert found.verdict == "compliant"
    assert found.eol_allowance is None


# --- degraded envelope -----------------------------------------------------------------------

ENVELOPE_SPEC = """\
requirements:
  - id: ENV
    metric: failure-detection.degraded-envelope
    text: >-
      After a single failure that the health status reports as degrading, the ARW stays
      below 0.05 deg/sqrt(h) and the bias below 0.5 deg/h.
"""


def _failure(bias_shift: str) -> dict[str, str]:
    return {
        "failure": "role: failure\nsegments:\n  - {kind: static, duration: 1000 s}\n"
        "failures:\n  - {at: 200 s, failure: degraded, duration: 600 s, axis: X, "
        f"noise_factor: 5, bias_shift: {bias_shift}}}\n"
    }


def test_degraded_envelope_holds_a_small_degradation(tmp_path: Path) -> None:
    found = run(
        tmp_path, ENVELOPE_SPEC, _campaign(tmp_path, _failure("0.05 deg/h"), None)
    ).requirement("ENV")
    assert found.verdict == "compliant"
    # ARW 5 x 0.002 = 0.01 deg/sqrt(h): 0.2 of its bound; bias 0.05 deg/h: 0.1 of its bound
    assert found.measured is not None and 0.15 < found.measured.si < 0.3
    assert "arw up to 0.2" in found.justification


def test_degraded_envelope_is_broken_by_a_bias_jump(tmp_path: Path) -> None:
    campaign = _campaign(tmp_path, _failure("2 deg/h"), None)
    found = run(tmp_path, ENVELOPE_SPEC, campaign).requirement("ENV")
    assert found.verdict == "non-compliant"
    assert found.measured is not None
    assert found.measured.si == pytest.approx(4.0, abs=0.3)  # 2 deg/h over 0.5 deg/h
    # the same envelope stated for the remaining channels: Y and Z, untouched, comply
    spared = ENVELOPE_SPEC.replace("0.5 deg/h.", "0.5 deg/h on the remaining channels.")
    found = run(tmp_path, spared, campaign).requirement("ENV")
    assert found.verdict == "compliant"
    assert "axes the failure spares" in found.justification
    assert found.measured is not None and found.measured.si < 0.2


def test_degraded_envelope_without_bounds_or_failures_is_not_verified(tmp_path: Path) -> None:
    campaign = _campaign(tmp_path, LIFE_PROFILES, None)
    results = run(tmp_path, ENVELOPE_SPEC, campaign)
    assert "no static failure record" in results.requirement("ENV").justification
    vague = ENVELOPE_SPEC.replace(
        "the ARW stays\n      below 0.05 deg/sqrt(h) and the bias below 0.5 deg/h.",
        "the output stays usable.",
    )
    results = run(tmp_path, vague, campaign)
    assert "states no bound" in results.requirement("ENV").justification
