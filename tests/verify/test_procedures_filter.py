"""Anti-aliasing template (5.4.10.2) on sine tests (verified by test, 5.4.10.3a) and on the
FMM's declared filter (verified by analysis).

Reference values (DESIGN.md, checked numerically): a 2nd-order Butterworth with cut-off
1.02 Fr gives 4.97 deg at Fr/16, -2.84 dB at Fr and -31.5 dB at 6.25 Fr; at exactly Fr it
misses -3 dB by 0.01 dB; a 3rd-order one lags 7.0 deg at Fr/16.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from ecssgyro.data.campaign import dump_campaign, load_campaign
from tests.verify.simulated import model_variant, run, simulate

STATIC = "role: static\nsegments:\n  - {kind: static, duration: 5 s}\n"
SPEC = """\
requirements:
  - id: AA
    metric: anti-aliasing.template
    filter_frequency: 2 Hz
    static_gain: 0 dB
    max_overshoot: 3 dB
    points:
      - {at: Fr/16, max_phase: 6 deg}
      - {at: Fr, min_gain: -3 dB}
      - {at: 6.25 Fr, max_gain: -14 dB}
"""
BY_ANALYSIS = SPEC.replace(
    "    metric: anti-aliasing.template\n",
    "    metric: anti-aliasing.template\n    verification: [analysis]\n",
)
BY_BOTH = SPEC.replace(
    "    metric: anti-aliasing.template\n",
    "    metric: anti-aliasing.template\n    verification: [test, analysis]\n",
)
SINE = (
    "role: sine\nsegments:\n"
    "  - {kind: sine, amplitude: 1 deg/s, frequency: 0.125 Hz, duration: 16 s}\n"
    "  - {kind: sine, amplitude: 1 deg/s, frequency: 2 Hz, duration: 10 s}\n"
)


@pytest.mark.parametrize(
    ("replacements", "verdict", "worst"),
    [
        ({}, "compliant", 10 ** ((-3 + 2.84) / 20)),  # the gain at Fr is the closest
        ({"cutoff_ratio: 1.02": "cutoff_ratio: 1.0"}, "non-compliant", 10 ** (0.01 / 20)),
        ({"order: 2\n": "order: 3\n"}, "non-compliant", 7.0 / 6.0),
    ],
)
def test_declared_filter_against_the_template(
    tmp_path: Path, replacements: dict[str, str], verdict: str, worst: float
) -> None:
    model = model_variant(tmp_path, replacements)
    campaign = simulate(tmp_path, {"static": STATIC}, model=model)
    found = run(tmp_path, BY_ANALYSIS, campaign).requirement("AA")
    assert found.verdict == verdict
    assert "by analysis of the declared filter" in found.justification
    assert found.measured is not None
    # the 2 ms delay adds 0.09 deg at Fr/16; the published figures are rounded
    assert found.measured.si == pytest.approx(worst, abs=0.02)


def test_sine_response_checks_what_it_reaches_and_says_what_it_does_not(tmp_path: Path) -> None:
    campaign = simulate(tmp_path, {"sine": SINE})
    undeclared = load_campaign(campaign).model_copy(update={"filters": []})
    campaign.write_text(dump_campaign(undeclared), encoding="utf-8")
    found = run(tmp_path, SPEC, campaign).requirement("AA")
    assert found.plot is not None
    checks = {c[0]: c[2] for c in found.plot.model_dump()["checks"][0]["checks"]}
    # The measured gain at Fr is the Butterworth's -2.84 dB: the filtered output, read once
    # per sample, is compared with the table rate at the sample instants, not with the
    # applied-rate column's 0.1 s means (which attenuate a 2 Hz sine by sinc(0.2) = 0.935)
    gain = 10 ** (-2.84 / 20)
    # within 0.2 dB: the FMM runs a digital filter at 4 Fs and reads it once per sample
    assert checks["gain at 1 Fr"] == pytest.approx(10 ** (-3 / 20) / gain, rel=0.025)
    # The lag at Fr/16 (0.125 Hz), against the table rate at the sample instants: the
    # digital filter's 4.93 deg (4.97 for the analog one) plus 0.56 deg because the FMM reads
    # it at the last internal sample, half an internal sample (12.5 ms) before the time tag;
    # the 2 ms delay rounds to no internal sample. Against the interval means it read
    # pi f dt = 2.25 deg less. The check's ratio is the lag over 6 deg.
    assert checks["phase at 0.0625 Fr"] == pytest.approx((4.93 + 0.56) / 6.0, abs=0.01)
    assert "not tested: 6.25 Fr (12.5 Hz)" in found.justification
    assert found.verdict in ("partially-compliant", "non-compliant")


def test_a_declared_filter_does_not_replace_the_test_records(tmp_path: Path) -> None:
    """Verified by test with no sine record: not verified, whatever the campaign declares
    (the demo's GYR-AA-010 was compliant on 0 records)."""
    campaign = simulate(tmp_path, {"static": STATIC})
    assert load_campaign(campaign).filters  # the FMM declares its filter
    found = run(tmp_path, SPEC, campaign).requirement("AA")
    assert found.verdict == "not-verified"
    assert "verified by test, but the campaign has no sine record" in found.justification
    assert "declared filter serves only a requirement verified by analysis" in found.justification
    assert found.records == []


def test_points_beyond_the_tested_frequencies_by_analysis_of_the_declared_filter(
    tmp_path: Path,
) -> None:
    campaign = simulate(tmp_path, {"sine": SINE})
    found = run(tmp_path, BY_BOTH, campaign).requirement("AA")
    assert found.plot is not None
    tested, analysed = found.plot.model_dump()["checks"]
    assert "gain at 6.25 Fr" not in {c[0] for c in tested["checks"]}
    beyond = {c[0]: c[2] for c in analysed["checks"]}
    # 2nd-order Butterworth at 1.02 Fr: -31.5 dB at 6.25 Fr, 17.5 dB under the -14 dB bound
    assert beyond["gain at 6.25 Fr"] == pytest.approx(10 ** (-17.5 / 20), rel=0.02)
    assert "6.25 Fr (12.5 Hz), beyond the sine frequencies tested, by analysis" in (
        found.justification
    )
    assert found.verdict == "compliant"


def test_no_filter_and_no_sine_record_is_not_verified(tmp_path: Path) -> None:
    campaign = simulate(tmp_path, {"static": STATIC})
    plain = load_campaign(campaign).model_copy(update={"filters": []})
    campaign.write_text(dump_campaign(plain), encoding="utf-8")
    results = run(
        tmp_path,
        SPEC + BY_ANALYSIS.split("requirements:\n")[1].replace("id: AA", "id: AA-AN"),
        campaign,
    )
    found = results.requirement("AA")
    assert found.verdict == "not-verified"
    assert "verified by test, but the campaign has no sine record" in found.justification
    analysed = results.requirement("AA-AN")
    assert analysed.verdict == "not-verified"
    assert "declares no anti-aliasing filter" in analysed.justification
